//! The plane sweep that finds a polygon's interior (libGLU's `sweep.c`,
//! Eric Veach's algorithm): vertices are visited in increasing `s`; the
//! edges crossing the sweep line are kept top to bottom in a dictionary of
//! *regions* (the space between an edge and the one below it), each with its
//! winding number; intersections become new vertices (through the combine
//! callback), and every region the sweep leaves behind becomes a face of
//! the mesh, marked inside or outside by the winding rule. The faces it
//! leaves are monotone, ready for [`super::mono`]. The steps and their
//! order are libGLU's, so the faces, and what the combine callback is asked,
//! are the same.

use super::geom::{St, edge_eval, edge_intersect, edge_sign, vert_eq, vert_leq};
use super::mesh::{HEAD, Id, Mesh, NIL, sym};
use super::queue::Queue;
use super::{TessCallbacks, WindingRule};
use crate::glu::consts::GLU_TESS_NEED_COMBINE_CALLBACK;

/// Sentinel edges lie beyond every clamped coordinate.
const SENTINEL_COORD: f64 = 4.0 * super::MAX_COORD;

struct Region {
    /// The region's upper edge, directed right to left.
    e_up: Id,
    /// Its node in the dictionary.
    node: Id,
    winding_number: i32,
    inside: bool,
    sentinel: bool,
    /// Its upper or lower edge changed and intersections are not checked yet.
    dirty: bool,
    /// The upper edge is a temporary one, to be replaced.
    fix_upper_edge: bool,
}

/// A dictionary node: a region (`NIL` for the head), in a sorted circular list.
struct Node {
    region: Id,
    next: Id,
    prev: Id,
}

/// Gives up (as out of memory) after this many events per input vertex
/// squared: exact arithmetic needs at most one event per vertex and per
/// crossing, so only a numerical cycle reaches it.
const EVENT_BUDGET_PER_VERTEX_PAIR: usize = 4;

pub struct Sweep<'a> {
    mesh: &'a mut Mesh,
    cb: &'a mut dyn TessCallbacks,
    rule: WindingRule,
    regions: Vec<Region>,
    dict: Vec<Node>,
    queue: Queue,
    event: Id,
    /// The polygon's word for the callbacks.
    polygon: usize,
    /// A needed combine callback gave nothing: the output is dropped.
    pub fatal: bool,
}

impl<'a> Sweep<'a> {
    pub fn new(mesh: &'a mut Mesh, cb: &'a mut dyn TessCallbacks, rule: WindingRule, polygon: usize) -> Self {
        Sweep {
            mesh,
            cb,
            rule,
            regions: Vec::new(),
            dict: vec![Node { region: NIL, next: 0, prev: 0 }],
            queue: Queue::default(),
            event: NIL,
            polygon,
            fatal: false,
        }
    }

    fn st(&self, v: Id) -> St {
        self.mesh.st(v)
    }

    // Regions and the dictionary.
    fn e_up(&self, r: Id) -> Id {
        self.regions[r as usize].e_up
    }
    fn below(&self, r: Id) -> Id {
        self.dict[self.dict[self.regions[r as usize].node as usize].prev as usize].region
    }
    fn above(&self, r: Id) -> Id {
        self.dict[self.dict[self.regions[r as usize].node as usize].next as usize].region
    }
    fn reg(&mut self, r: Id) -> &mut Region {
        &mut self.regions[r as usize]
    }
    fn fixes(&self, r: Id) -> bool {
        self.regions[r as usize].fix_upper_edge
    }
    fn is_dirty(&self, r: Id) -> bool {
        r != NIL && self.regions[r as usize].dirty
    }
    fn set_dirty(&mut self, r: Id) {
        if r != NIL {
            self.regions[r as usize].dirty = true;
        }
    }

    /// `EdgeLeq`: `e1`'s region is above `e2`'s at the current event.
    fn edge_leq(&self, e1: Id, e2: Id) -> bool {
        let m = &*self.mesh;
        let ev = self.event;
        let p = |v: Id| self.st(v);
        let (o1, d1, o2, d2) = (m.org(e1), m.dst(e1), m.org(e2), m.dst(e2));
        if d1 == ev {
            if d2 == ev {
                if vert_leq(p(o1), p(o2)) {
                    return edge_sign(p(d2), p(o1), p(o2)) <= 0.0;
                }
                return edge_sign(p(d1), p(o2), p(o1)) >= 0.0;
            }
            return edge_sign(p(d2), p(ev), p(o2)) <= 0.0;
        }
        if d2 == ev {
            return edge_sign(p(d1), p(ev), p(o1)) >= 0.0;
        }
        edge_eval(p(d1), p(ev), p(o1)) >= edge_eval(p(d2), p(ev), p(o2))
    }

