//! What the X11 tests share: a private Xvfb server and finding a window by title.

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};
use x11rb::protocol::xproto::{AtomEnum, ConnectionExt as _};
use x11rb::rust_connection::RustConnection;

/// An Xvfb server on a free display, stopped when dropped.
pub struct Xvfb {
    server: Child,
    /// The display name, `:N`.
    pub display: String,
}

impl Xvfb {
    /// Start one on a display number the server picks, its screen 640×480.
    pub fn start() -> Xvfb {
        Xvfb::with_screen("640x480x24")
    }

    /// Start one whose screen is `geometry` (`WxHxDEPTH`).
    pub fn with_screen(geometry: &str) -> Xvfb {
        let mut server = Command::new("Xvfb")
            .args(["-displayfd", "1", "-screen", "0", geometry, "-nolisten", "tcp"])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("Xvfb must be installed for the window tests (apt-get install -y xvfb)");
        let mut number = String::new();
        BufReader::new(server.stdout.take().unwrap()).read_line(&mut number).unwrap();
        assert!(!number.trim().is_empty(), "Xvfb did not report its display");
        Xvfb { server, display: format!(":{}", number.trim()) }
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.server.kill();
        let _ = self.server.wait();
    }
}

/// The top-level window titled `title` (`WM_NAME`), waiting up to 10 s for it.
pub fn find_window(conn: &RustConnection, title: &str, root_window: u32) -> u32 {
    let deadline = Instant::now() + Duration::from_secs(10);
    while Instant::now() < deadline {
        let children = conn.query_tree(root_window).unwrap().reply().unwrap().children;
        for w in children {
            let name = conn.get_property(false, w, AtomEnum::WM_NAME, AtomEnum::STRING, 0, 64).unwrap().reply();
            if name.is_ok_and(|n| n.value == title.as_bytes()) {
                return w;
            }
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    panic!("no window titled {title:?} appeared");
}
