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
    /// What a program's `init` does, once per context before its first frame.
    pub setup: fn(&mut dyn Gl),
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

/// The fragment ladder: a corridor in perspective (floor and ceiling filling
/// the window but for a strip at the horizon, the texture repeated 16 times
/// deep), so nearly every pixel is shaded and a texture is magnified near the
/// eye and minified far from it; each rung one fragment feature on the same
/// corridor (smooth colours, depth test): a filter, two units, `GL_COMBINE`,
/// a cube map, a 3-D texture, and four blended or stencilled layers over it.
/// The textures are made once per context ([`fragment_setup`]), as programs
/// make them in `init`.
pub const FRAGMENT_LADDER: &[&str] = &[
    "frag_0_nearest",
    "frag_1_linear",
    "frag_2_trilinear",
    "frag_3_two_units",
    "frag_4_combine",
    "frag_5_cube_map",
    "frag_6_3d",
    "frag_7_blend",
    "frag_8_stencil",
];

/// Texture names of the fragment ladder.
const CHECKER: u32 = 1;
const LIGHT_MAP: u32 = 2;
const CUBE: u32 = 3;
const VOLUME: u32 = 4;

/// A `size`² RGBA image and its mipmap chain (2×2 box filter), from `texel(i, j)`.
fn mip_chain(size: usize, texel: impl Fn(usize, usize) -> [u8; 4]) -> Vec<(usize, Vec<u8>)> {
    let mut level: Vec<[u8; 4]> = (0..size * size).map(|k| texel(k % size, k / size)).collect();
    let mut chain = vec![(size, level.concat())];
    let mut n = size;
    while n > 1 {
        let half = n / 2;
        level = (0..half * half)
            .map(|k| {
                let (i, j) = (2 * (k % half), 2 * (k / half));
                let quad = [level[j * n + i], level[j * n + i + 1], level[(j + 1) * n + i], level[(j + 1) * n + i + 1]];
                std::array::from_fn(|c| (quad.iter().map(|t| t[c] as u32).sum::<u32>() / 4) as u8)
            })
            .collect();
        n = half;
        chain.push((n, level.concat()));
    }
    chain
}

/// The fragment ladder's textures, made once per context: a 64² checker with coloured cells and a
/// 32² light map (both mipmapped), a 32² cube map with a colour per face,
/// and a 16³ volume; the filters rung `RUNG` samples them with.
fn fragment_setup<const RUNG: usize>(gl: &mut dyn Gl) {
    let checker = mip_chain(64, |i, j| {
        let dark = (i / 8 + j / 8) % 2 == 0;
        if dark { [40, (i * 4) as u8, 90, 255] } else { [230, 200, (j * 4) as u8, 255] }
    });
    let light = mip_chain(32, |i, j| {
        let (x, y) = (i as f32 / 31.0 - 0.5, j as f32 / 31.0 - 0.5);
        let v = (255.0 * (1.0 - 2.0 * (x * x + y * y)).clamp(0.2, 1.0)) as u8;
        [v, v, (v as u32 * 3 / 4) as u8, 255]
    });
    for (name, chain) in [(CHECKER, &checker), (LIGHT_MAP, &light)] {
        gl.bind_texture(GL_TEXTURE_2D, name);
        for (level, (n, data)) in chain.iter().enumerate() {
            let n = *n as i32;
            gl.tex_image_2d(GL_TEXTURE_2D, level as i32, GL_RGBA as i32, n, n, GL_RGBA, GL_UNSIGNED_BYTE, data);
        }
    }
    gl.bind_texture(GL_TEXTURE_CUBE_MAP, CUBE);
    for face in 0..6u32 {
        let data: Vec<u8> = (0..32 * 32)
            .flat_map(|k| {
                let stripe = ((k % 32) / 4 + (k / 32) / 4) % 2 == 0;
                let base = [60 + 30 * face, 220 - 25 * face, 40 * face].map(|v| v as u8);
                if stripe { base } else { base.map(|v| v / 2 + 100) }.into_iter().chain([255])
            })
            .collect();
        gl.tex_image_2d(
            GL_TEXTURE_CUBE_MAP_POSITIVE_X + face,
            0,
            GL_RGBA as i32,
            32,
            32,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            &data,
        );
    }
    gl.tex_parameter(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &[GL_LINEAR as f32]);
    gl.bind_texture(GL_TEXTURE_3D, VOLUME);
    let volume: Vec<u8> = (0..16 * 16 * 16)
        .flat_map(|k: u32| [(k % 16 * 16) as u8, (k / 16 % 16 * 16) as u8, (k / 256 * 16) as u8, 255])
        .collect();
    gl.tex_image_3d(GL_TEXTURE_3D, 0, GL_RGBA as i32, [16, 16, 16], GL_RGBA, GL_UNSIGNED_BYTE, &volume);
    gl.tex_parameter(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, &[GL_LINEAR as f32]);
    let (min, mag) = match RUNG {
        0 => (GL_NEAREST, GL_NEAREST),
        1 | 4 => (GL_LINEAR, GL_LINEAR),
        _ => (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR),
    };
    gl.bind_texture(GL_TEXTURE_2D, CHECKER);
    gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &[min as f32]);
    gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &[mag as f32]);
    gl.bind_texture(GL_TEXTURE_2D, LIGHT_MAP);
    gl.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &[GL_LINEAR as f32]);
}

