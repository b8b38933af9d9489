//! `gluBuild3DMipmaps` and `gluBuild3DMipmapLevels` as libGLU 9.0 builds a
//! 3-D chain from 8-bit data: an image whose sides are not powers of two
//! scaled to the nearest ones by its generic box filter (`scaleInternal3D`,
//! on 16-bit values, in `float`), then each level from the one before —
//! while the depth is above 1 the truncated mean of 2×2×2 blocks (of 2×2 or
//! pairs for a slice one texel wide or high: `halveImage3D`,
//! `halveImageSlice`), once it is 1 the 2-D halving of `gluBuild2DMipmaps`
//! (rounded 2×2 means, truncated pairs).
//!
//! The levels are libGLU's byte for byte under the default pixel-store
//! modes for images whose rows' bytes are multiples of the unpack alignment
//! (tests/c/glu_mipmap3d_check.c). Where libGLU misreads its own buffers
//! gerel builds the levels it means instead: libGLU uploads its tightly
//! packed levels under the program's unpack alignment (a level whose rows'
//! bytes are no multiple of it, as an RGB or luminance chain's small levels
//! at alignment 4, is read askew and past the end of its buffer); it writes
//! a scaled image under the *pack* modes and then reads it as tight; it
//! uploads an unscaled image, and reads a scaled one, without
//! `GL_UNPACK_ROW_LENGTH` and `GL_UNPACK_IMAGE_HEIGHT` (reset by then),
//! and its first halving of rows padded to the alignment steps by the
//! padding twice; after a level of odd width (`gluBuild3DMipmapLevels` of
//! a side that is no power of two) or two levels one texel high its row or
//! slice stride is stale. gerel reads the image as the unpack modes
//! describe it and halves and uploads tight levels in every case.

use super::consts::{GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY};
use super::mipmap::{self, nearest_power};
use super::scale::compute_log;
use crate::consts::*;
use crate::gl::Gl;
use crate::texture::MAX_3D_TEXTURE_SIZE;

/// A 3-D image of `c`-component 8-bit groups, tightly packed, slice after
/// slice of rows.
pub struct Volume {
    /// Width, height and depth.
    pub size: [usize; 3],
    /// Components a texel.
    pub c: usize,
    /// The texels' bytes.
    pub px: Vec<u8>,
}

impl Volume {
    fn at(&self, [x, y, z]: [usize; 3], k: usize) -> f64 {
        let [w, h, _] = self.size;
        self.px[((z * h + y) * w + x) * self.c + k] as f64
    }
}

/// The next level: `halveImage3D` / `halveImageSlice` while the depth is
/// above 1 (means in `double`, truncated as C's conversion to `GLubyte`
/// does), the 2-D halving once it is 1.
fn halve(v: &Volume) -> Volume {
    let [w, h, d] = v.size;
    if d == 1 {
        let next = mipmap::halve_2d(w, h, v.c, &v.px);
        return Volume { size: [(w / 2).max(1), (h / 2).max(1), 1], c: v.c, px: next };
    }
    // The axes a block spans: x and y unless the image is one texel wide or
    // high, always z.
    let (sx, sy) = (usize::from(w > 1), usize::from(h > 1));
    let size = [(w / 2).max(1), (h / 2).max(1), d / 2];
    let mut px = Vec::with_capacity(size[0] * size[1] * size[2] * v.c);
    for z in 0..size[2] {
        for y in 0..size[1] {
            for x in 0..size[0] {
                let (x0, y0, z0) = (x * (1 + sx), y * (1 + sy), 2 * z);
                for k in 0..v.c {
                    let mut total = 0.0;
                    let mut count = 0.0;
                    // libGLU's order: x, then y, then the next slice.
                    for dz in 0..2 {
                        for dy in 0..=sy {
                            for dx in 0..=sx {
                                total += v.at([x0 + dx, y0 + dy, z0 + dz], k);
                                count += 1.0;
                            }
                        }
                    }
                    px.push((total / count) as u8);
                }
            }
        }
    }
    Volume { size, c: v.c, px }
}

