//! The C ABI from C: `tests/c/api_check.c` is compiled once, linked against
//! gerel (`libgerel.so`) and against Mesa's `libOSMesa.so.8`, and both programs
//! must print the same thing: the same GL errors for the same misuse, the same
//! queried state, the same pixel checksums.

use std::path::{Path, PathBuf};
use std::process::Command;

fn target_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target")
}

fn profile() -> &'static str {
    if cfg!(debug_assertions) { "debug" } else { "release" }
}

/// Build the cdylib (`cargo test` builds only the rlib) and return its directory.
fn build_library() -> PathBuf {
    let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    cmd.args(["build", "--lib"]).current_dir(env!("CARGO_MANIFEST_DIR"));
    if profile() == "release" {
        cmd.arg("--release");
    }
    assert!(cmd.status().expect("run cargo build").success(), "cargo build --lib failed");
    target_dir().join(profile())
}

fn run(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?} failed: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8 output")
}

fn compile(source: &Path, object: &Path) {
    let include = format!("-I{}", PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("include").display());
    run(Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", &include, "-c"])
        .arg(source)
        .arg("-o")
        .arg(object));
}

/// Compile `tests/c/<name>.c` once, link it against gerel and against Mesa,
/// run both and compare what they print, line by line.
fn same_output_as_mesa(name: &str) {
    let lib_dir = build_library();
    let out = target_dir().join("c_api");
    std::fs::create_dir_all(&out).unwrap();
    let object = out.join(format!("{name}.o"));
    compile(&PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("tests/c/{name}.c")), &object);
    let with_gerel = out.join(format!("{name}_gerel"));
    let with_mesa = out.join(format!("{name}_mesa"));
    run(Command::new("cc")
        .arg(&object)
        .arg("-o")
        .arg(&with_gerel)
        .arg(format!("-L{}", lib_dir.display()))
        .arg("-lgerel")
        .arg(format!("-Wl,-rpath,{}", lib_dir.display())));
    run(Command::new("cc").arg(&object).arg("-o").arg(&with_mesa).arg("-l:libOSMesa.so.8"));
    let ours = run(&mut Command::new(&with_gerel));
    let theirs = run(&mut Command::new(&with_mesa));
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
    same_output_as_mesa("api_check");
}

/// The OSMesa calls: return values, outputs, buffers in every format.
#[test]
fn c_program_sees_the_same_osmesa_as_mesa() {
    same_output_as_mesa("osmesa_check");
}
