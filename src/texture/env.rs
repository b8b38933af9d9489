//! The texture environment (`glTexEnv`): how a unit's texel meets the colour
//! coming in. Every mode is carried out as `GL_COMBINE` with the sources,
//! operands and scales Mesa derives for it (`calculate_derived_texenv` in
//! `texstate.c`), in `f32` as the fragment shader Mesa builds for it
//! (`ff_fragment_shader.cpp`) computes.

use crate::consts::*;

use super::BaseFormat;
#[cfg(target_arch = "x86_64")]
use crate::simd::x8::F8;

/// `GL_TEXTURE_ENV_MODE` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnvMode {
    /// `GL_MODULATE`
    Modulate,
    /// `GL_REPLACE`
    Replace,
    /// `GL_DECAL`
    Decal,
    /// `GL_BLEND`
    Blend,
    /// `GL_ADD`
    Add,
    /// `GL_COMBINE`
    Combine,
}

impl EnvMode {
    /// The mode of a `GLenum`.
    pub fn from_gl(e: u32) -> Option<EnvMode> {
        Some(match e {
            GL_MODULATE => EnvMode::Modulate,
            GL_REPLACE => EnvMode::Replace,
            GL_DECAL => EnvMode::Decal,
            GL_BLEND => EnvMode::Blend,
            GL_ADD => EnvMode::Add,
            GL_COMBINE => EnvMode::Combine,
            _ => return None,
        })
    }
    /// The `GLenum`.
    pub fn to_gl(self) -> u32 {
        match self {
            EnvMode::Modulate => GL_MODULATE,
            EnvMode::Replace => GL_REPLACE,
            EnvMode::Decal => GL_DECAL,
            EnvMode::Blend => GL_BLEND,
            EnvMode::Add => GL_ADD,
            EnvMode::Combine => GL_COMBINE,
        }
    }
}

/// `GL_COMBINE_RGB` / `GL_COMBINE_ALPHA` functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CombineFn {
    /// `GL_REPLACE`: a0.
    Replace,
    /// `GL_MODULATE`: a0·a1.
    Modulate,
    /// `GL_ADD`: a0 + a1.
    Add,
    /// `GL_ADD_SIGNED`: a0 + a1 − ½.
    AddSigned,
    /// `GL_INTERPOLATE`: a0·a2 + a1·(1 − a2).
    Interpolate,
    /// `GL_SUBTRACT`: a0 − a1.
    Subtract,
    /// `GL_DOT3_RGB`
    Dot3Rgb,
    /// `GL_DOT3_RGBA`
    Dot3Rgba,
}

impl CombineFn {
    /// The function of a `GLenum`; the dot products only for RGB.
    pub fn from_gl(e: u32, rgb: bool) -> Option<CombineFn> {
        Some(match e {
            GL_REPLACE => CombineFn::Replace,
            GL_MODULATE => CombineFn::Modulate,
            GL_ADD => CombineFn::Add,
            GL_ADD_SIGNED => CombineFn::AddSigned,
            GL_INTERPOLATE => CombineFn::Interpolate,
            GL_SUBTRACT => CombineFn::Subtract,
            GL_DOT3_RGB if rgb => CombineFn::Dot3Rgb,
            GL_DOT3_RGBA if rgb => CombineFn::Dot3Rgba,
            _ => return None,
        })
    }
    /// The `GLenum`.
    pub fn to_gl(self) -> u32 {
        match self {
            CombineFn::Replace => GL_REPLACE,
            CombineFn::Modulate => GL_MODULATE,
            CombineFn::Add => GL_ADD,
            CombineFn::AddSigned => GL_ADD_SIGNED,
            CombineFn::Interpolate => GL_INTERPOLATE,
            CombineFn::Subtract => GL_SUBTRACT,
            CombineFn::Dot3Rgb => GL_DOT3_RGB,
            CombineFn::Dot3Rgba => GL_DOT3_RGBA,
        }
    }
    /// Mesa clamps the result only of functions that can leave [0, 1] (`need_saturate`).
    fn saturates(self) -> bool {
        !matches!(self, CombineFn::Replace | CombineFn::Modulate | CombineFn::Interpolate)
    }
}

