//! The evaluator commands of [`Context`]: maps, grids, and evaluation as
//! Mesa's vbo module does it (an evaluated colour, normal or texture
//! coordinate goes to that one vertex; the current values stay).

use super::Context;
use crate::consts::*;
use crate::eval::{self, MAX_EVAL_ORDER, Map1, Map2};
use crate::gl::Gl;
use crate::state::enums::PrimitiveMode;
use crate::state::error::GlError;

/// Map kinds (by `GL_MAP1_COLOR_4` order) Mesa evaluates for the vertex's
/// attributes, in its order: colour, the texture map of most components,
/// the normal; then the vertex map (4 before 3).
const ATTRIBUTE_KINDS: [&[usize]; 3] = [&[0], &[6, 5, 4, 3], &[2]];
const VERTEX_KINDS: [usize; 2] = [8, 7];

impl Context {
    fn map_enabled(&self, dims: usize, kind: usize) -> bool {
        let base = if dims == 1 { GL_MAP1_COLOR_4 } else { GL_MAP2_COLOR_4 };
        self.state.stored_cap(base + kind as u32)
    }

    /// `glMap1f`/`glMap1d`: `points` from the first control point on, `stride` values apart.
    pub fn map1(&mut self, target: u32, u1: f32, u2: f32, stride: i32, order: i32, points: &[f32]) {
        compile!(self, let points = points.to_vec(); |c| c.map1(target, u1, u2, stride, order, &points));
        if !self.outside_begin() {
            return;
        }
        let Some((kind, 1)) = eval::target_kind(target) else {
            return self.error.set(GlError::InvalidEnum);
        };
        let dim = eval::dims(kind);
        if u1 == u2 || !(1..=MAX_EVAL_ORDER as i32).contains(&order) || stride < dim as i32 {
            return self.error.set(GlError::InvalidValue);
        }
        let (order, stride) = (order as usize, stride as usize);
        if points.len() < (order - 1) * stride + dim {
            return self.error.set(GlError::InvalidValue);
        }
        let compact = (0..order).flat_map(|i| points[i * stride..i * stride + dim].iter().copied()).collect();
        self.eval_maps.map1[kind] = Map1 { u: [u1, u2], du: 1.0 / (u2 - u1), order, points: compact };
    }

    /// `glMap2f`/`glMap2d`.
    #[allow(clippy::too_many_arguments)]
    pub fn map2(
        &mut self,
        target: u32,
        u: [f32; 2],
        ustride: i32,
        uorder: i32,
        v: [f32; 2],
        vstride: i32,
        vorder: i32,
        points: &[f32],
    ) {
        compile!(self, let points = points.to_vec(); |c| c.map2(target, u, ustride, uorder, v, vstride, vorder, &points));
        if !self.outside_begin() {
            return;
        }
        let Some((kind, 2)) = eval::target_kind(target) else {
            return self.error.set(GlError::InvalidEnum);
        };
        let dim = eval::dims(kind);
        let orders_ok = |o: i32| (1..=MAX_EVAL_ORDER as i32).contains(&o);
        if u[0] == u[1] || v[0] == v[1] || !orders_ok(uorder) || !orders_ok(vorder) {
            return self.error.set(GlError::InvalidValue);
        }
        if ustride < dim as i32 || vstride < dim as i32 {
            return self.error.set(GlError::InvalidValue);
        }
        let (uo, vo, us, vs) = (uorder as usize, vorder as usize, ustride as usize, vstride as usize);
        if points.len() < (uo - 1) * us + (vo - 1) * vs + dim {
            return self.error.set(GlError::InvalidValue);
        }
        let compact = (0..uo)
            .flat_map(|i| (0..vo).map(move |j| (i, j)))
            .flat_map(|(i, j)| points[i * us + j * vs..i * us + j * vs + dim].iter().copied())
            .collect();
        self.eval_maps.map2[kind] =
            Map2 { u, v, du: 1.0 / (u[1] - u[0]), dv: 1.0 / (v[1] - v[0]), uorder: uo, vorder: vo, points: compact };
    }

    /// `glGetMap{f,d,i}v`: `GL_COEFF`, `GL_ORDER` or `GL_DOMAIN` of a map.
    pub fn get_map(&mut self, target: u32, query: u32) -> Option<Vec<f64>> {
        let Some((kind, dims)) = eval::target_kind(target) else {
            self.error.set(GlError::InvalidEnum);
            return None;
        };
        let f = |v: &[f32]| v.iter().map(|&x| x as f64).collect::<Vec<_>>();
        Some(match (query, dims) {
            (GL_COEFF, 1) => f(&self.eval_maps.map1[kind].points),
            (GL_COEFF, _) => f(&self.eval_maps.map2[kind].points),
            (GL_ORDER, 1) => vec![self.eval_maps.map1[kind].order as f64],
            (GL_ORDER, _) => vec![self.eval_maps.map2[kind].uorder as f64, self.eval_maps.map2[kind].vorder as f64],
            (GL_DOMAIN, 1) => f(&self.eval_maps.map1[kind].u),
            (GL_DOMAIN, _) => {
                let m = &self.eval_maps.map2[kind];
                f(&[m.u[0], m.u[1], m.v[0], m.v[1]])
            }
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        })
    }

