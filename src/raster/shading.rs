//! The per-fragment colour work a draw may need beyond interpolation: the
//! texture units (their coordinates as planes of s/w, t/w, r/w, q/w,
//! perspective-divided at each fragment as llvmpipe's interpolation does,
//! `a · rcp(w)`, then projected by q, `s · rcp(q)`, the lowered `TXP`, with
//! the level of detail from the fragment's 2×2 quad), the secondary colour's
//! sum, then fog (its coordinate interpolated the same way). A draw that
//! needs none of it has no [`Shading`] and pays nothing.

#[cfg(target_arch = "x86_64")]
use super::fragment::lanes::{F8, Group, N, each, plane, plane_at};
use super::setup::{ColorPlanes, Plane, PlaneSetup, ScreenVertex, Varyings};
use crate::state::State;
use crate::state::fog::FogStage;
#[cfg(target_arch = "x86_64")]
use crate::texture::env::{InputLanes, apply_lanes};
#[cfg(target_arch = "x86_64")]
use crate::texture::sample::{LanePath, LevelLanes, LodLanes};
use crate::texture::sample::{Lod, Sampler};
use crate::texture::stage::Texturing;
use crate::texture::{MAX_TEXTURE_UNITS, Textures};

/// Texturing and fog of one draw.
#[derive(Clone, Debug)]
pub struct Shading {
    /// The texture units sampled.
    pub texturing: Option<Texturing>,
    /// Fog.
    pub fog: Option<FogStage>,
    /// The coverage of a smooth line or point ([`crate::raster::smooth`]),
    /// last: only its quads have one.
    pub coverage: Option<CoverageStage>,
}

/// How a smooth primitive's coverage changes a fragment's alpha, from the
/// four values its quad's vertices carry in an unused texture-coordinate slot
/// (perspective-interpolated like them): the draw module's aaline and aapoint
/// fragment shaders as NIR lowers them (`nir_lower_aaline_fs`,
/// `nir_lower_aapoint_fs`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoverageStage {
    /// Which of [`Varyings::tex`] holds the values.
    pub slot: usize,
    /// Of a line or of a point.
    pub kind: Coverage,
}

/// See [`CoverageStage`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Coverage {
    /// (x, y, z, w): the distances across and along the line, each against
    /// its half extent; alpha times `sat(y − |x|) · sat(w − |z|)`.
    Line,
    /// (x, y, k, 1): (x, y) on the point's disc of radius 1, k = (1 − 1/r)²
    /// (each value interpolated, the 1 too). Outside the disc (d = x² + y²
    /// beyond the interpolated 1) the fragment is discarded; where d ≤ k
    /// alpha is multiplied by (1 − d)/(1 − k) ≥ 1, elsewhere by 1 — the
    /// comparison the NIR lowering has the wrong way round, so llvmpipe's
    /// smooth points are hard-edged discs.
    Point,
}

impl Coverage {
    /// The fragment's alpha `a` (after fog, clamped as the shader's output
    /// is) changed by the interpolated values `v`.
    #[inline(always)]
    pub fn alpha(self, a: f32, v: [f32; 4]) -> f32 {
        // fsat: min(max(x, 0), 1), NaN to 0 (`clamp` would keep a NaN).
        #[allow(clippy::manual_clamp)]
        let sat = |x: f32| x.max(0.0).min(1.0);
        let a = sat(a);
        match self {
            Coverage::Line => a * (sat(v[1] + -v[0].abs()) * sat(v[3] + -v[2].abs())),
            Coverage::Point => {
                let (k, one, d) = (v[2], v[3], v[0] * v[0] + v[1] * v[1]);
                let cov = (1.0 / (one + -k)) * (one + -d);
                a * if k >= d { cov } else { one }
            }
        }
    }

    /// The fragment is discarded (outside a point's disc).
    #[inline(always)]
    pub fn discards(self, v: [f32; 4]) -> bool {
        match self {
            Coverage::Line => false,
            Coverage::Point => v[3] < v[0] * v[0] + v[1] * v[1],
        }
    }
}

