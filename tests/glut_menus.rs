//! GLUT menus as freeglut's: `tests/c/glut_menus.c` built against gerel and
//! against the system's freeglut and Mesa answers the menu calls alike
//! (headless for gerel), and in a window on Xvfb, driven by the same XTEST
//! pointer — a press that opens the menu, a drag through a sub-menu, a click
//! on an entry, a press outside — prints the same callbacks and shows the
//! same menus, pixel for pixel.

mod common;

use common::x11::{Program, Xvfb};
use common::{cargo_build, root, run as check};
use gerel::glut::fonts;
use gerel::glut::menu::{BORDER, Entry, EntryKind, Menu};
use gerel::glut::surface::x11::read_area;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;
use x11rb::connection::Connection;
use x11rb::protocol::xproto::{BUTTON_PRESS_EVENT, BUTTON_RELEASE_EVENT, ConnectionExt as _, MOTION_NOTIFY_EVENT};
use x11rb::protocol::xtest::ConnectionExt as _;
use x11rb::rust_connection::RustConnection;

/// The program built against gerel and against the system's freeglut, once
/// for the binary's tests: they run in parallel, and one test's `cc` writing
/// an executable while the other runs it fails the run (EACCES, seen in CI).
fn build() -> (PathBuf, PathBuf) {
    static BUILT: std::sync::OnceLock<(PathBuf, PathBuf)> = std::sync::OnceLock::new();
    BUILT.get_or_init(build_both).clone()
}

fn build_both() -> (PathBuf, PathBuf) {
    let lib = cargo_build(&["--lib"]);
    let dir = root().join("target").join("glut-menus");
    std::fs::create_dir_all(&dir).unwrap();
    let source = root().join("tests/c/glut_menus.c");
    let (gerel, system) = (dir.join("glut_menus-gerel"), dir.join("glut_menus-system"));
    check(
        Command::new("cc")
            .args(["-Wall", "-Werror"])
            .arg(&source)
            .arg("-o")
            .arg(&gerel)
            .arg(format!("-I{}", root().join("include").display()))
            .arg(format!("-L{}", lib.display()))
            .arg(format!("-Wl,-rpath,{}", lib.display()))
            .arg("-lgerel"),
    );
    check(Command::new("cc").args(["-Wall", "-Werror"]).arg(&source).arg("-o").arg(&system).args(["-lglut", "-lGL"]));
    (gerel, system)
}

#[test]
fn menus_answer_queries_as_freeglut_s() {
    let (gerel, system) = build();
    let ours = check(Command::new(&gerel).arg("query").env("GEREL_HEADLESS", "1"));
    let server = Xvfb::start();
    let theirs = check(Command::new(&system).arg("query").env("DISPLAY", &server.display));
    let (ours, theirs) = (String::from_utf8_lossy(&ours.stdout), String::from_utf8_lossy(&theirs.stdout));
    assert_eq!(ours, theirs, "gerel's answers (left) and freeglut's");
    assert!(ours.contains("items 5") && ours.contains("destroyed menu 3"), "{ours}");
}

/// Every line the program printed but the frames (how often a window is
/// redrawn after a menu closes is the X server's business), once it ended.
fn finish(mut program: Program) -> Vec<String> {
    let status = program.wait();
    assert!(status.success(), "the program ended with {status}");
    program.seen.into_iter().filter(|l| l != "display").collect()
}

/// The program's menus as gerel measures them (freeglut's Helvetica 18).
fn menu_sizes() -> ((i32, i32), (i32, i32), i32) {
    let font = fonts::MENU_FONT;
    let menu = |entries: &[(&str, EntryKind)]| {
        let mut m = Menu::new(1, None, font);
        m.entries = entries.iter().map(|(l, k)| Entry { label: l.as_bytes().to_vec(), kind: *k }).collect();
        m
    };
    let v = EntryKind::Value(0);
    let main = menu(&[("Red", v), ("Green", v), ("Shapes", EntryKind::SubMenu(Some(1))), ("Blue", v), ("Quit", v)]);
    let shapes = menu(&[("Sphere", v), ("Teapot", v)]);
    (main.size(), shapes.size(), main.entry_height())
}

