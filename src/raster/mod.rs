//! From clipped primitives in window space to fragments in the framebuffer.

pub mod bins;
pub mod fragment;
pub mod framebuffer;
pub mod line;
pub mod pixels;
mod placement;
pub mod point;
pub mod runs;
pub mod setup;
pub mod shading;
pub mod smooth;
pub mod span;
pub mod triangle;
pub mod workers;
