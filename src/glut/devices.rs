//! The input devices and the display modes freeglut 3.4 knows beyond the
//! keyboard and mouse — joysticks, the spaceball, the dial and button box,
//! tablets, multi-touch, game mode — as freeglut behaves on a machine without
//! them and a display it does not switch (Xvfb, a remote X server, headless):
//! the callbacks are kept and never called, the queries answer what freeglut
//! answers there, and game mode is a full-screen window of the screen's size.
//! What freeglut answers was read from its source and checked against it
//! on Xvfb (`tests/glut_devices.rs`): on Linux a joystick record claims two
//! axes and 32 buttons even when no device opened; the spaceball reports two
//! buttons once a first query has failed to reach spacenavd. Unlike
//! freeglut, a joystick query before any joystick was initialised, or of an
//! ident or axis out of range, answers 0 rather than reading through a null
//! or out-of-bounds pointer.

use super::consts::*;
use std::ffi::c_int;

/// freeglut's `MAX_NUM_JOYSTICKS`.
pub const MAX_JOYSTICKS: usize = 2;
/// freeglut's `_JS_MAX_AXES`.
pub const MAX_AXES: usize = 16;

/// Callbacks of three `int`s (spaceball motion and rotation, multi-touch motion).
pub use super::callback::Int3Fn;
/// Callbacks of four `int`s (tablet buttons).
pub use super::callback::Int4Fn;
/// `glutMultiButtonFunc`: (id, x, y, button, state).
pub use super::callback::Int5Fn;
/// Callbacks of two `int`s (spaceball, button box and dial buttons, tablet motion, multi-touch entry).
pub use super::callback::IntIntFn as Int2Fn;
/// `glutJoystickFunc`: (buttons, x, y, z).
pub use super::callback::JoystickFn;

/// A window's device callbacks: kept as freeglut keeps them; no device
/// here ever calls them.
#[derive(Clone, Copy, Default)]
pub struct DeviceCallbacks {
    /// `glutJoystickFunc`.
    pub joystick: Option<JoystickFn>,
    /// `glutJoystickFunc`'s poll interval in ms (`GLUT_JOYSTICK_POLL_RATE`).
    pub joystick_poll_rate: c_int,
    /// `glutSpaceballMotionFunc`.
    pub spaceball_motion: Option<Int3Fn>,
    /// `glutSpaceballRotateFunc`.
    pub spaceball_rotate: Option<Int3Fn>,
    /// `glutSpaceballButtonFunc`.
    pub spaceball_button: Option<Int2Fn>,
    /// `glutButtonBoxFunc`.
    pub button_box: Option<Int2Fn>,
    /// `glutDialsFunc`.
    pub dials: Option<Int2Fn>,
    /// `glutTabletMotionFunc`.
    pub tablet_motion: Option<Int2Fn>,
    /// `glutTabletButtonFunc`.
    pub tablet_button: Option<Int4Fn>,
    /// `glutMultiEntryFunc`.
    pub multi_entry: Option<Int2Fn>,
    /// `glutMultiButtonFunc`.
    pub multi_button: Option<Int5Fn>,
    /// `glutMultiMotionFunc`.
    pub multi_motion: Option<Int3Fn>,
    /// `glutMultiPassiveFunc`.
    pub multi_passive: Option<Int3Fn>,
}

/// The axes and buttons freeglut's Linux joystick record claims before it
/// tries the device (`fgPlatformJoystickOpen`), and keeps when that fails.
pub const JOYSTICK_AXES: usize = 2;
/// See [`JOYSTICK_AXES`].
pub const JOYSTICK_BUTTONS: c_int = 32;

/// One of freeglut's joystick records with no device behind it: `error`
/// set, [`JOYSTICK_AXES`] axes and [`JOYSTICK_BUTTONS`] buttons; every
/// range, centre, dead band and saturation starts at 0 (`calloc`) and keeps
/// what is set.
#[derive(Clone, Copy, Default)]
pub struct Joystick {
    /// `glutJoystickSetMinRange`, per axis.
    pub min: [f32; MAX_AXES],
    /// `glutJoystickSetMaxRange`, per axis.
    pub max: [f32; MAX_AXES],
    /// `glutJoystickSetCenter`, per axis.
    pub center: [f32; MAX_AXES],
    /// `glutJoystickSetDeadBand`, per axis.
    pub dead_band: [f32; MAX_AXES],
    /// `glutJoystickSetSaturation`, per axis.
    pub saturate: [f32; MAX_AXES],
}

