//! GLX, under Xvfb: X11 programs that do not use GLUT, built against the
//! system's Mesa (`cc prog.c -lGL -lX11`), run unchanged on gerel through the
//! drop-in directory. `tests/c/glx_check.c` prints what it observes (GLX
//! answers, GL state and errors, the window's pixels read back from the
//! server) and must print the same on Mesa and on gerel; Debian's `glxgears`
//! must draw its gears and count frames, and `glxinfo` must describe gerel.

mod common;

use common::x11::{Xvfb, find_window};
use common::{cargo_build, root, run as check};
use gerel::glut::surface::x11::read_window;
use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};
use x11rb::connection::Connection;
use x11rb::rust_connection::RustConnection;

/// `gerel dropin`'s directory (built once).
fn dropin() -> String {
    static DIR: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let bin = cargo_build(&["--bin", "gerel", "--lib"]);
        String::from_utf8(check(Command::new(bin.join("gerel")).arg("dropin")).stdout).unwrap().trim().to_string()
    })
    .clone()
}

/// The loader loaded gerel once and none of Mesa's GL libraries (`LD_DEBUG=files` output).
fn assert_served_by_gerel(what: &str, loader_log: &str, dropin: &str) {
    let inits: Vec<&str> = loader_log.lines().filter(|l| l.contains("calling init:")).collect();
    let gerel = inits.iter().filter(|l| l.contains(dropin)).count();
    assert_eq!(gerel, 1, "{what}: gerel must be loaded exactly once:\n{}", inits.join("\n"));
    for foreign in ["libGLX_mesa", "libGL.so.1.7", "libGLdispatch", "swrast_dri"] {
        assert!(!loader_log.contains(foreign), "{what}: the loader still loaded {foreign}");
    }
}

fn on_gerel(cmd: &mut Command, display: &str) -> Output {
    let dir = dropin();
    let out = check(cmd.env("DISPLAY", display).env("LD_LIBRARY_PATH", &dir).env("LD_DEBUG", "files"));
    assert_served_by_gerel(&format!("{cmd:?}"), &String::from_utf8_lossy(&out.stderr), &dir);
    out
}

fn build_glx_check() -> PathBuf {
    let out = root().join("target").join("glx-test");
    std::fs::create_dir_all(&out).unwrap();
    let exe = out.join("glx_check");
    check(
        Command::new("cc")
            .args(["-Wall", "-Werror"])
            .arg(root().join("tests/c/glx_check.c"))
            .arg("-o")
            .arg(&exe)
            .args(["-lGL", "-lX11", "-lm"]),
    );
    // The same program compiles unchanged against gerel's GL/glx.h.
    check(
        Command::new("cc")
            .args(["-Wall", "-Werror", "-fsyntax-only"])
            .arg(format!("-I{}", root().join("include").display()))
            .arg(root().join("tests/c/glx_check.c")),
    );
    exe
}

/// The one line where Mesa's answer is not GL's: reading `GL_FRONT` of a
/// double-buffered window after a swap. Mesa's drisw (llvmpipe) presents the
/// back buffer with PutImage and never fills the front renderbuffer it makes
/// for reading, so it returns black; GLX 1.4 §3.3.10 and GL 1.3 §4.3.2 say
/// the front buffer holds what was swapped, which gerel returns.
const FRONT_READ: &str = "glReadPixels(GL_FRONT), top row first";

#[test]
fn glx_program_sees_the_same_as_on_mesa() {
    let server = Xvfb::start();
    let exe = build_glx_check();
    let mesa = check(Command::new(&exe).env("DISPLAY", &server.display).env("GALLIUM_DRIVER", "llvmpipe"));
    let ours = on_gerel(&mut Command::new(&exe), &server.display);
    let (mesa, ours) = (String::from_utf8_lossy(&mesa.stdout), String::from_utf8_lossy(&ours.stdout));
    let out = root().join("target/glx-test");
    std::fs::write(out.join("glx_check.mesa.txt"), mesa.as_bytes()).unwrap();
    std::fs::write(out.join("glx_check.gerel.txt"), ours.as_bytes()).unwrap();
    let value = |text: &str, key: &str| {
        text.lines().find(|l| l.starts_with(key)).map(|l| l[44..].split_whitespace().next().unwrap_or("").to_string())
    };
    let (mesa_lines, our_lines): (Vec<&str>, Vec<&str>) = (mesa.lines().collect(), ours.lines().collect());
    assert_eq!(mesa_lines.len(), our_lines.len(), "Mesa:\n{mesa}\ngerel:\n{ours}");
    let mut same = 0;
    for (m, g) in mesa_lines.iter().zip(&our_lines) {
        if m.starts_with(FRONT_READ) {
            continue;
        }
        assert_eq!(m, g, "gerel's GLX differs from Mesa's");
        same += 1;
    }
    let black = value(&mesa, "window before the swap").unwrap();
    let swapped = value(&ours, "window after glXSwapBuffers").unwrap();
    assert_eq!(value(&mesa, FRONT_READ).unwrap(), black, "Mesa's front read changed: recheck FRONT_READ");
    assert_eq!(value(&ours, FRONT_READ).unwrap(), swapped, "gerel's front buffer is not the swapped frame");
    println!("glx_check: {same} lines identical to Mesa (window pixels included); GL_FRONT read as GL specifies");
}

