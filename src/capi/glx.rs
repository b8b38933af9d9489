//! GLX 1.4 entry points (client side; see [`crate::glx`]).
#![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]

use crate::glx::config::{self, Config, names::*};
use crate::glx::xlib::{self, Display, XVisualInfo};
use crate::glx::{self, GlxContext};
use crate::guard::{guard, guard_or};
use std::ffi::{c_char, c_int, c_uint, c_ulong};

// The C types of GL/glx.h. `Display`, `XVisualInfo`, `Bool`, `Window` and
// `Pixmap` are Xlib's (the generated header includes X11/Xlib.h for them).

/// Xlib's `Bool`.
pub type Bool = c_int;
/// An X window id.
pub type Window = c_ulong;
/// An X pixmap id.
pub type Pixmap = c_ulong;
/// A GLX drawable: a window or pixmap id.
pub type GLXDrawable = c_ulong;
/// A GLX pixmap: the X pixmap id itself.
pub type GLXPixmap = c_ulong;
/// A GLX window: the X window id itself.
pub type GLXWindow = c_ulong;

/// What a `GLXContext` points at (a [`GlxContext`]), opaque to C.
#[allow(non_camel_case_types)]
pub struct __GLXcontextRec {
    _opaque: [u8; 0],
}
/// `GLXContext`.
pub type GLXContext = *mut __GLXcontextRec;

/// What a `GLXFBConfig` points at (a configuration), opaque to C.
#[allow(non_camel_case_types)]
pub struct __GLXFBConfigRec {
    _opaque: [u8; 0],
}
/// `GLXFBConfig`.
pub type GLXFBConfig = *mut __GLXFBConfigRec;

/// What `glXGetProcAddress` returns.
#[allow(non_camel_case_types)]
pub type __GLXextFuncPtr = Option<unsafe extern "C" fn()>;

fn context(c: GLXContext) -> *mut GlxContext {
    c.cast()
}

const EXTENSIONS: &str = "GLX_ARB_get_proc_address \0";

/// A configuration from a `GLXFBConfig` the application holds.
fn config_from(c: GLXFBConfig) -> Option<&'static Config> {
    let p = c.cast_const().cast::<Config>();
    // SAFETY: only pointers into the leaked tables are dereferenced.
    glx::is_config(p).then(|| unsafe { &*p })
}

/// Write `value` through a nullable out-pointer.
unsafe fn put<T>(out: *mut T, value: T) {
    if !out.is_null() {
        // SAFETY: the caller's out-parameter.
        unsafe { out.write(value) };
    }
}

