//! GL 1.4's vertex attributes and point parameters at the C ABI:
//! `glSecondaryColor*`, `glFogCoord*` and their arrays, `glPointParameter*`,
//! and `glMultiDrawArrays` / `glMultiDrawElements`, each also under the
//! names of the extensions it came from (`…EXT`, `…ARB`), which programs
//! look up with `glXGetProcAddress`.
#![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]

use super::gl::{glDrawArrays, glDrawElements, set_pointer};
use super::{enum_or_error, slice, with_current};
use crate::consts::*;
use crate::convert::*;
use crate::state::enums::{ClientArray, PrimitiveMode};
use crate::state::error::GlError;
use std::ffi::c_void;

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3b(r: GLbyte, g: GLbyte, b: GLbyte) {
    with_current((), |c| c.secondary_color(byte_to_float(r), byte_to_float(g), byte_to_float(b)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3bv(v: *const GLbyte) {
    // SAFETY: the application passes three values.
    if let Some(v) = unsafe { slice(v, 3) } {
        glSecondaryColor3b(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3bEXT(r: GLbyte, g: GLbyte, b: GLbyte) {
    glSecondaryColor3b(r, g, b);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3bvEXT(v: *const GLbyte) {
    unsafe { glSecondaryColor3bv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3s(r: GLshort, g: GLshort, b: GLshort) {
    with_current((), |c| c.secondary_color(short_to_float(r), short_to_float(g), short_to_float(b)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3sv(v: *const GLshort) {
    // SAFETY: the application passes three values.
    if let Some(v) = unsafe { slice(v, 3) } {
        glSecondaryColor3s(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3sEXT(r: GLshort, g: GLshort, b: GLshort) {
    glSecondaryColor3s(r, g, b);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3svEXT(v: *const GLshort) {
    unsafe { glSecondaryColor3sv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3i(r: GLint, g: GLint, b: GLint) {
    with_current((), |c| c.secondary_color(int_to_float(r), int_to_float(g), int_to_float(b)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3iv(v: *const GLint) {
    // SAFETY: the application passes three values.
    if let Some(v) = unsafe { slice(v, 3) } {
        glSecondaryColor3i(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3iEXT(r: GLint, g: GLint, b: GLint) {
    glSecondaryColor3i(r, g, b);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3ivEXT(v: *const GLint) {
    unsafe { glSecondaryColor3iv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3f(r: GLfloat, g: GLfloat, b: GLfloat) {
    with_current((), |c| c.secondary_color(r, g, b));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3fv(v: *const GLfloat) {
    // SAFETY: the application passes three values.
    if let Some(v) = unsafe { slice(v, 3) } {
        glSecondaryColor3f(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3fEXT(r: GLfloat, g: GLfloat, b: GLfloat) {
    glSecondaryColor3f(r, g, b);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3fvEXT(v: *const GLfloat) {
    unsafe { glSecondaryColor3fv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3d(r: GLdouble, g: GLdouble, b: GLdouble) {
    with_current((), |c| c.secondary_color(r as f32, g as f32, b as f32));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3dv(v: *const GLdouble) {
    // SAFETY: the application passes three values.
    if let Some(v) = unsafe { slice(v, 3) } {
        glSecondaryColor3d(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3dEXT(r: GLdouble, g: GLdouble, b: GLdouble) {
    glSecondaryColor3d(r, g, b);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3dvEXT(v: *const GLdouble) {
    unsafe { glSecondaryColor3dv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3ub(r: GLubyte, g: GLubyte, b: GLubyte) {
    with_current((), |c| c.secondary_color(ubyte_to_float(r), ubyte_to_float(g), ubyte_to_float(b)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3ubv(v: *const GLubyte) {
    // SAFETY: the application passes three values.
    if let Some(v) = unsafe { slice(v, 3) } {
        glSecondaryColor3ub(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3ubEXT(r: GLubyte, g: GLubyte, b: GLubyte) {
    glSecondaryColor3ub(r, g, b);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3ubvEXT(v: *const GLubyte) {
    unsafe { glSecondaryColor3ubv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3us(r: GLushort, g: GLushort, b: GLushort) {
    with_current((), |c| c.secondary_color(ushort_to_float(r), ushort_to_float(g), ushort_to_float(b)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3usv(v: *const GLushort) {
    // SAFETY: the application passes three values.
    if let Some(v) = unsafe { slice(v, 3) } {
        glSecondaryColor3us(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3usEXT(r: GLushort, g: GLushort, b: GLushort) {
    glSecondaryColor3us(r, g, b);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3usvEXT(v: *const GLushort) {
    unsafe { glSecondaryColor3usv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3ui(r: GLuint, g: GLuint, b: GLuint) {
    with_current((), |c| c.secondary_color(uint_to_float(r), uint_to_float(g), uint_to_float(b)));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3uiv(v: *const GLuint) {
    // SAFETY: the application passes three values.
    if let Some(v) = unsafe { slice(v, 3) } {
        glSecondaryColor3ui(v[0], v[1], v[2]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColor3uiEXT(r: GLuint, g: GLuint, b: GLuint) {
    glSecondaryColor3ui(r, g, b);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSecondaryColor3uivEXT(v: *const GLuint) {
    unsafe { glSecondaryColor3uiv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColorPointer(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    set_pointer(ClientArray::SecondaryColor, size, ty, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColorPointerEXT(size: GLint, ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    glSecondaryColorPointer(size, ty, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogCoordf(f: GLfloat) {
    with_current((), |c| c.fog_coord(f));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogCoordfv(v: *const GLfloat) {
    // SAFETY: the application passes one value.
    if let Some(v) = unsafe { slice(v, 1) } {
        glFogCoordf(v[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogCoordfEXT(f: GLfloat) {
    glFogCoordf(f);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogCoordfvEXT(v: *const GLfloat) {
    unsafe { glFogCoordfv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogCoordd(f: GLdouble) {
    with_current((), |c| c.fog_coord(f as f32));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogCoorddv(v: *const GLdouble) {
    // SAFETY: the application passes one value.
    if let Some(v) = unsafe { slice(v, 1) } {
        glFogCoordd(v[0]);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogCoorddEXT(f: GLdouble) {
    glFogCoordd(f);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogCoorddvEXT(v: *const GLdouble) {
    unsafe { glFogCoorddv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogCoordPointer(ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    set_pointer(ClientArray::FogCoord, 1, ty, stride, ptr);
}

#[unsafe(no_mangle)]
pub extern "C" fn glFogCoordPointerEXT(ty: GLenum, stride: GLsizei, ptr: *const c_void) {
    glFogCoordPointer(ty, stride, ptr);
}

/// Values `glPointParameter*v` reads for `pname`.
fn point_param_count(pname: GLenum) -> usize {
    if pname == GL_POINT_DISTANCE_ATTENUATION { 3 } else { 1 }
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    with_current((), |c| c.point_parameter(pname, &[param, 0.0, 0.0]));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: the application passes the parameter's values.
    if let Some(v) = unsafe { slice(params, point_param_count(pname)) } {
        with_current((), |c| c.point_parameter(pname, v));
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    glPointParameterf(pname, param as f32);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    // SAFETY: the application passes the parameter's values.
    if let Some(v) = unsafe { slice(params, point_param_count(pname)) } {
        let v: Vec<f32> = v.iter().map(|&x| x as f32).collect();
        with_current((), |c| c.point_parameter(pname, &v));
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameterfARB(pname: GLenum, param: GLfloat) {
    glPointParameterf(pname, param);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameterfvARB(pname: GLenum, params: *const GLfloat) {
    unsafe { glPointParameterfv(pname, params) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameterfEXT(pname: GLenum, param: GLfloat) {
    glPointParameterf(pname, param);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameterfvEXT(pname: GLenum, params: *const GLfloat) {
    unsafe { glPointParameterfv(pname, params) }
}

/// What `glMultiDraw*` checks before drawing anything (Mesa's
/// `_mesa_validate_MultiDraw*`): the mode, then a negative draw count or
/// any negative element count is `GL_INVALID_VALUE`. The counts, when
/// there are draws and the pointer is not null.
///
/// # Safety
/// `count` is null or points to `draws` counts.
unsafe fn multi_draw_counts<'a>(mode: GLenum, count: *const GLsizei, draws: GLsizei) -> Option<&'a [GLsizei]> {
    let ok = with_current(false, |c| {
        if enum_or_error::<PrimitiveMode>(c, mode).is_none() {
            return false;
        }
        if draws < 0 {
            c.command_error(GlError::InvalidValue);
            return false;
        }
        true
    });
    // SAFETY: forwarded from the caller.
    let counts = unsafe { slice(count, draws.max(0) as usize) }?;
    if !ok {
        return None;
    }
    if counts.iter().any(|&n| n < 0) {
        with_current((), |c| c.command_error(GlError::InvalidValue));
        return None;
    }
    Some(counts)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawArrays(mode: GLenum, first: *const GLint, count: *const GLsizei, draws: GLsizei) {
    // SAFETY: the application passes `draws` firsts and counts.
    let Some(counts) = (unsafe { multi_draw_counts(mode, count, draws) }) else { return };
    let Some(firsts) = (unsafe { slice(first, counts.len()) }) else { return };
    for (&f, &n) in firsts.iter().zip(counts) {
        glDrawArrays(mode, f, n);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawArraysEXT(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    draws: GLsizei,
) {
    unsafe { glMultiDrawArrays(mode, first, count, draws) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    ty: GLenum,
    indices: *const *const c_void,
    draws: GLsizei,
) {
    // SAFETY: the application passes `draws` counts and index pointers.
    let Some(counts) = (unsafe { multi_draw_counts(mode, count, draws) }) else { return };
    let Some(lists) = (unsafe { slice(indices, counts.len()) }) else { return };
    for (&ix, &n) in lists.iter().zip(counts) {
        // SAFETY: each pointer holds its count of indices (or is an offset
        // into the bound element array buffer).
        unsafe { glDrawElements(mode, n, ty, ix) };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawElementsEXT(
    mode: GLenum,
    count: *const GLsizei,
    ty: GLenum,
    indices: *const *const c_void,
    draws: GLsizei,
) {
    unsafe { glMultiDrawElements(mode, count, ty, indices, draws) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glLockArraysEXT(first: GLint, count: GLsizei) {
    with_current((), |c| c.lock_arrays(first, count));
}

#[unsafe(no_mangle)]
pub extern "C" fn glUnlockArraysEXT() {
    with_current((), |c| c.unlock_arrays());
}

#[unsafe(no_mangle)]
pub extern "C" fn glPolygonOffsetEXT(factor: GLfloat, bias: GLfloat) {
    with_current((), |c| c.polygon_offset_ext(factor, bias));
}
