//! The differential scenes: each is written once against `trait Gl` and
//! rendered by gerel and by Mesa.
#![allow(dead_code)]

use gerel::consts::*;
use gerel::enums::*;
use gerel::glut::shapes::solid_sphere;
use gerel::{Elements, FloatArrays, Gl};

mod fog;
mod texture;

/// A scene and its size.
pub struct Scene {
    /// Name (file names under target/differential/).
    pub name: &'static str,
    /// Width and height.
    pub size: (usize, usize),
    /// Draws the scene.
    pub draw: fn(&mut dyn Gl),
}

const CLEAR: u32 = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT;

fn ortho_2d(gl: &mut dyn Gl, w: f64, h: f64) {
    gl.matrix_mode(MatrixMode::Projection);
    gl.load_identity();
    gl.ortho(0.0, w, 0.0, h, -1.0, 1.0);
    gl.matrix_mode(MatrixMode::Modelview);
    gl.load_identity();
}

/// The lecture's reshape: `glOrtho(±1.5)` aspect-corrected.
fn lecture_ortho(gl: &mut dyn Gl, w: i32, h: i32) {
    gl.viewport(0, 0, w, h);
    gl.matrix_mode(MatrixMode::Projection);
    gl.load_identity();
    if w <= h {
        let a = h as f64 / w as f64;
        gl.ortho(-1.5, 1.5, -1.5 * a, 1.5 * a, -10.0, 10.0);
    } else {
        let a = w as f64 / h as f64;
        gl.ortho(-1.5 * a, 1.5 * a, -1.5, 1.5, -10.0, 10.0);
    }
    gl.matrix_mode(MatrixMode::Modelview);
    gl.load_identity();
}

fn perspective(gl: &mut dyn Gl, fovy: f64, aspect: f64, near: f64, far: f64) {
    // gluPerspective, in double as libGLU computes it.
    let ymax = near * (fovy * std::f64::consts::PI / 360.0).tan();
    gl.matrix_mode(MatrixMode::Projection);
    gl.load_identity();
    gl.frustum(-ymax * aspect, ymax * aspect, -ymax, ymax, near, far);
    gl.matrix_mode(MatrixMode::Modelview);
    gl.load_identity();
}

/// The lecture's `init()`: white clear... (black), directional light at (1,1,1,0),
/// specular (1,1,1,1), shininess 50, smooth, depth test.
fn lecture_light_setup(gl: &mut dyn Gl, shininess: f32) {
    gl.clear_color(0.0, 0.0, 0.0, 0.0);
    gl.shade_model(ShadeModel::Smooth);
    gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
    gl.material(Face::Front, MaterialParam::Shininess, &[shininess]);
    gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    gl.enable(Capability::DepthTest);
}

fn lecture_sphere_with(gl: &mut dyn Gl, shininess: f32) {
    lecture_light_setup(gl, shininess);
    lecture_ortho(gl, 500, 500);
    gl.clear(CLEAR);
    solid_sphere(gl, 1.0, 20, 16);
    gl.finish();
}

fn lecture_sphere(gl: &mut dyn Gl) {
    lecture_sphere_with(gl, 50.0);
}
fn shininess_0(gl: &mut dyn Gl) {
    lecture_sphere_with(gl, 0.0);
}
fn shininess_125(gl: &mut dyn Gl) {
    lecture_sphere_with(gl, 125.0);
}
fn shininess_128(gl: &mut dyn Gl) {
    lecture_sphere_with(gl, 128.0);
}

fn small_lit(gl: &mut dyn Gl, setup: fn(&mut dyn Gl)) {
    gl.clear_color(0.1, 0.1, 0.2, 1.0);
    gl.enable(Capability::DepthTest);
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    lecture_ortho(gl, 256, 256);
    setup(gl);
    gl.clear(CLEAR);
    solid_sphere(gl, 1.2, 24, 18);
}

fn point_light(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.light(0, LightParam::Position, &[2.0, 4.0, 6.0, 1.0]);
        gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
        gl.material(Face::Front, MaterialParam::Shininess, &[30.0]);
    });
}

fn spot_light(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.light(0, LightParam::Position, &[0.0, 0.0, 3.0, 1.0]);
        gl.light(0, LightParam::SpotDirection, &[0.1, 0.2, -1.0]);
        gl.light(0, LightParam::SpotCutoff, &[25.0]);
        gl.light(0, LightParam::SpotExponent, &[8.0]);
        gl.material(Face::Front, MaterialParam::Specular, &[0.5, 0.5, 0.5, 1.0]);
        gl.material(Face::Front, MaterialParam::Shininess, &[20.0]);
    });
}

fn attenuated_light(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.light(0, LightParam::Position, &[1.0, 1.0, 2.0, 1.0]);
        gl.light(0, LightParam::ConstantAttenuation, &[0.5]);
        gl.light(0, LightParam::LinearAttenuation, &[0.3]);
        gl.light(0, LightParam::QuadraticAttenuation, &[0.2]);
        gl.light(0, LightParam::Diffuse, &[1.5, 1.2, 1.0, 1.0]);
    });
}

fn local_viewer(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.light_model(LightModelParam::LocalViewer, &[1.0]);
        gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
        gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
        gl.material(Face::Front, MaterialParam::Shininess, &[40.0]);
        gl.translate(0.0, 0.0, -3.0);
    });
}

fn emission(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.material(Face::Front, MaterialParam::Emission, &[0.3, 0.1, 0.0, 1.0]);
        gl.material(Face::Front, MaterialParam::Diffuse, &[0.2, 0.4, 0.8, 1.0]);
    });
}

fn two_lights_separate_specular(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.enable(Capability::Light(1));
        gl.light(1, LightParam::Position, &[-1.0, 0.5, 1.0, 0.0]);
        gl.light(1, LightParam::Diffuse, &[0.8, 0.2, 0.2, 1.0]);
        gl.light(1, LightParam::Specular, &[1.0, 1.0, 0.0, 1.0]);
        gl.light_model(LightModelParam::ColorControl, &[GL_SEPARATE_SPECULAR_COLOR as f32]);
        gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
        gl.material(Face::Front, MaterialParam::Shininess, &[60.0]);
    });
}

fn lecture_colors_pale_red_yellow(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.light(0, LightParam::Ambient, &[0.1, 0.0, 0.0, 1.0]);
        gl.light(0, LightParam::Diffuse, &[1.0, 1.0, 0.0, 1.0]);
        gl.light(0, LightParam::Specular, &[1.0, 1.0, 0.0, 1.0]);
        gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
        gl.material(Face::Front, MaterialParam::Shininess, &[50.0]);
    });
}

fn pure_ambient(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.light_model(LightModelParam::Ambient, &[0.9, 0.9, 0.9, 1.0]);
        gl.light(0, LightParam::Diffuse, &[0.0, 0.0, 0.0, 1.0]);
        gl.light(0, LightParam::Specular, &[0.0, 0.0, 0.0, 1.0]);
    });
}

fn normalize_nonuniform(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.enable(Capability::Normalize);
        gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
        gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
        gl.material(Face::Front, MaterialParam::Shininess, &[50.0]);
        gl.rotate(30.0, 0.0, 0.0, 1.0);
        gl.scale(1.0, 0.6, 0.8);
    });
}

fn rescale_uniform(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.enable(Capability::RescaleNormal);
        gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
        gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
        gl.material(Face::Front, MaterialParam::Shininess, &[50.0]);
        gl.scale(0.7, 0.7, 0.7);
    });
}

fn unnormalized_scale(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
        gl.scale(0.8, 0.8, 0.8);
    });
}

fn rotated_object_space(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
        gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
        gl.material(Face::Front, MaterialParam::Shininess, &[50.0]);
        gl.rotate(40.0, 1.0, 1.0, 0.0);
        gl.translate(0.1, 0.0, 0.0);
    });
}

fn color_material(gl: &mut dyn Gl) {
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    gl.enable(Capability::ColorMaterial);
    gl.color_material(Face::Front, ColorMaterialParam::AmbientAndDiffuse);
    ortho_2d(gl, 128.0, 128.0);
    gl.viewport(0, 0, 128, 128);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::Triangles);
    gl.normal3(0.0, 0.0, 1.0);
    gl.color3(1.0, 0.2, 0.2);
    gl.vertex2(5.0, 5.0);
    gl.color3(0.2, 1.0, 0.2);
    gl.vertex2(120.0, 10.0);
    gl.normal3(0.6, 0.0, 0.8);
    gl.color3(0.2, 0.2, 1.0);
    gl.vertex2(60.0, 120.0);
    gl.end();
}

fn two_sided(gl: &mut dyn Gl) {
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    gl.light_model(LightModelParam::TwoSide, &[1.0]);
    gl.material(Face::Front, MaterialParam::Diffuse, &[0.9, 0.3, 0.1, 1.0]);
    gl.material(Face::Back, MaterialParam::Diffuse, &[0.1, 0.3, 0.9, 1.0]);
    lecture_ortho(gl, 160, 160);
    gl.clear(CLEAR);
    // The left quad faces the viewer, the right one faces away.
    gl.begin(PrimitiveMode::Quads);
    gl.normal3(0.0, 0.3, 1.0);
    gl.vertex2(-1.4, -1.0);
    gl.vertex2(-0.1, -1.2);
    gl.vertex2(-0.1, 1.1);
    gl.vertex2(-1.3, 1.0);
    // This quad is wound clockwise (a back face) and its normal points away, so
    // two-sided lighting flips the normal towards the light.
    gl.normal3(0.2, 0.0, -1.0);
    gl.vertex2(0.1, -1.2);
    gl.vertex2(0.1, 1.1);
    gl.vertex2(1.4, 1.0);
    gl.vertex2(1.3, -1.0);
    gl.end();
}

