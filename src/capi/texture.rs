//! Texture entry points of OpenGL 1.0–1.3 (objects, images, parameters,
//! environment, coordinate generation, multitexture).
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments, missing_docs)]
// The typed variants are written out one per GL type (cbindgen sees no macro
// output), so the `f32` ones convert to `f32` like the others.
#![allow(clippy::unnecessary_cast)]

use super::{slice, with_current};
use crate::consts::*;
use crate::context::TexImageArgs;
use crate::state::error::GlError;
use std::ffi::c_void;

fn write_out<T: Copy>(out: *mut T, values: &[T]) {
    if out.is_null() {
        return;
    }
    // SAFETY: GL requires room for every value of the query at `out`.
    unsafe { std::ptr::copy_nonoverlapping(values.as_ptr(), out, values.len()) };
}

/// How many values a parameter query or `*v` setter takes.
fn count(pname: GLenum) -> usize {
    match pname {
        GL_TEXTURE_BORDER_COLOR | GL_TEXTURE_ENV_COLOR | GL_OBJECT_PLANE | GL_EYE_PLANE | GL_TEXTURE_SWIZZLE_RGBA => 4,
        _ => 1,
    }
}

/// Mesa's INT_TO_FLOAT for colour-like integer parameters.
fn int_color(v: GLint) -> f32 {
    ((2.0 * v as f64 + 1.0) / 4294967295.0) as f32
}

fn float_color_to_int(f: f32) -> GLint {
    (f as f64 * 2147483647.0).clamp(i32::MIN as f64, i32::MAX as f64) as GLint
}

