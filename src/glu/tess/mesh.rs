//! The half-edge mesh the tessellator works on: SGI's quad-edge subset
//! (vertices, faces and edge pairs on circular lists, each edge knowing the
//! next edge around its origin and around its left face), kept in arenas
//! and named by index. The operations are libGLU's `mesh.c` ones, with the
//! same list orders, because the order faces and edges are visited in is the
//! order the callbacks receive primitives in. Elements a deletion removes are
//! unlinked and left in their arena (a polygon's mesh is short-lived).

use super::geom::St;

/// An index into one of the arenas; [`NIL`] names nothing.
pub type Id = u32;
/// No element.
pub const NIL: Id = u32::MAX;
/// The head of the vertex list, of the face list, and the head edge pair.
pub const HEAD: Id = 0;

#[derive(Clone, Copy, Debug)]
pub struct Vertex {
    pub next: Id,
    pub prev: Id,
    /// An edge leaving this vertex.
    pub an_edge: Id,
    /// What the program passed with the vertex (or a combine callback made).
    pub data: usize,
    pub coords: [f64; 3],
    /// The projection onto the sweep plane.
    pub s: f64,
    pub t: f64,
    /// Where the vertex is in the event queue.
    pub queue_handle: i64,
}

#[derive(Clone, Copy, Debug)]
pub struct Face {
    pub next: Id,
    pub prev: Id,
    /// An edge with this face on its left.
    pub an_edge: Id,
    /// The renderer's list of faces in a group.
    pub trail: Id,
    pub marked: bool,
    pub inside: bool,
}

#[derive(Clone, Copy, Debug)]
pub struct HalfEdge {
    /// The edge list: even edges forwards, their partners backwards.
    pub next: Id,
    /// The next edge counter-clockwise around the origin.
    pub onext: Id,
    /// The next edge counter-clockwise around the left face.
    pub lnext: Id,
    pub org: Id,
    pub lface: Id,
    /// The sweep's region whose upper edge this is.
    pub region: Id,
    /// The change in winding number crossing from the right face to the left.
    pub winding: i32,
}

/// The edge's partner, directed the other way.
pub const fn sym(e: Id) -> Id {
    e ^ 1
}

pub struct Mesh {
    pub v: Vec<Vertex>,
    pub f: Vec<Face>,
    pub e: Vec<HalfEdge>,
}

const NO_VERTEX: Vertex =
    Vertex { next: HEAD, prev: HEAD, an_edge: NIL, data: 0, coords: [0.0; 3], s: 0.0, t: 0.0, queue_handle: 0 };
const NO_FACE: Face = Face { next: HEAD, prev: HEAD, an_edge: NIL, trail: NIL, marked: false, inside: false };
const NO_EDGE: HalfEdge = HalfEdge { next: NIL, onext: NIL, lnext: NIL, org: NIL, lface: NIL, region: NIL, winding: 0 };

impl Default for Mesh {
    fn default() -> Self {
        Self::new()
    }
}

impl Mesh {
    /// An empty mesh: the three list heads (`__gl_meshNewMesh`).
    pub fn new() -> Self {
        Mesh {
            v: vec![NO_VERTEX],
            f: vec![NO_FACE],
            e: vec![HalfEdge { next: 0, ..NO_EDGE }, HalfEdge { next: 1, ..NO_EDGE }],
        }
    }

    // The edge algebra, by name as in libGLU.
    pub fn onext(&self, e: Id) -> Id {
        self.e[e as usize].onext
    }
    pub fn lnext(&self, e: Id) -> Id {
        self.e[e as usize].lnext
    }
    pub fn org(&self, e: Id) -> Id {
        self.e[e as usize].org
    }
    pub fn dst(&self, e: Id) -> Id {
        self.org(sym(e))
    }
    pub fn lface(&self, e: Id) -> Id {
        self.e[e as usize].lface
    }
    pub fn rface(&self, e: Id) -> Id {
        self.lface(sym(e))
    }
    pub fn oprev(&self, e: Id) -> Id {
        self.lnext(sym(e))
    }
    pub fn lprev(&self, e: Id) -> Id {
        sym(self.onext(e))
    }
    pub fn dprev(&self, e: Id) -> Id {
        sym(self.lnext(e))
    }
    pub fn rprev(&self, e: Id) -> Id {
        self.onext(sym(e))
    }
    pub fn dnext(&self, e: Id) -> Id {
        sym(self.rprev(e))
    }
    pub fn winding(&self, e: Id) -> i32 {
        self.e[e as usize].winding
    }
    /// The vertex's projected position.
    pub fn st(&self, v: Id) -> St {
        let v = &self.v[v as usize];
        St { s: v.s, t: v.t }
    }
    pub fn vert(&self, v: Id) -> &Vertex {
        &self.v[v as usize]
    }
    pub fn vert_mut(&mut self, v: Id) -> &mut Vertex {
        &mut self.v[v as usize]
    }
    pub fn edge_mut(&mut self, e: Id) -> &mut HalfEdge {
        &mut self.e[e as usize]
    }
    pub fn face(&self, f: Id) -> &Face {
        &self.f[f as usize]
    }
    pub fn face_mut(&mut self, f: Id) -> &mut Face {
        &mut self.f[f as usize]
    }

