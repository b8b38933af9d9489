//! Sampling a texture at one fragment, with llvmpipe's arithmetic.
//!
//! For 8-bit textures whose wrap modes are `GL_REPEAT` or `GL_CLAMP_TO_EDGE`
//! llvmpipe filters in fixed point (`lp_bld_sample_aos.c`): coordinates are
//! scaled by 256·size and rounded, the low 8 bits are the weight, and each lerp
//! is `a + ((w·(b − a) + 128) >> 8)` (`pmulhrsw`); the texel becomes `f32` as
//! `x · f32(1/255)`. The other wrap modes go through its float path
//! (`lp_bld_sample_soa.c`), followed here in `f32`. The level of detail comes
//! from the 2×2 quad's derivatives (`lp_build_rho`, `lp_build_lod_selector`).

use super::{Image, MipFilter, SamplerParams, Target, TextureObject, Wrap};
use crate::simd::mathfn::fmuladd;
use crate::simd::unrolled::{each, map};
#[cfg(target_arch = "x86_64")]
use crate::simd::x8::{Bytes16, F8, I8};
use std::sync::Arc;

/// A complete texture as one draw samples it.
#[derive(Clone, Debug)]
pub struct Sampler {
    /// The object (shared with the namespace; a later change copies it).
    pub texture: Arc<TextureObject>,
    /// Its target.
    pub target: Target,
    /// Levels sampled: base first.
    pub first_level: usize,
    /// Last level sampled.
    pub last_level: usize,
    /// Unit LOD bias plus the object's.
    pub lod_bias: f32,
    /// Coordinates count texels, not [0, 1] (rectangle textures).
    unnormalized: bool,
    /// `GL_TEXTURE_SWIZZLE_*`, when not the identity.
    swizzle: Option<[super::Swizzle; 4]>,
    /// The wrap modes sampled with: the object's, but `CLAMP_TO_EDGE` in s
    /// and t for a cube map whatever its own, as llvmpipe samples every cube
    /// map (`lp_build_sample_soa_code`: set for seamless filtering, "even for
    /// non-seamless"), on its 8-bit path too; softpipe honours `GL_REPEAT`.
    wrap: [Wrap; 3],
    /// The fixed-point path applies (simple wrap modes).
    fixed_point: bool,
    /// How the fragment pipeline samples it eight fragments at a time,
    /// decided here once rather than per group.
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
    lanes: LanePath,
}

/// Which of the eight-wide samplers takes a texture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LanePath {
    /// 8-bit texels, every target ([`Sampler::sample_lanes`]).
    Fixed,
    /// A shadow map: a 2D depth image at one level and filter,
    /// `CLAMP_TO_EDGE` ([`Sampler::sample_depth_lanes`]).
    Depth,
    /// Neither (swizzles, the float path's other cases): one lane at a time.
    OneAtATime,
}

/// What the quad's derivatives decide for one fragment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lod {
    /// Minification (`lod > 0`): the minification filter applies.
    pub minify: bool,
    /// Integer level offset from the base level.
    pub level: i32,
    /// Blend weight towards the next level (linear mip filter).
    pub fraction: f32,
}

/// `f32(1/255)`, the factor llvmpipe turns an 8-bit texel into a float with.
const INV_255: f32 = (1.0f64 / 255.0) as f32;

impl Sampler {
    /// The sampler of a complete texture.
    pub fn new(
        texture: Arc<TextureObject>,
        target: Target,
        levels: std::ops::RangeInclusive<usize>,
        unit_bias: f32,
    ) -> Self {
        let p = &texture.params;
        let wrap = match target {
            Target::CubeMap => [Wrap::ClampToEdge, Wrap::ClampToEdge, p.wrap[2]],
            _ => p.wrap,
        };
        let simple = |w: Wrap| matches!(w, Wrap::Repeat | Wrap::ClampToEdge);
        // Depth formats do not fit 8-bit unorm: always llvmpipe's float path.
        let depth = texture.level(*levels.start()).is_some_and(|i| matches!(i.base, super::BaseFormat::Depth(_)));
        let dims = target.dims();
        let fixed_point = !depth && (0..dims).all(|k| simple(wrap[k]));
        let swizzled = p.swizzle != super::Swizzle::IDENTITY;
        let mut sampler = Sampler {
            lod_bias: unit_bias + p.lod_bias,
            first_level: *levels.start(),
            last_level: *levels.end(),
            target,
            fixed_point,
            unnormalized: target == Target::Rectangle,
            swizzle: swizzled.then_some(p.swizzle),
            wrap,
            lanes: LanePath::OneAtATime,
            texture,
        };
        sampler.lanes = sampler.choose_lane_path(depth);
        sampler
    }

    /// [`LanePath`] of this sampler (`depth`: its images hold depth).
    fn choose_lane_path(&self, depth: bool) -> LanePath {
        let edge = self.wrap[..2] == [Wrap::ClampToEdge, Wrap::ClampToEdge];
        if self.swizzle.is_some() {
            LanePath::OneAtATime
        } else if self.fixed_point {
            LanePath::Fixed
        } else if depth && edge && self.target == Target::Texture2D && !self.needs_lod() {
            LanePath::Depth
        } else {
            LanePath::OneAtATime
        }
    }

    #[inline(always)]
    fn params(&self) -> &SamplerParams {
        &self.texture.params
    }

    /// Whether a fragment's sample depends on the level of detail (a mipmap
    /// filter, or different minification and magnification filters).
    #[inline(always)]
    pub fn needs_lod(&self) -> bool {
        let p = self.params();
        p.min_filter.mip() != MipFilter::None || p.min_filter.image_linear() != p.mag_filter.image_linear()
    }

    /// Whether the base level is filtered linearly when no level of detail
    /// is needed (the minification filter, which then equals magnification's).
    pub fn base_filter_linear(&self) -> bool {
        self.params().min_filter.image_linear()
    }

    #[inline(always)]
    fn image(&self, level: usize) -> &Image {
        self.face_image(0, level)
    }

    #[inline(always)]
    fn face_image(&self, face: usize, level: usize) -> &Image {
        // Complete textures have every level in first..=last (of every face).
        let level = level.clamp(self.first_level, self.last_level);
        self.texture.level(super::TextureObject::slot(face, level)).expect("complete texture")
    }

    /// A cube map's face and face coordinates for direction (s, t, r), as
    /// `lp_build_cube_lookup` finds them.
    #[inline(always)]
    pub fn cube_lookup(s: f32, t: f32, r: f32) -> (usize, f32, f32) {
        let face = CubeFace::of([s, t, r]);
        let (ma, sc, tc) = face.project([s, t, r]);
        let abs_ma = ma.abs();
        let ima = if abs_ma > 0.0 { 0.5 / abs_ma } else { 0.0 };
        (face.index(ma), sc * ima + 0.5, tc * ima + 0.5)
    }

