//! `gerel`: build and run OpenGL/GLUT C programs against gerel.
//!
//! ```text
//! gerel run prog.c [-o out.png] [--frames N] [-- args...]
//! gerel cflags        # -I for gerel's GL/glu.h/glut.h
//! gerel libs          # -L/-rpath/-l flags: cc prog.c $(gerel cflags) $(gerel libs)
//! gerel sdk           # print the directory with libGL.so, libGLU.so, libglut.so and pkg-config files
//! gerel dropin        # print a directory to put first in LD_LIBRARY_PATH: Mesa's and freeglut's sonames, all gerel
//! gerel piglit [--reference] [--jobs N] [--out FILE] [--only TEST...]
//!                     # piglit's GL 1.x tests on gerel (and Mesa), as a Markdown table
//! ```

mod piglit;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const USAGE: &str = "usage:
  gerel run prog.c [-o out.png] [--frames N] [-- program arguments]
      (a window when DISPLAY is set, else prog.png; -o always writes a PNG, headless)
  gerel cflags
  gerel libs
  gerel sdk
  gerel dropin
  gerel piglit [--reference] [--jobs N] [--out FILE] [--only TEST...]
      (piglit's GL 1.0-1.5 tests under GLX on an Xvfb, on gerel; --reference: on Mesa too)";

/// The directory holding `libgerel.so` (the one this executable was built with).
fn lib_dir() -> PathBuf {
    std::env::current_exe().ok().and_then(|p| p.parent().map(Path::to_path_buf)).unwrap_or_else(|| PathBuf::from("."))
}

fn include_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("include")
}

/// Make sure `libgerel.so` exists next to this executable and, when run from
/// the source tree, is current: `cargo run` builds the executable and the
/// library's rlib, not the shared library, so a stale one would otherwise be
/// what the drop-in directory serves.
fn ensure_library() -> Result<PathBuf, String> {
    let dir = lib_dir();
    let lib = dir.join("libgerel.so");
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml");
    if lib.exists() && !manifest.exists() {
        return Ok(dir);
    }
    let release = dir.file_name().is_some_and(|n| n == "release");
    let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    cmd.args(["build", "--quiet", "--lib", "--manifest-path"]).arg(&manifest);
    if release {
        cmd.arg("--release");
    }
    match cmd.status() {
        Ok(s) if s.success() && lib.exists() => Ok(dir),
        _ => Err(format!("{} is missing; build it with `cargo build --release`", lib.display())),
    }
}

/// The install-style directory: `libGL.so`, `libGLU.so`, `libglut.so` (all
/// gerel) and `pkgconfig/{gl,glu,glut}.pc`, so `cc prog.c -lglut -lGLU -lGL`
/// and `pkg-config --libs glut` work unchanged.
fn ensure_sdk() -> Result<PathBuf, String> {
    let dir = ensure_library()?;
    let sdk = dir.join("gerel-sdk");
    let pc = sdk.join("pkgconfig");
    std::fs::create_dir_all(&pc).map_err(|e| format!("{}: {e}", pc.display()))?;
    for name in ["libgerel.so", "libGL.so", "libGLU.so", "libglut.so", "libOSMesa.so"] {
        let link = sdk.join(name);
        if std::fs::symlink_metadata(&link).is_err() {
            std::os::unix::fs::symlink("../libgerel.so", &link).map_err(|e| format!("{}: {e}", link.display()))?;
        }
    }
    let inc = include_dir();
    for (file, name, desc, libs) in [
        ("gl.pc", "gl", "gerel's OpenGL 1.3", "-lGL"),
        ("glu.pc", "glu", "gerel's GLU", "-lGLU"),
        ("glut.pc", "glut", "gerel's GLUT (freeglut-compatible)", "-lglut"),
        ("osmesa.pc", "osmesa", "gerel's OSMesa", "-lOSMesa"),
    ] {
        let text = format!(
            "prefix={}\nlibdir=${{prefix}}\nincludedir={}\n\nName: {name}\nDescription: {desc}\nVersion: {}\nLibs: -L${{libdir}} -Wl,-rpath,${{libdir}} {libs}\nCflags: -I${{includedir}}\n",
            sdk.display(),
            inc.display(),
            env!("CARGO_PKG_VERSION")
        );
        std::fs::write(pc.join(file), text).map_err(|e| format!("{file}: {e}"))?;
    }
    Ok(sdk)
}

/// The drop-in directory: the sonames programs built against Mesa and freeglut
/// load (`libGL.so.1`, `libOpenGL.so.0`, `libGLU.so.1`, `libglut.so.3`,
/// `libglut.so.3.12`, `libOSMesa.so.8`), all links to the one `libgerel.so`, so
/// `LD_LIBRARY_PATH=$(gerel dropin) ./prog` runs an unmodified binary on gerel.
fn ensure_dropin() -> Result<PathBuf, String> {
    let dir = ensure_library()?;
    let dropin = dir.join("dropin");
    std::fs::create_dir_all(&dropin).map_err(|e| format!("{}: {e}", dropin.display()))?;
    for name in ["libGL.so.1", "libOpenGL.so.0", "libGLU.so.1", "libglut.so.3", "libglut.so.3.12", "libOSMesa.so.8"] {
        let link = dropin.join(name);
        if std::fs::symlink_metadata(&link).is_err() {
            std::os::unix::fs::symlink("../libgerel.so", &link).map_err(|e| format!("{}: {e}", link.display()))?;
        }
    }
    Ok(dropin)
}

