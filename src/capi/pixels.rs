//! Raster position and pixel-rectangle entry points (`glRasterPos*`,
//! `glWindowPos*`, `glBitmap`, `glDrawPixels`, `glCopyPixels`, `glPixelZoom`,
//! `glPixelTransfer*`, `glPixelMap*`, `glGetPixelMap*`).
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments, missing_docs)]
// The typed variants are written out one per GL type (cbindgen sees no macro
// output), so the `f32` ones convert to `f32` like the others.
#![allow(clippy::unnecessary_cast)]

use super::{slice, with_current};
use crate::consts::*;
use crate::state::pixel::MAX_PIXEL_MAP_TABLE;
use std::ffi::c_void;

/// `glRasterPos`: the given coordinates, the others (0, 0, 0, 1).
fn raster_pos(given: &[f32]) {
    let mut p = [0.0f32, 0.0, 0.0, 1.0];
    p[..given.len()].copy_from_slice(given);
    with_current((), |c| c.raster_pos(p));
}

/// `glWindowPos`: the given coordinates, z 0 when not given.
fn window_pos(given: &[f32]) {
    let mut p = [0.0f32; 3];
    p[..given.len()].copy_from_slice(given);
    with_current((), |c| c.window_pos(p[0], p[1], p[2]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2s(x: GLshort, y: GLshort) {
    raster_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2sv(v: *const GLshort) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2i(x: GLint, y: GLint) {
    raster_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2iv(v: *const GLint) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2f(x: GLfloat, y: GLfloat) {
    raster_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2fv(v: *const GLfloat) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2d(x: GLdouble, y: GLdouble) {
    raster_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2dv(v: *const GLdouble) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) {
    raster_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3sv(v: *const GLshort) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3i(x: GLint, y: GLint, z: GLint) {
    raster_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3iv(v: *const GLint) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    raster_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3fv(v: *const GLfloat) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    raster_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3dv(v: *const GLdouble) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    raster_pos(&[x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4sv(v: *const GLshort) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    raster_pos(&[x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4iv(v: *const GLint) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    raster_pos(&[x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4fv(v: *const GLfloat) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    raster_pos(&[x as f32, y as f32, z as f32, w as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4dv(v: *const GLdouble) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        raster_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2s(x: GLshort, y: GLshort) {
    window_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2sv(v: *const GLshort) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2sARB(x: GLshort, y: GLshort) {
    window_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2svARB(v: *const GLshort) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2i(x: GLint, y: GLint) {
    window_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2iv(v: *const GLint) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2iARB(x: GLint, y: GLint) {
    window_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2ivARB(v: *const GLint) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2f(x: GLfloat, y: GLfloat) {
    window_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2fv(v: *const GLfloat) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2fARB(x: GLfloat, y: GLfloat) {
    window_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2fvARB(v: *const GLfloat) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2d(x: GLdouble, y: GLdouble) {
    window_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2dv(v: *const GLdouble) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2dARB(x: GLdouble, y: GLdouble) {
    window_pos(&[x as f32, y as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2dvARB(v: *const GLdouble) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3s(x: GLshort, y: GLshort, z: GLshort) {
    window_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3sv(v: *const GLshort) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3sARB(x: GLshort, y: GLshort, z: GLshort) {
    window_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3svARB(v: *const GLshort) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3i(x: GLint, y: GLint, z: GLint) {
    window_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3iv(v: *const GLint) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3iARB(x: GLint, y: GLint, z: GLint) {
    window_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3ivARB(v: *const GLint) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    window_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3fv(v: *const GLfloat) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3fARB(x: GLfloat, y: GLfloat, z: GLfloat) {
    window_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3fvARB(v: *const GLfloat) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    window_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3dv(v: *const GLdouble) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3dARB(x: GLdouble, y: GLdouble, z: GLdouble) {
    window_pos(&[x as f32, y as f32, z as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3dvARB(v: *const GLdouble) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        window_pos(&v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    with_current((), |c| {
        let n = c.pixel_rect_bytes(width, height, GL_COLOR_INDEX, GL_BITMAP).unwrap_or(0);
        // SAFETY: GL requires the bitmap the unpack state describes at `bitmap`.
        let Ok(data) = (unsafe { super::unpack_image(c, bitmap.cast(), n) }) else { return };
        c.bitmap(width, height, xorig, yorig, xmove, ymove, data.unwrap_or(&[]));
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawPixels(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    with_current((), |c| {
        let n = c.pixel_rect_bytes(width, height, format, ty).unwrap_or(0);
        // SAFETY: GL requires the rectangle the unpack state describes at `pixels`.
        let data = unsafe { super::unpack_bytes(c, pixels, n) }.unwrap_or(&[]);
        c.draw_pixels(width, height, format, ty, data);
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, ty: GLenum) {
    with_current((), |c| c.copy_pixels(x, y, width, height, ty));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    with_current((), |c| c.pixel_zoom(xfactor, yfactor));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelTransferf(pname: GLenum, param: GLfloat) {
    with_current((), |c| c.pixel_transfer(pname, param));
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelTransferi(pname: GLenum, param: GLint) {
    with_current((), |c| c.pixel_transfer(pname, param as f32));
}

/// Whether a map holds colour values (normalized from integers) rather than indices.
fn is_color_map(map: GLenum) -> bool {
    (GL_PIXEL_MAP_I_TO_R..=GL_PIXEL_MAP_A_TO_A).contains(&map)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    with_current((), |c| {
        // SAFETY: the application passes `mapsize` values when the size is legal.
        let v = unsafe { slice(values, legal_map_size(mapsize)) }.unwrap_or(&[]);
        c.pixel_map(map, v);
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    with_current((), |c| {
        // SAFETY: the application passes `mapsize` values when the size is legal.
        let v = unsafe { slice(values, legal_map_size(mapsize)) }.unwrap_or(&[]);
        let f: Vec<f32> =
            v.iter().map(|&x| if is_color_map(map) { (x as f64 / u32::MAX as f64) as f32 } else { x as f32 }).collect();
        c.pixel_map(map, &f);
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    with_current((), |c| {
        // SAFETY: the application passes `mapsize` values when the size is legal.
        let v = unsafe { slice(values, legal_map_size(mapsize)) }.unwrap_or(&[]);
        let f: Vec<f32> = v.iter().map(|&x| if is_color_map(map) { x as f32 / 65535.0 } else { x as f32 }).collect();
        c.pixel_map(map, &f);
    });
}

/// How many of a `glPixelMap*` call's values to read: `mapsize` when it is
/// a legal size, else none (the call then raises `GL_INVALID_VALUE`). An
/// illegal size says nothing of the array's length, so nothing is read: a
/// size of 1000 over a 16-value array had read past its end.
fn legal_map_size(mapsize: GLsizei) -> usize {
    if (1..=MAX_PIXEL_MAP_TABLE as GLsizei).contains(&mapsize) { mapsize as usize } else { 0 }
}

fn write_out<T: Copy>(out: *mut T, values: &[T]) {
    if out.is_null() {
        return;
    }
    // SAFETY: GL requires room for the whole map at `out`.
    unsafe { std::ptr::copy_nonoverlapping(values.as_ptr(), out, values.len()) };
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    if let Some(v) = with_current(None, |c| c.get_pixel_map(map)) {
        write_out(values, &v);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    if let Some(v) = with_current(None, |c| c.get_pixel_map(map)) {
        let u: Vec<GLuint> =
            v.iter().map(|&x| if is_color_map(map) { (x as f64 * u32::MAX as f64) as u32 } else { x as u32 }).collect();
        write_out(values, &u);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    if let Some(v) = with_current(None, |c| c.get_pixel_map(map)) {
        let u: Vec<GLushort> =
            v.iter().map(|&x| if is_color_map(map) { (x * 65535.0).round() as u16 } else { x as u16 }).collect();
        write_out(values, &u);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    with_current((), |c| {
        let n = c.pixel_rect_bytes(32, 32, GL_COLOR_INDEX, GL_BITMAP).unwrap_or(0);
        // SAFETY: GL requires the 32×32 bitmap the unpack state describes at `mask`.
        if let Ok(Some(data)) = unsafe { super::unpack_image(c, mask.cast(), n) } {
            c.polygon_stipple(data);
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    with_current((), |c| {
        let Some(bytes) = c.get_polygon_stipple() else { return };
        let Some(out) = super::pack_destination(c, mask.cast(), bytes.len()) else { return };
        // SAFETY: GL requires room for the packed pattern at `mask`.
        unsafe { std::ptr::copy_nonoverlapping(bytes.as_ptr(), out, bytes.len()) };
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    with_current((), |c| c.line_stipple(factor, pattern));
}