    /// The derivatives of a cube map's face coordinates from those of the
    /// direction `d` (in x, then y) at direction `c`, as
    /// `lp_build_cube_lookup` derives them: on `c`'s face, `ds = ½·(dsc −
    /// sc·dma/ma)/ma` (and the same for t), unfused, with the signed 1/ma.
    #[inline(always)]
    pub fn cube_derivatives(c: [f32; 3], d: [[f32; 3]; 2]) -> [[f32; 3]; 2] {
        let face = CubeFace::of(c);
        let (ma, sc, tc) = face.project(c);
        let ima = 1.0 / ma;
        let ima_half = 0.5 * ima;
        map(d, |dv| {
            let (dma, dsc, dtc) = face.project(dv);
            let dma_over_ma = dma * ima;
            [(dsc - dma_over_ma * sc) * ima_half, (dtc - dma_over_ma * tc) * ima_half, 0.0]
        })
    }

    /// The level of detail from the quad's derivatives of (s, t, r),
    /// normalized: `d[0]` = (ds/dx, dt/dx, dr/dx), `d[1]` the same in y
    /// (r counts for 3D textures only). llvmpipe by default (no
    /// `GALLIVM_PERF=rho_approx,brilinear`) takes for 2D and 3D textures the
    /// exact ρ² = max(|∂/∂x|², |∂/∂y|²) of the scaled derivatives and no
    /// brilinear shortcut; 1D textures take max(|ds/dx|, |ds/dy|)·width.
    #[inline(always)]
    pub fn lod(&self, d: [[f32; 3]; 2]) -> Lod {
        let p = self.params();
        let img = self.image(self.first_level);
        // Texel coordinates' derivatives are already in texels.
        let (w, h, depth) =
            if self.unnormalized { (1.0, 1.0, 1.0) } else { (img.width as f32, img.height as f32, img.slices as f32) };
        let squared = self.target != Target::Texture1D;
        // No check for an infinite or NaN rho: with implicit derivatives
        // llvmpipe has none (a quad reaching past the horizon picks the last level).
        let rho = if self.target == Target::Texture3D {
            let [x, y] = map(d, |e| {
                let (s, t, r) = (e[0] * w, e[1] * h, e[2] * depth);
                s * s + t * t + r * r
            });
            if x > y { x } else { y }
        } else if squared {
            let (sx, sy, tx, ty) = (d[0][0] * w, d[1][0] * w, d[0][1] * h, d[1][1] * h);
            let x = sx * sx + tx * tx;
            let y = sy * sy + ty * ty;
            if x > y { x } else { y }
        } else {
            let (a, b) = (d[0][0].abs(), d[1][0].abs());
            (if a > b { a } else { b }) * w
        };
        let mip = p.min_filter.mip();
        let bias = self.lod_bias;
        // st/mesa hands gallium max(MIN_LOD, 0) and MAX_LOD; llvmpipe applies
        // them only when they can matter (lp_sampler_static_sampler_state).
        let (min_lod, max_lod) = (p.lod_range[0].max(0.0), p.lod_range[1]);
        let apply_min = min_lod > 0.0;
        let apply_max = max_lod < 15.0;
        if min_lod != max_lod && bias == 0.0 && !apply_min && !apply_max && mip != MipFilter::Linear {
            // lp_build_lod_selector's shortcut without post-log2 adjustments.
            let level = if squared { (exponent(rho) + 1) >> 1 } else { exponent(rho * std::f32::consts::SQRT_2) };
            return Lod { minify: rho > 1.0, level, fraction: 0.0 };
        }
        let lod = if min_lod == max_lod {
            min_lod
        } else {
            let r2 = if squared { rho } else { rho * rho };
            let mut l = fast_log2(r2) * 0.5;
            if bias != 0.0 {
                l += bias;
            }
            if apply_max {
                l = l.min(max_lod);
            }
            if apply_min {
                l = l.max(min_lod);
            }
            l
        };
        let minify = lod > 0.0;
        match mip {
            MipFilter::None | MipFilter::Nearest => Lod { minify, level: iround(lod), fraction: 0.0 },
            MipFilter::Linear => {
                let ip = lod.floor();
                Lod { minify, level: ifloor(lod), fraction: lod - ip }
            }
        }
    }

    /// The filtered texel at normalized (s, t), RGBA in [0, 1]; `r` is the
    /// reference a depth comparison takes.
    #[inline(always)]
    pub fn sample(&self, s: f32, t: f32, r: f32, lod: Option<Lod>) -> [f32; 4] {
        let c = self.sample_color(s, t, r, lod);
        let c = if self.image(self.first_level).depth.is_empty() {
            c
        } else {
            // A depth value (or comparison result) reads as GL_DEPTH_TEXTURE_MODE says.
            let x = c[0];
            match self.params().depth_mode {
                super::BaseFormat::Intensity => [x; 4],
                super::BaseFormat::Alpha => [0.0, 0.0, 0.0, x],
                _ => [x, x, x, 1.0],
            }
        };
        // After filtering, which swizzling commutes with (border included).
        match &self.swizzle {
            Some(swizzle) => super::Swizzle::apply(swizzle, c),
            None => c,
        }
    }

    /// How a fragment with this level of detail samples: the image filter,
    /// the first level and, for a linear mip filter on a minified level
    /// that exists, the second level and the weight towards it.
    #[inline(always)]
    fn plan(&self, lod: Option<Lod>) -> SamplePlan {
        let p = self.params();
        // No derivatives (pixel rectangles): rho = 0, magnification.
        let lod = lod.unwrap_or(Lod { minify: false, level: 0, fraction: 0.0 });
        let (filter, mip) = if lod.minify || !self.needs_lod() {
            (p.min_filter, p.min_filter.mip())
        } else {
            (p.mag_filter, MipFilter::None)
        };
        let level0 = match mip {
            MipFilter::None => self.first_level,
            _ => (self.first_level as i64 + lod.level as i64).clamp(self.first_level as i64, self.last_level as i64)
                as usize,
        };
        let second =
            (mip == MipFilter::Linear && lod.level >= 0).then(|| ((level0 + 1).min(self.last_level), lod.fraction));
        SamplePlan { linear: filter.image_linear(), level0, second }
    }

    #[inline(always)]
    fn sample_color(&self, s: f32, t: f32, r: f32, lod: Option<Lod>) -> [f32; 4] {
        let (face, s, t) = if self.target == Target::CubeMap { Self::cube_lookup(s, t, r) } else { (0, s, t) };
        let plan = self.plan(lod);
        if self.fixed_point {
            let plan = plan.fixed();
            let c0 = self.sample_level_fixed(face, plan.level0, [s, t, r], plan.linear);
            return match plan.second {
                Some((level1, w)) => {
                    let c1 = self.sample_level_fixed(face, level1, [s, t, r], plan.linear);
                    each(|k| lerp8(w, c0[k], c1[k]) as f32 * INV_255)
                }
                None => map(c0, |c| c as f32 * INV_255),
            };
        }
        let c0 = self.sample_level_float(face, plan.level0, s, t, r, plan.linear);
        match plan.second {
            Some((level1, fraction)) if fraction > 0.0 => {
                let c1 = self.sample_level_float(face, level1, s, t, r, plan.linear);
                // lp_build_lerp in float: a fused multiply-add where the host has one.
                each(|k| fmuladd(fraction, c1[k] - c0[k], c0[k]))
            }
            _ => c0,
        }
    }

