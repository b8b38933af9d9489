//! Where a presented frame goes, and what a window system reports back.
//! Headless: a PNG file. With a display: an X11 window.

pub mod headless;
pub mod keys;
#[cfg(feature = "x11")]
mod shm;
#[cfg(feature = "x11")]
pub mod x11;

use keys::GlutKey;
#[cfg(not(feature = "x11"))]
pub use no_window_system::{Display, open_display};
#[cfg(feature = "x11")]
pub use x11::{X11Display as Display, open_display};

pub use crate::raster::framebuffer::Frame;

/// Receives every frame a window presents (`glutSwapBuffers`, or `glFlush` in a
/// single-buffered window), and carries the window-system requests GLUT makes.
pub trait Surface {
    /// Show (or store) a frame.
    fn present(&mut self, frame: Frame<'_>);
    /// The window system's id of the window (its events name it), if any.
    fn native_id(&self) -> Option<u32> {
        None
    }
    /// `glutSetWindowTitle`.
    fn set_title(&mut self, _title: &str) {}
    /// `glutReshapeWindow`: true when the window system will report the new
    /// size as an event; false when GLUT applies it itself.
    fn request_size(&mut self, _width: i32, _height: i32) -> bool {
        false
    }
    /// `glutPositionWindow`: true when the window system will report it.
    fn request_position(&mut self, _x: i32, _y: i32) -> bool {
        false
    }
    /// `glutFullScreen` / `glutLeaveFullScreen`, to `position` and `size`:
    /// true when the window system will report the new geometry.
    fn set_full_screen(&mut self, _on: bool, _position: (i32, i32), _size: (i32, i32)) -> bool {
        false
    }
    /// `glutShowWindow` (`shown`) / `glutHideWindow`: map or unmap it.
    fn set_shown(&mut self, _shown: bool) {}
    /// `glutPopWindow` (`raise`) / `glutPushWindow`.
    fn restack(&mut self, _raise: bool) {}
    /// `glutWarpPointer`, in window coordinates.
    fn warp_pointer(&mut self, _x: i32, _y: i32) {}
    /// `glutSetCursor` with a `GLUT_CURSOR_*` value.
    fn set_cursor(&mut self, _cursor: i32) {}
}

/// What happened to a window, in GLUT's terms (coordinates in window pixels,
/// y down; `state` is the X modifier and button mask).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)]
pub enum WindowEvent {
    /// Contents lost: display again.
    Expose,
    /// The window moved or changed size.
    Configure {
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    },
    /// `keycode` is the window system's, for auto-repeat detection.
    Key {
        down: bool,
        key: GlutKey,
        keycode: u8,
        x: i32,
        y: i32,
        state: u16,
    },
    /// `button` is GLUT's (0 left, 1 middle, 2 right, 3/4 wheel); `root` is
    /// the pointer on the screen (pop-up menus follow it across windows).
    Button {
        down: bool,
        button: i32,
        x: i32,
        y: i32,
        root: (i32, i32),
        state: u16,
    },
    Motion {
        x: i32,
        y: i32,
        root: (i32, i32),
        state: u16,
    },
    /// The pointer entered or left, at `root` on the screen.
    Crossing {
        entered: bool,
        root: (i32, i32),
    },
    /// `GLUT_HIDDEN`, `GLUT_FULLY_RETAINED`, `GLUT_PARTIALLY_RETAINED` or `GLUT_FULLY_COVERED`.
    Status(i32),
    /// The window manager's close button (`WM_DELETE_WINDOW`).
    Close,
}

/// Without the `x11` feature there is no display: every window is headless.
#[cfg(not(feature = "x11"))]
mod no_window_system {
    use super::{Surface, WindowEvent};
    use std::rc::Rc;
    use std::time::Duration;

    /// A display that cannot exist.
    pub enum Display {}

    /// Always headless.
    pub fn open_display(_name: Option<&str>) -> Option<Rc<Display>> {
        None
    }

    #[allow(missing_docs)]
    impl Display {
        pub fn screen_size(&self) -> (i32, i32) {
            match *self {}
        }
        pub fn pointer_buttons(&self) -> i32 {
            match *self {}
        }
        pub fn has_vidmode(&self) -> bool {
            match *self {}
        }
        pub fn create_window(
            self: &Rc<Self>,
            _title: &str,
            _size: (i32, i32),
            _position: (i32, i32),
        ) -> Option<Box<dyn Surface>> {
            match **self {}
        }
        pub fn create_child(
            self: &Rc<Self>,
            _parent: u32,
            _position: (i32, i32),
            _size: (i32, i32),
        ) -> Option<Box<dyn Surface>> {
            match **self {}
        }
        pub fn create_popup(self: &Rc<Self>, _position: (i32, i32), _size: (i32, i32)) -> Option<Box<dyn Surface>> {
            match **self {}
        }
        pub fn take_events(&self) -> Vec<(u32, WindowEvent)> {
            match *self {}
        }
        pub fn wait(&self, _timeout: Option<Duration>) {
            match *self {}
        }
        pub fn key_is_down(&self, _keycode: u8) -> bool {
            match *self {}
        }
        pub fn pointer(&self) -> Option<(i32, i32)> {
            match *self {}
        }
    }
}
