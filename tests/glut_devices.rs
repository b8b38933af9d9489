//! GLUT's input devices, game mode, video resizing and overlays against freeglut's:
//! `tests/c/glut_devices.c` prints every answer of `glutDeviceGet`, the
//! joystick queries, game mode and overlay layers, and sets every device callback; built
//! against gerel and against the system's freeglut, both run on the same
//! kind of Xvfb screen, the two print the same lines (and no device callback
//! is ever called). Headless, where freeglut cannot run, gerel answers as on
//! a screen whose one mode game mode may use.

mod common;

use common::freeglut::FreeglutPair;
use common::root;

#[test]
fn device_and_game_mode_answers_are_freeglut_s() {
    let dir = root().join("target").join("glut-devices");
    std::fs::create_dir_all(&dir).unwrap();
    let program = FreeglutPair::build("tests/c/glut_devices.c", &dir);
    let out = dir.join("unused");
    let text = |o: std::process::Output| String::from_utf8(o.stdout).expect("utf-8");
    // The screen is the headless one's size, so "1920x1080" is the screen's own mode.
    let reference = text(program.on_mesa("1920x1080x24", &out));
    assert!(reference.contains("unknown device query: -1"), "freeglut's run ended early:\n{reference}");
    assert!(!reference.contains("called"), "a device callback was called on freeglut:\n{reference}");
    let ours = text(program.linked_on_xvfb("1920x1080x24", &out));
    for (k, (a, b)) in reference.lines().zip(ours.lines()).enumerate() {
        assert_eq!(b, a, "line {} differs from freeglut's", k + 1);
    }
    assert_eq!(ours.lines().count(), reference.lines().count(), "gerel printed:\n{ours}");

    // Headless: the same answers but for the pointer (no server to ask: 3
    // buttons) and game mode, which the headless screen's one mode allows.
    let headless = text(program.linked(&out));
    assert!(headless.contains("start: glutDeviceGet(GLUT_NUM_MOUSE_BUTTONS) = 3"), "{headless}");
    assert!(headless.contains("enter 640x480: 0"), "{headless}");
    assert!(headless.contains("enter 1920x1080: window 2, current 2"), "{headless}");
    assert!(headless.contains("entered: game mode active 1 possible 1 size 1920x1080"), "{headless}");
    assert!(headless.contains("left: game mode active 0"), "{headless}");
    let same =
        |line: &&str| !line.contains("NUM_MOUSE_BUTTONS") && !line.contains("game mode") && !line.contains("enter ");
    let strip = |t: &str| t.lines().filter(same).map(str::to_string).collect::<Vec<_>>();
    assert_eq!(strip(&headless), strip(&reference));
}
