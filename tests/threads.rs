//! Contexts and threads through the C ABI (issue 16): a context is current
//! on one thread at a time — `OSMesaMakeCurrent` of a context current on
//! another thread is refused (GL_FALSE, nothing of it touched) until that
//! thread releases it; and eight threads, each with its own context, render
//! exactly what one thread renders alone.

use gerel::capi::gl::*;
use gerel::capi::osmesa::*;
use gerel::consts::*;
use std::sync::{Arc, Barrier};

const SIZE: usize = 64;

/// A context handle that may cross threads (the tests hand it over explicitly).
#[derive(Clone, Copy)]
struct Handle(usize);

fn create() -> Handle {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, std::ptr::null_mut());
    assert!(!ctx.is_null());
    Handle(ctx as usize)
}

fn make_current(h: Handle, buffer: &mut [u8]) -> u8 {
    // SAFETY: `h` is a live context; `buffer` holds SIZE×SIZE RGBA pixels.
    unsafe {
        OSMesaMakeCurrent(h.0 as OSMesaContext, buffer.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, SIZE as i32, SIZE as i32)
    }
}

fn release() -> u8 {
    // SAFETY: (NULL, NULL) releases the current context.
    unsafe { OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), GL_UNSIGNED_BYTE, 0, 0) }
}

/// A frame depending on `k`: a clear and a few smooth triangles.
fn draw(k: usize) {
    glClearColor(0.1, 0.2, 0.3, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for t in 0..6 {
        let a = (k * 7 + t * 13) as f32 * 0.37;
        glColor3f(a.sin().abs(), (a * 1.7).cos().abs(), 0.5);
        glVertex2f(a.cos() * 0.9, a.sin() * 0.9);
        glColor3f(0.2, a.cos().abs(), 0.9);
        glVertex2f((a + 2.1).cos() * 0.8, (a + 2.1).sin() * 0.8);
        glColor3f(1.0, 0.3, (a * 0.5).sin().abs());
        glVertex2f((a + 4.0).cos() * 0.7, (a + 4.0).sin() * 0.7);
    }
    glEnd();
    glFinish();
}

#[test]
fn a_context_current_on_one_thread_is_refused_on_another_until_released() {
    let ctx = create();
    let mut first = vec![0u8; SIZE * SIZE * 4];
    assert_eq!(make_current(ctx, &mut first), 1);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    let (took, released) = (Arc::new(Barrier::new(2)), Arc::new(Barrier::new(2)));
    let (t, r) = (took.clone(), released.clone());
    let other = std::thread::spawn(move || {
        let mut second = vec![0u8; SIZE * SIZE * 4];
        let refused = make_current(ctx, &mut second);
        t.wait();
        r.wait();
        let accepted = make_current(ctx, &mut second);
        glClearColor(0.0, 0.0, 1.0, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        assert_eq!(release(), 1);
        (refused, accepted, second[..4].to_vec())
    });
    took.wait();
    // Refused there, and still current and drawing here.
    glClearColor(0.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(first[..4], [0, 255, 0, 255]);
    assert_eq!(release(), 1);
    released.wait();
    let (refused, accepted, pixel) = other.join().unwrap();
    assert_eq!((refused, accepted), (0, 1));
    assert_eq!(pixel, [0, 0, 255, 255]);
    // SAFETY: created above, current nowhere now.
    unsafe { OSMesaDestroyContext(ctx.0 as OSMesaContext) };
}

#[test]
fn eight_threads_with_their_own_contexts_render_what_one_renders_alone() {
    let render = |k: usize| {
        let ctx = create();
        let mut pixels = vec![0u8; SIZE * SIZE * 4];
        assert_eq!(make_current(ctx, &mut pixels), 1);
        for _ in 0..20 {
            draw(k);
        }
        assert_eq!(release(), 1);
        // SAFETY: created here, no longer current.
        unsafe { OSMesaDestroyContext(ctx.0 as OSMesaContext) };
        pixels
    };
    let serial: Vec<Vec<u8>> = (0..8).map(render).collect();
    let start = Arc::new(Barrier::new(8));
    let threads: Vec<_> = (0..8)
        .map(|k| {
            let start = start.clone();
            std::thread::spawn(move || {
                start.wait();
                render(k)
            })
        })
        .collect();
    for (k, t) in threads.into_iter().enumerate() {
        let pixels = t.join().unwrap();
        assert!(pixels == serial[k], "thread {k} differs from the serial render");
    }
    assert!(serial[0] != serial[1], "the frames differ from thread to thread");
}
