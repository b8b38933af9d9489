//! The tessellation handed to the callbacks (libGLU's `render.c`): the
//! inside faces grouped greedily into the largest fan or strip around each
//! (triangles left alone go out together as `GL_TRIANGLES` at the end), or
//! every triangle alone with edge flags when an edge-flag callback is set,
//! or the boundary as line loops; and the shortcut for a single convex
//! contour that never builds a mesh.

use super::mesh::{HEAD, Id, Mesh, NIL, sym};
use super::{TessCallbacks, WindingRule};
use crate::consts::{GL_LINE_LOOP, GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP, GL_TRIANGLES};

#[derive(Clone, Copy)]
enum Group {
    Triangle,
    Fan,
    Strip,
}

#[derive(Clone, Copy)]
struct FaceCount {
    size: i64,
    start: Id,
    group: Group,
}

struct Renderer<'a> {
    m: &'a mut Mesh,
    cb: &'a mut dyn TessCallbacks,
    polygon: usize,
    flag_boundary: bool,
    /// Triangles no fan or strip took, most recent first.
    lonely: Id,
}

impl Renderer<'_> {
    fn marked(&self, f: Id) -> bool {
        let face = self.m.face(f);
        !face.inside || face.marked
    }

    fn add_to_trail(&mut self, f: Id, trail: &mut Id) {
        let face = self.m.face_mut(f);
        face.trail = *trail;
        face.marked = true;
        *trail = f;
    }

    fn free_trail(&mut self, mut trail: Id) {
        while trail != NIL {
            let face = self.m.face_mut(trail);
            face.marked = false;
            trail = face.trail;
        }
    }

    fn vertex(&mut self, v: Id) {
        let data = self.m.vert(v).data;
        self.cb.vertex(data, self.polygon);
    }

    fn maximum_fan(&mut self, orig: Id) -> FaceCount {
        let mut size = 0;
        let mut trail = NIL;
        let mut e = orig;
        while !self.marked(self.m.lface(e)) {
            self.add_to_trail(self.m.lface(e), &mut trail);
            size += 1;
            e = self.m.onext(e);
        }
        e = orig;
        while !self.marked(self.m.rface(e)) {
            self.add_to_trail(self.m.rface(e), &mut trail);
            size += 1;
            e = self.m.oprev(e);
        }
        self.free_trail(trail);
        FaceCount { size, start: e, group: Group::Fan }
    }

    fn maximum_strip(&mut self, orig: Id) -> FaceCount {
        let (mut head_size, mut tail_size) = (0i64, 0i64);
        let mut trail = NIL;
        let mut e = orig;
        while !self.marked(self.m.lface(e)) {
            self.add_to_trail(self.m.lface(e), &mut trail);
            tail_size += 1;
            e = self.m.dprev(e);
            if self.marked(self.m.lface(e)) {
                break;
            }
            self.add_to_trail(self.m.lface(e), &mut trail);
            tail_size += 1;
            e = self.m.onext(e);
        }
        let tail = e;
        e = orig;
        while !self.marked(self.m.rface(e)) {
            self.add_to_trail(self.m.rface(e), &mut trail);
            head_size += 1;
            e = self.m.oprev(e);
            if self.marked(self.m.rface(e)) {
                break;
            }
            self.add_to_trail(self.m.rface(e), &mut trail);
            head_size += 1;
            e = self.m.dnext(e);
        }
        let head = e;
        let mut size = tail_size + head_size;
        let start = if tail_size % 2 == 0 {
            sym(tail)
        } else if head_size % 2 == 0 {
            head
        } else {
            // Both odd: drop the last triangle so the strip starts right.
            size -= 1;
            self.m.onext(head)
        };
        self.free_trail(trail);
        FaceCount { size, start, group: Group::Strip }
    }

    fn render_maximum_face_group(&mut self, f: Id) {
        let e = self.m.face(f).an_edge;
        let mut max = FaceCount { size: 1, start: e, group: Group::Triangle };
        if !self.flag_boundary {
            let (next, prev) = (self.m.lnext(e), self.m.lprev(e));
            for candidate in [e, next, prev] {
                let c = self.maximum_fan(candidate);
                if c.size > max.size {
                    max = c;
                }
            }
            for candidate in [e, next, prev] {
                let c = self.maximum_strip(candidate);
                if c.size > max.size {
                    max = c;
                }
            }
        }
        match max.group {
            Group::Triangle => {
                let mut lonely = self.lonely;
                self.add_to_trail(self.m.lface(max.start), &mut lonely);
                self.lonely = lonely;
            }
            Group::Fan => self.render_fan(max.start),
            Group::Strip => self.render_strip(max.start),
        }
    }

    fn render_fan(&mut self, mut e: Id) {
        self.cb.begin(GL_TRIANGLE_FAN, self.polygon);
        self.vertex(self.m.org(e));
        self.vertex(self.m.dst(e));
        while !self.marked(self.m.lface(e)) {
            let f = self.m.lface(e);
            self.m.face_mut(f).marked = true;
            e = self.m.onext(e);
            self.vertex(self.m.dst(e));
        }
        self.cb.end(self.polygon);
    }

    fn render_strip(&mut self, mut e: Id) {
        self.cb.begin(GL_TRIANGLE_STRIP, self.polygon);
        self.vertex(self.m.org(e));
        self.vertex(self.m.dst(e));
        while !self.marked(self.m.lface(e)) {
            let f = self.m.lface(e);
            self.m.face_mut(f).marked = true;
            e = self.m.dprev(e);
            self.vertex(self.m.org(e));
            if self.marked(self.m.lface(e)) {
                break;
            }
            let f = self.m.lface(e);
            self.m.face_mut(f).marked = true;
            e = self.m.onext(e);
            self.vertex(self.m.dst(e));
        }
        self.cb.end(self.polygon);
    }

    fn render_lonely_triangles(&mut self) {
        self.cb.begin(GL_TRIANGLES, self.polygon);
        let mut edge_state = None;
        let mut f = self.lonely;
        while f != NIL {
            let start = self.m.face(f).an_edge;
            let mut e = start;
            loop {
                if self.flag_boundary {
                    // An edge is a boundary edge when the face across it is outside.
                    let boundary = !self.m.face(self.m.rface(e)).inside;
                    if edge_state != Some(boundary) {
                        edge_state = Some(boundary);
                        self.cb.edge_flag(boundary, self.polygon);
                    }
                }
                self.vertex(self.m.org(e));
                e = self.m.lnext(e);
                if e == start {
                    break;
                }
            }
            f = self.m.face(f).trail;
        }
        self.cb.end(self.polygon);
    }
}

