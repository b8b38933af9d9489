//! GLUT's windows, callbacks and main loop, independent of what renders: a
//! [`Backend`] supplies contexts (gerel's own, or Mesa's through OSMesa for the
//! reference build), a [`Surface`] receives presented frames.
//!
//! Callbacks are C function pointers that may call back into GLUT, so the state
//! is never borrowed while one runs: every step takes the state, copies out
//! what it needs, releases it, then calls.

use super::compose::{Canvas, Placement};
use super::consts::*;
use super::menu::Menus;
use super::popup::{MenuCall, OpenMenu};
use super::surface::headless::{PngSurface, SubWindowSurface};
use super::surface::keys::{self, GlutKey};
use super::surface::{self, Display, Frame, Surface, WindowEvent};
use crate::gl::Gl;
use crate::raster::framebuffer::MULTISAMPLE_SAMPLES;
use std::ffi::c_int;
use std::path::PathBuf;
use std::rc::Rc;
use std::time::{Duration, Instant};

pub use super::callback::{Callback, IntFn, IntIntFn, KeyboardFn, VoidFn};
/// Special keys: `void (*)(int key, int x, int y)`.
pub type SpecialFn = super::callback::Int3Fn;
/// Mouse buttons and wheel: `void (*)(int, int, int x, int y)`.
pub type MouseFn = super::callback::Int4Fn;

/// The screen headless GLUT reports (`GLUT_SCREEN_WIDTH`, `_HEIGHT`; game mode's size).
pub(super) const HEADLESS_SCREEN: (c_int, c_int) = (1920, 1080);

/// The pointer's buttons headless (`GLUT_NUM_MOUSE_BUTTONS`): no X server to
/// ask, so the three of the GLUT specification's mouse.
const HEADLESS_MOUSE_BUTTONS: c_int = 3;

/// Simulated time per main-loop turn in headless mode (a 62.5 Hz frame clock).
pub const FRAME_MS: u64 = 16;

