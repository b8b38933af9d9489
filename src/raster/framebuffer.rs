//! Colour, depth and stencil storage.
//!
//! Rows are stored top row first: rasterization happens in Mesa's y-down window
//! space, and `read_*` flips to GL's bottom-up order when asked to.

/// Float colour channel to 8 bits: `round_half_even(clamp(c, 0, 1) * 255)`.
#[inline(always)]
pub fn unorm8(c: f32) -> u8 {
    let c = if c > 0.0 { c.min(1.0) } else { 0.0 }; // NaN → 0
    // SAFETY: 0 ≤ c·255 ≤ 255 after the clamp, so the integer fits: no
    // saturating conversion (which is a compare-and-select sequence per
    // value, and kept the fragment pipeline's lanes from vectorizing).
    unsafe { (c * 255.0).round_ties_even().to_int_unchecked::<i32>() as u8 }
}

/// Depth in [0, 1] to 24 bits as llvmpipe converts it (`iround(z * (2²⁴-1))`).
#[inline(always)]
pub fn unorm24(z: f32) -> u32 {
    let z = if z > 0.0 { z.min(1.0) } else { 0.0 }; // NaN → 0
    // SAFETY: 0 ≤ z·(2²⁴ − 1) ≤ 2²⁴ − 1 after the clamp (as in `unorm8`).
    unsafe { (z * 16_777_215.0).round_ties_even().to_int_unchecked::<i32>() as u32 }
}

/// A framebuffer: RGBA8 colour, 24-bit depth, 8-bit stencil.
#[derive(Clone, Debug)]
pub struct Framebuffer {
    width: usize,
    height: usize,
    /// RGBA8, one `[r, g, b, a]` per pixel, top row first: the colour buffer
    /// drawn into (of a double-buffered drawable: back or front, see `other`).
    pub color: Vec<[u8; 4]>,
    /// The other colour buffer of a double-buffered drawable (empty when
    /// single-buffered); `color` is the front one when `drawing_front`.
    other: Vec<[u8; 4]>,
    drawing_front: bool,
    /// 24-bit depth, top row first.
    pub depth: Vec<u32>,
    /// 8-bit stencil, top row first.
    pub stencil: Vec<u8>,
    /// The buffers the drawable was created with (the visual): 24 or 0 depth
    /// bits, 8 or 0 stencil bits. Storage is always there; without a depth
    /// buffer the depth test passes, as GL 1.3 §4.1.5 says.
    pub depth_bits: u8,
    /// See `depth_bits`.
    pub stencil_bits: u8,
    /// A multisample drawable's samples, one plane per sample (see
    /// [`Samples`]); the fields above then hold their resolve.
    samples: Option<Box<Samples>>,
    /// Of a sample plane: which sample it holds (while it is drawn into,
    /// it stands in for the whole framebuffer).
    pub sample: Option<SampleSlot>,
    /// The accumulation buffer (`glAccum`), as Mesa keeps it: signed 16 bits
    /// per channel, RGBA, top row first; empty when the drawable has none.
    pub accum: Vec<[i16; 4]>,
    /// The colour channels the buffer holds: all for windows; a framebuffer
    /// object's colour image of format RGB, RED, RG or ALPHA holds fewer, and
    /// the others are never written (they read as 0, alpha as 1).
    pub channels: [bool; 4],
    /// While an occlusion query is active and a draw runs: where the
    /// fragments that pass every test are counted (`GL_SAMPLES_PASSED`).
    pub samples_passed: Option<std::sync::Arc<std::sync::atomic::AtomicU64>>,
}

/// The rows of a framebuffer a draw writes into: its colour buffer, depth
/// and stencil from row `first_row` (y down) on. The whole framebuffer, or
/// a band of it ([`Target::split_rows`]) that a rasterizing thread owns.
#[derive(Debug)]
pub struct Target<'a> {
    /// RGBA8 of the rows, top row first.
    pub color: &'a mut [[u8; 4]],
    /// 24-bit depth of the rows.
    pub depth: &'a mut [u32],
    /// 8-bit stencil of the rows.
    pub stencil: &'a mut [u8],
    /// Of a sample plane: which sample it holds.
    pub sample: Option<SampleSlot>,
    /// Where the fragments that pass every test are counted, while an
    /// occlusion query is active.
    pub samples_passed: Option<&'a std::sync::atomic::AtomicU64>,
    width: usize,
    height: usize,
    first_row: usize,
    rows: usize,
}

