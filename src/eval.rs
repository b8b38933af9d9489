//! Evaluators (`glMap1`, `glMap2`, `glEvalCoord`): Bézier maps and their
//! evaluation with Mesa's arithmetic (`math/m_eval.c`): Horner's scheme for
//! points, de Casteljau's for a surface point with its partial derivatives
//! (`GL_AUTO_NORMAL`).

use crate::consts::*;

/// `GL_MAX_EVAL_ORDER` (Mesa's).
pub const MAX_EVAL_ORDER: usize = 30;

/// The nine kinds of map, by `GL_MAP1_COLOR_4` order (`GL_MAP2_*` alike).
pub const MAP_KINDS: usize = 9;

/// Components of map kind `k` (color 4, index 1, normal 3, texture 1–4, vertex 3 and 4).
pub fn dims(k: usize) -> usize {
    [4, 1, 3, 1, 2, 3, 4, 3, 4][k]
}

/// A curve map (`glMap1`).
#[derive(Clone, Debug, PartialEq)]
pub struct Map1 {
    /// The domain's ends.
    pub u: [f32; 2],
    /// `1 / (u2 − u1)`, as Mesa keeps it.
    pub du: f32,
    /// Control points.
    pub order: usize,
    /// `order` points of the kind's components each.
    pub points: Vec<f32>,
}

/// A surface map (`glMap2`).
#[derive(Clone, Debug, PartialEq)]
pub struct Map2 {
    /// The u domain's ends.
    pub u: [f32; 2],
    /// The v domain's ends.
    pub v: [f32; 2],
    /// `1 / (u2 − u1)`.
    pub du: f32,
    /// `1 / (v2 − v1)`.
    pub dv: f32,
    /// Control points in u.
    pub uorder: usize,
    /// Control points in v.
    pub vorder: usize,
    /// `uorder × vorder` points (v varying fastest).
    pub points: Vec<f32>,
}

/// Mesa's initial control point of each kind (one point, order 1).
fn initial_point(k: usize) -> Vec<f32> {
    match k {
        0 => vec![1.0, 1.0, 1.0, 1.0],
        1 => vec![1.0],
        2 => vec![0.0, 0.0, 1.0],
        3 => vec![0.0],
        4 => vec![0.0, 0.0],
        5 => vec![0.0, 0.0, 0.0],
        6 => vec![0.0, 0.0, 0.0, 1.0],
        7 => vec![0.0, 0.0, 0.0],
        _ => vec![0.0, 0.0, 0.0, 1.0],
    }
}

/// Every map.
#[derive(Clone, Debug, PartialEq)]
pub struct Maps {
    /// Curve maps by kind.
    pub map1: Vec<Map1>,
    /// Surface maps by kind.
    pub map2: Vec<Map2>,
}

impl Default for Maps {
    fn default() -> Self {
        Maps {
            map1: (0..MAP_KINDS).map(|k| Map1 { u: [0.0, 1.0], du: 1.0, order: 1, points: initial_point(k) }).collect(),
            map2: (0..MAP_KINDS)
                .map(|k| Map2 {
                    u: [0.0, 1.0],
                    v: [0.0, 1.0],
                    du: 1.0,
                    dv: 1.0,
                    uorder: 1,
                    vorder: 1,
                    points: initial_point(k),
                })
                .collect(),
        }
    }
}

/// The kind and dimension (1 or 2) of a map target.
pub fn target_kind(target: u32) -> Option<(usize, usize)> {
    match target {
        t if (GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4).contains(&t) => Some(((t - GL_MAP1_COLOR_4) as usize, 1)),
        t if (GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4).contains(&t) => Some(((t - GL_MAP2_COLOR_4) as usize, 2)),
        _ => None,
    }
}

