//! The OSMesa off-screen API: contexts that render into the caller's memory,
//! written back at `glFlush` / `glFinish` as Mesa does.
#![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]

use super::{current_ptr, set_current};
use crate::Context;
use crate::consts::*;
use crate::guard::guard;
use std::cell::Cell;
use std::ffi::{c_char, c_uint, c_void};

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
pub const OSMESA_DEPTH_BITS: i32 = 0x30;
pub const OSMESA_STENCIL_BITS: i32 = 0x31;
pub const OSMESA_ACCUM_BITS: i32 = 0x32;
pub const OSMESA_PROFILE: i32 = 0x33;
pub const OSMESA_CORE_PROFILE: i32 = 0x34;
pub const OSMESA_COMPAT_PROFILE: i32 = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: i32 = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: i32 = 0x37;

/// How the depth and stencil buffers are laid out, as Mesa's gallium OSMesa
/// picks them from the bits asked for (`OSMesaGetDepthBuffer` hands them out
/// in this layout).
#[derive(Clone, Copy, Debug, PartialEq)]
enum DepthStencil {
    None,
    /// `PIPE_FORMAT_Z24_UNORM_S8_UINT`: depth in bits 0–23, stencil in 24–31.
    Z24S8,
    /// `PIPE_FORMAT_S8_UINT`: stencil only.
    S8,
    /// `PIPE_FORMAT_Z24X8_UNORM`: depth in bits 0–23. Mesa gives 16-bit
    /// requests `Z16`; gerel has only 24-bit depth, and gives them this.
    Z24X8,
}

impl DepthStencil {
    fn choose(depth_bits: i32, stencil_bits: i32) -> Self {
        match () {
            _ if depth_bits > 0 && stencil_bits > 0 => DepthStencil::Z24S8,
            _ if stencil_bits > 0 => DepthStencil::S8,
            _ if depth_bits > 0 => DepthStencil::Z24X8,
            _ => DepthStencil::None,
        }
    }
    fn bytes_per_value(self) -> usize {
        match self {
            DepthStencil::None => 0,
            DepthStencil::S8 => 1,
            DepthStencil::Z24S8 | DepthStencil::Z24X8 => 4,
        }
    }
}

/// An OSMesa context: a gerel context plus the caller's buffer.
pub struct OsMesaContext {
    ctx: Context,
    format: u32,
    depth_stencil: DepthStencil,
    /// Made with accumulation bits (Mesa gives 16 a channel whatever is asked).
    accum: bool,
    buffer: *mut u8,
    width: usize,
    height: usize,
    /// `OSMESA_ROW_LENGTH` as set (0: the buffer's width).
    user_row_length: i32,
    y_up: bool,
    ever_current: bool,
    /// `OSMesaGetDepthBuffer`'s copy, bottom row first, refreshed in place at
    /// each flush once asked for (the caller keeps the pointer).
    depth_copy: Option<Vec<u8>>,
    /// Copies of earlier sizes, kept until the context is destroyed so that a
    /// pointer handed out before a resize never dangles.
    retired_depth_copies: Vec<Vec<u8>>,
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
    fn row_length(&self) -> usize {
        (self.user_row_length.max(0) as usize).max(self.width)
    }

