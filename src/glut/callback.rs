//! A GLUT callback as the program gave it: GLUT's own kind of function, or
//! — through freeglut 3.4's `*Ucall` setters (`glutDisplayFuncUcall`,
//! `glutTimerFuncUcall`, …) — a function that takes the program's pointer
//! as its last argument, with that pointer. freeglut keeps every callback
//! in the second form; here each kind is one type, called the same way.

use std::ffi::{c_int, c_uchar, c_void};

/// The program's pointer given to a `*Ucall` setter, kept as an address
/// (GLUT's state is shared between threads; the pointer is only handed back).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UserData(pub usize);

impl UserData {
    /// The pointer as the program gave it.
    pub fn ptr(self) -> *mut c_void {
        self.0 as *mut c_void
    }
}

/// GLUT's function `P`, or a `*Ucall` function `U` with its pointer.
#[derive(Clone, Copy, Debug)]
pub enum Callback<P, U> {
    /// Set by a plain setter (`glutDisplayFunc`).
    Plain(P),
    /// Set by a `*Ucall` setter (`glutDisplayFuncUcall`).
    User(U, UserData),
}

impl<P, U> Callback<P, U> {
    /// A `*Ucall` setter's function and pointer.
    pub fn user(f: U, data: *mut c_void) -> Self {
        Callback::User(f, UserData(data as usize))
    }
}

/// For each signature: the `*Ucall` function type and `call`.
macro_rules! signatures {
    ($($(#[$doc:meta])* $name:ident = $plain:ident / $user:ident ($($arg:ident: $ty:ty),*);)*) => {$(
        #[doc = concat!("GLUT's function of this kind: `void (*)(", stringify!($($ty),*), ")`.")]
        pub type $plain = extern "C" fn($($ty),*);
        #[doc = concat!("A `*Ucall` function of this kind: the same arguments and the program's pointer.")]
        pub type $user = extern "C" fn($($ty,)* *mut c_void);
        $(#[$doc])*
        pub type $name = Callback<$plain, $user>;
        impl Callback<$plain, $user> {
            /// Call the function, with the program's pointer if it gave one.
            pub fn call(self, $($arg: $ty),*) {
                match self {
                    Callback::Plain(f) => f($($arg),*),
                    Callback::User(f, data) => f($($arg,)* data.ptr()),
                }
            }
        }
    )*};
}

signatures! {
    /// Display, idle, close, menu destroy, init context.
    VoidFn = PlainVoid / UserVoid ();
    /// Visibility, entry, window status, timers, menus, menu state.
    IntFn = PlainInt / UserInt (a: c_int);
    /// Reshape, motion, position; the two-value device callbacks.
    IntIntFn = PlainInt2 / UserInt2 (a: c_int, b: c_int);
    /// Special keys, menu status; the three-value device callbacks.
    Int3Fn = PlainInt3 / UserInt3 (a: c_int, b: c_int, c: c_int);
    /// Mouse buttons and wheel, tablet buttons.
    Int4Fn = PlainInt4 / UserInt4 (a: c_int, b: c_int, c: c_int, d: c_int);
    /// Multi-touch buttons.
    Int5Fn = PlainInt5 / UserInt5 (a: c_int, b: c_int, c: c_int, d: c_int, e: c_int);
    /// Keyboard (the key as a byte).
    KeyboardFn = PlainKeyboard / UserKeyboard (key: c_uchar, x: c_int, y: c_int);
    /// Joystick (the buttons as a mask).
    JoystickFn = PlainJoystick / UserJoystick (buttons: u32, x: c_int, y: c_int, z: c_int);
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    static SEEN: AtomicUsize = AtomicUsize::new(0);

    extern "C" fn plain(a: c_int, b: c_int) {
        SEEN.store((a * 10 + b) as usize, Ordering::SeqCst);
    }
    extern "C" fn with_data(a: c_int, b: c_int, data: *mut c_void) {
        SEEN.store((a * 10 + b) as usize + data as usize, Ordering::SeqCst);
    }

    #[test]
    fn each_form_is_called_with_its_arguments() {
        IntIntFn::Plain(plain).call(1, 2);
        assert_eq!(SEEN.load(Ordering::SeqCst), 12);
        IntIntFn::user(with_data, 1000 as *mut c_void).call(3, 4);
        assert_eq!(SEEN.load(Ordering::SeqCst), 1034);
    }
}
