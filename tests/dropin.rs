//! Drop-in use: every lecture program built the usual way against the
//! system's Mesa and freeglut (`cc prog.c -lglut -lGLU -lGL -lm`, system
//! headers) runs unchanged on gerel through `gerel dropin`'s directory on
//! `LD_LIBRARY_PATH`; the loader loads gerel once and nothing of Mesa's or
//! freeglut's, and the picture equals the one gerel renders when linked directly.

mod common;

use common::{cargo_build, root, run as check};
use std::process::Command;

#[test]
fn system_built_programs_run_on_gerel_through_the_dropin_directory() {
    let bin_dir = cargo_build(&["--bin", "gerel", "--lib"]);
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

/// The names a library exports as functions (`nm -D --defined-only`, version tags dropped).
fn exported_functions(lib: &std::path::Path) -> std::collections::BTreeSet<String> {
    let out = check(Command::new("nm").args(["-D", "--defined-only"]).arg(lib));
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| {
            let mut f = l.split_whitespace();
            let (_, kind, name) = (f.next()?, f.next()?, f.next()?);
            matches!(kind, "T" | "W").then(|| name.split('@').next().unwrap_or(name).to_string())
        })
        .collect()
}

/// Why gerel does not export `name`, a function of the system's `soname`.
fn reason(soname: &str, name: &str, declared_in_gl_h: &std::collections::BTreeSet<String>) -> &'static str {
    let starts = |p: &[&str]| p.iter().any(|p| name.starts_with(p));
    match () {
        _ if matches!(name, "glXCreatePbuffer" | "glXDestroyPbuffer") => {
            "GLX pbuffers: gerel presents into X drawables, and a pbuffer has none (not yet)"
        }
        _ if name == "glXUseXFont" => "GLX fonts: reading X server fonts into bitmaps, not yet",
        _ if name.starts_with("glX") => "GLX extensions gerel does not advertise (it offers GLX_ARB_get_proc_address)",
        _ if name.starts_with("OSMesa") => "OSMesa calls not implemented yet",
        _ if declared_in_gl_h.contains(name) => "GL 1.0–1.3 (declared in GL/gl.h) not implemented yet",
        _ if name.starts_with("gl") && name[2..].starts_with(char::is_uppercase) && !soname.starts_with("libglut") => {
            "beyond GL 1.5, the version gerel reports (GL 2.0+ and extensions)"
        }
        _ if starts(&["gluTess", "gluNewTess", "gluDeleteTess", "gluGetTess", "gluBeginPolygon", "gluEndPolygon"])
            || name == "gluNextContour" =>
        {
            "GLU tessellator: not implemented yet"
        }
        _ if name.contains("Nurbs")
            || starts(&["gluBeginCurve", "gluEndCurve", "gluBeginSurface", "gluEndSurface"])
            || starts(&["gluBeginTrim", "gluEndTrim", "gluPwlCurve", "gluLoadSampling"]) =>
        {
            "GLU NURBS: not implemented yet"
        }
        _ if starts(&["gluBuild", "gluScaleImage"]) => {
            "GLU mipmaps other than gluBuild2DMipmaps of 8-bit data, and image scaling: not yet"
        }
        _ if name.starts_with("glu") && !soname.starts_with("libglut") => "GLU: not implemented yet",
        _ if name.ends_with("Ucall") => "freeglut 3.4's user-data callback variants: not yet",
        _ if starts(&[
            "glutJoystick",
            "glutForceJoystick",
            "glutSpaceball",
            "glutTablet",
            "glutDials",
            "glutButtonBox",
        ]) || starts(&["glutDeviceGet", "glutMulti"]) =>
        {
            "GLUT input devices (joystick, spaceball, tablet, dials, button box, multi-touch): not yet"
        }
        _ if starts(&["glutGameMode", "glutEnterGameMode", "glutLeaveGameMode", "glutVideo", "glutSetupVideo"])
            || starts(&["glutStopVideo"]) =>
        {
            "GLUT game mode and video resizing: not yet"
        }
        _ if name.contains("Overlay") || starts(&["glutUseLayer", "glutLayerGet"]) => "GLUT overlays: not yet",
        _ if name.starts_with("glut") => "GLUT: not implemented yet",
        _ => "internal to that library, not part of its API",
    }
}

/// `docs/missing-symbols.md`: every function the system's libGL, libGLU,
/// freeglut and libOSMesa export that gerel does not, grouped by reason. The
/// test fails when the list is stale; `GEREL_WRITE_SYMBOLS=1` rewrites it.
#[test]
fn the_list_of_symbols_gerel_does_not_export_is_current() {
    let ours = exported_functions(&cargo_build(&["--lib"]).join("libgerel.so"));
    let gl_h = std::fs::read_to_string("/usr/include/GL/gl.h").expect("libgl-dev's GL/gl.h");
    let declared: std::collections::BTreeSet<String> = gl_h
        .split("GLAPIENTRY")
        .skip(1)
        .filter_map(|s| s.split(|c: char| !c.is_alphanumeric() && c != '_').find(|w| !w.is_empty()).map(str::to_string))
        .collect();
    let mut doc = String::from(
        "# What the system's libraries export that gerel does not\n\n\
         Generated by `tests/dropin.rs` (`GEREL_WRITE_SYMBOLS=1 cargo test --test dropin` rewrites it) from\n\
         `nm -D` of Debian 12's libraries and of `libgerel.so`. A program that calls one of these fails to\n\
         load through the drop-in directory (`gerel dropin`) with an undefined-symbol error.\n",
    );
    let libs = ["libGL.so.1", "libGLU.so.1", "libglut.so.3.12", "libOSMesa.so.8"];
    for soname in libs {
        let theirs = exported_functions(&std::path::Path::new("/usr/lib/x86_64-linux-gnu").join(soname));
        let missing: Vec<&String> = theirs.iter().filter(|n| !ours.contains(*n)).collect();
        doc += &format!("\n## {soname}: {} of {} functions missing\n", missing.len(), theirs.len());
        let mut groups: std::collections::BTreeMap<&str, Vec<&str>> = Default::default();
        for n in &missing {
            groups.entry(reason(soname, n, &declared)).or_default().push(n);
        }
        for (why, names) in groups {
            doc += &format!("\n**{why}** ({}):\n\n", names.len());
            for line in names.chunks(8) {
                doc += &format!("`{}`\n", line.join("` `"));
            }
        }
    }
    let path = root().join("docs/missing-symbols.md");
    if std::env::var_os("GEREL_WRITE_SYMBOLS").is_some() {
        std::fs::write(&path, &doc).unwrap();
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(committed == doc, "docs/missing-symbols.md is stale: GEREL_WRITE_SYMBOLS=1 cargo test --test dropin");
    for l in doc.lines().filter(|l| l.starts_with("## ")) {
        println!("{}", &l[3..]);
    }
}
