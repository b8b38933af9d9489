//! The X11 window, under Xvfb (`apt-get install xvfb`): a GLUT program linked
//! against gerel opens its window on the server; the window's pixels, read
//! back with `GetImage`, equal the headless PNG of the same program; input
//! made with XTEST reaches the right callbacks with the right arguments; a
//! resize re-runs reshape and display at the new size; the window manager's
//! close ends the program with status 0.

mod common;

use common::x11::{Program, Xvfb, find_window};
use common::{cargo_build, root, run as check};
use gerel::glut::surface::x11::read_window;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use x11rb::connection::Connection;
use x11rb::protocol::xproto::{
    BUTTON_PRESS_EVENT, BUTTON_RELEASE_EVENT, ClientMessageEvent, ConfigureWindowAux, ConnectionExt as _,
    CreateWindowAux, EventMask, KEY_PRESS_EVENT, KEY_RELEASE_EVENT, MOTION_NOTIFY_EVENT, WindowClass,
};
use x11rb::protocol::xtest::ConnectionExt as _;
use x11rb::rust_connection::RustConnection;

const TITLE: &str = "gerel window test";

/// The test program, compiled against `include/` and linked with gerel (once).
fn build_program() -> PathBuf {
    static EXE: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    EXE.get_or_init(build_program_once).clone()
}

fn build_program_once() -> PathBuf {
    let lib = cargo_build(&["--lib"]);
    let out = root().join("target").join("window-test");
    std::fs::create_dir_all(&out).unwrap();
    let exe = out.join("window_events");
    check(
        Command::new("cc")
            .args(["-Wall", "-Werror"])
            .arg(root().join("tests/c/window_events.c"))
            .arg("-o")
            .arg(&exe)
            .arg(format!("-I{}", root().join("include").display()))
            .arg(format!("-L{}", lib.display()))
            .arg(format!("-Wl,-rpath,{}", lib.display()))
            .args(["-lgerel", "-lm"]),
    );
    exe
}

/// The headless PNG of the program at `args`, as RGBA top row first.
fn headless_image(exe: &Path, args: &[&str], name: &str) -> Vec<u8> {
    let png = root().join("target/window-test").join(format!("{name}.headless.png"));
    check(Command::new(exe).args(args).env("GEREL_HEADLESS", "1").env("GEREL_OUTPUT", &png).stdout(Stdio::null()));
    tiny_skia::Pixmap::load_png(&png).expect("headless PNG").data().to_vec()
}

fn keycode(conn: &RustConnection, keysym: u32) -> u8 {
    let setup = conn.setup();
    let (min, max) = (setup.min_keycode, setup.max_keycode);
    let map = conn.get_keyboard_mapping(min, max - min + 1).unwrap().reply().unwrap();
    let per = map.keysyms_per_keycode as usize;
    let i = map.keysyms.chunks(per).position(|k| k[0] == keysym).expect("keysym on the server's keyboard");
    min + i as u8
}

fn compare(window: &[u8], headless: &[u8], what: &str) {
    assert_eq!(window.len(), headless.len(), "{what}: sizes differ");
    let differing = window.chunks(4).zip(headless.chunks(4)).filter(|(a, b)| a[..3] != b[..3]).count();
    println!("{what}: {} pixels, {differing} differ between the window and the headless PNG", window.len() / 4);
    assert_eq!(differing, 0, "{what}: the window does not show the headless picture");
}

