//! GLUT and GLU for gerel's own contexts: the backend that makes a
//! [`Context`] per window. The C entry points are in `glut_exports.rs`.

use super::{set_current, with_current};
use crate::Context;
use crate::gl::Gl;
use crate::glut::runtime::{Backend, Glut, GlutHandle};
use crate::glut::surface::Frame;
use std::cell::RefCell;

/// Windows are gerel contexts.
#[derive(Default)]
pub struct GerelBackend;

impl Backend for GerelBackend {
    type Context = Box<Context>;
    fn create_context(
        &mut self,
        width: usize,
        height: usize,
        double: bool,
        samples: usize,
        alpha: bool,
        accum: bool,
    ) -> Option<Box<Context>> {
        let mut ctx = Box::new(Context::new(width, height));
        ctx.set_alpha(alpha);
        ctx.set_double_buffered(double);
        ctx.set_accum(accum);
        ctx.set_samples(samples);
        Some(ctx)
    }
    fn make_current(&mut self, ctx: &mut Box<Context>) {
        // One thread runs GLUT: its windows' contexts are current nowhere else.
        let _ = set_current(&mut **ctx);
    }
    fn resize(&mut self, ctx: &mut Box<Context>, width: usize, height: usize) {
        ctx.resize(width, height);
    }
    fn destroy(&mut self, ctx: &mut Box<Context>) {
        if std::ptr::eq(super::current_ptr(), &**ctx) {
            let _ = set_current(std::ptr::null_mut());
        }
    }
    fn with_frame(&mut self, ctx: &mut Box<Context>, show: &mut dyn FnMut(Frame<'_>)) {
        show(ctx.resolved_window_framebuffer().front_frame());
    }
    fn swap_buffers(&mut self, ctx: &mut Box<Context>) {
        ctx.window_framebuffer_mut().swap_buffers();
    }
    fn gl<'a>(&'a mut self, ctx: &'a mut Box<Context>) -> &'a mut dyn Gl {
        &mut **ctx
    }
}

thread_local! {
    static GLUT: RefCell<Glut<GerelBackend>> = RefCell::new(Glut::new(GerelBackend));
}

/// The GLUT state of this thread.
pub struct GerelGlut;

impl GlutHandle for GerelGlut {
    type B = GerelBackend;
    fn with<R>(f: impl FnOnce(&mut Glut<GerelBackend>) -> R) -> Option<R> {
        GLUT.with(|g| g.try_borrow_mut().ok().map(|mut g| f(&mut g)))
    }
}

/// Run `f` on the current context as a [`Gl`] (nothing without one).
pub fn with_current_gl(f: &mut dyn FnMut(&mut dyn Gl)) {
    with_current((), |ctx| f(ctx));
}

/// After `glFlush`: a GLUT window that draws into what it shows (single-
/// buffered, or `glDrawBuffer(GL_FRONT)`) presents its frame.
pub(crate) fn after_flush() {
    GerelGlut::with(|g| {
        let current = super::current_ptr();
        let shows_drawing = g.current_window().is_some_and(|w| {
            let front = w.context.state.raster.draw_buffer.plane(w.double_buffered) == Some(true);
            std::ptr::eq(&*w.context, current) && (!w.double_buffered || front)
        });
        if shows_drawing {
            g.present_current();
        }
    });
}