    /// A new edge pair, inserted in the edge list before `next`'s pair, its
    /// own loop and origin ring (`MakeEdge`).
    fn make_edge(&mut self, mut next: Id) -> Id {
        let e = self.e.len() as Id;
        let es = e + 1;
        if sym(next) < next {
            next = sym(next);
        }
        let prev = self.e[sym(next) as usize].next;
        self.e.push(HalfEdge { next, onext: e, lnext: es, ..NO_EDGE });
        self.e.push(HalfEdge { next: prev, onext: es, lnext: e, ..NO_EDGE });
        self.e[sym(prev) as usize].next = e;
        self.e[sym(next) as usize].next = es;
        e
    }

    /// Exchanges `a`'s and `b`'s origin rings (and so their left loops).
    fn splice_rings(&mut self, a: Id, b: Id) {
        let a_onext = self.onext(a);
        let b_onext = self.onext(b);
        self.e[sym(a_onext) as usize].lnext = b;
        self.e[sym(b_onext) as usize].lnext = a;
        self.e[a as usize].onext = b_onext;
        self.e[b as usize].onext = a_onext;
    }

    /// `v` the origin of every edge around `start`'s origin ring.
    fn set_ring_org(&mut self, start: Id, v: Id) {
        let mut e = start;
        loop {
            self.e[e as usize].org = v;
            e = self.onext(e);
            if e == start {
                break;
            }
        }
    }

    /// `f` the left face of every edge of `start`'s left loop.
    fn set_loop_face(&mut self, start: Id, f: Id) {
        let mut e = start;
        loop {
            self.e[e as usize].lface = f;
            e = self.lnext(e);
            if e == start {
                break;
            }
        }
    }

    /// A new vertex, the origin of every edge of `e`'s ring, inserted before `next`.
    fn make_vertex(&mut self, e_orig: Id, next: Id) {
        let v = self.v.len() as Id;
        let prev = self.v[next as usize].prev;
        self.v.push(Vertex { next, prev, an_edge: e_orig, ..NO_VERTEX });
        self.v[prev as usize].next = v;
        self.v[next as usize].prev = v;
        self.set_ring_org(e_orig, v);
    }

    /// A new face, the left face of `e`'s loop, inserted before `next` and
    /// as inside as it.
    fn make_face(&mut self, e_orig: Id, next: Id) {
        let f = self.f.len() as Id;
        let prev = self.f[next as usize].prev;
        let inside = self.f[next as usize].inside;
        self.f.push(Face { next, prev, an_edge: e_orig, inside, ..NO_FACE });
        self.f[prev as usize].next = f;
        self.f[next as usize].prev = f;
        self.set_loop_face(e_orig, f);
    }

    fn kill_edge(&mut self, mut e: Id) {
        if sym(e) < e {
            e = sym(e);
        }
        let next = self.e[e as usize].next;
        let prev = self.e[sym(e) as usize].next;
        self.e[sym(next) as usize].next = prev;
        self.e[sym(prev) as usize].next = next;
    }

    fn kill_vertex(&mut self, v: Id, new_org: Id) {
        self.set_ring_org(self.v[v as usize].an_edge, new_org);
        let Vertex { prev, next, .. } = self.v[v as usize];
        self.v[next as usize].prev = prev;
        self.v[prev as usize].next = next;
    }

    fn kill_face(&mut self, f: Id, new_lface: Id) {
        self.set_loop_face(self.f[f as usize].an_edge, new_lface);
        let Face { prev, next, .. } = self.f[f as usize];
        self.f[next as usize].prev = prev;
        self.f[prev as usize].next = next;
    }

