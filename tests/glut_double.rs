//! A `GLUT_DOUBLE` window has a back buffer as GL says: what display draws
//! shows at `glutSwapBuffers`, not at `glFlush`, and `glDrawBuffer(GL_FRONT)`
//! draws into what the window shows (`tests/c/glut_double.c`, headless PNG).

mod common;

use common::{cargo_build, root, run as check};
use std::process::Command;

#[test]
fn glut_double_buffered_windows_show_what_is_swapped() {
    let lib = cargo_build(&["--lib"]);
    let out = root().join("target/glut-double");
    std::fs::create_dir_all(&out).unwrap();
    let exe = out.join("glut_double");
    check(
        Command::new("cc")
            .args(["-Wall", "-Werror"])
            .arg(root().join("tests/c/glut_double.c"))
            .arg("-o")
            .arg(&exe)
            .arg(format!("-I{}", root().join("include").display()))
            .arg(format!("-L{}", lib.display()))
            .arg(format!("-Wl,-rpath,{}", lib.display()))
            .args(["-lgerel", "-lm"]),
    );
    let png = out.join("double.png");
    let run = check(Command::new(&exe).env("GEREL_HEADLESS", "1").env("GEREL_FRAMES", "1").env("GEREL_OUTPUT", &png));
    let text = String::from_utf8_lossy(&run.stdout);
    assert!(text.contains("GL_DOUBLEBUFFER 1"), "{text}");
    assert!(text.contains("GL_DRAW_BUFFER 0x405"), "the back buffer by default: {text}");
    assert!(text.contains("error 0x0"), "{text}");
    let img = tiny_skia::Pixmap::load_png(&png).expect("the window's PNG");
    let px = |x: u32, y: u32| {
        let p = img.pixel(x, y).unwrap();
        (p.red(), p.green(), p.blue())
    };
    assert_eq!(px(24, 24), (255, 0, 0), "the swapped frame (red), not the unswapped green");
    assert_eq!(px(4, 4), (0, 0, 255), "front-buffer drawing shows at glFlush");
}