    /// `glMapGrid1f`.
    pub fn map_grid1(&mut self, n: i32, u1: f32, u2: f32) {
        compile!(self; |c| c.map_grid1(n, u1, u2));
        if !self.outside_begin() {
            return;
        }
        if n < 1 {
            return self.error.set(GlError::InvalidValue);
        }
        let g = &mut self.state.eval_grid;
        (g.n1, g.u1, g.du1) = (n, [u1, u2], (u2 - u1) / n as f32);
    }

    /// `glMapGrid2f`.
    pub fn map_grid2(&mut self, un: i32, u: [f32; 2], vn: i32, v: [f32; 2]) {
        compile!(self; |c| c.map_grid2(un, u, vn, v));
        if !self.outside_begin() {
            return;
        }
        if un < 1 || vn < 1 {
            return self.error.set(GlError::InvalidValue);
        }
        let g = &mut self.state.eval_grid;
        (g.n2, g.u2, g.v2) = ([un, vn], u, v);
        g.d2 = [(u[1] - u[0]) / un as f32, (v[1] - v[0]) / vn as f32];
    }

    /// The current attributes evaluation overwrites for one vertex.
    fn eval_saved(&self) -> crate::state::Current {
        self.state.current
    }

    fn eval_restore(&mut self, saved: crate::state::Current) {
        let c = &mut self.state.current;
        (c.color, c.normal, c.texcoord[0]) = (saved.color, saved.normal, saved.texcoord[0]);
    }

    /// Give the vertex the evaluated attribute of map kind `kind`.
    fn eval_attribute(&mut self, kind: usize, v: [f32; 4]) {
        match kind {
            0 => self.color4(v[0], v[1], v[2], v[3]),
            2 => self.normal3(v[0], v[1], v[2]),
            _ => self.tex_coord4(v[0], v[1], v[2], v[3]),
        }
    }

    /// `glEvalCoord1f`.
    pub fn eval_coord1(&mut self, u: f32) {
        compile!(self; |c| c.eval_coord1(u));
        let saved = self.eval_saved();
        for kinds in ATTRIBUTE_KINDS {
            if let Some(&kind) = kinds.iter().find(|&&k| self.map_enabled(1, k)) {
                let m = &self.eval_maps.map1[kind];
                let mut out = [0.0, 0.0, 0.0, 1.0];
                eval::horner_curve(&m.points, &mut out, (u - m.u[0]) * m.du, eval::dims(kind), m.order);
                self.eval_attribute(kind, out);
            }
        }
        if let Some(&kind) = VERTEX_KINDS.iter().find(|&&k| self.map_enabled(1, k)) {
            let m = &self.eval_maps.map1[kind];
            let mut p = [0.0, 0.0, 0.0, 1.0];
            eval::horner_curve(&m.points, &mut p, (u - m.u[0]) * m.du, eval::dims(kind), m.order);
            self.vertex4(p[0], p[1], p[2], p[3]);
        }
        self.eval_restore(saved);
    }

