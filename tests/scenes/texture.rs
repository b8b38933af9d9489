//! Texturing scenes: filters and wrap modes, every environment mode with every
//! base format, mipmap selection in perspective, combiners, two units,
//! coordinate generation, the texture matrix, textured lines and points.

use super::{CLEAR, lecture_light_setup, ortho_2d, perspective};
use gerel::Gl;
use gerel::consts::*;
use gerel::enums::*;
use gerel::glut::shapes::solid_sphere;

/// A deterministic RGBA pattern: smooth ramps with a few sharp edges.
fn pattern(w: usize, h: usize, seed: u32) -> Vec<u8> {
    let mut out = Vec::with_capacity(w * h * 4);
    for y in 0..h {
        for x in 0..w {
            let v = (x as u32 * 37 + y as u32 * 91 + seed * 53) % 256;
            let check = ((x + y) % 2) as u32 * 120;
            out.extend_from_slice(&[
                v as u8,
                ((v * 3 + check) % 256) as u8,
                (255 - v) as u8,
                (v / 2 + 64 + check / 2) as u8,
            ]);
        }
    }
    out
}

fn tex_quad(gl: &mut dyn Gl, (x0, y0, x1, y1): (f32, f32, f32, f32), (s0, t0, s1, t1): (f32, f32, f32, f32)) {
    gl.begin(PrimitiveMode::Quads);
    gl.tex_coord4(s0, t0, 0.0, 1.0);
    gl.vertex2(x0, y0);
    gl.tex_coord4(s1, t0, 0.0, 1.0);
    gl.vertex2(x1, y0);
    gl.tex_coord4(s1, t1, 0.0, 1.0);
    gl.vertex2(x1, y1);
    gl.tex_coord4(s0, t1, 0.0, 1.0);
    gl.vertex2(x0, y1);
    gl.end();
}

fn params(gl: &mut dyn Gl, min: u32, mag: u32, wrap: u32) {
    gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &[min as f32]);
    gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &[mag as f32]);
    gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &[wrap as f32]);
    gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &[wrap as f32]);
}

/// Rows: REPEAT, CLAMP_TO_EDGE, CLAMP, CLAMP_TO_BORDER, MIRRORED_REPEAT;
/// columns: nearest and linear on an 8×8 and a 5×3 (non-power-of-two) texture.
pub fn filters_and_wraps(gl: &mut dyn Gl) {
    ortho_2d(gl, 256.0, 320.0);
    gl.viewport(0, 0, 256, 320);
    gl.clear(CLEAR);
    gl.enable(Capability::Texture(0));
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32]);
    let wraps = [GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT];
    for (row, &wrap) in wraps.iter().enumerate() {
        for col in 0..4 {
            let (w, h) = if col < 2 { (8, 8) } else { (5, 3) };
            let filter = if col % 2 == 0 { GL_NEAREST } else { GL_LINEAR };
            let name = gl.gen_texture();
            gl.bind_texture(GL_TEXTURE_2D, name);
            gl.tex_image_2d(
                GL_TEXTURE_2D,
                0,
                GL_RGBA as i32,
                w,
                h,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                &pattern(w as usize, h as usize, row as u32),
            );
            params(gl, filter, filter, wrap);
            gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, &[0.9, 0.2, 0.6, 1.0]);
            let (x, y) = (col as f32 * 64.0 + 2.0, row as f32 * 64.0 + 2.0);
            // Slightly rotated so texel edges cross pixel rows at odd angles.
            gl.begin(PrimitiveMode::Quads);
            for (k, (dx, dy)) in [(0.0, 0.0), (60.0, 3.0), (57.0, 60.0), (-3.0, 57.0)].into_iter().enumerate() {
                let (s, t) = [(-0.7, -0.4), (1.6, -0.4), (1.6, 1.45), (-0.7, 1.45)][k];
                gl.tex_coord4(s, t, 0.0, 1.0);
                gl.vertex2(x + dx + 1.0, y + dy);
            }
            gl.end();
        }
    }
}

/// Columns: MODULATE, REPLACE, DECAL, BLEND, ADD; rows: the base formats
/// RGBA, RGB, LUMINANCE, LUMINANCE_ALPHA, ALPHA, INTENSITY — each quad with a
/// colour gradient, drawn over a background with blending so alpha shows.
pub fn env_modes(gl: &mut dyn Gl) {
    ortho_2d(gl, 200.0, 240.0);
    gl.viewport(0, 0, 200, 240);
    gl.clear_color(0.2, 0.3, 0.4, 1.0);
    gl.clear(CLEAR);
    gl.enable(Capability::Blend);
    gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
    gl.enable(Capability::Texture(0));
    let formats = [GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY];
    let modes = [GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD];
    gl.tex_env(GL_TEXTURE_ENV_COLOR, &[0.3, 0.9, 0.5, 0.6]);
    for (row, &format) in formats.iter().enumerate() {
        let name = gl.gen_texture();
        gl.bind_texture(GL_TEXTURE_2D, name);
        gl.tex_image_2d(GL_TEXTURE_2D, 0, format as i32, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, &pattern(4, 4, 7));
        params(gl, GL_LINEAR, GL_LINEAR, GL_REPEAT);
        for (col, &mode) in modes.iter().enumerate() {
            gl.tex_env(GL_TEXTURE_ENV_MODE, &[mode as f32]);
            let (x, y) = (col as f32 * 40.0 + 2.0, row as f32 * 40.0 + 2.0);
            gl.begin(PrimitiveMode::Quads);
            let corners = [(0.0, 0.0), (36.0, 0.0), (36.0, 36.0), (0.0, 36.0)];
            let colors = [[0.9, 0.3, 0.2, 0.9], [0.2, 0.8, 0.3, 0.5], [0.3, 0.4, 0.9, 0.2], [0.8, 0.8, 0.1, 1.0]];
            for (k, (dx, dy)) in corners.into_iter().enumerate() {
                let c = colors[k];
                gl.color4(c[0], c[1], c[2], c[3]);
                gl.tex_coord4(dx / 36.0 * 1.3, dy / 36.0 * 1.1, 0.0, 1.0);
                gl.vertex2(x + dx, y + dy);
            }
            gl.end();
        }
    }
}

