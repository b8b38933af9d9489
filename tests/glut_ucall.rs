//! freeglut 3.4's `*Ucall` setters against freeglut's: `tests/c/glut_ucall.c`
//! gives each callback a pointer of its own and prints what comes back;
//! built against gerel and against the system's freeglut and run on the
//! same kind of Xvfb screen, the lines are the same.

mod common;

use common::freeglut::FreeglutPair;
use common::root;

#[test]
fn user_data_callbacks_get_their_pointers_as_freeglut_s() {
    let dir = root().join("target").join("glut-ucall");
    std::fs::create_dir_all(&dir).unwrap();
    let program = FreeglutPair::build("tests/c/glut_ucall.c", &dir);
    let out = dir.join("unused");
    let text = |o: std::process::Output| String::from_utf8(o.stdout).expect("utf-8");
    let reference = text(program.on_mesa("640x480x24", &out));
    assert!(reference.contains("timer 42, data 4") && reference.ends_with("done\n"), "freeglut printed:\n{reference}");
    assert!(!reference.contains("called"), "a callback ran on freeglut that should not have:\n{reference}");
    let ours = text(program.linked_on_xvfb("640x480x24", &out));
    assert_eq!(ours, reference, "gerel printed:\n{ours}\nfreeglut:\n{reference}");
}
