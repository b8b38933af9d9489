//! The few Xlib calls GLX needs, looked up at run time in the `libX11.so.6`
//! the application already uses (its `Display*` is Xlib's), so nothing X11 is
//! needed to build gerel. Struct layouts are Xlib's public ones (X11/Xlib.h,
//! X11/Xutil.h), which have not changed since X11R6.

use std::ffi::{c_char, c_int, c_long, c_uint, c_ulong, c_void};
use std::sync::OnceLock;

/// Xlib's `Display` (opaque here).
pub type Display = c_void;
/// An X resource id (`Window`, `Pixmap`, `Drawable`, `VisualID`).
pub type Xid = c_ulong;

/// `XVisualInfo` (X11/Xutil.h); fields as Xlib names them.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
#[allow(missing_docs)]
pub struct XVisualInfo {
    pub visual: *mut c_void,
    pub visualid: Xid,
    pub screen: c_int,
    pub depth: c_int,
    pub class: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub colormap_size: c_int,
    pub bits_per_rgb: c_int,
}

// SAFETY: `visual` points at the display's immutable `Visual` description,
// which Xlib never changes or frees while the display is open.
unsafe impl Send for XVisualInfo {}
// SAFETY: as above.
unsafe impl Sync for XVisualInfo {}

/// `XImage` (X11/Xlib.h): the fields gerel reads, then the function table.
#[repr(C)]
#[allow(missing_docs)]
pub struct XImage {
    pub width: c_int,
    pub height: c_int,
    pub xoffset: c_int,
    pub format: c_int,
    pub data: *mut c_char,
    pub byte_order: c_int,
    pub bitmap_unit: c_int,
    pub bitmap_bit_order: c_int,
    pub bitmap_pad: c_int,
    pub depth: c_int,
    pub bytes_per_line: c_int,
    pub bits_per_pixel: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub obdata: *mut c_char,
    pub create_image: *mut c_void,
    pub destroy_image: Option<unsafe extern "C" fn(*mut XImage) -> c_int>,
    pub get_pixel: *mut c_void,
    pub put_pixel: *mut c_void,
    pub sub_image: *mut c_void,
    pub add_pixel: *mut c_void,
}

/// `TrueColor`.
pub const TRUE_COLOR: c_int = 4;
/// `VisualScreenMask | VisualClassMask`.
pub const VISUAL_SCREEN_AND_CLASS: c_long = 0x2 | 0x8;
/// `VisualIDMask`.
pub const VISUAL_ID_MASK: c_long = 0x1;
/// `ZPixmap`.
pub const Z_PIXMAP: c_int = 2;
/// `LSBFirst`.
pub const LSB_FIRST: c_int = 0;

/// The Xlib functions, resolved once.
#[allow(missing_docs)]
pub struct Xlib {
    pub get_visual_info: unsafe extern "C" fn(*mut Display, c_long, *mut XVisualInfo, *mut c_int) -> *mut XVisualInfo,
    pub free: unsafe extern "C" fn(*mut c_void) -> c_int,
    pub get_geometry: unsafe extern "C" fn(
        *mut Display,
        Xid,
        *mut Xid,
        *mut c_int,
        *mut c_int,
        *mut c_uint,
        *mut c_uint,
        *mut c_uint,
        *mut c_uint,
    ) -> c_int,
    pub create_gc: unsafe extern "C" fn(*mut Display, Xid, c_ulong, *mut c_void) -> *mut c_void,
    pub free_gc: unsafe extern "C" fn(*mut Display, *mut c_void) -> c_int,
    pub create_image: unsafe extern "C" fn(
        *mut Display,
        *mut c_void,
        c_uint,
        c_int,
        c_int,
        *mut c_char,
        c_uint,
        c_uint,
        c_int,
        c_int,
    ) -> *mut XImage,
    pub put_image: unsafe extern "C" fn(
        *mut Display,
        Xid,
        *mut c_void,
        *mut XImage,
        c_int,
        c_int,
        c_int,
        c_int,
        c_uint,
        c_uint,
    ) -> c_int,
    pub flush: unsafe extern "C" fn(*mut Display) -> c_int,
    pub sync: unsafe extern "C" fn(*mut Display, c_int) -> c_int,
    pub default_screen: unsafe extern "C" fn(*mut Display) -> c_int,
    pub screen_count: unsafe extern "C" fn(*mut Display) -> c_int,
}

