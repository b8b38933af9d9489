//! Triangle setup as llvmpipe does it (`lp_setup_tri.c`, `lp_state_setup.c`):
//! positions snapped to 1/256 pixel after moving the pixel centre to the
//! origin, 64-bit edge functions with Mesa's bottom-left fill rule in y-down
//! space, and attribute planes fitted in `f32` from the unsnapped vertices with
//! v0 as the origin.

use crate::simd::mathfn::fmuladd;
use crate::simd::unrolled::map;

/// Subpixel bits (llvmpipe `FIXED_ORDER`).
pub const FIXED_ORDER: i32 = 8;
/// One pixel in fixed point.
pub const FIXED_ONE: f32 = (1 << FIXED_ORDER) as f32;

/// A vertex in window space, y down, ready for setup.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ScreenVertex {
    /// x in pixels.
    pub x: f32,
    /// y in pixels, from the top.
    pub y: f32,
    /// Depth in [0, 1] (before clamping).
    pub z: f32,
    /// 1 / w_clip.
    pub oow: f32,
    /// Primary colour.
    pub color: [f32; 4],
    /// Secondary colour.
    pub spec: [f32; 4],
    /// Back-face primary colour (two-sided lighting).
    pub back: [f32; 4],
    /// Back-face secondary colour.
    pub back_spec: [f32; 4],
    /// Point size, when the vertex stage computes one per vertex
    /// (`GL_POINT_DISTANCE_ATTENUATION`); else unused.
    pub size: f32,
}

/// A vertex's texture and fog coordinates: made, beside its
/// [`ScreenVertex`], only for draws that texture or fog, so that other draws
/// carry none of it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Varyings {
    /// Texture coordinates (s, t, r, q) by unit, for the units a draw samples.
    pub tex: [[f32; 4]; crate::texture::MAX_TEXTURE_UNITS],
    /// The fog coordinate (|z| in eye space), when fog is on.
    pub fog: f32,
}

/// Snap a window coordinate: `round_half_even((v - 0.5) * 256)` (cvtps2dq).
#[inline(always)]
pub fn snap(v: f32) -> i32 {
    let f = (v - 0.5) * FIXED_ONE;
    if f.is_nan() || f.abs() >= 2_147_483_648.0 {
        return i32::MIN; // cvtps2dq's "integer indefinite"
    }
    // Round half to even without a call to libm's `rintf` (which is what
    // `round_ties_even` becomes without SSE4.1): adding and removing 1.5·2⁵²
    // in f64 leaves the nearest integer, ties to even, for any |f| < 2⁵¹.
    const ROUND: f64 = 6_755_399_441_055_744.0;
    ((f as f64 + ROUND) - ROUND) as i32
}

/// One edge of a triangle: inside where `c - dcdx·X + dcdy·Y > 0`, X and Y in fixed point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Edge {
    /// Constant term, fill-rule bias included.
    pub c: i64,
    /// dc/dx (unscaled: multiply by the fixed-point X).
    pub dcdx: i64,
    /// dc/dy.
    pub dcdy: i64,
}

impl Edge {
    /// Edge from fixed-point vertex i to vertex j, with the bottom-left rule.
    pub fn new(xi: i32, yi: i32, xj: i32, yj: i32) -> Edge {
        let dcdx = (yi - yj) as i64;
        let dcdy = (xi - xj) as i64;
        let mut c = dcdx * xi as i64 - dcdy * yi as i64;
        if dcdx < 0 || (dcdx == 0 && dcdy < 0) {
            c += 1;
        }
        Edge { c, dcdx, dcdy }
    }
    /// Edge value at pixel (px, py) (y-down pixel indices).
    #[inline]
    pub fn at(&self, px: i64, py: i64) -> i64 {
        self.c - self.dcdx * (px << FIXED_ORDER) + self.dcdy * (py << FIXED_ORDER)
    }
    /// The pixels `x0 + k`, `k` in `lo..=hi`, of row `py` inside this edge
    /// (`at > 0`), solved exactly in integers instead of testing each pixel:
    /// `at(x0 + k) = at(x0) − S·k` with `S = dcdx·2⁸`. Empty when `lo > hi`.
    #[inline]
    pub fn inside_span(&self, x0: i64, py: i64, lo: i64, hi: i64) -> (i64, i64) {
        let e0 = self.at(x0, py);
        let s = self.dcdx << FIXED_ORDER;
        if s > 0 {
            // e0 − s·k > 0  ⟺  k ≤ ⌊(e0 − 1) / s⌋
            (lo, hi.min((e0 - 1).div_euclid(s)))
        } else if s < 0 {
            // e0 + t·k > 0 (t = −s)  ⟺  k ≥ ⌊−e0 / t⌋ + 1
            (lo.max((-e0).div_euclid(-s) + 1), hi)
        } else if e0 > 0 {
            (lo, hi)
        } else {
            (lo, lo - 1)
        }
    }