fn colored_triangles(gl: &mut dyn Gl, mode: PrimitiveMode, pts: &[(f32, f32)]) {
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.clear(CLEAR);
    colored_vertices(gl, mode, pts);
}

fn colored_vertices(gl: &mut dyn Gl, mode: PrimitiveMode, pts: &[(f32, f32)]) {
    gl.begin(mode);
    for (i, &(x, y)) in pts.iter().enumerate() {
        let k = i as f32;
        gl.color3((k * 0.37).fract(), (k * 0.61 + 0.2).fract(), (k * 0.13 + 0.5).fract());
        gl.vertex2(x, y);
    }
    gl.end();
}

fn grid_points(n: usize, w: f32, h: f32, jitter: f32) -> Vec<(f32, f32)> {
    (0..n)
        .map(|i| {
            let t = i as f32;
            let x = 8.0 + (t * 37.7) % (w - 16.0) + (t * 1.3).sin() * jitter;
            let y = 8.0 + (t * 23.3) % (h - 16.0) + (t * 0.7).cos() * jitter;
            (x, y)
        })
        .collect()
}

fn zigzag(n: usize, w: f32, h: f32) -> Vec<(f32, f32)> {
    (0..n).map(|i| (10.0 + i as f32 * (w - 20.0) / n as f32 + 0.3, if i % 2 == 0 { 20.3 } else { h - 20.7 })).collect()
}

fn mode_scene(gl: &mut dyn Gl, mode: PrimitiveMode, pts: Vec<(f32, f32)>, flat: bool) {
    ortho_2d(gl, 200.0, 200.0);
    gl.viewport(0, 0, 200, 200);
    gl.shade_model(if flat { ShadeModel::Flat } else { ShadeModel::Smooth });
    colored_triangles(gl, mode, &pts);
}

fn fan_points() -> Vec<(f32, f32)> {
    let mut v = vec![(100.3, 100.6)];
    for i in 0..9 {
        let a = i as f32 * 0.7;
        v.push((100.3 + 85.0 * a.cos(), 100.6 + 85.0 * a.sin()));
    }
    v
}

fn polygon_points() -> Vec<(f32, f32)> {
    (0..7)
        .map(|i| {
            let a = i as f32 * std::f32::consts::TAU / 7.0 + 0.2;
            (100.1 + 90.0 * a.cos(), 99.7 + 80.0 * a.sin())
        })
        .collect()
}

fn quad_points() -> Vec<(f32, f32)> {
    vec![
        (10.5, 10.25),
        (90.0, 15.0),
        (95.5, 90.0),
        (12.0, 85.0),
        (110.0, 110.0),
        (190.0, 105.0),
        (185.0, 190.0),
        (105.0, 185.5),
    ]
}

fn quad_strip_points() -> Vec<(f32, f32)> {
    (0..10)
        .map(|i| {
            (
                10.0 + (i / 2) as f32 * 45.0 + (i % 2) as f32 * 3.0,
                if i % 2 == 0 { 20.0 } else { 180.0 - i as f32 * 4.0 },
            )
        })
        .collect()
}

fn points(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    for (k, size) in [1.0f32, 2.0, 3.0, 4.5].iter().enumerate() {
        gl.point_size(*size);
        gl.begin(PrimitiveMode::Points);
        for i in 0..8 {
            gl.color3(1.0, i as f32 / 8.0, k as f32 / 4.0);
            gl.vertex2(5.0 + i as f32 * 11.3 + k as f32 * 0.25, 10.0 + k as f32 * 22.0 + i as f32 * 0.37);
        }
        gl.end();
    }
}

fn lines(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::Lines);
    for i in 0..12 {
        let a = i as f32 * 0.52;
        gl.color3(1.0, 1.0, 1.0);
        gl.vertex2(50.0, 50.0);
        gl.color3(i as f32 / 12.0, 0.5, 1.0);
        gl.vertex2(50.0 + 45.0 * a.cos(), 50.0 + 45.0 * a.sin());
    }
    gl.end();
}

fn fill_rule_grid(gl: &mut dyn Gl) {
    // Small and thin triangles sharing edges on a jittered grid: every interior
    // edge is shared by two triangles of different colours.
    ortho_2d(gl, 64.0, 64.0);
    gl.viewport(0, 0, 64, 64);
    gl.shade_model(ShadeModel::Flat);
    gl.clear(CLEAR);
    let p = |i: usize, j: usize| -> (f32, f32) {
        let jx = ((i * 7 + j * 13) % 5) as f32 * 0.19 - 0.4;
        let jy = ((i * 11 + j * 3) % 7) as f32 * 0.13 - 0.4;
        (2.0 + i as f32 * 4.5 + jx, 2.0 + j as f32 * 3.25 + jy)
    };
    gl.begin(PrimitiveMode::Triangles);
    let mut k = 0;
    for j in 0..18 {
        for i in 0..13 {
            for tri in [[p(i, j), p(i + 1, j), p(i + 1, j + 1)], [p(i, j), p(i + 1, j + 1), p(i, j + 1)]] {
                k += 1;
                gl.color3((k % 7) as f32 / 6.0, (k % 5) as f32 / 4.0, (k % 3) as f32 / 2.0);
                for (x, y) in tri {
                    gl.vertex2(x, y);
                }
            }
        }
    }
    // Slivers: long thin triangles.
    for i in 0..10 {
        gl.color3(1.0, 1.0, (i % 2) as f32);
        let x = 1.3 + i as f32 * 6.1;
        gl.vertex2(x, 60.0);
        gl.vertex2(x + 0.7, 60.2);
        gl.vertex2(x + 5.9, 1.1);
    }
    gl.end();
}

fn near_clip(gl: &mut dyn Gl) {
    perspective(gl, 60.0, 1.0, 1.0, 20.0);
    gl.viewport(0, 0, 160, 160);
    gl.enable(Capability::DepthTest);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::Triangles);
    gl.color3(1.0, 0.0, 0.0);
    gl.vertex3(-1.0, -0.5, 0.5);
    gl.color3(0.0, 1.0, 0.0);
    gl.vertex3(1.0, -0.6, -6.0);
    gl.color3(0.0, 0.0, 1.0);
    gl.vertex3(-0.2, 1.0, -5.0);
    gl.color3(1.0, 1.0, 0.0);
    gl.vertex3(0.5, 0.5, -0.2);
    gl.color3(0.0, 1.0, 1.0);
    gl.vertex3(-1.5, 0.3, -4.0);
    gl.color3(1.0, 0.0, 1.0);
    gl.vertex3(0.6, -1.2, -3.0);
    gl.end();
}

fn side_clip(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    colored_triangles(
        gl,
        PrimitiveMode::Triangles,
        &[(-40.0, 10.0), (60.0, 30.0), (20.0, 140.0), (70.0, -30.0), (150.0, 50.0), (90.0, 90.0)],
    );
}

fn perspective_sphere(gl: &mut dyn Gl) {
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.enable(Capability::DepthTest);
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    gl.light(0, LightParam::Position, &[1.0, 2.0, 3.0, 0.0]);
    gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
    gl.material(Face::Front, MaterialParam::Shininess, &[25.0]);
    gl.viewport(0, 0, 200, 200);
    perspective(gl, 45.0, 1.0, 1.0, 10.0);
    gl.translate(0.0, 0.0, -4.0);
    gl.clear(CLEAR);
    solid_sphere(gl, 1.0, 32, 24);
}

fn depth_funcs(gl: &mut dyn Gl) {
    ortho_2d(gl, 120.0, 120.0);
    gl.viewport(0, 0, 120, 120);
    gl.enable(Capability::DepthTest);
    gl.clear(CLEAR);
    let funcs = [
        CompareFunc::Less,
        CompareFunc::Lequal,
        CompareFunc::Greater,
        CompareFunc::Gequal,
        CompareFunc::Equal,
        CompareFunc::Notequal,
        CompareFunc::Always,
        CompareFunc::Never,
    ];
    // A tilted base plane first, then for each function a quad crossing it.
    gl.depth_func(CompareFunc::Always);
    gl.begin(PrimitiveMode::Quads);
    gl.color3(0.3, 0.3, 0.3);
    gl.vertex3(0.0, 0.0, -0.5);
    gl.vertex3(120.0, 0.0, 0.5);
    gl.vertex3(120.0, 120.0, 0.5);
    gl.vertex3(0.0, 120.0, -0.5);
    gl.end();
    for (i, f) in funcs.iter().enumerate() {
        gl.depth_func(*f);
        let y = 3.0 + i as f32 * 14.5;
        gl.begin(PrimitiveMode::Quads);
        gl.color3(1.0, i as f32 / 8.0, 0.2);
        gl.vertex3(5.0, y, 0.6);
        gl.vertex3(115.0, y, -0.6);
        gl.vertex3(115.0, y + 12.0, -0.6);
        gl.vertex3(5.0, y + 12.0, 0.6);
        gl.end();
    }
    gl.depth_func(CompareFunc::Less);
}

fn culled(gl: &mut dyn Gl, face: Face, front: FrontFace) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.enable(Capability::CullFace);
    gl.cull_face(face);
    gl.front_face(front);
    gl.clear(CLEAR);
    // Counter-clockwise on the left, clockwise on the right.
    colored_triangles(
        gl,
        PrimitiveMode::Triangles,
        &[(5.0, 10.0), (45.0, 12.0), (25.0, 90.0), (55.0, 10.0), (75.0, 90.0), (95.0, 12.0)],
    );
}

