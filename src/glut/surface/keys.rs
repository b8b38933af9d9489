//! From an X key event to what GLUT reports: the keysym chosen as Xlib's
//! `XLookupString` chooses it, then either an ASCII (Latin-1) byte for the
//! keyboard callback or a `GLUT_KEY_*` code for the special callback, exactly
//! the table freeglut 3.4's `fg_main_x11.c` uses.

use crate::glut::consts::*;

/// What a key means to GLUT.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GlutKey {
    /// A character: `glutKeyboardFunc` / `glutKeyboardUpFunc`.
    Char(u8),
    /// A `GLUT_KEY_*` code: `glutSpecialFunc` / `glutSpecialUpFunc`.
    Special(i32),
}

/// X modifier bits of an event's `state`.
pub const SHIFT_MASK: u16 = 1;
const LOCK_MASK: u16 = 2;
const CONTROL_MASK: u16 = 4;
const MOD1_MASK: u16 = 8;
const MOD2_MASK: u16 = 16;
/// Any pointer button held (Button1Mask … Button5Mask).
pub const BUTTONS_MASK: u16 = 0x1f00;

/// freeglut's `fgPlatformGetModifiers`: Shift or Caps Lock, Control, Mod1 (Alt)
/// and Mod2 (which freeglut reports as Super).
pub fn glut_modifiers(state: u16) -> i32 {
    let mut m = 0;
    if state & (SHIFT_MASK | LOCK_MASK) != 0 {
        m |= GLUT_ACTIVE_SHIFT;
    }
    if state & CONTROL_MASK != 0 {
        m |= GLUT_ACTIVE_CTRL;
    }
    if state & MOD1_MASK != 0 {
        m |= GLUT_ACTIVE_ALT;
    }
    if state & MOD2_MASK != 0 {
        m |= GLUT_ACTIVE_SUPER;
    }
    m as i32
}

/// The server's keycode → keysym table (`GetKeyboardMapping`).
#[derive(Debug, Default)]
pub struct Keymap {
    /// The first keycode the table describes.
    pub min_keycode: u8,
    /// Keysyms per keycode.
    pub per_keycode: usize,
    /// `per_keycode` keysyms for each keycode from `min_keycode`.
    pub keysyms: Vec<u32>,
}

const NO_SYMBOL: u32 = 0;

fn is_keypad(keysym: u32) -> bool {
    (0xff80..=0xffbd).contains(&keysym)
}

/// Xlib's `XConvertCase` for Latin-1 letters: (lower, upper).
fn latin1_case(keysym: u32) -> (u32, u32) {
    match keysym {
        0x41..=0x5a => (keysym + 0x20, keysym),
        0x61..=0x7a => (keysym, keysym - 0x20),
        0xc0..=0xde if keysym != 0xd7 => (keysym + 0x20, keysym),
        0xe0..=0xfe if keysym != 0xf7 => (keysym, keysym - 0x20),
        _ => (keysym, keysym),
    }
}

impl Keymap {
    /// The keysym of `keycode` under modifier `state`, as `XLookupString` picks it
    /// from the first group: keypad keys take their second symbol under Num Lock
    /// (Mod2), letters follow Shift and Caps Lock, other keys follow Shift.
    pub fn keysym(&self, keycode: u8, state: u16) -> u32 {
        let Some(row) = keycode
            .checked_sub(self.min_keycode)
            .map(|i| i as usize * self.per_keycode)
            .and_then(|i| self.keysyms.get(i..i + self.per_keycode.min(2)))
        else {
            return NO_SYMBOL;
        };
        let first = row.first().copied().unwrap_or(NO_SYMBOL);
        let second = row.get(1).copied().filter(|&s| s != NO_SYMBOL);
        let (lower, upper) = match second {
            Some(s) => (first, s),
            None => latin1_case(first),
        };
        let shift = state & SHIFT_MASK != 0;
        if state & MOD2_MASK != 0 && is_keypad(upper) {
            return if shift { lower } else { upper };
        }
        let letter = latin1_case(lower) != (lower, lower);
        let caps = state & LOCK_MASK != 0 && letter;
        if shift != caps { upper } else { lower }
    }
}

/// The byte `XLookupString` writes for `keysym` (Latin-1), with Xlib's
/// control-key translation; `None` when it writes nothing.
pub fn keysym_char(keysym: u32, state: u16) -> Option<u8> {
    let c = match keysym {
        0x20..=0x7e | 0xa0..=0xff => keysym as u8,
        0xff08..=0xff0d | 0xff1b => (keysym & 0x7f) as u8, // BackSpace Tab Linefeed Clear Return, Escape
        0xffff => 127,                                     // Delete
        0xff80 => b' ',                                    // KP_Space
        0xff89 | 0xff8d => (keysym & 0x7f) as u8,          // KP_Tab, KP_Enter
        0xffaa..=0xffb9 | 0xffbd => (keysym & 0x7f) as u8, // KP_Multiply … KP_9, KP_Equal
        _ => return None,
    };
    if state & CONTROL_MASK == 0 {
        return Some(c);
    }
    // Xlib's _XTranslateKeySym for Control.
    Some(match c {
        b'@'..=b'~' | b' ' => c & 0x1f,
        b'2' => 0,
        b'3'..=b'7' => c - (b'3' - 0x1b),
        b'8' => 0x7f,
        b'/' => b'_' & 0x1f,
        _ => c,
    })
}