impl Shading {
    /// The shading of a draw under `state`, `None` when it needs none.
    pub fn new(state: &State, textures: &Textures) -> Option<Shading> {
        let texturing = Texturing::new(state, textures);
        let fog = FogStage::new(&state.fog);
        (texturing.is_some() || fog.is_some()).then_some(Shading { texturing, fog, coverage: None })
    }

    /// A texture-coordinate slot no unit of the draw samples (`None` when
    /// all are: a smooth primitive is then drawn aliased).
    pub fn free_slot(shading: Option<&Shading>) -> Option<usize> {
        let used =
            |u: usize| shading.and_then(|s| s.texturing.as_ref()).is_some_and(|t| t.units.iter().any(|s| s.unit == u));
        (0..MAX_TEXTURE_UNITS).find(|&u| !used(u))
    }

    /// The units sampled (none without texturing).
    pub fn units(&self) -> usize {
        self.texturing.as_ref().map_or(0, |t| t.units.len())
    }
}

/// A 2×2 quad (its top-left pixel) and its level of detail.
type QuadLod = ((i64, i64), Lod);

/// The planes of one primitive's texture and fog coordinates.
pub struct FragmentPlanes<'a> {
    shading: &'a Shading,
    /// (s, t, r, q) planes per unit stage, over 1/w.
    planes: [[Plane; 4]; MAX_TEXTURE_UNITS],
    /// The fog coordinate over 1/w.
    fog: Plane,
    /// The smooth primitive's coverage values over 1/w (see [`CoverageStage`]).
    coverage: [Plane; 4],
    w: Plane,
    unit_w: bool,
    /// Per unit stage: 1/w is 1 and q the constant 1, so the projected
    /// (s, t, r) are the planes' own values (`s · 1 · (1 / 1)` is `s`):
    /// no division by q in lanes.
    unprojected: [bool; MAX_TEXTURE_UNITS],
    needs_lod: bool,
    /// The last 2×2 quad's level of detail per unit stage (all four of its
    /// pixels take the same one, except on mipmapped cube maps): the row
    /// loop visits a quad's two pixels of a row one after the other.
    quad_lod: [std::cell::Cell<Option<QuadLod>>; MAX_TEXTURE_UNITS],
}

impl<'a> FragmentPlanes<'a> {
    /// The planes of a triangle (vertices in setup order).
    pub fn triangle(
        shading: &'a Shading,
        setup: &PlaneSetup,
        v: [&ScreenVertex; 3],
        var: [&Varyings; 3],
        w: Plane,
    ) -> Self {
        Self::fitted(shading, w, &v, &var, |a| setup.plane(a(0), a(1), a(2)))
    }

    /// The planes of a line, fitted by `plane` from its two vertices.
    pub fn line(
        shading: &'a Shading,
        ends: [&ScreenVertex; 2],
        var: [&Varyings; 2],
        w: Plane,
        plane: impl Fn(f32, f32) -> Plane,
    ) -> Self {
        Self::fitted(shading, w, &ends, &var, |attr| plane(attr(0), attr(1)))
    }

    /// The constant planes of a point: each value times its 1/w, over a
    /// constant 1/w (`point_persp_coeff`).
    pub fn point(shading: &'a Shading, v: &ScreenVertex, var: &Varyings) -> Self {
        Self::fitted(shading, Plane::constant(v.oow), &[v], &[var], |attr| Plane::constant(attr(0)))
    }

