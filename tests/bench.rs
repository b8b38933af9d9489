//! A short run of the benchmark (`gerel-bench`, one frame per scene and
//! renderer) so it cannot rot: it must run every renderer, write its table and
//! plot, find gerel's images identical to llvmpipe's, with gerel's default
//! threads and with one (the Rust scenes, the feature ladder's bottom and top
//! rungs, two of the fragment ladder's, points, pixel rectangles and bitmaps,
//! the 1920×1080 fill, and a lecture
//! program driven through the headless GLUT's benchmark protocol), measure the
//! error against the exact sphere falling as the tessellation gets finer, and time light.c's
//! start to first frame on gerel and on Mesa.

use std::process::Command;

#[test]
fn a_short_benchmark_run_writes_its_table() {
    let out = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/bench-smoke");
    let run = Command::new(env!("CARGO_BIN_EXE_gerel-bench"))
        .args([
            "--frames",
            "1",
            "--warmup",
            "0",
            "--scenes",
            "empty,lecture_sphere,all_lights,sweep_8x6,sweep_64x48,ladder_00_unlit,ladder_16_clip_plane,frag_2_trilinear,frag_5_cube_map,points_1,points_6,draw_pixels,bitmap_text,fill_1080p,light.c",
            "--startup",
            "1",
            "--out",
        ])
        .arg(&out)
        .output()
        .expect("run gerel-bench");
    assert!(run.status.success(), "gerel-bench failed:\n{}", String::from_utf8_lossy(&run.stderr));
    let table = std::fs::read_to_string(out.join("results.md")).expect("results.md");
    // light.c's start to first frame and peak memory, on both.
    for renderer in ["| gerel |", "| Mesa llvmpipe |"] {
        assert!(
            table.lines().any(|l| l.starts_with(renderer) && l.contains("×")),
            "no start-up row for {renderer}:\n{table}"
        );
    }
    let mut exact_rmse = std::collections::HashMap::new();
    for scene in [
        "empty",
        "lecture_sphere",
        "all_lights",
        "sweep_8x6",
        "sweep_64x48",
        "ladder_00_unlit",
        "ladder_16_clip_plane",
        // The fragment ladder's mipmapped and cube-map rungs (textures made
        // once per context by the scene's setup).
        "frag_2_trilinear",
        "frag_5_cube_map",
        // Points one at a time (1 pixel) and through the fragment pipeline
        // (6 pixels), and pixel rectangles through it: `glDrawPixels` rows
        // and `glBitmap` glyphs as coverage patterns.
        "points_1",
        "points_6",
        "draw_pixels",
        "bitmap_text",
        // Its 1920×1080 quads are drawn by every thread in bands of rows
        // (and on one thread by "gerel 1 thread").
        "fill_1080p",
        "light.c",
    ] {
        for renderer in ["gerel", "gerel 1 thread", "llvmpipe", "llvmpipe 1 thread", "softpipe"] {
            let row = table
                .lines()
                .find(|l| l.starts_with(&format!("| {scene} ")) && l.contains(&format!("| {renderer} |")))
                .unwrap_or_else(|| panic!("no row for {scene} / {renderer}:\n{table}"));
            if renderer.starts_with("gerel") {
                // Columns: scene, renderer, time, ratio, pixels differing, max diff, PSNR.
                let cells: Vec<&str> = row.split('|').map(str::trim).collect();
                assert_eq!(cells[5], "0", "gerel differs from llvmpipe in {scene}: {row}");
                if let Some(rmse) = cells[8].parse::<f64>().ok().filter(|_| renderer == "gerel") {
                    exact_rmse.insert(scene, rmse);
                }
            }
        }
    }
    // The exact image applies to the lecture's sphere and the sweep, not to the others.
    assert_eq!(exact_rmse.len(), 3, "RMSE against the exact sphere for lecture_sphere and the sweep: {exact_rmse:?}");
    assert!(exact_rmse["sweep_64x48"] < exact_rmse["sweep_8x6"], "finer tessellation must be closer: {exact_rmse:?}");
    assert!(out.join("error_vs_time.svg").exists() && out.join("error_vs_time.png").exists(), "the plot");
    print!("{table}");
}

/// `gerel-bench --window` on light.c, a few frames: it must build the
/// program against the system's GL, GLU and freeglut, run it in a window
/// (its own Xvfb) on Mesa and through `gerel dropin`, and report a finite
/// frame time for both.
#[test]
fn a_short_window_benchmark_times_both_sides() {
    let out = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/bench-window-smoke");
    let run = Command::new(env!("CARGO_BIN_EXE_gerel-bench"))
        .args(["--window", "--scenes", "light.c", "--frames", "5", "--out"])
        .arg(&out)
        .env_remove("DISPLAY")
        .output()
        .expect("run gerel-bench --window");
    assert!(run.status.success(), "gerel-bench --window failed:\n{}", String::from_utf8_lossy(&run.stderr));
    let table = std::fs::read_to_string(out.join("window.md")).expect("window.md");
    let row =
        table.lines().find(|l| l.starts_with("| light.c |")).unwrap_or_else(|| panic!("no light.c row:\n{table}"));
    let cells: Vec<&str> = row.split('|').map(str::trim).collect();
    for (side, cell) in [("gerel", cells[2]), ("Mesa", cells[3])] {
        let ms: f64 = cell.parse().unwrap_or(f64::NAN);
        assert!(ms.is_finite() && ms > 0.0, "{side}'s frame time in {row}");
    }
    print!("{table}");
}
