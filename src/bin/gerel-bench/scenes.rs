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

/// `light.c`'s frame: the freeglut 20×16 sphere, lit as the lecture lights it.
fn lecture_sphere(gl: &mut dyn Gl, size: (usize, usize)) {
    lecture_light(gl);
    lecture_ortho(gl, size);
    gl.clear(CLEAR);
    solid_sphere(gl, 1.0, 20, 16);
    gl.finish();
}

/// The lecture's sphere at 400×400 slices × stacks (≈ 320k triangles).
fn heavy(gl: &mut dyn Gl, size: (usize, usize)) {
    lecture_light(gl);
    lecture_ortho(gl, size);
    gl.clear(CLEAR);
    solid_sphere(gl, 1.0, 400, 400);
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

/// Every scene, in the table's order.
pub fn all() -> Vec<Scene> {
    vec![
        Scene { name: "empty", size: (500, 500), draw: empty },
        Scene { name: "lecture_sphere", size: (500, 500), draw: lecture_sphere },
        Scene { name: "heavy", size: (500, 500), draw: heavy },
        Scene { name: "fill", size: (500, 500), draw: fill },
        Scene { name: "immediate", size: (500, 500), draw: immediate },
        Scene { name: "state_churn", size: (500, 500), draw: state_churn },
        Scene { name: "all_lights", size: (500, 500), draw: all_lights },
        Scene { name: "heavy_1080p", size: (1920, 1080), draw: heavy },
        Scene { name: "fill_1080p", size: (1920, 1080), draw: fill },
    ]
}
