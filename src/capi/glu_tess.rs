//! The GLU tessellator's C entry points: a `GLUtesselator *` is a
//! [`Tessellator`] with the program's callbacks. Calls on a tessellator
//! from inside one of its own callbacks (libGLU leaves them undefined) are
//! ignored, so the object a callback is running for is never changed under it.
#![allow(non_snake_case, non_camel_case_types, clippy::missing_safety_doc, missing_docs)]

use crate::consts::{GLboolean, GLdouble, GLenum};
use crate::glu::consts::*;
use crate::glu::tess::{TessCallbacks, Tessellator};
use crate::guard::guard;
use std::cell::RefCell;
use std::ffi::c_void;

/// `GLUtesselator`, opaque to C (declared in `glu.h`'s preamble).
pub struct GLUtesselator {
    _private: [u8; 0],
}

/// `_GLUfuncptr`: a callback of any type, cast by the program.
pub type _GLUfuncptr = Option<unsafe extern "C" fn()>;

/// libGLU's internal `GLU_TESS_MESH`: accepted and never called.
const GLU_TESS_MESH: GLenum = 100112;

/// The program's callbacks; a `*_DATA` one is called in preference to the
/// plain one, as libGLU does.
#[derive(Default)]
struct Callbacks {
    begin: _GLUfuncptr,
    begin_data: _GLUfuncptr,
    edge_flag: _GLUfuncptr,
    edge_flag_data: _GLUfuncptr,
    vertex: _GLUfuncptr,
    vertex_data: _GLUfuncptr,
    end: _GLUfuncptr,
    end_data: _GLUfuncptr,
    error: _GLUfuncptr,
    error_data: _GLUfuncptr,
    combine: _GLUfuncptr,
    combine_data: _GLUfuncptr,
    /// The last edge-flag callback set (plain or `_DATA`) was not null.
    flag_boundary: bool,
}

struct TessObject {
    tess: Tessellator,
    callbacks: Callbacks,
}

type Data = *mut c_void;

// SAFETY (for every `transmute` below): the program registered the pointer
// for this callback kind, whose C type is the one it is called with here.
impl TessCallbacks for Callbacks {
    fn begin(&mut self, primitive: u32, polygon: usize) {
        unsafe {
            if let Some(f) = self.begin_data {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLenum, Data)>(f)(
                    primitive,
                    polygon as Data,
                )
            } else if let Some(f) = self.begin {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLenum)>(f)(primitive)
            }
        }
    }

    fn edge_flag(&mut self, boundary: bool, polygon: usize) {
        let flag = boundary as GLboolean;
        unsafe {
            if let Some(f) = self.edge_flag_data {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLboolean, Data)>(f)(
                    flag,
                    polygon as Data,
                )
            } else if let Some(f) = self.edge_flag {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLboolean)>(f)(flag)
            }
        }
    }

    fn vertex(&mut self, data: usize, polygon: usize) {
        unsafe {
            if let Some(f) = self.vertex_data {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(Data, Data)>(f)(
                    data as Data,
                    polygon as Data,
                )
            } else if let Some(f) = self.vertex {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(Data)>(f)(data as Data)
            }
        }
    }

    fn end(&mut self, polygon: usize) {
        unsafe {
            if let Some(f) = self.end_data {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(Data)>(f)(polygon as Data)
            } else if let Some(f) = self.end {
                f()
            }
        }
    }

    fn combine(&mut self, coords: [f64; 3], data: [usize; 4], weights: [f32; 4], polygon: usize) -> usize {
        let mut coords = coords;
        let mut data = data.map(|d| d as Data);
        let mut weights = weights;
        let mut out: Data = std::ptr::null_mut();
        type Combine = unsafe extern "C" fn(*mut GLdouble, *mut Data, *mut f32, *mut Data);
        type CombineData = unsafe extern "C" fn(*mut GLdouble, *mut Data, *mut f32, *mut Data, Data);
        unsafe {
            if let Some(f) = self.combine_data {
                std::mem::transmute::<unsafe extern "C" fn(), CombineData>(f)(
                    coords.as_mut_ptr(),
                    data.as_mut_ptr(),
                    weights.as_mut_ptr(),
                    &mut out,
                    polygon as Data,
                )
            } else if let Some(f) = self.combine {
                std::mem::transmute::<unsafe extern "C" fn(), Combine>(f)(
                    coords.as_mut_ptr(),
                    data.as_mut_ptr(),
                    weights.as_mut_ptr(),
                    &mut out,
                )
            }
        }
        out as usize
    }

    fn error(&mut self, code: u32, polygon: usize) {
        unsafe {
            if let Some(f) = self.error_data {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLenum, Data)>(f)(
                    code,
                    polygon as Data,
                )
            } else if let Some(f) = self.error {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLenum)>(f)(code)
            }
        }
    }

    fn flags_boundary(&self) -> bool {
        self.flag_boundary
    }

    fn renders(&self) -> bool {
        [
            self.begin,
            self.begin_data,
            self.end,
            self.end_data,
            self.vertex,
            self.vertex_data,
            self.edge_flag,
            self.edge_flag_data,
        ]
        .iter()
        .any(Option::is_some)
    }
}