// ---------------------------------------------------------------- objects

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    with_current((), |c| {
        let names = c.gen_textures(n);
        write_out(textures, &names);
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    with_current((), |c| {
        if n < 0 {
            return c.record_error(GlError::InvalidValue);
        }
        // SAFETY: the application passes n names.
        if let Some(names) = unsafe { slice(textures, n as usize) } {
            c.delete_textures(names);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    with_current((), |c| c.bind_texture(target, texture));
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    with_current(0, |c| c.is_texture(texture) as GLboolean)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    with_current(0, |c| {
        if n < 0 {
            c.record_error(GlError::InvalidValue);
            return 0;
        }
        // SAFETY: the application passes n names.
        let names = unsafe { slice(textures, n as usize) }.unwrap_or(&[]);
        if names.iter().any(|&t| t == 0 || !c.textures.is_texture(t)) {
            c.record_error(GlError::InvalidValue);
            return 0;
        }
        // Every texture is resident; GL then leaves `residences` untouched.
        let _ = residences;
        1
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPrioritizeTextures(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) {
    with_current((), |c| {
        if n < 0 {
            return c.record_error(GlError::InvalidValue);
        }
        // SAFETY: the application passes n names and n priorities.
        let (Some(names), Some(prios)) =
            (unsafe { slice(textures, n as usize) }, unsafe { slice(priorities, n as usize) })
        else {
            return;
        };
        for (&t, &p) in names.iter().zip(prios) {
            for target in crate::texture::Target::ALL {
                if t != 0
                    && c.textures.get(target, t).is_some_and(|o| o.target == Some(target))
                    && let Some(o) = c.textures.get_mut(target, t)
                {
                    o.params.priority = p.clamp(0.0, 1.0);
                }
            }
        }
    });
}

// ---------------------------------------------------------------- images

/// The targets the 2D image commands take: `GL_TEXTURE_2D` and the six cube faces.
fn is_2d_image_target(target: GLenum) -> bool {
    matches!(target, GL_TEXTURE_2D | GL_TEXTURE_RECTANGLE)
        || (GL_TEXTURE_CUBE_MAP_POSITIVE_X..GL_TEXTURE_CUBE_MAP_POSITIVE_X + 6).contains(&target)
}

/// The client bytes of an image upload, or `None` for a null pointer.
unsafe fn image_data<'a>(
    c: &crate::Context,
    w: i32,
    h: i32,
    d: Option<i32>,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) -> Option<&'a [u8]> {
    let n = c.tex_image_bytes(w, h, d, format, ty).unwrap_or(0);
    // SAFETY: GL requires the rectangle the unpack state describes at `pixels`.
    unsafe { super::unpack_bytes(c, pixels, n) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    with_current((), |c| {
        let target = if is_2d_image_target(target)
            || matches!(target, GL_PROXY_TEXTURE_2D | GL_PROXY_TEXTURE_CUBE_MAP | GL_PROXY_TEXTURE_RECTANGLE)
        {
            target
        } else {
            0
        };
        let a = TexImageArgs {
            target,
            level,
            internal_format: internalformat,
            offset: [0; 3],
            size: [width, height, 1],
            border,
            format,
            ty,
        };
        // SAFETY: forwarded from the caller.
        let data = unsafe { image_data(c, width, height, None, format, ty, pixels) };
        c.tex_image(a, data);
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    with_current((), |c| {
        // A 2D target passed here is GL_INVALID_ENUM.
        let target = if matches!(target, GL_TEXTURE_1D | GL_PROXY_TEXTURE_1D) { target } else { 0 };
        let a = TexImageArgs {
            target,
            level,
            internal_format: internalformat,
            offset: [0; 3],
            size: [width, 1, 1],
            border,
            format,
            ty,
        };
        // SAFETY: forwarded from the caller.
        let data = unsafe { image_data(c, width, 1, None, format, ty, pixels) };
        c.tex_image(a, data);
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    with_current((), |c| {
        let target = if is_2d_image_target(target) { target } else { 0 };
        let a = TexImageArgs {
            target,
            level,
            internal_format: 0,
            offset: [xoffset, yoffset, 0],
            size: [width, height, 1],
            border: 0,
            format,
            ty,
        };
        // SAFETY: forwarded from the caller.
        let data = unsafe { image_data(c, width, height, None, format, ty, pixels) };
        c.tex_sub_image(a, data.unwrap_or(&[]));
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    with_current((), |c| {
        let target = if target == GL_TEXTURE_1D { target } else { 0 };
        let a = TexImageArgs {
            target,
            level,
            internal_format: 0,
            offset: [xoffset, 0, 0],
            size: [width, 1, 1],
            border: 0,
            format,
            ty,
        };
        // SAFETY: forwarded from the caller.
        let data = unsafe { image_data(c, width, 1, None, format, ty, pixels) };
        c.tex_sub_image(a, data.unwrap_or(&[]));
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    with_current((), |c| {
        let target = if matches!(target, GL_TEXTURE_3D | GL_PROXY_TEXTURE_3D) { target } else { 0 };
        let a = TexImageArgs {
            target,
            level,
            internal_format: internalformat,
            offset: [0; 3],
            size: [width, height, depth],
            border,
            format,
            ty,
        };
        // SAFETY: forwarded from the caller.
        let data = unsafe { image_data(c, width, height, Some(depth), format, ty, pixels) };
        c.tex_image(a, data);
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    with_current((), |c| {
        let target = if target == GL_TEXTURE_3D { target } else { 0 };
        let a = TexImageArgs {
            target,
            level,
            internal_format: 0,
            offset: [xoffset, yoffset, zoffset],
            size: [width, height, depth],
            border: 0,
            format,
            ty,
        };
        // SAFETY: forwarded from the caller.
        let data = unsafe { image_data(c, width, height, Some(depth), format, ty, pixels) };
        c.tex_sub_image(a, data.unwrap_or(&[]));
    });
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    let target = if target == GL_TEXTURE_3D { target } else { 0 };
    with_current((), |c| c.copy_tex_sub_image(target, level, [xoffset, yoffset, zoffset], x, y, width, height));
}

/// GL_EXT_texture3D's name (its internal format a `GLenum`, as glext.h declares it).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexImage3DEXT(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    // SAFETY: forwarded from the caller.
    unsafe { glTexImage3D(target, level, internalformat as GLint, width, height, depth, border, format, ty, pixels) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage3DEXT(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    // SAFETY: forwarded from the caller.
    unsafe { glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, ty, pixels) }
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glCopyTexSubImage3DEXT(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    let target = if is_2d_image_target(target) { target } else { 0 };
    with_current((), |c| {
        c.copy_tex_image(
            if is_2d_image_target(target) { target } else { 0 },
            level,
            internalformat as i32,
            x,
            y,
            width,
            height,
            border,
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    let target = if target == GL_TEXTURE_1D { target } else { 0 };
    with_current((), |c| {
        c.copy_tex_image(
            if target == GL_TEXTURE_1D { target } else { 0 },
            level,
            internalformat as i32,
            x,
            y,
            width,
            1,
            border,
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    let target = if is_2d_image_target(target) { target } else { 0 };
    with_current((), |c| {
        c.copy_tex_sub_image(
            if is_2d_image_target(target) { target } else { 0 },
            level,
            [xoffset, yoffset, 0],
            x,
            y,
            width,
            height,
        )
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    let target = if target == GL_TEXTURE_1D { target } else { 0 };
    with_current((), |c| {
        c.copy_tex_sub_image(if target == GL_TEXTURE_1D { target } else { 0 }, level, [xoffset, 0, 0], x, y, width, 1)
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexImage(target: GLenum, level: GLint, format: GLenum, ty: GLenum, pixels: *mut c_void) {
    if format == GL_DEPTH_COMPONENT {
        // SAFETY: forwarded from the caller.
        return unsafe { get_depth_image(target, level, ty, pixels) };
    }
    if format == GL_DEPTH_STENCIL {
        // SAFETY: forwarded from the caller.
        return unsafe { get_depth_stencil_image(target, level, ty, pixels) };
    }
    with_current((), |c| {
        let comps: &[usize] = match format {
            GL_RGBA => &[0, 1, 2, 3],
            GL_RGB => &[0, 1, 2],
            GL_BGRA => &[2, 1, 0, 3],
            GL_BGR => &[2, 1, 0],
            GL_RED | GL_LUMINANCE => &[0],
            GL_GREEN => &[1],
            GL_BLUE => &[2],
            GL_ALPHA => &[3],
            GL_LUMINANCE_ALPHA => &[0, 3],
            GL_RG => &[0, 1],
            _ => return c.record_error(GlError::InvalidEnum),
        };
        let bytes = match ty {
            GL_UNSIGNED_BYTE => 1,
            GL_FLOAT => 4,
            _ => return c.record_error(GlError::InvalidEnum),
        };
        let Some(([w, h, d], texels)) = c.get_tex_image_rgba8(target, level) else { return };
        let ps = c.state.pixel_store;
        let group = comps.len() * bytes;
        let row_groups = if ps.pack_row_length > 0 { ps.pack_row_length as usize } else { w };
        let align = ps.pack_alignment.max(1) as usize;
        let stride = (row_groups * group).div_ceil(align) * align;
        // A 3D image's slices lie GL_PACK_IMAGE_HEIGHT rows apart, after GL_PACK_SKIP_IMAGES of them.
        let (image_rows, skip_images) =
            if d > 1 || target == GL_TEXTURE_3D { (ps.images[0], ps.images[1] as usize) } else { (0, 0) };
        let image_stride = if image_rows > 0 { image_rows as usize } else { h } * stride;
        let len = (skip_images + d.max(1) - 1) * image_stride
            + (ps.pack_skip_rows as usize + h.max(1) - 1) * stride
            + (ps.pack_skip_pixels as usize + w) * group;
        let Some(out) = super::pack_destination(c, pixels, len) else { return };
        for (z, y) in (0..d).flat_map(|z| (0..h).map(move |y| (z, y))) {
            for x in 0..w {
                let t = texels[(z * h + y) * w + x];
                let at = (skip_images + z) * image_stride
                    + (ps.pack_skip_rows as usize + y) * stride
                    + (ps.pack_skip_pixels as usize + x) * group;
                for (k, &ch) in comps.iter().enumerate() {
                    // SAFETY: GL requires room for the packed image at `pixels`.
                    unsafe {
                        if bytes == 1 {
                            out.add(at + k).write(t[ch]);
                        } else {
                            let v = t[ch] as f32 * (1.0 / 255.0);
                            out.add(at + 4 * k).cast::<f32>().write_unaligned(v);
                        }
                    }
                }
            }
        }
    });
}

/// `glGetTexImage(GL_DEPTH_STENCIL)` of a packed depth-stencil texture: as
/// `GL_UNSIGNED_INT_24_8` words or `GL_FLOAT_32_UNSIGNED_INT_24_8_REV` pairs,
/// rows tightly packed (the stencil is not kept in textures: it reads 0).
unsafe fn get_depth_stencil_image(target: GLenum, level: GLint, ty: GLenum, pixels: *mut c_void) {
    with_current((), |c| {
        let bytes = match ty {
            GL_UNSIGNED_INT_24_8 => 4,
            GL_FLOAT_32_UNSIGNED_INT_24_8_REV => 8,
            _ => return c.record_error(GlError::InvalidEnum),
        };
        let Some((w, h, depth)) = c.get_tex_depth_image(target, level) else { return };
        if !c.tex_image_is_depth_stencil(target, level) {
            return c.record_error(GlError::InvalidOperation);
        }
        let align = c.state.pixel_store.pack_alignment.max(1) as usize;
        let stride = (w * bytes).div_ceil(align) * align;
        let Some(out) = super::pack_destination(c, pixels, stride * h) else { return };
        for y in 0..h {
            for x in 0..w {
                let d = depth[y * w + x];
                let mut group = [0u8; 8];
                if bytes == 4 {
                    let z24 = (d as f64 * 16_777_215.0).round() as u32;
                    group[..4].copy_from_slice(&(z24 << 8).to_ne_bytes());
                } else {
                    group[..4].copy_from_slice(&d.to_ne_bytes());
                }
                // SAFETY: GL requires room for the packed image at `pixels`.
                unsafe { std::ptr::copy_nonoverlapping(group.as_ptr(), out.add(y * stride + x * bytes), bytes) };
            }
        }
    });
}

/// `glGetTexImage(GL_DEPTH_COMPONENT)`: a depth texture's values, packed
/// tightly by rows under the pack alignment.
unsafe fn get_depth_image(target: GLenum, level: GLint, ty: GLenum, pixels: *mut c_void) {
    with_current((), |c| {
        let bytes = match ty {
            GL_UNSIGNED_BYTE => 1,
            GL_UNSIGNED_SHORT => 2,
            GL_UNSIGNED_INT | GL_FLOAT => 4,
            _ => return c.record_error(GlError::InvalidEnum),
        };
        let Some((w, h, depth)) = c.get_tex_depth_image(target, level) else { return };
        let align = c.state.pixel_store.pack_alignment.max(1) as usize;
        let stride = (w * bytes).div_ceil(align) * align;
        let Some(out) = super::pack_destination(c, pixels, stride * h) else { return };
        for y in 0..h {
            for x in 0..w {
                let d = depth[y * w + x] as f64;
                let at = y * stride + x * bytes;
                let b: [u8; 4] = match ty {
                    GL_FLOAT => (d as f32).to_ne_bytes(),
                    GL_UNSIGNED_INT => ((d * u32::MAX as f64).round() as u32).to_ne_bytes(),
                    GL_UNSIGNED_SHORT => {
                        let v = ((d * 65535.0).round() as u16).to_ne_bytes();
                        [v[0], v[1], 0, 0]
                    }
                    _ => [(d * 255.0).round() as u8, 0, 0, 0],
                };
                // SAFETY: GL requires room for the packed image at `pixels`.
                unsafe { std::ptr::copy_nonoverlapping(b.as_ptr(), out.add(at), bytes) };
            }
        }
    });
}

// ---------------------------------------------------------------- parameters

#[unsafe(no_mangle)]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    if count(pname) != 1 {
        return with_current((), |c| c.refuse_vector_pname());
    }
    with_current((), |c| c.tex_parameter(target, pname, &[param]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) {
    glTexParameterf(target, pname, param as f32);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: the application passes the parameter's values.
    let Some(v) = (unsafe { slice(params, count(pname)) }) else { return };
    with_current((), |c| c.tex_parameter(target, pname, v));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: the application passes the parameter's values.
    let Some(v) = (unsafe { slice(params, count(pname)) }) else { return };
    let f: Vec<f32> = if pname == GL_TEXTURE_BORDER_COLOR {
        v.iter().map(|&x| int_color(x)).collect()
    } else {
        v.iter().map(|&x| x as f32).collect()
    };
    with_current((), |c| c.tex_parameter(target, pname, &f));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = with_current(None, |c| c.get_tex_parameter(target, pname)) {
        write_out(params, &v);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current(None, |c| c.get_tex_parameter(target, pname)) {
        let ints: Vec<GLint> = if pname == GL_TEXTURE_BORDER_COLOR {
            v.iter().map(|&x| float_color_to_int(x)).collect()
        } else {
            v.iter().map(|&x| x as GLint).collect()
        };
        write_out(params, &ints);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexLevelParameteriv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current(None, |c| c.get_tex_level_parameter(target, level, pname)) {
        write_out(params, &[v]);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexLevelParameterfv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = with_current(None, |c| c.get_tex_level_parameter(target, level, pname)) {
        write_out(params, &[v as f32]);
    }
}

// ---------------------------------------------------------------- environment

#[unsafe(no_mangle)]
pub extern "C" fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) {
    if count(pname) != 1 {
        return with_current((), |c| c.refuse_vector_pname());
    }
    with_current((), |c| c.tex_env(target, pname, &[param]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) {
    glTexEnvf(target, pname, param as f32);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: the application passes the parameter's values.
    let Some(v) = (unsafe { slice(params, count(pname)) }) else { return };
    with_current((), |c| c.tex_env(target, pname, v));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: the application passes the parameter's values.
    let Some(v) = (unsafe { slice(params, count(pname)) }) else { return };
    let f: Vec<f32> = if pname == GL_TEXTURE_ENV_COLOR {
        v.iter().map(|&x| int_color(x)).collect()
    } else {
        v.iter().map(|&x| x as f32).collect()
    };
    with_current((), |c| c.tex_env(target, pname, &f));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = with_current(None, |c| c.get_tex_env(target, pname)) {
        write_out(params, &v);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current(None, |c| c.get_tex_env(target, pname)) {
        let ints: Vec<GLint> = if pname == GL_TEXTURE_ENV_COLOR {
            v.iter().map(|&x| float_color_to_int(x)).collect()
        } else {
            v.iter().map(|&x| x as GLint).collect()
        };
        write_out(params, &ints);
    }
}

// ---------------------------------------------------------------- coordinate generation

#[unsafe(no_mangle)]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    if count(pname) != 1 {
        return with_current((), |c| c.refuse_vector_pname());
    }
    with_current((), |c| c.tex_gen(coord, pname, &[param]));
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) {
    glTexGend(coord, pname, param as f64);
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) {
    glTexGend(coord, pname, param as f64);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    // SAFETY: the application passes the parameter's values.
    let Some(v) = (unsafe { slice(params, count(pname)) }) else { return };
    with_current((), |c| c.tex_gen(coord, pname, v));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: the application passes the parameter's values.
    let Some(v) = (unsafe { slice(params, count(pname)) }) else { return };
    let d: Vec<f64> = v.iter().map(|&x| x as f64).collect();
    with_current((), |c| c.tex_gen(coord, pname, &d));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: the application passes the parameter's values.
    let Some(v) = (unsafe { slice(params, count(pname)) }) else { return };
    let d: Vec<f64> = v.iter().map(|&x| x as f64).collect();
    with_current((), |c| c.tex_gen(coord, pname, &d));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
    if let Some(v) = with_current(None, |c| c.get_tex_gen(coord, pname)) {
        write_out(params, &v);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = with_current(None, |c| c.get_tex_gen(coord, pname)) {
        write_out(params, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current(None, |c| c.get_tex_gen(coord, pname)) {
        write_out(params, &v.iter().map(|&x| x as GLint).collect::<Vec<_>>());
    }
}

// ---------------------------------------------------------------- multitexture

#[unsafe(no_mangle)]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    with_current((), |c| c.active_texture(texture));
}

#[unsafe(no_mangle)]
pub extern "C" fn glActiveTextureARB(texture: GLenum) {
    glActiveTexture(texture);
}

#[unsafe(no_mangle)]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    with_current((), |c| c.client_active_texture(texture));
}

#[unsafe(no_mangle)]
pub extern "C" fn glClientActiveTextureARB(texture: GLenum) {
    glClientActiveTexture(texture);
}

/// `glMultiTexCoord`: the given components, the others (0, 0, 0, 1).
fn multi_tex_coord(target: GLenum, given: &[f32]) {
    let mut t = [0.0f32, 0.0, 0.0, 1.0];
    t[..given.len()].copy_from_slice(given);
    with_current((), |c| match target.checked_sub(GL_TEXTURE0) {
        Some(u) if (u as usize) < crate::texture::MAX_TEXTURE_UNITS => c.multi_tex_coord4(u as usize, t),
        // Mesa ignores an out-of-range unit here (no error is raised).
        _ => {}
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1s(target: GLenum, s: GLshort) {
    multi_tex_coord(target, &[s as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1sv(target: GLenum, v: *const GLshort) {
    // SAFETY: the application passes 1 components.
    if let Some(v) = unsafe { slice(v, 1) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1sARB(target: GLenum, s: GLshort) {
    multi_tex_coord(target, &[s as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1svARB(target: GLenum, v: *const GLshort) {
    // SAFETY: the application passes 1 components.
    if let Some(v) = unsafe { slice(v, 1) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1i(target: GLenum, s: GLint) {
    multi_tex_coord(target, &[s as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1iv(target: GLenum, v: *const GLint) {
    // SAFETY: the application passes 1 components.
    if let Some(v) = unsafe { slice(v, 1) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1iARB(target: GLenum, s: GLint) {
    multi_tex_coord(target, &[s as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1ivARB(target: GLenum, v: *const GLint) {
    // SAFETY: the application passes 1 components.
    if let Some(v) = unsafe { slice(v, 1) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1f(target: GLenum, s: GLfloat) {
    multi_tex_coord(target, &[s as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1fv(target: GLenum, v: *const GLfloat) {
    // SAFETY: the application passes 1 components.
    if let Some(v) = unsafe { slice(v, 1) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1fARB(target: GLenum, s: GLfloat) {
    multi_tex_coord(target, &[s as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1fvARB(target: GLenum, v: *const GLfloat) {
    // SAFETY: the application passes 1 components.
    if let Some(v) = unsafe { slice(v, 1) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1d(target: GLenum, s: GLdouble) {
    multi_tex_coord(target, &[s as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1dv(target: GLenum, v: *const GLdouble) {
    // SAFETY: the application passes 1 components.
    if let Some(v) = unsafe { slice(v, 1) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord1dARB(target: GLenum, s: GLdouble) {
    multi_tex_coord(target, &[s as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord1dvARB(target: GLenum, v: *const GLdouble) {
    // SAFETY: the application passes 1 components.
    if let Some(v) = unsafe { slice(v, 1) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2s(target: GLenum, s: GLshort, t: GLshort) {
    multi_tex_coord(target, &[s as f32, t as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2sv(target: GLenum, v: *const GLshort) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2sARB(target: GLenum, s: GLshort, t: GLshort) {
    multi_tex_coord(target, &[s as f32, t as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2svARB(target: GLenum, v: *const GLshort) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2i(target: GLenum, s: GLint, t: GLint) {
    multi_tex_coord(target, &[s as f32, t as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2iv(target: GLenum, v: *const GLint) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2iARB(target: GLenum, s: GLint, t: GLint) {
    multi_tex_coord(target, &[s as f32, t as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2ivARB(target: GLenum, v: *const GLint) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2f(target: GLenum, s: GLfloat, t: GLfloat) {
    multi_tex_coord(target, &[s as f32, t as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2fv(target: GLenum, v: *const GLfloat) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2fARB(target: GLenum, s: GLfloat, t: GLfloat) {
    multi_tex_coord(target, &[s as f32, t as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2fvARB(target: GLenum, v: *const GLfloat) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2d(target: GLenum, s: GLdouble, t: GLdouble) {
    multi_tex_coord(target, &[s as f32, t as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2dv(target: GLenum, v: *const GLdouble) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord2dARB(target: GLenum, s: GLdouble, t: GLdouble) {
    multi_tex_coord(target, &[s as f32, t as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord2dvARB(target: GLenum, v: *const GLdouble) {
    // SAFETY: the application passes 2 components.
    if let Some(v) = unsafe { slice(v, 2) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3s(target: GLenum, s: GLshort, t: GLshort, r: GLshort) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3sv(target: GLenum, v: *const GLshort) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3sARB(target: GLenum, s: GLshort, t: GLshort, r: GLshort) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3svARB(target: GLenum, v: *const GLshort) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3i(target: GLenum, s: GLint, t: GLint, r: GLint) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3iv(target: GLenum, v: *const GLint) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3iARB(target: GLenum, s: GLint, t: GLint, r: GLint) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3ivARB(target: GLenum, v: *const GLint) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3fv(target: GLenum, v: *const GLfloat) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3fARB(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3fvARB(target: GLenum, v: *const GLfloat) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3dv(target: GLenum, v: *const GLdouble) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord3dARB(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord3dvARB(target: GLenum, v: *const GLdouble) {
    // SAFETY: the application passes 3 components.
    if let Some(v) = unsafe { slice(v, 3) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4s(target: GLenum, s: GLshort, t: GLshort, r: GLshort, q: GLshort) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32, q as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4sv(target: GLenum, v: *const GLshort) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4sARB(target: GLenum, s: GLshort, t: GLshort, r: GLshort, q: GLshort) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32, q as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4svARB(target: GLenum, v: *const GLshort) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4i(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32, q as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4iv(target: GLenum, v: *const GLint) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4iARB(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32, q as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4ivARB(target: GLenum, v: *const GLint) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32, q as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4fv(target: GLenum, v: *const GLfloat) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4fARB(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32, q as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4fvARB(target: GLenum, v: *const GLfloat) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32, q as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4dv(target: GLenum, v: *const GLdouble) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMultiTexCoord4dARB(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) {
    multi_tex_coord(target, &[s as f32, t as f32, r as f32, q as f32]);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiTexCoord4dvARB(target: GLenum, v: *const GLdouble) {
    // SAFETY: the application passes 4 components.
    if let Some(v) = unsafe { slice(v, 4) } {
        multi_tex_coord(target, &v.iter().map(|&x| x as f32).collect::<Vec<_>>());
    }
}

// ---------------------------------------------------------------- compressed textures, multisample

/// `glCompressedTexImage*`: gerel offers no compressed format
/// (`GL_NUM_COMPRESSED_TEXTURE_FORMATS` is 0, as GL 1.3 allows), so every
/// format named is `GL_INVALID_ENUM`.
fn no_compressed_format() {
    with_current((), |c| c.command_error(GlError::InvalidEnum));
}

/// `glCompressedTexSubImage{dims}D`'s error, in Mesa's order
/// (`compressed_subtexture_target_check`, then
/// `compressed_subtexture_error_check`): a target the dimensions do not
/// take is `GL_INVALID_ENUM` (every 1-D one: no 1-D format is compressed),
/// a 3-D texture only takes BPTC formats (else `GL_INVALID_OPERATION`); then
/// a generic compressed token is `GL_INVALID_ENUM`, and any other format
/// `GL_INVALID_OPERATION` — an uncompressed one, or a compressed one that no
/// level of gerel's can hold, where Mesa finds the level's format differs.
fn compressed_sub_image_error(dims: u8, target: GLenum, format: GLenum) -> GlError {
    // The sRGB generic tokens (GL 2.1) and the BPTC formats (GL 4.2), which
    // gerel's GL/gl.h does not name.
    const SRGB_GENERIC: [GLenum; 4] = [0x8C48, 0x8C49, 0x8C4A, 0x8C4B];
    const BPTC: std::ops::RangeInclusive<GLenum> = 0x8E8C..=0x8E8F;
    let target_ok = match dims {
        2 => {
            target == GL_TEXTURE_2D
                || (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target)
        }
        3 if target == GL_TEXTURE_3D => {
            if !BPTC.contains(&format) {
                return GlError::InvalidOperation;
            }
            true
        }
        _ => false,
    };
    let generic = matches!(
        format,
        GL_COMPRESSED_RED
            | GL_COMPRESSED_RG
            | GL_COMPRESSED_RGB
            | GL_COMPRESSED_RGBA
            | GL_COMPRESSED_ALPHA
            | GL_COMPRESSED_LUMINANCE
            | GL_COMPRESSED_LUMINANCE_ALPHA
            | GL_COMPRESSED_INTENSITY
    ) || SRGB_GENERIC.contains(&format);
    match () {
        _ if !target_ok || generic => GlError::InvalidEnum,
        _ => GlError::InvalidOperation,
    }
}

fn no_compressed_sub_image(dims: u8, target: GLenum, format: GLenum) {
    with_current((), |c| c.command_error(compressed_sub_image_error(dims, target, format)));
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage1D(
    _target: GLenum,
    _level: GLint,
    _internalformat: GLenum,
    _width: GLsizei,
    _border: GLint,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    no_compressed_format();
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage2D(
    _target: GLenum,
    _level: GLint,
    _internalformat: GLenum,
    _width: GLsizei,
    _height: GLsizei,
    _border: GLint,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    no_compressed_format();
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage1D(
    target: GLenum,
    _level: GLint,
    _xoffset: GLint,
    _width: GLsizei,
    format: GLenum,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    no_compressed_sub_image(1, target, format);
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage2D(
    target: GLenum,
    _level: GLint,
    _xoffset: GLint,
    _yoffset: GLint,
    _width: GLsizei,
    _height: GLsizei,
    format: GLenum,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    no_compressed_sub_image(2, target, format);
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage3D(
    _target: GLenum,
    _level: GLint,
    _internalformat: GLenum,
    _width: GLsizei,
    _height: GLsizei,
    _depth: GLsizei,
    _border: GLint,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    no_compressed_format();
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage3D(
    target: GLenum,
    _level: GLint,
    _xoffset: GLint,
    _yoffset: GLint,
    _zoffset: GLint,
    _width: GLsizei,
    _height: GLsizei,
    _depth: GLsizei,
    format: GLenum,
    _image_size: GLsizei,
    _data: *const c_void,
) {
    no_compressed_sub_image(3, target, format);
}

/// `glGetCompressedTexImage`: no texture of gerel's is compressed.
#[unsafe(no_mangle)]
pub extern "C" fn glGetCompressedTexImage(_target: GLenum, _level: GLint, _img: *mut c_void) {
    with_current((), |c| c.record_error(GlError::InvalidOperation));
}

#[unsafe(no_mangle)]
pub extern "C" fn glSampleCoverage(value: GLclampf, invert: GLboolean) {
    with_current((), |c| c.sample_coverage(value, invert != 0));
}

#[unsafe(no_mangle)]
pub extern "C" fn glSampleCoverageARB(value: GLclampf, invert: GLboolean) {
    glSampleCoverage(value, invert);
}