/// The joysticks, once some call has initialised them (`fgInitialiseJoysticks`).
#[derive(Default)]
pub struct Joysticks {
    /// `fgState.JoysticksInitialised` (`GLUT_OWNS_JOYSTICK`).
    pub initialised: bool,
    records: [Joystick; MAX_JOYSTICKS],
}

impl Joysticks {
    /// `fgInitialiseJoysticks`: on this machine every record reports an error.
    pub fn initialise(&mut self) {
        self.initialised = true;
    }

    /// The record of `ident`, initialising the joysticks; `None` out of range.
    pub fn record(&mut self, ident: c_int) -> Option<&mut Joystick> {
        self.initialise();
        self.records.get_mut(usize::try_from(ident).ok()?)
    }

    /// Axis `axis` of `ident`'s `field` (dead band or saturation), if in range.
    pub fn axis(
        &mut self,
        ident: c_int,
        axis: c_int,
        field: fn(&mut Joystick) -> &mut [f32; MAX_AXES],
    ) -> Option<&mut f32> {
        let axis = usize::try_from(axis).ok()?;
        field(self.record(ident)?).get_mut(axis)
    }
}

/// Whether a spaceball was looked for (`fg_sball_initialized`): the first
/// query that looks fails (there is no spacenavd to talk to) and answers 0;
/// after that, freeglut's X11 build answers the number of buttons as 2.
#[derive(Default)]
pub struct Spaceball {
    /// Looked for, and not found.
    pub tried: bool,
}

impl Spaceball {
    /// `fgInitialiseSpaceball`: whether this call was the first, failing, try.
    pub fn look(&mut self) -> bool {
        !std::mem::replace(&mut self.tried, true)
    }
}

/// What `glutDeviceGet` needs of the GLUT state.
pub struct DeviceQuery {
    /// The current window's joystick poll rate and `glutIgnoreKeyRepeat`, if there is one.
    pub window: Option<(c_int, bool)>,
    /// `glutSetKeyRepeat`.
    pub key_repeat: u32,
    /// The pointer's buttons (X11's pointer mapping).
    pub mouse_buttons: c_int,
}

/// `glutDeviceGet` as freeglut's X11 build answers on a machine with a
/// keyboard and a pointer and none of the other devices (no joystick
/// device, no `GLUT_DIALS_SERIAL` port, no spacenavd); `None` for a query it
/// does not know (freeglut warns and answers −1).
pub fn device_get(what: u32, joysticks: &mut Joysticks, spaceball: &mut Spaceball, q: &DeviceQuery) -> Option<c_int> {
    Some(match what {
        GLUT_HAS_KEYBOARD | GLUT_HAS_MOUSE => 1,
        GLUT_NUM_MOUSE_BUTTONS => q.mouse_buttons,
        GLUT_HAS_JOYSTICK => {
            // fgJoystickDetect initialises the joysticks, finds none working.
            joysticks.initialise();
            0
        }
        GLUT_OWNS_JOYSTICK => joysticks.initialised as c_int,
        GLUT_JOYSTICK_POLL_RATE => q.window.map_or(0, |w| w.0),
        // glutJoystickGetNumButtons / NumAxes (0), of the record.
        GLUT_JOYSTICK_BUTTONS => {
            joysticks.initialise();
            JOYSTICK_BUTTONS
        }
        GLUT_JOYSTICK_AXES => {
            joysticks.initialise();
            JOYSTICK_AXES as c_int
        }
        GLUT_HAS_DIAL_AND_BUTTON_BOX | GLUT_NUM_DIALS | GLUT_NUM_BUTTON_BOX_BUTTONS => 0,
        GLUT_HAS_SPACEBALL => {
            if spaceball.look() {
                super::messages::warning("gerel: fgInitialiseSpaceball failed (no spacenavd)");
            }
            0
        }
        GLUT_NUM_SPACEBALL_BUTTONS => {
            if spaceball.look() {
                super::messages::warning("gerel: fgInitialiseSpaceball failed (no spacenavd)");
                0
            } else {
                2
            }
        }
        GLUT_HAS_TABLET | GLUT_NUM_TABLET_BUTTONS => 0,
        GLUT_DEVICE_IGNORE_KEY_REPEAT => q.window.map_or(0, |w| w.1 as c_int),
        GLUT_DEVICE_KEY_REPEAT => q.key_repeat as c_int,
        _ => return None,
    })
}