/// `glMapGrid1` and `glMapGrid2` (the evaluator state `GL_EVAL_BIT` saves).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// Curve grid: segments, domain, and `(u2 − u1) / n` as Mesa keeps it.
    pub n1: i32,
    /// See `n1`.
    pub u1: [f32; 2],
    /// See `n1`.
    pub du1: f32,
    /// Surface grid: segments in u and v, domains, steps.
    pub n2: [i32; 2],
    /// See `n2`.
    pub u2: [f32; 2],
    /// See `n2`.
    pub v2: [f32; 2],
    /// See `n2`.
    pub d2: [f32; 2],
}

impl Default for Grid {
    fn default() -> Self {
        Grid { n1: 1, u1: [0.0, 1.0], du1: 1.0, n2: [1, 1], u2: [0.0, 1.0], v2: [0.0, 1.0], d2: [1.0, 1.0] }
    }
}

/// `1/i` as Mesa tabulates it.
fn inv(i: usize) -> f32 {
    1.0 / i as f32
}

/// `_math_horner_bezier_curve`: the curve of `order` points of `dim`
/// components at `t`, into `out`.
pub fn horner_curve(cp: &[f32], out: &mut [f32], t: f32, dim: usize, order: usize) {
    if order < 2 {
        out[..dim].copy_from_slice(&cp[..dim]);
        return;
    }
    let mut bincoeff = (order - 1) as f32;
    let s = 1.0 - t;
    for k in 0..dim {
        out[k] = s * cp[k] + bincoeff * t * cp[dim + k];
    }
    let mut powert = t * t;
    for i in 2..order {
        bincoeff *= (order - i) as f32;
        bincoeff *= inv(i);
        let p = &cp[i * dim..];
        for k in 0..dim {
            out[k] = s * out[k] + bincoeff * powert * p[k];
        }
        powert *= t;
    }
}

/// `_math_horner_bezier_surf`.
pub fn horner_surf(cn: &[f32], out: &mut [f32], u: f32, v: f32, dim: usize, uorder: usize, vorder: usize) {
    let uinc = vorder * dim;
    if vorder > uorder {
        if uorder < 2 {
            return horner_curve(cn, out, v, dim, vorder);
        }
        // The control polygon of the curve in v, from curves in u.
        let mut cp = vec![0.0f32; vorder * dim];
        for j in 0..vorder {
            let ucp = |i: usize, k: usize| cn[i * uinc + j * dim + k];
            let mut bincoeff = (uorder - 1) as f32;
            let s = 1.0 - u;
            for k in 0..dim {
                cp[j * dim + k] = s * ucp(0, k) + bincoeff * u * ucp(1, k);
            }
            let mut poweru = u * u;
            for i in 2..uorder {
                bincoeff *= (uorder - i) as f32;
                bincoeff *= inv(i);
                for k in 0..dim {
                    cp[j * dim + k] = s * cp[j * dim + k] + bincoeff * poweru * ucp(i, k);
                }
                poweru *= u;
            }
        }
        horner_curve(&cp, out, v, dim, vorder);
    } else if vorder > 1 {
        let mut cp = vec![0.0f32; uorder * dim];
        for i in 0..uorder {
            horner_curve(&cn[i * uinc..], &mut cp[i * dim..], v, dim, vorder);
        }
        horner_curve(&cp, out, u, dim, uorder);
    } else {
        horner_curve(cn, out, u, dim, uorder);
    }
}

