//! Reading an application's pixel rectangle (`glTexImage`, `glTexSubImage`)
//! under the unpack state of `glPixelStore`, into RGBA8.
//!
//! Each group becomes RGBA as GL's pixel transfer defines it (missing colour
//! components 0, missing alpha 1, luminance into R, G and B); 8-bit unsigned
//! data is taken as is, everything else goes through `f32` and Mesa's
//! `_mesa_float_to_unorm` (clamp, ×255, round half to even).

use crate::consts::*;
use crate::state::PixelStore;

/// A client pixel format of a texture upload.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClientFormat {
    /// `GL_RED`
    Red,
    /// `GL_GREEN`
    Green,
    /// `GL_BLUE`
    Blue,
    /// `GL_ALPHA`
    Alpha,
    /// `GL_RGB`
    Rgb,
    /// `GL_RGBA`
    Rgba,
    /// `GL_BGR`
    Bgr,
    /// `GL_BGRA`
    Bgra,
    /// `GL_LUMINANCE`
    Luminance,
    /// `GL_LUMINANCE_ALPHA`
    LuminanceAlpha,
    /// `GL_RG` (GL_ARB_texture_rg): red and green.
    Rg,
}

impl ClientFormat {
    /// The format of a `GLenum`.
    pub fn from_gl(e: u32) -> Option<ClientFormat> {
        Some(match e {
            GL_RED => ClientFormat::Red,
            GL_GREEN => ClientFormat::Green,
            GL_BLUE => ClientFormat::Blue,
            GL_ALPHA => ClientFormat::Alpha,
            GL_RGB => ClientFormat::Rgb,
            GL_RGBA => ClientFormat::Rgba,
            GL_BGR => ClientFormat::Bgr,
            GL_BGRA => ClientFormat::Bgra,
            GL_LUMINANCE => ClientFormat::Luminance,
            GL_LUMINANCE_ALPHA => ClientFormat::LuminanceAlpha,
            GL_RG => ClientFormat::Rg,
            _ => return None,
        })
    }
    /// Components per group.
    pub fn components(self) -> usize {
        match self {
            ClientFormat::Red
            | ClientFormat::Green
            | ClientFormat::Blue
            | ClientFormat::Alpha
            | ClientFormat::Luminance => 1,
            ClientFormat::LuminanceAlpha | ClientFormat::Rg => 2,
            ClientFormat::Rgb | ClientFormat::Bgr => 3,
            ClientFormat::Rgba | ClientFormat::Bgra => 4,
        }
    }
    /// RGBA of a group's components `c` (normalized).
    fn to_rgba(self, c: &[f32]) -> [f32; 4] {
        match self {
            ClientFormat::Red => [c[0], 0.0, 0.0, 1.0],
            ClientFormat::Green => [0.0, c[0], 0.0, 1.0],
            ClientFormat::Blue => [0.0, 0.0, c[0], 1.0],
            ClientFormat::Alpha => [0.0, 0.0, 0.0, c[0]],
            ClientFormat::Rgb => [c[0], c[1], c[2], 1.0],
            ClientFormat::Rgba => [c[0], c[1], c[2], c[3]],
            ClientFormat::Bgr => [c[2], c[1], c[0], 1.0],
            ClientFormat::Bgra => [c[2], c[1], c[0], c[3]],
            ClientFormat::Luminance => [c[0], c[0], c[0], 1.0],
            ClientFormat::LuminanceAlpha => [c[0], c[0], c[0], c[1]],
            ClientFormat::Rg => [c[0], c[1], 0.0, 1.0],
        }
    }
}

/// A client component type: plain, or packed with its fields' widths (first
/// field in the most significant bits unless `rev`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClientType {
    /// One component per element of this many bytes; signed or not; float.
    Plain {
        /// Bytes per component.
        bytes: usize,
        /// Signed integer.
        signed: bool,
        /// `GL_FLOAT`.
        float: bool,
    },
    /// A packed group: total bytes and field widths in component order.
    Packed {
        /// Bytes per group.
        bytes: usize,
        /// Field widths, component order.
        fields: &'static [u32],
        /// `_REV`: the first component in the least significant bits.
        rev: bool,
    },
}

