//! Fragments of pixel rectangles (`glDrawPixels`, `glCopyPixels`,
//! `glBitmap`): one fragment per covered pixel with the colour and depth the
//! rectangle gives it, through the texture environment (with the raster
//! position's coordinates) and the fragment operations of the draw.

use super::fragment::FragmentOps;
#[cfg(target_arch = "x86_64")]
use super::fragment::pipeline::{Interpolants, PixelRow, RowKernel, row_kernel};
use super::framebuffer::{Framebuffer, Target};
use super::runs::Run;
use super::setup::{ColorPlanes, Plane};
use super::shading::{FragmentPlanes, Shading};
use super::triangle::DrawRegion;
use crate::texture::MAX_TEXTURE_UNITS;
use std::ops::Range;

/// What a rectangle gives the fragments of one row.
#[derive(Clone, Copy)]
pub enum RowValues<'v> {
    /// Each fragment's colour, all at depth `z`.
    Colors(&'v [[f32; 4]], f32),
    /// Each fragment's depth, all in colour `color`.
    Depths(&'v [f32], [f32; 4]),
}

impl RowValues<'_> {
    fn len(&self) -> usize {
        match *self {
            RowValues::Colors(c, _) => c.len(),
            RowValues::Depths(d, _) => d.len(),
        }
    }

    /// The values from fragment `k` on.
    fn skip(self, k: usize) -> Self {
        match self {
            RowValues::Colors(c, z) => RowValues::Colors(&c[k.min(c.len())..], z),
            RowValues::Depths(d, color) => RowValues::Depths(&d[k.min(d.len())..], color),
        }
    }

    /// Fragment `k`'s depth and colour.
    fn at(&self, k: usize) -> (f32, [f32; 4]) {
        match *self {
            RowValues::Colors(c, z) => (z, c[k]),
            RowValues::Depths(d, color) => (d[k], color),
        }
    }
}

/// Writes the fragments of one pixel rectangle, a row at a time, through
/// the draw's fragment pipeline: eight at a time where the host has the
/// lanes, else one at a time.
pub struct PixelWriter<'a> {
    ops: FragmentOps,
    region: DrawRegion,
    height: i32,
    /// The raster position's texture and fog coordinates, when the draw
    /// textures or fogs.
    planes: Option<FragmentPlanes<'a>>,
    #[cfg(target_arch = "x86_64")]
    kernel: Option<RowKernel>,
}

impl<'a> PixelWriter<'a> {
    /// A writer for `fb` with the draw's fragment operations and region;
    /// `texcoords` are the raster position's coordinates by unit.
    pub fn new(
        fb: &Framebuffer,
        ops: FragmentOps,
        region: DrawRegion,
        shading: Option<&'a Shading>,
        texcoords: &[[f32; 4]; MAX_TEXTURE_UNITS],
        fog_coord: f32,
    ) -> Self {
        let planes = shading.map(|sh| {
            let mut coords = [[0.0; 3]; MAX_TEXTURE_UNITS];
            if let Some(t) = &sh.texturing {
                for (k, u) in t.units.iter().enumerate() {
                    let [s, tt, r, q] = texcoords[u.unit];
                    coords[k] = [s / q, tt / q, r / q];
                }
            }
            FragmentPlanes::rect(sh, &coords, fog_coord)
        });
        #[cfg(target_arch = "x86_64")]
        let kernel = ops.takes_lanes().then(|| {
            let (z, colors) = (Plane::constant(0.0), ColorPlanes::constant([0.0; 4], None));
            // A kernel that reads rows of pixels (also for bitmaps, which give none).
            let pixels = Some(PixelRow { x0: 0, colors: None, depths: None });
            row_kernel(&ops, &Interpolants { z: &z, z_offset: 0.0, colors: &colors, shading: planes.as_ref(), pixels })
        });
        PixelWriter {
            ops,
            region,
            height: fb.height() as i32,
            planes,
            #[cfg(target_arch = "x86_64")]
            kernel,
        }
    }

    /// The same writer without the lanes (as on a host without AVX2): the
    /// reference the pipeline's rectangles are held to.
    #[cfg(all(test, target_arch = "x86_64"))]
    pub(crate) fn one_at_a_time(self) -> Self {
        PixelWriter { kernel: None, ..self }
    }

    /// Whether GL window pixel (x, y) (y up) is inside the region drawn.
    pub fn inside(&self, x: i32, y: i32) -> bool {
        let row = self.height - 1 - y;
        x >= self.region.x0 && x < self.region.x1 && row >= self.region.y0 && row < self.region.y1
    }