    /// One level, fixed point (REPEAT / CLAMP_TO_EDGE).
    #[inline(always)]
    fn sample_level_fixed(&self, face: usize, level: usize, [s, t, r]: [f32; 3], linear: bool) -> [u8; 4] {
        let img = self.face_image(face, level);
        let dims = self.target.dims();
        let wrap = self.wrap;
        if !linear {
            let u = self.unnormalized;
            let i = nearest_fixed(s, img.width, wrap[0], u);
            let j = if dims >= 2 { nearest_fixed(t, img.height, wrap[1], u) } else { 0 };
            let k = if dims == 3 { nearest_fixed(r, img.slices, wrap[2], u) } else { 0 };
            return img.texels[(k * img.height + j) * img.width + i];
        }
        let (i0, i1, ws) = linear_fixed(s, img.width, wrap[0], self.unnormalized);
        if dims == 1 {
            let (a, b) = (img.texels[i0], img.texels[i1]);
            return each(|k| lerp8(ws, a[k], b[k]));
        }
        let (j0, j1, wt) = linear_fixed(t, img.height, wrap[1], self.unnormalized);
        if dims == 2 {
            return bilinear(img, 0, [i0, i1], [j0, j1], [ws, wt]);
        }
        // lp_build_lerp_3d: between the two slices' bilinear results.
        let (k0, k1, wr) = linear_fixed(r, img.slices, wrap[2], self.unnormalized);
        let slice = |k| bilinear(img, k, [i0, i1], [j0, j1], [ws, wt]);
        let (a, b) = (slice(k0), slice(k1));
        each(|k| lerp8(wr, a[k], b[k]))
    }

    /// One level through the float path (CLAMP, CLAMP_TO_BORDER, MIRRORED_REPEAT).
    #[inline(always)]
    fn sample_level_float(&self, face: usize, level: usize, s: f32, t: f32, r: f32, linear: bool) -> [f32; 4] {
        let img = self.face_image(face, level);
        let dims = self.target.dims();
        let p = self.params();
        // The border colour as the base format reads it (st_translate_color).
        let [br, bg, bb, ba] = p.border_color.map(|c| c.clamp(0.0, 1.0));
        let border = match img.base {
            super::BaseFormat::Alpha => [0.0, 0.0, 0.0, ba],
            super::BaseFormat::Luminance => [br, br, br, 1.0],
            super::BaseFormat::LuminanceAlpha => [br, br, br, ba],
            super::BaseFormat::Intensity => [br; 4],
            super::BaseFormat::Rgb => [br, bg, bb, 1.0],
            super::BaseFormat::Rgba => [br, bg, bb, ba],
            super::BaseFormat::Depth(_) => [br, br, br, 1.0],
            super::BaseFormat::Red => [br, 0.0, 0.0, 1.0],
            super::BaseFormat::Rg => [br, bg, 0.0, 1.0],
        };
        // Depth images: the value, or (comparing) 1 where the reference
        // passes against it and 0 elsewhere, compared before filtering
        // (lp_build_sample_compare); the reference clamped to [0, 1] for
        // these unorm formats.
        let reference = r.clamp(0.0, 1.0);
        let texels = FloatTexels { img, params: p, reference, border };
        if !linear {
            let u = self.unnormalized;
            let i = nearest_float(s, img.width, self.wrap[0], u);
            let j = if dims >= 2 { nearest_float(t, img.height, self.wrap[1], u) } else { Some(0) };
            let k = if dims == 3 { nearest_float(r, img.slices, self.wrap[2], u) } else { Some(0) };
            return texels.texel([i, j, k]);
        }
        let (i0, i1, ws) = linear_float(s, img.width, self.wrap[0], self.unnormalized);
        if dims == 1 {
            return lerp4(ws, texels.texel([i0, Some(0), Some(0)]), texels.texel([i1, Some(0), Some(0)]));
        }
        let (j0, j1, wt) = linear_float(t, img.height, self.wrap[1], self.unnormalized);
        if dims == 2 {
            return texels.bilinear([i0, i1], [j0, j1], Some(0), [ws, wt]);
        }
        let (k0, k1, wr) = linear_float(r, img.slices, self.wrap[2], self.unnormalized);
        let slice = |k| texels.bilinear([i0, i1], [j0, j1], k, [ws, wt]);
        lerp4(wr, slice(k0), slice(k1))
    }
}

/// How one fragment samples ([`Sampler::plan`]).
#[derive(Clone, Copy)]
struct SamplePlan {
    /// The image filter is linear.
    linear: bool,
    /// The first (or only) level.
    level0: usize,
    /// The second level and the weight towards it (linear mip filter).
    second: Option<(usize, f32)>,
}

/// A [`SamplePlan`] in the fixed-point path.
#[derive(Clone, Copy)]
struct FixedPlan {
    linear: bool,
    level0: usize,
    /// The second level and the 8-bit weight towards it.
    second: Option<(usize, i32)>,
}

impl SamplePlan {
    /// The plan in the fixed-point path: the weight lod_fpart · 256,
    /// truncated; no second level when that is 0.
    #[inline(always)]
    fn fixed(self) -> FixedPlan {
        let second = self.second.and_then(|(level1, fraction)| {
            let w = (fraction * 256.0) as i32;
            (w > 0).then_some((level1, w & 0xff))
        });
        FixedPlan { linear: self.linear, level0: self.level0, second }
    }
}

#[cfg(target_arch = "x86_64")]
impl Sampler {
    /// Which eight-wide sampler takes this texture.
    pub fn lane_path(&self) -> LanePath {
        self.lanes
    }

    /// [`Sampler::sample`] of eight fragments at (s, t, r) with their levels
    /// of detail, for a texture of [`LanePath::Fixed`]: the
    /// coordinates, weights and lerps in lanes, the texels gathered; lanes
    /// grouped by level (the lanes of a group nearly always share one).
    #[inline(always)]
    pub fn sample_lanes(&self, str: [F8; 3], lod: Option<&LodLanes>, live: I8) -> [F8; 4] {
        // Functions, not closures: closures here were outlined (without AVX2).
        #[inline(always)]
        fn flag(on: bool) -> I8 {
            I8::splat(if on { -1 } else { 0 })
        }
        let p = *self.params();
        let cube = self.target == Target::CubeMap;
        if !self.needs_lod() && !cube {
            return self.sample_base_lanes(self.base_filter_linear(), self.target.dims(), str, live);
        }
        let (face, str) = if cube {
            let (face, sc, tc) = cube_lookup_lanes(str[0], str[1], str[2]);
            (Some(face), [sc, tc, str[2]])
        } else {
            (None, str)
        };
        if !self.needs_lod() {
            // A cube map: the base level of each lane's face.
            let linear = if p.min_filter.image_linear() { I8::splat(-1) } else { I8::zero() };
            return to_float(self.levels_lanes(face, I8::splat(self.first_level as i32), linear, str, live));
        }
        // Each lane's plan, as `plan` decides it: the filter (min when
        // minified), the first level, and the second with its weight.
        let no_lod = LodLanes { minify: I8::zero(), level: I8::zero(), fraction: F8::splat(0.0) };
        let lod = lod.copied().unwrap_or(no_lod);
        let (first, last) = (self.first_level as i32, self.last_level as i32);
        let linear = I8::select(lod.minify, flag(p.min_filter.image_linear()), flag(p.mag_filter.image_linear()));
        let mip = p.min_filter.mip();
        let level0 = if mip == MipFilter::None {
            I8::splat(first)
        } else {
            // first + clamp(level, 0, last − first): the clamp of `plan`
            // without overflowing.
            let offset = lod.level.max(I8::zero()).min(I8::splat(last - first));
            I8::select(lod.minify, I8::splat(first) + offset, I8::splat(first))
        };
        let (second, weight) = if mip == MipFilter::Linear {
            // lod_fpart · 256, truncated (NaN or out of range: not above 0);
            // no second level when it is 0 or the level is below the base.
            let w = (lod.fraction * F8::splat(256.0)).trunc_to_int();
            let blends = lod.minify & w.gt(I8::zero()) & lod.level.gt(I8::splat(-1)) & live;
            (blends, w & I8::splat(0xff))
        } else {
            (I8::zero(), I8::zero())
        };
        let level1 = (level0 + I8::splat(1)).min(I8::splat(last));
        let c0 = self.levels_lanes(face, level0, linear, str, live);
        if !second.any() {
            return to_float(c0);
        }
        let c1 = self.levels_lanes(face, level1, linear, str, second);
        to_float(I8::select(second, lerp_rgba8(weight, c0, c1), c0))
    }

