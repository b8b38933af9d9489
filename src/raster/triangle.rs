//! Triangle rasterization: coverage by three edge functions over the bounding
//! box, attributes from planes, then the fragment stage.

#[cfg(target_arch = "x86_64")]
use super::fragment::pipeline::{Interpolants, RowKernel, row_kernel};
use super::fragment::{FragmentOps, triangle_depth_offset};
use super::framebuffer::Target;
use super::runs::{Run, Runs};
use super::setup::{ColorPlanes, Edge, EdgeRows, FIXED_ORDER, Plane, PlaneSetup, ScreenVertex, Varyings, snap};
use super::shading::{FragmentPlanes, Shading};
#[cfg(target_arch = "x86_64")]
use super::span::shade_runs;
use crate::simd::unrolled::map;

/// Pixel region a draw may touch, y-down, inclusive-exclusive.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DrawRegion {
    /// Left, inclusive.
    pub x0: i32,
    /// Top, inclusive.
    pub y0: i32,
    /// Right, exclusive.
    pub x1: i32,
    /// Bottom, exclusive.
    pub y1: i32,
}

/// Which faces survive culling.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Facing {
    /// Triangles with positive Mesa area (counter-clockwise in GL window space) are front faces.
    pub ccw_is_front: bool,
    /// Cull front faces.
    pub cull_front: bool,
    /// Cull back faces.
    pub cull_back: bool,
}

/// Signed area in fixed point of the snapped triangle, and its snapped positions.
#[inline(always)]
pub fn fixed_area(v: [&ScreenVertex; 3]) -> (i64, [(i32, i32); 3]) {
    let f = map(v, |p| (snap(p.x), snap(p.y)));
    let dx01 = f[0].0 as i64 - f[1].0 as i64;
    let dy01 = f[0].1 as i64 - f[1].1 as i64;
    let dx20 = f[2].0 as i64 - f[0].0 as i64;
    let dy20 = f[2].1 as i64 - f[0].1 as i64;
    (dx01 * dy20 - dx20 * dy01, f)
}

/// Whether a triangle with this fixed-point area is front-facing.
pub fn is_front(area: i64, facing: &Facing) -> bool {
    (area > 0) == facing.ccw_is_front
}

/// Rasterize one triangle. With `two_side`, back faces take the back colours;
/// `flat` uses the last vertex's colours; `tex` samples the draw's textures.
#[allow(clippy::too_many_arguments)]
pub fn draw_triangle(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    facing: &Facing,
    verts: [&ScreenVertex; 3],
    flat: bool,
    two_side: bool,
    tex: Option<(&Shading, [&Varyings; 3])>,
) {
    #[cfg(target_arch = "x86_64")]
    if crate::simd::host_has_avx2_fma() && std::arch::is_x86_feature_detected!("sse4.1") {
        // SAFETY: the CPU has AVX2, FMA and SSE4.1 (checked just above).
        return unsafe { draw_triangle_avx2(fb, ops, region, facing, verts, flat, two_side, tex) };
    }
    #[cfg(target_arch = "x86_64")]
    if crate::simd::mathfn::host_has_fma() && std::arch::is_x86_feature_detected!("sse4.1") {
        // SAFETY: the CPU has FMA and SSE4.1 (checked just above).
        return unsafe { draw_triangle_fma(fb, ops, region, facing, verts, flat, two_side, tex) };
    }
    if crate::simd::mathfn::host_has_fma() {
        draw_triangle_any::<true, false>(fb, ops, region, facing, verts, flat, two_side, tex)
    } else {
        draw_triangle_any::<false, false>(fb, ops, region, facing, verts, flat, two_side, tex)
    }
}

/// [`draw_triangle`] compiled for FMA and SSE4.1: the per-pixel planes' fused
/// multiply-adds (which llvmpipe fuses on such a CPU) become single
/// instructions instead of calls to a software `fmaf`, and round-half-even
/// becomes `roundss` instead of a call to `rintf` — the same results, found
/// by profiling to be half the fill time.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma,sse4.1")]
#[allow(clippy::too_many_arguments)]
unsafe fn draw_triangle_fma(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    facing: &Facing,
    verts: [&ScreenVertex; 3],
    flat: bool,
    two_side: bool,
    tex: Option<(&Shading, [&Varyings; 3])>,
) {
    draw_triangle_any::<true, false>(fb, ops, region, facing, verts, flat, two_side, tex)
}

/// [`draw_triangle`] compiled for AVX2 as well: the fragment pipeline's
/// loops over eight lanes become vector instructions.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,sse4.1")]
#[allow(clippy::too_many_arguments)]
unsafe fn draw_triangle_avx2(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    facing: &Facing,
    verts: [&ScreenVertex; 3],
    flat: bool,
    two_side: bool,
    tex: Option<(&Shading, [&Varyings; 3])>,
) {
    draw_triangle_any::<true, true>(fb, ops, region, facing, verts, flat, two_side, tex)
}