    /// This edge's bound on rows `py, py + 1, …` of a box starting at `x0`:
    /// [`Edge::inside_span`] for each row in turn, without its division.
    #[inline]
    pub fn rows(&self, x0: i64, py: i64) -> EdgeRows {
        let e0 = self.at(x0, py);
        let (s, d) = (self.dcdx << FIXED_ORDER, self.dcdy << FIXED_ORDER);
        // The bound is ⌊n / t⌋ for a numerator n that grows by `delta` a row
        // (y is down, so the next row's edge value is e0 + d).
        let (side, n, delta, t) = match s.signum() {
            1 => (Side::Right, e0 - 1, d, s),
            -1 => (Side::Left, -e0, -d, -s),
            // A horizontal edge: the row is inside or not; `q` holds e0.
            _ => return EdgeRows { side: Side::Whole, q: e0, r: 0, t: i64::MAX, dq: d, dr: 0 },
        };
        EdgeRows { side, q: n.div_euclid(t), r: n.rem_euclid(t), t, dq: delta.div_euclid(t), dr: delta.rem_euclid(t) }
    }
}

/// Which end of a row an edge bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Side {
    /// The last pixel inside (`dcdx > 0`).
    Right,
    /// The first pixel inside (`dcdx < 0`).
    Left,
    /// All of the row or none (`dcdx = 0`).
    Whole,
}

/// One edge's bound on the pixels of successive rows (from [`Edge::rows`]),
/// stepped as an exact quotient and remainder: a division per row per edge
/// had been 40% of the set-up of the lecture sphere's triangles, thirteen
/// rows each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EdgeRows {
    side: Side,
    /// ⌊n / t⌋ for this row (for `Whole`, the edge value itself).
    q: i64,
    /// n − q·t, in `0..t`.
    r: i64,
    /// The divisor, > 0 (`i64::MAX` for `Whole`, so `r` never carries).
    t: i64,
    /// ⌊delta / t⌋ and its remainder: a row's step.
    dq: i64,
    dr: i64,
}

impl EdgeRows {
    /// `lo..=hi` narrowed to this row's pixels inside the edge (empty when
    /// `lo > hi`), as [`Edge::inside_span`] gives it.
    #[inline(always)]
    pub fn clip(&self, lo: i64, hi: i64) -> (i64, i64) {
        match self.side {
            Side::Right => (lo, hi.min(self.q)),
            Side::Left => (lo.max(self.q + 1), hi),
            Side::Whole if self.q > 0 => (lo, hi),
            Side::Whole => (lo, lo - 1),
        }
    }

    /// Move to the next row down.
    #[inline(always)]
    pub fn next_row(&mut self) {
        // The carry as a select, not a branch: its pattern is the edge's
        // slope, which a branch predictor cannot learn.
        let r = self.r + self.dr;
        let carry = r >= self.t;
        self.r = if carry { r - self.t } else { r };
        self.q += self.dq + carry as i64;
    }

    /// The run `lo..=hi` of this row inside all of `edges`, then each moved
    /// to the next row.
    #[inline(always)]
    pub fn run_and_step<const N: usize>(edges: &mut [EdgeRows; N], lo: i64, hi: i64) -> (i64, i64) {
        let mut run = (lo, hi);
        for e in edges.iter_mut() {
            run = e.clip(run.0, run.1);
            e.next_row();
        }
        run
    }
}

