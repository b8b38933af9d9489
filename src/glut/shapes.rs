//! freeglut 3.4's solid shapes, vertex for vertex (`fg_geometry.c`): the same
//! float tables, the same vertex and index order, drawn the way freeglut draws
//! them (client arrays, one `glDrawElements(GL_TRIANGLE_STRIP)` per stack).

use crate::gl::{FloatArrays, Gl};
use crate::state::enums::PrimitiveMode;

/// freeglut's `fghCircleTable`: `n` samples of a full (or half) circle plus a
/// closing duplicate; a negative `n` runs the other way.
pub fn circle_table(n: i32, half_circle: bool) -> (Vec<f32>, Vec<f32>) {
    let size = n.unsigned_abs() as usize;
    let factor = if half_circle { 1.0f32 } else { 2.0 };
    let angle = factor * std::f32::consts::PI / (if n == 0 { 1 } else { n }) as f32;
    let mut sint = vec![0.0f32; size + 1];
    let mut cost = vec![0.0f32; size + 1];
    cost[0] = 1.0;
    for i in 1..size {
        let a = (angle * i as f32) as f64;
        sint[i] = a.sin() as f32;
        cost[i] = a.cos() as f32;
    }
    if half_circle {
        sint[size] = 0.0;
        cost[size] = -1.0;
    } else {
        sint[size] = sint[0];
        cost[size] = cost[0];
    }
    (sint, cost)
}

/// Vertices and normals of freeglut's sphere (`fghGenerateSphere`).
pub fn sphere_geometry(radius: f32, slices: i32, stacks: i32) -> (Vec<f32>, Vec<f32>) {
    if slices <= 0 || stacks < 2 {
        return (Vec::new(), Vec::new());
    }
    let (sint1, cost1) = circle_table(-slices, false);
    let (sint2, cost2) = circle_table(stacks, true);
    let mut v = vec![0.0, 0.0, radius];
    let mut n = vec![0.0, 0.0, 1.0];
    for i in 1..stacks as usize {
        for j in 0..slices as usize {
            let x = cost1[j] * sint2[i];
            let y = sint1[j] * sint2[i];
            let z = cost2[i];
            v.extend_from_slice(&[x * radius, y * radius, z * radius]);
            n.extend_from_slice(&[x, y, z]);
        }
    }
    v.extend_from_slice(&[0.0, 0.0, -radius]);
    n.extend_from_slice(&[0.0, 0.0, -1.0]);
    (v, n)
}

/// Strip indices of freeglut's solid sphere: `stacks` strips of `(slices+1)*2`.
pub fn sphere_strips(slices: i32, stacks: i32) -> Vec<Vec<u32>> {
    let (slices, stacks) = (slices as u32, stacks as u32);
    let n_vert = slices * (stacks - 1) + 2;
    let mut strips = Vec::with_capacity(stacks as usize);
    let mut top = Vec::new();
    for j in 0..slices {
        top.extend_from_slice(&[j + 1, 0]);
    }
    top.extend_from_slice(&[1, 0]);
    strips.push(top);
    for i in 0..stacks - 2 {
        let offset = 1 + i * slices;
        let mut s = Vec::new();
        for j in 0..slices {
            s.extend_from_slice(&[offset + j + slices, offset + j]);
        }
        s.extend_from_slice(&[offset + slices, offset]);
        strips.push(s);
    }
    let offset = 1 + (stacks - 2) * slices;
    let mut bottom = Vec::new();
    for j in 0..slices {
        bottom.extend_from_slice(&[n_vert - 1, offset + j]);
    }
    bottom.extend_from_slice(&[n_vert - 1, offset]);
    strips.push(bottom);
    strips
}

/// `glutSolidSphere`.
pub fn solid_sphere(gl: &mut dyn Gl, radius: f64, slices: i32, stacks: i32) {
    let (v, n) = sphere_geometry(radius as f32, slices, stacks);
    if v.is_empty() {
        return;
    }
    let arrays = FloatArrays {
        vertex: (3, &v),
        normal: Some(&n),
        color: None,
        texcoord: None,
    };
    for strip in sphere_strips(slices, stacks) {
        gl.draw_float_arrays(PrimitiveMode::TriangleStrip, &arrays, Some(&strip));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_vertices_lie_on_the_sphere() {
        let (v, n) = sphere_geometry(2.0, 20, 16);
        assert_eq!(v.len() / 3, 20 * 15 + 2);
        for (p, q) in v.chunks(3).zip(n.chunks(3)) {
            let r = (p[0] as f64).hypot(p[1] as f64).hypot(p[2] as f64);
            assert!((r - 2.0).abs() < 1e-5);
            let len = (q[0] as f64).hypot(q[1] as f64).hypot(q[2] as f64);
            assert!((len - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn strips_cover_every_quad() {
        let s = sphere_strips(20, 16);
        assert_eq!(s.len(), 16);
        assert!(s.iter().all(|strip| strip.len() == 42));
    }
}
