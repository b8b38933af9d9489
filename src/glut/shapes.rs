//! freeglut 3.4's shapes, vertex for vertex (`fg_geometry.c`, `fg_teapot.c`):
//! the same `f32` tables and arithmetic, the same vertex and index order, drawn
//! as freeglut draws them — client arrays, `glDrawArrays` for triangle-faced
//! polyhedra, one `glDrawElements(GL_TRIANGLES)` for the others, and one
//! `glDrawElements(GL_TRIANGLE_STRIP)` per stack for round shapes — so gerel and
//! Mesa receive identical vertices. (Outside a display list the round shapes'
//! strips go as draws of their triangles, many strips a draw, each triangle
//! as its strip makes it: the same triangles in the same order; see
//! [`draw_solid`].)

use super::mesh_cache::{self, Key, Mesh, Shape, Strips};
use super::polyhedra_data::{CUBE, DODECAHEDRON, ICOSAHEDRON, OCTAHEDRON, RHOMBIC_DODECAHEDRON, TETRAHEDRON};
use super::teapot_data::{CONTROL_POINTS, PATCHES};
use super::teaset_data::{TEACUP_PATCHES, TEACUP_POINTS, TEASPOON_PATCHES, TEASPOON_POINTS};
use crate::gl::{Elements, FloatArrays, Gl};
use crate::state::enums::PrimitiveMode;
use crate::tnl::assemble::strip_triangle;
use std::rc::Rc;
use std::sync::Mutex;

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

/// `fghDrawGeometrySolid` (the GL 1.1 path): `glDrawArrays` of the
/// triangles without indices, else the draws of `strips`.
fn draw_solid(gl: &mut dyn Gl, verts: &[f32], norms: &[f32], texcs: Option<&[f32]>, strips: Option<&Strips>) {
    let arrays = FloatArrays { vertex: (3, verts), normal: Some(norms), color: None, texcoord: texcs.map(|t| (2, t)) };
    let Some(s) = strips else {
        return gl.draw_float_arrays(PrimitiveMode::Triangles, &arrays, Elements::all(verts.len() / 3));
    };
    if s.parts == 1 {
        let ix = &s.indices[..s.per_part.min(s.indices.len())];
        return gl.draw_float_arrays(PrimitiveMode::Triangles, &arrays, Elements::Indices(ix));
    }
    if gl.compiling_list() {
        // A display list keeps each strip's vertices (a list of triangles
        // would hold each vertex about three times, transformed at every call).
        for part in s.indices.chunks(s.per_part).take(s.parts) {
            gl.draw_float_arrays(PrimitiveMode::TriangleStrip, &arrays, Elements::Indices(part));
        }
        return;
    }
    for tris in &s.merged {
        gl.draw_float_arrays(PrimitiveMode::Triangles, &arrays, Elements::Indices(tris));
    }
}

/// A solid's index list of `parts` strips of `per_part` indices (one part:
/// a triangle list), with its triangles merged into draws. freeglut draws
/// each strip with its own glDrawElements; draws of many strips'
/// triangles, each triangle with its vertices in the order the strip gives
/// them (`tnl::assemble`), are the same triangles in the same order (so the
/// same pixels), but a vertex shared by two strips is transformed once, and
/// the rasterizer's threads share many strips at once rather than a strip a
/// draw (a fine sphere's strips each lie in one band of rows). Up to
/// [`MERGED_INDICES`] indices a draw, so each list stays a few MB.
fn strips(indices: Vec<u32>, parts: usize, per_part: usize) -> Strips {
    let mut merged = Vec::new();
    if parts > 1 {
        let mut tris = Vec::with_capacity(MERGED_INDICES.min(parts * per_part.saturating_sub(2) * 3));
        for part in indices.chunks(per_part).take(parts) {
            let triangles = part.len().saturating_sub(2) * 3;
            if !tris.is_empty() && tris.len() + triangles > MERGED_INDICES {
                merged.push(std::mem::take(&mut tris));
            }
            for i in 2..part.len() {
                tris.extend(strip_triangle(i).map(|k| part[k]));
            }
        }
        if !tris.is_empty() {
            merged.push(tris);
        }
    }
    Strips { indices, parts, per_part, merged }
}

/// A triangle list (one part of its whole length).
fn triangle_list(indices: Vec<u32>) -> Strips {
    let count = indices.len();
    strips(indices, 1, count)
}

/// The mesh of a round shape (`key`) from its `geometry` (kept, see
/// [`mesh_cache`]); `None` when the shape has no vertices.
fn round_mesh(key: Key, geometry: impl FnOnce() -> (Vec<f32>, Vec<f32>)) -> Option<Rc<Mesh>> {
    let mesh = mesh_cache::mesh(key, || {
        let (vertices, normals) = geometry();
        Mesh { vertices, normals, ..Mesh::default() }
    });
    (!mesh.vertices.is_empty()).then_some(mesh)
}

/// A round shape's solid draws: its strips (made once per kept mesh).
fn draw_round_solid(gl: &mut dyn Gl, mesh: &Mesh, make: impl FnOnce() -> Strips) {
    draw_solid(gl, &mesh.vertices, &mesh.normals, None, Some(mesh.solid.get_or_init(make)));
}