/// A combiner argument's source (`GL_SOURCEn_RGB` / `_ALPHA`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// `GL_TEXTURE`: this unit's texel.
    Texture,
    /// `GL_TEXTUREn` (crossbar).
    TextureUnit(u8),
    /// `GL_CONSTANT`: the environment colour.
    Constant,
    /// `GL_PRIMARY_COLOR`: the fragment's colour before texturing.
    PrimaryColor,
    /// `GL_PREVIOUS`: the previous unit's result.
    Previous,
}

impl Source {
    /// The source of a `GLenum`.
    pub fn from_gl(e: u32) -> Option<Source> {
        Some(match e {
            GL_TEXTURE => Source::Texture,
            GL_CONSTANT => Source::Constant,
            GL_PRIMARY_COLOR => Source::PrimaryColor,
            GL_PREVIOUS => Source::Previous,
            e if (GL_TEXTURE0..GL_TEXTURE0 + super::MAX_TEXTURE_UNITS as u32).contains(&e) => {
                Source::TextureUnit((e - GL_TEXTURE0) as u8)
            }
            _ => return None,
        })
    }
    /// The `GLenum`.
    pub fn to_gl(self) -> u32 {
        match self {
            Source::Texture => GL_TEXTURE,
            Source::TextureUnit(i) => GL_TEXTURE0 + i as u32,
            Source::Constant => GL_CONSTANT,
            Source::PrimaryColor => GL_PRIMARY_COLOR,
            Source::Previous => GL_PREVIOUS,
        }
    }
}

/// A combiner argument's operand (`GL_OPERANDn_RGB` / `_ALPHA`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Operand {
    /// `GL_SRC_COLOR`
    Color,
    /// `GL_ONE_MINUS_SRC_COLOR`
    OneMinusColor,
    /// `GL_SRC_ALPHA`
    Alpha,
    /// `GL_ONE_MINUS_SRC_ALPHA`
    OneMinusAlpha,
}

impl Operand {
    /// The operand of a `GLenum` (alpha arguments take only the alpha ones).
    pub fn from_gl(e: u32, rgb: bool) -> Option<Operand> {
        Some(match e {
            GL_SRC_COLOR if rgb => Operand::Color,
            GL_ONE_MINUS_SRC_COLOR if rgb => Operand::OneMinusColor,
            GL_SRC_ALPHA => Operand::Alpha,
            GL_ONE_MINUS_SRC_ALPHA => Operand::OneMinusAlpha,
            _ => return None,
        })
    }
    /// The `GLenum`.
    pub fn to_gl(self) -> u32 {
        match self {
            Operand::Color => GL_SRC_COLOR,
            Operand::OneMinusColor => GL_ONE_MINUS_SRC_COLOR,
            Operand::Alpha => GL_SRC_ALPHA,
            Operand::OneMinusAlpha => GL_ONE_MINUS_SRC_ALPHA,
        }
    }
}

/// One half (RGB or alpha) of a combiner: function, three arguments, scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combiner {
    /// Function.
    pub func: CombineFn,
    /// Sources of arguments 0..2.
    pub sources: [Source; 3],
    /// Operands of arguments 0..2.
    pub operands: [Operand; 3],
    /// `GL_RGB_SCALE` / `GL_ALPHA_SCALE`: 1, 2 or 4.
    pub scale: f32,
}

/// A unit's `glTexEnv` state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexEnv {
    /// `GL_TEXTURE_ENV_MODE`
    pub mode: EnvMode,
    /// `GL_TEXTURE_ENV_COLOR`
    pub color: [f32; 4],
    /// `GL_COMBINE_RGB`, sources, operands, `GL_RGB_SCALE`.
    pub rgb: Combiner,
    /// `GL_COMBINE_ALPHA`, sources, operands, `GL_ALPHA_SCALE`.
    pub alpha: Combiner,
    /// `GL_TEXTURE_LOD_BIAS` of `GL_TEXTURE_FILTER_CONTROL`.
    pub lod_bias: f32,
}

impl Default for TexEnv {
    fn default() -> Self {
        let sources = [Source::Texture, Source::Previous, Source::Constant];
        TexEnv {
            mode: EnvMode::Modulate,
            color: [0.0; 4],
            rgb: Combiner {
                func: CombineFn::Modulate,
                sources,
                operands: [Operand::Color, Operand::Color, Operand::Alpha],
                scale: 1.0,
            },
            alpha: Combiner { func: CombineFn::Modulate, sources, operands: [Operand::Alpha; 3], scale: 1.0 },
            lod_bias: 0.0,
        }
    }
}

