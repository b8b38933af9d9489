//! The error-against-time plot: RMSE against the exact image (log) over ms
//! per frame (log), a marker per renderer × scene, a line per renderer through
//! the tessellation sweep. Written as SVG (with labels) and PNG (tiny-skia, the
//! same marks without text).

use std::path::Path;
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Stroke, Transform};

/// One measured scene × renderer.
pub struct Point {
    /// Scene name.
    pub scene: &'static str,
    /// Renderer name.
    pub renderer: &'static str,
    /// Median ms per frame.
    pub ms: f64,
    /// RMSE against the exact image, 8-bit units.
    pub rmse: f64,
}

const COLORS: [(u8, u8, u8); 5] = [(214, 39, 40), (255, 127, 14), (31, 119, 180), (44, 160, 44), (148, 103, 189)];
const SIZE: (f32, f32) = (720.0, 480.0);
const MARGIN: (f32, f32, f32, f32) = (70.0, 20.0, 20.0, 50.0); // left, right, top, bottom

struct Axes {
    x: (f64, f64),
    y: (f64, f64),
}

impl Axes {
    fn of(points: &[Point]) -> Axes {
        let range = |f: fn(&Point) -> f64| {
            let (lo, hi) =
                points.iter().map(f).filter(|v| *v > 0.0).fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
            (10f64.powf(lo.log10().floor()), 10f64.powf(hi.log10().ceil()))
        };
        Axes { x: range(|p| p.ms), y: range(|p| p.rmse) }
    }
    /// Plot coordinates of (ms, rmse), log-log, y up.
    fn at(&self, ms: f64, rmse: f64) -> (f32, f32) {
        let t = |v: f64, (lo, hi): (f64, f64)| ((v.max(lo).log10() - lo.log10()) / (hi.log10() - lo.log10())) as f32;
        let (l, r, top, b) = MARGIN;
        (l + t(ms, self.x) * (SIZE.0 - l - r), SIZE.1 - b - t(rmse, self.y) * (SIZE.1 - top - b))
    }
}

/// Write `<base>.svg` and `<base>.png`.
pub fn write(points: &[Point], renderers: &[&str], sweep: &[&str], base: &Path) {
    let axes = Axes::of(points);
    let color = |r: &str| COLORS[renderers.iter().position(|n| *n == r).unwrap_or(0) % COLORS.len()];
    let lines: Vec<(&str, Vec<(f32, f32)>)> = renderers
        .iter()
        .map(|r| {
            let pts = sweep
                .iter()
                .filter_map(|s| points.iter().find(|p| p.scene == *s && p.renderer == *r))
                .map(|p| axes.at(p.ms, p.rmse))
                .collect();
            (*r, pts)
        })
        .collect();
    // SVG.
    let mut svg = format!(
        "<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' font-family='sans-serif' font-size='12'>\n\
         <rect width='100%' height='100%' fill='white'/>\n",
        SIZE.0, SIZE.1
    );
    let (l, r, top, b) = MARGIN;
    svg += &format!(
        "<rect x='{l}' y='{top}' width='{}' height='{}' fill='none' stroke='black'/>\n",
        SIZE.0 - l - r,
        SIZE.1 - top - b
    );
    let decades = |(lo, hi): (f64, f64)| {
        let mut v = Vec::new();
        let mut d = lo;
        while d <= hi * 1.0001 {
            v.push(d);
            d *= 10.0;
        }
        v
    };
    for d in decades(axes.x) {
        let (x, _) = axes.at(d, axes.y.0);
        svg += &format!("<text x='{x}' y='{}' text-anchor='middle'>{d}</text>\n", SIZE.1 - b + 16.0);
    }
    for d in decades(axes.y) {
        let (_, y) = axes.at(axes.x.0, d);
        svg += &format!("<text x='{}' y='{}' text-anchor='end'>{d}</text>\n", l - 6.0, y + 4.0);
    }
    svg += &format!(
        "<text x='{}' y='{}' text-anchor='middle'>ms per frame (median, log)</text>\n\
         <text transform='translate(16 {}) rotate(-90)' text-anchor='middle'>RMSE against the exact sphere, 8-bit units (log)</text>\n",
        l + (SIZE.0 - l - r) / 2.0,
        SIZE.1 - 12.0,
        top + (SIZE.1 - top - b) / 2.0
    );
    for (name, pts) in &lines {
        let (cr, cg, cb) = color(name);
        let path: Vec<String> = pts.iter().map(|(x, y)| format!("{x:.1},{y:.1}")).collect();
        svg += &format!("<polyline points='{}' fill='none' stroke='rgb({cr},{cg},{cb})'/>\n", path.join(" "));
    }
    for p in points {
        let (cr, cg, cb) = color(p.renderer);
        let (x, y) = axes.at(p.ms, p.rmse);
        svg += &format!(
            "<circle cx='{x:.1}' cy='{y:.1}' r='4' fill='rgb({cr},{cg},{cb})'><title>{} {}: {:.3} ms, RMSE {:.3}</title></circle>\n",
            p.scene, p.renderer, p.ms, p.rmse
        );
    }
    for (i, name) in renderers.iter().enumerate() {
        let (cr, cg, cb) = color(name);
        let y = top + 16.0 + i as f32 * 16.0;
        svg += &format!(
            "<circle cx='{}' cy='{}' r='4' fill='rgb({cr},{cg},{cb})'/><text x='{}' y='{}'>{name}</text>\n",
            SIZE.0 - r - 150.0,
            y - 4.0,
            SIZE.0 - r - 140.0,
            y
        );
    }
    svg += "</svg>\n";
    let _ = std::fs::write(base.with_extension("svg"), svg);
    // PNG: the same marks.
    let Some(mut pixmap) = Pixmap::new(SIZE.0 as u32, SIZE.1 as u32) else { return };
    pixmap.fill(Color::WHITE);
    let mut paint = Paint::default();
    let stroke = Stroke::default();
    if let Some(frame) = tiny_skia::Rect::from_xywh(l, top, SIZE.0 - l - r, SIZE.1 - top - b) {
        paint.set_color_rgba8(0, 0, 0, 255);
        pixmap.stroke_path(&PathBuilder::from_rect(frame), &paint, &stroke, Transform::identity(), None);
    }
    for (name, pts) in &lines {
        let (cr, cg, cb) = color(name);
        paint.set_color_rgba8(cr, cg, cb, 255);
        let mut pb = PathBuilder::new();
        for (i, (x, y)) in pts.iter().enumerate() {
            if i == 0 { pb.move_to(*x, *y) } else { pb.line_to(*x, *y) }
        }
        if let Some(path) = pb.finish() {
            pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
        }
    }
    for p in points {
        let (cr, cg, cb) = color(p.renderer);
        paint.set_color_rgba8(cr, cg, cb, 255);
        let (x, y) = axes.at(p.ms, p.rmse);
        if let Some(circle) = PathBuilder::from_circle(x, y, 4.0) {
            pixmap.fill_path(&circle, &paint, FillRule::Winding, Transform::identity(), None);
        }
    }
    let _ = pixmap.save_png(base.with_extension("png"));
}
