//! Transcendental functions as llvmpipe's JIT computes them (gallivm
//! `lp_bld_arit.c`): `pow` is `exp2(log2(x) * y)` through two minimax
//! polynomials, `rsqrt` is `1 / sqrt`, and `lp_build_mad` is `llvm.fmuladd`,
//! which LLVM fuses on a host with FMA. Specular highlights and spot falloff go
//! through these, so gerel evaluates them the same way to get the same pixels.

use super::lanes::Lane;
use std::sync::OnceLock;

/// Whether this CPU fuses `llvm.fmuladd` (llvmpipe JITs for the host CPU).
pub fn host_has_fma() -> bool {
    static FMA: OnceLock<bool> = OnceLock::new();
    *FMA.get_or_init(|| {
        #[cfg(target_arch = "x86_64")]
        {
            std::arch::is_x86_feature_detected!("fma")
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            true
        }
    })
}

/// `a * b + c` as `llvm.fmuladd`: fused where the host has FMA.
#[inline(always)]
pub fn fmuladd(a: f32, b: f32, c: f32) -> f32 {
    if host_has_fma() { a.mul_add(b, c) } else { a * b + c }
}

/// gallivm `lp_build_polynomial`: even and odd Horner chains in `x²`.
#[inline(always)]
fn polynomial<L: Lane>(x: L, coeffs: &[f64]) -> L {
    let x2 = x * x;
    let (mut even, mut odd): (Option<L>, Option<L>) = (None, None);
    for (i, &c) in coeffs.iter().enumerate().rev() {
        let c = L::splat(c as f32);
        let chain = if i % 2 == 0 { &mut even } else { &mut odd };
        *chain = Some(match *chain {
            Some(acc) => x2.fmuladd(acc, c),
            None => c,
        });
    }
    match (odd, even) {
        (Some(o), Some(e)) => o.fmuladd(x, e),
        (None, Some(e)) => e,
        _ => L::splat(0.0),
    }
}

/// Mesa's coefficients, as `double`s; the JIT converts them to `float`. They are
/// quoted digit for digit from `lp_bld_arit.c` so they can be checked against it.
#[allow(clippy::excessive_precision)]
const EXP2_POLY: [f64; 6] = [
    1.0,
    0.693_153_073_200_168_932_794,
    0.240_153_617_044_375_388_211,
    0.055_826_318_053_295_666_477_5,
    0.008_989_340_090_494_663_911_01,
    0.001_877_576_675_191_479_126_99,
];

#[allow(clippy::excessive_precision)]
const LOG2_POLY: [f64; 5] = [
    2.885_390_093_433_091_783_25,
    0.961_791_550_404_184_197_881,
    0.577_440_339_438_736_392_009,
    0.403_343_858_251_329_912_514,
    0.406_718_052_498_846_252_698,
];

/// gallivm `lp_build_exp2`.
#[inline(always)]
pub fn exp2<L: Lane>(x: L) -> L {
    let clamped = x.clamp(-126.99999, 128.0);
    let ipart = clamped.floor();
    let fpart = clamped - ipart;
    // 2^ipart from its exponent bits.
    let expipart = ipart.pow2i();
    L::select(x.is_nan(), x, expipart * polynomial(fpart, &EXP2_POLY))
}

/// gallivm `lp_build_log2_safe`.
#[inline(always)]
pub fn log2<L: Lane>(x: L) -> L {
    let zero = L::splat(0.0);
    let (exponent, mant) = x.exponent_mantissa();
    let one = L::splat(1.0);
    let y = (mant - one) / (mant + one);
    let z = y * y;
    let res = y.fmuladd(polynomial(z, &LOG2_POLY), exponent);
    let res = L::select(x.ge(L::splat(f32::INFINITY)), L::splat(f32::INFINITY), res);
    let res = L::select(x.eq(zero), L::splat(f32::NEG_INFINITY), res);
    L::select(L::or(zero.gt(x), x.is_nan()), L::splat(f32::NAN), res)
}

/// gallivm `lp_build_pow`: `0` when `x == 0`, else `exp2(log2(x) * y)`.
#[inline(always)]
pub fn pow<L: Lane>(x: L, y: L) -> L {
    let zero = L::splat(0.0);
    L::select(x.eq(zero), zero, exp2(log2(x) * y))
}

/// `RSQ` of an ARB program as llvmpipe runs it: `1 / sqrt(|x|)`.
#[inline(always)]
pub fn rsq<L: Lane>(x: L) -> L {
    L::splat(1.0) / x.abs().sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pow_is_close_to_exact() {
        for &(x, y) in &[(0.5f32, 50.0f32), (0.9, 125.0), (0.99, 128.0), (0.3, 2.0), (1.0, 10.0), (0.7, 0.0)] {
            let exact = (x as f64).powf(y as f64);
            let got = pow(x, y) as f64;
            assert!((got - exact).abs() <= 1e-5 + exact * 2e-5, "pow({x},{y}) = {got}, exact {exact}");
        }
    }

    #[test]
    fn pow_edge_cases() {
        assert_eq!(pow(0.0, 5.0), 0.0);
        assert_eq!(pow(0.0, 0.0), 0.0);
        assert_eq!(pow(0.25, 0.0), 1.0);
        assert_eq!(exp2(200.0), exp2(128.0));
        assert!(exp2(-500.0) < 1e-37);
    }

    /// `exp2`, `pow` and `pow2i` on eight lanes of AVX2, lane by lane.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn in_lanes(x: [f32; 8], y: [f32; 8]) -> [[u32; 8]; 3] {
        use crate::simd::x8::F8;
        let (x, y) = (F8::from_array(x), F8::from_array(y));
        [exp2(x), pow(x.abs(), y), y.pow2i()].map(|v| v.to_array().map(f32::to_bits))
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    fn eight_lanes_give_the_scalar_bits() {
        if !crate::simd::host_has_avx2_fma() {
            return;
        }
        // Inputs across exp2's and pow's range (NaN, infinities, zeros, the
        // clamp's ends), paired in turn with the exponents: every exponent
        // `exp2` asks `pow2i` for, each once.
        let xs = [f32::NAN, f32::INFINITY, -f32::INFINITY, 0.0, -0.0, 1.0, 0.5, 127.9, 128.0, -126.99, -127.5, -300.0];
        let exponents: Vec<f32> = (-127..=128).map(|e| e as f32).collect();
        for (k, group) in exponents.chunks(8).enumerate() {
            let x: [f32; 8] = std::array::from_fn(|i| xs[(k + i) % xs.len()]);
            let y: [f32; 8] = std::array::from_fn(|i| group[i % group.len()]);
            // SAFETY: the host has AVX2 and FMA (checked above).
            let [e, p, p2] = unsafe { in_lanes(x, y) };
            for i in 0..8 {
                assert_eq!(e[i], exp2(x[i]).to_bits(), "exp2({})", x[i]);
                assert_eq!(p[i], pow(x[i].abs(), y[i]).to_bits(), "pow({}, {})", x[i].abs(), y[i]);
                assert_eq!(p2[i], y[i].pow2i().to_bits(), "pow2i({})", y[i]);
            }
        }
    }

    #[test]
    fn log2_of_powers_of_two_is_exact() {
        for e in -20..20 {
            assert_eq!(log2(2f32.powi(e)), e as f32);
        }
    }
}