/// The rasterizer; `FUSED`: the planes' multiply-adds are fused (the host has
/// FMA, as llvmpipe's JIT then fuses them); `WIDE`: compiled for AVX2, so
/// the draw's fragment pipeline (eight at a time) may run.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn draw_triangle_any<const FUSED: bool, const WIDE: bool>(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    facing: &Facing,
    verts: [&ScreenVertex; 3],
    flat: bool,
    two_side: bool,
    tex: Option<(&Shading, [&Varyings; 3])>,
) {
    let (area, mut f) = fixed_area(verts);
    if area == 0 || f.iter().any(|p| p.0 == i32::MIN || p.1 == i32::MIN) {
        return;
    }
    let front = is_front(area, facing);
    if (front && facing.cull_front) || (!front && facing.cull_back) {
        return;
    }
    let mut v = verts;
    let mut tex_swapped = false;
    if area < 0 {
        // Last-vertex convention: swap v0 and v1 so the area is positive.
        v.swap(0, 1);
        f.swap(0, 1);
        tex_swapped = true;
    }
    let xs = [f[0].0, f[1].0, f[2].0];
    let ys = [f[0].1, f[1].1, f[2].1];
    // Bounding box with the bottom-left rule's rounding (lp_setup_tri.c).
    let bx0 = (*xs.iter().min().unwrap_or(&0)) >> FIXED_ORDER;
    let bx1 = (*xs.iter().max().unwrap_or(&0) - 1) >> FIXED_ORDER;
    let by0 = (*ys.iter().min().unwrap_or(&0) + 1) >> FIXED_ORDER;
    let by1 = (*ys.iter().max().unwrap_or(&0)) >> FIXED_ORDER;
    let x0 = bx0.max(region.x0);
    let x1 = bx1.min(region.x1 - 1);
    let y0 = by0.max(region.y0);
    let y1 = by1.min(region.y1 - 1);
    if x0 > x1 || y0 > y1 {
        return;
    }
    let edges = [
        Edge::new(xs[0], ys[0], xs[1], ys[1]),
        Edge::new(xs[1], ys[1], xs[2], ys[2]),
        Edge::new(xs[2], ys[2], xs[0], ys[0]),
    ];
    let width = (x1 - x0) as i64;
    // The per-pixel closures below are inlined (#[inline(always)]) so they
    // are compiled with draw_triangle_fma's target features: outlined, each
    // fused multiply-add in them was a call to a software `fmaf`.
    // Most triangles of a finely tessellated mesh cover no pixel centre:
    // find that out before any attribute plane is set up.
    let mut rows = CoveredRows::new(edges, x0, width, y0);
    let mut first = None;
    for py in y0..=y1 {
        let (lo, hi) = rows.next(py);
        if lo <= hi {
            first = Some((py, (lo, hi)));
            break;
        }
    }
    let Some((first_row, first_run)) = first else { return };
    let colors = map(v, |p| if two_side && !front { (p.back, p.back_spec) } else { (p.color, p.spec) });
    let setup = PlaneSetup::new(v[0], v[1], v[2]);
    let z = setup.plane(v[0].z, v[1].z, v[2].z);
    // Added to each fragment's depth after the plane, as llvmpipe adds it.
    let z_offset = ops.polygon_offset.map_or(0.0, |o| triangle_depth_offset(map(v, |p| [p.x, p.y, p.z]), o));
    let w = setup.plane(v[0].oow, v[1].oow, v[2].oow);
    let oow = map(v, |p| p.oow);
    let primary = map(colors, |c| c.0);
    let secondary = ops.add_secondary.then(|| channel_planes(&setup, map(colors, |c| c.1), oow, flat));
    let colors = ColorPlanes::new(channel_planes(&setup, primary, oow, flat), secondary, w, flat);
    let texcoords = tex.map(|(sh, mut var)| {
        if tex_swapped {
            var.swap(0, 1);
        }
        FragmentPlanes::triangle(sh, &setup, v, var, w)
    });
    // Eight pixels at a time where the fragment stage allows (same bits).
    let wide = if FUSED && texcoords.is_none() { ops.wide } else { None };
    // Or the fragment pipeline, eight at a time, where it is compiled in.
    #[cfg(target_arch = "x86_64")]
    let it = Interpolants { z: &z, z_offset, colors: &colors, shading: texcoords.as_ref(), pixels: None };
    // A smooth primitive's quad (a coverage stage) is shaded one fragment at a time.
    let coverage = texcoords.as_ref().is_some_and(|t| t.shading().coverage.is_some());
    #[cfg(target_arch = "x86_64")]
    let kernel: Option<RowKernel> =
        if WIDE && ops.takes_lanes() && !coverage { Some(row_kernel(ops, &it)) } else { None };
    let (mut next, mut batch) = (first_row as i64, Runs::new());
    while next <= y1 as i64 {
        // The covered runs of the next rows, from the three edges.
        let runs = batch.fill(&mut next, y1 as i64, |py| {
            let (lo, hi) = if py == first_row as i64 { first_run } else { rows.next(py as i32) };
            let row = fb.index(0, py as usize);
            (lo <= hi).then_some(Run { row, py, xl: x0 as i64 + lo, xr: x0 as i64 + hi })
        });
        #[cfg(target_arch = "x86_64")]
        if let Some(w) = &wide {
            // SAFETY: `wide` exists only on an AVX2+FMA host; the runs are
            // inside the clipped bounding box, so inside their rows.
            unsafe { shade_runs(fb, w, &z, &colors, z_offset, runs) };
            continue;
        }
        #[cfg(target_arch = "x86_64")]
        if let Some(kernel) = kernel {
            // SAFETY: a kernel exists only where the host has AVX2, FMA
            // and SSE4.1 (`takes_lanes`), and `row_kernel` chose it for `it`.
            unsafe { kernel(fb, ops, ops.polygon_stipple.as_ref(), &it, runs) };
            continue;
        }
        for &Run { row, py, xl, xr } in runs {
            let fy = py as f32;
            // The stipple row of this window row (GL counts y from the bottom).
            let stipple = ops.polygon_stipple.map(|p| p[(fb.height() - 1 - py as usize) % 32]);
            for px in xl..=xr {
                if stipple.is_some_and(|bits| bits >> (px % 32) & 1 == 0) {
                    continue;
                }
                if coverage && texcoords.as_ref().is_some_and(|t| t.discards::<FUSED>(px, py)) {
                    continue;
                }
                let (i, fx) = (row + px as usize, px as f32);
                let z = z.at_with::<FUSED>(fx, fy) + z_offset;
                match &texcoords {
                    Some(tc) => ops.shade(
                        fb,
                        i,
                        z,
                        #[inline(always)]
                        || tc.shade::<FUSED>(&colors, px, py),
                    ),
                    None => ops.shade(
                        fb,
                        i,
                        z,
                        #[inline(always)]
                        || colors.at::<FUSED>(fx, fy),
                    ),
                }
            }
        }
    }
}

