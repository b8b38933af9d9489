//! The fragment pipeline of a draw: the stages its state needs, chosen once
//! per draw from its [`FragmentOps`], run over a row's covered pixels eight at
//! a time in GL's order — coverage (polygon stipple), stencil and depth
//! (early, when no alpha test can kill a fragment before them), colour
//! interpolation, texturing and fog, the secondary colour's sum, alpha test,
//! stencil and depth (late), then the colour write. A stage the draw does
//! not need is `None` here and is skipped once per group of eight.

use super::FragmentOps;
use super::depth_stencil::DepthStencil;
use super::lanes::{F8, Group, I8, N, compare, each, plane};
use super::store::ColorWrite;
use crate::raster::framebuffer::Target;
use crate::raster::setup::{ColorPlanes, Plane};
use crate::raster::shading::FragmentPlanes;
use crate::state::enums::CompareFunc;

/// The stages of one draw's fragments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pipeline {
    /// `glPolygonStipple`'s rows (filled polygons only).
    stipple: Option<[u32; 32]>,
    /// The alpha test's function and 8-bit reference.
    alpha: Option<(CompareFunc, u32)>,
    /// Stencil and depth tests, when either is on.
    tests: Option<DepthStencil>,
    /// Add the secondary colour.
    add_secondary: bool,
    /// The colour write.
    write: ColorWrite,
}

impl Pipeline {
    /// The pipeline for `ops`, or `None` for what it does not take yet
    /// (multisample coverage: those draws go one fragment at a time) and on
    /// hosts without AVX2 and FMA.
    pub fn new(ops: &FragmentOps) -> Option<Pipeline> {
        if !crate::simd::host_has_avx2_fma() || ops.alpha.is_some_and(|a| a.coverage.is_some()) {
            return None;
        }
        let tests = (ops.depth.is_some() || ops.stencil.is_some())
            .then_some(DepthStencil { depth: ops.depth, stencil: ops.stencil });
        Some(Pipeline {
            stipple: ops.polygon_stipple,
            alpha: ops.alpha.map(|a| (a.func, a.reference)),
            tests,
            add_secondary: ops.add_secondary,
            write: ColorWrite { op: ops.color_op, mask: ops.color_mask },
        })
    }
}

/// What a primitive's fragments interpolate.
#[derive(Clone, Copy)]
pub struct Interpolants<'p, 's> {
    /// Depth.
    pub z: &'p Plane,
    /// Polygon offset added to each depth (0 without).
    pub z_offset: f32,
    /// Primary and secondary colour.
    pub colors: &'p ColorPlanes,
    /// Texture and fog coordinates, when the draw textures or fogs.
    pub shading: Option<&'p FragmentPlanes<'s>>,
}

/// Shade the covered pixels `xl..=xr` of row `py`, whose buffer row starts
/// at index `row`, eight at a time.
///
/// Only for a host with AVX2 and FMA: [`Pipeline`]s exist only there.
#[inline(always)]
pub fn shade_run(
    fb: &mut Target<'_>,
    pipe: &Pipeline,
    it: &Interpolants<'_, '_>,
    row: usize,
    py: i64,
    (xl, xr): (i64, i64),
) {
    let len = shortest_plane(fb);
    // The stipple row of this window row (GL counts y from the bottom).
    let stipple = pipe.stipple.map(|p| p[(fb.height() - 1 - py as usize) % 32]);
    let y = F8::splat(py as f32);
    let mut px = xl;
    while px <= xr {
        let i = row + px as usize;
        let mut live = I8::first(xr - px + 1);
        if let Some(bits) = stipple {
            // Bit x mod 32 of the row for each lane's x.
            let lane_bits: [i32; N] = each!(N, |l| (bits >> ((px + l as i64) % 32) & 1) as i32);
            live = live & I8::from_array(lane_bits).eq(I8::splat(1));
        }
        // Exact: pixel coordinates are far below 2²⁴.
        let mut g = Group { i, px, py, x: F8::ramp(px as f32), y, live, whole: i + N <= len };
        shade_group(fb, pipe, it, &mut g);
        px += N as i64;
    }
}

/// Eight values may be loaded and stored whole up to the shortest plane
/// the draw touches (buffers it lacks are empty and never touched).
#[inline(always)]
fn shortest_plane(fb: &Target<'_>) -> usize {
    let mut len = fb.color.len();
    for n in [fb.depth.len(), fb.stencil.len()] {
        if n > 0 && n < len {
            len = n;
        }
    }
    len
}

/// Depth at the group's pixels, polygon offset added.
#[inline(always)]
fn depth(it: &Interpolants<'_, '_>, g: &Group) -> F8 {
    plane(it.z, g) + F8::splat(it.z_offset)
}

/// The pipeline on one group.
#[inline(always)]
fn shade_group(fb: &mut Target<'_>, pipe: &Pipeline, it: &Interpolants<'_, '_>, g: &mut Group) {
    if !g.live.any() {
        return;
    }
    let early = pipe.alpha.is_none();
    if early && let Some(t) = &pipe.tests {
        t.run(fb, g, depth(it, g));
        if !g.live.any() {
            return;
        }
    }
    let c = color(it, pipe.add_secondary, g);
    if let Some((func, reference)) = pipe.alpha {
        // alpha_unorm8: x·(255/256) + 2¹⁵, whose low mantissa byte is the value.
        let a = (c[3].clamp01() * F8::splat(255.0f32 / 256.0) + F8::splat(32768.0)).to_bits() & I8::splat(0xff);
        g.live = g.live & compare(func, a, I8::splat(reference as i32));
        if let Some(t) = &pipe.tests {
            t.run(fb, g, depth(it, g));
        }
        if !g.live.any() {
            return;
        }
    }
    pipe.write.run(fb, g, &c);
}

/// The fragment colours of the group: the primary colour (and secondary)
/// interpolated, textured and fogged, the secondary colour added.
#[inline(always)]
fn color(it: &Interpolants<'_, '_>, add_secondary: bool, g: &Group) -> [F8; 4] {
    let cp = it.colors;
    let secondary = cp.secondary.filter(|_| add_secondary);
    // `a · rcp(w)` as lp_bld_interp.c builds it; constants when flat.
    // (Plain `if`s: closures given to `Option::map` were outlined, and
    // compiled without AVX2.)
    let inv_w = if cp.flat || cp.unit_w() { F8::splat(1.0) } else { F8::splat(1.0) / plane(&cp.w, g) };
    #[inline(always)]
    fn at(cp: &ColorPlanes, p: &Plane, g: &Group, inv_w: F8) -> F8 {
        if cp.flat {
            F8::splat(p.a0)
        } else if cp.unit_w() {
            plane(p, g)
        } else {
            plane(p, g) * inv_w
        }
    }
    let primary: [F8; 4] = each!(4, |k| at(cp, &cp.color[k], g, inv_w));
    #[allow(clippy::manual_map)] // a closure given to `map` was outlined, without AVX2
    let secondary: Option<[F8; 4]> = match secondary {
        Some(s) => Some(each!(4, |k| at(cp, &s[k], g, inv_w))),
        None => None,
    };
    match it.shading {
        Some(tc) => tc.shade_lanes(&primary, secondary.as_ref(), g),
        None => {
            let mut c = primary;
            if let Some(s) = secondary {
                for k in 0..3 {
                    c[k] = c[k] + s[k];
                }
            }
            c
        }
    }
}