fn polygon_mode_scene(gl: &mut dyn Gl, mode: PolygonMode) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.polygon_mode(Face::FrontAndBack, mode);
    gl.point_size(2.0);
    gl.clear(CLEAR);
    colored_triangles(gl, PrimitiveMode::Quads, &[(10.5, 10.5), (60.0, 15.0), (55.0, 60.0), (12.0, 50.0)]);
    colored_vertices(
        gl,
        PrimitiveMode::Polygon,
        &[(70.0, 70.0), (95.0, 75.0), (92.0, 95.0), (75.0, 97.0), (65.0, 85.0)],
    );
}

fn scissor_and_mask(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear_color(0.2, 0.4, 0.6, 1.0);
    gl.clear(CLEAR);
    gl.enable(Capability::ScissorTest);
    gl.scissor(10, 20, 60, 50);
    gl.clear_color(0.9, 0.1, 0.1, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT);
    gl.color_mask(true, false, true, true);
    colored_triangles_no_clear(gl, &[(0.0, 0.0), (100.0, 10.0), (40.0, 100.0)]);
    gl.color_mask(true, true, true, true);
}

fn colored_triangles_no_clear(gl: &mut dyn Gl, pts: &[(f32, f32)]) {
    gl.begin(PrimitiveMode::Triangles);
    for (i, &(x, y)) in pts.iter().enumerate() {
        gl.color3(i as f32 * 0.4, 1.0 - i as f32 * 0.3, 0.5);
        gl.vertex2(x, y);
    }
    gl.end();
}

fn vertex_array_strip(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    let pos: Vec<f32> =
        (0..12).flat_map(|i| [5.0 + i as f32 * 8.0, if i % 2 == 0 { 10.0 } else { 90.0 }, 0.0]).collect();
    let col: Vec<f32> = (0..12).flat_map(|i| [i as f32 / 12.0, 1.0 - i as f32 / 12.0, 0.5, 1.0]).collect();
    let arrays = FloatArrays { vertex: (3, &pos), normal: None, color: Some((4, &col)), texcoord: None };
    gl.draw_float_arrays(PrimitiveMode::TriangleStrip, &arrays, Elements::all(12));
}

fn immediate_strip(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::TriangleStrip);
    for i in 0..12 {
        gl.color4(i as f32 / 12.0, 1.0 - i as f32 / 12.0, 0.5, 1.0);
        gl.vertex3(5.0 + i as f32 * 8.0, if i % 2 == 0 { 10.0 } else { 90.0 }, 0.0);
    }
    gl.end();
}

fn lecture_cylinder(gl: &mut dyn Gl) {
    // The lecture's GL_QUAD_STRIP cylinder with normals (cos t, 0, sin t).
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    gl.enable(Capability::DepthTest);
    gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
    lecture_ortho(gl, 200, 200);
    gl.rotate(20.0, 1.0, 0.0, 0.0);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::QuadStrip);
    for i in 0..=24 {
        let t = i as f32 * std::f32::consts::TAU / 24.0;
        gl.normal3(t.cos(), 0.0, t.sin());
        gl.vertex3(t.cos(), 1.0, t.sin());
        gl.vertex3(t.cos(), -1.0, t.sin());
    }
    gl.end();
}

fn lecture_tetrahedron(gl: &mut dyn Gl) {
    // Four GL_TRIANGLES with one glNormal3f per face, flat shaded.
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    gl.enable(Capability::DepthTest);
    gl.shade_model(ShadeModel::Flat);
    gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
    lecture_ortho(gl, 200, 200);
    gl.scale(0.7, 0.7, 0.7);
    gl.rotate(25.0, 1.0, 1.0, 0.0);
    gl.clear(CLEAR);
    let v = [[-1.0f32, -1.0, -1.0], [1.0, -1.0, 1.0], [-1.0, 1.0, 1.0], [1.0, 1.0, -1.0]];
    let faces = [[1usize, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]];
    gl.begin(PrimitiveMode::Triangles);
    for f in faces {
        let (a, b, c) = (v[f[0]], v[f[1]], v[f[2]]);
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        gl.normal3(n[0] / l, n[1] / l, n[2] / l);
        for p in [a, b, c] {
            gl.vertex3(p[0], p[1], p[2]);
        }
    }
    gl.end();
}

// ----------------------------------------------------------- extreme input

fn nan_and_inf_vertices(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    let bad = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY];
    gl.begin(PrimitiveMode::Triangles);
    for (i, b) in bad.iter().enumerate() {
        let x = 10.0 + i as f32 * 30.0;
        gl.color3(1.0, 0.5, 0.0);
        gl.vertex2(x, 10.0);
        gl.vertex2(x + 20.0, 10.0);
        gl.vertex2(*b, 40.0);
        // A good triangle after each bad one must still draw.
        gl.color3(0.0, 1.0, 0.5);
        gl.vertex2(x, 50.0);
        gl.vertex2(x + 20.0, 50.0);
        gl.vertex2(x + 10.0, 80.0);
    }
    gl.end();
    gl.begin(PrimitiveMode::Lines);
    gl.vertex2(5.0, 95.0);
    gl.vertex2(f32::NAN, 5.0);
    gl.vertex2(5.0, 90.0);
    gl.vertex2(95.0, 90.0);
    gl.end();
    gl.begin(PrimitiveMode::Points);
    gl.vertex2(f32::INFINITY, 50.0);
    gl.vertex2(50.0, 92.0);
    gl.end();
}

fn huge_coordinates(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::Triangles);
    gl.color3(1.0, 0.0, 0.0);
    gl.vertex2(-1.0e30, -1.0e30);
    gl.color3(0.0, 1.0, 0.0);
    gl.vertex2(1.0e30, -1.0e29);
    gl.color3(0.0, 0.0, 1.0);
    gl.vertex2(50.0, 1.0e30);
    gl.color3(1.0, 1.0, 1.0);
    gl.vertex2(3.0e38, 3.0e38);
    gl.vertex2(3.0e38, 2.0e38);
    gl.vertex2(2.0e38, 3.0e38);
    gl.end();
}

fn w_zero_and_negative(gl: &mut dyn Gl) {
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::Triangles);
    gl.color3(1.0, 1.0, 0.0);
    gl.vertex4(-0.5, -0.5, 0.0, 1.0);
    gl.vertex4(0.5, -0.5, 0.0, 0.0);
    gl.vertex4(0.0, 0.5, 0.0, 1.0);
    gl.color3(0.0, 1.0, 1.0);
    gl.vertex4(-0.9, 0.6, 0.0, -1.0);
    gl.vertex4(0.9, 0.6, 0.0, 1.0);
    gl.vertex4(0.0, 0.9, 0.0, 1.0);
    gl.color3(1.0, 0.0, 1.0);
    gl.vertex4(0.2, -0.9, 0.0, -1.0);
    gl.vertex4(0.9, -0.9, 0.0, -1.0);
    gl.vertex4(0.5, -0.2, 0.0, -1.0);
    gl.end();
}

fn degenerate_triangles(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::Triangles);
    gl.color3(1.0, 1.0, 1.0);
    for (a, b, c) in [
        ((10.0, 10.0), (10.0, 10.0), (10.0, 10.0)),
        ((10.0, 20.0), (50.0, 20.0), (90.0, 20.0)),
        ((10.5, 30.5), (10.5 + 1e-20, 30.5), (10.5, 30.5 + 1e-20)),
        ((20.0, 40.0), (80.0, 40.0001), (50.0, 40.0)),
        ((5.0, 60.0), (95.0, 60.2), (50.0, 60.1)),
    ] {
        gl.vertex2(a.0, a.1);
        gl.vertex2(b.0, b.1);
        gl.vertex2(c.0, c.1);
    }
    gl.end();
    gl.begin(PrimitiveMode::Lines);
    gl.vertex2(30.0, 80.0);
    gl.vertex2(30.0, 80.0);
    gl.end();
}

fn zero_normal_normalized(gl: &mut dyn Gl) {
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    gl.enable(Capability::Normalize);
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::Triangles);
    gl.normal3(0.0, 0.0, 0.0);
    gl.vertex2(10.0, 10.0);
    gl.normal3(0.0, 0.0, 1.0);
    gl.vertex2(90.0, 10.0);
    gl.normal3(1e-30, 0.0, 1e-30);
    gl.vertex2(50.0, 60.0);
    gl.normal3(1e30, 1e30, 1e30);
    gl.vertex2(10.0, 70.0);
    gl.normal3(f32::NAN, 0.0, 1.0);
    gl.vertex2(90.0, 70.0);
    gl.normal3(0.0, 0.0, 1.0);
    gl.vertex2(50.0, 95.0);
    gl.end();
}

fn offset_viewport_and_scissor(gl: &mut dyn Gl) {
    gl.viewport(-60, 30, 200, 150);
    gl.enable(Capability::ScissorTest);
    gl.scissor(-10, 20, 70, 500);
    gl.clear_color(0.3, 0.0, 0.0, 1.0);
    gl.clear(CLEAR);
    colored_vertices(gl, PrimitiveMode::Triangles, &[(-1.0, -1.0), (1.0, -0.8), (0.1, 1.0)]);
}

