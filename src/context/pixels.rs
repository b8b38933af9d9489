//! The raster position and pixel rectangles: `glRasterPos`, `glWindowPos`,
//! `glBitmap`, `glDrawPixels`, `glCopyPixels`, `glPixelZoom`,
//! `glPixelTransfer`, `glPixelMap`.

use super::Context;
use crate::consts::*;
use crate::raster::fragment::FragmentOps;
use crate::raster::pixels::{
    ColumnRun, PixelWriter, RowValues, column_runs, dest_range, source_index, visible_sources,
};
use crate::raster::shading::Shading;
use crate::state::enums::CompareFunc;
use crate::state::error::GlError;
use crate::state::pixel::MAX_PIXEL_MAP_TABLE;
use crate::texture::unpack::{ClientFormat, ClientType, Layout, unpack_indices, unpack_rgba_f32, unpack_rgba8};
use std::ops::Range;

/// `GL_UNSIGNED_INT_24_8`'s element: one 32-bit word, depth above stencil.
const UINT_24_8: ClientType = ClientType::Plain { bytes: 4, signed: false, float: false };
use crate::tnl;

/// What a pixel rectangle holds.
enum Rect {
    /// Colours, normalized.
    Color(Vec<[f32; 4]>),
    /// Depth values in [0, 1].
    Depth(Vec<f32>),
    /// Stencil indices.
    Stencil(Vec<i64>),
}

/// The part of a `width`×`height` pixel rectangle that lands inside the
/// buffer drawn (source columns and rows, the rest never unpacked or read).
struct SourceRect {
    cols: Range<usize>,
    rows: Range<usize>,
}

impl SourceRect {
    /// All of a `width`×`height` rectangle.
    fn whole(width: usize, height: usize) -> Self {
        SourceRect { cols: 0..width, rows: 0..height }
    }
}

/// `f32(1/255)`: what llvmpipe turns an 8-bit texel into a float with (Mesa
/// draws pixel rectangles as a texture).
const INV_255: f32 = (1.0f64 / 255.0) as f32;

impl Context {
    /// `glRasterPos4f`.
    pub fn raster_pos(&mut self, position: [f32; 4]) {
        compile!(self; |c| c.raster_pos(position));
        if !self.outside_begin() {
            return;
        }
        self.state.pixel.raster = tnl::raster_position(&self.state, self.framebuffer.height(), position);
        let rp = self.state.pixel.raster;
        if self.render_mode == GL_SELECT && rp.valid {
            // A valid raster position is a hit (Mesa's _mesa_RasterPos).
            self.selection.hit(rp.window[2]);
        }
    }

    /// `glWindowPos3f`: window coordinates directly, the depth through the depth range.
    pub fn window_pos(&mut self, x: f32, y: f32, z: f32) {
        compile!(self; |c| c.window_pos(x, y, z));
        if !self.outside_begin() {
            return;
        }
        let [n, f] = self.state.viewport.depth_range;
        let rp = &mut self.state.pixel.raster;
        let zc = z.clamp(0.0, 1.0) as f64;
        rp.window = [x, y, (n + zc * (f - n)) as f32, 1.0];
        rp.valid = true;
        let current = &self.state.current;
        rp.color = current.color.map(|c| c.clamp(0.0, 1.0));
        rp.secondary = current.secondary_color.map(|c| c.clamp(0.0, 1.0));
        rp.texcoords = current.texcoord;
        rp.distance = if self.state.fog.from_coord { current.fog_coord } else { 0.0 };
    }

    /// `glPixelZoom`.
    pub fn pixel_zoom(&mut self, x: f32, y: f32) {
        compile!(self; |c| c.pixel_zoom(x, y));
        if self.outside_begin() {
            self.state.pixel.zoom = [x, y];
        }
    }

