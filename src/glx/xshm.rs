//! MIT-SHM for GLX's presents, through the application's Xlib: the
//! `XShm*` calls of `libXext.so.6`, looked up at run time like Xlib's (see
//! `xlib.rs`). A frame is written into a System V segment the server has
//! attached and copied by `XShmPutImage`, as Mesa's software GLX presents.
//!
//! Attaching fails on a remote server with an X error, which would reach
//! the application's handler (by default: exit); it is caught by a handler
//! of gerel's own for the attach and its `XSync`, as Mesa catches it.

use super::xlib::{Display, XImage, Xid, Xlib};
use std::ffi::{c_char, c_int, c_uint, c_void};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};

/// `XShmSegmentInfo` (X11/extensions/XShm.h).
#[repr(C)]
#[allow(missing_docs)]
pub struct SegmentInfo {
    pub shmseg: Xid,
    pub shmid: c_int,
    pub shmaddr: *mut c_char,
    pub read_only: c_int,
}

/// The XShm functions, and Xlib's error-handler switch.
#[allow(missing_docs)]
pub struct XShm {
    pub query_extension: unsafe extern "C" fn(*mut Display) -> c_int,
    pub create_image: unsafe extern "C" fn(
        *mut Display,
        *mut c_void,
        c_uint,
        c_int,
        *mut c_char,
        *mut SegmentInfo,
        c_uint,
        c_uint,
    ) -> *mut XImage,
    pub attach: unsafe extern "C" fn(*mut Display, *mut SegmentInfo) -> c_int,
    pub detach: unsafe extern "C" fn(*mut Display, *mut SegmentInfo) -> c_int,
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
        c_int,
    ) -> c_int,
    set_error_handler: unsafe extern "C" fn(Option<ErrorHandler>) -> Option<ErrorHandler>,
}

type ErrorHandler = unsafe extern "C" fn(*mut Display, *mut c_void) -> c_int;

/// XShm, or `None` without `libXext.so.6` (then frames go through `XPutImage`).
pub fn xshm() -> Option<&'static XShm> {
    static XSHM: OnceLock<Option<XShm>> = OnceLock::new();
    XSHM.get_or_init(load).as_ref()
}

fn load() -> Option<XShm> {
    // SAFETY: as in xlib.rs: loading runs no code with preconditions, and
    // each symbol is given its header's prototype.
    unsafe {
        let ext = libloading::Library::new("libXext.so.6").ok()?;
        let x11 = libloading::Library::new("libX11.so.6").ok()?;
        let s = XShm {
            query_extension: *ext.get(b"XShmQueryExtension\0").ok()?,
            create_image: *ext.get(b"XShmCreateImage\0").ok()?,
            attach: *ext.get(b"XShmAttach\0").ok()?,
            detach: *ext.get(b"XShmDetach\0").ok()?,
            put_image: *ext.get(b"XShmPutImage\0").ok()?,
            set_error_handler: *x11.get(b"XSetErrorHandler\0").ok()?,
        };
        std::mem::forget(ext);
        std::mem::forget(x11);
        Some(s)
    }
}

/// A server refused a segment once: no more tries in this process.
static REFUSED: AtomicBool = AtomicBool::new(false);
/// An X error arrived while attaching.
static ATTACH_FAILED: AtomicBool = AtomicBool::new(false);

unsafe extern "C" fn note_attach_error(_dpy: *mut Display, _event: *mut c_void) -> c_int {
    ATTACH_FAILED.store(true, Ordering::SeqCst);
    0
}

/// An `XImage` whose pixels live in a segment the server has attached.
pub struct SharedImage {
    /// The image (its `data` is the segment; `obdata` is `info`).
    pub image: *mut XImage,
    info: Box<SegmentInfo>,
    /// A put from the segment may still be read by the server.
    in_flight: bool,
}