/// A quad's four edges over the rows of its box, with what is the same on
/// every row worked out once: an edge whose bound does not move from row to
/// row (a line's ends, vertical for a line wider than tall) narrows the
/// columns, and a horizontal one (its ends when taller than wide) the rows,
/// so a row steps only the edges that slant — two of a line's four, which
/// was half of a wire-frame line's set-up when every row stepped all four.
/// The runs are [`EdgeRows::run_and_step`]'s over all four.
pub struct QuadRows {
    /// The slanting edges, the first `slanting` of them.
    edges: [EdgeRows; 4],
    slanting: usize,
    /// The columns the other edges leave.
    lo: i64,
    hi: i64,
    /// The first and last rows inside the horizontal edges; empty when
    /// `first > last`.
    first: i64,
    last: i64,
}

impl QuadRows {
    /// The edges' bounds on row `top`, `edges`, over the columns `lo..=hi`
    /// and rows `top..=bottom` of the box. (Inlined: called, it copied the
    /// edges three times.)
    #[inline(always)]
    pub fn new(edges: [EdgeRows; 4], lo: i64, hi: i64, top: i64, bottom: i64) -> QuadRows {
        let mut walk = QuadRows { edges, slanting: 0, lo, hi, first: 0, last: bottom - top };
        for e in edges {
            if e.side == Side::Whole {
                // Inside on row k where q + k·dq > 0.
                let (q, dq) = (e.q, e.dq);
                if dq > 0 {
                    walk.first = walk.first.max((-q).div_euclid(dq) + 1);
                } else if dq < 0 && q > 0 {
                    walk.last = walk.last.min((q - 1).div_euclid(-dq));
                } else if q <= 0 {
                    walk.last = -1;
                }
            } else if e.dq == 0 && e.dr == 0 {
                (walk.lo, walk.hi) = e.clip(walk.lo, walk.hi);
            } else {
                walk.edges[walk.slanting] = e;
                walk.slanting += 1;
            }
        }
        if walk.lo > walk.hi {
            walk.last = -1;
        }
        // The slanting edges moved to the first row inside.
        for e in &mut walk.edges[..walk.slanting] {
            for _ in 0..walk.first.min(walk.last + 1) {
                e.next_row();
            }
        }
        (walk.first, walk.last) = (top + walk.first, top + walk.last);
        walk
    }

    /// The rows that may hold pixels.
    #[inline(always)]
    pub fn rows(&self) -> std::ops::RangeInclusive<i64> {
        self.first..=self.last
    }

    /// The run `lo..=hi` of the next of [`QuadRows::rows`] (empty when `lo > hi`).
    #[inline(always)]
    pub fn run_and_step(&mut self) -> (i64, i64) {
        let mut run = (self.lo, self.hi);
        for e in &mut self.edges[..self.slanting] {
            run = e.clip(run.0, run.1);
            e.next_row();
        }
        run
    }
}

/// The float setup llvmpipe's JIT does once per triangle.
#[derive(Clone, Copy, Debug)]
pub struct PlaneSetup {
    x0_center: f32,
    y0_center: f32,
    dx01_ooa: f32,
    dy01_ooa: f32,
    dx20_ooa: f32,
    dy20_ooa: f32,
}

/// An attribute plane: value at pixel (X, Y) is `fma(dady, Y, fma(dadx, X, a0))`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Plane {
    /// Value at the framebuffer origin, pixel centre folded in.
    pub a0: f32,
    /// Step per pixel in x.
    pub dadx: f32,
    /// Step per pixel in y.
    pub dady: f32,
}

impl Plane {
    /// Value at pixel (x, y).
    #[inline]
    pub fn at(&self, x: f32, y: f32) -> f32 {
        fmuladd(self.dady, y, fmuladd(self.dadx, x, self.a0))
    }
    /// [`Plane::at`] with the fusing decided by the caller (`FUSED` is
    /// `host_has_fma()`), so an inner loop does not ask each time.
    #[inline(always)]
    pub fn at_with<const FUSED: bool>(&self, x: f32, y: f32) -> f32 {
        if FUSED {
            self.dady.mul_add(y, self.dadx.mul_add(x, self.a0))
        } else {
            self.dady * y + (self.dadx * x + self.a0)
        }
    }
    /// A constant (flat) plane.
    pub fn constant(v: f32) -> Plane {
        Plane { a0: v, dadx: 0.0, dady: 0.0 }
    }
}

