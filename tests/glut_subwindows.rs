//! GLUT sub-windows against freeglut's: `tests/c/glut_subwindows.c` makes
//! sub-windows by each placement rule of `glutCreateSubWindow`, one inside
//! another, then moves, hides and resizes some, printing what `glutGet`
//! answers of every window. Built against gerel and against the system's
//! freeglut and Mesa, it runs in a window on Xvfb both ways and headless on
//! gerel: the three print the same lines, and the window's pixels read back
//! from the server (the server composing the sub-windows) equal, pixel for
//! pixel, freeglut's and gerel's headless PNG (which gerel composes itself).

mod common;

use common::freeglut::FreeglutPair;
use common::root;
use common::x11::{Program, Xvfb, find_window};
use gerel::glut::surface::x11::read_window;
use std::path::Path;
use std::process::Command;
use x11rb::connection::Connection;
use x11rb::rust_connection::RustConnection;

const TITLE: &str = "gerel sub-windows";
const SIZE: (u16, u16) = (320, 240);

/// The program in a window on its own Xvfb: the lines it printed up to
/// "shown" and the window's pixels then (RGBA, top row first).
fn in_window(exe: &Path) -> (Vec<String>, Vec<u8>) {
    let server = Xvfb::start();
    let mut program = Program::start(exe, &server.display, &[]);
    program.expect("shown");
    let (conn, screen) = RustConnection::connect(Some(&server.display)).unwrap();
    let window = find_window(&conn, TITLE, conn.setup().roots[screen].root);
    let pixels = read_window(&conn, window, SIZE.0, SIZE.1).expect("GetImage of the window");
    program.kill();
    (program.seen.clone(), pixels)
}

/// The lines in order: the order of the reshape callbacks differs (freeglut's
/// come from the window system's configure events, the one it makes for each
/// new window put back at the head of the queue, so the last window's
/// first), and only which lines there are is compared.
fn sorted(lines: &[String]) -> Vec<String> {
    let mut lines = lines.to_vec();
    lines.sort();
    lines
}

#[test]
fn sub_windows_are_placed_answered_and_shown_as_freeglut_s() {
    let dir = root().join("target").join("glut-subwindows");
    std::fs::create_dir_all(&dir).unwrap();
    let program = FreeglutPair::build("tests/c/glut_subwindows.c", &dir);
    let (gerel_exe, system_exe) = program.executables();

    let (reference, reference_pixels) = in_window(system_exe);
    assert!(reference.iter().any(|l| l.starts_with("changed: window 7")), "freeglut's run ended early:\n{reference:?}");
    let (windowed, windowed_pixels) = in_window(gerel_exe);
    assert_eq!(sorted(&windowed), sorted(&reference), "in a window, gerel printed otherwise than freeglut");

    // Headless: 60 turns of the frame clock (0.96 s) cover the program's steps.
    let png = dir.join("glut_subwindows.headless.png");
    let out = common::run(
        Command::new(gerel_exe).env("GEREL_HEADLESS", "1").env("GEREL_FRAMES", "60").env("GEREL_OUTPUT", &png),
    );
    let headless: Vec<String> = String::from_utf8(out.stdout).unwrap().lines().map(str::to_string).collect();
    assert_eq!(sorted(&headless), sorted(&reference), "headless, gerel printed otherwise than freeglut");
    let headless_pixels = tiny_skia::Pixmap::load_png(&png).expect("headless PNG").data().to_vec();

    let flip = |rgba: &[u8]| -> Vec<u8> { rgba.chunks(4 * SIZE.0 as usize).rev().flatten().copied().collect() };
    common::write_png(&dir.join("freeglut-window.png"), &flip(&reference_pixels), SIZE.0 as usize, SIZE.1 as usize);
    let differing = |a: &[u8], b: &[u8]| a.chunks(4).zip(b.chunks(4)).filter(|(p, q)| p[..3] != q[..3]).count();
    assert_eq!(reference_pixels.len(), windowed_pixels.len());
    assert_eq!(reference_pixels.len(), headless_pixels.len());
    assert_eq!(differing(&windowed_pixels, &reference_pixels), 0, "gerel's window differs from freeglut's");
    assert_eq!(
        differing(&headless_pixels, &reference_pixels),
        0,
        "gerel's headless PNG differs from freeglut's window"
    );
}