/// A mip chain whose levels differ in colour, so the chosen level shows.
fn mip_chain(gl: &mut dyn Gl, size: usize) {
    let (mut n, mut level) = (size, 0);
    loop {
        let mut data = pattern(n, n, level as u32 + 3);
        for px in data.chunks_mut(4) {
            px[(level % 3) as usize] = (40 * level as u32 + 30).min(255) as u8;
        }
        gl.tex_image_2d(GL_TEXTURE_2D, level, GL_RGB as i32, n as i32, n as i32, GL_RGBA, GL_UNSIGNED_BYTE, &data);
        if n == 1 {
            break;
        }
        n /= 2;
        level += 1;
    }
}

/// A floor in perspective, in four strips with the four mipmap filters
/// (and, nearest, a minification-only linear filter).
pub fn mipmap_filters(gl: &mut dyn Gl) {
    gl.viewport(0, 0, 256, 256);
    perspective(gl, 60.0, 1.0, 0.5, 60.0);
    gl.clear(CLEAR);
    gl.enable(Capability::Texture(0));
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32]);
    let filters = [
        (GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST),
        (GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR),
        (GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST),
        (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR),
        (GL_LINEAR, GL_NEAREST),
    ];
    for (k, &(min, mag)) in filters.iter().enumerate() {
        let name = gl.gen_texture();
        gl.bind_texture(GL_TEXTURE_2D, name);
        mip_chain(gl, 32);
        params(gl, min, mag, GL_REPEAT);
        let x0 = -5.0 + 2.0 * k as f32;
        gl.begin(PrimitiveMode::Quads);
        for (s, t, x, z) in
            [(0.0, 0.0, x0, -1.0), (2.0, 0.0, x0 + 2.0, -1.0), (2.0, 30.0, x0 + 2.0, -50.0), (0.0, 30.0, x0, -50.0)]
        {
            gl.tex_coord4(s, t, 0.0, 1.0);
            gl.vertex3(x, -1.2, z);
        }
        gl.end();
    }
}