    /// [`Sampler::sample_lanes`] of a texture that needs no level of detail
    /// and is no cube map: one filter (`linear`) and the base level for
    /// every lane (no mipmaps, the same filter both ways); `dims`: the
    /// target's (a constant where a fragment kernel knows it).
    #[inline(always)]
    pub fn sample_base_lanes(&self, linear: bool, dims: usize, str: [F8; 3], live: I8) -> [F8; 4] {
        self.base_view().sample(linear, dims, str, live)
    }

    /// The texels of the lanes of `mask` at (s, t, r), each from its own
    /// face (cube maps), level and filter (`linear` a mask): one pass per
    /// distinct triple — the lanes of a group nearly always share one.
    #[inline(always)]
    fn levels_lanes(&self, face: Option<I8>, level: I8, linear: I8, str: [F8; 3], mask: I8) -> I8 {
        let faces = match face {
            Some(face) => face.to_array(),
            None => [0; 8],
        };
        let (levels, linears) = (level.to_array(), linear.to_array());
        let dims = self.target.dims();
        let mut out = I8::zero();
        let mut todo = mask.bits();
        while todo != 0 {
            let l = todo.trailing_zeros() as usize;
            let mut same = level.eq(I8::splat(levels[l])) & linear.eq(I8::splat(linears[l])) & I8::mask_of_bits(todo);
            if let Some(face) = face {
                same = same & face.eq(I8::splat(faces[l]));
            }
            let view = self.level_view(faces[l] as usize, levels[l] as usize);
            let c = view.texels(linears[l] != 0, dims, str, same);
            out = I8::select(same, c, out);
            todo &= !same.bits();
        }
        out
    }

    /// [`Sampler::sample`] of eight fragments at (s, t, r) for a texture
    /// of [`LanePath::Depth`]: the float path's
    /// operations lane by lane (`nearest_float` / `linear_float` at
    /// CLAMP_TO_EDGE, each texel compared before filtering, the lerps fused),
    /// then read as `GL_DEPTH_TEXTURE_MODE` says.
    #[inline(always)]
    pub fn sample_depth_lanes(&self, [s, t, r]: [F8; 3], live: I8) -> [F8; 4] {
        let p = self.params();
        let img = self.image(self.first_level);
        let (n, m) = (img.width as i32, img.height as i32);
        // Functions, not closures: closures here were outlined (without AVX2).
        /// A texel's value, or 1 where the reference passes against it and 0
        /// elsewhere (`passes_f32`: a NaN passes only NOTEQUAL and ALWAYS).
        #[inline(always)]
        fn texel(img: &Image, p: &SamplerParams, reference: F8, i: I8, j: I8, mask: I8) -> F8 {
            let d = F8::from_bits(I8::gather(&img.depth, j.mul_lo(I8::splat(img.width as i32)) + i, mask));
            if !p.compare {
                return d;
            }
            use crate::state::enums::CompareFunc as F;
            let (less, greater) = (d.gt(reference), reference.gt(d));
            let unordered = reference.is_nan() | d.is_nan();
            let passes = match p.compare_func {
                F::Never => I8::zero(),
                F::Less => less,
                F::Equal => !(less | greater | unordered),
                F::Lequal => !(greater | unordered),
                F::Greater => greater,
                F::Notequal => less | greater | unordered,
                F::Gequal => !(less | unordered),
                F::Always => I8::splat(-1),
            };
            F8::select(passes, F8::splat(1.0), F8::splat(0.0))
        }
        /// `nearest_float` at CLAMP_TO_EDGE: floor of the clamped texel
        /// coordinate (NaN: 0), at most the last texel.
        #[inline(always)]
        fn nearest(s: F8, len: i32) -> I8 {
            let u = s * F8::splat(len as f32);
            let u = F8::select(u.is_nan(), F8::splat(0.0), u.max(F8::splat(0.0)).min(F8::splat(len as f32)));
            u.floor().trunc_to_int().min(I8::splat(len - 1))
        }
        /// `linear_float` at CLAMP_TO_EDGE: both texels clamped to the
        /// image, the weight of the second.
        #[inline(always)]
        fn linear(s: F8, len: i32) -> (I8, I8, F8) {
            let u = s * F8::splat(len as f32) - F8::splat(0.5);
            let u = F8::select(F8::splat(f32::INFINITY).gt(u.abs()), u, F8::splat(0.0));
            let i0 = u.floor();
            let w = u - i0;
            // Clamped in float first: the int conversion cannot overflow and
            // both clamps below give what they give for the unclamped value.
            let i0 = i0.max(F8::splat(-1.0)).min(F8::splat(len as f32)).trunc_to_int();
            let last = I8::splat(len - 1);
            (i0.max(I8::zero()).min(last), (i0 + I8::splat(1)).max(I8::zero()).min(last), w)
        }
        // The reference clamped to [0, 1] as f32::clamp does (NaN kept).
        let reference = F8::select(r.is_nan(), r, r.clamp01());
        let x = if !p.min_filter.image_linear() {
            texel(img, p, reference, nearest(s, n), nearest(t, m), live)
        } else {
            let (i0, i1, ws) = linear(s, n);
            let (j0, j1, wt) = linear(t, m);
            let (v00, v01) = (texel(img, p, reference, i0, j0, live), texel(img, p, reference, i1, j0, live));
            let (v10, v11) = (texel(img, p, reference, i0, j1, live), texel(img, p, reference, i1, j1, live));
            let top = ws.mul_add(v01 - v00, v00);
            let bottom = ws.mul_add(v11 - v10, v10);
            wt.mul_add(bottom - top, top)
        };
        let (zero, one) = (F8::splat(0.0), F8::splat(1.0));
        match p.depth_mode {
            super::BaseFormat::Intensity => [x; 4],
            super::BaseFormat::Alpha => [zero, zero, zero, x],
            _ => [x, x, x, one],
        }
    }