impl TexEnv {
    /// The combiners that carry out this environment for a texture of `base`
    /// format (Mesa's `calculate_derived_texenv`).
    pub fn derived(&self, base: BaseFormat) -> (Combiner, Combiner) {
        if self.mode == EnvMode::Combine {
            return (self.rgb, self.alpha);
        }
        use Source::*;
        let mut rgb = Combiner {
            func: CombineFn::Modulate,
            sources: [Texture, Previous, Constant],
            operands: [Operand::Color, Operand::Color, Operand::Alpha],
            scale: 1.0,
        };
        let mut alpha = Combiner { operands: [Operand::Alpha; 3], ..rgb };
        match base {
            BaseFormat::Alpha => rgb.sources[0] = Previous,
            // Red and red-green images are RGB ones to the environment.
            BaseFormat::Luminance | BaseFormat::Rgb | BaseFormat::Red | BaseFormat::Rg | BaseFormat::Depth(_) => {
                alpha.sources[0] = Previous
            }
            BaseFormat::LuminanceAlpha | BaseFormat::Intensity | BaseFormat::Rgba => {}
        }
        let (mut mode_rgb, mut mode_a);
        match self.mode {
            EnvMode::Replace | EnvMode::Modulate => {
                let f = if self.mode == EnvMode::Replace { CombineFn::Replace } else { CombineFn::Modulate };
                mode_rgb = if base == BaseFormat::Alpha { CombineFn::Replace } else { f };
                mode_a = f;
            }
            EnvMode::Decal => {
                mode_rgb = CombineFn::Interpolate;
                mode_a = CombineFn::Replace;
                alpha.sources[0] = Previous;
                match base {
                    BaseFormat::Alpha
                    | BaseFormat::Luminance
                    | BaseFormat::LuminanceAlpha
                    | BaseFormat::Intensity
                    | BaseFormat::Depth(_) => rgb.sources[0] = Previous,
                    BaseFormat::Rgb | BaseFormat::Red | BaseFormat::Rg => mode_rgb = CombineFn::Replace,
                    BaseFormat::Rgba => rgb.sources[2] = Texture,
                }
            }
            EnvMode::Blend => {
                mode_rgb = CombineFn::Interpolate;
                mode_a = CombineFn::Modulate;
                if base == BaseFormat::Alpha {
                    mode_rgb = CombineFn::Replace;
                } else {
                    if base == BaseFormat::Intensity {
                        mode_a = CombineFn::Interpolate;
                        alpha.sources[0] = Constant;
                        alpha.operands[2] = Operand::Alpha;
                    }
                    rgb.sources[2] = Texture;
                    alpha.sources[2] = Texture;
                    rgb.sources[0] = Constant;
                    rgb.operands[2] = Operand::Color;
                }
            }
            EnvMode::Add => {
                mode_rgb = if base == BaseFormat::Alpha { CombineFn::Replace } else { CombineFn::Add };
                mode_a = if base == BaseFormat::Intensity { CombineFn::Add } else { CombineFn::Modulate };
            }
            EnvMode::Combine => unreachable!("returned above"),
        }
        rgb.func = if rgb.sources[0] != Previous { mode_rgb } else { CombineFn::Replace };
        alpha.func = if alpha.sources[0] != Previous { mode_a } else { CombineFn::Replace };
        (rgb, alpha)
    }
}

/// Environments the fragment pipeline has kernels compiled for, with their
/// combiners as constants (so each group's choice of sources, operands and
/// functions folds away when a kernel is compiled): a kernel's `ENV` is an
/// index here plus one (0: any environment, read from the unit). Each is
/// what [`TexEnv::derived`] gives, as a unit test checks.
pub const PRESETS: [(Combiner, Combiner); 4] = {
    use Source::{Constant, Previous, Texture};
    const fn half(func: CombineFn, first: Source, operands: [Operand; 3]) -> Combiner {
        Combiner { func, sources: [first, Previous, Constant], operands, scale: 1.0 }
    }
    const COLOR: [Operand; 3] = [Operand::Color, Operand::Color, Operand::Alpha];
    const ALPHA: [Operand; 3] = [Operand::Alpha; 3];
    [
        // GL_MODULATE of an RGBA texture.
        (half(CombineFn::Modulate, Texture, COLOR), half(CombineFn::Modulate, Texture, ALPHA)),
        // GL_MODULATE of an RGB (luminance, red, red-green) texture: alpha passes.
        (half(CombineFn::Modulate, Texture, COLOR), half(CombineFn::Replace, Previous, ALPHA)),
        // GL_REPLACE of an RGBA texture.
        (half(CombineFn::Replace, Texture, COLOR), half(CombineFn::Replace, Texture, ALPHA)),
        // GL_REPLACE (or GL_DECAL) of an RGB texture.
        (half(CombineFn::Replace, Texture, COLOR), half(CombineFn::Replace, Previous, ALPHA)),
    ]
};

