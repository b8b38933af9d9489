//! The headless surfaces: each frame a top-level window presents is written
//! as a PNG (alpha set to 255, as a window would show it), replacing the
//! previous one; a sub-window's frames reach that PNG through its top-level
//! window's ([`super::super::compose`]).

use super::{Frame, Surface};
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

/// Encode a frame as an opaque PNG (alpha 255), with the png crate's fast
/// (fdeflate) compression: the default level's deflate was half of
/// `light.c`'s time from process start to its PNG written.
pub fn encode_png(frame: Frame<'_>) -> Option<Vec<u8>> {
    let (width, height) = (frame.width, frame.height);
    if width == 0 || height == 0 || frame.pixels.len() < width * height {
        return None;
    }
    let mut rows = Vec::with_capacity(width * height * 4);
    for y in 0..height {
        for p in frame.row(y)? {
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
    fn present(&mut self, frame: Frame<'_>) {
        match encode_png(frame) {
            Some(png) => {
                if let Err(e) = std::fs::write(&self.path, png) {
                    eprintln!("gerel: cannot write {}: {e}", self.path.display());
                }
            }
            None => eprintln!("gerel: cannot encode a {}x{} frame", frame.width, frame.height),
        }
    }
}

/// A headless sub-window's surface: it keeps nothing, since GLUT composes
/// the sub-window's front buffer into its top-level window's frame whenever
/// a window of that tree presents.
#[derive(Debug)]
pub struct SubWindowSurface;

impl Surface for SubWindowSurface {
    fn present(&mut self, _frame: Frame<'_>) {}
}
