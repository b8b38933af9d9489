//! A GLUT program against freeglut and Mesa: one C source built twice —
//! against gerel (its headers, `-lgerel`) and against the system's freeglut
//! and Mesa (`-lglut -lGL`) — and run three ways: the system build in an
//! Xvfb window (the reference), gerel's build headless, and the system build
//! headless on gerel through the drop-in directory. Each run takes one
//! argument (where the program writes what it reads back) and returns what
//! it printed.

use super::x11::Xvfb;
use super::{cargo_build, root, run};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The two builds of one program.
pub struct FreeglutPair {
    gerel: PathBuf,
    system: PathBuf,
    lib: PathBuf,
}

impl FreeglutPair {
    /// Build `source` (relative to the crate) into `dir` both ways, with
    /// `-Wall -Werror`.
    pub fn build(source: &str, dir: &Path) -> FreeglutPair {
        let lib = cargo_build(&["--bin", "gerel", "--lib"]);
        let stem = Path::new(source).file_stem().unwrap().to_string_lossy().into_owned();
        let (gerel, system) = (dir.join(format!("{stem}-gerel")), dir.join(format!("{stem}-system")));
        let cc = |exe: &Path, args: &[String]| {
            run(Command::new("cc").args(["-Wall", "-Werror"]).arg(root().join(source)).arg("-o").arg(exe).args(args));
        };
        cc(
            &gerel,
            &[
                format!("-I{}", root().join("include").display()),
                format!("-L{}", lib.display()),
                format!("-Wl,-rpath,{}", lib.display()),
                "-lgerel".into(),
            ],
        );
        cc(&system, &["-lglut".into(), "-lGL".into()]);
        FreeglutPair { gerel, system, lib }
    }

    /// The executables: gerel's build, and the system's.
    pub fn executables(&self) -> (&Path, &Path) {
        (&self.gerel, &self.system)
    }

    /// The system build on freeglut and Mesa, in a window on an Xvfb screen
    /// of `geometry` (`WxHxDEPTH`), writing to `out`.
    pub fn on_mesa(&self, geometry: &str, out: &Path) -> Output {
        let server = Xvfb::with_screen(geometry);
        run(Command::new(&self.system).arg(out).env("DISPLAY", &server.display))
    }

    /// Gerel's build in a window on an Xvfb screen of `geometry`, writing to `out`.
    pub fn linked_on_xvfb(&self, geometry: &str, out: &Path) -> Output {
        let server = Xvfb::with_screen(geometry);
        run(Command::new(&self.gerel).arg(out).env("DISPLAY", &server.display))
    }

    /// Gerel's build, headless, writing to `out`.
    pub fn linked(&self, out: &Path) -> Output {
        run(Command::new(&self.gerel).arg(out).env("GEREL_HEADLESS", "1"))
    }

    /// The system build on gerel through `gerel dropin`, headless, writing to `out`.
    pub fn dropin(&self, out: &Path) -> Output {
        let dropin = String::from_utf8(run(Command::new(self.lib.join("gerel")).arg("dropin")).stdout).unwrap();
        run(Command::new(&self.system).arg(out).env("LD_LIBRARY_PATH", dropin.trim()).env("GEREL_HEADLESS", "1"))
    }
}