    /// `dictInsertBefore`: `region` in order, searching down from `node`.
    fn insert_before(&mut self, mut node: Id, region: Id) -> Id {
        let e = self.e_up(region);
        loop {
            node = self.dict[node as usize].prev;
            let key = self.dict[node as usize].region;
            if key == NIL || self.edge_leq(self.e_up(key), e) {
                break;
            }
        }
        let new = self.dict.len() as Id;
        let next = self.dict[node as usize].next;
        self.dict.push(Node { region, next, prev: node });
        self.dict[next as usize].prev = new;
        self.dict[node as usize].next = new;
        new
    }

    /// `dictSearch`: the first region from the bottom not below `e`.
    fn search(&self, e: Id) -> Id {
        let mut node = 0;
        loop {
            node = self.dict[node as usize].next;
            let key = self.dict[node as usize].region;
            if key == NIL || self.edge_leq(e, self.e_up(key)) {
                return key;
            }
        }
    }

    fn delete_region(&mut self, r: Id) {
        let (e, node) = (self.e_up(r), self.regions[r as usize].node);
        self.mesh.edge_mut(e).region = NIL;
        let Node { next, prev, .. } = self.dict[node as usize];
        self.dict[next as usize].prev = prev;
        self.dict[prev as usize].next = next;
    }

    fn fix_upper_edge(&mut self, r: Id, new_edge: Id) {
        self.mesh.delete(self.e_up(r));
        let reg = self.reg(r);
        reg.fix_upper_edge = false;
        reg.e_up = new_edge;
        self.mesh.edge_mut(new_edge).region = r;
    }

    fn top_left_region(&mut self, mut r: Id) -> Id {
        let org = self.mesh.org(self.e_up(r));
        loop {
            r = self.above(r);
            if self.mesh.org(self.e_up(r)) != org {
                break;
            }
        }
        if self.fixes(r) {
            let e = self.mesh.connect(sym(self.e_up(self.below(r))), self.mesh.lnext(self.e_up(r)));
            self.fix_upper_edge(r, e);
            r = self.above(r);
        }
        r
    }

    fn top_right_region(&self, mut r: Id) -> Id {
        let dst = self.mesh.dst(self.e_up(r));
        loop {
            r = self.above(r);
            if self.mesh.dst(self.e_up(r)) != dst {
                return r;
            }
        }
    }

    /// A new region of upper edge `e_up`, put in order below dictionary
    /// node `node` (libGLU leaves its winding to be set by the caller).
    fn insert_region(&mut self, e_up: Id, sentinel: bool, node: Id) -> Id {
        let r = self.regions.len() as Id;
        self.regions.push(Region {
            e_up,
            node: NIL,
            winding_number: 0,
            inside: false,
            sentinel,
            dirty: false,
            fix_upper_edge: false,
        });
        let node = self.insert_before(node, r);
        self.reg(r).node = node;
        r
    }

    fn add_region_below(&mut self, above: Id, e_new_up: Id) -> Id {
        let r = self.insert_region(e_new_up, false, self.regions[above as usize].node);
        self.mesh.edge_mut(e_new_up).region = r;
        r
    }

    fn compute_winding(&mut self, r: Id) {
        let n = self.regions[self.above(r) as usize].winding_number + self.mesh.winding(self.e_up(r));
        let inside = self.rule.is_inside(n);
        let reg = self.reg(r);
        reg.winding_number = n;
        reg.inside = inside;
    }

    /// The region is left behind: its face is done.
    fn finish_region(&mut self, r: Id) {
        let e = self.e_up(r);
        let f = self.mesh.lface(e);
        let inside = self.regions[r as usize].inside;
        let face = self.mesh.face_mut(f);
        face.inside = inside;
        face.an_edge = e;
        self.delete_region(r);
    }