/// Indices of one draw of merged strips ([`draw_solid`]): 1 MB, about the
/// vertices of one of the vertex stage's pieces (`tnl::pieces`).
const MERGED_INDICES: usize = 1 << 18;

/// A set of line primitives for `fghDrawGeometryWire`.
struct WireParts<'a> {
    indices: Option<&'a [u32]>,
    parts: usize,
    per_part: usize,
}

/// `fghDrawGeometryWire` (the GL 1.1 path): `first` in `mode`, `second` as line loops.
fn draw_wire(
    gl: &mut dyn Gl,
    verts: &[f32],
    norms: &[f32],
    mode: PrimitiveMode,
    first: WireParts<'_>,
    second: Option<WireParts<'_>>,
) {
    let arrays = FloatArrays { vertex: (3, verts), normal: Some(norms), color: None, texcoord: None };
    for i in 0..first.parts {
        let elements = match first.indices {
            None => Elements::Range { first: i * first.per_part, count: first.per_part },
            Some(ix) => Elements::Indices(&ix[i * first.per_part..(i + 1) * first.per_part]),
        };
        gl.draw_float_arrays(mode, &arrays, elements);
    }
    if let Some(WireParts { indices: Some(ix), parts, per_part }) = second {
        for part in ix.chunks(per_part).take(parts) {
            gl.draw_float_arrays(PrimitiveMode::LineLoop, &arrays, Elements::Indices(part));
        }
    }
}

/// The most vertices a round shape is generated with (2²⁴: with normals
/// and strip indices about 400 MB; drawn in pieces of [`MERGED_INDICES`]).
/// freeglut allocates whatever is asked and ends the program when the
/// allocation fails; gerel says so on stderr and draws nothing, so
/// `glutSolidSphere(1, 1e6, 1e6)` neither aborts nor takes the machine's memory.
const MAX_SHAPE_VERTICES: u64 = 1 << 24;

/// Whether `name` may be generated with `slices` × `stacks` + `extra`
/// vertices (computed without overflow).
fn within_budget(name: &str, slices: i32, stacks: i32, extra: u64) -> bool {
    vertices_within_budget(name, (slices.max(0) as u64) * (stacks.max(0) as u64) + extra)
}

/// Whether `name` may be generated with `count` vertices.
fn vertices_within_budget(name: &str, count: u64) -> bool {
    let fits = count <= MAX_SHAPE_VERTICES;
    if !fits {
        super::messages::warning(&format!(
            "gerel: the {name} would have {count} vertices (at most {MAX_SHAPE_VERTICES}): nothing drawn"
        ));
    }
    fits
}

// ------------------------------------------------------------------ sphere