/// `GL_COMBINE` functions, sources, operands and scales, one per quad.
pub fn combine_modes(gl: &mut dyn Gl) {
    ortho_2d(gl, 160.0, 160.0);
    gl.viewport(0, 0, 160, 160);
    gl.clear(CLEAR);
    gl.enable(Capability::Texture(0));
    let name = gl.gen_texture();
    gl.bind_texture(GL_TEXTURE_2D, name);
    gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_RGBA as i32, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, &pattern(4, 4, 11));
    params(gl, GL_LINEAR, GL_LINEAR, GL_REPEAT);
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_COMBINE as f32]);
    gl.tex_env(GL_TEXTURE_ENV_COLOR, &[0.25, 0.5, 0.75, 0.4]);
    type Setup = (u32, [u32; 3], [u32; 3], u32, f32, f32);
    let setups: [Setup; 8] = [
        (
            GL_ADD_SIGNED,
            [GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT],
            [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
            GL_MODULATE,
            1.0,
            1.0,
        ),
        (
            GL_INTERPOLATE,
            [GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT],
            [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
            GL_ADD,
            1.0,
            1.0,
        ),
        (
            GL_SUBTRACT,
            [GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT],
            [GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA],
            GL_SUBTRACT,
            2.0,
            1.0,
        ),
        (
            GL_DOT3_RGB,
            [GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT],
            [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
            GL_REPLACE,
            1.0,
            1.0,
        ),
        (
            GL_DOT3_RGBA,
            [GL_TEXTURE, GL_CONSTANT, GL_CONSTANT],
            [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
            GL_REPLACE,
            1.0,
            1.0,
        ),
        (
            GL_MODULATE,
            [GL_TEXTURE, GL_CONSTANT, GL_CONSTANT],
            [GL_ONE_MINUS_SRC_ALPHA, GL_SRC_COLOR, GL_SRC_ALPHA],
            GL_ADD_SIGNED,
            4.0,
            2.0,
        ),
        (
            GL_REPLACE,
            [GL_PRIMARY_COLOR, GL_TEXTURE, GL_CONSTANT],
            [GL_ONE_MINUS_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
            GL_INTERPOLATE,
            1.0,
            4.0,
        ),
        (
            GL_ADD,
            [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT],
            [GL_SRC_ALPHA, GL_SRC_COLOR, GL_SRC_ALPHA],
            GL_MODULATE,
            2.0,
            1.0,
        ),
    ];
    let rgb_src = [GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB];
    let rgb_op = [GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB];
    let a_src = [GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA];
    let a_op = [GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA];
    for (i, &(rgb, sources, operands, alpha, rgb_scale, a_scale)) in setups.iter().enumerate() {
        gl.tex_env(GL_COMBINE_RGB, &[rgb as f32]);
        gl.tex_env(GL_COMBINE_ALPHA, &[alpha as f32]);
        for k in 0..3 {
            gl.tex_env(rgb_src[k], &[sources[k] as f32]);
            gl.tex_env(rgb_op[k], &[operands[k] as f32]);
            gl.tex_env(a_src[k], &[sources[(k + 1) % 3] as f32]);
            gl.tex_env(a_op[k], &[if k == 1 { GL_ONE_MINUS_SRC_ALPHA } else { GL_SRC_ALPHA } as f32]);
        }
        gl.tex_env(GL_RGB_SCALE, &[rgb_scale]);
        gl.tex_env(GL_ALPHA_SCALE, &[a_scale]);
        let (x, y) = ((i % 4) as f32 * 40.0 + 2.0, (i / 4) as f32 * 40.0 + 2.0);
        gl.begin(PrimitiveMode::Triangles);
        for (k, (dx, dy)) in [(0.0, 0.0), (36.0, 4.0), (10.0, 36.0)].into_iter().enumerate() {
            let c = [[0.9, 0.1, 0.4, 0.8], [0.1, 0.7, 0.9, 0.3], [0.5, 0.5, 0.1, 0.6]][k];
            gl.color4(c[0], c[1], c[2], c[3]);
            gl.tex_coord4(dx / 20.0, dy / 25.0, 0.0, 1.0);
            gl.vertex2(x + dx, y + dy);
        }
        gl.end();
    }
    // Alpha shows too: write it back as grey below.
    gl.disable(Capability::Texture(0));
}

/// Two units: a modulated pattern on unit 0 and a luminance texture added on
/// unit 1, with their own coordinates, on a lit sphere.
pub fn two_units(gl: &mut dyn Gl) {
    gl.viewport(0, 0, 160, 160);
    perspective(gl, 45.0, 1.0, 1.0, 10.0);
    lecture_light_setup(gl, 30.0);
    gl.clear(CLEAR);
    gl.translate(0.0, 0.0, -4.0);
    gl.rotate(30.0, 1.0, 0.3, 0.0);
    let names = [gl.gen_texture(), gl.gen_texture()];
    gl.active_texture(GL_TEXTURE0);
    gl.bind_texture(GL_TEXTURE_2D, names[0]);
    gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_RGB as i32, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, &pattern(8, 8, 2));
    params(gl, GL_LINEAR, GL_LINEAR, GL_REPEAT);
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_MODULATE as f32]);
    gl.enable(Capability::Texture(0));
    gl.active_texture(GL_TEXTURE1);
    gl.bind_texture(GL_TEXTURE_2D, names[1]);
    gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_LUMINANCE as i32, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, &pattern(4, 4, 9));
    params(gl, GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_ADD as f32]);
    gl.enable(Capability::Texture(0));
    // Unit 1 generates its coordinates from object space; unit 0 from eye space.
    gl.tex_gen(GL_S, GL_TEXTURE_GEN_MODE, &[GL_OBJECT_LINEAR as f32]);
    gl.tex_gen(GL_T, GL_TEXTURE_GEN_MODE, &[GL_OBJECT_LINEAR as f32]);
    gl.tex_gen(GL_S, GL_OBJECT_PLANE, &[0.6, 0.0, 0.3, 0.5]);
    gl.tex_gen(GL_T, GL_OBJECT_PLANE, &[0.0, 0.6, 0.0, 0.5]);
    gl.enable(Capability::TexGen(0));
    gl.enable(Capability::TexGen(1));
    gl.active_texture(GL_TEXTURE0);
    gl.tex_gen(GL_S, GL_TEXTURE_GEN_MODE, &[GL_EYE_LINEAR as f32]);
    gl.tex_gen(GL_T, GL_TEXTURE_GEN_MODE, &[GL_EYE_LINEAR as f32]);
    gl.tex_gen(GL_S, GL_EYE_PLANE, &[1.5, 0.0, 0.0, 0.0]);
    gl.tex_gen(GL_T, GL_EYE_PLANE, &[0.0, 1.5, 0.5, 0.0]);
    gl.enable(Capability::TexGen(0));
    gl.enable(Capability::TexGen(1));
    solid_sphere(gl, 1.0, 24, 18);
}