    /// An edge with two new vertices and a new face, a loop of its own
    /// (`__gl_meshMakeEdge`).
    pub fn add_edge(&mut self) -> Id {
        let e = self.make_edge(HEAD);
        self.make_vertex(e, HEAD);
        self.make_vertex(sym(e), HEAD);
        self.make_face(e, HEAD);
        e
    }

    /// `__gl_meshSplice`: joins or splits the origins and the left faces
    /// of `org` and `dst`.
    pub fn splice(&mut self, org: Id, dst: Id) {
        if org == dst {
            return;
        }
        let joining_vertices = self.org(dst) != self.org(org);
        if joining_vertices {
            self.kill_vertex(self.org(dst), self.org(org));
        }
        let joining_loops = self.lface(dst) != self.lface(org);
        if joining_loops {
            self.kill_face(self.lface(dst), self.lface(org));
        }
        self.splice_rings(dst, org);
        if !joining_vertices {
            self.make_vertex(dst, self.org(org));
            let v = self.org(org);
            self.v[v as usize].an_edge = org;
        }
        if !joining_loops {
            self.make_face(dst, self.lface(org));
            let f = self.lface(org);
            self.f[f as usize].an_edge = org;
        }
    }

    /// `__gl_meshDelete`: removes the edge pair, joining or splitting faces.
    pub fn delete(&mut self, del: Id) {
        let del_sym = sym(del);
        let joining_loops = self.lface(del) != self.rface(del);
        if joining_loops {
            self.kill_face(self.lface(del), self.rface(del));
        }
        if self.onext(del) == del {
            self.kill_vertex(self.org(del), NIL);
        } else {
            let (rf, org) = (self.rface(del), self.org(del));
            self.f[rf as usize].an_edge = self.oprev(del);
            self.v[org as usize].an_edge = self.onext(del);
            self.splice_rings(del, self.oprev(del));
            if !joining_loops {
                self.make_face(del, self.lface(del));
            }
        }
        if self.onext(del_sym) == del_sym {
            self.kill_vertex(self.org(del_sym), NIL);
            self.kill_face(self.lface(del_sym), NIL);
        } else {
            let (lf, org) = (self.lface(del), self.org(del_sym));
            self.f[lf as usize].an_edge = self.oprev(del_sym);
            self.v[org as usize].an_edge = self.onext(del_sym);
            self.splice_rings(del_sym, self.oprev(del_sym));
        }
        self.kill_edge(del);
    }

    /// `__gl_meshAddEdgeVertex`: a new edge from `org`'s destination to a
    /// new vertex, in `org`'s left face.
    pub fn add_edge_vertex(&mut self, org: Id) -> Id {
        let new = self.make_edge(org);
        let new_sym = sym(new);
        self.splice_rings(new, self.lnext(org));
        self.e[new as usize].org = self.dst(org);
        self.make_vertex(new_sym, self.org(new));
        let lf = self.lface(org);
        self.e[new as usize].lface = lf;
        self.e[new_sym as usize].lface = lf;
        new
    }

    /// `__gl_meshSplitEdge`: `org` ends at a new vertex, and a new edge
    /// goes on from there to its old destination.
    pub fn split_edge(&mut self, org: Id) -> Id {
        let new = sym(self.add_edge_vertex(org));
        self.splice_rings(sym(org), self.oprev(sym(org)));
        self.splice_rings(sym(org), new);
        self.e[sym(org) as usize].org = self.org(new);
        let nd = self.dst(new);
        self.v[nd as usize].an_edge = sym(new);
        self.e[sym(new) as usize].lface = self.rface(org);
        self.e[new as usize].winding = self.winding(org);
        self.e[sym(new) as usize].winding = self.winding(sym(org));
        new
    }

    /// `__gl_meshConnect`: a new edge from `org`'s destination to `dst`'s
    /// origin, splitting or joining their faces.
    pub fn connect(&mut self, org: Id, dst: Id) -> Id {
        let new = self.make_edge(org);
        let new_sym = sym(new);
        let joining_loops = self.lface(dst) != self.lface(org);
        if joining_loops {
            self.kill_face(self.lface(dst), self.lface(org));
        }
        self.splice_rings(new, self.lnext(org));
        self.splice_rings(new_sym, dst);
        self.e[new as usize].org = self.dst(org);
        self.e[new_sym as usize].org = self.org(dst);
        let lf = self.lface(org);
        self.e[new as usize].lface = lf;
        self.e[new_sym as usize].lface = lf;
        self.f[lf as usize].an_edge = new_sym;
        if !joining_loops {
            self.make_face(new, lf);
        }
        new
    }
}
