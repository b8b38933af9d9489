//! `glutGetProcAddress` and `OSMesaGetProcAddress`: an entry point by name.

use std::ffi::{c_char, c_void};

/// The address of the function `name` that the library containing this code
/// exports (so every GL entry point gerel has, 1.0 included), else of whatever
/// the process's libraries export under that name, else `None` — as the
/// untyped function pointer `glutGetProcAddress` and `OSMesaGetProcAddress`
/// return, for the caller to cast.
///
/// # Safety
/// `name` is null or a NUL-terminated string.
pub unsafe fn lookup(name: *const c_char) -> Option<unsafe extern "C" fn()> {
    if name.is_null() {
        return None;
    }
    // SAFETY: `dladdr` is given an address inside this library;
    // `dlopen(RTLD_NOLOAD)` only finds a library already loaded, whose handle
    // is released again; `name` is a C string.
    unsafe {
        let mut info: libc::Dl_info = std::mem::zeroed();
        let mut found = std::ptr::null_mut();
        if libc::dladdr(lookup as *const c_void, &mut info) != 0 && !info.dli_fname.is_null() {
            let this = libc::dlopen(info.dli_fname, libc::RTLD_LAZY | libc::RTLD_NOLOAD);
            if !this.is_null() {
                found = libc::dlsym(this, name);
                libc::dlclose(this);
            }
        }
        if found.is_null() {
            found = libc::dlsym(libc::RTLD_DEFAULT, name);
        }
        // A function's address, or null, as a nullable function pointer.
        std::mem::transmute::<*mut c_void, Option<unsafe extern "C" fn()>>(found)
    }
}
