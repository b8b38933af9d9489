//! Long primitives drawn in pieces, as Mesa's vbo module flushes its vertex
//! buffer when it fills: a `glBegin` of 5·10⁷ points had kept every vertex
//! (some 230 bytes with its transformed copy) until `glEnd`, 11 GB where Mesa
//! stays at 0.2. A piece ends after a whole primitive, and the vertices the
//! next primitive shares are carried into the next piece, so the pieces draw
//! exactly the primitives (same vertices, same order, same provoking vertex,
//! same strip parity) that the whole would.
//!
//! Where a split would change what is drawn, the primitive is not split:
//! line strips and loops under the line stipple (its pattern runs on from line
//! to line through the whole primitive) and polygons drawn as outlines or
//! points (their edge flags are those of the whole polygon).

use super::{Batch, VertexIn};
use crate::state::State;
use crate::state::enums::{PolygonMode, PrimitiveMode};
use crate::state::lighting::Material;

/// Vertices a piece holds before it is drawn: far above what a lecture
/// program puts between `glBegin` and `glEnd` (so those draw whole, as
/// before), and a few MB of vertices.
pub const PIECE_VERTICES: usize = 1 << 16;

/// Positions of an indexed piece's sequence (its indices into the piece's
/// vertices) before it is drawn, however few vertices they name: 4 MB of
/// indices. An indexed draw of a mesh names each vertex about six times,
/// and every piece pays for handing its stages to the rasterizer's threads
/// (a 400×400 sphere had been fifteen pieces of 65,536 indices, three
/// hand-offs each).
pub const PIECE_ELEMENTS: usize = 1 << 20;

/// The vertices of a drawn piece that begin the next one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Carry {
    /// The last `k` (an incomplete primitive, or the strip's shared edge).
    Tail(usize),
    /// The first and the last (a fan's or polygon's centre and shared edge).
    FirstAndLast,
}

/// A primitive being drawn in pieces.
#[derive(Clone, Copy, Debug)]
pub struct Pieces {
    /// The mode as given.
    mode: PrimitiveMode,
    /// A line loop drawn in pieces: its first vertex, to close it at the end
    /// (the pieces are drawn as line strips).
    loop_first: Option<VertexIn>,
}

impl Pieces {
    /// A primitive of `mode` begins.
    pub fn new(mode: PrimitiveMode) -> Pieces {
        Pieces { mode, loop_first: None }
    }

    /// The mode a piece cut by [`Pieces::full`] is drawn as: a line loop's
    /// pieces are line strips (the last one closes it).
    pub fn piece_mode(&self) -> PrimitiveMode {
        if self.mode == PrimitiveMode::LineLoop { PrimitiveMode::LineStrip } else { self.mode }
    }

    /// Whether `batch` should be drawn now as a piece (it is full, and ends
    /// on a primitive boundary that can be cut under `state`): then draw it
    /// as [`Pieces::piece_mode`] and [`Pieces::cut`] it.
    pub fn full(&self, batch: &Batch, state: &State) -> Option<Carry> {
        if batch.vertices.len() < PIECE_VERTICES && batch.elements.len() < PIECE_ELEMENTS {
            return None;
        }
        carry(self.mode, batch.len(), splits(self.mode, state))
    }

    /// Keep of the drawn `batch` what the next piece begins with.
    pub fn cut(&mut self, batch: &mut Batch, carry: Carry) {
        let n = batch.len();
        if self.mode == PrimitiveMode::LineLoop && self.loop_first.is_none() && n > 0 {
            self.loop_first = Some(*batch.at(0));
        }
        let kept: Vec<VertexIn> = match carry {
            Carry::Tail(k) => (n - k.min(n)..n).map(|p| *batch.at(p)).collect(),
            Carry::FirstAndLast => vec![*batch.at(0), *batch.at(n - 1)],
        };
        // An indexed sequence goes on indexed: the kept vertices first.
        let indexed = !batch.elements.is_empty();
        batch.elements.clear();
        if indexed {
            batch.elements.extend(0..kept.len() as u32);
        }
        // The materials the kept vertices refer to, then the one in force
        // (the next vertices take the last), each once in a row: a piece
        // whose vertices share one material is lit in lanes
        // (`LightingSetup::lanes_allowed`).
        let in_force = batch.materials.last().copied();
        let mut materials = Vec::with_capacity(kept.len() + 1);
        let mut take = |m: [Material; 2]| {
            if materials.last() != Some(&m) {
                materials.push(m);
            }
            materials.len() as u32 - 1
        };
        batch.vertices.clear();
        for mut v in kept {
            if let Some(&m) = batch.materials.get(v.material as usize) {
                v.material = take(m);
            }
            batch.vertices.push(v);
        }
        if let Some(m) = in_force {
            take(m);
        }
        batch.materials = materials;
    }

    /// The primitive ends: the last piece's mode, its vertices completed
    /// (a line loop drawn in pieces closes on its first vertex).
    pub fn finish(&mut self, batch: &mut Batch) -> PrimitiveMode {
        match self.loop_first.take() {
            Some(first) => {
                batch.push(first);
                PrimitiveMode::LineStrip
            }
            None => self.mode,
        }
    }
}

/// Whether a primitive of `mode` may be cut under `state` at all.
fn splits(mode: PrimitiveMode, state: &State) -> bool {
    use PrimitiveMode::*;
    match mode {
        LineStrip | LineLoop => !state.stored_cap(crate::consts::GL_LINE_STIPPLE),
        Polygon => state.raster.polygon_mode == [PolygonMode::Fill; 2],
        _ => true,
    }
}

