//! The GLUT layer: windows, callbacks and the main loop ([`runtime`]), the
//! surfaces frames go to ([`surface`]; headless sub-windows composed into
//! their top-level window's frame by [`compose`]), freeglut's shapes ([`shapes`]) and
//! fonts ([`fonts`]),
//! all written against [`Gl`](crate::Gl) and a [`runtime::Backend`], so the
//! same code drives gerel and, for the reference build, Mesa.

pub mod callback;
pub mod compose;
pub mod consts;
pub mod devices;
pub mod display_string;
pub mod fonts;
pub mod menu;
pub mod mesh_cache;
pub mod messages;
pub mod popup;
pub mod runtime;
pub mod shapes;
pub mod surface;

// Generated (tests/c/font_dump.c): rustfmt would rewrap its tables.
#[rustfmt::skip]
mod font_data;
mod polyhedra_data;
mod teapot_data;
mod teaset_data;
