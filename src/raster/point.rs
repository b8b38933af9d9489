//! Points: a square of side `glPointSize` centred on the vertex, covering the
//! pixels whose centres fall inside it under the same bottom-left rule as
//! triangles (llvmpipe rasterizes non-smooth points as such squares).

use super::fragment::FragmentOps;
use super::framebuffer::Framebuffer;
use super::setup::{snap, ScreenVertex, FIXED_ORDER};
use super::triangle::DrawRegion;

/// Rasterize a point of `size` pixels (clamped to at least 1).
pub fn draw_point(fb: &mut Framebuffer, ops: &FragmentOps, region: DrawRegion, v: &ScreenVertex, size: f32, color: [f32; 4]) {
    let half = (size.clamp(1.0, 2048.0) * 0.5 * (1 << FIXED_ORDER) as f32) as i64;
    let (cx, cy) = (snap(v.x), snap(v.y));
    if cx == i32::MIN || cy == i32::MIN {
        return;
    }
    let (cx, cy) = (cx as i64, cy as i64);
    let one = 1i64 << FIXED_ORDER;
    // Left edge inclusive, right exclusive; in y-down the top is exclusive, the bottom inclusive.
    let x0 = ((cx - half) + one - 1).div_euclid(one);
    let x1 = (cx + half - 1).div_euclid(one);
    let y0 = (cy - half).div_euclid(one) + 1;
    let y1 = (cy + half).div_euclid(one);
    let x0 = x0.max(region.x0 as i64);
    let x1 = x1.min(region.x1 as i64 - 1);
    let y0 = y0.max(region.y0 as i64);
    let y1 = y1.min(region.y1 as i64 - 1);
    for py in y0..=y1 {
        for px in x0..=x1 {
            let i = fb.index(px as usize, py as usize);
            ops.shade(fb, i, v.z, color);
        }
    }
}
