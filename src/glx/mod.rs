//! GLX on the client side: contexts that render with gerel into memory and
//! present into the application's X drawables through its own Xlib
//! `Display*` (`XPutImage`). No GLX request reaches the server, so any X
//! server works, with or without its GLX extension.
//!
//! A context's framebuffer follows its drawable's size: checked when it is
//! made current, at `glViewport` (as Mesa's state tracker revalidates there)
//! and after each swap.

pub mod config;
pub mod xlib;
mod xshm;

use crate::Context;
use crate::gl::Gl;
use crate::raster::framebuffer::write_bgrx_row;
use config::Config;
use std::cell::Cell;
use std::ffi::{c_int, c_void};
use std::sync::Mutex;
use xlib::{Display, XImage, Xid, Xlib};
use xshm::SharedImage;

/// The configurations of each (display, screen) seen so far, kept for the
/// life of the process so `GLXFBConfig` pointers into them stay valid.
static SCREENS: Mutex<Vec<(usize, c_int, &'static [Config])>> = Mutex::new(Vec::new());

/// A configuration handed out with an `XVisualInfo` (by `glXChooseVisual`
/// or `glXGetVisualFromFBConfig`), for `glXCreateContext` and `glXGetConfig`
/// on it.
struct Choice {
    display: usize,
    config: Config,
    /// The `XVisualInfo` it was handed out in.
    info: usize,
    /// Chosen by `glXChooseVisual`: also what the visual means when it
    /// arrives in another `XVisualInfo` (Mesa's software GLX keeps the same
    /// record per visual).
    for_visual: bool,
}

/// What was chosen, newest last. On Mesa each X visual belongs to one
/// configuration; here a visual serves several (with and without alpha,
/// double- and single-buffered …), so the `XVisualInfo` a choice came in
/// says which one a program means, and a visual never chosen is
/// double-buffered with alpha.
static CHOSEN: Mutex<Vec<Choice>> = Mutex::new(Vec::new());

/// Choices remembered by the `XVisualInfo` they came in, beyond which the
/// oldest are forgotten (a program freeing and choosing again in a loop).
const REMEMBERED: usize = 64;

/// The configurations of `screen`, or `None` if the display has no such screen.
///
/// # Safety
/// `dpy` is a live Xlib display.
pub unsafe fn configs(dpy: *mut Display, screen: c_int) -> Option<&'static [Config]> {
    let x = xlib::xlib()?;
    // SAFETY: `dpy` is live (caller).
    if dpy.is_null() || screen < 0 || screen >= unsafe { (x.screen_count)(dpy) } {
        return None;
    }
    let mut screens = SCREENS.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(&(_, _, c)) = screens.iter().find(|(d, s, _)| *d == dpy as usize && *s == screen) {
        return Some(c);
    }
    // SAFETY: as above.
    let visuals = unsafe { xlib::true_color_visuals(x, dpy, screen) };
    let leaked: &'static [Config] = Box::leak(config::configs_for(&visuals).into_boxed_slice());
    screens.push((dpy as usize, screen, leaked));
    Some(leaked)
}

/// Whether `config` points into one of the tables [`configs`] handed out.
pub fn is_config(config: *const Config) -> bool {
    let screens = SCREENS.lock().unwrap_or_else(|e| e.into_inner());
    screens.iter().any(|(_, _, c)| c.as_ptr_range().contains(&config))
}

/// Remember the configuration handed out in `info` (`for_visual`: by
/// `glXChooseVisual`, so also for its visual).
pub fn remember_choice(dpy: *mut Display, config: &Config, info: *const xlib::XVisualInfo, for_visual: bool) {
    let (display, visual, info) = (dpy as usize, config.visual.visualid, info as usize);
    let mut chosen = CHOSEN.lock().unwrap_or_else(|e| e.into_inner());
    let same_visual = |c: &Choice| (c.display, c.config.visual.visualid) == (display, visual);
    chosen.retain(|c| c.info != info);
    if for_visual {
        // The newest choice is what the visual means elsewhere; the older
        // ones still hold for the `XVisualInfo`s they came in.
        chosen.iter_mut().filter(|c| same_visual(c)).for_each(|c| c.for_visual = false);
    }
    if chosen.len() >= REMEMBERED {
        chosen.remove(0);
    }
    chosen.push(Choice { display, config: *config, info, for_visual });
}