    /// `glPixelTransferf`.
    pub fn pixel_transfer(&mut self, pname: u32, value: f32) {
        compile!(self; |c| c.pixel_transfer(pname, value));
        if !self.outside_begin() {
            return;
        }
        let t = &mut self.state.pixel.transfer;
        match pname {
            GL_RED_SCALE => t.scale[0] = value,
            GL_GREEN_SCALE => t.scale[1] = value,
            GL_BLUE_SCALE => t.scale[2] = value,
            GL_ALPHA_SCALE => t.scale[3] = value,
            GL_RED_BIAS => t.bias[0] = value,
            GL_GREEN_BIAS => t.bias[1] = value,
            GL_BLUE_BIAS => t.bias[2] = value,
            GL_ALPHA_BIAS => t.bias[3] = value,
            GL_DEPTH_SCALE => t.depth[0] = value,
            GL_DEPTH_BIAS => t.depth[1] = value,
            GL_MAP_COLOR => t.map_color = value != 0.0,
            GL_MAP_STENCIL => t.map_stencil = value != 0.0,
            GL_INDEX_SHIFT => t.index_shift = value as i32,
            GL_INDEX_OFFSET => t.index_offset = value as i32,
            _ => self.error.set(GlError::InvalidEnum),
        }
    }

    /// `glGetFloatv` of a pixel-transfer value (`None` when `pname` is not one).
    pub(super) fn pixel_get(&self, pname: u32) -> Option<Vec<f64>> {
        let p = &self.state.pixel;
        let t = &p.transfer;
        let r = &p.raster;
        let f = |v: f32| vec![v as f64];
        let f4 = |v: [f32; 4]| v.iter().map(|&x| x as f64).collect::<Vec<_>>();
        Some(match pname {
            GL_RED_SCALE => f(t.scale[0]),
            GL_GREEN_SCALE => f(t.scale[1]),
            GL_BLUE_SCALE => f(t.scale[2]),
            GL_ALPHA_SCALE => f(t.scale[3]),
            GL_RED_BIAS => f(t.bias[0]),
            GL_GREEN_BIAS => f(t.bias[1]),
            GL_BLUE_BIAS => f(t.bias[2]),
            GL_ALPHA_BIAS => f(t.bias[3]),
            GL_DEPTH_SCALE => f(t.depth[0]),
            GL_DEPTH_BIAS => f(t.depth[1]),
            GL_MAP_COLOR => f(t.map_color as u8 as f32),
            GL_MAP_STENCIL => f(t.map_stencil as u8 as f32),
            GL_INDEX_SHIFT => f(t.index_shift as f32),
            GL_INDEX_OFFSET => f(t.index_offset as f32),
            GL_ZOOM_X => f(p.zoom[0]),
            GL_ZOOM_Y => f(p.zoom[1]),
            GL_CURRENT_RASTER_POSITION => f4(r.window),
            GL_CURRENT_RASTER_POSITION_VALID => f(r.valid as u8 as f32),
            GL_CURRENT_RASTER_COLOR => f4(r.color),
            GL_CURRENT_RASTER_TEXTURE_COORDS => f4(r.texcoords[self.state.texture.active]),
            GL_CURRENT_RASTER_DISTANCE => f(r.distance),
            GL_MAX_PIXEL_MAP_TABLE => f(MAX_PIXEL_MAP_TABLE as f32),
            p if (GL_PIXEL_MAP_I_TO_I_SIZE..=GL_PIXEL_MAP_A_TO_A_SIZE).contains(&p) => {
                f(self.state.pixel.maps.maps[(p - GL_PIXEL_MAP_I_TO_I_SIZE) as usize].len() as f32)
            }
            _ => return None,
        })
    }

    /// `glPixelMapfv` (the integer forms normalize first where GL says so).
    pub fn pixel_map(&mut self, map: u32, values: &[f32]) {
        compile!(self, let values = values.to_vec(); |c| c.pixel_map(map, &values));
        if !self.outside_begin() {
            return;
        }
        // Mesa's order: the size, then the map, then the index-to-x maps'
        // power-of-two size.
        let n = values.len();
        if n == 0 || n > MAX_PIXEL_MAP_TABLE {
            return self.error.set(GlError::InvalidValue);
        }
        let Some(k) = map.checked_sub(GL_PIXEL_MAP_I_TO_I).filter(|&k| k < 10) else {
            return self.error.set(GlError::InvalidEnum);
        };
        if k < 6 && !n.is_power_of_two() {
            return self.error.set(GlError::InvalidValue);
        }
        let clamp = k >= 2; // maps to colours hold [0, 1]
        self.state.pixel.maps.maps[k as usize] =
            values.iter().map(|&v| if clamp { v.clamp(0.0, 1.0) } else { v }).collect();
    }