impl<'a> Target<'a> {
    /// Width of the framebuffer in pixels.
    pub fn width(&self) -> usize {
        self.width
    }
    /// Height of the whole framebuffer (not of the band) in pixels.
    pub fn height(&self) -> usize {
        self.height
    }
    /// The rows held, y down: `first..end`.
    pub fn rows(&self) -> std::ops::Range<usize> {
        self.first_row..self.first_row + self.rows
    }
    /// Index into the planes of pixel (x, y) in y-down space (y in [`Target::rows`]).
    #[inline]
    pub fn index(&self, x: usize, y: usize) -> usize {
        (y - self.first_row) * self.width + x
    }
    /// The rows before `row` and the rows from it on (`row` clamped to the band).
    pub fn split_rows(self, row: usize) -> (Target<'a>, Target<'a>) {
        let k = row.clamp(self.first_row, self.first_row + self.rows) - self.first_row;
        let n = k * self.width;
        let (c0, c1) = self.color.split_at_mut(n.min(self.color.len()));
        let (d0, d1) = self.depth.split_at_mut(n.min(self.depth.len()));
        let (s0, s1) = self.stencil.split_at_mut(n.min(self.stencil.len()));
        let band = |color, depth, stencil, first_row, rows| Target {
            color,
            depth,
            stencil,
            sample: self.sample,
            samples_passed: self.samples_passed,
            width: self.width,
            height: self.height,
            first_row,
            rows,
        };
        (band(c0, d0, s0, self.first_row, k), band(c1, d1, s1, self.first_row + k, self.rows - k))
    }
}

/// The samples of a multisample framebuffer. Each sample is a plane of its
/// own — colour buffers, depth and stencil — and a primitive is rasterized
/// once per plane with its sample position moved to the pixel centre:
/// coverage, depth and the colour are all found at the sample (GL allows a
/// multisample implementation to compute colour per sample).
#[derive(Clone, Debug)]
struct Samples {
    planes: Vec<Framebuffer>,
    /// The planes changed since the resolve in the framebuffer's own fields.
    stale: bool,
}

/// Which sample a plane of a multisample framebuffer holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleSlot {
    /// Index of the sample, 0-based.
    pub index: usize,
    /// Samples per pixel.
    pub count: usize,
    /// The window-space shift that brings the sample's position to the
    /// pixel centre (y down).
    pub offset: [f32; 2],
}

/// Sample positions of the 4× pattern gerel offers (the standard one D3D and
/// llvmpipe use), in a pixel from its top-left corner.
pub const SAMPLE_POSITIONS_4X: [[f32; 2]; 4] = [[0.375, 0.125], [0.875, 0.375], [0.125, 0.625], [0.625, 0.875]];

/// Samples per pixel of every multisample framebuffer gerel makes (GLX
/// configurations, GLUT_MULTISAMPLE windows, multisample renderbuffers:
/// llvmpipe's one multisample count too).
pub const MULTISAMPLE_SAMPLES: usize = SAMPLE_POSITIONS_4X.len();