/// The configuration a context made from `visual` uses: the one handed out
/// in that very `XVisualInfo`, else the one last chosen for its visual.
///
/// # Safety
/// `dpy` is a live Xlib display.
pub unsafe fn config_of_visual(dpy: *mut Display, visual: &xlib::XVisualInfo) -> Option<Config> {
    let (display, info) = (dpy as usize, visual as *const xlib::XVisualInfo as usize);
    let chosen = CHOSEN.lock().unwrap_or_else(|e| e.into_inner());
    let same_visual = |c: &&Choice| (c.display, c.config.visual.visualid) == (display, visual.visualid);
    let handed_out = chosen.iter().rev().filter(same_visual).find(|c| c.info == info);
    if let Some(c) = handed_out.or_else(|| chosen.iter().rev().filter(same_visual).find(|c| c.for_visual)) {
        return Some(c.config);
    }
    // Never chosen: its first configuration with alpha (double-buffered,
    // single-sample, no accumulation buffer), as Mesa's on Xvfb's default
    // visual (a program that takes a visual from Xlib gets alpha).
    // SAFETY: forwarded.
    let all = unsafe { configs(dpy, visual.screen) }?;
    all.iter().find(|c| c.visual.visualid == visual.visualid && c.alpha).copied()
}

/// A GLX context (`GLXContext` points at one).
pub struct GlxContext {
    /// The GL context.
    pub gl: Context,
    /// What it was created for.
    pub config: Config,
    /// The display it was last made current on.
    pub display: *mut Display,
    /// The drawable it draws into (0: none yet).
    pub drawable: Xid,
    /// The drawable it reads from (`glXMakeContextCurrent`).
    pub read_drawable: Xid,
    presenter: Option<Presenter>,
}

thread_local! {
    static CURRENT: Cell<*mut GlxContext> = const { Cell::new(std::ptr::null_mut()) };
}

/// The GLX context current on this thread, or null.
pub fn current() -> *mut GlxContext {
    CURRENT.with(|c| c.get())
}

impl GlxContext {
    /// A context for `config`, not yet bound to a drawable.
    pub fn new(config: Config) -> Box<GlxContext> {
        let mut gl = Context::new(1, 1);
        gl.set_double_buffered(config.double);
        gl.set_accum(config.accum);
        gl.set_samples(config.samples as usize);
        gl.set_alpha(config.alpha);
        Box::new(GlxContext {
            gl,
            config,
            display: std::ptr::null_mut(),
            drawable: 0,
            read_drawable: 0,
            presenter: None,
        })
    }

    /// Resize the framebuffer to the drawable's size if it changed.
    fn follow_drawable_size(&mut self, x: &Xlib) -> bool {
        // SAFETY: `display` is the live display the context was made current on.
        let Some((w, h)) = (unsafe { xlib::geometry(x, self.display, self.drawable) }) else {
            return false;
        };
        let (w, h) = (w.max(1) as usize, h.max(1) as usize);
        if (self.gl.window_framebuffer().width(), self.gl.window_framebuffer().height()) != (w, h) {
            self.gl.resize(w, h);
        }
        true
    }

    /// Copy the front colour buffer into the drawable.
    fn present(&mut self, x: &Xlib) {
        let fb = &self.gl.window_framebuffer();
        let (w, h) = (fb.width(), fb.height());
        let stale = self.presenter.as_ref().is_some_and(|p| (p.drawable, p.width, p.height) != (self.drawable, w, h));
        if stale && let Some(p) = self.presenter.take() {
            p.release(x, self.display);
        }
        if self.presenter.is_none() {
            // SAFETY: the display is live and the drawable was checked to exist.
            self.presenter = unsafe { Presenter::new(x, self.display, self.drawable, &self.config, w, h) };
        }
        if let Some(p) = &mut self.presenter {
            // SAFETY: the image and GC belong to this display and drawable.
            unsafe {
                p.convert(x, self.display, self.gl.resolved_window_framebuffer().front(), &self.config);
                p.put(x, self.display);
            }
        }
    }

    /// Release what presenting holds on the X server.
    pub fn release_presenter(&mut self) {
        if let (Some(p), Some(x)) = (self.presenter.take(), xlib::xlib()) {
            p.release(x, self.display);
        }
    }
}

