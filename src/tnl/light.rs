//! Per-vertex fixed-function lighting, computed as Mesa 22.3's `ffvertex_prog.c`
//! builds it and llvmpipe runs it: Blinn–Phong with the half vector, `LIT`'s
//! `N·L <= 0` test, `pow` through gallivm's polynomials, Mesa's choice of object
//! or eye space, its accumulation order and the per-vertex clamp.

use crate::simd::lanes::{self, Lane, each, splat};
use crate::simd::mathfn::{pow, rsq};
use crate::state::lighting::{Light, Lighting, MAX_LIGHTS, Material};
use crate::state::matrix::{M4, Matrix, transform_point};

type V3 = [f32; 3];
type V4 = [f32; 4];

/// `DP3` of the vertex program as llvmpipe runs it: NIR scalarizes the dot
/// product from the last channel down, so the sum is `(z·z' + y·y') + x·x'`.
#[inline(always)]
pub(crate) fn dot3<L: Lane>(a: &[L], b: &[L]) -> L {
    (a[2] * b[2] + a[1] * b[1]) + a[0] * b[0]
}

/// A dot product in Mesa's C code (`DOT3`, `LEN_SQUARED_3FV`): left to right.
#[inline(always)]
fn dot3_c(a: &[f32], b: &[f32]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Mesa's `NORMALIZE_3FV` (done on the CPU for state): `v * (1/sqrtf(|v|²))`.
#[inline(always)]
fn normalize_state(v: V3) -> V3 {
    let len = dot3_c(&v, &v);
    if len == 0.0 {
        return v;
    }
    let inv = 1.0 / len.sqrt();
    [v[0] * inv, v[1] * inv, v[2] * inv]
}

/// ARB `DP3; RSQ; MUL` normalization as the vertex program does it.
#[inline(always)]
pub(crate) fn normalize_prog<L: Lane>(v: [L; 3]) -> [L; 3] {
    let r = rsq(dot3(&v, &v));
    [v[0] * r, v[1] * r, v[2] * r]
}

/// How the normal reaches the lighting equation (Mesa's `get_transformed_normal`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NormalPath {
    /// Used as given (object-space lighting, no normalize).
    Raw,
    /// Multiplied by a scale (`GL_RESCALE_NORMAL` in eye space, or 1 in object space).
    Scaled(f32),
    /// Normalized.
    Normalized,
}

/// One enabled light, precomputed for the batch.
#[derive(Clone, Copy, Debug)]
struct LightSetup {
    /// Directional: normalized direction to the light. Positional: its position.
    position: V4,
    positional: bool,
    /// Half vector for a directional light and an infinite viewer.
    half: V3,
    spot: Option<(V3, f32, f32)>,
    attenuation: Option<[f32; 3]>,
    light: Light,
    /// Light × material products, front and back (ambient, diffuse, specular).
    products: [[V4; 3]; 2],
}

/// Which material colours follow the vertex colour (`GL_COLOR_MATERIAL`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tracked {
    /// ambient, diffuse, specular, emission, per side.
    pub which: [[bool; 4]; 2],
}

/// Everything lighting needs for one batch, computed once from the state.
#[derive(Clone, Debug)]
pub struct LightingSetup {
    lights: Vec<LightSetup>,
    /// Lighting is done in eye space (else in object space).
    pub eye_space: bool,
    /// How normals are prepared.
    pub normal_path: NormalPath,
    /// Inverse-transpose rows for eye-space normals (rows of `MV⁻ᵀ`, i.e. columns of `MV⁻¹`).
    normal_matrix: M4,
    local_viewer: bool,
    two_side: bool,
    separate_specular: bool,
    shininess_zero: bool,
    model_ambient: V4,
    tracked: Tracked,
    /// Materials differ between vertices: light products are formed per vertex.
    materials_vary: bool,
}

/// Lit colours of one vertex, or of a batch's lanes (clamped to [0, 1]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LitColors<L = f32> {
    /// Front primary colour.
    pub front: [L; 4],
    /// Front secondary (specular) colour when separate; else zero.
    pub front_spec: [L; 4],
    /// Back primary colour (two-sided lighting).
    pub back: [L; 4],
    /// Back secondary colour.
    pub back_spec: [L; 4],
}

