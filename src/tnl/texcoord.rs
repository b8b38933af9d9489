//! Texture coordinates of the vertex stage: `glTexGen`, then the texture
//! matrix, for the units a draw samples — as Mesa's fixed-function vertex
//! program builds them (`build_texture_transform` in `ffvertex_prog.c`): a
//! unit without coordinate generation and with an identity matrix passes its
//! coordinates through untouched.

use crate::state::State;
use crate::state::matrix::Matrix;
use crate::texture::{MAX_TEXTURE_UNITS, TexGenMode};

use super::transform4;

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
}

/// DP4 as the vertex program computes it (the lowered dot: highest component first).
#[inline(always)]
pub(crate) fn dp4(a: &[f32; 4], b: &[f32; 4]) -> f32 {
    ((a[3] * b[3] + a[2] * b[2]) + a[1] * b[1]) + a[0] * b[0]
}

fn normalize3(v: [f32; 3]) -> [f32; 3] {
    let len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if len2 == 0.0 {
        return v;
    }
    let r = 1.0 / len2.sqrt();
    v.map(|c| c * r)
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
        TexCoordStage { units, normal_matrix, needs_eye }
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
        for u in &self.units {
            let mut tc = input[u.unit];
            if let Some(generate) = &u.generate {
                let n_eye = self.normal_matrix.map(|inv| {
                    let n = std::array::from_fn(|r| {
                        inv[r * 4] * normal[0] + inv[r * 4 + 1] * normal[1] + inv[r * 4 + 2] * normal[2]
                    });
                    if normalize { normalize3(n) } else { n }
                });
                let eye_hat = normalize3([eye[0], eye[1], eye[2]]);
                // Reflection of the eye direction about the normal.
                let reflect = n_eye.map(|n| {
                    let d = 2.0 * (n[0] * eye_hat[0] + n[1] * eye_hat[1] + n[2] * eye_hat[2]);
                    [eye_hat[0] - n[0] * d, eye_hat[1] - n[1] * d, eye_hat[2] - n[2] * d]
                });
                for (k, g) in generate.iter().enumerate() {
                    let Some((mode, plane)) = g else { continue };
                    tc[k] = match mode {
                        TexGenMode::ObjectLinear => dp4(pos, plane),
                        TexGenMode::EyeLinear => dp4(eye, plane),
                        TexGenMode::SphereMap => {
                            let r = reflect.unwrap_or([0.0; 3]);
                            let m = 2.0 * (r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0) * (r[2] + 1.0)).sqrt();
                            if m == 0.0 { 0.5 } else { r[k.min(1)] / m + 0.5 }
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
