//! The `glut*` and `glu*` C entry points. This one file serves two libraries:
//! gerel's own (`capi::glut`) and the reference GLUT over Mesa (`refglut/`),
//! which includes it with `#[path]`. Each parent module provides `lib` (the
//! gerel crate), `Handle` (its [`GlutHandle`]) and `with_gl` (the current GL).
#![allow(non_snake_case, clippy::missing_safety_doc, missing_docs, clippy::too_many_arguments)]

use super::lib::Gl;
use super::lib::consts::{GL_EXTENSIONS, GLboolean, GLdouble, GLenum, GLint, GLubyte};
use super::lib::glu::consts::*;
use super::lib::glu::mipmap3d;
use super::lib::glu::quadric::{DrawStyle, Normals, Quadric};
use super::lib::glut::callback::Callback;
use super::lib::glut::consts::*;
use super::lib::glut::runtime::{self, GlutHandle};
use super::lib::glut::{display_string, fonts, menu, messages, shapes};
use super::lib::guard::{guard, guard_or};
use std::ffi::{CStr, c_char, c_int, c_uchar, c_uint, c_void};

type H = super::Handle;

fn gl_do(f: &mut dyn FnMut(&mut dyn Gl)) {
    super::with_gl(f);
}

fn c_str(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: GLUT strings are NUL-terminated C strings.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutInit(argc: *mut c_int, argv: *mut *mut c_char) {
    guard("glutInit", || {
        let mut args = Vec::new();
        if !argc.is_null() && !argv.is_null() {
            // SAFETY: argv holds *argc C strings.
            let n = unsafe { *argc }.max(0) as usize;
            for i in 0..n {
                args.push(c_str(unsafe { *argv.add(i) }));
            }
        }
        let runtime::GlutOptions { consumed, geometry, display } = runtime::glut_options(&args);
        if !consumed.is_empty() {
            // Remove GLUT's own options from argv, as freeglut does.
            let mut kept = 0usize;
            for i in 0..args.len() {
                if !consumed.contains(&i) {
                    // SAFETY: both indices are within the original argv.
                    unsafe { *argv.add(kept) = *argv.add(i) };
                    kept += 1;
                }
            }
            // SAFETY: argc is valid; argv keeps its NULL terminator slot.
            unsafe {
                *argv.add(kept) = std::ptr::null_mut();
                *argc = kept as c_int;
            }
        }
        let program = args
            .first()
            .map(|a| std::path::Path::new(a).file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default())
            .filter(|p| !p.is_empty());
        H::with(|g| {
            g.initialized = true;
            g.display_name = display;
            if let Some(p) = program {
                g.program = p;
            }
            if let Some((size, pos)) = geometry {
                g.init_size = size;
                if let Some(p) = pos {
                    g.init_position = p;
                }
            }
        });
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitDisplayMode(mode: c_uint) {
    guard("glutInitDisplayMode", || {
        H::with(|g| g.display_mode = mode);
    })
}

/// `glutInitDisplayString`: freeglut's reading of the string
/// ([`display_string`]); a null string changes nothing.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutInitDisplayString(text: *const c_char) {
    guard("glutInitDisplayString", || {
        if text.is_null() {
            return;
        }
        // SAFETY: a NUL-terminated string, as GLUT requires.
        let bytes = unsafe { CStr::from_ptr(text) }.to_bytes();
        let (mode, unknown) = display_string::parse(bytes);
        for token in unknown {
            messages::warning(&format!("gerel: glutInitDisplayString: display string token not recognized: {token}"));
        }
        H::with(|g| g.display_mode = mode);
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitWindowSize(w: c_int, h: c_int) {
    guard("glutInitWindowSize", || {
        H::with(|g| {
            if w > 0 && h > 0 {
                g.init_size = (w, h)
            }
        });
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitWindowPosition(x: c_int, y: c_int) {
    guard("glutInitWindowPosition", || {
        H::with(|g| g.init_position = (x, y));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutCreateWindow(title: *const c_char) -> c_int {
    guard("glutCreateWindow", || {
        let title = c_str(title);
        H::with(|g| g.create_window(&title)).unwrap_or(0)
    })
}

/// freeglut's glutCreateSubWindow: a window inside window `parent` (see
/// `Glut::create_sub_window` for how negative values count), made current.
#[unsafe(no_mangle)]
pub extern "C" fn glutCreateSubWindow(parent: c_int, x: c_int, y: c_int, width: c_int, height: c_int) -> c_int {
    guard("glutCreateSubWindow", || H::with(|g| g.create_sub_window(parent, x, y, width, height)).unwrap_or(0))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDestroyWindow(id: c_int) {
    guard("glutDestroyWindow", || {
        H::with(|g| g.destroy_window(id));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetWindow(id: c_int) {
    guard("glutSetWindow", || {
        H::with(|g| g.set_window(id));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGetWindow() -> c_int {
    guard("glutGetWindow", || H::with(|g| g.current_id()).unwrap_or(0))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetWindowTitle(title: *const c_char) {
    guard("glutSetWindowTitle", || {
        let title = c_str(title);
        H::with(|g| g.set_title(&title));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetIconTitle(_title: *const c_char) {}

#[unsafe(no_mangle)]
pub extern "C" fn glutReshapeWindow(w: c_int, h: c_int) {
    guard("glutReshapeWindow", || {
        H::with(|g| g.reshape_window(w, h));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPositionWindow(x: c_int, y: c_int) {
    guard("glutPositionWindow", || {
        H::with(|g| g.position_window(x, y));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutFullScreen() {
    guard("glutFullScreen", || {
        H::with(|g| g.set_full_screen(true));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutLeaveFullScreen() {
    guard("glutLeaveFullScreen", || {
        H::with(|g| g.set_full_screen(false));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutFullScreenToggle() {
    guard("glutFullScreenToggle", || {
        H::with(|g| g.toggle_full_screen());
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPopWindow() {
    guard("glutPopWindow", || {
        H::with(|g| g.with_surface(|s| s.restack(true)));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPushWindow() {
    guard("glutPushWindow", || {
        H::with(|g| g.with_surface(|s| s.restack(false)));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutWarpPointer(x: c_int, y: c_int) {
    guard("glutWarpPointer", || {
        H::with(|g| g.with_surface(|s| s.warp_pointer(x, y)));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetCursor(cursor: c_int) {
    guard("glutSetCursor", || {
        H::with(|g| {
            if let Some(w) = g.current_window() {
                w.cursor = cursor;
            }
            g.with_surface(|s| s.set_cursor(cursor));
        });
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetWindowData(data: *mut c_void) {
    guard("glutSetWindowData", || {
        H::with(|g| {
            if let Some(w) = g.current_window() {
                w.user_data = data as usize;
            }
        });
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGetWindowData() -> *mut c_void {
    guard("glutGetWindowData", || {
        H::with(|g| g.current_window().map(|w| w.user_data)).flatten().unwrap_or(0) as *mut c_void
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutIgnoreKeyRepeat(ignore: c_int) {
    guard("glutIgnoreKeyRepeat", || {
        H::with(|g| {
            if let Some(w) = g.current_window() {
                w.ignore_key_repeat = ignore != 0;
            }
        });
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetKeyRepeat(mode: c_int) {
    guard("glutSetKeyRepeat", || match mode as u32 {
        GLUT_KEY_REPEAT_OFF | GLUT_KEY_REPEAT_ON | GLUT_KEY_REPEAT_DEFAULT => {
            H::with(|g| g.key_repeat = mode as u32);
        }
        _ => messages::warning(&format!("gerel: glutSetKeyRepeat: invalid mode {mode}")),
    })
}

/// `glutSetColor`: gerel's windows are RGBA, where freeglut's X11 window has
/// no colour map entries (`cmap_size` 0): nothing happens.
#[unsafe(no_mangle)]
pub extern "C" fn glutSetColor(_index: c_int, _red: f32, _green: f32, _blue: f32) {}

/// `glutGetColor`: −1, as freeglut answers for an RGBA window (no colour
/// map entries).
#[unsafe(no_mangle)]
pub extern "C" fn glutGetColor(_index: c_int, _component: c_int) -> f32 {
    -1.0
}

/// `glutCopyColormap`: freeglut's X11 build says it is not implemented.
#[unsafe(no_mangle)]
pub extern "C" fn glutCopyColormap(_window: c_int) {
    messages::warning("gerel: glutCopyColormap not implemented yet on X11 (as freeglut)");
}

#[unsafe(no_mangle)]
pub extern "C" fn glutExit() {
    guard("glutExit", || {
        H::with(|g| g.exit());
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitContextVersion(major: c_int, minor: c_int) {
    guard("glutInitContextVersion", || {
        H::with(|g| (g.context_request.0, g.context_request.1) = (major, minor));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitContextFlags(flags: c_int) {
    guard("glutInitContextFlags", || {
        H::with(|g| g.context_request.2 = flags);
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutInitContextProfile(profile: c_int) {
    guard("glutInitContextProfile", || {
        H::with(|g| g.context_request.3 = profile);
    })
}

/// `glutReportErrors`: each pending GL error on stderr, as freeglut words it.
#[unsafe(no_mangle)]
pub extern "C" fn glutReportErrors() {
    guard("glutReportErrors", || {
        let program = H::with(|g| g.program.clone()).unwrap_or_default();
        let mut errors = Vec::new();
        gl_do(&mut |gl| {
            // A context holds at most one error flag per kind; stop at a repeat all the same.
            while let Some(e) = Some(gl.get_error()).filter(|&e| e != 0 && errors.len() < 8) {
                errors.push(e);
            }
        });
        for e in errors {
            let text = super::lib::glu::error_string(e).map_or("unknown error", |t| t.trim_end_matches('\0'));
            messages::warning(&format!("freeglut ({program}): GL error: {text}"));
        }
    })
}

/// `glutExtensionSupported`: whether `name` is a whole word of `GL_EXTENSIONS`.
#[unsafe(no_mangle)]
pub extern "C" fn glutExtensionSupported(name: *const c_char) -> c_int {
    guard("glutExtensionSupported", || {
        let name = c_str(name);
        let mut supported = false;
        gl_do(&mut |gl| supported = super::lib::glu::extension_listed(&name, &gl.query_string(GL_EXTENSIONS)));
        supported as c_int
    })
}

/// `glutGetProcAddress`: any entry point this library exports (GL 1.0 included),
/// else whatever the process's libraries export under that name.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutGetProcAddress(name: *const c_char) -> GLUTproc {
    guard("glutGetProcAddress", || {
        // SAFETY: a C string or null.
        unsafe { super::lib::proc_address::lookup(name) }
    })
}

/// `GLUTproc`: a function pointer of unknown type, cast by the caller.
pub type GLUTproc = Option<unsafe extern "C" fn()>;

#[unsafe(no_mangle)]
pub extern "C" fn glutShowWindow() {
    guard("glutShowWindow", || {
        H::with(|g| g.show_window(true));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutHideWindow() {
    guard("glutHideWindow", || {
        H::with(|g| g.show_window(false));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutIconifyWindow() {}

#[unsafe(no_mangle)]
pub extern "C" fn glutPostRedisplay() {
    guard("glutPostRedisplay", || {
        H::with(|g| {
            if let Some(w) = g.current_window() {
                w.redisplay = true;
            }
        });
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutPostWindowRedisplay(id: c_int) {
    guard("glutPostWindowRedisplay", || {
        H::with(|g| {
            if let Some(w) = g.window(id) {
                w.redisplay = true;
            }
        });
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSwapBuffers() {
    guard("glutSwapBuffers", || {
        gl_do(&mut |gl| gl.finish());
        H::with(|g| g.swap_current());
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMainLoop() {
    guard("glutMainLoop", || {
        runtime::main_loop::<H>();
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMainLoopEvent() {
    guard("glutMainLoopEvent", || {
        runtime::main_loop_event::<H>();
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutLeaveMainLoop() {
    guard("glutLeaveMainLoop", || {
        H::with(|g| g.leave_main_loop());
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetOption(what: u32, value: c_int) {
    guard("glutSetOption", || {
        H::with(|g| match what {
            GLUT_ACTION_ON_WINDOW_CLOSE => g.action_on_close = value as u32,
            GLUT_STROKE_FONT_DRAW_JOIN_DOTS => g.stroke_join_dots = value != 0,
            _ => {}
        });
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGet(query: u32) -> c_int {
    guard("glutGet", || H::with(|g| g.get(query)).unwrap_or(-1))
}

/// freeglut's `glutGetModeValues`: the sample counts a `GLUT_MULTISAMPLE`
/// window can have (gerel's have 4, as freeglut finds on Mesa), in an array
/// the program frees; nothing (null, 0) for anything else — `GLUT_AUX`
/// included, gerel having no auxiliary buffers.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutGetModeValues(what: GLenum, size: *mut c_int) -> *mut c_int {
    guard("glutGetModeValues", || {
        let values: &[c_int] = if what == GLUT_MULTISAMPLE {
            &[super::lib::raster::framebuffer::MULTISAMPLE_SAMPLES as c_int]
        } else {
            &[]
        };
        let array = if values.is_empty() {
            std::ptr::null_mut()
        } else {
            unsafe extern "C" {
                fn malloc(size: usize) -> *mut c_void;
            }
            // SAFETY: C's malloc, so the program's free() releases it; filled below.
            let p = unsafe { malloc(std::mem::size_of_val(values)) }.cast::<c_int>();
            if !p.is_null() {
                unsafe { p.copy_from_nonoverlapping(values.as_ptr(), values.len()) };
            }
            p
        };
        if !size.is_null() {
            // SAFETY: the program's int.
            unsafe { size.write(if array.is_null() { 0 } else { values.len() as c_int }) };
        }
        array
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGetModifiers() -> c_int {
    guard("glutGetModifiers", || {
        // Outside an input callback freeglut warns and answers 0.
        H::with(|g| g.modifiers).flatten().unwrap_or(0)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDisplayFunc(f: Option<extern "C" fn()>) {
    set_callback("glutDisplayFunc", |c| c.display = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutReshapeFunc(f: Option<extern "C" fn(c_int, c_int)>) {
    set_callback("glutReshapeFunc", |c| c.reshape = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutKeyboardFunc(f: Option<extern "C" fn(c_uchar, c_int, c_int)>) {
    set_callback("glutKeyboardFunc", |c| c.keyboard = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutKeyboardUpFunc(f: Option<extern "C" fn(c_uchar, c_int, c_int)>) {
    set_callback("glutKeyboardUpFunc", |c| c.keyboard_up = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSpecialFunc(f: Option<extern "C" fn(c_int, c_int, c_int)>) {
    set_callback("glutSpecialFunc", |c| c.special = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSpecialUpFunc(f: Option<extern "C" fn(c_int, c_int, c_int)>) {
    set_callback("glutSpecialUpFunc", |c| c.special_up = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutMouseFunc(f: Option<extern "C" fn(c_int, c_int, c_int, c_int)>) {
    set_callback("glutMouseFunc", |c| c.mouse = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutMotionFunc(f: Option<extern "C" fn(c_int, c_int)>) {
    set_callback("glutMotionFunc", |c| c.motion = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutPassiveMotionFunc(f: Option<extern "C" fn(c_int, c_int)>) {
    set_callback("glutPassiveMotionFunc", |c| c.passive_motion = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutVisibilityFunc(f: Option<extern "C" fn(c_int)>) {
    set_callback("glutVisibilityFunc", |c| c.visibility = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutEntryFunc(f: Option<extern "C" fn(c_int)>) {
    set_callback("glutEntryFunc", |c| c.entry = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutCloseFunc(f: Option<extern "C" fn()>) {
    set_callback("glutCloseFunc", |c| c.close = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWMCloseFunc(f: Option<extern "C" fn()>) {
    set_callback("glutWMCloseFunc", |c| c.close = f.map(Callback::Plain))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMouseWheelFunc(f: Option<extern "C" fn(c_int, c_int, c_int, c_int)>) {
    set_callback("glutMouseWheelFunc", |c| c.mouse_wheel = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutPositionFunc(f: Option<extern "C" fn(c_int, c_int)>) {
    set_callback("glutPositionFunc", |c| c.position = f.map(Callback::Plain))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWindowStatusFunc(f: Option<extern "C" fn(c_int)>) {
    set_callback("glutWindowStatusFunc", |c| c.window_status = f.map(Callback::Plain))
}

// freeglut 3.4's `*Ucall` setters: the same callbacks, each function given
// the program's pointer as its last argument.

#[unsafe(no_mangle)]
pub extern "C" fn glutDisplayFuncUcall(f: Option<extern "C" fn(*mut c_void)>, data: *mut c_void) {
    set_callback("glutDisplayFuncUcall", |c| c.display = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutReshapeFuncUcall(f: Option<extern "C" fn(c_int, c_int, *mut c_void)>, data: *mut c_void) {
    set_callback("glutReshapeFuncUcall", |c| c.reshape = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutKeyboardFuncUcall(
    f: Option<extern "C" fn(c_uchar, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    set_callback("glutKeyboardFuncUcall", |c| c.keyboard = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutKeyboardUpFuncUcall(
    f: Option<extern "C" fn(c_uchar, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    set_callback("glutKeyboardUpFuncUcall", |c| c.keyboard_up = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSpecialFuncUcall(f: Option<extern "C" fn(c_int, c_int, c_int, *mut c_void)>, data: *mut c_void) {
    set_callback("glutSpecialFuncUcall", |c| c.special = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSpecialUpFuncUcall(
    f: Option<extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    set_callback("glutSpecialUpFuncUcall", |c| c.special_up = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutMouseFuncUcall(
    f: Option<extern "C" fn(c_int, c_int, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    set_callback("glutMouseFuncUcall", |c| c.mouse = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutMotionFuncUcall(f: Option<extern "C" fn(c_int, c_int, *mut c_void)>, data: *mut c_void) {
    set_callback("glutMotionFuncUcall", |c| c.motion = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutPassiveMotionFuncUcall(f: Option<extern "C" fn(c_int, c_int, *mut c_void)>, data: *mut c_void) {
    set_callback("glutPassiveMotionFuncUcall", |c| c.passive_motion = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutVisibilityFuncUcall(f: Option<extern "C" fn(c_int, *mut c_void)>, data: *mut c_void) {
    set_callback("glutVisibilityFuncUcall", |c| c.visibility = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutEntryFuncUcall(f: Option<extern "C" fn(c_int, *mut c_void)>, data: *mut c_void) {
    set_callback("glutEntryFuncUcall", |c| c.entry = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutCloseFuncUcall(f: Option<extern "C" fn(*mut c_void)>, data: *mut c_void) {
    set_callback("glutCloseFuncUcall", |c| c.close = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWMCloseFuncUcall(f: Option<extern "C" fn(*mut c_void)>, data: *mut c_void) {
    set_callback("glutWMCloseFuncUcall", |c| c.close = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutMouseWheelFuncUcall(
    f: Option<extern "C" fn(c_int, c_int, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    set_callback("glutMouseWheelFuncUcall", |c| c.mouse_wheel = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutPositionFuncUcall(f: Option<extern "C" fn(c_int, c_int, *mut c_void)>, data: *mut c_void) {
    set_callback("glutPositionFuncUcall", |c| c.position = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWindowStatusFuncUcall(f: Option<extern "C" fn(c_int, *mut c_void)>, data: *mut c_void) {
    set_callback("glutWindowStatusFuncUcall", |c| c.window_status = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutInitContextFuncUcall(f: Option<extern "C" fn(*mut c_void)>, data: *mut c_void) {
    set_callback("glutInitContextFuncUcall", |c| c.init_context = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutAppStatusFuncUcall(f: Option<extern "C" fn(c_int, *mut c_void)>, data: *mut c_void) {
    set_callback("glutAppStatusFuncUcall", |c| c.app_status = f.map(|f| Callback::user(f, data)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glutOverlayDisplayFuncUcall(f: Option<extern "C" fn(*mut c_void)>, data: *mut c_void) {
    set_callback("glutOverlayDisplayFuncUcall", |c| c.overlay_display = f.map(|f| Callback::user(f, data)))
}

/// C's `va_list` as a parameter (`<stdarg.h>`'s, named in the header): a
/// pointer on the ABIs gerel builds for.
#[allow(non_camel_case_types)]
pub type va_list = *mut c_void;

/// freeglut's glutInitErrorFunc: GLUT's errors go to `callback` (as a format
/// without conversions and an empty argument list) instead of stderr; null
/// prints them again. gerel's GLUT ends no program on an error.
#[unsafe(no_mangle)]
pub extern "C" fn glutInitErrorFunc(callback: Option<unsafe extern "C" fn(fmt: *const c_char, ap: va_list)>) {
    guard("glutInitErrorFunc", || messages::set_error_fn(callback.map(Callback::Plain)))
}

/// freeglut's glutInitWarningFunc: GLUT's warnings go to `callback` instead
/// of stderr, as for glutInitErrorFunc.
#[unsafe(no_mangle)]
pub extern "C" fn glutInitWarningFunc(callback: Option<unsafe extern "C" fn(fmt: *const c_char, ap: va_list)>) {
    guard("glutInitWarningFunc", || messages::set_warning_fn(callback.map(Callback::Plain)))
}

/// freeglut 3.4's glutInitErrorFuncUcall: glutInitErrorFunc with the program's pointer.
#[unsafe(no_mangle)]
pub extern "C" fn glutInitErrorFuncUcall(
    callback: Option<unsafe extern "C" fn(fmt: *const c_char, ap: va_list, data: *mut c_void)>,
    data: *mut c_void,
) {
    guard("glutInitErrorFuncUcall", || messages::set_error_fn(callback.map(|f| Callback::user(f, data))))
}

/// freeglut 3.4's glutInitWarningFuncUcall: glutInitWarningFunc with the program's pointer.
#[unsafe(no_mangle)]
pub extern "C" fn glutInitWarningFuncUcall(
    callback: Option<unsafe extern "C" fn(fmt: *const c_char, ap: va_list, data: *mut c_void)>,
    data: *mut c_void,
) {
    guard("glutInitWarningFuncUcall", || messages::set_warning_fn(callback.map(|f| Callback::user(f, data))))
}

/// freeglut's glutInitContextFunc: called once before the current window's first display.
#[unsafe(no_mangle)]
pub extern "C" fn glutInitContextFunc(f: Option<extern "C" fn()>) {
    set_callback("glutInitContextFunc", |c| c.init_context = f.map(Callback::Plain))
}

/// freeglut's glutAppStatusFunc: kept, never called (freeglut calls it on mobile systems only).
#[unsafe(no_mangle)]
pub extern "C" fn glutAppStatusFunc(f: Option<extern "C" fn(c_int)>) {
    set_callback("glutAppStatusFunc", |c| c.app_status = f.map(Callback::Plain))
}

/// glutOverlayDisplayFunc: kept, never called — no window has an overlay
/// (freeglut implements none: `glutLayerGet(GLUT_OVERLAY_POSSIBLE)` is 0).
#[unsafe(no_mangle)]
pub extern "C" fn glutOverlayDisplayFunc(f: Option<extern "C" fn()>) {
    set_callback("glutOverlayDisplayFunc", |c| c.overlay_display = f.map(Callback::Plain))
}

/// glutEstablishOverlay: nothing, as freeglut ("not implemented"): no
/// overlay is possible, and the normal plane stays the one drawn into.
#[unsafe(no_mangle)]
pub extern "C" fn glutEstablishOverlay() {}
/// glutRemoveOverlay: nothing (there is no overlay), as freeglut.
#[unsafe(no_mangle)]
pub extern "C" fn glutRemoveOverlay() {}
/// glutUseLayer: nothing — drawing stays in the normal plane, as freeglut.
#[unsafe(no_mangle)]
pub extern "C" fn glutUseLayer(_layer: GLenum) {}
/// glutPostOverlayRedisplay: nothing (no overlay to redisplay), as freeglut.
#[unsafe(no_mangle)]
pub extern "C" fn glutPostOverlayRedisplay() {}
/// glutPostWindowOverlayRedisplay: nothing, as freeglut.
#[unsafe(no_mangle)]
pub extern "C" fn glutPostWindowOverlayRedisplay(_window: c_int) {}
/// glutShowOverlay: nothing, as freeglut.
#[unsafe(no_mangle)]
pub extern "C" fn glutShowOverlay() {}
/// glutHideOverlay: nothing, as freeglut.
#[unsafe(no_mangle)]
pub extern "C" fn glutHideOverlay() {}

/// glutLayerGet: freeglut's answers for windows that never have an
/// overlay — 0 for `GLUT_OVERLAY_POSSIBLE`, `GLUT_HAS_OVERLAY`,
/// `GLUT_TRANSPARENT_INDEX` and `GLUT_NORMAL_DAMAGED`, `GLUT_NORMAL` for
/// `GLUT_LAYER_IN_USE`, −1 for `GLUT_OVERLAY_DAMAGED`; −1 and freeglut's
/// warning for anything else.
#[unsafe(no_mangle)]
pub extern "C" fn glutLayerGet(what: GLenum) -> c_int {
    guard_or("glutLayerGet", -1, || match what {
        GLUT_OVERLAY_POSSIBLE | GLUT_HAS_OVERLAY | GLUT_TRANSPARENT_INDEX | GLUT_NORMAL_DAMAGED => 0,
        GLUT_LAYER_IN_USE => GLUT_NORMAL as c_int,
        GLUT_OVERLAY_DAMAGED => -1,
        _ => {
            messages::warning(&format!("gerel: glutLayerGet(): missing enum handle {what}"));
            -1
        }
    })
}

/// freeglut's glutSetVertexAttribCoord3, …Normal and …TexCoord2: the current
/// window's attribute locations for its shapes under a GL 2 shader, kept
/// (gerel has no shaders; its shapes go through the fixed-function arrays).
fn set_shape_attribute(which: usize, location: GLint) {
    H::with(|g| {
        if let Some(w) = g.current_window() {
            w.shape_attributes[which] = location;
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetVertexAttribCoord3(location: GLint) {
    guard("glutSetVertexAttribCoord3", || set_shape_attribute(0, location))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetVertexAttribNormal(location: GLint) {
    guard("glutSetVertexAttribNormal", || set_shape_attribute(1, location))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetVertexAttribTexCoord2(location: GLint) {
    guard("glutSetVertexAttribTexCoord2", || set_shape_attribute(2, location))
}

/// The entry point `name`, guarded: set one of the current window's
/// callbacks (freeglut warns without a window).
fn set_callback(name: &str, set: impl FnOnce(&mut runtime::Callbacks)) {
    guard(name, || {
        H::with(|g| match g.current_window() {
            Some(w) => set(&mut w.callbacks),
            None => messages::warning(&format!("gerel: {name} called with no current window")),
        });
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutIdleFunc(f: Option<extern "C" fn()>) {
    guard("glutIdleFunc", || {
        H::with(|g| g.set_idle(f.map(Callback::Plain)));
    })
}

/// freeglut 3.4's glutIdleFuncUcall: the idle function given the program's pointer.
#[unsafe(no_mangle)]
pub extern "C" fn glutIdleFuncUcall(f: Option<extern "C" fn(*mut c_void)>, data: *mut c_void) {
    guard("glutIdleFuncUcall", || {
        H::with(|g| g.set_idle(f.map(|f| Callback::user(f, data))));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutTimerFunc(ms: c_uint, f: Option<extern "C" fn(c_int)>, value: c_int) {
    guard("glutTimerFunc", || {
        if let Some(f) = f {
            H::with(|g| g.add_timer(ms, Callback::Plain(f), value));
        }
    })
}

/// freeglut 3.4's glutTimerFuncUcall: a timer whose function is given its
/// value and the program's pointer.
#[unsafe(no_mangle)]
pub extern "C" fn glutTimerFuncUcall(
    ms: c_uint,
    f: Option<extern "C" fn(c_int, *mut c_void)>,
    value: c_int,
    data: *mut c_void,
) {
    guard("glutTimerFuncUcall", || {
        if let Some(f) = f {
            H::with(|g| g.add_timer(ms, Callback::user(f, data), value));
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSolidSphere(r: f64, slices: c_int, stacks: c_int) {
    guard("glutSolidSphere", || {
        gl_do(&mut |gl| shapes::solid_sphere(gl, r, slices, stacks));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireSphere(r: f64, slices: c_int, stacks: c_int) {
    guard("glutWireSphere", || {
        gl_do(&mut |gl| shapes::wire_sphere(gl, r, slices, stacks));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidCone(b: f64, h: f64, slices: c_int, stacks: c_int) {
    guard("glutSolidCone", || {
        gl_do(&mut |gl| shapes::solid_cone(gl, b, h, slices, stacks));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireCone(b: f64, h: f64, slices: c_int, stacks: c_int) {
    guard("glutWireCone", || {
        gl_do(&mut |gl| shapes::wire_cone(gl, b, h, slices, stacks));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidCylinder(r: f64, h: f64, slices: c_int, stacks: c_int) {
    guard("glutSolidCylinder", || {
        gl_do(&mut |gl| shapes::solid_cylinder(gl, r, h, slices, stacks));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireCylinder(r: f64, h: f64, slices: c_int, stacks: c_int) {
    guard("glutWireCylinder", || {
        gl_do(&mut |gl| shapes::wire_cylinder(gl, r, h, slices, stacks));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTorus(i: f64, o: f64, sides: c_int, rings: c_int) {
    guard("glutSolidTorus", || {
        gl_do(&mut |gl| shapes::solid_torus(gl, i, o, sides, rings));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireTorus(i: f64, o: f64, sides: c_int, rings: c_int) {
    guard("glutWireTorus", || {
        gl_do(&mut |gl| shapes::wire_torus(gl, i, o, sides, rings));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidCube(size: f64) {
    guard("glutSolidCube", || {
        gl_do(&mut |gl| shapes::solid_cube(gl, size));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireCube(size: f64) {
    guard("glutWireCube", || {
        gl_do(&mut |gl| shapes::wire_cube(gl, size));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTeapot(size: f64) {
    guard("glutSolidTeapot", || {
        gl_do(&mut |gl| shapes::solid_teapot(gl, size));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireTeapot(size: f64) {
    guard("glutWireTeapot", || {
        gl_do(&mut |gl| shapes::wire_teapot(gl, size));
    })
}
/// A null `offset` draws nothing (freeglut would read through it).
fn sponge(name: &str, levels: c_int, offset: *const f64, scale: f64, wire: bool) {
    guard(name, || {
        if offset.is_null() {
            return;
        }
        // SAFETY: a double[3], as the call's contract says.
        let offset = unsafe { std::ptr::read_unaligned(offset.cast::<[f64; 3]>()) };
        gl_do(&mut |gl| {
            if wire {
                shapes::wire_sierpinski_sponge(gl, levels, offset, scale)
            } else {
                shapes::solid_sierpinski_sponge(gl, levels, offset, scale)
            }
        });
    })
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutSolidSierpinskiSponge(num_levels: c_int, offset: *mut f64, scale: f64) {
    sponge("glutSolidSierpinskiSponge", num_levels, offset, scale, false);
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutWireSierpinskiSponge(num_levels: c_int, offset: *mut f64, scale: f64) {
    sponge("glutWireSierpinskiSponge", num_levels, offset, scale, true);
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTeacup(size: f64) {
    guard("glutSolidTeacup", || {
        gl_do(&mut |gl| shapes::solid_teacup(gl, size));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireTeacup(size: f64) {
    guard("glutWireTeacup", || {
        gl_do(&mut |gl| shapes::wire_teacup(gl, size));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTeaspoon(size: f64) {
    guard("glutSolidTeaspoon", || {
        gl_do(&mut |gl| shapes::solid_teaspoon(gl, size));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireTeaspoon(size: f64) {
    guard("glutWireTeaspoon", || {
        gl_do(&mut |gl| shapes::wire_teaspoon(gl, size));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidTetrahedron() {
    guard("glutSolidTetrahedron", || {
        gl_do(&mut |gl| shapes::solid_tetrahedron(gl));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireTetrahedron() {
    guard("glutWireTetrahedron", || {
        gl_do(&mut |gl| shapes::wire_tetrahedron(gl));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidOctahedron() {
    guard("glutSolidOctahedron", || {
        gl_do(&mut |gl| shapes::solid_octahedron(gl));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireOctahedron() {
    guard("glutWireOctahedron", || {
        gl_do(&mut |gl| shapes::wire_octahedron(gl));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidDodecahedron() {
    guard("glutSolidDodecahedron", || {
        gl_do(&mut |gl| shapes::solid_dodecahedron(gl));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireDodecahedron() {
    guard("glutWireDodecahedron", || {
        gl_do(&mut |gl| shapes::wire_dodecahedron(gl));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidIcosahedron() {
    guard("glutSolidIcosahedron", || {
        gl_do(&mut |gl| shapes::solid_icosahedron(gl));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireIcosahedron() {
    guard("glutWireIcosahedron", || {
        gl_do(&mut |gl| shapes::wire_icosahedron(gl));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutSolidRhombicDodecahedron() {
    guard("glutSolidRhombicDodecahedron", || {
        gl_do(&mut |gl| shapes::solid_rhombic_dodecahedron(gl));
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glutWireRhombicDodecahedron() {
    guard("glutWireRhombicDodecahedron", || {
        gl_do(&mut |gl| shapes::wire_rhombic_dodecahedron(gl));
    })
}

// ------------------------------------------------------------ GLU

#[unsafe(no_mangle)]
pub extern "C" fn gluOrtho2D(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble) {
    guard("gluOrtho2D", || {
        gl_do(&mut |gl| super::lib::glu::ortho_2d(gl, l, r, b, t));
    })
}

/// An 8-bit client image read under the unpack modes into tight rows
/// (empty when there is nothing to read: the builders' checks, in libGLU's
/// order, then answer — a null image as a short one).
unsafe fn client_rows_u8(
    gl: &mut dyn Gl,
    data: *const c_void,
    width: GLint,
    height: GLint,
    format: GLenum,
    ty: GLenum,
) -> Vec<u8> {
    use super::lib::glu::scale;
    let legal = scale::check_mipmap_args(format, ty).is_ok();
    if data.is_null() || width < 1 || height < 1 || ty != super::lib::consts::GL_UNSIGNED_BYTE || !legal {
        return Vec::new();
    }
    let [unpack, _] = gl.store_modes().map(scale::StoreModes::from_gl);
    let (w, h) = (width as usize, height as usize);
    let len = scale::client_bytes(&unpack, w, h, format, ty);
    // SAFETY: GL requires the image the unpack modes describe at `data`:
    // these many bytes from it.
    let client = unsafe { std::slice::from_raw_parts(data.cast::<u8>(), len) };
    scale::tight_rows(&unpack, w, h, format, ty, client)
}

/// `gluBuild2DMipmaps` (8-bit data): the client image read under the unpack
/// state, then libGLU's scaling and halving (`glu::mipmap`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild2DMipmaps(
    target: GLenum,
    internal_format: GLint,
    width: GLint,
    height: GLint,
    format: GLenum,
    ty: GLenum,
    data: *const c_void,
) -> GLint {
    use super::lib::glu::mipmap;
    guard("gluBuild2DMipmaps", || {
        let mut rc = 0;
        gl_do(&mut |gl| {
            // SAFETY: the caller's image, as GLU requires it.
            let rows = unsafe { client_rows_u8(gl, data, width, height, format, ty) };
            rc = mipmap::build_2d_mipmaps(gl, target, internal_format, width, height, format, ty, &rows);
        });
        rc
    })
}

/// `gluBuild2DMipmapLevels` (8-bit data): levels `baseLevel..=maxLevel` of
/// the chain whose level `userLevel` is the image as given.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild2DMipmapLevels(
    target: GLenum,
    internal_format: GLint,
    width: GLint,
    height: GLint,
    format: GLenum,
    ty: GLenum,
    user_level: GLint,
    base_level: GLint,
    max_level: GLint,
    data: *const c_void,
) -> GLint {
    use super::lib::glu::mipmap;
    guard("gluBuild2DMipmapLevels", || {
        let mut rc = 0;
        gl_do(&mut |gl| {
            // SAFETY: the caller's image, as GLU requires it.
            let rows = unsafe { client_rows_u8(gl, data, width, height, format, ty) };
            let levels = (user_level, base_level, max_level);
            rc = mipmap::build_2d_mipmap_levels(
                gl,
                target,
                internal_format,
                (width, height),
                (format, ty),
                levels,
                &rows,
            );
        });
        rc
    })
}

/// A 3-D builder's 8-bit client image, read under the unpack modes, or
/// the GLU error its arguments give (a null image as a short one).
unsafe fn client_volume(
    gl: &mut dyn Gl,
    data: *const c_void,
    size: [GLint; 3],
    format: GLenum,
    ty: GLenum,
) -> Result<mipmap3d::Volume, GLint> {
    let [alignment, row_length, skip_rows, skip_pixels, ..] = gl.store_modes()[0];
    let [image_height, skip_images] = gl.unpack_image_modes();
    let modes = [alignment, row_length, skip_rows, skip_pixels, image_height, skip_images];
    let len = mipmap3d::client_bytes(size, (format, ty), modes);
    let client: &[u8] = if data.is_null() || len == 0 {
        &[]
    } else {
        // SAFETY: GL requires the image the unpack modes describe at
        // `data`: these many bytes from it.
        unsafe { std::slice::from_raw_parts(data.cast::<u8>(), len) }
    };
    mipmap3d::image(size, (format, ty), modes, client)
}

/// `gluBuild3DMipmaps` (8-bit data): the client image read under the unpack
/// state, scaled to powers of two and halved as libGLU does (`glu::mipmap3d`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild3DMipmaps(
    target: GLenum,
    internal_format: GLint,
    width: GLint,
    height: GLint,
    depth: GLint,
    format: GLenum,
    ty: GLenum,
    data: *const c_void,
) -> GLint {
    guard_or("gluBuild3DMipmaps", GLU_OUT_OF_MEMORY as GLint, || {
        let mut rc = 0;
        gl_do(&mut |gl| {
            // SAFETY: the caller's image, as GLU requires it.
            rc = match unsafe { client_volume(gl, data, [width, height, depth], format, ty) } {
                Ok(volume) => mipmap3d::build_3d_mipmaps(gl, target, internal_format, (format, ty), volume),
                Err(e) => e,
            };
        });
        rc
    })
}

/// `gluBuild3DMipmapLevels` (8-bit data): levels `baseLevel..=maxLevel` of
/// the chain whose level `userLevel` is the image as given.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild3DMipmapLevels(
    target: GLenum,
    internal_format: GLint,
    width: GLint,
    height: GLint,
    depth: GLint,
    format: GLenum,
    ty: GLenum,
    user_level: GLint,
    base_level: GLint,
    max_level: GLint,
    data: *const c_void,
) -> GLint {
    guard_or("gluBuild3DMipmapLevels", GLU_OUT_OF_MEMORY as GLint, || {
        let mut rc = 0;
        gl_do(&mut |gl| {
            // SAFETY: the caller's image, as GLU requires it.
            rc = match unsafe { client_volume(gl, data, [width, height, depth], format, ty) } {
                Ok(volume) => {
                    let levels = (user_level, base_level, max_level);
                    mipmap3d::build_3d_mipmap_levels(gl, target, internal_format, (format, ty), levels, volume)
                }
                Err(e) => e,
            };
        });
        rc
    })
}

/// `gluScaleImage`: every format and type libGLU takes, read and written
/// under the pixel-store modes (`glu::scale`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluScaleImage(
    format: GLenum,
    widthin: GLint,
    heightin: GLint,
    typein: GLenum,
    datain: *const c_void,
    widthout: GLint,
    heightout: GLint,
    typeout: GLenum,
    dataout: *mut c_void,
) -> GLint {
    use super::lib::glu::scale;
    guard("gluScaleImage", || {
        let sizes = [widthin, heightin, widthout, heightout];
        match scale::check(format, sizes, typein, typeout) {
            Ok(true) => {}
            Ok(false) => return 0,
            Err(e) => return e,
        }
        if datain.is_null() || dataout.is_null() {
            // libGLU would dereference them; a host program keeps running here.
            return super::lib::glu::consts::GLU_INVALID_VALUE as GLint;
        }
        let mut modes = [[0; 6]; 2];
        gl_do(&mut |gl| modes = gl.store_modes());
        let [unpack, pack] = modes.map(scale::StoreModes::from_gl);
        let (wi, hi, wo, ho) = (widthin as usize, heightin as usize, widthout as usize, heightout as usize);
        let in_len = scale::client_bytes(&unpack, wi, hi, format, typein);
        let out_len = scale::client_bytes(&pack, wo, ho, format, typeout);
        // SAFETY: GLU requires the images the store modes describe at `datain`
        // and `dataout`, which are these many bytes from each pointer.
        let (input, output) = unsafe {
            (
                std::slice::from_raw_parts(datain.cast::<u8>(), in_len),
                std::slice::from_raw_parts_mut(dataout.cast::<u8>(), out_len),
            )
        };
        scale::scale_image((&unpack, &pack), format, (wi, hi), typein, input, (wo, ho), typeout, output);
        0
    })
}

/// The client row a 1D mipmap builder reads, under the unpack modes, with
/// libGLU's argument checks first (`Err`: the GLU error to return).
unsafe fn mipmap_row<'a>(
    width: GLint,
    format: GLenum,
    ty: GLenum,
    data: *const c_void,
    unpack: &super::lib::glu::scale::StoreModes,
) -> Result<&'a [u8], GLint> {
    use super::lib::glu::scale;
    scale::check_mipmap_args(format, ty)?;
    if width < 1 || data.is_null() {
        // A null image would crash libGLU; here it is refused.
        return Err(GLU_INVALID_VALUE as GLint);
    }
    let len = scale::client_bytes(unpack, width as usize, 1, format, ty);
    // SAFETY: GLU requires the row the unpack modes describe at `data`.
    Ok(unsafe { std::slice::from_raw_parts(data.cast::<u8>(), len) })
}

/// `gluBuild1DMipmaps`: libGLU's 16-bit path for every format and type.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild1DMipmaps(
    target: GLenum,
    internal_format: GLint,
    width: GLint,
    format: GLenum,
    ty: GLenum,
    data: *const c_void,
) -> GLint {
    use super::lib::glu::scale;
    guard("gluBuild1DMipmaps", || {
        let mut rc = 0;
        gl_do(&mut |gl| {
            let [unpack, _] = gl.store_modes().map(scale::StoreModes::from_gl);
            // SAFETY: the caller's row, as GLU requires it.
            match unsafe { mipmap_row(width, format, ty, data, &unpack) } {
                Ok(row) => {
                    scale::build_1d_mipmaps(gl, target, internal_format, width as usize, (format, ty), &unpack, row)
                }
                Err(e) => rc = e,
            }
        });
        rc
    })
}

/// `gluBuild1DMipmapLevels`: levels `baseLevel..=maxLevel` of the chain
/// whose level `userLevel` is the row as given (its width a power of two).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild1DMipmapLevels(
    target: GLenum,
    internal_format: GLint,
    width: GLint,
    format: GLenum,
    ty: GLenum,
    user_level: GLint,
    base_level: GLint,
    max_level: GLint,
    data: *const c_void,
) -> GLint {
    use super::lib::glu::scale;
    guard("gluBuild1DMipmapLevels", || {
        let mut rc = 0;
        gl_do(&mut |gl| {
            let [unpack, _] = gl.store_modes().map(scale::StoreModes::from_gl);
            // SAFETY: the caller's row, as GLU requires it.
            let built = unsafe { mipmap_row(width, format, ty, data, &unpack) }.and_then(|row| {
                let levels = (user_level, base_level, max_level);
                scale::build_1d_mipmap_levels(
                    gl,
                    target,
                    internal_format,
                    width as usize,
                    (format, ty),
                    levels,
                    &unpack,
                    row,
                )
            });
            if let Err(e) = built {
                rc = e;
            }
        });
        rc
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluPerspective(fovy: GLdouble, aspect: GLdouble, n: GLdouble, f: GLdouble) {
    guard("gluPerspective", || {
        gl_do(&mut |gl| super::lib::glu::perspective(gl, fovy, aspect, n, f));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluLookAt(
    ex: GLdouble,
    ey: GLdouble,
    ez: GLdouble,
    cx: GLdouble,
    cy: GLdouble,
    cz: GLdouble,
    ux: GLdouble,
    uy: GLdouble,
    uz: GLdouble,
) {
    guard("gluLookAt", || {
        gl_do(&mut |gl| super::lib::glu::look_at(gl, ex, ey, ez, cx, cy, cz, ux, uy, uz));
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluPickMatrix(x: GLdouble, y: GLdouble, dx: GLdouble, dy: GLdouble, viewport: *mut GLint) {
    guard("gluPickMatrix", || {
        if viewport.is_null() {
            return;
        }
        // SAFETY: GLU takes a 4-int viewport.
        let vp = unsafe { std::slice::from_raw_parts(viewport, 4) };
        let vp = [vp[0], vp[1], vp[2], vp[3]];
        gl_do(&mut |gl| super::lib::glu::pick_matrix(gl, x, y, dx, dy, vp));
    })
}

/// `glu::project` or `glu::un_project`.
type PointMap = fn([f64; 3], &[f64; 16], &[f64; 16], [i32; 4]) -> Option<[f64; 3]>;

/// `gluProject` / `gluUnProject`: `point` through `map` under the matrices
/// and viewport the caller points to, written to the three outputs;
/// `GL_TRUE` (1) when all of it could be done.
///
/// # Safety
/// Pointers as GLU documents them: 16 doubles, 4 ints, one double each
/// (any may be null, which fails the call).
unsafe fn map_point(
    map: PointMap,
    point: [f64; 3],
    (model, proj, viewport): (*const GLdouble, *const GLdouble, *const GLint),
    out: [*mut GLdouble; 3],
) -> GLint {
    // SAFETY: as the caller promises.
    let (Some(m), Some(p), Some(v)) =
        (unsafe { read16(model) }, unsafe { read16(proj) }, unsafe { read_viewport(viewport) })
    else {
        return 0;
    };
    match map(point, &m, &p, v) {
        Some(r) if out.iter().all(|o| !o.is_null()) => {
            // SAFETY: non-null outputs.
            unsafe { (*out[0], *out[1], *out[2]) = (r[0], r[1], r[2]) };
            1
        }
        _ => 0,
    }
}

unsafe fn read16(p: *const GLdouble) -> Option<[GLdouble; 16]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller passes 16 doubles.
    let s = unsafe { std::slice::from_raw_parts(p, 16) };
    Some(std::array::from_fn(|i| s[i]))
}

unsafe fn read_viewport(p: *const GLint) -> Option<[GLint; 4]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller passes 4 ints.
    let s = unsafe { std::slice::from_raw_parts(p, 4) };
    Some([s[0], s[1], s[2], s[3]])
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluProject(
    ox: GLdouble,
    oy: GLdouble,
    oz: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    viewport: *const GLint,
    wx: *mut GLdouble,
    wy: *mut GLdouble,
    wz: *mut GLdouble,
) -> GLint {
    guard("gluProject", || unsafe {
        map_point(super::lib::glu::project, [ox, oy, oz], (model, proj, viewport), [wx, wy, wz])
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluUnProject(
    wx: GLdouble,
    wy: GLdouble,
    wz: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    viewport: *const GLint,
    ox: *mut GLdouble,
    oy: *mut GLdouble,
    oz: *mut GLdouble,
) -> GLint {
    guard("gluUnProject", || unsafe {
        map_point(super::lib::glu::un_project, [wx, wy, wz], (model, proj, viewport), [ox, oy, oz])
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluUnProject4(
    wx: GLdouble,
    wy: GLdouble,
    wz: GLdouble,
    clip_w: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    viewport: *const GLint,
    near: GLdouble,
    far: GLdouble,
    ox: *mut GLdouble,
    oy: *mut GLdouble,
    oz: *mut GLdouble,
    ow: *mut GLdouble,
) -> GLint {
    guard("gluUnProject4", || {
        // SAFETY: pointers as GLU documents them.
        let (Some(m), Some(p), Some(v)) =
            (unsafe { read16(model) }, unsafe { read16(proj) }, unsafe { read_viewport(viewport) })
        else {
            return 0;
        };
        match super::lib::glu::un_project4([wx, wy, wz, clip_w], &m, &p, v, near, far) {
            Some(o) if ![ox, oy, oz, ow].iter().any(|p| p.is_null()) => {
                // SAFETY: non-null outputs.
                unsafe { (*ox, *oy, *oz, *ow) = (o[0], o[1], o[2], o[3]) };
                1
            }
            _ => 0,
        }
    })
}

/// `gluCheckExtension`: `name` is a whole word of `list`.
#[unsafe(no_mangle)]
pub extern "C" fn gluCheckExtension(name: *const GLubyte, list: *const GLubyte) -> GLboolean {
    guard("gluCheckExtension", || {
        let (name, list) = (c_str(name.cast()), c_str(list.cast()));
        super::lib::glu::extension_listed(&name, &list) as GLboolean
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluErrorString(code: GLenum) -> *const GLubyte {
    guard("gluErrorString", || super::lib::glu::error_string(code).map_or(std::ptr::null(), |s| s.as_ptr()))
}

#[unsafe(no_mangle)]
pub extern "C" fn gluGetString(name: GLenum) -> *const GLubyte {
    guard("gluGetString", || super::lib::glu::get_string(name).map_or(std::ptr::null(), |s| s.as_ptr()))
}

/// `GLUquadric`, opaque to C (no `repr(C)`: cbindgen declares it incomplete).
pub struct GLUquadric {
    _private: [u8; 0],
}

/// GLU 1.1's name for it.
#[allow(dead_code)] // only for the C header
pub type GLUquadricObj = GLUquadric;

/// What a `GLUquadric *` points to: the state and its error callback.
pub struct QuadricObject {
    q: Quadric,
    /// GLU types the callback `void (*)(void)` (`_GLUfuncptr`); it is called with the error code.
    error: Option<unsafe extern "C" fn()>,
}

impl QuadricObject {
    fn report(&self, code: GLenum) {
        if let Some(cb) = self.error {
            // SAFETY: GLU_ERROR callbacks take the error code, as GLU documents;
            // the pointer was registered for exactly that.
            let cb: unsafe extern "C" fn(GLenum) = unsafe { std::mem::transmute(cb) };
            unsafe { cb(code) };
        }
    }
}

unsafe fn quadric<'a>(q: *mut GLUquadric) -> Option<&'a mut QuadricObject> {
    // SAFETY: quadric pointers come from gluNewQuadric.
    unsafe { q.cast::<QuadricObject>().as_mut() }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNewQuadric() -> *mut GLUquadric {
    guard("gluNewQuadric", || Box::into_raw(Box::new(QuadricObject { q: Quadric::default(), error: None })).cast())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluDeleteQuadric(q: *mut GLUquadric) {
    guard("gluDeleteQuadric", || {
        if !q.is_null() {
            // SAFETY: from gluNewQuadric, deleted once.
            drop(unsafe { Box::from_raw(q.cast::<QuadricObject>()) });
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluQuadricCallback(q: *mut GLUquadric, which: GLenum, f: Option<unsafe extern "C" fn()>) {
    guard("gluQuadricCallback", || {
        let Some(q) = (unsafe { quadric(q) }) else { return };
        if which == GLU_ERROR { q.error = f } else { q.report(GLU_INVALID_ENUM) }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluQuadricNormals(q: *mut GLUquadric, normals: GLenum) {
    guard("gluQuadricNormals", || {
        let Some(q) = (unsafe { quadric(q) }) else { return };
        q.q.normals = match normals {
            GLU_SMOOTH => Normals::Smooth,
            GLU_FLAT => Normals::Flat,
            GLU_NONE => Normals::None,
            _ => return q.report(GLU_INVALID_ENUM),
        };
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluQuadricTexture(q: *mut GLUquadric, texture: GLboolean) {
    guard("gluQuadricTexture", || {
        if let Some(q) = unsafe { quadric(q) } {
            q.q.texture = texture != 0;
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluQuadricOrientation(q: *mut GLUquadric, orientation: GLenum) {
    guard("gluQuadricOrientation", || {
        let Some(q) = (unsafe { quadric(q) }) else { return };
        q.q.inside = match orientation {
            GLU_OUTSIDE => false,
            GLU_INSIDE => true,
            _ => return q.report(GLU_INVALID_ENUM),
        };
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluQuadricDrawStyle(q: *mut GLUquadric, style: GLenum) {
    guard("gluQuadricDrawStyle", || {
        let Some(q) = (unsafe { quadric(q) }) else { return };
        q.q.style = match style {
            GLU_FILL => DrawStyle::Fill,
            GLU_LINE => DrawStyle::Line,
            GLU_SILHOUETTE => DrawStyle::Silhouette,
            GLU_POINT => DrawStyle::Point,
            _ => return q.report(GLU_INVALID_ENUM),
        };
    })
}

fn quadric_draw(
    q: *mut GLUquadric,
    f: &mut dyn FnMut(&Quadric, &mut dyn Gl) -> Result<(), super::lib::glu::quadric::InvalidValue>,
) {
    // SAFETY: from gluNewQuadric.
    let Some(q) = (unsafe { quadric(q) }) else { return };
    let state = q.q;
    let mut failed = false;
    gl_do(&mut |gl| failed = f(&state, gl).is_err());
    if failed {
        q.report(GLU_INVALID_VALUE);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluCylinder(
    q: *mut GLUquadric,
    base: GLdouble,
    top: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    guard("gluCylinder", || {
        quadric_draw(q, &mut |s, gl| s.cylinder(gl, base, top, height, slices, stacks));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluDisk(q: *mut GLUquadric, inner: GLdouble, outer: GLdouble, slices: GLint, loops: GLint) {
    guard("gluDisk", || {
        quadric_draw(q, &mut |s, gl| s.disk(gl, inner, outer, slices, loops));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluPartialDisk(
    q: *mut GLUquadric,
    inner: GLdouble,
    outer: GLdouble,
    slices: GLint,
    loops: GLint,
    start: GLdouble,
    sweep: GLdouble,
) {
    guard("gluPartialDisk", || {
        quadric_draw(q, &mut |s, gl| s.partial_disk(gl, inner, outer, slices, loops, start, sweep));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluSphere(q: *mut GLUquadric, radius: GLdouble, slices: GLint, stacks: GLint) {
    guard("gluSphere", || {
        quadric_draw(q, &mut |s, gl| s.sphere(gl, radius, slices, stacks));
    })
}

// ---- Fonts (freeglut's fg_font.c) ----

// The font handles' data symbols (`GLUT_BITMAP_9_BY_15` is `&glutBitmap9By15`);
// only their addresses mean anything, and they are pointer-sized as freeglut's
// `void *` variables are, so a program linked against freeglut's copies them.
#[unsafe(no_mangle)]
#[allow(non_upper_case_globals)]
pub static mut glutStrokeRoman: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
#[allow(non_upper_case_globals)]
pub static mut glutStrokeMonoRoman: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
#[allow(non_upper_case_globals)]
pub static mut glutBitmap9By15: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
#[allow(non_upper_case_globals)]
pub static mut glutBitmap8By13: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
#[allow(non_upper_case_globals)]
pub static mut glutBitmapTimesRoman10: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
#[allow(non_upper_case_globals)]
pub static mut glutBitmapTimesRoman24: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
#[allow(non_upper_case_globals)]
pub static mut glutBitmapHelvetica10: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
#[allow(non_upper_case_globals)]
pub static mut glutBitmapHelvetica12: *mut c_void = std::ptr::null_mut();
#[unsafe(no_mangle)]
#[allow(non_upper_case_globals)]
pub static mut glutBitmapHelvetica18: *mut c_void = std::ptr::null_mut();

fn font(handle: *const c_void) -> Option<fonts::Font> {
    let own = [
        &raw const glutStrokeRoman as usize,
        &raw const glutStrokeMonoRoman as usize,
        &raw const glutBitmap9By15 as usize,
        &raw const glutBitmap8By13 as usize,
        &raw const glutBitmapTimesRoman10 as usize,
        &raw const glutBitmapTimesRoman24 as usize,
        &raw const glutBitmapHelvetica10 as usize,
        &raw const glutBitmapHelvetica12 as usize,
        &raw const glutBitmapHelvetica18 as usize,
    ];
    fonts::resolve(handle, &own)
}

/// The bitmap font of `handle`, or freeglut's warning for `call`.
fn bitmap_font(call: &str, handle: *const c_void) -> Option<&'static fonts::BitmapFont> {
    match font(handle) {
        Some(fonts::Font::Bitmap(f)) => Some(f),
        _ => {
            font_warning(call, "bitmap", handle, "stroke");
            None
        }
    }
}

/// The stroke font of `handle`, or freeglut's warning for `call`.
fn stroke_font(call: &str, handle: *const c_void) -> Option<&'static fonts::StrokeFont> {
    match font(handle) {
        Some(fonts::Font::Stroke(f)) => Some(f),
        _ => {
            font_warning(call, "stroke", handle, "bitmap");
            None
        }
    }
}

fn font_warning(call: &str, kind: &str, handle: *const c_void, other: &str) {
    let program = H::with(|g| g.program.clone()).unwrap_or_default();
    messages::warning(&format!(
        "freeglut ({program}): {call}: {kind} font 0x{:08x} not found. Make sure you're not passing a {other} font.\n",
        handle as usize as u32
    ));
}

/// A NUL-terminated C string's bytes (none for a null pointer).
fn c_bytes<'a>(p: *const c_uchar) -> &'a [u8] {
    if p.is_null() {
        return &[];
    }
    // SAFETY: GLUT strings are NUL-terminated C strings.
    unsafe { CStr::from_ptr(p.cast()) }.to_bytes()
}

#[unsafe(no_mangle)]
pub extern "C" fn glutBitmapCharacter(font: *mut c_void, character: c_int) {
    guard("glutBitmapCharacter", || {
        if let Some(f) = bitmap_font("glutBitmapCharacter", font) {
            gl_do(&mut |gl| fonts::bitmap_character(gl, f, character));
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutBitmapString(font: *mut c_void, string: *const c_uchar) {
    guard("glutBitmapString", || {
        if let Some(f) = bitmap_font("glutBitmapString", font) {
            let text = c_bytes(string);
            gl_do(&mut |gl| fonts::bitmap_string(gl, f, text));
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutBitmapWidth(font: *mut c_void, character: c_int) -> c_int {
    guard("glutBitmapWidth", || bitmap_font("glutBitmapWidth", font).map_or(0, |f| fonts::bitmap_width(f, character)))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutBitmapLength(font: *mut c_void, string: *const c_uchar) -> c_int {
    guard("glutBitmapLength", || {
        bitmap_font("glutBitmapLength", font).map_or(0, |f| fonts::bitmap_length(f, c_bytes(string)))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutBitmapHeight(font: *mut c_void) -> c_int {
    guard("glutBitmapHeight", || bitmap_font("glutBitmapHeight", font).map_or(0, |f| f.height))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeCharacter(font: *mut c_void, character: c_int) {
    guard("glutStrokeCharacter", || {
        if let Some(f) = stroke_font("glutStrokeCharacter", font) {
            let join_dots = H::with(|g| g.stroke_join_dots).unwrap_or(false);
            gl_do(&mut |gl| fonts::stroke_character(gl, f, character, join_dots));
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutStrokeString(font: *mut c_void, string: *const c_uchar) {
    guard("glutStrokeString", || {
        if let Some(f) = stroke_font("glutStrokeString", font) {
            let text = c_bytes(string);
            gl_do(&mut |gl| fonts::stroke_string(gl, f, text));
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeWidthf(font: *mut c_void, character: c_int) -> f32 {
    guard("glutStrokeWidthf", || {
        stroke_font("glutStrokeWidth", font).map_or(0.0, |f| fonts::stroke_width(f, character))
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeWidth(font: *mut c_void, character: c_int) -> c_int {
    fonts::rounded(glutStrokeWidthf(font, character))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutStrokeLengthf(font: *mut c_void, string: *const c_uchar) -> f32 {
    guard("glutStrokeLengthf", || {
        stroke_font("glutStrokeLength", font).map_or(0.0, |f| fonts::stroke_length(f, c_bytes(string)))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutStrokeLength(font: *mut c_void, string: *const c_uchar) -> c_int {
    // SAFETY: the caller's string, passed on.
    fonts::rounded(unsafe { glutStrokeLengthf(font, string) })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutStrokeHeight(font: *mut c_void) -> f32 {
    guard("glutStrokeHeight", || stroke_font("glutStrokeHeight", font).map_or(0.0, |f| f.height))
}

// ---- Menus (freeglut's fg_menu.c) ----

/// freeglut ends the program when a menu is changed while one is open;
/// gerel says so and leaves the menus as they are.
fn menus_unchanged_while_open(g: &runtime::Glut<<H as GlutHandle>::B>) -> bool {
    let open = g.menu_in_use();
    if open {
        messages::warning(&format!("freeglut ({}): Menu manipulation not allowed while menus in use.", g.program));
    }
    !open
}

#[unsafe(no_mangle)]
pub extern "C" fn glutCreateMenu(callback: Option<extern "C" fn(c_int)>) -> c_int {
    create_menu("glutCreateMenu", callback.map(Callback::Plain))
}

/// freeglut 3.4's glutCreateMenuUcall: a menu whose callback is given the
/// chosen value and the program's pointer.
#[unsafe(no_mangle)]
pub extern "C" fn glutCreateMenuUcall(callback: Option<extern "C" fn(c_int, *mut c_void)>, data: *mut c_void) -> c_int {
    create_menu("glutCreateMenuUcall", callback.map(|f| Callback::user(f, data)))
}

/// The entry point `name`: a new menu with `callback`, current (0 while a
/// menu is open, as freeglut refuses it then).
fn create_menu(name: &str, callback: Option<menu::MenuFn>) -> c_int {
    guard(name, || {
        H::with(|g| {
            if !menus_unchanged_while_open(g) {
                return 0;
            }
            g.take_menu_window_id();
            g.menus.create(callback)
        })
        .unwrap_or(0)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDestroyMenu(menu: c_int) {
    guard("glutDestroyMenu", || {
        let destroyed = H::with(|g| {
            if g.menus.get(menu).is_none() || !menus_unchanged_while_open(g) {
                return None;
            }
            g.forget_menu(menu);
            let destroy = g.menus.destroy(menu).flatten();
            Some((destroy, g.menus.current))
        });
        // freeglut calls the destroy callback with the menu current.
        if let Some(Some((Some(f), after))) = destroyed {
            H::with(|g| g.menus.current = menu);
            f.call();
            H::with(|g| g.menus.current = after);
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGetMenu() -> c_int {
    guard("glutGetMenu", || H::with(|g| g.menus.current).unwrap_or(0))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetMenu(menu: c_int) {
    guard("glutSetMenu", || {
        H::with(|g| {
            if g.menus.get(menu).is_some() {
                g.menus.current = menu;
            }
        });
    })
}

/// Change the current menu with `f` (given which menu ids exist), if there
/// is one and no menu is open.
fn with_current_menu(f: impl FnOnce(&mut menu::Menu, &dyn Fn(c_int) -> bool)) {
    H::with(|g| {
        if g.menus.get(g.menus.current).is_none() || !menus_unchanged_while_open(g) {
            return;
        }
        let ids = g.menus.ids();
        if let Some(m) = g.menus.current_mut() {
            f(m, &|id| ids.contains(&id));
        }
    });
}

fn label(p: *const c_char) -> Vec<u8> {
    if p.is_null() {
        return Vec::new();
    }
    // SAFETY: GLUT labels are NUL-terminated C strings.
    unsafe { CStr::from_ptr(p) }.to_bytes().to_vec()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutAddMenuEntry(text: *const c_char, value: c_int) {
    guard("glutAddMenuEntry", || {
        let label = label(text);
        with_current_menu(|m, _| m.entries.push(menu::Entry { label, kind: menu::EntryKind::Value(value) }));
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutAddSubMenu(text: *const c_char, sub: c_int) {
    guard("glutAddSubMenu", || {
        let label = label(text);
        with_current_menu(|m, exists| {
            if exists(sub) {
                m.entries.push(menu::Entry { label, kind: menu::EntryKind::SubMenu(Some(sub)) });
            }
        });
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutChangeToMenuEntry(item: c_int, text: *const c_char, value: c_int) {
    guard("glutChangeToMenuEntry", || {
        let label = label(text);
        with_current_menu(|m, _| {
            if let Some(e) = entry_mut(m, item) {
                *e = menu::Entry { label, kind: menu::EntryKind::Value(value) };
            }
        });
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glutChangeToSubMenu(item: c_int, text: *const c_char, sub: c_int) {
    guard("glutChangeToSubMenu", || {
        let label = label(text);
        with_current_menu(|m, exists| {
            if let (true, Some(e)) = (exists(sub), entry_mut(m, item)) {
                *e = menu::Entry { label, kind: menu::EntryKind::SubMenu(Some(sub)) };
            }
        });
    })
}

/// Entry `item`, numbered from 1 as GLUT numbers them.
fn entry_mut(m: &mut menu::Menu, item: c_int) -> Option<&mut menu::Entry> {
    usize::try_from(item).ok().and_then(|i| i.checked_sub(1)).and_then(|i| m.entries.get_mut(i))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutRemoveMenuItem(item: c_int) {
    guard("glutRemoveMenuItem", || {
        with_current_menu(|m, _| {
            if entry_mut(m, item).is_some() {
                m.entries.remove(item as usize - 1);
            }
        });
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetMenuFont(menu: c_int, font: *mut c_void) {
    guard("glutSetMenuFont", || {
        let Some(f) = H::with(|g| g.menus.get(menu).is_some()).unwrap_or(false).then(|| font_of(font)).flatten() else {
            return;
        };
        // freeglut checks that `menu` exists but sets the current menu's font.
        with_current_menu(|m, _| m.font = f);
    })
}

fn font_of(handle: *mut c_void) -> Option<&'static fonts::BitmapFont> {
    match font(handle) {
        Some(fonts::Font::Bitmap(f)) => Some(f),
        _ => {
            let program = H::with(|g| g.program.clone()).unwrap_or_default();
            messages::warning(&format!(
                "freeglut ({program}): glutChangeMenuFont: bitmap font 0x{:08x} not found. Make sure you're not passing a stroke font. Ignoring...\n",
                handle as usize as u32
            ));
            None
        }
    }
}

/// `glutAttachMenu` (`Some`) / `glutDetachMenu` (`None`) on the current window.
fn attach(button: c_int, menu: bool) {
    H::with(|g| {
        let current = g.menus.current;
        if g.menus.get(current).is_none() || !menus_unchanged_while_open(g) {
            return;
        }
        if let (Ok(b @ 0..=2), Some(w)) = (usize::try_from(button), g.current_window()) {
            w.menu_buttons[b] = if menu { current } else { 0 };
        }
    });
}

#[unsafe(no_mangle)]
pub extern "C" fn glutAttachMenu(button: c_int) {
    guard("glutAttachMenu", || attach(button, true))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutDetachMenu(button: c_int) {
    guard("glutDetachMenu", || attach(button, false))
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMenuDestroyFunc(callback: Option<extern "C" fn()>) {
    set_menu_destroy("glutMenuDestroyFunc", callback.map(Callback::Plain))
}

/// freeglut 3.4's glutMenuDestroyFuncUcall: glutMenuDestroyFunc with the program's pointer.
#[unsafe(no_mangle)]
pub extern "C" fn glutMenuDestroyFuncUcall(callback: Option<extern "C" fn(*mut c_void)>, data: *mut c_void) {
    set_menu_destroy("glutMenuDestroyFuncUcall", callback.map(|f| Callback::user(f, data)))
}

/// The entry point `name`: the current menu's destroy callback.
fn set_menu_destroy(name: &str, callback: Option<runtime::VoidFn>) {
    guard(name, || {
        H::with(|g| {
            if let Some(m) = g.menus.current_mut() {
                m.destroy = callback;
            }
        });
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMenuStateFunc(callback: Option<extern "C" fn(c_int)>) {
    guard("glutMenuStateFunc", || {
        H::with(|g| g.menus.state_fn = callback.map(Callback::Plain));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutMenuStatusFunc(callback: Option<extern "C" fn(c_int, c_int, c_int)>) {
    guard("glutMenuStatusFunc", || {
        H::with(|g| g.menus.status_fn = callback.map(Callback::Plain));
    })
}

/// freeglut 3.4's glutMenuStatusFuncUcall: glutMenuStatusFunc with the program's pointer.
#[unsafe(no_mangle)]
pub extern "C" fn glutMenuStatusFuncUcall(
    callback: Option<extern "C" fn(c_int, c_int, c_int, *mut c_void)>,
    data: *mut c_void,
) {
    guard("glutMenuStatusFuncUcall", || {
        H::with(|g| g.menus.status_fn = callback.map(|f| Callback::user(f, data)));
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutGetMenuData() -> *mut c_void {
    guard("glutGetMenuData", || {
        H::with(|g| g.menus.get(g.menus.current).map_or(0, |m| m.user_data)).unwrap_or(0) as *mut c_void
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glutSetMenuData(data: *mut c_void) {
    guard("glutSetMenuData", || {
        H::with(|g| {
            if let Some(m) = g.menus.current_mut() {
                m.user_data = data as usize;
            }
        });
    })
}