    /// `glEvalCoord2f` (with `GL_AUTO_NORMAL`, the normal of the vertex map's surface).
    pub fn eval_coord2(&mut self, u: f32, v: f32) {
        compile!(self; |c| c.eval_coord2(u, v));
        let saved = self.eval_saved();
        for kinds in ATTRIBUTE_KINDS {
            if let Some(&kind) = kinds.iter().find(|&&k| self.map_enabled(2, k)) {
                let m = &self.eval_maps.map2[kind];
                let mut out = [0.0, 0.0, 0.0, 1.0];
                let (uu, vv) = ((u - m.u[0]) * m.du, (v - m.v[0]) * m.dv);
                eval::horner_surf(&m.points, &mut out, uu, vv, eval::dims(kind), m.uorder, m.vorder);
                self.eval_attribute(kind, out);
            }
        }
        if let Some(&kind) = VERTEX_KINDS.iter().find(|&&k| self.map_enabled(2, k)) {
            let m = &self.eval_maps.map2[kind];
            let dim = eval::dims(kind);
            let (uu, vv) = ((u - m.u[0]) * m.du, (v - m.v[0]) * m.dv);
            let mut p = [0.0, 0.0, 0.0, 1.0];
            if self.state.stored_cap(GL_AUTO_NORMAL) {
                let (mut du, mut dv) = ([0.0f32; 4], [0.0f32; 4]);
                eval::de_casteljau_surf(&m.points, &mut p, &mut du, &mut dv, uu, vv, dim, m.uorder, m.vorder);
                if dim == 4 {
                    for k in 0..3 {
                        du[k] = du[k] * p[3] - du[3] * p[k];
                        dv[k] = dv[k] * p[3] - dv[3] * p[k];
                    }
                }
                let mut n =
                    [du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]];
                let len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
                if len != 0.0 {
                    let inv = 1.0 / len.sqrt();
                    n = n.map(|x| x * inv);
                }
                self.normal3(n[0], n[1], n[2]);
            } else {
                eval::horner_surf(&m.points, &mut p, uu, vv, dim, m.uorder, m.vorder);
            }
            self.vertex4(p[0], p[1], p[2], p[3]);
        }
        self.eval_restore(saved);
    }

    /// `glEvalPoint1`.
    pub fn eval_point1(&mut self, i: i32) {
        let g = self.state.eval_grid;
        let du = (g.u1[1] - g.u1[0]) / g.n1 as f32;
        self.eval_coord1(i as f32 * du + g.u1[0]);
    }

    /// `glEvalPoint2`.
    pub fn eval_point2(&mut self, i: i32, j: i32) {
        let g = self.state.eval_grid;
        let du = (g.u2[1] - g.u2[0]) / g.n2[0] as f32;
        let dv = (g.v2[1] - g.v2[0]) / g.n2[1] as f32;
        self.eval_coord2(i as f32 * du + g.u2[0], j as f32 * dv + g.v2[0]);
    }

    /// `glEvalMesh1` (`GL_POINT` or `GL_LINE`), as Mesa steps it.
    pub fn eval_mesh1(&mut self, mode: u32, i1: i32, i2: i32) {
        compile!(self; |c| c.eval_mesh1(mode, i1, i2));
        let prim = match mode {
            GL_POINT => PrimitiveMode::Points,
            GL_LINE => PrimitiveMode::LineStrip,
            _ => return self.error.set(GlError::InvalidEnum),
        };
        if !self.map_enabled(1, 8) && !self.map_enabled(1, 7) {
            return;
        }
        let g = self.state.eval_grid;
        let mut u = g.u1[0] + i1 as f32 * g.du1;
        self.begin(prim);
        for _ in i1..=i2 {
            self.eval_coord1(u);
            u += g.du1;
        }
        self.end();
    }

    /// `glEvalMesh2` (`GL_POINT`, `GL_LINE` or `GL_FILL`), as Mesa steps it.
    pub fn eval_mesh2(&mut self, mode: u32, i1: i32, i2: i32, j1: i32, j2: i32) {
        compile!(self; |c| c.eval_mesh2(mode, i1, i2, j1, j2));
        if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return self.error.set(GlError::InvalidEnum);
        }
        if !self.map_enabled(2, 8) && !self.map_enabled(2, 7) {
            return;
        }
        let g = self.state.eval_grid;
        let [du, dv] = g.d2;
        let v1 = g.v2[0] + j1 as f32 * dv;
        let u1 = g.u2[0] + i1 as f32 * du;
        match mode {
            GL_POINT => {
                self.begin(PrimitiveMode::Points);
                let mut v = v1;
                for _ in j1..=j2 {
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.eval_coord2(u, v);
                        u += du;
                    }
                    v += dv;
                }
                self.end();
            }
            GL_LINE => {
                let mut v = v1;
                for _ in j1..=j2 {
                    self.begin(PrimitiveMode::LineStrip);
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.eval_coord2(u, v);
                        u += du;
                    }
                    self.end();
                    v += dv;
                }
                let mut u = u1;
                for _ in i1..=i2 {
                    self.begin(PrimitiveMode::LineStrip);
                    let mut v = v1;
                    for _ in j1..=j2 {
                        self.eval_coord2(u, v);
                        v += dv;
                    }
                    self.end();
                    u += du;
                }
            }
            _ => {
                let mut v = v1;
                for _ in j1..j2 {
                    self.begin(PrimitiveMode::TriangleStrip);
                    let mut u = u1;
                    for _ in i1..=i2 {
                        self.eval_coord2(u, v);
                        self.eval_coord2(u, v + dv);
                        u += du;
                    }
                    self.end();
                    v += dv;
                }
            }
        }
    }

    /// The evaluator queries of `glGet`.
    pub(super) fn eval_get(&self, pname: u32) -> Option<Vec<f64>> {
        let g = &self.state.eval_grid;
        Some(match pname {
            GL_MAP1_GRID_DOMAIN => vec![g.u1[0] as f64, g.u1[1] as f64],
            GL_MAP1_GRID_SEGMENTS => vec![g.n1 as f64],
            GL_MAP2_GRID_DOMAIN => [g.u2[0], g.u2[1], g.v2[0], g.v2[1]].iter().map(|&x| x as f64).collect(),
            GL_MAP2_GRID_SEGMENTS => vec![g.n2[0] as f64, g.n2[1] as f64],
            GL_MAX_EVAL_ORDER => vec![MAX_EVAL_ORDER as f64],
            _ => return None,
        })
    }
}
