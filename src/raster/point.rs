//! Points as llvmpipe draws them (`lp_setup_point.c`). Non-sprite ("legacy")
//! points: the size is rounded to whole pixels (halves down), a square of
//! that many pixels is placed around the pixel holding the vertex (odd sizes)
//! or the nearest pixel corner (even sizes), and every pixel of it is covered.
//! Sprites (`GL_POINT_SPRITE`): see [`Sprite`].

use super::fragment::FragmentOps;
#[cfg(target_arch = "x86_64")]
use super::fragment::pipeline::{Interpolants, row_kernel};
use super::framebuffer::Target;
#[cfg(target_arch = "x86_64")]
use super::runs::{Run, Runs};
use super::setup::{ColorPlanes, FIXED_ORDER, Plane, ScreenVertex, Varyings};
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
/// colours (the secondary added where `ops.add_secondary` says); with
/// `sprite` (`GL_POINT_SPRITE`), as a sprite ([`draw_sprite`]).
#[allow(clippy::too_many_arguments)]
pub fn draw_point(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    v: &ScreenVertex,
    size: f32,
    (color, secondary): ([f32; 4], [f32; 4]),
    tex: Option<(&Shading, &Varyings)>,
    sprite: Option<Sprite>,
) {
    let secondary = ops.add_secondary.then_some(secondary);
    let size = size.min(MAX_POINT_SIZE);
    if let Some(sprite) = sprite {
        return draw_sprite(fb, ops, region, v, size, (color, secondary), tex, sprite);
    }
    let texcoords = tex.map(|(sh, var)| FragmentPlanes::point(sh, v, var));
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
        let colors = ColorPlanes::constant(color, secondary);
        let square = [x_start, x_end, y_start, y_end].map(i64::from);
        return shade_square(fb, ops, v.z, &colors, texcoords.as_ref(), square);
    }
    for py in y_start..=y_end {
        for px in x_start..=x_end {
            let i = fb.index(px as usize, py as usize);
            ops.shade_constant(fb, i, v.z, texcoords.as_ref(), (color, secondary), (px as i64, py as i64));
        }
    }
}

/// A point drawn as a sprite (`GL_POINT_SPRITE`, `GL_ARB_point_sprite`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sprite {
    /// The texture units whose coordinates are replaced across the point
    /// (`GL_COORD_REPLACE`), a bit per unit.
    pub coord_replace: u8,
    /// `GL_FLAT` shading: the colours are constant inputs, not perspective ones.
    pub flat: bool,
}

/// A sprite as llvmpipe draws one (`lp_setup_point.c`, points "as quads"
/// when `point_quad_rasterization` is set, which st/mesa sets for
/// `GL_POINT_SPRITE`): a square `size` pixels wide (not rounded to whole
/// pixels; at least one) centred on the vertex, covering the pixel centres
/// inside it by the bottom-left rule, its replaced texture coordinates
/// running across it ([`FragmentPlanes::sprite`]).
#[allow(clippy::too_many_arguments)]
fn draw_sprite(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    v: &ScreenVertex,
    size: f32,
    (color, secondary): ([f32; 4], Option<[f32; 4]>),
    tex: Option<(&Shading, &Varyings)>,
    sprite: Sprite,
) {
    let (Some(cx), Some(cy), Some(s)) = (snap_round(v.x - 0.5), snap_round(v.y - 0.5), snap_round(size)) else {
        return;
    };
    let fixed_width = FIXED_ONE.max(s);
    let (x0, y0) = (cx as i64 - (fixed_width / 2) as i64, cy as i64 - (fixed_width / 2) as i64);
    let (x1, y1) = (x0 + fixed_width as i64, y0 + fixed_width as i64);
    // Its four planes: a pixel centre X (256ths, the half pixel taken off
    // above) is inside when x0 <= X < x1 and y0 < Y <= y1.
    let one = FIXED_ONE as i64;
    let x_start = ((x0 + one - 1) >> FIXED_ORDER).max(region.x0 as i64);
    let x_end = (((x1 + one - 1) >> FIXED_ORDER) - 1).min(region.x1 as i64 - 1);
    let y_start = ((y0 >> FIXED_ORDER) + 1).max(region.y0 as i64);
    let y_end = (y1 >> FIXED_ORDER).min(region.y1 as i64 - 1);
    if x_start > x_end || y_start > y_end {
        return;
    }
    let planes = tex.map(|(sh, var)| FragmentPlanes::sprite(sh, v, var, sprite.coord_replace, fixed_width));
    // A sprite goes through llvmpipe's triangle rasterizer, whose smooth
    // colours are perspective inputs: each times 1/w, divided by the
    // (constant) 1/w again per fragment — not always the colour's bits.
    let colors = if sprite.flat {
        ColorPlanes::constant(color, secondary)
    } else {
        let over_w = |c: [f32; 4]| c.map(|k| Plane::constant(k * v.oow));
        ColorPlanes::new(over_w(color), secondary.map(over_w), Plane::constant(v.oow), false)
    };
    #[cfg(target_arch = "x86_64")]
    if ops.takes_lanes() {
        // The kernels, whatever the size: the coordinate planes vary across
        // the square, and are evaluated with fused multiply-adds as
        // llvmpipe's are on this host.
        return shade_square(fb, ops, v.z, &colors, planes.as_ref(), [x_start, x_end, y_start, y_end]);
    }
    let fused = crate::simd::mathfn::host_has_fma();
    for py in y_start..=y_end {
        for px in x_start..=x_end {
            let i = fb.index(px as usize, py as usize);
            let (fx, fy) = (px as f32, py as f32);
            match &planes {
                Some(p) if fused => ops.shade(fb, i, v.z, || p.shade::<true>(&colors, px, py)),
                Some(p) => ops.shade(fb, i, v.z, || p.shade::<false>(&colors, px, py)),
                None if fused => ops.shade(fb, i, v.z, || colors.at::<true>(fx, fy)),
                None => ops.shade(fb, i, v.z, || colors.at::<false>(fx, fy)),
            }
        }
    }
}

/// The pixels `x0..=x1` × `y0..=y1` (`square`, clipped to the target) at
/// depth `z` through the fragment pipeline's kernels, eight at a time.
/// Only on a host where `ops.takes_lanes()`.
#[cfg(target_arch = "x86_64")]
fn shade_square(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    z: f32,
    colors: &ColorPlanes,
    shading: Option<&FragmentPlanes<'_>>,
    [x0, x1, y0, y1]: [i64; 4],
) {
    let z = Plane::constant(z);
    let it = Interpolants { z: &z, z_offset: 0.0, colors, shading, pixels: None };
    let kernel = row_kernel(ops, &it);
    let (mut next, mut batch) = (y0, Runs::new());
    while next <= y1 {
        let runs = batch.fill(&mut next, y1, |py| Some(Run { row: fb.index(0, py as usize), py, xl: x0, xr: x1 }));
        // SAFETY: the caller checked `takes_lanes` (the host's AVX2, FMA and
        // SSE4.1), `row_kernel` chose the kernel for `it`, and the rows are
        // clipped to the region, inside the target.
        unsafe { kernel(fb, ops, None, &it, runs) };
    }
}