/// `gluScaleImage3D` of 8-bit data into 8-bit data: each value widened to
/// 16 bits (·257, colour indices as they are), `scaleInternal3D`'s box
/// filter with its `float` and `double` steps, narrowed back (>> 8).
fn scale(v: &Volume, out: [usize; 3], index: bool) -> Volume {
    let c = v.c;
    let [wi, hi, di] = v.size.map(|n| n as i32);
    // Each value widened as fillImage3D widens it (exact in float).
    let wide = |at: usize| if index { v.px[at] as f32 } else { (v.px[at] as u32 * 257) as f32 };
    // Per axis: the box's low and high ends of output texel `n`, as libGLU
    // computes them (the centre in double, stored as float).
    let box_of = |len_in: i32, len_out: usize, n: usize| -> (f32, f32) {
        let conv = len_in as f32 / len_out as f32;
        let centre = (conv as f64 * (n as f64 + 0.5)) as f32;
        if len_in as usize > len_out {
            let half = conv / 2.0;
            (centre - half, centre + half)
        } else {
            ((centre as f64 - 0.5) as f32, (centre as f64 + 0.5) as f32)
        }
    };
    // The pieces of [low, high) between integer coordinates: (index, share).
    let pieces = |low: f32, high: f32, len: i32| -> Vec<(usize, f32)> {
        let mut parts = Vec::new();
        let (mut p, mut int) = (low, (low as f64).floor() as i32);
        while p < high {
            let share = if high < (int + 1) as f32 { high - p } else { (int + 1) as f32 - p };
            parts.push((((int + len) % len) as usize, share));
            int += 1;
            p = int as f32;
        }
        parts
    };
    let [wo, ho, dout] = out;
    // Each axis's pieces for each output index, found once (they depend on
    // that axis alone).
    let axis = |len_in: i32, len_out: usize| -> Vec<Vec<(usize, f32)>> {
        (0..len_out)
            .map(|n| {
                let (low, high) = box_of(len_in, len_out, n);
                pieces(low, high, len_in)
            })
            .collect()
    };
    let (xss, yss, zss) = (axis(wi, wo), axis(hi, ho), axis(di, dout));
    let mut px = vec![0u8; wo * ho * dout * c];
    for (d, zs) in zss.iter().enumerate() {
        for (i, ys) in yss.iter().enumerate() {
            for (j, xs) in xss.iter().enumerate() {
                let mut totals = [0.0f32; 4];
                let mut volume = 0.0f32;
                for &(zi, zp) in zs {
                    for &(yi, yp) in ys {
                        for &(xi, xp) in xs {
                            let percent = xp * yp * zp;
                            volume += percent;
                            let at = (xi + yi * wi as usize + zi * (wi * hi) as usize) * c;
                            for (k, t) in totals.iter_mut().enumerate().take(c) {
                                *t += wide(at + k) * percent;
                            }
                        }
                    }
                }
                for (k, t) in totals.iter().enumerate().take(c) {
                    // To GLushort (truncating), then to the 8-bit type.
                    let value = ((*t as f64 + 0.5) / volume as f64) as u16;
                    px[((d * ho + i) * wo + j) * c + k] = if index { value as u8 } else { (value >> 8) as u8 };
                }
            }
        }
    }
    Volume { size: out, c, px }
}

/// libGLU's `closestFit3D`: the sides' nearest powers of two, halved
/// together until level 1 fits (the 3-D proxy libGLU asks at level 1, where
/// gerel takes sides up to half its largest).
fn closest_fit(size: [usize; 3]) -> [usize; 3] {
    let mut p = size.map(|n| nearest_power(n as u32) as usize);
    let level_1_max = (MAX_3D_TEXTURE_SIZE >> 1) as usize;
    while p.iter().any(|&n| (n / 2).max(1) > level_1_max) && p != [1, 1, 1] {
        p = p.map(|n| (n / 2).max(1));
    }
    p
}

/// The larger of the sides' logarithms (libGLU's level count; −1 for a side
/// that is no power of two).
fn log_levels(size: [usize; 3]) -> i32 {
    size.map(compute_log).into_iter().max().unwrap_or(0)
}

