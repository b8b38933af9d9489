//! The lecture's programs from C: each `c_examples/*.c` is compiled once to an
//! object file, linked against gerel (`-lgerel`) and against Mesa
//! (`libOSMesa.so.8` plus `gerel-refglut`, gerel's own GLUT and GLU driving
//! OSMesa, so both sides get the same vertices), run headless, and the two
//! PNGs compared pixel by pixel — against llvmpipe and against softpipe. On
//! Mesa's side GLU is the system's libGLU, so gerel's GLU is checked against the
//! real one. The bar: every pixel identical to llvmpipe.

mod common;

use common::programs::{programs_match_mesa, sources};
use common::root;

#[test]
fn lecture_programs_match_mesa() {
    let examples = sources(&root().join("c_examples"));
    assert!(examples.len() >= 14, "expected the lecture's programs in c_examples/");
    programs_match_mesa("c_examples", &examples);
}