    /// The planes of a point sprite (`GL_POINT_SPRITE`) `fixed_width`
    /// 256ths of a pixel wide: [`FragmentPlanes::point`]'s, but the units
    /// whose bit is set in `coord_replace` (`GL_COORD_REPLACE`, a bit per
    /// texture unit) take llvmpipe's sprite coordinates (`texcoord_coef` in
    /// lp_setup_point.c, upper-left origin): s from 0 at the square's left
    /// to 1 at its right, t from 0 at its top, r 0, q 1, each times 1/w as a
    /// perspective-interpolated input is. The texture matrix does not apply.
    pub fn sprite(shading: &'a Shading, v: &ScreenVertex, var: &Varyings, coord_replace: u8, fixed_width: i32) -> Self {
        let mut planes = Self::point(shading, v, var);
        let Some(t) = &shading.texturing else { return planes };
        let w0 = v.oow;
        let step = 256.0 / fixed_width as f32;
        let (x0, y0) = (v.x - 0.5, v.y - 0.5);
        // `0.5 - (dadx * x0 + dady * y0)`, the other step 0; the 0.5 is C's
        // double, so the difference is rounded once, from double.
        let a0 = |along: f32, across: f32| (0.5 - (step * along + 0.0 * across) as f64) as f32 * w0;
        let s = Plane { a0: a0(x0, y0), dadx: step * w0, dady: 0.0 * w0 };
        let t_plane = Plane { a0: a0(y0, x0), dadx: 0.0 * w0, dady: step * w0 };
        for (k, u) in t.units.iter().enumerate() {
            if coord_replace >> u.unit & 1 == 1 {
                planes.planes[k] = [s, t_plane, Plane::constant(0.0), Plane::constant(w0)];
                planes.unprojected[k] = planes.unit_w;
            }
        }
        planes
    }

    /// The constant planes of a pixel rectangle: the raster position's
    /// projected coordinates `coords` by unit stage and its fog coordinate,
    /// over 1/w = 1 and q = 1 (so the lanes take them as they are, with no
    /// division), and no level of detail (no derivatives: magnification).
    pub fn rect(shading: &'a Shading, coords: &[[f32; 3]; MAX_TEXTURE_UNITS], fog: f32) -> Self {
        let planes = coords.map(|[s, t, r]| [s, t, r, 1.0].map(Plane::constant));
        let (fog, w) = (Plane::constant(fog), Plane::constant(1.0));
        let unprojected = [true; MAX_TEXTURE_UNITS];
        FragmentPlanes {
            shading,
            planes,
            fog,
            coverage: Default::default(),
            w,
            unit_w: true,
            unprojected,
            needs_lod: false,
            quad_lod: Default::default(),
        }
    }

    /// Fit every plane over the vertices `v` (their varyings `var`) with
    /// `fit`, which takes an attribute's value·(1/w) at vertex i.
    fn fitted(
        shading: &'a Shading,
        w: Plane,
        v: &[&ScreenVertex],
        var: &[&Varyings],
        fit: impl Fn(&dyn Fn(usize) -> f32) -> Plane,
    ) -> Self {
        let mut planes = [[Plane::default(); 4]; MAX_TEXTURE_UNITS];
        if let Some(t) = &shading.texturing {
            for (k, u) in t.units.iter().enumerate() {
                planes[k] = [0, 1, 2, 3].map(|c| fit(&|i| var[i].tex[u.unit][c] * v[i].oow));
            }
        }
        let fog = if shading.fog.is_some() { fit(&|i| var[i].fog * v[i].oow) } else { Plane::default() };
        let coverage = match shading.coverage {
            Some(c) => [0, 1, 2, 3].map(|k| fit(&|i| var[i].tex[c.slot][k] * v[i].oow)),
            None => Default::default(),
        };
        let is_one = |p: &Plane| p.dadx == 0.0 && p.dady == 0.0 && p.a0 == 1.0;
        let unit_w = is_one(&w);
        let unprojected = std::array::from_fn(|k| unit_w && is_one(&planes[k][3]));
        let needs_lod = shading.texturing.as_ref().is_some_and(|t| t.needs_lod());
        FragmentPlanes {
            shading,
            planes,
            fog,
            coverage,
            w,
            unit_w,
            unprojected,
            needs_lod,
            quad_lod: Default::default(),
        }
    }