    /// Finishes the regions from `first` down to (not including) `last`
    /// (`NIL`: as far as they share an origin), mending temporary edges;
    /// returns the lowest upper edge it reached.
    fn finish_left_regions(&mut self, first: Id, last: Id) -> Id {
        let mut reg_prev = first;
        let mut e_prev = self.e_up(first);
        while reg_prev != last {
            self.reg(reg_prev).fix_upper_edge = false;
            let reg = self.below(reg_prev);
            let mut e = self.e_up(reg);
            if self.mesh.org(e) != self.mesh.org(e_prev) {
                if !self.fixes(reg) {
                    self.finish_region(reg_prev);
                    break;
                }
                e = self.mesh.connect(self.mesh.lprev(e_prev), sym(e));
                self.fix_upper_edge(reg, e);
            }
            if self.mesh.onext(e_prev) != e {
                self.mesh.splice(self.mesh.oprev(e), e);
                self.mesh.splice(e_prev, e);
            }
            self.finish_region(reg_prev);
            e_prev = self.e_up(reg);
            reg_prev = reg;
        }
        e_prev
    }

    fn add_winding(&mut self, dst: Id, src: Id) {
        let (w, ws) = (self.mesh.winding(src), self.mesh.winding(sym(src)));
        self.mesh.edge_mut(dst).winding += w;
        self.mesh.edge_mut(sym(dst)).winding += ws;
    }

    /// Adds the edges from `first` to (not including) `last`, around their
    /// common origin, below `reg_up`, and fixes up their windings.
    fn add_right_edges(&mut self, reg_up: Id, first: Id, last: Id, mut top_left: Id, clean_up: bool) {
        let mut e = first;
        loop {
            self.add_region_below(reg_up, sym(e));
            e = self.mesh.onext(e);
            if e == last {
                break;
            }
        }
        if top_left == NIL {
            top_left = self.mesh.rprev(self.e_up(self.below(reg_up)));
        }
        let (mut reg_prev, mut e_prev, mut first_time) = (reg_up, top_left, true);
        loop {
            let reg = self.below(reg_prev);
            e = sym(self.e_up(reg));
            if self.mesh.org(e) != self.mesh.org(e_prev) {
                break;
            }
            if self.mesh.onext(e) != e_prev {
                self.mesh.splice(self.mesh.oprev(e), e);
                self.mesh.splice(self.mesh.oprev(e_prev), e);
            }
            let n = self.regions[reg_prev as usize].winding_number - self.mesh.winding(e);
            let inside = self.rule.is_inside(n);
            let r = self.reg(reg);
            r.winding_number = n;
            r.inside = inside;
            self.reg(reg_prev).dirty = true;
            if !first_time && self.check_for_right_splice(reg_prev) {
                self.add_winding(e, e_prev);
                self.delete_region(reg_prev);
                self.mesh.delete(e_prev);
            }
            first_time = false;
            reg_prev = reg;
            e_prev = e;
        }
        self.reg(reg_prev).dirty = true;
        if clean_up {
            self.walk_dirty_regions(reg_prev);
        }
    }

    fn call_combine(&mut self, isect: Id, data: [usize; 4], weights: [f32; 4], needed: bool) {
        let coords = self.mesh.vert(isect).coords;
        let mut out = self.cb.combine(coords, data, weights, self.polygon);
        if out == 0 {
            if !needed {
                out = data[0];
            } else if !self.fatal {
                self.cb.error(GLU_TESS_NEED_COMBINE_CALLBACK, self.polygon);
                self.fatal = true;
            }
        }
        self.mesh.vert_mut(isect).data = out;
    }

    fn splice_merge_vertices(&mut self, e1: Id, e2: Id) {
        let data = [self.mesh.vert(self.mesh.org(e1)).data, self.mesh.vert(self.mesh.org(e2)).data, 0, 0];
        self.call_combine(self.mesh.org(e1), data, [0.5, 0.5, 0.0, 0.0], false);
        self.mesh.splice(e1, e2);
    }

    /// Weights of `org` and `dst` for a point on their edge, by L1
    /// distance (stored as floats, summed in doubles, as libGLU).
    fn vertex_weights(&mut self, isect: Id, org: Id, dst: Id) -> [f32; 2] {
        let l1 = |a: St, b: St| (a.s - b.s).abs() + (a.t - b.t).abs();
        let (i, o, d) = (self.st(isect), self.st(org), self.st(dst));
        let (t1, t2) = (l1(o, i), l1(d, i));
        let w = [(0.5 * t2 / (t1 + t2)) as f32, (0.5 * t1 / (t1 + t2)) as f32];
        let (oc, dc) = (self.mesh.vert(org).coords, self.mesh.vert(dst).coords);
        let c = &mut self.mesh.vert_mut(isect).coords;
        for k in 0..3 {
            c[k] += w[0] as f64 * oc[k] + w[1] as f64 * dc[k];
        }
        w
    }

