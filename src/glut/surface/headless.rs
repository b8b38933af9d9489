//! The headless surface: each presented frame is written as a PNG (alpha set
//! to 255, as a window would show it), replacing the previous one.

use super::Surface;
use std::path::PathBuf;

/// Writes frames to a PNG file.
#[derive(Debug)]
pub struct PngSurface {
    path: PathBuf,
}

impl PngSurface {
    /// A surface writing to `path`.
    pub fn new(path: PathBuf) -> Self {
        PngSurface { path }
    }
    /// The file frames go to.
    pub fn path(&self) -> &std::path::Path {
        &self.path
    }
}

/// Encode RGBA (bottom row first) as an opaque PNG, top row first, with
/// the png crate's fast (fdeflate) compression: the default level's deflate
/// was half of `light.c`'s time from process start to its PNG written.
pub fn encode_png(rgba_bottom_up: &[u8], width: usize, height: usize) -> Option<Vec<u8>> {
    if width == 0 || height == 0 || rgba_bottom_up.len() < width * height * 4 {
        return None;
    }
    let mut rows = Vec::with_capacity(width * height * 4);
    for y in (0..height).rev() {
        for p in rgba_bottom_up[y * width * 4..(y + 1) * width * 4].chunks_exact(4) {
            rows.extend_from_slice(&[p[0], p[1], p[2], 255]);
        }
    }
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, u32::try_from(width).ok()?, u32::try_from(height).ok()?);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    let mut writer = encoder.write_header().ok()?;
    writer.write_image_data(&rows).ok()?;
    writer.finish().ok()?;
    Some(out)
}

impl Surface for PngSurface {
    fn present(&mut self, rgba_bottom_up: &[u8], width: usize, height: usize) {
        match encode_png(rgba_bottom_up, width, height) {
            Some(png) => {
                if let Err(e) = std::fs::write(&self.path, png) {
                    eprintln!("gerel: cannot write {}: {e}", self.path.display());
                }
            }
            None => eprintln!("gerel: cannot encode a {width}x{height} frame"),
        }
    }
}
