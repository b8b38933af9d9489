//! Drop-in use: every lecture program built the usual way against the
//! system's Mesa and freeglut (`cc prog.c -lglut -lGLU -lGL -lm`, system
//! headers) runs unchanged on gerel through `gerel dropin`'s directory on
//! `LD_LIBRARY_PATH`; the loader loads gerel once and nothing of Mesa's or
//! freeglut's, and the picture equals the one gerel renders when linked directly.

use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn profile() -> &'static str {
    if cfg!(debug_assertions) { "debug" } else { "release" }
}

fn check(cmd: &mut Command) -> std::process::Output {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?}:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

#[test]
fn system_built_programs_run_on_gerel_through_the_dropin_directory() {
    let mut build = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    build.args(["build", "--bin", "gerel", "--lib"]).current_dir(root());
    if profile() == "release" {
        build.arg("--release");
    }
    check(&mut build);
    let bin_dir = root().join("target").join(profile());
    let dropin =
        String::from_utf8(check(Command::new(bin_dir.join("gerel")).arg("dropin")).stdout).unwrap().trim().to_string();
    let out = root().join("target").join("dropin-test");
    std::fs::create_dir_all(&out).unwrap();
    for name in ["light", "teapot", "shapes", "quadrics", "spinning_teapot", "wire_shapes"] {
        let src = root().join("c_examples").join(format!("{name}.c"));
        // Against the system: Mesa's and freeglut's headers and libraries.
        let system_exe = out.join(format!("{name}-system"));
        check(Command::new("cc").arg(&src).arg("-o").arg(&system_exe).args(["-lglut", "-lGLU", "-lGL", "-lm"]));
        let direct_exe = out.join(format!("{name}-gerel"));
        check(
            Command::new("cc")
                .arg(&src)
                .arg("-o")
                .arg(&direct_exe)
                .arg(format!("-I{}", root().join("include").display()))
                .arg(format!("-L{}", bin_dir.display()))
                .arg(format!("-Wl,-rpath,{}", bin_dir.display()))
                .args(["-lgerel", "-lm"]),
        );
        let dropin_png = out.join(format!("{name}.dropin.png"));
        let direct_png = out.join(format!("{name}.gerel.png"));
        let run = check(
            Command::new(&system_exe)
                .env("LD_LIBRARY_PATH", &dropin)
                .env("LD_DEBUG", "files")
                .env("GEREL_HEADLESS", "1")
                .env("GEREL_FRAMES", "3")
                .env("GEREL_OUTPUT", &dropin_png),
        );
        check(
            Command::new(&direct_exe)
                .env("GEREL_HEADLESS", "1")
                .env("GEREL_FRAMES", "3")
                .env("GEREL_OUTPUT", &direct_png),
        );
        let loader = String::from_utf8_lossy(&run.stderr);
        let inits: Vec<&str> = loader.lines().filter(|l| l.contains("calling init:")).collect();
        let gerel_inits = inits.iter().filter(|l| l.contains(&dropin)).count();
        assert_eq!(gerel_inits, 1, "{name}: gerel must be loaded exactly once:\n{}", inits.join("\n"));
        for foreign in ["libglut.so.3.12.0", "libGLX_mesa", "libGLU.so.1.3", "libGL.so.1.7"] {
            assert!(!loader.contains(foreign), "{name}: the loader still loaded {foreign}");
        }
        let a = std::fs::read(&dropin_png).expect("drop-in run wrote its PNG");
        let b = std::fs::read(&direct_png).expect("direct run wrote its PNG");
        assert!(a == b, "{name}: drop-in and direct pictures differ");
        println!("{name:<16} drop-in run on gerel, picture identical to the direct link");
    }
}
