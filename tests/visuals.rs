//! The visual a GLUT window gets, against freeglut with Mesa in an Xvfb
//! window: `tests/c/visuals.c` asks for `GLUT_RGBA` (which is `GLUT_RGB`:
//! freeglut asks GLX for alpha bits only with `GLUT_ALPHA`), then blends with
//! the destination's alpha, reads alpha back, copies pixels and a texture
//! from the window — all of which see alpha 1 in a buffer without alpha. It
//! must print the same and read back the same pixels linked against gerel
//! (headless) and built against the system's libraries through the drop-in
//! directory, as on Mesa. (The window has a depth buffer: without one,
//! llvmpipe draws into GLX windows with its 8-bit linear rasterizer, whose
//! rounding gerel does not follow.)

mod common;

use common::x11::Xvfb;
use common::{cargo_build, root, run as check};
use std::path::{Path, PathBuf};
use std::process::Command;

const BYTES: usize = 64 * 64 * 4;

fn out_dir() -> PathBuf {
    let out = root().join("target").join("visuals");
    std::fs::create_dir_all(&out).unwrap();
    out
}

fn build(exe: &Path, args: &[String]) {
    let source = root().join("tests/c/visuals.c");
    check(Command::new("cc").args(["-Wall", "-Werror"]).arg(source).arg("-o").arg(exe).args(args));
}

fn compare(name: &str, ours: &Path, ours_text: &[u8], reference: &Path, reference_text: &[u8]) {
    assert_eq!(
        String::from_utf8_lossy(ours_text),
        String::from_utf8_lossy(reference_text),
        "{name}: the values read back differ from Mesa's"
    );
    let (a, b) = (std::fs::read(ours).unwrap(), std::fs::read(reference).unwrap());
    assert_eq!((a.len(), b.len()), (BYTES, BYTES), "{name}: the programs wrote the wrong sizes");
    let diff = common::diff(&a, &b, 64, 64);
    if diff.differing > 0 {
        let dir = out_dir();
        common::write_png(&dir.join(format!("{name}.gerel.png")), &a, 64, 64);
        common::write_png(&dir.join(format!("{name}.mesa.png")), &b, 64, 64);
        panic!("{name}: {diff} (images in {})", dir.display());
    }
}

#[test]
fn a_glut_rgb_window_has_no_alpha_as_with_freeglut_and_mesa() {
    let lib = cargo_build(&["--bin", "gerel", "--lib"]);
    let dir = out_dir();
    let (gerel_exe, system_exe) = (dir.join("visuals-gerel"), dir.join("visuals-system"));
    build(
        &gerel_exe,
        &[
            format!("-I{}", root().join("include").display()),
            format!("-L{}", lib.display()),
            format!("-Wl,-rpath,{}", lib.display()),
            "-lgerel".into(),
        ],
    );
    build(&system_exe, &["-lglut".into(), "-lGL".into()]);

    let server = Xvfb::with_screen("640x480x24");
    let reference = dir.join("mesa.rgba");
    let reference_run = check(Command::new(&system_exe).arg(&reference).env("DISPLAY", &server.display));
    drop(server);
    assert!(
        String::from_utf8_lossy(&reference_run.stdout).starts_with("alpha bits 0,"),
        "Mesa's window was expected to have no alpha bits"
    );

    let ours = dir.join("gerel.rgba");
    let run = check(Command::new(&gerel_exe).arg(&ours).env("GEREL_HEADLESS", "1"));
    compare("linked", &ours, &run.stdout, &reference, &reference_run.stdout);

    let dropin = String::from_utf8(check(Command::new(lib.join("gerel")).arg("dropin")).stdout).unwrap();
    let dropped = dir.join("dropin.rgba");
    let run =
        check(Command::new(&system_exe).arg(&dropped).env("LD_LIBRARY_PATH", dropin.trim()).env("GEREL_HEADLESS", "1"));
    compare("drop-in", &dropped, &run.stdout, &reference, &reference_run.stdout);
}