impl ClientType {
    /// The type of a `GLenum`.
    pub fn from_gl(e: u32) -> Option<ClientType> {
        let plain = |bytes, signed, float| ClientType::Plain { bytes, signed, float };
        let packed = |bytes, fields, rev| ClientType::Packed { bytes, fields, rev };
        Some(match e {
            GL_UNSIGNED_BYTE => plain(1, false, false),
            GL_BYTE => plain(1, true, false),
            GL_UNSIGNED_SHORT => plain(2, false, false),
            GL_SHORT => plain(2, true, false),
            GL_UNSIGNED_INT => plain(4, false, false),
            GL_INT => plain(4, true, false),
            GL_FLOAT => plain(4, false, true),
            GL_UNSIGNED_BYTE_3_3_2 => packed(1, &[3, 3, 2], false),
            GL_UNSIGNED_BYTE_2_3_3_REV => packed(1, &[3, 3, 2], true),
            GL_UNSIGNED_SHORT_5_6_5 => packed(2, &[5, 6, 5], false),
            GL_UNSIGNED_SHORT_5_6_5_REV => packed(2, &[5, 6, 5], true),
            GL_UNSIGNED_SHORT_4_4_4_4 => packed(2, &[4, 4, 4, 4], false),
            GL_UNSIGNED_SHORT_4_4_4_4_REV => packed(2, &[4, 4, 4, 4], true),
            GL_UNSIGNED_SHORT_5_5_5_1 => packed(2, &[5, 5, 5, 1], false),
            GL_UNSIGNED_SHORT_1_5_5_5_REV => packed(2, &[5, 5, 5, 1], true),
            GL_UNSIGNED_INT_8_8_8_8 => packed(4, &[8, 8, 8, 8], false),
            GL_UNSIGNED_INT_8_8_8_8_REV => packed(4, &[8, 8, 8, 8], true),
            GL_UNSIGNED_INT_10_10_10_2 => packed(4, &[10, 10, 10, 2], false),
            GL_UNSIGNED_INT_2_10_10_10_REV => packed(4, &[10, 10, 10, 2], true),
            _ => return None,
        })
    }
    /// Whether `format` may be used with this type (packed types need as
    /// many components as they have fields): else `GL_INVALID_OPERATION`.
    pub fn fits(self, format: ClientFormat) -> bool {
        match self {
            ClientType::Plain { .. } => true,
            // Three-field types go with GL_RGB only (GL 1.2's table 3.8; Mesa
            // refuses GL_BGR with them), four-field ones with RGBA and BGRA.
            ClientType::Packed { fields, .. } => match fields.len() {
                3 => format == ClientFormat::Rgb,
                4 => matches!(format, ClientFormat::Rgba | ClientFormat::Bgra),
                _ => false,
            },
        }
    }
    /// Bytes of one group of `format`.
    pub fn group_bytes(self, format: ClientFormat) -> usize {
        match self {
            ClientType::Plain { bytes, .. } => bytes * format.components(),
            ClientType::Packed { bytes, .. } => bytes,
        }
    }
    /// Bytes of one element (what the alignment counts in).
    fn element_bytes(self) -> usize {
        match self {
            ClientType::Plain { bytes, .. } | ClientType::Packed { bytes, .. } => bytes,
        }
    }
}

/// A client rectangle's layout under the unpack state.
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    /// Bytes from one row to the next.
    pub row_stride: usize,
    /// Offset of the first group read.
    pub start: usize,
    /// Bytes of one group.
    pub group: usize,
    /// Bytes from one slice of a 3D image to the next (0 for 1D and 2D images).
    pub image_stride: usize,
    /// `GL_UNPACK_SWAP_BYTES`: each element's bytes are reversed.
    pub swap_bytes: bool,
}

impl Layout {
    /// The layout of a `width`-wide rectangle.
    pub fn unpack(ps: &PixelStore, width: usize, format: ClientFormat, ty: ClientType) -> Layout {
        let group = ty.group_bytes(format);
        let row_groups = if ps.unpack_row_length > 0 { ps.unpack_row_length as usize } else { width };
        let elem = ty.element_bytes();
        let align = (ps.unpack_alignment as usize).max(1);
        let row_bytes = row_groups * group;
        let row_stride = if elem >= align { row_bytes } else { row_bytes.div_ceil(align) * align };
        let start = ps.unpack_skip_rows as usize * row_stride + ps.unpack_skip_pixels as usize * group;
        Layout { row_stride, start, group, image_stride: 0, swap_bytes: ps.other_flags[2] }
    }
    /// The layout of a `width`×`height`×depth 3D image: slices
    /// `GL_UNPACK_IMAGE_HEIGHT` rows apart (the height when 0), after
    /// `GL_UNPACK_SKIP_IMAGES` of them.
    pub fn unpack_images(ps: &PixelStore, width: usize, height: usize, format: ClientFormat, ty: ClientType) -> Layout {
        let mut l = Self::unpack(ps, width, format, ty);
        let rows = if ps.images[2] > 0 { ps.images[2] as usize } else { height };
        l.image_stride = rows * l.row_stride;
        l.start += ps.images[3] as usize * l.image_stride;
        l
    }
    /// Bytes a 3D image spans from the start of the client's memory.
    pub fn span_images(&self, width: usize, height: usize, depth: usize) -> usize {
        if depth == 0 {
            return 0;
        }
        (depth - 1) * self.image_stride + self.span(width, height)
    }
    /// Bytes the rectangle spans from the start of the client's memory.
    pub fn span(&self, width: usize, height: usize) -> usize {
        if width == 0 || height == 0 {
            return 0;
        }
        self.start + (height - 1) * self.row_stride + width * self.group
    }
}