/// The `ENV` of a unit combining with `rgb` and `alpha`: 1 + its index in
/// [`PRESETS`], or 0.
pub fn preset(rgb: &Combiner, alpha: &Combiner) -> u8 {
    PRESETS.iter().position(|(r, a)| r == rgb && a == alpha).map_or(0, |k| k as u8 + 1)
}

/// What a combiner argument reads at one fragment.
pub struct Inputs<'a> {
    /// Each unit's texel (units not sampled read 0).
    pub texels: &'a [[f32; 4]],
    /// This unit.
    pub unit: usize,
    /// The environment colour.
    pub constant: [f32; 4],
    /// The fragment's primary colour.
    pub primary: [f32; 4],
    /// The previous unit's result.
    pub previous: [f32; 4],
}

impl Inputs<'_> {
    #[inline(always)]
    fn source(&self, s: Source) -> [f32; 4] {
        match s {
            Source::Texture => self.texels[self.unit],
            Source::TextureUnit(i) => self.texels.get(i as usize).copied().unwrap_or([0.0; 4]),
            Source::Constant => self.constant,
            Source::PrimaryColor => self.primary,
            Source::Previous => self.previous,
        }
    }
    /// Argument `i` of `c`, as four values (alpha operands smeared).
    #[inline(always)]
    fn arg(&self, c: &Combiner, i: usize) -> [f32; 4] {
        let v = self.source(c.sources[i]);
        match c.operands[i] {
            Operand::Color => v,
            Operand::OneMinusColor => crate::simd::unrolled::map(v, |x| 1.0 - x),
            Operand::Alpha => [v[3]; 4],
            Operand::OneMinusAlpha => [1.0 - v[3]; 4],
        }
    }
}

/// `emit_combine`: the function on four lanes (the caller takes RGB or A).
#[inline(always)]
fn combine(c: &Combiner, inp: &Inputs) -> [f32; 4] {
    let a0 = inp.arg(c, 0);
    #[inline(always)]
    fn lanes(f: impl Fn(usize) -> f32) -> [f32; 4] {
        crate::simd::unrolled::each(f)
    }
    match c.func {
        CombineFn::Replace => a0,
        CombineFn::Modulate => {
            let a1 = inp.arg(c, 1);
            lanes(|k| a0[k] * a1[k])
        }
        CombineFn::Add => {
            let a1 = inp.arg(c, 1);
            lanes(|k| a0[k] + a1[k])
        }
        CombineFn::AddSigned => {
            let a1 = inp.arg(c, 1);
            lanes(|k| (a0[k] + a1[k]) + -0.5)
        }
        CombineFn::Interpolate => {
            let (a1, a2) = (inp.arg(c, 1), inp.arg(c, 2));
            lanes(|k| a0[k] * a2[k] + a1[k] * (1.0 - a2[k]))
        }
        CombineFn::Subtract => {
            let a1 = inp.arg(c, 1);
            lanes(|k| a0[k] - a1[k])
        }
        CombineFn::Dot3Rgb | CombineFn::Dot3Rgba => {
            let a1 = inp.arg(c, 1);
            let e = |v: f32| v * 2.0 + -1.0;
            let d = e(a0[0]) * e(a1[0]) + e(a0[1]) * e(a1[1]) + e(a0[2]) * e(a1[2]);
            [d; 4]
        }
    }
}

#[inline(always)]
fn saturate(v: f32) -> f32 {
    v.clamp(0.0, 1.0)
}

