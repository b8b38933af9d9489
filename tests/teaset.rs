//! freeglut's teacup and teaspoon (`glutSolidTeacup`, `glutWireTeaspoon`, …)
//! against freeglut and Mesa in an Xvfb window: `tests/c/teaset.c` draws
//! them lit, with the teapot whose patch code they share, and its Sierpinski
//! sponges (`glutSolidSierpinskiSponge`, `glutWireSierpinskiSponge`), and every pixel
//! read back must be Mesa's, linked against gerel (headless) and built
//! against the system's libraries through the drop-in directory.

mod common;

use common::freeglut::FreeglutPair;
use common::root;
use std::path::Path;

const SIZE: usize = 256;

fn compare(name: &str, ours: &Path, reference: &Path) {
    let (a, b) = (std::fs::read(ours).unwrap(), std::fs::read(reference).unwrap());
    assert_eq!((a.len(), b.len()), (SIZE * SIZE * 4, SIZE * SIZE * 4), "{name}: the program wrote the wrong size");
    let diff = common::diff(&a, &b, SIZE, SIZE);
    let dir = ours.parent().unwrap();
    common::write_png(&dir.join(format!("{name}.gerel.png")), &a, SIZE, SIZE);
    common::write_png(&dir.join(format!("{name}.mesa.png")), &b, SIZE, SIZE);
    assert_eq!(diff.differing, 0, "{name}: {diff} (images in {})", dir.display());
}

#[test]
fn the_tea_set_is_freeglut_s() {
    let dir = root().join("target").join("teaset");
    std::fs::create_dir_all(&dir).unwrap();
    let program = FreeglutPair::build("tests/c/teaset.c", &dir);
    let reference = dir.join("mesa.rgba");
    program.on_mesa("640x480x24", &reference);
    let ours = dir.join("gerel.rgba");
    program.linked(&ours);
    compare("linked", &ours, &reference);
    let dropped = dir.join("dropin.rgba");
    program.dropin(&dropped);
    compare("drop-in", &dropped, &reference);
}
