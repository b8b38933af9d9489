//! C programs built against gerel and against Mesa from one object file, run
//! headless, and their PNGs compared pixel by pixel: gerel's side links
//! `-lgerel`; Mesa's the system's libGLU (SGI's code), `gerel-refglut`
//! (gerel's GLUT driving OSMesa, so both sides get the same vertices) and
//! `libOSMesa.so.8`, run on llvmpipe and on softpipe.

use super::{cargo_build, diff, heat_map, out_dir, profile, root, run, write_png};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Decode a PNG into RGBA, bottom row first (as glReadPixels and `common` use).
fn load_png(path: &Path) -> (Vec<u8>, usize, usize) {
    let pixmap = tiny_skia::Pixmap::load_png(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let (w, h) = (pixmap.width() as usize, pixmap.height() as usize);
    let data = pixmap.data();
    let mut out = Vec::with_capacity(w * h * 4);
    for y in (0..h).rev() {
        out.extend_from_slice(&data[y * w * 4..(y + 1) * w * 4]);
    }
    (out, w, h)
}

/// The `.c` files of `dir`, sorted.
pub fn sources(dir: &Path) -> Vec<PathBuf> {
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "c"))
        .collect();
    found.sort();
    found
}

/// Build each program of `sources` both ways, run it (five frames, so
/// animated programs advance) and compare; panics listing every program
/// whose pixels differ from llvmpipe's. `kind` names the output folder under
/// `target/`.
pub fn programs_match_mesa(kind: &str, sources: &[PathBuf]) {
    cargo_build(&["--lib"]);
    cargo_build(&["-p", "gerel-refglut"]);
    let lib_dir = root().join("target").join(profile());
    let out = out_dir(kind);
    let mut failures = Vec::new();
    for src in sources {
        let name = src.file_stem().unwrap().to_string_lossy().into_owned();
        let object = out.join(format!("{name}.o"));
        // Compiled against gerel's headers (include/GL/), once for both links.
        let include = format!("-I{}", root().join("include").display());
        run(Command::new("cc")
            .args(["-std=c99", "-Wall", "-Wextra", "-Werror", &include, "-c"])
            .arg(src)
            .arg("-o")
            .arg(&object));
        let rpath = format!("-Wl,-rpath,{}", lib_dir.display());
        let lib_flag = format!("-L{}", lib_dir.display());
        let gerel_exe = out.join(format!("{name}-gerel"));
        let mesa_exe = out.join(format!("{name}-mesa"));
        run(Command::new("cc").arg(&object).arg("-o").arg(&gerel_exe).args([&lib_flag, "-lgerel", "-lm", &rpath]));
        run(Command::new("cc").arg(&object).arg("-o").arg(&mesa_exe).args([
            &lib_flag,
            "-l:libGLU.so.1",
            "-lgerel_refglut",
            "-l:libOSMesa.so.8",
            "-lm",
            &rpath,
        ]));
        let pngs = [
            ("gerel", &gerel_exe, None),
            ("llvmpipe", &mesa_exe, Some("llvmpipe")),
            ("softpipe", &mesa_exe, Some("softpipe")),
        ];
        for (label, exe, driver) in pngs {
            let mut cmd = Command::new(exe);
            cmd.env("GEREL_HEADLESS", "1")
                .env("GEREL_FRAMES", "5")
                .env("GEREL_OUTPUT", out.join(format!("{name}.{label}.png")))
                .current_dir(&out);
            if let Some(d) = driver {
                cmd.env("GALLIUM_DRIVER", d);
            }
            run(&mut cmd);
        }
        let (ours, w, h) = load_png(&out.join(format!("{name}.gerel.png")));
        let (llvm, lw, lh) = load_png(&out.join(format!("{name}.llvmpipe.png")));
        let (soft, _, _) = load_png(&out.join(format!("{name}.softpipe.png")));
        assert_eq!((w, h), (lw, lh), "{name}: image sizes differ");
        let vs_llvm = diff(&ours, &llvm, w, h);
        let vs_soft = diff(&ours, &soft, w, h);
        let soft_llvm = diff(&soft, &llvm, w, h);
        println!("{name:<24} llvmpipe  {vs_llvm}");
        println!("{:<24} softpipe  {vs_soft}", "");
        println!("{:<24} (soft/llvm {soft_llvm})", "");
        write_png(&out.join(format!("{name}.heat.png")), &heat_map(&ours, &llvm), w, h);
        if vs_llvm.differing != 0 {
            failures.push(format!("{name}: {vs_llvm}"));
        }
    }
    assert!(failures.is_empty(), "programs whose pixels differ from llvmpipe:\n{}", failures.join("\n"));
}