fn light_products(l: &Light, m: &Material) -> [V4; 3] {
    // Mesa's STATE_LIGHTPROD: rgb = light * material, alpha = material alpha.
    let p = |a: V4, b: V4| [a[0] * b[0], a[1] * b[1], a[2] * b[2], b[3]];
    [p(l.ambient, m.ambient), p(l.diffuse, m.diffuse), p(l.specular, m.specular)]
}

/// Mesa's `_NeedEyeCoords` for lighting.
fn needs_eye_space(lighting: &Lighting, modelview: &Matrix) -> bool {
    let enabled = lighting.lights.iter().filter(|l| l.enabled);
    let mut need = lighting.model.local_viewer || lighting.model.separate_specular;
    for l in enabled {
        need |= l.is_positional() || l.is_spot();
    }
    need || !modelview.is_length_preserving()
}

impl LightingSetup {
    /// Prepare lighting for a batch drawn under `modelview`.
    pub fn new(lighting: &Lighting, modelview: &Matrix, normalize: bool, rescale: bool) -> Self {
        Self::with_materials(lighting, modelview, normalize, rescale, &[])
    }

    /// Like [`LightingSetup::new`] for a batch whose vertices carry their own
    /// materials (`glMaterial` between `glBegin` and `glEnd`): `snapshots` are
    /// the materials in force at some vertex; more than one makes them vary.
    pub fn with_materials(
        lighting: &Lighting,
        modelview: &Matrix,
        normalize: bool,
        rescale: bool,
        snapshots: &[[Material; 2]],
    ) -> Self {
        let eye_space = needs_eye_space(lighting, modelview);
        let inv = modelview.inverse();
        let mv = &modelview.m;
        // _ModelViewInvScale (update_modelview_scale).
        let inv_scale = if modelview.is_length_preserving() {
            1.0
        } else {
            let mut f = inv[2] * inv[2] + inv[6] * inv[6] + inv[10] * inv[10];
            if f < 1e-12 {
                f = 1.0;
            }
            if eye_space { 1.0 / f.sqrt() } else { f.sqrt() }
        };
        let normal_path = if normalize {
            NormalPath::Normalized
        } else if eye_space == rescale {
            NormalPath::Scaled(inv_scale)
        } else {
            NormalPath::Raw
        };
        let eye_z_dir: V3 = if eye_space { [0.0, 0.0, 1.0] } else { [mv[2], mv[6], mv[10]] };
        let materials = &lighting.materials;
        // Mesa's check_active_shininess: a shininess that varies per vertex counts as non-zero.
        let all = std::iter::once(materials).chain(snapshots.iter());
        let shininess_zero = all.clone().all(|m| m[0].shininess == 0.0)
            && !(lighting.model.two_side && all.clone().any(|m| m[1].shininess != 0.0));
        let materials_vary = snapshots.len() > 1;
        let lights = lighting
            .lights
            .iter()
            .filter(|l| l.enabled)
            .take(MAX_LIGHTS)
            .map(|l| {
                let mut position = if eye_space { l.eye_position } else { transform_point(&inv, l.eye_position) };
                let positional = l.is_positional();
                let mut half = [0.0; 3];
                if positional {
                    let w_inv = 1.0 / position[3];
                    for c in position.iter_mut().take(3) {
                        *c *= w_inv;
                    }
                } else {
                    let vp = normalize_state([position[0], position[1], position[2]]);
                    let h = [vp[0] + eye_z_dir[0], vp[1] + eye_z_dir[1], vp[2] + eye_z_dir[2]];
                    half = normalize_state(h);
                    position = [vp[0], vp[1], vp[2], position[3]];
                }
                let spot = l.is_spot().then(|| {
                    let mut dir = normalize_state(l.spot_direction);
                    if !eye_space {
                        dir = [
                            dir[0] * mv[0] + dir[1] * mv[1] + dir[2] * mv[2],
                            dir[0] * mv[4] + dir[1] * mv[5] + dir[2] * mv[6],
                            dir[0] * mv[8] + dir[1] * mv[9] + dir[2] * mv[10],
                        ];
                    }
                    (normalize_state(dir), l.cos_cutoff(), l.spot_exponent)
                });
                LightSetup {
                    position,
                    positional,
                    half,
                    spot,
                    attenuation: (l.is_attenuated() && positional).then_some(l.attenuation),
                    light: *l,
                    products: [light_products(l, &materials[0]), light_products(l, &materials[1])],
                }
            })
            .collect();
        let mut tracked = Tracked::default();
        if lighting.color_material_enabled {
            use crate::state::enums::ColorMaterialParam::*;
            let which = match lighting.color_material_param {
                Ambient => [true, false, false, false],
                Diffuse => [false, true, false, false],
                Specular => [false, false, true, false],
                Emission => [false, false, false, true],
                AmbientAndDiffuse => [true, true, false, false],
            };
            for &side in crate::state::lighting::faces(lighting.color_material_face) {
                tracked.which[side] = which;
            }
        }
        let mut normal_matrix = [0.0; 16];
        normal_matrix.copy_from_slice(&inv);
        LightingSetup {
            lights,
            eye_space,
            normal_path,
            normal_matrix,
            local_viewer: lighting.model.local_viewer,
            two_side: lighting.model.two_side,
            separate_specular: lighting.model.separate_specular,
            shininess_zero,
            model_ambient: lighting.model.ambient,
            tracked,
            materials_vary,
        }
    }