/// The covered runs `lo..=hi` (offsets from `x0`) of a triangle's box
/// `width + 1` pixels wide, row after row from the top. Narrow boxes (most
/// triangles of a dense mesh) test their few pixels; wide ones step each
/// edge's exact bound from row to row ([`EdgeRows`]), which costs two
/// divisions an edge once.
struct CoveredRows {
    edges: [Edge; 3],
    stepped: Option<[EdgeRows; 3]>,
    x0: i32,
    width: i64,
}

impl CoveredRows {
    #[inline(always)]
    fn new(edges: [Edge; 3], x0: i32, width: i64, top: i32) -> CoveredRows {
        let (x, y) = (x0 as i64, top as i64);
        // Not `bool::then`: its closure was compiled out of line.
        let stepped =
            if width >= 8 { Some([edges[0].rows(x, y), edges[1].rows(x, y), edges[2].rows(x, y)]) } else { None };
        CoveredRows { edges, stepped, x0, width }
    }

    /// The run of row `py`, which is the row after the last one asked (the
    /// top row first).
    #[inline(always)]
    fn next(&mut self, py: i32) -> (i64, i64) {
        if let Some(stepped) = &mut self.stepped {
            return EdgeRows::run_and_step(stepped, 0, self.width);
        }
        let mut e = map(self.edges, |ed| ed.at(self.x0 as i64, py as i64));
        let steps = map(self.edges, |ed| ed.dcdx << FIXED_ORDER);
        let (mut lo, mut hi) = (self.width + 1, self.width);
        for k in 0..=self.width {
            if e[0] > 0 && e[1] > 0 && e[2] > 0 {
                lo = lo.min(k);
                hi = k;
            }
            for j in 0..3 {
                e[j] -= steps[j];
            }
        }
        (lo, hi)
    }
}

/// The four planes of a colour over its vertices' `1/w` (`oow`); flat: the
/// last vertex's, constant.
#[inline(always)]
fn channel_planes(setup: &PlaneSetup, color: [[f32; 4]; 3], oow: [f32; 3], flat: bool) -> [Plane; 4] {
    // A loop, not a closure: LLVM outlined the closure (and with it the
    // plane set-up's fused multiply-adds, then calls to a software `fmaf`).
    let mut planes = [Plane::default(); 4];
    for (c, plane) in planes.iter_mut().enumerate() {
        *plane = if flat {
            Plane::constant(color[2][c])
        } else {
            setup.plane(color[0][c] * oow[0], color[1][c] * oow[1], color[2][c] * oow[2])
        };
    }
    planes
}