fn reversed_depth_range(gl: &mut dyn Gl) {
    gl.viewport(0, 0, 100, 100);
    gl.depth_range(1.0, 0.0);
    gl.enable(Capability::DepthTest);
    gl.clear_depth(0.0);
    gl.depth_func(CompareFunc::Greater);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::Triangles);
    gl.color3(1.0, 0.0, 0.0);
    gl.vertex3(-0.9, -0.9, 0.5);
    gl.vertex3(0.9, -0.9, 0.5);
    gl.vertex3(0.0, 0.9, -0.5);
    gl.color3(0.0, 0.0, 1.0);
    gl.vertex3(-0.9, 0.9, 0.0);
    gl.vertex3(0.9, 0.9, 0.0);
    gl.vertex3(0.0, -0.9, 0.0);
    gl.end();
}

fn extreme_exponents(gl: &mut dyn Gl) {
    small_lit(gl, |gl| {
        gl.light(0, LightParam::Position, &[0.0, 0.0, 4.0, 1.0]);
        gl.light(0, LightParam::SpotDirection, &[0.0, 0.0, -1.0]);
        gl.light(0, LightParam::SpotCutoff, &[89.9]);
        gl.light(0, LightParam::SpotExponent, &[128.0]);
        gl.light(0, LightParam::QuadraticAttenuation, &[1e-30]);
        gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
        gl.material(Face::Front, MaterialParam::Shininess, &[128.0]);
    });
}

fn polygon_mode_line_flat(gl: &mut dyn Gl) {
    gl.shade_model(ShadeModel::Flat);
    polygon_mode_scene(gl, PolygonMode::Line);
}

fn edge_flags(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::Polygon);
    for (i, (x, y)) in
        [(10.0f32, 10.0f32), (90.0, 12.0), (85.0, 60.0), (50.0, 92.0), (12.0, 70.0)].into_iter().enumerate()
    {
        gl.edge_flag(i % 2 == 0);
        gl.color3(1.0, i as f32 / 5.0, 0.3);
        gl.vertex2(x, y);
    }
    gl.end();
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Point);
    gl.point_size(3.0);
    gl.begin(PrimitiveMode::Triangles);
    for (i, (x, y)) in [(20.0f32, 30.0f32), (40.0, 35.0), (30.0, 50.0)].into_iter().enumerate() {
        gl.edge_flag(i != 1);
        gl.vertex2(x, y);
    }
    gl.end();
}

fn material_in_begin_end(gl: &mut dyn Gl) {
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::TriangleStrip);
    for i in 0..10 {
        gl.material(Face::Front, MaterialParam::Diffuse, &[i as f32 / 10.0, 1.0 - i as f32 / 10.0, 0.4, 1.0]);
        gl.normal3(0.0, (i as f32 * 0.3).sin() * 0.5, 1.0);
        gl.vertex2(5.0 + i as f32 * 10.0, if i % 2 == 0 { 10.0 } else { 90.0 });
    }
    gl.end();
}

// ------------------------------------------------------------ display lists

/// Smooth quads compiled into a list: Mesa replays a list as one indexed
/// draw, which llvmpipe splits (v0,v1,v3),(v1,v2,v3), not as immediate quads.
fn list_quads(gl: &mut dyn Gl) {
    let id = gl.gen_lists(1);
    gl.new_list(id, ListMode::Compile);
    mode_scene(gl, PrimitiveMode::Quads, quad_points(), false);
    gl.end_list();
    gl.clear(CLEAR); // compiled, not run: the list does the drawing
    gl.call_list(id);
}

/// A lit sphere (freeglut's arrays, dereferenced at compile time) called
/// twice, with the material and matrix set outside the list between calls.
fn list_sphere_twice(gl: &mut dyn Gl) {
    lecture_light_setup(gl, 50.0);
    lecture_ortho(gl, 256, 256);
    gl.clear(CLEAR);
    let id = gl.gen_lists(2) + 1;
    gl.new_list(id, ListMode::Compile);
    solid_sphere(gl, 0.7, 18, 12);
    gl.end_list();
    gl.push_matrix();
    gl.translate(-0.7, 0.0, 0.0);
    gl.call_list(id);
    gl.pop_matrix();
    gl.material(Face::Front, MaterialParam::Diffuse, &[0.9, 0.3, 0.2, 1.0]);
    gl.translate(0.7, 0.2, 0.0);
    gl.call_list(id);
}

/// COMPILE_AND_EXECUTE, a nested call, state commands and a colour inside the
/// list, a deleted list and an unknown name (both do nothing).
fn list_nested(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    let strip = 7;
    gl.new_list(strip, ListMode::Compile);
    gl.shade_model(ShadeModel::Flat);
    gl.begin(PrimitiveMode::QuadStrip);
    for i in 0..8 {
        gl.color3(i as f32 / 8.0, 0.5, 1.0 - i as f32 / 8.0);
        gl.vertex2(5.0 + (i / 2) as f32 * 12.0, if i % 2 == 0 { 5.0 } else { 40.0 + i as f32 });
    }
    gl.end();
    gl.end_list();
    let outer = 9;
    gl.new_list(outer, ListMode::CompileAndExecute);
    gl.translate(2.5, 1.25, 0.0);
    gl.shade_model(ShadeModel::Smooth);
    gl.begin(PrimitiveMode::Triangles);
    gl.color3(1.0, 0.2, 0.1);
    gl.vertex2(60.0, 10.0);
    gl.color3(0.1, 1.0, 0.2);
    gl.vertex2(95.0, 30.0);
    gl.vertex2(70.0, 60.0);
    gl.end();
    gl.call_list(strip);
    gl.end_list();
    gl.load_identity();
    gl.translate(0.0, 50.0, 0.0);
    gl.call_list(outer);
    gl.delete_lists(strip, 1);
    gl.call_list(strip);
    gl.call_list(12345);
}

/// A glxgears-style gear (flat QUAD_STRIPs and QUADS with face normals) in a
/// list, drawn lit from two angles.
fn list_gear(gl: &mut dyn Gl) {
    gl.light(0, LightParam::Position, &[5.0, 5.0, 10.0, 0.0]);
    gl.enable(Capability::CullFace);
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    gl.enable(Capability::DepthTest);
    gl.matrix_mode(MatrixMode::Projection);
    gl.load_identity();
    gl.frustum(-1.0, 1.0, -1.0, 1.0, 5.0, 60.0);
    gl.matrix_mode(MatrixMode::Modelview);
    gl.load_identity();
    gl.translate(0.0, 0.0, -40.0);
    gl.viewport(0, 0, 200, 200);
    gl.clear(CLEAR);
    let id = gl.gen_lists(1);
    gl.new_list(id, ListMode::Compile);
    gl.material(Face::FrontAndBack, MaterialParam::AmbientAndDiffuse, &[0.8, 0.1, 0.0, 1.0]);
    gear(gl, 1.0, 4.0, 1.0, 20, 0.7);
    gl.end_list();
    for (angle, x) in [(20.0, -3.0), (-35.0, 3.5)] {
        gl.push_matrix();
        gl.translate(x, 0.0, 0.0);
        gl.rotate(angle, 1.0, 0.6, 0.0);
        gl.call_list(id);
        gl.pop_matrix();
    }
}

fn gear(gl: &mut dyn Gl, inner: f32, outer: f32, width: f32, teeth: usize, depth: f32) {
    let (r0, r1, r2) = (inner, outer - depth / 2.0, outer + depth / 2.0);
    let da = std::f32::consts::TAU / teeth as f32 / 4.0;
    let z = width * 0.5;
    gl.shade_model(ShadeModel::Flat);
    gl.normal3(0.0, 0.0, 1.0);
    gl.begin(PrimitiveMode::QuadStrip);
    for i in 0..=teeth {
        let a = i as f32 * std::f32::consts::TAU / teeth as f32;
        gl.vertex3(r0 * a.cos(), r0 * a.sin(), z);
        gl.vertex3(r1 * a.cos(), r1 * a.sin(), z);
    }
    gl.end();
    gl.begin(PrimitiveMode::Quads);
    for i in 0..teeth {
        let a = i as f32 * std::f32::consts::TAU / teeth as f32;
        gl.vertex3(r1 * a.cos(), r1 * a.sin(), z);
        gl.vertex3(r2 * (a + da).cos(), r2 * (a + da).sin(), z);
        gl.vertex3(r2 * (a + 2.0 * da).cos(), r2 * (a + 2.0 * da).sin(), z);
        gl.vertex3(r1 * (a + 3.0 * da).cos(), r1 * (a + 3.0 * da).sin(), z);
    }
    gl.end();
    gl.begin(PrimitiveMode::QuadStrip);
    for i in 0..teeth {
        let a = i as f32 * std::f32::consts::TAU / teeth as f32;
        for (b, r) in [(a, r1), (a + da, r2), (a + 2.0 * da, r2), (a + 3.0 * da, r1)] {
            gl.normal3(b.cos(), b.sin(), 0.0);
            gl.vertex3(r * b.cos(), r * b.sin(), z);
            gl.vertex3(r * b.cos(), r * b.sin(), -z);
        }
    }
    gl.vertex3(r1, 0.0, z);
    gl.vertex3(r1, 0.0, -z);
    gl.end();
    gl.shade_model(ShadeModel::Smooth);
    gl.begin(PrimitiveMode::QuadStrip);
    for i in 0..=teeth {
        let a = i as f32 * std::f32::consts::TAU / teeth as f32;
        gl.normal3(-a.cos(), -a.sin(), 0.0);
        gl.vertex3(r0 * a.cos(), r0 * a.sin(), -z);
        gl.vertex3(r0 * a.cos(), r0 * a.sin(), z);
    }
    gl.end();
}

// ---------------------------------------------------- fragment operations

