//! Non-sprite points as llvmpipe draws them (`lp_setup_point.c`, "legacy
//! points"): the size is rounded to whole pixels (halves down), a square of
//! that many pixels is placed around the pixel holding the vertex (odd sizes)
//! or the nearest pixel corner (even sizes), and every pixel of it is covered.

use super::fragment::FragmentOps;
#[cfg(target_arch = "x86_64")]
use super::fragment::pipeline::{Interpolants, row_kernel};
use super::framebuffer::Target;
#[cfg(target_arch = "x86_64")]
use super::runs::{Run, Runs};
#[cfg(target_arch = "x86_64")]
use super::setup::{ColorPlanes, Plane};
use super::setup::{FIXED_ORDER, ScreenVertex, Varyings};
use super::shading::{FragmentPlanes, Shading};
use super::triangle::DrawRegion;

const FIXED_ONE: i32 = 1 << FIXED_ORDER;

/// `util_iround(v · 256)`: half away from zero, through a float addition.
fn snap_round(v: f32) -> Option<i32> {
    let f = v * FIXED_ONE as f32;
    if !f.is_finite() || f.abs() >= 2.0e9 {
        return None;
    }
    Some(if f >= 0.0 { (f + 0.5) as i32 } else { (f - 0.5) as i32 })
}

pub use crate::state::raster::MAX_POINT_SIZE;

/// Points this many pixels wide and wider go through the fragment pipeline
/// eight pixels at a time; narrower ones one fragment at a time, where a
/// kernel's set-up costs more than the point's few pixels. Measured with
/// callgrind on `gerel-bench`'s `points_N` scenes (instructions, kernel
/// against one at a time): 2 pixels +20%, 3 +8%, 4 −5%, 6 −25%.
const WIDE_POINT: i32 = 4;

/// Rasterize a point of `size` pixels with constant primary and secondary
/// colours (the secondary added where `ops.add_secondary` says).
pub fn draw_point(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    v: &ScreenVertex,
    size: f32,
    (color, secondary): ([f32; 4], [f32; 4]),
    tex: Option<(&Shading, &Varyings)>,
) {
    let secondary = ops.add_secondary.then_some(secondary);
    let texcoords = tex.map(|(sh, var)| FragmentPlanes::point(sh, v, var));
    let size = size.min(MAX_POINT_SIZE);
    let (Some(x0), Some(y0), Some(s)) = (snap_round(v.x), snap_round(v.y), snap_round(size)) else {
        return;
    };
    let y0 = y0 - 1; // the bottom-edge rule's adjustment
    let fixed_width = FIXED_ONE.max((s + FIXED_ONE / 2 - 1) & !(FIXED_ONE - 1));
    let w = fixed_width >> FIXED_ORDER;
    let (bx0, by0) = if w == 1 {
        (x0 >> FIXED_ORDER, y0 >> FIXED_ORDER)
    } else if w & 1 == 1 {
        ((x0 >> FIXED_ORDER) - (w - 1) / 2, (y0 >> FIXED_ORDER) - (w - 1) / 2)
    } else {
        (((x0 + FIXED_ONE / 2) >> FIXED_ORDER) - w / 2, ((y0 + FIXED_ONE / 2) >> FIXED_ORDER) - w / 2)
    };
    let x_start = bx0.max(region.x0);
    let x_end = (bx0 + w - 1).min(region.x1 - 1);
    let y_start = by0.max(region.y0);
    let y_end = (by0 + w - 1).min(region.y1 - 1);
    if x_start > x_end || y_start > y_end {
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if w >= WIDE_POINT && ops.takes_lanes() {
        // Every value is the vertex's: constant planes (flat colours, no
        // division, as `shade_colors` takes them).
        let z = Plane::constant(v.z);
        let colors = ColorPlanes::constant(color, secondary);
        let it = Interpolants { z: &z, z_offset: 0.0, colors: &colors, shading: texcoords.as_ref(), pixels: None };
        let kernel = row_kernel(ops, &it);
        let (mut next, mut batch) = (y_start as i64, Runs::new());
        while next <= y_end as i64 {
            let runs = batch.fill(&mut next, y_end as i64, |py| {
                Some(Run { row: fb.index(0, py as usize), py, xl: x_start as i64, xr: x_end as i64 })
            });
            // SAFETY: `takes_lanes` checked the host's AVX2, FMA and SSE4.1,
            // `row_kernel` chose the kernel for `it`, and the rows are
            // clipped to the region, inside the target.
            unsafe { kernel(fb, ops, None, &it, runs) };
        }
        return;
    }
    for py in y_start..=y_end {
        for px in x_start..=x_end {
            let i = fb.index(px as usize, py as usize);
            ops.shade_constant(fb, i, v.z, texcoords.as_ref(), (color, secondary), (px as i64, py as i64));
        }
    }
}
