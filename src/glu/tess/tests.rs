//! The tessellator's output checked by what it must be whatever the
//! grouping: triangles that tile the inside exactly once. (That it is
//! libGLU's grouping is checked against libGLU in `tests/glu_tess.rs`.)

use super::*;
use crate::consts::{GL_LINE_LOOP, GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP, GL_TRIANGLES};

#[derive(Default)]
struct Record {
    points: Vec<[f64; 3]>,
    primitive: u32,
    current: Vec<usize>,
    triangles: Vec<[usize; 3]>,
    loops: Vec<Vec<usize>>,
    errors: Vec<u32>,
    combines: usize,
    edge_flags: bool,
}

impl TessCallbacks for Record {
    fn begin(&mut self, primitive: u32, _: usize) {
        self.primitive = primitive;
        self.current.clear();
    }
    fn edge_flag(&mut self, _: bool, _: usize) {}
    fn vertex(&mut self, data: usize, _: usize) {
        self.current.push(data);
    }
    fn end(&mut self, _: usize) {
        let v = std::mem::take(&mut self.current);
        match self.primitive {
            GL_TRIANGLES => self.triangles.extend(v.chunks_exact(3).map(|t| [t[0], t[1], t[2]])),
            GL_TRIANGLE_FAN => self.triangles.extend((1..v.len() - 1).map(|i| [v[0], v[i], v[i + 1]])),
            GL_TRIANGLE_STRIP => self.triangles.extend(
                (0..v.len() - 2)
                    .map(|i| if i % 2 == 0 { [v[i], v[i + 1], v[i + 2]] } else { [v[i + 1], v[i], v[i + 2]] }),
            ),
            GL_LINE_LOOP => self.loops.push(v),
            other => panic!("primitive {other:#x}"),
        }
    }
    fn combine(&mut self, coords: [f64; 3], _: [usize; 4], _: [f32; 4], _: usize) -> usize {
        self.combines += 1;
        self.points.push(coords);
        self.points.len()
    }
    fn error(&mut self, code: u32, _: usize) {
        self.errors.push(code);
    }
    fn flags_boundary(&self) -> bool {
        self.edge_flags
    }
    fn renders(&self) -> bool {
        true
    }
}

impl Record {
    /// Vertex data is 1 + the point's index.
    fn point(&self, data: usize) -> [f64; 3] {
        self.points[data - 1]
    }
    fn signed_area(&self, t: [usize; 3]) -> f64 {
        let [a, b, c] = t.map(|d| self.point(d));
        ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])) / 2.0
    }
    fn total_area(&self) -> f64 {
        self.triangles.iter().map(|&t| self.signed_area(t)).sum()
    }
}

fn tessellate(contours: &[&[[f64; 2]]], rule: WindingRule, rec: &mut Record) {
    let mut tess = Tessellator::new();
    tess.set_property(rec, GLU_TESS_WINDING_RULE, rule.to_gl() as f64);
    tess.begin_polygon(rec, 7);
    for contour in contours {
        tess.begin_contour(rec);
        for p in *contour {
            rec.points.push([p[0], p[1], 0.0]);
            let data = rec.points.len();
            tess.vertex(rec, [p[0], p[1], 0.0], data);
        }
        tess.end_contour(rec);
    }
    tess.end_polygon(rec);
}

#[test]
fn a_convex_contour_is_one_fan() {
    let mut rec = Record::default();
    tessellate(&[&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]], WindingRule::Odd, &mut rec);
    assert_eq!(rec.triangles.len(), 2);
    assert_eq!(rec.total_area(), 1.0);
}

#[test]
fn a_concave_contour_is_tiled_counter_clockwise() {
    // An L, clockwise: the computed normal is the one the contour turns
    // counter-clockwise about, so every triangle turns as the contour does,
    // covering its area once.
    let l = [[0.0, 0.0], [0.0, 2.0], [1.0, 2.0], [1.0, 1.0], [2.0, 1.0], [2.0, 0.0]];
    let mut rec = Record::default();
    tessellate(&[&l], WindingRule::Odd, &mut rec);
    assert_eq!(rec.triangles.len(), 4);
    assert!(rec.triangles.iter().all(|&t| rec.signed_area(t) < 0.0));
    assert_eq!(rec.total_area(), -3.0);
}

#[test]
fn a_hole_is_left_out_by_the_odd_rule() {
    let outer = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
    let inner = [[1.0, 1.0], [3.0, 1.0], [3.0, 3.0], [1.0, 3.0]];
    let mut rec = Record::default();
    tessellate(&[&outer, &inner], WindingRule::Odd, &mut rec);
    assert_eq!(rec.total_area(), 12.0);
    let mut rec = Record::default();
    tessellate(&[&outer, &inner], WindingRule::NonZero, &mut rec);
    assert_eq!(rec.total_area(), 16.0);
    let mut rec = Record::default();
    tessellate(&[&outer, &inner], WindingRule::AbsGeqTwo, &mut rec);
    assert_eq!(rec.total_area(), 4.0);
}

#[test]
fn a_pentagram_crosses_itself_through_the_combine_callback() {
    let star: Vec<[f64; 2]> = (0..5)
        .map(|k| {
            let a = std::f64::consts::FRAC_PI_2 + k as f64 * 4.0 * std::f64::consts::PI / 5.0;
            [a.cos(), a.sin()]
        })
        .collect();
    let mut rec = Record::default();
    tessellate(&[&star], WindingRule::Odd, &mut rec);
    assert_eq!(rec.combines, 5);
    let odd = rec.total_area();
    let mut rec = Record::default();
    tessellate(&[&star], WindingRule::NonZero, &mut rec);
    let nonzero = rec.total_area();
    // The odd rule leaves the centre pentagon out.
    assert!(odd > 0.0 && nonzero > odd, "{odd} {nonzero}");
    assert!(rec.triangles.iter().all(|&t| rec.signed_area(t) > 0.0));
}