/// What a piece of `n` vertices of `mode` carries into the next, when it
/// may end here: strips end after an even count (the next piece's first
/// triangle has the parity the whole strip gives it).
fn carry(mode: PrimitiveMode, n: usize, splits: bool) -> Option<Carry> {
    use PrimitiveMode::*;
    if !splits {
        return None;
    }
    Some(match mode {
        Points => Carry::Tail(0),
        Lines => Carry::Tail(n % 2),
        Triangles => Carry::Tail(n % 3),
        Quads => Carry::Tail(n % 4),
        LineStrip | LineLoop => Carry::Tail(1),
        TriangleStrip | QuadStrip if n.is_multiple_of(2) => Carry::Tail(2),
        TriangleStrip | QuadStrip => return None,
        TriangleFan | Polygon => Carry::FirstAndLast,
    })
}

#[cfg(test)]
mod tests {
    use super::super::assemble::{Assembled, Route, assemble};
    use super::*;

    /// The primitives of `n` vertices of `mode` as lists of vertex numbers,
    /// drawn whole and drawn in pieces of `piece` vertices; `indexed`: an
    /// indexed draw naming each array element twice in a row (the batch
    /// holds it once, its slot twice in `elements`).
    fn whole_and_pieces(mode: PrimitiveMode, n: usize, piece: usize, indexed: bool) -> (Vec<Vec<u32>>, Vec<Vec<u32>>) {
        let route = Route { indexed: true, ..Default::default() };
        let listed = |mode, ids: &[u32], out: &mut Vec<Vec<u32>>| {
            let mut a = Assembled::default();
            assemble(mode, ids.len(), route, &mut a);
            out.extend(a.tris.iter().map(|t| t.v.iter().map(|&i| ids[i as usize]).collect()));
            out.extend(a.lines.iter().map(|l| l.iter().map(|&i| ids[i as usize]).collect()));
            out.extend(a.points.iter().map(|&i| vec![ids[i as usize]]));
        };
        let element = |k: u32| if indexed { k / 2 } else { k };
        let ids: Vec<u32> = (0..n as u32).map(element).collect();
        let mut whole = Vec::new();
        listed(mode, &ids, &mut whole);
        // The same cutting as Pieces, over vertex numbers (the material slot
        // holds the number).
        let vertex = |i: u32| VertexIn { material: i, ..VertexIn::with_current(&State::new(1, 1).current) };
        let mut pieces = Pieces::new(mode);
        let (mut batch, mut drawn) = (Batch::default(), Vec::new());
        let numbers = |b: &Batch| (0..b.len()).map(|p| b.at(p).material).collect::<Vec<u32>>();
        for k in 0..n as u32 {
            let number = element(k);
            if !indexed {
                batch.vertices.push(vertex(number));
            } else {
                // A slot per element, as the draw's element cache gives them.
                let slot = batch.vertices.iter().position(|v| v.material == number).unwrap_or_else(|| {
                    batch.vertices.push(vertex(number));
                    batch.vertices.len() - 1
                });
                batch.elements.push(slot as u32);
            }
            if batch.len() >= piece
                && let Some(c) = carry(mode, batch.len(), true)
            {
                listed(pieces.piece_mode(), &numbers(&batch), &mut drawn);
                // No materials: `cut` leaves the numbers as they are.
                pieces.cut(&mut batch, c);
            }
        }
        let mode = pieces.finish(&mut batch);
        listed(mode, &numbers(&batch), &mut drawn);
        (whole, drawn)
    }

    #[test]
    fn pieces_draw_the_primitives_of_the_whole_in_order() {
        use PrimitiveMode::*;
        let modes =
            [Points, Lines, LineStrip, LineLoop, Triangles, TriangleStrip, TriangleFan, Quads, QuadStrip, Polygon];
        for mode in modes {
            for n in [0, 1, 2, 3, 7, 8, 9, 30, 31, 64] {
                for piece in [4, 5, 6, 9] {
                    for indexed in [false, true] {
                        let (whole, pieces) = whole_and_pieces(mode, n, piece, indexed);
                        assert_eq!(pieces, whole, "{mode:?}, {n} vertices, pieces of {piece}, indexed {indexed}");
                    }
                }
            }
        }
    }

    #[test]
    fn a_cut_of_one_material_keeps_one() {
        // Several snapshots would light the next piece one vertex at a time
        // (`LightingSetup::lanes_allowed`), though nothing varies.
        let mut batch = Batch { materials: vec![[Material::default(); 2]], ..Batch::default() };
        for _ in 0..5 {
            batch.vertices.push(VertexIn::with_current(&State::new(1, 1).current));
        }
        let mut pieces = Pieces::new(PrimitiveMode::TriangleStrip);
        pieces.cut(&mut batch, Carry::Tail(2));
        assert_eq!(batch.vertices.len(), 2);
        assert_eq!(batch.materials.len(), 1);
        assert!(batch.vertices.iter().all(|v| v.material == 0));
    }

    #[test]
    fn a_cut_keeps_the_materials_of_the_kept_vertices() {
        let mut batch = Batch::default();
        let m = |shininess: f32| {
            let mut pair = [crate::state::lighting::Material::default(); 2];
            pair[0].shininess = shininess;
            pair
        };
        batch.materials = vec![m(1.0), m(2.0), m(3.0)];
        for material in [0, 0, 1, 1, 2] {
            batch.vertices.push(VertexIn { material, ..VertexIn::with_current(&State::new(1, 1).current) });
        }
        let mut pieces = Pieces::new(PrimitiveMode::TriangleFan);
        pieces.cut(&mut batch, Carry::FirstAndLast);
        let kept: Vec<f32> = batch.vertices.iter().map(|v| batch.materials[v.material as usize][0].shininess).collect();
        assert_eq!(kept, [1.0, 3.0]);
        assert_eq!(batch.materials.last().map(|p| p[0].shininess), Some(3.0));
    }
}
