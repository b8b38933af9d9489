//! `glReadPixels`: the read buffer's colours, depth or stencil packed into
//! every format and type GL 1.3 names, under the pack state of `glPixelStore`.
//! Colours of 8-bit type are the stored bytes; other types go through `f32`
//! (`c · f32(1/255)`, as Mesa unpacks RGBA8) and GL's conversions.

use super::Context;
use crate::consts::*;
use crate::raster::framebuffer::unorm8;
use crate::state::error::GlError;
use crate::texture::unpack::{ClientFormat, ClientType};

/// What a readback reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Source {
    Color(ClientFormat),
    Depth,
    Stencil,
    /// GL_EXT_packed_depth_stencil: depth in the top 24 bits, stencil below.
    DepthStencil,
    /// GL_ARB_depth_buffer_float's `GL_FLOAT_32_UNSIGNED_INT_24_8_REV`: depth
    /// as a float, then a word with the stencil in its low 8 bits.
    DepthStencilFloat,
}

/// The one type `GL_DEPTH_STENCIL` is read as: one 32-bit element per pixel.
const UINT_24_8: ClientType = ClientType::Plain { bytes: 4, signed: false, float: false };
/// `GL_FLOAT_32_UNSIGNED_INT_24_8_REV`'s 8-byte group (its alignment is 4, as
/// a group of two 32-bit elements).
const FLOAT_32_UINT_24_8: ClientType = ClientType::Packed { bytes: 8, fields: &[], rev: true };

/// A readback's format and type (`GL_DEPTH_STENCIL` only as `GL_UNSIGNED_INT_24_8`).
fn source_and_type(format: u32, ty: u32) -> Option<(Source, ClientType)> {
    match (format, ty) {
        (GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8) => Some((Source::DepthStencil, UINT_24_8)),
        (GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV) => Some((Source::DepthStencilFloat, FLOAT_32_UINT_24_8)),
        (GL_DEPTH_STENCIL, _) => None,
        _ => Some((Source::from_gl(format)?, ClientType::from_gl(ty)?)),
    }
}

impl Source {
    fn from_gl(format: u32) -> Option<Source> {
        match format {
            GL_DEPTH_COMPONENT => Some(Source::Depth),
            GL_STENCIL_INDEX => Some(Source::Stencil),
            f => ClientFormat::from_gl(f).map(Source::Color),
        }
    }
    fn components(self) -> usize {
        match self {
            Source::Color(f) => f.components(),
            _ => 1,
        }
    }
}

/// Bytes of one group, and of one row with its alignment.
fn pack_layout(ctx: &Context, width: i32, src: Source, ty: ClientType) -> (usize, usize) {
    let ps = &ctx.state.pixel_store;
    let group = match ty {
        ClientType::Plain { bytes, .. } => bytes * src.components(),
        ClientType::Packed { bytes, .. } => bytes,
    };
    let elem = match ty {
        ClientType::Plain { bytes, .. } | ClientType::Packed { bytes, .. } => bytes,
    };
    let row_groups = if ps.pack_row_length > 0 { ps.pack_row_length } else { width.max(0) } as usize;
    let align = ps.pack_alignment.max(1) as usize;
    let row = row_groups * group;
    let stride = if elem >= align { row } else { row.div_ceil(align) * align };
    (group, stride)
}

/// A normalized value in the component type `ty` (GL's float-to-integer rules).
fn write_value(out: &mut [u8], at: usize, v: f64, ty: ClientType, integer: bool) {
    let ClientType::Plain { bytes, signed, float } = ty else { return };
    let bits = |x: u64| x.to_ne_bytes();
    if float {
        out[at..at + 4].copy_from_slice(&(v as f32).to_ne_bytes());
        return;
    }
    let (max, min) = if signed {
        ((1u64 << (bytes * 8 - 1)) - 1, -((1i64 << (bytes * 8 - 1)) - 1))
    } else {
        ((1u64 << (bytes * 8)) - 1, 0)
    };
    let x: i64 = if integer {
        (v as i64).clamp(min, max as i64)
    } else if signed {
        (v.clamp(-1.0, 1.0) * max as f64).round() as i64
    } else if bytes < 4 {
        // _mesa_float_to_unorm: the product in float, rounded half to even.
        ((v as f32).clamp(0.0, 1.0) * max as f32).round_ties_even() as i64
    } else {
        (v.clamp(0.0, 1.0) * max as f64).round() as i64
    };
    let b = bits(x as u64);
    out[at..at + bytes].copy_from_slice(&b[..bytes]);
}