/// `glXMakeContextCurrent`: bind `ctx` (or release with null) on this thread.
///
/// # Safety
/// `dpy` is a live Xlib display; `ctx` is null or a live context from this module.
pub unsafe fn make_current(dpy: *mut Display, draw: Xid, read: Xid, ctx: *mut GlxContext) -> bool {
    if ctx.is_null() {
        if draw != 0 {
            return false; // BadMatch: a drawable needs a context
        }
        CURRENT.with(|c| c.set(std::ptr::null_mut()));
        let _ = crate::capi::set_current(std::ptr::null_mut());
        return true;
    }
    let Some(x) = xlib::xlib() else { return false };
    // SAFETY: live context (caller).
    let c = unsafe { &mut *ctx };
    if crate::capi::current_elsewhere(&c.gl) {
        return false; // BadAccess: current to another thread
    }
    let first_binding = c.drawable == 0;
    if c.drawable != draw {
        c.release_presenter();
    }
    c.display = dpy;
    c.drawable = draw;
    c.read_drawable = read;
    if !c.follow_drawable_size(x) {
        return false;
    }
    if first_binding {
        // GL: the viewport and scissor start as the first drawable's size.
        let (w, h) = (c.gl.window_framebuffer().width() as i32, c.gl.window_framebuffer().height() as i32);
        c.gl.state.viewport.rect = crate::state::raster::Rect { x: 0, y: 0, width: w, height: h };
        c.gl.state.raster.scissor = crate::state::raster::Rect { x: 0, y: 0, width: w, height: h };
    }
    if !crate::capi::set_current(&mut c.gl) {
        return false;
    }
    CURRENT.with(|cur| cur.set(ctx));
    true
}

/// Called before `glViewport`: follow a resized drawable.
pub fn revalidate() {
    let ctx = current();
    if ctx.is_null() {
        return;
    }
    if let Some(x) = xlib::xlib() {
        // SAFETY: a current context is live.
        unsafe { (*ctx).follow_drawable_size(x) };
    }
}

/// Called after `glFlush`/`glFinish`: show what was drawn into the front buffer.
pub fn after_flush() {
    let ctx = current();
    if ctx.is_null() {
        return;
    }
    // SAFETY: a current context is live and only this thread uses it.
    let c = unsafe { &mut *ctx };
    let draws_front = c.gl.state.raster.draw_buffer.plane(c.gl.window_framebuffer().double_buffered()).unwrap_or(true);
    if let (true, Some(x)) = (draws_front, xlib::xlib()) {
        c.present(x);
    }
}

/// `glXSwapBuffers` on the current context's drawable.
pub fn swap_buffers(drawable: Xid) {
    let ctx = current();
    if ctx.is_null() {
        return;
    }
    // SAFETY: as in `after_flush`.
    let c = unsafe { &mut *ctx };
    if c.drawable != drawable || !c.config.double {
        return; // GLX: no effect on a single-buffered drawable
    }
    c.gl.finish();
    c.gl.window_framebuffer_mut().swap_buffers();
    if let Some(x) = xlib::xlib() {
        c.present(x);
        c.follow_drawable_size(x);
    }
}

/// An `XImage` and a GC for one drawable and size: the pixels in shared
/// memory (MIT-SHM) when the server takes a segment, else gerel-owned and
/// sent through the socket.
struct Presenter {
    drawable: Xid,
    width: usize,
    height: usize,
    gc: *mut c_void,
    pixels: Pixels,
}

enum Pixels {
    Shared(SharedImage),
    /// An image over a `Vec` of gerel's.
    Owned(*mut XImage, Vec<u8>),
}

impl Presenter {
    /// # Safety
    /// `dpy` is live and `drawable` exists on it.
    unsafe fn new(x: &Xlib, dpy: *mut Display, drawable: Xid, config: &Config, w: usize, h: usize) -> Option<Self> {
        let v = &config.visual;
        // SAFETY: XCreateImage with no data only computes the layout; the GC
        // is created with default values.
        unsafe {
            let pixels = match SharedImage::new(x, dpy, v.visual, v.depth as u32, w as u32, h as u32) {
                Some(shared) => Pixels::Shared(shared),
                None => {
                    let image = (x.create_image)(
                        dpy,
                        v.visual,
                        v.depth as u32,
                        xlib::Z_PIXMAP,
                        0,
                        std::ptr::null_mut(),
                        w as u32,
                        h as u32,
                        32,
                        0,
                    );
                    if image.is_null() {
                        return None;
                    }
                    let mut data = vec![0u8; (*image).bytes_per_line.max(0) as usize * h];
                    (*image).data = data.as_mut_ptr().cast();
                    Pixels::Owned(image, data)
                }
            };
            let gc = (x.create_gc)(dpy, drawable, 0, std::ptr::null_mut());
            Some(Presenter { drawable, width: w, height: h, gc, pixels })
        }
    }

    fn image(&self) -> *mut XImage {
        match &self.pixels {
            Pixels::Shared(s) => s.image,
            Pixels::Owned(image, _) => *image,
        }
    }

