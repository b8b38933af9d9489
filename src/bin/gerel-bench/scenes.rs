//! The benchmark's scenes, written once against `trait Gl` so gerel and Mesa
//! draw the same commands. One frame = what a display callback does: set the
//! state, clear, draw, `glFinish`.

use gerel::Gl;
use gerel::consts::*;
use gerel::enums::*;
use gerel::glut::shapes::solid_sphere;

/// A benchmark scene.
pub struct Scene {
    /// Name, as given on the command line and in the table.
    pub name: &'static str,
    /// Framebuffer size.
    pub size: (usize, usize),
    /// One frame.
    pub draw: fn(&mut dyn Gl, (usize, usize)),
    /// The scene is the lecture's unit sphere under the lecture's light and
    /// projection, so the exact image of an ideal sphere applies ([`analytic_sphere`]).
    pub ideal_sphere: bool,
}

const CLEAR: u32 = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT;

/// The lecture's `reshape`: `glOrtho(±1.5)`, aspect-corrected.
fn lecture_ortho(gl: &mut dyn Gl, (w, h): (usize, usize)) {
    let (w, h) = (w as f64, h as f64);
    gl.viewport(0, 0, w as i32, h as i32);
    gl.matrix_mode(MatrixMode::Projection);
    gl.load_identity();
    if w <= h {
        gl.ortho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0);
    } else {
        gl.ortho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0);
    }
    gl.matrix_mode(MatrixMode::Modelview);
    gl.load_identity();
}

/// The lecture's `init()`: a directional light at (1,1,1,0), white specular, shininess 50.
fn lecture_light(gl: &mut dyn Gl) {
    gl.clear_color(0.0, 0.0, 0.0, 0.0);
    gl.shade_model(ShadeModel::Smooth);
    gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
    gl.material(Face::Front, MaterialParam::Shininess, &[50.0]);
    gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    gl.enable(Capability::DepthTest);
}

fn empty(gl: &mut dyn Gl, _size: (usize, usize)) {
    gl.clear_color(0.2, 0.3, 0.4, 1.0);
    gl.clear(CLEAR);
    gl.finish();
}

/// The lecture's unit sphere at `S` slices × `T` stacks, lit as the lecture
/// lights it: `light.c`'s frame at 20×16, *heavy* at 400×400 (≈ 320k
/// triangles), and the tessellation sweep.
fn lit_sphere<const S: i32, const T: i32>(gl: &mut dyn Gl, size: (usize, usize)) {
    lecture_light(gl);
    lecture_ortho(gl, size);
    gl.clear(CLEAR);
    solid_sphere(gl, 1.0, S, T);
    gl.finish();
}

/// 20 lit quads covering the window, back to front (each passes the depth test).
fn fill(gl: &mut dyn Gl, size: (usize, usize)) {
    lecture_light(gl);
    lecture_ortho(gl, size);
    gl.clear(CLEAR);
    gl.normal3(0.3, 0.4, 0.866);
    for i in 0..20 {
        let z = -5.0 + i as f32 * 0.5;
        gl.material(Face::Front, MaterialParam::Diffuse, &[0.2 + 0.04 * i as f32, 0.5, 0.8 - 0.03 * i as f32, 1.0]);
        gl.begin(PrimitiveMode::Quads);
        for (x, y) in [(-10.0, -10.0), (10.0, -10.0), (10.0, 10.0), (-10.0, 10.0)] {
            gl.vertex3(x, y, z);
        }
        gl.end();
    }
    gl.finish();
}

/// 300,000 `glNormal3f` + `glVertex3f` pairs: 100,000 small lit triangles, half
/// of them facing away and culled.
fn immediate(gl: &mut dyn Gl, size: (usize, usize)) {
    lecture_light(gl);
    lecture_ortho(gl, size);
    gl.enable(Capability::CullFace);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::Triangles);
    for i in 0..100_000u32 {
        let (x, y) = ((i % 400) as f32 / 400.0 * 2.8 - 1.4, (i / 400) as f32 / 250.0 * 2.8 - 1.4);
        let d = 0.01;
        let flip = if i % 2 == 0 { d } else { -d };
        gl.normal3(0.0, 0.0, 1.0);
        gl.vertex3(x, y, 0.0);
        gl.normal3(0.1, 0.0, 0.99);
        gl.vertex3(x + flip, y, 0.0);
        gl.normal3(0.0, 0.1, 0.99);
        gl.vertex3(x, y + d, 0.0);
    }
    gl.end();
    gl.disable(Capability::CullFace);
    gl.finish();
}