/// What renders for GLUT (`Default`: `glutExit` starts GLUT afresh on it).
pub trait Backend: Default {
    /// One window's GL context.
    type Context;
    /// Make a context with a `width`×`height` drawable, with a back buffer
    /// when `double` (`GLUT_DOUBLE`), `samples` per pixel (`GLUT_MULTISAMPLE`;
    /// 0: single-sample), an alpha channel when `alpha` (`GLUT_ALPHA`), an
    /// accumulation buffer when `accum` (`GLUT_ACCUM`).
    fn create_context(
        &mut self,
        width: usize,
        height: usize,
        double: bool,
        samples: usize,
        alpha: bool,
        accum: bool,
    ) -> Option<Self::Context>;
    /// Make `ctx` current on this thread.
    fn make_current(&mut self, ctx: &mut Self::Context);
    /// Give `ctx` a new drawable size (contents lost).
    fn resize(&mut self, ctx: &mut Self::Context, width: usize, height: usize);
    /// Hand `show` what the window shows (the front colour buffer).
    fn with_frame(&mut self, ctx: &mut Self::Context, show: &mut dyn FnMut(Frame<'_>));
    /// `glutSwapBuffers`: the back buffer becomes the front (nothing for a
    /// context without one).
    fn swap_buffers(&mut self, _ctx: &mut Self::Context) {}
    /// `ctx` is about to be dropped: stop it being current anywhere.
    fn destroy(&mut self, _ctx: &mut Self::Context) {}
    /// The GL commands of `ctx` (it must be current).
    fn gl<'a>(&'a mut self, ctx: &'a mut Self::Context) -> &'a mut dyn Gl;
}

/// A window's callbacks.
#[derive(Clone, Copy, Default)]
#[allow(missing_docs)]
pub struct Callbacks {
    pub display: Option<VoidFn>,
    pub reshape: Option<IntIntFn>,
    pub keyboard: Option<KeyboardFn>,
    pub keyboard_up: Option<KeyboardFn>,
    pub special: Option<SpecialFn>,
    pub special_up: Option<SpecialFn>,
    pub mouse: Option<MouseFn>,
    pub motion: Option<IntIntFn>,
    pub passive_motion: Option<IntIntFn>,
    pub visibility: Option<IntFn>,
    pub entry: Option<IntFn>,
    pub close: Option<VoidFn>,
    /// `glutMouseWheelFunc`: (wheel, direction, x, y).
    pub mouse_wheel: Option<MouseFn>,
    pub position: Option<IntIntFn>,
    pub window_status: Option<IntFn>,
    /// `glutInitContextFunc`: called once, before the window's first display.
    pub init_context: Option<VoidFn>,
    /// `glutAppStatusFunc`: kept, never called (freeglut calls it only on
    /// mobile systems, when the application is paused or resumed).
    pub app_status: Option<IntFn>,
    /// `glutOverlayDisplayFunc`: kept, never called (no window has an
    /// overlay, as none has in freeglut).
    pub overlay_display: Option<VoidFn>,
}

/// One GLUT window.
pub struct Window<C> {
    /// GLUT's window id (1, 2, ...).
    pub id: c_int,
    /// Title.
    pub title: String,
    /// The window this is a sub-window of (`glutCreateSubWindow`).
    pub parent: Option<c_int>,
    /// Size of the drawable.
    pub size: (c_int, c_int),
    /// Position (as requested; headless has no screen): on the screen, or
    /// for a sub-window in its parent's pixels, y down.
    pub position: (c_int, c_int),
    /// Mapped (`glutShowWindow`, the default) or not (`glutHideWindow`):
    /// a hidden window is not displayed, nor composed into its parent.
    pub shown: bool,
    /// A size requested by `glutReshapeWindow`, applied at the next loop turn.
    pub pending_size: Option<(c_int, c_int)>,
    /// `GLUT_DOUBLE`.
    pub double_buffered: bool,
    /// Samples per pixel (`GLUT_MULTISAMPLE`), 0 if single-sample.
    pub samples: usize,
    /// The colour buffer has alpha bits (`GLUT_ALPHA`).
    pub alpha: bool,
    /// The window has an accumulation buffer (`GLUT_ACCUM`).
    pub accum: bool,
    /// Callbacks.
    pub callbacks: Callbacks,
    /// The input devices' callbacks (kept, never called: no such device here).
    pub devices: super::devices::DeviceCallbacks,
    /// A redisplay is posted.
    pub redisplay: bool,
    /// Reshape (and visibility) have been sent.
    pub mapped: bool,
    /// Last visibility reported to the visibility callback.
    pub visible: bool,
    /// Last `GLUT_HIDDEN` … `GLUT_FULLY_COVERED` reported to the window-status callback.
    pub status: Option<c_int>,
    /// `glutSetWindowData`.
    pub user_data: usize,
    /// `glutIgnoreKeyRepeat`.
    pub ignore_key_repeat: bool,
    /// A key release was an auto-repeat: drop the press that follows.
    key_repeating: bool,
    /// Position and size to return to when leaving full screen.
    pub windowed_geometry: Option<((c_int, c_int), (c_int, c_int))>,
    /// `glutSetCursor`.
    pub cursor: c_int,
    /// `glutAttachMenu`: the menu each of the left, middle and right buttons
    /// opens (0: none).
    pub menu_buttons: [c_int; 3],
    /// `glutSetVertexAttribCoord3`, `…Normal`, `…TexCoord2` (−1: none):
    /// where freeglut would feed its shapes to a GL 2 program's shader. Kept
    /// only: gerel has no shaders, and its shapes always go through the
    /// fixed-function arrays.
    pub shape_attributes: [c_int; 3],
    /// The GL context.
    pub context: C,
    surface: Box<dyn Surface>,
}

struct Timer {
    due: u64,
    sequence: u64,
    func: IntFn,
    value: c_int,
}

/// All of GLUT's state.
pub struct Glut<B: Backend> {
    /// What renders.
    pub backend: B,
    windows: Vec<Window<B::Context>>,
    current: Option<c_int>,
    /// The next window id (freeglut's menus take one each too).
    pub(super) next_id: c_int,
    /// Every menu, and the current one.
    pub menus: Menus,
    /// The open pop-up menus: the one a button opened, then each sub-menu.
    pub(super) open_menus: Vec<OpenMenu<B::Context>>,
    /// The window whose button opened them.
    pub(super) menu_parent: Option<c_int>,
    /// `glutInitDisplayMode`.
    pub display_mode: u32,
    /// `glutInitWindowSize`.
    pub init_size: (c_int, c_int),
    /// `glutInitWindowPosition`.
    pub init_position: (c_int, c_int),
    /// `glutInit` was called.
    pub initialized: bool,
    /// The program name from `argv[0]`, for the default output file.
    pub program: String,
    idle: Option<VoidFn>,
    timers: Vec<Timer>,
    timer_sequence: u64,
    clock_ms: u64,
    /// Headless main-loop turns run.
    turns: u64,
    leave: bool,
    /// `GLUT_ACTION_ON_WINDOW_CLOSE`.
    pub action_on_close: u32,
    /// `GLUT_STROKE_FONT_DRAW_JOIN_DOTS`: `glutStrokeCharacter` draws each
    /// strip's vertices as points too.
    pub stroke_join_dots: bool,
    /// `glutInit`'s `-display`.
    pub display_name: Option<String>,
    /// The X display windows open on; `None` while headless.
    pub(super) x11: Option<Rc<Display>>,
    /// Whether a display has been looked for (once, at the first window).
    window_system_chosen: bool,
    /// Start of the real clock (windowed programs).
    started: Instant,
    /// `glutGetModifiers` while an input callback runs.
    pub modifiers: Option<c_int>,
    /// `glutSetKeyRepeat`.
    pub key_repeat: u32,
    /// `glutInitContextVersion` (major, minor), `glutInitContextFlags`, `glutInitContextProfile`:
    /// kept for `glutGet`; every context is GL 1.3 compatibility whatever is asked.
    pub context_request: (c_int, c_int, c_int, c_int),
    /// `GEREL_BENCH`: the benchmark drives the headless loop ([`bench_loop`]),
    /// so frames are not presented (no PNG per frame).
    bench: bool,
    /// The joysticks freeglut would have opened (none here).
    pub joysticks: super::devices::Joysticks,
    /// Whether a spaceball was looked for.
    pub spaceball: super::devices::Spaceball,
    /// `glutGameModeString`.
    pub game_mode: super::devices::GameModeRequest,
    /// The game-mode window, while in game mode.
    pub game_mode_window: Option<c_int>,
}

impl<B: Backend> Glut<B> {
    /// GLUT before `glutInit`.
    pub fn new(backend: B) -> Self {
        Glut {
            backend,
            windows: Vec::new(),
            current: None,
            next_id: 1,
            menus: Menus::default(),
            open_menus: Vec::new(),
            menu_parent: None,
            display_mode: GLUT_RGBA | GLUT_SINGLE,
            init_size: (300, 300),
            init_position: (-1, -1),
            initialized: false,
            program: "gerel".into(),
            idle: None,
            timers: Vec::new(),
            timer_sequence: 0,
            clock_ms: 0,
            turns: 0,
            leave: false,
            action_on_close: GLUT_ACTION_EXIT,
            stroke_join_dots: false,
            display_name: None,
            x11: None,
            window_system_chosen: false,
            started: Instant::now(),
            modifiers: None,
            // freeglut's initial fgState.KeyRepeat (glutDeviceGet(GLUT_DEVICE_KEY_REPEAT)).
            key_repeat: GLUT_KEY_REPEAT_ON,
            context_request: (1, 0, 0, 0),
            bench: false,
            joysticks: Default::default(),
            spaceball: Default::default(),
            game_mode: Default::default(),
            game_mode_window: None,
        }
    }

    fn window_index(&self, id: c_int) -> Option<usize> {
        self.windows.iter().position(|w| w.id == id)
    }

    /// The current window.
    pub fn current_window(&mut self) -> Option<&mut Window<B::Context>> {
        let i = self.window_index(self.current?)?;
        self.windows.get_mut(i)
    }

    /// The window with `id`.
    pub fn window(&mut self, id: c_int) -> Option<&mut Window<B::Context>> {
        let i = self.window_index(id)?;
        self.windows.get_mut(i)
    }

    /// Ids of all windows in the order freeglut visits them: each top-level
    /// window (in creation order) followed by its sub-windows, depth first.
    pub fn window_ids(&self) -> Vec<c_int> {
        let mut ids = Vec::with_capacity(self.windows.len());
        for top in self.windows.iter().filter(|w| w.parent.is_none()) {
            self.push_tree(top.id, &mut ids);
        }
        ids
    }

    /// `id` and its sub-windows, depth first, onto `ids`.
    fn push_tree(&self, id: c_int, ids: &mut Vec<c_int>) {
        ids.push(id);
        for child in self.children(id) {
            self.push_tree(child, ids);
        }
    }

    /// The sub-windows of `id`, in creation order.
    fn children(&self, id: c_int) -> Vec<c_int> {
        self.windows.iter().filter(|w| w.parent == Some(id)).map(|w| w.id).collect()
    }

    /// The top-level window `id` is in (itself, if top-level).
    fn top_level_of(&self, mut id: c_int) -> c_int {
        while let Some(parent) = self.windows.iter().find(|w| w.id == id).and_then(|w| w.parent) {
            id = parent;
        }
        id
    }

    /// Whether window `id` and every window it is inside are shown.
    fn showing(&self, mut id: c_int) -> bool {
        loop {
            match self.windows.iter().find(|w| w.id == id) {
                Some(w) if w.shown => match w.parent {
                    Some(p) => id = p,
                    None => return true,
                },
                _ => return false,
            }
        }
    }

    /// The current window's id, or 0.
    pub fn current_id(&self) -> c_int {
        self.current.unwrap_or(0)
    }

    fn output_path(&self, id: c_int) -> PathBuf {
        let base = std::env::var_os("GEREL_OUTPUT")
            .map(PathBuf::from)
            .unwrap_or_else(|| PathBuf::from(format!("{}.png", self.program)));
        if id == 1 {
            return base;
        }
        let stem = base.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        base.with_file_name(format!("{stem}-{id}.png"))
    }

    /// The display to open windows on, chosen at the first window: X11 when
    /// `DISPLAY` is reachable (unless `GEREL_HEADLESS`), else headless.
    fn window_system(&mut self) -> Option<Rc<Display>> {
        if !self.window_system_chosen {
            self.window_system_chosen = true;
            self.x11 = surface::open_display(self.display_name.as_deref());
            self.started = Instant::now();
        }
        self.x11.clone()
    }

    /// Windows are on a display (not headless).
    pub fn windowed(&self) -> bool {
        self.x11.is_some()
    }

    /// Milliseconds since GLUT started: real time with a display, the
    /// deterministic frame clock headless.
    pub fn now_ms(&self) -> u64 {
        match self.x11 {
            Some(_) => self.started.elapsed().as_millis() as u64,
            None => self.clock_ms,
        }
    }

    /// `glutCreateWindow`: a window of the initial size, made current; 0 on failure.
    pub fn create_window(&mut self, title: &str) -> c_int {
        let size = (self.init_size.0.clamp(1, 16384), self.init_size.1.clamp(1, 16384));
        self.open_window(title, None, self.init_position, size)
    }

    /// `glutCreateSubWindow`: a window inside window `parent`, at (x, y) of
    /// its pixels (y down), `width`×`height`, made current; 0 if there is no
    /// such parent. As freeglut reads them, a negative x or y counts from the
    /// parent's right or bottom edge, and a negative width or height leaves
    /// that many pixels of the parent beyond the sub-window — of the size the
    /// parent last reported to its reshape callback: freeglut learns a
    /// window's size from the window system's first configure event, so a
    /// parent not yet shown by the main loop counts as 0×0.
    pub fn create_sub_window(&mut self, parent: c_int, x: c_int, y: c_int, width: c_int, height: c_int) -> c_int {
        let Some(parent_size) = self.window(parent).map(|w| if w.mapped { w.size } else { (0, 0) }) else {
            return 0;
        };
        // freeglut's glutCreateSubWindow (without GLUT_ALLOW_NEGATIVE_WINDOW_POSITION).
        let place = |mut at: c_int, mut len: c_int, parent_len: c_int| {
            if at < 0 {
                at = parent_len.saturating_add(at);
                if len > 0 {
                    at = at.saturating_sub(len);
                }
            }
            if len < 0 {
                len = parent_len.saturating_sub(at).saturating_add(len);
            }
            if len < 0 {
                at = at.saturating_add(len);
                len = len.saturating_neg();
            }
            (at, len)
        };
        let ((x, width), (y, height)) = (place(x, width, parent_size.0), place(y, height, parent_size.1));
        self.open_window("", Some(parent), (x, y), (width.clamp(1, 16384), height.clamp(1, 16384)))
    }

    /// A new window (of `parent`, or top-level) with the initial display
    /// mode, made current; its id, or 0 on failure.
    fn open_window(
        &mut self,
        title: &str,
        parent: Option<c_int>,
        position: (c_int, c_int),
        size: (c_int, c_int),
    ) -> c_int {
        let (w, h) = size;
        let double = self.display_mode & GLUT_DOUBLE != 0;
        // freeglut asks for 4 samples by default; gerel's multisample windows have them.
        let samples = if self.display_mode & GLUT_MULTISAMPLE != 0 { MULTISAMPLE_SAMPLES } else { 0 };
        let accum = self.display_mode & GLUT_ACCUM != 0;
        // GLUT_RGBA is GLUT_RGB (0): as with freeglut, only GLUT_ALPHA asks
        // for alpha bits.
        let alpha = self.display_mode & GLUT_ALPHA != 0;
        let Some(mut context) = self.backend.create_context(w as usize, h as usize, double, samples, alpha, accum)
        else {
            super::messages::error(&format!("gerel: cannot create a {w}x{h} GL context"));
            return 0;
        };
        self.backend.make_current(&mut context);
        let id = self.next_id;
        self.next_id += 1;
        let display = self.window_system();
        let surface = match parent {
            None => display.and_then(|d| d.create_window(title, (w, h), position)),
            Some(p) => {
                let native = self.window(p).and_then(|w| w.surface.native_id());
                match (display, native) {
                    (Some(d), Some(native)) => d.create_child(native, position, (w, h)),
                    _ => Some(Box::new(SubWindowSurface) as Box<dyn Surface>),
                }
            }
        };
        let surface = surface.unwrap_or_else(|| Box::new(PngSurface::new(self.output_path(id))));
        self.windows.push(Window {
            id,
            title: title.to_string(),
            parent,
            size: (w, h),
            position,
            shown: true,
            pending_size: None,
            double_buffered: double,
            samples,
            alpha,
            accum,
            callbacks: Callbacks::default(),
            redisplay: true,
            mapped: false,
            visible: false,
            status: None,
            user_data: 0,
            ignore_key_repeat: false,
            devices: Default::default(),
            key_repeating: false,
            windowed_geometry: None,
            cursor: GLUT_CURSOR_INHERIT as c_int,
            menu_buttons: [0; 3],
            shape_attributes: [-1; 3],
            context,
            surface,
        });
        self.current = Some(id);
        id
    }

    /// `glutDestroyWindow`: the window and its sub-windows (theirs first).
    pub fn destroy_window(&mut self, id: c_int) {
        for child in self.children(id) {
            self.destroy_window(child);
        }
        if self.menu_parent == Some(id) {
            // Its menus close with it (no status callback: the window is gone).
            let _ = self.close_menus();
        }
        if self.game_mode_window == Some(id) {
            self.game_mode_window = None;
        }
        if let Some(i) = self.window_index(id) {
            let mut w = self.windows.remove(i);
            self.backend.destroy(&mut w.context);
            if self.current == Some(id) {
                self.current = None;
            }
        }
    }

    /// The screen game mode can use (see `GameModeRequest::fit`): the X
    /// screen's size if the server has XFree86-VidMode (Debian's freeglut
    /// is built with it and without XRandR), none without (Xvfb), the
    /// headless screen's; the display opened if none was yet (game mode may come
    /// before any window).
    fn game_mode_screen(&mut self) -> Option<(c_int, c_int)> {
        match self.window_system() {
            Some(d) => d.has_vidmode().then(|| d.screen_size()),
            None => Some(HEADLESS_SCREEN),
        }
    }

    /// `glutDeviceGet`: −1 with a warning for a query freeglut does not know.
    pub fn device_get(&mut self, what: u32) -> c_int {
        let mouse_buttons = self.window_system().map_or(HEADLESS_MOUSE_BUTTONS, |d| d.pointer_buttons());
        let window = self.current_window().map(|w| (w.devices.joystick_poll_rate, w.ignore_key_repeat));
        let query = super::devices::DeviceQuery { window, key_repeat: self.key_repeat, mouse_buttons };
        super::devices::device_get(what, &mut self.joysticks, &mut self.spaceball, &query).unwrap_or_else(|| {
            super::messages::warning(&format!("gerel: glutDeviceGet(): missing enum handle {what}"));
            -1
        })
    }

    /// `glutEnterGameMode`: a full-screen window titled "FREEGLUT" of the
    /// requested size, which must be the screen's (gerel switches no display
    /// mode); its id, or 0 with a warning. A game-mode window already open
    /// is replaced.
    pub fn enter_game_mode(&mut self) -> c_int {
        if let Some(old) = self.game_mode_window.take() {
            self.destroy_window(old);
        }
        let screen = self.game_mode_screen();
        if !self.game_mode.fit(screen) {
            super::messages::warning("gerel: failed to change screen settings (gerel switches no display mode)");
            return 0;
        }
        let saved = (self.init_size, self.init_position);
        (self.init_size, self.init_position) = ((self.game_mode.width, self.game_mode.height), (0, 0));
        let id = self.create_window("FREEGLUT");
        (self.init_size, self.init_position) = saved;
        if id != 0 {
            self.set_full_screen(true);
            self.game_mode_window = Some(id);
        }
        id
    }

    /// `glutLeaveGameMode`: the game-mode window closes.
    pub fn leave_game_mode(&mut self) {
        if let Some(id) = self.game_mode_window.take() {
            self.destroy_window(id);
        }
    }

    /// `glutGameModeGet`: −1 with a warning for an unknown query.
    pub fn game_mode_get(&mut self, what: u32) -> c_int {
        match what {
            GLUT_GAME_MODE_ACTIVE | GLUT_GAME_MODE_DISPLAY_CHANGED => self.game_mode_window.is_some() as c_int,
            GLUT_GAME_MODE_POSSIBLE => {
                let screen = self.game_mode_screen();
                self.game_mode.fit(screen) as c_int
            }
            GLUT_GAME_MODE_WIDTH => self.game_mode.width,
            GLUT_GAME_MODE_HEIGHT => self.game_mode.height,
            GLUT_GAME_MODE_PIXEL_DEPTH => self.game_mode.depth,
            GLUT_GAME_MODE_REFRESH_RATE => self.game_mode.refresh,
            _ => {
                super::messages::warning(&format!("gerel: Unknown gamemode get: {what}"));
                -1
            }
        }
    }

    /// `glutSetWindow`: make window `id` and its context current.
    pub fn set_window(&mut self, id: c_int) {
        let Some(i) = self.window_index(id) else { return };
        let ctx = &mut self.windows[i].context;
        self.backend.make_current(ctx);
        self.current = Some(id);
    }

    /// `glutSwapBuffers` on the current window: swap, then show the new front.
    pub fn swap_current(&mut self) {
        let Some(i) = self.current.and_then(|id| self.window_index(id)) else { return };
        if self.windows[i].double_buffered {
            self.backend.swap_buffers(&mut self.windows[i].context);
        }
        self.present_current();
    }

    /// Present the current window's frame to its surface — headless, a
    /// window with sub-windows or inside one presents its whole tree.
    pub fn present_current(&mut self) {
        let Some(i) = self.current.and_then(|id| self.window_index(id)).filter(|_| !self.bench) else { return };
        let id = self.windows[i].id;
        let in_tree = self.windows[i].parent.is_some() || self.windows.iter().any(|w| w.parent == Some(id));
        if self.x11.is_none() && in_tree {
            return self.present_tree(self.top_level_of(id));
        }
        let w = &mut self.windows[i];
        self.backend.with_frame(&mut w.context, &mut |frame| w.surface.present(frame));
    }

    /// Present top-level window `top` headless with its shown sub-windows'
    /// front buffers over it, as an X server shows them.
    fn present_tree(&mut self, top: c_int) {
        let Some(t) = self.window_index(top) else { return };
        let size = self.windows[t].size;
        let mut canvas = Canvas::new(size.0 as usize, size.1 as usize);
        let mut ids = Vec::new();
        self.push_tree(top, &mut ids);
        for id in ids {
            let (Some(i), Some(at)) = (self.window_index(id), self.placement(id)) else { continue };
            if !self.showing(id) {
                continue;
            }
            let Glut { backend, windows, .. } = self;
            backend.with_frame(&mut windows[i].context, &mut |frame| canvas.paint(frame, at));
        }
        self.windows[t].surface.present(canvas.frame());
    }

    /// Where window `id` shows in its top-level window.
    fn placement(&self, id: c_int) -> Option<Placement> {
        let w = self.windows.iter().find(|w| w.id == id)?;
        match w.parent {
            None => Some(Placement::top(w.size)),
            Some(p) => Some(self.placement(p)?.child(w.position, w.size)),
        }
    }

    /// Whether window `id` may be displayed, as freeglut decides: with a
    /// display, unless the server reported it fully covered (a sub-window
    /// wholly outside its parent is); headless, unless it is a sub-window
    /// wholly outside its ancestors. (Headless, siblings are not taken to
    /// cover one another.)
    fn uncovered(&self, id: c_int) -> bool {
        match self.windows.iter().find(|w| w.id == id) {
            Some(w) if self.x11.is_some() => w.visible,
            Some(_) => self.placement(id).is_some_and(|p| !p.is_hidden()),
            None => false,
        }
    }

    /// `glutShowWindow` (`shown`) / `glutHideWindow` of the current window:
    /// a window shown again is displayed again; headless, the parent of a
    /// sub-window shown or hidden displays again (the area was exposed).
    pub fn show_window(&mut self, shown: bool) {
        let Some(w) = self.current_window() else { return };
        if w.shown == shown {
            return;
        }
        w.shown = shown;
        w.redisplay |= shown;
        w.surface.set_shown(shown);
        let parent = w.parent;
        self.expose_parent(parent);
    }

    /// Headless, a sub-window moved, resized, shown or hidden uncovers part
    /// of its parent, which (as an X server asks with an exposure) displays
    /// again; with a display the server reports it.
    fn expose_parent(&mut self, parent: Option<c_int>) {
        if self.x11.is_none()
            && let Some(p) = parent.and_then(|p| self.window(p))
        {
            p.redisplay = true;
        }
    }

    /// `glutSetWindowTitle`.
    pub fn set_title(&mut self, title: &str) {
        if let Some(w) = self.current_window() {
            w.title = title.to_string();
            w.surface.set_title(title);
        }
    }

    /// `glutReshapeWindow`: asked of the window system, or applied at the next turn.
    pub fn reshape_window(&mut self, width: c_int, height: c_int) {
        let Some(w) = self.current_window() else { return };
        if !w.surface.request_size(width, height) {
            w.pending_size = Some((width, height));
            let parent = w.parent;
            self.expose_parent(parent);
        }
    }

    /// `glutPositionWindow`.
    pub fn position_window(&mut self, x: c_int, y: c_int) {
        let Some(w) = self.current_window() else { return };
        if !w.surface.request_position(x, y) && w.position != (x, y) {
            w.position = (x, y);
            let parent = w.parent;
            self.expose_parent(parent);
        }
    }

    /// `glutFullScreen` (`on`) and `glutLeaveFullScreen`: the window covers the
    /// screen, or returns to where it was.
    pub fn set_full_screen(&mut self, on: bool) {
        let screen = (self.get(GLUT_SCREEN_WIDTH), self.get(GLUT_SCREEN_HEIGHT));
        let Some(w) = self.current_window() else { return };
        if on == w.windowed_geometry.is_some() {
            return;
        }
        let (position, size) = match on {
            true => {
                w.windowed_geometry = Some((w.position, w.size));
                ((0, 0), screen)
            }
            false => w.windowed_geometry.take().unwrap_or((w.position, w.size)),
        };
        if !w.surface.set_full_screen(on, position, size) {
            w.pending_size = Some(size);
            w.position = position;
        }
    }

    /// `glutFullScreenToggle`.
    pub fn toggle_full_screen(&mut self) {
        let on = self.current_window().is_some_and(|w| w.windowed_geometry.is_none());
        self.set_full_screen(on);
    }

    /// Run `f` on the current window's surface (requests to the window system).
    pub fn with_surface(&mut self, f: impl FnOnce(&mut dyn Surface)) {
        if let Some(w) = self.current_window() {
            f(&mut *w.surface);
        }
    }

    /// `glutExit`: every window closed and GLUT back to its state before `glutInit`.
    pub fn exit(&mut self) {
        for id in self.window_ids() {
            self.destroy_window(id);
        }
        *self = Glut::new(std::mem::take(&mut self.backend));
    }

    /// `glutTimerFunc`.
    pub fn add_timer(&mut self, ms: u32, func: IntFn, value: c_int) {
        self.timer_sequence += 1;
        self.timers.push(Timer { due: self.now_ms() + ms as u64, sequence: self.timer_sequence, func, value });
    }

    /// `glutIdleFunc`.
    pub fn set_idle(&mut self, f: Option<VoidFn>) {
        self.idle = f;
    }

    /// `glutLeaveMainLoop`.
    pub fn leave_main_loop(&mut self) {
        self.leave = true;
    }

    /// `glutGet`.
    pub fn get(&mut self, query: u32) -> c_int {
        let mode = self.display_mode;
        let win = self.current_window().map(|w| (w.size, w.position, w.double_buffered, w.samples));
        let (size, pos, double, _) = win.unwrap_or(((0, 0), (0, 0), false, 0));
        let (alpha, accum) = self.current_window().map_or((false, false), |w| (w.alpha, w.accum));
        let screen = self.x11.as_ref().map_or(HEADLESS_SCREEN, |d| d.screen_size());
        let parent = self.current_window().and_then(|w| w.parent);
        let children = self.current.map_or(0, |id| self.children(id).len() as c_int);
        // A sub-window's position is in its parent's pixels, and may be negative.
        let pos = if parent.is_some() { pos } else { (pos.0.max(0), pos.1.max(0)) };
        match query {
            GLUT_WINDOW_X => pos.0,
            GLUT_WINDOW_Y => pos.1,
            GLUT_WINDOW_WIDTH => size.0,
            GLUT_WINDOW_HEIGHT => size.1,
            GLUT_WINDOW_BUFFER_SIZE => 24 + 8 * alpha as c_int,
            GLUT_WINDOW_RED_SIZE | GLUT_WINDOW_GREEN_SIZE | GLUT_WINDOW_BLUE_SIZE => 8,
            GLUT_WINDOW_ALPHA_SIZE => 8 * alpha as c_int,
            GLUT_WINDOW_ACCUM_RED_SIZE
            | GLUT_WINDOW_ACCUM_GREEN_SIZE
            | GLUT_WINDOW_ACCUM_BLUE_SIZE
            | GLUT_WINDOW_ACCUM_ALPHA_SIZE => 16 * accum as c_int,
            GLUT_WINDOW_DEPTH_SIZE => 24,
            GLUT_WINDOW_STENCIL_SIZE => 8,
            GLUT_WINDOW_DOUBLEBUFFER => double as c_int,
            GLUT_WINDOW_RGBA => 1,
            GLUT_WINDOW_NUM_SAMPLES => win.map_or(0, |w| w.3 as c_int),
            GLUT_WINDOW_PARENT => parent.unwrap_or(0),
            GLUT_WINDOW_NUM_CHILDREN => children,
            GLUT_WINDOW_STEREO => 0,
            GLUT_SCREEN_WIDTH => screen.0,
            GLUT_SCREEN_HEIGHT => screen.1,
            GLUT_INIT_WINDOW_X => self.init_position.0,
            GLUT_INIT_WINDOW_Y => self.init_position.1,
            GLUT_INIT_WINDOW_WIDTH => self.init_size.0,
            GLUT_INIT_WINDOW_HEIGHT => self.init_size.1,
            GLUT_INIT_DISPLAY_MODE => mode as c_int,
            GLUT_DISPLAY_MODE_POSSIBLE => 1,
            GLUT_ELAPSED_TIME => self.now_ms().min(i32::MAX as u64) as c_int,
            GLUT_INIT_STATE => self.initialized as c_int,
            GLUT_ACTION_ON_WINDOW_CLOSE => self.action_on_close as c_int,
            GLUT_STROKE_FONT_DRAW_JOIN_DOTS => self.stroke_join_dots as c_int,
            GLUT_MENU_NUM_ITEMS => self.menus.get(self.menus.current).map_or(0, |m| m.entries.len() as c_int),
            GLUT_VERSION => 30400,
            GLUT_FULL_SCREEN => self.current_window().is_some_and(|w| w.windowed_geometry.is_some()) as c_int,
            GLUT_WINDOW_CURSOR => self.current_window().map_or(0, |w| w.cursor),
            GLUT_INIT_MAJOR_VERSION => self.context_request.0,
            GLUT_INIT_MINOR_VERSION => self.context_request.1,
            GLUT_INIT_FLAGS => self.context_request.2,
            GLUT_INIT_PROFILE => self.context_request.3,
            _ => -1,
        }
    }
}

/// Access to the one GLUT state of a library build.
pub trait GlutHandle: 'static {
    /// The backend of this build.
    type B: Backend;
    /// Run `f` on the state; `None` if GLUT is busy (a re-entrant call).
    fn with<R>(f: impl FnOnce(&mut Glut<Self::B>) -> R) -> Option<R>;
}

/// The number of main-loop turns to run headless (`GEREL_FRAMES`, default 1).
pub fn headless_frames() -> u64 {
    std::env::var("GEREL_FRAMES").ok().and_then(|s| s.trim().parse().ok()).filter(|&n| n > 0).unwrap_or(1)
}

/// Map the windows that have not been shown yet, and apply pending
/// `glutReshapeWindow` sizes: resize, reshape (or the default viewport), then
/// visibility for a first showing.
fn map_new_windows<H: GlutHandle>() {
    let ids = H::with(|g| g.window_ids()).unwrap_or_default();
    for id in ids {
        let todo = H::with(|g| {
            g.set_window(id);
            let Glut { backend, windows, .. } = g;
            let w = windows.iter_mut().find(|w| w.id == id)?;
            let resized = w.pending_size.take().filter(|&s| s != w.size);
            if w.mapped && resized.is_none() {
                return None;
            }
            if let Some((pw, ph)) = resized {
                w.size = (pw.clamp(1, 16384), ph.clamp(1, 16384));
                w.redisplay = true;
                backend.resize(&mut w.context, w.size.0 as usize, w.size.1 as usize);
            }
            let first = !w.mapped;
            w.mapped = true;
            // Shown now, unless the window system has already said how much
            // of it shows (a sub-window wholly outside its parent: covered).
            w.visible |= first && w.status.is_none();
            if w.callbacks.reshape.is_none() {
                backend.gl(&mut w.context).viewport(0, 0, w.size.0, w.size.1);
            }
            Some((w.size, w.callbacks, first))
        })
        .flatten();
        if let Some((size, cbs, first)) = todo {
            if let Some(reshape) = cbs.reshape {
                reshape.call(size.0, size.1);
            }
            if let (true, Some(vis)) = (first, cbs.visibility) {
                vis.call(GLUT_VISIBLE as c_int);
            }
            // freeglut's first work on a window, before its first display.
            if let (true, Some(init)) = (first, cbs.init_context) {
                init.call();
            }
        }
    }
}

/// Call display for every window with a redisplay posted.
fn display_pending<H: GlutHandle>() {
    let ids = H::with(|g| g.window_ids()).unwrap_or_default();
    for id in ids {
        let todo = H::with(|g| {
            let showing = g.showing(id) && g.uncovered(id);
            let w = g.window(id)?;
            if !w.redisplay {
                return None;
            }
            // As freeglut: a redisplay posted to a hidden window is dropped
            // (showing it posts one).
            w.redisplay = false;
            if !showing {
                return None;
            }
            let (display, double) = (w.callbacks.display, w.double_buffered);
            g.set_window(id);
            Some((display, double))
        })
        .flatten();
        if let Some((Some(display), double)) = todo {
            display.call();
            if !double {
                // A single-buffered window shows what display drew.
                H::with(|g| {
                    g.set_window(id);
                    g.present_current();
                });
            }
        }
    }
}

/// Fire the timers due by now, earliest first.
fn fire_timers<H: GlutHandle>() {
    loop {
        let next = H::with(|g| {
            let now = g.now_ms();
            let i = g
                .timers
                .iter()
                .enumerate()
                .filter(|(_, t)| t.due <= now)
                .min_by_key(|(_, t)| (t.due, t.sequence))
                .map(|(i, _)| i)?;
            let t = g.timers.remove(i);
            Some((t.func, t.value))
        })
        .flatten();
        match next {
            Some((f, v)) => f.call(v),
            None => break,
        }
    }
}

/// One headless turn of the main loop: after the first, advance the frame
/// clock and run timers and idle; then apply reshapes and redisplay.
pub fn loop_turn<H: GlutHandle>() {
    let first = H::with(|g| {
        g.turns += 1;
        g.turns == 1
    })
    .unwrap_or(true);
    if !first {
        H::with(|g| g.clock_ms += FRAME_MS);
        fire_timers::<H>();
        if let Some(idle) = H::with(|g| g.idle).flatten() {
            idle.call();
        }
    }
    map_new_windows::<H>();
    display_pending::<H>();
}

/// `glutMainLoopEvent`: one turn, without waiting.
pub fn main_loop_event<H: GlutHandle>() {
    if H::with(|g| g.windowed()).unwrap_or(false) {
        window_turn::<H>();
    } else {
        loop_turn::<H>();
    }
}

/// The main loop is over: `glutLeaveMainLoop`, or no window is left.
fn loop_done<H: GlutHandle>() -> bool {
    H::with(|g| g.leave || g.windows.is_empty()).unwrap_or(true)
}

/// `glutMainLoop`: headless, `GEREL_FRAMES` turns (default 1); with a display,
/// until the last window closes (or `GEREL_FRAMES` turns, when set). Then
/// exit(0) — or return, after `glutLeaveMainLoop` with
/// `GLUT_ACTION_GLUTMAINLOOP_RETURNS` or `GLUT_ACTION_CONTINUE_EXECUTION`.
pub fn main_loop<H: GlutHandle>() {
    if H::with(|g| g.windowed()).unwrap_or(false) {
        window_loop::<H>();
    } else if std::env::var_os("GEREL_BENCH").is_some() {
        bench_loop::<H>();
    } else {
        for _ in 0..headless_frames() {
            loop_turn::<H>();
            if loop_done::<H>() {
                break;
            }
        }
    }
    let action = H::with(|g| {
        g.leave = false;
        g.action_on_close
    })
    .unwrap_or(GLUT_ACTION_EXIT);
    if action == GLUT_ACTION_EXIT {
        std::process::exit(0);
    }
}

/// The headless main loop driven by `gerel-bench` (`GEREL_BENCH` set): one
/// request per line on standard input, one answer per line on standard output
/// after the prefix `gerel-bench ` (the program may print lines of its own).
/// `frame`: post a redisplay on every window, run one turn (timers, idle,
/// display) and `glFinish` the current window, answer the nanoseconds it took; frames are not
/// presented. `image PATH`: write the first window's RGBA (bottom row first)
/// to PATH, answer `W H`. End of input ends the loop.
fn bench_loop<H: GlutHandle>() {
    use std::io::{BufRead, Write};
    H::with(|g| g.bench = true);
    let answer = |text: String| {
        let mut out = std::io::stdout().lock();
        let _ = writeln!(out, "gerel-bench {text}");
        let _ = out.flush();
    };
    for line in std::io::stdin().lock().lines().map_while(Result::ok) {
        let mut words = line.split_whitespace();
        match (words.next(), words.next()) {
            (Some("frame"), _) => {
                H::with(|g| g.windows.iter_mut().for_each(|w| w.redisplay = true));
                let start = Instant::now();
                loop_turn::<H>();
                // The current window is the one displayed last (Mesa's
                // finish applies to the current context).
                H::with(|g| {
                    let i = g.current.and_then(|id| g.window_index(id))?;
                    let Glut { backend, windows, .. } = g;
                    backend.gl(&mut windows[i].context).finish();
                    Some(())
                });
                answer(start.elapsed().as_nanos().to_string());
            }
            (Some("image"), Some(path)) => {
                let frame = H::with(|g| {
                    let Glut { backend, windows, .. } = g;
                    let w = windows.first_mut()?;
                    let mut rgba = Vec::new();
                    backend.with_frame(&mut w.context, &mut |frame| rgba = frame.rgba_bottom_up());
                    if !w.alpha {
                        // What a visual without alpha bits holds (gerel-refglut's
                        // OSMesa buffers all have alpha; see its create_context).
                        rgba.chunks_exact_mut(4).for_each(|p| p[3] = 255);
                    }
                    Some((rgba, w.size))
                })
                .flatten();
                let Some((rgba, (w, h))) = frame else { break };
                if let Err(e) = std::fs::write(path, rgba) {
                    eprintln!("gerel: cannot write {path}: {e}");
                    break;
                }
                answer(format!("{w} {h}"));
            }
            _ => break,
        }
        if loop_done::<H>() {
            break;
        }
    }
}

/// One turn with a display, as freeglut's `glutMainLoopEvent`: the window
/// system's events, due timers, reshapes, then the redisplays posted.
fn window_turn<H: GlutHandle>() {
    dispatch_events::<H>();
    fire_timers::<H>();
    map_new_windows::<H>();
    display_pending::<H>();
}

/// The main loop with a display: turns, with idle between them — or, with no
/// idle callback, sleep until an event or the next timer.
fn window_loop<H: GlutHandle>() {
    let limit = std::env::var("GEREL_FRAMES").ok().and_then(|s| s.trim().parse::<u64>().ok());
    let mut turns = 0;
    loop {
        window_turn::<H>();
        turns += 1;
        if loop_done::<H>() || limit.is_some_and(|n| turns >= n) {
            break;
        }
        match H::with(|g| g.idle).flatten() {
            Some(idle) => idle.call(),
            None => {
                H::with(|g| g.wait_for_work());
            }
        }
    }
}

impl<B: Backend> Glut<B> {
    /// Sleep until the window system has an event or a timer is due, unless
    /// a redisplay or reshape is already waiting.
    fn wait_for_work(&self) {
        let Some(display) = &self.x11 else { return };
        if self.windows.iter().any(|w| w.redisplay || w.pending_size.is_some()) {
            return;
        }
        let now = self.now_ms();
        let next_timer = self.timers.iter().map(|t| t.due.saturating_sub(now)).min();
        display.wait(next_timer.map(Duration::from_millis));
    }

