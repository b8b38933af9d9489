//! The C ABI (see capi/gl.rs).

