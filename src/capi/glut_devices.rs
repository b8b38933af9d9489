//! The `glut*` entry points of the input devices, game mode and video
//! resizing (`glut::devices`): shared, like `glut_exports.rs`, by gerel's own
//! library and the reference GLUT over Mesa (`refglut/`).
#![allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]

use super::lib::glut::callback::Callback;
use super::lib::glut::devices::{
    DeviceCallbacks, GameModeRequest, JOYSTICK_AXES, JOYSTICK_BUTTONS, Joystick, JoystickFn, MAX_AXES,
};
use super::lib::glut::messages;
use super::lib::glut::runtime::GlutHandle;
use super::lib::guard::guard;
use std::ffi::{CStr, c_char, c_int, c_uint, c_void};

// The callbacks' types are written out in each signature (not the aliases
// of `glut::devices`): cbindgen, which writes the headers, sees only this file.

type H = super::Handle;

/// Set a device callback of the current window (freeglut needs one too).
fn set_device_callback(name: &str, set: impl FnOnce(&mut DeviceCallbacks)) {
    H::with(|g| match g.current_window() {
        Some(w) => set(&mut w.devices),
        None => messages::warning(&format!("gerel: {name} called with no current window")),
    });
}

/// A spaceball callback: freeglut looks for the spaceball first (silently).
fn set_spaceball_callback(name: &str, set: impl FnOnce(&mut DeviceCallbacks)) {
    H::with(|g| g.spaceball.look());
    set_device_callback(name, set);
}

#[unsafe(no_mangle)]
pub extern "C" fn glutJoystickFunc(f: Option<extern "C" fn(c_uint, c_int, c_int, c_int)>, poll_interval: c_int) {
    set_joystick("glutJoystickFunc", f.map(Callback::Plain), poll_interval)
}

/// freeglut 3.4's glutJoystickFuncUcall: glutJoystickFunc with the program's pointer.
#[unsafe(no_mangle)]
pub extern "C" fn glutJoystickFuncUcall(
    f: Option<extern "C" fn(c_uint, c_int, c_int, c_int, *mut c_void)>,
    poll_interval: c_int,
    data: *mut c_void,
) {
    set_joystick("glutJoystickFuncUcall", f.map(|f| Callback::user(f, data)), poll_interval)
}

/// The entry point `name`: the joysticks initialised (as freeglut does
/// first), the callback and its poll interval kept on the current window.
fn set_joystick(name: &str, f: Option<JoystickFn>, poll_interval: c_int) {
    guard(name, || {
        H::with(|g| g.joysticks.initialise());
        set_device_callback(name, |d| {
            d.joystick = f;
            d.joystick_poll_rate = poll_interval;
        });
    })
}

/// No joystick works here, so the callback is not called (freeglut polls
/// the joysticks it found: none).
#[unsafe(no_mangle)]
pub extern "C" fn glutForceJoystickFunc() {
    guard("glutForceJoystickFunc", || {})
}

/// The record's claim (see `devices::JOYSTICK_AXES`); 0 for an ident out of range.
#[unsafe(no_mangle)]
pub extern "C" fn glutJoystickGetNumAxes(ident: c_int) -> c_int {
    guard("glutJoystickGetNumAxes", || {
        H::with(|g| g.joysticks.record(ident).map(|_| JOYSTICK_AXES as c_int)).flatten().unwrap_or(0)
    })
}

/// The record's claim (see `devices::JOYSTICK_BUTTONS`); 0 for an ident out of range.
#[unsafe(no_mangle)]
pub extern "C" fn glutJoystickGetNumButtons(ident: c_int) -> c_int {
    guard("glutJoystickGetNumButtons", || {
        H::with(|g| g.joysticks.record(ident).map(|_| JOYSTICK_BUTTONS)).flatten().unwrap_or(0)
    })
}

