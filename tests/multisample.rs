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
fn covered_samples(x: usize, y: usize) -> Option<u32> {
    // The rasterizer works on vertices snapped to 1/256 pixel (y down).
    let snap = |v: f32| (v * 256.0).round() / 256.0;
    let (ya, yb) = (snap(SIZE as f32 - Y0), snap(SIZE as f32 - Y1));
    let mut k = 0;
    for [sx, sy] in SAMPLE_POSITIONS_4X {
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

#[test]
fn an_edge_resolves_to_the_mean_of_its_covered_samples() {
    let mut gl = context();
    assert_eq!(gl.get(GL_SAMPLE_BUFFERS), Some(vec![1.0]));
    assert_eq!(gl.get(GL_SAMPLES), Some(vec![4.0]));
    half_plane(&mut gl);
    let rgba = gl.read_rgba();
    let (mut checked, mut partial) = (0, 0);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(k) = covered_samples(x, y) else { continue };
            let expected = ((255 * k + 2) / 4) as u8;
            let got = rgba[(y * SIZE + x) * 4];
            assert_eq!(got, expected, "pixel ({x}, {y}): {k} of 4 samples covered");
            checked += 1;
            partial += usize::from(k % 4 != 0);
        }
    }
    assert!(checked > SIZE * SIZE - 8, "only {checked} pixels away from the fill rule");
    // Along a slope of ½ about one pixel in five has all four samples on one side.
    assert!(partial >= SIZE * 3 / 4, "the edge is antialiased: {partial} partly covered pixels");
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