/// A packed group from normalized components.
fn write_packed(out: &mut [u8], at: usize, c: &[f64], ty: ClientType) {
    let ClientType::Packed { bytes, fields, rev } = ty else { return };
    let total: u32 = fields.iter().sum();
    let mut word = 0u32;
    let mut shift = if rev { 0 } else { total };
    for (k, &w) in fields.iter().enumerate() {
        let max = (1u32 << w) - 1;
        let f = (c.get(k).copied().unwrap_or(0.0).clamp(0.0, 1.0) * max as f64).round() as u32;
        if rev {
            word |= f << shift;
            shift += w;
        } else {
            shift -= w;
            word |= f << shift;
        }
    }
    let b = word.to_ne_bytes();
    match bytes {
        1 => out[at] = word as u8,
        2 => out[at..at + 2].copy_from_slice(&(word as u16).to_ne_bytes()),
        _ => out[at..at + 4].copy_from_slice(&b),
    }
}

impl Context {
    /// Bytes `glReadPixels` writes for a `width`×`height` read under the pack
    /// state, or `None` for a format or type it rejects.
    pub fn read_pixels_size(&self, width: i32, height: i32, format: u32, ty: u32) -> Option<usize> {
        let (src, t) = source_and_type(format, ty)?;
        if width <= 0 || height <= 0 {
            return Some(0);
        }
        let (group, stride) = pack_layout(self, width, src, t);
        let ps = &self.state.pixel_store;
        Some(
            (ps.pack_skip_rows as usize + height as usize - 1) * stride
                + (ps.pack_skip_pixels as usize + width as usize) * group,
        )
    }

