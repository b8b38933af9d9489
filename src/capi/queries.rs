//! Occlusion queries at the C ABI (GL 1.5, also under the
//! `GL_ARB_occlusion_query` names).
#![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]

use super::{slice, with_current};
use crate::consts::*;
use crate::state::error::GlError;

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    with_current((), |c| {
        let names = c.gen_queries(n);
        if !ids.is_null() {
            for (k, name) in names.enumerate() {
                // SAFETY: the application passes room for `n` names.
                unsafe { ids.add(k).write(name) };
            }
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    with_current((), |c| {
        if n < 0 {
            return c.record_error(GlError::InvalidValue);
        }
        // SAFETY: the application passes `n` names.
        if let Some(names) = unsafe { slice(ids, n as usize) } {
            c.delete_queries(names);
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    with_current(0, |c| c.is_query(id) as GLboolean)
}

#[unsafe(no_mangle)]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    with_current((), |c| c.begin_query(target, id));
}

#[unsafe(no_mangle)]
pub extern "C" fn glEndQuery(target: GLenum) {
    with_current((), |c| c.end_query(target));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    with_current((), |c| {
        if let Some(v) = c.get_query(target, pname)
            && !params.is_null()
        {
            // SAFETY: the application passes room for one value.
            unsafe { params.write(v.clamp(0, i32::MAX as i64) as GLint) };
        }
    });
}

/// `glGetQueryObject*v`: the value written as `T` (Mesa clamps a count
/// too large for the type).
///
/// # Safety
/// `params` is null or has room for one `T`.
unsafe fn get_query_object<T>(id: GLuint, pname: GLenum, params: *mut T, convert: fn(u64) -> T) {
    with_current((), |c| {
        if let Some(v) = c.get_query_object(id, pname)
            && !params.is_null()
        {
            // SAFETY: forwarded from the caller.
            unsafe { params.write(convert(v)) };
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    unsafe { get_query_object(id, pname, params, |v| v.min(i32::MAX as u64) as GLint) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    unsafe { get_query_object(id, pname, params, |v| v.min(u32::MAX as u64) as GLuint) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenQueriesARB(n: GLsizei, ids: *mut GLuint) {
    unsafe { glGenQueries(n, ids) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteQueriesARB(n: GLsizei, ids: *const GLuint) {
    unsafe { glDeleteQueries(n, ids) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsQueryARB(id: GLuint) -> GLboolean {
    glIsQuery(id)
}

#[unsafe(no_mangle)]
pub extern "C" fn glBeginQueryARB(target: GLenum, id: GLuint) {
    glBeginQuery(target, id);
}

#[unsafe(no_mangle)]
pub extern "C" fn glEndQueryARB(target: GLenum) {
    glEndQuery(target);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryivARB(target: GLenum, pname: GLenum, params: *mut GLint) {
    unsafe { glGetQueryiv(target, pname, params) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryObjectivARB(id: GLuint, pname: GLenum, params: *mut GLint) {
    unsafe { glGetQueryObjectiv(id, pname, params) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryObjectuivARB(id: GLuint, pname: GLenum, params: *mut GLuint) {
    unsafe { glGetQueryObjectuiv(id, pname, params) }
}