    fn get_intersect_data(&mut self, isect: Id, org_up: Id, dst_up: Id, org_lo: Id, dst_lo: Id) {
        let d = |v: Id| self.mesh.vert(v).data;
        let data = [d(org_up), d(dst_up), d(org_lo), d(dst_lo)];
        self.mesh.vert_mut(isect).coords = [0.0; 3];
        let [a, b] = self.vertex_weights(isect, org_up, dst_up);
        let [c, e] = self.vertex_weights(isect, org_lo, dst_lo);
        self.call_combine(isect, data, [a, b, c, e], true);
    }

    /// `CheckForRightSplice`: the origins of `reg_up`'s upper and lower
    /// edges, checked for one lying on the other's edge.
    fn check_for_right_splice(&mut self, reg_up: Id) -> bool {
        let reg_lo = self.below(reg_up);
        let (e_up, e_lo) = (self.e_up(reg_up), self.e_up(reg_lo));
        let m = &*self.mesh;
        let (org_up, org_lo, dst_up, dst_lo) = (m.org(e_up), m.org(e_lo), m.dst(e_up), m.dst(e_lo));
        if vert_leq(self.st(org_up), self.st(org_lo)) {
            if edge_sign(self.st(dst_lo), self.st(org_up), self.st(org_lo)) > 0.0 {
                return false;
            }
            if !vert_eq(self.st(org_up), self.st(org_lo)) {
                self.mesh.split_edge(sym(e_lo));
                self.mesh.splice(e_up, self.mesh.oprev(e_lo));
                self.reg(reg_up).dirty = true;
                self.reg(reg_lo).dirty = true;
            } else if org_up != org_lo {
                let handle = self.mesh.vert(org_up).queue_handle;
                self.delete_queued(handle);
                self.splice_merge_vertices(self.mesh.oprev(e_lo), e_up);
            }
        } else {
            if edge_sign(self.st(dst_up), self.st(org_lo), self.st(org_up)) < 0.0 {
                return false;
            }
            let above = self.above(reg_up);
            self.set_dirty(above);
            self.reg(reg_up).dirty = true;
            self.mesh.split_edge(sym(e_up));
            self.mesh.splice(self.mesh.oprev(e_lo), e_up);
        }
        true
    }

    /// `CheckForLeftSplice`: the same for the destinations.
    fn check_for_left_splice(&mut self, reg_up: Id) -> bool {
        let reg_lo = self.below(reg_up);
        let (e_up, e_lo) = (self.e_up(reg_up), self.e_up(reg_lo));
        let m = &*self.mesh;
        let (org_up, org_lo, dst_up, dst_lo) = (m.org(e_up), m.org(e_lo), m.dst(e_up), m.dst(e_lo));
        let inside = self.regions[reg_up as usize].inside;
        if vert_leq(self.st(dst_up), self.st(dst_lo)) {
            if edge_sign(self.st(dst_up), self.st(dst_lo), self.st(org_up)) < 0.0 {
                return false;
            }
            let above = self.above(reg_up);
            self.set_dirty(above);
            self.reg(reg_up).dirty = true;
            let e = self.mesh.split_edge(e_up);
            self.mesh.splice(sym(e_lo), e);
            let f = self.mesh.lface(e);
            self.mesh.face_mut(f).inside = inside;
        } else {
            if edge_sign(self.st(dst_lo), self.st(dst_up), self.st(org_lo)) > 0.0 {
                return false;
            }
            self.reg(reg_up).dirty = true;
            self.reg(reg_lo).dirty = true;
            let e = self.mesh.split_edge(e_lo);
            self.mesh.splice(self.mesh.lnext(e_up), sym(e_lo));
            let f = self.mesh.rface(e);
            self.mesh.face_mut(f).inside = inside;
        }
        true
    }

