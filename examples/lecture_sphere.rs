//! The lecture's lit sphere (`light.c`) through gerel's Rust API, written to
//! `lecture_sphere.png` (or the path given as the first argument).

use gerel::consts::{GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT};
use gerel::enums::*;
use gerel::glut::shapes::solid_sphere;
use gerel::{Context, Gl};

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| "lecture_sphere.png".into());
    let (w, h) = (500, 500);
    let mut gl = Context::new(w, h);
    // init(): specular white, shininess 50, light at (1,1,1,0), smooth, depth test.
    gl.clear_color(0.0, 0.0, 0.0, 0.0);
    gl.shade_model(ShadeModel::Smooth);
    gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
    gl.material(Face::Front, MaterialParam::Shininess, &[50.0]);
    gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
    gl.enable(Capability::DepthTest);
    // reshape(500, 500)
    gl.viewport(0, 0, w as i32, h as i32);
    gl.matrix_mode(MatrixMode::Projection);
    gl.load_identity();
    gl.ortho(-1.5, 1.5, -1.5, 1.5, -10.0, 10.0);
    gl.matrix_mode(MatrixMode::Modelview);
    gl.load_identity();
    // display()
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    solid_sphere(&mut gl, 1.0, 20, 16);
    gl.finish();

    let rgba = gl.read_rgba();
    let mut pixmap = tiny_skia::Pixmap::new(w as u32, h as u32).expect("image size");
    for (y, row) in pixmap.data_mut().chunks_mut(w * 4).enumerate() {
        let src = &rgba[(h - 1 - y) * w * 4..(h - y) * w * 4];
        for (d, s) in row.chunks_mut(4).zip(src.chunks(4)) {
            d.copy_from_slice(&[s[0], s[1], s[2], 255]);
        }
    }
    pixmap.save_png(&path).expect("write PNG");
    println!("wrote {path}");
}