#[test]
fn glxgears_draws_its_gears_on_gerel() {
    let server = Xvfb::start();
    let dir = dropin();
    let mut gears = Command::new("glxgears")
        .env("DISPLAY", &server.display)
        .env("LD_LIBRARY_PATH", &dir)
        .env("LD_DEBUG", "files")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("glxgears must be installed (apt-get install -y mesa-utils)");
    let stderr = gears.stderr.take().unwrap();
    let loader = std::thread::spawn(move || {
        let mut log = String::new();
        std::io::Read::read_to_string(&mut BufReader::new(stderr), &mut log).unwrap();
        log
    });
    let (conn, screen) = RustConnection::connect(Some(&server.display)).expect("connect to Xvfb");
    let root_window = conn.setup().roots[screen].root;
    let window = find_window(&conn, "glxgears", root_window);
    // glxgears reports frames every 5 seconds.
    let mut report = String::new();
    let mut lines = BufReader::new(gears.stdout.take().unwrap()).lines();
    let deadline = Instant::now() + Duration::from_secs(20);
    while Instant::now() < deadline {
        match lines.next() {
            Some(Ok(l)) if l.contains("frames in") => {
                report = l;
                break;
            }
            Some(Ok(_)) => {}
            _ => break,
        }
    }
    let pixels = read_window(&conn, window, 300, 300).expect("window pixels");
    let _ = gears.kill();
    let _ = gears.wait();
    let frames: u32 = report.split_whitespace().next().and_then(|n| n.parse().ok()).unwrap_or(0);
    assert!(frames > 10, "glxgears drew too few frames: {report:?}");
    // Its three gears: red, green and blue, lit, on black.
    let count = |f: &dyn Fn(&[u8]) -> bool| pixels.chunks_exact(4).filter(|p| f(p)).count();
    // (materials (0.8, 0.1, 0), (0, 0.8, 0.2), (0.2, 0.2, 1)): one channel dominates.
    // The bounds are a quarter or less of what a 300×300 frame shows (~16k red,
    // ~4k green, ~3.5k blue pixels whatever the angle), so any frame with the
    // three gears passes and a black, blank or one-colour window does not.
    let dominant = |p: &[u8], c: usize| p[c] > 100 && (0..3).all(|k| k == c || p[k] * 2 < p[c]);
    let red = count(&|p| dominant(p, 0));
    let green = count(&|p| dominant(p, 1));
    let blue = count(&|p| dominant(p, 2));
    assert!(red > 5000 && green > 1000 && blue > 1000, "gears not seen: red {red}, green {green}, blue {blue}");
    assert_served_by_gerel("glxgears", &loader.join().unwrap(), &dir);
    println!("glxgears on gerel: {report}; gear pixels red {red}, green {green}, blue {blue}");
}

#[test]
fn glxinfo_describes_gerel() {
    let server = Xvfb::start();
    let out = on_gerel(&mut Command::new("glxinfo"), &server.display);
    let text = String::from_utf8_lossy(&out.stdout);
    for want in [
        "direct rendering: Yes",
        "GLX version: 1.4",
        "OpenGL vendor string: gerel",
        "OpenGL renderer string: gerel software rasterizer",
        "OpenGL version string: 1.5 gerel",
    ] {
        assert!(text.contains(want), "glxinfo lacks {want:?}:\n{text}");
    }
    assert!(text.contains("GLX Visuals") && text.contains("GLXFBConfigs"), "glxinfo listed no visuals:\n{text}");
}