fn read_uint(bytes: &[u8]) -> u32 {
    match bytes.len() {
        1 => bytes[0] as u32,
        2 => u16::from_ne_bytes([bytes[0], bytes[1]]) as u32,
        _ => u32::from_ne_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]),
    }
}

/// One group's RGBA, normalized.
fn group_rgba(data: &[u8], format: ClientFormat, ty: ClientType) -> [f32; 4] {
    let mut c = [0.0f32; 4];
    match ty {
        ClientType::Plain { bytes, signed, float } => {
            for (k, v) in c.iter_mut().enumerate().take(format.components()) {
                let e = &data[k * bytes..(k + 1) * bytes];
                let u = read_uint(e);
                *v = if float {
                    f32::from_bits(u)
                } else if signed {
                    let bits = bytes as u32 * 8;
                    let s = ((u << (32 - bits)) as i32) >> (32 - bits);
                    let max = ((1u64 << (bits - 1)) - 1) as f64;
                    ((s as f64) / max).max(-1.0) as f32
                } else {
                    let max = ((1u64 << (bytes * 8)) - 1) as f64;
                    (u as f64 / max) as f32
                };
            }
        }
        ClientType::Packed { bytes, fields, rev } => {
            let u = read_uint(&data[..bytes]);
            let total: u32 = fields.iter().sum();
            let mut shift = if rev { 0 } else { total };
            for (k, &w) in fields.iter().enumerate() {
                let field = if rev {
                    let f = (u >> shift) & ((1 << w) - 1);
                    shift += w;
                    f
                } else {
                    shift -= w;
                    (u >> shift) & ((1 << w) - 1)
                };
                c[k] = (field as f64 / ((1u64 << w) - 1) as f64) as f32;
            }
        }
    }
    format.to_rgba(&c)
}

/// `_mesa_float_to_unorm(v, 8)`.
pub fn float_to_unorm8(v: f32) -> u8 {
    if v.is_nan() {
        return 0;
    }
    // Rounded to nearest, ties to even, by adding and taking away 2²³ (exact
    // for 0..=255; the same bits as `round_ties_even`, which without SSE4.1
    // compiled in is a call to libm's `rintf`).
    const ROUND: f32 = 8_388_608.0;
    ((v.clamp(0.0, 1.0) * 255.0 + ROUND) - ROUND) as u8
}

/// The groups of a `width`×`height` rectangle in `data`, row by row from the bottom.
/// The client's data with each element's bytes reversed when
/// `GL_UNPACK_SWAP_BYTES` asks for it (elements of one byte are left alone).
fn swapped<'a>(data: &'a [u8], layout: &Layout, ty: ClientType) -> std::borrow::Cow<'a, [u8]> {
    let element = match ty {
        ClientType::Plain { bytes, .. } | ClientType::Packed { bytes, .. } => bytes,
    };
    if !layout.swap_bytes || element < 2 {
        return std::borrow::Cow::Borrowed(data);
    }
    let mut out = data.to_vec();
    // Elements start at the first group and lie `element` bytes apart within
    // rows; row padding is not read, so swapping it too is harmless.
    for chunk in out[layout.start.min(data.len())..].chunks_exact_mut(element) {
        chunk.reverse();
    }
    std::borrow::Cow::Owned(out)
}

fn groups<'a>(data: &'a [u8], layout: &'a Layout, width: usize, height: usize) -> impl Iterator<Item = &'a [u8]> + 'a {
    (0..height).flat_map(move |row| {
        let base = layout.start + row * layout.row_stride;
        (0..width).map(move |col| &data[base + col * layout.group..base + (col + 1) * layout.group])
    })
}

