//! Multisample framebuffers (GLX's 4× configurations, `GLUT_MULTISAMPLE`)
//! against the exact image: a white half-plane on black resolves, in every
//! pixel, to the mean of its four samples, each covered exactly when its
//! position (the standard 4× pattern) lies inside the snapped edge.

use gerel::consts::*;
use gerel::enums::*;
use gerel::raster::framebuffer::SAMPLE_POSITIONS_4X;
use gerel::{Context, Gl};

const SIZE: usize = 48;
/// The edge, in GL window coordinates: from (0, Y0) to (SIZE, Y1), filled below.
const Y0: f32 = 9.3;
const Y1: f32 = 31.7;

fn context() -> Context {
    let mut gl = Context::new(SIZE, SIZE);
    gl.set_samples(4);
    gl.matrix_mode(MatrixMode::Projection);
    gl.ortho(0.0, SIZE as f64, 0.0, SIZE as f64, -1.0, 1.0);
    gl.matrix_mode(MatrixMode::Modelview);
    gl.clear_color(0.0, 0.0, 0.0, 0.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl
}

fn half_plane(gl: &mut Context) {
    gl.color4(1.0, 1.0, 1.0, 1.0);
    gl.begin(PrimitiveMode::Triangles);
    gl.vertex2(0.0, Y0);
    gl.vertex2(0.0, -1.0);
    gl.vertex2(SIZE as f32, Y1);
    gl.vertex2(SIZE as f32, Y1);
    gl.vertex2(0.0, -1.0);
    gl.vertex2(SIZE as f32, -1.0);
    gl.end();
}

/// Covered samples of pixel (x, y) (GL's y, up), or `None` when a sample
/// lies so near the edge that the fill rule, not geometry, decides it.
/// `y_up`: the pattern is laid out from the pixel's bottom-left corner (in
/// framebuffer objects, as llvmpipe has it), else from the top-left (windows).
fn covered_samples(x: usize, y: usize, y_up: bool) -> Option<u32> {
    // The rasterizer works on vertices snapped to 1/256 pixel (y down).
    let snap = |v: f32| (v * 256.0).round() / 256.0;
    let (ya, yb) = (snap(SIZE as f32 - Y0), snap(SIZE as f32 - Y1));
    let mut k = 0;
    for [sx, sy] in SAMPLE_POSITIONS_4X {
        let sy = if y_up { 1.0 - sy } else { sy };
        let px = x as f32 + sx;
        let py = (SIZE - 1 - y) as f32 + sy; // y down
        let edge_y = ya + (yb - ya) * px / SIZE as f32;
        if (py - edge_y).abs() < 1e-3 {
            return None;
        }
        k += u32::from(py > edge_y); // below the edge on screen: inside
    }
    Some(k)
}

/// Check a resolved half-plane against the exact coverage of its pixels.
fn check_coverage(rgba: &[u8], y_up: bool) {
    let (mut checked, mut partial) = (0, 0);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(k) = covered_samples(x, y, y_up) else { continue };
            // k white samples as llvmpipe's resolve sums them: 1/255 steps, times ¼.
            let white = 255.0 * (1.0f64 / 255.0) as f32;
            let expected = gerel::raster::framebuffer::unorm8((0..k).fold(0.0, |s, _| s + white) * 0.25);
            let got = rgba[(y * SIZE + x) * 4];
            assert_eq!(got, expected, "pixel ({x}, {y}): {k} of 4 samples covered");
            checked += 1;
            partial += usize::from(k % 4 != 0);
        }
    }
    assert!(checked > SIZE * SIZE - 8, "only {checked} pixels away from the fill rule");
    // That the edge is antialiased at all: each column has one or two edge
    // pixels, of which (depending on how the pattern's rows meet this slope)
    // a good part have all four samples on one side — 38 and 26 of the 48
    // columns are partial for the two layouts.
    assert!(partial >= SIZE / 2, "the edge is antialiased: {partial} partly covered pixels");
}

#[test]
fn an_edge_resolves_to_the_mean_of_its_covered_samples() {
    let mut gl = context();
    assert_eq!(gl.get(GL_SAMPLE_BUFFERS), Some(vec![1.0]));
    assert_eq!(gl.get(GL_SAMPLES), Some(vec![4.0]));
    half_plane(&mut gl);
    check_coverage(&gl.read_rgba(), false);
}

#[test]
fn multisample_off_rasterizes_at_pixel_centres() {
    let mut gl = context();
    gl.disable(Capability::Stored(GL_MULTISAMPLE));
    half_plane(&mut gl);
    let rgba = gl.read_rgba();
    assert!(rgba.chunks(4).all(|p| p[0] == 0 || p[0] == 255), "single-sample coverage only");
    let mut single = Context::new(SIZE, SIZE);
    single.matrix_mode(MatrixMode::Projection);
    single.ortho(0.0, SIZE as f64, 0.0, SIZE as f64, -1.0, 1.0);
    single.matrix_mode(MatrixMode::Modelview);
    half_plane(&mut single);
    assert_eq!(rgba, single.read_rgba(), "as a single-sample framebuffer draws it");
}