/// 1: the joystick's record has its error set (no device opened).
#[unsafe(no_mangle)]
pub extern "C" fn glutJoystickNotWorking(ident: c_int) -> c_int {
    guard("glutJoystickNotWorking", || {
        H::with(|g| g.joysticks.record(ident).map(|_| ()));
        1
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutJoystickGetDeadBand(ident: c_int, axis: c_int) -> f32 {
    guard("glutJoystickGetDeadBand", || {
        H::with(|g| g.joysticks.axis(ident, axis, |j| &mut j.dead_band).map(|v| *v)).flatten().unwrap_or(0.0)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutJoystickSetDeadBand(ident: c_int, axis: c_int, db: f32) {
    guard("glutJoystickSetDeadBand", || {
        H::with(|g| g.joysticks.axis(ident, axis, |j| &mut j.dead_band).map(|v| *v = db));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutJoystickGetSaturation(ident: c_int, axis: c_int) -> f32 {
    guard("glutJoystickGetSaturation", || {
        H::with(|g| g.joysticks.axis(ident, axis, |j| &mut j.saturate).map(|v| *v)).flatten().unwrap_or(0.0)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutJoystickSetSaturation(ident: c_int, axis: c_int, st: f32) {
    guard("glutJoystickSetSaturation", || {
        H::with(|g| g.joysticks.axis(ident, axis, |j| &mut j.saturate).map(|v| *v = st));
    })
}

/// The range and centre functions copy one value per axis of the record
/// ([`JOYSTICK_AXES`]) between it and `axes`. (Written out, not made by a
/// macro: cbindgen, which writes the headers, does not expand them.)
unsafe fn copy_axes(ident: c_int, axes: *mut f32, field: fn(&mut Joystick) -> &mut [f32; MAX_AXES], into_record: bool) {
    if axes.is_null() {
        return;
    }
    // SAFETY: the caller gives an array of the joystick's axes (GLUT's contract).
    let axes = unsafe { std::slice::from_raw_parts_mut(axes, JOYSTICK_AXES) };
    H::with(|g| {
        if let Some(record) = g.joysticks.record(ident) {
            let values = &mut field(record)[..JOYSTICK_AXES];
            if into_record { values.copy_from_slice(axes) } else { axes.copy_from_slice(values) }
        }
    });
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutJoystickSetMinRange(ident: c_int, axes: *mut f32) {
    guard("glutJoystickSetMinRange", || unsafe { copy_axes(ident, axes, |j| &mut j.min, true) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutJoystickSetMaxRange(ident: c_int, axes: *mut f32) {
    guard("glutJoystickSetMaxRange", || unsafe { copy_axes(ident, axes, |j| &mut j.max, true) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutJoystickSetCenter(ident: c_int, axes: *mut f32) {
    guard("glutJoystickSetCenter", || unsafe { copy_axes(ident, axes, |j| &mut j.center, true) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutJoystickGetMinRange(ident: c_int, axes: *mut f32) {
    guard("glutJoystickGetMinRange", || unsafe { copy_axes(ident, axes, |j| &mut j.min, false) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutJoystickGetMaxRange(ident: c_int, axes: *mut f32) {
    guard("glutJoystickGetMaxRange", || unsafe { copy_axes(ident, axes, |j| &mut j.max, false) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutJoystickGetCenter(ident: c_int, axes: *mut f32) {
    guard("glutJoystickGetCenter", || unsafe { copy_axes(ident, axes, |j| &mut j.center, false) })
}

// The callbacks of devices that are never there: kept on the current window.

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballMotionFunc(f: Option<extern "C" fn(c_int, c_int, c_int)>) {
    guard("glutSpaceballMotionFunc", || {
        set_spaceball_callback("glutSpaceballMotionFunc", |d| d.spaceball_motion = f.map(Callback::Plain))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballRotateFunc(f: Option<extern "C" fn(c_int, c_int, c_int)>) {
    guard("glutSpaceballRotateFunc", || {
        set_spaceball_callback("glutSpaceballRotateFunc", |d| d.spaceball_rotate = f.map(Callback::Plain))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballButtonFunc(f: Option<extern "C" fn(c_int, c_int)>) {
    guard("glutSpaceballButtonFunc", || {
        set_spaceball_callback("glutSpaceballButtonFunc", |d| d.spaceball_button = f.map(Callback::Plain))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutButtonBoxFunc(f: Option<extern "C" fn(c_int, c_int)>) {
    guard("glutButtonBoxFunc", || set_device_callback("glutButtonBoxFunc", |d| d.button_box = f.map(Callback::Plain)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDialsFunc(f: Option<extern "C" fn(c_int, c_int)>) {
    guard("glutDialsFunc", || set_device_callback("glutDialsFunc", |d| d.dials = f.map(Callback::Plain)))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutTabletMotionFunc(f: Option<extern "C" fn(c_int, c_int)>) {
    guard("glutTabletMotionFunc", || {
        set_device_callback("glutTabletMotionFunc", |d| d.tablet_motion = f.map(Callback::Plain))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutTabletButtonFunc(f: Option<extern "C" fn(c_int, c_int, c_int, c_int)>) {
    guard("glutTabletButtonFunc", || {
        set_device_callback("glutTabletButtonFunc", |d| d.tablet_button = f.map(Callback::Plain))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiEntryFunc(f: Option<extern "C" fn(c_int, c_int)>) {
    guard("glutMultiEntryFunc", || {
        set_device_callback("glutMultiEntryFunc", |d| d.multi_entry = f.map(Callback::Plain))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiButtonFunc(f: Option<extern "C" fn(c_int, c_int, c_int, c_int, c_int)>) {
    guard("glutMultiButtonFunc", || {
        set_device_callback("glutMultiButtonFunc", |d| d.multi_button = f.map(Callback::Plain))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiMotionFunc(f: Option<extern "C" fn(c_int, c_int, c_int)>) {
    guard("glutMultiMotionFunc", || {
        set_device_callback("glutMultiMotionFunc", |d| d.multi_motion = f.map(Callback::Plain))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiPassiveFunc(f: Option<extern "C" fn(c_int, c_int, c_int)>) {
    guard("glutMultiPassiveFunc", || {
        set_device_callback("glutMultiPassiveFunc", |d| d.multi_passive = f.map(Callback::Plain))
    })
}

// Their `*Ucall` setters (freeglut 3.4): the program's pointer given last.

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballMotionFuncUcall(
    f: Option<extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    guard("glutSpaceballMotionFuncUcall", || {
        set_spaceball_callback("glutSpaceballMotionFuncUcall", |d| {
            d.spaceball_motion = f.map(|f| Callback::user(f, data))
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballRotateFuncUcall(
    f: Option<extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    guard("glutSpaceballRotateFuncUcall", || {
        set_spaceball_callback("glutSpaceballRotateFuncUcall", |d| {
            d.spaceball_rotate = f.map(|f| Callback::user(f, data))
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSpaceballButtonFuncUcall(f: Option<extern "C" fn(c_int, c_int, *mut c_void)>, data: *mut c_void) {
    guard("glutSpaceballButtonFuncUcall", || {
        set_spaceball_callback("glutSpaceballButtonFuncUcall", |d| {
            d.spaceball_button = f.map(|f| Callback::user(f, data))
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutButtonBoxFuncUcall(f: Option<extern "C" fn(c_int, c_int, *mut c_void)>, data: *mut c_void) {
    guard("glutButtonBoxFuncUcall", || {
        set_device_callback("glutButtonBoxFuncUcall", |d| d.button_box = f.map(|f| Callback::user(f, data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDialsFuncUcall(f: Option<extern "C" fn(c_int, c_int, *mut c_void)>, data: *mut c_void) {
    guard("glutDialsFuncUcall", || {
        set_device_callback("glutDialsFuncUcall", |d| d.dials = f.map(|f| Callback::user(f, data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutTabletMotionFuncUcall(f: Option<extern "C" fn(c_int, c_int, *mut c_void)>, data: *mut c_void) {
    guard("glutTabletMotionFuncUcall", || {
        set_device_callback("glutTabletMotionFuncUcall", |d| d.tablet_motion = f.map(|f| Callback::user(f, data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutTabletButtonFuncUcall(
    f: Option<extern "C" fn(c_int, c_int, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    guard("glutTabletButtonFuncUcall", || {
        set_device_callback("glutTabletButtonFuncUcall", |d| d.tablet_button = f.map(|f| Callback::user(f, data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiEntryFuncUcall(f: Option<extern "C" fn(c_int, c_int, *mut c_void)>, data: *mut c_void) {
    guard("glutMultiEntryFuncUcall", || {
        set_device_callback("glutMultiEntryFuncUcall", |d| d.multi_entry = f.map(|f| Callback::user(f, data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiButtonFuncUcall(
    f: Option<extern "C" fn(c_int, c_int, c_int, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    guard("glutMultiButtonFuncUcall", || {
        set_device_callback("glutMultiButtonFuncUcall", |d| d.multi_button = f.map(|f| Callback::user(f, data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiMotionFuncUcall(
    f: Option<extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    guard("glutMultiMotionFuncUcall", || {
        set_device_callback("glutMultiMotionFuncUcall", |d| d.multi_motion = f.map(|f| Callback::user(f, data)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMultiPassiveFuncUcall(
    f: Option<extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    guard("glutMultiPassiveFuncUcall", || {
        set_device_callback("glutMultiPassiveFuncUcall", |d| d.multi_passive = f.map(|f| Callback::user(f, data)))
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutDeviceGet(what: u32) -> c_int {
    guard("glutDeviceGet", || H::with(|g| g.device_get(what)).unwrap_or(-1))
}

// ------------------------------------------------------------ game mode

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutGameModeString(text: *const c_char) {
    guard("glutGameModeString", || {
        let text = if text.is_null() {
            String::new()
        } else {
            // SAFETY: a NUL-terminated C string, as GLUT requires.
            unsafe { CStr::from_ptr(text) }.to_string_lossy().into_owned()
        };
        let (request, matched) = GameModeRequest::parse(&text);
        if !matched {
            messages::warning(&format!("gerel: unable to parse game mode string `{text}'"));
        }
        H::with(|g| g.game_mode = request);
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutEnterGameMode() -> c_int {
    guard("glutEnterGameMode", || H::with(|g| g.enter_game_mode()).unwrap_or(0))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutLeaveGameMode() {
    guard("glutLeaveGameMode", || {
        H::with(|g| g.leave_game_mode());
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGameModeGet(what: u32) -> c_int {
    guard("glutGameModeGet", || H::with(|g| g.game_mode_get(what)).unwrap_or(-1))
}

// ------------------------------------------------------------ video resizing

/// freeglut has no video resizing: every query answers 0.
#[unsafe(no_mangle)]
pub extern "C" fn glutVideoResizeGet(_what: u32) -> c_int {
    0
}

/// Not implemented in freeglut either: nothing happens.
#[unsafe(no_mangle)]
pub extern "C" fn glutSetupVideoResizing() {}

/// Not implemented in freeglut either: nothing happens.
#[unsafe(no_mangle)]
pub extern "C" fn glutStopVideoResizing() {}

/// Not implemented in freeglut either: nothing happens.
#[unsafe(no_mangle)]
pub extern "C" fn glutVideoResize(_x: c_int, _y: c_int, _width: c_int, _height: c_int) {}

/// Not implemented in freeglut either: nothing happens.
#[unsafe(no_mangle)]
pub extern "C" fn glutVideoPan(_x: c_int, _y: c_int, _width: c_int, _height: c_int) {}
