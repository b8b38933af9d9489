//! Reference renderers the differential tests compare against.

pub mod osmesa;