    /// Fill the image from RGBA pixels (top row first) in the visual's format.
    ///
    /// # Safety
    /// `dpy` is the display the image was made on.
    unsafe fn convert(&mut self, x: &Xlib, dpy: *mut Display, rgba: &[[u8; 4]], config: &Config) {
        // SAFETY: the image is live; its layout fields are read only.
        let (bpp, stride, lsb) = unsafe {
            let i = &*self.image();
            (i.bits_per_pixel as usize, i.bytes_per_line as usize, i.byte_order == xlib::LSB_FIRST)
        };
        let data: &mut [u8] = match &mut self.pixels {
            Pixels::Shared(s) => {
                // SAFETY: the display is live (caller); after the wait the
                // server no longer reads the segment, which spans
                // `stride × height` bytes from `data`.
                unsafe {
                    s.wait(x, dpy);
                    std::slice::from_raw_parts_mut((*s.image).data.cast::<u8>(), stride * self.height)
                }
            }
            Pixels::Owned(_, data) => data,
        };
        let v = &config.visual;
        let bgrx = bpp == 32 && lsb && (v.red_mask, v.green_mask, v.blue_mask) == (0xff0000, 0xff00, 0xff);
        let channel = |mask: u64| (mask.trailing_zeros(), mask.count_ones().min(8));
        let (r, g, b) = (channel(v.red_mask), channel(v.green_mask), channel(v.blue_mask));
        let bytes = bpp / 8;
        for (row, src) in data.chunks_exact_mut(stride.max(1)).zip(rgba.chunks_exact(self.width.max(1))) {
            if bgrx {
                write_bgrx_row(row, src, 0xff);
                continue;
            }
            for (d, s) in row.chunks_exact_mut(bytes.max(1)).zip(src) {
                let put = |c: u8, (shift, bits): (u32, u32)| ((c as u64) >> (8 - bits)) << shift;
                let pixel = put(s[0], r) | put(s[1], g) | put(s[2], b);
                for (k, byte) in d.iter_mut().enumerate() {
                    let at = if lsb { k } else { bytes - 1 - k };
                    *byte = (pixel >> (8 * at)) as u8;
                }
            }
        }
    }

    /// # Safety
    /// `dpy` is the display the image and GC were made on.
    unsafe fn put(&mut self, x: &Xlib, dpy: *mut Display) {
        let (w, h) = (self.width as u32, self.height as u32);
        // SAFETY: image, GC and drawable are live on `dpy`.
        unsafe {
            match &mut self.pixels {
                Pixels::Shared(s) => s.put(x, dpy, self.drawable, self.gc, w, h),
                Pixels::Owned(image, _) => {
                    (x.put_image)(dpy, self.drawable, self.gc, *image, 0, 0, 0, 0, w, h);
                    (x.flush)(dpy);
                }
            }
        }
    }

    fn release(self, x: &Xlib, dpy: *mut Display) {
        // SAFETY: an owned image's data is gerel's Vec, detached before Xlib
        // frees the structure; the segment and the GC belong to `dpy`.
        unsafe {
            match self.pixels {
                Pixels::Shared(s) => s.release(x, dpy),
                Pixels::Owned(image, data) => {
                    (*image).data = std::ptr::null_mut();
                    if let Some(destroy) = (*image).destroy_image {
                        destroy(image);
                    }
                    drop(data);
                }
            }
            if !self.gc.is_null() {
                (x.free_gc)(dpy, self.gc);
            }
        }
    }
}

/// The display of the current context (`glXGetCurrentDisplay`).
pub fn current_display() -> *mut Display {
    let ctx = current();
    // SAFETY: a current context is live.
    if ctx.is_null() { std::ptr::null_mut() } else { unsafe { (*ctx).display } }
}

/// Make nothing current if `ctx` is current on this thread (before it is destroyed).
pub fn forget(ctx: *mut GlxContext) {
    if current() == ctx {
        CURRENT.with(|c| c.set(std::ptr::null_mut()));
        let _ = crate::capi::set_current(std::ptr::null_mut());
    }
}

/// The `GLXFBConfig` value of a configuration.
pub fn config_ptr(c: &'static Config) -> *mut c_void {
    (c as *const Config).cast_mut().cast()
}

/// `glXSelectEvent` masks by drawable. gerel has no pbuffers, so the only GLX
/// event (`GLX_PBUFFER_CLOBBER`) never happens; the mask is kept to be read back.
static SELECTED_EVENTS: Mutex<Vec<(Xid, std::ffi::c_ulong)>> = Mutex::new(Vec::new());

/// Record the GLX events selected for `drawable`.
pub fn select_events(drawable: Xid, mask: std::ffi::c_ulong) {
    let mut all = SELECTED_EVENTS.lock().unwrap_or_else(|e| e.into_inner());
    all.retain(|&(d, _)| d != drawable);
    all.push((drawable, mask));
}

/// The GLX events selected for `drawable` (none by default).
pub fn selected_events(drawable: Xid) -> std::ffi::c_ulong {
    let all = SELECTED_EVENTS.lock().unwrap_or_else(|e| e.into_inner());
    all.iter().find(|&&(d, _)| d == drawable).map_or(0, |&(_, m)| m)
}
