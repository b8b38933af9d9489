//! Projecting the polygon onto a plane (libGLU's `normal.c`): the normal
//! given by `gluTessNormal`, or one computed from the vertices; the
//! projection drops the normal's longest axis (not a true projection, as
//! libGLU by default), and a computed normal is turned so that the
//! positive contours are counter-clockwise.

use super::mesh::{HEAD, Mesh};
use crate::glu::tess::MAX_COORD;

fn long_axis(v: [f64; 3]) -> usize {
    let mut i = 0;
    if v[1].abs() > v[0].abs() {
        i = 1;
    }
    if v[2].abs() > v[i].abs() {
        i = 2;
    }
    i
}

/// A normal from the vertex farthest from the line through the extreme
/// vertices along the longest extent.
fn compute_normal(m: &Mesh) -> [f64; 3] {
    let mut max_val = [-2.0 * MAX_COORD; 3];
    let mut min_val = [2.0 * MAX_COORD; 3];
    let mut max_vert = [HEAD; 3];
    let mut min_vert = [HEAD; 3];
    let mut v = m.vert(HEAD).next;
    while v != HEAD {
        let c = m.vert(v).coords;
        for i in 0..3 {
            if c[i] < min_val[i] {
                min_val[i] = c[i];
                min_vert[i] = v;
            }
            if c[i] > max_val[i] {
                max_val[i] = c[i];
                max_vert[i] = v;
            }
        }
        v = m.vert(v).next;
    }
    let mut i = 0;
    if max_val[1] - min_val[1] > max_val[0] - min_val[0] {
        i = 1;
    }
    if max_val[2] - min_val[2] > max_val[i] - min_val[i] {
        i = 2;
    }
    if min_val[i] >= max_val[i] {
        // All vertices at one point: any normal.
        return [0.0, 0.0, 1.0];
    }
    let (v1, v2) = (m.vert(min_vert[i]).coords, m.vert(max_vert[i]).coords);
    let d1 = [v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]];
    let mut max_len2 = 0.0;
    let mut norm = [0.0; 3];
    let mut v = m.vert(HEAD).next;
    while v != HEAD {
        let c = m.vert(v).coords;
        let d2 = [c[0] - v2[0], c[1] - v2[1], c[2] - v2[2]];
        let t = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]];
        let len2 = t[0] * t[0] + t[1] * t[1] + t[2] * t[2];
        if len2 > max_len2 {
            max_len2 = len2;
            norm = t;
        }
        v = m.vert(v).next;
    }
    if max_len2 <= 0.0 {
        // All vertices on a line: any normal perpendicular to it.
        norm = [0.0; 3];
        norm[long_axis(d1)] = 1.0;
    }
    norm
}

/// Flips t when the positive contours came out clockwise.
fn check_orientation(m: &mut Mesh) {
    let mut area = 0.0;
    let mut f = m.face(HEAD).next;
    while f != HEAD {
        let start = m.face(f).an_edge;
        if m.winding(start) > 0 {
            let mut e = start;
            loop {
                let (o, d) = (m.vert(m.org(e)), m.vert(m.dst(e)));
                area += (o.s - d.s) * (o.t + d.t);
                e = m.lnext(e);
                if e == start {
                    break;
                }
            }
        }
        f = m.face(f).next;
    }
    if area < 0.0 {
        let mut v = m.vert(HEAD).next;
        while v != HEAD {
            let vert = m.vert_mut(v);
            vert.t = -vert.t;
            v = vert.next;
        }
    }
}

/// `__gl_projectPolygon`: every vertex's (s, t).
pub fn project_polygon(m: &mut Mesh, normal: [f64; 3]) {
    let computed = normal == [0.0; 3];
    let norm = if computed { compute_normal(m) } else { normal };
    let i = long_axis(norm);
    let mut s_unit = [0.0; 3];
    let mut t_unit = [0.0; 3];
    s_unit[(i + 1) % 3] = 1.0;
    t_unit[(i + 1) % 3] = if norm[i] > 0.0 { -0.0 } else { 0.0 };
    t_unit[(i + 2) % 3] = if norm[i] > 0.0 { 1.0 } else { -1.0 };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut v = m.vert(HEAD).next;
    while v != HEAD {
        let vert = m.vert_mut(v);
        vert.s = dot(vert.coords, s_unit);
        vert.t = dot(vert.coords, t_unit);
        v = vert.next;
    }
    if computed {
        check_orientation(m);
    }
}