    /// `glGetPixelMapfv`.
    pub fn get_pixel_map(&mut self, map: u32) -> Option<Vec<f32>> {
        if !self.outside_begin() {
            return None;
        }
        match map.checked_sub(GL_PIXEL_MAP_I_TO_I).filter(|&k| k < 10) {
            Some(k) => Some(self.state.pixel.maps.maps[k as usize].clone()),
            None => {
                self.error.set(GlError::InvalidEnum);
                None
            }
        }
    }

    /// Scale, bias and map a colour as `glPixelTransfer` says.
    pub(super) fn transfer_color(&self, c: [f32; 4]) -> [f32; 4] {
        self.state.pixel.transfer.color(&self.state.pixel.maps, c, true)
    }

    /// Bytes of client data a `glDrawPixels`/`glBitmap` rectangle covers, or
    /// `None` for arguments the command will reject anyway.
    pub fn pixel_rect_bytes(&self, width: i32, height: i32, format: u32, ty: u32) -> Option<usize> {
        if width < 0 || height < 0 {
            return None;
        }
        let ps = &self.state.pixel_store;
        if ty == GL_BITMAP {
            let row = (width as usize).div_ceil(8);
            let row_len = if ps.unpack_row_length > 0 { (ps.unpack_row_length as usize).div_ceil(8) } else { row };
            let align = ps.unpack_alignment.max(1) as usize;
            let stride = row_len.div_ceil(align) * align;
            let skip = ps.unpack_skip_rows as usize * stride + ps.unpack_skip_pixels as usize / 8;
            // The last row's bits, starting inside the byte the skipped pixels end in.
            let last = (ps.unpack_skip_pixels as usize % 8 + width as usize).div_ceil(8);
            return Some(if height == 0 { 0 } else { skip + (height as usize - 1) * stride + last });
        }
        if format == GL_DEPTH_STENCIL {
            // One word a group, or two (a float and the stencil's word).
            let words = match ty {
                GL_UNSIGNED_INT_24_8 => 1,
                GL_FLOAT_32_UNSIGNED_INT_24_8_REV => 2,
                _ => return None,
            };
            let mut ps = *ps;
            ps.unpack_row_length *= words;
            ps.unpack_skip_pixels *= words;
            let w = width as usize * words as usize;
            return Some(Layout::unpack(&ps, w, ClientFormat::Red, UINT_24_8).span(w, height as usize));
        }
        let (f, t) = (pixel_format(format)?, ClientType::from_gl(ty)?);
        Some(Layout::unpack(ps, width as usize, f, t).span(width as usize, height as usize))
    }

    /// The fragment stage of a pixel rectangle and the texturing it gets.
    ///
    /// Its fragments are fogged with the raster position's distance, as GL
    /// asks (§2.13: under `GL_FOG_COORDINATE` the current fog coordinate).
    /// Mesa's gallium drivers differ: their pixel-rectangle vertex shader
    /// (`st_make_passthrough_vertex_shader`) writes no fog coordinate, which
    /// llvmpipe then reads as 0 (`DRAW_ATTR_NONEXIST`), so a fogged
    /// `glDrawPixels` or `glBitmap` there is fogged as if at the eye.
    fn pixel_ops(&self) -> (FragmentOps, Option<Shading>) {
        let mut ops = FragmentOps::from_state(&self.state, &self.framebuffer);
        // Rectangles take no polygon offset and no secondary colour.
        ops.polygon_offset = None;
        ops.add_secondary = false;
        ops.wide = None;
        (ops, Shading::new(&self.state, &self.textures))
    }

    /// The part of a `width`×`height` rectangle drawn at the raster
    /// position, zoomed, whose pixels land inside the buffer: none when the
    /// raster position is invalid.
    fn visible_rect(&self, width: usize, height: usize) -> SourceRect {
        let rp = &self.state.pixel.raster;
        if !rp.valid {
            return SourceRect { cols: 0..0, rows: 0..0 };
        }
        let [zx, zy] = self.state.pixel.zoom;
        let (w, h) = (self.framebuffer.width() as i32, self.framebuffer.height() as i32);
        SourceRect {
            cols: visible_sources(rp.window[0], zx, width, 0..w),
            rows: visible_sources(rp.window[1], zy, height, 0..h),
        }
    }

