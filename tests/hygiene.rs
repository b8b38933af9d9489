//! The source is formatted (`cargo fmt --check`), so the suite fails on drift;
//! and the README's `cargo run` picks the right binary.

#[test]
fn source_is_formatted() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = std::process::Command::new(cargo)
        .args(["fmt", "--all", "--", "--check"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output();
    match out {
        Ok(o) => assert!(o.status.success(), "cargo fmt --check:\n{}", String::from_utf8_lossy(&o.stdout)),
        Err(e) => panic!("cannot run cargo fmt: {e}"),
    }
}

/// The README's main command is `cargo run --release -- run c_examples/light.c`:
/// `cargo run` must pick the `gerel` tool without `--bin` (there are two binaries).
#[test]
fn cargo_run_without_bin_runs_the_gerel_tool() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = std::process::Command::new(cargo)
        .args(["run", "-q", "--", "cflags"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run cargo");
    assert!(out.status.success(), "cargo run -- cflags:\n{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("include"), "gerel cflags prints the include directory");
}