/// 1,000 small spheres, each with its own material and matrix.
fn state_churn(gl: &mut dyn Gl, size: (usize, usize)) {
    lecture_light(gl);
    lecture_ortho(gl, size);
    gl.clear(CLEAR);
    for i in 0..1000 {
        let (x, y) = ((i % 40) as f32 / 40.0 * 2.8 - 1.4, (i / 40) as f32 / 25.0 * 2.8 - 1.4);
        gl.material(Face::Front, MaterialParam::Diffuse, &[(i % 7) as f32 / 7.0, (i % 5) as f32 / 5.0, 0.6, 1.0]);
        gl.material(Face::Front, MaterialParam::Shininess, &[(i % 128) as f32]);
        gl.push_matrix();
        gl.translate(x, y, 0.0);
        gl.rotate(i as f32, 0.3, 1.0, 0.2);
        solid_sphere(gl, 0.03, 8, 6);
        gl.pop_matrix();
    }
    gl.finish();
}

/// The lecture sphere lit by 8 positional spot lights, local viewer, two-sided.
fn all_lights(gl: &mut dyn Gl, size: (usize, usize)) {
    lecture_light(gl);
    lecture_ortho(gl, size);
    gl.light_model(LightModelParam::LocalViewer, &[1.0]);
    gl.light_model(LightModelParam::TwoSide, &[1.0]);
    for l in 0..8u8 {
        let a = l as f32 * std::f32::consts::PI / 4.0;
        gl.enable(Capability::Light(l));
        gl.light(l, LightParam::Position, &[3.0 * a.cos(), 3.0 * a.sin(), 2.0, 1.0]);
        gl.light(l, LightParam::SpotDirection, &[-a.cos(), -a.sin(), -0.6]);
        gl.light(l, LightParam::SpotCutoff, &[40.0]);
        gl.light(l, LightParam::SpotExponent, &[8.0]);
        gl.light(l, LightParam::Diffuse, &[0.3, 0.25 + 0.05 * l as f32, 0.2, 1.0]);
        gl.light(l, LightParam::Specular, &[0.4, 0.4, 0.4, 1.0]);
        gl.light(l, LightParam::LinearAttenuation, &[0.1]);
    }
    gl.clear(CLEAR);
    solid_sphere(gl, 1.0, 20, 16);
    gl.light_model(LightModelParam::LocalViewer, &[0.0]);
    gl.light_model(LightModelParam::TwoSide, &[0.0]);
    for l in 1..8u8 {
        gl.disable(Capability::Light(l));
    }
    gl.finish();
}

/// The feature ladder: the lecture's sphere (20×16, 500×500) with one more
/// feature switched on at each rung, so the table shows what each costs when
/// on — and, by the rungs below it, that it costs nothing when off.
pub const LADDER: &[&str] = &[
    "ladder_00_unlit",
    "ladder_01_depth",
    "ladder_02_diffuse",
    "ladder_03_specular",
    "ladder_04_positional",
    "ladder_05_attenuation",
    "ladder_06_spot",
    "ladder_07_local_viewer",
    "ladder_08_two_side",
    "ladder_09_second_light",
    "ladder_10_fog",
    "ladder_11_texture",
    "ladder_12_blend",
    "ladder_13_alpha_test",
    "ladder_14_stencil",
    "ladder_15_polygon_offset",
    "ladder_16_clip_plane",
];

