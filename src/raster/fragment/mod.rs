//! Per-fragment operations in GL's order: alpha test, stencil test, depth
//! test, blending or logic op, colour mask, write.
//!
//! The operations a draw needs are folded once per draw into [`FragmentOps`].
//! On a host with AVX2 and FMA, triangles and lines run them through the
//! fragment pipeline (`pipeline`), eight fragments at a time (one file per
//! stage: `depth_stencil`, `store`; `lanes` holds the group); [`FragmentOps::shade`]
//! is the same arithmetic one fragment at a time, for points, pixel
//! rectangles, multisample coverage and other hosts, and the pipeline's unit
//! test holds the two to the same bits. The arithmetic is llvmpipe's for an
//! RGBA8 colour buffer: the alpha test compares in 8 bits
//! (`lp_build_alpha_test`), blending works on 8-bit values with
//! `lp_build_mul_norm`'s rounding and saturating adds (`lp_bld_blend_aos.c`).

#[cfg(target_arch = "x86_64")]
pub mod depth_stencil;
#[cfg(target_arch = "x86_64")]
pub mod lanes;
#[cfg(target_arch = "x86_64")]
pub mod pipeline;
#[cfg(target_arch = "x86_64")]
pub mod store;

use super::framebuffer::{Framebuffer, Target, unorm8, unorm24};
use super::span::WideOps;
use crate::state::State;
use crate::state::enums::{BlendEquation, BlendFactor, CompareFunc, LogicOp, StencilAction};

/// Depth test settings for a draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthOp {
    /// Comparison.
    pub func: CompareFunc,
    /// `glDepthMask`.
    pub write: bool,
}

/// The alpha test of a draw: comparison and 8-bit reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlphaTest {
    /// Comparison of the fragment's alpha against the reference.
    pub func: CompareFunc,
    /// The reference in colour-buffer precision.
    pub reference: u32,
    /// Multisample coverage from the fragment's alpha or a constant, which
    /// comes before the alpha test (GL 1.3 §4.1.3); with it the "test" may
    /// be `Always`.
    pub coverage: Option<SampleCoverage>,
}

/// GL_ARB_multisample's coverage operations of a draw into a multisample
/// framebuffer: a fragment reaches a sample plane only where its coverage
/// has that sample's bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleCoverage {
    /// Samples per pixel.
    pub count: u32,
    /// `GL_SAMPLE_COVERAGE`'s mask (every bit when it is off): `value ×
    /// count` samples, rounded, the low ones first; inverted if asked.
    pub value_mask: u32,
    /// `GL_SAMPLE_ALPHA_TO_COVERAGE`: alpha × count samples, rounded.
    pub alpha_to_coverage: bool,
    /// `GL_SAMPLE_ALPHA_TO_ONE`: alpha becomes 1 afterwards.
    pub alpha_to_one: bool,
}

impl SampleCoverage {
    /// The coverage the state asks for, if any, on a framebuffer of `count`
    /// samples per pixel (0: single-sample, where none applies).
    pub fn from_state(state: &State, count: usize) -> Option<Self> {
        use crate::consts::*;
        let on = |cap| state.stored_cap(cap);
        if count < 2 || !on(GL_MULTISAMPLE) {
            return None;
        }
        let (alpha_to_coverage, alpha_to_one, by_value) =
            (on(GL_SAMPLE_ALPHA_TO_COVERAGE), on(GL_SAMPLE_ALPHA_TO_ONE), on(GL_SAMPLE_COVERAGE));
        if !(alpha_to_coverage || alpha_to_one || by_value) {
            return None;
        }
        let count = count as u32;
        let all = (1u32 << count) - 1;
        let (value, invert) = state.sample_coverage;
        let value_mask = if by_value {
            let mask = Self::low_bits(value, count);
            if invert { !mask & all } else { mask }
        } else {
            all
        };
        Some(SampleCoverage { count, value_mask, alpha_to_coverage, alpha_to_one })
    }

    /// A mask of `fraction × count` samples (rounded), the low ones.
    fn low_bits(fraction: f32, count: u32) -> u32 {
        let n = (fraction.clamp(0.0, 1.0) * count as f32).round() as u32;
        if n >= 32 { u32::MAX } else { (1u32 << n) - 1 }
    }