    /// The view of one level (of one face) that [`LevelLanes::texels`] samples.
    #[inline(always)]
    pub fn level_view(&self, face: usize, level: usize) -> LevelLanes<'_> {
        let img = self.face_image(face, level);
        let size = [img.width, img.height, img.slices];
        LevelLanes {
            texels: &img.texels,
            size: size.map(|n| n as i32),
            pot: size.map(usize::is_power_of_two),
            wrap: self.wrap,
            unnormalized: self.unnormalized,
        }
    }

    /// The base level's view, which a fragment kernel sampling no other
    /// level takes once for a batch of rows ([`Sampler::sample_base_lanes`]).
    #[inline(always)]
    pub fn base_view(&self) -> LevelLanes<'_> {
        self.level_view(0, self.first_level)
    }
}

/// One level of a texture as the eight-wide fixed-point path reads it: its
/// texels, sizes and how each is wrapped, plain values. A fragment kernel
/// takes it once for a batch of rows: looked up per group of eight, the
/// level (through the object, its slot, a bounds check and an `Option`)
/// and the sizes' conversions were reloaded after every colour store, which
/// the compiler cannot prove leaves the texture alone.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
pub struct LevelLanes<'a> {
    texels: &'a [[u8; 4]],
    /// Width, height and slices.
    size: [i32; 3],
    /// Which of them are powers of two.
    pot: [bool; 3],
    wrap: [Wrap; 3],
    unnormalized: bool,
}

#[cfg(target_arch = "x86_64")]
impl LevelLanes<'_> {
    /// The texels at (s, t, r) for the lanes of `mask`, fixed point
    /// (REPEAT / CLAMP_TO_EDGE), packed RGBA8 lanes: the operations of
    /// `sample_level_fixed` for a 1D, 2D or 3D image, each lerp on all four
    /// channels at once ([`Bytes16`]).
    #[inline(always)]
    pub fn texels(&self, linear: bool, dims: usize, [s, t, r]: [F8; 3], mask: I8) -> I8 {
        let texels = self.texels;
        let ([w, h, d], [pw, ph, pd], wrap, u) = (self.size, self.pot, self.wrap, self.unnormalized);
        let (width, height) = (I8::splat(w), I8::splat(h));
        // Functions, not closures: closures here were outlined (without AVX2).
        // `row` counts rows from the image's start (slice · height + j).
        #[inline(always)]
        fn texel(texels: &[[u8; 4]], width: I8, row: I8, i: I8, mask: I8) -> I8 {
            I8::gather(texels, row.mul_lo(width) + i, mask)
        }
        /// lp_build_lerp_2d: the rows' lerps in `ws`, then between them in
        /// `wt`, kept widened in between.
        #[inline(always)]
        fn bilinear(
            texels: &[[u8; 4]],
            width: I8,
            [i0, i1, ws]: [I8; 3],
            [row0, row1]: [I8; 2],
            wt: I8,
            mask: I8,
        ) -> I8 {
            let t00 = Bytes16::widen(texel(texels, width, row0, i0, mask));
            let t01 = Bytes16::widen(texel(texels, width, row0, i1, mask));
            let t10 = Bytes16::widen(texel(texels, width, row1, i0, mask));
            let t11 = Bytes16::widen(texel(texels, width, row1, i1, mask));
            let ws = Bytes16::per_lane(ws);
            let top = Bytes16::lerp(ws, t00, t01);
            let bottom = Bytes16::lerp(ws, t10, t11);
            Bytes16::lerp(Bytes16::per_lane(wt), top, bottom).narrow()
        }
        let zero = I8::zero();
        if !linear {
            let i = nearest_fixed_lanes(s, w, pw, wrap[0], u);
            let row = match dims {
                1 => zero,
                2 => nearest_fixed_lanes(t, h, ph, wrap[1], u),
                _ => {
                    nearest_fixed_lanes(r, d, pd, wrap[2], u).mul_lo(height) + nearest_fixed_lanes(t, h, ph, wrap[1], u)
                }
            };
            return texel(texels, width, row, i, mask);
        }
        let (i0, i1, ws) = linear_fixed_lanes(s, w, pw, wrap[0], u);
        if dims == 1 {
            return lerp_rgba8(ws, texel(texels, width, zero, i0, mask), texel(texels, width, zero, i1, mask));
        }
        let (j0, j1, wt) = linear_fixed_lanes(t, h, ph, wrap[1], u);
        if dims == 2 {
            return bilinear(texels, width, [i0, i1, ws], [j0, j1], wt, mask);
        }
        // lp_build_lerp_3d: between the two slices' bilinear results.
        let (k0, k1, wr) = linear_fixed_lanes(r, d, pd, wrap[2], u);
        let (first, second) = (k0.mul_lo(height), k1.mul_lo(height));
        let a = bilinear(texels, width, [i0, i1, ws], [first + j0, first + j1], wt, mask);
        let b = bilinear(texels, width, [i0, i1, ws], [second + j0, second + j1], wt, mask);
        lerp_rgba8(wr, a, b)
    }

    /// [`LevelLanes::texels`] as floats, one filter (`linear`) for every
    /// lane: [`Sampler::sample_base_lanes`] of the level this views.
    #[inline(always)]
    pub fn sample(&self, linear: bool, dims: usize, str: [F8; 3], live: I8) -> [F8; 4] {
        to_float(self.texels(linear, dims, str, live))
    }
}

/// The levels of detail of eight fragments (AVX2 hosts only).
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
pub struct LodLanes {
    /// Minification per lane (mask).
    pub minify: I8,
    /// Integer level offset per lane.
    pub level: I8,
    /// Weight towards the next level per lane.
    pub fraction: F8,
}

#[cfg(target_arch = "x86_64")]
impl LodLanes {
    /// The lanes of eight [`Lod`]s (a lane without one: magnified, level 0).
    #[inline(always)]
    pub fn of(lods: &[Option<Lod>; 8]) -> LodLanes {
        let (mut minify, mut level, mut fraction) = ([0; 8], [0; 8], [0.0; 8]);
        for (l, lod) in lods.iter().enumerate() {
            if let Some(lod) = lod {
                (minify[l], level[l], fraction[l]) = (-(lod.minify as i32), lod.level, lod.fraction);
            }
        }
        LodLanes { minify: I8::from_array(minify), level: I8::from_array(level), fraction: F8::from_array(fraction) }
    }

    /// Each live lane's [`Lod`] (`live`: one bit per lane).
    #[inline(always)]
    pub fn lods(&self, live: u32) -> [Option<Lod>; 8] {
        let (minify, level, fraction) = (self.minify.to_array(), self.level.to_array(), self.fraction.to_array());
        let mut lods = [None; 8];
        for (l, lod) in lods.iter_mut().enumerate() {
            if live >> l & 1 != 0 {
                *lod = Some(Lod { minify: minify[l] != 0, level: level[l], fraction: fraction[l] });
            }
        }
        lods
    }
}

