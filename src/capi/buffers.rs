//! Buffer-object entry points (GL 1.5 and `GL_ARB_vertex_buffer_object`).
#![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]

use super::{slice, with_current};
use crate::consts::*;
use crate::state::error::GlError;
use std::ffi::c_void;

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenBuffers(n: GLsizei, buffers: *mut GLuint) {
    with_current((), |c| {
        let names = c.gen_buffers(n);
        if !buffers.is_null() {
            // SAFETY: the application passes room for n names.
            unsafe { std::ptr::copy_nonoverlapping(names.as_ptr(), buffers, names.len()) };
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteBuffers(n: GLsizei, buffers: *const GLuint) {
    with_current((), |c| {
        if n < 0 {
            return c.record_error(GlError::InvalidValue);
        }
        // SAFETY: the application passes n names.
        if let Some(names) = unsafe { slice(buffers, n as usize) } {
            c.delete_buffers(names);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindBuffer(target: GLenum, buffer: GLuint) {
    with_current((), |c| c.bind_buffer(target, buffer));
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsBuffer(buffer: GLuint) -> GLboolean {
    with_current(0, |c| c.is_buffer(buffer) as GLboolean)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBufferData(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) {
    with_current((), |c| {
        // SAFETY: the application passes `size` bytes (or NULL).
        let d = if size > 0 { unsafe { slice(data.cast::<u8>(), size as usize) } } else { None };
        c.buffer_data(target, size, d, usage);
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) {
    with_current((), |c| {
        if size < 0 || offset < 0 {
            return c.record_error(GlError::InvalidValue);
        }
        // SAFETY: the application passes `size` bytes.
        let d = unsafe { slice(data.cast::<u8>(), size as usize) }.unwrap_or(&[]);
        c.buffer_sub_data(target, offset, d);
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) {
    with_current((), |c| {
        if size < 0 || offset < 0 {
            return c.record_error(GlError::InvalidValue);
        }
        if data.is_null() {
            return;
        }
        // SAFETY: the application passes room for `size` bytes.
        let out = unsafe { std::slice::from_raw_parts_mut(data.cast::<u8>(), size as usize) };
        c.get_buffer_sub_data(target, offset, out);
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapBuffer(target: GLenum, access: GLenum) -> *mut c_void {
    with_current(std::ptr::null_mut(), |c| c.map_buffer(target, access).cast())
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapBufferRange(
    target: GLenum,
    offset: GLintptr,
    length: GLsizeiptr,
    access: GLbitfield,
) -> *mut c_void {
    with_current(std::ptr::null_mut(), |c| c.map_buffer_range(target, offset, length, access).cast())
}

#[unsafe(no_mangle)]
pub extern "C" fn glFlushMappedBufferRange(target: GLenum, offset: GLintptr, length: GLsizeiptr) {
    with_current((), |c| c.flush_mapped_buffer_range(target, offset, length))
}

#[unsafe(no_mangle)]
pub extern "C" fn glUnmapBuffer(target: GLenum) -> GLboolean {
    with_current(0, |c| c.unmap_buffer(target) as GLboolean)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current(None, |c| c.get_buffer_parameter(target, pname))
        && !params.is_null()
    {
        // SAFETY: the application passes room for one value.
        unsafe { params.write(v) };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferPointerv(target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    with_current((), |c| {
        if pname != GL_BUFFER_MAP_POINTER {
            return c.record_error(GlError::InvalidEnum);
        }
        let p = c.buffer_map_pointer(target);
        if !params.is_null() {
            // SAFETY: the application passes room for one pointer.
            unsafe { params.write(p.cast()) };
        }
    });
}

// The ARB names of the same commands.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenBuffersARB(n: GLsizei, buffers: *mut GLuint) {
    unsafe { glGenBuffers(n, buffers) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteBuffersARB(n: GLsizei, buffers: *const GLuint) {
    unsafe { glDeleteBuffers(n, buffers) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindBufferARB(target: GLenum, buffer: GLuint) {
    glBindBuffer(target, buffer)
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsBufferARB(buffer: GLuint) -> GLboolean {
    glIsBuffer(buffer)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBufferDataARB(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) {
    unsafe { glBufferData(target, size, data, usage) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBufferSubDataARB(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) {
    unsafe { glBufferSubData(target, offset, size, data) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferSubDataARB(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) {
    unsafe { glGetBufferSubData(target, offset, size, data) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapBufferARB(target: GLenum, access: GLenum) -> *mut c_void {
    glMapBuffer(target, access)
}

#[unsafe(no_mangle)]
pub extern "C" fn glUnmapBufferARB(target: GLenum) -> GLboolean {
    glUnmapBuffer(target)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferParameterivARB(target: GLenum, pname: GLenum, params: *mut GLint) {
    unsafe { glGetBufferParameteriv(target, pname, params) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferPointervARB(target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    unsafe { glGetBufferPointerv(target, pname, params) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut c_void) {
    with_current((), |c| {
        if !c.outside_begin_end() {
            return;
        }
        let a = &c.arrays;
        let p = match pname {
            GL_VERTEX_ARRAY_POINTER => a.vertex.address,
            GL_NORMAL_ARRAY_POINTER => a.normal.address,
            GL_COLOR_ARRAY_POINTER => a.color.address,
            GL_TEXTURE_COORD_ARRAY_POINTER => a.texcoord[c.state.texture.client_active].address,
            GL_EDGE_FLAG_ARRAY_POINTER => a.edge_flag.address,
            GL_SECONDARY_COLOR_ARRAY_POINTER => a.secondary_color.address,
            GL_FOG_COORDINATE_ARRAY_POINTER => a.fog_coord.address,
            GL_INDEX_ARRAY_POINTER => a.index.address,
            _ => return c.record_error(GlError::InvalidEnum),
        };
        if !params.is_null() {
            // SAFETY: the application passes room for one pointer.
            unsafe { params.write(p as *mut c_void) };
        }
    });
}
