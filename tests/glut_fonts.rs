//! GLUT's fonts are freeglut's: the glyph tables in `src/glut/font_data.rs`
//! are what the system's freeglut holds (`tests/c/font_dump.c` reads them from
//! libglut; `GEREL_WRITE_FONTS=1` rewrites the file), and a program drawing
//! and measuring every glyph of the nine fonts (`tests/c/glut_fonts.c`) prints
//! the same measures and reads back the same pixels on gerel as on freeglut
//! with Mesa (on Xvfb) — linked against gerel, and built against the system's
//! libraries and run on gerel through `gerel dropin`.

mod common;

use common::freeglut::FreeglutPair;
use common::{root, run as check};
use std::path::{Path, PathBuf};
use std::process::Command;

fn out_dir() -> PathBuf {
    let out = root().join("target").join("glut-fonts");
    std::fs::create_dir_all(&out).unwrap();
    out
}

/// `cc` `source` into `exe` with `args` (libraries last).
fn build(source: &str, exe: &Path, args: &[String]) {
    check(Command::new("cc").args(["-Wall", "-Werror"]).arg(root().join(source)).arg("-o").arg(exe).args(args));
}

#[test]
fn font_tables_are_the_system_freeglut_s() {
    let exe = out_dir().join("font_dump");
    build("tests/c/font_dump.c", &exe, &["-lglut".into()]);
    let text = String::from_utf8(check(&mut Command::new(&exe)).stdout).expect("utf-8");
    let path = root().join("src/glut/font_data.rs");
    if std::env::var_os("GEREL_WRITE_FONTS").is_some() {
        std::fs::write(&path, &text).unwrap();
    }
    let committed = std::fs::read_to_string(&path).expect("src/glut/font_data.rs");
    assert!(
        committed == text,
        "src/glut/font_data.rs is not the system freeglut's fonts: GEREL_WRITE_FONTS=1 cargo test --test glut_fonts"
    );
}

/// 512×512 RGBA images, one per pass of the program.
const PASS_BYTES: usize = 512 * 512 * 4;

fn compare(name: &str, ours: &Path, ours_text: &[u8], reference: &Path, reference_text: &[u8]) {
    let (a, b) = (std::fs::read(ours).unwrap(), std::fs::read(reference).unwrap());
    assert_eq!(
        String::from_utf8_lossy(ours_text),
        String::from_utf8_lossy(reference_text),
        "{name}: the measures differ from freeglut's"
    );
    assert_eq!(a.len(), b.len(), "{name}: a different number of passes");
    assert!(a.len() >= 10 * PASS_BYTES, "{name}: the program wrote {} bytes", a.len());
    for (pass, (x, y)) in a.chunks(PASS_BYTES).zip(b.chunks(PASS_BYTES)).enumerate() {
        let diff = common::diff(x, y, 512, 512);
        if diff.differing > 0 {
            let dir = out_dir();
            common::write_png(&dir.join(format!("{name}.{pass}.gerel.png")), x, 512, 512);
            common::write_png(&dir.join(format!("{name}.{pass}.freeglut.png")), y, 512, 512);
            panic!("{name}, pass {pass}: {diff} (images in {})", dir.display());
        }
        // A pass that drew nothing would pass trivially.
        let lit = x.chunks(4).filter(|p| p[1] > 128).count();
        assert!(lit > 500, "{name}, pass {pass}: only {lit} pixels drawn");
    }
}

#[test]
fn every_glyph_draws_and_measures_as_freeglut_s() {
    let dir = out_dir();
    let program = FreeglutPair::build("tests/c/glut_fonts.c", &dir);
    // The reference: freeglut and Mesa in a window on Xvfb (the window is
    // 512×512, so the screen is larger than the usual test server's).
    let reference = dir.join("freeglut.rgba");
    let reference_run = program.on_mesa("1024x768x24", &reference);

    let ours = dir.join("gerel.rgba");
    let run = program.linked(&ours);
    compare("linked", &ours, &run.stdout, &reference, &reference_run.stdout);

    // Built against the system's headers and freeglut, which name the fonts
    // by the addresses of its data symbols; run on gerel through the drop-in
    // directory, the program passes its own copies of them.
    let dropped = dir.join("dropin.rgba");
    let run = program.dropin(&dropped);
    compare("drop-in", &dropped, &run.stdout, &reference, &reference_run.stdout);
}
