//! The window surface: a connection to the X server (pure Rust, x11rb; nothing
//! X11 is needed at build time), one X window per GLUT window, frames handed
//! over in shared memory (MIT-SHM; `PutImage` through the socket when the
//! server is remote or lacks it), and the server's events turned into
//! [`WindowEvent`]s.

use super::keys::{self, Keymap};
use super::shm::{self, SharedImage};
use super::{Frame, Surface, WindowEvent};
use crate::glut::consts::*;
use crate::raster::framebuffer::write_bgrx_row;
use std::cell::{Cell, RefCell};
use std::collections::VecDeque;
use std::os::unix::io::AsRawFd;
use std::rc::Rc;
use std::time::Duration;
use x11rb::connection::Connection;
use x11rb::image::{BitsPerPixel, Image, ImageOrder, PixelLayout, ScanlinePad};
use x11rb::properties::{WmSizeHints, WmSizeHintsSpecification};
use x11rb::protocol::Event;
use x11rb::protocol::xproto::{
    AtomEnum, ChangeWindowAttributesAux, ClientMessageEvent, ConfigureWindowAux, ConnectionExt as _, CreateGCAux,
    CreateWindowAux, EventMask, PropMode, Rectangle, StackMode, Visualtype, WindowClass,
};
use x11rb::rust_connection::RustConnection;
use x11rb::wrapper::ConnectionExt as _;

x11rb::atom_manager! {
    /// The atoms GLUT's windows use.
    Atoms: AtomsCookie {
        WM_PROTOCOLS,
        WM_DELETE_WINDOW,
        _NET_WM_NAME,
        _NET_WM_STATE,
        _NET_WM_STATE_FULLSCREEN,
        UTF8_STRING,
    }
}

/// How the screen's pixels are laid out, for converting frames.
#[derive(Debug, Clone, Copy)]
struct PixelFormat {
    depth: u8,
    bits_per_pixel: BitsPerPixel,
    scanline_pad: ScanlinePad,
    byte_order: ImageOrder,
    layout: PixelLayout,
    /// 32 bits per pixel, least significant byte first, red/green/blue in bits
    /// 16/8/0: frames are copied as B, G, R, X bytes without `put_pixel`.
    bgrx: bool,
}

/// The events a GLUT window (top-level or sub-window) selects.
fn window_events() -> EventMask {
    EventMask::EXPOSURE
        | EventMask::STRUCTURE_NOTIFY
        | EventMask::KEY_PRESS
        | EventMask::KEY_RELEASE
        | EventMask::BUTTON_PRESS
        | EventMask::BUTTON_RELEASE
        | EventMask::POINTER_MOTION
        | EventMask::ENTER_WINDOW
        | EventMask::LEAVE_WINDOW
        | EventMask::VISIBILITY_CHANGE
}

/// One connection to an X server, shared by all windows.
pub struct X11Display {
    conn: RustConnection,
    screen: usize,
    atoms: Atoms,
    format: PixelFormat,
    keymap: RefCell<Keymap>,
    /// Events read while waiting, not yet handed out.
    queue: RefCell<VecDeque<Event>>,
    /// Frames may go through shared memory (MIT-SHM; false once refused).
    shm: Cell<bool>,
    /// Windows whose pixels were lost (exposed): the next frame is sent
    /// even if it equals the last one.
    damaged: RefCell<Vec<u32>>,
}

/// Why the window system could not be used.
fn unusable(display_name: &str, why: impl std::fmt::Display) -> Option<Rc<X11Display>> {
    eprintln!("gerel: cannot use display {display_name:?} ({why}); rendering headless");
    None
}

