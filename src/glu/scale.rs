//! `gluScaleImage` as libGLU 9.0 does it, for every format and type it
//! takes: the client image read under the unpack modes into 16-bit
//! components (`fill_image`), scaled by the area-weighted box filter of
//! `scale_internal` (or 2×2 means when exactly halved), and written back
//! under the pack modes (`empty_image`) — with libGLU's own conversions,
//! approximations included (a signed byte is multiplied by 516, a packed
//! pixel's "swapped" read reads it unswapped), so the bytes are libGLU's.

use super::consts::{GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE};
use crate::consts::*;
use crate::gl::Gl;

/// One direction's pixel-store modes, in `retrieveStoreModes`' terms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StoreModes {
    /// `GL_*_ALIGNMENT`: each row starts on a multiple of it.
    pub alignment: i32,
    /// `GL_*_ROW_LENGTH`: groups a row holds (0: the image's width).
    pub row_length: i32,
    /// `GL_*_SKIP_ROWS`
    pub skip_rows: i32,
    /// `GL_*_SKIP_PIXELS`
    pub skip_pixels: i32,
    /// `GL_*_LSB_FIRST` (bitmaps).
    pub lsb_first: bool,
    /// `GL_*_SWAP_BYTES`
    pub swap_bytes: bool,
}

impl StoreModes {
    /// From `[alignment, row length, skip rows, skip pixels, lsb first,
    /// swap bytes]` as `glGetIntegerv` reads them.
    pub fn from_gl(v: [i32; 6]) -> StoreModes {
        StoreModes {
            alignment: v[0].max(1),
            row_length: v[1],
            skip_rows: v[2].max(0),
            skip_pixels: v[3].max(0),
            lsb_first: v[4] != 0,
            swap_bytes: v[5] != 0,
        }
    }
}

/// A packed-pixel type's fields, in component order: (mask, shift,
/// largest value, whether `shove*` multiplies by it as a `double`).
struct Packed {
    bytes: usize,
    fields: &'static [(u32, u32, u32, bool)],
}