/// One unit's result (`emit_texenv`): RGB from the RGB combiner, alpha from
/// the alpha one (or the dot product for `GL_DOT3_RGBA`), scaled and clamped
/// as Mesa's shader does.
#[inline(always)]
pub fn apply(rgb: &Combiner, alpha: &Combiner, inp: &Inputs) -> [f32; 4] {
    let dot3_rgba = rgb.func == CombineFn::Dot3Rgba;
    let (rgb_scale, a_scale) = match rgb.func {
        CombineFn::Dot3Rgb => (1.0, alpha.scale),
        CombineFn::Dot3Rgba => (1.0, 1.0),
        _ => (rgb.scale, alpha.scale),
    };
    let c = combine(rgb, inp);
    let a = if dot3_rgba { c[3] } else { combine(alpha, inp)[3] };
    let mut out = [c[0], c[1], c[2], a];
    if rgb_scale == 1.0 && rgb.func.saturates() {
        out[..3].iter_mut().for_each(|v| *v = saturate(*v));
    }
    if a_scale == 1.0 && (if dot3_rgba { rgb.func } else { alpha.func }).saturates() {
        out[3] = saturate(out[3]);
    }
    if rgb_scale != 1.0 || a_scale != 1.0 {
        for (k, v) in out.iter_mut().enumerate() {
            *v = saturate(*v * if k < 3 { rgb_scale } else { a_scale });
        }
    }
    out
}

/// [`Inputs`] of eight fragments, channel-major (AVX2 hosts only).
#[cfg(target_arch = "x86_64")]
pub struct InputLanes<'a> {
    /// Each unit's texels (units not sampled read 0).
    pub texels: &'a [[F8; 4]],
    /// This unit.
    pub unit: usize,
    /// The environment colour.
    pub constant: [f32; 4],
    /// The fragments' primary colour.
    pub primary: [F8; 4],
    /// The previous unit's result.
    pub previous: [F8; 4],
}

#[cfg(target_arch = "x86_64")]
impl InputLanes<'_> {
    #[inline(always)]
    fn source(&self, s: Source) -> [F8; 4] {
        match s {
            Source::Texture => self.texels[self.unit],
            Source::TextureUnit(i) => self.texels.get(i as usize).copied().unwrap_or([F8::splat(0.0); 4]),
            Source::Constant => {
                let k = self.constant;
                [F8::splat(k[0]), F8::splat(k[1]), F8::splat(k[2]), F8::splat(k[3])]
            }
            Source::PrimaryColor => self.primary,
            Source::Previous => self.previous,
        }
    }
    /// Argument `i` of `c` (alpha operands smeared), as [`Inputs::arg`].
    #[inline(always)]
    fn arg(&self, c: &Combiner, i: usize) -> [F8; 4] {
        let v = self.source(c.sources[i]);
        let one = F8::splat(1.0);
        match c.operands[i] {
            Operand::Color => v,
            Operand::OneMinusColor => [one - v[0], one - v[1], one - v[2], one - v[3]],
            Operand::Alpha => [v[3]; 4],
            Operand::OneMinusAlpha => [one - v[3]; 4],
        }
    }
}

/// [`combine`] on eight fragments: the same operations lane by lane.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn combine_lanes(c: &Combiner, inp: &InputLanes) -> [F8; 4] {
    let a0 = inp.arg(c, 0);
    let mut out = a0;
    match c.func {
        CombineFn::Replace => {}
        CombineFn::Modulate => {
            let a1 = inp.arg(c, 1);
            for k in 0..4 {
                out[k] = a0[k] * a1[k];
            }
        }
        CombineFn::Add => {
            let a1 = inp.arg(c, 1);
            for k in 0..4 {
                out[k] = a0[k] + a1[k];
            }
        }
        CombineFn::AddSigned => {
            let a1 = inp.arg(c, 1);
            for k in 0..4 {
                out[k] = (a0[k] + a1[k]) + F8::splat(-0.5);
            }
        }
        CombineFn::Interpolate => {
            let (a1, a2) = (inp.arg(c, 1), inp.arg(c, 2));
            for k in 0..4 {
                out[k] = a0[k] * a2[k] + a1[k] * (F8::splat(1.0) - a2[k]);
            }
        }
        CombineFn::Subtract => {
            let a1 = inp.arg(c, 1);
            for k in 0..4 {
                out[k] = a0[k] - a1[k];
            }
        }
        CombineFn::Dot3Rgb | CombineFn::Dot3Rgba => {
            let a1 = inp.arg(c, 1);
            #[inline(always)]
            fn e(v: F8) -> F8 {
                v * F8::splat(2.0) + F8::splat(-1.0)
            }
            let d = e(a0[0]) * e(a1[0]) + e(a0[1]) * e(a1[1]) + e(a0[2]) * e(a1[2]);
            out = [d; 4];
        }
    }
    out
}

