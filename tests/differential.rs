//! Differential tests: every scene rendered by gerel and by Mesa's OSMesa
//! (llvmpipe in this process; softpipe in a child process, since Mesa picks its
//! driver once per process), compared pixel by pixel.
//!
//! The bar per scene is the strictest one: every pixel identical to llvmpipe's.
//! (The issue's bar, "no more differing pixels than softpipe and interiors within
//! ±1", is implied; softpipe's numbers are printed beside ours for comparison.)
//! Images and heat maps go to `target/differential/`.

mod common;
mod scenes;

use common::{diff, heat_map, out_dir, write_png};
use gerel::reference::osmesa::OsMesa;
use gerel::{Context, Gl};
use std::process::Command;

fn render_gerel(scene: &scenes::Scene) -> Vec<u8> {
    let (w, h) = scene.size;
    let mut ctx = Context::new(w, h);
    (scene.draw)(&mut ctx);
    ctx.read_rgba()
}

fn render_mesa(scene: &scenes::Scene) -> Vec<u8> {
    let (w, h) = scene.size;
    let mut gl = OsMesa::new(w, h).unwrap_or_else(|e| panic!("the differential tests need Mesa's OSMesa: {e}"));
    (scene.draw)(&mut *gl);
    gl.read_rgba()
}

/// Runs in the child process: renders every scene with the driver Mesa was
/// started with and writes the raw images for the parent.
#[test]
#[ignore = "helper run by `differential_against_mesa` in a child process"]
fn render_reference_images() {
    let dir = std::env::var("GEREL_REFERENCE_OUT").expect("GEREL_REFERENCE_OUT names the output directory");
    for scene in scenes::all() {
        std::fs::write(format!("{dir}/{}.rgba", scene.name), render_mesa(&scene)).expect("write reference");
    }
}

fn softpipe_images(dir: &std::path::Path) -> bool {
    let status = Command::new(std::env::current_exe().expect("test binary"))
        .args(["--ignored", "--exact", "render_reference_images", "--test-threads=1", "--quiet"])
        .env("GALLIUM_DRIVER", "softpipe")
        .env("GEREL_REFERENCE_OUT", dir)
        .status()
        .expect("run softpipe child");
    status.success()
}

#[test]
fn differential_against_mesa() {
    let out = out_dir("differential");
    let softpipe_dir = out.join("softpipe");
    std::fs::create_dir_all(&softpipe_dir).unwrap();
    assert!(softpipe_images(&softpipe_dir), "softpipe reference rendering failed");
    let mut failures = Vec::new();
    let (mut identical, mut total) = (0, 0);
    println!("{:<32} {:<9} result", "scene", "against");
    for scene in scenes::all() {
        let (w, h) = scene.size;
        let ours = render_gerel(&scene);
        let llvmpipe = render_mesa(&scene);
        let softpipe = std::fs::read(softpipe_dir.join(format!("{}.rgba", scene.name))).expect("softpipe image");
        let vs_llvm = diff(&ours, &llvmpipe, w, h);
        let vs_soft = diff(&ours, &softpipe, w, h);
        let soft_vs_llvm = diff(&softpipe, &llvmpipe, w, h);
        println!("{:<32} llvmpipe  {vs_llvm}", scene.name);
        println!("{:<32} softpipe  {vs_soft}", "");
        println!("{:<32} (soft/llvm {soft_vs_llvm})", "");
        write_png(&out.join(format!("{}.gerel.png", scene.name)), &ours, w, h);
        write_png(&out.join(format!("{}.llvmpipe.png", scene.name)), &llvmpipe, w, h);
        write_png(&out.join(format!("{}.softpipe.png", scene.name)), &softpipe, w, h);
        write_png(&out.join(format!("{}.heat.png", scene.name)), &heat_map(&ours, &llvmpipe), w, h);
        if vs_llvm.differing != 0 {
            failures.push(format!("{}: {vs_llvm} (softpipe differs in {})", scene.name, soft_vs_llvm.differing));
        }
        identical += usize::from(vs_llvm.differing == 0);
        total += 1;
    }
    println!("{identical} of {total} scenes bit-identical to llvmpipe");
    assert!(failures.is_empty(), "scenes over the bar:\n{}", failures.join("\n"));
}
