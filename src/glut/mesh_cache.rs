//! GLUT's generated shapes kept from call to call. freeglut builds a
//! shape's arrays afresh at every `glutSolidSphere` (and frees them after
//! the draw); a program draws the same few shapes every frame, so gerel keeps
//! the latest ones, by shape and parameters, and hands the same arrays to
//! the same draws — the same vertices, so the same pixels. For a 400×400
//! sphere (160,000 vertices) building the arrays had been 6 ms of a 40 ms
//! frame, most of it the first touch of freshly allocated pages, and
//! freeing them 2 ms more.

use std::cell::{OnceCell, RefCell};
use std::rc::Rc;

/// Which generated shape a [`Mesh`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// `glutSolidSphere` / `glutWireSphere`.
    Sphere,
    /// `glutSolidCone` / `glutWireCone`.
    Cone,
    /// `glutSolidCylinder` / `glutWireCylinder`.
    Cylinder,
    /// `glutSolidTorus` / `glutWireTorus`.
    Torus,
    /// A tea-set piece (teapot, teacup, teaspoon) by its slot, solid or wire.
    Teaset {
        /// Its slot (`shapes::TEASET_NORMALS`).
        slot: usize,
        /// The wire form.
        wire: bool,
    },
}

/// A shape with its parameters: two sizes (as the `f32` bits the arrays are
/// computed from) and two counts (slices and stacks, sides and rings).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Key {
    /// The shape.
    pub shape: Shape,
    /// Its sizes' bits (unused ones 0).
    pub sizes: [u32; 2],
    /// Its counts (unused ones 0).
    pub counts: [i32; 2],
}

impl Key {
    /// The key of `shape` with sizes `sizes` and counts `counts`.
    pub fn new(shape: Shape, sizes: [f32; 2], counts: [i32; 2]) -> Key {
        Key { shape, sizes: sizes.map(f32::to_bits), counts }
    }
}

/// A generated shape's arrays, and the index lists of its solid draws,
/// built at the first solid draw.
#[derive(Default)]
pub struct Mesh {
    /// Positions, three floats a vertex.
    pub vertices: Vec<f32>,
    /// Normals, three floats a vertex.
    pub normals: Vec<f32>,
    /// Texture coordinates, two floats a vertex (the tea set's solids only),
    /// made at the first draw that takes them.
    pub texcoords: OnceCell<Vec<f32>>,
    /// The solid draws' indices.
    pub solid: OnceCell<Strips>,
}

/// A solid's index list: `parts` strips (or, for one part, a triangle
/// list) of `per_part` indices, and the same triangles merged into draws of
/// triangle lists (see `shapes::draw_solid`), made once.
pub struct Strips {
    /// The indices as freeglut's draws take them.
    pub indices: Vec<u32>,
    /// Strips (1: `indices` is a triangle list).
    pub parts: usize,
    /// Indices a strip.
    pub per_part: usize,
    /// The strips' triangles, in draws of at most `shapes::MERGED_INDICES`
    /// indices (empty for one part).
    pub merged: Vec<Vec<u32>>,
}

/// Meshes kept at most; the least recently drawn goes first.
const MAX_MESHES: usize = 16;

/// Vertices kept at most in all (about 60 bytes a vertex with its indices:
/// some 30 MB); a larger shape is built for each call, as freeglut does.
const MAX_VERTICES: usize = 1 << 19;

thread_local! {
    /// The kept meshes, the most recently drawn last.
    static MESHES: RefCell<Vec<(Key, Rc<Mesh>)>> = const { RefCell::new(Vec::new()) };
}

/// The mesh of `key`: the kept one, or `build()`'s, kept if it fits. An
/// empty mesh (a shape refused for its size, or of no vertices) is not
/// kept, so a refused shape says so at every call, as before.
pub fn mesh(key: Key, build: impl FnOnce() -> Mesh) -> Rc<Mesh> {
    let kept = MESHES.with(|m| {
        let mut meshes = m.borrow_mut();
        let at = meshes.iter().position(|(k, _)| *k == key)?;
        let entry = meshes.remove(at);
        let mesh = Rc::clone(&entry.1);
        meshes.push(entry);
        Some(mesh)
    });
    if let Some(mesh) = kept {
        return mesh;
    }
    let mesh = Rc::new(build());
    let vertices = mesh.vertices.len() / 3;
    if (1..=MAX_VERTICES).contains(&vertices) {
        MESHES.with(|m| {
            let mut meshes = m.borrow_mut();
            meshes.push((key, Rc::clone(&mesh)));
            let mut total: usize = meshes.iter().map(|(_, m)| m.vertices.len() / 3).sum();
            while meshes.len() > MAX_MESHES || total > MAX_VERTICES {
                let (_, gone) = meshes.remove(0);
                total -= gone.vertices.len() / 3;
            }
        });
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    fn built(v: usize) -> Mesh {
        Mesh { vertices: vec![0.0; v * 3], ..Mesh::default() }
    }

    #[test]
    fn a_key_seen_again_gets_the_kept_mesh_and_others_their_own() {
        let a = Key::new(Shape::Sphere, [1.0, 0.0], [20, 16]);
        let first = mesh(a, || built(10));
        let again = mesh(a, || panic!("built again"));
        assert!(Rc::ptr_eq(&first, &again));
        let b = Key::new(Shape::Sphere, [2.0, 0.0], [20, 16]);
        assert!(!Rc::ptr_eq(&first, &mesh(b, || built(10))));
    }

    #[test]
    fn the_least_recently_drawn_goes_when_too_many_are_kept() {
        let key = |i: i32| Key::new(Shape::Torus, [0.5, 1.0], [i, 3]);
        let first = mesh(key(0), || built(1));
        for i in 1..MAX_MESHES as i32 {
            mesh(key(i), || built(1));
        }
        // Drawn again: now the most recent, so key(1) is the one dropped.
        assert!(Rc::ptr_eq(&first, &mesh(key(0), || built(1))));
        mesh(key(100), || built(1));
        assert!(Rc::ptr_eq(&first, &mesh(key(0), || built(1))));
        let rebuilt = std::cell::Cell::new(false);
        mesh(key(1), || {
            rebuilt.set(true);
            built(1)
        });
        assert!(rebuilt.get());
    }

    #[test]
    fn a_shape_larger_than_the_budget_is_not_kept() {
        let key = Key::new(Shape::Cone, [1.0, 1.0], [1 << 20, 1]);
        let big = mesh(key, || built(MAX_VERTICES + 1));
        assert!(!Rc::ptr_eq(&big, &mesh(key, || built(MAX_VERTICES + 1))));
    }
}