    /// `glReadPixels` into `out` (which must hold `read_pixels_size` bytes).
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, format: u32, ty: u32, out: &mut [u8]) {
        if !self.outside_begin() {
            return;
        }
        // From the read framebuffer (a framebuffer object's or the window's).
        self.with_read_framebuffer(|c| c.read_pixels_from(x, y, width, height, format, ty, out));
    }

    #[allow(clippy::too_many_arguments)]
    fn read_pixels_from(&mut self, x: i32, y: i32, width: i32, height: i32, format: u32, ty: u32, out: &mut [u8]) {
        let Some((src, t)) = source_and_type(format, ty) else {
            // A packed depth-stencil type with another (known) format is a mismatch.
            let mismatch = matches!(ty, GL_UNSIGNED_INT_24_8 | GL_FLOAT_32_UNSIGNED_INT_24_8_REV)
                && format != GL_DEPTH_STENCIL
                && Source::from_gl(format).is_some();
            return self.error.set(if mismatch { GlError::InvalidOperation } else { GlError::InvalidEnum });
        };
        if width < 0 || height < 0 {
            return self.error.set(GlError::InvalidValue);
        }
        let packed_ok = match (src, t) {
            (Source::Color(f), t) => t.fits(f),
            (Source::DepthStencilFloat, _) => true,
            (_, ClientType::Packed { .. }) => false,
            _ => true,
        };
        if !packed_ok
            || (src == Source::Depth && self.framebuffer.depth_bits == 0)
            || (src == Source::Stencil && self.framebuffer.stencil_bits == 0)
            || (matches!(src, Source::DepthStencil | Source::DepthStencilFloat)
                && (self.framebuffer.depth_bits == 0 || self.framebuffer.stencil_bits == 0))
        {
            return self.error.set(GlError::InvalidOperation);
        }
        if out.len() < self.read_pixels_size(width, height, format, ty).unwrap_or(usize::MAX) {
            return self.error.set(GlError::InvalidOperation);
        }
        let (group, stride) = pack_layout(self, width, src, t);
        let ps = self.state.pixel_store;
        let fb = &self.framebuffer;
        let plane = fb.read_plane(self.state.raster.read_buffer.plane(fb.double_buffered()).unwrap_or(true));
        let comp_bytes = match t {
            ClientType::Plain { bytes, .. } => bytes,
            ClientType::Packed { .. } => 0,
        };
        let ubyte = t == ClientType::Plain { bytes: 1, signed: false, float: false };
        // glPixelTransfer applies to what is read as to what is drawn
        // (Mesa's _mesa_readpixels: scale and bias, the colour maps, then a
        // clamp unless floats are read; depth scaled, biased and clamped;
        // stencil shifted, offset and mapped, in bytes).
        let transfer = self.state.pixel.transfer;
        let maps = &self.state.pixel.maps;
        let color_transfer = !transfer.is_identity();
        let float_out = matches!(t, ClientType::Plain { float: true, .. });
        let depth_transfer = transfer.depth != [1.0, 0.0];
        let stencil_transfer = transfer.index_shift != 0 || transfer.index_offset != 0 || transfer.map_stencil;
        let stencil_of = |s: u8| -> u8 {
            if !stencil_transfer {
                return s;
            }
            // Mesa keeps the shifted index in a byte.
            let v = transfer.shift_index(s as i64) as u8;
            if transfer.map_stencil { maps.stencil_entry(v) } else { v }
        };
        // Pixels outside the buffer are undefined, left untouched: only the
        // rows and columns inside are visited (a 1×INT_MAX read had looped
        // over every row, for seconds).
        for row in inside_buffer(y, height, fb.height()) {
            let gy = y + row;
            for col in inside_buffer(x, width, fb.width()) {
                let gx = x + col;
                let idx = fb.index(gx as usize, fb.height() - 1 - gy as usize);
                let at = (ps.pack_skip_rows + row) as usize * stride + (ps.pack_skip_pixels + col) as usize * group;
                match src {
                    Source::Depth => {
                        let mut d = fb.depth[idx] as f32 / 16_777_215.0;
                        if depth_transfer {
                            d = (d * transfer.depth[0] + transfer.depth[1]).clamp(0.0, 1.0);
                        }
                        if ubyte {
                            out[at] = unorm8(d);
                        } else {
                            write_value(out, at, d as f64, t, false);
                        }
                    }
                    Source::Stencil => write_value(out, at, stencil_of(fb.stencil[idx]) as f64, t, true),
                    Source::DepthStencil => {
                        let v = (fb.depth[idx] << 8) | fb.stencil[idx] as u32;
                        out[at..at + 4].copy_from_slice(&v.to_ne_bytes());
                    }
                    Source::DepthStencilFloat => {
                        // Mesa's Z24 unpack: the value times 1/(2²⁴−1) in double.
                        let z = (fb.depth[idx] as f64 * (1.0 / 16_777_215.0)) as f32;
                        out[at..at + 4].copy_from_slice(&z.to_ne_bytes());
                        out[at + 4..at + 8].copy_from_slice(&(fb.stencil[idx] as u32).to_ne_bytes());
                    }
                    Source::Color(f) => {
                        let p = plane[idx];
                        let mut rgba = p.map(|c| c as f32 * (1.0 / 255.0));
                        if color_transfer {
                            let lum = matches!(f, ClientFormat::Luminance | ClientFormat::LuminanceAlpha);
                            rgba = transfer.color(maps, rgba, !float_out || lum);
                        }
                        let n = |k: usize| rgba[k];
                        let lum = || (n(0) + n(1) + n(2)).min(1.0);
                        let comps: Vec<f32> = match f {
                            ClientFormat::Rgba => vec![n(0), n(1), n(2), n(3)],
                            ClientFormat::Rgb => vec![n(0), n(1), n(2)],
                            ClientFormat::Bgra => vec![n(2), n(1), n(0), n(3)],
                            ClientFormat::Bgr => vec![n(2), n(1), n(0)],
                            ClientFormat::Red => vec![n(0)],
                            ClientFormat::Green => vec![n(1)],
                            ClientFormat::Blue => vec![n(2)],
                            ClientFormat::Alpha => vec![n(3)],
                            ClientFormat::Luminance => vec![lum()],
                            ClientFormat::LuminanceAlpha => vec![lum(), n(3)],
                            ClientFormat::Rg => vec![n(0), n(1)],
                        };
                        let direct =
                            !color_transfer && !matches!(f, ClientFormat::Luminance | ClientFormat::LuminanceAlpha);
                        if ubyte && direct {
                            // The stored bytes, in the format's order.
                            let order: &[usize] = match f {
                                ClientFormat::Rgba => &[0, 1, 2, 3],
                                ClientFormat::Rgb => &[0, 1, 2],
                                ClientFormat::Bgra => &[2, 1, 0, 3],
                                ClientFormat::Bgr => &[2, 1, 0],
                                ClientFormat::Rg => &[0, 1],
                                ClientFormat::Red => &[0],
                                ClientFormat::Green => &[1],
                                ClientFormat::Blue => &[2],
                                _ => &[3],
                            };
                            for (k, &ch) in order.iter().enumerate() {
                                out[at + k] = p[ch];
                            }
                        } else if matches!(t, ClientType::Packed { .. }) {
                            let c: Vec<f64> = comps.iter().map(|&v| v as f64).collect();
                            write_packed(out, at, &c, t);
                        } else {
                            for (k, &v) in comps.iter().enumerate() {
                                write_value(out, at + k * comp_bytes, v as f64, t, false);
                            }
                        }
                    }
                }
            }
        }
    }
}

/// The offsets `k` in `0..len` with `start + k` in `0..size`: a read's rows
/// or columns inside the buffer (computed wide, so no sum overflows).
fn inside_buffer(start: i32, len: i32, size: usize) -> std::ops::Range<i32> {
    let lo = (-(start as i64)).clamp(0, len as i64);
    let hi = (size as i64 - start as i64).clamp(lo, len as i64);
    lo as i32..hi as i32
}