    /// Write the `visible` part of a rectangle of `width`×`height` values
    /// (`rect` holds that part's, row by row) at the raster position,
    /// zoomed, into every drawn colour buffer.
    fn write_rect(&mut self, width: usize, height: usize, visible: &SourceRect, rect: &Rect) {
        let rp = self.state.pixel.raster;
        if !rp.valid || visible.cols.is_empty() || visible.rows.is_empty() {
            return;
        }
        let [zx, zy] = self.state.pixel.zoom;
        let (fb_w, fb_h) = (self.framebuffer.width() as i32, self.framebuffer.height() as i32);
        let (ops, texturing) = self.pixel_ops();
        let raster_color = rp.color;
        self.with_draw_buffer(|c| {
            let region = tnl::draw_region(&c.state, &c.framebuffer);
            let writer = PixelWriter::new(&c.framebuffer, ops, region, texturing.as_ref(), &rp.texcoords, rp.distance);
            let stencil_mask = c.state.raster.stencil.write_mask as u8;
            let has_stencil = c.framebuffer.stencil_bits > 0;
            // Every row has the same columns: their sources found once.
            let columns = column_runs(rp.window[0], zx, width, 0..fb_w, &visible.cols);
            let (mut row_colors, mut row_depths) = (Vec::new(), Vec::new());
            for y in dest_range(rp.window[1], zy, height, 0..fb_h) {
                let Some(j) = source_index(y, rp.window[1], zy, height).filter(|j| visible.rows.contains(j)) else {
                    continue;
                };
                let source_row = (j - visible.rows.start) * visible.cols.len();
                for ColumnRun { x0, sources, in_order } in &columns {
                    // The source row itself where the columns take it in
                    // order (no zoom), else a copy in the columns' order.
                    let in_order = *in_order;
                    let span = source_row + sources[0]..source_row + sources[0] + sources.len();
                    let values = match rect {
                        Rect::Color(colors) if in_order => RowValues::Colors(&colors[span], rp.window[2]),
                        Rect::Color(colors) => {
                            row_colors.clear();
                            row_colors.extend(sources.iter().map(|i| colors[source_row + i]));
                            RowValues::Colors(&row_colors, rp.window[2])
                        }
                        Rect::Depth(depths) if in_order => RowValues::Depths(&depths[span], raster_color),
                        Rect::Depth(depths) => {
                            row_depths.clear();
                            row_depths.extend(sources.iter().map(|i| depths[source_row + i]));
                            RowValues::Depths(&row_depths, raster_color)
                        }
                        Rect::Stencil(values) => {
                            for (x, i) in (*x0..).zip(sources) {
                                if has_stencil && writer.inside(x, y) {
                                    let fb = &mut c.framebuffer;
                                    let at = fb.index(x as usize, fb.height() - 1 - y as usize);
                                    let v = values[source_row + i] as u8;
                                    fb.stencil[at] = (fb.stencil[at] & !stencil_mask) | (v & stencil_mask);
                                }
                            }
                            continue;
                        }
                    };
                    writer.row(&mut c.framebuffer.target(), *x0, y, values);
                }
            }
        });
    }