/// `__gl_renderMesh`.
pub fn render_mesh(m: &mut Mesh, cb: &mut dyn TessCallbacks, polygon: usize) {
    let flag_boundary = cb.flags_boundary();
    let mut r = Renderer { m, cb, polygon, flag_boundary, lonely: NIL };
    let mut f = r.m.face(HEAD).next;
    while f != HEAD {
        r.m.face_mut(f).marked = false;
        f = r.m.face(f).next;
    }
    let mut f = r.m.face(HEAD).next;
    while f != HEAD {
        if r.m.face(f).inside && !r.m.face(f).marked {
            r.render_maximum_face_group(f);
        }
        f = r.m.face(f).next;
    }
    if r.lonely != NIL {
        r.render_lonely_triangles();
    }
}

/// `__gl_renderBoundary`: each inside face's loop.
pub fn render_boundary(m: &Mesh, cb: &mut dyn TessCallbacks, polygon: usize) {
    let mut f = m.face(HEAD).next;
    while f != HEAD {
        if m.face(f).inside {
            cb.begin(GL_LINE_LOOP, polygon);
            let start = m.face(f).an_edge;
            let mut e = start;
            loop {
                cb.vertex(m.vert(m.org(e)).data, polygon);
                e = m.lnext(e);
                if e == start {
                    break;
                }
            }
            cb.end(polygon);
        }
        f = m.face(f).next;
    }
}

/// The turn of the cached contour about `norm`: 1 or −1 when every corner
/// turns the same way (0: degenerate), `None` when they disagree. Without
/// `check`, `norm` is first computed from the corners.
fn cache_normal(cache: &[([f64; 3], usize)], norm: &mut [f64; 3], check: bool) -> Option<i32> {
    let mut sign = 0;
    if !check {
        *norm = [0.0; 3];
    }
    let v0 = cache[0].0;
    let d = |v: [f64; 3]| [v[0] - v0[0], v[1] - v0[1], v[2] - v0[2]];
    let mut c = d(cache[1].0);
    for (v, _) in &cache[2..] {
        let p = c;
        c = d(*v);
        let n = [p[1] * c[2] - p[2] * c[1], p[2] * c[0] - p[0] * c[2], p[0] * c[1] - p[1] * c[0]];
        let dot = n[0] * norm[0] + n[1] * norm[1] + n[2] * norm[2];
        if !check {
            if dot >= 0.0 {
                (0..3).for_each(|k| norm[k] += n[k]);
            } else {
                (0..3).for_each(|k| norm[k] -= n[k]);
            }
        } else if dot != 0.0 {
            let this = if dot > 0.0 { 1 } else { -1 };
            if sign == -this {
                return None;
            }
            sign = this;
        }
    }
    Some(sign)
}

/// `__gl_renderCache`: a single contour that is convex is drawn as one fan
/// (or triangle, or line loop) without the sweep. False when it is not
/// convex and needs the mesh.
pub fn render_cache(
    cache: &[([f64; 3], usize)],
    normal: [f64; 3],
    rule: WindingRule,
    boundary_only: bool,
    cb: &mut dyn TessCallbacks,
    polygon: usize,
) -> bool {
    if cache.len() < 3 {
        return true;
    }
    let mut norm = normal;
    if norm == [0.0; 3] {
        cache_normal(cache, &mut norm, false);
    }
    let Some(sign) = cache_normal(cache, &mut norm, true) else { return false };
    if sign == 0 {
        return true;
    }
    match rule {
        WindingRule::Odd | WindingRule::NonZero => {}
        WindingRule::Positive if sign < 0 => return true,
        WindingRule::Negative if sign > 0 => return true,
        WindingRule::AbsGeqTwo => return true,
        _ => {}
    }
    let primitive = if boundary_only {
        GL_LINE_LOOP
    } else if cache.len() > 3 {
        GL_TRIANGLE_FAN
    } else {
        GL_TRIANGLES
    };
    cb.begin(primitive, polygon);
    cb.vertex(cache[0].1, polygon);
    if sign > 0 {
        cache[1..].iter().for_each(|v| cb.vertex(v.1, polygon));
    } else {
        cache[1..].iter().rev().for_each(|v| cb.vertex(v.1, polygon));
    }
    cb.end(polygon);
    true
}