/// One smooth triangle: positions with their RGBA colours.
fn rgba_triangle(gl: &mut dyn Gl, corners: [((f32, f32), [f32; 4]); 3]) {
    gl.begin(PrimitiveMode::Triangles);
    for ((x, y), c) in corners {
        gl.color4(c[0], c[1], c[2], c[3]);
        gl.vertex2(x, y);
    }
    gl.end();
}

fn quad(gl: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32) {
    gl.begin(PrimitiveMode::Quads);
    gl.vertex2(x0, y0);
    gl.vertex2(x1, y0);
    gl.vertex2(x1, y1);
    gl.vertex2(x0, y1);
    gl.end();
}

/// A smooth background with alpha, for blending to read from.
fn blend_background(gl: &mut dyn Gl, w: f32, h: f32) {
    gl.begin(PrimitiveMode::Quads);
    gl.color4(0.9, 0.1, 0.2, 0.3);
    gl.vertex2(0.0, 0.0);
    gl.color4(0.2, 0.8, 0.1, 0.9);
    gl.vertex2(w, 0.0);
    gl.color4(0.1, 0.3, 0.9, 0.6);
    gl.vertex2(w, h);
    gl.color4(0.7, 0.7, 0.2, 0.0);
    gl.vertex2(0.0, h);
    gl.end();
}

const BLEND_FACTORS: [BlendFactor; 11] = [
    BlendFactor::Zero,
    BlendFactor::One,
    BlendFactor::SrcColor,
    BlendFactor::OneMinusSrcColor,
    BlendFactor::SrcAlpha,
    BlendFactor::OneMinusSrcAlpha,
    BlendFactor::DstAlpha,
    BlendFactor::OneMinusDstAlpha,
    BlendFactor::DstColor,
    BlendFactor::OneMinusDstColor,
    BlendFactor::SrcAlphaSaturate,
];

/// Every pair of blend factors, one cell each, a smooth translucent source over
/// a smooth background.
fn blend_factor_pairs(gl: &mut dyn Gl) {
    ortho_2d(gl, 220.0, 220.0);
    gl.viewport(0, 0, 220, 220);
    gl.clear(CLEAR);
    blend_background(gl, 220.0, 220.0);
    gl.enable(Capability::Blend);
    for (i, &sf) in BLEND_FACTORS.iter().enumerate() {
        for (j, &df) in BLEND_FACTORS.iter().enumerate() {
            gl.blend_func(sf, df);
            let (x, y) = (i as f32 * 20.0, j as f32 * 20.0);
            rgba_triangle(
                gl,
                [
                    ((x + 1.0, y + 1.0), [0.8, 0.4, 0.1, 0.25]),
                    ((x + 19.0, y + 2.0), [0.1, 0.9, 0.5, 0.75]),
                    ((x + 10.0, y + 19.0), [0.5, 0.2, 1.0, 0.5]),
                ],
            );
        }
    }
}

/// GL 1.4 blending: each equation (rows) with separate colour and alpha
/// factors, including the constant colour (columns), then alpha read back as
/// colour by a second pass so the alpha results show.
fn blend_equations_separate(gl: &mut dyn Gl) {
    ortho_2d(gl, 200.0, 200.0);
    gl.viewport(0, 0, 200, 200);
    gl.clear(CLEAR);
    blend_background(gl, 200.0, 200.0);
    gl.enable(Capability::Blend);
    gl.blend_color([0.3, 0.6, 0.9, 0.45]);
    let equations = [
        BlendEquation::Add,
        BlendEquation::Subtract,
        BlendEquation::ReverseSubtract,
        BlendEquation::Min,
        BlendEquation::Max,
    ];
    let factor_sets = [
        [BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, BlendFactor::One, BlendFactor::Zero],
        [
            BlendFactor::ConstantColor,
            BlendFactor::OneMinusConstantColor,
            BlendFactor::ConstantAlpha,
            BlendFactor::DstAlpha,
        ],
        [
            BlendFactor::OneMinusConstantAlpha,
            BlendFactor::SrcColor,
            BlendFactor::DstColor,
            BlendFactor::OneMinusSrcAlpha,
        ],
        [
            BlendFactor::SrcColor,
            BlendFactor::DstColor,
            BlendFactor::SrcAlphaSaturate,
            BlendFactor::OneMinusConstantColor,
        ],
        [BlendFactor::One, BlendFactor::One, BlendFactor::Zero, BlendFactor::ConstantColor],
    ];
    for (i, &eq) in equations.iter().enumerate() {
        for (j, f) in factor_sets.iter().enumerate() {
            gl.blend_func_separate(*f);
            // Alpha's equation differs from the colour's in every other cell.
            let alpha_eq = if (i + j) % 2 == 0 { eq } else { equations[(i + 2) % 5] };
            gl.blend_equation_separate(eq, alpha_eq);
            let (x, y) = (j as f32 * 40.0, i as f32 * 40.0);
            rgba_triangle(
                gl,
                [
                    ((x + 1.0, y + 1.0), [0.8, 0.4, 0.1, 0.25]),
                    ((x + 39.0, y + 3.0), [0.1, 0.9, 0.5, 0.75]),
                    ((x + 20.0, y + 39.0), [0.5, 0.2, 1.0, 0.5]),
                ],
            );
        }
    }
    // Copy destination alpha into the colour of the right half's bottom row of cells.
    gl.blend_equation_separate(BlendEquation::Add, BlendEquation::Add);
    gl.blend_func_separate([BlendFactor::DstAlpha, BlendFactor::Zero, BlendFactor::One, BlendFactor::Zero]);
    gl.color4(1.0, 1.0, 1.0, 1.0);
    quad(gl, 100.0, 0.0, 200.0, 40.0);
}

/// Screen-door transparency with `glPolygonStipple`: a halftone pattern on a
/// lit sphere in front of a quad, a second pattern on lines and points
/// (which the stipple must leave alone), and a polygon in line mode.
fn polygon_stipple_screen_door(gl: &mut dyn Gl) {
    lecture_light_setup(gl, 30.0);
    lecture_ortho(gl, 200, 200);
    gl.clear(CLEAR);
    gl.disable(Capability::Lighting);
    gl.color3(0.2, 0.4, 0.9);
    quad(gl, -1.8, -1.8, 1.8, 1.8);
    let mut halftone = [0u8; 128];
    for (k, b) in halftone.iter_mut().enumerate() {
        let row = k / 4;
        *b = if row % 2 == 0 { 0xAA } else { 0x55 } ^ if row % 8 < 4 { 0x00 } else { 0x0F };
    }
    gl.polygon_stipple(&halftone);
    gl.enable(Capability::Stored(GL_POLYGON_STIPPLE));
    gl.enable(Capability::Lighting);
    gl.translate(0.0, 0.0, 0.5);
    solid_sphere(gl, 1.2, 20, 16);
    gl.disable(Capability::Lighting);
    gl.color3(1.0, 0.9, 0.1);
    gl.line_width(3.0);
    gl.begin(PrimitiveMode::Lines);
    // Inside the window: llvmpipe clips wide lines at its edges when the
    // draw pipeline runs (it does while polygon stipple is on).
    gl.vertex3(-1.3, -1.3, 1.0);
    gl.vertex3(1.3, -1.0, 1.0);
    gl.end();
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line);
    gl.begin(PrimitiveMode::Triangles);
    gl.vertex3(-1.3, 0.9, 1.0);
    gl.vertex3(-0.5, 0.9, 1.0);
    gl.vertex3(-0.9, 1.3, 1.0);
    gl.end();
}

/// `glLineStipple`: separate lines (each restarting the pattern), a strip
/// and a loop (one pattern along them), factors 1 to 3, smooth colour, and an
/// outlined polygon (each triangle restarting it).
fn line_stipple_patterns(gl: &mut dyn Gl) {
    ortho_2d(gl, 200.0, 200.0);
    gl.viewport(0, 0, 200, 200);
    gl.clear(CLEAR);
    gl.enable(Capability::Stored(GL_LINE_STIPPLE));
    for (k, (factor, pattern)) in [(1, 0x00ff), (2, 0x0f0f), (3, 0xa5a5), (1, 0x1c47)].into_iter().enumerate() {
        gl.line_stipple(factor, pattern);
        let y = 10.0 + k as f32 * 12.0;
        gl.begin(PrimitiveMode::Lines);
        gl.color3(1.0, 0.2, 0.1);
        gl.vertex2(10.3, y);
        gl.color3(0.1, 0.9, 0.3);
        gl.vertex2(95.6, y + 7.2);
        gl.vertex2(110.2, y);
        gl.color3(0.2, 0.3, 1.0);
        gl.vertex2(190.4, y + 2.5);
        gl.end();
    }
    gl.line_stipple(2, 0x3f07);
    gl.begin(PrimitiveMode::LineStrip);
    for k in 0..7 {
        gl.color3(k as f32 / 6.0, 1.0 - k as f32 / 6.0, 0.5);
        gl.vertex2(12.0 + k as f32 * 28.0, 70.0 + if k % 2 == 0 { 0.0 } else { 35.5 });
    }
    gl.end();
    gl.line_width(2.0);
    gl.begin(PrimitiveMode::LineLoop);
    for k in 0..9 {
        let a = k as f32 * std::f32::consts::TAU / 9.0;
        gl.vertex2(60.0 + 40.0 * a.cos(), 150.0 + 35.0 * a.sin());
    }
    gl.end();
    gl.line_width(1.0);
    gl.line_stipple(1, 0x0f0f);
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line);
    gl.color3(1.0, 1.0, 0.3);
    gl.begin(PrimitiveMode::Polygon);
    for k in 0..6 {
        let a = k as f32 * std::f32::consts::TAU / 6.0;
        gl.vertex2(150.0 + 38.0 * a.cos(), 150.0 + 38.0 * a.sin());
    }
    gl.end();
}

