//! The GLU polygon tessellator (`gluNewTess` … `gluTessEndPolygon`), as
//! libGLU 9.0's SGI code computes it: the same state machine and errors,
//! the same shortcut for one convex contour, the same sweep, the same
//! triangulation of its monotone faces and the same grouping into fans and
//! strips, so a program's callbacks receive the same primitives with the
//! same vertices in the same order, and the same combine requests, as with
//! Mesa's libGLU. What differs is only what cannot be the same: no
//! `GLU_TESS_MESH` callback (libGLU's own, not in `glu.h`), and a polygon
//! with a NaN coordinate, or one whose sweep cycles numerically, renders
//! nothing where libGLU's behaviour is undefined.
//!
//! Vertex data is an opaque word (the program's `void *`); the callbacks
//! are a [`TessCallbacks`], which the C entry points implement with the
//! program's function pointers.

mod geom;
mod mesh;
mod mono;
mod normal;
mod queue;
mod render;
mod sweep;

use crate::glu::consts::*;
use mesh::{Id, Mesh, NIL, sym};

/// Coordinates are clamped to this (`GLU_TESS_MAX_COORD`).
pub const MAX_COORD: f64 = 1.0e150;
/// Vertices kept before the mesh is built (`TESS_MAX_CACHE`).
const MAX_CACHE: usize = 100;

/// What the tessellator tells its user. `polygon` is the word given to
/// [`Tessellator::begin_polygon`] (the `*_DATA` callbacks' last argument).
pub trait TessCallbacks {
    /// A primitive begins: `GL_TRIANGLES`, `GL_TRIANGLE_FAN`,
    /// `GL_TRIANGLE_STRIP` or (boundary only) `GL_LINE_LOOP`.
    fn begin(&mut self, primitive: u32, polygon: usize);
    /// The edges from the next vertex on are (not) on the boundary.
    fn edge_flag(&mut self, boundary: bool, polygon: usize);
    /// A vertex, by the word it was given with.
    fn vertex(&mut self, data: usize, polygon: usize);
    /// The primitive ends.
    fn end(&mut self, polygon: usize);
    /// A vertex made at a crossing or a merge, from up to four with these
    /// weights; 0 when the user made none.
    fn combine(&mut self, coords: [f64; 3], data: [usize; 4], weights: [f32; 4], polygon: usize) -> usize;
    /// A `GLU_TESS_*` or `GLU_*` error.
    fn error(&mut self, code: u32, polygon: usize);
    /// An edge-flag callback is set: triangles come alone, with flags.
    fn flags_boundary(&self) -> bool;
    /// A begin, vertex, end or edge-flag callback is set (else nothing is walked).
    fn renders(&self) -> bool;
}

/// `GLU_TESS_WINDING_RULE`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WindingRule {
    /// Inside where the winding number is odd (the default).
    Odd,
    /// Inside where it is not zero.
    NonZero,
    /// Inside where it is positive.
    Positive,
    /// Inside where it is negative.
    Negative,
    /// Inside where its magnitude is at least two.
    AbsGeqTwo,
}

impl WindingRule {
    /// Whether a region of winding number `n` is inside.
    pub fn is_inside(self, n: i32) -> bool {
        match self {
            WindingRule::Odd => n & 1 != 0,
            WindingRule::NonZero => n != 0,
            WindingRule::Positive => n > 0,
            WindingRule::Negative => n < 0,
            WindingRule::AbsGeqTwo => !(-1..=1).contains(&n),
        }
    }

    /// The rule a `GLU_TESS_WINDING_*` value names.
    pub fn from_gl(rule: u32) -> Option<Self> {
        Some(match rule {
            GLU_TESS_WINDING_ODD => WindingRule::Odd,
            GLU_TESS_WINDING_NONZERO => WindingRule::NonZero,
            GLU_TESS_WINDING_POSITIVE => WindingRule::Positive,
            GLU_TESS_WINDING_NEGATIVE => WindingRule::Negative,
            GLU_TESS_WINDING_ABS_GEQ_TWO => WindingRule::AbsGeqTwo,
            _ => return None,
        })
    }

    /// Its `GLU_TESS_WINDING_*` value.
    pub fn to_gl(self) -> u32 {
        match self {
            WindingRule::Odd => GLU_TESS_WINDING_ODD,
            WindingRule::NonZero => GLU_TESS_WINDING_NONZERO,
            WindingRule::Positive => GLU_TESS_WINDING_POSITIVE,
            WindingRule::Negative => GLU_TESS_WINDING_NEGATIVE,
            WindingRule::AbsGeqTwo => GLU_TESS_WINDING_ABS_GEQ_TWO,
        }
    }
}