    /// Whether the eye-space position of each vertex is needed.
    pub fn needs_eye_position(&self) -> bool {
        self.eye_space && (self.local_viewer || self.lights.iter().any(|l| l.positional))
    }

    /// Whether back colours are produced.
    pub fn two_side(&self) -> bool {
        self.two_side
    }

    /// Whether a secondary colour is produced.
    pub fn separate_specular(&self) -> bool {
        self.separate_specular
    }

    /// The normal as the lighting equation sees it.
    #[inline(always)]
    pub fn prepare_normal<L: Lane>(&self, n: [L; 3]) -> [L; 3] {
        let n = if self.eye_space {
            let m: [L; 16] = splat(self.normal_matrix);
            [dot3(&n, &m[0..3]), dot3(&n, &m[4..7]), dot3(&n, &m[8..11])]
        } else {
            n
        };
        match self.normal_path {
            NormalPath::Raw => n,
            NormalPath::Scaled(s) => lanes::map(n, |c| c * L::splat(s)),
            NormalPath::Normalized => normalize_prog(n),
        }
    }

    /// Whether a batch's vertices can be lit in lanes ([`LightingSetup::shade_lanes`]):
    /// their materials are the batch's, not their colours or their own.
    pub fn lanes_allowed(&self) -> bool {
        !self.materials_vary && self.tracked == Tracked::default()
    }

    /// Light a batch's lanes (each lane a vertex; see [`super::lanes`]) under
    /// `materials`, which neither vary nor follow the colour
    /// ([`LightingSetup::lanes_allowed`]).
    #[inline(always)]
    pub fn shade_lanes<L: Lane>(&self, normal: [L; 3], eye: [L; 4], materials: &[Material; 2]) -> LitColors<L> {
        let eye_hat = self.eye_hat(eye);
        let zero = [L::splat(0.0); 4];
        let mut out = LitColors { front: zero, front_spec: zero, back: zero, back_spec: zero };
        (out.front, out.front_spec) = self.shade_side(0, normal, eye, eye_hat, &materials[0], false);
        if self.two_side {
            (out.back, out.back_spec) = self.shade_side(1, normal, eye, eye_hat, &materials[1], false);
        }
        out
    }

    /// The normalized eye position, when the viewer is local.
    #[inline(always)]
    fn eye_hat<L: Lane>(&self, eye: [L; 4]) -> [L; 3] {
        if self.local_viewer { normalize_prog([eye[0], eye[1], eye[2]]) } else { [L::splat(0.0); 3] }
    }

    /// Light one vertex. `eye` is its eye-space position (when needed), `color` its
    /// colour (for colour material), `materials` the materials current at the vertex.
    #[inline(always)]
    pub fn shade(&self, normal: V3, eye: V4, color: V4, materials: &[Material; 2], out: &mut LitColors) {
        let eye_hat = self.eye_hat(eye);
        let sides: &[usize] = if self.two_side { &[0, 1] } else { &[0] };
        for &side in sides {
            let mut mat = materials[side];
            let tracked = self.tracked.which[side];
            if tracked.iter().any(|&t| t) {
                let slots = [&mut mat.ambient, &mut mat.diffuse, &mut mat.specular, &mut mat.emission];
                for (slot, &t) in slots.into_iter().zip(tracked.iter()) {
                    if t {
                        *slot = color;
                    }
                }
            }
            let varying = self.materials_vary || tracked.iter().any(|&t| t);
            let (primary, secondary) = self.shade_side(side, normal, eye, eye_hat, &mat, varying);
            if side == 0 {
                out.front = primary;
                out.front_spec = secondary;
            } else {
                out.back = primary;
                out.back_spec = secondary;
            }
        }
    }