/// libGLU's `extract*`/`shove*` pairs, field by field (`shove233rev` and
/// `shove565rev` multiply by `7.0`, `31.0`, …; the others by integers; the
/// 1-bit alphas by nothing, which is a multiplication by 1).
fn packed(ty: u32) -> Option<Packed> {
    const F332: &[(u32, u32, u32, bool)] = &[(0xe0, 5, 7, false), (0x1c, 2, 7, false), (0x03, 0, 3, false)];
    const F233: &[(u32, u32, u32, bool)] = &[(0x07, 0, 7, true), (0x38, 3, 7, true), (0xc0, 6, 3, true)];
    const F565: &[(u32, u32, u32, bool)] = &[(0xf800, 11, 31, false), (0x07e0, 5, 63, false), (0x001f, 0, 31, false)];
    const F565R: &[(u32, u32, u32, bool)] = &[(0x001f, 0, 31, true), (0x07e0, 5, 63, true), (0xf800, 11, 31, true)];
    const F4444: &[(u32, u32, u32, bool)] =
        &[(0xf000, 12, 15, false), (0x0f00, 8, 15, false), (0x00f0, 4, 15, false), (0x000f, 0, 15, false)];
    const F4444R: &[(u32, u32, u32, bool)] =
        &[(0x000f, 0, 15, false), (0x00f0, 4, 15, false), (0x0f00, 8, 15, false), (0xf000, 12, 15, false)];
    const F5551: &[(u32, u32, u32, bool)] =
        &[(0xf800, 11, 31, false), (0x07c0, 6, 31, false), (0x003e, 1, 31, false), (0x0001, 0, 1, false)];
    const F1555R: &[(u32, u32, u32, bool)] =
        &[(0x001f, 0, 31, false), (0x03e0, 5, 31, false), (0x7c00, 10, 31, false), (0x8000, 15, 1, false)];
    const F8888: &[(u32, u32, u32, bool)] = &[
        (0xff00_0000, 24, 255, false),
        (0x00ff_0000, 16, 255, false),
        (0x0000_ff00, 8, 255, false),
        (0x0000_00ff, 0, 255, false),
    ];
    const F8888R: &[(u32, u32, u32, bool)] = &[
        (0x0000_00ff, 0, 255, false),
        (0x0000_ff00, 8, 255, false),
        (0x00ff_0000, 16, 255, false),
        (0xff00_0000, 24, 255, false),
    ];
    const F1010102: &[(u32, u32, u32, bool)] = &[
        (0xffc0_0000, 22, 1023, false),
        (0x003f_f000, 12, 1023, false),
        (0x0000_0ffc, 2, 1023, false),
        (0x0000_0003, 0, 3, false),
    ];
    const F2101010R: &[(u32, u32, u32, bool)] = &[
        (0x0000_03ff, 0, 1023, false),
        (0x000f_fc00, 10, 1023, false),
        (0x3ff0_0000, 20, 1023, false),
        (0xc000_0000, 30, 3, false),
    ];
    let (bytes, fields) = match ty {
        GL_UNSIGNED_BYTE_3_3_2 => (1, F332),
        GL_UNSIGNED_BYTE_2_3_3_REV => (1, F233),
        GL_UNSIGNED_SHORT_5_6_5 => (2, F565),
        GL_UNSIGNED_SHORT_5_6_5_REV => (2, F565R),
        GL_UNSIGNED_SHORT_4_4_4_4 => (2, F4444),
        GL_UNSIGNED_SHORT_4_4_4_4_REV => (2, F4444R),
        GL_UNSIGNED_SHORT_5_5_5_1 => (2, F5551),
        GL_UNSIGNED_SHORT_1_5_5_5_REV => (2, F1555R),
        GL_UNSIGNED_INT_8_8_8_8 => (4, F8888),
        GL_UNSIGNED_INT_8_8_8_8_REV => (4, F8888R),
        GL_UNSIGNED_INT_10_10_10_2 => (4, F1010102),
        GL_UNSIGNED_INT_2_10_10_10_REV => (4, F2101010R),
        _ => return None,
    };
    Some(Packed { bytes, fields })
}

/// Bytes of one element of a non-packed, non-bitmap type.
fn plain_size(ty: u32) -> Option<usize> {
    Some(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
        _ => return None,
    })
}

/// `elements_per_group(format, 0)`, for a legal format (`legalFormat`).
pub(super) fn format_components(format: u32) -> Option<usize> {
    Some(match format {
        GL_RGB | GL_BGR => 3,
        GL_LUMINANCE_ALPHA => 2,
        GL_RGBA | GL_BGRA => 4,
        GL_COLOR_INDEX | GL_STENCIL_INDEX | GL_DEPTH_COMPONENT | GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA
        | GL_LUMINANCE => 1,
        _ => return None,
    })
}

/// `isLegalFormatForPackedPixelType`.
fn packed_fits(format: u32, ty: u32) -> bool {
    match packed(ty) {
        None => true,
        Some(p) if p.fields.len() == 3 => format == GL_RGB,
        Some(_) => format == GL_RGBA || format == GL_BGRA,
    }
}

/// How rows of `width` groups of `format`/`ty` lie in client memory under
/// `modes`: (first byte, row stride, bytes a row reads, bit offset of a
/// bitmap row's first element).
fn layout(modes: &StoreModes, width: usize, format: u32, ty: u32) -> (usize, usize, usize, usize) {
    let groups_per_line = if modes.row_length > 0 { modes.row_length as usize } else { width };
    let align = modes.alignment as usize;
    let pad = |row: usize| row.next_multiple_of(align);
    let components = if packed(ty).is_some() { 1 } else { format_components(format).unwrap_or(1) };
    if ty == GL_BITMAP {
        let rowsize = pad((groups_per_line * components).div_ceil(8));
        let start = modes.skip_rows as usize * rowsize + modes.skip_pixels as usize * components / 8;
        let bit = modes.skip_pixels as usize * components % 8;
        return (start, rowsize, (bit + width * components).div_ceil(8), bit);
    }
    let element = packed(ty).map_or_else(|| plain_size(ty).unwrap_or(1), |p| p.bytes);
    let group = element * components;
    let rowsize = pad(groups_per_line * group);
    let start = modes.skip_rows as usize * rowsize + modes.skip_pixels as usize * group;
    (start, rowsize, width * group, 0)
}