/// Rung `RUNG` of [`FRAGMENT_LADDER`].
fn fragment<const RUNG: usize>(gl: &mut dyn Gl, (w, h): (usize, usize)) {
    let aspect = w as f64 / h as f64;
    gl.viewport(0, 0, w as i32, h as i32);
    gl.matrix_mode(MatrixMode::Projection);
    gl.load_identity();
    gl.frustum(-aspect, aspect, -1.0, 1.0, 1.0, 60.0);
    gl.matrix_mode(MatrixMode::Modelview);
    gl.load_identity();
    gl.clear_color(0.1, 0.1, 0.15, 1.0);
    gl.shade_model(ShadeModel::Smooth);
    gl.enable(Capability::DepthTest);
    match RUNG {
        0..=4 => {
            gl.bind_texture(GL_TEXTURE_2D, CHECKER);
            gl.enable(Capability::Texture(0));
        }
        5 => {
            gl.bind_texture(GL_TEXTURE_CUBE_MAP, CUBE);
            gl.enable(Capability::Texture(2));
        }
        6 => {
            gl.bind_texture(GL_TEXTURE_3D, VOLUME);
            gl.enable(Capability::Texture(3));
        }
        _ => {}
    }
    if RUNG == 3 {
        gl.active_texture(GL_TEXTURE1);
        gl.bind_texture(GL_TEXTURE_2D, LIGHT_MAP);
        gl.enable(Capability::Texture(0));
        gl.active_texture(GL_TEXTURE0);
    }
    if RUNG == 4 {
        // The texture faded into the primary colour by the constant's alpha.
        gl.tex_env(GL_TEXTURE_ENV_MODE, &[GL_COMBINE as f32]);
        gl.tex_env(GL_COMBINE_RGB, &[GL_INTERPOLATE as f32]);
        gl.tex_env(GL_SOURCE0_RGB, &[GL_TEXTURE as f32]);
        gl.tex_env(GL_SOURCE1_RGB, &[GL_PRIMARY_COLOR as f32]);
        gl.tex_env(GL_SOURCE2_RGB, &[GL_CONSTANT as f32]);
        gl.tex_env(GL_OPERAND2_RGB, &[GL_SRC_ALPHA as f32]);
        gl.tex_env(GL_COMBINE_ALPHA, &[GL_MODULATE as f32]);
        gl.tex_env(GL_TEXTURE_ENV_COLOR, &[0.2, 0.4, 0.6, 0.7]);
    }
    if RUNG == 8 {
        // The corridor marks the stencil; each layer passes where it is at
        // least 1 and counts itself there.
        gl.enable(Capability::StencilTest);
        gl.stencil_func(CompareFunc::Always, 1, 0xff);
        gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Replace);
    }
    gl.clear(CLEAR | GL_STENCIL_BUFFER_BIT);
    corridor(gl, RUNG == 5);
    if RUNG >= 7 {
        if RUNG == 7 {
            gl.enable(Capability::Blend);
            gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
        } else {
            gl.stencil_func(CompareFunc::Lequal, 1, 0xff);
            gl.stencil_op(StencilAction::Keep, StencilAction::Keep, StencilAction::Incr);
        }
        // Four layers just past the near plane, each covering the window.
        for i in 0..4 {
            let z = -1.1 - 0.1 * i as f32;
            let (ex, ey) = (1.5 * aspect as f32, 1.5);
            gl.begin(PrimitiveMode::Quads);
            gl.color4(0.9 - 0.2 * i as f32, 0.3 + 0.15 * i as f32, 0.5, 0.3);
            gl.vertex3(-ex, -ey, z);
            gl.vertex3(ex, -ey, z);
            gl.color4(0.2, 0.8, 0.3 + 0.1 * i as f32, 0.3);
            gl.vertex3(ex, ey, z);
            gl.vertex3(-ex, ey, z);
            gl.end();
        }
    }
    gl.finish();
}