/// A primitive's fragment colour: the primary colour's planes and, when the
/// secondary colour is added (separate specular), its planes, fitted to
/// colour·(1/w) and divided at each pixel by the interpolated 1/w; constants
/// when flat. Triangles and lines both colour their fragments through it.
#[derive(Clone, Copy, Debug)]
pub struct ColorPlanes {
    /// Primary colour (RGBA).
    pub color: [Plane; 4],
    /// Secondary colour (RGB used), when it is added.
    pub secondary: Option<[Plane; 4]>,
    /// 1/w.
    pub w: Plane,
    /// Flat shading: the planes are constants and no division happens.
    pub flat: bool,
    /// 1/w is exactly 1 everywhere (every vertex at w = 1, as under an
    /// orthographic projection): the division by 1 is skipped, same bits.
    unit_w: bool,
}

impl ColorPlanes {
    /// Colour planes over the 1/w plane `w`.
    pub fn new(color: [Plane; 4], secondary: Option<[Plane; 4]>, w: Plane, flat: bool) -> Self {
        let unit_w = w.dadx == 0.0 && w.dady == 0.0 && w.a0 == 1.0;
        ColorPlanes { color, secondary, w, flat, unit_w }
    }

    /// One colour at every pixel (flat: no interpolation, no division), as
    /// a point's or a pixel rectangle's, and the secondary one if added.
    pub fn constant(color: [f32; 4], secondary: Option<[f32; 4]>) -> Self {
        let secondary = secondary.map(|s| s.map(Plane::constant));
        ColorPlanes::new(color.map(Plane::constant), secondary, Plane::constant(1.0), true)
    }

    /// 1/w is exactly 1 everywhere (the division is skipped).
    pub fn unit_w(&self) -> bool {
        self.unit_w
    }

    /// The primary colour at pixel (x, y) and the secondary one when it is
    /// added (kept apart for the texture environment, which comes between).
    #[inline(always)]
    pub fn parts<const FUSED: bool>(&self, x: f32, y: f32) -> ([f32; 4], Option<[f32; 4]>) {
        if self.flat {
            return (map(self.color, |p| p.a0), self.secondary.map(|s| map(s, |p| p.a0)));
        }
        let inv_w = if self.unit_w { 1.0 } else { 1.0 / self.w.at_with::<FUSED>(x, y) };
        let c = map(self.color, |p| p.at_with::<FUSED>(x, y) * inv_w);
        (c, self.secondary.map(|s| map(s, |p| p.at_with::<FUSED>(x, y) * inv_w)))
    }

    /// The colour at pixel (x, y); `FUSED` as in [`Plane::at_with`].
    #[inline(always)]
    pub fn at<const FUSED: bool>(&self, x: f32, y: f32) -> [f32; 4] {
        if self.flat {
            let mut c = map(self.color, |p| p.a0);
            if let Some(s) = &self.secondary {
                for k in 0..3 {
                    c[k] += s[k].a0;
                }
            }
            return c;
        }
        // `a · rcp(w)`, rcp(w) = 1/w, as lp_bld_interp.c builds it.
        let inv_w = if self.unit_w { 1.0 } else { 1.0 / self.w.at_with::<FUSED>(x, y) };
        let mut c = map(self.color, |p| p.at_with::<FUSED>(x, y) * inv_w);
        if let Some(s) = &self.secondary {
            for k in 0..3 {
                c[k] += s[k].at_with::<FUSED>(x, y) * inv_w;
            }
        }
        c
    }
}