/// `glutGameModeString`'s request: width, height, depth, refresh rate (−1:
/// as the display is).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GameModeRequest {
    /// Width in pixels.
    pub width: c_int,
    /// Height in pixels.
    pub height: c_int,
    /// Bits per pixel.
    pub depth: c_int,
    /// Refresh rate in Hz.
    pub refresh: c_int,
}

impl Default for GameModeRequest {
    fn default() -> Self {
        GameModeRequest { width: -1, height: -1, depth: -1, refresh: -1 }
    }
}

impl GameModeRequest {
    /// `glutGameModeString`: freeglut's cascade of `sscanf` patterns,
    /// `"%ix%i:%i@%i"`, then `"%ix%i:%i"`, `"%ix%i@%i"`, `"%ix%i"`, `":%i@%i"`,
    /// `":%i"`, `"@%i"`, the first that converts all of its fields winning —
    /// and, as there, the fields a failed pattern did convert stay converted.
    /// `None` when no pattern matched (freeglut warns); the fields are set anyway.
    pub fn parse(text: &str) -> (GameModeRequest, bool) {
        let (mut w, mut h, mut d, mut r) = (-1, -1, -1, -1);
        let matched = scan(text, "%ix%i:%i@%i", &mut [&mut w, &mut h, &mut d, &mut r]) == 4
            || scan(text, "%ix%i:%i", &mut [&mut w, &mut h, &mut d]) == 3
            || scan(text, "%ix%i@%i", &mut [&mut w, &mut h, &mut r]) == 3
            || scan(text, "%ix%i", &mut [&mut w, &mut h]) == 2
            || scan(text, ":%i@%i", &mut [&mut d, &mut r]) == 2
            || scan(text, ":%i", &mut [&mut d]) == 1
            || scan(text, "@%i", &mut [&mut r]) == 1;
        (GameModeRequest { width: w, height: h, depth: d, refresh: r }, matched)
    }

    /// `fgPlatformChangeDisplayMode` without a mode switch: on an X server
    /// without XFree86-VidMode (Xvfb) nothing is possible and nothing is
    /// filled in, as with Debian's freeglut there; with it (or headless,
    /// which gerel treats as a screen of one mode) the size asked, an unspecified side taken from the
    /// screen (and kept, as freeglut keeps it), is possible only if it is the
    /// screen's — where freeglut would switch to another listed size, gerel
    /// refuses. The refresh rate and depth are not checked.
    pub fn fit(&mut self, screen: Option<(c_int, c_int)>) -> bool {
        let Some(screen) = screen else { return false };
        if self.width <= 0 {
            self.width = screen.0;
        }
        if self.height <= 0 {
            self.height = screen.1;
        }
        (self.width, self.height) == screen
    }
}

/// C's `sscanf(text, pattern, ...)` for patterns of literal characters and
/// `%i` conversions: the number of fields converted, each stored as it is.
fn scan(text: &str, pattern: &str, fields: &mut [&mut c_int]) -> usize {
    let (mut s, mut converted) = (text.as_bytes(), 0);
    let mut p = pattern.as_bytes();
    while let Some((&c, rest)) = p.split_first() {
        if c == b'%' && rest.first() == Some(&b'i') {
            let Some((value, after)) = scan_int(s) else { return converted };
            if let Some(f) = fields.get_mut(converted) {
                **f = value;
            }
            converted += 1;
            s = after;
            p = &rest[1..];
        } else {
            match s.split_first() {
                Some((&b, after)) if b == c => s = after,
                _ => return converted,
            }
            p = rest;
        }
    }
    converted
}

