//! Non-smooth lines as llvmpipe draws them (`lp_setup_line.c`): the segment
//! becomes a quad `width` pixels across the minor axis, its ends moved by
//! Mesa's diamond-exit test, covered with four edge functions under the
//! bottom-left rule; attributes come from planes along the major axis.

use super::fragment::FragmentOps;
#[cfg(target_arch = "x86_64")]
use super::fragment::pipeline::{Interpolants, RowKernel, pixel_kernel, row_kernel};
use super::framebuffer::Target;
use super::runs::{Pixel, Pixels, Run, Runs};
use super::setup::{ColorPlanes, Edge, EdgeRows, FIXED_ORDER, Plane, QuadRows, ScreenVertex, Varyings};
use super::shading::{FragmentPlanes, Shading};
use super::triangle::DrawRegion;
use crate::simd::unrolled::each;

const FIXED_ONE: i32 = 1 << FIXED_ORDER;

/// `subpixel_snap` of the line and point code: `util_iround(v · 256)`, which
/// rounds half away from zero through a float addition.
fn snap_round(v: f32) -> i32 {
    let f = v * FIXED_ONE as f32;
    if !f.is_finite() || f.abs() >= 2.0e9 {
        return i32::MIN;
    }
    if f >= 0.0 { (f + 0.5) as i32 } else { (f - 0.5) as i32 }
}

/// `util_iround`.
fn iround(v: f32) -> i32 {
    if v >= 0.0 { (v + 0.5) as i32 } else { (v - 0.5) as i32 }
}

fn sign(x: f32) -> bool {
    x >= 0.0
}

fn fracf(f: f32) -> f32 {
    f - f.floor()
}

/// Plane of one attribute along the line (`linear_coef`), from the original v1.
fn line_plane(a1: f32, a2: f32, info_dx: f32, info_dy: f32, ooa: f32, v1: &ScreenVertex) -> Plane {
    let da21 = a1 - a2;
    let dadx = da21 * info_dx * ooa;
    let dady = da21 * info_dy * ooa;
    Plane { a0: a1 - (dadx * (v1.x - 0.5) + dady * (v1.y - 0.5)), dadx, dady }
}

/// Rasterize a line from `a` to `b` of `width` pixels; `flat` uses `b`'s colour.
#[allow(clippy::too_many_arguments)]
pub fn draw_line(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    a: &ScreenVertex,
    b: &ScreenVertex,
    width: f32,
    flat: bool,
    tex: Option<(&Shading, [&Varyings; 2])>,
) {
    #[cfg(target_arch = "x86_64")]
    if crate::simd::host_has_avx2_fma() && std::arch::is_x86_feature_detected!("sse4.1") {
        // SAFETY: the CPU has AVX2, FMA and SSE4.1 (checked just above).
        return unsafe { draw_line_avx2(fb, ops, region, a, b, width, flat, tex) };
    }
    #[cfg(target_arch = "x86_64")]
    if crate::simd::mathfn::host_has_fma() && std::arch::is_x86_feature_detected!("sse4.1") {
        // SAFETY: the CPU has FMA and SSE4.1 (checked just above).
        return unsafe { draw_line_fma(fb, ops, region, a, b, width, flat, tex) };
    }
    draw_line_any::<false>(fb, ops, region, a, b, width, flat, tex)
}

/// [`draw_line`] compiled for AVX2 as well: the rows go through the draw's
/// fragment pipeline, eight fragments at a time.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,sse4.1")]
#[allow(clippy::too_many_arguments)]
unsafe fn draw_line_avx2(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    a: &ScreenVertex,
    b: &ScreenVertex,
    width: f32,
    flat: bool,
    tex: Option<(&Shading, [&Varyings; 2])>,
) {
    draw_line_any::<true>(fb, ops, region, a, b, width, flat, tex)
}

/// [`draw_line`] compiled for FMA and SSE4.1, as `draw_triangle_fma` is: the
/// per-pixel planes' fused multiply-adds and roundings become instructions
/// instead of calls to a software `fmaf` and `rintf` (a sixth of
/// `wire_shapes.c`'s frame); Rust fuses only what `mul_add` asks, so the
/// results are the same.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma,sse4.1")]
#[allow(clippy::too_many_arguments)]
unsafe fn draw_line_fma(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    a: &ScreenVertex,
    b: &ScreenVertex,
    width: f32,
    flat: bool,
    tex: Option<(&Shading, [&Varyings; 2])>,
) {
    draw_line_any::<false>(fb, ops, region, a, b, width, flat, tex)
}

