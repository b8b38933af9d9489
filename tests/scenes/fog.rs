//! Fog: the three modes on lit spheres receding into the distance (depth
//! cueing, as the lecture's scenes would use it), one of them textured and
//! with separate specular, and fog on lines and points.

use super::{CLEAR, lecture_light_setup, perspective};
use gerel::Gl;
use gerel::consts::*;
use gerel::enums::*;
use gerel::glut::shapes::solid_sphere;

fn receding_spheres(gl: &mut dyn Gl) {
    for k in 0..5 {
        gl.push_matrix();
        gl.translate(-1.2 + 0.6 * k as f32, -0.2 + 0.15 * k as f32, -2.5 - 2.2 * k as f32);
        solid_sphere(gl, 0.5, 20, 14);
        gl.pop_matrix();
    }
}

/// Linear, exp and exp2 fog side by side; the exp2 third textured, the
/// linear third with separate specular.
pub fn fog_modes(gl: &mut dyn Gl) {
    lecture_light_setup(gl, 40.0);
    gl.clear_color(0.0, 0.0, 0.0, 0.0);
    gl.clear(CLEAR);
    gl.enable(Capability::Fog);
    gl.fog(GL_FOG_COLOR, &[0.6, 0.7, 0.8, 1.0]);
    let modes = [GL_LINEAR, GL_EXP, GL_EXP2];
    for (i, &mode) in modes.iter().enumerate() {
        gl.viewport(i as i32 * 100, 0, 100, 160);
        perspective(gl, 50.0, 100.0 / 160.0, 1.0, 20.0);
        gl.fog(GL_FOG_MODE, &[mode as f32]);
        gl.fog(GL_FOG_DENSITY, &[0.18]);
        gl.fog(GL_FOG_START, &[2.0]);
        gl.fog(GL_FOG_END, &[13.0]);
        if i == 0 {
            gl.light_model(LightModelParam::ColorControl, &[GL_SEPARATE_SPECULAR_COLOR as f32]);
        } else {
            gl.light_model(LightModelParam::ColorControl, &[GL_SINGLE_COLOR as f32]);
        }
        if i == 2 {
            let name = gl.gen_texture();
            gl.bind_texture(GL_TEXTURE_2D, name);
            let data: Vec<u8> = (0..64).flat_map(|k| [(k * 37 % 256) as u8, (k * 91 % 256) as u8, 200, 255]).collect();
            gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_RGBA as i32, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, &data);
            gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &[GL_LINEAR as f32]);
            gl.tex_gen(GL_S, GL_TEXTURE_GEN_MODE, &[GL_OBJECT_LINEAR as f32]);
            gl.tex_gen(GL_T, GL_TEXTURE_GEN_MODE, &[GL_OBJECT_LINEAR as f32]);
            gl.enable(Capability::TexGen(0));
            gl.enable(Capability::TexGen(1));
            gl.enable(Capability::Texture(0));
        }
        receding_spheres(gl);
    }
    gl.disable(Capability::Texture(0));
    gl.disable(Capability::Lighting);
    // Fogged lines and points across the depth range.
    gl.viewport(0, 0, 300, 160);
    perspective(gl, 50.0, 300.0 / 160.0, 1.0, 20.0);
    gl.fog(GL_FOG_MODE, &[GL_LINEAR as f32]);
    gl.color3(1.0, 0.3, 0.1);
    gl.begin(PrimitiveMode::Lines);
    gl.vertex3(-2.0, -1.0, -2.0);
    gl.vertex3(2.5, -0.6, -15.0);
    gl.end();
    gl.point_size(3.0);
    gl.begin(PrimitiveMode::Points);
    for k in 0..8 {
        gl.vertex3(-1.5 + 0.5 * k as f32, 1.0, -2.0 - 1.7 * k as f32);
    }
    gl.end();
}