/// Rung `N` of [`LADDER`]: every feature of rungs 1..=N on.
fn ladder<const N: usize>(gl: &mut dyn Gl, size: (usize, usize)) {
    let on = |rung: usize| N >= rung;
    lecture_ortho(gl, size);
    gl.clear_color(0.0, 0.0, 0.0, 0.0);
    gl.shade_model(ShadeModel::Smooth);
    gl.color4(0.9, 0.8, 0.7, 0.75);
    if on(1) {
        gl.enable(Capability::DepthTest);
    }
    if on(2) {
        gl.enable(Capability::Lighting);
        gl.enable(Capability::Light(0));
        gl.material(Face::FrontAndBack, MaterialParam::Diffuse, &[0.8, 0.8, 0.8, 0.75]);
        let specular = if on(3) { [1.0, 1.0, 1.0, 1.0] } else { [0.0, 0.0, 0.0, 1.0] };
        gl.material(Face::FrontAndBack, MaterialParam::Specular, &specular);
        gl.material(Face::FrontAndBack, MaterialParam::Shininess, &[50.0]);
        let w = if on(4) { 1.0 } else { 0.0 };
        gl.light(0, LightParam::Position, &[1.0, 1.0, 3.0, w]);
    }
    if on(5) {
        gl.light(0, LightParam::LinearAttenuation, &[0.1]);
    }
    if on(6) {
        gl.light(0, LightParam::SpotDirection, &[-0.3, -0.3, -1.0]);
        gl.light(0, LightParam::SpotCutoff, &[60.0]);
        gl.light(0, LightParam::SpotExponent, &[4.0]);
    }
    if on(7) {
        gl.light_model(LightModelParam::LocalViewer, &[1.0]);
    }
    if on(8) {
        gl.light_model(LightModelParam::TwoSide, &[1.0]);
    }
    if on(9) {
        gl.enable(Capability::Light(1));
        gl.light(1, LightParam::Position, &[-1.0, 0.5, 1.0, 0.0]);
        gl.light(1, LightParam::Diffuse, &[0.2, 0.3, 0.6, 1.0]);
    }
    if on(10) {
        gl.enable(Capability::Fog);
        gl.fog(GL_FOG_MODE, &[GL_LINEAR as f32]);
        gl.fog(GL_FOG_START, &[-1.0]);
        gl.fog(GL_FOG_END, &[3.0]);
        gl.fog(GL_FOG_COLOR, &[0.1, 0.1, 0.2, 1.0]);
    }
    if on(11) {
        // An 8×8 texture, uploaded each frame (256 bytes), texgen'd object-linear.
        gl.bind_texture(GL_TEXTURE_2D, 1);
        let data: Vec<u8> = (0..64).flat_map(|k| [(k * 37 % 256) as u8, (k * 91 % 256) as u8, 200, 160]).collect();
        gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_RGBA as i32, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, &data);
        gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &[GL_LINEAR as f32]);
        gl.tex_gen(GL_S, GL_TEXTURE_GEN_MODE, &[GL_OBJECT_LINEAR as f32]);
        gl.tex_gen(GL_T, GL_TEXTURE_GEN_MODE, &[GL_OBJECT_LINEAR as f32]);
        gl.enable(Capability::TexGen(0));
        gl.enable(Capability::TexGen(1));
        gl.enable(Capability::Texture(0));
    }
    if on(12) {
        gl.enable(Capability::Blend);
        gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
    }
    if on(13) {
        gl.enable(Capability::AlphaTest);
        gl.alpha_func(CompareFunc::Greater, 0.1);
    }
    if on(14) {
        gl.enable(Capability::StencilTest);
        gl.stencil_func(CompareFunc::Always, 1, 0xff);
        gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Incr);
    }
    if on(15) {
        gl.enable(Capability::PolygonOffset(0));
        gl.polygon_offset(1.0, 1.0);
    }
    if on(16) {
        // A plane the sphere lies inside: the test runs, nothing is cut.
        gl.clip_plane(0, [1.0, 0.0, 0.0, 2.0]);
        gl.enable(Capability::ClipPlane(0));
    }
    gl.clear(CLEAR | GL_STENCIL_BUFFER_BIT);
    solid_sphere(gl, 1.0, 20, 16);
    gl.finish();
}

/// The tessellations of the sweep (slices × stacks), coarse to fine.
pub const SWEEP: &[&str] = &["sweep_8x6", "sweep_16x12", "sweep_32x24", "sweep_64x48", "sweep_128x96", "sweep_256x192"];