/// freeglut's table of keys for the special callback.
pub fn keysym_special(keysym: u32) -> Option<i32> {
    let k = match keysym {
        0xffbe..=0xffc9 => GLUT_KEY_F1 + (keysym - 0xffbe), // F1 … F12
        0xff51 | 0xff96 => GLUT_KEY_LEFT,
        0xff53 | 0xff98 => GLUT_KEY_RIGHT,
        0xff52 | 0xff97 => GLUT_KEY_UP,
        0xff54 | 0xff99 => GLUT_KEY_DOWN,
        0xff55 | 0xff9a => GLUT_KEY_PAGE_UP,
        0xff56 | 0xff9b => GLUT_KEY_PAGE_DOWN,
        0xff50 | 0xff95 => GLUT_KEY_HOME,
        0xff57 | 0xff9c => GLUT_KEY_END,
        0xff63 | 0xff9e => GLUT_KEY_INSERT,
        0xff7f => GLUT_KEY_NUM_LOCK,
        0xff9d => GLUT_KEY_BEGIN,
        0xff9f => GLUT_KEY_DELETE, // KP_Delete
        0xffe1 => GLUT_KEY_SHIFT_L,
        0xffe2 => GLUT_KEY_SHIFT_R,
        0xffe3 => GLUT_KEY_CTRL_L,
        0xffe4 => GLUT_KEY_CTRL_R,
        0xffe9 => GLUT_KEY_ALT_L,
        0xffea => GLUT_KEY_ALT_R,
        0xffe7 | 0xffeb => GLUT_KEY_SUPER_L, // Meta_L, Super_L
        0xffe8 | 0xffec => GLUT_KEY_SUPER_R, // Meta_R, Super_R
        _ => return None,
    };
    Some(k as i32)
}

/// What GLUT reports for `keycode` under `state`: a character when
/// `XLookupString` would give one, else a special key, else nothing.
pub fn translate(keymap: &Keymap, keycode: u8, state: u16) -> Option<GlutKey> {
    let keysym = keymap.keysym(keycode, state);
    keysym_char(keysym, state).map(GlutKey::Char).or_else(|| keysym_special(keysym).map(GlutKey::Special))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn us_keymap() -> Keymap {
        // keycode 38: a A; 10: 1 exclam; 79: KP_Home KP_7; 67: F1; 9: Escape.
        let mut keysyms = vec![0u32; 256 * 2];
        let mut set = |code: usize, a: u32, b: u32| {
            keysyms[(code - 8) * 2] = a;
            keysyms[(code - 8) * 2 + 1] = b;
        };
        set(38, 0x61, 0x41);
        set(10, 0x31, 0x21);
        set(79, 0xff95, 0xffb7);
        set(67, 0xffbe, 0);
        set(9, 0xff1b, 0);
        set(50, 0xffe1, 0);
        Keymap { min_keycode: 8, per_keycode: 2, keysyms }
    }

    #[test]
    fn keys_translate_as_xlookupstring_and_freeglut_do() {
        let k = us_keymap();
        assert_eq!(translate(&k, 38, 0), Some(GlutKey::Char(b'a')));
        assert_eq!(translate(&k, 38, SHIFT_MASK), Some(GlutKey::Char(b'A')));
        assert_eq!(translate(&k, 38, LOCK_MASK), Some(GlutKey::Char(b'A')));
        assert_eq!(translate(&k, 10, LOCK_MASK), Some(GlutKey::Char(b'1')));
        assert_eq!(translate(&k, 10, SHIFT_MASK), Some(GlutKey::Char(b'!')));
        assert_eq!(translate(&k, 38, CONTROL_MASK), Some(GlutKey::Char(1)));
        assert_eq!(translate(&k, 9, 0), Some(GlutKey::Char(27)));
        assert_eq!(translate(&k, 67, 0), Some(GlutKey::Special(GLUT_KEY_F1 as i32)));
        assert_eq!(translate(&k, 79, 0), Some(GlutKey::Special(GLUT_KEY_HOME as i32)));
        assert_eq!(translate(&k, 79, MOD2_MASK), Some(GlutKey::Char(b'7')));
        assert_eq!(translate(&k, 50, SHIFT_MASK), Some(GlutKey::Special(GLUT_KEY_SHIFT_L as i32)));
        assert_eq!(translate(&k, 200, 0), None);
        assert_eq!(glut_modifiers(SHIFT_MASK | CONTROL_MASK | MOD1_MASK), 7);
    }
}
