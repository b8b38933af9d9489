//! Lanes for the vertex stage's batch-at-a-time lighting: the lighting is
//! written once over a [`Lane`] and runs on one vertex (`f32`) or on eight
//! at once ([`F32x8`], structure of arrays).
//!
//! Every `F32x8` operation is the scalar `f32` operation applied lane by lane
//! (the same `max`, `min`, fused multiply-add, `sqrt`, `floor`, exponent bits),
//! and a scalar `if` becomes a [`Lane::select`] of two values computed without
//! side effects, so each lane's result is bit for bit the scalar one (gallivm's
//! `exp2`/`log2` in mathfn.rs are written over a `Lane` too). Compiled inside
//! an AVX2 function, the lane loops become vector instructions.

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

/// Whether the host runs the lanes as vectors (AVX2 and FMA).
pub fn host_has_avx2_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Lanes per batch.
pub const LANES: usize = 8;

/// Eight vertices' values of one quantity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct F32x8(pub [f32; LANES]);

/// Constants as lanes.
#[inline(always)]
pub fn splat<L: Lane, const N: usize>(a: [f32; N]) -> [L; N] {
    map(a, L::splat)
}

impl F32x8 {
    #[inline(always)]
    fn map(self, f: impl Fn(f32) -> f32) -> Self {
        F32x8(map(self.0, f))
    }
    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f32, f32) -> f32) -> Self {
        F32x8(each(|i| f(self.0[i], o.0[i])))
    }
    #[inline(always)]
    fn test(self, o: Self, f: impl Fn(f32, f32) -> bool) -> [bool; LANES] {
        each(|i| f(self.0[i], o.0[i]))
    }
}

macro_rules! lanewise_op {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for F32x8 {
            type Output = F32x8;
            #[inline(always)]
            fn $method(self, o: F32x8) -> F32x8 {
                self.zip(o, |a, b| a $op b)
            }
        }
    };
}
lanewise_op!(Add, add, +);
lanewise_op!(Sub, sub, -);
lanewise_op!(Mul, mul, *);
lanewise_op!(Div, div, /);

impl Neg for F32x8 {
    type Output = F32x8;
    #[inline(always)]
    fn neg(self) -> F32x8 {
        self.map(|a| -a)
    }
}

impl Lane for F32x8 {
    type Mask = [bool; LANES];
    #[inline(always)]
    fn splat(v: f32) -> Self {
        F32x8([v; LANES])
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        self.zip(o, f32::max)
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        self.zip(o, f32::min)
    }
    #[inline(always)]
    fn clamp(self, lo: f32, hi: f32) -> Self {
        self.map(|a| a.clamp(lo, hi))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map(f32::abs)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f32::sqrt)
    }
    #[inline(always)]
    fn fmuladd(self, b: Self, c: Self) -> Self {
        // The host is asked once for the eight lanes, so each loop vectorizes.
        if mathfn::host_has_fma() {
            F32x8(each(|i| self.0[i].mul_add(b.0[i], c.0[i])))
        } else {
            F32x8(each(|i| self.0[i] * b.0[i] + c.0[i]))
        }
    }
    #[inline(always)]
    fn floor(self) -> Self {
        self.map(f32::floor)
    }
    #[inline(always)]
    fn pow2i(self) -> Self {
        self.map(<f32 as Lane>::pow2i)
    }
    #[inline(always)]
    fn exponent_mantissa(self) -> (Self, Self) {
        let parts: [(f32, f32); LANES] = each(|i| self.0[i].exponent_mantissa());
        (F32x8(each(|i| parts[i].0)), F32x8(each(|i| parts[i].1)))
    }
    #[inline(always)]
    fn is_nan(self) -> Self::Mask {
        each(|i| self.0[i].is_nan())
    }
    #[inline(always)]
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask {
        each(|i| a[i] || b[i])
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Self::Mask {
        self.test(o, |a, b| a > b)
    }
    #[inline(always)]
    fn ge(self, o: Self) -> Self::Mask {
        self.test(o, |a, b| a >= b)
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self::Mask {
        self.test(o, |a, b| a == b)
    }
    #[inline(always)]
    fn select(m: Self::Mask, a: Self, b: Self) -> Self {
        F32x8(each(|i| if m[i] { a.0[i] } else { b.0[i] }))
    }
}