    /// Whether a fragment of alpha `alpha` covers sample `index`.
    #[inline]
    pub fn covers(&self, index: usize, alpha: f32) -> bool {
        let mut mask = self.value_mask;
        if self.alpha_to_coverage {
            mask &= Self::low_bits(if alpha.is_nan() { 0.0 } else { alpha }, self.count);
        }
        mask >> (index as u32 % 32) & 1 != 0
    }
}

/// The stencil test of a draw, with the reference already clamped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StencilOp {
    /// Comparison of `reference & mask` against `stored & mask`.
    pub func: CompareFunc,
    /// Reference value.
    pub reference: u8,
    /// `glStencilFunc` mask.
    pub mask: u8,
    /// On stencil fail, depth fail, depth pass.
    pub ops: [StencilAction; 3],
    /// `glStencilMask`.
    pub write_mask: u8,
}

/// How a fragment's colour meets the one in the buffer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ColorOp {
    /// Replace it.
    Replace,
    /// Blending.
    Blend(Blend),
    /// `glLogicOp` (which takes precedence over blending).
    Logic(LogicOp),
}

/// A draw's blending, as llvmpipe is handed it: for `GL_MIN`/`GL_MAX` the
/// state tracker makes both factors `GL_ONE` (st_update_blend).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blend {
    /// Source and destination factors of the colour, then of alpha.
    pub factors: [BlendFactor; 4],
    /// Equations of the colour and of alpha.
    pub equations: [BlendEquation; 2],
    /// `glBlendColor` in 8 bits (`float_to_ubyte`, as lp_setup stores it).
    pub constant: [u8; 4],
}

impl Blend {
    /// The blending the state asks for, or `None` when it writes the source unchanged.
    fn from_state(r: &crate::state::raster::RasterState) -> Option<Blend> {
        let mut factors = r.blend_func;
        for (k, eq) in r.blend_equation.iter().enumerate() {
            if matches!(eq, BlendEquation::Min | BlendEquation::Max) {
                factors[2 * k] = BlendFactor::One;
                factors[2 * k + 1] = BlendFactor::One;
            }
        }
        let replace = [BlendFactor::One, BlendFactor::Zero, BlendFactor::One, BlendFactor::Zero];
        if factors == replace && r.blend_equation == [BlendEquation::Add; 2] {
            return None;
        }
        Some(Blend { factors, equations: r.blend_equation, constant: r.blend_color.map(alpha_unorm8).map(|c| c as u8) })
    }
}

/// The fragment stage of one draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentOps {
    /// Alpha test, if enabled.
    pub alpha: Option<AlphaTest>,
    /// Stencil test, if enabled and the drawable has a stencil buffer.
    pub stencil: Option<StencilOp>,
    /// Depth test, if enabled.
    pub depth: Option<DepthOp>,
    /// Blending or logic op.
    pub color_op: ColorOp,
    /// Channels written.
    pub color_mask: [bool; 4],
    /// The buffer has no alpha channel (a visual without alpha bits, an RGB
    /// or RED image): it holds 255 there, and a write whose mask lets alpha
    /// through stores 255 — the same bytes as leaving it, without reading
    /// the pixel to keep it.
    pub opaque: bool,
    /// Add the secondary colour: the separate specular when lit, else the
    /// vertices' `glSecondaryColor` under `GL_COLOR_SUM`
    /// (`texenv_doing_secondary_color`; lit with a single colour the
    /// secondary is zero).
    pub add_secondary: bool,
    /// Polygon offset of filled triangles: units (in depth-buffer steps, as
    /// llvmpipe scales them) and factor.
    pub polygon_offset: Option<(f32, f32)>,
    /// `glPolygonStipple`'s pattern while `GL_POLYGON_STIPPLE` is on (filled
    /// polygons only): row by window y from the bottom, bit by x.
    pub polygon_stipple: Option<[u32; 32]>,
    /// The eight-pixel span path, when this stage and the host allow it
    /// (decided once per draw).
    pub wide: Option<WideOps>,
}