    /// `glDrawPixels`; `data` holds `pixel_rect_bytes` bytes.
    pub fn draw_pixels(&mut self, width: i32, height: i32, format: u32, ty: u32, data: &[u8]) {
        compile!(self, let data = data.to_vec(), let ps = self.state.pixel_store;
            |c| c.with_unpack(ps, |c| c.draw_pixels(width, height, format, ty, &data)));
        if !self.outside_begin() {
            return;
        }
        if width < 0 || height < 0 {
            return self.error.set(GlError::InvalidValue);
        }
        if self.render_mode == GL_FEEDBACK {
            return self.feedback_raster_token(GL_DRAW_PIXEL_TOKEN);
        }
        if format == GL_COLOR_INDEX {
            return self.draw_color_index_pixels(width as usize, height as usize, ty, data);
        }
        if format == GL_DEPTH_STENCIL {
            return self.draw_depth_stencil_pixels(width as usize, height as usize, ty, data);
        }
        let (Some(f), Some(t)) = (pixel_format(format), ClientType::from_gl(ty)) else {
            // A packed depth-stencil type with another (known) format is a mismatch.
            let mismatch = matches!(ty, GL_UNSIGNED_INT_24_8 | GL_FLOAT_32_UNSIGNED_INT_24_8_REV)
                && pixel_format(format).is_some();
            return self.error.set(if mismatch { GlError::InvalidOperation } else { GlError::InvalidEnum });
        };
        let special = matches!(format, GL_DEPTH_COMPONENT | GL_STENCIL_INDEX);
        if (!special && !t.fits(f)) || (special && matches!(t, ClientType::Packed { .. })) {
            return self.error.set(GlError::InvalidOperation);
        }
        if (format == GL_DEPTH_COMPONENT && self.framebuffer.depth_bits == 0)
            || (format == GL_STENCIL_INDEX && self.framebuffer.stencil_bits == 0)
        {
            return self.error.set(GlError::InvalidOperation);
        }
        let (w, h) = (width as usize, height as usize);
        if data.len() < Layout::unpack(&self.state.pixel_store, w, f, t).span(w, h) {
            return self.error.set(GlError::InvalidOperation);
        }
        // Only the part that lands in the buffer is unpacked: its first
        // pixel skipped to, the full rectangle's row length kept.
        let visible = self.visible_rect(w, h);
        let mut ps = self.state.pixel_store;
        if ps.unpack_row_length <= 0 {
            ps.unpack_row_length = width;
        }
        ps.unpack_skip_pixels += visible.cols.start as i32;
        ps.unpack_skip_rows += visible.rows.start as i32;
        let layout = Layout::unpack(&ps, w, f, t);
        let (vw, vh) = (visible.cols.len(), visible.rows.len());
        let rect = match format {
            GL_DEPTH_COMPONENT => {
                let [scale, bias] = self.state.pixel.transfer.depth;
                let v = unpack_rgba_f32(data, &layout, vw, vh, f, t);
                Rect::Depth(v.iter().map(|c| (c[0] * scale + bias).clamp(0.0, 1.0)).collect())
            }
            GL_STENCIL_INDEX => {
                let tr = &self.state.pixel.transfer;
                let v = unpack_indices(data, &layout, vw, vh, t);
                Rect::Stencil(v.into_iter().map(|v| tr.shift_index(v)).collect())
            }
            _ if self.state.pixel.transfer.is_identity() && ty == GL_UNSIGNED_BYTE => {
                let v = unpack_rgba8(data, &layout, vw, vh, f, t);
                Rect::Color(v.iter().map(|p| p.map(|c| c as f32 * INV_255)).collect())
            }
            _ => {
                let v = unpack_rgba_f32(data, &layout, vw, vh, f, t);
                Rect::Color(v.into_iter().map(|c| self.transfer_color(c)).collect())
            }
        };
        self.write_rect(w, h, &visible, &rect);
    }

    /// `glDrawPixels(GL_COLOR_INDEX, …)` in RGBA mode: each index (a bit of a
    /// `GL_BITMAP`, or a value) shifted and offset, then to RGBA by the
    /// `I_TO_R/G/B/A` maps, masked to their size, with no RGBA scale, bias or
    /// map after (Mesa's `_mesa_unpack_color_index_to_rgba_float`).
    /// `glDrawPixels(GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8)`
    /// (GL_EXT_packed_depth_stencil): the depth values drawn as a depth
    /// rectangle, then the stencil values as a stencil one.
    fn draw_depth_stencil_pixels(&mut self, w: usize, h: usize, ty: u32, data: &[u8]) {
        let Some((depth, stencil)) = self.unpack_depth_stencil(w, h, ty, data) else { return };
        if self.framebuffer.depth_bits == 0 || self.framebuffer.stencil_bits == 0 {
            return self.error.set(GlError::InvalidOperation);
        }
        let [scale, bias] = self.state.pixel.transfer.depth;
        let depth = depth.iter().map(|&z| (z * scale + bias).clamp(0.0, 1.0)).collect();
        // Mesa writes the depth values straight in (a depth test or mask off
        // does not stop them, nor do the alpha and stencil tests).
        let r = &mut self.state.raster;
        let saved = (r.depth_test, r.depth_func, r.depth_mask, r.alpha_test, r.stencil_test);
        (r.depth_test, r.depth_func, r.depth_mask, r.alpha_test, r.stencil_test) =
            (true, CompareFunc::Always, true, false, false);
        let whole = SourceRect::whole(w, h);
        self.write_rect(w, h, &whole, &Rect::Depth(depth));
        let r = &mut self.state.raster;
        (r.depth_test, r.depth_func, r.depth_mask, r.alpha_test, r.stencil_test) = saved;
        self.write_rect(w, h, &whole, &Rect::Stencil(stencil));
    }

