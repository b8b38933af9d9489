//! Eight pixels at a time: a triangle row's covered run shaded with AVX2 for
//! the common fragment stage (depth test or none, colour replaced with all
//! channels written, no alpha or stencil test, no secondary colour).
//!
//! Each lane does exactly the scalar path's arithmetic — the same fused
//! multiply-adds in the same order, the same per-channel division by 1/w,
//! the same clamps and round-half-even conversions (`cvtps2dq` under the
//! default rounding mode) — so the pixels are bit-identical to
//! [`FragmentOps::shade`](super::fragment::FragmentOps::shade); only the
//! loop is wider.

use super::fragment::{ColorOp, DepthOp, FragmentOps};
use super::framebuffer::Target;
use super::runs::Run;
use super::setup::{ColorPlanes, Plane};
use crate::simd::unrolled::map;
use crate::state::enums::CompareFunc;

/// What the wide path needs to know of a draw, if it can take it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WideOps {
    depth: Option<DepthOp>,
    /// Or'ed into each stored pixel: alpha 255 in a buffer without alpha
    /// ([`FragmentOps::opaque`]), else 0.
    alpha_fill: i32,
}

impl WideOps {
    /// The wide path for `ops`, when the host has AVX2 and FMA and the
    /// fragment stage is the common one.
    pub fn for_ops(ops: &FragmentOps) -> Option<WideOps> {
        let simple = ops.alpha.is_none()
            && ops.stencil.is_none()
            && ops.color_op == ColorOp::Replace
            && ops.color_mask == [true; 4]
            && !ops.add_secondary
            && ops.polygon_stipple.is_none();
        let alpha_fill = if ops.opaque { 0xff00_0000u32 as i32 } else { 0 };
        (simple && crate::simd::host_has_avx2_fma()).then_some(WideOps { depth: ops.depth, alpha_fill })
    }
}

/// Shade a batch of a triangle's covered rows; `z_offset`: the polygon
/// offset added to each depth (0 without).
///
/// # Safety
/// Only call with a [`WideOps`] (which checked AVX2 and FMA); the runs lie
/// inside the framebuffer's rows.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
pub unsafe fn shade_runs(
    fb: &mut Target<'_>,
    wide: &WideOps,
    z: &Plane,
    colors: &ColorPlanes,
    z_offset: f32,
    runs: &[Run],
) {
    use std::arch::x86_64::*;
    let z_offset = _mm256_set1_ps(z_offset);
    let lanes = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
    let lane_index = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let zero = _mm256_setzero_ps();
    let one = _mm256_set1_ps(1.0);
    let alpha_fill = _mm256_set1_epi32(wide.alpha_fill);
    // One plane at eight x of row y: fma(dady, y, fma(dadx, x, a0)), as Plane::at_with::<true>.
    let plane = |p: &Plane, fx: __m256, fy: __m256| {
        _mm256_fmadd_ps(_mm256_set1_ps(p.dady), fy, _mm256_fmadd_ps(_mm256_set1_ps(p.dadx), fx, _mm256_set1_ps(p.a0)))
    };
    // c > 0 ? min(c, 1) : 0 (NaN → 0): max_ps returns its second operand for NaN.
    let clamp01 = |c: __m256| _mm256_min_ps(_mm256_max_ps(c, zero), one);
    let len = if wide.depth.is_some() { fb.depth.len().min(fb.color.len()) } else { fb.color.len() };
    let depth_ptr = fb.depth.as_mut_ptr();
    let color_ptr = fb.color.as_mut_ptr().cast::<i32>();
    for &Run { row, py, xl, xr } in runs {
        let fy = _mm256_set1_ps(py as f32);
        let mut px = xl;
        while px <= xr {
            let n = (xr - px + 1).min(8) as i32;
            let valid = _mm256_cmpgt_epi32(_mm256_set1_epi32(n), lane_index);
            let fx = _mm256_add_ps(_mm256_set1_ps(px as f32), lanes);
            let i = row + px as usize;
            // SAFETY: eight values from `i` lie inside the planes (`whole`; lanes
            // outside the run are written back unchanged, which only this thread
            // can see); else lanes past `n` are masked off in every load and store.
            let whole = i + 8 <= len;
            let mut pass = valid;
            if let Some(d) = wide.depth {
                let zf = _mm256_add_ps(plane(z, fx, fy), z_offset);
                let z24 = _mm256_cvtps_epi32(_mm256_mul_ps(clamp01(zf), _mm256_set1_ps(16_777_215.0)));
                let at = unsafe { depth_ptr.add(i).cast::<__m256i>() };
                let stored = if whole {
                    unsafe { _mm256_loadu_si256(at) }
                } else {
                    unsafe { _mm256_maskload_epi32(at.cast(), valid) }
                };
                pass = _mm256_and_si256(pass, compare(d.func, z24, stored));
                if d.write {
                    unsafe { store(at, stored, z24, pass, whole) };
                }
            }
            if _mm256_movemask_epi8(pass) != 0 {
                let rgba = if colors.flat {
                    let c = map(colors.color, |p| p.a0);
                    to_bytes(map(c, |v| _mm256_set1_ps(v)), clamp01)
                } else if colors.unit_w() {
                    // 1/w = 1 (no division: c · 1 is c).
                    to_bytes(map(colors.color, |p| plane(&p, fx, fy)), clamp01)
                } else {
                    let inv_w = _mm256_div_ps(one, plane(&colors.w, fx, fy));
                    to_bytes(map(colors.color, |p| _mm256_mul_ps(plane(&p, fx, fy), inv_w)), clamp01)
                };
                let rgba = _mm256_or_si256(rgba, alpha_fill);
                let at = unsafe { color_ptr.add(i).cast::<__m256i>() };
                let old = if whole { unsafe { _mm256_loadu_si256(at) } } else { _mm256_setzero_si256() };
                unsafe { store(at, old, rgba, pass, whole) };
            }
            px += 8;
        }
    }
}