/// The display to open windows on: `None` (headless) when `GEREL_HEADLESS` is
/// set to anything but `0`, when there is no `DISPLAY`, or — with one line on
/// stderr — when the server cannot be reached or has no true-colour visual.
pub fn open_display(name: Option<&str>) -> Option<Rc<X11Display>> {
    if std::env::var("GEREL_HEADLESS").is_ok_and(|v| !v.is_empty() && v != "0") {
        return None;
    }
    let env_name = std::env::var("DISPLAY").unwrap_or_default();
    let name = name.map(str::to_string).unwrap_or(env_name);
    if name.is_empty() {
        return None;
    }
    let (conn, screen) = match RustConnection::connect(Some(&name)) {
        Ok(c) => c,
        Err(e) => return unusable(&name, e),
    };
    let atoms = match Atoms::new(&conn).map_err(|e| e.to_string()).and_then(|c| c.reply().map_err(|e| e.to_string())) {
        Ok(a) => a,
        Err(e) => return unusable(&name, e),
    };
    let Some(format) = pixel_format(&conn, screen) else {
        return unusable(&name, "no 15-, 16-, 24- or 32-bit true-colour root visual");
    };
    let shm = Cell::new(shm::available(&conn));
    let display = X11Display {
        conn,
        screen,
        atoms,
        format,
        keymap: RefCell::new(Keymap::default()),
        queue: RefCell::new(VecDeque::new()),
        shm,
        damaged: RefCell::new(Vec::new()),
    };
    display.refresh_keymap();
    Some(Rc::new(display))
}

fn pixel_format(conn: &RustConnection, screen: usize) -> Option<PixelFormat> {
    let setup = conn.setup();
    let s = setup.roots.get(screen)?;
    let visual: &Visualtype = s
        .allowed_depths
        .iter()
        .filter(|d| d.depth == s.root_depth)
        .flat_map(|d| d.visuals.iter())
        .find(|v| v.visual_id == s.root_visual)?;
    if visual.class != x11rb::protocol::xproto::VisualClass::TRUE_COLOR || s.root_depth < 15 {
        return None;
    }
    let layout = PixelLayout::from_visual_type(*visual).ok()?;
    let pf = setup.pixmap_formats.iter().find(|f| f.depth == s.root_depth)?;
    let bits_per_pixel = BitsPerPixel::try_from(pf.bits_per_pixel).ok()?;
    let scanline_pad = ScanlinePad::try_from(pf.scanline_pad).ok()?;
    let byte_order = ImageOrder::try_from(setup.image_byte_order).ok()?;
    let bgrx = pf.bits_per_pixel == 32
        && byte_order == ImageOrder::LsbFirst
        && (visual.red_mask, visual.green_mask, visual.blue_mask) == (0xff0000, 0xff00, 0xff);
    Some(PixelFormat { depth: s.root_depth, bits_per_pixel, scanline_pad, byte_order, layout, bgrx })
}

/// The X connection is gone: as with Xlib's default I/O error handler (which
/// freeglut keeps), the program ends.
fn connection_lost(e: impl std::fmt::Display) -> ! {
    eprintln!("gerel: lost the connection to the X server ({e})");
    std::process::exit(1)
}

impl X11Display {
    /// The screen's size in pixels.
    pub fn screen_size(&self) -> (i32, i32) {
        let s = &self.conn.setup().roots[self.screen];
        (s.width_in_pixels as i32, s.height_in_pixels as i32)
    }

    /// The pointer's buttons (`GetPointerMapping`, as freeglut's
    /// `XGetPointerMapping` counts them: a wheel is two).
    pub fn pointer_buttons(&self) -> i32 {
        let reply = self.conn.get_pointer_mapping().ok().and_then(|c| c.reply().ok());
        reply.map_or(0, |r| r.map.len() as i32)
    }

    /// Whether the server has the XFree86-VidMode extension, through which
    /// Debian's freeglut (built without XRandR) changes display modes for
    /// game mode (Xvfb has not).
    pub fn has_vidmode(&self) -> bool {
        let reply = self.conn.query_extension(b"XFree86-VidModeExtension").ok().and_then(|c| c.reply().ok());
        reply.is_some_and(|r| r.present)
    }

