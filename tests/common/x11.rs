//! What the X11 tests share: a private Xvfb server, a program run on it with
//! its output read line by line, and finding a window by title.

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::mpsc::{Receiver, channel};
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

/// How long a program has to print an awaited line or to end.
const TIMEOUT: Duration = Duration::from_secs(10);

/// A program running on a display, its stdout read line by line.
pub struct Program {
    name: String,
    child: Child,
    lines: Receiver<String>,
    /// The lines read so far.
    pub seen: Vec<String>,
}

impl Program {
    /// Start `exe` with `args` on `display` (never headless).
    pub fn start(exe: &Path, display: &str, args: &[&str]) -> Program {
        let mut child = Command::new(exe)
            .args(args)
            .env("DISPLAY", display)
            .env_remove("GEREL_HEADLESS")
            .env_remove("GEREL_FRAMES")
            .stdout(Stdio::piped())
            .spawn()
            .unwrap();
        let stdout = child.stdout.take().unwrap();
        let (send, lines) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if send.send(line).is_err() {
                    break;
                }
            }
        });
        Program { name: exe.display().to_string(), child, lines, seen: Vec::new() }
    }

    /// Wait for the line `want` (other lines may come between), or fail.
    pub fn expect(&mut self, want: &str) {
        self.expect_where(want, |line| line == want)
    }

    /// Wait for a line starting with `want`, or fail.
    pub fn expect_prefix(&mut self, want: &str) {
        self.expect_where(want, |line| line.starts_with(want))
    }

    fn expect_where(&mut self, want: &str, found: impl Fn(&str) -> bool) {
        let deadline = Instant::now() + TIMEOUT;
        while let Some(left) = deadline.checked_duration_since(Instant::now()) {
            match self.lines.recv_timeout(left) {
                Ok(line) => {
                    let done = found(&line);
                    self.seen.push(line);
                    if done {
                        return;
                    }
                }
                Err(_) => break,
            }
        }
        let _ = self.child.kill();
        panic!("{}: no line {want:?}; it printed:\n{}", self.name, self.seen.join("\n"));
    }

    /// Stop the program (one that would run on), and reap it.
    pub fn kill(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    /// Wait for the program to end (failing after the timeout); its status,
    /// every line it printed in `seen`.
    pub fn wait(&mut self) -> ExitStatus {
        let deadline = Instant::now() + TIMEOUT;
        loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                self.seen.extend(self.lines.try_iter());
                return status;
            }
            if Instant::now() > deadline {
                let _ = self.child.kill();
                self.seen.extend(self.lines.try_iter());
                panic!("{} did not end; it printed:\n{}", self.name, self.seen.join("\n"));
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }
}
