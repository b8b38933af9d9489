//! The GL error flag: the first error recorded since the last `glGetError`.

use crate::consts::*;

/// A GL error, as `glGetError` reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum GlError {
    /// `GL_INVALID_ENUM`
    InvalidEnum = GL_INVALID_ENUM,
    /// `GL_INVALID_VALUE`
    InvalidValue = GL_INVALID_VALUE,
    /// `GL_INVALID_OPERATION`
    InvalidOperation = GL_INVALID_OPERATION,
    /// `GL_STACK_OVERFLOW`
    StackOverflow = GL_STACK_OVERFLOW,
    /// `GL_STACK_UNDERFLOW`
    StackUnderflow = GL_STACK_UNDERFLOW,
    /// `GL_OUT_OF_MEMORY`
    OutOfMemory = GL_OUT_OF_MEMORY,
    /// `GL_INVALID_FRAMEBUFFER_OPERATION`: drawing into or reading from an
    /// incomplete framebuffer object.
    InvalidFramebufferOperation = GL_INVALID_FRAMEBUFFER_OPERATION,
}

/// Holds the first unreported error, as GL specifies (later ones are dropped).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ErrorFlag(Option<GlError>);

impl ErrorFlag {
    /// Record `e` unless an earlier error is still pending.
    pub fn set(&mut self, e: GlError) {
        if std::env::var_os("GEREL_TRACE_ERRORS").is_some() {
            eprintln!("GL error {e:?}\n{}", std::backtrace::Backtrace::force_capture());
        }
        if self.0.is_none() {
            self.0 = Some(e);
        }
    }
    /// Return and clear the pending error (`glGetError`).
    pub fn take(&mut self) -> Option<GlError> {
        self.0.take()
    }
}
