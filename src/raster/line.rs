//! Lines of width 1: one fragment per pixel column (x-major) or row (y-major)
//! between the endpoints, the last pixel left out as GL's diamond-exit rule
//! leaves it out, colours interpolated along the line.
//!
//! llvmpipe draws lines as thin quads with its own diamond-exit adjustments
//! (`lp_setup_line.c`); this walker agrees with it on the pixels a line passes
//! through but can differ at the endpoints. The line scenes report the difference.

use super::fragment::FragmentOps;
use super::framebuffer::Framebuffer;
use super::setup::ScreenVertex;
use super::triangle::DrawRegion;

/// Rasterize a line from `a` to `b`; `flat` uses `b`'s colour.
pub fn draw_line(fb: &mut Framebuffer, ops: &FragmentOps, region: DrawRegion, a: &ScreenVertex, b: &ScreenVertex, flat: bool) {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    if !(dx.is_finite() && dy.is_finite()) || (dx == 0.0 && dy == 0.0) {
        return;
    }
    let x_major = dx.abs() >= dy.abs();
    let (start, end, major_a, major_d) = if x_major { (a.x, b.x, a.x, dx) } else { (a.y, b.y, a.y, dy) };
    // Pixels whose centre lies in [start, end) along the major axis (half-open toward b).
    let (lo, hi) = if start <= end { (start, end) } else { (end, start) };
    let first = (lo - 0.5).ceil() as i64;
    let last = (hi - 0.5).ceil() as i64 - 1;
    let limit = if x_major { (region.x0 as i64, region.x1 as i64 - 1) } else { (region.y0 as i64, region.y1 as i64 - 1) };
    let first = first.max(limit.0);
    let last = last.min(limit.1);
    for m in first..=last {
        let centre = m as f32 + 0.5;
        let t = (centre - major_a) / major_d;
        let minor = if x_major { a.y + t * dy } else { a.x + t * dx };
        let n = minor.floor() as i64;
        let (px, py) = if x_major { (m, n) } else { (n, m) };
        if px < region.x0 as i64 || px >= region.x1 as i64 || py < region.y0 as i64 || py >= region.y1 as i64 {
            continue;
        }
        let z = a.z + t * (b.z - a.z);
        let color = if flat {
            b.color
        } else {
            std::array::from_fn(|c| a.color[c] + t * (b.color[c] - a.color[c]))
        };
        let i = fb.index(px as usize, py as usize);
        ops.shade(fb, i, z, color);
    }
}
