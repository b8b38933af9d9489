//! `gluBuild2DMipmaps` as libGLU 9.0 builds a mipmap chain from 8-bit data:
//! the image scaled to the nearest powers of two by its area-weighted box
//! filter (`scale_internal_ubyte`, in `float`, truncated), then each level
//! the rounded mean of 2×2 blocks (`(a + b + c + d + 2) / 4`), or the
//! truncated mean of pairs once one side is 1 (`(a + b) / 2`).

use super::consts::{GLU_INVALID_ENUM, GLU_INVALID_VALUE};
use super::scale::compute_log;
use crate::consts::*;
use crate::gl::Gl;
use crate::texture::MAX_TEXTURE_SIZE;

/// libGLU's `nearestPower`: the power of two nearest below, or above when
/// the two leading bits are set.
pub(super) fn nearest_power(value: u32) -> u32 {
    let (mut v, mut i) = (value, 1u32);
    loop {
        match v {
            0 | 1 => return i,
            3 => return i * 4,
            _ => {
                v >>= 1;
                i *= 2;
            }
        }
    }
}

/// libGLU's `closestFit`: the sizes' nearest powers of two, halved together
/// until level 1 fits (the proxy texture libGLU asks at level 1, where gerel
/// takes sides up to half its largest, as at every level `l` up to
/// `GL_MAX_TEXTURE_SIZE >> l`).
pub(super) fn closest_fit(width: usize, height: usize) -> (usize, usize) {
    let (mut pw, mut ph) = (nearest_power(width as u32) as usize, nearest_power(height as u32) as usize);
    let level_1_max = (MAX_TEXTURE_SIZE >> 1) as usize;
    while (pw > 1 || ph > 1) && ((pw / 2).max(1) > level_1_max || (ph / 2).max(1) > level_1_max) {
        pw = (pw / 2).max(1);
        ph = (ph / 2).max(1);
    }
    (pw, ph)
}

/// An image of `c`-component 8-bit groups, tightly packed.
struct Image {
    w: usize,
    h: usize,
    c: usize,
    px: Vec<u8>,
}

impl Image {
    fn at(&self, x: usize, y: usize, k: usize) -> u8 {
        self.px[(y * self.w + x) * self.c + k]
    }
}

/// `halveImage_ubyte` / `halve1Dimage_ubyte`.
fn halve(img: &Image) -> Image {
    let (w, h, c) = (img.w, img.h, img.c);
    let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
    let mut px = Vec::with_capacity(nw * nh * c);
    for y in 0..nh {
        for x in 0..nw {
            for k in 0..c {
                let v = if h == 1 {
                    (img.at(2 * x, 0, k) as u32 + img.at(2 * x + 1, 0, k) as u32) / 2
                } else if w == 1 {
                    (img.at(0, 2 * y, k) as u32 + img.at(0, 2 * y + 1, k) as u32) / 2
                } else {
                    (img.at(2 * x, 2 * y, k) as u32
                        + img.at(2 * x + 1, 2 * y, k) as u32
                        + img.at(2 * x, 2 * y + 1, k) as u32
                        + img.at(2 * x + 1, 2 * y + 1, k) as u32
                        + 2)
                        / 4
                };
                px.push(v as u8);
            }
        }
    }
    Image { w: nw, h: nh, c, px }
}

/// [`halve`] of a tightly packed `w`×`h` image of `c`-byte groups.
pub(super) fn halve_2d(w: usize, h: usize, c: usize, px: &[u8]) -> Vec<u8> {
    halve(&Image { w, h, c, px: px.to_vec() }).px
}