#[test]
fn sample_coverage_and_alpha_to_coverage_choose_samples() {
    let mut gl = context();
    gl.enable(Capability::Stored(GL_SAMPLE_COVERAGE));
    gl.sample_coverage(0.5, false);
    half_plane(&mut gl);
    // Deep inside: two of four samples white.
    let inside = gl.read_rgba()[(2 * SIZE + 2) * 4];
    assert_eq!(inside, 128);
    gl.sample_coverage(0.5, true);
    half_plane(&mut gl); // the other two
    assert_eq!(gl.read_rgba()[(2 * SIZE + 2) * 4], 255);

    let mut gl = context();
    gl.enable(Capability::Stored(GL_SAMPLE_ALPHA_TO_COVERAGE));
    gl.enable(Capability::Stored(GL_SAMPLE_ALPHA_TO_ONE));
    gl.color4(1.0, 1.0, 1.0, 0.25);
    gl.begin(PrimitiveMode::Quads);
    for (x, y) in [(0.0, 0.0), (SIZE as f32, 0.0), (SIZE as f32, SIZE as f32), (0.0, SIZE as f32)] {
        gl.vertex2(x, y);
    }
    gl.end();
    let p = &gl.read_rgba()[..4];
    // One sample of four: colour and the alpha made one, averaged with black.
    assert_eq!(p, [64, 64, 64, 64]);
}

#[test]
fn depth_and_clears_reach_every_sample() {
    let mut gl = context();
    gl.enable(Capability::DepthTest);
    half_plane(&mut gl); // z = 0 below the edge
    gl.clear(GL_DEPTH_BUFFER_BIT);
    // A red quad at z = 0.5 everywhere: the depth clear reached every sample,
    // so it covers the whole window.
    gl.color4(1.0, 0.0, 0.0, 1.0);
    gl.begin(PrimitiveMode::Quads);
    for (x, y) in [(0.0, 0.0), (SIZE as f32, 0.0), (SIZE as f32, SIZE as f32), (0.0, SIZE as f32)] {
        gl.vertex3(x, y, -0.0);
    }
    gl.end();
    assert!(gl.read_rgba().chunks(4).all(|p| p == [255, 0, 0, 255]));
}

/// A multisample renderbuffer (GL_ARB_framebuffer_object) of `samples`,
/// attached as the colour of a new framebuffer object, bound.
fn multisample_fbo(gl: &mut Context, samples: i32) -> u32 {
    let fbo = gl.gen_framebuffer();
    gl.bind_framebuffer(GL_FRAMEBUFFER, fbo);
    let rb = gl.gen_fbo_names(1, true)[0];
    gl.bind_renderbuffer(GL_RENDERBUFFER, rb);
    gl.renderbuffer_storage_multisample(GL_RENDERBUFFER, samples, GL_RGBA8, SIZE as i32, SIZE as i32);
    gl.framebuffer_renderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    fbo
}

#[test]
fn a_multisample_renderbuffer_resolves_by_blit_to_its_exact_coverage() {
    let mut gl = Context::new(SIZE, SIZE);
    gl.matrix_mode(MatrixMode::Projection);
    gl.ortho(0.0, SIZE as f64, 0.0, SIZE as f64, -1.0, 1.0);
    gl.matrix_mode(MatrixMode::Modelview);
    let fbo = multisample_fbo(&mut gl, 2); // asks for at least 2: gets 4
    assert_eq!(gl.check_framebuffer_status(GL_FRAMEBUFFER), GL_FRAMEBUFFER_COMPLETE);
    assert_eq!(gl.get_renderbuffer_parameter(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES), Some(4));
    assert_eq!(gl.get(GL_SAMPLES), Some(vec![4.0]));
    gl.clear(GL_COLOR_BUFFER_BIT);
    half_plane(&mut gl);
    // Into the single-sample window: the resolve.
    gl.bind_framebuffer(GL_READ_FRAMEBUFFER, fbo);
    gl.bind_framebuffer(GL_DRAW_FRAMEBUFFER, 0);
    let all = [0, 0, SIZE as i32, SIZE as i32];
    gl.blit_framebuffer(all, all, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(gl.get_error(), 0);
    gl.bind_framebuffer(GL_FRAMEBUFFER, 0);
    check_coverage(&gl.read_rgba(), true);

    // A multisample destination takes no other sample count, and a
    // multisample source is not scaled.
    gl.bind_framebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    gl.bind_framebuffer(GL_READ_FRAMEBUFFER, 0);
    gl.blit_framebuffer(all, all, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(gl.get_error(), GL_INVALID_OPERATION);
    gl.bind_framebuffer(GL_FRAMEBUFFER, fbo);
    gl.bind_framebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl.blit_framebuffer(all, [0, 0, 2 * SIZE as i32, SIZE as i32], GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(gl.get_error(), GL_INVALID_OPERATION);
}

#[test]
fn samples_may_not_be_mixed_in_one_framebuffer() {
    let mut gl = Context::new(8, 8);
    multisample_fbo(&mut gl, 4);
    let depth = gl.gen_fbo_names(1, true)[0];
    gl.bind_renderbuffer(GL_RENDERBUFFER, depth);
    gl.renderbuffer_storage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 8, 8);
    gl.framebuffer_renderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    assert_eq!(gl.check_framebuffer_status(GL_FRAMEBUFFER), GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE);
    gl.renderbuffer_storage_multisample(GL_RENDERBUFFER, 5, GL_DEPTH_COMPONENT24, 8, 8);
    assert_eq!(gl.get_error(), GL_INVALID_VALUE); // above GL_MAX_SAMPLES
}