    /// The window system's events, each with the GLUT window it is for.
    fn take_events(&self) -> Vec<(c_int, WindowEvent)> {
        let Some(display) = &self.x11 else { return Vec::new() };
        // The open menus' windows are "windows" −1, −2, … (see `menu_pointer`).
        let window_of = |native| {
            let window = self.windows.iter().find(|w| w.surface.native_id() == Some(native)).map(|w| w.id);
            let menu = || self.open_menus.iter().position(|m| m.native_id() == Some(native)).map(|i| -1 - i as c_int);
            window.or_else(menu)
        };
        display.take_events().into_iter().filter_map(|(native, e)| Some((window_of(native)?, e))).collect()
    }
}

/// Hand every pending window-system event to its window.
fn dispatch_events<H: GlutHandle>() {
    for (id, event) in H::with(|g| g.take_events()).unwrap_or_default() {
        dispatch::<H>(id, event);
    }
}

/// Run an input callback with `glutGetModifiers` answering for `state`.
fn with_modifiers<H: GlutHandle>(state: u16, f: impl FnOnce()) {
    H::with(|g| g.modifiers = Some(keys::glut_modifiers(state)));
    f();
    H::with(|g| g.modifiers = None);
}

/// One event for window `id`: window state first (GLUT is not borrowed while
/// a callback runs), then the callback freeglut would call.
fn dispatch<H: GlutHandle>(id: c_int, event: WindowEvent) {
    use WindowEvent as E;
    if let Some(calls) = H::with(|g| g.menu_pointer(id, &event)).flatten() {
        return run_menu_calls::<H>(calls);
    }
    let callbacks = H::with(|g| {
        let key_repeat_off = g.key_repeat == GLUT_KEY_REPEAT_OFF;
        let display = g.x11.clone();
        let w = g.window(id)?;
        let old_position = w.position;
        let mut visibility_changed = false;
        match event {
            E::Expose => w.redisplay = true,
            E::Configure { x, y, width, height } => {
                w.position = (x, y);
                if (width, height) != w.size {
                    w.pending_size = Some((width, height));
                }
            }
            E::Status(status) => {
                let v = status != GLUT_HIDDEN as c_int && status != GLUT_FULLY_COVERED as c_int;
                visibility_changed = w.visible != v;
                w.visible = v;
                if w.status == Some(status) {
                    return None;
                }
                w.status = Some(status);
            }
            E::Key { down, keycode, .. } => {
                // freeglut's auto-repeat filter: a release while the key is
                // still held is a repeat; it and the press after it are dropped.
                let ignoring = key_repeat_off || w.ignore_key_repeat;
                if !ignoring {
                    w.key_repeating = false;
                } else if !down {
                    w.key_repeating = display.as_ref().is_some_and(|d| d.key_is_down(keycode));
                }
                if w.key_repeating {
                    if down {
                        w.key_repeating = false;
                    }
                    return None;
                }
            }
            _ => {}
        }
        let moved = matches!(event, E::Configure { .. }) && w.position != old_position;
        let callbacks = w.callbacks;
        g.set_window(id);
        Some((callbacks, visibility_changed, moved))
    })
    .flatten();
    let Some((cbs, visibility_changed, moved)) = callbacks else { return };
    let up_down = |down: bool| if down { GLUT_DOWN } else { GLUT_UP } as c_int;
    match event {
        E::Key { down, key: GlutKey::Char(c), x, y, state, .. } => {
            if let Some(f) = if down { cbs.keyboard } else { cbs.keyboard_up } {
                with_modifiers::<H>(state, || f.call(c, x, y));
            }
        }
        E::Key { down, key: GlutKey::Special(k), x, y, state, .. } => {
            if let Some(f) = if down { cbs.special } else { cbs.special_up } {
                with_modifiers::<H>(state, || f.call(k, x, y));
            }
        }
        // The wheel (buttons 3 and 4) goes to the wheel callback when there is
        // one — presses only, 3 as +1 — and to the mouse callback otherwise.
        E::Button { down, button: b @ (3 | 4), x, y, state, .. } if cbs.mouse_wheel.is_some() => {
            if let (true, Some(f)) = (down, cbs.mouse_wheel) {
                with_modifiers::<H>(state, || f.call(0, if b == 3 { 1 } else { -1 }, x, y));
            }
        }
        E::Button { down, button, x, y, state, .. } => {
            if let Some(f) = cbs.mouse {
                with_modifiers::<H>(state, || f.call(button, up_down(down), x, y));
            }
        }
        E::Configure { x, y, .. } if moved => {
            if let Some(f) = cbs.position {
                f.call(x, y);
            }
        }
        E::Motion { x, y, state, .. } => {
            let held = state & keys::BUTTONS_MASK != 0;
            if let Some(f) = if held { cbs.motion } else { cbs.passive_motion } {
                with_modifiers::<H>(state, || f.call(x, y));
            }
        }
        E::Crossing { entered, .. } => {
            if let Some(f) = cbs.entry {
                f.call(if entered { GLUT_ENTERED } else { GLUT_LEFT } as c_int);
            }
        }
        E::Status(status) => {
            if let Some(f) = cbs.window_status {
                f.call(status);
            }
            let visible = status != GLUT_HIDDEN as c_int && status != GLUT_FULLY_COVERED as c_int;
            if let (true, Some(f)) = (visibility_changed, cbs.visibility) {
                f.call(if visible { GLUT_VISIBLE } else { GLUT_NOT_VISIBLE } as c_int);
            }
        }
        E::Close => close_window::<H>(id, cbs.close),
        _ => {}
    }
}

/// Run the callbacks the menus asked for, GLUT's state released: a status
/// callback with its menu and window current (left so, as freeglut leaves
/// them), a chosen entry's callback with its menu and window current (the
/// ones before restored after).
fn run_menu_calls<H: GlutHandle>(calls: Vec<MenuCall>) {
    let make_current = |menu: c_int, window: Option<c_int>| {
        H::with(|g| {
            g.menus.current = menu;
            if let Some(w) = window {
                g.set_window(w);
            }
        });
    };
    for call in calls {
        match call {
            MenuCall::Status { in_use, pointer, menu, window, state_fn, status_fn } => {
                if state_fn.is_none() && status_fn.is_none() {
                    continue;
                }
                make_current(menu, Some(window));
                let status = if in_use { GLUT_MENU_IN_USE } else { GLUT_MENU_NOT_IN_USE } as c_int;
                if let Some(f) = state_fn {
                    f.call(status);
                }
                if let Some(f) = status_fn {
                    f.call(status, pointer.0, pointer.1);
                }
            }
            MenuCall::Choose { callback, value, menu, window } => {
                let before = H::with(|g| (g.menus.current, g.current_id())).unwrap_or((0, 0));
                make_current(menu, Some(window));
                callback.call(value);
                make_current(before.0, Some(before.1).filter(|&w| w != 0));
            }
        }
    }
}

/// The window manager closed window `id`: as freeglut, the close callback,
/// the window destroyed, then `GLUT_ACTION_ON_WINDOW_CLOSE`.
fn close_window<H: GlutHandle>(id: c_int, close: Option<VoidFn>) {
    if let Some(f) = close {
        f.call();
    }
    let action = H::with(|g| {
        g.destroy_window(id);
        g.action_on_close
    })
    .unwrap_or(GLUT_ACTION_EXIT);
    if action == GLUT_ACTION_EXIT {
        std::process::exit(0);
    }
    if action == GLUT_ACTION_GLUTMAINLOOP_RETURNS {
        H::with(|g| g.leave = true);
    }
}

/// A `-geometry` option: size, and position if given.
pub type Geometry = ((c_int, c_int), Option<(c_int, c_int)>);

/// What `glutInit` takes from the command line.
#[derive(Debug, Default, PartialEq)]
pub struct GlutOptions {
    /// Indices of the arguments GLUT keeps for itself.
    pub consumed: Vec<usize>,
    /// `-geometry WxH[+X+Y]`.
    pub geometry: Option<Geometry>,
    /// `-display name`.
    pub display: Option<String>,
}

/// `glutInit`'s argument handling: freeglut's `-display`, `-geometry`,
/// `-direct`, `-indirect`, `-iconic`, `-gldebug`, `-sync`.
pub fn glut_options(args: &[String]) -> GlutOptions {
    let mut o = GlutOptions::default();
    let mut i = 1;
    while i < args.len() {
        match args[i].as_str() {
            "-display" | "-geometry" if i + 1 < args.len() => {
                if args[i] == "-geometry" {
                    o.geometry = parse_geometry(&args[i + 1]);
                } else {
                    o.display = Some(args[i + 1].clone());
                }
                o.consumed.extend([i, i + 1]);
                i += 2;
            }
            "-direct" | "-indirect" | "-iconic" | "-gldebug" | "-sync" => {
                o.consumed.push(i);
                i += 1;
            }
            _ => i += 1,
        }
    }
    o
}

/// `WxH[+X+Y]`.
fn parse_geometry(s: &str) -> Option<Geometry> {
    let (size, pos) = match s.find(['+', '-']) {
        Some(p) => (&s[..p], Some(&s[p..])),
        None => (s, None),
    };
    let (w, h) = size.split_once(['x', 'X'])?;
    let size = (w.parse().ok()?, h.parse().ok()?);
    let pos = pos.and_then(|p| {
        let split = p[1..].find(['+', '-'])? + 1;
        Some((p[..split].parse().ok()?, p[split..].parse().ok()?))
    });
    Some((size, pos))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glut_options_are_found_and_geometry_parsed() {
        let args: Vec<String> = ["prog", "-geometry", "640x480+10+20", "keep", "-iconic", "-display", ":0", "x"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        let o = glut_options(&args);
        assert_eq!(o.consumed, vec![1, 2, 4, 5, 6]);
        assert_eq!(o.geometry, Some(((640, 480), Some((10, 20)))));
        assert_eq!(o.display.as_deref(), Some(":0"));
        assert_eq!(parse_geometry("100x50"), Some(((100, 50), None)));
        assert_eq!(parse_geometry("bad"), None);
    }
}