    /// Where the pointer is on the screen (`QueryPointer`).
    pub fn pointer(&self) -> Option<(i32, i32)> {
        let root = self.conn.setup().roots[self.screen].root;
        let reply = self.conn.query_pointer(root).ok()?.reply().ok()?;
        Some((reply.root_x as i32, reply.root_y as i32))
    }

    fn refresh_keymap(&self) {
        let setup = self.conn.setup();
        let (min, max) = (setup.min_keycode, setup.max_keycode);
        let reply = self.conn.get_keyboard_mapping(min, max - min + 1).ok().and_then(|c| c.reply().ok());
        if let Some(r) = reply {
            *self.keymap.borrow_mut() =
                Keymap { min_keycode: min, per_keycode: r.keysyms_per_keycode as usize, keysyms: r.keysyms };
        }
    }

    /// Open a window: `size`, at `position` unless it is negative (then the
    /// window manager places it), titled, mapped.
    pub fn create_window(
        self: &Rc<Self>,
        title: &str,
        size: (i32, i32),
        position: (i32, i32),
    ) -> Option<Box<dyn Surface>> {
        let conn = &self.conn;
        let root = conn.setup().roots[self.screen].root;
        let (window, gc) = (conn.generate_id().ok()?, conn.generate_id().ok()?);
        let mask = window_events();
        let (w, h) = (size.0.clamp(1, 16384) as u16, size.1.clamp(1, 16384) as u16);
        let placed = position.0 >= 0 && position.1 >= 0;
        let (x, y) = if placed {
            (position.0.min(i16::MAX as i32) as i16, position.1.min(i16::MAX as i32) as i16)
        } else {
            (0, 0)
        };
        // No background: an exposed window keeps its pixels until display redraws them.
        let aux = CreateWindowAux::new().event_mask(mask).background_pixmap(x11rb::NONE).border_pixel(0);
        let sent = conn
            .create_window(0, window, root, x, y, w, h, 0, WindowClass::INPUT_OUTPUT, 0, &aux)
            .and_then(|_| conn.create_gc(gc, window, &CreateGCAux::new().graphics_exposures(0)))
            .and_then(|_| {
                conn.change_property32(
                    PropMode::REPLACE,
                    window,
                    self.atoms.WM_PROTOCOLS,
                    AtomEnum::ATOM,
                    &[self.atoms.WM_DELETE_WINDOW],
                )
            })
            .and_then(|_| {
                conn.change_property8(
                    PropMode::REPLACE,
                    window,
                    AtomEnum::WM_CLASS,
                    AtomEnum::STRING,
                    b"freeglut\0freeglut\0",
                )
            });
        let mut hints = WmSizeHints::new();
        if placed {
            hints.position = Some((WmSizeHintsSpecification::UserSpecified, x as i32, y as i32));
        }
        hints.size = Some((WmSizeHintsSpecification::UserSpecified, w as i32, h as i32));
        let sent = sent.and_then(|_| hints.set_normal_hints(conn, window)).and_then(|_| conn.map_window(window));
        if let Err(e) = sent {
            connection_lost(e);
        }
        let mut surface = X11Window { display: Rc::clone(self), window, gc, shown: None, last: Vec::new() };
        surface.set_title(title);
        Some(Box::new(surface))
    }