/// Where the tessellator is in the begin/end nesting.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum State {
    Dormant,
    InPolygon,
    InContour,
}

/// One `GLUtesselator`.
pub struct Tessellator {
    state: State,
    normal: [f64; 3],
    tolerance: f64,
    rule: WindingRule,
    boundary_only: bool,
    polygon_data: usize,
    mesh: Option<Mesh>,
    /// The contour's last edge (its last vertex is the edge's origin).
    last_edge: Id,
    /// Vertices of a first contour, before any mesh.
    cache: Vec<([f64; 3], usize)>,
    /// A second contour began: the cache goes into a mesh at its first vertex.
    empty_cache: bool,
    /// A vertex had a NaN coordinate: the polygon renders nothing.
    poisoned: bool,
}

impl Default for Tessellator {
    fn default() -> Self {
        Self::new()
    }
}

impl Tessellator {
    /// `gluNewTess`: odd winding, zero tolerance, no normal.
    pub fn new() -> Self {
        Tessellator {
            state: State::Dormant,
            normal: [0.0; 3],
            tolerance: 0.0,
            rule: WindingRule::Odd,
            boundary_only: false,
            polygon_data: 0,
            mesh: None,
            last_edge: NIL,
            cache: Vec::new(),
            empty_cache: false,
            poisoned: false,
        }
    }

    /// An error, with the polygon's word (also `gluTessCallback`'s).
    pub fn report(&self, cb: &mut dyn TessCallbacks, code: u32) {
        cb.error(code, self.polygon_data);
    }

    fn make_dormant(&mut self) {
        self.mesh = None;
        self.state = State::Dormant;
        self.last_edge = NIL;
    }

    /// libGLU's `GotoState`: a call out of order first completes (or
    /// abandons) what it interrupts, reporting each missing call.
    fn require_state(&mut self, cb: &mut dyn TessCallbacks, wanted: State) {
        while self.state != wanted {
            if self.state < wanted {
                match self.state {
                    State::Dormant => {
                        self.report(cb, GLU_TESS_MISSING_BEGIN_POLYGON);
                        self.begin_polygon(cb, 0);
                    }
                    State::InPolygon => {
                        self.report(cb, GLU_TESS_MISSING_BEGIN_CONTOUR);
                        self.begin_contour(cb);
                    }
                    State::InContour => {}
                }
            } else {
                match self.state {
                    State::InContour => {
                        self.report(cb, GLU_TESS_MISSING_END_CONTOUR);
                        self.end_contour(cb);
                    }
                    State::InPolygon => {
                        self.report(cb, GLU_TESS_MISSING_END_POLYGON);
                        self.make_dormant();
                    }
                    State::Dormant => {}
                }
            }
        }
    }

    /// What `gluDeleteTess` does before freeing: ends what is open.
    pub fn finish(&mut self, cb: &mut dyn TessCallbacks) {
        self.require_state(cb, State::Dormant);
    }

    /// `gluTessProperty`, with libGLU's quirk kept: a whole-number winding
    /// rule that is not one falls through to `GLU_TESS_BOUNDARY_ONLY`.
    pub fn set_property(&mut self, cb: &mut dyn TessCallbacks, which: u32, value: f64) {
        match which {
            GLU_TESS_TOLERANCE => {
                // NaN is refused too (libGLU would store it).
                if (0.0..=1.0).contains(&value) {
                    self.tolerance = value;
                    return;
                }
            }
            GLU_TESS_WINDING_RULE => {
                let rule = value as u32;
                if rule as f64 == value {
                    match WindingRule::from_gl(rule) {
                        Some(rule) => self.rule = rule,
                        None => self.boundary_only = value != 0.0,
                    }
                    return;
                }
            }
            GLU_TESS_BOUNDARY_ONLY => {
                self.boundary_only = value != 0.0;
                return;
            }
            _ => return self.report(cb, GLU_INVALID_ENUM),
        }
        self.report(cb, GLU_INVALID_VALUE);
    }

    /// `gluGetTessProperty`: 0 and `GLU_INVALID_ENUM` for an unknown name.
    pub fn property(&self, cb: &mut dyn TessCallbacks, which: u32) -> f64 {
        match which {
            GLU_TESS_TOLERANCE => self.tolerance,
            GLU_TESS_WINDING_RULE => self.rule.to_gl() as f64,
            GLU_TESS_BOUNDARY_ONLY => self.boundary_only as u8 as f64,
            _ => {
                self.report(cb, GLU_INVALID_ENUM);
                0.0
            }
        }
    }

    /// `gluTessNormal`: (0, 0, 0) asks for one computed from the vertices.
    pub fn set_normal(&mut self, normal: [f64; 3]) {
        self.normal = normal;
    }