/// Xlib, or `None` when `libX11.so.6` cannot be loaded (then no GLX call succeeds).
pub fn xlib() -> Option<&'static Xlib> {
    static XLIB: OnceLock<Option<Xlib>> = OnceLock::new();
    XLIB.get_or_init(load).as_ref()
}

fn load() -> Option<Xlib> {
    // SAFETY: loading libX11 (normally already loaded by the application) runs
    // no code with preconditions; each symbol is given Xlib's prototype.
    unsafe {
        let lib = libloading::Library::new("libX11.so.6").ok()?;
        macro_rules! sym {
            ($name:literal) => {
                *lib.get(concat!($name, "\0").as_bytes()).ok()?
            };
        }
        let x = Xlib {
            get_visual_info: sym!("XGetVisualInfo"),
            free: sym!("XFree"),
            get_geometry: sym!("XGetGeometry"),
            create_gc: sym!("XCreateGC"),
            free_gc: sym!("XFreeGC"),
            create_image: sym!("XCreateImage"),
            put_image: sym!("XPutImage"),
            flush: sym!("XFlush"),
            sync: sym!("XSync"),
            default_screen: sym!("XDefaultScreen"),
            screen_count: sym!("XScreenCount"),
        };
        // The functions stay valid for the life of the process.
        std::mem::forget(lib);
        Some(x)
    }
}

/// The visuals of `screen` that GL can draw into: TrueColor, 15 bits or more.
///
/// # Safety
/// `dpy` is a live Xlib display.
pub unsafe fn true_color_visuals(x: &Xlib, dpy: *mut Display, screen: c_int) -> Vec<XVisualInfo> {
    // SAFETY: a zeroed XVisualInfo is a valid template; Xlib returns an array
    // of `n` entries that is freed here after copying.
    unsafe {
        let mut template: XVisualInfo = std::mem::zeroed();
        template.screen = screen;
        template.class = TRUE_COLOR;
        let mut n = 0;
        let list = (x.get_visual_info)(dpy, VISUAL_SCREEN_AND_CLASS, &mut template, &mut n);
        if list.is_null() {
            return Vec::new();
        }
        let out =
            std::slice::from_raw_parts(list, n.max(0) as usize).iter().filter(|v| v.depth >= 15).copied().collect();
        (x.free)(list.cast());
        out
    }
}

/// A copy of `info` in memory the application frees with `XFree` (which is `free`).
pub fn malloc_visual_info(info: &XVisualInfo) -> *mut XVisualInfo {
    // SAFETY: malloc of the struct's size; written before it is returned.
    unsafe {
        let p = libc::malloc(std::mem::size_of::<XVisualInfo>()).cast::<XVisualInfo>();
        if !p.is_null() {
            p.write(*info);
        }
        p
    }
}

/// Width, height and depth of a drawable, or `None` if it does not exist.
///
/// # Safety
/// `dpy` is a live Xlib display.
pub unsafe fn geometry(x: &Xlib, dpy: *mut Display, drawable: Xid) -> Option<(u32, u32)> {
    let (mut root, mut px, mut py, mut w, mut h, mut border, mut depth) = (0, 0, 0, 0, 0, 0, 0);
    // SAFETY: out-parameters are locals. A bad drawable raises an X error
    // through the application's handler and returns 0.
    let ok = unsafe {
        (x.get_geometry)(dpy, drawable, &mut root, &mut px, &mut py, &mut w, &mut h, &mut border, &mut depth)
    };
    (ok != 0).then_some((w, h))
}