impl SharedImage {
    /// A `w`×`h` image of `visual` and `depth` in shared memory, or `None`
    /// (no XShm, a remote server, no segment to be had).
    ///
    /// # Safety
    /// `dpy` is live; `visual` is one of its visuals.
    pub unsafe fn new(x: &Xlib, dpy: *mut Display, visual: *mut c_void, depth: u32, w: u32, h: u32) -> Option<Self> {
        if REFUSED.load(Ordering::Relaxed) {
            return None;
        }
        let s = xshm()?;
        // SAFETY: Xlib and XShm calls on a live display; the segment is
        // checked at each step and released on every failure.
        unsafe {
            if (s.query_extension)(dpy) == 0 {
                REFUSED.store(true, Ordering::Relaxed);
                return None;
            }
            let mut info = Box::new(SegmentInfo { shmseg: 0, shmid: -1, shmaddr: std::ptr::null_mut(), read_only: 1 });
            let image =
                (s.create_image)(dpy, visual, depth, super::xlib::Z_PIXMAP, std::ptr::null_mut(), &mut *info, w, h);
            if image.is_null() {
                return None;
            }
            let len = ((*image).bytes_per_line.max(0) as usize * h as usize).max(1);
            let forget_image = |image: *mut XImage| {
                (*image).data = std::ptr::null_mut();
                (*image).obdata = std::ptr::null_mut();
                if let Some(destroy) = (*image).destroy_image {
                    destroy(image);
                }
            };
            info.shmid = libc::shmget(libc::IPC_PRIVATE, len, libc::IPC_CREAT | 0o600);
            if info.shmid < 0 {
                forget_image(image);
                return None;
            }
            let addr = libc::shmat(info.shmid, std::ptr::null(), 0);
            if addr as isize == -1 {
                libc::shmctl(info.shmid, libc::IPC_RMID, std::ptr::null_mut());
                forget_image(image);
                return None;
            }
            info.shmaddr = addr.cast();
            (*image).data = addr.cast();
            ATTACH_FAILED.store(false, Ordering::SeqCst);
            let previous = (s.set_error_handler)(Some(note_attach_error));
            let attached = (s.attach)(dpy, &mut *info) != 0;
            (x.sync)(dpy, 0);
            (s.set_error_handler)(previous);
            // The segment goes when both sides have detached.
            libc::shmctl(info.shmid, libc::IPC_RMID, std::ptr::null_mut());
            if !attached || ATTACH_FAILED.load(Ordering::SeqCst) {
                REFUSED.store(true, Ordering::Relaxed);
                libc::shmdt(addr);
                forget_image(image);
                return None;
            }
            Some(SharedImage { image, info, in_flight: false })
        }
    }

    /// Wait until the server has read the last frame, before writing the next.
    ///
    /// # Safety
    /// `dpy` is the display the image was made on.
    pub unsafe fn wait(&mut self, x: &Xlib, dpy: *mut Display) {
        if self.in_flight {
            // SAFETY: a live display (caller).
            unsafe { (x.sync)(dpy, 0) };
            self.in_flight = false;
        }
    }

    /// Copy the image into `drawable` at (0, 0).
    ///
    /// # Safety
    /// `dpy` is the image's display, `gc` and `drawable` live on it.
    pub unsafe fn put(&mut self, x: &Xlib, dpy: *mut Display, drawable: Xid, gc: *mut c_void, w: u32, h: u32) {
        let Some(s) = xshm() else { return };
        // SAFETY: as the caller promises.
        unsafe {
            (s.put_image)(dpy, drawable, gc, self.image, 0, 0, 0, 0, w, h, 0);
            (x.flush)(dpy);
        }
        self.in_flight = true;
    }

    /// Detach both sides and free the image.
    ///
    /// # Safety
    /// `dpy` is the image's display.
    pub unsafe fn release(mut self, x: &Xlib, dpy: *mut Display) {
        let Some(s) = xshm() else { return };
        // SAFETY: the server detaches (and has finished reading, after the
        // sync) before our side unmaps; the image no longer points at it.
        unsafe {
            (s.detach)(dpy, &mut *self.info);
            (x.sync)(dpy, 0);
            libc::shmdt(self.info.shmaddr.cast());
            (*self.image).data = std::ptr::null_mut();
            (*self.image).obdata = std::ptr::null_mut();
            if let Some(destroy) = (*self.image).destroy_image {
                destroy(self.image);
            }
        }
    }
}