    #[inline(always)]
    fn shade_side<L: Lane>(
        &self,
        side: usize,
        normal: [L; 3],
        eye: [L; 4],
        eye_hat: [L; 3],
        mat: &Material,
        varying: bool,
    ) -> ([L; 4], [L; 4]) {
        let (zero, one) = (L::splat(0.0), L::splat(1.0));
        // Scene colour: emission + model ambient × material ambient; alpha = diffuse alpha.
        let mut col0: [L; 4] = each(|c| L::splat(self.model_ambient[c] * mat.ambient[c] + mat.emission[c]));
        col0[3] = L::splat(mat.diffuse[3]);
        let alpha = col0[3];
        let mut col1 = [zero, zero, zero, one];
        // Back faces light with the negated normal (LIT on negated dots).
        let sign = L::splat(if side == 0 { 1.0 } else { -1.0 });
        let n_lights = self.lights.len();
        for (index, l) in self.lights.iter().enumerate() {
            let last = index + 1 == n_lights;
            let mut len_sq = zero;
            let vp: [L; 3] = if l.positional {
                let v: [L; 3] = each(|c| L::splat(l.position[c]) - eye[c]);
                len_sq = dot3(&v, &v);
                let inv_len = rsq(len_sq);
                lanes::map(v, |c| c * inv_len)
            } else {
                each(|c| L::splat(l.position[c]))
            };
            let att = self.attenuation(l, vp, len_sq);
            let products = if varying { light_products(&l.light, mat) } else { l.products[side] };
            // dots = (N·L, N·H, shininess); with shininess zero every channel is N·L.
            let (nl, nh, exponent) = if self.shininess_zero {
                let d = sign * dot3(&normal, &vp);
                (d, d, d)
            } else {
                let half = self.half_vector(l, vp, eye_hat);
                (sign * dot3(&normal, &vp), sign * dot3(&normal, &half), L::splat(mat.shininess))
            };
            let (lit_y, lit_z) = if att.is_some() || !self.shininess_zero {
                // LIT (used whenever there is attenuation, even for shininess 0).
                let z = L::select(zero.ge(nl), zero, pow(nh.max(zero), exponent.clamp(-128.0, 128.0)));
                (nl.max(zero), z)
            } else {
                // emit_degenerate_lit: full specular wherever N·L > 0.
                (nl.max(zero), L::select(nl.gt(zero), one, zero))
            };
            let (lit_x, lit_y, lit_z) = match att {
                Some(a) => (Some(a), lit_y * a, lit_z * a),
                None => (None, lit_y, lit_z),
            };
            let [ambient, diffuse, specular] = lanes::map(products, splat::<L, 4>);
            // Intermediate lights accumulate all four channels; the last writes rgb only.
            let channels = if last { 3 } else { 4 };
            // Each MAD is a product then one addition (NIR lowers ffma), so
            // `acc + a * b` computes exactly what the program does.
            for c in 0..channels {
                col0[c] = col0[c]
                    + match lit_x {
                        Some(a) => a * ambient[c],
                        None => ambient[c],
                    };
                col0[c] = col0[c] + lit_y * diffuse[c];
                if self.separate_specular {
                    col1[c] = col1[c] + lit_z * specular[c];
                } else {
                    col0[c] = col0[c] + lit_z * specular[c];
                }
            }
        }
        col0[3] = alpha;
        col1[3] = one;
        (clamp4(col0), if self.separate_specular { clamp4(col1) } else { [zero; 4] })
    }

    #[inline(always)]
    fn half_vector<L: Lane>(&self, l: &LightSetup, vp: [L; 3], eye_hat: [L; 3]) -> [L; 3] {
        if self.local_viewer {
            normalize_prog([vp[0] - eye_hat[0], vp[1] - eye_hat[1], vp[2] - eye_hat[2]])
        } else if !l.positional {
            splat(l.half)
        } else {
            normalize_prog([vp[0], vp[1], vp[2] + L::splat(1.0)])
        }
    }