/// Every scene, in the table's order.
pub fn all() -> Vec<Scene> {
    let scene = |name, size, draw, ideal_sphere| Scene { name, size, draw, ideal_sphere };
    vec![
        scene("empty", (500, 500), empty, false),
        scene("lecture_sphere", (500, 500), lit_sphere::<20, 16>, true),
        scene("heavy", (500, 500), lit_sphere::<400, 400>, true),
        scene("fill", (500, 500), fill, false),
        scene("immediate", (500, 500), immediate, false),
        scene("state_churn", (500, 500), state_churn, false),
        scene("all_lights", (500, 500), all_lights, false),
        scene("heavy_1080p", (1920, 1080), lit_sphere::<400, 400>, true),
        scene("fill_1080p", (1920, 1080), fill, false),
        scene(SWEEP[0], (500, 500), lit_sphere::<8, 6>, true),
        scene(SWEEP[1], (500, 500), lit_sphere::<16, 12>, true),
        scene(SWEEP[2], (500, 500), lit_sphere::<32, 24>, true),
        scene(SWEEP[3], (500, 500), lit_sphere::<64, 48>, true),
        scene(SWEEP[4], (500, 500), lit_sphere::<128, 96>, true),
        scene(SWEEP[5], (500, 500), lit_sphere::<256, 192>, true),
        scene(LADDER[0], (500, 500), ladder::<0>, false),
        scene(LADDER[1], (500, 500), ladder::<1>, false),
        scene(LADDER[2], (500, 500), ladder::<2>, false),
        scene(LADDER[3], (500, 500), ladder::<3>, false),
        scene(LADDER[4], (500, 500), ladder::<4>, false),
        scene(LADDER[5], (500, 500), ladder::<5>, false),
        scene(LADDER[6], (500, 500), ladder::<6>, false),
        scene(LADDER[7], (500, 500), ladder::<7>, false),
        scene(LADDER[8], (500, 500), ladder::<8>, false),
        scene(LADDER[9], (500, 500), ladder::<9>, false),
        scene(LADDER[10], (500, 500), ladder::<10>, false),
        scene(LADDER[11], (500, 500), ladder::<11>, false),
        scene(LADDER[12], (500, 500), ladder::<12>, false),
        scene(LADDER[13], (500, 500), ladder::<13>, false),
        scene(LADDER[14], (500, 500), ladder::<14>, false),
        scene(LADDER[15], (500, 500), ladder::<15>, false),
        scene(LADDER[16], (500, 500), ladder::<16>, false),
    ]
}

/// The exact image of the scenes with `ideal_sphere`: a ray-cast unit sphere
/// under the lecture's orthographic projection, lit per pixel in f64 by the GL
/// lighting equation with the lecture's light (directional, (1,1,1,0)) and
/// material (GL defaults, white specular, shininess 50), infinite viewer.
/// RGB in 0–255 (unrounded), bottom row first, as `glReadPixels` orders rows.
pub fn analytic_sphere((w, h): (usize, usize)) -> Vec<[f64; 3]> {
    let (wf, hf) = (w as f64, h as f64);
    // lecture_ortho's half extents.
    let (ex, ey) = if w <= h { (1.5, 1.5 * hf / wf) } else { (1.5 * wf / hf, 1.5) };
    let norm = |v: [f64; 3]| {
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|c| c / l)
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let l = norm([1.0, 1.0, 1.0]);
    let half = norm([l[0], l[1], l[2] + 1.0]);
    let (global_ambient, ambient, diffuse) = (0.2, 0.2, 0.8);
    let mut out = Vec::with_capacity(w * h);
    for py in 0..h {
        for px in 0..w {
            let x = -ex + 2.0 * ex * (px as f64 + 0.5) / wf;
            let y = -ey + 2.0 * ey * (py as f64 + 0.5) / hf;
            let r2 = x * x + y * y;
            if r2 > 1.0 {
                out.push([0.0; 3]);
                continue;
            }
            let n = [x, y, (1.0 - r2).sqrt()];
            let nl = dot(n, l);
            let lit = global_ambient * ambient
                + nl.max(0.0) * diffuse
                + if nl > 0.0 { dot(n, half).max(0.0).powf(50.0) } else { 0.0 };
            out.push([lit.clamp(0.0, 1.0) * 255.0; 3]);
        }
    }
    out
}