/// Bytes of client memory an image of this shape touches under `modes`
/// (from its start pointer), for `width`, `height` ≥ 1.
pub fn client_bytes(modes: &StoreModes, width: usize, height: usize, format: u32, ty: u32) -> usize {
    let (start, rowsize, row_bytes, _) = layout(modes, width, format, ty);
    start + (height - 1) * rowsize + row_bytes
}

/// The rows of a (non-bitmap) image under `modes`, each as many bytes as it
/// reads, one after another: the image tightly packed, unconverted. `data`
/// holds its [`client_bytes`].
pub fn tight_rows(modes: &StoreModes, width: usize, height: usize, format: u32, ty: u32, data: &[u8]) -> Vec<u8> {
    let (start, rowsize, row_bytes, _) = layout(modes, width, format, ty);
    (0..height).flat_map(|row| &data[start + row * rowsize..][..row_bytes]).copied().collect()
}

/// C's float-to-integer conversion as x86-64 does it (`cvttss2si`): out of
/// range or NaN gives `i32::MIN`, where Rust's `as` would saturate.
fn x86_f32_to_i32(f: f32) -> i32 {
    if f.is_nan() || !(-2_147_483_648.0..2_147_483_648.0).contains(&f) { i32::MIN } else { f as i32 }
}

fn read_u16(b: &[u8], swap: bool) -> u16 {
    if swap { u16::from_be_bytes([b[0], b[1]]) } else { u16::from_le_bytes([b[0], b[1]]) }
}

fn read_u32(b: &[u8], swap: bool) -> u32 {
    let a = [b[0], b[1], b[2], b[3]];
    if swap { u32::from_be_bytes(a) } else { u32::from_le_bytes(a) }
}

/// An element of `b.len()` bytes (1, 2 or 4) holding the low bits of `v`,
/// in the host's (little-endian) order or, with `swap`, reversed.
fn write_element(b: &mut [u8], v: u32, swap: bool) {
    match b.len() {
        1 => b[0] = v as u8,
        2 if swap => b.copy_from_slice(&(v as u16).to_be_bytes()),
        2 => b.copy_from_slice(&(v as u16).to_le_bytes()),
        _ if swap => b.copy_from_slice(&v.to_be_bytes()),
        _ => b.copy_from_slice(&v.to_le_bytes()),
    }
}

