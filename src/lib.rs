//! # gerel
//!
//! A software implementation of the OpenGL 1.x fixed-function pipeline that
//! produces the same pixels as Mesa's llvmpipe.
//!
//! ```
//! use gerel::{Context, Gl, enums::*};
//! let mut gl = Context::new(64, 64);
//! gl.clear(gerel::consts::GL_COLOR_BUFFER_BIT);
//! gl.begin(PrimitiveMode::Triangles);
//! gl.color3(1.0, 0.0, 0.0);
//! gl.vertex2(-1.0, -1.0);
//! gl.vertex2(1.0, -1.0);
//! gl.vertex2(0.0, 1.0);
//! gl.end();
//! assert_eq!(gl.framebuffer.pixel_gl(32, 20), [255, 0, 0, 255]);
//! ```
#![warn(missing_docs)]

pub mod buffer;
#[cfg(feature = "capi")]
pub mod capi;
pub mod consts;
pub mod context;
pub mod convert;
pub mod eval;
pub mod fbo;
pub mod gl;
pub mod glu;
pub mod glut;
#[cfg(feature = "capi")]
pub mod glx;
pub mod guard;
pub mod list;
pub mod proc_address;
pub mod raster;
pub mod reference;
pub mod simd;
pub mod state;
pub mod texture;
pub mod tnl;

pub use context::Context;
pub use gl::{Elements, FloatArrays, Gl};
pub use state::enums;