    /// Open a sub-window (`glutCreateSubWindow`): a child of the X window
    /// `parent`, `size` at `position` in the parent's pixels (y down), mapped.
    /// It selects the events a top-level window does, so its input is its
    /// own; the window manager never sees it (no title, no close button).
    pub fn create_child(
        self: &Rc<Self>,
        parent: u32,
        position: (i32, i32),
        size: (i32, i32),
    ) -> Option<Box<dyn Surface>> {
        let conn = &self.conn;
        let (window, gc) = (conn.generate_id().ok()?, conn.generate_id().ok()?);
        let (w, h) = (size.0.clamp(1, 16384) as u16, size.1.clamp(1, 16384) as u16);
        let clamp16 = |v: i32| v.clamp(i16::MIN as i32, i16::MAX as i32) as i16;
        let aux = CreateWindowAux::new().event_mask(window_events()).background_pixmap(x11rb::NONE).border_pixel(0);
        let (x, y) = (clamp16(position.0), clamp16(position.1));
        let sent = conn
            .create_window(0, window, parent, x, y, w, h, 0, WindowClass::INPUT_OUTPUT, 0, &aux)
            .and_then(|_| conn.create_gc(gc, window, &CreateGCAux::new().graphics_exposures(0)))
            .and_then(|_| conn.map_window(window));
        // A round trip, so that how much of it shows (a visibility event:
        // none, if it lies outside its parent) has arrived before the main
        // loop first asks, as it has for freeglut, whose GLX calls wait on the server.
        match sent.and_then(|_| conn.get_input_focus()) {
            Ok(cookie) => drop(cookie.reply()),
            Err(e) => connection_lost(e),
        }
        Some(Box::new(X11Window { display: Rc::clone(self), window, gc, shown: None, last: Vec::new() }))
    }

    /// A pop-up menu's window: `size` at `position` on the screen, above
    /// every other, left alone by the window manager (override-redirect),
    /// mapped. Its pointer events come as any window's.
    pub fn create_popup(self: &Rc<Self>, position: (i32, i32), size: (i32, i32)) -> Option<Box<dyn Surface>> {
        let conn = &self.conn;
        let root = conn.setup().roots[self.screen].root;
        let (window, gc) = (conn.generate_id().ok()?, conn.generate_id().ok()?);
        let mask = EventMask::EXPOSURE
            | EventMask::BUTTON_PRESS
            | EventMask::BUTTON_RELEASE
            | EventMask::POINTER_MOTION
            | EventMask::LEAVE_WINDOW;
        let (w, h) = (size.0.clamp(1, 16384) as u16, size.1.clamp(1, 16384) as u16);
        let clamp16 = |v: i32| v.clamp(i16::MIN as i32, i16::MAX as i32) as i16;
        let aux =
            CreateWindowAux::new().event_mask(mask).background_pixmap(x11rb::NONE).border_pixel(0).override_redirect(1);
        let sent = conn
            .create_window(
                0,
                window,
                root,
                clamp16(position.0),
                clamp16(position.1),
                w,
                h,
                0,
                WindowClass::INPUT_OUTPUT,
                0,
                &aux,
            )
            .and_then(|_| conn.create_gc(gc, window, &CreateGCAux::new().graphics_exposures(0)))
            .and_then(|_| conn.map_window(window));
        if let Err(e) = sent {
            connection_lost(e);
        }
        Some(Box::new(X11Window { display: Rc::clone(self), window, gc, shown: None, last: Vec::new() }))
    }

    /// Every event that has arrived, translated, with the window it is for.
    pub fn take_events(&self) -> Vec<(u32, WindowEvent)> {
        let mut out = Vec::new();
        loop {
            let queued = self.queue.borrow_mut().pop_front();
            let event = match queued {
                Some(e) => e,
                None => match self.conn.poll_for_event() {
                    Ok(Some(e)) => e,
                    Ok(None) => break,
                    Err(e) => connection_lost(e),
                },
            };
            if let Some(translated) = self.translate(event) {
                out.push(translated);
            }
        }
        out
    }

    /// Whether `window`'s pixels were lost since its last frame (and no more).
    fn take_damage(&self, window: u32) -> bool {
        let mut damaged = self.damaged.borrow_mut();
        let was = damaged.contains(&window);
        damaged.retain(|&w| w != window);
        was
    }

