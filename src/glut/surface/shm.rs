//! Frames handed to the X server through shared memory (MIT-SHM), as Mesa's
//! software drivers present them: the frame is written once into a System V
//! segment the server has attached, and `ShmPutImage` copies it from there —
//! no megabyte through the socket per frame.
//!
//! The server reads the segment while it carries out the request, so the
//! segment is not written again before a round trip shows the request done
//! ([`SharedImage::pixels_mut`]); the round trip is taken only then, while
//! the next frame has been drawn meanwhile.

use x11rb::connection::Connection;
use x11rb::protocol::shm::ConnectionExt as _;
use x11rb::protocol::xproto::{ConnectionExt as _, ImageFormat};
use x11rb::rust_connection::RustConnection;

/// The server can attach segments of this process: it has MIT-SHM and is
/// local (a remote server's attach fails, found at the first image).
pub fn available(conn: &RustConnection) -> bool {
    conn.shm_query_version().ok().and_then(|c| c.reply().ok()).is_some()
}

/// A `width`×`height` 32-bit image in a segment both sides see.
pub struct SharedImage {
    seg: u32,
    addr: *mut u8,
    len: usize,
    /// Pixels per row.
    pub width: u16,
    /// Rows.
    pub height: u16,
    /// A `ShmPutImage` from the segment may still be read by the server.
    in_flight: bool,
}

impl SharedImage {
    /// A segment for a `width`×`height` frame at 4 bytes a pixel, attached by
    /// the server (read-only for it); `None` when the system or the server
    /// refuses one (then frames go through `PutImage`).
    pub fn new(conn: &RustConnection, width: u16, height: u16) -> Option<SharedImage> {
        let len = width as usize * height as usize * 4;
        // SAFETY: plain System V calls; the address is checked before use.
        let (id, addr) = unsafe {
            let id = libc::shmget(libc::IPC_PRIVATE, len.max(1), libc::IPC_CREAT | 0o600);
            if id < 0 {
                return None;
            }
            let addr = libc::shmat(id, std::ptr::null(), 0);
            if addr as isize == -1 {
                libc::shmctl(id, libc::IPC_RMID, std::ptr::null_mut());
                return None;
            }
            (id, addr.cast::<u8>())
        };
        let seg = conn.generate_id().ok();
        let attached = seg.is_some_and(|seg| {
            conn.shm_attach(seg, id as u32, true).ok().and_then(|cookie| cookie.check().ok()).is_some()
        });
        // Marked for removal now: the segment goes when both sides detach,
        // whatever ends the process.
        // SAFETY: `id` is the segment made above.
        unsafe { libc::shmctl(id, libc::IPC_RMID, std::ptr::null_mut()) };
        let image = SharedImage { seg: seg.unwrap_or(0), addr, len, width, height, in_flight: false };
        if !attached {
            // Dropping detaches our side only (the server never attached).
            return None;
        }
        Some(image)
    }

    /// The pixels to write the next frame into (4 bytes a pixel, rows top
    /// first, no padding), once the server has finished reading the last.
    pub fn pixels_mut(&mut self, conn: &RustConnection) -> &mut [u8] {
        if self.in_flight {
            // Any reply comes after the requests sent before it are done.
            let _ = conn.get_input_focus().ok().and_then(|c| c.reply().ok());
            self.in_flight = false;
        }
        // SAFETY: `addr` maps `len` bytes for the life of `self`, and the
        // server does not read them until the next `put`.
        unsafe { std::slice::from_raw_parts_mut(self.addr, self.len) }
    }

    /// Ask the server to copy the image into `window` at (0, 0).
    pub fn put(
        &mut self,
        conn: &RustConnection,
        window: u32,
        gc: u32,
        depth: u8,
    ) -> Result<(), x11rb::errors::ConnectionError> {
        let (w, h) = (self.width, self.height);
        conn.shm_put_image(
            window,
            gc,
            w,
            h,
            0,
            0,
            w,
            h,
            0,
            0,
            depth,
            ImageFormat::Z_PIXMAP.into(),
            false,
            self.seg,
            0,
        )?;
        self.in_flight = true;
        conn.flush()
    }

    /// Detach the server's side (ours goes when `self` is dropped).
    pub fn release(&self, conn: &RustConnection) {
        let _ = conn.shm_detach(self.seg);
    }
}

impl Drop for SharedImage {
    fn drop(&mut self) {
        // SAFETY: `addr` came from `shmat` and is not used after this.
        unsafe { libc::shmdt(self.addr.cast()) };
    }
}
