//! Textbook-style programs for what the lecture programs do not use (the
//! GLU tessellator, …), pixel by pixel against Mesa: each
//! `tests/c/textbook/*.c` built against gerel and against OSMesa with the
//! system's libGLU (see `common::programs`), every pixel identical to llvmpipe.

mod common;

use common::programs::{programs_match_mesa, sources};
use common::root;

#[test]
fn textbook_programs_match_mesa() {
    let programs = sources(&root().join("tests").join("c").join("textbook"));
    assert!(!programs.is_empty(), "expected programs in tests/c/textbook/");
    programs_match_mesa("textbook", &programs);
}