/// `fill_image`: the client image into 16-bit components.
fn fill_image(modes: &StoreModes, width: usize, height: usize, format: u32, ty: u32, data: &[u8]) -> Vec<u16> {
    let index = matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX);
    let (start, rowsize, _, first_bit) = layout(modes, width, format, ty);
    let components = format_components(format).unwrap_or(1);
    let mut out = Vec::with_capacity(width * height * components);
    for row in 0..height {
        let line = &data[start + row * rowsize..];
        if ty == GL_BITMAP {
            for e in 0..width * components {
                let (byte, bit) = ((first_bit + e) / 8, (first_bit + e) % 8);
                let set = line[byte] & if modes.lsb_first { 1 << bit } else { 0x80 >> bit } != 0;
                out.push(if !set {
                    0
                } else if index {
                    1
                } else {
                    65535
                });
            }
        } else if let Some(p) = packed(ty) {
            for g in 0..width {
                let b = &line[g * p.bytes..];
                // libGLU's __GLU_SWAP_*_BYTES reads little-endian: no swap.
                let v = match p.bytes {
                    1 => b[0] as u32,
                    2 => read_u16(b, false) as u32,
                    _ => read_u32(b, false),
                };
                for &(mask, shift, max, _) in p.fields {
                    let f = (((v & mask) >> shift) as f32 as f64 / max as f64) as f32;
                    out.push(x86_f32_to_i32(f * 65535.0) as u16);
                }
            }
        } else {
            let size = plain_size(ty).unwrap_or(1);
            let swap = modes.swap_bytes && size > 1;
            for e in 0..width * components {
                let b = &line[e * size..];
                out.push(match ty {
                    GL_UNSIGNED_BYTE if index => b[0] as u16,
                    GL_UNSIGNED_BYTE => b[0] as u16 * 257,
                    GL_BYTE if index => b[0] as i8 as u16,
                    GL_BYTE => (b[0] as i8 as i32 * 516) as u16, // "rough approx"
                    GL_UNSIGNED_SHORT => read_u16(b, swap),
                    GL_SHORT if index => read_u16(b, swap),
                    GL_SHORT => (read_u16(b, swap) as i16 as i32 * 2) as u16,
                    GL_UNSIGNED_INT if index => read_u32(b, swap) as u16,
                    GL_UNSIGNED_INT => (read_u32(b, swap) >> 16) as u16,
                    GL_INT if index => read_u32(b, swap) as u16,
                    GL_INT => ((read_u32(b, swap) as i32) >> 15) as u16,
                    // GL_FLOAT
                    _ => {
                        let f = f32::from_bits(read_u32(b, swap));
                        x86_f32_to_i32(if index { f } else { 65535.0 * f }) as u16
                    }
                });
            }
        }
    }
    out
}

/// `empty_image`: 16-bit components out to the client image.
fn empty_image(modes: &StoreModes, width: usize, height: usize, format: u32, ty: u32, image: &[u16], data: &mut [u8]) {
    let index = matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX);
    let (start, rowsize, _, first_bit) = layout(modes, width, format, ty);
    let components = format_components(format).unwrap_or(1);
    let mut values = image.iter().copied();
    let mut next = || values.next().unwrap_or(0);
    for row in 0..height {
        let line = &mut data[start + row * rowsize..];
        if ty == GL_BITMAP {
            for e in 0..width * components {
                let v = next();
                let set = if index { v & 1 == 1 } else { v > 32767 };
                let (byte, bit) = ((first_bit + e) / 8, (first_bit + e) % 8);
                let mask = if modes.lsb_first { 1u8 << bit } else { 0x80 >> bit };
                line[byte] = if set { line[byte] | mask } else { line[byte] & !mask };
            }
        } else if let Some(p) = packed(ty) {
            let swap = modes.swap_bytes && p.bytes > 1;
            for g in 0..width {
                let mut v = 0u32;
                for &(mask, shift, max, double) in p.fields {
                    let s = (next() as f64 / 65535.0) as f32;
                    let scaled = if double { s as f64 * max as f64 } else { (s * max as f32) as f64 };
                    // Converted to the pixel's own width, then shifted and masked.
                    let field = (scaled + 0.5) as u32;
                    let field = match p.bytes {
                        1 => field as u8 as u32,
                        2 => field as u16 as u32,
                        _ => field,
                    };
                    v |= (field << shift) & mask;
                }
                write_element(&mut line[g * p.bytes..(g + 1) * p.bytes], v, swap);
            }
        } else {
            let size = plain_size(ty).unwrap_or(1);
            let swap = modes.swap_bytes && size > 1;
            for e in 0..width * components {
                let v = next();
                let b = &mut line[e * size..(e + 1) * size];
                let bits: u32 = match ty {
                    GL_UNSIGNED_BYTE if index => v as u8 as u32,
                    GL_UNSIGNED_BYTE => (v >> 8) as u32,
                    GL_BYTE if index => v as u8 as u32,
                    GL_BYTE => (v >> 9) as u32,
                    GL_UNSIGNED_SHORT => v as u32,
                    GL_SHORT if index => v as u32,
                    GL_SHORT => (v >> 1) as u32,
                    GL_UNSIGNED_INT if index => v as u32,
                    GL_UNSIGNED_INT => (v as u32).wrapping_mul(65537),
                    GL_INT if index => v as u32,
                    GL_INT => (v as u32).wrapping_mul(65537) / 2,
                    GL_FLOAT if index => (v as f32).to_bits(),
                    // GL_FLOAT
                    _ => (v as f32 / 65535.0).to_bits(),
                };
                write_element(b, bits, swap);
            }
        }
    }
}