    /// `w`×`h` groups of `GL_DEPTH_STENCIL` data under the unpack state: as
    /// `GL_UNSIGNED_INT_24_8` (depth in the top 24 bits) or
    /// `GL_FLOAT_32_UNSIGNED_INT_24_8_REV` (a float, then the stencil in a
    /// word's low 8 bits); depths in [0, 1] (floats clamped) and stencils.
    /// `None` with the error recorded for another type or too little data.
    pub(crate) fn unpack_depth_stencil(
        &mut self,
        w: usize,
        h: usize,
        ty: u32,
        data: &[u8],
    ) -> Option<(Vec<f32>, Vec<i64>)> {
        let float = match ty {
            GL_UNSIGNED_INT_24_8 => false,
            GL_FLOAT_32_UNSIGNED_INT_24_8_REV => true,
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        };
        // A float group is two words: unpack it as a row twice as long.
        let words_per_group = if float { 2 } else { 1 };
        let mut ps = self.state.pixel_store;
        ps.unpack_row_length *= words_per_group as i32;
        ps.unpack_skip_pixels *= words_per_group as i32;
        let layout = Layout::unpack(&ps, w * words_per_group, ClientFormat::Red, UINT_24_8);
        if data.len() < layout.span(w * words_per_group, h) {
            self.error.set(GlError::InvalidOperation);
            return None;
        }
        let words = unpack_indices(data, &layout, w * words_per_group, h, UINT_24_8);
        Some(if float {
            let depth = words.chunks(2).map(|g| f32::from_bits(g[0] as u32).clamp(0.0, 1.0)).collect();
            (depth, words.chunks(2).map(|g| g[1] & 0xff).collect())
        } else {
            (words.iter().map(|&v| (v >> 8) as f32 / 16_777_215.0).collect(), words.iter().map(|&v| v & 0xff).collect())
        })
    }

    fn draw_color_index_pixels(&mut self, w: usize, h: usize, ty: u32, data: &[u8]) {
        match self.color_index_rgba(w, h, ty, data) {
            Ok(colors) => self.write_rect(w, h, &SourceRect::whole(w, h), &Rect::Color(colors)),
            Err(e) => self.error.set(e),
        }
    }

    /// A `w`×`h` rectangle of colour indices under the unpack state (bits of
    /// a `GL_BITMAP`, or values of an integer or float type) as RGBA in RGBA
    /// mode: each index shifted and offset, then looked up in the
    /// `I_TO_R/G/B/A` maps masked to their size, with no RGBA scale, bias or
    /// map after (Mesa's `_mesa_unpack_color_index_to_rgba_float`).
    pub(crate) fn color_index_rgba(&self, w: usize, h: usize, ty: u32, data: &[u8]) -> Result<Vec<[f32; 4]>, GlError> {
        let ps = self.state.pixel_store;
        let indices: Vec<i64> = if ty == GL_BITMAP {
            if data.len() < self.pixel_rect_bytes(w as i32, h as i32, GL_COLOR_INDEX, GL_BITMAP).unwrap_or(usize::MAX) {
                return Err(GlError::InvalidOperation);
            }
            (0..h)
                .flat_map(|j| (0..w).map(move |i| (i, j)))
                .map(|(i, j)| bitmap_bit(&ps, data, w, i, j) as i64)
                .collect()
        } else {
            let t = match ClientType::from_gl(ty) {
                Some(t @ ClientType::Plain { .. }) => t,
                Some(_) => return Err(GlError::InvalidOperation),
                None => return Err(GlError::InvalidEnum),
            };
            let layout = Layout::unpack(&ps, w, ClientFormat::Red, t);
            if data.len() < layout.span(w, h) {
                return Err(GlError::InvalidOperation);
            }
            unpack_indices(data, &layout, w, h, t)
        };
        let tr = self.state.pixel.transfer;
        let maps = &self.state.pixel.maps.maps;
        let entry = |k: usize, i: i64| -> f32 {
            let m = &maps[k];
            m[(i as usize) & (m.len() - 1)]
        };
        Ok(indices
            .into_iter()
            .map(|v| {
                let index = tr.shift_index(v);
                [2, 3, 4, 5].map(|k| entry(k, index).clamp(0.0, 1.0))
            })
            .collect())
    }