/// Sphere-map generation on a lit sphere, and a texture matrix that scales
/// and rotates the coordinates of a quad.
pub fn sphere_map_and_texture_matrix(gl: &mut dyn Gl) {
    gl.viewport(0, 0, 160, 160);
    perspective(gl, 45.0, 1.0, 1.0, 10.0);
    gl.clear(CLEAR);
    let name = gl.gen_texture();
    gl.bind_texture(GL_TEXTURE_2D, name);
    gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_RGBA as i32, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, &pattern(8, 8, 5));
    params(gl, GL_LINEAR, GL_NEAREST, GL_REPEAT);
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32]);
    gl.enable(Capability::Texture(0));
    gl.matrix_mode(MatrixMode::Texture);
    gl.translate(0.5, 0.5, 0.0);
    gl.rotate(25.0, 0.0, 0.0, 1.0);
    gl.scale(2.0, 1.5, 1.0);
    gl.matrix_mode(MatrixMode::Modelview);
    gl.translate(-0.9, 0.0, -4.0);
    gl.begin(PrimitiveMode::Quads);
    for (s, t, x, y) in [(0.0, 0.0, -0.8, -0.8), (1.0, 0.0, 0.8, -0.8), (1.0, 1.0, 0.8, 0.8), (0.0, 1.0, -0.8, 0.8)] {
        gl.tex_coord4(s, t, 0.0, 1.0);
        gl.vertex3(x, y, 0.0);
    }
    gl.end();
    gl.matrix_mode(MatrixMode::Texture);
    gl.load_identity();
    gl.matrix_mode(MatrixMode::Modelview);
    gl.translate(1.8, 0.0, 0.0);
    gl.tex_gen(GL_S, GL_TEXTURE_GEN_MODE, &[GL_SPHERE_MAP as f32]);
    gl.tex_gen(GL_T, GL_TEXTURE_GEN_MODE, &[GL_SPHERE_MAP as f32]);
    gl.enable(Capability::TexGen(0));
    gl.enable(Capability::TexGen(1));
    solid_sphere(gl, 0.8, 20, 16);
}

/// Textured lines and points (and a projective q on a quad).
pub fn lines_points_projective(gl: &mut dyn Gl) {
    ortho_2d(gl, 100.0, 100.0);
    gl.viewport(0, 0, 100, 100);
    gl.clear(CLEAR);
    let name = gl.gen_texture();
    gl.bind_texture(GL_TEXTURE_2D, name);
    gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_RGBA as i32, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, &pattern(8, 8, 1));
    params(gl, GL_NEAREST, GL_NEAREST, GL_REPEAT);
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_MODULATE as f32]);
    gl.enable(Capability::Texture(0));
    gl.color4(1.0, 1.0, 1.0, 1.0);
    gl.line_width(3.0);
    gl.begin(PrimitiveMode::Lines);
    for k in 0..6 {
        let y = 5.0 + k as f32 * 7.0;
        gl.tex_coord4(0.0, k as f32 * 0.1, 0.0, 1.0);
        gl.vertex2(3.0, y);
        gl.tex_coord4(1.7, k as f32 * 0.13, 0.0, 1.0);
        gl.vertex2(60.0, y + 9.0);
    }
    gl.end();
    gl.point_size(4.0);
    gl.begin(PrimitiveMode::Points);
    for k in 0..12 {
        gl.tex_coord4(k as f32 * 0.09, 0.3 + k as f32 * 0.05, 0.0, 1.0);
        gl.vertex2(70.0 + (k % 4) as f32 * 8.0, 10.0 + (k / 4) as f32 * 9.0);
    }
    gl.end();
    // Projective coordinates: q varies across the quad.
    gl.begin(PrimitiveMode::Quads);
    for (s, t, q, x, y) in [
        (0.0, 0.0, 1.0, 5.0, 55.0),
        (2.0, 0.0, 2.0, 95.0, 55.0),
        (1.5, 1.5, 1.5, 95.0, 95.0),
        (0.0, 0.5, 0.5, 5.0, 95.0),
    ] {
        gl.tex_coord4(s, t, 0.0, q);
        gl.vertex2(x, y);
    }
    gl.end();
}

/// A 1D texture with a linear mipmap filter on a perspective strip.
pub fn texture_1d_mipmapped(gl: &mut dyn Gl) {
    gl.viewport(0, 0, 128, 128);
    perspective(gl, 60.0, 1.0, 0.5, 40.0);
    gl.clear(CLEAR);
    let name = gl.gen_texture();
    gl.bind_texture(GL_TEXTURE_1D, name);
    let mut n = 16;
    let mut level = 0;
    while n >= 1 {
        gl.tex_image_2d(
            GL_TEXTURE_1D,
            level,
            GL_RGBA as i32,
            n,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            &pattern(n as usize, 1, level as u32),
        );
        n /= 2;
        level += 1;
    }
    gl.tex_parameter(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, &[GL_LINEAR_MIPMAP_LINEAR as f32]);
    gl.tex_parameter(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, &[GL_LINEAR as f32]);
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32]);
    gl.enable(Capability::Texture(1));
    gl.begin(PrimitiveMode::Quads);
    for (s, x, z) in [(0.0, -1.0, -1.0), (0.0, 1.0, -1.0), (12.0, 1.0, -30.0), (12.0, -1.0, -30.0)] {
        gl.tex_coord4(s, 0.0, 0.0, 1.0);
        gl.vertex3(x, -0.8, z);
    }
    gl.end();
}

