//! Texture entry points of OpenGL 1.0–1.3 (objects, images, parameters,
//! environment, coordinate generation, multitexture).
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments, missing_docs)]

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
        GL_TEXTURE_BORDER_COLOR | GL_TEXTURE_ENV_COLOR | GL_OBJECT_PLANE | GL_EYE_PLANE => 4,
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

/// The client bytes of an image upload, or `None` for a null pointer.
unsafe fn image_data<'a>(
    c: &crate::Context,
    w: i32,
    h: i32,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) -> Option<&'a [u8]> {
    let n = c.tex_image_bytes(w, h, format, ty).unwrap_or(0);
    // SAFETY: GL requires the rectangle the unpack state describes at `pixels`.
    unsafe { slice(pixels.cast::<u8>(), n) }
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
        let target = if matches!(target, GL_TEXTURE_2D | GL_PROXY_TEXTURE_2D) { target } else { 0 };
        let a = TexImageArgs {
            target,
            level,
            internal_format: internalformat,
            offset: [0, 0],
            size: [width, height],
            border,
            format,
            ty,
        };
        // SAFETY: forwarded from the caller.
        let data = unsafe { image_data(c, width, height, format, ty, pixels) };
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
            offset: [0, 0],
            size: [width, 1],
            border,
            format,
            ty,
        };
        // SAFETY: forwarded from the caller.
        let data = unsafe { image_data(c, width, 1, format, ty, pixels) };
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
        let target = if target == GL_TEXTURE_2D { target } else { 0 };
        let a = TexImageArgs {
            target,
            level,
            internal_format: 0,
            offset: [xoffset, yoffset],
            size: [width, height],
            border: 0,
            format,
            ty,
        };
        // SAFETY: forwarded from the caller.
        let data = unsafe { image_data(c, width, height, format, ty, pixels) };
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
            offset: [xoffset, 0],
            size: [width, 1],
            border: 0,
            format,
            ty,
        };
        // SAFETY: forwarded from the caller.
        let data = unsafe { image_data(c, width, 1, format, ty, pixels) };
        c.tex_sub_image(a, data.unwrap_or(&[]));
    });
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
    let target = if target == GL_TEXTURE_2D { target } else { 0 };
    with_current((), |c| c.copy_tex_image(target, level, internalformat as i32, x, y, width, height, border));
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
    with_current((), |c| c.copy_tex_image(target, level, internalformat as i32, x, y, width, 1, border));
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
    let target = if target == GL_TEXTURE_2D { target } else { 0 };
    with_current((), |c| c.copy_tex_sub_image(target, level, xoffset, yoffset, x, y, width, height));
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
    with_current((), |c| c.copy_tex_sub_image(target, level, xoffset, 0, x, y, width, 1));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexImage(target: GLenum, level: GLint, format: GLenum, ty: GLenum, pixels: *mut c_void) {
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
            _ => return c.record_error(GlError::InvalidEnum),
        };
        let bytes = match ty {
            GL_UNSIGNED_BYTE => 1,
            GL_FLOAT => 4,
            _ => return c.record_error(GlError::InvalidEnum),
        };
        let Some((w, h, texels)) = c.get_tex_image_rgba8(target, level) else { return };
        if pixels.is_null() {
            return;
        }
        let ps = c.state.pixel_store;
        let group = comps.len() * bytes;
        let row_groups = if ps.pack_row_length > 0 { ps.pack_row_length as usize } else { w };
        let align = ps.pack_alignment.max(1) as usize;
        let stride = (row_groups * group).div_ceil(align) * align;
        let out = pixels.cast::<u8>();
        for y in 0..h {
            for x in 0..w {
                let t = texels[y * w + x];
                let at = (ps.pack_skip_rows as usize + y) * stride + (ps.pack_skip_pixels as usize + x) * group;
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

// ---------------------------------------------------------------- parameters

#[unsafe(no_mangle)]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    if count(pname) != 1 {
        return with_current((), |c| c.command_error(GlError::InvalidEnum));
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
        return with_current((), |c| c.command_error(GlError::InvalidEnum));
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
        return with_current((), |c| c.command_error(GlError::InvalidEnum));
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

fn multi_tex_coord(target: GLenum, t: [f32; 4]) {
    with_current((), |c| match target.checked_sub(GL_TEXTURE0) {
        Some(u) if (u as usize) < crate::texture::MAX_TEXTURE_UNITS => c.multi_tex_coord4(u as usize, t),
        // Mesa ignores an out-of-range unit here (no error is raised).
        _ => {}
    });
}

/// `glMultiTexCoordN{s,i,f,d}[v]` and their ARB names.
macro_rules! multi_tex_coord {
    ($($n:literal: $f:ident, $fv:ident, $fa:ident, $fva:ident, $t:ty;)*) => {$(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fv(target: GLenum, v: *const $t) {
            if v.is_null() {
                return;
            }
            let mut t = [0.0f32, 0.0, 0.0, 1.0];
            for (k, slot) in t.iter_mut().enumerate().take($n) {
                // SAFETY: the application passes N components.
                *slot = unsafe { v.add(k).read() } as f32;
            }
            multi_tex_coord(target, t);
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fva(target: GLenum, v: *const $t) {
            // SAFETY: forwarded from the caller.
            unsafe { $fv(target, v) }
        }
    )*};
}

multi_tex_coord! {
    1: glMultiTexCoord1s, glMultiTexCoord1sv, glMultiTexCoord1sARB, glMultiTexCoord1svARB, GLshort;
    1: glMultiTexCoord1i, glMultiTexCoord1iv, glMultiTexCoord1iARB, glMultiTexCoord1ivARB, GLint;
    1: glMultiTexCoord1f, glMultiTexCoord1fv, glMultiTexCoord1fARB, glMultiTexCoord1fvARB, GLfloat;
    1: glMultiTexCoord1d, glMultiTexCoord1dv, glMultiTexCoord1dARB, glMultiTexCoord1dvARB, GLdouble;
    2: glMultiTexCoord2s, glMultiTexCoord2sv, glMultiTexCoord2sARB, glMultiTexCoord2svARB, GLshort;
    2: glMultiTexCoord2i, glMultiTexCoord2iv, glMultiTexCoord2iARB, glMultiTexCoord2ivARB, GLint;
    2: glMultiTexCoord2f, glMultiTexCoord2fv, glMultiTexCoord2fARB, glMultiTexCoord2fvARB, GLfloat;
    2: glMultiTexCoord2d, glMultiTexCoord2dv, glMultiTexCoord2dARB, glMultiTexCoord2dvARB, GLdouble;
    3: glMultiTexCoord3s, glMultiTexCoord3sv, glMultiTexCoord3sARB, glMultiTexCoord3svARB, GLshort;
    3: glMultiTexCoord3i, glMultiTexCoord3iv, glMultiTexCoord3iARB, glMultiTexCoord3ivARB, GLint;
    3: glMultiTexCoord3f, glMultiTexCoord3fv, glMultiTexCoord3fARB, glMultiTexCoord3fvARB, GLfloat;
    3: glMultiTexCoord3d, glMultiTexCoord3dv, glMultiTexCoord3dARB, glMultiTexCoord3dvARB, GLdouble;
    4: glMultiTexCoord4s, glMultiTexCoord4sv, glMultiTexCoord4sARB, glMultiTexCoord4svARB, GLshort;
    4: glMultiTexCoord4i, glMultiTexCoord4iv, glMultiTexCoord4iARB, glMultiTexCoord4ivARB, GLint;
    4: glMultiTexCoord4f, glMultiTexCoord4fv, glMultiTexCoord4fARB, glMultiTexCoord4fvARB, GLfloat;
    4: glMultiTexCoord4d, glMultiTexCoord4dv, glMultiTexCoord4dARB, glMultiTexCoord4dvARB, GLdouble;
}

/// The scalar forms: `glMultiTexCoordN{s,i,f,d}(target, s, t, r, q)`.
macro_rules! multi_tex_coord_scalar {
    ($($f:ident, $fa:ident, $t:ty, ($($arg:ident),*), $fill:expr;)*) => {$(
        #[unsafe(no_mangle)]
        pub extern "C" fn $f(target: GLenum, $($arg: $t),*) {
            let given = [$($arg as f32),*];
            let mut t: [f32; 4] = $fill;
            t[..given.len()].copy_from_slice(&given);
            multi_tex_coord(target, t);
        }
        #[unsafe(no_mangle)]
        pub extern "C" fn $fa(target: GLenum, $($arg: $t),*) {
            $f(target, $($arg),*)
        }
    )*};
}

multi_tex_coord_scalar! {
    glMultiTexCoord1s, glMultiTexCoord1sARB, GLshort, (s), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord1i, glMultiTexCoord1iARB, GLint, (s), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord1f, glMultiTexCoord1fARB, GLfloat, (s), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord1d, glMultiTexCoord1dARB, GLdouble, (s), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord2s, glMultiTexCoord2sARB, GLshort, (s, t), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord2i, glMultiTexCoord2iARB, GLint, (s, t), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord2f, glMultiTexCoord2fARB, GLfloat, (s, t), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord2d, glMultiTexCoord2dARB, GLdouble, (s, t), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord3s, glMultiTexCoord3sARB, GLshort, (s, t, r), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord3i, glMultiTexCoord3iARB, GLint, (s, t, r), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord3f, glMultiTexCoord3fARB, GLfloat, (s, t, r), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord3d, glMultiTexCoord3dARB, GLdouble, (s, t, r), [0.0, 0.0, 0.0, 1.0];
    glMultiTexCoord4s, glMultiTexCoord4sARB, GLshort, (s, t, r, q), [0.0; 4];
    glMultiTexCoord4i, glMultiTexCoord4iARB, GLint, (s, t, r, q), [0.0; 4];
    glMultiTexCoord4f, glMultiTexCoord4fARB, GLfloat, (s, t, r, q), [0.0; 4];
    glMultiTexCoord4d, glMultiTexCoord4dARB, GLdouble, (s, t, r, q), [0.0; 4];
}
