//! GLUT's warnings and errors: printed on stderr as they are, or — once the
//! program has set `glutInitWarningFunc` / `glutInitErrorFunc` — handed to
//! its function instead, as freeglut hands it the message's format and
//! arguments. gerel's GLUT has no fatal errors of its own (where freeglut
//! ends the program, gerel says why and goes on), so an error is a message
//! of the other kind, not an exit.

use std::ffi::{CString, c_char, c_void};
use std::sync::atomic::{AtomicUsize, Ordering};

/// `void (*)(const char *fmt, va_list ap)`: `va_list` is passed as a pointer
/// on the ABIs gerel builds for (x86-64 and AArch64 pass the structure by
/// reference, others are a pointer already).
pub type MessageFn = unsafe extern "C" fn(*const c_char, *mut c_void);

/// The program's functions, as addresses (0: none).
static WARNING_FN: AtomicUsize = AtomicUsize::new(0);
static ERROR_FN: AtomicUsize = AtomicUsize::new(0);

/// `glutInitWarningFunc` (`None`: print again).
pub fn set_warning_fn(f: Option<MessageFn>) {
    WARNING_FN.store(f.map_or(0, |f| f as usize), Ordering::Relaxed);
}

/// `glutInitErrorFunc` (`None`: print again).
pub fn set_error_fn(f: Option<MessageFn>) {
    ERROR_FN.store(f.map_or(0, |f| f as usize), Ordering::Relaxed);
}

/// A warning, `text` as printed (with its "gerel: " or "freeglut (…): " prefix).
pub fn warning(text: &str) {
    deliver(&WARNING_FN, text);
}

/// An error (where freeglut would stop the program), `text` as printed.
pub fn error(text: &str) {
    deliver(&ERROR_FN, text);
}

fn deliver(slot: &AtomicUsize, text: &str) {
    let address = slot.load(Ordering::Relaxed);
    if address == 0 {
        eprintln!("{text}");
        return;
    }
    // SAFETY: the address was stored from a `MessageFn`.
    let f = unsafe { std::mem::transmute::<usize, MessageFn>(address) };
    // The message alone, as freeglut's format is (its "freeglut (program): "
    // prefix is added only when it prints), every '%' doubled so the format
    // asks for no argument: the empty argument list is then never read.
    let freeglut_s = || text.strip_prefix("freeglut (").and_then(|t| t.split_once("): ")).map(|(_, m)| m);
    let message = text.strip_prefix("gerel: ").or_else(freeglut_s).unwrap_or(text);
    let Ok(format) = CString::new(message.replace('%', "%%")) else { return };
    let mut no_arguments = [0u64; 4];
    // SAFETY: a NUL-terminated format without conversions, and an argument
    // list the program's function may copy but has no reason to read.
    unsafe { f(format.as_ptr(), no_arguments.as_mut_ptr().cast()) };
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    static RECEIVED: Mutex<Vec<String>> = Mutex::new(Vec::new());

    unsafe extern "C" fn receive(format: *const c_char, _arguments: *mut c_void) {
        // SAFETY: `deliver` passes a NUL-terminated string.
        let text = unsafe { std::ffi::CStr::from_ptr(format) }.to_string_lossy().into_owned();
        RECEIVED.lock().unwrap().push(text);
    }

    #[test]
    fn a_program_s_function_gets_the_message_alone_as_a_format_asking_for_nothing() {
        set_warning_fn(Some(receive));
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