fn cflags() -> String {
    format!("-I{}", include_dir().display())
}

fn libs(sdk: &Path) -> Vec<String> {
    vec![
        format!("-L{}", sdk.display()),
        format!("-Wl,-rpath,{}", sdk.display()),
        "-lglut".into(),
        "-lGLU".into(),
        "-lGL".into(),
        "-lm".into(),
    ]
}

struct RunArgs {
    source: PathBuf,
    output: Option<PathBuf>,
    frames: Option<u64>,
    program_args: Vec<String>,
}

fn parse_run(args: &[String]) -> Result<RunArgs, String> {
    let mut source = None;
    let mut output = None;
    let mut frames = None;
    let mut program_args = Vec::new();
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "-o" => {
                output = Some(PathBuf::from(args.get(i + 1).ok_or("-o needs a file name")?));
                i += 1;
            }
            "--frames" => {
                let n = args.get(i + 1).ok_or("--frames needs a number")?;
                frames = Some(n.parse().map_err(|_| format!("--frames: not a number: {n}"))?);
                i += 1;
            }
            "--" => {
                program_args = args[i + 1..].to_vec();
                break;
            }
            a if source.is_none() && !a.starts_with('-') => source = Some(PathBuf::from(a)),
            a => return Err(format!("unexpected argument {a}")),
        }
        i += 1;
    }
    Ok(RunArgs { source: source.ok_or("which program? gerel run prog.c")?, output, frames, program_args })
}

fn run(args: &[String]) -> Result<ExitCode, String> {
    let r = parse_run(args)?;
    let sdk = ensure_sdk()?;
    let stem = r.source.file_stem().map(|s| s.to_string_lossy().into_owned()).ok_or("the program needs a file name")?;
    let build_dir = lib_dir().join("gerel-run");
    std::fs::create_dir_all(&build_dir).map_err(|e| e.to_string())?;
    let exe = build_dir.join(&stem);
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let status = Command::new(&cc)
        .arg(&r.source)
        .arg("-o")
        .arg(&exe)
        .arg(cflags())
        .args(libs(&sdk))
        .status()
        .map_err(|e| format!("{cc}: {e}"))?;
    if !status.success() {
        return Err(format!("{cc} failed to build {}", r.source.display()));
    }
    // An output file asked for means a PNG, whether or not there is a display.
    let headless = r.output.is_some();
    let output = r.output.unwrap_or_else(|| PathBuf::from(format!("{stem}.png")));
    let written_before = std::fs::metadata(&output).and_then(|m| m.modified()).ok();
    let mut cmd = Command::new(&exe);
    cmd.arg0_name(&stem).args(&r.program_args).env("GEREL_OUTPUT", &output);
    if headless {
        cmd.env("GEREL_HEADLESS", "1");
    }
    if let Some(n) = r.frames {
        cmd.env("GEREL_FRAMES", n.to_string());
    }
    let status = cmd.status().map_err(|e| format!("{}: {e}", exe.display()))?;
    let written = std::fs::metadata(&output).and_then(|m| m.modified()).ok();
    if status.success() && written.is_some() && written != written_before {
        eprintln!("gerel: {} wrote {}", stem, output.display());
    }
    Ok(ExitCode::from(status.code().unwrap_or(1).clamp(0, 255) as u8))
}

/// `argv[0]` as the program's own name (freeglut titles windows with it).
trait Arg0 {
    fn arg0_name(&mut self, name: &str) -> &mut Self;
}

impl Arg0 for Command {
    fn arg0_name(&mut self, name: &str) -> &mut Self {
        std::os::unix::process::CommandExt::arg0(self, name)
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("run") => run(&args[1..]),
        Some("cflags") => {
            println!("{}", cflags());
            Ok(ExitCode::SUCCESS)
        }
        Some("libs") => ensure_sdk().map(|sdk| {
            println!("{}", libs(&sdk).join(" "));
            ExitCode::SUCCESS
        }),
        Some("sdk") => ensure_sdk().map(|sdk| {
            println!("{}", sdk.display());
            ExitCode::SUCCESS
        }),
        Some("dropin") => ensure_dropin().map(|d| {
            println!("{}", d.display());
            ExitCode::SUCCESS
        }),
        Some("piglit") => ensure_dropin().and_then(|d| piglit::main(&args[1..], &d)),
        _ => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    result.unwrap_or_else(|e| {
        eprintln!("gerel: {e}");
        ExitCode::FAILURE
    })
}