    /// Copy the framebuffer into the caller's buffer (Mesa does this at flush).
    fn write_back(&mut self) {
        let Some(bpp) = bytes_per_pixel(self.format) else {
            return;
        };
        if self.buffer.is_null() {
            return;
        }
        let fb = &self.ctx.window_framebuffer();
        let (w, h) = (self.width.min(fb.width()), self.height.min(fb.height()));
        let row_length = self.row_length();
        for y in 0..h {
            // Buffer row r holds GL row r with Y_UP, else the top row first.
            let gl_row = if self.y_up { y } else { h - 1 - y };
            let src_row = fb.height() - 1 - gl_row;
            // SAFETY: the buffer holds `height` rows of `row_length` pixels (MakeCurrent's contract).
            let dst = unsafe { std::slice::from_raw_parts_mut(self.buffer.add(y * row_length * bpp), w * bpp) };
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
        self.refresh_depth_copy();
    }

    /// Bring `OSMesaGetDepthBuffer`'s copy up to date (if it was asked for),
    /// in the same allocation while the size holds.
    fn refresh_depth_copy(&mut self) {
        let Some(mut copy) = self.depth_copy.take() else { return };
        let fb = &self.ctx.window_framebuffer();
        let len = fb.width() * fb.height() * self.depth_stencil.bytes_per_value();
        if copy.capacity() < len {
            // Grown: a handed-out pointer to the old allocation stays valid
            // (see `retired_depth_copies`); the first copy has none to keep.
            let old = std::mem::replace(&mut copy, Vec::with_capacity(len));
            if old.capacity() > 0 {
                self.retired_depth_copies.push(old);
            }
        }
        self.write_depth_values(&mut copy);
        self.depth_copy = Some(copy);
    }

    /// The depth/stencil buffer in Mesa's layout, bottom row first, written
    /// over `out` (whose allocation, when large enough, is kept).
    fn write_depth_values(&self, out: &mut Vec<u8>) {
        let fb = &self.ctx.window_framebuffer();
        out.clear();
        for y in (0..fb.height()).rev() {
            for x in 0..fb.width() {
                let i = fb.index(x, y);
                match self.depth_stencil {
                    DepthStencil::Z24S8 => out.extend((fb.depth[i] | (fb.stencil[i] as u32) << 24).to_ne_bytes()),
                    DepthStencil::Z24X8 => out.extend(fb.depth[i].to_ne_bytes()),
                    DepthStencil::S8 => out.push(fb.stencil[i]),
                    DepthStencil::None => {}
                }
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

/// Colour formats a context may be made with. Colour index and 5-6-5 are
/// accepted, as Mesa accepts them, but `OSMesaMakeCurrent` refuses them.
fn known_format(format: u32) -> bool {
    bytes_per_pixel(format).is_some() || format == OSMESA_COLOR_INDEX || format == OSMESA_RGB_565
}

fn create(format: GLenum, depth_bits: GLint, stencil_bits: GLint, accum_bits: GLint) -> OSMesaContext {
    // Mesa refuses negative sizes as it refuses an unknown format.
    if !known_format(format) || depth_bits < 0 || stencil_bits < 0 || accum_bits < 0 {
        return std::ptr::null_mut();
    }
    let depth_stencil = DepthStencil::choose(depth_bits, stencil_bits);
    let c = Box::new(OsMesaContext {
        ctx: Context::new(1, 1),
        format,
        depth_stencil,
        accum: accum_bits > 0,
        buffer: std::ptr::null_mut(),
        width: 0,
        height: 0,
        user_row_length: 0,
        y_up: true,
        ever_current: false,
        depth_copy: None,
        retired_depth_copies: Vec::new(),
    });
    Box::into_raw(c).cast()
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    guard("OSMesaCreateContextExt", || {
        // Contexts share nothing (no display lists or textures yet).
        let _ = sharelist;
        create(format, depth_bits, stencil_bits, accum_bits)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    guard("OSMesaCreateContext", || OSMesaCreateContextExt(format, 24, 8, 0, sharelist))
}

/// `OSMesaCreateContextAttribs`: Mesa's attribute list and checks. A context
/// version above 1.3 or the core profile cannot be given, so NULL (where Mesa
/// would make one).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(attribs: *const GLint, sharelist: OSMesaContext) -> OSMesaContext {
    guard("OSMesaCreateContextAttribs", || {
        let _ = sharelist;
        let (mut format, mut depth, mut stencil, mut accum, mut version) = (GL_RGBA, 0, 0, 0, (1, 0));
        if attribs.is_null() {
            return std::ptr::null_mut();
        }
        let mut i = 0;
        loop {
            // SAFETY: a zero-terminated list of (name, value) pairs, as documented.
            let name = unsafe { *attribs.add(i) };
            if name == 0 {
                break;
            }
            // SAFETY: see above: a name other than 0 is followed by its value.
            let value = unsafe { *attribs.add(i + 1) };
            match name {
                OSMESA_FORMAT if known_format(value as u32) => format = value as u32,
                OSMESA_DEPTH_BITS if value >= 0 => depth = value,
                OSMESA_STENCIL_BITS if value >= 0 => stencil = value,
                OSMESA_ACCUM_BITS if value >= 0 => accum = value,
                OSMESA_PROFILE if value == OSMESA_COMPAT_PROFILE => {}
                OSMESA_PROFILE if value == OSMESA_CORE_PROFILE => return std::ptr::null_mut(),
                OSMESA_CONTEXT_MAJOR_VERSION if value >= 1 => version.0 = value,
                OSMESA_CONTEXT_MINOR_VERSION if value >= 0 => version.1 = value,
                OSMESA_FORMAT
                | OSMESA_DEPTH_BITS
                | OSMESA_STENCIL_BITS
                | OSMESA_ACCUM_BITS
                | OSMESA_PROFILE
                | OSMESA_CONTEXT_MAJOR_VERSION
                | OSMESA_CONTEXT_MINOR_VERSION => return std::ptr::null_mut(),
                _ => {
                    eprintln!("Bad attribute in OSMesaCreateContextAttribs()");
                    return std::ptr::null_mut();
                }
            }
            i += 2;
        }
        if version > (1, 3) {
            return std::ptr::null_mut();
        }
        create(format, depth, stencil, accum)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    guard("OSMesaDestroyContext", || {
        if ctx.is_null() {
            return;
        }
        let p = ctx.cast::<OsMesaContext>();
        if CURRENT_OSMESA.with(|c| c.get()) == p {
            CURRENT_OSMESA.with(|c| c.set(std::ptr::null_mut()));
            let _ = set_current(std::ptr::null_mut());
        }
        // SAFETY: `ctx` came from OSMesaCreateContext* and is destroyed once.
        drop(unsafe { Box::from_raw(p) });
    })
}

/// `OSMesaMakeCurrent`: render into `buffer` (`GL_UNSIGNED_BYTE` pixels of the
/// context's format); `(NULL, NULL)` releases the current context. gerel also
/// takes `OSMESA_BGR`, which Mesa 22's gallium OSMesa refuses; `GL_FLOAT`,
/// `GL_UNSIGNED_SHORT` and 5-6-5 it refuses (gerel's colour buffer is 8-bit:
/// Mesa's would hold values gerel never computes).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    ty: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    guard("OSMesaMakeCurrent", || {
        if ctx.is_null() && buffer.is_null() {
            CURRENT_OSMESA.with(|c| c.set(std::ptr::null_mut()));
            let _ = set_current(std::ptr::null_mut());
            return 1;
        }
        if ctx.is_null() || buffer.is_null() || width < 1 || height < 1 {
            return 0;
        }
        let p = ctx.cast::<OsMesaContext>();
        // SAFETY: `ctx` came from OSMesaCreateContext*.
        let c = unsafe { &mut *p };
        if super::current_elsewhere(&c.ctx) {
            // Current on another thread: refused before anything of it is
            // touched (Mesa does not check, and the two threads then race).
            eprintln!("OSMesaMakeCurrent(the context is current in another thread)");
            return 0;
        }
        if ty != GL_UNSIGNED_BYTE || bytes_per_pixel(c.format).is_none() || width > 16384 || height > 16384 {
            eprintln!("OSMesaMakeCurrent(unsupported format/type)");
            return 0;
        }
        let (w, h) = (width as usize, height as usize);
        if !c.ever_current {
            // As Mesa: the first binding sets the viewport and scissor to the buffer.
            c.ctx = Context::new(w, h);
            let ds = c.depth_stencil;
            c.ctx.set_visual(
                matches!(ds, DepthStencil::Z24S8 | DepthStencil::Z24X8),
                matches!(ds, DepthStencil::Z24S8 | DepthStencil::S8),
            );
            c.ctx.set_accum(c.accum);
            // Packed RGB buffers have no alpha bits (alpha reads as 1), as Mesa's.
            c.ctx.set_alpha(bytes_per_pixel(c.format) == Some(4));
            c.ever_current = true;
        } else if c.ctx.window_framebuffer().width() != w || c.ctx.window_framebuffer().height() != h {
            // A new size is a new buffer, as in Mesa (contents lost).
            c.ctx.resize(w, h);
            c.refresh_depth_copy();
        }
        c.buffer = buffer.cast();
        c.width = w;
        c.height = h;
        if !set_current(&mut c.ctx) {
            return 0;
        }
        CURRENT_OSMESA.with(|cur| cur.set(p));
        1
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    guard("OSMesaGetCurrentContext", || {
        let _ = current_ptr();
        CURRENT_OSMESA.with(|c| c.get()).cast()
    })
}

/// The current OSMesa context, if any.
fn current<'a>() -> Option<&'a mut OsMesaContext> {
    let p = CURRENT_OSMESA.with(|c| c.get());
    // SAFETY: the current OSMesa pointer is live until destroyed (which clears it).
    (!p.is_null()).then(|| unsafe { &mut *p })
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    guard("OSMesaPixelStore", || {
        let Some(c) = current() else { return };
        match pname {
            OSMESA_ROW_LENGTH => c.user_row_length = value,
            OSMESA_Y_UP => c.y_up = value != 0,
            _ => eprintln!("Invalid pname in OSMesaPixelStore()"),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    guard("OSMesaGetIntegerv", || {
        if value.is_null() {
            return;
        }
        let c = current();
        let v = match (pname, c) {
            (OSMESA_WIDTH, c) => c.map_or(0, |c| c.width as i32),
            (OSMESA_HEIGHT, c) => c.map_or(0, |c| c.height as i32),
            (OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT, _) => 16384,
            (OSMESA_FORMAT, Some(c)) => c.format as i32,
            (OSMESA_TYPE, Some(_)) => GL_UNSIGNED_BYTE as i32,
            (OSMESA_ROW_LENGTH, Some(c)) => c.user_row_length,
            (OSMESA_Y_UP, Some(c)) => c.y_up as i32,
            (OSMESA_FORMAT | OSMESA_TYPE | OSMESA_ROW_LENGTH | OSMESA_Y_UP, None) => return,
            _ => {
                eprintln!("Invalid pname in OSMesaGetIntegerv()");
                return;
            }
        };
        // SAFETY: `value` points to one int.
        unsafe { *value = v };
    })
}

/// Write `values` through the four out-pointers `OSMesaGet*Buffer` take.
unsafe fn store_out(out: [*mut GLint; 3], values: [GLint; 3], buffer: *mut *mut c_void, pointer: *mut c_void) {
    for (o, v) in out.into_iter().zip(values) {
        if !o.is_null() {
            // SAFETY: the caller's pointer to one int.
            unsafe { *o = v };
        }
    }
    if !buffer.is_null() {
        // SAFETY: the caller's pointer to one pointer.
        unsafe { *buffer = pointer };
    }
}

/// `OSMesaGetDepthBuffer`: Mesa's copy of the depth/stencil buffer, bottom row
/// first (taken now, then refreshed at each flush); false without one.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    ctx: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytes_per_value: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    guard("OSMesaGetDepthBuffer", || {
        // SAFETY: `ctx` came from OSMesaCreateContext* (or is null).
        let c = unsafe { ctx.cast::<OsMesaContext>().as_mut() };
        // Mesa hands out nothing for a stencil-only context either.
        let has_depth = |c: &&mut OsMesaContext| matches!(c.depth_stencil, DepthStencil::Z24S8 | DepthStencil::Z24X8);
        let Some(c) = c.filter(|c| c.ever_current && has_depth(c)) else {
            // SAFETY: the caller's out-pointers.
            unsafe { store_out([width, height, bytes_per_value], [0; 3], buffer, std::ptr::null_mut()) };
            return 0;
        };
        // Taken at the first call; after that only flushes refresh it, as in Mesa.
        if c.depth_copy.is_none() {
            c.depth_copy = Some(Vec::new());
            c.refresh_depth_copy();
        }
        let fb = &c.ctx.window_framebuffer();
        let dims = [fb.width() as GLint, fb.height() as GLint, c.depth_stencil.bytes_per_value() as GLint];
        let pointer = c.depth_copy.as_mut().map_or(std::ptr::null_mut(), |v| v.as_mut_ptr().cast());
        // SAFETY: the caller's out-pointers.
        unsafe { store_out([width, height, bytes_per_value], dims, buffer, pointer) };
        1
    })
}

/// `OSMesaGetColorBuffer`: the caller's own buffer, its size and format.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    ctx: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    guard("OSMesaGetColorBuffer", || {
        // SAFETY: `ctx` came from OSMesaCreateContext* (or is null).
        let c = unsafe { ctx.cast::<OsMesaContext>().as_ref() }.filter(|c| c.ever_current);
        let (values, pointer) = match c {
            Some(c) => ([c.width as GLint, c.height as GLint, c.format as GLint], c.buffer.cast()),
            None => ([0; 3], std::ptr::null_mut()),
        };
        // SAFETY: the caller's out-pointers.
        unsafe { store_out([width, height, format], values, buffer, pointer) };
        c.is_some() as GLboolean
    })
}

/// `OSMESAproc`: a function pointer of unknown type, cast by the caller.
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

/// `OSMesaGetProcAddress`: every OSMesa and GL entry point gerel exports.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const c_char) -> OSMESAproc {
    guard("OSMesaGetProcAddress", || {
        // SAFETY: a C string or null.
        unsafe { crate::proc_address::lookup(name) }
    })
}

/// `OSMesaColorClamp`: fragment colour clamping, which matters only for
/// floating-point colour buffers; gerel's are 8-bit, always clamped, as Mesa's
/// 8-bit buffers are.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaColorClamp(enable: GLboolean) {
    guard("OSMesaColorClamp", || {
        let _ = enable;
    })
}

/// `OSMesaPostprocess`: gerel has none of Mesa's post-processing filters
/// (cel shading, MLAA, …); enabling one is reported and ignored.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaPostprocess(ctx: OSMesaContext, filter: *const c_char, enable_value: c_uint) {
    guard("OSMesaPostprocess", || {
        let _ = ctx;
        if enable_value != 0 && !filter.is_null() {
            // SAFETY: a C string.
            let name = unsafe { std::ffi::CStr::from_ptr(filter) }.to_string_lossy();
            eprintln!("gerel: OSMesaPostprocess filter {name:?} is not supported; ignored");
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::Gl;

    /// Render one smooth triangle into a `format` buffer (with Y_UP as given).
    fn render(format: u32, y_up: bool) -> Vec<u8> {
        let (w, h) = (9usize, 7usize);
        let bpp = bytes_per_pixel(format).unwrap();
        let mut buf = vec![0xABu8; w * h * bpp];
        let ctx = OSMesaCreateContext(format, std::ptr::null_mut());
        // SAFETY: a fresh context and a buffer of w×h pixels.
        unsafe { assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w as i32, h as i32), 1) };
        OSMesaPixelStore(OSMESA_Y_UP, y_up as i32);
        let c = current().unwrap();
        c.ctx.clear_color(0.1, 0.5, 0.9, 0.3);
        c.ctx.clear(GL_COLOR_BUFFER_BIT);
        c.ctx.begin(crate::state::enums::PrimitiveMode::Triangles);
        for (x, y, col) in [(-1.0, -1.0, [1.0, 0.0, 0.0]), (1.0, -0.5, [0.0, 1.0, 0.0]), (-0.2, 1.0, [0.0, 0.0, 1.0])] {
            c.ctx.color4(col[0], col[1], col[2], 0.6);
            c.ctx.vertex4(x, y, 0.0, 1.0);
        }
        c.ctx.end();
        after_flush();
        // SAFETY: the context made above, destroyed once.
        unsafe { OSMesaDestroyContext(ctx) };
        buf
    }

    /// Mesa 22 cannot be the reference for RGB (llvmpipe writes 4 bytes per
    /// 3-byte pixel) nor BGR (refused): they must hold RGBA's pixels, reordered.
    #[test]
    fn rgb_bgr_argb_bgra_are_rgba_reordered() {
        for y_up in [true, false] {
            let rgba = render(OSMESA_RGBA, y_up);
            let px = |i: usize| [rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2], rgba[4 * i + 3]];
            let n = rgba.len() / 4;
            let expect = |f: fn([u8; 4]) -> Vec<u8>| (0..n).flat_map(|i| f(px(i))).collect::<Vec<u8>>();
            assert_eq!(render(OSMESA_RGB, y_up), expect(|[r, g, b, _]| vec![r, g, b]));
            assert_eq!(render(OSMESA_BGR, y_up), expect(|[r, g, b, _]| vec![b, g, r]));
            assert_eq!(render(OSMESA_BGRA, y_up), expect(|[r, g, b, a]| vec![b, g, r, a]));
            assert_eq!(render(OSMESA_ARGB, y_up), expect(|[r, g, b, a]| vec![a, r, g, b]));
            assert!(rgba.chunks(4).any(|p| p[0] > 150) && rgba.chunks(4).any(|p| p == [26, 128, 230, 76]));
        }
    }
}
