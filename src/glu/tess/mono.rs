//! After the sweep: monotone faces cut into triangles, or only the
//! boundary kept (libGLU's `tessmono.c`).

use super::geom::{edge_sign, vert_leq};
use super::mesh::{HEAD, Id, Mesh, sym};

fn goes_left(m: &Mesh, e: Id) -> bool {
    vert_leq(m.st(m.dst(e)), m.st(m.org(e)))
}

fn goes_right(m: &Mesh, e: Id) -> bool {
    vert_leq(m.st(m.org(e)), m.st(m.dst(e)))
}

/// `__gl_meshTessellateMonoRegion`: a monotone face cut into triangles
/// by edges from its upper and lower chains, leftmost first.
fn tessellate_mono_region(m: &mut Mesh, face: Id) {
    let mut up = m.face(face).an_edge;
    while vert_leq(m.st(m.dst(up)), m.st(m.org(up))) {
        up = m.lprev(up);
    }
    while vert_leq(m.st(m.org(up)), m.st(m.dst(up))) {
        up = m.lnext(up);
    }
    let mut lo = m.lprev(up);
    while m.lnext(up) != lo {
        if vert_leq(m.st(m.dst(up)), m.st(m.org(lo))) {
            // up's destination is left of lo's origin: triangles on lo's side.
            while m.lnext(lo) != up
                && (goes_left(m, m.lnext(lo))
                    || edge_sign(m.st(m.org(lo)), m.st(m.dst(lo)), m.st(m.dst(m.lnext(lo)))) <= 0.0)
            {
                lo = sym(m.connect(m.lnext(lo), lo));
            }
            lo = m.lprev(lo);
        } else {
            while m.lnext(lo) != up
                && (goes_right(m, m.lprev(up))
                    || edge_sign(m.st(m.dst(up)), m.st(m.org(up)), m.st(m.org(m.lprev(up)))) >= 0.0)
            {
                up = sym(m.connect(up, m.lprev(up)));
            }
            up = m.lnext(up);
        }
    }
    // What is left is a fan from the rightmost vertex.
    while m.lnext(m.lnext(lo)) != up {
        lo = sym(m.connect(m.lnext(lo), lo));
    }
}

/// Every inside face triangulated.
pub fn tessellate_interior(m: &mut Mesh) {
    let mut f = m.face(HEAD).next;
    while f != HEAD {
        let next = m.face(f).next;
        if m.face(f).inside {
            tessellate_mono_region(m, f);
        }
        f = next;
    }
}

/// `__gl_meshSetWindingNumber(mesh, 1, TRUE)`: edges between an inside and
/// an outside face wind ±1; every other edge is deleted.
pub fn keep_only_boundary(m: &mut Mesh) {
    let mut e = m.e[HEAD as usize].next;
    while e != HEAD {
        let next = m.e[e as usize].next;
        let (left, right) = (m.face(m.lface(e)).inside, m.face(m.rface(e)).inside);
        if left != right {
            m.edge_mut(e).winding = if left { 1 } else { -1 };
        } else {
            m.delete(e);
        }
        e = next;
    }
}