/// `scale_internal_ubyte`: each output texel the area-weighted mean of the
/// input box it covers, accumulated in `float` in libGLU's order.
fn scale(img: &Image, wo: usize, ho: usize) -> Image {
    if img.w == wo * 2 && img.h == ho * 2 {
        return halve(img);
    }
    let c = img.c;
    let convy = img.h as f32 / ho as f32;
    let convx = img.w as f32 / wo as f32;
    let (convy_int, convx_int) = (convy.floor() as usize, convx.floor() as usize);
    let (convy_float, convx_float) = (convy - convy_int as f32, convx - convx_int as f32);
    let area = convx * convy;
    // As libGLU reads the rows (only the last row index is clamped): a box
    // reaching past a row's end reads on into the next row.
    let v = |x: usize, y: usize, k: usize| img.px[((y * img.w + x) * c + k).min(img.px.len() - 1)] as f32;
    let mut out = vec![0u8; wo * ho * c];
    let (mut lowy_int, mut lowy_float, mut highy_int, mut highy_float) = (0usize, 0.0f32, convy_int, convy_float);
    for i in 0..ho {
        // Clamped so no read goes past the image.
        highy_int = highy_int.min(img.h - 1);
        let (mut lowx_int, mut lowx_float, mut highx_int, mut highx_float) = (0usize, 0.0f32, convx_int, convx_float);
        for j in 0..wo {
            let mut totals = [0.0f32; 4];
            if highy_int > lowy_int && highx_int > lowx_int {
                // First row, last row, first and last columns, then the body.
                for (row, y_percent) in [(lowy_int, 1.0 - lowy_float), (highy_int, highy_float)] {
                    for (k, t) in totals.iter_mut().enumerate().take(c) {
                        *t += v(lowx_int, row, k) * (y_percent * (1.0 - lowx_float));
                    }
                    for l in lowx_int + 1..highx_int {
                        for (k, t) in totals.iter_mut().enumerate().take(c) {
                            *t += v(l, row, k) * y_percent;
                        }
                    }
                    for (k, t) in totals.iter_mut().enumerate().take(c) {
                        *t += v(highx_int, row, k) * (y_percent * highx_float);
                    }
                }
                for m in lowy_int + 1..highy_int {
                    for (k, t) in totals.iter_mut().enumerate().take(c) {
                        *t += v(lowx_int, m, k) * (1.0 - lowx_float) + v(highx_int, m, k) * highx_float;
                    }
                }
            } else if highy_int > lowy_int {
                let x_percent = highx_float - lowx_float;
                for (k, t) in totals.iter_mut().enumerate().take(c) {
                    *t += v(lowx_int, lowy_int, k) * ((1.0 - lowy_float) * x_percent);
                }
                for m in lowy_int + 1..highy_int {
                    for (k, t) in totals.iter_mut().enumerate().take(c) {
                        *t += v(lowx_int, m, k) * x_percent;
                    }
                }
                for (k, t) in totals.iter_mut().enumerate().take(c) {
                    *t += v(lowx_int, highy_int, k) * (x_percent * highy_float);
                }
            } else if highx_int > lowx_int {
                let y_percent = highy_float - lowy_float;
                for (k, t) in totals.iter_mut().enumerate().take(c) {
                    *t += v(lowx_int, lowy_int, k) * ((1.0 - lowx_float) * y_percent);
                }
                for l in lowx_int + 1..highx_int {
                    for (k, t) in totals.iter_mut().enumerate().take(c) {
                        *t += v(l, lowy_int, k) * y_percent;
                    }
                }
                for (k, t) in totals.iter_mut().enumerate().take(c) {
                    *t += v(highx_int, lowy_int, k) * (y_percent * highx_float);
                }
            } else {
                let percent = (highy_float - lowy_float) * (highx_float - lowx_float);
                for (k, t) in totals.iter_mut().enumerate().take(c) {
                    *t += v(lowx_int, lowy_int, k) * percent;
                }
            }
            for m in lowy_int + 1..highy_int {
                for l in lowx_int + 1..highx_int {
                    for (k, t) in totals.iter_mut().enumerate().take(c) {
                        *t += v(l, m, k);
                    }
                }
            }
            for (k, t) in totals.iter().enumerate().take(c) {
                // C's float-to-GLubyte conversion truncates.
                out[(i * wo + j) * c + k] = (t / area) as u8;
            }
            lowx_int = highx_int;
            lowx_float = highx_float;
            highx_int += convx_int;
            highx_float += convx_float;
            if highx_float > 1.0 {
                highx_float -= 1.0;
                highx_int += 1;
            }
        }
        lowy_int = highy_int;
        lowy_float = highy_float;
        highy_int += convy_int;
        highy_float += convy_float;
        if highy_float > 1.0 {
            highy_float -= 1.0;
            highy_int += 1;
        }
    }
    Image { w: wo, h: ho, c, px: out }
}

