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

use common::freeglut::FreeglutPair;
use common::root;
use std::path::{Path, PathBuf};

const BYTES: usize = 64 * 64 * 4;

fn out_dir() -> PathBuf {
    let out = root().join("target").join("visuals");
    std::fs::create_dir_all(&out).unwrap();
    out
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
    let dir = out_dir();
    let program = FreeglutPair::build("tests/c/visuals.c", &dir);
    let reference = dir.join("mesa.rgba");
    let reference_run = program.on_mesa("640x480x24", &reference);
    assert!(
        String::from_utf8_lossy(&reference_run.stdout).starts_with("alpha bits 0,"),
        "Mesa's window was expected to have no alpha bits"
    );
    let ours = dir.join("gerel.rgba");
    let run = program.linked(&ours);
    compare("linked", &ours, &run.stdout, &reference, &reference_run.stdout);
    let dropped = dir.join("dropin.rgba");
    let run = program.dropin(&dropped);
    compare("drop-in", &dropped, &run.stdout, &reference, &reference_run.stdout);
}