impl Framebuffer {
    /// A framebuffer of `width`×`height`, cleared to black, depth 1, stencil 0.
    pub fn new(width: usize, height: usize) -> Self {
        Self::with_visual(width, height, 24, 8)
    }
    /// A framebuffer with `depth_bits` (0 or 24) and `stencil_bits` (0 or 8).
    pub fn with_visual(width: usize, height: usize, depth_bits: u8, stencil_bits: u8) -> Self {
        let n = width * height;
        let (depth, stencil) = (vec![0x00ff_ffff; n], vec![0; n]);
        let color = vec![[0, 0, 0, 0]; n];
        Framebuffer {
            width,
            height,
            color,
            other: Vec::new(),
            drawing_front: true,
            depth,
            stencil,
            depth_bits,
            stencil_bits,
            samples: None,
            sample: None,
            accum: Vec::new(),
            channels: [true; 4],
            samples_passed: None,
        }
    }
    /// A colour mask cut to the channels the buffer holds (what any write
    /// into it may change).
    pub fn writable(&self, mask: [bool; 4]) -> [bool; 4] {
        std::array::from_fn(|c| mask[c] && self.channels[c])
    }
    /// Give the drawable an alpha channel or take it away (a visual without
    /// alpha bits, as freeglut gives `GLUT_RGB` windows): without one,
    /// alpha is never written and reads as 1 (stored as 255), so blending
    /// with the destination's alpha and `glReadPixels` see what Mesa's
    /// alpha-less buffers give.
    pub fn set_alpha(&mut self, alpha: bool) {
        self.each_plane(|fb| {
            fb.channels[3] = alpha;
            if !alpha {
                fb.color.iter_mut().chain(fb.other.iter_mut()).for_each(|p| p[3] = 255);
            }
        });
    }
    /// The drawable's alpha channel exists ([`Framebuffer::set_alpha`]).
    pub fn has_alpha(&self) -> bool {
        self.channels[3]
    }
    /// What an untouched pixel holds: black, and transparent where the
    /// buffer has an alpha channel.
    fn blank(&self) -> [u8; 4] {
        [0, 0, 0, if self.channels[3] { 0 } else { 255 }]
    }
    /// Give the drawable an accumulation buffer (cleared to 0) or take it away.
    pub fn set_accum(&mut self, accum: bool) {
        self.accum = if accum { vec![[0; 4]; self.width * self.height] } else { Vec::new() };
    }
    /// Bits per channel of the accumulation buffer (0: none).
    pub fn accum_bits(&self) -> u8 {
        if self.accum.is_empty() { 0 } else { 16 }
    }
    /// Make the drawable multisampled (any `samples` > 0: the
    /// [`MULTISAMPLE_SAMPLES`] of the 4× pattern) or single-sampled (0);
    /// contents are lost. `y_up`: the pattern is laid out from the pixel's
    /// bottom-left corner, as llvmpipe has it in framebuffer objects (which
    /// Mesa stores bottom row first), not from the top-left as in windows
    /// (stored top row first).
    pub fn set_samples(&mut self, samples: usize, y_up: bool) {
        self.samples = None;
        if samples == 0 {
            return;
        }
        let count = MULTISAMPLE_SAMPLES;
        let planes = SAMPLE_POSITIONS_4X
            .iter()
            .enumerate()
            .map(|(index, &[sx, sy])| {
                let mut plane = self.clone();
                // The accumulation buffer is per pixel: the framebuffer's own.
                plane.accum = Vec::new();
                let sy = if y_up { 1.0 - sy } else { sy };
                plane.sample = Some(SampleSlot { index, count, offset: [0.5 - sx, 0.5 - sy] });
                plane
            })
            .collect();
        self.samples = Some(Box::new(Samples { planes, stale: false }));
    }
    /// Samples per pixel: 0 for a single-sample framebuffer.
    pub fn sample_count(&self) -> usize {
        self.samples.as_ref().map_or(0, |s| s.planes.len())
    }
    /// Samples per pixel of the framebuffer this is, or of the one it is a
    /// sample plane of.
    pub fn samples_per_pixel(&self) -> usize {
        self.sample.map_or(self.sample_count(), |s| s.count)
    }
    /// The sample planes of a multisample framebuffer.
    pub fn sample_planes(&self) -> Option<&[Framebuffer]> {
        self.samples.as_ref().map(|s| s.planes.as_slice())
    }
    /// Take the sample planes out (to draw into each in turn), leaving the
    /// resolve; give them back with [`Framebuffer::put_back_samples`].
    pub fn take_samples(&mut self) -> Option<Vec<Framebuffer>> {
        self.samples.as_mut().map(|s| std::mem::take(&mut s.planes))
    }
    /// The planes [`Framebuffer::take_samples`] took, drawn into.
    pub fn put_back_samples(&mut self, planes: Vec<Framebuffer>) {
        if let Some(s) = self.samples.as_mut() {
            s.planes = planes;
            s.stale = true;
        }
    }
    /// Bring the framebuffer's own fields up to date with its samples: each
    /// colour the mean of the samples' as llvmpipe's resolve shader takes
    /// it (each fetched as `c · f32(1/255)`, summed in order from 0, times
    /// `1/n`, back to 8 bits), depth and stencil those of sample 0.
    pub fn resolve(&mut self) {
        let Some(samples) = self.samples.as_mut().filter(|s| s.stale && !s.planes.is_empty()) else {
            return;
        };
        samples.stale = false;
        let planes = &samples.planes;
        const INV_255: f32 = (1.0f64 / 255.0) as f32;
        let inv_n = (1.0 / planes.len() as f64) as f32;
        let mean = |i: usize, plane: fn(&Framebuffer) -> &Vec<[u8; 4]>| -> [u8; 4] {
            std::array::from_fn(|c| {
                let sum = planes.iter().fold(0.0f32, |sum, p| sum + plane(p)[i][c] as f32 * INV_255);
                unorm8(sum * inv_n)
            })
        };
        for i in 0..self.color.len() {
            self.color[i] = mean(i, |p| &p.color);
        }
        for i in 0..self.other.len() {
            self.other[i] = mean(i, |p| &p.other);
        }
        self.depth.copy_from_slice(&planes[0].depth);
        self.stencil.copy_from_slice(&planes[0].stencil);
    }
    /// Apply `change` to the framebuffer and to each of its sample planes.
    fn each_plane(&mut self, change: impl Fn(&mut Framebuffer)) {
        change(self);
        if let Some(s) = self.samples.as_mut() {
            s.planes.iter_mut().for_each(&change);
        }
    }
    /// Give the drawable a back buffer (drawn into from now on) or take it away.
    pub fn set_double_buffered(&mut self, double: bool) {
        self.each_plane(|fb| {
            fb.select_plane(true);
            fb.other = if double { vec![fb.blank(); fb.width * fb.height] } else { Vec::new() };
            fb.select_plane(!double);
        });
    }
    /// The drawable has a back buffer.
    pub fn double_buffered(&self) -> bool {
        !self.other.is_empty()
    }
    /// Draw into the front (`true`) or back colour buffer from now on (a
    /// single-buffered drawable has only the front one).
    pub fn select(&mut self, front: bool) {
        self.each_plane(|fb| fb.select_plane(front));
    }
    fn select_plane(&mut self, front: bool) {
        if front != self.drawing_front && !self.other.is_empty() {
            std::mem::swap(&mut self.color, &mut self.other);
            self.drawing_front = front;
        }
    }
    /// The front colour buffer (what a window shows), top row first.
    pub fn front(&self) -> &[[u8; 4]] {
        if self.drawing_front { &self.color } else { &self.other }
    }
    /// The colour buffer `glReadBuffer` names: front or back.
    pub fn read_plane(&self, front: bool) -> &[[u8; 4]] {
        if front == self.drawing_front || self.other.is_empty() { &self.color } else { &self.other }
    }
    /// `glXSwapBuffers`: the back buffer becomes what the front shows; the back
    /// keeps its contents (as Mesa's software drivers copy rather than flip).
    pub fn swap_buffers(&mut self) {
        self.each_plane(|fb| {
            if !fb.other.is_empty() {
                let (front, back) =
                    if fb.drawing_front { (&mut fb.color, &fb.other) } else { (&mut fb.other, &fb.color) };
                front.copy_from_slice(back);
            }
        });
    }
    /// Width in pixels.
    pub fn width(&self) -> usize {
        self.width
    }
    /// Height in pixels.
    pub fn height(&self) -> usize {
        self.height
    }
    /// Index of pixel (x, y) in y-down space.
    #[inline]
    pub fn index(&self, x: usize, y: usize) -> usize {
        y * self.width + x
    }
    /// The whole framebuffer as the [`Target`] of a draw (the colour buffer drawn into).
    pub fn target(&mut self) -> Target<'_> {
        Target {
            color: &mut self.color,
            depth: &mut self.depth,
            stencil: &mut self.stencil,
            sample: self.sample,
            samples_passed: self.samples_passed.as_deref(),
            width: self.width,
            height: self.height,
            first_row: 0,
            rows: self.height,
        }
    }
    /// Pixel (x, y) with y counted from the bottom, as GL counts it.
    pub fn pixel_gl(&self, x: usize, y: usize) -> [u8; 4] {
        self.color[self.index(x, self.height - 1 - y)]
    }
    /// Fill a rectangle (y-down, half-open) of the colour buffer, honouring
    /// a channel mask (every sample of it).
    pub fn clear_color(&mut self, rect: (usize, usize, usize, usize), value: [u8; 4], mask: [bool; 4]) {
        self.each_plane(|fb| fb.clear_color_plane(rect, value, mask));
    }
    fn clear_color_plane(&mut self, rect: (usize, usize, usize, usize), mut value: [u8; 4], mut mask: [bool; 4]) {
        if !self.channels[3] {
            // A buffer without alpha holds 255 there: writing 255 changes
            // nothing and keeps the clear a fill of whole pixels.
            (value[3], mask[3]) = (255, true);
        }
        let full = mask == [true; 4];
        each_row(&mut self.color, self.width, rect, |row| {
            if full {
                row.fill(value);
            } else {
                for p in row {
                    for c in 0..4 {
                        if mask[c] {
                            p[c] = value[c];
                        }
                    }
                }
            }
        });
    }
    /// Fill a rectangle of the depth buffer (every sample of it).
    pub fn clear_depth(&mut self, rect: (usize, usize, usize, usize), value: u32) {
        self.each_plane(|fb| each_row(&mut fb.depth, fb.width, rect, |row| row.fill(value)));
    }
    /// Fill a rectangle of the stencil buffer (every sample of it).
    pub fn clear_stencil(&mut self, rect: (usize, usize, usize, usize), value: u8, write_mask: u8) {
        self.each_plane(|fb| {
            each_row(&mut fb.stencil, fb.width, rect, |row| {
                row.iter_mut().for_each(|s| *s = (*s & !write_mask) | (value & write_mask))
            })
        });
    }
    /// The colour buffer drawn into as RGBA bytes, bottom row first (glReadPixels order).
    pub fn rgba_bottom_up(&self) -> Vec<u8> {
        self.frame(&self.color).rgba_bottom_up()
    }
    /// The front colour buffer: what a window shows.
    pub fn front_frame(&self) -> Frame<'_> {
        self.frame(self.front())
    }
    fn frame<'a>(&self, plane: &'a [[u8; 4]]) -> Frame<'a> {
        Frame { pixels: plane, width: self.width, height: self.height, top_row_first: true }
    }
}