/// `halveImage`: the rounded mean of each 2×2 block (the width and height
/// are even here).
fn halve(c: usize, w: usize, h: usize, data: &[u16]) -> Vec<u16> {
    let mut out = Vec::with_capacity(w / 2 * (h / 2) * c);
    for y in 0..h / 2 {
        for x in 0..w / 2 {
            for k in 0..c {
                let at = |dx: usize, dy: usize| data[((2 * y + dy) * w + 2 * x + dx) * c + k] as u32;
                out.push(((at(0, 0) + at(1, 0) + at(0, 1) + at(1, 1) + 2) / 4) as u16);
            }
        }
    }
    out
}

/// `scale_internal`: each output group the area-weighted mean of the input
/// box it covers (wrapping around the edges, as libGLU indexes), in `float`
/// with libGLU's mixture of `double` constants.
fn scale_internal(c: usize, (wi, hi): (usize, usize), data: &[u16], (wo, ho): (usize, usize)) -> Vec<u16> {
    if wi == wo * 2 && hi == ho * 2 {
        return halve(c, wi, hi, data);
    }
    let convy = hi as f32 / ho as f32;
    let convx = wi as f32 / wo as f32;
    let (halfconvx, halfconvy) = (convx / 2.0, convy / 2.0);
    let mut out = vec![0u16; wo * ho * c];
    // The box's side along one axis for output index i: (low, high).
    let bounds = |i: usize, conv: f32, half: f32, shrinking: bool| {
        let centre = (conv as f64 * (i as f64 + 0.5)) as f32;
        if shrinking {
            (centre - half, centre + half)
        } else {
            ((centre as f64 - 0.5) as f32, (centre as f64 + 0.5) as f32)
        }
    };
    for i in 0..ho {
        let (lowy, highy) = bounds(i, convy, halfconvy, hi > ho);
        for j in 0..wo {
            let (lowx, highx) = bounds(j, convx, halfconvx, wi > wo);
            let mut totals = [0.0f32; 4];
            let mut area = 0.0f32;
            let mut y = lowy;
            let mut yint = (y as f64).floor() as i64;
            while y < highy {
                let yindex = (yint + hi as i64).rem_euclid(hi as i64) as usize;
                let ypercent = if highy < (yint + 1) as f32 { highy - y } else { (yint + 1) as f32 - y };
                let mut x = lowx;
                let mut xint = (x as f64).floor() as i64;
                while x < highx {
                    let xindex = (xint + wi as i64).rem_euclid(wi as i64) as usize;
                    let xpercent = if highx < (xint + 1) as f32 { highx - x } else { (xint + 1) as f32 - x };
                    let percent = xpercent * ypercent;
                    area += percent;
                    let at = (xindex + yindex * wi) * c;
                    for k in 0..c {
                        totals[k] += data[at + k] as f32 * percent;
                    }
                    xint += 1;
                    x = xint as f32;
                }
                yint += 1;
                y = yint as f32;
            }
            let at = (j + i * wo) * c;
            for k in 0..c {
                // (totals + 0.5) / area in double, converted as C converts
                // a double to an unsigned short (truncated; wrapped on x86).
                let v = (totals[k] as f64 + 0.5) / area as f64;
                out[at + k] = if v.is_nan() || v.abs() >= 2_147_483_648.0 { 0 } else { v as i64 as u16 };
            }
        }
    }
    out
}

