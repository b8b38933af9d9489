//! What the integration tests share: pixel-by-pixel comparison of two
//! renderings (the report line, both images and a heat map under `target/`),
//! and building and running the programs the tests compare.
#![allow(dead_code)]

pub mod freeglut;
pub mod programs;
pub mod x11;

use std::path::PathBuf;
use std::process::{Command, Output};

/// The crate's directory.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The profile the tests were built in (`debug` or `release`).
pub fn profile() -> &'static str {
    if cfg!(debug_assertions) { "debug" } else { "release" }
}

/// `cargo build <args>` in the tests' profile — `cargo test` builds only the
/// rlib, and C programs link the cdylib — and return `target/<profile>`.
pub fn cargo_build(args: &[&str]) -> PathBuf {
    let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    cmd.arg("build").args(args).current_dir(root());
    if profile() == "release" {
        cmd.arg("--release");
    }
    run(&mut cmd);
    root().join("target").join(profile())
}

/// `cargo build --release` with `args`, whatever profile the tests run in;
/// returns `target/release`.
pub fn cargo_build_release(args: &[&str]) -> PathBuf {
    let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    cmd.arg("build").arg("--release").args(args).current_dir(root());
    run(&mut cmd);
    root().join("target").join("release")
}

/// Run `cmd`; the test fails, showing its output, unless it succeeds.
pub fn run(cmd: &mut Command) -> Output {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\n{}{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// How two RGBA images differ.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Diff {
    /// Pixels compared.
    pub pixels: usize,
    /// Pixels whose RGBA differ at all.
    pub differing: usize,
    /// Largest channel difference.
    pub max: u8,
    /// Differing pixels on a geometric edge of the reference image.
    pub edge: usize,
    /// Differing pixels inside a smooth region.
    pub interior: usize,
    /// Largest channel difference among interior pixels.
    pub interior_max: u8,
    /// Peak signal-to-noise ratio in dB (infinite when identical).
    pub psnr: f64,
}

/// A pixel is "on an edge" when, in the reference, one of its 8 neighbours
/// differs from it by more than this in some channel: a silhouette, a
/// primitive boundary between different colours, or the frame border
/// (Gouraud gradients inside a lit surface step by a few units per pixel).
const EDGE_STEP: i32 = 24;

fn channel_max_diff(a: &[u8], b: &[u8]) -> u8 {
    a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0)
}

fn is_edge(reference: &[u8], w: usize, h: usize, x: usize, y: usize) -> bool {
    let at = |x: usize, y: usize| &reference[(y * w + x) * 4..(y * w + x) * 4 + 4];
    let me = at(x, y);
    for dy in -1i32..=1 {
        for dx in -1i32..=1 {
            let (nx, ny) = (x as i32 + dx, y as i32 + dy);
            if nx < 0 || ny < 0 || nx >= w as i32 || ny >= h as i32 {
                continue;
            }
            let other = at(nx as usize, ny as usize);
            if me.iter().zip(other).any(|(a, b)| (*a as i32 - *b as i32).abs() > EDGE_STEP) {
                return true;
            }
        }
    }
    false
}

/// Compare `ours` against `reference` (both RGBA, same size).
pub fn diff(ours: &[u8], reference: &[u8], w: usize, h: usize) -> Diff {
    let mut d = Diff { pixels: w * h, ..Default::default() };
    let mut sq = 0.0f64;
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) * 4;
            let (a, b) = (&ours[i..i + 4], &reference[i..i + 4]);
            for c in 0..3 {
                let e = a[c] as f64 - b[c] as f64;
                sq += e * e;
            }
            if a != b {
                d.differing += 1;
                let m = channel_max_diff(a, b);
                d.max = d.max.max(m);
                if is_edge(reference, w, h, x, y) || is_edge(ours, w, h, x, y) {
                    d.edge += 1;
                } else {
                    d.interior += 1;
                    d.interior_max = d.interior_max.max(m);
                }
            }
        }
    }
    let mse = sq / (w * h * 3) as f64;
    d.psnr = if mse == 0.0 { f64::INFINITY } else { 10.0 * (255.0f64 * 255.0 / mse).log10() };
    d
}

impl std::fmt::Display for Diff {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "identical {:>6}  differing {:>5}  max {:>3}  edge {:>5}  interior {:>5} (max {:>3})  PSNR {:>6}",
            self.pixels - self.differing,
            self.differing,
            self.max,
            self.edge,
            self.interior,
            self.interior_max,
            if self.psnr.is_infinite() { "inf".to_string() } else { format!("{:.1}", self.psnr) }
        )
    }
}

/// Where the images of a test go.
pub fn out_dir(kind: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target").join(kind);
    std::fs::create_dir_all(&dir).expect("create output directory");
    dir
}

/// Write RGBA (bottom row first, as glReadPixels returns it) as a PNG, top row first.
pub fn write_png(path: &std::path::Path, rgba_bottom_up: &[u8], w: usize, h: usize) {
    let mut pixmap = tiny_skia::Pixmap::new(w as u32, h as u32).expect("image size");
    let data = pixmap.data_mut();
    for y in 0..h {
        let src = &rgba_bottom_up[(h - 1 - y) * w * 4..(h - y) * w * 4];
        let dst = &mut data[y * w * 4..(y + 1) * w * 4];
        for (d, s) in dst.chunks_mut(4).zip(src.chunks(4)) {
            // Written opaque, as a window shows it.
            d.copy_from_slice(&[s[0], s[1], s[2], 255]);
        }
    }
    pixmap.save_png(path).expect("write png");
}

/// A heat map of the differences: black where equal, then blue → red with the size.
pub fn heat_map(ours: &[u8], reference: &[u8]) -> Vec<u8> {
    ours.chunks(4)
        .zip(reference.chunks(4))
        .flat_map(|(a, b)| {
            let m = channel_max_diff(a, b) as u32;
            if m == 0 {
                [0, 0, 0, 255]
            } else {
                let t = (m * 40).min(255) as u8;
                [t, 64, 255 - t, 255]
            }
        })
        .collect()
}