/// A `malloc`ed array of configuration pointers (freed by the application with `XFree`).
unsafe fn config_array(chosen: &[&'static Config], n: *mut c_int) -> *mut GLXFBConfig {
    // SAFETY: out-parameter and a malloc'ed array filled before it is returned.
    unsafe {
        put(n, chosen.len() as c_int);
        if chosen.is_empty() {
            return std::ptr::null_mut();
        }
        let array = libc::malloc(chosen.len() * std::mem::size_of::<GLXFBConfig>()).cast::<GLXFBConfig>();
        if array.is_null() {
            put(n, 0);
            return array;
        }
        for (i, c) in chosen.iter().enumerate() {
            array.add(i).write(glx::config_ptr(c).cast());
        }
        array
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXQueryExtension(dpy: *mut Display, error_base: *mut c_int, event_base: *mut c_int) -> Bool {
    guard_or("glXQueryExtension", 0, || unsafe {
        put(error_base, 0);
        put(event_base, 0);
        (!dpy.is_null() && xlib::xlib().is_some()) as Bool
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXQueryVersion(dpy: *mut Display, major: *mut c_int, minor: *mut c_int) -> Bool {
    guard_or("glXQueryVersion", 0, || unsafe {
        put(major, 1);
        put(minor, 4);
        (!dpy.is_null()) as Bool
    })
}

fn client_string(name: c_int) -> *const c_char {
    let s: &'static str = match name {
        1 => "gerel\0",
        2 => "1.4\0",
        3 => EXTENSIONS,
        _ => return std::ptr::null(),
    };
    s.as_ptr().cast()
}

#[unsafe(no_mangle)]
pub extern "C" fn glXQueryExtensionsString(_dpy: *mut Display, _screen: c_int) -> *const c_char {
    guard("glXQueryExtensionsString", || EXTENSIONS.as_ptr().cast())
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetClientString(_dpy: *mut Display, name: c_int) -> *const c_char {
    guard("glXGetClientString", || client_string(name))
}

#[unsafe(no_mangle)]
pub extern "C" fn glXQueryServerString(_dpy: *mut Display, _screen: c_int, name: c_int) -> *const c_char {
    guard("glXQueryServerString", || client_string(name))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXChooseVisual(dpy: *mut Display, screen: c_int, attribs: *mut c_int) -> *mut XVisualInfo {
    guard_or("glXChooseVisual", std::ptr::null_mut(), || unsafe {
        let Some(all) = glx::configs(dpy, screen) else { return std::ptr::null_mut() };
        let request = config::visual_request(&config::read_attributes(attribs, true));
        match all.iter().find(|c| config::satisfies(c, &request, false) == Ok(true)) {
            Some(c) => {
                let info = xlib::malloc_visual_info(&c.visual);
                glx::remember_choice(dpy, c, info, true);
                info
            }
            None => std::ptr::null_mut(),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetConfig(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    attrib: c_int,
    value: *mut c_int,
) -> c_int {
    guard_or("glXGetConfig", GLX_BAD_VISUAL, || unsafe {
        if vis.is_null() {
            return GLX_BAD_VISUAL;
        }
        let Some(c) = glx::config_of_visual(dpy, &*vis) else {
            // Not a visual GL can draw into: GLX_USE_GL is false, the rest undefined.
            if attrib == GLX_USE_GL {
                put(value, 0);
                return 0;
            }
            return GLX_BAD_VISUAL;
        };
        match c.attribute(attrib) {
            Some(v) => {
                put(value, v);
                0
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetFBConfigs(dpy: *mut Display, screen: c_int, n: *mut c_int) -> *mut GLXFBConfig {
    guard_or("glXGetFBConfigs", std::ptr::null_mut(), || unsafe {
        let all: Vec<&'static Config> = glx::configs(dpy, screen).map(|c| c.iter().collect()).unwrap_or_default();
        config_array(&all, n)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXChooseFBConfig(
    dpy: *mut Display,
    screen: c_int,
    attribs: *const c_int,
    n: *mut c_int,
) -> *mut GLXFBConfig {
    guard_or("glXChooseFBConfig", std::ptr::null_mut(), || unsafe {
        let Some(all) = glx::configs(dpy, screen) else {
            put(n, 0);
            return std::ptr::null_mut();
        };
        let mut wanted = config::read_attributes(attribs, false);
        // glXChooseFBConfig's defaults that differ from "anything".
        if !wanted.iter().any(|&(a, _)| a == GLX_RENDER_TYPE) {
            wanted.push((GLX_RENDER_TYPE, GLX_RGBA_BIT));
        }
        if !wanted.iter().any(|&(a, _)| a == GLX_DRAWABLE_TYPE) {
            wanted.push((GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT));
        }
        let mut chosen = Vec::new();
        for c in all {
            match config::satisfies(c, &wanted, true) {
                Ok(true) => chosen.push(c),
                Ok(false) => {}
                Err(_) => {
                    put(n, 0);
                    return std::ptr::null_mut();
                }
            }
        }
        // GLX 1.4 §3.3.3's order as Mesa's `fbconfig_compare` takes it: no
        // alpha before alpha (colour sizes "larger, or zero" first), then
        // single-buffered before double-buffered, fewer samples first, no
        // accumulation buffer before one.
        chosen.sort_by_key(|c| (c.alpha, c.double, c.samples, c.accum, c.id));
        config_array(&chosen, n)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetFBConfigAttrib(
    _dpy: *mut Display,
    config: GLXFBConfig,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    guard_or("glXGetFBConfigAttrib", GLX_BAD_ATTRIBUTE, || unsafe {
        let Some(c) = config_from(config) else { return GLX_BAD_VALUE };
        match c.attribute(attribute) {
            Some(v) => {
                put(value, v);
                0
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetVisualFromFBConfig(dpy: *mut Display, config: GLXFBConfig) -> *mut XVisualInfo {
    guard_or("glXGetVisualFromFBConfig", std::ptr::null_mut(), || match config_from(config) {
        Some(c) => {
            // A context made from this visual is one of this configuration.
            let info = xlib::malloc_visual_info(&c.visual);
            glx::remember_choice(dpy, c, info, false);
            info
        }
        None => std::ptr::null_mut(),
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXCreateContext(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    _share: GLXContext,
    _direct: Bool,
) -> GLXContext {
    guard_or("glXCreateContext", std::ptr::null_mut(), || unsafe {
        if vis.is_null() {
            return std::ptr::null_mut();
        }
        match glx::config_of_visual(dpy, &*vis) {
            Some(c) => Box::into_raw(GlxContext::new(c)).cast(),
            None => std::ptr::null_mut(),
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreateNewContext(
    _dpy: *mut Display,
    config: GLXFBConfig,
    render_type: c_int,
    _share: GLXContext,
    _direct: Bool,
) -> GLXContext {
    guard_or("glXCreateNewContext", std::ptr::null_mut(), || match config_from(config) {
        Some(c) if render_type == GLX_RGBA_TYPE => Box::into_raw(GlxContext::new(*c)).cast(),
        _ => std::ptr::null_mut(),
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXDestroyContext(_dpy: *mut Display, ctx: GLXContext) {
    guard_or("glXDestroyContext", (), || {
        if ctx.is_null() {
            return;
        }
        glx::forget(context(ctx));
        // SAFETY: made by Box::into_raw in glXCreate*Context, destroyed once.
        let mut c = unsafe { Box::from_raw(context(ctx)) };
        c.release_presenter();
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXMakeContextCurrent(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
) -> Bool {
    guard_or("glXMakeContextCurrent", 0, || unsafe { glx::make_current(dpy, draw, read, context(ctx)) as Bool })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXMakeCurrent(dpy: *mut Display, drawable: GLXDrawable, ctx: GLXContext) -> Bool {
    guard("glXMakeCurrent", || unsafe { glXMakeContextCurrent(dpy, drawable, drawable, ctx) })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXSwapBuffers(_dpy: *mut Display, drawable: GLXDrawable) {
    guard_or("glXSwapBuffers", (), || glx::swap_buffers(drawable));
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentContext() -> GLXContext {
    guard("glXGetCurrentContext", || glx::current().cast())
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentDrawable() -> GLXDrawable {
    guard("glXGetCurrentDrawable", || {
        let c = glx::current();
        // SAFETY: a current context is live.
        if c.is_null() { 0 } else { unsafe { (*c).drawable } }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentReadDrawable() -> GLXDrawable {
    guard("glXGetCurrentReadDrawable", || {
        let c = glx::current();
        // SAFETY: a current context is live.
        if c.is_null() { 0 } else { unsafe { (*c).read_drawable } }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentDisplay() -> *mut Display {
    guard("glXGetCurrentDisplay", glx::current_display)
}

#[unsafe(no_mangle)]
pub extern "C" fn glXIsDirect(_dpy: *mut Display, ctx: GLXContext) -> Bool {
    guard("glXIsDirect", || (!ctx.is_null()) as Bool)
}

#[unsafe(no_mangle)]
pub extern "C" fn glXWaitGL() {
    guard("glXWaitGL", || {
        super::gl::glFinish();
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXWaitX() {
    guard("glXWaitX", || {
        // Presenting goes through the same connection, in order: nothing to wait for.
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreateGLXPixmap(_dpy: *mut Display, _vis: *mut XVisualInfo, pixmap: Pixmap) -> GLXPixmap {
    guard("glXCreateGLXPixmap", || {
        pixmap // gerel draws into the X pixmap itself
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyGLXPixmap(_dpy: *mut Display, _pixmap: GLXPixmap) {}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreatePixmap(
    _dpy: *mut Display,
    _config: GLXFBConfig,
    pixmap: Pixmap,
    _attribs: *const c_int,
) -> GLXPixmap {
    guard("glXCreatePixmap", || pixmap)
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyPixmap(_dpy: *mut Display, _pixmap: GLXPixmap) {}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreateWindow(
    _dpy: *mut Display,
    _config: GLXFBConfig,
    window: Window,
    _attribs: *const c_int,
) -> GLXWindow {
    guard("glXCreateWindow", || window)
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyWindow(_dpy: *mut Display, _window: GLXWindow) {}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXQueryDrawable(dpy: *mut Display, draw: GLXDrawable, attribute: c_int, value: *mut c_uint) {
    guard_or("glXQueryDrawable", (), || unsafe {
        let Some(x) = xlib::xlib() else { return };
        match attribute {
            GLX_WIDTH | GLX_HEIGHT => {
                if let Some((w, h)) = xlib::geometry(x, dpy, draw) {
                    put(value, if attribute == GLX_WIDTH { w } else { h });
                }
            }
            GLX_PRESERVED_CONTENTS | GLX_LARGEST_PBUFFER => put(value, 0),
            GLX_FBCONFIG_ID => {
                let c = glx::current();
                if !c.is_null() && (*c).drawable == draw {
                    put(value, (*c).config.id as c_uint);
                }
            }
            _ => {}
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXQueryContext(
    _dpy: *mut Display,
    ctx: GLXContext,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    guard_or("glXQueryContext", GLX_BAD_ATTRIBUTE, || unsafe {
        if ctx.is_null() {
            return 5; // GLX_BAD_CONTEXT
        }
        let c = &(*context(ctx)).config;
        let v = match attribute {
            GLX_FBCONFIG_ID => c.id,
            GLX_RENDER_TYPE => GLX_RGBA_TYPE,
            GLX_SCREEN => c.visual.screen,
            _ => return GLX_BAD_ATTRIBUTE,
        };
        put(value, v);
        0
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetProcAddress(name: *const u8) -> __GLXextFuncPtr {
    // SAFETY: GLX requires a C string.
    guard_or("glXGetProcAddress", None, || unsafe { crate::proc_address::lookup(name.cast()) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetProcAddressARB(name: *const u8) -> __GLXextFuncPtr {
    guard("glXGetProcAddressARB", || unsafe { glXGetProcAddress(name) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXCopyContext(_dpy: *mut Display, src: GLXContext, dst: GLXContext, mask: c_ulong) {
    guard_or("glXCopyContext", (), || {
        // GLX: copying into the current context, or a context onto itself, is an error.
        if src.is_null() || dst.is_null() || src == dst || context(dst) == glx::current() {
            return;
        }
        // SAFETY: two distinct live contexts.
        let (from, to) = unsafe { (&(*context(src)).gl.state, &mut (*context(dst)).gl) };
        to.copy_state(from, mask as u32);
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glXSelectEvent(_dpy: *mut Display, drawable: GLXDrawable, mask: c_ulong) {
    guard("glXSelectEvent", || {
        glx::select_events(drawable, mask);
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetSelectedEvent(_dpy: *mut Display, drawable: GLXDrawable, mask: *mut c_ulong) {
    guard("glXGetSelectedEvent", || {
        // SAFETY: the caller's out-parameter.
        unsafe { put(mask, glx::selected_events(drawable)) };
    })
}