/// The checks libGLU's 3-D builders make, in its order (then gerel's: 8-bit
/// data only so far).
fn check(size: [i32; 3], format: u32, ty: u32) -> Result<(), i32> {
    super::scale::check_mipmap_args(format, ty)?;
    if size.iter().any(|&n| n < 1) || ty == GL_BITMAP || ty != GL_UNSIGNED_BYTE {
        return Err(if size.iter().any(|&n| n < 1) { GLU_INVALID_VALUE } else { GLU_INVALID_ENUM } as i32);
    }
    Ok(())
}

/// `gluBuild3DMipmaps` of `volume` (tightly packed, 8-bit, the sizes
/// checked by [`image`]): 0, or a GLU error.
pub fn build_3d_mipmaps(gl: &mut dyn Gl, target: u32, internal: i32, (format, ty): (u32, u32), volume: Volume) -> i32 {
    let fit = closest_fit(volume.size);
    let levels = log_levels(fit);
    build_levels(gl, target, internal, volume, fit, (format, ty), (0, 0, levels));
    0
}

/// `gluBuild3DMipmapLevels`: levels `base..=max` of the chain whose level
/// `user` is `volume` as given; 0 or a GLU error.
pub fn build_3d_mipmap_levels(
    gl: &mut dyn Gl,
    target: u32,
    internal: i32,
    (format, ty): (u32, u32),
    (user, base, max): (i32, i32, i32),
    volume: Volume,
) -> i32 {
    // isLegalLevels, over libGLU's count.
    let Some(levels) = log_levels(volume.size).checked_add(user) else { return GLU_INVALID_VALUE as i32 };
    if base < 0 || base < user || max < base || levels < max {
        return GLU_INVALID_VALUE as i32;
    }
    let size = volume.size;
    build_levels(gl, target, internal, volume, size, (format, ty), (user, base, max));
    0
}

/// Where the client image's texels lie under the unpack modes `[alignment,
/// row length, skip rows, skip pixels, image height, skip images]`: the
/// first texel's byte, and the bytes from a row to the next and from a
/// slice to the next.
/// `None` when the sizes do not fit in memory's addresses.
fn layout([w, h, _]: [usize; 3], c: usize, modes: [i32; 6]) -> Option<(usize, usize, usize)> {
    let [alignment, row_length, skip_rows, skip_pixels, image_height, skip_images] = modes.map(|m| m.max(0) as usize);
    let row =
        (if row_length > 0 { row_length } else { w }).checked_mul(c)?.checked_next_multiple_of(alignment.max(1))?;
    let slice = if image_height > 0 { image_height } else { h }.checked_mul(row)?;
    let start =
        skip_images.checked_mul(slice)?.checked_add(skip_rows.checked_mul(row)?)?.checked_add(skip_pixels * c)?;
    Some((start, row, slice))
}

/// Bytes of client memory [`image`] reads for these arguments, from the
/// caller's pointer (0 when they are refused before any is read, or when
/// they describe more than memory can hold: [`image`] refuses them then).
pub fn client_bytes(size: [i32; 3], (format, ty): (u32, u32), modes: [i32; 6]) -> usize {
    let Ok(()) = check(size, format, ty) else { return 0 };
    let Some(c) = super::scale::format_components(format) else { return 0 };
    let [w, h, d] = size.map(|n| n as usize);
    let end = |(start, row, slice): (usize, usize, usize)| {
        let last = (d - 1).checked_mul(slice)?.checked_add((h - 1).checked_mul(row)?)?;
        start.checked_add(last)?.checked_add(w * c).filter(|&n| n <= isize::MAX as usize)
    };
    layout([w, h, d], c, modes).and_then(end).unwrap_or(0)
}

/// The volume a 3-D builder is given, read from `client` (the caller's
/// bytes from its pointer, [`client_bytes`] of them) under the unpack
/// `modes` (see [`layout`]), or the GLU error its arguments give (libGLU's
/// checks, in its order; a short image: `GLU_INVALID_VALUE`).
pub fn image(size: [i32; 3], (format, ty): (u32, u32), modes: [i32; 6], client: &[u8]) -> Result<Volume, i32> {
    check(size, format, ty)?;
    let c = super::scale::format_components(format).ok_or(GLU_INVALID_ENUM as i32)?;
    let size = size.map(|n| n as usize);
    let out_of_memory = GLU_OUT_OF_MEMORY as i32;
    let (start, row, slice) = layout(size, c, modes).ok_or(out_of_memory)?;
    let [w, h, d] = size;
    let bytes = w.checked_mul(h).and_then(|n| n.checked_mul(d)).and_then(|n| n.checked_mul(c)).ok_or(out_of_memory)?;
    let mut px = Vec::new();
    px.try_reserve_exact(bytes).map_err(|_| out_of_memory)?;
    for z in 0..d {
        for y in 0..h {
            let from = start + z * slice + y * row;
            px.extend_from_slice(client.get(from..from + w * c).ok_or(GLU_INVALID_VALUE as i32)?);
        }
    }
    Ok(Volume { size, c, px })
}