/// The corridor: a floor (y = −1) and a ceiling (y = 1), x in ±8, z from −1
/// to −40, with smooth colours; on unit 0 the texture coordinates (s, t)
/// repeat 4 × 16 with r from 0 to 1 deep into a volume — or, for a cube
/// map (`directions`), are (x, y, z) — and on unit 1 repeat 1 × 4.
fn corridor(gl: &mut dyn Gl, directions: bool) {
    gl.begin(PrimitiveMode::Quads);
    for y in [-1.0f32, 1.0] {
        for (k, (x, z)) in [(-8.0f32, -1.0f32), (8.0, -1.0), (8.0, -40.0), (-8.0, -40.0)].into_iter().enumerate() {
            let (s, t) = ((x + 8.0) / 4.0, (-1.0 - z) / 39.0 * 16.0);
            let shade = if k < 2 { 1.0 } else { 0.4 };
            gl.color4(shade, 0.9 * shade + 0.1 * (y + 1.0), 0.8, 0.6);
            gl.multi_tex_coord(GL_TEXTURE1, [s / 4.0, t / 4.0, 0.0, 1.0]);
            if directions {
                gl.tex_coord4(x, y, z, 1.0);
            } else {
                gl.tex_coord4(s, t, (-1.0 - z) / 39.0, 1.0);
            }
            gl.vertex3(x, y, z);
        }
    }
    gl.end();
}

/// Window coordinates: `glOrtho(0, w, 0, h, -1, 1)`, one unit a pixel.
fn window_ortho(gl: &mut dyn Gl, (w, h): (usize, usize)) {
    gl.viewport(0, 0, w as i32, h as i32);
    gl.matrix_mode(MatrixMode::Projection);
    gl.load_identity();
    gl.ortho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
    gl.matrix_mode(MatrixMode::Modelview);
    gl.load_identity();
}

/// Points of `SIZE` pixels on a grid over the window, each its own colour
/// and depth, depth-tested: 40,000 of one pixel, fewer as they widen (about
/// a fifth of the window covered at every size).
fn points<const SIZE: usize>(gl: &mut dyn Gl, size: (usize, usize)) {
    window_ortho(gl, size);
    gl.clear_color(0.0, 0.0, 0.0, 0.0);
    gl.enable(Capability::DepthTest);
    gl.point_size(SIZE as f32);
    gl.clear(CLEAR);
    let step = 2.5 * SIZE as f32;
    let n = (size.0 as f32 / step) as usize;
    gl.begin(PrimitiveMode::Points);
    for k in 0..n * n {
        let (i, j) = ((k % n) as f32, (k / n) as f32);
        gl.color4(i / n as f32, j / n as f32, 0.5, 1.0);
        gl.vertex3((i + 0.5) * step, (j + 0.5) * step, ((k * 7) % 13) as f32 / 13.0 - 0.5);
    }
    gl.end();
    gl.disable(Capability::DepthTest);
    gl.point_size(1.0);
    gl.finish();
}