/// Vertices and normals of freeglut's sphere (`fghGenerateSphere`).
pub fn sphere_geometry(radius: f32, slices: i32, stacks: i32) -> (Vec<f32>, Vec<f32>) {
    if slices <= 0 || stacks < 2 || !within_budget("sphere", slices, stacks - 1, 2) {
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
pub fn sphere_strips(slices: i32, stacks: i32) -> Vec<u32> {
    let (slices, stacks) = (slices as u32, stacks as u32);
    let n_vert = slices * (stacks - 1) + 2;
    let mut idx = Vec::with_capacity(((slices + 1) * 2 * stacks) as usize);
    for j in 0..slices {
        idx.extend_from_slice(&[j + 1, 0]);
    }
    idx.extend_from_slice(&[1, 0]);
    for i in 0..stacks - 2 {
        let offset = 1 + i * slices;
        for j in 0..slices {
            idx.extend_from_slice(&[offset + j + slices, offset + j]);
        }
        idx.extend_from_slice(&[offset + slices, offset]);
    }
    let offset = 1 + (stacks - 2) * slices;
    for j in 0..slices {
        idx.extend_from_slice(&[n_vert - 1, offset + j]);
    }
    idx.extend_from_slice(&[n_vert - 1, offset]);
    idx
}

fn sphere(gl: &mut dyn Gl, radius: f64, slices: i32, stacks: i32, wire: bool) {
    let key = Key::new(Shape::Sphere, [radius as f32, 0.0], [slices, stacks]);
    let Some(mesh) = round_mesh(key, || sphere_geometry(radius as f32, slices, stacks)) else { return };
    let (v, n) = (&mesh.vertices, &mesh.normals);
    let (sl, st) = (slices as usize, stacks as usize);
    if wire {
        let n_vert = (v.len() / 3) as u32;
        let stack_idx: Vec<u32> = (0..st - 1).flat_map(|i| (0..sl).map(move |j| (1 + i * sl + j) as u32)).collect();
        let mut slice_idx = Vec::with_capacity(sl * (st + 1));
        for i in 0..sl {
            slice_idx.push(0);
            slice_idx.extend((0..st - 1).map(|j| (1 + i + j * sl) as u32));
            slice_idx.push(n_vert - 1);
        }
        let first = WireParts { indices: Some(&slice_idx), parts: sl, per_part: st + 1 };
        let second = WireParts { indices: Some(&stack_idx), parts: st - 1, per_part: sl };
        draw_wire(gl, v, n, PrimitiveMode::LineStrip, first, Some(second));
    } else {
        draw_round_solid(gl, &mesh, || strips(sphere_strips(slices, stacks), st, (sl + 1) * 2));
    }
}

/// `glutSolidSphere`.
pub fn solid_sphere(gl: &mut dyn Gl, radius: f64, slices: i32, stacks: i32) {
    sphere(gl, radius, slices, stacks, false);
}

/// `glutWireSphere`.
pub fn wire_sphere(gl: &mut dyn Gl, radius: f64, slices: i32, stacks: i32) {
    sphere(gl, radius, slices, stacks, true);
}

// -------------------------------------------------------- cone and cylinder

fn cone_geometry(base: f32, height: f32, slices: i32, stacks: i32) -> (Vec<f32>, Vec<f32>) {
    if slices <= 0 || stacks < 1 || !within_budget("cone", slices, stacks.saturating_add(2), 1) {
        return (Vec::new(), Vec::new());
    }
    let (sint, cost) = circle_table(-slices, false);
    let z_step = height / stacks as f32;
    let r_step = base / stacks as f32;
    let hyp = ((height * height + base * base) as f64).sqrt();
    let cosn = (height as f64 / hyp) as f32;
    let sinn = (base as f64 / hyp) as f32;
    let (mut z, mut r) = (0.0f32, base);
    let mut v = vec![0.0, 0.0, z];
    let mut n = vec![0.0, 0.0, -1.0];
    for j in 0..slices as usize {
        v.extend_from_slice(&[cost[j] * r, sint[j] * r, z]);
        n.extend_from_slice(&[0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..slices as usize {
            v.extend_from_slice(&[cost[j] * r, sint[j] * r, z]);
            n.extend_from_slice(&[cost[j] * cosn, sint[j] * cosn, sinn]);
        }
        z += z_step;
        r -= r_step;
    }
    (v, n)
}

fn cylinder_geometry(radius: f32, height: f32, slices: i32, stacks: i32) -> (Vec<f32>, Vec<f32>) {
    if slices <= 0 || stacks < 1 || !within_budget("cylinder", slices, stacks.saturating_add(3), 2) {
        return (Vec::new(), Vec::new());
    }
    let (sint, cost) = circle_table(-slices, false);
    let z_step = height / stacks as f32;
    let mut z = 0.0f32;
    let mut v = vec![0.0, 0.0, 0.0];
    let mut n = vec![0.0, 0.0, -1.0];
    for j in 0..slices as usize {
        v.extend_from_slice(&[cost[j] * radius, sint[j] * radius, z]);
        n.extend_from_slice(&[0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..slices as usize {
            v.extend_from_slice(&[cost[j] * radius, sint[j] * radius, z]);
            n.extend_from_slice(&[cost[j], sint[j], 0.0]);
        }
        z += z_step;
    }
    z -= z_step;
    for j in 0..slices as usize {
        v.extend_from_slice(&[cost[j] * radius, sint[j] * radius, z]);
        n.extend_from_slice(&[0.0, 0.0, 1.0]);
    }
    v.extend_from_slice(&[0.0, 0.0, height]);
    n.extend_from_slice(&[0.0, 0.0, 1.0]);
    (v, n)
}

/// Strips shared by the cone and cylinder: the bottom cap fan, then `stacks` side strips.
fn cap_and_side_strips(slices: u32, stacks: u32) -> Vec<u32> {
    let mut idx = Vec::new();
    for j in 0..slices {
        idx.extend_from_slice(&[0, j + 1]);
    }
    idx.extend_from_slice(&[0, 1]);
    for i in 0..stacks {
        let offset = 1 + (i + 1) * slices;
        for j in 0..slices {
            idx.extend_from_slice(&[offset + j, offset + j + slices]);
        }
        idx.extend_from_slice(&[offset, offset + slices]);
    }
    idx
}

/// Wire pieces shared by the cone and cylinder: side lines and `rings` loops.
fn cone_wire(gl: &mut dyn Gl, v: &[f32], n: &[f32], slices: usize, stacks: usize, rings: usize) {
    let stack_idx: Vec<u32> =
        (0..rings).flat_map(|i| (0..slices).map(move |j| (1 + (i + 1) * slices + j) as u32)).collect();
    let slice_idx: Vec<u32> =
        (0..slices).flat_map(|i| [(1 + i + slices) as u32, (1 + i + (stacks + 1) * slices) as u32]).collect();
    let first = WireParts { indices: Some(&slice_idx), parts: 1, per_part: slices * 2 };
    let second = WireParts { indices: Some(&stack_idx), parts: rings, per_part: slices };
    draw_wire(gl, v, n, PrimitiveMode::Lines, first, Some(second));
}

fn cone(gl: &mut dyn Gl, base: f64, height: f64, slices: i32, stacks: i32, wire: bool) {
    let key = Key::new(Shape::Cone, [base as f32, height as f32], [slices, stacks]);
    let Some(mesh) = round_mesh(key, || cone_geometry(base as f32, height as f32, slices, stacks)) else { return };
    let (sl, st) = (slices as usize, stacks as usize);
    if wire {
        cone_wire(gl, &mesh.vertices, &mesh.normals, sl, st, st);
    } else {
        draw_round_solid(gl, &mesh, || strips(cap_and_side_strips(sl as u32, st as u32), st + 1, (sl + 1) * 2));
    }
}

/// `glutSolidCone`.
pub fn solid_cone(gl: &mut dyn Gl, base: f64, height: f64, slices: i32, stacks: i32) {
    cone(gl, base, height, slices, stacks, false);
}

/// `glutWireCone`.
pub fn wire_cone(gl: &mut dyn Gl, base: f64, height: f64, slices: i32, stacks: i32) {
    cone(gl, base, height, slices, stacks, true);
}

fn cylinder(gl: &mut dyn Gl, radius: f64, height: f64, slices: i32, stacks: i32, wire: bool) {
    let key = Key::new(Shape::Cylinder, [radius as f32, height as f32], [slices, stacks]);
    let geometry = || cylinder_geometry(radius as f32, height as f32, slices, stacks);
    let Some(mesh) = round_mesh(key, geometry) else { return };
    let (sl, st) = (slices as usize, stacks as usize);
    if wire {
        cone_wire(gl, &mesh.vertices, &mesh.normals, sl, st, st + 1);
    } else {
        let n_vert = (mesh.vertices.len() / 3) as u32;
        draw_round_solid(gl, &mesh, || {
            let mut idx = cap_and_side_strips(sl as u32, st as u32);
            let offset = (1 + (st + 2) * sl) as u32;
            for j in 0..sl as u32 {
                idx.extend_from_slice(&[offset + j, n_vert - 1]);
            }
            idx.extend_from_slice(&[offset, n_vert - 1]);
            strips(idx, st + 2, (sl + 1) * 2)
        });
    }
}

/// `glutSolidCylinder`.
pub fn solid_cylinder(gl: &mut dyn Gl, radius: f64, height: f64, slices: i32, stacks: i32) {
    cylinder(gl, radius, height, slices, stacks, false);
}

/// `glutWireCylinder`.
pub fn wire_cylinder(gl: &mut dyn Gl, radius: f64, height: f64, slices: i32, stacks: i32) {
    cylinder(gl, radius, height, slices, stacks, true);
}

// -------------------------------------------------------------------- torus

/// Vertices and normals of freeglut's torus (`fghGenerateTorus`).
fn torus_geometry(inner: f32, outer: f32, sides: usize, rings: usize) -> (Vec<f32>, Vec<f32>) {
    let (spsi, cpsi) = circle_table(rings as i32, false);
    let (sphi, cphi) = circle_table(-(sides as i32), false);
    let mut v = Vec::with_capacity(sides * rings * 3);
    let mut n = Vec::with_capacity(sides * rings * 3);
    for j in 0..rings {
        for i in 0..sides {
            let r = outer + cphi[i] * inner;
            v.extend_from_slice(&[cpsi[j] * r, spsi[j] * r, sphi[i] * inner]);
            n.extend_from_slice(&[cpsi[j] * cphi[i], spsi[j] * cphi[i], sphi[i]]);
        }
    }
    (v, n)
}

fn torus(gl: &mut dyn Gl, inner: f64, outer: f64, sides: i32, rings: i32, wire: bool) {
    if sides < 2 || rings < 2 || !within_budget("torus", sides, rings, 0) {
        return;
    }
    let (ns, nr) = (sides as usize, rings as usize);
    let key = Key::new(Shape::Torus, [inner as f32, outer as f32], [sides, rings]);
    let Some(mesh) = round_mesh(key, || torus_geometry(inner as f32, outer as f32, ns, nr)) else { return };
    if wire {
        let ring_idx: Vec<u32> = (0..nr).flat_map(|j| (0..ns).map(move |i| (j * ns + i) as u32)).collect();
        let side_idx: Vec<u32> = (0..ns).flat_map(|i| (0..nr).map(move |j| (j * ns + i) as u32)).collect();
        let first = WireParts { indices: Some(&ring_idx), parts: nr, per_part: ns };
        let second = WireParts { indices: Some(&side_idx), parts: ns, per_part: nr };
        draw_wire(gl, &mesh.vertices, &mesh.normals, PrimitiveMode::LineLoop, first, Some(second));
    } else {
        draw_round_solid(gl, &mesh, || {
            let mut idx = Vec::with_capacity(ns * (nr + 1) * 2);
            for i in 0..ns as i64 {
                let ioff = if i == ns as i64 - 1 { -i } else { 1 };
                for j in 0..nr as i64 {
                    let offset = j * ns as i64 + i;
                    idx.extend_from_slice(&[offset as u32, (offset + ioff) as u32]);
                }
                idx.extend_from_slice(&[i as u32, (i + ioff) as u32]);
            }
            strips(idx, ns, (nr + 1) * 2)
        });
    }
}

/// `glutSolidTorus`.
pub fn solid_torus(gl: &mut dyn Gl, inner: f64, outer: f64, sides: i32, rings: i32) {
    torus(gl, inner, outer, sides, rings, false);
}

/// `glutWireTorus`.
pub fn wire_torus(gl: &mut dyn Gl, inner: f64, outer: f64, sides: i32, rings: i32) {
    torus(gl, inner, outer, sides, rings, true);
}

// ---------------------------------------------------------------- polyhedra

/// A polyhedron as freeglut tabulates it: vertices, one normal per face, and
/// each face's vertex indices.
pub struct Polyhedron {
    /// Vertex positions.
    pub vertices: &'static [[f32; 3]],
    /// One normal per face.
    pub normals: &'static [[f32; 3]],
    /// Each face's corners, in order.
    pub faces: &'static [&'static [u8]],
}

/// `fghGenerateGeometryWithIndexArray`: one vertex per face corner with the
/// face's normal, and for quads and pentagons the triangle indices.
fn polyhedron_geometry(p: &Polyhedron) -> (Vec<f32>, Vec<f32>, Option<Vec<u32>>) {
    let mut v = Vec::new();
    let mut n = Vec::new();
    let edges = p.faces[0].len();
    let decomposition: &[u32] = match edges {
        4 => &[0, 1, 2, 0, 2, 3],
        5 => &[0, 1, 2, 0, 2, 4, 4, 2, 3],
        _ => &[],
    };
    let mut idx = Vec::new();
    for (f, face) in p.faces.iter().enumerate() {
        for &corner in face.iter() {
            v.extend_from_slice(&p.vertices[corner as usize]);
            n.extend_from_slice(&p.normals[f]);
        }
        let first = (f * edges) as u32;
        idx.extend(decomposition.iter().map(|d| first + d));
    }
    (v, n, (!decomposition.is_empty()).then_some(idx))
}

fn polyhedron(gl: &mut dyn Gl, p: &Polyhedron, scale: Option<f32>, wire: bool) {
    let (mut v, n, idx) = polyhedron_geometry(p);
    if let Some(s) = scale.filter(|&s| s != 1.0) {
        v.iter_mut().for_each(|c| *c *= s);
    }
    let edges = p.faces[0].len();
    if wire {
        draw_wire(
            gl,
            &v,
            &n,
            PrimitiveMode::LineLoop,
            WireParts { indices: None, parts: p.faces.len(), per_part: edges },
            None,
        );
    } else {
        draw_solid(gl, &v, &n, None, idx.map(triangle_list).as_ref());
    }
}

/// Tetrahedra in a sponge of `levels` levels (`ipow(4, levels)`, in
/// freeglut's `unsigned int`: from 16 levels on it wraps to 0 and nothing
/// is drawn).
fn sponge_tetrahedra(levels: i32) -> u64 {
    if levels < 0 { 0 } else { 4u64.checked_pow(levels as u32).unwrap_or(0) & u32::MAX as u64 }
}

/// `fghSierpinskiSpongeGenerate`: each level four half-size copies, at
/// the tetrahedron's vertices; offsets in `double`, corners in `float`.
fn sponge_geometry(levels: i32, offset: [f64; 3], scale: f32, verts: &mut Vec<f32>, norms: &mut Vec<f32>) {
    let t = &TETRAHEDRON;
    if levels == 0 {
        for (f, face) in t.faces.iter().enumerate() {
            for &corner in face.iter() {
                let v = t.vertices[corner as usize];
                verts.extend((0..3).map(|c| offset[c] as f32 + scale * v[c]));
                norms.extend_from_slice(&t.normals[f]);
            }
        }
    } else if levels > 0 {
        let scale = (scale as f64 / 2.0) as f32;
        for v in t.vertices.iter().take(t.faces.len()) {
            let local: [f64; 3] = std::array::from_fn(|c| offset[c] + (scale * v[c]) as f64);
            sponge_geometry(levels - 1, local, scale, verts, norms);
        }
    }
}

fn sierpinski_sponge(gl: &mut dyn Gl, levels: i32, offset: [f64; 3], scale: f64, wire: bool) {
    let tetrahedra = sponge_tetrahedra(levels);
    let faces = tetrahedra * TETRAHEDRON.faces.len() as u64;
    if tetrahedra == 0 || !vertices_within_budget("Sierpinski sponge", faces * 3) {
        return;
    }
    let (mut v, mut n) = (Vec::new(), Vec::new());
    sponge_geometry(levels, offset, scale as f32, &mut v, &mut n);
    if wire {
        let loops = WireParts { indices: None, parts: faces as usize, per_part: 3 };
        draw_wire(gl, &v, &n, PrimitiveMode::LineLoop, loops, None);
    } else {
        draw_solid(gl, &v, &n, None, None);
    }
}

/// `glutSolidSierpinskiSponge`.
pub fn solid_sierpinski_sponge(gl: &mut dyn Gl, levels: i32, offset: [f64; 3], scale: f64) {
    sierpinski_sponge(gl, levels, offset, scale, false);
}
/// `glutWireSierpinskiSponge`.
pub fn wire_sierpinski_sponge(gl: &mut dyn Gl, levels: i32, offset: [f64; 3], scale: f64) {
    sierpinski_sponge(gl, levels, offset, scale, true);
}

/// `glutSolidCube`.
pub fn solid_cube(gl: &mut dyn Gl, size: f64) {
    polyhedron(gl, &CUBE, Some(size as f32), false);
}
/// `glutWireCube`.
pub fn wire_cube(gl: &mut dyn Gl, size: f64) {
    polyhedron(gl, &CUBE, Some(size as f32), true);
}
/// `glutSolidTetrahedron`.
pub fn solid_tetrahedron(gl: &mut dyn Gl) {
    polyhedron(gl, &TETRAHEDRON, None, false);
}
/// `glutWireTetrahedron`.
pub fn wire_tetrahedron(gl: &mut dyn Gl) {
    polyhedron(gl, &TETRAHEDRON, None, true);
}
/// `glutSolidOctahedron`.
pub fn solid_octahedron(gl: &mut dyn Gl) {
    polyhedron(gl, &OCTAHEDRON, None, false);
}
/// `glutWireOctahedron`.
pub fn wire_octahedron(gl: &mut dyn Gl) {
    polyhedron(gl, &OCTAHEDRON, None, true);
}
/// `glutSolidDodecahedron`.
pub fn solid_dodecahedron(gl: &mut dyn Gl) {
    polyhedron(gl, &DODECAHEDRON, None, false);
}
/// `glutWireDodecahedron`.
pub fn wire_dodecahedron(gl: &mut dyn Gl) {
    polyhedron(gl, &DODECAHEDRON, None, true);
}
/// `glutSolidIcosahedron`.
pub fn solid_icosahedron(gl: &mut dyn Gl) {
    polyhedron(gl, &ICOSAHEDRON, None, false);
}
/// `glutWireIcosahedron`.
pub fn wire_icosahedron(gl: &mut dyn Gl) {
    polyhedron(gl, &ICOSAHEDRON, None, true);
}
/// `glutSolidRhombicDodecahedron`.
pub fn solid_rhombic_dodecahedron(gl: &mut dyn Gl) {
    polyhedron(gl, &RHOMBIC_DODECAHEDRON, None, false);
}
/// `glutWireRhombicDodecahedron`.
pub fn wire_rhombic_dodecahedron(gl: &mut dyn Gl) {
    polyhedron(gl, &RHOMBIC_DODECAHEDRON, None, true);
}

// ------------------------------------------------------- teapot, teacup, teaspoon

const SOLID_SUBDIVISIONS: usize = 8;
const WIRE_SUBDIVISIONS: usize = 10;

/// One of freeglut's tea set (`fghTeaset`'s arguments).
struct Teaset {
    patches: &'static [[usize; 16]],
    points: &'static [[f32; 3]],
    /// The teapot's lid-top and bottom-centre normals set straight up and down.
    normal_fix: bool,
    /// The first six patches rotated into four quadrants and the rest
    /// mirrored once (teapot, teacup), or each used once (teaspoon).
    rotate_and_flip: bool,
    /// Lowered by this along z (the model's up) before scaling.
    z_offset: f32,
    /// Which of [`TEASET_NORMALS`] holds its normals.
    slot: usize,
}

impl Teaset {
    /// Copies of input patch `p` drawn (`evalBezier`'s flag).
    fn copies(&self, p: usize) -> usize {
        match (self.rotate_and_flip, p < 6) {
            (false, _) => 1,
            (true, true) => 4,
            (true, false) => 2,
        }
    }

    /// Patches drawn.
    fn drawn_patches(&self) -> usize {
        (0..self.patches.len()).map(|p| self.copies(p)).sum()
    }
}

const TEAPOT: Teaset = Teaset {
    patches: &PATCHES,
    points: &CONTROL_POINTS,
    normal_fix: true,
    rotate_and_flip: true,
    z_offset: 1.575,
    slot: 0,
};
const TEACUP: Teaset = Teaset {
    patches: &TEACUP_PATCHES,
    points: &TEACUP_POINTS,
    normal_fix: false,
    rotate_and_flip: true,
    z_offset: 1.5121,
    slot: 1,
};
const TEASPOON: Teaset = Teaset {
    patches: &TEASPOON_PATCHES,
    points: &TEASPOON_POINTS,
    normal_fix: false,
    rotate_and_flip: false,
    z_offset: -0.0315,
    slot: 2,
};

/// `bernstein3`: the cubic Bernstein basis and its derivative at `x`.
fn bernstein3(i: usize, x: f32) -> (f32, f32) {
    let invx = 1.0 - x;
    match i {
        0 => {
            let t = invx * invx;
            (invx * t, -3.0 * t)
        }
        1 => {
            let t = invx * invx;
            (3.0 * x * t, 3.0 * t - 6.0 * x * invx)
        }
        2 => {
            let t = x * x;
            (3.0 * t * invx, 6.0 * x * invx - 3.0 * t)
        }
        _ => {
            let t = x * x;
            (x * t, 3.0 * t)
        }
    }
}

type Bernstein = Vec<[f32; 4]>;

fn bernstein_tables(n: usize) -> (Bernstein, Bernstein) {
    let mut b0 = vec![[0.0; 4]; n];
    let mut b1 = vec![[0.0; 4]; n];
    for s in 0..n {
        let x = s as f32 / (n as f32 - 1.0);
        for i in 0..4 {
            (b0[s][i], b1[s][i]) = bernstein3(i, x);
        }
    }
    (b0, b1)
}

/// `rotOrReflect`: append 3 rotated copies (`copies` 4) or a mirrored copy
/// with reversed rows (`copies` 2) of the first patch's values; nothing for
/// a patch used once (`copies` 1).
fn rotate_or_reflect(copies: usize, n: usize, vals: &mut Vec<f32>, start: usize) {
    if copies < 2 {
        return;
    }
    let n_vals = n * n * 3;
    let patch: Vec<f32> = vals[start..start + n_vals].to_vec();
    if copies == 4 {
        for quadrant in 1..4 {
            for p in patch.chunks(3) {
                let (x, y, z) = (p[0], p[1], p[2]);
                vals.extend_from_slice(&match quadrant {
                    1 => [z, y, -x],
                    2 => [-x, y, -z],
                    _ => [-z, y, x],
                });
            }
        }
    } else {
        for u in 0..n {
            let off = (n - u - 1) * n * 3;
            for p in patch[off..off + n * 3].chunks(3) {
                vals.extend_from_slice(&[p[0], p[1], -p[2]]);
            }
        }
    }
}

/// A tea-set piece's vertices and normals at one scale (`fghTeaset`, `evalBezierWithNorm`).
fn teaset_geometry(set: &Teaset, scale: f32, n: usize) -> (Vec<f32>, Vec<f32>) {
    let (b0, b1) = bernstein_tables(n);
    let mut verts = Vec::with_capacity(n * n * set.drawn_patches() * 3);
    let mut norms = Vec::with_capacity(n * n * set.drawn_patches() * 3);
    for (p, patch) in set.patches.iter().enumerate() {
        let copies = set.copies(p);
        let normal_fix = match (set.normal_fix, p) {
            (true, 3) => Some(1.0f32),
            (true, 5) => Some(-1.0),
            _ => None,
        };
        let mut cp = [[[0.0f32; 3]; 4]; 4];
        for (i, &k) in patch.iter().enumerate() {
            let c = set.points[k];
            cp[i / 4][i % 4] = [c[0] * scale / 2.0, (c[2] - set.z_offset) * scale / 2.0, -c[1] * scale / 2.0];
        }
        let (vstart, nstart) = (verts.len(), norms.len());
        for u in 0..n {
            for v in 0..n {
                let (mut vert, mut tan1, mut tan2) = ([0.0f32; 3], [0.0f32; 3], [0.0f32; 3]);
                for i in 0..4 {
                    let (mut v0, mut v1) = ([0.0f32; 3], [0.0f32; 3]);
                    for j in 0..4 {
                        for k in 0..3 {
                            v0[k] += b0[v][j] * cp[i][j][k];
                            v1[k] += b1[v][j] * cp[i][j][k];
                        }
                    }
                    for k in 0..3 {
                        vert[k] += b0[u][i] * v0[k];
                        tan1[k] += b0[u][i] * v1[k];
                        tan2[k] += b1[u][i] * v0[k];
                    }
                }
                let mut nrm = [
                    tan1[1] * tan2[2] - tan1[2] * tan2[1],
                    tan1[2] * tan2[0] - tan1[0] * tan2[2],
                    tan1[0] * tan2[1] - tan1[1] * tan2[0],
                ];
                let len = ((nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]) as f64).sqrt() as f32;
                nrm.iter_mut().for_each(|c| *c /= len);
                if let (Some(y), 0) = (normal_fix, u) {
                    nrm = [0.0, y, 0.0];
                }
                verts.extend_from_slice(&vert);
                norms.extend_from_slice(&nrm);
            }
        }
        rotate_or_reflect(copies, n, &mut verts, vstart);
        rotate_or_reflect(copies, n, &mut norms, nstart);
    }
    (verts, norms)
}

/// freeglut computes a tea-set piece's normals once, at the scale of the
/// first call, and reuses them; so does gerel, per piece and form (solid, wire).
static TEASET_NORMALS: Mutex<[[Option<Vec<f32>>; 2]; 3]> = Mutex::new([[None, None], [None, None], [None, None]]);

fn teaset(gl: &mut dyn Gl, set: &Teaset, scale: f32, wire: bool) {
    let n = if wire { WIRE_SUBDIVISIONS } else { SOLID_SUBDIVISIONS };
    let key = Key::new(Shape::Teaset { slot: set.slot, wire }, [scale, 0.0], [n as i32, 0]);
    // A kept mesh was built by an earlier call of the same piece and form,
    // which left its normals in TEASET_NORMALS.
    let mesh = mesh_cache::mesh(key, || {
        let (vertices, normals) = teaset_geometry(set, scale, n);
        Mesh { vertices, normals, ..Mesh::default() }
    });
    let norms = {
        let mut cache = TEASET_NORMALS.lock().unwrap_or_else(|e| e.into_inner());
        cache[set.slot][usize::from(wire)].get_or_insert_with(|| mesh.normals.clone()).clone()
    };
    let verts = &mesh.vertices;
    let patches = set.drawn_patches();
    if wire {
        let mut idx = Vec::with_capacity(patches * n * n * 2);
        for p in 0..patches {
            let base = n * n * p;
            for c in 0..n {
                idx.extend((0..n).map(|r| (base + r * n + c) as u32));
            }
        }
        for p in 0..patches {
            let base = n * n * p;
            for r in 0..n {
                idx.extend((0..n).map(|c| (base + r * n + c) as u32));
            }
        }
        let first = WireParts { indices: Some(&idx), parts: patches * n * 2, per_part: n };
        draw_wire(gl, verts, &norms, PrimitiveMode::LineStrip, first, None);
    } else {
        let texcs = mesh.texcoords.get_or_init(|| {
            let mut texcs = Vec::with_capacity(patches * n * n * 2);
            for _ in 0..patches {
                for r in 0..n {
                    for c in 0..n {
                        texcs.extend_from_slice(&[r as f32 / (n as f32 - 1.0), c as f32 / (n as f32 - 1.0)]);
                    }
                }
            }
            texcs
        });
        let triangles = mesh.solid.get_or_init(|| {
            let mut idx = Vec::with_capacity(patches * (n - 1) * (n - 1) * 6);
            for p in 0..patches {
                let base = n * n * p;
                for r in 0..n - 1 {
                    for c in 0..n - 1 {
                        let row1 = (base + r * n + c) as u32;
                        let row2 = row1 + n as u32;
                        idx.extend_from_slice(&[row1, row2, row2 + 1, row1, row2 + 1, row1 + 1]);
                    }
                }
            }
            triangle_list(idx)
        });
        draw_solid(gl, verts, &norms, Some(texcs.as_slice()), Some(triangles));
    }
}

/// `glutSolidTeapot`.
pub fn solid_teapot(gl: &mut dyn Gl, size: f64) {
    teaset(gl, &TEAPOT, size as f32, false);
}

/// `glutWireTeapot`.
pub fn wire_teapot(gl: &mut dyn Gl, size: f64) {
    teaset(gl, &TEAPOT, size as f32, true);
}

/// `glutSolidTeacup`: freeglut draws the cup at 1/2.5 of the size asked.
pub fn solid_teacup(gl: &mut dyn Gl, size: f64) {
    teaset(gl, &TEACUP, size as f32 / 2.5, false);
}

/// `glutWireTeacup`.
pub fn wire_teacup(gl: &mut dyn Gl, size: f64) {
    teaset(gl, &TEACUP, size as f32 / 2.5, true);
}

/// `glutSolidTeaspoon`: at 1/2.5 of the size asked, as the cup.
pub fn solid_teaspoon(gl: &mut dyn Gl, size: f64) {
    teaset(gl, &TEASPOON, size as f32 / 2.5, false);
}

/// `glutWireTeaspoon`.
pub fn wire_teaspoon(gl: &mut dyn Gl, size: f64) {
    teaset(gl, &TEASPOON, size as f32 / 2.5, true);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn absurd_slices_and_stacks_draw_nothing_rather_than_exhaust_memory() {
        // glutSolidSphere(1, 1e6, 1e6): 10¹² vertices; freeglut's allocation
        // fails and it exits, gerel draws nothing.
        assert!(sphere_geometry(1.0, 1_000_000, 1_000_000).0.is_empty());
        assert!(sphere_geometry(1.0, i32::MAX, i32::MAX).0.is_empty());
        assert!(cone_geometry(1.0, 1.0, i32::MAX, i32::MAX).0.is_empty());
        assert!(cylinder_geometry(1.0, 1.0, 1 << 20, 1 << 20).0.is_empty());
        // The largest that fits is still made.
        assert_eq!(sphere_geometry(1.0, 4096, 4096).0.len(), (4096 * 4095 + 2) * 3);
    }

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
        assert_eq!(sphere_strips(20, 16).len(), 16 * 42);
    }

    #[test]
    fn polyhedron_normals_point_outwards() {
        for p in [&CUBE, &TETRAHEDRON, &OCTAHEDRON, &DODECAHEDRON, &ICOSAHEDRON, &RHOMBIC_DODECAHEDRON] {
            let (v, n, _) = polyhedron_geometry(p);
            for (a, b) in v.chunks(3).zip(n.chunks(3)) {
                assert!(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] > 0.0);
            }
        }
    }

    #[test]
    fn sponges_have_freeglut_counts() {
        assert_eq!(sponge_tetrahedra(-1), 0);
        assert_eq!(sponge_tetrahedra(0), 1);
        assert_eq!(sponge_tetrahedra(3), 64);
        assert_eq!(sponge_tetrahedra(16), 0);
        let (mut v, mut n) = (Vec::new(), Vec::new());
        sponge_geometry(2, [0.0; 3], 1.0, &mut v, &mut n);
        assert_eq!((v.len(), n.len()), (16 * 36, 16 * 36));
        // The corners stay inside the level-0 tetrahedron's bounding sphere.
        assert!(v.chunks(3).all(|p| p.iter().map(|c| c * c).sum::<f32>() <= 1.0001));
    }

    #[test]
    fn teapot_has_freeglut_counts() {
        let (v, n) = teaset_geometry(&TEAPOT, 1.0, SOLID_SUBDIVISIONS);
        assert_eq!(v.len(), 2048 * 3);
        assert_eq!(n.len(), 2048 * 3);
        // Lid top and bottom centre normals are fixed to ±y.
        assert_eq!(&n[3 * 64 * 4 * 3..3 * 64 * 4 * 3 + 3], &[0.0, 1.0, 0.0]);
    }

    #[test]
    fn teacup_and_teaspoon_have_freeglut_counts() {
        // Six patches in four quadrants and the handle mirrored; the
        // teaspoon's sixteen patches once each.
        assert_eq!(teaset_geometry(&TEACUP, 1.0, SOLID_SUBDIVISIONS).0.len(), (6 * 4 + 2) * 64 * 3);
        assert_eq!(teaset_geometry(&TEASPOON, 1.0, WIRE_SUBDIVISIONS).0.len(), 16 * 100 * 3);
    }
}
