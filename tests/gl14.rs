//! GL 1.4's vertex attributes and point parameters from C, pixel by pixel
//! against Mesa: each `tests/c/gl14/*.c` built against gerel and against
//! OSMesa (see `common::programs`), every pixel identical to llvmpipe.

mod common;

use common::programs::{programs_match_mesa, sources};
use common::root;

#[test]
fn gl14_programs_match_mesa() {
    let programs = sources(&root().join("tests").join("c").join("gl14"));
    assert!(programs.len() >= 3, "expected the GL 1.4 programs in tests/c/gl14/");
    programs_match_mesa("gl14", &programs);
}