/// A 256×256 RGBA image drawn four times with `glDrawPixels`, overlapping,
/// the last with the usual blend.
fn draw_pixels(gl: &mut dyn Gl, size: (usize, usize)) {
    window_ortho(gl, size);
    gl.clear_color(0.1, 0.1, 0.15, 1.0);
    gl.clear(CLEAR);
    let image: Vec<u8> =
        (0..256 * 256).flat_map(|k| [(k % 256) as u8, (k / 256) as u8, ((k * 13) % 251) as u8, 180]).collect();
    for (n, (x, y)) in [(10.0, 10.0), (230.0, 20.0), (30.0, 220.0), (200.0, 200.0)].into_iter().enumerate() {
        if n == 3 {
            gl.enable(Capability::Blend);
            gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
        }
        gl.raster_pos([x, y, 0.0, 1.0]);
        gl.draw_pixels(256, 256, GL_RGBA, GL_UNSIGNED_BYTE, &image);
    }
    gl.disable(Capability::Blend);
    gl.finish();
}

/// Text as GLUT draws it: 3,000 `glBitmap` glyphs of 8×13 (a pattern of
/// each character's own), 60 lines of 50, each line its own colour.
fn bitmap_text(gl: &mut dyn Gl, size: (usize, usize)) {
    window_ortho(gl, size);
    gl.clear_color(0.0, 0.0, 0.0, 0.0);
    gl.clear(CLEAR);
    let glyphs: Vec<[u8; 13]> =
        (0..64u32).map(|c| std::array::from_fn(|r| ((c * 37 + r as u32 * 11) % 255) as u8 | 0x81)).collect();
    for line in 0..60 {
        gl.color4(1.0 - line as f32 / 60.0, 0.8, line as f32 / 60.0, 1.0);
        gl.raster_pos([5.0, 490.0 - 8.0 * line as f32, 0.0, 1.0]);
        for ch in 0..50 {
            gl.bitmap(8, 13, [0.0, 2.0], [9.7, 0.0], &glyphs[(line * 7 + ch) % 64]);
        }
    }
    gl.finish();
}

/// The tessellations of the sweep (slices × stacks), coarse to fine.
pub const SWEEP: &[&str] = &["sweep_8x6", "sweep_16x12", "sweep_32x24", "sweep_64x48", "sweep_128x96", "sweep_256x192"];

/// Every scene, in the table's order.
pub fn all() -> Vec<Scene> {
    let scene = |name, size, draw, ideal_sphere| Scene { name, size, setup: |_| {}, draw, ideal_sphere };
    let fragment_rung = |name, setup, draw| Scene { name, size: (500, 500), setup, draw, ideal_sphere: false };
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
        scene("heavy_2160p", (3840, 2160), lit_sphere::<400, 400>, true),
        scene("fill_2160p", (3840, 2160), fill, false),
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
        scene("points_1", (500, 500), points::<1>, false),
        scene("points_2", (500, 500), points::<2>, false),
        scene("points_3", (500, 500), points::<3>, false),
        scene("points_4", (500, 500), points::<4>, false),
        scene("points_6", (500, 500), points::<6>, false),
        scene("draw_pixels", (500, 500), draw_pixels, false),
        scene("bitmap_text", (500, 500), bitmap_text, false),
        fragment_rung(FRAGMENT_LADDER[0], fragment_setup::<0>, fragment::<0>),
        fragment_rung(FRAGMENT_LADDER[1], fragment_setup::<1>, fragment::<1>),
        fragment_rung(FRAGMENT_LADDER[2], fragment_setup::<2>, fragment::<2>),
        fragment_rung(FRAGMENT_LADDER[3], fragment_setup::<3>, fragment::<3>),
        fragment_rung(FRAGMENT_LADDER[4], fragment_setup::<4>, fragment::<4>),
        fragment_rung(FRAGMENT_LADDER[5], fragment_setup::<5>, fragment::<5>),
        fragment_rung(FRAGMENT_LADDER[6], fragment_setup::<6>, fragment::<6>),
        fragment_rung(FRAGMENT_LADDER[7], fragment_setup::<7>, fragment::<7>),
        fragment_rung(FRAGMENT_LADDER[8], fragment_setup::<8>, fragment::<8>),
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