    /// The fragments of GL window row `y` (y up) from pixel `x0` on, one per
    /// value of `values`, those inside the region drawn.
    pub fn row(&self, fb: &mut Target<'_>, x0: i32, y: i32, values: RowValues<'_>) {
        let py = self.height as i64 - 1 - y as i64;
        if py < self.region.y0 as i64 || py >= self.region.y1 as i64 || values.len() == 0 {
            return;
        }
        let (x0, x_end) = (x0 as i64, x0 as i64 + values.len() as i64 - 1);
        let (xl, xr) = (x0.max(self.region.x0 as i64), x_end.min(self.region.x1 as i64 - 1));
        if xl > xr {
            return;
        }
        let values = values.skip((xl - x0) as usize);
        let row = fb.index(0, py as usize);
        #[cfg(target_arch = "x86_64")]
        if let Some(kernel) = self.kernel {
            let (z, color, pixels) = match values {
                RowValues::Colors(c, z) => (z, [0.0; 4], PixelRow { x0: xl, colors: Some(c), depths: None }),
                RowValues::Depths(d, color) => (0.0, color, PixelRow { x0: xl, colors: None, depths: Some(d) }),
            };
            let (z, colors) = (Plane::constant(z), ColorPlanes::constant(color, None));
            let it = Interpolants {
                z: &z,
                z_offset: 0.0,
                colors: &colors,
                shading: self.planes.as_ref(),
                pixels: Some(pixels),
            };
            // SAFETY: a kernel exists only where `takes_lanes` found AVX2,
            // FMA and SSE4.1; `row_kernel` chose it for these planes; the
            // run is clipped to the region, inside the target's rows.
            unsafe { kernel(fb, &self.ops, None, &it, &[Run { row, py, xl, xr }]) };
            return;
        }
        for px in xl..=xr {
            let (z, color) = values.at((px - xl) as usize);
            self.ops.shade_constant(fb, row + px as usize, z, self.planes.as_ref(), (color, None), (px, py));
        }
    }
}

impl PixelWriter<'_> {
    /// The fragments of a `width`×`height` bitmap whose lower left pixel is
    /// at GL window (x0, y0): one of colour `color` at depth `z` where
    /// `bit(i, j)` is set, those inside the region drawn. Through the
    /// lanes, each 32×32 tile of it is one kernel call with the tile as its
    /// coverage pattern (as a polygon stipple: bit x mod 32 of row y mod 32),
    /// since a glyph's runs of set bits are a few pixels each.
    pub fn bitmap(
        &self,
        fb: &mut Target<'_>,
        (x0, y0): (i32, i32),
        (width, height): (usize, usize),
        bit: impl Fn(usize, usize) -> bool,
        z: f32,
        color: [f32; 4],
    ) {
        let region = self.region;
        #[cfg(target_arch = "x86_64")]
        let lanes = self.kernel.map(|kernel| (kernel, (Plane::constant(z), ColorPlanes::constant(color, None))));
        for tj in (0..height).step_by(32) {
            for ti in (0..width).step_by(32) {
                let (tw, th) = ((width - ti).min(32), (height - tj).min(32));
                let mut pattern = [0u32; 32];
                let mut batch = [Run::default(); 32];
                let mut n = 0;
                for j in tj..tj + th {
                    let y = y0 as i64 + j as i64;
                    let py = self.height as i64 - 1 - y;
                    if py < region.y0 as i64 || py >= region.y1 as i64 {
                        continue;
                    }
                    let (mut first, mut last) = (i64::MAX, i64::MIN);
                    for i in ti..ti + tw {
                        let x = x0 as i64 + i as i64;
                        if x >= region.x0 as i64 && x < region.x1 as i64 && bit(i, j) {
                            pattern[y.rem_euclid(32) as usize] |= 1 << x.rem_euclid(32);
                            (first, last) = (first.min(x), x);
                        }
                    }
                    if first <= last {
                        batch[n] = Run { row: fb.index(0, py as usize), py, xl: first, xr: last };
                        n += 1;
                    }
                }
                let runs = &batch[..n];
                #[cfg(target_arch = "x86_64")]
                if let Some((kernel, (z, colors))) = &lanes {
                    let it = Interpolants { z, z_offset: 0.0, colors, shading: self.planes.as_ref(), pixels: None };
                    // SAFETY: as in `row`; the runs are clipped to the region.
                    unsafe { kernel(fb, &self.ops, Some(&pattern), &it, runs) };
                    continue;
                }
                for &Run { row, py, xl, xr } in runs {
                    let bits = pattern[(self.height as i64 - 1 - py).rem_euclid(32) as usize];
                    for px in (xl..=xr).filter(|px| bits >> px.rem_euclid(32) & 1 != 0) {
                        self.ops.shade_constant(
                            fb,
                            row + px as usize,
                            z,
                            self.planes.as_ref(),
                            (color, None),
                            (px, py),
                        );
                    }
                }
            }
        }
    }
}