/// The common transparency set-up over a lit sphere, drawn back to front.
fn blend_transparent_over_lit(gl: &mut dyn Gl) {
    lecture_light_setup(gl, 50.0);
    lecture_ortho(gl, 200, 200);
    gl.clear(CLEAR);
    solid_sphere(gl, 1.0, 24, 18);
    gl.disable(Capability::Lighting);
    gl.enable(Capability::Blend);
    gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
    gl.depth_mask(false);
    gl.begin(PrimitiveMode::Triangles);
    for k in 0..6 {
        let a = k as f32 * 1.047;
        gl.color4(a.cos().abs(), 0.5, a.sin().abs(), 0.15 + 0.13 * k as f32);
        gl.vertex3(1.4 * a.cos(), 1.4 * a.sin(), 1.5);
        gl.vertex3(1.4 * (a + 2.0).cos(), 1.4 * (a + 2.0).sin(), 1.5);
        gl.color4(0.0, 0.0, 0.0, 1.0);
        gl.vertex3(0.0, 0.0, 1.5);
    }
    gl.end();
}

/// Each comparison of the alpha test, against a ramp of alpha, at two references.
fn alpha_test_funcs(gl: &mut dyn Gl) {
    ortho_2d(gl, 256.0, 128.0);
    gl.viewport(0, 0, 256, 128);
    gl.clear(CLEAR);
    gl.enable(Capability::AlphaTest);
    let funcs = [
        CompareFunc::Never,
        CompareFunc::Less,
        CompareFunc::Equal,
        CompareFunc::Lequal,
        CompareFunc::Greater,
        CompareFunc::Notequal,
        CompareFunc::Gequal,
        CompareFunc::Always,
    ];
    for (i, &f) in funcs.iter().enumerate() {
        for (j, r) in [0.5f32, 0.2].iter().enumerate() {
            gl.alpha_func(f, *r);
            let (y0, y1) = (i as f32 * 16.0, i as f32 * 16.0 + 15.0);
            let x0 = j as f32 * 128.0;
            gl.begin(PrimitiveMode::Quads);
            gl.color4(1.0, 0.2, 0.2, 0.0);
            gl.vertex2(x0, y0);
            gl.color4(0.2, 1.0, 0.2, 1.0);
            gl.vertex2(x0 + 128.0, y0);
            gl.vertex2(x0 + 128.0, y1);
            gl.color4(1.0, 0.2, 0.2, 0.0);
            gl.vertex2(x0, y1);
            gl.end();
        }
    }
}

/// Stencil: shapes written with REPLACE, INCR, DECR and INVERT (one through a
/// write mask, one only where the depth test fails), a masked clear, then
/// colour drawn where the stencil compares EQUAL, LESS, NOTEQUAL and GEQUAL.
fn stencil_ops(gl: &mut dyn Gl) {
    ortho_2d(gl, 160.0, 160.0);
    gl.viewport(0, 0, 160, 160);
    gl.clear_stencil(0);
    gl.clear(CLEAR | GL_STENCIL_BUFFER_BIT);
    gl.enable(Capability::StencilTest);
    gl.color_mask(false, false, false, false);
    gl.stencil_func(CompareFunc::Always, 1, 0xff);
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Replace);
    quad(gl, 10.0, 10.0, 110.0, 110.0);
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Incr);
    quad(gl, 50.0, 50.0, 150.0, 150.0);
    quad(gl, 70.0, 20.0, 100.0, 140.0);
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Decr);
    quad(gl, 0.0, 60.0, 160.0, 80.0);
    gl.stencil_mask(0x0f);
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Invert);
    quad(gl, 120.0, 0.0, 140.0, 160.0);
    gl.stencil_mask(0xff);
    // Depth-fail writes: a quad at depth 0.25, then one behind it (depth 0.95)
    // that fails the depth test where they overlap (stencil 7 there, 0 elsewhere).
    gl.enable(Capability::DepthTest);
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Keep);
    gl.begin(PrimitiveMode::Quads);
    for (x, y) in [(20.0, 120.0), (60.0, 120.0), (60.0, 150.0), (20.0, 150.0)] {
        gl.vertex3(x, y, 0.5);
    }
    gl.end();
    gl.stencil_func(CompareFunc::Always, 7, 0xff);
    gl.stencil_op(StencilAction::Keep, StencilAction::Replace, StencilAction::Zero);
    gl.begin(PrimitiveMode::Quads);
    for (x, y) in [(10.0, 115.0), (45.0, 115.0), (45.0, 158.0), (10.0, 158.0)] {
        gl.vertex3(x, y, -0.9);
    }
    gl.end();
    gl.disable(Capability::DepthTest);
    gl.color_mask(true, true, true, true);
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Keep);
    let reads = [
        (CompareFunc::Equal, 1, [1.0, 0.0, 0.0]),
        (CompareFunc::Equal, 2, [0.0, 1.0, 0.0]),
        (CompareFunc::Equal, 3, [0.0, 0.0, 1.0]),
        (CompareFunc::Less, 3, [1.0, 1.0, 0.0]),
        (CompareFunc::Equal, 7, [1.0, 1.0, 1.0]),
    ];
    for (f, r, c) in reads {
        gl.stencil_func(f, r, 0xff);
        gl.color3(c[0], c[1], c[2]);
        quad(gl, 0.0, 0.0, 160.0, 160.0);
    }
    gl.stencil_func(CompareFunc::Notequal, 0, 0x0f);
    gl.color4(0.5, 0.2, 0.8, 1.0);
    quad(gl, 0.0, 0.0, 30.0, 160.0);
}

/// GL 1.4's wrapping stencil operations: overlapping quads increment and
/// decrement past 255 and 0, then each stencil value shown as a colour band.
fn stencil_wrap(gl: &mut dyn Gl) {
    ortho_2d(gl, 128.0, 128.0);
    gl.viewport(0, 0, 128, 128);
    gl.clear_stencil(254);
    gl.clear(CLEAR);
    gl.enable(Capability::StencilTest);
    gl.stencil_func(CompareFunc::Always, 0, 0xff);
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::IncrWrap);
    for k in 0..4 {
        quad(gl, 8.0 * k as f32, 0.0, 64.0, 128.0); // 254 + up to 4, wrapping
    }
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::DecrWrap);
    for k in 0..4 {
        quad(gl, 64.0, 0.0, 128.0 - 8.0 * k as f32, 64.0);
    }
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Keep);
    for (k, v) in [0, 1, 2, 250, 251, 252, 253, 254, 255].iter().enumerate() {
        gl.stencil_func(CompareFunc::Equal, *v, 0xff);
        let t = k as f32 / 8.0;
        gl.color3(t, 1.0 - t, (k % 2) as f32);
        quad(gl, 0.0, 0.0, 128.0, 128.0);
    }
}

/// The lecture's planar shadow: the floor marks the stencil, the shadow
/// (the sphere flattened onto the floor) darkens it once, blended, where the
/// stencil says floor and not yet shadowed.
fn stencil_planar_shadow(gl: &mut dyn Gl) {
    gl.clear_color(0.3, 0.4, 0.6, 1.0);
    gl.clear_stencil(0);
    perspective(gl, 40.0, 1.0, 1.0, 20.0);
    gl.translate(0.0, -0.6, -6.0);
    gl.rotate(25.0, 1.0, 0.0, 0.0);
    gl.clear(CLEAR | GL_STENCIL_BUFFER_BIT);
    gl.enable(Capability::DepthTest);
    gl.enable(Capability::StencilTest);
    gl.stencil_func(CompareFunc::Always, 1, 0xff);
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Replace);
    // 0.7 · 255 = 178.5: a rounding edge, exact only because the colour is
    // uniform (see `perspective_constant_color`).
    gl.color3(0.8, 0.8, 0.7);
    gl.begin(PrimitiveMode::Quads);
    for (x, z) in [(-2.0, -2.0), (-2.0, 2.0), (2.0, 2.0), (2.0, -2.0)] {
        gl.vertex3(x, 0.0, z);
    }
    gl.end();
    // Shadow: project y onto the floor from a light at (2, 4, 1).
    let (lx, ly, lz) = (2.0f32, 4.0f32, 1.0f32);
    let shadow = [ly, 0.0, 0.0, 0.0, -lx, 0.0, -lz, -1.0, 0.0, 0.0, ly, 0.0, 0.0, 0.0, 0.0, ly];
    gl.disable(Capability::DepthTest);
    gl.enable(Capability::Blend);
    gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
    gl.stencil_func(CompareFunc::Equal, 1, 0xff);
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Incr);
    gl.push_matrix();
    gl.mult_matrix(&shadow);
    gl.translate(0.0, 0.8, 0.0);
    gl.color4(0.0, 0.0, 0.0, 0.5);
    solid_sphere(gl, 0.6, 20, 14);
    gl.pop_matrix();
    gl.disable(Capability::Blend);
    gl.disable(Capability::StencilTest);
    gl.enable(Capability::DepthTest);
    lecture_light_setup(gl, 50.0);
    gl.clear_color(0.3, 0.4, 0.6, 1.0);
    gl.translate(0.0, 0.8, 0.0);
    solid_sphere(gl, 0.6, 20, 14);
}