impl FragmentOps {
    /// The operations the state asks for, on framebuffer `fb` (with or
    /// without depth and stencil buffers, multisample or not, holding which
    /// colour channels).
    pub fn from_state(state: &State, fb: &Framebuffer) -> Self {
        let (has_depth_buffer, stencil_bits, samples) = (fb.depth_bits > 0, fb.stencil_bits, fb.samples_per_pixel());
        let r = &state.raster;
        let st = &r.stencil;
        let max = ((1u32 << stencil_bits.min(8)) - 1) as i32;
        let coverage = SampleCoverage::from_state(state, samples);
        let alpha = match (r.alpha_test, coverage) {
            (false, None) => None,
            (true, _) => Some(AlphaTest { func: r.alpha_func.0, reference: alpha_unorm8(r.alpha_func.1), coverage }),
            (false, Some(_)) => Some(AlphaTest { func: CompareFunc::Always, reference: 0, coverage }),
        };
        let mut ops = FragmentOps {
            alpha,
            stencil: (r.stencil_test && stencil_bits > 0).then(|| StencilOp {
                func: st.func,
                reference: st.reference.clamp(0, max) as u8,
                mask: st.value_mask as u8,
                ops: st.ops,
                write_mask: st.write_mask as u8,
            }),
            depth: (r.depth_test && has_depth_buffer).then_some(DepthOp { func: r.depth_func, write: r.depth_mask }),
            color_op: if r.logic_op_enabled {
                ColorOp::Logic(r.logic_op)
            } else if let Some(b) = r.blend.then(|| Blend::from_state(r)).flatten() {
                ColorOp::Blend(b)
            } else {
                ColorOp::Replace
            },
            color_mask: fb.writable(r.color_mask),
            opaque: false,
            add_secondary: if state.lighting.enabled {
                state.lighting.model.separate_specular
            } else {
                state.stored_cap(crate::consts::GL_COLOR_SUM)
            },
            polygon_offset: polygon_offset(r.polygon_offset_enabled, r.polygon_offset),
            polygon_stipple: state.stored_cap(crate::consts::GL_POLYGON_STIPPLE).then_some(r.polygon_stipple),
            wide: None,
        };
        if !fb.channels[3] && r.color_mask[3] {
            ops.opaque = true;
            ops.color_mask[3] = true;
        }
        // The wide path of the simplest state counts no samples: while an
        // occlusion query counts them, the pipeline's kernels draw instead.
        ops.wide = if fb.samples_passed.is_none() { WideOps::for_ops(&ops) } else { None };
        ops
    }

    /// Whether the draw's fragments may go through the fragment pipeline,
    /// eight at a time: a host with AVX2 and FMA, and no multisample
    /// coverage (which goes one fragment at a time).
    pub fn takes_lanes(&self) -> bool {
        crate::simd::host_has_avx2_fma() && self.alpha.is_none_or(|a| a.coverage.is_none())
    }

    /// Process one fragment at buffer index `i` with depth `z` in [0, 1]; its
    /// colour is computed only if the tests before it need it or it survives.
    // Always inlined, so that it is compiled with the caller's target features
    // (see `draw_triangle_fma`).
    #[inline(always)]
    pub fn shade(&self, fb: &mut Target<'_>, i: usize, z: f32, color: impl FnOnce() -> [f32; 4]) {
        match self.alpha {
            None => {
                if self.tests_pass(fb, i, z) {
                    count_sample(fb);
                    self.write_color(fb, i, color());
                }
            }
            Some(a) => {
                let mut c = color();
                if let Some(coverage) = a.coverage {
                    if !coverage.covers(fb.sample.map_or(0, |s| s.index), c[3]) {
                        return;
                    }
                    if coverage.alpha_to_one {
                        c[3] = 1.0;
                    }
                }
                if a.func.passes(alpha_unorm8(c[3]), a.reference) && self.tests_pass(fb, i, z) {
                    count_sample(fb);
                    self.write_color(fb, i, c);
                }
            }
        }
    }