/// The bound cube map (minified by `min_filter`, replacing the colour) on
/// a sphere of (radius, slices, stacks) placed by `translate` and `rotate`,
/// with reflection-map coordinates.
fn environment_mapped_sphere(
    gl: &mut dyn Gl,
    min_filter: u32,
    translate: [f32; 3],
    rotate: [f32; 4],
    sphere: (f64, i32, i32),
) {
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &[min_filter as f32]);
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, &[GL_LINEAR as f32]);
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, &[GL_CLAMP_TO_EDGE as f32]);
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, &[GL_CLAMP_TO_EDGE as f32]);
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32]);
    gl.enable(Capability::Texture(2));
    gl.translate(translate[0], translate[1], translate[2]);
    gl.rotate(rotate[0], rotate[1], rotate[2], rotate[3]);
    for (k, coord) in [GL_S, GL_T, GL_R].into_iter().enumerate() {
        gl.tex_gen(coord, GL_TEXTURE_GEN_MODE, &[GL_REFLECTION_MAP as f32]);
        gl.enable(Capability::TexGen(k as u8));
    }
    solid_sphere(gl, sphere.0, sphere.1, sphere.2);
    for k in 0..3u8 {
        gl.disable(Capability::TexGen(k));
    }
}

/// A cube map with six different faces: a sphere environment-mapped with
/// reflection-map coordinates (linear), and a quad whose explicit (s, t, r)
/// sweep across faces (nearest, GL_REPEAT on the faces).
pub fn cube_map(gl: &mut dyn Gl) {
    gl.viewport(0, 0, 160, 160);
    perspective(gl, 45.0, 1.0, 1.0, 10.0);
    gl.clear(CLEAR);
    let name = gl.gen_texture();
    gl.bind_texture(GL_TEXTURE_CUBE_MAP, name);
    for face in 0..6u32 {
        let mut data = pattern(8, 8, face * 3 + 1);
        for px in data.chunks_mut(4) {
            px[(face % 3) as usize] = 40 * face as u8 + 30;
        }
        gl.tex_image_2d(
            GL_TEXTURE_CUBE_MAP_POSITIVE_X + face,
            0,
            GL_RGB as i32,
            8,
            8,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            &data,
        );
    }
    environment_mapped_sphere(gl, GL_LINEAR, [-0.7, 0.3, -4.0], [25.0, 1.0, 1.0, 0.0], (0.8, 24, 18));
    gl.load_identity();
    gl.translate(0.9, -0.6, -4.0);
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &[GL_NEAREST as f32]);
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, &[GL_NEAREST as f32]);
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, &[GL_REPEAT as f32]);
    gl.begin(PrimitiveMode::Quads);
    for (s, t, r, x, y) in [
        (1.0, -0.8, 0.6, -0.7, -0.7),
        (-0.5, -1.0, 0.9, 0.7, -0.7),
        (-1.0, 0.7, -0.4, 0.7, 0.7),
        (0.6, 0.9, -1.0, -0.7, 0.7),
    ] {
        gl.tex_coord4(s, t, r, 1.0);
        gl.vertex3(x, y, 0.0);
    }
    gl.end();
}

/// Rectangle textures (GL_ARB_texture_rectangle): a 7×5 image addressed in
/// texels, nearest and linear, under CLAMP_TO_EDGE (the fixed-point path),
/// CLAMP and CLAMP_TO_BORDER (the float path), the quads rotated a little;
/// and one with its default (linear, clamp-to-edge) parameters.
pub fn texture_rectangle(gl: &mut dyn Gl) {
    ortho_2d(gl, 200.0, 140.0);
    gl.viewport(0, 0, 200, 140);
    gl.clear(CLEAR);
    gl.enable(Capability::Texture(4));
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32]);
    let wraps = [GL_CLAMP_TO_EDGE, GL_CLAMP, GL_CLAMP_TO_BORDER];
    for (row, &wrap) in wraps.iter().enumerate() {
        for (col, filter) in [GL_NEAREST, GL_LINEAR].into_iter().enumerate() {
            let name = gl.gen_texture();
            gl.bind_texture(GL_TEXTURE_RECTANGLE, name);
            gl.tex_image_2d(
                GL_TEXTURE_RECTANGLE,
                0,
                GL_RGBA as i32,
                7,
                5,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                &pattern(7, 5, row as u32),
            );
            for (pname, v) in [
                (GL_TEXTURE_MIN_FILTER, filter),
                (GL_TEXTURE_MAG_FILTER, filter),
                (GL_TEXTURE_WRAP_S, wrap),
                (GL_TEXTURE_WRAP_T, wrap),
            ] {
                gl.tex_parameter(GL_TEXTURE_RECTANGLE, pname, &[v as f32]);
            }
            gl.tex_parameter(GL_TEXTURE_RECTANGLE, GL_TEXTURE_BORDER_COLOR, &[0.9, 0.2, 0.6, 1.0]);
            let (x, y) = (col as f32 * 64.0 + 2.0, row as f32 * 46.0 + 2.0);
            gl.begin(PrimitiveMode::Quads);
            for (k, (dx, dy)) in [(0.0, 0.0), (60.0, 2.0), (58.0, 42.0), (-2.0, 40.0)].into_iter().enumerate() {
                let (s, t) = [(-1.3, -0.8), (8.4, -0.8), (8.4, 5.9), (-1.3, 5.9)][k];
                gl.tex_coord4(s, t, 0.0, 1.0);
                gl.vertex2(x + dx, y + dy);
            }
            gl.end();
        }
    }
    let name = gl.gen_texture();
    gl.bind_texture(GL_TEXTURE_RECTANGLE, name);
    gl.tex_image_2d(GL_TEXTURE_RECTANGLE, 0, GL_RGB as i32, 7, 5, GL_RGBA, GL_UNSIGNED_BYTE, &pattern(7, 5, 9));
    gl.begin(PrimitiveMode::Quads);
    for (s, t, x, y) in
        [(0.0, 0.0, 132.0, 20.0), (7.0, 0.0, 196.0, 24.0), (7.0, 5.0, 190.0, 120.0), (0.0, 5.0, 130.0, 116.0)]
    {
        gl.tex_coord4(s, t, 0.0, 1.0);
        gl.vertex2(x, y);
    }
    gl.end();
}

