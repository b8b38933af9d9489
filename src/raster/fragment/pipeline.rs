//! The fragment pipeline of a draw: the stages its [`FragmentOps`] asks
//! for, run over a row's covered pixels eight at a time in GL's order —
//! coverage (polygon stipple), stencil and depth (early, when no alpha test
//! can kill a fragment before them), colour interpolation, texturing and
//! fog, the secondary colour's sum, alpha test, stencil and depth (late),
//! then the colour write. A stage the draw does not need is an `Option`
//! that is `None`, skipped once per group of eight. The common shapes of
//! texturing and blending have row kernels of their own ([`row_kernel`]), in
//! which the sampler's, the environment's and the blend's choices are
//! constants rather than decided per group.

use super::lanes::{F8, Group, I8, N, alpha_unorm8, compare, each, plane};
use super::{FragmentOps, store};
use crate::raster::framebuffer::Target;
use crate::raster::runs::{Pixel, Run};
use crate::raster::setup::{ColorPlanes, Plane};
use crate::raster::shading::FragmentPlanes;
use crate::texture::Target as TextureTarget;
use crate::texture::sample::{LanePath, LevelLanes};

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
    /// A pixel rectangle's row: its fragments' own colours or depths, in
    /// place of the planes' (`glDrawPixels`, `glCopyPixels`).
    pub pixels: Option<PixelRow<'p>>,
}

/// The values a pixel rectangle gives the fragments of one row, the first
/// at pixel `x0`; what it does not give comes from the planes.
#[derive(Clone, Copy)]
pub struct PixelRow<'p> {
    /// The row's first pixel.
    pub x0: i64,
    /// Each pixel's colour.
    pub colors: Option<&'p [[f32; 4]]>,
    /// Each pixel's depth.
    pub depths: Option<&'p [f32]>,
}

impl PixelRow<'_> {
    /// Index of the group's first lane in the row's values (lanes before the
    /// row's start are never live: groups of rectangles are not aligned).
    #[inline(always)]
    fn index(&self, g: &Group) -> usize {
        (g.px - self.x0).max(0) as usize
    }
}

