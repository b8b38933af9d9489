//! Homogeneous clipping of triangles against the view volume, as Mesa's
//! `draw_pipe_clip.c` does it: planes in the order x ≤ w, x ≥ −w, y ≤ w,
//! y ≥ −w, z ≥ −w, z ≤ w; new vertices interpolated in clip space and mapped
//! to the window in plain `f32`; only triangles that cross a plane are clipped.

use super::Vert;
use crate::raster::setup::Varyings;
use crate::state::MAX_CLIP_PLANES;

/// The enabled user clip planes of a draw, in clip space (Mesa's
/// `_ClipUserPlane`: the eye-space plane times the inverse projection).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UserPlanes {
    /// Plane `i` is clip plane 6 + i.
    pub planes: [[f32; 4]; MAX_CLIP_PLANES],
    /// Bit i: `GL_CLIP_PLANEi` is enabled.
    pub enabled: u8,
}

/// Plane distance of a clip-space position: ≥ 0 inside. Planes 0–5 are the
/// view volume's, 6–13 the user planes (`dot4` in C order, as
/// `draw_pipe_clip.c`'s `getclipdist`).
#[inline]
pub fn plane_distance(p: &[f32; 4], plane: usize, user: &UserPlanes) -> f32 {
    match plane {
        0 => p[3] - p[0],
        1 => p[0] + p[3],
        2 => p[3] - p[1],
        3 => p[1] + p[3],
        4 => p[2] + p[3],
        5 => p[3] - p[2],
        _ => {
            let q = &user.planes[plane - 6];
            p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3]
        }
    }
}

/// Bit i set when the position is outside plane i (user planes from bit 6).
#[inline]
pub fn clip_mask(p: &[f32; 4], user: &UserPlanes) -> u16 {
    let mut m = 0;
    for plane in 0..6 {
        if plane_distance(p, plane, user) < 0.0 {
            m |= 1 << plane;
        }
    }
    if user.enabled != 0 {
        for i in 0..MAX_CLIP_PLANES {
            if user.enabled & (1 << i) != 0 && plane_distance(p, 6 + i, user) < 0.0 {
                m |= 1 << (6 + i);
            }
        }
    }
    m
}

fn lerp4(t: f32, out: &[f32; 4], inn: &[f32; 4]) -> [f32; 4] {
    std::array::from_fn(|c| out[c] + t * (inn[c] - out[c]))
}

/// The window mapping used for vertices the clipper creates.
#[derive(Clone, Copy, Debug)]
pub struct WindowMap {
    /// Viewport scale (y negative: y-down).
    pub scale: [f32; 3],
    /// Viewport translate.
    pub translate: [f32; 3],
}

/// A vertex made on a clip plane between `out` and `inn` at parameter `t`.
/// When the draw has varyings (`var`), the new vertex's are interpolated and
/// appended there.
pub fn interpolate(t: f32, out: &Vert, inn: &Vert, map: &WindowMap, var: Option<&mut Vec<Varyings>>) -> Vert {
    let clip = lerp4(t, &out.clip, &inn.clip);
    let oow = 1.0 / clip[3];
    let mut v = *out;
    v.clip = clip;
    v.mask = 0;
    v.screen.x = clip[0] * oow * map.scale[0] + map.translate[0];
    v.screen.y = clip[1] * oow * map.scale[1] + map.translate[1];
    v.screen.z = clip[2] * oow * map.scale[2] + map.translate[2];
    v.screen.oow = oow;
    v.screen.color = lerp4(t, &out.screen.color, &inn.screen.color);
    v.screen.spec = lerp4(t, &out.screen.spec, &inn.screen.spec);
    v.screen.back = lerp4(t, &out.screen.back, &inn.screen.back);
    v.screen.back_spec = lerp4(t, &out.screen.back_spec, &inn.screen.back_spec);
    if let Some(vs) = var {
        let (a, b) = (vs[out.attr as usize], vs[inn.attr as usize]);
        let mut n = Varyings { fog: a.fog + t * (b.fog - a.fog), ..Varyings::default() };
        for (k, tc) in n.tex.iter_mut().enumerate() {
            *tc = lerp4(t, &a.tex[k], &b.tex[k]);
        }
        v.attr = vs.len() as u32;
        vs.push(n);
    }
    v
}

/// A clipped triangle: a convex polygon, and for each vertex whether the
/// edge from it to the next is a boundary edge of the primitive the triangle
/// came from (the polygon's outline in `GL_LINE` mode).
#[derive(Debug, Default)]
pub struct Polygon {
    /// The vertices, in the triangle's winding.
    pub verts: Vec<Vert>,
    /// `boundary[i]`: the edge `verts[i]` → `verts[i + 1]` (cyclically).
    pub boundary: Vec<bool>,
}

