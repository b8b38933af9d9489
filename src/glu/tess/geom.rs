//! The sweep's predicates on projected vertices, as libGLU's `geom.c`
//! computes them (the same operations in the same order, so the same
//! decisions on the same doubles). The sweep line moves in increasing `s`;
//! "transposed" predicates swap the roles of `s` and `t`.

/// A projected position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct St {
    pub s: f64,
    pub t: f64,
}

pub fn vert_eq(u: St, v: St) -> bool {
    u.s == v.s && u.t == v.t
}

/// `u` comes no later than `v` in the sweep (lexicographic in s, t).
pub fn vert_leq(u: St, v: St) -> bool {
    u.s < v.s || (u.s == v.s && u.t <= v.t)
}

/// The signed distance in t from `v` to the edge `u`–`w` (u ≤ v ≤ w),
/// positive when `v` is above it.
pub fn edge_eval(u: St, v: St, w: St) -> f64 {
    let gap_l = v.s - u.s;
    let gap_r = w.s - v.s;
    if gap_l + gap_r > 0.0 {
        if gap_l < gap_r {
            (v.t - u.t) + (u.t - w.t) * (gap_l / (gap_l + gap_r))
        } else {
            (v.t - w.t) + (w.t - u.t) * (gap_r / (gap_l + gap_r))
        }
    } else {
        0.0
    }
}

/// [`edge_eval`]'s sign, without its division.
pub fn edge_sign(u: St, v: St, w: St) -> f64 {
    let gap_l = v.s - u.s;
    let gap_r = w.s - v.s;
    if gap_l + gap_r > 0.0 { (v.t - w.t) * gap_l + (v.t - u.t) * gap_r } else { 0.0 }
}

fn transpose(p: St) -> St {
    St { s: p.t, t: p.s }
}

/// Between `x` and `y` at weights `a`, `b` (the nearer point counts more).
fn interpolate(a: f64, x: f64, b: f64, y: f64) -> f64 {
    let a = if a < 0.0 { 0.0 } else { a };
    let b = if b < 0.0 { 0.0 } else { b };
    if a <= b {
        if b == 0.0 { (x + y) / 2.0 } else { x + (y - x) * (a / (a + b)) }
    } else {
        y + (x - y) * (b / (a + b))
    }
}

/// One coordinate of the intersection of `o1`–`d1` with `o2`–`d2`, in the
/// order given by `leq`, measured with `eval`/`sign`; `pick` reads the coordinate.
fn intersect_along(
    [mut o1, mut d1, mut o2, mut d2]: [St; 4],
    leq: fn(St, St) -> bool,
    eval: fn(St, St, St) -> f64,
    sign: fn(St, St, St) -> f64,
    pick: fn(St) -> f64,
) -> f64 {
    if !leq(o1, d1) {
        std::mem::swap(&mut o1, &mut d1);
    }
    if !leq(o2, d2) {
        std::mem::swap(&mut o2, &mut d2);
    }
    if !leq(o1, o2) {
        std::mem::swap(&mut o1, &mut o2);
        std::mem::swap(&mut d1, &mut d2);
    }
    if !leq(o2, d1) {
        // No overlap in this coordinate: the midpoint of the gap.
        (pick(o2) + pick(d1)) / 2.0
    } else if leq(d1, d2) {
        let (mut z1, mut z2) = (eval(o1, o2, d1), eval(o2, d1, d2));
        if z1 + z2 < 0.0 {
            (z1, z2) = (-z1, -z2);
        }
        interpolate(z1, pick(o2), z2, pick(d1))
    } else {
        let (mut z1, mut z2) = (sign(o1, o2, d1), -sign(o1, d2, d1));
        if z1 + z2 < 0.0 {
            (z1, z2) = (-z1, -z2);
        }
        interpolate(z1, pick(o2), z2, pick(d2))
    }
}

/// `__gl_edgeIntersect`: where `o1`–`d1` crosses `o2`–`d2`, each
/// coordinate found along the axis it is measured on.
pub fn edge_intersect(o1: St, d1: St, o2: St, d2: St) -> St {
    let s = intersect_along([o1, d1, o2, d2], vert_leq, edge_eval, edge_sign, |p| p.s);
    let t = intersect_along([o1, d1, o2, d2].map(transpose), vert_leq, edge_eval, edge_sign, |p| p.s);
    St { s, t }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transposed_order_is_t_first() {
        let (a, b) = (St { s: 1.0, t: 0.0 }, St { s: 0.0, t: 1.0 });
        assert!(vert_leq(transpose(a), transpose(b)) && !vert_leq(transpose(b), transpose(a)));
    }

    #[test]
    fn crossing_diagonals_meet_in_the_middle() {
        let p =
            edge_intersect(St { s: 0.0, t: 0.0 }, St { s: 2.0, t: 2.0 }, St { s: 0.0, t: 2.0 }, St { s: 2.0, t: 0.0 });
        assert_eq!(p, St { s: 1.0, t: 1.0 });
    }
}
