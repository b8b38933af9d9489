//! The C entry points of GLUT and GLU, as a macro: gerel's library expands it
//! over its own contexts, the reference GLUT (`refglut/`) over Mesa's, so both
//! run the very same GLUT and GLU code.

/// Expand the `glut*` and `glu*` C functions over a [`GlutHandle`]
/// (`$handle`) and a function giving the current GL (`$with_gl`:
/// `fn(&mut dyn FnMut(&mut dyn Gl))`).
///
/// [`GlutHandle`]: crate::glut::runtime::GlutHandle
#[macro_export]
macro_rules! export_glut_and_glu {
    ($handle:ty, $with_gl:path) => {
        #[allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]
        mod glut_c_api {
            use super::*;
            use std::ffi::{c_char, c_int, c_uchar, c_uint, c_void, CStr};
            use $crate::glu::consts::*;
            use $crate::glu::quadric::{DrawStyle, Normals, Quadric};
            use $crate::glut::consts::*;
            use $crate::glut::runtime::{self, GlutHandle, IntFn, IntIntFn, KeyboardFn, MouseFn, SpecialFn, VoidFn};
            use $crate::glut::shapes;
            use $crate::Gl;

            type H = $handle;

            fn gl_do(f: &mut dyn FnMut(&mut dyn Gl)) {
                $with_gl(f);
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
                let mut args = Vec::new();
                if !argc.is_null() && !argv.is_null() {
                    // SAFETY: argv holds *argc C strings.
                    let n = unsafe { *argc }.max(0) as usize;
                    for i in 0..n {
                        args.push(c_str(unsafe { *argv.add(i) }));
                    }
                }
                let (consumed, geometry) = runtime::glut_options(&args);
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
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutInitDisplayMode(mode: c_uint) {
                H::with(|g| g.display_mode = mode);
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutInitWindowSize(w: c_int, h: c_int) {
                H::with(|g| {
                    if w > 0 && h > 0 {
                        g.init_size = (w, h)
                    }
                });
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutInitWindowPosition(x: c_int, y: c_int) {
                H::with(|g| g.init_position = (x, y));
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutCreateWindow(title: *const c_char) -> c_int {
                let title = c_str(title);
                H::with(|g| g.create_window(&title)).unwrap_or(0)
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutDestroyWindow(id: c_int) {
                H::with(|g| g.destroy_window(id));
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutSetWindow(id: c_int) {
                H::with(|g| g.set_window(id));
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutGetWindow() -> c_int {
                H::with(|g| g.current_id()).unwrap_or(0)
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutSetWindowTitle(title: *const c_char) {
                let title = c_str(title);
                H::with(|g| {
                    if let Some(w) = g.current_window() {
                        w.title = title;
                    }
                });
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutSetIconTitle(_title: *const c_char) {}

            #[unsafe(no_mangle)]
            pub extern "C" fn glutReshapeWindow(w: c_int, h: c_int) {
                H::with(|g| {
                    if let Some(win) = g.current_window() {
                        win.pending_size = Some((w, h));
                    }
                });
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutPositionWindow(x: c_int, y: c_int) {
                H::with(|g| {
                    if let Some(win) = g.current_window() {
                        win.position = (x, y);
                    }
                });
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutFullScreen() {
                H::with(|g| {
                    let screen = (g.get(GLUT_SCREEN_WIDTH), g.get(GLUT_SCREEN_HEIGHT));
                    if let Some(win) = g.current_window() {
                        win.pending_size = Some(screen);
                        win.position = (0, 0);
                    }
                });
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutShowWindow() {}
            #[unsafe(no_mangle)]
            pub extern "C" fn glutHideWindow() {}
            #[unsafe(no_mangle)]
            pub extern "C" fn glutIconifyWindow() {}

            #[unsafe(no_mangle)]
            pub extern "C" fn glutPostRedisplay() {
                H::with(|g| {
                    if let Some(w) = g.current_window() {
                        w.redisplay = true;
                    }
                });
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutPostWindowRedisplay(id: c_int) {
                H::with(|g| {
                    if let Some(w) = g.window(id) {
                        w.redisplay = true;
                    }
                });
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutSwapBuffers() {
                gl_do(&mut |gl| gl.finish());
                H::with(|g| g.present_current());
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutMainLoop() {
                runtime::main_loop::<H>();
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutMainLoopEvent() {
                let first = H::with(|g| g.elapsed_ms() == 0).unwrap_or(true);
                runtime::loop_turn::<H>(first);
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutLeaveMainLoop() {
                H::with(|g| g.leave_main_loop());
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutSetOption(what: u32, value: c_int) {
                H::with(|g| {
                    if what == GLUT_ACTION_ON_WINDOW_CLOSE {
                        g.action_on_close = value as u32;
                    }
                });
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutGet(query: u32) -> c_int {
                H::with(|g| g.get(query)).unwrap_or(-1)
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutGetModifiers() -> c_int {
                0
            }

            $crate::__glut_window_callback!(glutDisplayFunc, display, VoidFn);
            $crate::__glut_window_callback!(glutReshapeFunc, reshape, IntIntFn);
            $crate::__glut_window_callback!(glutKeyboardFunc, keyboard, KeyboardFn);
            $crate::__glut_window_callback!(glutKeyboardUpFunc, keyboard_up, KeyboardFn);
            $crate::__glut_window_callback!(glutSpecialFunc, special, SpecialFn);
            $crate::__glut_window_callback!(glutSpecialUpFunc, special_up, SpecialFn);
            $crate::__glut_window_callback!(glutMouseFunc, mouse, MouseFn);
            $crate::__glut_window_callback!(glutMotionFunc, motion, IntIntFn);
            $crate::__glut_window_callback!(glutPassiveMotionFunc, passive_motion, IntIntFn);
            $crate::__glut_window_callback!(glutVisibilityFunc, visibility, IntFn);
            $crate::__glut_window_callback!(glutEntryFunc, entry, IntFn);
            $crate::__glut_window_callback!(glutCloseFunc, close, VoidFn);
            $crate::__glut_window_callback!(glutWMCloseFunc, close, VoidFn);

            #[unsafe(no_mangle)]
            pub extern "C" fn glutIdleFunc(f: Option<VoidFn>) {
                H::with(|g| g.set_idle(f));
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn glutTimerFunc(ms: c_uint, f: Option<IntFn>, value: c_int) {
                if let Some(f) = f {
                    H::with(|g| g.add_timer(ms, f, value));
                }
            }

            $crate::__glut_shape!(glutSolidSphere(r: f64, slices: c_int, stacks: c_int) => shapes::solid_sphere);
            $crate::__glut_shape!(glutWireSphere(r: f64, slices: c_int, stacks: c_int) => shapes::wire_sphere);
            $crate::__glut_shape!(glutSolidCone(b: f64, h: f64, slices: c_int, stacks: c_int) => shapes::solid_cone);
            $crate::__glut_shape!(glutWireCone(b: f64, h: f64, slices: c_int, stacks: c_int) => shapes::wire_cone);
            $crate::__glut_shape!(glutSolidCylinder(r: f64, h: f64, slices: c_int, stacks: c_int) => shapes::solid_cylinder);
            $crate::__glut_shape!(glutWireCylinder(r: f64, h: f64, slices: c_int, stacks: c_int) => shapes::wire_cylinder);
            $crate::__glut_shape!(glutSolidTorus(i: f64, o: f64, sides: c_int, rings: c_int) => shapes::solid_torus);
            $crate::__glut_shape!(glutWireTorus(i: f64, o: f64, sides: c_int, rings: c_int) => shapes::wire_torus);
            $crate::__glut_shape!(glutSolidCube(size: f64) => shapes::solid_cube);
            $crate::__glut_shape!(glutWireCube(size: f64) => shapes::wire_cube);
            $crate::__glut_shape!(glutSolidTeapot(size: f64) => shapes::solid_teapot);
            $crate::__glut_shape!(glutWireTeapot(size: f64) => shapes::wire_teapot);
            $crate::__glut_shape!(glutSolidTetrahedron() => shapes::solid_tetrahedron);
            $crate::__glut_shape!(glutWireTetrahedron() => shapes::wire_tetrahedron);
            $crate::__glut_shape!(glutSolidOctahedron() => shapes::solid_octahedron);
            $crate::__glut_shape!(glutWireOctahedron() => shapes::wire_octahedron);
            $crate::__glut_shape!(glutSolidDodecahedron() => shapes::solid_dodecahedron);
            $crate::__glut_shape!(glutWireDodecahedron() => shapes::wire_dodecahedron);
            $crate::__glut_shape!(glutSolidIcosahedron() => shapes::solid_icosahedron);
            $crate::__glut_shape!(glutWireIcosahedron() => shapes::wire_icosahedron);
            $crate::__glut_shape!(glutSolidRhombicDodecahedron() => shapes::solid_rhombic_dodecahedron);
            $crate::__glut_shape!(glutWireRhombicDodecahedron() => shapes::wire_rhombic_dodecahedron);

            // ------------------------------------------------------------ GLU

            #[unsafe(no_mangle)]
            pub extern "C" fn gluOrtho2D(l: f64, r: f64, b: f64, t: f64) {
                gl_do(&mut |gl| $crate::glu::ortho_2d(gl, l, r, b, t));
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn gluPerspective(fovy: f64, aspect: f64, n: f64, f: f64) {
                gl_do(&mut |gl| $crate::glu::perspective(gl, fovy, aspect, n, f));
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn gluLookAt(ex: f64, ey: f64, ez: f64, cx: f64, cy: f64, cz: f64, ux: f64, uy: f64, uz: f64) {
                gl_do(&mut |gl| $crate::glu::look_at(gl, ex, ey, ez, cx, cy, cz, ux, uy, uz));
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn gluPickMatrix(x: f64, y: f64, dx: f64, dy: f64, viewport: *const c_int) {
                if viewport.is_null() {
                    return;
                }
                // SAFETY: GLU takes a 4-int viewport.
                let vp = unsafe { std::slice::from_raw_parts(viewport, 4) };
                let vp = [vp[0], vp[1], vp[2], vp[3]];
                gl_do(&mut |gl| $crate::glu::pick_matrix(gl, x, y, dx, dy, vp));
            }

            unsafe fn read16(p: *const f64) -> Option<[f64; 16]> {
                if p.is_null() {
                    return None;
                }
                // SAFETY: the caller passes 16 doubles.
                let s = unsafe { std::slice::from_raw_parts(p, 16) };
                Some(std::array::from_fn(|i| s[i]))
            }

            unsafe fn read_viewport(p: *const c_int) -> Option<[c_int; 4]> {
                if p.is_null() {
                    return None;
                }
                // SAFETY: the caller passes 4 ints.
                let s = unsafe { std::slice::from_raw_parts(p, 4) };
                Some([s[0], s[1], s[2], s[3]])
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn gluProject(
                ox: f64, oy: f64, oz: f64, model: *const f64, proj: *const f64, viewport: *const c_int,
                wx: *mut f64, wy: *mut f64, wz: *mut f64,
            ) -> c_int {
                // SAFETY: pointers as GLU documents them.
                let (Some(m), Some(p), Some(v)) = (unsafe { read16(model) }, unsafe { read16(proj) }, unsafe { read_viewport(viewport) }) else {
                    return 0;
                };
                match $crate::glu::project([ox, oy, oz], &m, &p, v) {
                    Some(w) if !wx.is_null() && !wy.is_null() && !wz.is_null() => {
                        // SAFETY: non-null outputs.
                        unsafe { (*wx, *wy, *wz) = (w[0], w[1], w[2]) };
                        1
                    }
                    _ => 0,
                }
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn gluUnProject(
                wx: f64, wy: f64, wz: f64, model: *const f64, proj: *const f64, viewport: *const c_int,
                ox: *mut f64, oy: *mut f64, oz: *mut f64,
            ) -> c_int {
                // SAFETY: pointers as GLU documents them.
                let (Some(m), Some(p), Some(v)) = (unsafe { read16(model) }, unsafe { read16(proj) }, unsafe { read_viewport(viewport) }) else {
                    return 0;
                };
                match $crate::glu::un_project([wx, wy, wz], &m, &p, v) {
                    Some(o) if !ox.is_null() && !oy.is_null() && !oz.is_null() => {
                        // SAFETY: non-null outputs.
                        unsafe { (*ox, *oy, *oz) = (o[0], o[1], o[2]) };
                        1
                    }
                    _ => 0,
                }
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn gluErrorString(code: u32) -> *const u8 {
                $crate::glu::error_string(code).map_or(std::ptr::null(), |s| s.as_ptr())
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn gluGetString(name: u32) -> *const u8 {
                $crate::glu::get_string(name).map_or(std::ptr::null(), |s| s.as_ptr())
            }

            /// A `GLUquadric`: the state and its error callback.
            pub struct QuadricObject {
                q: Quadric,
                error: Option<extern "C" fn(u32)>,
            }

            impl QuadricObject {
                fn report(&self, code: u32) {
                    if let Some(cb) = self.error {
                        cb(code);
                    }
                }
            }

            unsafe fn quadric<'a>(q: *mut c_void) -> Option<&'a mut QuadricObject> {
                // SAFETY: quadric pointers come from gluNewQuadric.
                unsafe { q.cast::<QuadricObject>().as_mut() }
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn gluNewQuadric() -> *mut c_void {
                Box::into_raw(Box::new(QuadricObject { q: Quadric::default(), error: None })).cast()
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn gluDeleteQuadric(q: *mut c_void) {
                if !q.is_null() {
                    // SAFETY: from gluNewQuadric, deleted once.
                    drop(unsafe { Box::from_raw(q.cast::<QuadricObject>()) });
                }
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn gluQuadricCallback(q: *mut c_void, which: u32, f: Option<extern "C" fn(u32)>) {
                let Some(q) = (unsafe { quadric(q) }) else { return };
                if which == GLU_ERROR { q.error = f } else { q.report(GLU_INVALID_ENUM) }
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn gluQuadricNormals(q: *mut c_void, normals: u32) {
                let Some(q) = (unsafe { quadric(q) }) else { return };
                q.q.normals = match normals {
                    GLU_SMOOTH => Normals::Smooth,
                    GLU_FLAT => Normals::Flat,
                    GLU_NONE => Normals::None,
                    _ => return q.report(GLU_INVALID_ENUM),
                };
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn gluQuadricTexture(q: *mut c_void, texture: c_uchar) {
                if let Some(q) = unsafe { quadric(q) } {
                    q.q.texture = texture != 0;
                }
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn gluQuadricOrientation(q: *mut c_void, orientation: u32) {
                let Some(q) = (unsafe { quadric(q) }) else { return };
                q.q.inside = match orientation {
                    GLU_OUTSIDE => false,
                    GLU_INSIDE => true,
                    _ => return q.report(GLU_INVALID_ENUM),
                };
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn gluQuadricDrawStyle(q: *mut c_void, style: u32) {
                let Some(q) = (unsafe { quadric(q) }) else { return };
                q.q.style = match style {
                    GLU_FILL => DrawStyle::Fill,
                    GLU_LINE => DrawStyle::Line,
                    GLU_SILHOUETTE => DrawStyle::Silhouette,
                    GLU_POINT => DrawStyle::Point,
                    _ => return q.report(GLU_INVALID_ENUM),
                };
            }

            fn quadric_draw(q: *mut c_void, f: &mut dyn FnMut(&Quadric, &mut dyn Gl) -> Result<(), $crate::glu::quadric::InvalidValue>) {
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
            pub extern "C" fn gluCylinder(q: *mut c_void, base: f64, top: f64, height: f64, slices: c_int, stacks: c_int) {
                quadric_draw(q, &mut |s, gl| s.cylinder(gl, base, top, height, slices, stacks));
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn gluDisk(q: *mut c_void, inner: f64, outer: f64, slices: c_int, loops: c_int) {
                quadric_draw(q, &mut |s, gl| s.disk(gl, inner, outer, slices, loops));
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn gluPartialDisk(q: *mut c_void, inner: f64, outer: f64, slices: c_int, loops: c_int, start: f64, sweep: f64) {
                quadric_draw(q, &mut |s, gl| s.partial_disk(gl, inner, outer, slices, loops, start, sweep));
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn gluSphere(q: *mut c_void, radius: f64, slices: c_int, stacks: c_int) {
                quadric_draw(q, &mut |s, gl| s.sphere(gl, radius, slices, stacks));
            }
        }
    };
}

/// One `glut*Func` registering a callback on the current window.
#[doc(hidden)]
#[macro_export]
macro_rules! __glut_window_callback {
    ($name:ident, $field:ident, $ty:ty) => {
        #[unsafe(no_mangle)]
        pub extern "C" fn $name(f: Option<$ty>) {
            H::with(|g| match g.current_window() {
                Some(w) => w.callbacks.$field = f,
                None => eprintln!(concat!("gerel: ", stringify!($name), " called with no current window")),
            });
        }
    };
}

/// One `glutSolid*` / `glutWire*` drawing a shape with the current GL.
#[doc(hidden)]
#[macro_export]
macro_rules! __glut_shape {
    ($name:ident($($arg:ident: $t:ty),*) => $f:path) => {
        #[unsafe(no_mangle)]
        pub extern "C" fn $name($($arg: $t),*) {
            gl_do(&mut |gl| $f(gl $(, $arg)*));
        }
    };
}