    fn translate(&self, event: Event) -> Option<(u32, WindowEvent)> {
        use WindowEvent as W;
        if let Event::Expose(e) = &event
            && !self.damaged.borrow().contains(&e.window)
        {
            // The server lost the pixels: show the next frame whatever it is.
            self.damaged.borrow_mut().push(e.window);
        }
        Some(match event {
            Event::Expose(e) if e.count == 0 => (e.window, W::Expose),
            Event::ConfigureNotify(e) => (
                e.window,
                W::Configure { x: e.x as i32, y: e.y as i32, width: e.width as i32, height: e.height as i32 },
            ),
            Event::KeyPress(e) | Event::KeyRelease(e) => {
                let down = e.response_type & 0x7f == x11rb::protocol::xproto::KEY_PRESS_EVENT;
                let state = u16::from(e.state);
                let key = keys::translate(&self.keymap.borrow(), e.detail, state)?;
                (e.event, W::Key { down, key, keycode: e.detail, x: e.event_x as i32, y: e.event_y as i32, state })
            }
            Event::ButtonPress(e) | Event::ButtonRelease(e) => {
                let down = e.response_type & 0x7f == x11rb::protocol::xproto::BUTTON_PRESS_EVENT;
                let (x, y, state) = (e.event_x as i32, e.event_y as i32, u16::from(e.state));
                let root = (e.root_x as i32, e.root_y as i32);
                (e.event, W::Button { down, button: e.detail as i32 - 1, x, y, root, state })
            }
            Event::MotionNotify(e) => {
                let root = (e.root_x as i32, e.root_y as i32);
                (e.event, W::Motion { x: e.event_x as i32, y: e.event_y as i32, root, state: u16::from(e.state) })
            }
            Event::EnterNotify(e) => (e.event, W::Crossing { entered: true, root: (e.root_x as i32, e.root_y as i32) }),
            Event::LeaveNotify(e) => {
                (e.event, W::Crossing { entered: false, root: (e.root_x as i32, e.root_y as i32) })
            }
            Event::UnmapNotify(e) => (e.window, W::Status(GLUT_HIDDEN as i32)),
            Event::VisibilityNotify(e) => {
                use x11rb::protocol::xproto::Visibility;
                let status = match e.state {
                    Visibility::UNOBSCURED => GLUT_FULLY_RETAINED,
                    Visibility::PARTIALLY_OBSCURED => GLUT_PARTIALLY_RETAINED,
                    _ => GLUT_FULLY_COVERED,
                };
                (e.window, W::Status(status as i32))
            }
            Event::ClientMessage(e)
                if e.type_ == self.atoms.WM_PROTOCOLS && e.data.as_data32()[0] == self.atoms.WM_DELETE_WINDOW =>
            {
                (e.window, W::Close)
            }
            Event::MappingNotify(_) => {
                self.refresh_keymap();
                return None;
            }
            _ => return None,
        })
    }

    /// The key is held now (`QueryKeymap`): a release of it is an auto-repeat.
    pub fn key_is_down(&self, keycode: u8) -> bool {
        let keys = self.conn.query_keymap().ok().and_then(|c| c.reply().ok()).map(|r| r.keys).unwrap_or_default();
        keys.get(keycode as usize / 8).is_some_and(|b| b & (1 << (keycode % 8)) != 0)
    }

    /// A cursor from the X cursor font (black on white, as `XCreateFontCursor`).
    fn font_cursor(&self, shape: u16) -> Option<u32> {
        let conn = &self.conn;
        let (font, cursor) = (conn.generate_id().ok()?, conn.generate_id().ok()?);
        conn.open_font(font, b"cursor").ok()?;
        conn.create_glyph_cursor(cursor, font, font, shape, shape + 1, 0, 0, 0, 0xffff, 0xffff, 0xffff).ok()?;
        conn.close_font(font).ok()?;
        Some(cursor)
    }

    /// An invisible cursor: a 1×1 cursor whose mask is empty.
    fn empty_cursor(&self) -> Option<u32> {
        let conn = &self.conn;
        let root = conn.setup().roots[self.screen].root;
        let (pixmap, gc, cursor) = (conn.generate_id().ok()?, conn.generate_id().ok()?, conn.generate_id().ok()?);
        conn.create_pixmap(1, pixmap, root, 1, 1).ok()?;
        conn.create_gc(gc, pixmap, &CreateGCAux::new().foreground(0)).ok()?;
        conn.poly_fill_rectangle(pixmap, gc, &[Rectangle { x: 0, y: 0, width: 1, height: 1 }]).ok()?;
        conn.create_cursor(cursor, pixmap, pixmap, 0, 0, 0, 0, 0, 0, 0, 0).ok()?;
        conn.free_gc(gc).ok()?;
        conn.free_pixmap(pixmap).ok()?;
        Some(cursor)
    }

