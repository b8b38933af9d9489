//! The GLUT layer: windows, callbacks and the main loop ([`runtime`]), the
//! surfaces frames go to ([`surface`]), and freeglut's shapes ([`shapes`]),
//! all written against [`Gl`](crate::Gl) and a [`runtime::Backend`], so the
//! same code drives gerel and, for the reference build, Mesa.

pub mod consts;
pub mod runtime;
pub mod shapes;
pub mod surface;

mod polyhedra_data;
mod teapot_data;
