//! The colour write of eight fragments: to 8 bits, blended or combined by
//! the logic op with what the buffer holds, through the colour mask, stored.
//! The arithmetic is the one-at-a-time path's (`blend`,
//! `logic` in the fragment module) per channel and lane, each factor and equation decided
//! once per group instead of per fragment.

use super::lanes::{F8, Group, I8, each, unorm};
use super::{Blend, ColorOp, FragmentOps};
use crate::raster::framebuffer::Target;
use crate::state::enums::{BlendEquation, BlendFactor, LogicOp};

impl FragmentOps {
    /// Write the live lanes' colours `c` (RGBA, unclamped floats): to 8
    /// bits, blended or combined, through the colour mask.
    ///
    /// `BLEND` 1: the kernel is compiled for [`ALPHA_BLEND`] (see [`blend_preset`]).
    #[inline(always)]
    pub(crate) fn write_group<const BLEND: u8>(&self, fb: &mut Target<'_>, g: &Group, c: &[F8; 4]) {
        let byte = I8::splat(0xff);
        let mut src = each!(4, |k| unorm(c[k], 255.0));
        let reads_dst = self.color_op != ColorOp::Replace || self.color_mask != [true; 4];
        let old = if reads_dst || g.whole { g.load_rgba(fb.color, g.live) } else { I8::zero() };
        if !reads_dst {
            if self.opaque {
                src[3] = byte;
            }
            // Written as it is: the buffer's bytes are not split (LLVM split
            // them for the mask's sake on every path when this was one).
            g.store_rgba(I8::from_bytes(src), fb.color, old, g.live);
            return;
        }
        let dst = old.bytes();
        let mut out = match self.color_op {
            ColorOp::Replace => src,
            // The preset's factors and equations as constants (they read no constant colour).
            ColorOp::Blend(_) if BLEND == 1 => blend(&src, &dst, &ALPHA_BLEND),
            ColorOp::Blend(b) => blend(&src, &dst, &b),
            ColorOp::Logic(op) => each!(4, |k| logic(op, src[k], dst[k]) & byte),
        };
        if self.opaque {
            out[3] = byte;
        }
        for (k, o) in out.iter_mut().enumerate() {
            if !self.color_mask[k] {
                *o = dst[k];
            }
        }
        g.store_rgba(I8::from_bytes(out), fb.color, old, g.live);
    }
}

/// The blending most programs ask for, which kernels are compiled for:
/// `glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)`, `GL_FUNC_ADD`.
pub(crate) const ALPHA_BLEND: Blend = Blend {
    factors: [
        BlendFactor::SrcAlpha,
        BlendFactor::OneMinusSrcAlpha,
        BlendFactor::SrcAlpha,
        BlendFactor::OneMinusSrcAlpha,
    ],
    equations: [BlendEquation::Add; 2],
    constant: [0; 4],
};

/// A kernel's `BLEND` for `ops`: 1 when it blends as [`ALPHA_BLEND`], else 0.
pub(crate) fn blend_preset(ops: &FragmentOps) -> u8 {
    match ops.color_op {
        ColorOp::Blend(b) => (b.factors == ALPHA_BLEND.factors && b.equations == ALPHA_BLEND.equations) as u8,
        _ => 0,
    }
}

/// `a · b / 255` as `mul8` (`lp_build_mul_norm`): `(ab + (ab >> 8) + 128) >> 8`.
#[inline(always)]
fn mul8(a: I8, b: I8) -> I8 {
    let ab = a.mul_lo(b);
    (ab + ab.shr::<8>() + I8::splat(128)).shr::<8>()
}

/// [`super::blend`] on eight fragments: each term a [`mul8`] product, then
/// the equation's saturating add or subtract, or min/max. The channels are
/// written out rather than looped over: as a loop, LLVM kept it one (four
/// passes a group, each through jump tables), so a kernel compiled for
/// [`ALPHA_BLEND`] still decided its factors per channel.
#[inline(always)]
fn blend(src: &[I8; 4], dst: &[I8; 4], b: &Blend) -> [I8; 4] {
    [
        blend_channel::<0>(src, dst, b),
        blend_channel::<1>(src, dst, b),
        blend_channel::<2>(src, dst, b),
        blend_channel::<3>(src, dst, b),
    ]
}

/// Channel `C` of [`blend`].
#[inline(always)]
fn blend_channel<const C: usize>(src: &[I8; 4], dst: &[I8; 4], b: &Blend) -> I8 {
    let pair = if C == 3 { 1 } else { 0 };
    let s = mul8(src[C], factor(b.factors[2 * pair], C, src, dst, b.constant));
    let d = mul8(dst[C], factor(b.factors[2 * pair + 1], C, src, dst, b.constant));
    match b.equations[pair] {
        BlendEquation::Add => (s + d).min(I8::splat(255)),
        BlendEquation::Subtract => (s - d).max(I8::zero()),
        BlendEquation::ReverseSubtract => (d - s).max(I8::zero()),
        BlendEquation::Min => s.min(d),
        BlendEquation::Max => s.max(d),
    }
}

/// Blend factor `f` for channel `c` of eight fragments (8-bit values).
#[inline(always)]
fn factor(f: BlendFactor, c: usize, src: &[I8; 4], dst: &[I8; 4], k: [u8; 4]) -> I8 {
    let inv = |v: I8| I8::splat(255) - v;
    let (sa, da) = (src[3], dst[3]);
    match f {
        BlendFactor::Zero => I8::zero(),
        BlendFactor::One => I8::splat(255),
        BlendFactor::SrcColor => src[c],
        BlendFactor::OneMinusSrcColor => inv(src[c]),
        BlendFactor::SrcAlpha => sa,
        BlendFactor::OneMinusSrcAlpha => inv(sa),
        BlendFactor::DstAlpha => da,
        BlendFactor::OneMinusDstAlpha => inv(da),
        BlendFactor::DstColor => dst[c],
        BlendFactor::OneMinusDstColor => inv(dst[c]),
        // min(As, 1 - Ad) for colour, one for alpha.
        BlendFactor::SrcAlphaSaturate if c == 3 => I8::splat(255),
        BlendFactor::SrcAlphaSaturate => sa.min(inv(da)),
        BlendFactor::ConstantColor => I8::splat(k[c] as i32),
        BlendFactor::OneMinusConstantColor => I8::splat(!k[c] as i32),
        BlendFactor::ConstantAlpha => I8::splat(k[3] as i32),
        BlendFactor::OneMinusConstantAlpha => I8::splat(!k[3] as i32),
    }
}

/// [`super::logic`] on eight 8-bit values (the caller keeps the low byte).
#[inline(always)]
fn logic(op: LogicOp, s: I8, d: I8) -> I8 {
    match op {
        LogicOp::Clear => I8::zero(),
        LogicOp::And => s & d,
        LogicOp::AndReverse => s.and_not(d),
        LogicOp::Copy => s,
        LogicOp::AndInverted => d.and_not(s),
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
        LogicOp::Set => I8::splat(255),
    }
}
