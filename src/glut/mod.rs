//! The GLUT layer. For now: freeglut's shapes, written against [`Gl`](crate::Gl)
//! so gerel and the Mesa reference are fed identical vertices.

pub mod shapes;
