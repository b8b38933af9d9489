//! OpenGL 1.3 entry points.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments, missing_docs)]

use super::{enum_or_error, enum_or_error_now, slice, with_current};
use crate::Context;
use crate::consts::*;
use crate::context::{ArrayPointer, Fetched};
use crate::convert::*;
use crate::gl::Gl;
use crate::state::enums::*;
use crate::state::error::GlError;
use crate::tnl::VertexIn;
use std::ffi::c_void;

pub use crate::consts::{
    GLbitfield, GLboolean, GLbyte, GLclampd, GLclampf, GLdouble, GLfloat, GLint, GLshort, GLsizei, GLubyte, GLuint,
    GLushort,
};

fn invalid_value(ctx: &mut Context) {
    ctx.record_error(GlError::InvalidValue);
}

// ---------------------------------------------------------------- vertices

fn vertex(v: [f32; 4]) {
    with_current((), |c| c.vertex4(v[0], v[1], v[2], v[3]));
}

fn tex_coord(t: [f32; 4]) {
    with_current((), |c| c.tex_coord4(t[0], t[1], t[2], t[3]));
}

// Generated families: one function per GL name, so cbindgen sees each.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2s(x: GLshort, y: GLshort) {
    vertex([x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2sv(v: *const GLshort) {
    if let Some(v) = unsafe { slice(v, 2) } {
        glVertex2s(v[0], v[1]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex2i(x: GLint, y: GLint) {
    vertex([x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2iv(v: *const GLint) {
    if let Some(v) = unsafe { slice(v, 2) } {
        glVertex2i(v[0], v[1]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex2f(x: GLfloat, y: GLfloat) {
    vertex([x, y, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2fv(v: *const GLfloat) {
    if let Some(v) = unsafe { slice(v, 2) } {
        glVertex2f(v[0], v[1]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex2d(x: GLdouble, y: GLdouble) {
    vertex([x as f32, y as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2dv(v: *const GLdouble) {
    if let Some(v) = unsafe { slice(v, 2) } {
        glVertex2d(v[0], v[1]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3s(x: GLshort, y: GLshort, z: GLshort) {
    vertex([x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3sv(v: *const GLshort) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glVertex3s(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3i(x: GLint, y: GLint, z: GLint) {
    vertex([x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3iv(v: *const GLint) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glVertex3i(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    vertex([x, y, z, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3fv(v: *const GLfloat) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glVertex3f(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    vertex([x as f32, y as f32, z as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3dv(v: *const GLdouble) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glVertex3d(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    vertex([x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4sv(v: *const GLshort) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glVertex4s(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    vertex([x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4iv(v: *const GLint) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glVertex4i(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    vertex([x, y, z, w]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4fv(v: *const GLfloat) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glVertex4f(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertex4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    vertex([x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4dv(v: *const GLdouble) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glVertex4d(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3b(x: GLbyte, y: GLbyte, z: GLbyte) {
    with_current((), |ctx| ctx.normal3(byte_to_float(x), byte_to_float(y), byte_to_float(z)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3bv(v: *const GLbyte) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glNormal3b(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3s(x: GLshort, y: GLshort, z: GLshort) {
    with_current((), |ctx| ctx.normal3(short_to_float(x), short_to_float(y), short_to_float(z)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3sv(v: *const GLshort) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glNormal3s(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3i(x: GLint, y: GLint, z: GLint) {
    with_current((), |ctx| ctx.normal3(int_to_float(x), int_to_float(y), int_to_float(z)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3iv(v: *const GLint) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glNormal3i(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_current((), |ctx| ctx.normal3(x, y, z));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3fv(v: *const GLfloat) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glNormal3f(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormal3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    with_current((), |ctx| ctx.normal3(x as f32, y as f32, z as f32));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3dv(v: *const GLdouble) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glNormal3d(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3b(r: GLbyte, g: GLbyte, b: GLbyte) {
    with_current((), |ctx| ctx.color4(byte_to_float(r), byte_to_float(g), byte_to_float(b), 1.0));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3bv(v: *const GLbyte) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glColor3b(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4b(r: GLbyte, g: GLbyte, b: GLbyte, a: GLbyte) {
    with_current((), |ctx| ctx.color4(byte_to_float(r), byte_to_float(g), byte_to_float(b), byte_to_float(a)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4bv(v: *const GLbyte) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glColor4b(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3s(r: GLshort, g: GLshort, b: GLshort) {
    with_current((), |ctx| ctx.color4(short_to_float(r), short_to_float(g), short_to_float(b), 1.0));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3sv(v: *const GLshort) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glColor3s(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4s(r: GLshort, g: GLshort, b: GLshort, a: GLshort) {
    with_current((), |ctx| ctx.color4(short_to_float(r), short_to_float(g), short_to_float(b), short_to_float(a)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4sv(v: *const GLshort) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glColor4s(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3i(r: GLint, g: GLint, b: GLint) {
    with_current((), |ctx| ctx.color4(int_to_float(r), int_to_float(g), int_to_float(b), 1.0));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3iv(v: *const GLint) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glColor3i(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4i(r: GLint, g: GLint, b: GLint, a: GLint) {
    with_current((), |ctx| ctx.color4(int_to_float(r), int_to_float(g), int_to_float(b), int_to_float(a)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4iv(v: *const GLint) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glColor4i(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3f(r: GLfloat, g: GLfloat, b: GLfloat) {
    with_current((), |ctx| ctx.color4(r, g, b, 1.0));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3fv(v: *const GLfloat) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glColor3f(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4f(r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat) {
    with_current((), |ctx| ctx.color4(r, g, b, a));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4fv(v: *const GLfloat) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glColor4f(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3d(r: GLdouble, g: GLdouble, b: GLdouble) {
    with_current((), |ctx| ctx.color4(r as f32, g as f32, b as f32, 1.0));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3dv(v: *const GLdouble) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glColor3d(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4d(r: GLdouble, g: GLdouble, b: GLdouble, a: GLdouble) {
    with_current((), |ctx| ctx.color4(r as f32, g as f32, b as f32, a as f32));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4dv(v: *const GLdouble) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glColor4d(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3ub(r: GLubyte, g: GLubyte, b: GLubyte) {
    with_current((), |ctx| ctx.color4(ubyte_to_float(r), ubyte_to_float(g), ubyte_to_float(b), 1.0));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3ubv(v: *const GLubyte) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glColor3ub(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4ub(r: GLubyte, g: GLubyte, b: GLubyte, a: GLubyte) {
    with_current((), |ctx| ctx.color4(ubyte_to_float(r), ubyte_to_float(g), ubyte_to_float(b), ubyte_to_float(a)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4ubv(v: *const GLubyte) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glColor4ub(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3us(r: GLushort, g: GLushort, b: GLushort) {
    with_current((), |ctx| ctx.color4(ushort_to_float(r), ushort_to_float(g), ushort_to_float(b), 1.0));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3usv(v: *const GLushort) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glColor3us(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4us(r: GLushort, g: GLushort, b: GLushort, a: GLushort) {
    with_current((), |ctx| ctx.color4(ushort_to_float(r), ushort_to_float(g), ushort_to_float(b), ushort_to_float(a)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4usv(v: *const GLushort) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glColor4us(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor3ui(r: GLuint, g: GLuint, b: GLuint) {
    with_current((), |ctx| ctx.color4(uint_to_float(r), uint_to_float(g), uint_to_float(b), 1.0));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3uiv(v: *const GLuint) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glColor3ui(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColor4ui(r: GLuint, g: GLuint, b: GLuint, a: GLuint) {
    with_current((), |ctx| ctx.color4(uint_to_float(r), uint_to_float(g), uint_to_float(b), uint_to_float(a)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4uiv(v: *const GLuint) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glColor4ui(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1s(s: GLshort) {
    tex_coord([s as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1sv(v: *const GLshort) {
    if let Some(v) = unsafe { slice(v, 1) } {
        glTexCoord1s(v[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1i(s: GLint) {
    tex_coord([s as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1iv(v: *const GLint) {
    if let Some(v) = unsafe { slice(v, 1) } {
        glTexCoord1i(v[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1f(s: GLfloat) {
    tex_coord([s, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1fv(v: *const GLfloat) {
    if let Some(v) = unsafe { slice(v, 1) } {
        glTexCoord1f(v[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord1d(s: GLdouble) {
    tex_coord([s as f32, 0.0, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord1dv(v: *const GLdouble) {
    if let Some(v) = unsafe { slice(v, 1) } {
        glTexCoord1d(v[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2s(s: GLshort, t: GLshort) {
    tex_coord([s as f32, t as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2sv(v: *const GLshort) {
    if let Some(v) = unsafe { slice(v, 2) } {
        glTexCoord2s(v[0], v[1]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2i(s: GLint, t: GLint) {
    tex_coord([s as f32, t as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2iv(v: *const GLint) {
    if let Some(v) = unsafe { slice(v, 2) } {
        glTexCoord2i(v[0], v[1]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2f(s: GLfloat, t: GLfloat) {
    tex_coord([s, t, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2fv(v: *const GLfloat) {
    if let Some(v) = unsafe { slice(v, 2) } {
        glTexCoord2f(v[0], v[1]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord2d(s: GLdouble, t: GLdouble) {
    tex_coord([s as f32, t as f32, 0.0, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord2dv(v: *const GLdouble) {
    if let Some(v) = unsafe { slice(v, 2) } {
        glTexCoord2d(v[0], v[1]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3s(s: GLshort, t: GLshort, r: GLshort) {
    tex_coord([s as f32, t as f32, r as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3sv(v: *const GLshort) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glTexCoord3s(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3i(s: GLint, t: GLint, r: GLint) {
    tex_coord([s as f32, t as f32, r as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3iv(v: *const GLint) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glTexCoord3i(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3f(s: GLfloat, t: GLfloat, r: GLfloat) {
    tex_coord([s, t, r, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3fv(v: *const GLfloat) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glTexCoord3f(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord3d(s: GLdouble, t: GLdouble, r: GLdouble) {
    tex_coord([s as f32, t as f32, r as f32, 1.0]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord3dv(v: *const GLdouble) {
    if let Some(v) = unsafe { slice(v, 3) } {
        glTexCoord3d(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4s(s: GLshort, t: GLshort, r: GLshort, q: GLshort) {
    tex_coord([s as f32, t as f32, r as f32, q as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4sv(v: *const GLshort) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glTexCoord4s(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4i(s: GLint, t: GLint, r: GLint, q: GLint) {
    tex_coord([s as f32, t as f32, r as f32, q as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4iv(v: *const GLint) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glTexCoord4i(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4f(s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
    tex_coord([s, t, r, q]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4fv(v: *const GLfloat) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glTexCoord4f(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoord4d(s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) {
    tex_coord([s as f32, t as f32, r as f32, q as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexCoord4dv(v: *const GLdouble) {
    if let Some(v) = unsafe { slice(v, 4) } {
        glTexCoord4d(v[0], v[1], v[2], v[3]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRects(x1: GLshort, y1: GLshort, x2: GLshort, y2: GLshort) {
    with_current((), |ctx| ctx.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectsv(v1: *const GLshort, v2: *const GLshort) {
    if let (Some(a), Some(b)) = unsafe { (slice(v1, 2), slice(v2, 2)) } {
        glRects(a[0], a[1], b[0], b[1]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRecti(x1: GLint, y1: GLint, x2: GLint, y2: GLint) {
    with_current((), |ctx| ctx.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectiv(v1: *const GLint, v2: *const GLint) {
    if let (Some(a), Some(b)) = unsafe { (slice(v1, 2), slice(v2, 2)) } {
        glRecti(a[0], a[1], b[0], b[1]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRectf(x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) {
    with_current((), |ctx| ctx.rect(x1, y1, x2, y2));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectfv(v1: *const GLfloat, v2: *const GLfloat) {
    if let (Some(a), Some(b)) = unsafe { (slice(v1, 2), slice(v2, 2)) } {
        glRectf(a[0], a[1], b[0], b[1]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRectd(x1: GLdouble, y1: GLdouble, x2: GLdouble, y2: GLdouble) {
    with_current((), |ctx| ctx.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectdv(v1: *const GLdouble, v2: *const GLdouble) {
    if let (Some(a), Some(b)) = unsafe { (slice(v1, 2), slice(v2, 2)) } {
        glRectd(a[0], a[1], b[0], b[1]);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    if let Some(m) = matrix_from(m) {
        with_current((), |c| c.load_matrix(&m));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    if let Some(m) = matrix_from(m) {
        with_current((), |c| c.load_matrix(&m));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    if let Some(m) = matrix_from(m) {
        with_current((), |c| c.mult_matrix(&m));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    if let Some(m) = matrix_from(m) {
        with_current((), |c| c.mult_matrix(&m));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixf(m: *const GLfloat) {
    if let Some(m) = matrix_from(m) {
        with_current((), |c| c.load_transpose_matrix(&m));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixd(m: *const GLdouble) {
    if let Some(m) = matrix_from(m) {
        with_current((), |c| c.load_transpose_matrix(&m));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixf(m: *const GLfloat) {
    if let Some(m) = matrix_from(m) {
        with_current((), |c| c.mult_transpose_matrix(&m));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixd(m: *const GLdouble) {
    if let Some(m) = matrix_from(m) {
        with_current((), |c| c.mult_transpose_matrix(&m));
    }
}

// `glIndex*`: the current colour index (RGBA drawables keep it unused).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexd(c: GLdouble) {
    with_current((), |ctx| ctx.index(c as f32));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexdv(c: *const GLdouble) {
    // SAFETY: the application passes one value.
    if let Some(v) = unsafe { slice(c, 1) } {
        glIndexd(v[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexf(c: GLfloat) {
    with_current((), |ctx| ctx.index(c));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexfv(c: *const GLfloat) {
    // SAFETY: the application passes one value.
    if let Some(v) = unsafe { slice(c, 1) } {
        glIndexf(v[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexi(c: GLint) {
    with_current((), |ctx| ctx.index(c as f32));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexiv(c: *const GLint) {
    // SAFETY: the application passes one value.
    if let Some(v) = unsafe { slice(c, 1) } {
        glIndexi(v[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexs(c: GLshort) {
    with_current((), |ctx| ctx.index(c as f32));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexsv(c: *const GLshort) {
    // SAFETY: the application passes one value.
    if let Some(v) = unsafe { slice(c, 1) } {
        glIndexs(v[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexub(c: GLubyte) {
    with_current((), |ctx| ctx.index(c as f32));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glIndexubv(c: *const GLubyte) {
    // SAFETY: the application passes one value.
    if let Some(v) = unsafe { slice(c, 1) } {
        glIndexub(v[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    with_current((), |ctx| ctx.accum(op, value));
}

#[unsafe(no_mangle)]
pub extern "C" fn glClearAccum(r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat) {
    with_current((), |ctx| ctx.clear_accum(r, g, b, a));
}

#[unsafe(no_mangle)]
pub extern "C" fn glClearIndex(c: GLfloat) {
    with_current((), |ctx| ctx.clear_index(c));
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexMask(mask: GLuint) {
    with_current((), |ctx| ctx.index_mask(mask));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    with_current((), |c| c.edge_flag(flag != 0));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    if let Some(f) = unsafe { slice(flag, 1) } {
        glEdgeFlag(f[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glBegin(mode: GLenum) {
    with_current((), |c| {
        if let Some(m) = enum_or_error::<PrimitiveMode>(c, mode) {
            c.begin(m);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glEnd() {
    with_current((), |c| c.end());
}

// ------------------------------------------------------------ vertex arrays

fn client_array(ctx: &mut Context, array: GLenum) -> Option<ClientArray> {
    enum_or_error_now(ctx, array)
}

#[unsafe(no_mangle)]
pub extern "C" fn glEnableClientState(array: GLenum) {
    with_current((), |c| {
        if let Some(a) = client_array(c, array) {
            c.set_client_state(a, true);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glDisableClientState(array: GLenum) {
    with_current((), |c| {
        if let Some(a) = client_array(c, array) {
            c.set_client_state(a, false);
        }
    });
}

pub(super) fn set_pointer(array: ClientArray, size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    with_current((), |c| {
        if let Some(t) = enum_or_error::<DataType>(c, ty) {
            c.set_array_pointer(array, size, t, stride, ptr as usize);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertexPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    set_pointer(ClientArray::Vertex, size, ty, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormalPointer(ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    set_pointer(ClientArray::Normal, 3, ty, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    set_pointer(ClientArray::Color, size, ty, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoordPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    set_pointer(ClientArray::TexCoord, size, ty, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, ptr: *const c_void) {
    set_pointer(ClientArray::EdgeFlag, 1, GL_UNSIGNED_BYTE, stride, ptr);
}

/// Read component `k` of element `i` of a client array.
///
/// # Safety
/// The array's address must point to at least `i + 1` elements of its layout.
unsafe fn read_component(a: &ArrayPointer, i: usize, k: usize, normalized: bool) -> f32 {
    let p = (a.address + i * a.effective_stride() + k * a.ty.size()) as *const u8;
    // SAFETY: guaranteed by the caller; reads are unaligned-safe.
    unsafe {
        match a.ty {
            DataType::Byte => {
                let v = p.cast::<i8>().read_unaligned();
                if normalized { byte_to_float(v) } else { v as f32 }
            }
            DataType::UnsignedByte => {
                let v = p.read_unaligned();
                if normalized { ubyte_to_float(v) } else { v as f32 }
            }
            DataType::Short => {
                let v = p.cast::<i16>().read_unaligned();
                if normalized { short_to_float(v) } else { v as f32 }
            }
            DataType::UnsignedShort => {
                let v = p.cast::<u16>().read_unaligned();
                if normalized { ushort_to_float(v) } else { v as f32 }
            }
            DataType::Int => {
                let v = p.cast::<i32>().read_unaligned();
                if normalized { int_to_float(v) } else { v as f32 }
            }
            DataType::UnsignedInt => {
                let v = p.cast::<u32>().read_unaligned();
                if normalized { uint_to_float(v) } else { v as f32 }
            }
            DataType::Float => p.cast::<f32>().read_unaligned(),
            DataType::Double => p.cast::<f64>().read_unaligned() as f32,
        }
    }
}

/// Fill `v` from element `i` of the enabled arrays.
///
/// # Safety
/// Every enabled array must hold element `i`.
unsafe fn fetch_element(arrays: &crate::context::ClientArrays, i: usize, v: &mut VertexIn) {
    // SAFETY: forwarded from the caller.
    unsafe {
        let a = &arrays.vertex;
        if a.enabled && a.address != 0 {
            let mut p = [0.0, 0.0, 0.0, 1.0];
            for (k, d) in p.iter_mut().enumerate().take(a.size as usize) {
                *d = read_component(a, i, k, false);
            }
            v.position = p;
        }
        let a = &arrays.normal;
        if a.enabled && a.address != 0 {
            v.normal = std::array::from_fn(|k| read_component(a, i, k, true));
        }
        let a = &arrays.color;
        if a.enabled && a.address != 0 {
            let mut col = [0.0, 0.0, 0.0, 1.0];
            for (k, d) in col.iter_mut().enumerate().take(a.size as usize) {
                *d = read_component(a, i, k, true);
            }
            v.color = col;
        }
        for (a, unit) in arrays.texcoord.iter().zip(v.texcoord.iter_mut()) {
            if a.enabled && a.address != 0 {
                let mut t = [0.0, 0.0, 0.0, 1.0];
                for (k, d) in t.iter_mut().enumerate().take(a.size as usize) {
                    *d = read_component(a, i, k, false);
                }
                *unit = t;
            }
        }
        let a = &arrays.edge_flag;
        if a.enabled && a.address != 0 {
            v.edge_flag = read_component(a, i, 0, false) != 0.0;
        }
        let a = &arrays.secondary_color;
        if a.enabled && a.address != 0 {
            v.secondary = std::array::from_fn(|k| read_component(a, i, k, true));
        }
        let a = &arrays.fog_coord;
        if a.enabled && a.address != 0 {
            v.fog_coord = read_component(a, i, 0, false);
        }
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glArrayElement(i: GLint) {
    with_current((), |c| {
        if i < 0 {
            return invalid_value(c);
        }
        let cur = c.state.current;
        let mut v = VertexIn::with_current(&cur);
        let Some(arrays) = c.resolved_arrays(Some(i as usize)) else { return };
        // SAFETY: the application promises element i exists in each enabled array.
        unsafe { fetch_element(&arrays, i as usize, &mut v) };
        if arrays.normal.enabled {
            c.normal3(v.normal[0], v.normal[1], v.normal[2]);
        }
        if arrays.color.enabled {
            c.color4(v.color[0], v.color[1], v.color[2], v.color[3]);
        }
        for (u, a) in arrays.texcoord.iter().enumerate() {
            if a.enabled {
                c.multi_tex_coord4(u, v.texcoord[u]);
            }
        }
        if arrays.edge_flag.enabled {
            c.edge_flag(v.edge_flag);
        }
        if arrays.secondary_color.enabled {
            c.secondary_color(v.secondary[0], v.secondary[1], v.secondary[2]);
        }
        if arrays.fog_coord.enabled {
            c.fog_coord(v.fog_coord);
        }
        if arrays.vertex.enabled {
            c.vertex4(v.position[0], v.position[1], v.position[2], v.position[3]);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    with_current((), |c| {
        let Some(m) = enum_or_error::<PrimitiveMode>(c, mode) else {
            return;
        };
        if count < 0 || first < 0 {
            return invalid_value(c);
        }
        if !c.arrays.vertex.enabled {
            // Nothing to draw, but still the errors (and the compiled draw) of one.
            return c.draw_fetched(m, 0, None::<&fn(usize) -> usize>, Fetched::default(), &mut |_, _| {});
        }
        let last = (count > 0).then(|| first as usize + count as usize - 1);
        let Some(arrays) = c.resolved_arrays(last) else { return };
        // SAFETY: the application promises elements first..first+count exist
        // (in client memory; buffer objects were checked just above).
        c.draw_fetched(m, count as usize, None::<&fn(usize) -> usize>, arrays.fetched(), &mut |k, v| unsafe {
            fetch_element(&arrays, first as usize + k, v)
        });
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawElements(mode: GLenum, count: GLsizei, ty: GLenum, indices: *const c_void) {
    with_current((), |c| {
        let Some(m) = enum_or_error::<PrimitiveMode>(c, mode) else {
            return;
        };
        if count < 0 {
            return invalid_value(c);
        }
        let index_size = match ty {
            GL_UNSIGNED_BYTE => 1,
            GL_UNSIGNED_SHORT => 2,
            GL_UNSIGNED_INT => 4,
            _ => return c.command_error(GlError::InvalidEnum),
        };
        let base = c.resolved_indices(indices as usize, count as usize, index_size);
        let (true, Some(base)) = (c.arrays.vertex.enabled, base) else {
            return c.draw_fetched(m, 0, Some(&|k| k), Fetched::default(), &mut |_, _| {});
        };
        let index = |k: usize| -> usize {
            let p = (base + k * index_size) as *const u8;
            // SAFETY: the application promises `count` indices of this type.
            unsafe {
                match index_size {
                    1 => p.read() as usize,
                    2 => p.cast::<u16>().read_unaligned() as usize,
                    _ => p.cast::<u32>().read_unaligned() as usize,
                }
            }
        };
        let last = (0..count as usize).map(index).max();
        let Some(arrays) = c.resolved_arrays(last) else { return };
        // SAFETY: the application promises every index names an existing element
        // (in client memory; buffer objects were checked just above).
        c.draw_fetched(m, count as usize, Some(&index), arrays.fetched(), &mut |k, v| unsafe {
            fetch_element(&arrays, index(k), v)
        });
    });
}

/// Texcoord size, colour (size, type), normal?, vertex size, offsets of colour,
/// normal and vertex, and the element size, of one `glInterleavedArrays` format.
type InterleavedLayout = (i32, Option<(i32, DataType)>, bool, i32, usize, usize, usize, i32);

#[unsafe(no_mangle)]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_current((), |c| {
        if !c.outside_begin_end() {
            return;
        }
        let Some(f) = enum_or_error_now::<InterleavedFormat>(c, format) else {
            return;
        };
        if stride < 0 {
            return invalid_value(c);
        }
        use InterleavedFormat::*;
        // (texcoord size, colour (size, type), normal?, vertex size, offsets c/n/v, total bytes)
        let f4 = 4;
        let (st, color, normal, sv, pc, pn, pv, s): InterleavedLayout = match f {
            V2f => (0, None, false, 2, 0, 0, 0, 2 * f4),
            V3f => (0, None, false, 3, 0, 0, 0, 3 * f4),
            C4ubV2f => (0, Some((4, DataType::UnsignedByte)), false, 2, 0, 0, 4, 4 + 2 * f4),
            C4ubV3f => (0, Some((4, DataType::UnsignedByte)), false, 3, 0, 0, 4, 4 + 3 * f4),
            C3fV3f => (0, Some((3, DataType::Float)), false, 3, 0, 0, 12, 6 * f4),
            N3fV3f => (0, None, true, 3, 0, 0, 12, 6 * f4),
            C4fN3fV3f => (0, Some((4, DataType::Float)), true, 3, 0, 16, 28, 10 * f4),
            T2fV3f => (2, None, false, 3, 0, 0, 8, 5 * f4),
            T4fV4f => (4, None, false, 4, 0, 0, 16, 8 * f4),
            T2fC4ubV3f => (2, Some((4, DataType::UnsignedByte)), false, 3, 8, 0, 12, 4 + 5 * f4),
            T2fC3fV3f => (2, Some((3, DataType::Float)), false, 3, 8, 0, 20, 8 * f4),
            T2fN3fV3f => (2, None, true, 3, 0, 8, 20, 8 * f4),
            T2fC4fN3fV3f => (2, Some((4, DataType::Float)), true, 3, 8, 24, 36, 12 * f4),
            T4fC4fN3fV4f => (4, Some((4, DataType::Float)), true, 4, 16, 32, 44, 15 * f4),
        };
        let stride = if stride == 0 { s } else { stride };
        let base = pointer as usize;
        c.set_client_state(ClientArray::EdgeFlag, false);
        c.set_client_state(ClientArray::TexCoord, st > 0);
        if st > 0 {
            c.set_array_pointer(ClientArray::TexCoord, st, DataType::Float, stride, base);
        }
        c.set_client_state(ClientArray::Color, color.is_some());
        if let Some((size, ty)) = color {
            c.set_array_pointer(ClientArray::Color, size, ty, stride, base + pc);
        }
        c.set_client_state(ClientArray::Normal, normal);
        if normal {
            c.set_array_pointer(ClientArray::Normal, 3, DataType::Float, stride, base + pn);
        }
        c.set_client_state(ClientArray::Vertex, true);
        c.set_array_pointer(ClientArray::Vertex, sv, DataType::Float, stride, base + pv);
    });
}

// ---------------------------------------------------------------- transform

#[unsafe(no_mangle)]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    with_current((), |c| {
        if let Some(m) = enum_or_error::<MatrixMode>(c, mode) {
            c.matrix_mode(m);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glLoadIdentity() {
    with_current((), |c| c.load_identity());
}

fn matrix_from<T: Copy + Into<f64>>(m: *const T) -> Option<[f32; 16]> {
    // SAFETY: GL requires 16 values at `m`.
    let s = unsafe { slice(m, 16) }?;
    Some(std::array::from_fn(|i| s[i].into() as f32))
}

#[unsafe(no_mangle)]
pub extern "C" fn glPushMatrix() {
    with_current((), |c| c.push_matrix());
}

#[unsafe(no_mangle)]
pub extern "C" fn glPopMatrix() {
    with_current((), |c| c.pop_matrix());
}

#[unsafe(no_mangle)]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_current((), |c| c.translate(x, y, z));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    glTranslatef(x as f32, y as f32, z as f32);
}

#[unsafe(no_mangle)]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    with_current((), |c| c.rotate(angle, x, y, z));
}

#[unsafe(no_mangle)]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    glRotatef(angle as f32, x as f32, y as f32, z as f32);
}

#[unsafe(no_mangle)]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_current((), |c| c.scale(x, y, z));
}

#[unsafe(no_mangle)]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    glScalef(x as f32, y as f32, z as f32);
}

#[unsafe(no_mangle)]
pub extern "C" fn glOrtho(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble) {
    with_current((), |c| c.ortho(l, r, b, t, n, f));
}

#[unsafe(no_mangle)]
pub extern "C" fn glFrustum(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble) {
    with_current((), |c| c.frustum(l, r, b, t, n, f));
}

#[unsafe(no_mangle)]
pub extern "C" fn glViewport(x: GLint, y: GLint, w: GLsizei, h: GLsizei) {
    // A GLX drawable may have been resized: Mesa revalidates its size here too.
    crate::glx::revalidate();
    with_current((), |c| c.viewport(x, y, w, h));
}

#[unsafe(no_mangle)]
pub extern "C" fn glDepthRange(n: GLclampd, f: GLclampd) {
    with_current((), |c| c.depth_range(n, f));
}

// ----------------------------------------------------------------- lighting

fn light_index(ctx: &mut Context, light: GLenum) -> Option<u8> {
    if (GL_LIGHT0..GL_LIGHT0 + 8).contains(&light) {
        Some((light - GL_LIGHT0) as u8)
    } else {
        ctx.record_error(GlError::InvalidEnum);
        None
    }
}

fn is_color_param(pname: GLenum) -> bool {
    matches!(
        pname,
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE | GL_LIGHT_MODEL_AMBIENT
    )
}

/// Integer parameters: colours map [-2³¹, 2³¹-1] to [-1, 1]; others convert as numbers.
fn ints_to_floats(pname: GLenum, v: &[GLint]) -> Vec<f32> {
    v.iter().map(|&i| if is_color_param(pname) { int_to_float(i) } else { i as f32 }).collect()
}

fn light_call(light: GLenum, pname: GLenum, params: &[f32], scalar: bool) {
    with_current((), |c| {
        let Some(i) = light_index(c, light) else {
            return;
        };
        let Some(p) = enum_or_error::<LightParam>(c, pname) else {
            return;
        };
        if scalar && p.count() != 1 {
            return c.record_error(GlError::InvalidEnum);
        }
        c.light(i, p, params);
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    light_call(light, pname, &[param], true);
}

#[unsafe(no_mangle)]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    light_call(light, pname, &[param as f32], true);
}

fn param_count(pname: GLenum) -> usize {
    match LightParam::try_from(pname) {
        Ok(p) => p.count(),
        Err(_) => 1,
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    if let Some(v) = unsafe { slice(params, param_count(pname)) } {
        light_call(light, pname, v, false);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    if let Some(v) = unsafe { slice(params, param_count(pname)) } {
        light_call(light, pname, &ints_to_floats(pname, v), false);
    }
}

fn light_model_call(pname: GLenum, params: &[f32]) {
    with_current((), |c| {
        if let Some(p) = enum_or_error::<LightModelParam>(c, pname) {
            c.light_model(p, params);
        }
    });
}

fn light_model_count(pname: GLenum) -> usize {
    if pname == GL_LIGHT_MODEL_AMBIENT { 4 } else { 1 }
}

#[unsafe(no_mangle)]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    if pname == GL_LIGHT_MODEL_AMBIENT {
        return with_current((), |c| c.refuse_vector_pname());
    }
    light_model_call(pname, &[param]);
}

#[unsafe(no_mangle)]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    glLightModelf(pname, param as f32);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    if let Some(v) = unsafe { slice(params, light_model_count(pname)) } {
        light_model_call(pname, v);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    if let Some(v) = unsafe { slice(params, light_model_count(pname)) } {
        light_model_call(pname, &ints_to_floats(pname, v));
    }
}

fn material_call(face: GLenum, pname: GLenum, params: &[f32], scalar: bool) {
    with_current((), |c| {
        let Some(f) = enum_or_error::<Face>(c, face) else {
            return;
        };
        let Some(p) = enum_or_error::<MaterialParam>(c, pname) else {
            return;
        };
        if scalar && p != MaterialParam::Shininess {
            return c.record_error(GlError::InvalidEnum);
        }
        c.material(f, p, params);
    });
}

fn material_count(pname: GLenum) -> usize {
    MaterialParam::try_from(pname).map_or(1, |p| p.count())
}

#[unsafe(no_mangle)]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    material_call(face, pname, &[param], true);
}

#[unsafe(no_mangle)]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    material_call(face, pname, &[param as f32], true);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    if let Some(v) = unsafe { slice(params, material_count(pname)) } {
        material_call(face, pname, v, false);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    if let Some(v) = unsafe { slice(params, material_count(pname)) } {
        material_call(face, pname, &ints_to_floats(pname, v), false);
    }
}

fn write_out<T: Copy>(out: *mut T, values: &[T]) {
    if out.is_null() {
        return;
    }
    // SAFETY: GL requires room for every value of the query at `out`.
    unsafe { std::ptr::copy_nonoverlapping(values.as_ptr(), out, values.len()) };
}

fn float_to_int_color(f: f32) -> GLint {
    // Mesa's FLOAT_TO_INT for colour-like values.
    (f as f64 * 2147483647.0).clamp(i32::MIN as f64, i32::MAX as f64) as GLint
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    with_current((), |c| {
        let Some(i) = light_index(c, light) else {
            return;
        };
        let Some(p) = enum_or_error_now::<LightParam>(c, pname) else {
            return;
        };
        if let Some(v) = c.get_light(i, p) {
            write_out(params, &v);
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    with_current((), |c| {
        let Some(i) = light_index(c, light) else {
            return;
        };
        let Some(p) = enum_or_error_now::<LightParam>(c, pname) else {
            return;
        };
        if let Some(v) = c.get_light(i, p) {
            let ints: Vec<GLint> = v
                .iter()
                .map(|&f| if is_color_param(pname) { float_to_int_color(f) } else { f.round() as GLint })
                .collect();
            write_out(params, &ints);
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    with_current((), |c| {
        let Some(f) = enum_or_error_now::<Face>(c, face) else {
            return;
        };
        let Some(p) = enum_or_error_now::<MaterialParam>(c, pname) else {
            return;
        };
        if let Some(v) = c.get_material(f, p) {
            write_out(params, &v);
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    with_current((), |c| {
        let Some(f) = enum_or_error_now::<Face>(c, face) else {
            return;
        };
        let Some(p) = enum_or_error_now::<MaterialParam>(c, pname) else {
            return;
        };
        if let Some(v) = c.get_material(f, p) {
            let ints: Vec<GLint> = v
                .iter()
                .map(|&x| if is_color_param(pname) { float_to_int_color(x) } else { x.round() as GLint })
                .collect();
            write_out(params, &ints);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    with_current((), |c| {
        let Some(f) = enum_or_error::<Face>(c, face) else {
            return;
        };
        let Some(m) = enum_or_error::<ColorMaterialParam>(c, mode) else {
            return;
        };
        c.color_material(f, m);
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glShadeModel(mode: GLenum) {
    with_current((), |c| {
        if let Some(m) = enum_or_error::<ShadeModel>(c, mode) {
            c.shade_model(m);
        }
    });
}

// ------------------------------------------------- rasterization, fragments

#[unsafe(no_mangle)]
pub extern "C" fn glEnable(cap: GLenum) {
    with_current((), |c| {
        // Mesa's compatibility contexts take the client arrays here too.
        if let Ok(a) = ClientArray::try_from(cap) {
            return c.set_client_state(a, true);
        }
        if let Some(cap) = enum_or_error::<Capability>(c, cap) {
            c.enable(cap);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glDisable(cap: GLenum) {
    with_current((), |c| {
        if let Ok(a) = ClientArray::try_from(cap) {
            return c.set_client_state(a, false);
        }
        if let Some(cap) = enum_or_error::<Capability>(c, cap) {
            c.disable(cap);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    with_current(0, |c| {
        if !c.outside_begin_end() {
            return 0;
        }
        if let Ok(a) = ClientArray::try_from(cap) {
            return c.is_array_enabled(a) as GLboolean;
        }
        match enum_or_error_now::<Capability>(c, cap) {
            Some(cap) => c.is_enabled(cap) as GLboolean,
            None => 0,
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glClear(mask: GLbitfield) {
    with_current((), |c| c.clear(mask));
}

#[unsafe(no_mangle)]
pub extern "C" fn glClearColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    with_current((), |c| c.clear_color(r, g, b, a));
}

#[unsafe(no_mangle)]
pub extern "C" fn glClearDepth(d: GLclampd) {
    with_current((), |c| c.clear_depth(d));
}

#[unsafe(no_mangle)]
pub extern "C" fn glClearStencil(s: GLint) {
    with_current((), |c| c.clear_stencil(s));
}

#[unsafe(no_mangle)]
pub extern "C" fn glDepthFunc(func: GLenum) {
    with_current((), |c| {
        if let Some(f) = enum_or_error::<CompareFunc>(c, func) {
            c.depth_func(f);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    with_current((), |c| c.depth_mask(flag != 0));
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorMask(r: GLboolean, g: GLboolean, b: GLboolean, a: GLboolean) {
    with_current((), |c| c.color_mask(r != 0, g != 0, b != 0, a != 0));
}

#[unsafe(no_mangle)]
pub extern "C" fn glCullFace(mode: GLenum) {
    with_current((), |c| {
        if let Some(f) = enum_or_error::<Face>(c, mode) {
            c.cull_face(f);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glFrontFace(mode: GLenum) {
    with_current((), |c| {
        if let Some(f) = enum_or_error::<FrontFace>(c, mode) {
            c.front_face(f);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    with_current((), |c| {
        let Some(f) = enum_or_error::<Face>(c, face) else {
            return;
        };
        let Some(m) = enum_or_error::<PolygonMode>(c, mode) else {
            return;
        };
        c.polygon_mode(f, m);
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointSize(size: GLfloat) {
    with_current((), |c| c.point_size(size));
}

#[unsafe(no_mangle)]
pub extern "C" fn glLineWidth(width: GLfloat) {
    with_current((), |c| c.line_width(width));
}

#[unsafe(no_mangle)]
pub extern "C" fn glScissor(x: GLint, y: GLint, w: GLsizei, h: GLsizei) {
    with_current((), |c| c.scissor(x, y, w, h));
}

#[unsafe(no_mangle)]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    with_current((), |c| {
        let Some(t) = enum_or_error::<HintTarget>(c, target) else {
            return;
        };
        let Some(m) = enum_or_error::<HintMode>(c, mode) else {
            return;
        };
        c.hint(t, m);
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glFlush() {
    with_current((), |c| c.finish());
    super::osmesa::after_flush();
    super::glut::after_flush();
    crate::glx::after_flush();
}

#[unsafe(no_mangle)]
pub extern "C" fn glFinish() {
    glFlush();
}

// ------------------------------------------------------------------ queries

#[unsafe(no_mangle)]
pub extern "C" fn glGetError() -> GLenum {
    with_current(GL_NO_ERROR, |c| c.get_error())
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    with_current(std::ptr::null(), |c| {
        if !c.outside_begin_end() {
            return std::ptr::null();
        }
        match enum_or_error_now::<StringName>(c, name) {
            Some(n) => c.get_string(n).as_ptr(),
            None => std::ptr::null(),
        }
    })
}

/// Queries whose floats convert to integers as colours do (GL 1.3 §6.1.2).
fn is_normalized_query(pname: GLenum) -> bool {
    matches!(
        pname,
        GL_FOG_COLOR
            | GL_CURRENT_RASTER_COLOR
            | GL_CURRENT_COLOR
            | GL_CURRENT_SECONDARY_COLOR
            | GL_COLOR_CLEAR_VALUE
            | GL_LIGHT_MODEL_AMBIENT
            | GL_DEPTH_RANGE
            | GL_DEPTH_CLEAR_VALUE
            | GL_CURRENT_NORMAL
    )
}

fn get_values(pname: GLenum) -> Option<Vec<f64>> {
    with_current(None, |c| {
        if c.in_begin() {
            c.record_error(GlError::InvalidOperation);
            None
        } else {
            c.get(pname)
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    if let Some(v) = get_values(pname) {
        write_out(params, &v.iter().map(|&x| (x != 0.0) as GLboolean).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    if let Some(v) = get_values(pname) {
        let normalized = is_normalized_query(pname);
        let ints: Vec<GLint> = v
            .iter()
            .map(|&x| {
                if normalized {
                    float_to_int_color(x as f32)
                } else {
                    x.round().clamp(i32::MIN as f64, i32::MAX as f64) as GLint
                }
            })
            .collect();
        write_out(params, &ints);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = get_values(pname) {
        write_out(params, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    if let Some(v) = get_values(pname) {
        write_out(params, &v);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    with_current((), |c| {
        if let Some(p) = enum_or_error_now::<PixelStoreParam>(c, pname) {
            c.pixel_store(p, param);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    glPixelStorei(pname, param.round() as GLint);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    w: GLsizei,
    h: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *mut c_void,
) {
    with_current((), |c| {
        let Some(len) = c.read_pixels_size(w, h, format, ty) else {
            return c.read_pixels(x, y, w, h, format, ty, &mut []);
        };
        let dest = if w < 0 || h < 0 { None } else { super::pack_destination(c, pixels, len) };
        let Some(dest) = dest else {
            // Nothing to write to: the errors only (a negative size stays negative).
            return c.read_pixels(x, y, w.min(0), h.min(0), format, ty, &mut []);
        };
        // SAFETY: GL requires `pixels` to hold the image under the pack state
        // (or it lies inside the pack buffer, checked above).
        let out = unsafe { std::slice::from_raw_parts_mut(dest, len) };
        c.read_pixels(x, y, w, h, format, ty, out);
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    with_current((), |c| c.push_attrib(mask));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPopAttrib() {
    with_current((), |c| c.pop_attrib());
}

#[unsafe(no_mangle)]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    with_current((), |c| c.push_client_attrib(mask));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPopClientAttrib() {
    with_current((), |c| c.pop_client_attrib());
}

// ------------------------------------------------------------ display lists

#[unsafe(no_mangle)]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    with_current((), |c| {
        if let Some(m) = enum_or_error_now::<ListMode>(c, mode) {
            c.new_list(list, m);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glEndList() {
    with_current((), |c| c.end_list());
}

#[unsafe(no_mangle)]
pub extern "C" fn glCallList(list: GLuint) {
    with_current((), |c| c.call_list(list));
}

/// The list names of `glCallLists(n, ty, lists)` (before the list base is
/// added), decoded as Mesa does.
///
/// # Safety
/// `lists` must hold `n` names of type `ty`, one of `GL_BYTE` … `GL_4_BYTES`.
unsafe fn list_names(n: usize, ty: GLenum, lists: *const c_void) -> Vec<u32> {
    let size = match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        _ => 4,
    };
    // SAFETY: the caller promises `n` names of type `ty`.
    let raw = unsafe { std::slice::from_raw_parts(lists.cast::<u8>(), n * size) };
    raw.chunks_exact(size)
        .map(|at| match ty {
            GL_BYTE => at[0] as i8 as i32 as u32,
            GL_UNSIGNED_BYTE => at[0] as u32,
            GL_SHORT => i16::from_ne_bytes([at[0], at[1]]) as i32 as u32,
            GL_UNSIGNED_SHORT => u16::from_ne_bytes([at[0], at[1]]) as u32,
            GL_INT | GL_UNSIGNED_INT => u32::from_ne_bytes([at[0], at[1], at[2], at[3]]),
            GL_FLOAT => f32::from_ne_bytes([at[0], at[1], at[2], at[3]]) as i32 as u32,
            // GL_2_BYTES, GL_3_BYTES, GL_4_BYTES: most significant byte first.
            _ => at.iter().fold(0u32, |acc, &b| (acc << 8) | b as u32),
        })
        .collect()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glCallLists(n: GLsizei, ty: GLenum, lists: *const c_void) {
    with_current((), |c| {
        if !(GL_BYTE..=GL_4_BYTES).contains(&ty) {
            return c.record_error(GlError::InvalidEnum);
        }
        if n < 0 {
            return invalid_value(c);
        }
        if n == 0 || lists.is_null() {
            return;
        }
        // SAFETY: GL requires `lists` to hold `n` names of type `ty`.
        let names = unsafe { list_names(n as usize, ty, lists) };
        c.call_lists(&names);
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    with_current(0, |c| c.gen_lists(range))
}

#[unsafe(no_mangle)]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    with_current((), |c| c.delete_lists(list, range));
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    with_current(0, |c| c.is_list(list) as GLboolean)
}

#[unsafe(no_mangle)]
pub extern "C" fn glListBase(base: GLuint) {
    with_current((), |c| c.list_base(base));
}

// ---------------------------------------------------------- colour buffers

#[unsafe(no_mangle)]
pub extern "C" fn glDrawBuffer(mode: GLenum) {
    with_current((), |c| {
        if let Some(b) = enum_or_error::<ColorBuffer>(c, mode) {
            c.draw_buffer(b);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glReadBuffer(mode: GLenum) {
    with_current((), |c| {
        if let Some(b) = enum_or_error::<ColorBuffer>(c, mode) {
            c.read_buffer(b);
        }
    });
}

// ------------------------------------------------------- fragment operations

#[unsafe(no_mangle)]
pub extern "C" fn glAlphaFunc(func: GLenum, reference: GLclampf) {
    with_current((), |c| {
        if let Some(f) = enum_or_error::<CompareFunc>(c, func) {
            c.alpha_func(f, reference);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    with_current((), |c| {
        if let (Some(s), Some(d)) = (enum_or_error::<BlendFactor>(c, sfactor), enum_or_error::<BlendFactor>(c, dfactor))
        {
            c.blend_func(s, d);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendFuncSeparate(src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) {
    with_current((), |c| {
        let mut factors = [BlendFactor::Zero; 4];
        for (f, e) in factors.iter_mut().zip([src_rgb, dst_rgb, src_alpha, dst_alpha]) {
            match enum_or_error::<BlendFactor>(c, e) {
                Some(v) => *f = v,
                None => return,
            }
        }
        c.blend_func_separate(factors);
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendFuncSeparateEXT(src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) {
    glBlendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha)
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquationSeparate(mode_rgb: GLenum, mode_alpha: GLenum) {
    with_current((), |c| {
        if let (Some(rgb), Some(alpha)) =
            (enum_or_error::<BlendEquation>(c, mode_rgb), enum_or_error::<BlendEquation>(c, mode_alpha))
        {
            c.blend_equation_separate(rgb, alpha);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquationSeparateEXT(mode_rgb: GLenum, mode_alpha: GLenum) {
    glBlendEquationSeparate(mode_rgb, mode_alpha)
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    with_current((), |c| {
        if let Some(m) = enum_or_error::<BlendEquation>(c, mode) {
            c.blend_equation_separate(m, m);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquationEXT(mode: GLenum) {
    glBlendEquation(mode)
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    with_current((), |c| c.blend_color([red, green, blue, alpha]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glBlendColorEXT(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    glBlendColor(red, green, blue, alpha)
}

#[unsafe(no_mangle)]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    with_current((), |c| {
        if let Some(op) = enum_or_error::<LogicOp>(c, opcode) {
            c.logic_op(op);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glStencilFunc(func: GLenum, reference: GLint, mask: GLuint) {
    with_current((), |c| {
        if let Some(f) = enum_or_error::<CompareFunc>(c, func) {
            c.stencil_func(f, reference, mask);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    with_current((), |c| {
        let ops = [fail, zfail, zpass].map(StencilAction::try_from);
        match ops {
            [Ok(f), Ok(zf), Ok(zp)] => c.stencil_op(f, zf, zp),
            _ => c.command_error(GlError::InvalidEnum),
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glStencilMask(mask: GLuint) {
    with_current((), |c| c.stencil_mask(mask));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    with_current((), |c| c.polygon_offset(factor, units));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    with_current((), |c| {
        let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        // SAFETY: GL requires four doubles.
        if let Some(e) = unsafe { slice(equation, 4) } {
            c.clip_plane(i, [e[0], e[1], e[2], e[3]]);
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    with_current((), |c| {
        let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if let Some(v) = c.get_clip_plane(i) {
            write_out(equation, &v);
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
) {
    // GL 1.2: the range is a promise about the indices, not a filter; Mesa
    // checks it is ordered and draws as glDrawElements does.
    if end < start {
        return with_current((), invalid_value);
    }
    unsafe { glDrawElements(mode, count, ty, indices) }
}

// ---------------------------------------------------------------- fog

#[unsafe(no_mangle)]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    with_current((), |c| {
        if pname == GL_FOG_COLOR {
            return c.command_error(GlError::InvalidEnum);
        }
        c.fog(pname, &[param])
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    glFogf(pname, param as f32);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    let n = if pname == GL_FOG_COLOR { 4 } else { 1 };
    // SAFETY: the application passes the parameter's values.
    if let Some(v) = unsafe { slice(params, n) } {
        with_current((), |c| c.fog(pname, v));
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    let n = if pname == GL_FOG_COLOR { 4 } else { 1 };
    // SAFETY: the application passes the parameter's values.
    if let Some(v) = unsafe { slice(params, n) } {
        // Colours are normalized integers (Mesa's INT_TO_FLOAT), the rest plain.
        let f: Vec<f32> = if pname == GL_FOG_COLOR {
            v.iter().map(|&x| ((2.0 * x as f64 + 1.0) / 4294967295.0) as f32).collect()
        } else {
            v.iter().map(|&x| x as f32).collect()
        };
        with_current((), |c| c.fog(pname, &f));
    }
}

// ---------------------------------------------------------------- selection

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    // The address is kept as a number; glRenderMode writes the records there.
    with_current((), |c| c.select_buffer(size, buffer as usize));
}

#[unsafe(no_mangle)]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    with_current(0, |c| {
        let r = c.set_render_mode(mode);
        if let Some((addr, records)) = r.records
            && addr != 0
        {
            // SAFETY: the application gave glSelectBuffer room for the
            // buffer's size, and `records` never holds more than that.
            unsafe { std::ptr::copy_nonoverlapping(records.as_ptr(), addr as *mut GLuint, records.len()) };
        }
        if let Some((addr, values)) = r.feedback
            && addr != 0
        {
            // SAFETY: as above, for glFeedbackBuffer's buffer.
            unsafe { std::ptr::copy_nonoverlapping(values.as_ptr(), addr as *mut GLfloat, values.len()) };
        }
        r.value
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glInitNames() {
    with_current((), |c| c.init_names());
}

#[unsafe(no_mangle)]
pub extern "C" fn glPushName(name: GLuint) {
    with_current((), |c| c.push_name(name));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPopName() {
    with_current((), |c| c.pop_name());
}

#[unsafe(no_mangle)]
pub extern "C" fn glLoadName(name: GLuint) {
    with_current((), |c| c.load_name(name));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFeedbackBuffer(size: GLsizei, ty: GLenum, buffer: *mut GLfloat) {
    // The address is kept as a number; glRenderMode writes the values there.
    with_current((), |c| c.feedback_buffer(size, ty, buffer as usize));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPassThrough(token: GLfloat) {
    with_current((), |c| c.pass_through(token));
}

// ------------------------------------------------ GL_EXT_vertex_array names

/// The EXT names' `count` (elements the application promises not to change)
/// must not be negative; otherwise it changes nothing.
fn ext_count_ok(count: GLsizei) -> bool {
    if count < 0 {
        with_current((), |c| c.record_error(GlError::InvalidValue));
        return false;
    }
    true
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertexPointerEXT(size: GLint, ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    if ext_count_ok(count) {
        glVertexPointer(size, ty, stride, ptr)
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glNormalPointerEXT(ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    if ext_count_ok(count) {
        glNormalPointer(ty, stride, ptr)
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorPointerEXT(size: GLint, ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    if ext_count_ok(count) {
        glColorPointer(size, ty, stride, ptr)
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexCoordPointerEXT(size: GLint, ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    if ext_count_ok(count) {
        glTexCoordPointer(size, ty, stride, ptr)
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlagPointerEXT(stride: GLsizei, count: GLsizei, ptr: *const GLboolean) {
    if ext_count_ok(count) {
        glEdgeFlagPointer(stride, ptr.cast())
    }
}

/// `glIndexPointer`: kept and queryable, never read (colour indices do
/// nothing in RGBA mode, gerel's only mode).
#[unsafe(no_mangle)]
pub extern "C" fn glIndexPointer(ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    set_pointer(ClientArray::Index, 1, ty, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glIndexPointerEXT(ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    if ext_count_ok(count) {
        glIndexPointer(ty, stride, ptr)
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPointervEXT(pname: GLenum, params: *mut *mut c_void) {
    // SAFETY: forwarded from the caller.
    unsafe { super::buffers::glGetPointerv(pname, params) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glArrayElementEXT(i: GLint) {
    glArrayElement(i)
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawArraysEXT(mode: GLenum, first: GLint, count: GLsizei) {
    glDrawArrays(mode, first, count)
}

// ---------------------------------------------------------------- evaluators

/// The control points a `glMap1`/`glMap2` call reads: `count` values of
/// type `T` at `points` (none when the arguments will be refused anyway).
unsafe fn map_points<T: Copy + Into<f64>>(points: *const T, count: Option<usize>) -> Vec<f32> {
    match count {
        // SAFETY: the application passes the points its orders and strides describe.
        Some(n) => unsafe { slice(points, n) }.map_or(Vec::new(), |p| p.iter().map(|&v| v.into() as f32).collect()),
        None => Vec::new(),
    }
}

/// Values a curve map's points span: `(order − 1)·stride + dim`.
fn map1_count(target: GLenum, stride: GLint, order: GLint) -> Option<usize> {
    let (kind, 1) = crate::eval::target_kind(target)? else { return None };
    let dim = crate::eval::dims(kind);
    (order >= 1 && order as usize <= crate::eval::MAX_EVAL_ORDER && stride >= dim as i32)
        .then(|| (order as usize - 1) * stride as usize + dim)
}

/// Values a surface map's points span.
fn map2_count(target: GLenum, ustride: GLint, uorder: GLint, vstride: GLint, vorder: GLint) -> Option<usize> {
    let (kind, 2) = crate::eval::target_kind(target)? else { return None };
    let dim = crate::eval::dims(kind) as i32;
    let max = crate::eval::MAX_EVAL_ORDER as i32;
    let ok = (1..=max).contains(&uorder) && (1..=max).contains(&vorder) && ustride >= dim && vstride >= dim;
    ok.then(|| ((uorder - 1) * ustride + (vorder - 1) * vstride + dim) as usize)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    points: *const GLfloat,
) {
    // SAFETY: forwarded from the caller.
    let p = unsafe { map_points(points, map1_count(target, stride, order)) };
    with_current((), |c| c.map1(target, u1, u2, stride, order, &p));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    points: *const GLdouble,
) {
    // SAFETY: forwarded from the caller.
    let p = unsafe { map_points(points, map1_count(target, stride, order)) };
    with_current((), |c| c.map1(target, u1 as f32, u2 as f32, stride, order, &p));
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    points: *const GLfloat,
) {
    // SAFETY: forwarded from the caller.
    let p = unsafe { map_points(points, map2_count(target, ustride, uorder, vstride, vorder)) };
    with_current((), |c| c.map2(target, [u1, u2], ustride, uorder, [v1, v2], vstride, vorder, &p));
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    points: *const GLdouble,
) {
    // SAFETY: forwarded from the caller.
    let p = unsafe { map_points(points, map2_count(target, ustride, uorder, vstride, vorder)) };
    let (u, v) = ([u1 as f32, u2 as f32], [v1 as f32, v2 as f32]);
    with_current((), |c| c.map2(target, u, ustride, uorder, v, vstride, vorder, &p));
}

/// Write a `glGetMap` answer through `write`.
fn get_map(target: GLenum, query: GLenum, mut write: impl FnMut(usize, f64)) {
    if let Some(values) = with_current(None, |c| c.get_map(target, query)) {
        for (i, v) in values.into_iter().enumerate() {
            write(i, v);
        }
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    // SAFETY: the application passes room for the answer.
    get_map(target, query, |i, x| unsafe { v.add(i).write(x as f32) });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    // SAFETY: the application passes room for the answer.
    get_map(target, query, |i, x| unsafe { v.add(i).write(x) });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    // SAFETY: the application passes room for the answer.
    get_map(target, query, |i, x| unsafe { v.add(i).write(x.round() as GLint) });
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) {
    with_current((), |c| c.map_grid1(un, u1, u2));
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) {
    glMapGrid1f(un, u1 as f32, u2 as f32)
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2f(un: GLint, u1: GLfloat, u2: GLfloat, vn: GLint, v1: GLfloat, v2: GLfloat) {
    with_current((), |c| c.map_grid2(un, [u1, u2], vn, [v1, v2]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2d(un: GLint, u1: GLdouble, u2: GLdouble, vn: GLint, v1: GLdouble, v2: GLdouble) {
    glMapGrid2f(un, u1 as f32, u2 as f32, vn, v1 as f32, v2 as f32)
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1f(u: GLfloat) {
    with_current((), |c| c.eval_coord1(u));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1d(u: GLdouble) {
    glEvalCoord1f(u as f32)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord1fv(u: *const GLfloat) {
    // SAFETY: the application passes one value.
    if let Some(u) = unsafe { slice(u, 1) } {
        glEvalCoord1f(u[0])
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord1dv(u: *const GLdouble) {
    // SAFETY: the application passes one value.
    if let Some(u) = unsafe { slice(u, 1) } {
        glEvalCoord1f(u[0] as f32)
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) {
    with_current((), |c| c.eval_coord2(u, v));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) {
    glEvalCoord2f(u as f32, v as f32)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord2fv(u: *const GLfloat) {
    // SAFETY: the application passes two values.
    if let Some(u) = unsafe { slice(u, 2) } {
        glEvalCoord2f(u[0], u[1])
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord2dv(u: *const GLdouble) {
    // SAFETY: the application passes two values.
    if let Some(u) = unsafe { slice(u, 2) } {
        glEvalCoord2f(u[0] as f32, u[1] as f32)
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint1(i: GLint) {
    with_current((), |c| c.eval_point1(i));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    with_current((), |c| c.eval_point2(i, j));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    with_current((), |c| c.eval_mesh1(mode, i1, i2));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    with_current((), |c| c.eval_mesh2(mode, i1, i2, j1, j2));
}
