//! Texture coordinates across a primitive: planes of s/w, t/w and q/w per
//! sampled unit, perspective-divided at each fragment as llvmpipe's
//! interpolation does (`a · rcp(w)`), then projected by q (`s · rcp(q)`, the
//! lowered `TXP`). The level of detail comes from the fragment's 2×2 quad.

use super::setup::{ColorPlanes, Plane, PlaneSetup, ScreenVertex};
use crate::texture::MAX_TEXTURE_UNITS;
use crate::texture::stage::Texturing;

/// The coordinate planes of one primitive.
pub struct TexCoordPlanes<'a> {
    texturing: &'a Texturing,
    /// (s, t, r, q) planes per unit stage, over 1/w.
    planes: [[Plane; 4]; MAX_TEXTURE_UNITS],
    w: Plane,
    unit_w: bool,
    needs_lod: bool,
}

impl<'a> TexCoordPlanes<'a> {
    /// The planes of a triangle (vertices in setup order).
    pub fn triangle(texturing: &'a Texturing, setup: &PlaneSetup, v: [&ScreenVertex; 3], w: Plane) -> Self {
        let mut planes = [[Plane::default(); 4]; MAX_TEXTURE_UNITS];
        for (k, u) in texturing.units.iter().enumerate() {
            planes[k] = [0, 1, 2, 3].map(|c| {
                let a = |i: usize| v[i].tex[u.unit][c] * v[i].oow;
                setup.plane(a(0), a(1), a(2))
            });
        }
        Self::new(texturing, planes, w)
    }

    /// Planes already fitted (lines and points fit their own).
    pub fn new(texturing: &'a Texturing, planes: [[Plane; 4]; MAX_TEXTURE_UNITS], w: Plane) -> Self {
        let unit_w = w.dadx == 0.0 && w.dady == 0.0 && w.a0 == 1.0;
        TexCoordPlanes { texturing, planes, w, unit_w, needs_lod: texturing.needs_lod() }
    }

    /// Unit stage k's projected (s, t, r) at pixel (x, y).
    #[inline(always)]
    fn coord<const FUSED: bool>(&self, k: usize, x: f32, y: f32) -> [f32; 3] {
        let inv_w = if self.unit_w { 1.0 } else { 1.0 / self.w.at_with::<FUSED>(x, y) };
        let [s, t, r, q] = self.planes[k].map(|p| p.at_with::<FUSED>(x, y) * inv_w);
        let rq = 1.0 / q;
        [s * rq, t * rq, r * rq]
    }

    /// The planes of a line, fitted by `plane` from its two vertices.
    pub fn line(
        texturing: &'a Texturing,
        a: &ScreenVertex,
        b: &ScreenVertex,
        w: Plane,
        plane: impl Fn(f32, f32) -> Plane,
    ) -> Self {
        let mut planes = [[Plane::default(); 4]; MAX_TEXTURE_UNITS];
        for (k, u) in texturing.units.iter().enumerate() {
            planes[k] = [0, 1, 2, 3].map(|c| plane(a.tex[u.unit][c] * a.oow, b.tex[u.unit][c] * b.oow));
        }
        Self::new(texturing, planes, w)
    }

    /// The constant planes of a point: the vertex's coordinates times its
    /// 1/w, over a constant 1/w (`point_persp_coeff`).
    pub fn point(texturing: &'a Texturing, v: &ScreenVertex) -> Self {
        let mut planes = [[Plane::default(); 4]; MAX_TEXTURE_UNITS];
        for (k, u) in texturing.units.iter().enumerate() {
            planes[k] = [0, 1, 2, 3].map(|c| Plane::constant(v.tex[u.unit][c] * v.oow));
        }
        Self::new(texturing, planes, Plane::constant(v.oow))
    }

    /// The fragment colour at pixel (px, py) from its interpolated colours.
    #[inline(always)]
    pub fn shade<const FUSED: bool>(&self, colors: &ColorPlanes, px: i64, py: i64) -> [f32; 4] {
        let (primary, secondary) = colors.parts::<FUSED>(px as f32, py as f32);
        self.shade_colors::<FUSED>(primary, secondary, px, py)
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
        let n = self.texturing.units.len();
        let mut coords = [[0.0f32; 3]; MAX_TEXTURE_UNITS];
        let mut lods = [None; MAX_TEXTURE_UNITS];
        for (k, u) in self.texturing.units.iter().enumerate() {
            coords[k] = self.coord::<FUSED>(k, fx, fy);
            if self.needs_lod && u.sampler.needs_lod() {
                // The quad's top-left pixel and its right and lower neighbours.
                let (qx, qy) = ((px & !1) as f32, (py & !1) as f32);
                let c00 = self.coord::<FUSED>(k, qx, qy);
                let c10 = self.coord::<FUSED>(k, qx + 1.0, qy);
                let c01 = self.coord::<FUSED>(k, qx, qy + 1.0);
                let d = [[c10[0] - c00[0], c10[1] - c00[1]], [c01[0] - c00[0], c01[1] - c00[1]]];
                lods[k] = Some(u.sampler.lod(d));
            }
        }
        let mut c = self.texturing.shade(primary, &coords[..n], &lods[..n]);
        if let Some(s) = secondary {
            for k in 0..3 {
                c[k] += s[k];
            }
        }
        c
    }
}