/// Every logic op, over a smooth background.
fn logic_ops(gl: &mut dyn Gl) {
    ortho_2d(gl, 160.0, 160.0);
    gl.viewport(0, 0, 160, 160);
    gl.clear(CLEAR);
    blend_background(gl, 160.0, 160.0);
    gl.enable(Capability::ColorLogicOp);
    let ops = [
        LogicOp::Clear,
        LogicOp::And,
        LogicOp::AndReverse,
        LogicOp::Copy,
        LogicOp::AndInverted,
        LogicOp::Noop,
        LogicOp::Xor,
        LogicOp::Or,
        LogicOp::Nor,
        LogicOp::Equiv,
        LogicOp::Invert,
        LogicOp::OrReverse,
        LogicOp::CopyInverted,
        LogicOp::OrInverted,
        LogicOp::Nand,
        LogicOp::Set,
    ];
    for (k, &op) in ops.iter().enumerate() {
        gl.logic_op(op);
        let (x, y) = ((k % 4) as f32 * 40.0, (k / 4) as f32 * 40.0);
        rgba_triangle(
            gl,
            [
                ((x + 2.0, y + 2.0), [0.9, 0.5, 0.1, 0.7]),
                ((x + 38.0, y + 5.0), [0.2, 0.6, 1.0, 0.2]),
                ((x + 20.0, y + 38.0), [0.5, 1.0, 0.3, 1.0]),
            ],
        );
    }
}

/// A colour set before glBegin (0.7 · 255 = 178.5, on a rounding edge) across
/// a perspective triangle, lighting off: Mesa's fixed-function vertex program
/// reads a colour that is not per-vertex as a uniform (ffvertex_prog.c
/// `register_input`), NIR's varying linking hands that uniform straight to
/// the fragment shader, and the colour is exact — not interpolated through
/// 1/w, which rounds either way in rows of pixels.
fn perspective_constant_color(gl: &mut dyn Gl) {
    gl.clear_color(0.3, 0.4, 0.6, 1.0);
    perspective(gl, 40.0, 1.0, 1.0, 20.0);
    gl.translate(0.0, -0.6, -6.0);
    gl.rotate(25.0, 1.0, 0.0, 0.0);
    gl.clear(CLEAR);
    gl.color3(0.8, 0.8, 0.7);
    gl.begin(PrimitiveMode::Triangles);
    for (x, z) in [(-1.2, -1.2), (-1.2, 1.2), (1.2, 1.2)] {
        gl.vertex3(x, 0.0, z);
    }
    gl.end();
}

/// The polygon-offset scenes' base: a grey quad tilted in perspective,
/// depth-tested.
fn tilted_grey_base(gl: &mut dyn Gl) {
    perspective(gl, 45.0, 1.0, 1.0, 10.0);
    gl.translate(0.0, 0.0, -4.0);
    gl.rotate(55.0, 1.0, 0.3, 0.0);
    gl.clear(CLEAR);
    gl.enable(Capability::DepthTest);
    gl.color3(0.6, 0.6, 0.6);
    quad(gl, -1.5, -1.5, 1.5, 1.5);
}

/// Polygon offset: a decal coplanar with a tilted, lit quad drawn with and
/// without offset (z-fighting against none), and a pushed-back surface.
fn polygon_offset_decals(gl: &mut dyn Gl) {
    tilted_grey_base(gl);
    gl.depth_func(CompareFunc::Lequal);
    gl.color3(0.9, 0.2, 0.1);
    quad(gl, -1.2, -1.2, -0.1, 1.2); // no offset: fights the base quad
    gl.enable(Capability::PolygonOffset(0));
    gl.polygon_offset(-1.0, -2.0);
    gl.color3(0.1, 0.8, 0.2);
    quad(gl, 0.1, -1.2, 1.2, 1.2);
    gl.polygon_offset(4.0, 8.0);
    gl.color3(0.2, 0.3, 1.0);
    quad(gl, -0.5, -0.5, 0.5, 0.5); // pushed behind the base: hidden where it overlaps
    gl.disable(Capability::PolygonOffset(0));
}

/// Polygon offset where llvmpipe's draw module offsets (its pipeline runs for
/// unfilled polygons and stippling): outlines and points of tilted quads
/// pulled in front of a coplanar surface (GL_POLYGON_OFFSET_LINE, _POINT),
/// one face filled and the other outlined, and a polygon-stippled decal
/// (GL_POLYGON_OFFSET_FILL through the pipeline).
fn polygon_offset_unfilled(gl: &mut dyn Gl) {
    tilted_grey_base(gl);
    gl.depth_func(CompareFunc::Less);
    gl.enable(Capability::PolygonOffset(1));
    gl.polygon_offset(-1.0, -2.0);
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line);
    gl.line_width(3.0);
    gl.color3(0.9, 0.2, 0.1);
    quad(gl, -1.2, -1.2, -0.1, 1.2);
    gl.line_width(1.0);
    gl.color3(1.0, 1.0, 0.2);
    quad(gl, -0.9, -0.9, -0.4, 0.9);
    gl.enable(Capability::PolygonOffset(2));
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Point);
    gl.point_size(4.0);
    gl.color3(0.1, 0.8, 0.2);
    quad(gl, 0.1, -1.2, 1.2, 1.2);
    gl.point_size(1.0);
    // Front faces filled, back faces outlined: only the outline is offset.
    gl.polygon_mode(Face::Front, PolygonMode::Fill);
    gl.polygon_mode(Face::Back, PolygonMode::Line);
    gl.color3(0.2, 0.3, 1.0);
    quad(gl, 0.3, -0.2, 1.0, 0.5);
    gl.polygon_mode(Face::FrontAndBack, PolygonMode::Fill);
    gl.disable(Capability::PolygonOffset(1));
    gl.disable(Capability::PolygonOffset(2));
    // A stippled decal, offset through the pipeline.
    let mut mask = [0u8; 128];
    for (i, m) in mask.iter_mut().enumerate() {
        *m = if (i / 4) % 2 == 0 { 0xaa } else { 0x55 };
    }
    gl.polygon_stipple(&mask);
    gl.enable(Capability::Stored(GL_POLYGON_STIPPLE));
    gl.enable(Capability::PolygonOffset(0));
    gl.color3(0.9, 0.5, 0.9);
    quad(gl, -0.3, -1.4, 0.6, -0.6);
    gl.disable(Capability::PolygonOffset(0));
    gl.disable(Capability::Stored(GL_POLYGON_STIPPLE));
}

/// The same colour given per vertex (inside glBegin): now it is a varying,
/// interpolated through 1/w and rounding either way at 229.5 and 25.5.
fn perspective_per_vertex_color(gl: &mut dyn Gl) {
    perspective(gl, 45.0, 1.0, 1.0, 10.0);
    gl.translate(0.0, 0.0, -4.0);
    gl.rotate(55.0, 1.0, 0.3, 0.0);
    gl.clear(CLEAR);
    gl.begin(PrimitiveMode::Quads);
    for (x, y) in [(-1.2, -1.2), (-0.1, -1.2), (-0.1, 1.2), (-1.2, 1.2)] {
        gl.color3(0.9, 0.2, 0.1);
        gl.vertex2(x, y);
    }
    gl.end();
}

/// User clip planes: the lit sphere under perspective cut by a plane given
/// under one modelview and another given under a rotation (planes are fixed in
/// eye space when specified), and a line loop and points clipped too.
fn clip_planes_sphere(gl: &mut dyn Gl) {
    lecture_light_setup(gl, 50.0);
    perspective(gl, 40.0, 1.0, 1.0, 10.0);
    gl.translate(0.0, 0.0, -4.0);
    gl.clear(CLEAR);
    gl.clip_plane(0, [1.0, 0.3, 0.0, 0.35]);
    gl.push_matrix();
    gl.rotate(35.0, 0.0, 0.0, 1.0);
    gl.clip_plane(2, [0.0, -1.0, 0.2, 0.6]);
    gl.pop_matrix();
    gl.enable(Capability::ClipPlane(0));
    gl.enable(Capability::ClipPlane(2));
    gl.rotate(20.0, 1.0, 0.0, 0.0);
    solid_sphere(gl, 1.0, 28, 20);
    gl.disable(Capability::Lighting);
    gl.color3(1.0, 1.0, 0.2);
    gl.begin(PrimitiveMode::LineLoop);
    for k in 0..24 {
        let a = k as f32 * std::f32::consts::TAU / 24.0;
        gl.vertex3(1.3 * a.cos(), 1.3 * a.sin(), 0.2);
    }
    gl.end();
    gl.point_size(3.0);
    gl.begin(PrimitiveMode::Points);
    for k in 0..40 {
        let a = k as f32 * 0.37;
        gl.vertex3(1.15 * a.cos(), 1.15 * (a * 1.7).sin(), 0.5);
    }
    gl.end();
}

