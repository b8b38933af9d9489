//! Framebuffer-object entry points (`GL_EXT_framebuffer_object`,
//! `GL_EXT_framebuffer_blit`, `GL_EXT_framebuffer_multisample`,
//! `GL_ARB_framebuffer_object`), under their EXT names and GL 3.0's.
#![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]

use super::{slice, with_current};
use crate::consts::*;
use crate::state::error::GlError;

/// The names of `glGen*`, written to `out` (room for them is the caller's).
unsafe fn write_names(names: &[u32], out: *mut GLuint) {
    if !out.is_null() {
        // SAFETY: the application passes room for the names it asked for.
        unsafe { std::ptr::copy_nonoverlapping(names.as_ptr(), out, names.len()) };
    }
}

/// The names a `glDelete*` passes, or `GL_INVALID_VALUE` for a negative count.
fn delete_names(c: &mut crate::Context, n: GLsizei, names: *const GLuint, renderbuffers: bool) {
    if n < 0 {
        return c.record_error(GlError::InvalidValue);
    }
    // SAFETY: the application passes n names.
    if let Some(names) = unsafe { slice(names, n as usize) } {
        if renderbuffers { c.delete_renderbuffers(names) } else { c.delete_framebuffers(names) }
    }
}

/// Write one queried value.
unsafe fn write_one(v: Option<i32>, params: *mut GLint) {
    if let Some(v) = v
        && !params.is_null()
    {
        // SAFETY: the application passes room for one value.
        unsafe { params.write(v) };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenFramebuffers(n: GLsizei, framebuffers: *mut GLuint) {
    unsafe { write_names(&with_current(Vec::new(), |c| c.gen_fbo_names(n, false)), framebuffers) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenFramebuffersEXT(n: GLsizei, framebuffers: *mut GLuint) {
    // SAFETY: forwarded from the caller.
    unsafe { glGenFramebuffers(n, framebuffers) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteFramebuffers(n: GLsizei, framebuffers: *const GLuint) {
    with_current((), |c| delete_names(c, n, framebuffers, false))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteFramebuffersEXT(n: GLsizei, framebuffers: *const GLuint) {
    // SAFETY: forwarded from the caller.
    unsafe { glDeleteFramebuffers(n, framebuffers) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindFramebuffer(target: GLenum, framebuffer: GLuint) {
    with_current((), |c| c.bind_framebuffer(target, framebuffer))
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindFramebufferEXT(target: GLenum, framebuffer: GLuint) {
    glBindFramebuffer(target, framebuffer)
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsFramebuffer(framebuffer: GLuint) -> GLboolean {
    with_current(0, |c| c.is_framebuffer(framebuffer) as GLboolean)
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsFramebufferEXT(framebuffer: GLuint) -> GLboolean {
    glIsFramebuffer(framebuffer)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCheckFramebufferStatus(target: GLenum) -> GLenum {
    with_current(0, |c| c.check_framebuffer_status(target))
}

#[unsafe(no_mangle)]
pub extern "C" fn glCheckFramebufferStatusEXT(target: GLenum) -> GLenum {
    glCheckFramebufferStatus(target)
}

#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture1D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    with_current((), |c| c.framebuffer_texture(target, attachment, textarget, texture, level, 0, 1))
}

#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture1DEXT(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    glFramebufferTexture1D(target, attachment, textarget, texture, level)
}

#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture2D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    with_current((), |c| c.framebuffer_texture(target, attachment, textarget, texture, level, 0, 2))
}

#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture2DEXT(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    glFramebufferTexture2D(target, attachment, textarget, texture, level)
}

#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture3D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
    zoffset: GLint,
) {
    with_current((), |c| c.framebuffer_texture(target, attachment, textarget, texture, level, zoffset, 3))
}

#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture3DEXT(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
    zoffset: GLint,
) {
    glFramebufferTexture3D(target, attachment, textarget, texture, level, zoffset)
}

#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferRenderbuffer(
    target: GLenum,
    attachment: GLenum,
    renderbuffertarget: GLenum,
    renderbuffer: GLuint,
) {
    with_current((), |c| c.framebuffer_renderbuffer(target, attachment, renderbuffertarget, renderbuffer))
}

#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferRenderbufferEXT(
    target: GLenum,
    attachment: GLenum,
    renderbuffertarget: GLenum,
    renderbuffer: GLuint,
) {
    glFramebufferRenderbuffer(target, attachment, renderbuffertarget, renderbuffer)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFramebufferAttachmentParameteriv(
    target: GLenum,
    attachment: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    unsafe {
        write_one(with_current(None, |c| c.get_framebuffer_attachment_parameter(target, attachment, pname)), params)
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFramebufferAttachmentParameterivEXT(
    target: GLenum,
    attachment: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    // SAFETY: forwarded from the caller.
    unsafe { glGetFramebufferAttachmentParameteriv(target, attachment, pname, params) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenRenderbuffers(n: GLsizei, renderbuffers: *mut GLuint) {
    unsafe { write_names(&with_current(Vec::new(), |c| c.gen_fbo_names(n, true)), renderbuffers) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenRenderbuffersEXT(n: GLsizei, renderbuffers: *mut GLuint) {
    // SAFETY: forwarded from the caller.
    unsafe { glGenRenderbuffers(n, renderbuffers) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteRenderbuffers(n: GLsizei, renderbuffers: *const GLuint) {
    with_current((), |c| delete_names(c, n, renderbuffers, true))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteRenderbuffersEXT(n: GLsizei, renderbuffers: *const GLuint) {
    // SAFETY: forwarded from the caller.
    unsafe { glDeleteRenderbuffers(n, renderbuffers) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindRenderbuffer(target: GLenum, renderbuffer: GLuint) {
    with_current((), |c| c.bind_renderbuffer(target, renderbuffer))
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindRenderbufferEXT(target: GLenum, renderbuffer: GLuint) {
    glBindRenderbuffer(target, renderbuffer)
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsRenderbuffer(renderbuffer: GLuint) -> GLboolean {
    with_current(0, |c| c.is_renderbuffer(renderbuffer) as GLboolean)
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsRenderbufferEXT(renderbuffer: GLuint) -> GLboolean {
    glIsRenderbuffer(renderbuffer)
}

#[unsafe(no_mangle)]
pub extern "C" fn glRenderbufferStorage(target: GLenum, internalformat: GLenum, width: GLsizei, height: GLsizei) {
    with_current((), |c| c.renderbuffer_storage(target, internalformat, width, height))
}

#[unsafe(no_mangle)]
pub extern "C" fn glRenderbufferStorageEXT(target: GLenum, internalformat: GLenum, width: GLsizei, height: GLsizei) {
    glRenderbufferStorage(target, internalformat, width, height)
}

#[unsafe(no_mangle)]
pub extern "C" fn glRenderbufferStorageMultisample(
    target: GLenum,
    samples: GLsizei,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    with_current((), |c| c.renderbuffer_storage_multisample(target, samples, internalformat, width, height))
}

#[unsafe(no_mangle)]
pub extern "C" fn glRenderbufferStorageMultisampleEXT(
    target: GLenum,
    samples: GLsizei,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    glRenderbufferStorageMultisample(target, samples, internalformat, width, height)
}

/// `glFramebufferTextureLayer`: a layer of a 3D texture (gerel has no array
/// textures) is its slice, as `glFramebufferTexture3D` attaches it.
#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTextureLayer(
    target: GLenum,
    attachment: GLenum,
    texture: GLuint,
    level: GLint,
    layer: GLint,
) {
    with_current((), |c| c.framebuffer_texture_layer(target, attachment, texture, level, layer))
}

#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTextureLayerEXT(
    target: GLenum,
    attachment: GLenum,
    texture: GLuint,
    level: GLint,
    layer: GLint,
) {
    glFramebufferTextureLayer(target, attachment, texture, level, layer)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetRenderbufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    unsafe { write_one(with_current(None, |c| c.get_renderbuffer_parameter(target, pname)), params) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetRenderbufferParameterivEXT(target: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded from the caller.
    unsafe { glGetRenderbufferParameteriv(target, pname, params) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glGenerateMipmap(target: GLenum) {
    with_current((), |c| c.generate_mipmap(target))
}

#[unsafe(no_mangle)]
pub extern "C" fn glGenerateMipmapEXT(target: GLenum) {
    glGenerateMipmap(target)
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glBlitFramebuffer(
    src_x0: GLint,
    src_y0: GLint,
    src_x1: GLint,
    src_y1: GLint,
    dst_x0: GLint,
    dst_y0: GLint,
    dst_x1: GLint,
    dst_y1: GLint,
    mask: GLbitfield,
    filter: GLenum,
) {
    with_current((), |c| {
        c.blit_framebuffer([src_x0, src_y0, src_x1, src_y1], [dst_x0, dst_y0, dst_x1, dst_y1], mask, filter)
    })
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glBlitFramebufferEXT(
    src_x0: GLint,
    src_y0: GLint,
    src_x1: GLint,
    src_y1: GLint,
    dst_x0: GLint,
    dst_y0: GLint,
    dst_x1: GLint,
    dst_y1: GLint,
    mask: GLbitfield,
    filter: GLenum,
) {
    glBlitFramebuffer(src_x0, src_y0, src_x1, src_y1, dst_x0, dst_y0, dst_x1, dst_y1, mask, filter)
}