/// Pixels of a rectangle below which a clear stays on its thread: a
/// 500×500 colour or depth clear (1 MB) takes ~0.1 ms, worth two cores; a
/// small scissored one is not worth the hand-off. A large clear wakes
/// parked workers: it begins a frame, whose draws then find them awake.
const PARALLEL_CLEAR_PIXELS: usize = 64 * 1024;

/// Call `fill` on the `x0..x1` part of each row `y0..y1` (y down) of a
/// plane `width` pixels wide: on the rasterizer threads, a band of rows
/// each, when the rectangle is large.
fn each_row<T: Send>(
    plane: &mut [T],
    width: usize,
    rect: (usize, usize, usize, usize),
    fill: impl Fn(&mut [T]) + Sync,
) {
    let (x0, y0, x1, y1) = rect;
    let Some(rows) = plane.get_mut(y0 * width..y1 * width) else { return };
    if x1 <= x0 || x1 > width {
        return;
    }
    let fill_rows = |band: &mut [T]| band.chunks_exact_mut(width).for_each(|row| fill(&mut row[x0..x1]));
    if (x1 - x0) * (y1 - y0) < PARALLEL_CLEAR_PIXELS || !super::workers::shares(true) {
        return fill_rows(rows);
    }
    // The rasterizer's bands (whole bands of the framebuffer), so each is
    // cleared by the core that draws it.
    let band_rows = super::bins::BAND_ROWS as usize;
    let mut bands = Vec::new();
    let (mut rest, mut y) = (rows, y0);
    while !rest.is_empty() {
        let end = ((y / band_rows + 1) * band_rows).min(y1);
        let (band, after) = rest.split_at_mut((end - y) * width);
        bands.push(std::sync::Mutex::new(band));
        (rest, y) = (after, end);
    }
    super::workers::run(bands.len(), y0 / band_rows, true, &|k| {
        fill_rows(&mut bands[k].lock().unwrap_or_else(|e| e.into_inner()))
    });
}