/// The line rasterizer; `WIDE`: compiled for AVX2, so the draw's fragment
/// pipeline may run.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn draw_line_any<const WIDE: bool>(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    a: &ScreenVertex,
    b: &ScreenVertex,
    width: f32,
    flat: bool,
    tex: Option<(&Shading, [&Varyings; 2])>,
) {
    let (orig1, orig2) = (a, b);
    let (mut v1, mut v2) = (a, b);
    let mut dx = v1.x - v2.x;
    let mut dy = v1.y - v2.y;
    let area = dx * dx + dy * dy;
    if area == 0.0 || !area.is_finite() {
        return;
    }
    let ooa = 1.0 / area;
    let (mut info_dx, mut info_dy) = (dx, dy);
    let width = width.max(1.0);
    let fixed_width = iround(width) * FIXED_ONE;
    let (mut x_offset, mut y_offset, mut x_offset_end, mut y_offset_end) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);
    let x1diff = v1.x - v1.x.floor() - 0.5;
    let y1diff = v1.y - v1.y.floor() - 0.5;
    let mut x2diff = v2.x - v2.x.floor() - 0.5;
    let mut y2diff = v2.y - v2.y.floor() - 0.5;
    let (x, y): ([i32; 4], [i32; 4]);
    if dx.abs() >= dy.abs() {
        let dydx = dy / dx;
        if y2diff == -0.5 && dy < 0.0 {
            y2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(x1diff) == sign(-dx) {
            false
        } else if sign(-y1diff) != sign(dy) {
            true
        } else {
            let yi = fracf(v1.y) + x1diff * dydx;
            yi < 1.0 && yi > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 || sign(x2diff) != sign(-dx) {
            false
        } else if sign(-y2diff) == sign(dy) {
            true
        } else {
            let yi = fracf(v2.y) + x2diff * dydx;
            yi < 1.0 && yi > 0.0
        };
        let will_draw_start = sign(-x1diff) != sign(dx);
        let will_draw_end = sign(x2diff) == sign(-dx) || x2diff == 0.0;
        info_dx *= 1.0 + dydx * dydx;
        info_dy = 0.0;
        if dx < 0.0 {
            std::mem::swap(&mut v1, &mut v2);
            dx = -dx;
            dy = -dy;
            if will_draw_start != draw_start {
                x_offset_end = -x1diff - 0.5;
                y_offset_end = x_offset_end * dydx;
            }
            if will_draw_end != draw_end {
                x_offset = -x2diff - 0.5;
                y_offset = x_offset * dydx;
            }
        } else {
            if will_draw_start != draw_start {
                x_offset = -x1diff + 0.5;
                y_offset = x_offset * dydx;
            }
            if will_draw_end != draw_end {
                x_offset_end = -x2diff + 0.5;
                y_offset_end = x_offset_end * dydx;
            }
        }
        let sx0 = snap_round(v1.x + x_offset - 0.5);
        let sx1 = snap_round(v2.x + x_offset_end - 0.5);
        let sy0 = snap_round(v1.y + y_offset - 0.5);
        let sy1 = snap_round(v2.y + y_offset_end - 0.5);
        if [sx0, sx1, sy0, sy1].contains(&i32::MIN) {
            return;
        }
        x = [sx0, sx1, sx1, sx0];
        y = [sy0 - fixed_width / 2, sy1 - fixed_width / 2, sy1 + fixed_width / 2, sy0 + fixed_width / 2];
    } else {
        let dxdy = dx / dy;
        if x2diff == -0.5 && dx < 0.0 {
            x2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(-y1diff) == sign(dy) {
            false
        } else if sign(x1diff) != sign(-dx) {
            true
        } else {
            let xi = fracf(v1.x) + y1diff * dxdy;
            xi < 1.0 && xi > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 || sign(-y2diff) != sign(dy) {
            false
        } else if sign(x2diff) == sign(-dx) {
            true
        } else {
            let xi = fracf(v2.x) + y2diff * dxdy;
            (0.0..1.0).contains(&xi)
        };
        let will_draw_start = sign(y1diff) == sign(dy);
        let will_draw_end = sign(-y2diff) == sign(dy) || y2diff == 0.0;
        info_dx = 0.0;
        info_dy *= 1.0 + dxdy * dxdy;
        if dy > 0.0 {
            std::mem::swap(&mut v1, &mut v2);
            dx = -dx;
            dy = -dy;
            if will_draw_start != draw_start {
                y_offset_end = -y1diff + 0.5;
                x_offset_end = y_offset_end * dxdy;
            }
            if will_draw_end != draw_end {
                y_offset = -y2diff + 0.5;
                x_offset = y_offset * dxdy;
            }
        } else {
            if will_draw_start != draw_start {
                y_offset = -y1diff - 0.5;
                x_offset = y_offset * dxdy;
            }
            if will_draw_end != draw_end {
                y_offset_end = -y2diff - 0.5;
                x_offset_end = y_offset_end * dxdy;
            }
        }
        let sx0 = snap_round(v1.x + x_offset - 0.5);
        let sx1 = snap_round(v2.x + x_offset_end - 0.5);
        let sy0 = snap_round(v1.y + y_offset - 0.5);
        let sy1 = snap_round(v2.y + y_offset_end - 0.5);
        if [sx0, sx1, sy0, sy1].contains(&i32::MIN) {
            return;
        }
        x = [sx0 - fixed_width / 2, sx1 - fixed_width / 2, sx1 + fixed_width / 2, sx0 + fixed_width / 2];
        y = [sy0, sy1, sy1, sy0];
    }
    let _ = (dx, dy);
    let min = |v: &[i32; 4]| *v.iter().min().unwrap_or(&0);
    let max = |v: &[i32; 4]| *v.iter().max().unwrap_or(&0);
    let adj = 1;
    let bx0 = (min(&x) + FIXED_ONE - 1) >> FIXED_ORDER;
    let bx1 = ((max(&x) + FIXED_ONE - 1) >> FIXED_ORDER) - 1;
    let by0 = (min(&y) + FIXED_ONE - 1 + adj) >> FIXED_ORDER;
    let by1 = ((max(&y) + FIXED_ONE - 1 + adj) >> FIXED_ORDER) - 1;
    let x0 = bx0.max(region.x0);
    let x1 = bx1.min(region.x1 - 1);
    let y0 = by0.max(region.y0);
    let y1 = by1.min(region.y1 - 1);
    if x0 > x1 || y0 > y1 {
        return;
    }
    let edges: [Edge; 4] = each(|i| Edge::new(x[i], y[i], x[(i + 1) % 4], y[(i + 1) % 4]));
    // Planes are fitted from the vertices as given (before the swap above).
    let plane = |a1: f32, a2: f32| line_plane(a1, a2, info_dx, info_dy, ooa, orig1);
    let z = plane(orig1.z, orig2.z);
    let w = plane(orig1.oow, orig2.oow);
    let planes = |a: &[f32; 4], b: &[f32; 4]| -> [Plane; 4] {
        each(|c| if flat { Plane::constant(b[c]) } else { plane(a[c] * orig1.oow, b[c] * orig2.oow) })
    };
    let color = planes(&orig1.color, &orig2.color);
    let secondary = ops.add_secondary.then(|| planes(&orig1.spec, &orig2.spec));
    let colors = ColorPlanes::new(color, secondary, w, flat);
    let texcoords = tex.map(|(sh, var)| FragmentPlanes::line(sh, [orig1, orig2], var, w, plane));
    let fused = crate::simd::mathfn::host_has_fma();
    #[cfg(target_arch = "x86_64")]
    let it = Interpolants { z: &z, z_offset: 0.0, colors: &colors, shading: texcoords.as_ref(), pixels: None };
    // The rows' covered pixels, each edge's bound solved exactly (as the
    // per-pixel test `at > 0` on every edge would find them) and stepped
    // from row to row.
    let bounds: [EdgeRows; 4] = each(|i| edges[i].rows(x0 as i64, y0 as i64));
    let mut walk = QuadRows::new(bounds, 0, (x1 - x0) as i64, y0 as i64, y1 as i64);
    let (first, last) = (*walk.rows().start(), *walk.rows().end());
    #[cfg(target_arch = "x86_64")]
    if WIDE
        && ops.takes_lanes()
        && let Some(pixels_kernel) = pixel_kernel(ops, &it)
    {
        // A line one pixel wide covers one pixel a row (or a column), a
        // wide one a few: a row's group of eight would shade one or two, so
        // the line's pixels go eight at a time along it.
        let mut pixels = Pixels::new();
        for py in first..=last {
            let (lo, hi) = walk.run_and_step();
            let row = fb.index(0, py as usize);
            for px in x0 as i64 + lo..=x0 as i64 + hi {
                if pixels.push(Pixel { index: row + px as usize, x: px as i32, y: py as i32 }) {
                    // SAFETY: as the row kernel's below; the pixels are
                    // inside the region, each once.
                    unsafe { pixels_kernel(fb, ops, &it, pixels.take()) };
                }
            }
        }
        let rest = pixels.take();
        if !rest.is_empty() {
            // SAFETY: as above.
            unsafe { pixels_kernel(fb, ops, &it, rest) };
        }
        return;
    }
    #[cfg(target_arch = "x86_64")]
    let kernel: Option<RowKernel> = if WIDE && ops.takes_lanes() { Some(row_kernel(ops, &it)) } else { None };
    let (mut next, mut batch) = (first, Runs::new());
    while next <= last {
        let runs = batch.fill(&mut next, last, |py| {
            let (lo, hi) = walk.run_and_step();
            let row = fb.index(0, py as usize);
            (lo <= hi).then_some(Run { row, py, xl: x0 as i64 + lo, xr: x0 as i64 + hi })
        });
        #[cfg(target_arch = "x86_64")]
        if let Some(kernel) = kernel {
            // Lines are not stippled as polygons are.
            // SAFETY: a kernel exists only where the host has AVX2, FMA
            // and SSE4.1 (`takes_lanes`), and `row_kernel` chose it for `it`.
            unsafe { kernel(fb, ops, None, &it, runs) };
            continue;
        }
        for &Run { row, py, xl, xr } in runs {
            for px in xl..=xr {
                let (fx, fy) = (px as f32, py as f32);
                ops.shade(
                    fb,
                    row + px as usize,
                    z.at(fx, fy),
                    #[inline(always)]
                    || match (&texcoords, fused) {
                        (Some(tc), true) => tc.shade::<true>(&colors, px, py),
                        (Some(tc), false) => tc.shade::<false>(&colors, px, py),
                        (None, true) => colors.at::<true>(fx, fy),
                        (None, false) => colors.at::<false>(fx, fy),
                    },
                );
            }
        }
    }
}
