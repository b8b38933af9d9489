//! GLUT's warnings and errors: printed on stderr as they are, or — once the
//! program has set `glutInitWarningFunc` / `glutInitErrorFunc` — handed to
//! its function instead, as freeglut hands it the message's format and
//! arguments. gerel's GLUT has no fatal errors of its own (where freeglut
//! ends the program, gerel says why and goes on), so an error is a message
//! of the other kind, not an exit.

use super::callback::Callback;
use std::ffi::{CString, c_char, c_void};
use std::sync::Mutex;

/// `void (*)(const char *fmt, va_list ap)`: `va_list` is passed as a pointer
/// on the ABIs gerel builds for (x86-64 and AArch64 pass the structure by
/// reference, others are a pointer already).
pub type MessageFn = unsafe extern "C" fn(*const c_char, *mut c_void);
/// The `*Ucall` form (`glutInitWarningFuncUcall`): the program's pointer last.
pub type MessageUFn = unsafe extern "C" fn(*const c_char, *mut c_void, *mut c_void);
/// The program's function for one kind of message.
pub type MessageCallback = Callback<MessageFn, MessageUFn>;

/// The program's functions (none: print).
static WARNING_FN: Mutex<Option<MessageCallback>> = Mutex::new(None);
static ERROR_FN: Mutex<Option<MessageCallback>> = Mutex::new(None);

/// `glutInitWarningFunc` (`None`: print again).
pub fn set_warning_fn(f: Option<MessageCallback>) {
    *WARNING_FN.lock().unwrap_or_else(|e| e.into_inner()) = f;
}

/// `glutInitErrorFunc` (`None`: print again).
pub fn set_error_fn(f: Option<MessageCallback>) {
    *ERROR_FN.lock().unwrap_or_else(|e| e.into_inner()) = f;
}

/// A warning, `text` as printed (with its "gerel: " or "freeglut (…): " prefix).
pub fn warning(text: &str) {
    deliver(&WARNING_FN, text);
}

/// An error (where freeglut would stop the program), `text` as printed.
pub fn error(text: &str) {
    deliver(&ERROR_FN, text);
}

fn deliver(slot: &Mutex<Option<MessageCallback>>, text: &str) {
    // Copied out: the program's function may set another one.
    let Some(f) = *slot.lock().unwrap_or_else(|e| e.into_inner()) else {
        eprintln!("{text}");
        return;
    };
    // The message alone, as freeglut's format is (its "freeglut (program): "
    // prefix is added only when it prints), every '%' doubled so the format
    // asks for no argument: the empty argument list is then never read.
    let freeglut_s = || text.strip_prefix("freeglut (").and_then(|t| t.split_once("): ")).map(|(_, m)| m);
    let message = text.strip_prefix("gerel: ").or_else(freeglut_s).unwrap_or(text);
    let Ok(format) = CString::new(message.replace('%', "%%")) else { return };
    let mut no_arguments = [0u64; 4];
    let arguments = no_arguments.as_mut_ptr().cast();
    // SAFETY: a NUL-terminated format without conversions, and an argument
    // list the program's function may copy but has no reason to read.
    match f {
        Callback::Plain(f) => unsafe { f(format.as_ptr(), arguments) },
        Callback::User(f, data) => unsafe { f(format.as_ptr(), arguments, data.ptr()) },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    static RECEIVED: Mutex<Vec<String>> = Mutex::new(Vec::new());

    unsafe extern "C" fn receive(format: *const c_char, _arguments: *mut c_void) {
        // SAFETY: `deliver` passes a NUL-terminated string.
        let text = unsafe { std::ffi::CStr::from_ptr(format) }.to_string_lossy().into_owned();
        RECEIVED.lock().unwrap().push(text);
    }

    #[test]
    fn a_program_s_function_gets_the_message_alone_as_a_format_asking_for_nothing() {
        set_warning_fn(Some(Callback::Plain(receive)));
        warning("gerel: glutSetKeyRepeat: invalid mode 7");
        warning("freeglut (prog): Unknown gamemode get: 100%");
        warning("a message of neither prefix (kept whole): x");
        set_warning_fn(None);
        warning("gerel: printed, not received");
        assert_eq!(
            *RECEIVED.lock().unwrap(),
            [
                "glutSetKeyRepeat: invalid mode 7",
                "Unknown gamemode get: 100%%",
                "a message of neither prefix (kept whole): x"
            ]
        );
    }
}