    /// Sleep until an event arrives or `timeout` passes (forever if `None`).
    pub fn wait(&self, timeout: Option<Duration>) {
        if let Err(e) = self.conn.flush() {
            connection_lost(e);
        }
        if !self.queue.borrow().is_empty() {
            return;
        }
        match self.conn.poll_for_event() {
            Ok(Some(e)) => return self.queue.borrow_mut().push_back(e),
            Ok(None) => {}
            Err(e) => connection_lost(e),
        }
        let mut fd = libc::pollfd { fd: self.conn.stream().as_raw_fd(), events: libc::POLLIN, revents: 0 };
        let ms = timeout.map_or(-1, |t| t.as_millis().min(i32::MAX as u128) as i32);
        // SAFETY: one valid pollfd for the duration of the call.
        unsafe { libc::poll(&mut fd, 1, ms) };
    }
}

/// One X window showing a GLUT window's frames.
pub struct X11Window {
    display: Rc<X11Display>,
    window: u32,
    gc: u32,
    /// The last frame in the server's format, reused while the size holds.
    shown: Option<Shown>,
    /// The last frame's pixels as the renderer gave them: a frame equal to
    /// it is not sent again (checked without waiting on the server).
    last: Vec<[u8; 4]>,
}

/// The last frame presented, as the server was given it.
enum Shown {
    /// In a segment the server reads (MIT-SHM).
    Shared(SharedImage),
    /// Sent through the socket (`PutImage`).
    Sent(Image<'static>),
}

impl Shown {
    fn size(&self) -> (u16, u16) {
        match self {
            Shown::Shared(s) => (s.width, s.height),
            Shown::Sent(i) => (i.width(), i.height()),
        }
    }
}

impl X11Window {
    fn send(&self, result: Result<impl Sized, x11rb::errors::ConnectionError>) {
        if let Err(e) = result.and_then(|_| self.display.conn.flush()) {
            connection_lost(e);
        }
    }

    /// The image for a `w`×`h` frame: in shared memory when the server
    /// takes it (and the pixels are B, G, R, X bytes), else a plain one.
    fn image_for(&self, w: u16, h: u16) -> Shown {
        let display = &self.display;
        if display.format.bgrx && display.shm.get() {
            if let Some(s) = SharedImage::new(&display.conn, w, h) {
                return Shown::Shared(s);
            }
            // A remote or refusing server: no segment will do, from now on.
            display.shm.set(false);
        }
        let f = display.format;
        Shown::Sent(Image::allocate(w, h, f.scanline_pad, f.depth, f.bits_per_pixel, f.byte_order))
    }