/// `gluScaleImage`'s checks, in libGLU's order: 0 when there is nothing to
/// do (a zero size), else `Ok(())` or a GLU error.
pub fn check(format: u32, sizes: [i32; 4], typein: u32, typeout: u32) -> Result<bool, i32> {
    if sizes.contains(&0) {
        return Ok(false);
    }
    if sizes.iter().any(|&s| s < 0) {
        return Err(GLU_INVALID_VALUE as i32);
    }
    let legal_type = |t: u32| t == GL_BITMAP || plain_size(t).is_some() || packed(t).is_some();
    if format_components(format).is_none() || !legal_type(typein) || !legal_type(typeout) {
        return Err(GLU_INVALID_ENUM as i32);
    }
    if !packed_fits(format, typein) || !packed_fits(format, typeout) {
        return Err(GLU_INVALID_OPERATION as i32);
    }
    Ok(true)
}

/// `gluScaleImage` on checked arguments ([`check`] said there is work):
/// `input` holds the [`client_bytes`] of the source under `unpack`,
/// `output` those of the destination under `pack`.
#[allow(clippy::too_many_arguments)]
pub fn scale_image(
    (unpack, pack): (&StoreModes, &StoreModes),
    format: u32,
    (wi, hi): (usize, usize),
    typein: u32,
    input: &[u8],
    (wo, ho): (usize, usize),
    typeout: u32,
    output: &mut [u8],
) {
    let before = fill_image(unpack, wi, hi, format, typein, input);
    let c = format_components(format).unwrap_or(1);
    let after = scale_internal(c, (wi, hi), &before, (wo, ho));
    empty_image(pack, wo, ho, format, typeout, &after, output);
}

/// `checkMipmapArgs`: libGLU's checks of a mipmap builder's format and type.
pub fn check_mipmap_args(format: u32, ty: u32) -> Result<(), i32> {
    let legal_type = ty == GL_BITMAP || plain_size(ty).is_some() || packed(ty).is_some();
    if format_components(format).is_none() || !legal_type || format == GL_STENCIL_INDEX {
        return Err(GLU_INVALID_ENUM as i32);
    }
    if !packed_fits(format, ty) {
        return Err(GLU_INVALID_OPERATION as i32);
    }
    Ok(())
}

/// `gluBuild1DMipmaps` on checked arguments: the row's nearest power of two
/// that fits (`closestFit`), then every level down to 1.
pub fn build_1d_mipmaps(
    gl: &mut dyn Gl,
    target: u32,
    internal: i32,
    width: usize,
    (format, ty): (u32, u32),
    unpack: &StoreModes,
    data: &[u8],
) {
    let (pow2, _) = super::mipmap::closest_fit(width, 1);
    let levels = compute_log(pow2);
    build_1d_levels_core(gl, target, internal, (width, pow2), (format, ty), (0, 0, levels), unpack, data);
}

/// `computeLog`: log₂ of a power of two, else -1.
pub(super) fn compute_log(value: usize) -> i32 {
    if value.is_power_of_two() { value.trailing_zeros() as i32 } else { -1 }
}

/// `gluBuild1DMipmapLevels`' level check (`isLegalLevels`), then the build:
/// `Err` with a GLU error, or the levels uploaded.
#[allow(clippy::too_many_arguments)]
pub fn build_1d_mipmap_levels(
    gl: &mut dyn Gl,
    target: u32,
    internal: i32,
    width: usize,
    (format, ty): (u32, u32),
    (user, base, max): (i32, i32, i32),
    unpack: &StoreModes,
    data: &[u8],
) -> Result<(), i32> {
    let total = compute_log(width) + user;
    if base < 0 || base < user || max < base || total < max {
        return Err(GLU_INVALID_VALUE as i32);
    }
    build_1d_levels_core(gl, target, internal, (width, width), (format, ty), (user, base, max), unpack, data);
    Ok(())
}

