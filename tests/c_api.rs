//! The C ABI from C: `tests/c/api_check.c` is compiled once, linked against
//! gerel (`libgerel.so`) and against Mesa's `libOSMesa.so.8`, and both programs
//! must print the same thing: the same GL errors for the same misuse, the same
//! queried state, the same pixel checksums; `tests/c/imaging_check.c`, the
//! imaging subset as Mesa has it (every entry point, none implemented); and
//! `tests/c/glu_scale_check.c`, `tests/c/glu_mipmap3d_check.c` and
//! `tests/c/glu_tess_check.c`, gerel's GLU against the system's libGLU.

mod common;

use common::{cargo_build, root, run};
use std::path::Path;
use std::process::Command;

/// What `cmd` printed (it must succeed).
fn stdout_of(cmd: &mut Command) -> String {
    String::from_utf8(run(cmd).stdout).expect("utf-8 output")
}

fn compile(source: &Path, object: &Path) {
    let include = format!("-I{}", root().join("include").display());
    run(Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", &include, "-c"])
        .arg(source)
        .arg("-o")
        .arg(object));
}

/// Compile `tests/c/<name>.c` once, link it against gerel and against Mesa
/// (with `mesa_first`, libraries linked before `libOSMesa.so.8`, such as
/// the system's libGLU), run both and compare what they print, line by line.
fn same_output_as_mesa(name: &str, mesa_first: &[&str]) {
    let lib_dir = cargo_build(&["--lib"]);
    let out = root().join("target").join("c_api");
    std::fs::create_dir_all(&out).unwrap();
    let object = out.join(format!("{name}.o"));
    compile(&root().join(format!("tests/c/{name}.c")), &object);
    let with_gerel = out.join(format!("{name}_gerel"));
    let with_mesa = out.join(format!("{name}_mesa"));
    run(Command::new("cc")
        .arg(&object)
        .arg("-o")
        .arg(&with_gerel)
        .arg(format!("-L{}", lib_dir.display()))
        .arg("-lgerel")
        .arg(format!("-Wl,-rpath,{}", lib_dir.display()))
        .arg("-lm"));
    run(Command::new("cc").arg(&object).arg("-o").arg(&with_mesa).args(mesa_first).args(["-l:libOSMesa.so.8", "-lm"]));
    let ours = stdout_of(&mut Command::new(&with_gerel));
    let theirs = stdout_of(&mut Command::new(&with_mesa));
    std::fs::write(out.join(format!("{name}.gerel.txt")), &ours).unwrap();
    std::fs::write(out.join(format!("{name}.mesa.txt")), &theirs).unwrap();
    let mut mismatches = Vec::new();
    for (a, b) in ours.lines().zip(theirs.lines()) {
        if a != b {
            mismatches.push(format!("gerel: {a}\n mesa: {b}"));
        }
    }
    println!("{name}: {} lines compared", theirs.lines().count());
    assert_eq!(ours.lines().count(), theirs.lines().count(), "{name}: different number of lines");
    assert!(mismatches.is_empty(), "{name}: C-visible differences from Mesa:\n{}", mismatches.join("\n"));
}

/// GL errors for misuse, queried state, pixel checksums.
#[test]
fn c_program_sees_the_same_gl_as_mesa() {
    same_output_as_mesa("api_check", &[]);
}

/// The OSMesa calls: return values, outputs, buffers in every format.
#[test]
fn c_program_sees_the_same_osmesa_as_mesa() {
    same_output_as_mesa("osmesa_check", &[]);
}

/// The imaging subset and compressed 3-D images: the same errors, nothing
/// written back, the same enables and queries refused.
#[test]
fn the_imaging_subset_is_mesas() {
    same_output_as_mesa("imaging_check", &[]);
}

/// `gluScaleImage` against the system's libGLU (over OSMesa, whose
/// `glGetIntegerv` it reads the pixel-store modes with): every format and
/// type, the store modes, the errors — the same bytes.
#[test]
fn glu_scale_image_is_libglus() {
    same_output_as_mesa("glu_scale_check", &["-l:libGLU.so.1"]);
}

/// gluBuild3DMipmaps and gluBuild3DMipmapLevels against the system's
/// libGLU: every level of 8-bit chains of many shapes and formats, scaled
/// and not, with skips and level ranges, and the errors — the same bytes.
#[test]
fn glu_3d_mipmaps_are_libglus() {
    same_output_as_mesa("glu_mipmap3d_check", &["-l:libGLU.so.1"]);
}

/// The tessellator against the system's libGLU: fifteen shapes (convex,
/// concave, holes either way round, the Red Book's `tess.c` and
/// `tesswind.c` contours, a spiral, duplicated and collinear vertices,
/// contours too short to draw, touching contours, a pentagram, 310 vertices
/// past the cache with a self-crossing inner contour, a comb crossing its
/// spine) under every winding rule, with edge flags, boundary only, the
/// `_DATA` callbacks, no combine callback, given normals and a tilted
/// plane: every callback with its arguments (combined coordinates to 17
/// digits) and the drawn pixels' hash; then the misuse errors, GLU 1.1's
/// calls and a deletion mid-polygon.
#[test]
fn glu_tessellator_is_libglus() {
    same_output_as_mesa("glu_tess_check", &["-l:libGLU.so.1"]);
}