    /// `glCopyPixels`.
    pub fn copy_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, ty: u32) {
        compile!(self; |c| c.copy_pixels(x, y, width, height, ty));
        if !self.outside_begin() {
            return;
        }
        if ty == GL_DEPTH_STENCIL {
            // GL_EXT_packed_depth_stencil: both, each read before it is written.
            if self.framebuffer.depth_bits == 0 || self.framebuffer.stencil_bits == 0 {
                return self.error.set(GlError::InvalidOperation);
            }
            self.copy_pixels(x, y, width, height, GL_DEPTH);
            return self.copy_pixels(x, y, width, height, GL_STENCIL);
        }
        if !matches!(ty, GL_COLOR | GL_DEPTH | GL_STENCIL) {
            return self.error.set(GlError::InvalidEnum);
        }
        if width < 0 || height < 0 {
            return self.error.set(GlError::InvalidValue);
        }
        if (ty == GL_DEPTH && self.framebuffer.depth_bits == 0)
            || (ty == GL_STENCIL && self.framebuffer.stencil_bits == 0)
        {
            return self.error.set(GlError::InvalidOperation);
        }
        if self.render_mode == GL_FEEDBACK {
            return self.feedback_raster_token(GL_COPY_PIXEL_TOKEN);
        }
        let (w, h) = (width as usize, height as usize);
        // A multisample buffer is copied from its resolve (into every sample).
        self.framebuffer.resolve();
        // Only the part that lands in the buffer is read (a 20000² copy had
        // read 7.8 GB, nearly all of it outside both buffers).
        let visible = self.visible_rect(w, h);
        let fb = &self.framebuffer;
        let inside = |gx: i32, gy: i32| gx >= 0 && gy >= 0 && (gx as usize) < fb.width() && (gy as usize) < fb.height();
        let index = |gx: i32, gy: i32| fb.index(gx as usize, fb.height() - 1 - gy as usize);
        let plane = fb.read_plane(self.state.raster.read_buffer.plane(fb.double_buffered()).unwrap_or(true));
        let mut colors = Vec::new();
        let mut depths = Vec::new();
        let mut stencils = Vec::new();
        for row in visible.rows.clone() {
            for col in visible.cols.clone() {
                // Exact: both are inside i32 (a pixel of an i32-sized rectangle).
                let (gx, gy) = (x.saturating_add(col as i32), y.saturating_add(row as i32));
                let ok = inside(gx, gy);
                match ty {
                    GL_COLOR => colors.push(if ok { plane[index(gx, gy)] } else { [0; 4] }),
                    GL_DEPTH => depths.push(if ok { fb.depth[index(gx, gy)] as f32 / 16_777_215.0 } else { 0.0 }),
                    _ => stencils.push(if ok { fb.stencil[index(gx, gy)] as i64 } else { 0 }),
                }
            }
        }
        let rect = match ty {
            GL_COLOR if self.state.pixel.transfer.is_identity() => {
                Rect::Color(colors.iter().map(|p| p.map(|c| c as f32 * INV_255)).collect())
            }
            GL_COLOR => {
                Rect::Color(colors.iter().map(|p| self.transfer_color(p.map(|c| c as f32 * INV_255))).collect())
            }
            GL_DEPTH => {
                let [scale, bias] = self.state.pixel.transfer.depth;
                Rect::Depth(depths.into_iter().map(|d| (d * scale + bias).clamp(0.0, 1.0)).collect())
            }
            _ => Rect::Stencil(stencils),
        };
        self.write_rect(w, h, &visible, &rect);
    }

    /// `glBitmap`; `data` holds `pixel_rect_bytes(w, h, GL_COLOR_INDEX, GL_BITMAP)`
    /// bytes, or is empty when the bitmap only moves the raster position.
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(&mut self, width: i32, height: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, data: &[u8]) {
        compile!(self, let data = data.to_vec(), let ps = self.state.pixel_store;
            |c| c.with_unpack(ps, |c| c.bitmap(width, height, xorig, yorig, xmove, ymove, &data)));
        if !self.outside_begin() {
            return;
        }
        if width < 0 || height < 0 {
            return self.error.set(GlError::InvalidValue);
        }
        let rp = self.state.pixel.raster;
        if !rp.valid {
            return;
        }
        let (w, h) = (width as usize, height as usize);
        let needed = self.pixel_rect_bytes(width, height, GL_COLOR_INDEX, GL_BITMAP).unwrap_or(0);
        if self.render_mode == GL_FEEDBACK {
            self.feedback_raster_token(GL_BITMAP_TOKEN);
        } else if w > 0 && h > 0 && data.len() >= needed {
            // _mesa_Bitmap: the corner is floor(raster − origin + 1e-4).
            let x0 = (rp.window[0] + 0.0001 - xorig).floor() as i32;
            let y0 = (rp.window[1] + 0.0001 - yorig).floor() as i32;
            let ps = self.state.pixel_store;
            let bit = |i: usize, j: usize| bitmap_bit(&ps, data, w, i, j);
            let (ops, texturing) = self.pixel_ops();
            self.with_draw_buffer(|c| {
                let region = tnl::draw_region(&c.state, &c.framebuffer);
                let writer =
                    PixelWriter::new(&c.framebuffer, ops, region, texturing.as_ref(), &rp.texcoords, rp.distance);
                writer.bitmap(&mut c.framebuffer.target(), (x0, y0), (w, h), bit, rp.window[2], rp.color);
            });
        }
        self.state.pixel.raster.window[0] += xmove;
        self.state.pixel.raster.window[1] += ymove;
    }
}