#[cfg(target_arch = "x86_64")]
impl Sampler {
    /// [`Sampler::lod`] of eight fragments from their quads' derivatives
    /// (`d[0]` in x, `d[1]` in y, each (s, t, r)), the same operations lane
    /// by lane; not for cube maps (whose derivatives come per pixel).
    #[inline(always)]
    pub fn lod_lanes(&self, d: [[F8; 3]; 2]) -> LodLanes {
        let p = self.params();
        let img = self.image(self.first_level);
        let (w, h, depth) =
            if self.unnormalized { (1.0, 1.0, 1.0) } else { (img.width as f32, img.height as f32, img.slices as f32) };
        let (w, h, depth) = (F8::splat(w), F8::splat(h), F8::splat(depth));
        let squared = self.target != Target::Texture1D;
        #[inline(always)]
        fn larger(x: F8, y: F8) -> F8 {
            F8::select(x.gt(y), x, y)
        }
        #[inline(always)]
        fn length2(e: [F8; 3], w: F8, h: F8, depth: F8) -> F8 {
            let (s, t, r) = (e[0] * w, e[1] * h, e[2] * depth);
            s * s + t * t + r * r
        }
        let rho = if self.target == Target::Texture3D {
            larger(length2(d[0], w, h, depth), length2(d[1], w, h, depth))
        } else if squared {
            let (sx, sy, tx, ty) = (d[0][0] * w, d[1][0] * w, d[0][1] * h, d[1][1] * h);
            larger(sx * sx + tx * tx, sy * sy + ty * ty)
        } else {
            larger(d[0][0].abs(), d[1][0].abs()) * w
        };
        let mip = p.min_filter.mip();
        let bias = self.lod_bias;
        let (min_lod, max_lod) = (p.lod_range[0].max(0.0), p.lod_range[1]);
        let apply_min = min_lod > 0.0;
        let apply_max = max_lod < 15.0;
        if min_lod != max_lod && bias == 0.0 && !apply_min && !apply_max && mip != MipFilter::Linear {
            let level = if squared {
                (exponent_lanes(rho) + I8::splat(1)).sar::<1>()
            } else {
                exponent_lanes(rho * F8::splat(std::f32::consts::SQRT_2))
            };
            return LodLanes { minify: rho.gt(F8::splat(1.0)), level, fraction: F8::splat(0.0) };
        }
        let lod = if min_lod == max_lod {
            F8::splat(min_lod)
        } else {
            let r2 = if squared { rho } else { rho * rho };
            let mut l = fast_log2_lanes(r2) * F8::splat(0.5);
            if bias != 0.0 {
                l = l + F8::splat(bias);
            }
            if apply_max {
                // f32::min: the other operand for a NaN, as minps.
                l = l.min(F8::splat(max_lod));
            }
            if apply_min {
                l = l.max(F8::splat(min_lod));
            }
            l
        };
        let minify = lod.gt(F8::splat(0.0));
        match mip {
            MipFilter::None | MipFilter::Nearest => {
                LodLanes { minify, level: lod.round_to_int(), fraction: F8::splat(0.0) }
            }
            MipFilter::Linear => {
                let ip = lod.floor();
                LodLanes { minify, level: ip.trunc_to_int(), fraction: lod - ip }
            }
        }
    }
}

/// [`exponent`] on lanes.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn exponent_lanes(x: F8) -> I8 {
    (x.to_bits().shr::<23>() & I8::splat(0xff)) - I8::splat(127)
}

/// [`fast_log2`] on lanes.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn fast_log2_lanes(x: F8) -> F8 {
    let bits = x.to_bits();
    let exponent = (bits.shr::<23>() & I8::splat(0xff)) - I8::splat(128);
    let mantissa = F8::from_bits((bits & I8::splat(0x007f_ffff)) | I8::splat(0x3f80_0000));
    exponent.to_f32() + mantissa
}

/// [`Sampler::cube_lookup`] of eight directions: each lane's face and face
/// coordinates, the same operations lane by lane (`f32::max` keeps the
/// operand that is not NaN, which `maxps` does only for its first).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn cube_lookup_lanes(s: F8, t: F8, r: F8) -> (I8, F8, F8) {
    #[inline(always)]
    fn flip(v: F8, sign: I8) -> F8 {
        F8::from_bits(v.to_bits() ^ sign)
    }
    let sign_bit = I8::splat(i32::MIN);
    let (abs_s, abs_t, abs_r) = (s.abs(), t.abs(), r.abs());
    let larger_st = F8::select(abs_t.is_nan(), abs_s, abs_s.max(abs_t));
    let on_r = abs_r.ge(larger_st);
    let on_s = abs_s.gt(abs_t).and_not(on_r);
    let major = F8::select(on_r, r, F8::select(on_s, s, t));
    let sign = major.to_bits() & sign_bit;
    // (major, minor s, minor t) per axis: x (s, ±−r, −t), y (t, s, ±r), z (r, ±s, −t).
    let minus_t = flip(t, sign_bit);
    let sc = F8::select(on_r, flip(s, sign), F8::select(on_s, flip(flip(r, sign_bit), sign), s));
    let tc = F8::select(on_r, minus_t, F8::select(on_s, minus_t, flip(r, sign)));
    let abs_ma = major.abs();
    let zero = F8::splat(0.0);
    let ima = F8::select(abs_ma.gt(zero), F8::splat(0.5) / abs_ma, zero);
    let half = F8::splat(0.5);
    let axis = I8::select(on_r, I8::splat(2), I8::select(on_s, I8::zero(), I8::splat(1)));
    let face = axis.shl::<1>() | major.to_bits().shr::<31>();
    (face, sc * ima + half, tc * ima + half)
}

/// Eight lanes of packed RGBA8 as four channels of floats, `x · f32(1/255)`.
/// (A function: closures here were outlined, without AVX2.)
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn to_float(c: I8) -> [F8; 4] {
    let inv_255 = F8::splat(INV_255);
    let [r, g, b, a] = c.bytes();
    [r.to_f32() * inv_255, g.to_f32() * inv_255, b.to_f32() * inv_255, a.to_f32() * inv_255]
}

/// [`lerp8`] of each channel of packed RGBA8 lanes, by each lane's weight.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn lerp_rgba8(w: I8, a: I8, b: I8) -> I8 {
    Bytes16::lerp(Bytes16::per_lane(w), Bytes16::widen(a), Bytes16::widen(b)).narrow()
}

/// [`nearest_fixed`] on lanes.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn nearest_fixed_lanes(s: F8, n: i32, pot: bool, wrap: Wrap, unnormalized: bool) -> I8 {
    // Sizes are far below 2²⁴: exact as floats.
    let len = n as f32;
    let last = I8::splat(n - 1);
    if wrap == Wrap::Repeat {
        if pot {
            return (s * F8::splat(len)).floor().trunc_to_int() & last;
        }
        // fract_safe(s) · len, truncated
        let f = s - s.floor();
        let f = F8::select(f.is_nan(), F8::splat(0.0), f.min(F8::splat(1.0 - f32::EPSILON / 2.0)));
        return (f * F8::splat(len)).trunc_to_int().max(I8::zero()).min(last);
    }
    (s * F8::splat(texel_scale(n as usize, unnormalized))).floor().trunc_to_int().max(I8::zero()).min(last)
}