    /// [`FragmentOps::shade`] of a fragment of a point or a pixel rectangle
    /// at pixel (px, py): colour `color` as the primitive gives it,
    /// textured and fogged by `planes` (constant planes) when there are any.
    #[inline(always)]
    pub fn shade_constant(
        &self,
        fb: &mut Target<'_>,
        i: usize,
        z: f32,
        planes: Option<&crate::raster::shading::FragmentPlanes<'_>>,
        (color, secondary): ([f32; 4], Option<[f32; 4]>),
        (px, py): (i64, i64),
    ) {
        match planes {
            Some(p) => self.shade(fb, i, z, || p.shade_colors::<false>(color, secondary, px, py)),
            None => self.shade(fb, i, z, || {
                let mut c = color;
                if let Some(s) = secondary {
                    for k in 0..3 {
                        c[k] += s[k];
                    }
                }
                c
            }),
        }
    }

    /// The stencil and depth tests for the fragment at `i`, with their
    /// writes: done before the colour is interpolated when no alpha test
    /// needs it, so hidden fragments cost no colour work.
    #[inline(always)]
    pub(crate) fn tests_pass(&self, fb: &mut Target<'_>, i: usize, z: f32) -> bool {
        let Some(s) = self.stencil else {
            return self.depth_passes(fb, i, z);
        };
        let stored = fb.stencil[i];
        if !s.func.passes((s.reference & s.mask) as u32, (stored & s.mask) as u32) {
            fb.stencil[i] = s.update(stored, s.ops[0]);
            return false;
        }
        let depth_ok = self.depth_passes(fb, i, z);
        fb.stencil[i] = s.update(stored, if depth_ok { s.ops[2] } else { s.ops[1] });
        depth_ok
    }

    /// The depth test for the fragment at `i`, writing its depth when it
    /// passes and the mask allows.
    #[inline(always)]
    fn depth_passes(&self, fb: &mut Target<'_>, i: usize, z: f32) -> bool {
        if let Some(d) = self.depth {
            let z24 = unorm24(z);
            if !d.func.passes(z24, fb.depth[i]) {
                return false;
            }
            if d.write {
                fb.depth[i] = z24;
            }
        }
        true
    }

    /// Write a fragment's colour: to 8 bits, blended or combined, through the mask.
    #[inline(always)]
    fn write_color(&self, fb: &mut Target<'_>, i: usize, color: [f32; 4]) {
        let src = [unorm8(color[0]), unorm8(color[1]), unorm8(color[2]), unorm8(color[3])];
        let mut rgba = match self.color_op {
            ColorOp::Replace => src,
            ColorOp::Blend(b) => blend(src, fb.color[i], &b),
            ColorOp::Logic(op) => {
                let dst = fb.color[i];
                crate::simd::unrolled::each(|c| logic(op, src[c], dst[c]))
            }
        };
        if self.opaque {
            rgba[3] = 255;
        }
        if self.color_mask == [true; 4] {
            fb.color[i] = rgba;
        } else {
            let p = &mut fb.color[i];
            for c in 0..4 {
                if self.color_mask[c] {
                    p[c] = rgba[c];
                }
            }
        }
    }
}

/// llvmpipe's polygon offset set-up: any of the three enables turns it on
/// (for filled triangles: llvmpipe does not look at which one), and the units
/// become `units · mrd · 2` with mrd = 1/(2²⁴ − 1), in double, then float
/// (llvmpipe assumes D24 even without a depth buffer).
fn polygon_offset(enabled: [bool; 3], (factor, units): (f32, f32)) -> Option<(f32, f32)> {
    let units = (units as f64 * (1.0 / 16_777_215.0) * 2.0) as f32;
    (enabled.contains(&true) && (units != 0.0 || factor != 0.0)).then_some((units, factor))
}

/// The polygon offset (units in depth-buffer steps, factor) draw's offset
/// stage gives polygons drawn filled (`mode` 0), as lines (1) or as points
/// (2), if `GL_POLYGON_OFFSET_FILL` / `_LINE` / `_POINT` is on.
pub fn draw_stage_offset(state: &State, mode: usize) -> Option<(f32, f32)> {
    let r = &state.raster;
    polygon_offset([r.polygon_offset_enabled[mode], false, false], r.polygon_offset)
}

