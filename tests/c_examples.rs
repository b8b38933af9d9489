//! The lecture's programs from C: each `c_examples/*.c` is compiled once to an
//! object file, linked against gerel (`-lgerel`) and against Mesa
//! (`libOSMesa.so.8` plus `gerel-refglut`, gerel's own GLUT and GLU driving
//! OSMesa, so both sides get the same vertices), run headless, and the two
//! PNGs compared pixel by pixel — against llvmpipe and against softpipe. On
//! Mesa's side GLU is the system's libGLU, so gerel's GLU is checked against the
//! real one. The bar: every pixel identical to llvmpipe.

mod common;

use common::{cargo_build, diff, heat_map, out_dir, profile, root, run, write_png};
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

#[test]
fn lecture_programs_match_mesa() {
    cargo_build(&["--lib"]);
    cargo_build(&["-p", "gerel-refglut"]);
    let lib_dir = root().join("target").join(profile());
    let out = out_dir("c_examples");
    let mut examples: Vec<PathBuf> = std::fs::read_dir(root().join("c_examples"))
        .expect("c_examples/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "c"))
        .collect();
    examples.sort();
    assert!(examples.len() >= 14, "expected the lecture's programs in c_examples/");
    let mut failures = Vec::new();
    for src in &examples {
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
        // Mesa's side: the system's libGLU (SGI's code) first, so GLU is the real
        // one; GLUT from gerel-refglut; GL from libOSMesa.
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
            // Five frames: animated programs advance, the others draw once.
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