    /// Convert `frame` into `image` (the server's layout, top row first).
    fn convert(&self, image: &mut Image<'static>, frame: Frame<'_>) {
        let format = self.display.format;
        let (width, height) = (image.width() as usize, image.height() as usize);
        if format.bgrx {
            let stride = image.data().len() / height.max(1);
            return write_bgrx(image.data_mut(), stride, frame);
        }
        for y in 0..height {
            let Some(row) = frame.row(y) else { break };
            for (x, p) in row.iter().enumerate().take(width) {
                let wide = |c: u8| c as u16 * 257;
                image.put_pixel(x as u16, y as u16, format.layout.encode((wide(p[0]), wide(p[1]), wide(p[2]))));
            }
        }
    }
}

/// Write `frame` into `dst` (rows `stride` bytes apart, top row first) as
/// B, G, R, X bytes.
fn write_bgrx(dst: &mut [u8], stride: usize, frame: Frame<'_>) {
    for (y, out) in dst.chunks_exact_mut(stride.max(1)).take(frame.height).enumerate() {
        let Some(src) = frame.row(y) else { break };
        write_bgrx_row(out, src, 0);
    }
}

impl Surface for X11Window {
    /// Show `frame`, unless the window already shows exactly it (a frame
    /// presented twice, at `glFlush` and again after the display callback,
    /// or `glFinish`, with nothing drawn between) and nothing has covered
    /// it since.
    fn present(&mut self, frame: Frame<'_>) {
        let (w, h) = (frame.width.min(u16::MAX as usize) as u16, frame.height.min(u16::MAX as usize) as u16);
        if w == 0 || h == 0 {
            return;
        }
        let mut shown = match self.shown.take() {
            Some(s) if s.size() == (w, h) => s,
            old => {
                if let Some(Shown::Shared(s)) = &old {
                    s.release(&self.display.conn);
                }
                self.image_for(w, h)
            }
        };
        // A frame of another size than the last (or the first) never equals it.
        let damaged = self.display.take_damage(self.window);
        let pixels = &frame.pixels[..frame.pixels.len().min(w as usize * h as usize)];
        if !damaged && self.last == pixels {
            self.shown = Some(shown);
            return;
        }
        let conn = &self.display.conn;
        match &mut shown {
            Shown::Shared(s) => {
                write_bgrx(s.pixels_mut(conn), w as usize * 4, frame);
                self.send(s.put(conn, self.window, self.gc, self.display.format.depth));
            }
            Shown::Sent(image) => {
                self.convert(image, frame);
                self.send(image.put(conn, self.window, self.gc, 0, 0));
            }
        }
        self.shown = Some(shown);
        self.last.clear();
        self.last.extend_from_slice(pixels);
    }

    fn native_id(&self) -> Option<u32> {
        Some(self.window)
    }

    fn set_title(&mut self, title: &str) {
        let conn = &self.display.conn;
        let latin1: Vec<u8> = title.chars().map(|c| if (c as u32) < 256 { c as u8 } else { b'?' }).collect();
        let a = &self.display.atoms;
        self.send(
            conn.change_property8(PropMode::REPLACE, self.window, AtomEnum::WM_NAME, AtomEnum::STRING, &latin1)
                .and_then(|_| {
                    conn.change_property8(
                        PropMode::REPLACE,
                        self.window,
                        a._NET_WM_NAME,
                        a.UTF8_STRING,
                        title.as_bytes(),
                    )
                }),
        );
    }

    fn request_size(&mut self, width: i32, height: i32) -> bool {
        let aux = ConfigureWindowAux::new().width(width.clamp(1, 16384) as u32).height(height.clamp(1, 16384) as u32);
        self.send(self.display.conn.configure_window(self.window, &aux));
        true
    }

    fn request_position(&mut self, x: i32, y: i32) -> bool {
        self.send(self.display.conn.configure_window(self.window, &ConfigureWindowAux::new().x(x).y(y)));
        true
    }

    fn set_full_screen(&mut self, on: bool, position: (i32, i32), size: (i32, i32)) -> bool {
        // Ask the window manager (EWMH), and — for a server without one, like
        // Xvfb — set the geometry ourselves; a manager overrides the latter.
        let d = &self.display;
        let root = d.conn.setup().roots[d.screen].root;
        let (a, fullscreen) = (d.atoms._NET_WM_STATE, d.atoms._NET_WM_STATE_FULLSCREEN);
        let message = ClientMessageEvent::new(32, self.window, a, [on as u32, fullscreen, 0, 1, 0]);
        let mask = EventMask::SUBSTRUCTURE_REDIRECT | EventMask::SUBSTRUCTURE_NOTIFY;
        let aux = ConfigureWindowAux::new()
            .x(position.0)
            .y(position.1)
            .width(size.0.clamp(1, 16384) as u32)
            .height(size.1.clamp(1, 16384) as u32);
        self.send(
            d.conn.send_event(false, root, mask, message).and_then(|_| d.conn.configure_window(self.window, &aux)),
        );
        true
    }