    /// Spot × distance attenuation (Mesa's `calculate_light_attenuation`);
    /// `len_sq` is the squared distance to a positional light.
    #[inline(always)]
    fn attenuation<L: Lane>(&self, l: &LightSetup, vp: [L; 3], len_sq: L) -> Option<L> {
        // `if let`s, not `Option::map`: a closure is compiled apart from its
        // caller, without the lanes' AVX2 (and was not inlined).
        let spot = if let Some((dir, cos_cutoff, exponent)) = l.spot {
            let s = dot3(&[-vp[0], -vp[1], -vp[2]], &splat(dir));
            let inside = L::select(s.gt(L::splat(cos_cutoff)), L::splat(1.0), L::splat(0.0));
            Some(inside * pow(s.abs(), L::splat(exponent)))
        } else {
            None
        };
        let distance = if let Some(k) = l.attenuation {
            // The program forms (1/d · d, d, d · d) from RSQ and RCP(RSQ). NIR
            // rewrites RCP(RSQ(x)) as SQRT(x) and SQRT(x)·SQRT(x) as |x|, so d is a
            // correctly rounded square root and d² is the squared length itself.
            let inv_d = rsq(len_sq);
            let d = len_sq.abs().sqrt();
            let terms = [inv_d * d, d, len_sq.abs()];
            Some(L::splat(1.0) / dot3(&splat(k), &terms))
        } else {
            None
        };
        match (spot, distance) {
            (Some(s), Some(d)) => Some(d * s),
            (Some(s), None) => Some(s),
            (None, Some(d)) => Some(d),
            (None, None) => None,
        }
    }
}

/// Vertex colours are clamped to [0, 1] before interpolation.
#[inline(always)]
pub fn clamp4<L: Lane>(c: [L; 4]) -> [L; 4] {
    // Written out, without a closure (see `attenuation`).
    [clamp01(c[0]), clamp01(c[1]), clamp01(c[2]), clamp01(c[3])]
}