/// A colour buffer's pixels as the renderer stores them (gerel's framebuffer
/// keeps the top row first, OSMesa the bottom row first): what a window is
/// given to show, so presenting copies the pixels once.
#[derive(Clone, Copy, Debug)]
pub struct Frame<'a> {
    /// The pixels, row by row.
    pub pixels: &'a [[u8; 4]],
    /// Pixels per row.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// `pixels` starts with the top row (else with the bottom one).
    pub top_row_first: bool,
}

impl<'a> Frame<'a> {
    /// Row `y` counted from the top, if the pixels hold it.
    pub fn row(&self, y: usize) -> Option<&'a [[u8; 4]]> {
        if y >= self.height {
            return None;
        }
        let stored = if self.top_row_first { y } else { self.height - 1 - y };
        self.pixels.get(stored * self.width..(stored + 1) * self.width)
    }

    /// RGBA bytes, bottom row first (`glReadPixels` order).
    pub fn rgba_bottom_up(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.width * self.height * 4);
        for y in (0..self.height).rev() {
            out.extend(self.row(y).unwrap_or_default().iter().flatten());
        }
        out
    }
}

/// Write a row of RGBA pixels as B, G, R, X bytes (the 32-bit true-colour
/// layout X servers on little-endian hosts use), X being `x`: whole-word
/// operations, so the loop becomes vector instructions.
pub fn write_bgrx_row(dst: &mut [u8], src: &[[u8; 4]], x: u8) {
    let x = (x as u32) << 24;
    for (d, s) in dst.as_chunks_mut::<4>().0.iter_mut().zip(src) {
        let rgba = u32::from_le_bytes(*s);
        let bgrx = (rgba >> 16 & 0xff) | (rgba & 0xff00) | (rgba & 0xff) << 16 | x;
        *d = bgrx.to_le_bytes();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bgrx_rows_swap_red_and_blue_and_set_the_pad_byte() {
        let mut out = [9u8; 12];
        write_bgrx_row(&mut out, &[[1, 2, 3, 4], [250, 0, 128, 255]], 0xff);
        assert_eq!(out, [3, 2, 1, 0xff, 128, 0, 250, 0xff, 9, 9, 9, 9], "two pixels written, the rest untouched");
    }

    #[test]
    fn unorm8_rounds_half_to_even_and_clamps() {
        assert_eq!(unorm8(0.5), 128); // 127.5 → 128 (even)
        assert_eq!(unorm8(1.5 / 255.0), 2);
        assert_eq!(unorm8(2.5 / 255.0), 2);
        assert_eq!(unorm8(-1.0), 0);
        assert_eq!(unorm8(f32::NAN), 0);
        assert_eq!(unorm8(7.0), 255);
    }

    #[test]
    fn front_and_back_buffers() {
        let mut fb = Framebuffer::new(2, 1);
        fb.set_double_buffered(true);
        fb.color[0] = [1, 2, 3, 4]; // drawn into the back buffer
        assert_eq!(fb.front()[0], [0, 0, 0, 0]);
        assert_eq!(fb.read_plane(false)[0], [1, 2, 3, 4]);
        fb.swap_buffers();
        assert_eq!(fb.front()[0], [1, 2, 3, 4]);
        assert_eq!(fb.read_plane(false)[0], [1, 2, 3, 4]); // the back keeps its contents
        fb.select(true);
        fb.color[1] = [9, 9, 9, 9]; // now into the front
        assert_eq!(fb.front()[1], [9, 9, 9, 9]);
        assert_eq!(fb.read_plane(false)[1], [0, 0, 0, 0]);
        let mut single = Framebuffer::new(1, 1);
        single.select(false); // no back buffer: stays on the front
        single.color[0] = [5, 5, 5, 5];
        assert_eq!(single.front()[0], [5, 5, 5, 5]);
        assert!(!single.double_buffered());
    }

    #[test]
    fn unorm24_ends() {
        assert_eq!(unorm24(1.0), 0xff_ffff);
        assert_eq!(unorm24(0.0), 0);
        assert_eq!(unorm24(0.5), 0x80_0000);
    }
}