/// One run under XTEST: the lines printed and the screen's pixels around the
/// menu twice (the menu alone, then with its sub-menu open).
fn session(exe: &Path) -> (Vec<String>, Vec<Vec<u8>>) {
    let server = Xvfb::with_screen("800x600x24");
    let mut program = Program::start(exe, &server.display, &[]);
    program.expect("display");
    let (conn, screen) = RustConnection::connect(Some(&server.display)).unwrap();
    let root_window = conn.setup().roots[screen].root;
    let sync = |conn: &RustConnection| conn.get_input_focus().unwrap().reply().map(|_| ()).unwrap();
    let fake = |kind: u8, detail: u8, x: i32, y: i32| {
        conn.xtest_fake_input(kind, detail, 0, root_window, x as i16, y as i16, 0).unwrap();
        sync(&conn);
        // Each step is seen and drawn before the next (freeglut draws a
        // menu in its main loop's next turn).
        std::thread::sleep(Duration::from_millis(150));
    };
    let to = |x: i32, y: i32| fake(MOTION_NOTIFY_EVENT, 0, x, y);
    let button = |b: u8, down: bool| fake(if down { BUTTON_PRESS_EVENT } else { BUTTON_RELEASE_EVENT }, b, 0, 0);
    let ((w, h), (sw, sh), eh) = menu_sizes();
    // The middle of entry `i` (from 0) of a menu at `at`.
    let entry = |at: (i32, i32), i: i32| (at.0 + 10, at.1 + BORDER + i * eh + eh / 2);
    let mut shots = Vec::new();
    let mut shot = |width: i32, height: i32, at: (i32, i32)| {
        // freeglut draws a menu's window in a later turn of its loop than
        // the one that opened it.
        std::thread::sleep(Duration::from_millis(500));
        let area = read_area(&conn, root_window, (at.0 as i16, at.1 as i16), width as u16, height as u16);
        let area = area.expect("GetImage of the screen");
        let png = exe.with_extension(format!("{}.png", shots.len()));
        common::write_png(&png, &flip(&area, width as usize), width as usize, height as usize);
        shots.push(area);
    };

    // The window is at the screen's origin: freeglut takes a button's
    // position in the window for one on the screen, so only there do its
    // menus see a button where it is. A right press at (150, 150) opens
    // the menu there; drag to "Shapes", its sub-menu opens beside it; on to
    // "Teapot" in it, and release: as in freeglut, the menus stay open (the
    // window that opened them has the dragging pointer, and its menu's lit
    // entry is the sub-menu's); a left click on "Teapot" chooses it.
    let at = (150, 150);
    to(at.0, at.1);
    button(3, true);
    program.expect_prefix("status 1");
    // (freeglut shows the menu's window black until the pointer lights an entry.)
    let (x, y) = entry(at, 0);
    to(x, y);
    shot(w, h, at);
    let (x, y) = entry(at, 2);
    to(x, y);
    let sub = (at.0 + w, at.1 + 2 * eh);
    let (x, y) = entry(sub, 1);
    to(x, y);
    button(3, false);
    shot(w + sw, h.max(2 * eh + sh), at);
    button(1, true);
    // The menus close (the status callback) before the choice is made.
    program.expect_prefix("status 0");
    // glutGetMenu answers the first menu there (freeglut's closing made it
    // current for the status callback).
    program.expect_prefix("menu 2 value 11");
    button(1, false);

    // A click (press and release without moving) leaves the menu open; a
    // left click on "Green" chooses it.
    let at = (30, 30);
    to(at.0, at.1);
    button(3, true);
    button(3, false);
    program.expect_prefix("status 1");
    let (x, y) = entry(at, 1);
    to(x, y);
    button(1, true);
    program.expect_prefix("status 0");
    program.expect_prefix("menu 2 value 2");
    button(1, false);

    // A press outside the open menu closes it and is not the mouse
    // callback's; the release after is.
    to(100, 100);
    button(3, true);
    button(3, false);
    program.expect_prefix("status 1");
    to(260, 30);
    button(1, true);
    program.expect_prefix("status 0");
    button(1, false);
    program.expect_prefix("mouse 0 1");

    // "Quit" ends the program.
    let at = (20, 20);
    to(at.0, at.1);
    button(3, true);
    let (x, y) = entry(at, 4);
    to(x, y);
    button(3, false);
    (finish(program), shots)
}

/// Rows in the other order (screen shots are top row first, PNGs written
/// bottom row first).
fn flip(rgba: &[u8], width: usize) -> Vec<u8> {
    rgba.chunks(width * 4).rev().flatten().copied().collect()
}

#[test]
fn menus_pop_up_follow_the_pointer_and_choose_as_freeglut_s() {
    let (gerel, system) = build();
    let (ours, our_shots) = session(&gerel);
    let (theirs, their_shots) = session(&system);
    assert_eq!(ours, theirs, "gerel's callbacks (left) and freeglut's");
    for (i, (a, b)) in our_shots.iter().zip(&their_shots).enumerate() {
        let differing = a.chunks(4).zip(b.chunks(4)).filter(|(p, q)| p != q).count();
        assert_eq!(differing, 0, "screen shot {i}: {differing} pixels differ from freeglut's menus");
        // A menu was there: its grey (0.7 of 255, rounded down as 8-bit
        // colour conversion does 178.5 in f32, 178.49…) and black text.
        assert!(a.chunks(4).any(|p| p[..3] == [178, 178, 178]), "shot {i} shows no menu");
        assert!(a.chunks(4).any(|p| p[..3] == [0, 0, 0]), "shot {i} shows no text");
    }
}