    /// The draw's shading these planes are of.
    pub fn shading(&self) -> &'a Shading {
        self.shading
    }

    #[inline(always)]
    fn inv_w<const FUSED: bool>(&self, x: f32, y: f32) -> f32 {
        if self.unit_w { 1.0 } else { 1.0 / self.w.at_with::<FUSED>(x, y) }
    }

    /// Unit stage k's projected (s, t, r) at pixel (x, y).
    #[inline(always)]
    fn coord<const FUSED: bool>(&self, k: usize, x: f32, y: f32) -> [f32; 3] {
        let inv_w = self.inv_w::<FUSED>(x, y);
        let [s, t, r, q] = crate::simd::unrolled::map(self.planes[k], |p| p.at_with::<FUSED>(x, y) * inv_w);
        let rq = 1.0 / q;
        [s * rq, t * rq, r * rq]
    }

    /// The fragment colour at pixel (px, py) from its interpolated colours.
    #[inline(always)]
    pub fn shade<const FUSED: bool>(&self, colors: &ColorPlanes, px: i64, py: i64) -> [f32; 4] {
        let (primary, secondary) = colors.parts::<FUSED>(px as f32, py as f32);
        self.shade_colors::<FUSED>(primary, secondary, px, py)
    }

    /// Unit stage k's level of detail at pixel (px, py), whose projected
    /// coordinates are `here`: its 2×2 quad's (the last quad's is kept, as
    /// all four pixels take the same one), or on mipmapped cube maps the
    /// pixel's own.
    #[inline(always)]
    fn lod<const FUSED: bool>(&self, k: usize, sampler: &Sampler, px: i64, py: i64, here: [f32; 3]) -> Lod {
        let (fx, fy) = (px as f32, py as f32);
        // The quad's top-left pixel and its right and lower neighbours.
        let quad = (px & !1, py & !1);
        let cube = sampler.target == crate::texture::Target::CubeMap;
        if let Some((_, lod)) = self.quad_lod[k].get().filter(|(q, _)| !cube && *q == quad) {
            return lod;
        }
        let (qx, qy) = (quad.0 as f32, quad.1 as f32);
        let diff = |a: [f32; 3], b: [f32; 3]| [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let d = if cube {
            // Mipmapped cube maps take a level per pixel (llvmpipe):
            // the derivatives along the pixel's own row and column of
            // the quad (lp_build_ddx/ddy), divided on its own face.
            // The pixel is one end of each difference.
            let row = if px & 1 == 0 {
                diff(here, self.coord::<FUSED>(k, qx + 1.0, fy))
            } else {
                diff(self.coord::<FUSED>(k, qx, fy), here)
            };
            let column = if py & 1 == 0 {
                diff(here, self.coord::<FUSED>(k, fx, qy + 1.0))
            } else {
                diff(self.coord::<FUSED>(k, fx, qy), here)
            };
            Sampler::cube_derivatives(here, [row, column])
        } else {
            let c00 = self.coord::<FUSED>(k, qx, qy);
            [diff(c00, self.coord::<FUSED>(k, qx + 1.0, qy)), diff(c00, self.coord::<FUSED>(k, qx, qy + 1.0))]
        };
        let lod = sampler.lod(d);
        self.quad_lod[k].set(Some((quad, lod)));
        lod
    }

    /// The fragment colour at pixel (px, py) from its primary and secondary colours.
    #[inline(always)]
    pub fn shade_colors<const FUSED: bool>(
        &self,
        primary: [f32; 4],
        secondary: Option<[f32; 4]>,
        px: i64,
        py: i64,
    ) -> [f32; 4] {
        let (fx, fy) = (px as f32, py as f32);
        let mut c = match &self.shading.texturing {
            Some(t) => {
                let n = t.units.len();
                let mut coords = [[0.0f32; 3]; MAX_TEXTURE_UNITS];
                let mut lods = [None; MAX_TEXTURE_UNITS];
                for (k, u) in t.units.iter().enumerate() {
                    coords[k] = self.coord::<FUSED>(k, fx, fy);
                    if self.needs_lod && u.sampler.needs_lod() {
                        lods[k] = Some(self.lod::<FUSED>(k, &u.sampler, px, py, coords[k]));
                    }
                }
                t.shade(primary, &coords[..n], &lods[..n])
            }
            None => primary,
        };
        if let Some(s) = secondary {
            for k in 0..3 {
                c[k] += s[k];
            }
        }
        if let Some(fog) = &self.shading.fog {
            let fc = self.fog.at_with::<FUSED>(fx, fy) * self.inv_w::<FUSED>(fx, fy);
            c = fog.apply(fc, c);
        }
        if let Some(cov) = self.shading.coverage {
            c[3] = cov.kind.alpha(c[3], self.coverage_values::<FUSED>(fx, fy));
        }
        c
    }

    /// The smooth primitive's coverage values at pixel (x, y).
    #[inline(always)]
    fn coverage_values<const FUSED: bool>(&self, x: f32, y: f32) -> [f32; 4] {
        let inv_w = self.inv_w::<FUSED>(x, y);
        crate::simd::unrolled::map(self.coverage, |p| p.at_with::<FUSED>(x, y) * inv_w)
    }

    /// The fragment at pixel (px, py) is discarded by the coverage stage.
    #[inline(always)]
    pub fn discards<const FUSED: bool>(&self, px: i64, py: i64) -> bool {
        self.shading.coverage.is_some_and(|c| c.kind.discards(self.coverage_values::<FUSED>(px as f32, py as f32)))
    }

    /// 1/w at eight pixels (x, y), as [`FragmentPlanes::inv_w`] computes it.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn inv_w_lanes(&self, x: F8, y: F8) -> F8 {
        if self.unit_w { F8::splat(1.0) } else { F8::splat(1.0) / plane_at(&self.w, x, y) }
    }

    /// Unit stage k's projected (s, t, r) at eight pixels (x, y) whose 1/w
    /// is `inv_w`, as [`FragmentPlanes::coord`] computes each.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn coord_lanes(&self, k: usize, x: F8, y: F8, inv_w: F8) -> [F8; 3] {
        if self.unprojected[k] {
            return each!(3, |c| plane_at(&self.planes[k][c], x, y));
        }
        let [s, t, r, q]: [F8; 4] = each!(4, |c| plane_at(&self.planes[k][c], x, y) * inv_w);
        let rq = F8::splat(1.0) / q;
        [s * rq, t * rq, r * rq]
    }

    /// Unit stage k's texels at the group's eight fragments, whose projected
    /// coordinates are `str`: in lanes where the sampler takes them, else
    /// one fragment at a time; the levels of detail per fragment's quad.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn sample_lanes<const FUSED: bool>(&self, k: usize, sampler: &Sampler, str: [F8; 3], g: &Group) -> [F8; 4] {
        let live = g.live.bits();
        let wants_lod = self.needs_lod && sampler.needs_lod();
        let cube = sampler.target == crate::texture::Target::CubeMap;
        let path = sampler.lane_path();
        if path == LanePath::Depth {
            // One level and filter: no level of detail.
            return sampler.sample_depth_lanes(str, g.live);
        }
        // The levels of detail: in lanes from each lane's quad, but a cube
        // map's per pixel, from derivatives on its own face.
        let mut lods = [None; N];
        let mut lod_lanes = None;
        if wants_lod && cube {
            let coords = lane_coords(&str);
            for (l, lod) in lods.iter_mut().enumerate() {
                if live >> l & 1 != 0 {
                    *lod = Some(self.lod::<FUSED>(k, sampler, g.px + l as i64, g.py, coords[l]));
                }
            }
            if path == LanePath::Fixed {
                lod_lanes = Some(LodLanes::of(&lods));
            }
        } else if wants_lod {
            let lod = self.quad_lod_lanes(k, sampler, g, &str);
            if path != LanePath::Fixed {
                lods = lod.lods(live);
            }
            lod_lanes = Some(lod);
        }
        if path == LanePath::Fixed {
            return sampler.sample_lanes(str, lod_lanes.as_ref(), g.live);
        }
        let coords = lane_coords(&str);
        let mut rgba = [[0.0f32; N]; 4];
        for l in 0..N {
            if live >> l & 1 != 0 {
                let [s, t, r] = coords[l];
                let texel = sampler.sample(s, t, r, lods[l]);
                for ch in 0..4 {
                    rgba[ch][l] = texel[ch];
                }
            }
        }
        each!(4, |ch| F8::from_array(rgba[ch]))
    }

    /// The levels of detail of the group's fragments on unit stage k, not
    /// for a cube map, whose projected coordinates are `here`: each lane's
    /// 2×2 quad's (its top-left pixel and the right and lower neighbours,
    /// as [`FragmentPlanes::lod`] takes them). The group starts on an even
    /// x (the kernels align groups when [`FragmentPlanes::takes_quads`]), so
    /// lanes 2j and 2j + 1 are one quad's columns: the quad's row of the
    /// group is `here`, and only its other row is evaluated — the same
    /// values, at the same pixels, as evaluating each corner apart.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn quad_lod_lanes(&self, k: usize, sampler: &Sampler, g: &Group, here: &[F8; 3]) -> LodLanes {
        debug_assert!(g.px & 1 == 0, "groups taking quads start on even x");
        let top_row = g.py & 1 == 0;
        // Exact: the row's neighbours are small integers.
        let y = if top_row { g.y + F8::splat(1.0) } else { g.y - F8::splat(1.0) };
        let there = self.coord_lanes(k, g.x, y, self.inv_w_lanes(g.x, y));
        let (top, bottom) = if top_row { (here, &there) } else { (&there, here) };
        let d = [
            each!(3, |c| top[c].odd_pairs() - top[c].even_pairs()),
            each!(3, |c| bottom[c].even_pairs() - top[c].even_pairs()),
        ];
        sampler.lod_lanes(d)
    }

    /// Whether the kernels must start groups on even x: some unit takes
    /// its level of detail from 2×2 quads ([`FragmentPlanes::quad_lod_lanes`]).
    pub fn takes_quads(&self) -> bool {
        self.needs_lod
    }

    /// The view of the base level of a kernel's one texture unit, taken
    /// once for a batch of rows by the kernels that sample no other level
    /// (`TEX` 1 and 2 of [`FragmentPlanes::shade_lanes`]).
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub fn base_level(&self) -> Option<LevelLanes<'_>> {
        let t = self.shading.texturing.as_ref()?;
        Some(t.units.first()?.sampler.base_view())
    }

    /// [`FragmentPlanes::shade_colors`] for the live lanes of a group of
    /// eight (AVX2 hosts only): the coordinates, 1/w, the sum and fog in
    /// lanes (the same operations lane by lane), each lane's texels and
    /// environments as one fragment's.
    ///
    /// `TEX` and `ENV`: what the kernel running it is compiled for (see
    /// `fragment::pipeline::row_kernel`): with `TEX` ≠ 0 one unit samples a
    /// 2D texture — in fixed point at its base level (1 nearest, 2 linear)
    /// or mipmapped (3), or a shadow map (4) — and combines as
    /// `env::PRESETS[ENV - 1]`, sampling `base` (the unit's base level, as
    /// [`FragmentPlanes::base_level`] gives it) when `TEX` is 1 or 2; 5 ([`UNTEXTURED`](crate::raster::fragment::pipeline::UNTEXTURED)):
    /// the primitive samples no texture; 6 ([`UNITS_2D`](crate::raster::fragment::pipeline::UNITS_2D)):
    /// every unit samples a 2D texture in fixed point, through any
    /// environment (`ENV` 0), its level of detail (when it needs one) from
    /// 2×2 quads.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub fn shade_lanes<const TEX: u8, const ENV: u8>(
        &self,
        primary: &[F8; 4],
        secondary: Option<&[F8; 4]>,
        base: Option<&LevelLanes<'_>>,
        g: &Group,
    ) -> [F8; 4] {
        let inv_w = self.inv_w_lanes(g.x, g.y);
        let mut c = *primary;
        match &self.shading.texturing {
            _ if TEX == crate::raster::fragment::pipeline::UNTEXTURED => {}
            Some(t) if TEX == crate::raster::fragment::pipeline::UNITS_2D => {
                let mut texels = [[F8::splat(0.0); 4]; MAX_TEXTURE_UNITS];
                for (k, u) in t.units.iter().enumerate() {
                    let str = self.coord_lanes(k, g.x, g.y, inv_w);
                    let sampler = &u.sampler;
                    texels[u.unit] = if sampler.needs_lod() {
                        sampler.sample_lanes(str, Some(&self.quad_lod_lanes(k, sampler, g, &str)), g.live)
                    } else {
                        sampler.sample_base_lanes(sampler.base_filter_linear(), 2, str, g.live)
                    };
                }
                c = units_env(t, &texels, c);
            }
            Some(t) if TEX != 0 => {
                let u = &t.units[0];
                let str = self.coord_lanes(0, g.x, g.y, inv_w);
                let texels = [match TEX {
                    // The batch's view of the level (always given to these
                    // kernels), or this group's own. (A copy of the view per
                    // group, `base.copied().unwrap_or_else(..)`, cost
                    // frag_1 8% more instructions.)
                    1 | 2 => match base {
                        Some(level) => level.sample(TEX == 2, 2, str, g.live),
                        None => u.sampler.base_view().sample(TEX == 2, 2, str, g.live),
                    },
                    3 => u.sampler.sample_lanes(str, Some(&self.quad_lod_lanes(0, &u.sampler, g, &str)), g.live),
                    _ => u.sampler.sample_depth_lanes(str, g.live),
                }];
                // The preset has no other unit's texel as a source: `texels` is this unit's alone.
                let inputs = InputLanes { texels: &texels, unit: 0, constant: u.constant, primary: c, previous: c };
                c = apply_preset::<ENV>(&inputs);
            }
            Some(t) => {
                let mut texels = [[F8::splat(0.0); 4]; MAX_TEXTURE_UNITS];
                for (k, u) in t.units.iter().enumerate() {
                    let str = self.coord_lanes(k, g.x, g.y, inv_w);
                    texels[u.unit] = self.sample_lanes::<true>(k, &u.sampler, str, g);
                }
                c = units_env(t, &texels, c);
            }
            None => {}
        }
        if let Some(s) = secondary {
            for k in 0..3 {
                c[k] = c[k] + s[k];
            }
        }
        if let Some(fog) = &self.shading.fog {
            fog.apply_lanes(plane(&self.fog, g) * inv_w, &mut c);
        }
        c
    }
}