/// The destination pixels of source index `n` along one axis: pixel centres
/// `c` with `start + zoom·n ≤ c < start + zoom·(n + 1)` (reversed for a negative
/// zoom), as GL's pixel zoom places them. Returns the source index of
/// destination pixel `p`, or `None`.
pub fn source_index(p: i32, start: f32, zoom: f32, len: usize) -> Option<usize> {
    let n = source_position(p, start, zoom)?;
    (n >= 0.0 && n < len as f32).then_some(n as usize)
}

/// The source position (not yet an index: any integer) of destination
/// pixel `p`; `None` at zoom 0, where no pixel has a source.
fn source_position(p: i32, start: f32, zoom: f32) -> Option<f32> {
    (zoom != 0.0).then(|| ((p as f32 + 0.5 - start) / zoom).floor())
}

/// A run of neighbouring destination columns that have a source pixel.
pub struct ColumnRun {
    /// The first column.
    pub x0: i32,
    /// Each column's source index, counted from the first visible one.
    pub sources: Vec<usize>,
    /// The sources are consecutive, left to right (no zoom): a source row
    /// is the run's values as it stands.
    pub in_order: bool,
}

/// The destination columns inside `clip` of a row of `len` source pixels
/// placed from `start` with `zoom`, in runs of neighbouring columns whose
/// source is among `visible` (indices counted from its start).
pub fn column_runs(start: f32, zoom: f32, len: usize, clip: Range<i32>, visible: &Range<usize>) -> Vec<ColumnRun> {
    let mut runs: Vec<ColumnRun> = Vec::new();
    let mut open = false;
    for x in dest_range(start, zoom, len, clip) {
        let source = source_index(x, start, zoom, len).filter(|i| visible.contains(i)).map(|i| i - visible.start);
        match (source, runs.last_mut()) {
            (Some(i), Some(run)) if open => run.sources.push(i),
            (Some(i), _) => {
                runs.push(ColumnRun { x0: x, sources: vec![i], in_order: true });
                open = true;
            }
            (None, _) => open = false,
        }
    }
    for run in &mut runs {
        run.in_order = run.sources.windows(2).all(|w| w[1] == w[0] + 1);
    }
    runs
}

/// The destination pixels along one axis covered by `len` source pixels,
/// those inside `clip` (the buffer's extent): so a huge zoom, a huge or
/// non-finite raster position or zoom costs no more than the buffer's
/// pixels (it had looped over up to 2·10⁹ of them).
pub fn dest_range(start: f32, zoom: f32, len: usize, clip: Range<i32>) -> Range<i32> {
    let end = start + zoom * len as f32;
    let (lo, hi) = if zoom >= 0.0 { (start, end) } else { (end, start) };
    // NaN (a NaN position or zoom, or 0 · ∞): nothing.
    if lo.is_nan() || hi.is_nan() {
        return 0..0;
    }
    let lo = (lo - 0.5).ceil().max(clip.start as f32) as i32;
    let hi = (hi - 0.5).ceil().min(clip.end as f32) as i32;
    lo..hi.max(lo)
}

/// The source indices along one axis of `len` pixels placed from `start`
/// with `zoom` whose destination pixels lie inside `clip`: the part of a
/// rectangle to unpack or read (a 20000² rectangle mostly off the window
/// had been unpacked whole, 7.8 GB).
pub fn visible_sources(start: f32, zoom: f32, len: usize, clip: Range<i32>) -> Range<usize> {
    let dest = dest_range(start, zoom, len, clip);
    if dest.is_empty() || len == 0 {
        return 0..0;
    }
    let (Some(a), Some(b)) = (source_position(dest.start, start, zoom), source_position(dest.end - 1, start, zoom))
    else {
        return 0..0;
    };
    // The positions at both ends (monotonic between), clamped to the row.
    let last = (len - 1) as f32;
    let (a, b) = (a.clamp(0.0, last) as usize, b.clamp(0.0, last) as usize);
    a.min(b)..a.max(b) + 1
}