/// `gluBuild3DMipmapLevelsCore` for 8-bit data: `volume` scaled to `fit`
/// (when it is not that size), then halved level after level from level
/// `user` to libGLU's last (`user` plus the largest side's log₂), the
/// levels `base..=max` uploaded.
fn build_levels(
    gl: &mut dyn Gl,
    target: u32,
    internal: i32,
    volume: Volume,
    fit: [usize; 3],
    (format, ty): (u32, u32),
    (user, base, max): (i32, i32, i32),
) {
    let last = log_levels(fit) + user;
    let index = format == GL_COLOR_INDEX;
    let mut level_image = if volume.size == fit { volume } else { scale(&volume, fit, index) };
    for level in user..=last {
        if level > user {
            level_image = halve(&level_image);
        }
        if (base..=max).contains(&level) {
            let size = level_image.size.map(|n| n as i32);
            gl.tex_image_3d(target, level, internal, size, format, ty, &level_image.px);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_of_eight_truncate_and_slices_take_their_axes() {
        let cube = Volume { size: [2, 2, 2], c: 1, px: vec![1, 2, 2, 2, 2, 2, 2, 2] };
        assert_eq!(halve(&cube).px, vec![1]); // 15 / 8, truncated
        let column = Volume { size: [1, 1, 2], c: 1, px: vec![1, 2] };
        assert_eq!(halve(&column).px, vec![1]);
        let slab = Volume { size: [2, 1, 2], c: 1, px: vec![0, 1, 1, 1] };
        assert_eq!((halve(&slab).size, halve(&slab).px), ([1, 1, 1], vec![0]));
        // Depth 1: the 2-D halving, which rounds.
        let flat = Volume { size: [2, 2, 1], c: 1, px: vec![1, 2, 2, 2] };
        assert_eq!(halve(&flat).px, vec![2]);
    }

    #[test]
    fn the_fit_halves_every_side_until_level_1_fits() {
        // 400 rounds to 512, whose level 1 (256) is over gerel's 128 there.
        assert_eq!(closest_fit([400, 4, 4]), [256, 2, 2]);
        assert_eq!(closest_fit([5, 3, 7]), [4, 4, 8]);
        assert_eq!(closest_fit([1, 1, 1]), [1, 1, 1]);
    }

    #[test]
    fn images_larger_than_memory_are_refused_not_read() {
        let huge = [i32::MAX, i32::MAX, i32::MAX];
        let modes = [4, 0, 0, 0, 0, 0];
        assert_eq!(client_bytes(huge, (GL_RGBA, GL_UNSIGNED_BYTE), modes), 0);
        assert_eq!(image(huge, (GL_RGBA, GL_UNSIGNED_BYTE), modes, &[]).err(), Some(GLU_OUT_OF_MEMORY as i32));
        let skips = [4, 0, i32::MAX, i32::MAX, i32::MAX, i32::MAX];
        assert_eq!(client_bytes([2, 2, 2], (GL_RGBA, GL_UNSIGNED_BYTE), skips), 0);
        // A short image is the caller's error.
        assert_eq!(
            image([2, 2, 2], (GL_RGBA, GL_UNSIGNED_BYTE), modes, &[0; 31]).err(),
            Some(GLU_INVALID_VALUE as i32)
        );
    }

    #[test]
    fn scaling_to_the_same_size_keeps_the_texels() {
        let v = Volume { size: [3, 2, 2], c: 2, px: (0..24).map(|i| (i * 10) as u8).collect() };
        assert_eq!(scale(&v, [3, 2, 2], false).px, v.px);
    }
}