/// Clip the triangle `tri` (whose vertices' masks are not all zero), whose
/// edge `i` (from `tri[i]` to the next) is a boundary edge when `edges[i]`,
/// and return the polygon, empty when nothing is left. `flat` copies the
/// provoking vertex's colours to the polygon's first vertex, as Mesa does.
///
/// Edge flags follow `do_clip_tri`: an edge cut by a plane keeps its
/// boundary flag; the edge a view-volume plane creates is hidden by the
/// vertex edge flag of the vertex starting it (false), the one a user plane
/// creates is shown (true), and a vertex where the outline comes back in
/// takes the edge flag of the outside vertex before it.
pub fn clip_triangle(
    tri: [&Vert; 3],
    edges: [bool; 3],
    mut mask: u16,
    map: &WindowMap,
    flat: bool,
    user: &UserPlanes,
    mut var: Option<&mut Vec<Varyings>>,
) -> Polygon {
    let mut poly = Polygon { verts: tri.iter().map(|v| **v).collect(), boundary: edges.to_vec() };
    let provoking = *tri[2];
    while mask != 0 && poly.verts.len() >= 3 {
        let plane = mask.trailing_zeros() as usize;
        mask &= !(1 << plane);
        let n = poly.verts.len();
        let mut out = Polygon { verts: Vec::with_capacity(n + 1), boundary: Vec::with_capacity(n + 1) };
        let (mut prev, mut edge_prev) = (poly.verts[0], poly.boundary[0]);
        let mut dp_prev = plane_distance(&prev.clip, plane, user);
        if !dp_prev.is_finite() {
            return Polygon::default();
        }
        for i in 1..=n {
            let (vert, edge) = (poly.verts[i % n], poly.boundary[i % n]);
            let dp = plane_distance(&vert.clip, plane, user);
            if !dp.is_finite() {
                return Polygon::default();
            }
            let different_sign = if dp_prev >= 0.0 {
                out.verts.push(prev);
                out.boundary.push(edge_prev);
                dp < 0.0
            } else {
                dp >= 0.0
            };
            if different_sign {
                let denom = dp - dp_prev;
                let (mut new_vert, new_edge) = if dp < 0.0 {
                    let v = if -dp < dp_prev {
                        interpolate(dp / denom, &vert, &prev, map, var.as_deref_mut())
                    } else {
                        interpolate(-dp_prev / denom, &prev, &vert, map, var.as_deref_mut())
                    };
                    // Going out: the new vertex starts the edge along the plane.
                    (v, if plane >= 6 { (true, true) } else { (false, edge_prev) })
                } else {
                    let v = if -dp_prev < dp {
                        interpolate(-dp_prev / denom, &prev, &vert, map, var.as_deref_mut())
                    } else {
                        interpolate(dp / denom, &vert, &prev, map, var.as_deref_mut())
                    };
                    (v, (prev.edge, edge_prev))
                };
                new_vert.edge = new_edge.0;
                out.verts.push(new_vert);
                out.boundary.push(new_edge.1);
            }
            (prev, edge_prev) = (vert, edge);
            dp_prev = dp;
        }
        poly = out;
    }
    if poly.verts.len() < 3 {
        return Polygon::default();
    }
    let first = &mut poly.verts[0];
    if flat && *first != provoking {
        first.screen.color = provoking.screen.color;
        first.screen.spec = provoking.screen.spec;
        first.screen.back = provoking.screen.back;
        first.screen.back_spec = provoking.screen.back_spec;
    }
    poly
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vert(x: f32, y: f32, z: f32, w: f32) -> Vert {
        let mut v = Vert::default();
        v.clip = [x, y, z, w];
        v.mask = clip_mask(&v.clip, &UserPlanes::default());
        v
    }

    #[test]
    fn triangle_crossing_near_plane_is_cut_on_it() {
        let map = WindowMap { scale: [1.0; 3], translate: [0.0; 3] };
        let (a, b, c) = (vert(0.0, 0.0, -2.0, 1.0), vert(0.5, 0.0, 0.0, 1.0), vert(0.0, 0.5, 0.0, 1.0));
        let poly =
            clip_triangle([&a, &b, &c], [true; 3], a.mask | b.mask | c.mask, &map, false, &UserPlanes::default(), None);
        let poly = poly.verts;
        assert_eq!(poly.len(), 4);
        for v in &poly {
            assert!(v.clip[2] >= -v.clip[3] - 1e-6);
        }
        // The exact intersection of edge a-b with z = -w is at t = 1/2 from a.
        assert!(poly.iter().any(|v| (v.clip[0] - 0.25).abs() < 1e-6 && (v.clip[2] + 1.0).abs() < 1e-6));
    }

    #[test]
    fn only_the_primitive_s_own_edges_stay_outline_edges() {
        let map = WindowMap { scale: [1.0; 3], translate: [0.0; 3] };
        let (mut a, mut b, mut c) = (vert(0.0, 0.0, -2.0, 1.0), vert(0.5, 0.0, 0.0, 1.0), vert(0.0, 0.5, 0.0, 1.0));
        (a.edge, b.edge, c.edge) = (true, true, true);
        // b→c is an inner diagonal of a quad; a is behind the near plane.
        let poly = clip_triangle([&a, &b, &c], [true, false, true], a.mask, &map, false, &UserPlanes::default(), None);
        // Where a→b comes back in, b, c, where c→a goes out.
        let shown: Vec<bool> = poly.verts.iter().zip(&poly.boundary).map(|(v, &e)| v.edge && e).collect();
        assert_eq!(poly.verts.len(), 4);
        assert_eq!(shown, [true, false, true, false]);
        // Cut by a user plane instead, the edge along it is drawn.
        let user = UserPlanes { planes: [[0.0, 0.0, 1.0, 1.0]; MAX_CLIP_PLANES], enabled: 1 };
        let poly = clip_triangle([&a, &b, &c], [true, false, true], 1 << 6, &map, false, &user, None);
        let shown: Vec<bool> = poly.verts.iter().zip(&poly.boundary).map(|(v, &e)| v.edge && e).collect();
        assert_eq!(shown, [true, false, true, true]);
    }

    #[test]
    fn nan_vertex_drops_the_triangle() {
        let map = WindowMap { scale: [1.0; 3], translate: [0.0; 3] };
        let (a, b, c) = (vert(f32::NAN, 0.0, 0.0, 1.0), vert(2.0, 0.0, 0.0, 1.0), vert(0.0, 0.5, 0.0, 1.0));
        assert!(clip_triangle([&a, &b, &c], [true; 3], 1, &map, false, &UserPlanes::default(), None).verts.is_empty());
    }
}