/// Texture swizzles (GL_EXT_texture_swizzle) on RGBA, luminance-alpha and
/// red-green images, filtered linearly across a swizzled border colour, under
/// MODULATE with blending (so every channel shows).
pub fn texture_swizzle(gl: &mut dyn Gl) {
    ortho_2d(gl, 160.0, 120.0);
    gl.viewport(0, 0, 160, 120);
    gl.clear_color(0.2, 0.3, 0.4, 1.0);
    gl.clear(CLEAR);
    gl.enable(Capability::Blend);
    gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
    gl.enable(Capability::Texture(0));
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_MODULATE as f32]);
    let swizzles = [
        [GL_BLUE, GL_GREEN, GL_RED, GL_ALPHA],
        [GL_ALPHA, GL_ZERO, GL_ONE, GL_RED],
        [GL_GREEN, GL_GREEN, GL_GREEN, GL_ONE],
        [GL_RED, GL_ONE, GL_ZERO, GL_BLUE],
    ];
    for (row, format) in [GL_RGBA, GL_LUMINANCE_ALPHA, GL_RG8].into_iter().enumerate() {
        for (col, swizzle) in swizzles.iter().enumerate() {
            let name = gl.gen_texture();
            gl.bind_texture(GL_TEXTURE_2D, name);
            gl.tex_image_2d(
                GL_TEXTURE_2D,
                0,
                format as i32,
                4,
                4,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                &pattern(4, 4, row as u32 + 7),
            );
            params(gl, GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_BORDER);
            gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, &[0.9, 0.2, 0.6, 0.8]);
            gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, &swizzle.map(|e| e as f32));
            let (x, y) = (col as f32 * 40.0 + 2.0, row as f32 * 40.0 + 2.0);
            gl.color4(0.9, 1.0, 0.8, 0.9);
            gl.begin(PrimitiveMode::Quads);
            for (s, t, dx, dy) in
                [(-0.3, -0.3, 0.0, 0.0), (1.3, -0.3, 36.0, 0.0), (1.3, 1.3, 36.0, 36.0), (-0.3, 1.3, 0.0, 36.0)]
            {
                gl.tex_coord4(s, t, 0.0, 1.0);
                gl.vertex2(x + dx, y + dy);
            }
            gl.end();
        }
    }
}

/// A mipmapped cube map, each level of each face its own colour: an
/// environment-mapped sphere (trilinear, so the level of detail of every quad
/// shows, including quads whose pixels lie on different faces), and small
/// face-on quads as piglit's cubemap test draws them (nearest mipmap).
pub fn cube_map_mipmapped(gl: &mut dyn Gl) {
    gl.viewport(0, 0, 160, 160);
    perspective(gl, 45.0, 1.0, 1.0, 10.0);
    gl.clear(CLEAR);
    let name = gl.gen_texture();
    gl.bind_texture(GL_TEXTURE_CUBE_MAP, name);
    for face in 0..6u32 {
        for (level, size) in [16usize, 8, 4, 2, 1].into_iter().enumerate() {
            let mut data = pattern(size, size, face * 5 + level as u32);
            for px in data.chunks_mut(4) {
                px[(face % 3) as usize] = 40 * face as u8 + 30;
                px[((face + 1) % 3) as usize] = 50 * level as u8;
            }
            let target = GL_TEXTURE_CUBE_MAP_POSITIVE_X + face;
            gl.tex_image_2d(
                target,
                level as i32,
                GL_RGB as i32,
                size as i32,
                size as i32,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                &data,
            );
        }
    }
    environment_mapped_sphere(gl, GL_LINEAR_MIPMAP_LINEAR, [-0.6, 0.5, -5.0], [35.0, 1.0, 0.5, 0.0], (0.9, 20, 14));
    // Face-on quads of 16, 8, 5 and 4 pixels at odd and even positions.
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &[GL_NEAREST_MIPMAP_NEAREST as f32]);
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, &[GL_NEAREST as f32]);
    ortho_2d(gl, 160.0, 160.0);
    let faces: [[[f32; 3]; 4]; 2] = [
        [[1.0, -1.0, 1.0], [1.0, -1.0, -1.0], [1.0, 1.0, -1.0], [1.0, 1.0, 1.0]],
        [[-1.0, -1.0, -1.0], [1.0, -1.0, -1.0], [1.0, 1.0, -1.0], [-1.0, 1.0, -1.0]],
    ];
    let mut x = 85.0;
    for (k, size) in [16.0f32, 8.0, 5.0, 4.0].into_iter().enumerate() {
        for (f, corners) in faces.iter().enumerate() {
            let (x0, y0) = (x + (k % 2) as f32, 10.0 + f as f32 * 40.0 + k as f32);
            gl.begin(PrimitiveMode::Quads);
            for (c, (dx, dy)) in corners.iter().zip([(0.0, 0.0), (size, 0.0), (size, size), (0.0, size)]) {
                gl.tex_coord4(c[0], c[1], c[2], 1.0);
                gl.vertex2(x0 + dx, y0 + dy);
            }
            gl.end();
        }
        x += size + 3.0;
    }
}