impl PlaneSetup {
    /// `init_args` of `lp_state_setup.c`.
    pub fn new(v0: &ScreenVertex, v1: &ScreenVertex, v2: &ScreenVertex) -> Self {
        let dx01 = v0.x - v1.x;
        let dy01 = v0.y - v1.y;
        let dx20 = v2.x - v0.x;
        let dy20 = v2.y - v0.y;
        let e = dx01 * dy20;
        let f = dy01 * dx20;
        let ooa = 1.0 / (e - f);
        PlaneSetup {
            x0_center: v0.x - 0.5,
            y0_center: v0.y - 0.5,
            dx01_ooa: dx01 * ooa,
            dy01_ooa: dy01 * ooa,
            dx20_ooa: dx20 * ooa,
            dy20_ooa: dy20 * ooa,
        }
    }
    /// `calc_coef4` for one channel.
    #[inline]
    pub fn plane(&self, a0: f32, a1: f32, a2: f32) -> Plane {
        let da01 = a0 - a1;
        let da20 = a2 - a0;
        let dadx = da01 * self.dy20_ooa - da20 * self.dy01_ooa;
        let dady = da20 * self.dx01_ooa - da01 * self.dx20_ooa;
        let origin = a0 - (dadx * self.x0_center + dady * self.y0_center);
        Plane { a0: origin, dadx, dady }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inside_span_is_the_pixels_that_pass() {
        let edges = [Edge::new(0, 0, 3000, 700), Edge::new(3000, 700, -500, 2600), Edge::new(-500, 2600, 0, 0)];
        for e in edges.iter().chain(&[Edge { c: 5, dcdx: 0, dcdy: 0 }, Edge { c: 0, dcdx: 0, dcdy: 3 }]) {
            for py in -3..15 {
                for x0 in [-7i64, 0, 4] {
                    let (lo, hi) = e.inside_span(x0, py, 0, 20);
                    for k in 0..=20 {
                        assert_eq!((lo..=hi).contains(&k), e.at(x0 + k, py) > 0, "{e:?} row {py} x0 {x0} k {k}");
                    }
                }
            }
        }
    }

    #[test]
    fn stepped_rows_are_each_rows_inside_span() {
        let edges = [
            Edge::new(0, 0, 3000, 700),
            Edge::new(3000, 700, -500, 2600),
            Edge::new(-500, 2600, 0, 0),
            Edge::new(100, -40_000, 90, 60_000),
            Edge { c: 5, dcdx: 0, dcdy: 0 },
            Edge { c: 0, dcdx: 0, dcdy: 3 },
            Edge { c: -700, dcdx: 0, dcdy: 1 },
        ];
        for e in edges {
            for x0 in [-7i64, 0, 4] {
                let mut rows = e.rows(x0, -3);
                for py in -3..40 {
                    assert_eq!(rows.clip(0, 20), e.inside_span(x0, py, 0, 20), "{e:?} row {py} x0 {x0}");
                    rows.next_row();
                }
            }
        }
    }

    #[test]
    fn quad_rows_are_the_runs_of_all_four_edges() {
        // Quads as the line rasterizer makes them (ends on one axis, in 256ths,
        // either way round and either orientation), and some that are not.
        let mut seed = 0x2545_f491_u64;
        let mut next = |n: i32| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 33) as i32 % n
        };
        let mut covered_rows = 0;
        for case in 0..3000 {
            let (sx0, sy0, sx1, sy1) = (next(6000) - 500, next(6000) - 500, next(6000) - 500, next(6000) - 500);
            let h = 128 * (1 + next(3));
            let (x, y) = match case % 3 {
                0 => ([sx0, sx1, sx1, sx0], [sy0 - h, sy1 - h, sy1 + h, sy0 + h]),
                1 => ([sx0 - h, sx1 - h, sx1 + h, sx0 + h], [sy0, sy1, sy1, sy0]),
                _ => ([sx0, sx1, next(6000), next(6000)], [sy0, sy1, next(6000), next(6000)]),
            };
            let edges: [Edge; 4] = std::array::from_fn(|i| Edge::new(x[i], y[i], x[(i + 1) % 4], y[(i + 1) % 4]));
            let (x0, y0, width, rows) = (next(8) as i64, next(8) as i64 - 2, 24 + next(8) as i64, 26 + next(8) as i64);
            let mut all: [EdgeRows; 4] = std::array::from_fn(|i| edges[i].rows(x0, y0));
            let mut walk = QuadRows::new(all, 0, width, 0, rows);
            let mut runs = Vec::new();
            for k in walk.rows() {
                let run = walk.run_and_step();
                if run.0 <= run.1 {
                    runs.push((k, run));
                }
            }
            let mut expected = Vec::new();
            for k in 0..=rows {
                let run = EdgeRows::run_and_step(&mut all, 0, width);
                if run.0 <= run.1 {
                    expected.push((k, run));
                }
            }
            assert_eq!(runs, expected, "quad {x:?} {y:?} from ({x0}, {y0})");
            covered_rows += runs.len();
        }
        // Not an empty comparison: the quads facing the right way (about
        // half) cover rows of the box (8,429 rows when written).
        assert!(covered_rows > 5_000, "{covered_rows} rows covered");
    }

    fn sv(x: f32, y: f32) -> ScreenVertex {
        ScreenVertex { x, y, ..Default::default() }
    }

    #[test]
    fn snapping_rounds_half_to_even_in_256ths() {
        assert_eq!(snap(0.5), 0);
        assert_eq!(snap(1.5), 256);
        assert_eq!(snap(0.5 + 1.5 / 256.0), 2);
        assert_eq!(snap(0.5 + 2.5 / 256.0), 2);
        assert_eq!(snap(0.5 - 1.5 / 256.0), -2);
        assert_eq!(snap(0.5 - 2.5 / 256.0), -2);
        assert_eq!(snap(0.5 + 3.5 / 256.0), 4);
        assert_eq!(snap(8_000_000.0), 2_047_999_872);
        assert_eq!(snap(f32::NAN), i32::MIN);
    }

    #[test]
    fn plane_reproduces_vertex_values_exactly_enough() {
        let (a, b, c) = (sv(10.25, 3.5), sv(40.0, 20.75), sv(5.0, 33.0));
        let s = PlaneSetup::new(&a, &b, &c);
        let p = s.plane(0.2, 0.9, 0.4);
        for (v, want) in [(a, 0.2f64), (b, 0.9), (c, 0.4)] {
            let got = p.at(v.x - 0.5, v.y - 0.5) as f64;
            assert!((got - want).abs() < 1e-5, "{got} vs {want}");
        }
    }

    #[test]
    fn shared_edge_is_owned_by_exactly_one_triangle() {
        // Two triangles sharing the diagonal of a square: every pixel centre
        // strictly inside the square is covered exactly once.
        let p = [(0.5f32, 0.5f32), (8.5, 0.5), (8.5, 8.5), (0.5, 8.5)];
        let f = p.map(|(x, y)| (snap(x), snap(y)));
        let tri_edges = |a: usize, b: usize, c: usize| {
            [
                Edge::new(f[a].0, f[a].1, f[b].0, f[b].1),
                Edge::new(f[b].0, f[b].1, f[c].0, f[c].1),
                Edge::new(f[c].0, f[c].1, f[a].0, f[a].1),
            ]
        };
        // Both wound with positive Mesa area (dx01*dy20 - dx20*dy01 > 0).
        let area = |a: usize, b: usize, c: usize| {
            let (dx01, dy01) = ((f[a].0 - f[b].0) as i64, (f[a].1 - f[b].1) as i64);
            let (dx20, dy20) = ((f[c].0 - f[a].0) as i64, (f[c].1 - f[a].1) as i64);
            dx01 * dy20 - dx20 * dy01
        };
        let t1 = if area(0, 1, 2) > 0 { tri_edges(0, 1, 2) } else { tri_edges(1, 0, 2) };
        let t2 = if area(0, 2, 3) > 0 { tri_edges(0, 2, 3) } else { tri_edges(2, 0, 3) };
        for y in 0..10 {
            for x in 0..10 {
                let inside = |t: &[Edge; 3]| t.iter().all(|e| e.at(x, y) > 0);
                let hits = inside(&t1) as u32 + inside(&t2) as u32;
                let expect = u32::from((0..8).contains(&x) && (1..9).contains(&y));
                assert_eq!(hits, expect, "pixel {x},{y}");
            }
        }
    }
}
