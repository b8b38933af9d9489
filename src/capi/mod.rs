//! The C ABI: `extern "C"` entry points with the exact OpenGL (and, for
//! contexts, OSMesa) names and signatures. This layer converts raw pointers to
//! slices and `GLenum`s to typed enums (unknown values become
//! `GL_INVALID_ENUM`) and forwards to the current [`Context`]; no GL logic
//! lives here. No panic crosses the boundary: each GL entry point runs
//! under [`with_current`], the GLU, GLUT, GLX and OSMesa ones under
//! [`crate::guard`], and a GL call with no current context does nothing.

pub mod aliases;
pub mod buffers;
pub mod fbo;
pub mod gl;
pub mod glu_tess;
pub mod glut;
pub mod glut_devices;
pub mod glut_exports;
pub mod glx;
pub mod imaging;
pub mod osmesa;
pub mod pixels;
pub mod queries;
pub mod texture;
pub mod vertex_attribs;

// What `glut_exports` expects of its parent (it is shared with refglut/).
use crate as lib;
type Handle = glut::GerelGlut;
fn with_gl(f: &mut dyn FnMut(&mut dyn crate::Gl)) {
    glut::with_current_gl(f);
}

use crate::Context;
use crate::state::error::GlError;
use std::cell::Cell;
use std::panic::{AssertUnwindSafe, catch_unwind};

thread_local! {
    /// The context current on this thread (owned by whoever created it).
    static CURRENT: Cell<*mut Context> = const { Cell::new(std::ptr::null_mut()) };
}

/// This thread's tag for [`Context::current_on`] (never 0).
fn thread_tag() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static NEXT: AtomicU64 = AtomicU64::new(1);
    thread_local! {
        static TAG: u64 = NEXT.fetch_add(1, Ordering::Relaxed);
    }
    TAG.with(|t| *t)
}

/// Whether `ctx` is current on a thread other than this one: a make-current
/// call refuses it before it touches the context.
pub(crate) fn current_elsewhere(ctx: &Context) -> bool {
    let on = ctx.current_on.load(std::sync::atomic::Ordering::Acquire);
    on != 0 && on != thread_tag()
}

/// Make `ctx` current on this thread (null: none), releasing the one that
/// was; `false`, and nothing changed, when `ctx` is current on another
/// thread (GLX's `BadAccess`): two threads in one context would race on
/// all of its state (a glibc "double free" abort had followed).
#[must_use]
pub(crate) fn set_current(ctx: *mut Context) -> bool {
    use std::sync::atomic::Ordering;
    let (me, old) = (thread_tag(), current_ptr());
    if !ctx.is_null() && ctx != old {
        // SAFETY: a context being made current is live (its owner's contract:
        // OSMesa, GLX and GLUT pass their own, undestroyed).
        let claim = unsafe { &(*ctx).current_on };
        if let Err(other) = claim.compare_exchange(0, me, Ordering::AcqRel, Ordering::Acquire)
            && other != me
        {
            return false;
        }
    }
    if !old.is_null() && old != ctx {
        // SAFETY: the context current here is live: destroying it clears it
        // from this thread first.
        unsafe { &(*old).current_on }.store(0, Ordering::Release);
    }
    CURRENT.with(|c| c.set(ctx));
    true
}

/// The context current on this thread, or null.
pub(crate) fn current_ptr() -> *mut Context {
    CURRENT.with(|c| c.get())
}

/// Run `f` on the current context; `default` when there is none or `f` panics.
pub(crate) fn with_current<R>(default: R, f: impl FnOnce(&mut Context) -> R) -> R {
    let ptr = current_ptr();
    if ptr.is_null() {
        return default;
    }
    // SAFETY: a current context pointer comes from `Box::into_raw` in
    // `OSMesaCreateContext*` and stays valid until `OSMesaDestroyContext`, which
    // clears it from this thread first; GL calls are not re-entrant, so this is
    // the only reference alive during `f`.
    let ctx = unsafe { &mut *ptr };
    match catch_unwind(AssertUnwindSafe(|| f(ctx))) {
        Ok(r) => r,
        Err(payload) => {
            // A bug in gerel: said on stderr, and left for `glGetError` as GL
            // reports running out of resources.
            crate::guard::report("a GL command", payload.as_ref());
            // SAFETY: as above; the panicking borrow has ended.
            unsafe { (*ptr).record_error(GlError::OutOfMemory) };
            default
        }
    }
}