/// A cube map left at its default wrap (`GL_REPEAT`) and under the others,
/// linear, drawn face-on with directions reaching past each face's edges:
/// llvmpipe samples every cube map as `CLAMP_TO_EDGE` in s and t whatever
/// the object says (softpipe honours `GL_REPEAT`, blending across the face).
pub fn cube_map_wraps(gl: &mut dyn Gl) {
    gl.viewport(0, 0, 160, 160);
    gl.clear(CLEAR);
    let name = gl.gen_texture();
    gl.bind_texture(GL_TEXTURE_CUBE_MAP, name);
    for face in 0..6u32 {
        let data = pattern(8, 8, face * 7 + 2);
        let target = GL_TEXTURE_CUBE_MAP_POSITIVE_X + face;
        gl.tex_image_2d(target, 0, GL_RGBA as i32, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, &data);
    }
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &[GL_LINEAR as f32]);
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BORDER_COLOR, &[1.0, 0.0, 1.0, 1.0]);
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32]);
    gl.enable(Capability::Texture(2));
    ortho_2d(gl, 160.0, 160.0);
    // Five wraps across, two faces down (+Z, then −X); each quad's directions
    // run across the whole face (to within 0.005 of its edges, clear of the
    // ties between faces), so its outer half texel shows the wrap.
    let wraps = [0, GL_CLAMP_TO_EDGE, GL_CLAMP, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT];
    for (k, wrap) in wraps.into_iter().enumerate() {
        if wrap != 0 {
            gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, &[wrap as f32]);
            gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, &[wrap as f32]);
        }
        for face in 0..2 {
            let (x0, y0, size) = (4.0 + 31.0 * k as f32, 10.0 + 70.0 * face as f32, 28.0);
            gl.begin(PrimitiveMode::Quads);
            for (u, v) in [(-0.995f32, -0.995f32), (0.995, -0.995), (0.995, 0.995), (-0.995, 0.995)] {
                let direction = if face == 0 { [u, v, 1.0] } else { [-1.0, v, u] };
                gl.tex_coord4(direction[0], direction[1], direction[2], 1.0);
                gl.vertex2(x0 + (u + 1.0) / 2.0 * size, y0 + (v + 1.0) / 2.0 * size);
            }
            gl.end();
        }
    }
}