/// `gluBuild2DMipmaps` for `GL_UNSIGNED_BYTE` data, given tightly packed
/// (`data` holds `width·height` groups); returns 0 or a GLU error.
#[allow(clippy::too_many_arguments)]
pub fn build_2d_mipmaps(
    gl: &mut dyn Gl,
    target: u32,
    internal: i32,
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    data: &[u8],
) -> i32 {
    let image = match tight_image(width, height, format, ty, data) {
        Ok(image) => image,
        Err(e) => return e,
    };
    let (pw, ph) = closest_fit(image.w, image.h);
    let levels = compute_log(pw).max(compute_log(ph));
    build_2d_levels(gl, target, internal, image, (pw, ph), (format, ty), (0, 0, levels));
    0
}

/// `gluBuild2DMipmapLevels` for `GL_UNSIGNED_BYTE` data, given tightly
/// packed: levels `base..=max` of the chain whose level `user` is the image
/// as given (no resizing); 0 or a GLU error.
#[allow(clippy::too_many_arguments)]
pub fn build_2d_mipmap_levels(
    gl: &mut dyn Gl,
    target: u32,
    internal: i32,
    (width, height): (i32, i32),
    (format, ty): (u32, u32),
    (user, base, max): (i32, i32, i32),
    data: &[u8],
) -> i32 {
    let image = match tight_image(width, height, format, ty, data) {
        Ok(image) => image,
        Err(e) => return e,
    };
    // isLegalLevels, over libGLU's count (-1 for a side that is no power of two).
    let levels = compute_log(image.w).max(compute_log(image.h)) + user;
    if base < 0 || base < user || max < base || levels < max {
        return GLU_INVALID_VALUE as i32;
    }
    let size = (image.w, image.h);
    build_2d_levels(gl, target, internal, image, size, (format, ty), (user, base, max));
    0
}

/// The checks the 2D builders share, in libGLU's order (8-bit data only so
/// far: other types are refused), and the image.
fn tight_image(width: i32, height: i32, format: u32, ty: u32, data: &[u8]) -> Result<Image, i32> {
    super::scale::check_mipmap_args(format, ty)?;
    let Some(c) = super::scale::format_components(format) else { return Err(GLU_INVALID_ENUM as i32) };
    if ty != GL_UNSIGNED_BYTE {
        return Err(GLU_INVALID_ENUM as i32);
    }
    if width < 1 || height < 1 {
        return Err(GLU_INVALID_VALUE as i32);
    }
    let (w, h) = (width as usize, height as usize);
    if data.len() < w * h * c {
        return Err(GLU_INVALID_VALUE as i32);
    }
    Ok(Image { w, h, c, px: data[..w * h * c].to_vec() })
}

/// `gluBuild2DMipmapLevelsCore` for 8-bit data: `image` scaled to `size`
/// (when it is not that size), then halved level after level from level
/// `user` to libGLU's last (`user` plus the larger side's log₂), the levels
/// `base..=max` uploaded.
fn build_2d_levels(
    gl: &mut dyn Gl,
    target: u32,
    internal: i32,
    image: Image,
    (pw, ph): (usize, usize),
    (format, ty): (u32, u32),
    (user, base, max): (i32, i32, i32),
) {
    let last = compute_log(pw).max(compute_log(ph)) + user;
    let mut level_image = if (image.w, image.h) == (pw, ph) { image } else { scale(&image, pw, ph) };
    for level in user..=last {
        if level > user {
            level_image = halve(&level_image);
        }
        if (base..=max).contains(&level) {
            let (w, h) = (level_image.w as i32, level_image.h as i32);
            gl.tex_image_2d(target, level, internal, w, h, format, ty, &level_image.px);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_power_rounds_as_libglu() {
        assert_eq!(nearest_power(1), 1);
        assert_eq!(nearest_power(3), 4);
        assert_eq!(nearest_power(5), 4);
        assert_eq!(nearest_power(6), 8);
        assert_eq!(nearest_power(100), 128);
        assert_eq!(nearest_power(80), 64);
        assert_eq!(nearest_power(64), 64);
    }

    #[test]
    fn halving_rounds_blocks_and_truncates_pairs() {
        let img = Image { w: 2, h: 2, c: 1, px: vec![1, 2, 2, 2] };
        assert_eq!(halve(&img).px, vec![2]); // (7 + 2) / 4
        let row = Image { w: 2, h: 1, c: 1, px: vec![1, 2] };
        assert_eq!(halve(&row).px, vec![1]); // (1 + 2) / 2
    }
}
