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

/// Encode RGBA (bottom row first) as an opaque PNG, top row first.
pub fn encode_png(rgba_bottom_up: &[u8], width: usize, height: usize) -> Option<Vec<u8>> {
    let mut pixmap = tiny_skia::Pixmap::new(width as u32, height as u32)?;
    for (y, row) in pixmap.data_mut().chunks_mut(width * 4).enumerate() {
        let src = rgba_bottom_up.get((height - 1 - y) * width * 4..(height - y) * width * 4)?;
        for (d, s) in row.chunks_mut(4).zip(src.chunks(4)) {
            d.copy_from_slice(&[s[0], s[1], s[2], 255]);
        }
    }
    pixmap.encode_png().ok()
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
