//! The lecture's C programs as benchmark scenes: each `c_examples/*.c` built
//! once against gerel and once against Mesa (the system's libGLU, the
//! reference GLUT over libOSMesa — the same GLUT code, so both sides get the
//! same vertices), then driven frame by frame through the headless GLUT's
//! `GEREL_BENCH` protocol (see `glut::runtime::bench_loop`).

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};

/// A lecture program built for both sides.
pub struct Program {
    /// File stem in `c_examples/`.
    pub name: String,
    /// Linked against `libgerel.so`.
    pub gerel: PathBuf,
    /// Linked against libGLU, `libgerel_refglut.so` and `libOSMesa.so.8`.
    pub mesa: PathBuf,
}

fn cc(args: &[&str]) -> bool {
    Command::new("cc").args(args).status().is_ok_and(|s| s.success())
}

/// Build `libgerel.so` and the reference GLUT next to this executable; the
/// directory, or `None` (with a line on stderr).
fn libraries() -> Option<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let lib = std::env::current_exe().ok()?.parent()?.to_path_buf();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let release = lib.file_name().is_some_and(|n| n == "release");
    // One cargo run per package: built together, gerel's features would be
    // unified into the reference GLUT (which must not export gl*).
    for package in ["gerel", "gerel-refglut"] {
        let mut build = Command::new(&cargo);
        build.args(["build", "--quiet", "-p", package, "--lib", "--manifest-path"]).arg(root.join("Cargo.toml"));
        if release {
            build.arg("--release");
        }
        if !build.status().is_ok_and(|s| s.success()) {
            eprintln!("gerel-bench: cannot build {package}; the C programs are skipped");
            return None;
        }
    }
    Some(lib)
}

/// Build the programs of `c_examples/` whose file stem is `wanted` into
/// `out`; those that cannot be built are skipped with a line on stderr.
pub fn build(out: &Path, wanted: &dyn Fn(&str) -> bool) -> Vec<Program> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut sources: Vec<PathBuf> = std::fs::read_dir(root.join("c_examples"))
        .map(|d| d.filter_map(|e| Some(e.ok()?.path())).collect())
        .unwrap_or_default();
    sources.retain(|p| {
        p.extension().is_some_and(|e| e == "c") && p.file_stem().and_then(|s| s.to_str()).is_some_and(wanted)
    });
    sources.sort();
    if sources.is_empty() {
        return Vec::new();
    }
    let Some(lib) = libraries() else { return Vec::new() };
    let inc = format!("-I{}", root.join("include").display());
    let (libdir, rpath) = (format!("-L{}", lib.display()), format!("-Wl,-rpath,{}", lib.display()));
    let mut programs = Vec::new();
    for src in sources {
        let name = src.file_stem().unwrap_or_default().to_string_lossy().into_owned();
        let (object, gerel, mesa) =
            (out.join(format!("{name}.o")), out.join(format!("{name}-gerel")), out.join(format!("{name}-mesa")));
        let paths = [&src, &object, &gerel, &mesa].map(|p| p.to_string_lossy().into_owned());
        let [src_s, object_s, gerel_s, mesa_s] = paths.each_ref().map(String::as_str);
        let ok = cc(&["-std=c99", "-O2", &inc, "-c", src_s, "-o", object_s])
            && cc(&[object_s, "-o", gerel_s, &libdir, "-lgerel", "-lm", &rpath])
            && cc(&[
                object_s,
                "-o",
                mesa_s,
                &libdir,
                "-l:libGLU.so.1",
                "-lgerel_refglut",
                "-l:libOSMesa.so.8",
                "-lm",
                &rpath,
            ]);
        if ok {
            programs.push(Program { name, gerel, mesa });
        } else {
            eprintln!("gerel-bench: cannot build {} (cc, libGLU, libOSMesa); skipped", src.display());
        }
    }
    programs
}

/// A running program under the `GEREL_BENCH` protocol.
pub struct Running {
    child: Child,
    input: ChildStdin,
    output: BufReader<ChildStdout>,
}

impl Running {
    /// Start `exe` headless in `dir`, with `env` (the renderer's driver choice).
    pub fn start(exe: &Path, dir: &Path, env: &[(&str, &str)]) -> Option<Running> {
        let mut cmd = Command::new(exe);
        cmd.env_remove("LP_NUM_THREADS").env_remove("GALLIUM_DRIVER").env_remove("GEREL_THREADS").env_remove("DISPLAY");
        cmd.env("GEREL_HEADLESS", "1").env("GEREL_BENCH", "1").current_dir(dir);
        cmd.envs(env.iter().copied());
        let mut child = cmd.stdin(Stdio::piped()).stdout(Stdio::piped()).spawn().ok()?;
        let input = child.stdin.take()?;
        let output = BufReader::new(child.stdout.take()?);
        Some(Running { child, input, output })
    }

    /// Send a request; the answer after `gerel-bench ` (lines the program
    /// prints itself are skipped), `None` if the program ended.
    pub fn ask(&mut self, request: &str) -> Option<String> {
        writeln!(self.input, "{request}").ok()?;
        loop {
            let mut line = String::new();
            if self.output.read_line(&mut line).ok()? == 0 {
                return None;
            }
            if let Some(answer) = line.trim_end().strip_prefix("gerel-bench ") {
                return Some(answer.to_string());
            }
        }
    }

    /// One frame's time in ms.
    pub fn frame(&mut self) -> Option<f64> {
        Some(self.ask("frame")?.parse::<f64>().ok()? / 1e6)
    }

    /// The last frame's RGBA (bottom row first) and size, through `path`.
    pub fn image(&mut self, path: &Path) -> Option<(Vec<u8>, (usize, usize))> {
        let answer = self.ask(&format!("image {}", path.display()))?;
        let mut size = answer.split_whitespace().filter_map(|s| s.parse().ok());
        let size = (size.next()?, size.next()?);
        Some((std::fs::read(path).ok()?, size))
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