#[test]
fn boundary_only_gives_the_outline() {
    let outer = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
    let inner = [[1.0, 1.0], [3.0, 1.0], [3.0, 3.0], [1.0, 3.0]];
    let mut rec = Record::default();
    let mut tess = Tessellator::new();
    tess.set_property(&mut rec, GLU_TESS_BOUNDARY_ONLY, 1.0);
    tess.begin_polygon(&mut rec, 0);
    for c in [&outer, &inner] {
        tess.begin_contour(&mut rec);
        for p in c {
            rec.points.push([p[0], p[1], 0.0]);
            let data = rec.points.len();
            tess.vertex(&mut rec, [p[0], p[1], 0.0], data);
        }
        tess.end_contour(&mut rec);
    }
    tess.end_polygon(&mut rec);
    assert_eq!(rec.loops.len(), 2);
    assert!(rec.loops.iter().all(|l| l.len() == 4));
    assert!(rec.triangles.is_empty());
}

#[test]
fn calls_out_of_order_report_what_is_missing() {
    let mut rec = Record::default();
    let mut tess = Tessellator::new();
    tess.vertex(&mut rec, [0.0; 3], 0);
    tess.end_polygon(&mut rec);
    assert_eq!(
        rec.errors,
        [GLU_TESS_MISSING_BEGIN_POLYGON, GLU_TESS_MISSING_BEGIN_CONTOUR, GLU_TESS_MISSING_END_CONTOUR]
    );
    rec.errors.clear();
    tess.set_property(&mut rec, GLU_TESS_WINDING_RULE, 0.5);
    tess.set_property(&mut rec, GLU_TESS_TOLERANCE, f64::NAN);
    tess.set_property(&mut rec, 1, 0.0);
    assert_eq!(rec.errors, [GLU_INVALID_VALUE, GLU_INVALID_VALUE, GLU_INVALID_ENUM]);
    // libGLU's fall-through: a whole number that is no rule sets boundary-only.
    tess.set_property(&mut rec, GLU_TESS_WINDING_RULE, 5.0);
    assert_eq!(tess.property(&mut rec, GLU_TESS_BOUNDARY_ONLY), 1.0);
    assert_eq!(tess.property(&mut rec, GLU_TESS_WINDING_RULE), GLU_TESS_WINDING_ODD as f64);
}

#[test]
fn bad_coordinates_render_nothing_or_clamped() {
    let mut rec = Record::default();
    tessellate(&[&[[0.0, 0.0], [f64::NAN, 0.0], [1.0, 1.0], [0.0, 1.0]]], WindingRule::Odd, &mut rec);
    assert!(rec.triangles.is_empty());
    assert_eq!(rec.errors, [GLU_TESS_COORD_TOO_LARGE]);
    let mut rec = Record::default();
    let many: Vec<[f64; 2]> = (0..300).map(|k| [(k as f64 * 0.7).sin() * 1e300, f64::INFINITY]).collect();
    tessellate(&[&many, &[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]], WindingRule::NonZero, &mut rec);
    assert!(rec.errors.iter().all(|&e| e == GLU_TESS_COORD_TOO_LARGE || e == GLU_TESS_NEED_COMBINE_CALLBACK));
}

#[test]
fn random_self_crossing_contours_come_out_one_way_round() {
    // Random polygons (self-intersecting): under the non-zero rule, every
    // triangle turns the same way (the tessellator's faces all face the
    // normal), and the sweep terminates.
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for n in [3usize, 5, 8, 13, 40, 150] {
        let contour: Vec<[f64; 2]> = (0..n).map(|_| [rnd() * 10.0, rnd() * 10.0]).collect();
        let mut rec = Record::default();
        tessellate(&[&contour], WindingRule::NonZero, &mut rec);
        assert!(rec.errors.is_empty(), "{n}: {:?}", rec.errors);
        let up = rec.triangles.iter().all(|&t| rec.signed_area(t) >= -1e-9);
        let down = rec.triangles.iter().all(|&t| rec.signed_area(t) <= 1e-9);
        assert!(!rec.triangles.is_empty() && (up || down), "{n}");
    }
}

#[test]
fn stiff_inputs_end_without_panicking() {
    // Vertices on a coarse grid (many coincident and collinear ones),
    // tiny and huge scales, several contours, every rule, with and
    // without edge flags: the sweep must end, and every triangle must
    // name vertices it was given or combined.
    let mut seed = 99u64;
    let mut rnd = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 33) as u32
    };
    let rules =
        [WindingRule::Odd, WindingRule::NonZero, WindingRule::Positive, WindingRule::Negative, WindingRule::AbsGeqTwo];
    for round in 0..400 {
        let scale = [1e-300, 1e-9, 1.0, 1e9, 1e149, 1e160][round % 6];
        let grid = [2, 3, 5, 50][round / 6 % 4];
        let contours: Vec<Vec<[f64; 2]>> = (0..1 + rnd() % 4)
            .map(|_| {
                (0..1 + rnd() % 12).map(|_| [(rnd() % grid) as f64 * scale, (rnd() % grid) as f64 * scale]).collect()
            })
            .collect();
        let refs: Vec<&[[f64; 2]]> = contours.iter().map(|c| c.as_slice()).collect();
        let mut rec = Record { edge_flags: round % 2 == 1, ..Record::default() };
        tessellate(&refs, rules[round % 5], &mut rec);
        let known = rec.points.len();
        assert!(rec.triangles.iter().flatten().all(|&d| (1..=known).contains(&d)), "round {round}");
    }
}