/// The depth offset draw's offset stage (`do_offset_tri`) gives a triangle's
/// vertices (window positions `(x, y, z)` in draw's order) before it is
/// drawn filled, as lines or as points.
pub fn draw_stage_depth_offset(v: [[f32; 3]; 3], (units, factor): (f32, f32)) -> f32 {
    let [v0, v1, v2] = v;
    let (ex, ey, ez) = (v0[0] - v2[0], v0[1] - v2[1], v0[2] - v2[2]);
    let (fx, fy, fz) = (v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]);
    let inv_det = 1.0 / (ex * fy - ey * fx);
    let a = ey * fz - ez * fy;
    let b = ez * fx - ex * fz;
    let (dzdx, dzdy) = ((a * inv_det).abs(), (b * inv_det).abs());
    units + dzdx.max(dzdy) * factor
}

/// The depth offset of one triangle (window positions `(x, y, z)` in the
/// order the plane set-up uses): `lp_do_offset_tri`.
pub fn triangle_depth_offset(v: [[f32; 3]; 3], (units, factor): (f32, f32)) -> f32 {
    let [p0, p1, p2] = v;
    let (dx01, dy01, dz01) = (p0[0] - p1[0], p0[1] - p1[1], p0[2] - p1[2]);
    let (dx20, dy20, dz20) = (p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]);
    let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
    let dzdx = ((dz20 * dy01 - dy20 * dz01) * ooa).abs();
    let dzdy = ((dx20 * dz01 - dz20 * dx01) * ooa).abs();
    // LLVMRealUGT: unordered or greater picks dzdx.
    let max = if dzdx <= dzdy { dzdy } else { dzdx };
    units + max * factor
}

impl StencilOp {
    /// The stencil value after `action`, through the write mask.
    #[inline(always)]
    pub(crate) fn update(&self, stored: u8, action: StencilAction) -> u8 {
        let new = match action {
            StencilAction::Keep => return stored,
            StencilAction::Zero => 0,
            StencilAction::Replace => self.reference,
            StencilAction::Incr => stored.saturating_add(1),
            StencilAction::Decr => stored.saturating_sub(1),
            StencilAction::Invert => !stored,
            StencilAction::IncrWrap => stored.wrapping_add(1),
            StencilAction::DecrWrap => stored.wrapping_sub(1),
        };
        (stored & !self.write_mask) | (new & self.write_mask)
    }
}

/// A value in [0, 1] to 8 bits as `lp_build_clamped_float_to_unsigned_norm`
/// does for the alpha test: `x · (255/256)` plus 2^15, whose low mantissa
/// byte is the result (so rounding is the add's, half to even) — not the
/// colour write's `x · 255` conversion.
#[inline(always)]
pub fn alpha_unorm8(x: f32) -> u32 {
    let x = if x > 0.0 { x.min(1.0) } else { 0.0 }; // NaN → 0
    ((x * (255.0f32 / 256.0) + 32768.0).to_bits()) & 0xff
}

/// `a · b / 255` in 8 bits as `lp_build_mul_norm` approximates it:
/// `(ab + (ab >> 8) + 128) >> 8` (within one of the exact value).
#[inline(always)]
pub(crate) fn mul8(a: u8, b: u8) -> u8 {
    let ab = a as u32 * b as u32;
    ((ab + (ab >> 8) + 128) >> 8) as u8
}

