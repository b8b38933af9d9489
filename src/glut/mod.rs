//! The GLUT layer: freeglut's shapes written against [`Gl`](crate::Gl), so gerel
//! and the Mesa reference are fed identical vertices.

mod polyhedra_data;
pub mod shapes;
mod teapot_data;