/// Read a `width`×`height` rectangle from `data` (which must hold
/// `layout.span(width, height)` bytes) as RGBA8, bottom row first.
pub fn unpack_rgba8(
    data: &[u8],
    layout: &Layout,
    width: usize,
    height: usize,
    format: ClientFormat,
    ty: ClientType,
) -> Vec<[u8; 4]> {
    let direct_bytes = ty == ClientType::Plain { bytes: 1, signed: false, float: false };
    if direct_bytes && format == ClientFormat::Rgba {
        // RGBA bytes are the texels already: one copy per row.
        let mut out = vec![[0u8; 4]; width * height];
        for row in 0..height {
            let start = layout.start + row * layout.row_stride;
            let src = &data[start..start + width * 4];
            // SAFETY: `[u8; 4]` has size 4 and alignment 1, and row `row`
            // of `out` holds `width` of them.
            let dst =
                unsafe { std::slice::from_raw_parts_mut(out.as_mut_ptr().add(row * width).cast::<u8>(), width * 4) };
            dst.copy_from_slice(src);
        }
        return out;
    }
    let data = swapped(data, layout, ty);
    groups(&data, layout, width, height)
        .map(|g| {
            if !direct_bytes {
                return group_rgba(g, format, ty).map(float_to_unorm8);
            }
            let b = |k: usize| g[k];
            match format {
                ClientFormat::Rgba => [b(0), b(1), b(2), b(3)],
                ClientFormat::Rgb => [b(0), b(1), b(2), 255],
                ClientFormat::Bgra => [b(2), b(1), b(0), b(3)],
                ClientFormat::Bgr => [b(2), b(1), b(0), 255],
                ClientFormat::Luminance => [b(0), b(0), b(0), 255],
                ClientFormat::LuminanceAlpha => [b(0), b(0), b(0), b(1)],
                ClientFormat::Alpha => [0, 0, 0, b(0)],
                ClientFormat::Red => [b(0), 0, 0, 255],
                ClientFormat::Green => [0, b(0), 0, 255],
                ClientFormat::Blue => [0, 0, b(0), 255],
                ClientFormat::Rg => [b(0), b(1), 0, 255],
            }
        })
        .collect()
}

/// Read a rectangle's groups as normalized RGBA in `f32` (no 8-bit rounding),
/// bottom row first: for depth values and pixel transfer.
pub fn unpack_rgba_f32(
    data: &[u8],
    layout: &Layout,
    width: usize,
    height: usize,
    format: ClientFormat,
    ty: ClientType,
) -> Vec<[f32; 4]> {
    let data = swapped(data, layout, ty);
    groups(&data, layout, width, height).map(|g| group_rgba(g, format, ty)).collect()
}

/// Read a rectangle of unnormalized integers (stencil indices), bottom row first.
pub fn unpack_indices(data: &[u8], layout: &Layout, width: usize, height: usize, ty: ClientType) -> Vec<i64> {
    let data = swapped(data, layout, ty);
    groups(&data, layout, width, height)
        .map(|g| match ty {
            ClientType::Plain { float: true, .. } => f32::from_bits(read_uint(&g[..4])) as i64,
            ClientType::Plain { bytes, signed: true, .. } => {
                let bits = bytes as u32 * 8;
                (((read_uint(&g[..bytes]) << (32 - bits)) as i32) >> (32 - bits)) as i64
            }
            ClientType::Plain { bytes, .. } | ClientType::Packed { bytes, .. } => read_uint(&g[..bytes]) as i64,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_aligned_to_the_unpack_alignment() {
        let ps = PixelStore::default();
        let ty = ClientType::from_gl(GL_UNSIGNED_BYTE).unwrap();
        let l = Layout::unpack(&ps, 3, ClientFormat::Rgb, ty);
        assert_eq!(l.row_stride, 12); // 9 bytes rounded up to 4
        assert_eq!(l.span(3, 2), 12 + 9);
    }

    #[test]
    fn packed_565_expands_to_eight_bits() {
        let ty = ClientType::from_gl(GL_UNSIGNED_SHORT_5_6_5).unwrap();
        let v: u16 = (31 << 11) | 16; // r = 31, g = 0, b = 16
        let px = unpack_rgba8(
            &v.to_ne_bytes(),
            &Layout { row_stride: 2, start: 0, group: 2, image_stride: 0, swap_bytes: false },
            1,
            1,
            ClientFormat::Rgb,
            ty,
        );
        assert_eq!(px[0], [255, 0, 132, 255]);
    }
}