/// Store `new` at `at` where `pass`, else keep `old` (what is there). A
/// whole group blends and stores all eight: `vpmaskmovd` stores were two
/// thirds of the fill time on the AMD machines this runs on; a group at the
/// end of the planes stores through the mask (`old` unused).
///
/// # Safety
/// `at` is valid for eight values when `whole`, for the lanes of `pass` otherwise.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn store(
    at: *mut std::arch::x86_64::__m256i,
    old: std::arch::x86_64::__m256i,
    new: std::arch::x86_64::__m256i,
    pass: std::arch::x86_64::__m256i,
    whole: bool,
) {
    use std::arch::x86_64::*;
    if whole {
        unsafe { _mm256_storeu_si256(at, _mm256_blendv_epi8(old, new, pass)) };
    } else {
        unsafe { _mm256_maskstore_epi32(at.cast(), pass, new) };
    }
}

/// Four channels of eight pixels to packed RGBA8 (`unorm8` per lane).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn to_bytes(
    c: [std::arch::x86_64::__m256; 4],
    clamp01: impl Fn(std::arch::x86_64::__m256) -> std::arch::x86_64::__m256,
) -> std::arch::x86_64::__m256i {
    use std::arch::x86_64::*;
    let scale = _mm256_set1_ps(255.0);
    let q = map(c, |v| _mm256_cvtps_epi32(_mm256_mul_ps(clamp01(v), scale)));
    let gb = _mm256_or_si256(_mm256_slli_epi32(q[1], 8), _mm256_slli_epi32(q[2], 16));
    _mm256_or_si256(_mm256_or_si256(q[0], gb), _mm256_slli_epi32(q[3], 24))
}

/// Lanes where `incoming FUNC stored` holds (24-bit values: signed compares are exact).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn compare(
    func: CompareFunc,
    incoming: std::arch::x86_64::__m256i,
    stored: std::arch::x86_64::__m256i,
) -> std::arch::x86_64::__m256i {
    use std::arch::x86_64::*;
    let all = _mm256_set1_epi32(-1);
    let gt = |a, b| _mm256_cmpgt_epi32(a, b);
    let not = |m| _mm256_xor_si256(m, all);
    match func {
        CompareFunc::Never => _mm256_setzero_si256(),
        CompareFunc::Less => gt(stored, incoming),
        CompareFunc::Equal => _mm256_cmpeq_epi32(incoming, stored),
        CompareFunc::Lequal => not(gt(incoming, stored)),
        CompareFunc::Greater => gt(incoming, stored),
        CompareFunc::Notequal => not(_mm256_cmpeq_epi32(incoming, stored)),
        CompareFunc::Gequal => not(gt(stored, incoming)),
        CompareFunc::Always => all,
    }
}