/// A row kernel: the pipeline over a batch of a primitive's covered rows,
/// compiled for one shape of fragment work.
pub(crate) type RowKernel = unsafe fn(&mut Target<'_>, &FragmentOps, Option<&[u32; 32]>, &Interpolants<'_, '_>, &[Run]);

/// The kernels of one texturing shape `TEX` (≠ 0), by `ENV` − 1 and `BLEND`.
macro_rules! kernels_of {
    ($tex:literal) => {
        [
            [kernel::<$tex, 1, 0>, kernel::<$tex, 1, 1>],
            [kernel::<$tex, 2, 0>, kernel::<$tex, 2, 1>],
            [kernel::<$tex, 3, 0>, kernel::<$tex, 3, 1>],
            [kernel::<$tex, 4, 0>, kernel::<$tex, 4, 1>],
        ]
    };
}

/// Kernels by `TEX` − 1, `ENV` − 1 and `BLEND`.
static SHAPED: [[[RowKernel; 2]; 4]; 4] = [kernels_of!(1), kernels_of!(2), kernels_of!(3), kernels_of!(4)];

/// `TEX` of the kernels for primitives that sample no texture (fog, or no
/// colour work at all): no sampler code in them, so fewer registers spilled
/// around a stage that never runs.
pub(crate) const UNTEXTURED: u8 = 5;

/// `TEX` of the kernels for primitives whose units (one or more) all sample
/// a 2D texture in fixed point, at one level or mipmapped, through any
/// environment: no cube-map, shadow or one-at-a-time sampler in them.
pub(crate) const UNITS_2D: u8 = 6;

/// The row kernel for a primitive's interpolants, chosen by the shape of its
/// texturing and blending: one unit sampling a 2D texture (in fixed point at
/// its base level, nearest or linear, or mipmapped; or a shadow map) through
/// a preset environment has kernels of its own, where the sampler's and the
/// environment's choices are constants, as has the usual blend (source
/// alpha, one minus source alpha); a primitive that samples no texture has
/// kernels without a sampler ([`UNTEXTURED`]); everything else, and pixel
/// rectangles (whose rows give colours or depths, [`PixelRow`]), the
/// general one. Each kernel is a function of its own, so the rasterizer's
/// set-up does not share its registers.
pub(crate) fn row_kernel(ops: &FragmentOps, it: &Interpolants<'_, '_>) -> RowKernel {
    let blend = store::blend_preset(ops) as usize;
    if it.shading.is_none_or(|p| p.shading().texturing.is_none()) {
        return [kernel::<UNTEXTURED, 0, 0>, kernel::<UNTEXTURED, 0, 1>][blend];
    }
    match texture_shape(it) {
        Some((UNITS_2D, _)) => [kernel::<UNITS_2D, 0, 0>, kernel::<UNITS_2D, 0, 1>][blend],
        Some((tex, env)) => SHAPED[tex as usize - 1][env as usize - 1][blend],
        None => [kernel::<0, 0, 0>, kernel::<0, 0, 1>][blend],
    }
}

/// The texturing shape of `it` that has kernels of its own: `TEX` (see
/// [`FragmentPlanes::shade_lanes`]) and `ENV` (see [`crate::texture::stage::UnitStage::preset`]).
/// Pixel rectangles have none: only the general kernel reads their rows.
fn texture_shape(it: &Interpolants<'_, '_>) -> Option<(u8, u8)> {
    if it.pixels.is_some() {
        return None;
    }
    let planes = it.shading?;
    let texturing = planes.shading().texturing.as_ref()?;
    // Levels of detail from 2×2 quads (not for pixel rectangles, which have
    // no derivatives: the general kernel asks the planes).
    let quads = planes.takes_quads();
    if let [u] = texturing.units.as_slice()
        && u.preset > 0
        && u.sampler.target == TextureTarget::Texture2D
    {
        let sampler = &u.sampler;
        let tex = match sampler.lane_path() {
            LanePath::Fixed if !sampler.needs_lod() => Some(1 + sampler.base_filter_linear() as u8),
            LanePath::Fixed if quads => Some(3),
            LanePath::Depth => Some(4),
            _ => None,
        };
        if let Some(tex) = tex {
            return Some((tex, u.preset));
        }
    }
    texturing
        .units
        .iter()
        .all(|u| {
            let sampler = &u.sampler;
            sampler.target == TextureTarget::Texture2D
                && sampler.lane_path() == LanePath::Fixed
                && (quads || !sampler.needs_lod())
        })
        .then_some((UNITS_2D, 0))
}

/// Shade the covered pixels of `runs`, eight at a time; `stipple`: the
/// polygon stipple of a filled polygon. Compiled per shape `TEX`, `ENV` (see
/// [`FragmentPlanes::shade_lanes`]) and `BLEND` (see [`store::blend_preset`]).
///
/// # Safety
/// The host has AVX2, FMA and SSE4.1 (as [`FragmentOps::takes_lanes`]
/// checks); the interpolants' texturing and the blending have the kernel's
/// shape; the runs lie inside the target's rows.
#[target_feature(enable = "avx2,fma,sse4.1")]
unsafe fn kernel<const TEX: u8, const ENV: u8, const BLEND: u8>(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    stipple: Option<&[u32; 32]>,
    it: &Interpolants<'_, '_>,
    runs: &[Run],
) {
    let len = shortest_plane(fb);
    // The one level the kernel samples, looked up once for the batch.
    let base = if TEX == 1 || TEX == 2 { it.shading.and_then(|p| p.base_level()) } else { None };
    // Groups start on even x when a level of detail comes from 2×2 quads
    // (only the mipmapped and the general kernels take them).
    let quads = may_take_quads(TEX) && it.shading.is_some_and(|p| p.takes_quads());
    let align = if quads { !1 } else { !0 };
    for &Run { row, py, xl, xr } in runs {
        // The stipple row of this window row (GL counts y from the bottom).
        let stipple = stipple.map(|p| p[(fb.height() - 1 - py as usize) % 32]);
        let y = F8::splat(py as f32);
        let mut px = xl & align;
        while px <= xr {
            let i = row + px as usize;
            // Never empty (px ≤ xr, and a group aligned before xl still
            // holds xl) but through the stipple.
            let mut live = I8::first(xr - px + 1);
            if may_take_quads(TEX) && px < xl {
                live = live.and_not(I8::first(xl - px));
            }
            if let Some(bits) = stipple {
                // Bit x mod 32 of the row for each lane's x.
                let lane_bits: [i32; N] = each!(N, |l| (bits >> ((px + l as i64) % 32) & 1) as i32);
                live = live & I8::from_array(lane_bits).eq(I8::splat(1));
                if !live.any() {
                    px += N as i64;
                    continue;
                }
            }
            // Exact: pixel coordinates are far below 2²⁴.
            let mut g = Group { i, px, py, x: F8::ramp(px as f32), y, live, whole: i + N <= len, scatter: None };
            shade_group::<TEX, ENV, BLEND>(fb, ops, it, base.as_ref(), &mut g);
            px += N as i64;
        }
    }
}

/// A kernel over pixels anywhere (a thin line's), eight at a time in the
/// order given; no two of them the same pixel.
pub(crate) type PixelKernel = unsafe fn(&mut Target<'_>, &FragmentOps, &Interpolants<'_, '_>, &[Pixel]);

/// The pixel kernel for a primitive's interpolants, when it has one: a
/// primitive that samples no texture (its levels of detail would come from
/// 2×2 quads of a row) and is no pixel rectangle.
pub(crate) fn pixel_kernel(ops: &FragmentOps, it: &Interpolants<'_, '_>) -> Option<PixelKernel> {
    let untextured = it.shading.is_none_or(|p| p.shading().texturing.is_none());
    (untextured && it.pixels.is_none())
        .then(|| [scattered::<0> as PixelKernel, scattered::<1>][store::blend_preset(ops) as usize])
}

/// Shade `pixels`, eight at a time: each group's lanes at their own
/// positions, through the untextured pipeline ([`UNTEXTURED`]) the row
/// kernels run — the same operations on the same values at each pixel, so
/// the same bits.
///
/// # Safety
/// As [`kernel`]'s; the pixels lie inside the target and are distinct.
#[target_feature(enable = "avx2,fma,sse4.1")]
unsafe fn scattered<const BLEND: u8>(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    it: &Interpolants<'_, '_>,
    pixels: &[Pixel],
) {
    for group in pixels.chunks(N) {
        let n = group.len();
        // Lanes past the end repeat the first pixel (never live).
        let (mut at, mut x, mut y) = ([0usize; N], [0i32; N], [0i32; N]);
        for l in 0..N {
            let p = group[if l < n { l } else { 0 }];
            (at[l], x[l], y[l]) = (p.index, p.x, p.y);
        }
        let first = group[0];
        let mut g = Group {
            i: first.index,
            px: first.x as i64,
            py: first.y as i64,
            // Exact: pixel coordinates are far below 2²⁴.
            x: I8::from_array(x).to_f32(),
            y: I8::from_array(y).to_f32(),
            live: I8::first(n as i64),
            whole: false,
            scatter: Some(at),
        };
        shade_group::<UNTEXTURED, 0, BLEND>(fb, ops, it, None, &mut g);
    }
}

/// Whether kernels of shape `TEX` read a pixel rectangle's own colours and
/// depths ([`PixelRow`]): the general and the untextured ones, which
/// [`row_kernel`] gives rectangles; the others compile no code for it.
const fn reads_pixel_rows(tex: u8) -> bool {
    tex == 0 || tex == UNTEXTURED
}

/// Whether kernels of shape `TEX` can sample with a level of detail from
/// 2×2 quads, and so start groups on even x, before a run's first pixel.
const fn may_take_quads(tex: u8) -> bool {
    tex == 0 || tex == 3 || tex == UNITS_2D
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
fn depth<const TEX: u8>(it: &Interpolants<'_, '_>, g: &Group) -> F8 {
    if reads_pixel_rows(TEX)
        && let Some(row @ PixelRow { depths: Some(d), .. }) = &it.pixels
    {
        return F8::load(d, row.index(g), g.live);
    }
    plane(it.z, g) + F8::splat(it.z_offset)
}

/// The pipeline on one group, which has a live lane.
#[inline(always)]
fn shade_group<const TEX: u8, const ENV: u8, const BLEND: u8>(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    it: &Interpolants<'_, '_>,
    base: Option<&LevelLanes<'_>>,
    g: &mut Group,
) {
    let tests = ops.depth.is_some() || ops.stencil.is_some();
    let z = if tests { depth::<TEX>(it, g) } else { F8::splat(0.0) };
    match ops.alpha {
        None if tests => {
            ops.test_group(fb, g, z);
            if !g.live.any() {
                return;
            }
        }
        Some(_) if tests && ops.failed_tests_change_nothing() => {
            // The tests asked first, nothing written: a fragment that would
            // fail them changes nothing, so its colour (texturing) is not
            // needed. They run again, with their writes, after the alpha test.
            g.live = ops.group_would_pass(fb, g, z);
            if !g.live.any() {
                return;
            }
        }
        _ => {}
    }
    let c = color::<TEX, ENV>(it, base, g);
    if let Some(a) = ops.alpha {
        g.live = g.live & compare(a.func, alpha_unorm8(c[3]), I8::splat(a.reference as i32));
        if tests {
            ops.test_group(fb, g, z);
        }
        if !g.live.any() {
            return;
        }
    }
    if let Some(counter) = fb.samples_passed {
        counter.fetch_add(u64::from(g.live.bits().count_ones()), std::sync::atomic::Ordering::Relaxed);
    }
    ops.write_group::<BLEND>(fb, g, &c);
}

/// The fragment colours of the group: the primary colour (and the
/// secondary, which the rasterizer fits only when the draw adds it)
/// interpolated, textured and fogged, the secondary colour added.
#[inline(always)]
fn color<const TEX: u8, const ENV: u8>(it: &Interpolants<'_, '_>, base: Option<&LevelLanes<'_>>, g: &Group) -> [F8; 4] {
    let cp = it.colors;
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
    let primary: [F8; 4] = match &it.pixels {
        Some(row @ PixelRow { colors: Some(c), .. }) if reads_pixel_rows(TEX) => F8::load_rgba(c, row.index(g), g.live),
        _ => each!(4, |k| at(cp, &cp.color[k], g, inv_w)),
    };
    #[allow(clippy::manual_map)] // a closure given to `map` was outlined, without AVX2
    let secondary: Option<[F8; 4]> = match cp.secondary {
        Some(s) => Some(each!(4, |k| at(cp, &s[k], g, inv_w))),
        None => None,
    };
    match it.shading {
        Some(tc) => tc.shade_lanes::<TEX, ENV>(&primary, secondary.as_ref(), base, g),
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

/// The pipeline against the one-at-a-time path (`FragmentOps::shade`, as the
/// triangle rasterizer calls it), bit for bit, over random fragment states,
/// planes and buffer contents.
#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use crate::raster::fragment::{AlphaTest, Blend, ColorOp, DepthOp, StencilOp};
    use crate::raster::framebuffer::Framebuffer;
    use crate::raster::setup::{PlaneSetup, ScreenVertex, Varyings};
    use crate::raster::shading::Shading;
    use crate::state::enums::{BlendEquation, BlendFactor, CompareFunc, LogicOp, StencilAction};
    use crate::state::fog::{Fog, FogMode, FogStage};
    use crate::texture::env::{CombineFn, Combiner, EnvMode, Operand, Source, TexEnv};
    use crate::texture::sample::Sampler;
    use crate::texture::stage::{Texturing, UnitStage};
    use crate::texture::{BaseFormat, Filter, Image, Target as TextureTarget, TextureObject, Wrap};
    use std::sync::Arc;

    /// A small deterministic generator (xorshift).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 16) as u32
        }
        fn below(&mut self, n: u32) -> u32 {
            self.next() % n
        }
        fn coin(&mut self) -> bool {
            self.below(2) == 0
        }
        fn range(&mut self, lo: f32, hi: f32) -> f32 {
            lo + (hi - lo) * (self.next() as f32 / u32::MAX as f32 * 65536.0).fract()
        }
        fn pick<T: Copy>(&mut self, of: &[T]) -> T {
            of[self.below(of.len() as u32) as usize]
        }
    }

    const FUNCS: [CompareFunc; 8] = [
        CompareFunc::Never,
        CompareFunc::Less,
        CompareFunc::Equal,
        CompareFunc::Lequal,
        CompareFunc::Greater,
        CompareFunc::Notequal,
        CompareFunc::Gequal,
        CompareFunc::Always,
    ];
    const ACTIONS: [StencilAction; 8] = [
        StencilAction::Keep,
        StencilAction::Zero,
        StencilAction::Replace,
        StencilAction::Incr,
        StencilAction::Decr,
        StencilAction::Invert,
        StencilAction::IncrWrap,
        StencilAction::DecrWrap,
    ];
    const FACTORS: [BlendFactor; 15] = [
        BlendFactor::Zero,
        BlendFactor::One,
        BlendFactor::SrcColor,
        BlendFactor::OneMinusSrcColor,
        BlendFactor::SrcAlpha,
        BlendFactor::OneMinusSrcAlpha,
        BlendFactor::DstAlpha,
        BlendFactor::OneMinusDstAlpha,
        BlendFactor::DstColor,
        BlendFactor::OneMinusDstColor,
        BlendFactor::SrcAlphaSaturate,
        BlendFactor::ConstantColor,
        BlendFactor::OneMinusConstantColor,
        BlendFactor::ConstantAlpha,
        BlendFactor::OneMinusConstantAlpha,
    ];
    const EQUATIONS: [BlendEquation; 5] = [
        BlendEquation::Add,
        BlendEquation::Subtract,
        BlendEquation::ReverseSubtract,
        BlendEquation::Min,
        BlendEquation::Max,
    ];
    const LOGIC: [LogicOp; 6] =
        [LogicOp::Xor, LogicOp::Nand, LogicOp::OrReverse, LogicOp::Invert, LogicOp::Set, LogicOp::Copy];

    fn random_ops(r: &mut Rng) -> FragmentOps {
        let depth = r.coin().then(|| DepthOp { func: r.pick(&FUNCS), write: r.coin() });
        let stencil = r.coin().then(|| StencilOp {
            func: r.pick(&FUNCS),
            reference: r.below(256) as u8,
            mask: r.pick(&[0xff, 0x0f, 0x81]),
            // Half the time keeping the value on stencil and depth failure, as
            // lets the tests be asked before the alpha test.
            ops: if r.coin() {
                [StencilAction::Keep, StencilAction::Keep, r.pick(&ACTIONS)]
            } else {
                [r.pick(&ACTIONS), r.pick(&ACTIONS), r.pick(&ACTIONS)]
            },
            write_mask: r.pick(&[0xff, 0xf0, 0x03]),
        });
        let alpha = r.coin().then(|| AlphaTest { func: r.pick(&FUNCS), reference: r.below(256), coverage: None });
        let color_op = match r.below(3) {
            0 => ColorOp::Replace,
            1 if r.below(3) == 0 => ColorOp::Blend(Blend {
                constant: [r.below(256) as u8, r.below(256) as u8, r.below(256) as u8, r.below(256) as u8],
                ..store::ALPHA_BLEND
            }),
            1 => ColorOp::Blend(Blend {
                factors: [r.pick(&FACTORS), r.pick(&FACTORS), r.pick(&FACTORS), r.pick(&FACTORS)],
                equations: [r.pick(&EQUATIONS), r.pick(&EQUATIONS)],
                constant: [r.below(256) as u8, r.below(256) as u8, r.below(256) as u8, r.below(256) as u8],
            }),
            _ => ColorOp::Logic(r.pick(&LOGIC)),
        };
        let color_mask = if r.coin() { [true; 4] } else { [r.coin(), r.coin(), r.coin(), r.coin()] };
        let polygon_stipple = (r.below(4) == 0).then(|| std::array::from_fn(|_| r.next() | r.next() << 16));
        let ops = FragmentOps {
            alpha,
            stencil,
            depth,
            color_op,
            color_mask,
            opaque: r.below(4) == 0,
            add_secondary: r.coin(),
            polygon_offset: None,
            polygon_stipple,
            wide: None,
        };
        assert!(ops.takes_lanes(), "no coverage, AVX2 host");
        ops
    }

    const FILTERS: [Filter; 6] = [
        Filter::Nearest,
        Filter::Linear,
        Filter::NearestMipmapNearest,
        Filter::LinearMipmapNearest,
        Filter::NearestMipmapLinear,
        Filter::LinearMipmapLinear,
    ];
    const WRAPS: [Wrap; 5] = [Wrap::Repeat, Wrap::ClampToEdge, Wrap::Clamp, Wrap::ClampToBorder, Wrap::MirroredRepeat];
    const ENVS: [EnvMode; 6] =
        [EnvMode::Modulate, EnvMode::Replace, EnvMode::Decal, EnvMode::Blend, EnvMode::Add, EnvMode::Combine];
    const COMBINE_FNS: [CombineFn; 8] = [
        CombineFn::Replace,
        CombineFn::Modulate,
        CombineFn::Add,
        CombineFn::AddSigned,
        CombineFn::Interpolate,
        CombineFn::Subtract,
        CombineFn::Dot3Rgb,
        CombineFn::Dot3Rgba,
    ];
    const SOURCES: [Source; 5] =
        [Source::Texture, Source::TextureUnit(0), Source::Constant, Source::PrimaryColor, Source::Previous];
    const OPERANDS: [Operand; 4] = [Operand::Color, Operand::OneMinusColor, Operand::Alpha, Operand::OneMinusAlpha];

    /// A `GL_COMBINE` half: any function (the dot products for RGB only),
    /// sources, operands (alpha's of the alpha kind) and scale.
    fn random_combiner(r: &mut Rng, rgb: bool) -> Combiner {
        Combiner {
            func: r.pick(if rgb { &COMBINE_FNS } else { &COMBINE_FNS[..6] }),
            sources: [r.pick(&SOURCES), r.pick(&SOURCES), r.pick(&SOURCES)],
            operands: std::array::from_fn(|_| r.pick(if rgb { &OPERANDS } else { &OPERANDS[2..] })),
            scale: r.pick(&[1.0, 2.0, 4.0]),
        }
    }

    /// A complete 1D, 2D, 3D, rectangle or cube-map texture of random size, texels,
    /// filters and wraps (the 8-bit path in lanes for REPEAT /
    /// CLAMP_TO_EDGE, the one-at-a-time float path for the others), with a
    /// full mipmap chain but for rectangles.
    fn random_sampler(r: &mut Rng) -> Sampler {
        let target = r.pick(&[
            TextureTarget::Texture1D,
            TextureTarget::Texture2D,
            TextureTarget::Texture2D,
            TextureTarget::Texture3D,
            TextureTarget::Rectangle,
            TextureTarget::CubeMap,
        ]);
        let dims = target.dims();
        let mut size = [1usize << r.below(6), 1, 1];
        if target == TextureTarget::CubeMap {
            size[1] = size[0];
        } else if dims >= 2 {
            size[1] = 1 << r.below(6);
        }
        if dims == 3 {
            size[2] = 1 << r.below(4);
        }
        let mut texture = TextureObject { target: Some(target), params: target.initial_params(), ..Default::default() };
        let faces = if target == TextureTarget::CubeMap { 6 } else { 1 };
        // Half the 2D textures hold depth (a shadow map): values on a coarse
        // grid, so that some equal the reference.
        let depth = target == TextureTarget::Texture2D && r.coin();
        for level in 0.. {
            let [width, height, slices] = size;
            for face in 0..faces {
                let count = width * height * slices;
                let (base, internal_format, border) =
                    if depth { (BaseFormat::Depth(24), 0x1902, 0) } else { (BaseFormat::Rgba, 0x1908, 0) };
                let depth: Vec<f32> =
                    if depth { (0..count).map(|_| r.below(9) as f32 / 8.0).collect() } else { vec![] };
                let texels: Vec<[u8; 4]> = if depth.is_empty() {
                    (0..count).map(|_| [0, 8, 16, 24].map(|b| (r.next() >> b) as u8)).collect()
                } else {
                    depth.iter().map(|&d| [(d * 255.0) as u8, (d * 255.0) as u8, (d * 255.0) as u8, 255]).collect()
                };
                let image = Image { width, height, slices, internal_format, base, border, texels, depth };
                texture.set_level(TextureObject::slot(face, level), image);
            }
            if size == [1, 1, 1] || target == TextureTarget::Rectangle {
                break;
            }
            size = size.map(|n| (n / 2).max(1));
        }
        let rectangle = target == TextureTarget::Rectangle;
        texture.params.min_filter = r.pick(if rectangle { &FILTERS[..2] } else { &FILTERS });
        texture.params.mag_filter = r.pick(&FILTERS[..2]);
        let wraps = if rectangle { &WRAPS[1..4] } else { &WRAPS };
        texture.params.wrap = [r.pick(wraps), r.pick(wraps), r.pick(wraps)];
        texture.params.border_color = [r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0)];
        texture.params.lod_bias = if r.coin() { 0.0 } else { r.range(-1.5, 1.5) };
        if depth && r.below(4) != 0 {
            // Mostly as shadow maps are sampled (their path in lanes): one
            // level and filter, edge clamping.
            texture.params.min_filter = r.pick(&FILTERS[..2]);
            texture.params.mag_filter = texture.params.min_filter;
            texture.params.wrap = [Wrap::ClampToEdge; 3];
        }
        if depth {
            texture.params.compare = r.below(4) != 0;
            texture.params.compare_func = r.pick(&FUNCS);
            texture.params.depth_mode = r.pick(&[BaseFormat::Luminance, BaseFormat::Intensity, BaseFormat::Alpha]);
        }
        let levels = texture.complete_levels(target).expect("a full chain");
        Sampler::new(Arc::new(texture), target, levels, 0.0)
    }

    /// A 2D texture of a shape with kernels of its own (`texture_shape`):
    /// RGBA or RGB texels with REPEAT or CLAMP_TO_EDGE wraps, at one filter or
    /// mipmapped; or a shadow map (one level and filter, CLAMP_TO_EDGE,
    /// compared or not).
    fn random_kernel_sampler(r: &mut Rng) -> Sampler {
        let target = TextureTarget::Texture2D;
        let mut texture = TextureObject { target: Some(target), params: target.initial_params(), ..Default::default() };
        let kind = r.below(3);
        let (base, internal_format) = match (kind, r.coin()) {
            (2, _) => (BaseFormat::Depth(24), 0x1902),
            (_, true) => (BaseFormat::Rgba, 0x1908),
            (_, false) => (BaseFormat::Rgb, 0x1907),
        };
        let mut size = [1usize << r.below(6), 1 << r.below(6)];
        for level in 0.. {
            let [width, height] = size;
            let depth: Vec<f32> =
                if kind == 2 { (0..width * height).map(|_| r.below(9) as f32 / 8.0).collect() } else { vec![] };
            let texels = (0..width * height)
                .map(|k| match base {
                    BaseFormat::Depth(_) => [(depth[k] * 255.0) as u8; 4],
                    BaseFormat::Rgb => [r.next() as u8, (r.next() >> 8) as u8, (r.next() >> 16) as u8, 255],
                    _ => [0, 8, 16, 24].map(|b| (r.next() >> b) as u8),
                })
                .collect();
            let image = Image { width, height, slices: 1, internal_format, base, border: 0, texels, depth };
            texture.set_level(TextureObject::slot(0, level), image);
            if kind != 1 || size == [1, 1] {
                break;
            }
            size = size.map(|n| (n / 2).max(1));
        }
        let filter = r.pick(&FILTERS[..2]);
        texture.params.mag_filter = filter;
        texture.params.min_filter = if kind == 1 { r.pick(&FILTERS[2..]) } else { filter };
        let wraps: &[Wrap] = if kind == 2 { &[Wrap::ClampToEdge] } else { &[Wrap::Repeat, Wrap::ClampToEdge] };
        texture.params.wrap = [r.pick(wraps), r.pick(wraps), r.pick(wraps)];
        texture.params.lod_bias = if r.coin() { 0.0 } else { r.range(-1.5, 1.5) };
        if kind == 2 {
            texture.params.compare = r.below(4) != 0;
            texture.params.compare_func = r.pick(&FUNCS);
            texture.params.depth_mode = r.pick(&[BaseFormat::Luminance, BaseFormat::Intensity]);
        }
        let levels = texture.complete_levels(target).expect("a full chain");
        Sampler::new(Arc::new(texture), target, levels, 0.0)
    }

    /// One or two texture units, each with a random environment; a third of
    /// the time one unit of a shape with kernels of its own, a third units
    /// of 2D textures in fixed point (the [`UNITS_2D`] kernels when none is
    /// a shadow map).
    fn random_texturing(r: &mut Rng) -> Texturing {
        match r.below(3) {
            0 => {
                let sampler = random_kernel_sampler(r);
                let base = match sampler.texture.level(0).expect("level 0").base {
                    BaseFormat::Depth(_) => sampler.texture.params.depth_mode,
                    base => base,
                };
                let env = TexEnv {
                    mode: r.pick(&[EnvMode::Modulate, EnvMode::Replace, EnvMode::Decal]),
                    ..Default::default()
                };
                let (rgb, alpha) = env.derived(base);
                let constant = [r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0)];
                // Unit 1 sometimes: the kernel reads the unit's own texel whatever its number.
                let unit = r.below(2) as usize;
                Texturing { units: vec![UnitStage::new(unit, sampler, rgb, alpha, constant)] }
            }
            kind => Texturing {
                units: (0..1 + r.below(2) as usize)
                    .map(|unit| {
                        let sampler = if kind == 1 { random_kernel_sampler(r) } else { random_sampler(r) };
                        random_unit(r, unit, sampler)
                    })
                    .collect(),
            },
        }
    }

    /// Unit `unit` sampling `sampler` through a random environment.
    fn random_unit(r: &mut Rng, unit: usize, sampler: Sampler) -> UnitStage {
        let mode = r.pick(&ENVS);
        let env = if mode == EnvMode::Combine {
            TexEnv { mode, rgb: random_combiner(r, true), alpha: random_combiner(r, false), ..Default::default() }
        } else {
            TexEnv { mode, ..Default::default() }
        };
        let (rgb, alpha) = env.derived(BaseFormat::Rgba);
        let constant = [r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0)];
        UnitStage::new(unit, sampler, rgb, alpha, constant)
    }

    fn random_plane(r: &mut Rng, lo: f32, hi: f32) -> Plane {
        Plane { a0: r.range(lo, hi), dadx: r.range(-0.05, 0.05), dady: r.range(-0.05, 0.05) }
    }

    fn random_framebuffer(r: &mut Rng, w: usize, h: usize) -> Framebuffer {
        let mut fb = Framebuffer::new(w, h);
        let t = fb.target();
        for p in t.color.iter_mut() {
            *p = [r.below(256) as u8, r.below(256) as u8, r.below(256) as u8, r.below(256) as u8];
        }
        for d in t.depth.iter_mut() {
            *d = r.below(1 << 24);
        }
        for s in t.stencil.iter_mut() {
            *s = r.below(256) as u8;
        }
        fb
    }

    #[target_feature(enable = "fma,sse4.1")]
    fn one_at_a_time(
        fb: &mut Target<'_>,
        ops: &FragmentOps,
        it: &Interpolants<'_, '_>,
        row: usize,
        py: i64,
        run: (i64, i64),
    ) {
        let stipple = ops.polygon_stipple.map(|p| p[(fb.height() - 1 - py as usize) % 32]);
        for px in run.0..=run.1 {
            if stipple.is_some_and(|bits| bits >> (px % 32) & 1 == 0) {
                continue;
            }
            let (i, fx, fy) = (row + px as usize, px as f32, py as f32);
            let z = it.z.at_with::<true>(fx, fy) + it.z_offset;
            match it.shading {
                Some(tc) => ops.shade(fb, i, z, || tc.shade::<true>(it.colors, px, py)),
                None => ops.shade(fb, i, z, || it.colors.at::<true>(fx, fy)),
            }
        }
    }

    /// The pipeline exists only on hosts with AVX2, FMA and SSE4.1.
    fn pipeline_exists() -> bool {
        crate::simd::host_has_avx2_fma() && std::arch::is_x86_feature_detected!("sse4.1")
    }

    fn random_fog(r: &mut Rng) -> Fog {
        Fog {
            enabled: true,
            mode: r.pick(&[FogMode::Linear, FogMode::Exp, FogMode::Exp2]),
            density: r.range(0.1, 2.0),
            start: r.range(-1.0, 1.0),
            end: r.range(1.5, 4.0),
            color: [r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0), 1.0],
            index: 0.0,
            from_coord: false,
        }
    }

    #[test]
    fn pipeline_is_the_one_at_a_time_path_bit_for_bit() {
        if !pipeline_exists() {
            return;
        }
        let (w, h) = (37, 9);
        let mut r = Rng(0x9e37_79b9_7f4a_7c15);
        // Cases per kernel of its own: [TEX - 1][ENV], and with the preset blend.
        let (mut specialised, mut blended) = ([[0; 5]; UNITS_2D as usize], 0);
        for case in 0..8000 {
            let ops = random_ops(&mut r);
            let flat = r.below(4) == 0;
            // Affine (orthographic, q = 1) a quarter of the time: 1/w = 1, unprojected coordinates.
            let affine = r.below(4) == 0;
            let unit_w = affine || r.below(3) == 0;
            let wplane = if unit_w { Plane::constant(1.0) } else { random_plane(&mut r, 0.5, 2.0) };
            let color: [Plane; 4] = std::array::from_fn(|_| random_plane(&mut r, -0.3, 1.3));
            let secondary = ops.add_secondary.then(|| std::array::from_fn(|_| random_plane(&mut r, -0.2, 0.6)));
            let colors = ColorPlanes::new(color, secondary, wplane, flat);
            let z = random_plane(&mut r, -0.2, 1.2);
            let z_offset = if r.coin() { 0.0 } else { r.range(-0.01, 0.01) };
            // Fog over a triangle's planes, for some cases.
            let fog = random_fog(&mut r);
            // Textured in a third of the cases, over coordinates spanning from
            // a fraction of a texel per pixel to several (magnified, minified).
            let texturing = (r.below(3) == 0).then(|| random_texturing(&mut r));
            let fog = if texturing.is_none() || r.coin() { FogStage::new(&fog) } else { None };
            let shading = Shading { texturing, fog, coverage: None };
            let sv = |x: f32, y: f32, oow: f32| ScreenVertex { x, y, oow, ..Default::default() };
            let mut oow = || if affine { 1.0 } else { r.range(0.5, 1.0) };
            let v = [sv(0.0, 0.0, 1.0), sv(40.0, 2.0, oow()), sv(5.0, 12.0, oow())];
            let spread = r.range(0.05, 6.0);
            let var: [Varyings; 3] = std::array::from_fn(|_| Varyings {
                tex: std::array::from_fn(|_| {
                    let q = if affine { 1.0 } else { r.range(0.5, 1.5) };
                    [r.range(-spread, spread), r.range(-spread, spread), r.range(0.0, 1.0), q]
                }),
                fog: r.range(0.0, 5.0),
            });
            let setup = PlaneSetup::new(&v[0], &v[1], &v[2]);
            let planes =
                FragmentPlanes::triangle(&shading, &setup, [&v[0], &v[1], &v[2]], [&var[0], &var[1], &var[2]], wplane);
            let shaded = shading.texturing.is_some() || r.coin();
            let it =
                Interpolants { z: &z, z_offset, colors: &colors, shading: shaded.then_some(&planes), pixels: None };
            if let Some((tex, env)) = texture_shape(&it) {
                specialised[tex as usize - 1][env as usize] += 1;
            }
            blended += store::blend_preset(&ops) as usize;
            let mut a = random_framebuffer(&mut Rng(case + 1), w, h);
            let mut b = a.clone();
            // A batch of one to four rows' runs.
            let runs: Vec<Run> = (0..1 + r.below(4))
                .map(|_| {
                    let py = r.below(h as u32) as i64;
                    let xl = r.below(w as u32) as i64;
                    let xr = (xl + r.below(w as u32) as i64).min(w as i64 - 1);
                    Run { row: a.index(0, py as usize), py, xl, xr }
                })
                .collect();
            // SAFETY: the host has AVX2, FMA and SSE4.1 (checked above).
            unsafe {
                // Through the kernel a rasterizer would take.
                row_kernel(&ops, &it)(&mut a.target(), &ops, ops.polygon_stipple.as_ref(), &it, &runs);
                for run in &runs {
                    one_at_a_time(&mut b.target(), &ops, &it, run.row, run.py, (run.xl, run.xr));
                }
            }
            let (ta, tb) = (a.target(), b.target());
            assert!(ta.color == tb.color, "colour differs in case {case}: {ops:?}");
            assert!(ta.depth == tb.depth, "depth differs in case {case}: {ops:?}");
            assert!(ta.stencil == tb.stencil, "stencil differs in case {case}: {ops:?}");
        }
        // Every kernel of its own was held to the same bits, dozens of times.
        for (tex, counts) in specialised.iter().enumerate().take(4) {
            for (env, &n) in counts.iter().enumerate().skip(1) {
                assert!(n >= 10, "kernel (TEX {}, ENV {env}) ran {n} cases: {specialised:?}", tex + 1);
            }
        }
        let units_2d = specialised[UNITS_2D as usize - 1][0];
        assert!(units_2d >= 100, "the UNITS_2D kernels ran {units_2d} cases");
        assert!(blended >= 100, "the preset blend ran {blended} cases");
    }

    #[test]
    fn pixel_rectangles_are_the_one_at_a_time_path_bit_for_bit() {
        use crate::raster::pixels::{PixelWriter, RowValues};
        use crate::raster::triangle::DrawRegion;
        use crate::texture::MAX_TEXTURE_UNITS;
        if !pipeline_exists() {
            return;
        }
        let (w, h) = (37, 9);
        let mut r = Rng(0x2545_f491_4f6c_dd1d);
        let mut kinds = [0; 3];
        for case in 0..4000 {
            // As `Context::pixel_ops` makes them: no secondary colour, no stipple.
            let ops = FragmentOps { add_secondary: false, polygon_stipple: None, ..random_ops(&mut r) };
            let fog = random_fog(&mut r);
            let texturing = (r.below(3) == 0).then(|| random_texturing(&mut r));
            let fog = if r.coin() { FogStage::new(&fog) } else { None };
            let shading = Shading { texturing, fog, coverage: None };
            let shaded = shading.texturing.is_some() || shading.fog.is_some();
            let texcoords: [[f32; 4]; MAX_TEXTURE_UNITS] =
                std::array::from_fn(|_| [r.range(-3.0, 3.0), r.range(-3.0, 3.0), r.range(0.0, 1.0), r.range(0.5, 1.5)]);
            let fog_coord = r.range(0.0, 5.0);
            // The whole window or a scissored part of it.
            let region = if r.coin() {
                DrawRegion { x0: 0, y0: 0, x1: w as i32, y1: h as i32 }
            } else {
                let (x0, y0) = (r.below(10) as i32, r.below(4) as i32);
                DrawRegion {
                    x0,
                    y0,
                    x1: x0 + 1 + r.below(w as u32 - x0 as u32) as i32,
                    y1: h as i32 - r.below(3) as i32,
                }
            };
            let mut a = random_framebuffer(&mut Rng(case + 1), w, h);
            let mut b = a.clone();
            let lanes = PixelWriter::new(&a, ops, region, shaded.then_some(&shading), &texcoords, fog_coord);
            let scalar =
                PixelWriter::new(&b, ops, region, shaded.then_some(&shading), &texcoords, fog_coord).one_at_a_time();
            // Partly outside the window at times.
            let (x0, y) = (r.below(w as u32 + 8) as i32 - 6, r.below(h as u32 + 2) as i32 - 1);
            let len = 1 + r.below(45) as usize;
            let kind = r.below(3) as usize;
            kinds[kind] += 1;
            let color = [r.range(-0.2, 1.2), r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0)];
            let z = r.range(-0.1, 1.1);
            match kind {
                0 => {
                    let colors: Vec<[f32; 4]> = (0..len)
                        .map(|_| [r.range(-0.2, 1.2), r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0)])
                        .collect();
                    lanes.row(&mut a.target(), x0, y, RowValues::Colors(&colors, z));
                    scalar.row(&mut b.target(), x0, y, RowValues::Colors(&colors, z));
                }
                1 => {
                    let depths: Vec<f32> = (0..len).map(|_| r.range(0.0, 1.0)).collect();
                    lanes.row(&mut a.target(), x0, y, RowValues::Depths(&depths, color));
                    scalar.row(&mut b.target(), x0, y, RowValues::Depths(&depths, color));
                }
                _ => {
                    // A bitmap of up to two 32-pixel tiles each way.
                    let size = (1 + r.below(40) as usize, 1 + r.below(40) as usize);
                    let bits: Vec<bool> = (0..size.0 * size.1).map(|_| r.below(3) != 0).collect();
                    let bit = |i: usize, j: usize| bits[j * size.0 + i];
                    let at = (x0, y - r.below(12) as i32);
                    lanes.bitmap(&mut a.target(), at, size, bit, z, color);
                    scalar.bitmap(&mut b.target(), at, size, bit, z, color);
                }
            }
            let (ta, tb) = (a.target(), b.target());
            assert!(ta.color == tb.color, "colour differs in case {case} (kind {kind}): {ops:?}");
            assert!(ta.depth == tb.depth, "depth differs in case {case} (kind {kind}): {ops:?}");
            assert!(ta.stencil == tb.stencil, "stencil differs in case {case} (kind {kind}): {ops:?}");
        }
        assert!(kinds.iter().all(|&n| n > 1000), "each kind of rectangle, many times: {kinds:?}");
    }
}