/// Blending on 8-bit values as llvmpipe's AOS blend does it: each term is a
/// [`mul8`] product, then a saturating add or subtract, or min/max of the
/// terms (whose factors are one).
#[inline(always)]
fn blend(src: [u8; 4], dst: [u8; 4], b: &Blend) -> [u8; 4] {
    let sa = src[3];
    let k = b.constant;
    let factor = |f: BlendFactor, c: usize| -> u8 {
        match f {
            BlendFactor::Zero => 0,
            BlendFactor::One => 255,
            BlendFactor::SrcColor => src[c],
            BlendFactor::OneMinusSrcColor => !src[c],
            BlendFactor::SrcAlpha => sa,
            BlendFactor::OneMinusSrcAlpha => !sa,
            BlendFactor::DstAlpha => dst[3],
            BlendFactor::OneMinusDstAlpha => !dst[3],
            BlendFactor::DstColor => dst[c],
            BlendFactor::OneMinusDstColor => !dst[c],
            // min(As, 1 - Ad) for colour, one for alpha.
            BlendFactor::SrcAlphaSaturate if c == 3 => 255,
            BlendFactor::SrcAlphaSaturate => sa.min(!dst[3]),
            BlendFactor::ConstantColor => k[c],
            BlendFactor::OneMinusConstantColor => !k[c],
            BlendFactor::ConstantAlpha => k[3],
            BlendFactor::OneMinusConstantAlpha => !k[3],
        }
    };
    crate::simd::unrolled::each(|c| {
        let pair = if c == 3 { 1 } else { 0 };
        let s = mul8(src[c], factor(b.factors[2 * pair], c));
        let d = mul8(dst[c], factor(b.factors[2 * pair + 1], c));
        match b.equations[pair] {
            BlendEquation::Add => s.saturating_add(d),
            BlendEquation::Subtract => s.saturating_sub(d),
            BlendEquation::ReverseSubtract => d.saturating_sub(s),
            BlendEquation::Min => s.min(d),
            BlendEquation::Max => s.max(d),
        }
    })
}

/// `glLogicOp` on one 8-bit channel.
#[inline(always)]
pub(crate) fn logic(op: LogicOp, s: u8, d: u8) -> u8 {
    match op {
        LogicOp::Clear => 0,
        LogicOp::And => s & d,
        LogicOp::AndReverse => s & !d,
        LogicOp::Copy => s,
        LogicOp::AndInverted => !s & d,
        LogicOp::Noop => d,
        LogicOp::Xor => s ^ d,
        LogicOp::Or => s | d,
        LogicOp::Nor => !(s | d),
        LogicOp::Equiv => !(s ^ d),
        LogicOp::Invert => !d,
        LogicOp::OrReverse => s | !d,
        LogicOp::CopyInverted => !s,
        LogicOp::OrInverted => !s | d,
        LogicOp::Nand => !(s & d),
        LogicOp::Set => 255,
    }
}

/// One fragment passed every test: counted while an occlusion query is active.
#[inline(always)]
fn count_sample(fb: &Target<'_>) {
    if let Some(counter) = fb.samples_passed {
        counter.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mul8_is_mesas_approximate_division_by_255() {
        // Not always the nearest value (152·229/255 = 136.502 gives 136), as in llvmpipe.
        for a in 0..=255u32 {
            for b in 0..=255u32 {
                let exact = (a * b) as f64 / 255.0;
                assert!((mul8(a as u8, b as u8) as f64 - exact).abs() < 1.0, "{a}·{b}");
            }
            assert_eq!(mul8(a as u8, 255), a as u8); // 1 is exact
        }
        assert_eq!(mul8(152, 229), 136);
    }

    #[test]
    fn alpha_test_precision_is_the_add_of_2_pow_15() {
        assert_eq!(alpha_unorm8(0.0), 0);
        assert_eq!(alpha_unorm8(1.0), 255);
        assert_eq!(alpha_unorm8(0.5), 128); // 127.5 → 128 (even)
        assert_eq!(alpha_unorm8(f32::NAN), 0);
        assert_eq!(alpha_unorm8(-3.0), 0);
    }

    #[test]
    fn stencil_updates_through_the_write_mask() {
        let s = StencilOp {
            func: CompareFunc::Always,
            reference: 0xf0,
            mask: 0xff,
            ops: [StencilAction::Keep; 3],
            write_mask: 0x0f,
        };
        assert_eq!(s.update(0x33, StencilAction::Replace), 0x30);
        assert_eq!(s.update(0xff, StencilAction::Incr), 0xff);
        assert_eq!(s.update(0x00, StencilAction::Decr), 0x00);
        assert_eq!(s.update(0x35, StencilAction::Invert), 0x3a);
    }
}