    /// `gluTessBeginPolygon`: `data` is handed to the `*_DATA` callbacks.
    pub fn begin_polygon(&mut self, cb: &mut dyn TessCallbacks, data: usize) {
        self.require_state(cb, State::Dormant);
        self.state = State::InPolygon;
        self.cache.clear();
        self.empty_cache = false;
        self.poisoned = false;
        self.mesh = None;
        self.polygon_data = data;
    }

    /// `gluTessBeginContour`.
    pub fn begin_contour(&mut self, cb: &mut dyn TessCallbacks) {
        self.require_state(cb, State::InPolygon);
        self.state = State::InContour;
        self.last_edge = NIL;
        if !self.cache.is_empty() {
            self.empty_cache = true;
        }
    }

    /// The next vertex of the contour (`AddVertex`): a new edge from the
    /// last one, winding +1 on its left.
    fn add_vertex(&mut self, coords: [f64; 3], data: usize) {
        let m = self.mesh.get_or_insert_with(Mesh::new);
        let e = if self.last_edge == NIL {
            let e = m.add_edge();
            m.splice(e, sym(e));
            e
        } else {
            m.split_edge(self.last_edge);
            m.lnext(self.last_edge)
        };
        let org = m.org(e);
        let v = m.vert_mut(org);
        v.data = data;
        v.coords = coords;
        m.edge_mut(e).winding = 1;
        m.edge_mut(sym(e)).winding = -1;
        self.last_edge = e;
    }

    fn empty_the_cache(&mut self) {
        self.mesh = Some(Mesh::new());
        for (coords, data) in std::mem::take(&mut self.cache) {
            self.add_vertex(coords, data);
        }
        self.empty_cache = false;
    }

    /// `gluTessVertex`: coordinates beyond ±`GLU_TESS_MAX_COORD` are
    /// clamped, with `GLU_TESS_COORD_TOO_LARGE`; a NaN one reports the same
    /// and spoils the polygon.
    pub fn vertex(&mut self, cb: &mut dyn TessCallbacks, coords: [f64; 3], data: usize) {
        self.require_state(cb, State::InContour);
        if self.empty_cache {
            self.empty_the_cache();
            self.last_edge = NIL;
        }
        let mut too_large = false;
        let clamped = coords.map(|x| {
            if x.is_nan() {
                self.poisoned = true;
                too_large = true;
                0.0
            } else if !(-MAX_COORD..=MAX_COORD).contains(&x) {
                too_large = true;
                x.clamp(-MAX_COORD, MAX_COORD)
            } else {
                x
            }
        });
        if too_large {
            self.report(cb, GLU_TESS_COORD_TOO_LARGE);
        }
        if self.mesh.is_none() {
            if self.cache.len() < MAX_CACHE {
                self.cache.push((clamped, data));
                return;
            }
            self.empty_the_cache();
        }
        self.add_vertex(clamped, data);
    }

    /// `gluTessEndContour`.
    pub fn end_contour(&mut self, cb: &mut dyn TessCallbacks) {
        self.require_state(cb, State::InContour);
        self.state = State::InPolygon;
    }

    /// `gluTessEndPolygon`: the polygon tessellated and handed to the callbacks.
    pub fn end_polygon(&mut self, cb: &mut dyn TessCallbacks) {
        self.require_state(cb, State::InPolygon);
        self.state = State::Dormant;
        let polygon = self.polygon_data;
        self.polygon_data = 0;
        if self.poisoned {
            self.mesh = None;
            return;
        }
        if self.mesh.is_none() {
            if !cb.flags_boundary()
                && render::render_cache(&self.cache, self.normal, self.rule, self.boundary_only, cb, polygon)
            {
                return;
            }
            self.empty_the_cache();
        }
        let Some(mut mesh) = self.mesh.take() else { return };
        normal::project_polygon(&mut mesh, self.normal);
        let mut sweep = sweep::Sweep::new(&mut mesh, cb, self.rule, polygon);
        if !sweep.compute_interior() {
            // libGLU gives up the same way when it cannot go on.
            cb.error(GLU_OUT_OF_MEMORY, polygon);
            return;
        }
        if sweep.fatal {
            return;
        }
        if self.boundary_only {
            mono::keep_only_boundary(&mut mesh);
        } else {
            mono::tessellate_interior(&mut mesh);
        }
        if cb.renders() {
            if self.boundary_only {
                render::render_boundary(&mesh, cb, polygon);
            } else {
                render::render_mesh(&mut mesh, cb, polygon);
            }
        }
    }
}

#[cfg(test)]
mod tests;
