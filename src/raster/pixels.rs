//! Fragments of pixel rectangles (`glDrawPixels`, `glCopyPixels`,
//! `glBitmap`): one fragment per covered pixel with the colour and depth the
//! rectangle gives it, through the texture environment (with the raster
//! position's coordinates) and the fragment operations of the draw.

use super::fragment::FragmentOps;
use super::framebuffer::{Framebuffer, Target};
use super::shading::Shading;
use super::triangle::DrawRegion;
use crate::texture::MAX_TEXTURE_UNITS;

/// Writes the fragments of one pixel rectangle.
pub struct PixelWriter<'a> {
    ops: FragmentOps,
    region: DrawRegion,
    height: i32,
    shading: Option<&'a Shading>,
    coords: [[f32; 3]; MAX_TEXTURE_UNITS],
    fog_coord: f32,
}

impl<'a> PixelWriter<'a> {
    /// A writer for `fb` with the draw's fragment operations and region;
    /// `texcoords` are the raster position's coordinates by unit.
    pub fn new(
        fb: &Framebuffer,
        ops: FragmentOps,
        region: DrawRegion,
        shading: Option<&'a Shading>,
        texcoords: &[[f32; 4]; MAX_TEXTURE_UNITS],
        fog_coord: f32,
    ) -> Self {
        let mut coords = [[0.0; 3]; MAX_TEXTURE_UNITS];
        if let Some(t) = shading.and_then(|s| s.texturing.as_ref()) {
            for (k, u) in t.units.iter().enumerate() {
                let [s, tt, r, q] = texcoords[u.unit];
                coords[k] = [s / q, tt / q, r / q];
            }
        }
        PixelWriter { ops, region, height: fb.height() as i32, shading, coords, fog_coord }
    }

    /// Whether GL window pixel (x, y) (y up) is inside the region drawn.
    pub fn inside(&self, x: i32, y: i32) -> bool {
        let row = self.height - 1 - y;
        x >= self.region.x0 && x < self.region.x1 && row >= self.region.y0 && row < self.region.y1
    }

    /// One fragment at GL window pixel (x, y) with depth `z` and colour `color`.
    pub fn fragment(&self, fb: &mut Target<'_>, x: i32, y: i32, z: f32, color: [f32; 4]) {
        if !self.inside(x, y) {
            return;
        }
        let i = fb.index(x as usize, (self.height - 1 - y) as usize);
        match self.shading {
            Some(s) => self.ops.shade(fb, i, z, || {
                let lods = [None; MAX_TEXTURE_UNITS];
                let n = s.units();
                let c = s.texturing.as_ref().map_or(color, |t| t.shade(color, &self.coords[..n], &lods[..n]));
                s.fog.as_ref().map_or(c, |f| f.apply(self.fog_coord, c))
            }),
            None => self.ops.shade(fb, i, z, || color),
        }
    }
}

/// The destination pixels of source index `n` along one axis: pixel centres
/// `c` with `start + zoom·n ≤ c < start + zoom·(n + 1)` (reversed for a negative
/// zoom), as GL's pixel zoom places them. Returns the source index of
/// destination pixel `p`, or `None`.
pub fn source_index(p: i32, start: f32, zoom: f32, len: usize) -> Option<usize> {
    if zoom == 0.0 {
        return None;
    }
    let n = ((p as f32 + 0.5 - start) / zoom).floor();
    (n >= 0.0 && n < len as f32).then_some(n as usize)
}

/// The destination pixel range along one axis covered by `len` source pixels.
pub fn dest_range(start: f32, zoom: f32, len: usize) -> std::ops::Range<i32> {
    let end = start + zoom * len as f32;
    let (lo, hi) = if zoom >= 0.0 { (start, end) } else { (end, start) };
    let lo = (lo - 0.5).ceil().max(-1e9) as i32;
    let hi = (hi - 0.5).ceil().min(1e9) as i32;
    lo..hi.max(lo)
}
