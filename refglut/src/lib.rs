//! gerel's GLUT and GLU, rendering with Mesa: a C program linked against this
//! library and `libOSMesa.so.8` gets freeglut's behaviour from gerel's own GLUT
//! code (same shapes, same GLU arithmetic, same headless main loop), while every
//! `gl*` call goes to Mesa. The differential tests compare gerel against it.

use gerel::Gl;
use gerel::glut::runtime::{Backend, Glut, GlutHandle};
use gerel::glut::surface::Frame;
use gerel::reference::osmesa::{MesaGl, OsMesa};
use std::cell::RefCell;

/// Windows are OSMesa contexts with their own buffers.
#[derive(Default)]
pub struct MesaBackend;

impl Backend for MesaBackend {
    type Context = OsMesa;
    fn create_context(
        &mut self,
        width: usize,
        height: usize,
        _double: bool,
        _samples: usize,
        _alpha: bool,
        accum: bool,
    ) -> Option<OsMesa> {
        // OSMesa has only a front buffer: GLUT_DOUBLE windows draw into it
        // too; and no multisample buffers: GLUT_MULTISAMPLE windows are
        // single-sample (so the lecture programs do not ask for it). Every
        // window has alpha bits: Mesa's OSMESA_RGB buffers are an R8G8B8
        // render target that llvmpipe draws into garbled (tests/visuals.rs
        // compares alpha-less windows with Mesa's GLX instead); a program
        // that neither blends with nor reads the destination's alpha sees
        // no difference.
        OsMesa::with_accum(width, height, accum).map_err(|e| eprintln!("gerel-refglut: {e}")).ok()
    }
    fn make_current(&mut self, ctx: &mut OsMesa) {
        if let Err(e) = ctx.make_current() {
            eprintln!("gerel-refglut: {e}");
        }
    }
    fn resize(&mut self, ctx: &mut OsMesa, width: usize, height: usize) {
        if let Err(e) = ctx.resize(width, height) {
            eprintln!("gerel-refglut: {e}");
        }
    }
    fn with_frame(&mut self, ctx: &mut OsMesa, show: &mut dyn FnMut(Frame<'_>)) {
        let rgba = ctx.read_rgba();
        let (width, height) = (ctx.width(), ctx.height());
        show(Frame { pixels: rgba.as_chunks::<4>().0, width, height, top_row_first: false });
    }
    fn gl<'a>(&'a mut self, ctx: &'a mut OsMesa) -> &'a mut dyn Gl {
        &mut **ctx
    }
}

thread_local! {
    static GLUT: RefCell<Glut<MesaBackend>> = RefCell::new(Glut::new(MesaBackend));
    static MESA: RefCell<Option<MesaGl>> = const { RefCell::new(None) };
}

/// The GLUT state of this thread.
pub struct MesaGlut;

impl GlutHandle for MesaGlut {
    type B = MesaBackend;
    fn with<R>(f: impl FnOnce(&mut Glut<MesaBackend>) -> R) -> Option<R> {
        GLUT.with(|g| g.try_borrow_mut().ok().map(|mut g| f(&mut g)))
    }
}

/// Run `f` with Mesa's GL (acting on the current OSMesa context).
pub fn with_mesa_gl(f: &mut dyn FnMut(&mut dyn Gl)) {
    MESA.with(|m| {
        let Ok(mut m) = m.try_borrow_mut() else { return };
        if m.is_none() {
            *m = MesaGl::load().map_err(|e| eprintln!("gerel-refglut: {e}")).ok();
        }
        if let Some(gl) = m.as_mut() {
            f(gl);
        }
    });
}

// What `glut_exports` (shared with gerel's own library) expects of its parent.
use gerel as lib;
type Handle = MesaGlut;
fn with_gl(f: &mut dyn FnMut(&mut dyn Gl)) {
    with_mesa_gl(f);
}

#[path = "../../src/capi/glut_devices.rs"]
mod glut_devices;
#[path = "../../src/capi/glut_exports.rs"]
mod glut_exports;