/// `gluBuild1DMipmapLevelsCore`: the row read into 16-bit components, each
/// level scaled from the last by the box filter (a 1-row image never takes
/// the exact-halving path) and uploaded as `GL_UNSIGNED_SHORT` data.
#[allow(clippy::too_many_arguments)]
pub fn build_1d_levels_core(
    gl: &mut dyn Gl,
    target: u32,
    internal: i32,
    (width, width_pow2): (usize, usize),
    (format, ty): (u32, u32),
    (user, base, max): (i32, i32, i32),
    unpack: &StoreModes,
    data: &[u8],
) {
    let group = format_components(format).unwrap_or(1);
    // `elements_per_group(format, type)`: 1 for a packed type, whose groups
    // libGLU then scales as if they had one component (the rest of each
    // scaled level is memory it never wrote; zeros here).
    let scaled_components = if packed(ty).is_some() { 1 } else { group };
    let mut image = fill_image(unpack, width, 1, format, ty, data);
    let (mut image_width, mut new_width) = (width, width_pow2);
    let levels = compute_log(width_pow2) + user;
    for level in user..=levels {
        if image_width != new_width {
            image = scale_internal(scaled_components, (image_width, 1), &image, (new_width, 1));
            image.resize(new_width * group, 0);
            image_width = new_width;
        }
        if (base..=max).contains(&level) {
            let bytes: Vec<u8> = image.iter().flat_map(|v| v.to_le_bytes()).collect();
            gl.tex_image_2d(target, level, internal, image_width as i32, 1, format, GL_UNSIGNED_SHORT, &bytes);
        }
        if new_width > 1 {
            new_width /= 2;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TIGHT: StoreModes =
        StoreModes { alignment: 1, row_length: 0, skip_rows: 0, skip_pixels: 0, lsb_first: false, swap_bytes: false };

    fn scale(format: u32, wi: usize, hi: usize, ty: u32, input: &[u8], wo: usize, ho: usize) -> Vec<u8> {
        let mut out = vec![0u8; client_bytes(&TIGHT, wo, ho, format, ty)];
        scale_image((&TIGHT, &TIGHT), format, (wi, hi), ty, input, (wo, ho), ty, &mut out);
        out
    }

    #[test]
    fn halving_takes_rounded_block_means() {
        // 16-bit intermediates: 1·257, 2·257, … averaged with +2, then >> 8.
        let out = scale(GL_LUMINANCE, 2, 2, GL_UNSIGNED_BYTE, &[1, 2, 2, 2], 1, 1);
        assert_eq!(out, [(((257 + 514 * 3 + 2) / 4) >> 8) as u8]);
    }

    #[test]
    fn enlarging_wraps_around_the_edges_as_libglu_indexes() {
        // Output 0's box is x in [-0.25, 0.75]: a quarter of it wraps to the
        // last input pixel (65535), so (0.25·65535 + 0.5) / 1 = 16384, >> 8.
        let out = scale(GL_LUMINANCE, 2, 1, GL_UNSIGNED_BYTE, &[0, 255], 4, 1);
        assert_eq!(out.len(), 4);
        assert_eq!(out[0], 64);
        assert_eq!(out[3], 191);
    }

    #[test]
    fn store_modes_place_the_rows() {
        let modes = StoreModes { alignment: 4, row_length: 5, skip_rows: 1, skip_pixels: 2, ..TIGHT };
        // 5 RGB groups a row = 15 bytes, padded to 16; start 16 + 2·3.
        assert_eq!(layout(&modes, 2, GL_RGB, GL_UNSIGNED_BYTE), (22, 16, 6, 0));
        assert_eq!(client_bytes(&modes, 2, 2, GL_RGB, GL_UNSIGNED_BYTE), 22 + 16 + 6);
    }

    #[test]
    fn bad_arguments_get_libglus_errors() {
        assert_eq!(check(GL_RGB, [0, 4, 4, 4], GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE), Ok(false));
        assert_eq!(check(GL_RGB, [-1, 4, 4, 4], GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE), Err(GLU_INVALID_VALUE as i32));
        assert_eq!(check(GL_RGB, [4; 4], GL_DOUBLE, GL_UNSIGNED_BYTE), Err(GLU_INVALID_ENUM as i32));
        assert_eq!(
            check(GL_RGBA, [4; 4], GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_BYTE),
            Err(GLU_INVALID_OPERATION as i32)
        );
        assert_eq!(check(GL_RGB, [4; 4], GL_UNSIGNED_SHORT_5_6_5, GL_FLOAT), Ok(true));
    }
}
