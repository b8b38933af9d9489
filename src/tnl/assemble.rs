//! Primitive assembly: turns a mode and a vertex sequence into triangles,
//! lines or points, in the order and with the vertex order llvmpipe uses
//! (`lp_setup_vbuf.c`, `draw_decompose_tmp.h`), because the attribute planes are
//! fitted from the first vertex and the flat colour comes from the last.

use crate::state::enums::PrimitiveMode;

/// A triangle: three vertex indices, the last one provoking, and which of its
/// edges (v0v1, v1v2, v2v0) are polygon boundary edges for `GL_LINE` mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tri {
    /// Vertex indices in emission order.
    pub v: [u32; 3],
    /// Boundary-edge flags: edge i joins `v[i]` and `v[(i+1)%3]`.
    pub edges: [bool; 3],
}

/// Everything a draw decomposes into.
#[derive(Debug, Default)]
pub struct Assembled {
    /// Triangles.
    pub tris: Vec<Tri>,
    /// Lines: two vertex indices each, the second provoking.
    pub lines: Vec<[u32; 2]>,
    /// Points.
    pub points: Vec<u32>,
}

fn tri(v: [usize; 3], edges: [bool; 3]) -> Tri {
    Tri { v: [v[0] as u32, v[1] as u32, v[2] as u32], edges }
}

/// How a draw reaches llvmpipe, which decides how quads are split.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Route {
    /// Drawn with indices (`glDrawElements`), not a linear run.
    pub indexed: bool,
    /// Goes through Mesa's draw pipeline (a vertex needs clipping, or a polygon
    /// mode is not fill) instead of straight to llvmpipe's setup.
    pub pipeline: bool,
    /// Flat shading (llvmpipe's `uses_constant_interp`).
    pub flat: bool,
}

impl Route {
    /// llvmpipe's direct linear path splits smooth quads on the v0–v2 diagonal
    /// (`lp_setup_draw_arrays`); every other path splits on v1–v3.
    fn quads_on_v0_v2(&self) -> bool {
        !self.indexed && !self.pipeline && !self.flat
    }
}

/// Triangle `i − 2` of a triangle strip (`i` ≥ 2): its vertices' places in
/// the strip. Odd triangles swap their first two vertices so the newest
/// stays last (the provoking vertex) and the winding alternates back.
pub fn strip_triangle(i: usize) -> [usize; 3] {
    let odd = i & 1;
    [i + odd - 2, i - odd - 1, i]
}

/// Decompose `n` vertices drawn as `mode`.
pub fn assemble(mode: PrimitiveMode, n: usize, route: Route, out: &mut Assembled) {
    use PrimitiveMode::*;
    match mode {
        Points => out.points.extend((0..n).map(|i| i as u32)),
        Lines => out.lines.extend((0..n / 2).map(|i| [2 * i as u32, 2 * i as u32 + 1])),
        LineStrip | LineLoop => {
            if n >= 2 {
                out.lines.extend((1..n).map(|i| [i as u32 - 1, i as u32]));
                if mode == LineLoop {
                    out.lines.push([n as u32 - 1, 0]);
                }
            }
        }
        Triangles => out.tris.extend((0..n / 3).map(|i| tri([3 * i, 3 * i + 1, 3 * i + 2], [true; 3]))),
        TriangleStrip => out.tris.extend((2..n).map(|i| tri(strip_triangle(i), [true; 3]))),
        TriangleFan => out.tris.extend((2..n).map(|i| tri([0, i - 1, i], [true; 3]))),
        Quads => {
            for q in 0..n / 4 {
                let b = 4 * q;
                if route.quads_on_v0_v2() {
                    out.tris.push(tri([b, b + 1, b + 2], [true, true, false]));
                    out.tris.push(tri([b, b + 2, b + 3], [false, true, true]));
                    continue;
                }
                // Diagonal v1-v3; "GL quads don't follow provoking vertex convention":
                // both halves end with the quad's last vertex.
                out.tris.push(tri([b, b + 1, b + 3], [true, false, true]));
                out.tris.push(tri([b + 1, b + 2, b + 3], [true, true, false]));
            }
        }
        QuadStrip => {
            let mut i = 3;
            while i < n {
                out.tris.push(tri([i - 3, i - 2, i], [true, true, false]));
                out.tris.push(tri([i - 1, i - 3, i], [true, false, true]));
                i += 2;
            }
        }
        Polygon => {
            // (v[i-1], v[i], v0): the first vertex is emitted last and provokes.
            for i in 2..n {
                out.tris.push(tri([i - 1, i, 0], [true, i == n - 1, i == 2]));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tris(mode: PrimitiveMode, n: usize) -> Vec<[u32; 3]> {
        tris_routed(mode, n, Route { indexed: true, ..Default::default() })
    }

    fn tris_routed(mode: PrimitiveMode, n: usize, route: Route) -> Vec<[u32; 3]> {
        let mut a = Assembled::default();
        assemble(mode, n, route, &mut a);
        a.tris.iter().map(|t| t.v).collect()
    }

    #[test]
    fn strip_keeps_newest_vertex_last() {
        assert_eq!(tris(PrimitiveMode::TriangleStrip, 5), vec![[0, 1, 2], [2, 1, 3], [2, 3, 4]]);
    }

    #[test]
    fn quads_and_quad_strip_split_on_the_diagonal_to_the_last_vertex() {
        assert_eq!(tris(PrimitiveMode::Quads, 4), vec![[0, 1, 3], [1, 2, 3]]);
        assert_eq!(tris(PrimitiveMode::QuadStrip, 6), vec![[0, 1, 3], [2, 0, 3], [2, 3, 5], [4, 2, 5]]);
    }

    #[test]
    fn smooth_linear_quads_split_on_v0_v2() {
        assert_eq!(tris_routed(PrimitiveMode::Quads, 4, Route::default()), vec![[0, 1, 2], [0, 2, 3]]);
        let flat = Route { flat: true, ..Default::default() };
        assert_eq!(tris_routed(PrimitiveMode::Quads, 4, flat), vec![[0, 1, 3], [1, 2, 3]]);
    }

    #[test]
    fn polygon_and_fan() {
        assert_eq!(tris(PrimitiveMode::Polygon, 5), vec![[1, 2, 0], [2, 3, 0], [3, 4, 0]]);
        assert_eq!(tris(PrimitiveMode::TriangleFan, 4), vec![[0, 1, 2], [0, 2, 3]]);
    }

    #[test]
    fn incomplete_primitives_draw_nothing() {
        assert!(tris(PrimitiveMode::Triangles, 2).is_empty());
        assert!(tris(PrimitiveMode::Quads, 3).is_empty());
        assert!(tris(PrimitiveMode::QuadStrip, 3).is_empty());
    }
}