/// [`linear_fixed`] on lanes: the two texels and the 8-bit weight.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn linear_fixed_lanes(s: F8, n: i32, pot: bool, wrap: Wrap, unnormalized: bool) -> (I8, I8, I8) {
    let last = I8::splat(n - 1);
    let byte = I8::splat(0xff);
    let half = I8::splat(128);
    if wrap == Wrap::Repeat && !pot {
        // lp_build_coord_repeat_npot_linear_int
        let f = s - s.floor();
        let c = (f * F8::splat(n as f32) * F8::splat(256.0)).round_to_int() - half;
        let w = c & byte;
        let i0 = c.sar::<8>();
        let i0 = I8::select(I8::zero().gt(i0), last, i0).min(last);
        let i1 = I8::select(i0.eq(last), I8::zero(), i0 + I8::splat(1));
        return (i0, i1, w);
    }
    let scale = if unnormalized { 256.0 } else { (n << 8) as f32 };
    let c = (s * F8::splat(scale)).round_to_int() - half;
    let w = c & byte;
    let i0 = c.sar::<8>();
    match wrap {
        Wrap::Repeat => (i0 & last, (i0 + I8::splat(1)) & last, w),
        _ => {
            // i0.saturating_add(1): only i32::MAX >> 8 cannot overflow, so plain add.
            (i0.max(I8::zero()).min(last), (i0 + I8::splat(1)).max(I8::zero()).min(last), w)
        }
    }
}

/// An image level read through the float path, with the border and the
/// depth comparison's reference.
struct FloatTexels<'a> {
    img: &'a Image,
    params: &'a SamplerParams,
    reference: f32,
    border: [f32; 4],
}

impl FloatTexels<'_> {
    /// Texel `(i, j, k)`; `None` anywhere is the border. Depth images give
    /// the value or, comparing, 1 where the reference passes against it and
    /// 0 elsewhere (before filtering, as lp_build_sample_compare does).
    #[inline(always)]
    fn texel(&self, [i, j, k]: [Option<usize>; 3]) -> [f32; 4] {
        let img = self.img;
        let at = match (i, j, k) {
            (Some(i), Some(j), Some(k)) => Some((k * img.height + j) * img.width + i),
            _ => None,
        };
        if !img.depth.is_empty() {
            let p = self.params;
            let d = at.map_or(self.border[0], |a| img.depth[a]);
            let v = if p.compare { p.compare_func.passes_f32(self.reference, d) as u8 as f32 } else { d };
            return [v; 4];
        }
        at.map_or(self.border, |a| map(img.texels[a], |c| c as f32 * INV_255))
    }

    /// Slice `k`'s bilinear result from texels `i` × `j` and weights `w`.
    #[inline(always)]
    fn bilinear(&self, i: [Option<usize>; 2], j: [Option<usize>; 2], k: Option<usize>, w: [f32; 2]) -> [f32; 4] {
        let top = lerp4(w[0], self.texel([i[0], j[0], k]), self.texel([i[1], j[0], k]));
        let bottom = lerp4(w[0], self.texel([i[0], j[1], k]), self.texel([i[1], j[1], k]));
        lerp4(w[1], top, bottom)
    }
}

/// lp_build_lerp in float: a fused multiply-add where the host has one.
#[inline(always)]
fn lerp4(w: f32, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    each(|k| fmuladd(w, b[k] - a[k], a[k]))
}

/// The cube face a direction points at, as `lp_build_cube_lookup` picks it:
/// the major axis by |r| ≥ max(|s|, |t|), then |s| > |t|; the sign bit of
/// the major coordinate mirrors the minor ones and picks the face.
#[derive(Clone, Copy)]
struct CubeFace {
    /// 0: x, 1: y, 2: z major.
    axis: u8,
    /// The major coordinate's sign bit.
    sign: u32,
}

impl CubeFace {
    fn of([s, t, r]: [f32; 3]) -> CubeFace {
        let (abs_s, abs_t, abs_r) = (s.abs(), t.abs(), r.abs());
        let (axis, major) = if abs_r >= abs_s.max(abs_t) {
            (2, r)
        } else if abs_s > abs_t {
            (0, s)
        } else {
            (1, t)
        };
        CubeFace { axis, sign: major.to_bits() & 0x8000_0000 }
    }

    /// (major, minor s, minor t) of a vector (a direction or its
    /// derivative) on this face, the minor ones mirrored by the sign.
    #[inline]
    fn project(self, [s, t, r]: [f32; 3]) -> (f32, f32, f32) {
        let flip = |v: f32| f32::from_bits(v.to_bits() ^ self.sign);
        match self.axis {
            0 => (s, flip(-r), -t),
            1 => (t, s, flip(r)),
            _ => (r, flip(s), -t),
        }
    }

    /// The face's index (`GL_TEXTURE_CUBE_MAP_POSITIVE_X` + k) for major
    /// coordinate `ma`.
    fn index(self, ma: f32) -> usize {
        (2 * self.axis as usize) | (ma.to_bits() >> 31) as usize
    }
}

/// One slice's bilinear result (lp_build_lerp_2d) from texels `i` × `j`
/// and 8-bit weights `w` (a function, not a closure, so it is inlined into
/// the rasterizer's target features).
#[inline(always)]
fn bilinear(img: &Image, slice: usize, i: [usize; 2], j: [usize; 2], w: [i32; 2]) -> [u8; 4] {
    let at = |i: usize, j: usize| img.texels[(slice * img.height + j) * img.width + i];
    let (v00, v01, v10, v11) = (at(i[0], j[0]), at(i[1], j[0]), at(i[0], j[1]), at(i[1], j[1]));
    each(|k| {
        let top = lerp8(w[0], v00[k], v01[k]);
        let bottom = lerp8(w[0], v10[k], v11[k]);
        lerp8(w[1], top, bottom)
    })
}

/// `a + ((w·(b − a) + 128) >> 8)`: llvmpipe's 8-bit lerp with prescaled weights.
#[inline(always)]
pub(crate) fn lerp8(w: i32, a: u8, b: u8) -> u8 {
    let d = b as i32 - a as i32;
    (a as i32 + ((w * d + 128) >> 8)) as u8
}

/// Round half to even, to i32 (cvtps2dq); out of range or NaN gives i32::MIN.
#[inline(always)]
fn iround(v: f32) -> i32 {
    if v.is_nan() || v.abs() >= 2_147_483_648.0 { i32::MIN } else { v.round_ties_even() as i32 }
}

/// Floor to i32 with cvttps2dq's "indefinite" for NaN and overflow.
#[inline(always)]
fn ifloor(v: f32) -> i32 {
    let f = v.floor();
    if f.is_nan() || f.abs() >= 2_147_483_648.0 { i32::MIN } else { f as i32 }
}

/// The factor from a coordinate to texels: the size, or 1 for coordinates
/// that already count texels (`unnormalized`).
#[inline(always)]
fn texel_scale(len: usize, unnormalized: bool) -> f32 {
    if unnormalized { 1.0 } else { len as f32 }
}

/// Texel index of the nearest sample, fixed-point path.
#[inline(always)]
fn nearest_fixed(s: f32, len: usize, wrap: Wrap, unnormalized: bool) -> usize {
    let n = len as i32;
    if wrap == Wrap::Repeat {
        if len.is_power_of_two() {
            return (ifloor(s * len as f32) & (n - 1)) as usize;
        }
        // fract_safe(s) · len, truncated
        let f = s - s.floor();
        let f = if f.is_nan() { 0.0 } else { f.min(1.0 - f32::EPSILON / 2.0) };
        return ((f * len as f32) as i32).clamp(0, n - 1) as usize;
    }
    ifloor(s * texel_scale(len, unnormalized)).clamp(0, n - 1) as usize
}