/// The units' environments in turn on eight fragments of primary colour
/// `primary`, the units' texels `texels`. A unit whose combiners are a
/// preset runs it with the preset's choices as constants: a few lanes of
/// arithmetic rather than the general combiner's choice of each source and
/// operand (two modulating units: 14% fewer instructions a frame).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn units_env(t: &Texturing, texels: &[[F8; 4]; MAX_TEXTURE_UNITS], primary: [F8; 4]) -> [F8; 4] {
    let mut previous = primary;
    for u in &t.units {
        let inputs = InputLanes { texels, unit: u.unit, constant: u.constant, primary, previous };
        previous = match u.preset {
            1 => apply_preset::<1>(&inputs),
            2 => apply_preset::<2>(&inputs),
            3 => apply_preset::<3>(&inputs),
            4 => apply_preset::<4>(&inputs),
            _ => apply_lanes(&u.rgb, &u.alpha, &inputs),
        };
    }
    previous
}

/// The environment `env::PRESETS[ENV - 1]` on eight fragments.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn apply_preset<const ENV: u8>(inputs: &InputLanes<'_>) -> [F8; 4] {
    let (rgb, alpha) = &crate::texture::env::PRESETS[ENV as usize - 1];
    apply_lanes(rgb, alpha, inputs)
}

/// Each lane's (s, t, r) from the three coordinates' lanes.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn lane_coords(str: &[F8; 3]) -> [[f32; 3]; N] {
    let [s, t, r] = [str[0].to_array(), str[1].to_array(), str[2].to_array()];
    let mut coords = [[0.0; 3]; N];
    for (l, c) in coords.iter_mut().enumerate() {
        *c = [s[l], t[l], r[l]];
    }
    coords
}
