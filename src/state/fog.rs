//! `glFog`: fog state, and the per-fragment fog of a draw as Mesa's
//! fixed-function fragment shader computes it (`emit_fog_instructions` in
//! `ff_fragment_shader.cpp`, with `STATE_FOG_PARAMS_OPTIMIZED`): the fog
//! coordinate is |z| in eye space, interpolated, and the factor is
//! `c·(−1/(e−s)) + e/(e−s)` (linear), `2^−(c·d/ln 2)` (exp) or
//! `2^−((c·d/√ln 2)²)` (exp2), with llvmpipe's polynomial `exp2`, clamped, and
//! the colour `fog·(1 − f) + colour·f`.

use crate::consts::*;
use crate::simd::mathfn::fmuladd;

/// `GL_FOG_MODE`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FogMode {
    /// `GL_LINEAR`
    Linear,
    /// `GL_EXP`
    Exp,
    /// `GL_EXP2`
    Exp2,
}

impl FogMode {
    /// The mode of a `GLenum`.
    pub fn from_gl(e: u32) -> Option<FogMode> {
        match e {
            GL_LINEAR => Some(FogMode::Linear),
            GL_EXP => Some(FogMode::Exp),
            GL_EXP2 => Some(FogMode::Exp2),
            _ => None,
        }
    }
    /// The `GLenum`.
    pub fn to_gl(self) -> u32 {
        match self {
            FogMode::Linear => GL_LINEAR,
            FogMode::Exp => GL_EXP,
            FogMode::Exp2 => GL_EXP2,
        }
    }
}

/// What `glFog` and `glEnable(GL_FOG)` set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    /// `GL_FOG`
    pub enabled: bool,
    /// `GL_FOG_MODE`
    pub mode: FogMode,
    /// `GL_FOG_DENSITY`
    pub density: f32,
    /// `GL_FOG_START`
    pub start: f32,
    /// `GL_FOG_END`
    pub end: f32,
    /// `GL_FOG_COLOR` (clamped, as Mesa keeps it for the shader).
    pub color: [f32; 4],
    /// `GL_FOG_INDEX` (stored).
    pub index: f32,
    /// `GL_FOG_COORDINATE_SOURCE` is `GL_FOG_COORDINATE`: the fog coordinate is
    /// the vertex's `glFogCoord` (its absolute value, as ffvertex_prog takes
    /// it), not the eye-space depth.
    pub from_coord: bool,
}

impl Default for Fog {
    fn default() -> Self {
        Fog {
            enabled: false,
            mode: FogMode::Exp,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: [0.0; 4],
            index: 0.0,
            from_coord: false,
        }
    }
}

/// The fog of one draw, its parameters folded as Mesa folds them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogStage {
    mode: FogMode,
    /// −1/(end − start) and end/(end − start) (linear), density/ln 2 (exp),
    /// density/√(ln 2) (exp2).
    params: [f32; 4],
    color: [f32; 3],
}

/// llvmpipe's `exp2` (`lp_build_exp2`): 2^⌊x⌋ from the exponent bits times a
/// degree-5 polynomial of the fraction, evaluated even/odd with fused mads.
pub fn exp2_llvmpipe(x: f32) -> f32 {
    // lp_build_exp2_polynomial's coefficients, as Mesa writes them.
    #[allow(clippy::excessive_precision)]
    const C: [f64; 6] = [
        1.0,
        0.693153073200168932794,
        0.240153617044375388211,
        0.0558263180532956664775,
        0.00898934009049466391101,
        0.00187757667519147912699,
    ];
    if x.is_nan() {
        return x;
    }
    let x = x.clamp(-126.99999, 128.0);
    let ip = x.floor();
    let f = x - ip;
    let expipart = f32::from_bits((((ip as i32) + 127) as u32) << 23);
    let c = crate::simd::unrolled::map(C, |v| v as f32);
    let x2 = f * f;
    let even = fmuladd(x2, fmuladd(x2, c[4], c[2]), c[0]);
    let odd = fmuladd(x2, fmuladd(x2, c[5], c[3]), c[1]);
    expipart * fmuladd(odd, f, even)
}

impl FogStage {
    /// The fog of a draw, when fog is on.
    pub fn new(fog: &Fog) -> Option<FogStage> {
        if !fog.enabled {
            return None;
        }
        let val = if fog.end == fog.start { 1.0f32 } else { -1.0f32 / (fog.end - fog.start) };
        let params = [
            val,
            fog.end * -val,
            (fog.density as f64 * std::f64::consts::LOG2_E) as f32,
            (fog.density as f64 * (1.0 / std::f64::consts::LN_2.sqrt())) as f32,
        ];
        Some(FogStage { mode: fog.mode, params, color: [fog.color[0], fog.color[1], fog.color[2]] })
    }

    /// The fogged colour of a fragment with fog coordinate `c`.
    #[inline(always)]
    pub fn apply(&self, c: f32, color: [f32; 4]) -> [f32; 4] {
        let f = self.factor(c);
        let f = if f.is_nan() { f } else { f.clamp(0.0, 1.0) };
        let g = 1.0 - f;
        [self.color[0] * g + color[0] * f, self.color[1] * g + color[1] * f, self.color[2] * g + color[2] * f, color[3]]
    }

    /// The fog factor at fog coordinate `c`, before clamping.
    #[inline(always)]
    fn factor(&self, c: f32) -> f32 {
        match self.mode {
            FogMode::Linear => c * self.params[0] + self.params[1],
            FogMode::Exp => exp2_llvmpipe(-(c * self.params[2])),
            FogMode::Exp2 => {
                let t = c * self.params[3];
                exp2_llvmpipe(-(t * t))
            }
        }
    }

    /// [`FogStage::apply`] on eight fragments (AVX2 hosts only), the mode
    /// decided once: the same operations lane by lane.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub fn apply_lanes(&self, c: crate::simd::x8::F8, color: &mut [crate::simd::x8::F8; 4]) {
        use crate::simd::x8::F8;
        let f = match self.mode {
            FogMode::Linear => c * F8::splat(self.params[0]) + F8::splat(self.params[1]),
            // exp2_llvmpipe one lane at a time.
            FogMode::Exp | FogMode::Exp2 => {
                let c = c.to_array();
                let mut f = [0.0; 8];
                for l in 0..8 {
                    f[l] = self.factor(c[l]);
                }
                F8::from_array(f)
            }
        };
        // f.clamp(0, 1), a NaN kept.
        let f = F8::select(f.is_nan(), f, f.max(F8::splat(0.0)).min(F8::splat(1.0)));
        let g = F8::splat(1.0) - f;
        for (c, fog) in color.iter_mut().zip(self.color) {
            *c = F8::splat(fog) * g + *c * f;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp2_is_close_to_the_true_one() {
        for x in [-10.0f32, -3.3, -1.0, -0.25, 0.0, 0.7, 5.5] {
            let (got, want) = (exp2_llvmpipe(x), x.exp2());
            assert!((got - want).abs() <= want * 2e-6, "{x}: {got} vs {want}");
        }
    }
}