/// Runs `f` on the tessellator behind `tess`, unless it is null or busy
/// (the call comes from one of its callbacks).
fn with_tess<R: Default>(tess: *mut GLUtesselator, f: impl FnOnce(&mut Tessellator, &mut Callbacks) -> R) -> R {
    // SAFETY: non-null tessellator pointers come from gluNewTess; the
    // RefCell is only ever reached through a shared reference.
    let Some(cell) = (unsafe { tess.cast::<RefCell<TessObject>>().as_ref() }) else { return R::default() };
    let Ok(mut obj) = cell.try_borrow_mut() else { return R::default() };
    let TessObject { tess, callbacks } = &mut *obj;
    f(tess, callbacks)
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNewTess() -> *mut GLUtesselator {
    guard("gluNewTess", || {
        let obj = TessObject { tess: Tessellator::new(), callbacks: Callbacks::default() };
        Box::into_raw(Box::new(RefCell::new(obj))).cast()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluDeleteTess(tess: *mut GLUtesselator) {
    guard("gluDeleteTess", || {
        // SAFETY: as in with_tess. A call from one of its own callbacks
        // finds it borrowed and is ignored; otherwise nothing holds it once
        // `finish` (whose error callbacks cannot re-enter it) returns.
        let Some(cell) = (unsafe { tess.cast::<RefCell<TessObject>>().as_ref() }) else { return };
        let Ok(mut obj) = cell.try_borrow_mut() else { return };
        let TessObject { tess: t, callbacks } = &mut *obj;
        t.finish(callbacks);
        drop(obj);
        // SAFETY: from gluNewTess, deleted once, not in use.
        drop(unsafe { Box::from_raw(tess.cast::<RefCell<TessObject>>()) });
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessBeginPolygon(tess: *mut GLUtesselator, data: *mut c_void) {
    guard("gluTessBeginPolygon", || with_tess(tess, |t, cb| t.begin_polygon(cb, data as usize)))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessBeginContour(tess: *mut GLUtesselator) {
    guard("gluTessBeginContour", || with_tess(tess, |t, cb| t.begin_contour(cb)))
}

/// A null `location` is ignored (libGLU would read through it).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessVertex(tess: *mut GLUtesselator, location: *mut GLdouble, data: *mut c_void) {
    guard("gluTessVertex", || {
        if location.is_null() {
            return;
        }
        // SAFETY: a GLdouble[3], as the call's contract says.
        let coords = unsafe { std::ptr::read_unaligned(location.cast::<[f64; 3]>()) };
        with_tess(tess, |t, cb| t.vertex(cb, coords, data as usize))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessEndContour(tess: *mut GLUtesselator) {
    guard("gluTessEndContour", || with_tess(tess, |t, cb| t.end_contour(cb)))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessEndPolygon(tess: *mut GLUtesselator) {
    guard("gluTessEndPolygon", || with_tess(tess, |t, cb| t.end_polygon(cb)))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessProperty(tess: *mut GLUtesselator, which: GLenum, data: GLdouble) {
    guard("gluTessProperty", || with_tess(tess, |t, cb| t.set_property(cb, which, data)))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluGetTessProperty(tess: *mut GLUtesselator, which: GLenum, data: *mut GLdouble) {
    guard("gluGetTessProperty", || {
        let value = with_tess(tess, |t, cb| Some(t.property(cb, which)));
        if let Some(value) = value
            && !data.is_null()
        {
            // SAFETY: the program's GLdouble.
            unsafe { data.write_unaligned(value) };
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessNormal(tess: *mut GLUtesselator, x: GLdouble, y: GLdouble, z: GLdouble) {
    guard("gluTessNormal", || with_tess(tess, |t, _| t.set_normal([x, y, z])))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessCallback(tess: *mut GLUtesselator, which: GLenum, callback: _GLUfuncptr) {
    guard("gluTessCallback", || {
        with_tess(tess, |t, cb| {
            let slot = match which {
                GLU_TESS_BEGIN => &mut cb.begin,
                GLU_TESS_BEGIN_DATA => &mut cb.begin_data,
                GLU_TESS_EDGE_FLAG => {
                    cb.flag_boundary = callback.is_some();
                    &mut cb.edge_flag
                }
                GLU_TESS_EDGE_FLAG_DATA => {
                    cb.flag_boundary = callback.is_some();
                    &mut cb.edge_flag_data
                }
                GLU_TESS_VERTEX => &mut cb.vertex,
                GLU_TESS_VERTEX_DATA => &mut cb.vertex_data,
                GLU_TESS_END => &mut cb.end,
                GLU_TESS_END_DATA => &mut cb.end_data,
                GLU_TESS_ERROR => &mut cb.error,
                GLU_TESS_ERROR_DATA => &mut cb.error_data,
                GLU_TESS_COMBINE => &mut cb.combine,
                GLU_TESS_COMBINE_DATA => &mut cb.combine_data,
                GLU_TESS_MESH => return,
                _ => return t.report(cb, GLU_INVALID_ENUM),
            };
            *slot = callback;
        })
    })
}

/// GLU 1.1's `gluBeginPolygon`: a polygon and its first contour.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBeginPolygon(tess: *mut GLUtesselator) {
    guard("gluBeginPolygon", || {
        with_tess(tess, |t, cb| {
            t.begin_polygon(cb, 0);
            t.begin_contour(cb);
        })
    })
}

/// GLU 1.1's `gluNextContour`: the contour's type is ignored, as libGLU does.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluNextContour(tess: *mut GLUtesselator, _type: GLenum) {
    guard("gluNextContour", || {
        with_tess(tess, |t, cb| {
            t.end_contour(cb);
            t.begin_contour(cb);
        })
    })
}

/// GLU 1.1's `gluEndPolygon`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluEndPolygon(tess: *mut GLUtesselator) {
    guard("gluEndPolygon", || {
        with_tess(tess, |t, cb| {
            t.end_contour(cb);
            t.end_polygon(cb);
        })
    })
}
