//! Texture coordinates of the vertex stage: `glTexGen`, then the texture
//! matrix, for the units a draw samples — as Mesa's fixed-function vertex
//! program builds them (`build_texture_transform` in `ffvertex_prog.c`): a
//! unit without coordinate generation and with an identity matrix passes its
//! coordinates through untouched.

use crate::state::State;
use crate::state::matrix::Matrix;
use crate::texture::{MAX_TEXTURE_UNITS, TexGenMode};

use super::light::{dot3, normalize_prog};
use super::transform4;
use crate::simd::mathfn::rsq;

/// A generated coordinate: its mode and plane.
type Generated = (TexGenMode, [f32; 4]);

/// How one unit's coordinates are made.
#[derive(Clone, Debug)]
struct UnitCoords {
    unit: usize,
    /// The texture matrix, when it is not the identity.
    matrix: Option<[f32; 16]>,
    /// Generation per coordinate (s, t, r, q), when any is enabled; with the plane.
    generate: Option<[Option<Generated>; 4]>,
}

/// The texture-coordinate work of one draw.
#[derive(Clone, Debug)]
pub struct TexCoordStage {
    units: Vec<UnitCoords>,
    /// Inverse transpose of the modelview's upper 3×3 (for normal-based generation).
    normal_matrix: Option<[f32; 16]>,
    /// Some unit generates from the eye position.
    pub needs_eye: bool,
    /// Some unit generates from the eye-space normal (sphere, reflection or
    /// normal map): only then are the normal and the reflection computed —
    /// each a square root and a division, which the compiler would otherwise
    /// hoist out of the unit loop and pay for every vertex of every draw.
    needs_normal: bool,
}

/// DP4 as the vertex program computes it (the lowered dot: highest component first).
#[inline(always)]
pub(crate) fn dp4(a: &[f32; 4], b: &[f32; 4]) -> f32 {
    ((a[3] * b[3] + a[2] * b[2]) + a[1] * b[1]) + a[0] * b[0]
}

impl TexCoordStage {
    /// The stage for the units `units` of `state`.
    pub fn new(state: &State, units: &[usize]) -> Self {
        let mut needs_eye = false;
        let mut needs_normal = false;
        let units = units
            .iter()
            .map(|&unit| {
                let m = state.transform.texture[unit].top();
                let matrix = (*m != Matrix::identity()).then_some(m.m);
                let gens = &state.texture.units[unit].texgen;
                let generate = gens.iter().any(|g| g.enabled).then(|| {
                    std::array::from_fn(|k| {
                        let g = &gens[k];
                        if !g.enabled {
                            return None;
                        }
                        match g.mode {
                            TexGenMode::ObjectLinear => {}
                            TexGenMode::EyeLinear => needs_eye = true,
                            _ => {
                                needs_eye = true;
                                needs_normal = true;
                            }
                        }
                        let plane = if g.mode == TexGenMode::ObjectLinear { g.object_plane } else { g.eye_plane };
                        Some((g.mode, plane))
                    })
                });
                UnitCoords { unit, matrix, generate }
            })
            .collect();
        let normal_matrix = needs_normal.then(|| state.transform.modelview.top().inverse());
        TexCoordStage { units, normal_matrix, needs_eye, needs_normal }
    }

    /// The output coordinates of one vertex: object position `pos`, its
    /// eye-space position `eye` (when `needs_eye`), normal `normal`, input
    /// coordinates `input`; written into `out` by unit.
    pub fn compute(
        &self,
        pos: &[f32; 4],
        eye: &[f32; 4],
        normal: [f32; 3],
        input: &[[f32; 4]; MAX_TEXTURE_UNITS],
        out: &mut [[f32; 4]; MAX_TEXTURE_UNITS],
        normalize: bool,
    ) {
        // The eye-space normal by the inverse transpose, as the lighting
        // takes it (DP3 order), normalized with the program's rsq; and the
        // reflection (build_reflect_texgen: t = n·u; t = t + t; r = (−t)·n + u).
        let (n_eye, reflect) = if self.needs_normal {
            let n_eye = self.normal_matrix.map(|m| {
                let n = [dot3(&normal, &m[0..3]), dot3(&normal, &m[4..7]), dot3(&normal, &m[8..11])];
                if normalize { normalize_prog(n) } else { n }
            });
            let eye_hat = normalize_prog([eye[0], eye[1], eye[2]]);
            let reflect = n_eye.map(|n| {
                let t = dot3(&n, &eye_hat);
                let t2 = t + t;
                std::array::from_fn(|k| -t2 * n[k] + eye_hat[k])
            });
            (n_eye, reflect)
        } else {
            (None, None)
        };
        for u in &self.units {
            let mut tc = input[u.unit];
            if let Some(generate) = &u.generate {
                for (k, g) in generate.iter().enumerate() {
                    let Some((mode, plane)) = g else { continue };
                    tc[k] = match mode {
                        TexGenMode::ObjectLinear => dp4(pos, plane),
                        TexGenMode::EyeLinear => dp4(eye, plane),
                        TexGenMode::SphereMap => {
                            // build_sphere_texgen: 1/m = rsq(|r + (0,0,1)|²)·½, then r/m + ½.
                            let r: [f32; 3] = reflect.unwrap_or([0.0; 3]);
                            let q = [r[0], r[1], r[2] + 1.0];
                            let inv_m = rsq(dot3(&q, &q)) * 0.5;
                            r[k.min(1)] * inv_m + 0.5
                        }
                        TexGenMode::ReflectionMap => reflect.map_or(0.0, |r| r[k.min(2)]),
                        TexGenMode::NormalMap => n_eye.map_or(0.0, |n| n[k.min(2)]),
                    };
                }
            }
            out[u.unit] = match &u.matrix {
                Some(m) => transform4(m, &tc),
                None => tc,
            };
        }
    }
}
