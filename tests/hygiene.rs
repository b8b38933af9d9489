//! The source is formatted (`cargo fmt --check`), so the suite fails on drift.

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
