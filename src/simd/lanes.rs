//! Lanes for the vertex stage's batch-at-a-time lighting: the lighting is
//! written once over a [`Lane`] and runs on one vertex (`f32`) or, on hosts
//! with AVX2 and FMA, on eight at once (`simd::x8::F8`, structure of arrays,
//! the fragment pipeline's register type).
//!
//! Every eight-lane operation is the scalar `f32` operation applied lane by
//! lane (the same `max`, `min`, fused multiply-add, `sqrt`, `floor`, exponent
//! bits), and a scalar `if` becomes a [`Lane::select`] of two values computed
//! without side effects, so each lane's result is bit for bit the scalar one
//! (gallivm's `exp2`/`log2` in mathfn.rs are written over a `Lane` too).
//! Eight lanes had been `[f32; 8]` arrays left to the compiler: most of their
//! operations stayed four-wide or scalar (the exponent's saturating `as i32`
//! a compare and branch per lane), and lighting was a sixth of an
//! immediate-mode frame.

use super::mathfn;
pub use crate::simd::unrolled::{each, map};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A number the lighting computes with: one vertex's or several at once.
pub trait Lane:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// Per-lane truth.
    type Mask: Copy;
    /// Every lane `v`.
    fn splat(v: f32) -> Self;
    /// `f32::max` per lane.
    fn max(self, o: Self) -> Self;
    /// `f32::min` per lane.
    fn min(self, o: Self) -> Self;
    /// `f32::clamp` per lane.
    fn clamp(self, lo: f32, hi: f32) -> Self;
    /// `f32::abs` per lane.
    fn abs(self) -> Self;
    /// `f32::sqrt` per lane.
    fn sqrt(self) -> Self;
    /// [`mathfn::fmuladd`] per lane.
    fn fmuladd(self, b: Self, c: Self) -> Self;
    /// `f32::floor` per lane.
    fn floor(self) -> Self;
    /// 2^self for integers in [-127, 128] (an exponent field; 128 is infinity).
    fn pow2i(self) -> Self;
    /// The unbiased exponent (as a float) and the mantissa in [1, 2), by
    /// their bits (gallivm's `lp_build_log2_approx` decomposition).
    fn exponent_mantissa(self) -> (Self, Self);
    /// `self.is_nan()` per lane.
    fn is_nan(self) -> Self::Mask;
    /// `a || b` per lane.
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// `self > o` per lane.
    fn gt(self, o: Self) -> Self::Mask;
    /// `self >= o` per lane.
    fn ge(self, o: Self) -> Self::Mask;
    /// `self == o` per lane.
    fn eq(self, o: Self) -> Self::Mask;
    /// `if m { a } else { b }` per lane.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
}

impl Lane for f32 {
    type Mask = bool;
    #[inline(always)]
    fn splat(v: f32) -> Self {
        v
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        f32::max(self, o)
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        f32::min(self, o)
    }
    #[inline(always)]
    fn clamp(self, lo: f32, hi: f32) -> Self {
        f32::clamp(self, lo, hi)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f32::abs(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn fmuladd(self, b: Self, c: Self) -> Self {
        mathfn::fmuladd(self, b, c)
    }
    #[inline(always)]
    fn floor(self) -> Self {
        f32::floor(self)
    }
    #[inline(always)]
    fn pow2i(self) -> Self {
        f32::from_bits((((self as i32) + 127) << 23) as u32)
    }
    #[inline(always)]
    fn exponent_mantissa(self) -> (Self, Self) {
        let bits = self.to_bits();
        let exponent = ((bits & 0x7f80_0000) >> 23) as i32 - 127;
        (exponent as f32, f32::from_bits((bits & 0x007f_ffff) | 1.0f32.to_bits()))
    }
    #[inline(always)]
    fn is_nan(self) -> bool {
        f32::is_nan(self)
    }
    #[inline(always)]
    fn or(a: bool, b: bool) -> bool {
        a || b
    }
    #[inline(always)]
    fn gt(self, o: Self) -> bool {
        self > o
    }
    #[inline(always)]
    fn ge(self, o: Self) -> bool {
        self >= o
    }
    #[inline(always)]
    fn eq(self, o: Self) -> bool {
        self == o
    }
    #[inline(always)]
    fn select(m: bool, a: Self, b: Self) -> Self {
        if m { a } else { b }
    }
}

/// Lanes per batch.
pub const LANES: usize = 8;

/// Constants as lanes.
#[inline(always)]
pub fn splat<L: Lane, const N: usize>(a: [f32; N]) -> [L; N] {
    map(a, L::splat)
}