/// Convert a `GLenum` argument of a command display lists compile to a typed
/// enum, or report `GL_INVALID_ENUM` and return `None`. Inside `glNewList` the
/// error is compiled too and raised each time the list runs, as Mesa does.
pub(crate) fn enum_or_error<T: TryFrom<u32>>(ctx: &mut Context, value: u32) -> Option<T> {
    match T::try_from(value) {
        Ok(v) => Some(v),
        Err(_) => {
            ctx.command_error(GlError::InvalidEnum);
            None
        }
    }
}

/// As [`enum_or_error`], for the commands that are never compiled (queries,
/// client state, pixel store, list management): the error is raised now.
pub(crate) fn enum_or_error_now<T: TryFrom<u32>>(ctx: &mut Context, value: u32) -> Option<T> {
    match T::try_from(value) {
        Ok(v) => Some(v),
        Err(_) => {
            ctx.record_error(GlError::InvalidEnum);
            None
        }
    }
}

/// A slice from a C pointer and a count; `None` for a null pointer.
///
/// # Safety
/// A non-null `ptr` must point to `len` readable values of `T`.
pub(crate) unsafe fn slice<'a, T>(ptr: *const T, len: usize) -> Option<&'a [T]> {
    if ptr.is_null() {
        None
    } else {
        // SAFETY: guaranteed by the caller.
        Some(unsafe { std::slice::from_raw_parts(ptr, len) })
    }
}

/// The `n` bytes a pixel upload reads at the application's `p`: from the
/// bound `GL_PIXEL_UNPACK_BUFFER` at offset `p` (empty when they do not fit
/// there or the buffer is mapped, which the command then refuses), else from
/// client memory (`None` for a null pointer).
///
/// # Safety
/// Without an unpack buffer, `p` must point to `n` readable bytes or be null.
pub(crate) unsafe fn unpack_bytes<'a>(c: &Context, p: *const std::ffi::c_void, n: usize) -> Option<&'a [u8]> {
    if c.buffers.pixel_unpack != 0 {
        let Some(addr) = c.buffers.unpack_source(p as usize, n) else { return Some(&[]) };
        // SAFETY: the range lies inside the buffer's data store.
        return Some(unsafe { std::slice::from_raw_parts(addr as *const u8, n) });
    }
    // SAFETY: forwarded from the caller.
    unsafe { slice(p.cast::<u8>(), n) }
}

/// [`unpack_bytes`] for `glBitmap` and `glPolygonStipple`, which check the
/// unpack buffer themselves: bytes that do not fit in it, or a mapped one,
/// are `GL_INVALID_OPERATION` (`_mesa_validate_pbo_access`) and `Err`.
///
/// # Safety
/// As [`unpack_bytes`].
pub(crate) unsafe fn unpack_image<'a>(
    c: &mut Context,
    p: *const std::ffi::c_void,
    n: usize,
) -> Result<Option<&'a [u8]>, GlError> {
    if c.buffers.pixel_unpack != 0 && c.buffers.unpack_source(p as usize, n).is_none() {
        c.record_error(GlError::InvalidOperation);
        return Err(GlError::InvalidOperation);
    }
    // SAFETY: forwarded from the caller.
    Ok(unsafe { unpack_bytes(c, p, n) })
}

/// Where a pixel read of `n` bytes writes for the application's `p`: into
/// the bound `GL_PIXEL_PACK_BUFFER` at offset `p` (`None` when it does not
/// fit: `GL_INVALID_OPERATION` raised), else `p` (`None` when null).
pub(crate) fn pack_destination(c: &mut Context, p: *mut std::ffi::c_void, n: usize) -> Option<*mut u8> {
    if c.buffers.pixel_pack != 0 {
        let addr = c.buffers.pack_target(p as usize, n);
        if addr.is_none() {
            c.record_error(GlError::InvalidOperation);
        }
        return addr.map(|a| a as *mut u8);
    }
    (!p.is_null()).then_some(p.cast::<u8>())
}