    fn leq_vertices(mesh: &Mesh) -> impl Fn(Id, Id) -> bool + '_ {
        |a, b| vert_leq(mesh.st(a), mesh.st(b))
    }

    fn pop_event(&mut self) -> Option<Id> {
        self.queue.extract_min(&Self::leq_vertices(self.mesh))
    }

    fn next_event(&self) -> Option<Id> {
        self.queue.minimum(&Self::leq_vertices(self.mesh))
    }

    fn delete_queued(&mut self, handle: i64) {
        self.queue.delete(handle, &Self::leq_vertices(self.mesh));
    }

    /// `CheckForIntersect`: whether `reg_up`'s upper and lower edges cross;
    /// a crossing becomes a vertex of both, queued as an event. True when
    /// the regions were rebuilt (the caller's walk is over).
    fn check_for_intersect(&mut self, mut reg_up: Id) -> bool {
        let mut reg_lo = self.below(reg_up);
        let (e_up, mut e_lo) = (self.e_up(reg_up), self.e_up(reg_lo));
        let m = &*self.mesh;
        let (org_up, org_lo, dst_up, dst_lo) = (m.org(e_up), m.org(e_lo), m.dst(e_up), m.dst(e_lo));
        let event = self.event;
        if org_up == org_lo {
            return false;
        }
        // libGLU's MIN and MAX: `x <= y ? x : y` and `x >= y ? x : y`.
        let t_min_up = if self.st(org_up).t <= self.st(dst_up).t { self.st(org_up).t } else { self.st(dst_up).t };
        let t_max_lo = if self.st(org_lo).t >= self.st(dst_lo).t { self.st(org_lo).t } else { self.st(dst_lo).t };
        if t_min_up > t_max_lo {
            return false;
        }
        if vert_leq(self.st(org_up), self.st(org_lo)) {
            if edge_sign(self.st(dst_lo), self.st(org_up), self.st(org_lo)) > 0.0 {
                return false;
            }
        } else if edge_sign(self.st(dst_up), self.st(org_lo), self.st(org_up)) < 0.0 {
            return false;
        }
        let mut isect = edge_intersect(self.st(dst_up), self.st(org_up), self.st(dst_lo), self.st(org_lo));
        // Rounding may put it left of the sweep line or right of the
        // rightmost origin: clamp it.
        if vert_leq(isect, self.st(event)) {
            isect = self.st(event);
        }
        let org_min = if vert_leq(self.st(org_up), self.st(org_lo)) { org_up } else { org_lo };
        if vert_leq(self.st(org_min), isect) {
            isect = self.st(org_min);
        }
        if vert_eq(isect, self.st(org_up)) || vert_eq(isect, self.st(org_lo)) {
            self.check_for_right_splice(reg_up);
            return false;
        }
        if (!vert_eq(self.st(dst_up), self.st(event)) && edge_sign(self.st(dst_up), self.st(event), isect) >= 0.0)
            || (!vert_eq(self.st(dst_lo), self.st(event)) && edge_sign(self.st(dst_lo), self.st(event), isect) <= 0.0)
        {
            // The crossing is (nearly) at the event: splice the edges at it.
            if dst_lo == event {
                self.mesh.split_edge(sym(e_up));
                self.mesh.splice(sym(e_lo), e_up);
                reg_up = self.top_left_region(reg_up);
                let e_up = self.e_up(self.below(reg_up));
                self.finish_left_regions(self.below(reg_up), reg_lo);
                self.add_right_edges(reg_up, self.mesh.oprev(e_up), e_up, e_up, true);
                return true;
            }
            if dst_up == event {
                self.mesh.split_edge(sym(e_lo));
                self.mesh.splice(self.mesh.lnext(e_up), self.mesh.oprev(e_lo));
                reg_lo = reg_up;
                reg_up = self.top_right_region(reg_up);
                let e = self.mesh.rprev(self.e_up(self.below(reg_up)));
                self.reg(reg_lo).e_up = self.mesh.oprev(e_lo);
                e_lo = self.finish_left_regions(reg_lo, NIL);
                self.add_right_edges(reg_up, self.mesh.onext(e_lo), self.mesh.rprev(e_up), e, true);
                return true;
            }
            let ev = self.st(event);
            if edge_sign(self.st(dst_up), ev, isect) >= 0.0 {
                let above = self.above(reg_up);
                self.set_dirty(above);
                self.reg(reg_up).dirty = true;
                self.mesh.split_edge(sym(e_up));
                let v = self.mesh.org(e_up);
                (self.mesh.vert_mut(v).s, self.mesh.vert_mut(v).t) = (ev.s, ev.t);
            }
            if edge_sign(self.st(dst_lo), ev, isect) <= 0.0 {
                self.reg(reg_up).dirty = true;
                self.reg(reg_lo).dirty = true;
                self.mesh.split_edge(sym(e_lo));
                let v = self.mesh.org(e_lo);
                (self.mesh.vert_mut(v).s, self.mesh.vert_mut(v).t) = (ev.s, ev.t);
            }
            return false;
        }
        // A proper crossing: a new vertex on both edges, an event to come.
        self.mesh.split_edge(sym(e_up));
        self.mesh.split_edge(sym(e_lo));
        self.mesh.splice(self.mesh.oprev(e_lo), e_up);
        let v = self.mesh.org(e_up);
        (self.mesh.vert_mut(v).s, self.mesh.vert_mut(v).t) = (isect.s, isect.t);
        let handle = self.queue.insert(v, &Self::leq_vertices(self.mesh));
        self.mesh.vert_mut(v).queue_handle = handle;
        self.get_intersect_data(v, org_up, dst_up, org_lo, dst_lo);
        let above = self.above(reg_up);
        self.set_dirty(above);
        self.reg(reg_up).dirty = true;
        self.reg(reg_lo).dirty = true;
        false
    }

    /// `WalkDirtyRegions`: checks every dirty region for splices and
    /// intersections until none is dirty.
    fn walk_dirty_regions(&mut self, mut reg_up: Id) {
        let mut reg_lo = self.below(reg_up);
        loop {
            while self.is_dirty(reg_lo) {
                reg_up = reg_lo;
                reg_lo = self.below(reg_lo);
            }
            if !self.is_dirty(reg_up) {
                reg_lo = reg_up;
                reg_up = self.above(reg_up);
                if reg_up == NIL || !self.is_dirty(reg_up) {
                    return;
                }
            }
            self.reg(reg_up).dirty = false;
            let (mut e_up, mut e_lo) = (self.e_up(reg_up), self.e_up(reg_lo));
            if self.mesh.dst(e_up) != self.mesh.dst(e_lo) && self.check_for_left_splice(reg_up) {
                // A temporary edge that the splice made redundant goes.
                if self.fixes(reg_lo) {
                    self.delete_region(reg_lo);
                    self.mesh.delete(e_lo);
                    reg_lo = self.below(reg_up);
                    e_lo = self.e_up(reg_lo);
                } else if self.fixes(reg_up) {
                    self.delete_region(reg_up);
                    self.mesh.delete(e_up);
                    reg_up = self.above(reg_lo);
                    e_up = self.e_up(reg_up);
                }
            }
            let m = &*self.mesh;
            if m.org(e_up) != m.org(e_lo) {
                if m.dst(e_up) != m.dst(e_lo)
                    && !self.fixes(reg_up)
                    && !self.fixes(reg_lo)
                    && (m.dst(e_up) == self.event || m.dst(e_lo) == self.event)
                {
                    if self.check_for_intersect(reg_up) {
                        return;
                    }
                } else {
                    self.check_for_right_splice(reg_up);
                }
            }
            let m = &*self.mesh;
            if m.org(e_up) == m.org(e_lo) && m.dst(e_up) == m.dst(e_lo) {
                // Two edges over the same segment: one, with both windings.
                self.add_winding(e_lo, e_up);
                self.delete_region(reg_up);
                self.mesh.delete(e_up);
                reg_up = self.above(reg_lo);
            }
        }
    }

    /// `ConnectRightVertex`: the event has no edges going right; connect
    /// it to the region's rightmost left vertex with a temporary edge.
    fn connect_right_vertex(&mut self, mut reg_up: Id, mut e_bottom_left: Id) {
        let mut e_top_left = self.mesh.onext(e_bottom_left);
        let reg_lo = self.below(reg_up);
        let (e_up, e_lo) = (self.e_up(reg_up), self.e_up(reg_lo));
        let mut degenerate = false;
        if self.mesh.dst(e_up) != self.mesh.dst(e_lo) {
            self.check_for_intersect(reg_up);
        }
        let event = self.st(self.event);
        if vert_eq(self.st(self.mesh.org(e_up)), event) {
            self.mesh.splice(self.mesh.oprev(e_top_left), e_up);
            reg_up = self.top_left_region(reg_up);
            e_top_left = self.e_up(self.below(reg_up));
            self.finish_left_regions(self.below(reg_up), reg_lo);
            degenerate = true;
        }
        if vert_eq(self.st(self.mesh.org(e_lo)), event) {
            self.mesh.splice(e_bottom_left, self.mesh.oprev(e_lo));
            e_bottom_left = self.finish_left_regions(reg_lo, NIL);
            degenerate = true;
        }
        if degenerate {
            self.add_right_edges(reg_up, self.mesh.onext(e_bottom_left), e_top_left, e_top_left, true);
            return;
        }
        let target = if vert_leq(self.st(self.mesh.org(e_lo)), self.st(self.mesh.org(e_up))) {
            self.mesh.oprev(e_lo)
        } else {
            e_up
        };
        let e_new = self.mesh.connect(self.mesh.lprev(e_bottom_left), target);
        let next = self.mesh.onext(e_new);
        self.add_right_edges(reg_up, e_new, next, next, false);
        let r = self.mesh.e[sym(e_new) as usize].region;
        self.reg(r).fix_upper_edge = true;
        self.walk_dirty_regions(reg_up);
    }

    /// `ConnectLeftDegenerate`: the event lies on the edge above it.
    fn connect_left_degenerate(&mut self, mut reg_up: Id, v_event: Id) {
        let e = self.e_up(reg_up);
        let an_edge = self.mesh.vert(v_event).an_edge;
        if vert_eq(self.st(self.mesh.org(e)), self.st(v_event)) {
            // Only with a tolerance (libGLU's is always zero).
            self.splice_merge_vertices(e, an_edge);
            return;
        }
        if !vert_eq(self.st(self.mesh.dst(e)), self.st(v_event)) {
            // Splice the event into the edge's middle.
            self.mesh.split_edge(sym(e));
            if self.fixes(reg_up) {
                self.mesh.delete(self.mesh.onext(e));
                self.reg(reg_up).fix_upper_edge = false;
            }
            self.mesh.splice(an_edge, e);
            self.sweep_event(v_event);
            return;
        }
        reg_up = self.top_right_region(reg_up);
        let reg = self.below(reg_up);
        let mut e_top_right = sym(self.e_up(reg));
        let mut e_top_left = self.mesh.onext(e_top_right);
        let e_last = e_top_left;
        if self.fixes(reg) {
            self.delete_region(reg);
            self.mesh.delete(e_top_right);
            e_top_right = self.mesh.oprev(e_top_left);
        }
        self.mesh.splice(an_edge, e_top_right);
        if !vert_leq(self.st(self.mesh.dst(e_top_left)), self.st(self.mesh.org(e_top_left))) {
            e_top_left = NIL;
        }
        self.add_right_edges(reg_up, self.mesh.onext(e_top_right), e_last, e_top_left, true);
    }

    /// `ConnectLeftVertex`: the event has no edges going left.
    fn connect_left_vertex(&mut self, v_event: Id) {
        let an_edge = self.mesh.vert(v_event).an_edge;
        let reg_up = self.search(sym(an_edge));
        let reg_lo = self.below(reg_up);
        let (e_up, e_lo) = (self.e_up(reg_up), self.e_up(reg_lo));
        let m = &*self.mesh;
        if edge_sign(self.st(m.dst(e_up)), self.st(v_event), self.st(m.org(e_up))) == 0.0 {
            self.connect_left_degenerate(reg_up, v_event);
            return;
        }
        let reg = if vert_leq(self.st(m.dst(e_lo)), self.st(m.dst(e_up))) { reg_up } else { reg_lo };
        if self.regions[reg_up as usize].inside || self.fixes(reg) {
            let e_new = if reg == reg_up {
                self.mesh.connect(sym(an_edge), self.mesh.lnext(e_up))
            } else {
                sym(self.mesh.connect(self.mesh.dnext(e_lo), an_edge))
            };
            if self.fixes(reg) {
                self.fix_upper_edge(reg, e_new);
            } else {
                let r = self.add_region_below(reg_up, e_new);
                self.compute_winding(r);
            }
            self.sweep_event(v_event);
        } else {
            // Outside: the event's edges start new regions.
            self.add_right_edges(reg_up, an_edge, an_edge, NIL, true);
        }
    }

    /// `SweepEvent`: the sweep line reaches `v_event`.
    fn sweep_event(&mut self, v_event: Id) {
        self.event = v_event;
        let first = self.mesh.vert(v_event).an_edge;
        let mut e = first;
        while self.mesh.e[e as usize].region == NIL {
            e = self.mesh.onext(e);
            if e == first {
                self.connect_left_vertex(v_event);
                return;
            }
        }
        let reg_up = self.top_left_region(self.mesh.e[e as usize].region);
        let reg = self.below(reg_up);
        let e_top_left = self.e_up(reg);
        let e_bottom_left = self.finish_left_regions(reg, NIL);
        if self.mesh.onext(e_bottom_left) == e_top_left {
            self.connect_right_vertex(reg_up, e_bottom_left);
        } else {
            self.add_right_edges(reg_up, self.mesh.onext(e_bottom_left), e_top_left, e_top_left, true);
        }
    }

    fn add_sentinel(&mut self, t: f64) {
        let e = self.mesh.add_edge();
        let (o, d) = (self.mesh.org(e), self.mesh.dst(e));
        (self.mesh.vert_mut(o).s, self.mesh.vert_mut(o).t) = (SENTINEL_COORD, t);
        (self.mesh.vert_mut(d).s, self.mesh.vert_mut(d).t) = (-SENTINEL_COORD, t);
        self.event = d;
        // Its edge does not name it, as in libGLU.
        self.insert_region(e, true, 0);
    }

    /// Zero-length edges merged away, and loops of one or two edges removed.
    fn remove_degenerate_edges(&mut self) {
        let mut e = self.mesh.e[HEAD as usize].next;
        while e != HEAD {
            let mut e_next = self.mesh.e[e as usize].next;
            let mut e_lnext = self.mesh.lnext(e);
            let m = &*self.mesh;
            if vert_eq(self.st(m.org(e)), self.st(m.dst(e))) && m.lnext(m.lnext(e)) != e {
                self.splice_merge_vertices(e_lnext, e);
                self.mesh.delete(e);
                e = e_lnext;
                e_lnext = self.mesh.lnext(e);
            }
            if self.mesh.lnext(e_lnext) == e {
                if e_lnext != e {
                    if e_lnext == e_next || e_lnext == sym(e_next) {
                        e_next = self.mesh.e[e_next as usize].next;
                    }
                    self.mesh.delete(e_lnext);
                }
                if e == e_next || e == sym(e_next) {
                    e_next = self.mesh.e[e_next as usize].next;
                }
                self.mesh.delete(e);
            }
            e = e_next;
        }
    }

    /// Faces of two edges, left by the sweep, removed.
    fn remove_degenerate_faces(&mut self) {
        let mut f = self.mesh.face(HEAD).next;
        while f != HEAD {
            let next = self.mesh.face(f).next;
            let e = self.mesh.face(f).an_edge;
            if self.mesh.lnext(self.mesh.lnext(e)) == e {
                self.add_winding(self.mesh.onext(e), e);
                self.mesh.delete(e);
            }
            f = next;
        }
    }

    /// `__gl_computeInterior`: the sweep over the projected mesh. False when
    /// it gave up (a numerical cycle).
    pub fn compute_interior(&mut self) -> bool {
        self.fatal = false;
        self.remove_degenerate_edges();
        let mut v = self.mesh.vert(HEAD).next;
        let mut vertices = 0usize;
        while v != HEAD {
            let handle = self.queue.insert(v, &Self::leq_vertices(self.mesh));
            self.mesh.vert_mut(v).queue_handle = handle;
            v = self.mesh.vert(v).next;
            vertices += 1;
        }
        self.queue.init(&Self::leq_vertices(self.mesh));
        self.add_sentinel(-SENTINEL_COORD);
        self.add_sentinel(SENTINEL_COORD);
        let budget = EVENT_BUDGET_PER_VERTEX_PAIR.saturating_mul(vertices.saturating_mul(vertices)).max(1024);
        let mut events = 0usize;
        while let Some(v) = self.pop_event() {
            // Coincident vertices are merged into the first.
            while let Some(next) = self.next_event().filter(|&n| vert_eq(self.st(n), self.st(v))) {
                let next = self.pop_event().unwrap_or(next);
                self.splice_merge_vertices(self.mesh.vert(v).an_edge, self.mesh.vert(next).an_edge);
            }
            self.sweep_event(v);
            events += 1;
            if events > budget {
                return false;
            }
        }
        while let Some(r) = Some(self.dict[self.dict[0].next as usize].region).filter(|&r| r != NIL) {
            debug_assert!(self.regions[r as usize].sentinel || self.fixes(r));
            self.delete_region(r);
        }
        self.remove_degenerate_faces();
        true
    }
}
