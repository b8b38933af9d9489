//! The one policy for a panic inside a C entry point: it never unwinds into
//! the caller's C frames (undefined behaviour, in practice an abort). The
//! panic is a bug in gerel: it is reported on stderr once, naming the entry
//! point, and the call returns what a failed call of its kind returns (null,
//! 0, `False`, nothing). GL commands go through `capi::with_current`,
//! which also leaves `GL_OUT_OF_MEMORY` for `glGetError`; the GLU, GLUT, GLX
//! and OSMesa entry points through [`guard`]. The C callbacks GLUT calls run
//! inside `glutMainLoop`'s guard but are C: a Rust panic cannot come from them.

use std::ffi::{c_char, c_int, c_uint, c_ulong};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// What an entry point returns when its body panicked.
pub trait OnPanic {
    /// The failed call's result.
    fn on_panic() -> Self;
}

impl OnPanic for () {
    fn on_panic() {}
}

macro_rules! zero_on_panic {
    ($($t:ty),*) => {
        $(impl OnPanic for $t {
            fn on_panic() -> Self {
                0 as $t
            }
        })*
    };
}
zero_on_panic!(c_int, c_uint, c_ulong, u8, c_char, f32, f64);

impl<T> OnPanic for *const T {
    fn on_panic() -> Self {
        std::ptr::null()
    }
}

impl<T> OnPanic for *mut T {
    fn on_panic() -> Self {
        std::ptr::null_mut()
    }
}

impl<T> OnPanic for Option<T> {
    fn on_panic() -> Self {
        None
    }
}

/// Run the body of entry point `name`; if it panics, report the panic and
/// return [`OnPanic::on_panic`].
pub fn guard<R: OnPanic>(name: &str, body: impl FnOnce() -> R) -> R {
    guard_or(name, R::on_panic(), body)
}

/// [`guard`] for an entry point whose failed result is `failed` (an error
/// code of its own, as GLX's `GLX_BAD_VISUAL`).
pub fn guard_or<R>(name: &str, failed: R, body: impl FnOnce() -> R) -> R {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(r) => r,
        Err(payload) => {
            report(name, payload.as_ref());
            failed
        }
    }
}

/// One line on stderr for a panic caught in entry point `name` (the panic
/// hook has printed where it happened).
pub(crate) fn report(name: &str, payload: &(dyn std::any::Any + Send)) {
    let what = payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("a panic");
    eprintln!("gerel: internal error in {name} ({what}); the call was abandoned, the program goes on");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panicking_body_returns_the_failed_result() {
        assert_eq!(guard("test", || -> c_int { panic!("on purpose") }), 0);
        assert!(guard("test", || -> *const u8 { panic!("on purpose") }).is_null());
        assert_eq!(guard("test", || 7), 7);
    }
}
