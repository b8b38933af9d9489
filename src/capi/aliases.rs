//! Entry points under the names of the extensions they came from (`…ARB`,
//! `…EXT`, `…SGIS`, `…MESA`), each the core function it became: what
//! Mesa's libGL exports, and what programs ask `glXGetProcAddress` for after
//! reading the extension string. (Written out: cbindgen reads no macros.)
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments, missing_docs)]

use super::{gl, pixels, texture, vertex_attribs};
use crate::consts::*;
use std::ffi::c_void;

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glAreTexturesResidentEXT(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    unsafe { texture::glAreTexturesResident(n, textures, residences) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindTextureEXT(target: GLenum, texture: GLuint) {
    texture::glBindTexture(target, texture)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage1DARB(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const c_void,
) {
    texture::glCompressedTexImage1D(target, level, internalformat, width, border, image_size, data)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage2DARB(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const c_void,
) {
    texture::glCompressedTexImage2D(target, level, internalformat, width, height, border, image_size, data)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage1DARB(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    image_size: GLsizei,
    data: *const c_void,
) {
    texture::glCompressedTexSubImage1D(target, level, xoffset, width, format, image_size, data)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage2DARB(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    image_size: GLsizei,
    data: *const c_void,
) {
    texture::glCompressedTexSubImage2D(target, level, xoffset, yoffset, width, height, format, image_size, data)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage3DARB(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const c_void,
) {
    texture::glCompressedTexImage3D(target, level, internalformat, width, height, depth, border, image_size, data)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage3DARB(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    image_size: GLsizei,
    data: *const c_void,
) {
    texture::glCompressedTexSubImage3D(
        target, level, xoffset, yoffset, zoffset, width, height, depth, format, image_size, data,
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexImage1DEXT(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    texture::glCopyTexImage1D(target, level, internalformat, x, y, width, border)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexImage2DEXT(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    texture::glCopyTexImage2D(target, level, internalformat, x, y, width, height, border)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexSubImage1DEXT(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    texture::glCopyTexSubImage1D(target, level, xoffset, x, y, width)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexSubImage2DEXT(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    texture::glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteTexturesEXT(n: GLsizei, textures: *const GLuint) {
    unsafe { texture::glDeleteTextures(n, textures) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawRangeElementsEXT(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    ty: GLenum,
    indices: *const c_void,
) {
    unsafe { gl::glDrawRangeElements(mode, start, end, count, ty, indices) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenTexturesEXT(n: GLsizei, textures: *mut GLuint) {
    unsafe { texture::glGenTextures(n, textures) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetCompressedTexImageARB(target: GLenum, level: GLint, img: *mut c_void) {
    texture::glGetCompressedTexImage(target, level, img)
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsTextureEXT(texture: GLuint) -> GLboolean {
    texture::glIsTexture(texture)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixdARB(m: *const GLdouble) {
    unsafe { gl::glLoadTransposeMatrixd(m) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixfARB(m: *const GLfloat) {
    unsafe { gl::glLoadTransposeMatrixf(m) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixdARB(m: *const GLdouble) {
    unsafe { gl::glMultTransposeMatrixd(m) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixfARB(m: *const GLfloat) {
    unsafe { gl::glMultTransposeMatrixf(m) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameterfSGIS(pname: GLenum, param: GLfloat) {
    vertex_attribs::glPointParameterf(pname, param)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameterfvSGIS(pname: GLenum, params: *const GLfloat) {
    unsafe { vertex_attribs::glPointParameterfv(pname, params) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPrioritizeTexturesEXT(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) {
    unsafe { texture::glPrioritizeTextures(n, textures, priorities) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage1DEXT(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    unsafe { texture::glTexSubImage1D(target, level, xoffset, width, format, ty, pixels) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage2DEXT(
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
    unsafe { texture::glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, ty, pixels) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2dMESA(x: GLdouble, y: GLdouble) {
    pixels::glWindowPos2d(x, y)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2dvMESA(v: *const GLdouble) {
    unsafe { pixels::glWindowPos2dv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2fMESA(x: GLfloat, y: GLfloat) {
    pixels::glWindowPos2f(x, y)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2fvMESA(v: *const GLfloat) {
    unsafe { pixels::glWindowPos2fv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2iMESA(x: GLint, y: GLint) {
    pixels::glWindowPos2i(x, y)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2ivMESA(v: *const GLint) {
    unsafe { pixels::glWindowPos2iv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos2sMESA(x: GLshort, y: GLshort) {
    pixels::glWindowPos2s(x, y)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos2svMESA(v: *const GLshort) {
    unsafe { pixels::glWindowPos2sv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3dMESA(x: GLdouble, y: GLdouble, z: GLdouble) {
    pixels::glWindowPos3d(x, y, z)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3dvMESA(v: *const GLdouble) {
    unsafe { pixels::glWindowPos3dv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3fMESA(x: GLfloat, y: GLfloat, z: GLfloat) {
    pixels::glWindowPos3f(x, y, z)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3fvMESA(v: *const GLfloat) {
    unsafe { pixels::glWindowPos3fv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3iMESA(x: GLint, y: GLint, z: GLint) {
    pixels::glWindowPos3i(x, y, z)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3ivMESA(v: *const GLint) {
    unsafe { pixels::glWindowPos3iv(v) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glWindowPos3sMESA(x: GLshort, y: GLshort, z: GLshort) {
    pixels::glWindowPos3s(x, y, z)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glWindowPos3svMESA(v: *const GLshort) {
    unsafe { pixels::glWindowPos3sv(v) }
}