/// Draws of over a million pixels at 1920×1080, which gerel hands to two
/// threads in bands of rows: lit smooth triangles across the band boundary
/// (row 540) at crossing depths, a flat one, quads clipped by the window's
/// sides, blended, a stencil-counted and a culled one.
fn two_bands(gl: &mut dyn Gl) {
    gl.clear_color(0.1, 0.1, 0.15, 1.0);
    gl.clear_stencil(0);
    gl.viewport(0, 0, 1920, 1080);
    perspective(gl, 50.0, 1920.0 / 1080.0, 1.0, 20.0);
    gl.enable(Capability::DepthTest);
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    gl.light(0, LightParam::Position, &[1.0, 2.0, 1.0, 1.0]);
    gl.material(Face::Front, MaterialParam::Specular, &[0.8, 0.8, 0.8, 1.0]);
    gl.material(Face::Front, MaterialParam::Shininess, &[30.0]);
    gl.clear(CLEAR | GL_STENCIL_BUFFER_BIT);
    let tri = |gl: &mut dyn Gl, p: [[f32; 3]; 3]| {
        gl.begin(PrimitiveMode::Triangles);
        for (k, v) in p.iter().enumerate() {
            gl.normal3(0.3 * k as f32 - 0.3, 0.2 - 0.2 * k as f32, 1.0);
            gl.vertex3(v[0], v[1], v[2]);
        }
        gl.end();
    };
    tri(gl, [[-4.0, -2.5, -5.0], [4.0, -2.0, -3.0], [0.5, 2.8, -6.0]]);
    tri(gl, [[-4.5, 2.0, -3.5], [-1.0, -2.8, -6.5], [4.5, 2.5, -4.0]]);
    gl.shade_model(ShadeModel::Flat);
    tri(gl, [[-3.0, -2.9, -4.0], [3.5, -2.9, -4.2], [3.0, 1.0, -4.1]]);
    gl.shade_model(ShadeModel::Smooth);
    gl.disable(Capability::Lighting);
    gl.enable(Capability::Blend);
    gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
    gl.enable(Capability::StencilTest);
    gl.stencil_func(CompareFunc::Always, 0, 0xff);
    gl.stencil_op(StencilAction::Keep, StencilAction::Incr, StencilAction::Incr);
    gl.begin(PrimitiveMode::Quads);
    for (k, &(x, y)) in [(-9.0f32, -6.0f32), (9.0, -5.0), (8.0, 6.0), (-9.0, 6.5)].iter().enumerate() {
        gl.color4(0.2 + 0.2 * k as f32, 0.9 - 0.2 * k as f32, 0.5, 0.45);
        gl.vertex3(x, y, -4.5);
    }
    gl.end();
    gl.disable(Capability::Blend);
    // Only where the quad above was drawn once (stencil 1), and culled when facing away.
    gl.stencil_func(CompareFunc::Equal, 1, 0xff);
    gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Keep);
    gl.enable(Capability::CullFace);
    gl.color3(0.9, 0.4, 0.1);
    tri(gl, [[-5.0, -3.0, -4.0], [5.0, -3.0, -4.0], [0.0, 3.5, -4.0]]);
    gl.color3(0.1, 0.4, 0.9);
    tri(gl, [[-5.0, -3.0, -3.9], [0.0, 3.5, -3.9], [5.0, -3.0, -3.9]]);
    gl.disable(Capability::CullFace);
    gl.disable(Capability::StencilTest);
    gl.disable(Capability::DepthTest);
}

macro_rules! scenes {
    ($($name:ident = $size:expr => $body:expr;)*) => {
        /// Every scene.
        pub fn all() -> Vec<Scene> {
            vec![$(Scene { name: stringify!($name), size: $size, draw: $body },)*]
        }
    };
}

scenes! {
    lecture_sphere = (500, 500) => lecture_sphere;
    two_bands = (1920, 1080) => two_bands;
    shininess_0 = (500, 500) => shininess_0;
    shininess_125 = (500, 500) => shininess_125;
    shininess_128 = (500, 500) => shininess_128;
    point_light_2_4_6 = (256, 256) => point_light;
    spot_light = (256, 256) => spot_light;
    attenuated_light = (256, 256) => attenuated_light;
    local_viewer = (256, 256) => local_viewer;
    emission = (256, 256) => emission;
    two_lights_separate_specular = (256, 256) => two_lights_separate_specular;
    pale_red_yellow_light = (256, 256) => lecture_colors_pale_red_yellow;
    pure_ambient = (256, 256) => pure_ambient;
    normalize_nonuniform_scale = (256, 256) => normalize_nonuniform;
    rescale_normal_uniform_scale = (256, 256) => rescale_uniform;
    unnormalized_uniform_scale = (256, 256) => unnormalized_scale;
    rotated_object_space_lighting = (256, 256) => rotated_object_space;
    color_material = (128, 128) => color_material;
    two_sided_lighting = (160, 160) => two_sided;
    points = (100, 100) => points;
    lines = (100, 100) => lines;
    line_strip = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::LineStrip, zigzag(9, 200.0, 200.0), false);
    line_loop = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::LineLoop, polygon_points(), false);
    triangles_smooth = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::Triangles, grid_points(30, 200.0, 200.0, 3.0), false);
    triangles_flat = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::Triangles, grid_points(30, 200.0, 200.0, 3.0), true);
    triangle_strip_smooth = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::TriangleStrip, zigzag(11, 200.0, 200.0), false);
    triangle_strip_flat = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::TriangleStrip, zigzag(11, 200.0, 200.0), true);
    triangle_fan_smooth = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::TriangleFan, fan_points(), false);
    triangle_fan_flat = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::TriangleFan, fan_points(), true);
    quads_smooth = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::Quads, quad_points(), false);
    quads_flat = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::Quads, quad_points(), true);
    quad_strip_smooth = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::QuadStrip, quad_strip_points(), false);
    quad_strip_flat = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::QuadStrip, quad_strip_points(), true);
    polygon_smooth = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::Polygon, polygon_points(), false);
    polygon_flat = (200, 200) => |gl| mode_scene(gl, PrimitiveMode::Polygon, polygon_points(), true);
    fill_rule_grid = (64, 64) => fill_rule_grid;
    near_plane_clip = (160, 160) => near_clip;
    side_clip = (100, 100) => side_clip;
    perspective_sphere = (200, 200) => perspective_sphere;
    depth_functions = (120, 120) => depth_funcs;
    cull_back_ccw = (100, 100) => |gl| culled(gl, Face::Back, FrontFace::Ccw);
    cull_front_cw = (100, 100) => |gl| culled(gl, Face::Front, FrontFace::Cw);
    polygon_mode_line = (100, 100) => |gl| polygon_mode_scene(gl, PolygonMode::Line);
    polygon_mode_point = (100, 100) => |gl| polygon_mode_scene(gl, PolygonMode::Point);
    scissor_and_color_mask = (100, 100) => scissor_and_mask;
    vertex_array_strip = (100, 100) => vertex_array_strip;
    immediate_strip = (100, 100) => immediate_strip;
    lecture_cylinder_quad_strip = (200, 200) => lecture_cylinder;
    lecture_tetrahedron_flat = (200, 200) => lecture_tetrahedron;
    nan_and_inf_vertices = (100, 100) => nan_and_inf_vertices;
    huge_coordinates = (100, 100) => huge_coordinates;
    w_zero_and_negative = (100, 100) => w_zero_and_negative;
    degenerate_triangles = (100, 100) => degenerate_triangles;
    zero_normal_normalized = (100, 100) => zero_normal_normalized;
    offset_viewport_and_scissor = (100, 100) => offset_viewport_and_scissor;
    reversed_depth_range = (100, 100) => reversed_depth_range;
    extreme_exponents = (256, 256) => extreme_exponents;
    polygon_mode_line_flat = (100, 100) => polygon_mode_line_flat;
    edge_flags_in_line_and_point_modes = (100, 100) => edge_flags;
    material_inside_begin_end = (100, 100) => material_in_begin_end;
    list_quads_smooth = (200, 200) => list_quads;
    list_sphere_called_twice = (256, 256) => list_sphere_twice;
    list_nested_compile_and_execute = (100, 100) => list_nested;
    list_gear_flat = (200, 200) => list_gear;
    blend_factor_pairs = (220, 220) => blend_factor_pairs;
    blend_transparent_over_lit = (200, 200) => blend_transparent_over_lit;
    blend_equations_separate = (200, 200) => blend_equations_separate;
    stencil_wrap = (128, 128) => stencil_wrap;
    polygon_stipple_screen_door = (200, 200) => polygon_stipple_screen_door;
    line_stipple_patterns = (200, 200) => line_stipple_patterns;
    alpha_test_funcs = (256, 128) => alpha_test_funcs;
    stencil_ops = (160, 160) => stencil_ops;
    stencil_planar_shadow = (200, 200) => stencil_planar_shadow;
    logic_ops = (160, 160) => logic_ops;
    perspective_constant_color = (200, 200) => perspective_constant_color;
    polygon_offset_decals = (200, 200) => polygon_offset_decals;
    polygon_offset_unfilled = (200, 200) => polygon_offset_unfilled;
    perspective_per_vertex_color = (200, 200) => perspective_per_vertex_color;
    clip_planes_sphere = (200, 200) => clip_planes_sphere;
    texture_filters_and_wraps = (256, 320) => texture::filters_and_wraps;
    texture_env_modes = (200, 240) => texture::env_modes;
    texture_mipmap_filters = (256, 256) => texture::mipmap_filters;
    texture_combine_modes = (160, 160) => texture::combine_modes;
    texture_two_units_texgen = (160, 160) => texture::two_units;
    texture_sphere_map_and_matrix = (160, 160) => texture::sphere_map_and_texture_matrix;
    texture_lines_points_projective = (100, 100) => texture::lines_points_projective;
    texture_1d_mipmapped = (128, 128) => texture::texture_1d_mipmapped;
    fog_modes = (300, 160) => fog::fog_modes;
    texture_cube_map = (160, 160) => texture::cube_map;
    texture_cube_map_mipmapped = (160, 160) => texture::cube_map_mipmapped;
    texture_cube_map_wraps = (160, 160) => texture::cube_map_wraps;
    texture_swizzle = (160, 120) => texture::texture_swizzle;
    texture_rectangle = (200, 140) => texture::texture_rectangle;
    texture_3d = (200, 200) => texture::texture_3d;
    render_to_texture = (160, 160) => texture::render_to_texture;
}
