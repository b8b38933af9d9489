//! The OSMesa off-screen API: contexts that render into the caller's memory,
//! written back at `glFlush` / `glFinish` as Mesa does.
#![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]

use super::{current_ptr, set_current};
use crate::Context;
use crate::consts::*;
use std::cell::Cell;
use std::ffi::c_void;

use super::gl::{GLboolean, GLint, GLsizei};
use crate::consts::GLenum;

/// `OSMesaContext`, opaque to C (no `repr(C)`: cbindgen declares it incomplete).
#[allow(non_camel_case_types)]
pub struct osmesa_context {
    _private: [u8; 0],
}

/// A handle to an OSMesa context.
pub type OSMesaContext = *mut osmesa_context;

pub const OSMESA_COLOR_INDEX: u32 = 0x1900;
pub const OSMESA_RGBA: u32 = GL_RGBA;
pub const OSMESA_BGRA: u32 = 0x1;
pub const OSMESA_ARGB: u32 = 0x2;
pub const OSMESA_RGB: u32 = GL_RGB;
pub const OSMESA_BGR: u32 = 0x4;
pub const OSMESA_RGB_565: u32 = 0x5;
pub const OSMESA_ROW_LENGTH: i32 = 0x10;
pub const OSMESA_Y_UP: i32 = 0x11;
pub const OSMESA_WIDTH: i32 = 0x20;
pub const OSMESA_HEIGHT: i32 = 0x21;
pub const OSMESA_FORMAT: i32 = 0x22;
pub const OSMESA_TYPE: i32 = 0x23;
pub const OSMESA_MAX_WIDTH: i32 = 0x24;
pub const OSMESA_MAX_HEIGHT: i32 = 0x25;

/// An OSMesa context: a gerel context plus the caller's buffer.
pub struct OsMesaContext {
    ctx: Context,
    format: u32,
    buffer: *mut u8,
    width: usize,
    height: usize,
    row_length: usize,
    y_up: bool,
    ever_current: bool,
}

thread_local! {
    static CURRENT_OSMESA: Cell<*mut OsMesaContext> = const { Cell::new(std::ptr::null_mut()) };
}

fn bytes_per_pixel(format: u32) -> Option<usize> {
    match format {
        OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB => Some(4),
        OSMESA_RGB | OSMESA_BGR => Some(3),
        _ => None,
    }
}

impl OsMesaContext {
    /// Copy the framebuffer into the caller's buffer (Mesa does this at flush).
    fn write_back(&mut self) {
        let Some(bpp) = bytes_per_pixel(self.format) else {
            return;
        };
        if self.buffer.is_null() {
            return;
        }
        let fb = &self.ctx.framebuffer;
        let (w, h) = (self.width.min(fb.width()), self.height.min(fb.height()));
        for y in 0..h {
            // Buffer row r holds GL row r with Y_UP, else the top row first.
            let gl_row = if self.y_up { y } else { h - 1 - y };
            let src_row = fb.height() - 1 - gl_row;
            // SAFETY: the buffer holds `height` rows of `row_length` pixels (MakeCurrent's contract).
            let dst = unsafe { std::slice::from_raw_parts_mut(self.buffer.add(y * self.row_length * bpp), w * bpp) };
            for x in 0..w {
                let [r, g, b, a] = fb.color[fb.index(x, src_row)];
                let px: &[u8] = match self.format {
                    OSMESA_RGBA => &[r, g, b, a],
                    OSMESA_BGRA => &[b, g, r, a],
                    OSMESA_ARGB => &[a, r, g, b],
                    OSMESA_RGB => &[r, g, b],
                    _ => &[b, g, r],
                };
                dst[x * bpp..x * bpp + bpp].copy_from_slice(px);
            }
        }
    }
}

/// Write the current OSMesa context's pixels to its buffer (after `glFlush`/`glFinish`).
pub(crate) fn after_flush() {
    let p = CURRENT_OSMESA.with(|c| c.get());
    if !p.is_null() {
        // SAFETY: the current OSMesa pointer is live until destroyed (which clears it).
        unsafe { (*p).write_back() };
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    // gerel always has 24-bit depth and 8-bit stencil; contexts share nothing.
    let _ = (depth_bits, stencil_bits, accum_bits, sharelist);
    if bytes_per_pixel(format).is_none() {
        return std::ptr::null_mut();
    }
    let c = Box::new(OsMesaContext {
        ctx: Context::new(1, 1),
        format,
        buffer: std::ptr::null_mut(),
        width: 0,
        height: 0,
        row_length: 0,
        y_up: true,
        ever_current: false,
    });
    Box::into_raw(c).cast()
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    OSMesaCreateContextExt(format, 24, 8, 0, sharelist)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    if ctx.is_null() {
        return;
    }
    let p = ctx.cast::<OsMesaContext>();
    if CURRENT_OSMESA.with(|c| c.get()) == p {
        CURRENT_OSMESA.with(|c| c.set(std::ptr::null_mut()));
        set_current(std::ptr::null_mut());
    }
    // SAFETY: `ctx` came from OSMesaCreateContextExt and is destroyed once.
    drop(unsafe { Box::from_raw(p) });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    ty: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    if ctx.is_null()
        || buffer.is_null()
        || ty != GL_UNSIGNED_BYTE
        || width < 1
        || height < 1
        || width > 16384
        || height > 16384
    {
        return 0;
    }
    let p = ctx.cast::<OsMesaContext>();
    // SAFETY: `ctx` came from OSMesaCreateContextExt.
    let c = unsafe { &mut *p };
    let (w, h) = (width as usize, height as usize);
    if c.ctx.framebuffer.width() != w || c.ctx.framebuffer.height() != h {
        c.ctx.resize(w, h);
    }
    if !c.ever_current {
        // As Mesa: the first binding sets the viewport and scissor to the buffer.
        c.ctx = Context::new(w, h);
        c.ever_current = true;
    }
    c.buffer = buffer.cast();
    c.width = w;
    c.height = h;
    if c.row_length == 0 || c.row_length < w {
        c.row_length = w;
    }
    CURRENT_OSMESA.with(|cur| cur.set(p));
    set_current(&mut c.ctx);
    1
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    let _ = current_ptr();
    CURRENT_OSMESA.with(|c| c.get()).cast()
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    let p = CURRENT_OSMESA.with(|c| c.get());
    if p.is_null() {
        return;
    }
    // SAFETY: the current OSMesa context is live.
    let c = unsafe { &mut *p };
    match pname {
        OSMESA_ROW_LENGTH if value >= 0 => c.row_length = if value == 0 { c.width } else { value as usize },
        OSMESA_Y_UP => c.y_up = value != 0,
        _ => c.ctx.record_error(crate::state::error::GlError::InvalidEnum),
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    let p = CURRENT_OSMESA.with(|c| c.get());
    if p.is_null() || value.is_null() {
        return;
    }
    // SAFETY: the current OSMesa context is live; `value` points to one int.
    let c = unsafe { &*p };
    let v = match pname {
        OSMESA_WIDTH => c.width as i32,
        OSMESA_HEIGHT => c.height as i32,
        OSMESA_FORMAT => c.format as i32,
        OSMESA_TYPE => GL_UNSIGNED_BYTE as i32,
        OSMESA_ROW_LENGTH => c.row_length as i32,
        OSMESA_Y_UP => c.y_up as i32,
        OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => 16384,
        _ => return,
    };
    // SAFETY: see above.
    unsafe { *value = v };
}
