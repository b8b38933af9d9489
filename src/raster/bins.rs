//! A draw's triangles sorted into bands of rows, so that several threads can
//! rasterize one draw, each band by one thread with its triangles in command
//! order: every pixel still receives its fragments in the order the
//! application drew them, so the pixels are the one-thread pixels.

use super::triangle::DrawRegion;

/// Rows per band, counted from row 0 of the framebuffer. A band is the unit
/// of work a thread takes; bands of 32 rows keep two threads evenly loaded
/// on a 500-row window while a triangle of a dense mesh seldom straddles two
/// (one that does is set up once in each).
pub const BAND_ROWS: i32 = 32;

/// Triangles (as vertex index triples) by band of the draw region's rows.
#[derive(Default)]
pub struct Bins {
    /// The region's first row.
    y0: i32,
    /// The region's end row (exclusive).
    y1: i32,
    /// Band `k` holds rows from `max(y0, (first + k) * BAND_ROWS)`.
    first: i32,
    /// The triangles touching each band, in command order; kept from draw
    /// to draw (cleared, not freed), so binning allocates only as it grows.
    bands: Vec<Vec<[u32; 3]>>,
    used: usize,
}

impl Bins {
    /// Empty the bins for a draw into `region` (not empty).
    pub fn reset(&mut self, region: DrawRegion) {
        self.y0 = region.y0;
        self.y1 = region.y1;
        self.first = region.y0.div_euclid(BAND_ROWS);
        self.used = ((region.y1 - 1).div_euclid(BAND_ROWS) - self.first + 1).max(0) as usize;
        if self.bands.len() < self.used {
            self.bands.resize_with(self.used, Vec::new);
        }
        self.bands.iter_mut().for_each(Vec::clear);
    }

    /// Add a triangle whose vertices' window y lie in `lo..=hi`: to every
    /// band its rows may touch (with a margin for the snapping to 1/256
    /// pixel and the fill rule; a non-finite range: every band, and the
    /// rasterizer decides).
    #[inline]
    pub fn add(&mut self, tri: [u32; 3], lo: f32, hi: f32) {
        let (first, last) = if lo.is_finite() && hi.is_finite() {
            // `as` truncates towards zero (and saturates): two rows of margin
            // keep it conservative without a call to `floorf`.
            let row = |v: f32, margin: i32| (v as i32).saturating_add(margin).clamp(self.y0, self.y1 - 1);
            (row(lo, -2), row(hi, 2))
        } else {
            (self.y0, self.y1 - 1)
        };
        let (b0, b1) = (self.band_of(first), self.band_of(last));
        for band in &mut self.bands[b0..=b1] {
            band.push(tri);
        }
    }

    fn band_of(&self, row: i32) -> usize {
        (row.div_euclid(BAND_ROWS) - self.first) as usize
    }

    /// The first band's place among the framebuffer's bands (0 for its top
    /// rows), so band `k` is the framebuffer's `first_band() + k`.
    pub fn first_band(&self) -> usize {
        self.first.max(0) as usize
    }

    /// The bands in use.
    pub fn len(&self) -> usize {
        self.used
    }

    /// Whether no band is in use.
    pub fn is_empty(&self) -> bool {
        self.used == 0
    }

    /// Band `k`'s triangles.
    pub fn band(&self, k: usize) -> &[[u32; 3]] {
        &self.bands[k]
    }

    /// Band `k`'s rows, `start..end`.
    pub fn rows(&self, k: usize) -> (i32, i32) {
        let start = ((self.first + k as i32) * BAND_ROWS).max(self.y0);
        let end = ((self.first + k as i32 + 1) * BAND_ROWS).min(self.y1);
        (start, end)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn region(y0: i32, y1: i32) -> DrawRegion {
        DrawRegion { x0: 0, y0, x1: 100, y1 }
    }

    #[test]
    fn bands_cover_the_region_rows_once() {
        let mut bins = Bins::default();
        bins.reset(region(5, 100));
        let mut next = 5;
        for k in 0..bins.len() {
            let (a, b) = bins.rows(k);
            assert_eq!(a, next);
            assert!(b > a);
            next = b;
        }
        assert_eq!(next, 100);
    }

    #[test]
    fn a_triangle_goes_to_each_band_it_may_touch() {
        let mut bins = Bins::default();
        bins.reset(region(0, 100));
        bins.add([0, 1, 2], 10.0, 20.0);
        bins.add([3, 4, 5], 31.5, 33.0);
        bins.add([6, 7, 8], f32::NAN, 3.0);
        bins.add([9, 10, 11], -1e30, -1e29);
        assert_eq!(bins.band(0), &[[0, 1, 2], [3, 4, 5], [6, 7, 8], [9, 10, 11]]);
        assert_eq!(bins.band(1), &[[3, 4, 5], [6, 7, 8]]);
        assert_eq!(bins.band(3), &[[6, 7, 8]]);
        bins.reset(region(40, 60));
        assert_eq!(bins.len(), 1);
        assert!(bins.band(0).is_empty());
    }
}