/// [`apply`] on eight fragments (AVX2 hosts only).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub fn apply_lanes(rgb: &Combiner, alpha: &Combiner, inp: &InputLanes) -> [F8; 4] {
    // `f32::clamp(v, 0, 1)`: a NaN stays NaN. (A function: closures here
    // were outlined, without AVX2.)
    #[inline(always)]
    fn saturate(v: F8) -> F8 {
        F8::select(v.is_nan(), v, v.max(F8::splat(0.0)).min(F8::splat(1.0)))
    }
    let dot3_rgba = rgb.func == CombineFn::Dot3Rgba;
    let (rgb_scale, a_scale) = match rgb.func {
        CombineFn::Dot3Rgb => (1.0, alpha.scale),
        CombineFn::Dot3Rgba => (1.0, 1.0),
        _ => (rgb.scale, alpha.scale),
    };
    let c = combine_lanes(rgb, inp);
    let a = if dot3_rgba { c[3] } else { combine_lanes(alpha, inp)[3] };
    let mut out = [c[0], c[1], c[2], a];
    if rgb_scale == 1.0 && rgb.func.saturates() {
        for v in &mut out[..3] {
            *v = saturate(*v);
        }
    }
    if a_scale == 1.0 && (if dot3_rgba { rgb.func } else { alpha.func }).saturates() {
        out[3] = saturate(out[3]);
    }
    if rgb_scale != 1.0 || a_scale != 1.0 {
        for (k, v) in out.iter_mut().enumerate() {
            *v = saturate(*v * F8::splat(if k < 3 { rgb_scale } else { a_scale }));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_the_derived_combiners_of_their_environments() {
        let derived = |mode, base| {
            let (rgb, alpha) = TexEnv { mode, ..TexEnv::default() }.derived(base);
            preset(&rgb, &alpha)
        };
        assert_eq!(derived(EnvMode::Modulate, BaseFormat::Rgba), 1);
        assert_eq!(derived(EnvMode::Modulate, BaseFormat::Rgb), 2);
        assert_eq!(derived(EnvMode::Modulate, BaseFormat::Luminance), 2);
        assert_eq!(derived(EnvMode::Replace, BaseFormat::Rgba), 3);
        assert_eq!(derived(EnvMode::Replace, BaseFormat::Rgb), 4);
        assert_eq!(derived(EnvMode::Decal, BaseFormat::Rgb), 4);
        // Those with other combiners have none.
        assert_eq!(derived(EnvMode::Decal, BaseFormat::Rgba), 0);
        assert_eq!(derived(EnvMode::Blend, BaseFormat::Rgba), 0);
        assert_eq!(derived(EnvMode::Modulate, BaseFormat::Alpha), 0);
    }

    #[test]
    fn modulate_of_an_rgb_texture_keeps_the_fragment_alpha() {
        let env = TexEnv::default();
        let (rgb, alpha) = env.derived(BaseFormat::Rgb);
        let texels = [[0.5, 0.25, 1.0, 1.0]];
        let inp =
            Inputs { texels: &texels, unit: 0, constant: [0.0; 4], primary: [1.0; 4], previous: [0.8, 0.8, 0.4, 0.3] };
        assert_eq!(apply(&rgb, &alpha, &inp), [0.4, 0.2, 0.4, 0.3]);
    }

    #[test]
    fn decal_of_rgba_blends_by_the_texel_alpha() {
        let env = TexEnv { mode: EnvMode::Decal, ..TexEnv::default() };
        let (rgb, alpha) = env.derived(BaseFormat::Rgba);
        let texels = [[1.0, 0.0, 0.0, 0.25]];
        let inp =
            Inputs { texels: &texels, unit: 0, constant: [0.0; 4], primary: [1.0; 4], previous: [0.0, 0.0, 1.0, 0.5] };
        assert_eq!(apply(&rgb, &alpha, &inp), [0.25, 0.0, 0.75, 0.5]);
    }
}