/// A 3D texture (GL 1.2): slices through an 8×8×4 volume at several r,
/// nearest and linear, under each wrap mode of r; then a mipmapped 16×16×8
/// volume on a perspective floor whose r runs with depth (trilinear).
pub fn texture_3d(gl: &mut dyn Gl) {
    ortho_2d(gl, 200.0, 200.0);
    gl.viewport(0, 0, 200, 200);
    gl.clear(CLEAR);
    let volume = gl.gen_texture();
    gl.bind_texture(GL_TEXTURE_3D, volume);
    gl.tex_image_3d(GL_TEXTURE_3D, 0, GL_RGBA8 as i32, [8, 8, 4], GL_RGBA, GL_UNSIGNED_BYTE, &pattern(8, 32, 3));
    gl.enable(Capability::Texture(3));
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32]);
    let wraps = [GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP, GL_MIRRORED_REPEAT];
    for (row, &wrap) in wraps.iter().enumerate() {
        for (col, filter) in [GL_NEAREST, GL_LINEAR, GL_LINEAR, GL_NEAREST, GL_LINEAR].into_iter().enumerate() {
            gl.tex_parameter(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, &[filter as f32]);
            gl.tex_parameter(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, &[filter as f32]);
            for pname in [GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R] {
                gl.tex_parameter(GL_TEXTURE_3D, pname, &[wrap as f32]);
            }
            let (x, y) = (col as f32 * 40.0, row as f32 * 25.0);
            // r from below 0 to past 1 across the columns, and across each quad.
            let r0 = -0.4 + col as f32 * 0.37;
            gl.begin(PrimitiveMode::Quads);
            for (vx, vy, s, t, r) in [
                (0.0, 0.0, -0.2, -0.1, r0),
                (38.0, 0.0, 1.3, -0.1, r0 + 0.3),
                (38.0, 23.0, 1.3, 1.2, r0 + 0.6),
                (0.0, 23.0, -0.2, 1.2, r0),
            ] {
                gl.tex_coord4(s, t, r, 1.0);
                gl.vertex2(x + vx, y + vy);
            }
            gl.end();
        }
    }
    let mipmapped = gl.gen_texture();
    gl.bind_texture(GL_TEXTURE_3D, mipmapped);
    let (mut w, mut h, mut d, mut level) = (16, 16, 8, 0);
    loop {
        gl.tex_image_3d(
            GL_TEXTURE_3D,
            level,
            GL_RGBA as i32,
            [w, h, d],
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            &pattern(w as usize, (h * d) as usize, level as u32 + 7),
        );
        if w == 1 && h == 1 && d == 1 {
            break;
        }
        (w, h, d, level) = ((w / 2).max(1), (h / 2).max(1), (d / 2).max(1), level + 1);
    }
    gl.tex_parameter(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, &[GL_LINEAR_MIPMAP_LINEAR as f32]);
    gl.tex_parameter(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, &[GL_LINEAR as f32]);
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_MODULATE as f32]);
    gl.viewport(0, 100, 200, 100);
    perspective(gl, 60.0, 2.0, 0.5, 40.0);
    gl.color4(0.9, 1.0, 0.8, 1.0);
    gl.begin(PrimitiveMode::Quads);
    for (x, z, s, t, r) in [
        (-6.0, -1.0, 0.0, 0.0, 0.0),
        (6.0, -1.0, 4.0, 0.0, 0.0),
        (6.0, -30.0, 4.0, 8.0, 3.0),
        (-6.0, -30.0, 0.0, 8.0, 3.0),
    ] {
        gl.tex_coord4(s, t, r, 1.0);
        gl.vertex3(x, -1.5, z);
    }
    gl.end();
}

/// Render to texture through a framebuffer object (GL_EXT_framebuffer_object):
/// the lecture's lit sphere drawn into a 64×64 texture with its own depth
/// renderbuffer, then that texture on two quads of the window (one in
/// perspective), linear and repeated, with a window-drawn square before and
/// after so both framebuffers are switched between.
pub fn render_to_texture(gl: &mut dyn Gl) {
    gl.clear_color(0.1, 0.1, 0.2, 1.0);
    gl.clear(CLEAR);
    let tex = gl.gen_texture();
    gl.bind_texture(GL_TEXTURE_2D, tex);
    gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_RGBA8 as i32, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, &[0; 64 * 64 * 4]);
    gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &[GL_LINEAR as f32]);
    gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &[GL_LINEAR as f32]);
    let fbo = gl.gen_framebuffer();
    gl.bind_framebuffer(GL_FRAMEBUFFER, fbo);
    gl.framebuffer_texture_2d(GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    gl.attach_new_renderbuffer(GL_DEPTH_ATTACHMENT, GL_DEPTH_COMPONENT24, 64, 64);
    gl.viewport(0, 0, 64, 64);
    lecture_light_setup(gl, 50.0);
    gl.clear_color(0.9, 0.8, 0.2, 1.0);
    gl.matrix_mode(MatrixMode::Projection);
    gl.load_identity();
    gl.ortho(-1.2, 1.2, -1.2, 1.2, -10.0, 10.0);
    gl.matrix_mode(MatrixMode::Modelview);
    gl.load_identity();
    gl.clear(CLEAR);
    solid_sphere(gl, 1.0, 20, 16);
    gl.bind_framebuffer(GL_FRAMEBUFFER, 0);
    gl.disable(Capability::Lighting);
    gl.disable(Capability::DepthTest);
    ortho_2d(gl, 160.0, 160.0);
    gl.viewport(0, 0, 160, 160);
    gl.color3(0.2, 0.9, 0.4);
    gl.begin(PrimitiveMode::Quads);
    for (x, y) in [(2.0, 2.0), (30.0, 2.0), (30.0, 30.0), (2.0, 30.0)] {
        gl.vertex2(x, y);
    }
    gl.end();
    gl.enable(Capability::Texture(0));
    gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32]);
    tex_quad(gl, (40.0, 10.0, 150.0, 70.0), (0.0, 0.0, 2.0, 1.0));
    gl.viewport(0, 80, 160, 80);
    perspective(gl, 50.0, 2.0, 0.5, 20.0);
    gl.begin(PrimitiveMode::Quads);
    for (x, z, s, t) in [(-2.0, -2.0, 0.0, 0.0), (2.0, -2.0, 1.0, 0.0), (2.0, -9.0, 1.0, 1.0), (-2.0, -9.0, 0.0, 1.0)] {
        gl.tex_coord4(s, t, 0.0, 1.0);
        gl.vertex3(x, -1.0, z);
    }
    gl.end();
}