impl Context {
    /// `glPolygonStipple`: a 32×32 bitmap under the unpack state; `data`
    /// holds `pixel_rect_bytes(32, 32, GL_COLOR_INDEX, GL_BITMAP)` bytes.
    pub fn polygon_stipple(&mut self, data: &[u8]) {
        compile!(self, let data = data.to_vec(), let ps = self.state.pixel_store;
            |c| c.with_unpack(ps, |c| c.polygon_stipple(&data)));
        if !self.outside_begin() {
            return;
        }
        let ps = self.state.pixel_store;
        if data.len() < self.pixel_rect_bytes(32, 32, GL_COLOR_INDEX, GL_BITMAP).unwrap_or(usize::MAX) {
            return;
        }
        self.state.raster.polygon_stipple =
            std::array::from_fn(|j| (0..32).fold(0u32, |row, i| row | (bitmap_bit(&ps, data, 32, i, j) as u32) << i));
    }

    /// `glGetPolygonStipple`: the pattern as 32 rows of 4 bytes, packed by
    /// the pack state's alignment (rows of 4 bytes need none), skips and
    /// `GL_PACK_LSB_FIRST`.
    pub fn get_polygon_stipple(&mut self) -> Option<Vec<u8>> {
        if !self.outside_begin() {
            return None;
        }
        let ps = self.state.pixel_store;
        let row_bits = if ps.pack_row_length > 0 { ps.pack_row_length as usize } else { 32 };
        let align = ps.pack_alignment.max(1) as usize;
        let stride = row_bits.div_ceil(8).div_ceil(align) * align;
        let (skip_rows, skip_bits) = (ps.pack_skip_rows as usize, ps.pack_skip_pixels as usize);
        let mut out = vec![0u8; (skip_rows + 31) * stride + (skip_bits + 32).div_ceil(8)];
        for (j, row) in self.state.raster.polygon_stipple.iter().enumerate() {
            for i in (0..32).filter(|i| row >> i & 1 != 0) {
                let b = skip_bits + i;
                let byte = &mut out[(skip_rows + j) * stride + b / 8];
                *byte |= if ps.other_flags[0] { 1 << (b % 8) } else { 0x80 >> (b % 8) };
            }
        }
        Some(out)
    }
}

/// Bit (i, j) of a `width`-wide bitmap under the unpack state (alignment,
/// row length, skips, `GL_UNPACK_LSB_FIRST`), as glBitmap and glPolygonStipple read it.
fn bitmap_bit(ps: &crate::state::PixelStore, data: &[u8], width: usize, i: usize, j: usize) -> bool {
    let row_bytes = if ps.unpack_row_length > 0 { ps.unpack_row_length as usize } else { width }.div_ceil(8);
    let align = ps.unpack_alignment.max(1) as usize;
    let stride = row_bytes.div_ceil(align) * align;
    let b = ps.unpack_skip_pixels as usize + i;
    let byte = data[(ps.unpack_skip_rows as usize + j) * stride + b / 8];
    if ps.unpack_lsb_first { byte >> (b % 8) & 1 != 0 } else { byte << (b % 8) & 0x80 != 0 }
}

/// The client format of a pixel rectangle (depth, stencil and colour indices
/// read through the first component).
fn pixel_format(format: u32) -> Option<ClientFormat> {
    match format {
        GL_DEPTH_COMPONENT | GL_STENCIL_INDEX | GL_COLOR_INDEX => Some(ClientFormat::Red),
        f => ClientFormat::from_gl(f),
    }
}