/// The two texels and the 8-bit weight of a linear sample, fixed-point path.
#[inline(always)]
fn linear_fixed(s: f32, len: usize, wrap: Wrap, unnormalized: bool) -> (usize, usize, i32) {
    let n = len as i32;
    if wrap == Wrap::Repeat && !len.is_power_of_two() {
        // lp_build_coord_repeat_npot_linear_int
        let f = s - s.floor();
        let c = iround(f * len as f32 * 256.0).wrapping_sub(128);
        let w = c & 0xff;
        let mut i0 = c >> 8;
        if i0 < 0 {
            i0 = n - 1;
        }
        let i0 = i0.min(n - 1);
        let i1 = if i0 == n - 1 { 0 } else { i0 + 1 };
        return (i0 as usize, i1 as usize, w);
    }
    // Eight fractional bits: the size × 256, or 256 for texel coordinates.
    let scale = if unnormalized { 256.0 } else { (n << 8) as f32 };
    let c = iround(s * scale).wrapping_sub(128);
    let w = c & 0xff;
    let i0 = c >> 8;
    match wrap {
        Wrap::Repeat => ((i0 & (n - 1)) as usize, ((i0 + 1) & (n - 1)) as usize, w),
        _ => (i0.clamp(0, n - 1) as usize, (i0.saturating_add(1)).clamp(0, n - 1) as usize, w),
    }
}

/// Texel index of the nearest sample, float path (`None`: the border).
#[inline(always)]
fn nearest_float(s: f32, len: usize, wrap: Wrap, unnormalized: bool) -> Option<usize> {
    let n = len as i32;
    let u = s * texel_scale(len, unnormalized);
    let i = match wrap {
        Wrap::Repeat => ifloor(u).rem_euclid(n),
        Wrap::ClampToEdge | Wrap::Clamp => ifloor(u.clamp(0.0, len as f32)).min(n - 1),
        Wrap::ClampToBorder => {
            let i = ifloor(u.clamp(-1.0, len as f32));
            if i < 0 || i >= n {
                return None;
            }
            i
        }
        // Truncated (the mirrored coordinate is not negative), then clamped.
        Wrap::MirroredRepeat => ifloor(mirror(s) * len as f32).min(n - 1),
    };
    Some(i.clamp(0, n - 1) as usize)
}

/// Two texels (`None`: the border) and the weight of a linear sample, float path.
#[inline(always)]
fn linear_float(s: f32, len: usize, wrap: Wrap, unnormalized: bool) -> (Option<usize>, Option<usize>, f32) {
    let n = len as i32;
    let lenf = len as f32;
    let scale = texel_scale(len, unnormalized);
    if wrap == Wrap::MirroredRepeat {
        // Mirrored once, then both texels clamped to the image.
        let u = mirror(s) * lenf - 0.5;
        let u = if u.is_finite() { u } else { 0.0 };
        let i0 = u.floor();
        let i0i = i0 as i32;
        return (Some(i0i.max(0) as usize), Some((i0i + 1).min(n - 1) as usize), u - i0);
    }
    let u = match wrap {
        // GL_CLAMP: the border is reached at the edges (half weight there).
        Wrap::Clamp => (s * scale).clamp(0.0, lenf) - 0.5,
        Wrap::ClampToBorder if unnormalized => s.clamp(-0.5, lenf + 0.5) - 0.5,
        Wrap::ClampToBorder => s.clamp(-0.5 / lenf, 1.0 + 0.5 / lenf) * lenf - 0.5,
        _ => s * scale - 0.5,
    };
    let u = if u.is_finite() { u } else { 0.0 };
    let i0 = u.floor();
    let w = u - i0;
    let i0 = i0 as i32;
    (wrap_float(i0, n, wrap), wrap_float(i0.saturating_add(1), n, wrap), w)
}

/// Texel index `i` of an image `n` wide under `wrap`, float path (`None`: the border).
#[inline(always)]
fn wrap_float(i: i32, n: i32, wrap: Wrap) -> Option<usize> {
    let i = match wrap {
        Wrap::Repeat => i.rem_euclid(n),
        Wrap::ClampToEdge => i.clamp(0, n - 1),
        Wrap::Clamp | Wrap::ClampToBorder => {
            if i < 0 || i >= n {
                return None;
            }
            i
        }
        Wrap::MirroredRepeat => {
            let period = i.rem_euclid(2 * n);
            if period < n { period } else { 2 * n - 1 - period }
        }
    };
    Some(i as usize)
}

/// `lp_build_coord_mirror(s, posOnly)`: |2·(s/2 − round(s/2))|, in [0, 1]
/// (NaN → 0).
#[inline(always)]
fn mirror(s: f32) -> f32 {
    let c = s * 0.5;
    let f = c - c.round_ties_even();
    let m = (f + f).abs();
    if m.is_nan() { 0.0 } else { m }
}

/// `lp_build_extract_exponent(x, 0)`: the unbiased exponent of x's bits.
#[inline(always)]
fn exponent(x: f32) -> i32 {
    ((x.to_bits() >> 23) & 0xff) as i32 - 127
}

/// `lp_build_fast_log2`: exponent plus mantissa − 1 (piecewise linear).
#[inline(always)]
fn fast_log2(x: f32) -> f32 {
    let bits = x.to_bits();
    let exponent = ((bits >> 23) & 0xff) as i32 - 128;
    let mantissa = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    exponent as f32 + mantissa
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lerp8_is_between_its_ends() {
        for a in [0u8, 7, 128, 255] {
            for b in [0u8, 9, 200, 255] {
                for w in [0, 1, 127, 128, 255] {
                    let r = lerp8(w, a, b);
                    assert!(r >= a.min(b) && r <= a.max(b), "{w} {a} {b} -> {r}");
                }
                assert_eq!(lerp8(0, a, b), a);
            }
        }
    }

    #[test]
    fn linear_repeat_wraps_both_texels() {
        assert_eq!(linear_fixed(0.0, 4, Wrap::Repeat, false), (3, 0, 128));
        assert_eq!(linear_fixed(0.5, 4, Wrap::Repeat, false), (1, 2, 128));
        assert_eq!(linear_fixed(0.0, 4, Wrap::ClampToEdge, false), (0, 0, 128));
        assert_eq!(linear_fixed(0.0, 3, Wrap::Repeat, false), (2, 0, 128));
        // Texel coordinates (rectangles): 1.5 texels is texel 1's centre.
        assert_eq!(linear_fixed(1.5, 4, Wrap::ClampToEdge, true), (1, 2, 0));
        assert_eq!(nearest_float(2.7, 4, Wrap::ClampToEdge, true), Some(2));
    }

    #[test]
    fn log2_of_rho_squared_rounds_half_up() {
        // ilog2_sqrt: (exponent(ρ²) + 1) >> 1 is log2(ρ) rounded at √2 steps.
        let level = |rho: f32| (exponent(rho * rho) + 1) >> 1;
        assert_eq!(level(1.0), 0);
        assert_eq!(level(1.5), 1);
        assert_eq!(level(2.0), 1);
        assert_eq!(level(5.5), 2);
        assert_eq!(level(6.0), 3);
        assert_eq!(fast_log2(8.0), 3.0);
    }
}