/// `_math_de_casteljau_surf`: the point and its derivative directions in u
/// and v, component by component in Mesa's order of operations.
#[allow(clippy::too_many_arguments)]
pub fn de_casteljau_surf(
    cn: &[f32],
    out: &mut [f32],
    du: &mut [f32],
    dv: &mut [f32],
    u: f32,
    v: f32,
    dim: usize,
    uorder: usize,
    vorder: usize,
) {
    if uorder < 2 || vorder < 2 {
        // Of order 1 in u or v the surface is constant along that parameter:
        // its derivative there is 0, and so the normal (Mesa's code reads
        // past the control points here, and gerel's had panicked).
        horner_surf(cn, out, u, v, dim, uorder, vorder);
        du[..dim].fill(0.0);
        dv[..dim].fill(0.0);
        return;
    }
    let (us, vs) = (1.0 - u, 1.0 - v);
    let minorder = uorder.min(vorder);
    let uinc = vorder * dim;
    let c = |i: usize, j: usize, k: usize| cn[i * uinc + j * dim + k];
    // Scratch: uorder × vorder values (and one more row or column).
    let stride = vorder.max(3);
    let mut d = vec![0.0f32; (uorder.max(3)) * stride];
    let at = |i: usize, j: usize| i * stride + j;
    for k in 0..dim {
        if minorder < 3 {
            if uorder == vorder {
                du[k] = vs * (c(1, 0, k) - c(0, 0, k)) + v * (c(1, 1, k) - c(0, 1, k));
                dv[k] = us * (c(0, 1, k) - c(0, 0, k)) + u * (c(1, 1, k) - c(1, 0, k));
                out[k] = us * (vs * c(0, 0, k) + v * c(0, 1, k)) + u * (vs * c(1, 0, k) + v * c(1, 1, k));
            } else if minorder == uorder {
                d[at(1, 0)] = c(1, 0, k) - c(0, 0, k);
                d[at(0, 0)] = us * c(0, 0, k) + u * c(1, 0, k);
                for j in 0..vorder - 1 {
                    d[at(1, j + 1)] = c(1, j + 1, k) - c(0, j + 1, k);
                    d[at(1, j)] = vs * d[at(1, j)] + v * d[at(1, j + 1)];
                    d[at(0, j + 1)] = us * c(0, j + 1, k) + u * c(1, j + 1, k);
                    d[at(0, j)] = vs * d[at(0, j)] + v * d[at(0, j + 1)];
                }
                for h in minorder..vorder - 1 {
                    for j in 0..vorder - h {
                        d[at(1, j)] = vs * d[at(1, j)] + v * d[at(1, j + 1)];
                        d[at(0, j)] = vs * d[at(0, j)] + v * d[at(0, j + 1)];
                    }
                }
                dv[k] = d[at(0, 1)] - d[at(0, 0)];
                du[k] = vs * d[at(1, 0)] + v * d[at(1, 1)];
                out[k] = vs * d[at(0, 0)] + v * d[at(0, 1)];
            } else {
                d[at(0, 1)] = c(0, 1, k) - c(0, 0, k);
                d[at(0, 0)] = vs * c(0, 0, k) + v * c(0, 1, k);
                for i in 0..uorder - 1 {
                    d[at(i + 1, 1)] = c(i + 1, 1, k) - c(i + 1, 0, k);
                    d[at(i, 1)] = us * d[at(i, 1)] + u * d[at(i + 1, 1)];
                    d[at(i + 1, 0)] = vs * c(i + 1, 0, k) + v * c(i + 1, 1, k);
                    d[at(i, 0)] = us * d[at(i, 0)] + u * d[at(i + 1, 0)];
                }
                for h in minorder..uorder - 1 {
                    for i in 0..uorder - h {
                        d[at(i, 1)] = us * d[at(i, 1)] + u * d[at(i + 1, 1)];
                        d[at(i, 0)] = us * d[at(i, 0)] + u * d[at(i + 1, 0)];
                    }
                }
                du[k] = d[at(1, 0)] - d[at(0, 0)];
                dv[k] = us * d[at(0, 1)] + u * d[at(1, 1)];
                out[k] = us * d[at(0, 0)] + u * d[at(1, 0)];
            }
            continue;
        }
        // First bilinear step, then the remaining ones until the second last.
        for i in 0..uorder - 1 {
            d[at(i, 0)] = us * c(i, 0, k) + u * c(i + 1, 0, k);
            for j in 0..vorder - 1 {
                d[at(i, j + 1)] = us * c(i, j + 1, k) + u * c(i + 1, j + 1, k);
                d[at(i, j)] = vs * d[at(i, j)] + v * d[at(i, j + 1)];
            }
        }
        for h in 2..minorder - 1 {
            for i in 0..uorder - h {
                d[at(i, 0)] = us * d[at(i, 0)] + u * d[at(i + 1, 0)];
                for j in 0..vorder - h {
                    d[at(i, j + 1)] = us * d[at(i, j + 1)] + u * d[at(i + 1, j + 1)];
                    d[at(i, j)] = vs * d[at(i, j)] + v * d[at(i, j + 1)];
                }
            }
        }
        if uorder == vorder {
            du[k] = vs * (d[at(1, 0)] - d[at(0, 0)]) + v * (d[at(1, 1)] - d[at(0, 1)]);
            dv[k] = us * (d[at(0, 1)] - d[at(0, 0)]) + u * (d[at(1, 1)] - d[at(1, 0)]);
            out[k] = us * (vs * d[at(0, 0)] + v * d[at(0, 1)]) + u * (vs * d[at(1, 0)] + v * d[at(1, 1)]);
        } else if minorder == uorder {
            d[at(2, 0)] = d[at(1, 0)] - d[at(0, 0)];
            d[at(0, 0)] = us * d[at(0, 0)] + u * d[at(1, 0)];
            for j in 0..vorder - 1 {
                d[at(2, j + 1)] = d[at(1, j + 1)] - d[at(0, j + 1)];
                d[at(2, j)] = vs * d[at(2, j)] + v * d[at(2, j + 1)];
                d[at(0, j + 1)] = us * d[at(0, j + 1)] + u * d[at(1, j + 1)];
                d[at(0, j)] = vs * d[at(0, j)] + v * d[at(0, j + 1)];
            }
            for h in minorder..vorder - 1 {
                for j in 0..vorder - h {
                    d[at(2, j)] = vs * d[at(2, j)] + v * d[at(2, j + 1)];
                    d[at(0, j)] = vs * d[at(0, j)] + v * d[at(0, j + 1)];
                }
            }
            dv[k] = d[at(0, 1)] - d[at(0, 0)];
            du[k] = vs * d[at(2, 0)] + v * d[at(2, 1)];
            out[k] = vs * d[at(0, 0)] + v * d[at(0, 1)];
        } else {
            d[at(0, 2)] = d[at(0, 1)] - d[at(0, 0)];
            d[at(0, 0)] = vs * d[at(0, 0)] + v * d[at(0, 1)];
            for i in 0..uorder - 1 {
                d[at(i + 1, 2)] = d[at(i + 1, 1)] - d[at(i + 1, 0)];
                d[at(i, 2)] = us * d[at(i, 2)] + u * d[at(i + 1, 2)];
                d[at(i + 1, 0)] = vs * d[at(i + 1, 0)] + v * d[at(i + 1, 1)];
                d[at(i, 0)] = us * d[at(i, 0)] + u * d[at(i + 1, 0)];
            }
            for h in minorder..uorder - 1 {
                for i in 0..uorder - h {
                    d[at(i, 2)] = us * d[at(i, 2)] + u * d[at(i + 1, 2)];
                    d[at(i, 0)] = us * d[at(i, 0)] + u * d[at(i + 1, 0)];
                }
            }
            du[k] = d[at(1, 0)] - d[at(0, 0)];
            dv[k] = us * d[at(0, 2)] + u * d[at(1, 2)];
            out[k] = us * d[at(0, 0)] + u * d[at(1, 0)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quadratic_curve_and_a_bilinear_patch() {
        let mut out = [0.0; 2];
        horner_curve(&[0.0, 0.0, 1.0, 2.0, 2.0, 0.0], &mut out, 0.5, 2, 3);
        assert_eq!(out, [1.0, 1.0]);
        let patch = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0];
        let (mut p, mut du, mut dv) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        de_casteljau_surf(&patch, &mut p, &mut du, &mut dv, 0.5, 0.5, 3, 2, 2);
        assert_eq!(p, [0.5, 0.5, 0.25]);
        horner_surf(&patch, &mut p, 0.5, 0.5, 3, 2, 2);
        assert_eq!(p, [0.5, 0.5, 0.25]);
    }
}