/// `if v > 0 { v.min(1) } else { 0 }`.
#[inline(always)]
fn clamp01<L: Lane>(v: L) -> L {
    L::select(v.gt(L::splat(0.0)), v.min(L::splat(1.0)), L::splat(0.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::lighting::Lighting;

    /// Exact Blinn–Phong for one directional light, infinite viewer, in f64.
    fn exact(n: [f64; 3], l: [f64; 3], shin: f64, lighting: &Lighting) -> [f64; 3] {
        let len = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let ln = len(l);
        let l = [l[0] / ln, l[1] / ln, l[2] / ln];
        let h = [l[0], l[1], l[2] + 1.0];
        let hn = len(h);
        let h = [h[0] / hn, h[1] / hn, h[2] / hn];
        let nl = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
        let nh = n[0] * h[0] + n[1] * h[1] + n[2] * h[2];
        let m = &lighting.materials[0];
        let li = &lighting.lights[0];
        let mut out = [0.0; 3];
        for (c, slot) in out.iter_mut().enumerate() {
            let mut v = lighting.model.ambient[c] as f64 * m.ambient[c] as f64 + m.emission[c] as f64;
            v += li.ambient[c] as f64 * m.ambient[c] as f64;
            v += nl.max(0.0) * li.diffuse[c] as f64 * m.diffuse[c] as f64;
            if nl > 0.0 {
                v += nh.max(0.0).powf(shin) * li.specular[c] as f64 * m.specular[c] as f64;
            }
            *slot = v.clamp(0.0, 1.0);
        }
        out
    }

    #[test]
    fn directional_light_matches_exact_formula() {
        let mut lighting = Lighting { enabled: true, ..Default::default() };
        lighting.lights[0].enabled = true;
        lighting.lights[0].eye_position = [1.0, 1.0, 1.0, 0.0];
        lighting.materials[0].specular = [1.0; 4];
        lighting.materials[0].shininess = 50.0;
        let setup = LightingSetup::new(&lighting, &Matrix::identity(), false, false);
        for n in [[0.0f32, 0.0, 1.0], [0.6, 0.0, 0.8], [0.577_350_3, 0.577_350_3, 0.577_350_3], [0.0, -1.0, 0.0]] {
            let mut out = LitColors::default();
            setup.shade(n, [0.0; 4], [1.0; 4], &lighting.materials, &mut out);
            let e = exact(n.map(|v| v as f64), [1.0, 1.0, 1.0], 50.0, &lighting);
            for c in 0..3 {
                assert!((out.front[c] as f64 - e[c]).abs() < 2e-5, "{n:?}: {:?} vs {e:?}", out.front);
            }
        }
    }

    #[test]
    fn attenuation_is_inverse_quadratic() {
        let mut lighting = Lighting::default();
        lighting.lights[0].enabled = true;
        lighting.lights[0].eye_position = [0.0, 0.0, 2.0, 1.0];
        lighting.lights[0].attenuation = [1.0, 0.5, 0.25];
        let setup = LightingSetup::new(&lighting, &Matrix::identity(), false, false);
        let att = setup.attenuation(&setup.lights[0], [0.0, 0.0, 1.0], 4.0).unwrap();
        assert!((att - 1.0 / (1.0 + 0.5 * 2.0 + 0.25 * 4.0)).abs() < 1e-6);
    }

    #[test]
    fn shininess_zero_gives_full_specular_where_lit() {
        let mut lighting = Lighting::default();
        lighting.lights[0].enabled = true;
        lighting.materials[0].specular = [1.0; 4];
        let setup = LightingSetup::new(&lighting, &Matrix::identity(), false, false);
        let mut out = LitColors::default();
        setup.shade([0.0, 1.0, 0.0], [0.0; 4], [1.0; 4], &lighting.materials, &mut out);
        // N·L = 0: no diffuse and no specular, only ambient terms.
        assert!((out.front[0] - 0.04).abs() < 1e-6);
        setup.shade([0.0, 0.6, 0.8], [0.0; 4], [1.0; 4], &lighting.materials, &mut out);
        assert_eq!(out.front[0], 1.0);
    }
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn lanes_light_each_vertex_to_the_same_bits() {
        use crate::simd::lanes::LANES;
        if !crate::simd::host_has_avx2_fma() {
            return;
        }
        // Every combination of the features the lighting branches on.
        for features in 0..128u32 {
            let on = |bit: u32| features & (1 << bit) != 0;
            let mut lighting = Lighting { enabled: true, ..Default::default() };
            lighting.model.local_viewer = on(0);
            lighting.model.two_side = on(1);
            lighting.model.separate_specular = on(2);
            lighting.materials[0].specular = [0.9, 0.8, 0.7, 1.0];
            lighting.materials[1].diffuse = [0.3, 0.6, 0.2, 0.5];
            lighting.materials[0].shininess = if on(3) { 0.0 } else { 37.5 };
            for (i, light) in lighting.lights.iter_mut().take(2).enumerate() {
                light.enabled = true;
                light.specular = [1.0, 0.9, 0.8, 1.0];
                light.eye_position = [1.0 - 2.0 * i as f32, 1.0, 2.0, if on(4) { 1.0 } else { 0.0 }];
                if on(5) {
                    light.spot_cutoff = 50.0;
                    light.spot_exponent = 6.0;
                    light.spot_direction = [-0.4, -0.3, -1.0];
                }
                if on(6) {
                    light.attenuation = [1.0, 0.2, 0.05];
                }
            }
            let mv = Matrix::identity();
            let setup = LightingSetup::new(&lighting, &mv, true, false);
            assert!(setup.lanes_allowed());
            let mut seed = 12345u32 + features;
            let mut next = || {
                seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                (seed >> 8) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0
            };
            let normals: [[f32; 3]; LANES] = std::array::from_fn(|_| [next(), next(), next()]);
            let eyes: [[f32; 4]; LANES] = std::array::from_fn(|_| [next(), next(), next() - 3.0, 1.0]);
            // Through the vertex stage's own eight-lane entry (gathers,
            // lighting, scatter), as `vertex_range` calls it.
            let current = crate::state::State::new(1, 1).current;
            let group: [super::super::VertexIn; LANES] = std::array::from_fn(|k| super::super::VertexIn {
                normal: normals[k],
                ..super::super::VertexIn::with_current(&current)
            });
            let mut wide = [LitColors::default(); LANES];
            // SAFETY: the host has AVX2 and FMA (checked above).
            unsafe { super::super::light_in_lanes(&setup, &group, &eyes, &lighting.materials, &mut wide) };
            let bits = |c: &LitColors| [c.front, c.front_spec, c.back, c.back_spec].map(|v| v.map(f32::to_bits));
            for (k, lane) in wide.iter().enumerate() {
                let mut one = LitColors::default();
                setup.shade(setup.prepare_normal(normals[k]), eyes[k], [1.0; 4], &lighting.materials, &mut one);
                assert_eq!(bits(lane), bits(&one), "features {features:#b}, vertex {k}");
            }
        }
    }
}