#[test]
fn a_glut_window_on_xvfb_shows_the_frame_and_delivers_input_resize_and_close() {
    let exe = build_program();
    let server = Xvfb::start();
    let started = Instant::now();
    let mut program = Program::start(&exe, &server.display, &[]);
    program.expect("queries 1 1 1 0");
    program.expect("reshape 200 150 0 0");
    program.expect("display 200 150 0 0");
    println!(
        "start to first frame presented: {:.1} ms (Xvfb, debug or release as built)",
        started.elapsed().as_secs_f64() * 1e3
    );

    let (conn, screen) = RustConnection::connect(Some(&server.display)).unwrap();
    let root_window = conn.setup().roots[screen].root;
    let window = find_window(&conn, TITLE, root_window);
    let geometry = conn.get_geometry(window).unwrap().reply().unwrap();
    assert_eq!((geometry.x, geometry.y, geometry.width, geometry.height), (10, 20, 200, 150), "window geometry");
    let shown = read_window(&conn, window, 200, 150).unwrap();
    compare(&shown, &headless_image(&exe, &[], "window_events"), "200x150 frame");

    let sync = |conn: &RustConnection| conn.get_input_focus().unwrap().reply().map(|_| ()).unwrap();
    let fake = |kind: u8, detail: u8, x: i16, y: i16| {
        conn.xtest_fake_input(kind, detail, 0, root_window, x, y, 0).unwrap();
        sync(&conn);
    };
    let key = |sym: u32, down: bool| {
        fake(if down { KEY_PRESS_EVENT } else { KEY_RELEASE_EVENT }, keycode(&conn, sym), 0, 0);
    };
    let button = |b: u8, down: bool| fake(if down { BUTTON_PRESS_EVENT } else { BUTTON_RELEASE_EVENT }, b, 0, 0);

    // The pointer enters at window (50, 40).
    fake(MOTION_NOTIFY_EVENT, 0, 60, 60);
    program.expect("entry 1 0 0 0");
    program.expect("passive 50 40 0 0");
    // Keys: a character, Shift with it (GLUT_KEY_SHIFT_L = 112, modifier 1), an arrow (GLUT_KEY_LEFT = 100), Escape.
    key(0x61, true);
    key(0x61, false);
    program.expect("keyboard 97 50 40 0");
    program.expect("keyboard_up 97 50 40 0");
    key(0xffe1, true);
    key(0x61, true);
    key(0x61, false);
    key(0xffe1, false);
    program.expect("special 112 50 40 0");
    program.expect("keyboard 65 50 40 1");
    program.expect("keyboard_up 65 50 40 1");
    program.expect("special_up 112 50 40 1");
    key(0xff51, true);
    key(0xff51, false);
    program.expect("special 100 50 40 0");
    program.expect("special_up 100 50 40 0");
    key(0xff1b, true);
    key(0xff1b, false);
    program.expect("keyboard 27 50 40 0");
    // Buttons: a left drag (motion with the button held), the right button, the wheel as buttons 3 and 4.
    button(1, true);
    program.expect("mouse 0 0 50 40");
    fake(MOTION_NOTIFY_EVENT, 0, 70, 70);
    program.expect("motion 60 50 0 0");
    button(1, false);
    program.expect("mouse 0 1 60 50");
    button(3, true);
    button(3, false);
    program.expect("mouse 2 0 60 50");
    program.expect("mouse 2 1 60 50");
    button(4, true);
    button(4, false);
    program.expect("mouse 3 0 60 50");
    button(5, true);
    program.expect("mouse 4 0 60 50");
    button(5, false);
    // With a wheel callback (registered from a key callback), the wheel goes there, presses only.
    key(0x77, true);
    key(0x77, false);
    program.expect("keyboard 119 60 50 0");
    button(4, true);
    button(4, false);
    button(5, true);
    button(5, false);
    program.expect("wheel 0 1 60 50");
    program.expect("wheel 0 -1 60 50");
    // glutWarpPointer moves the pointer in window coordinates; glutSetCursor hides it.
    key(0x6d, true);
    key(0x6d, false);
    program.expect("passive 5 6 0 0");
    key(0x63, true);
    key(0x63, false);
    program.expect("cursor 101 0 0 0");
    let pointer = conn.query_pointer(window).unwrap().reply().unwrap();
    assert_eq!((pointer.win_x, pointer.win_y), (5, 6), "pointer after glutWarpPointer");
    fake(MOTION_NOTIFY_EVENT, 0, 70, 70);
    program.expect("passive 60 50 0 0");

    // Resize: reshape and display at the new size, and the window shows it.
    conn.configure_window(window, &ConfigureWindowAux::new().width(320).height(240)).unwrap();
    sync(&conn);
    program.expect("reshape 320 240 0 0");
    program.expect("display 320 240 0 0");
    sync(&conn);
    let shown = read_window(&conn, window, 320, 240).unwrap();
    compare(&shown, &headless_image(&exe, &["320", "240"], "window_events_320x240"), "320x240 frame after resize");

    // Covered by another window and uncovered: the server has lost the
    // pixels (no backing store), the program displays the same frame again,
    // and gerel must send it although it equals the last one it sent.
    let cover = conn.generate_id().unwrap();
    let magenta = CreateWindowAux::new().background_pixel(0xff00ff).override_redirect(1);
    let root_depth = conn.setup().roots[screen].root_depth;
    conn.create_window(root_depth, cover, root_window, 0, 0, 400, 300, 0, WindowClass::INPUT_OUTPUT, 0, &magenta)
        .unwrap();
    conn.map_window(cover).unwrap();
    sync(&conn);
    conn.destroy_window(cover).unwrap();
    sync(&conn);
    // The exposure's display may come after one still queued from the
    // resize: wait (up to 5 s) for the window to show the frame again.
    let expected = headless_image(&exe, &["320", "240"], "window_events_320x240");
    let waiting = Instant::now();
    let mut shown = read_window(&conn, window, 320, 240).unwrap();
    while shown.chunks(4).zip(expected.chunks(4)).any(|(a, b)| a[..3] != b[..3]) && waiting.elapsed().as_secs() < 5 {
        std::thread::sleep(Duration::from_millis(20));
        shown = read_window(&conn, window, 320, 240).unwrap();
    }
    compare(&shown, &expected, "320x240 frame after exposure");

    // glutPositionWindow: the position callback; glutFullScreenToggle: the whole
    // screen (no window manager on Xvfb, so gerel sets the geometry), and back.
    key(0x70, true);
    key(0x70, false);
    program.expect("position 30 40 0 0");
    let geometry = conn.get_geometry(window).unwrap().reply().unwrap();
    assert_eq!((geometry.x, geometry.y), (30, 40), "window position after glutPositionWindow");
    fake(MOTION_NOTIFY_EVENT, 0, 90, 90);
    key(0x66, true);
    key(0x66, false);
    program.expect("position 0 0 0 0");
    program.expect("reshape 640 480 0 0");
    program.expect("display 640 480 0 0");
    key(0x66, true);
    key(0x66, false);
    // One ConfigureNotify: position first, then reshape, as freeglut orders them.
    program.expect("position 30 40 0 0");
    program.expect("reshape 320 240 0 0");

    // Mapped and unobscured: the window-status callback heard GLUT_FULLY_RETAINED (its place among the first lines varies).
    assert!(program.seen.iter().any(|l| l == "status 1 0 0 0"), "no window status: {:?}", program.seen);

    // The window manager's close button: close callback, then exit(0).
    let atom = |name: &str| conn.intern_atom(false, name.as_bytes()).unwrap().reply().unwrap().atom;
    let close = ClientMessageEvent::new(32, window, atom("WM_PROTOCOLS"), [atom("WM_DELETE_WINDOW"), 0, 0, 0, 0]);
    conn.send_event(false, window, EventMask::NO_EVENT, close).unwrap();
    sync(&conn);
    program.expect("close 1 0 0 0");
    let status = program.wait();
    assert!(status.success(), "exit status {status}");
}

#[test]
fn an_unreachable_display_falls_back_to_headless_with_one_line() {
    let exe = build_program();
    let png = root().join("target/window-test/fallback.png");
    let _ = std::fs::remove_file(&png);
    let out = Command::new(&exe)
        .env("DISPLAY", ":4093")
        .env_remove("GEREL_HEADLESS")
        .env("GEREL_OUTPUT", &png)
        .output()
        .unwrap();
    assert!(out.status.success());
    let mut stderr = String::new();
    out.stderr.as_slice().read_to_string(&mut stderr).unwrap();
    assert_eq!(stderr.lines().count(), 1, "one line on stderr, got:\n{stderr}");
    assert!(stderr.contains("cannot use display \":4093\""), "{stderr}");
    assert!(png.exists(), "the headless PNG was written");
}