/// `%i`: white space skipped, a sign, then hexadecimal after `0x`, octal
/// after `0`, else decimal (glibc's `strtol` with base 0, saturating).
fn scan_int(s: &[u8]) -> Option<(c_int, &[u8])> {
    let start = s.iter().position(|b| !b.is_ascii_whitespace()).unwrap_or(s.len());
    let mut s = &s[start..];
    let negative = match s.first() {
        Some(b'-') => {
            s = &s[1..];
            true
        }
        Some(b'+') => {
            s = &s[1..];
            false
        }
        _ => false,
    };
    let hex = s.len() > 2 && s[0] == b'0' && matches!(s[1], b'x' | b'X') && s[2].is_ascii_hexdigit();
    let (radix, digits) = if hex {
        (16, &s[2..])
    } else if s.first() == Some(&b'0') {
        (8, s)
    } else {
        (10, s)
    };
    let len = digits.iter().position(|&b| !(b as char).is_digit(radix)).unwrap_or(digits.len());
    if len == 0 {
        return None;
    }
    let mut value: i64 = 0;
    for &b in &digits[..len] {
        value = (value * radix as i64 + (b as char).to_digit(radix).unwrap_or(0) as i64).min(1 << 40);
    }
    let value = if negative { -value } else { value };
    Some((value.clamp(c_int::MIN as i64, c_int::MAX as i64) as c_int, &digits[len..]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parsed(text: &str) -> ((c_int, c_int, c_int, c_int), bool) {
        let (r, ok) = GameModeRequest::parse(text);
        ((r.width, r.height, r.depth, r.refresh), ok)
    }

    #[test]
    fn game_mode_strings_parse_as_freeglut_scans_them() {
        assert_eq!(parsed("640x480:16@60"), ((640, 480, 16, 60), true));
        assert_eq!(parsed("800x600"), ((800, 600, -1, -1), true));
        assert_eq!(parsed("1024x768@75"), ((1024, 768, -1, 75), true));
        assert_eq!(parsed("1024x768:32"), ((1024, 768, 32, -1), true));
        assert_eq!(parsed(":24"), ((-1, -1, 24, -1), true));
        assert_eq!(parsed("@85"), ((-1, -1, -1, 85), true));
        // A pattern that fails part way has stored what it converted.
        assert_eq!(parsed("1024x768:abc"), ((1024, 768, -1, -1), true));
        // %i: hexadecimal after 0x, octal after 0 (up to the 8), white space skipped.
        assert_eq!(parsed(" 0x280x 0480"), ((640, 4, -1, -1), true));
        assert!(!parsed("fast").1);
        assert_eq!(parsed("640"), ((640, -1, -1, -1), false));
    }

    #[test]
    fn scan_int_reads_every_base_and_sign() {
        assert_eq!(scan_int(b"  42x").map(|(v, r)| (v, r.len())), Some((42, 1)));
        assert_eq!(scan_int(b"-0x1f").map(|v| v.0), Some(-31));
        assert_eq!(scan_int(b"017").map(|v| v.0), Some(15));
        assert_eq!(scan_int(b"0x").map(|(v, r)| (v, r.len())), Some((0, 1)));
        assert_eq!(scan_int(b"99999999999").map(|v| v.0), Some(c_int::MAX));
        assert_eq!(scan_int(b"x"), None);
    }

    #[test]
    fn game_mode_fits_only_the_screen_size() {
        let mut r = GameModeRequest::default();
        assert!(!r.fit(None));
        assert_eq!((r.width, r.height), (-1, -1));
        assert!(r.fit(Some((1280, 1024))));
        assert_eq!((r.width, r.height), (1280, 1024));
        let mut r = GameModeRequest { width: 640, height: 480, ..Default::default() };
        assert!(!r.fit(Some((1280, 1024))));
    }

    #[test]
    fn joystick_records_are_bounded_and_start_at_zero() {
        let mut j = Joysticks::default();
        assert!(!j.initialised);
        assert_eq!(j.axis(0, 3, |r| &mut r.dead_band).map(|v| *v), Some(0.0));
        assert!(j.initialised);
        *j.axis(1, 15, |r| &mut r.saturate).unwrap() = 0.5;
        assert_eq!(j.axis(1, 15, |r| &mut r.saturate).map(|v| *v), Some(0.5));
        assert!(j.axis(2, 0, |r| &mut r.saturate).is_none());
        assert!(j.axis(0, 16, |r| &mut r.saturate).is_none());
        assert!(j.axis(-1, 0, |r| &mut r.saturate).is_none());
    }
}