    fn set_shown(&mut self, shown: bool) {
        let conn = &self.display.conn;
        self.send(if shown { conn.map_window(self.window) } else { conn.unmap_window(self.window) });
    }

    fn restack(&mut self, raise: bool) {
        let mode = if raise { StackMode::ABOVE } else { StackMode::BELOW };
        self.send(self.display.conn.configure_window(self.window, &ConfigureWindowAux::new().stack_mode(mode)));
    }

    fn warp_pointer(&mut self, x: i32, y: i32) {
        let (x, y) =
            (x.clamp(i16::MIN as i32, i16::MAX as i32) as i16, y.clamp(i16::MIN as i32, i16::MAX as i32) as i16);
        self.send(self.display.conn.warp_pointer(x11rb::NONE, self.window, 0, 0, 0, 0, x, y));
    }

    fn set_cursor(&mut self, cursor: i32) {
        // freeglut: shapes of the X cursor font; FULL_CROSSHAIR shows as
        // CROSSHAIR; NONE is an empty cursor; INHERIT takes the parent's.
        let cursor = if cursor == GLUT_CURSOR_FULL_CROSSHAIR as i32 { GLUT_CURSOR_CROSSHAIR as i32 } else { cursor };
        let glyph = usize::try_from(cursor).ok().and_then(|i| CURSOR_FONT_SHAPES.get(i).copied());
        let id = match (glyph, cursor as u32) {
            (Some(shape), _) => self.display.font_cursor(shape),
            (None, GLUT_CURSOR_NONE) => self.display.empty_cursor(),
            (None, GLUT_CURSOR_INHERIT) => Some(x11rb::NONE),
            _ => None, // freeglut stops the program here; an unknown cursor is ignored instead
        };
        if let Some(id) = id {
            let aux = ChangeWindowAttributesAux::new().cursor(id);
            self.send(self.display.conn.change_window_attributes(self.window, &aux));
        }
    }
}

/// The X cursor font's shape for each `GLUT_CURSOR_*` from RIGHT_ARROW (0) to
/// BOTTOM_LEFT_CORNER (19), as freeglut 3.4 picks them (`XC_*` of `X11/cursorfont.h`).
const CURSOR_FONT_SHAPES: [u16; 20] =
    [2, 132, 58, 88, 92, 50, 124, 150, 152, 34, 116, 108, 138, 16, 70, 96, 134, 136, 14, 12];

impl Drop for X11Window {
    fn drop(&mut self) {
        let conn = &self.display.conn;
        if let Some(Shown::Shared(s)) = &self.shown {
            s.release(conn);
        }
        let _ = conn.free_gc(self.gc).and_then(|_| conn.destroy_window(self.window)).and_then(|_| conn.flush());
    }
}

/// Read a window's pixels back from the server as RGBA, top row first — for
/// tests that compare what a window shows with the headless image.
pub fn read_window(conn: &RustConnection, window: u32, width: u16, height: u16) -> Option<Vec<u8>> {
    read_area(conn, window, (0, 0), width, height)
}

/// [`read_window`] of the `width`×`height` area at `origin` of `window` (the
/// root window's: what the screen shows there, pop-up menus included).
pub fn read_area(conn: &RustConnection, window: u32, origin: (i16, i16), width: u16, height: u16) -> Option<Vec<u8>> {
    let (image, visual_id) = Image::get(conn, window, origin.0, origin.1, width, height).ok()?;
    let visual = conn
        .setup()
        .roots
        .iter()
        .flat_map(|s| s.allowed_depths.iter())
        .flat_map(|d| d.visuals.iter())
        .find(|v| v.visual_id == visual_id)?;
    let layout = PixelLayout::from_visual_type(*visual).ok()?;
    let mut out = Vec::with_capacity(width as usize * height as usize * 4);
    for y in 0..height {
        for x in 0..width {
            let (r, g, b) = layout.decode(image.get_pixel(x, y));
            out.extend_from_slice(&[(r >> 8) as u8, (g >> 8) as u8, (b >> 8) as u8, 255]);
        }
    }
    Some(out)
}
