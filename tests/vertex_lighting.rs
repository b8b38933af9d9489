//! The vertex stage's lit colours, bit for bit against Mesa's: each
//! configuration lights 10,000 points drawn at pixel centres into an OSMesa
//! context with a `GL_FLOAT` colour buffer, so Mesa's per-vertex colours are
//! read back unquantized and compared with gerel's `f32` results exactly.

use gerel::enums::*;
use gerel::reference::osmesa::OsMesa;
use gerel::tnl::{VertexIn, light_vertices};
use gerel::{Context, Gl};

const N: usize = 100;

fn normal_at(x: usize, y: usize) -> [f32; 3] {
    let a = x as f32 * 0.063 - 0.2;
    let b = y as f32 * 0.031 - 1.55;
    [a.cos() * b.cos(), a.sin() * b.cos(), b.sin().abs() + 0.05]
}

fn position_at(x: usize, y: usize) -> [f32; 4] {
    [x as f32 + 0.5, y as f32 + 0.5, (x as f32 - 50.0) * 0.05 + (y as f32) * 0.01, 1.0]
}

/// The projection `ortho(0..N) · MV⁻¹`, so points land on pixel centres
/// whatever the modelview a configuration sets for its lighting.
fn projection_undoing(mv: &[f32; 16]) -> [f32; 16] {
    let m: Vec<f64> = mv.iter().map(|&v| v as f64).collect();
    let inv = invert4(&m);
    let n = N as f64;
    let mut ortho = [0.0f64; 16];
    ortho[0] = 2.0 / n;
    ortho[5] = 2.0 / n;
    ortho[10] = -0.1;
    ortho[12] = -1.0;
    ortho[13] = -1.0;
    ortho[15] = 1.0;
    let mut p = [0.0f32; 16];
    for c in 0..4 {
        for r in 0..4 {
            p[c * 4 + r] = (0..4).map(|k| ortho[k * 4 + r] * inv[c * 4 + k]).sum::<f64>() as f32;
        }
    }
    p
}

/// Inverse of a column-major 4×4 matrix by Gauss–Jordan elimination.
fn invert4(m: &[f64]) -> Vec<f64> {
    let mut a = [[0.0f64; 8]; 4];
    for r in 0..4 {
        for c in 0..4 {
            a[r][c] = m[c * 4 + r];
        }
        a[r][4 + r] = 1.0;
    }
    for col in 0..4 {
        let pivot = (col..4).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs())).unwrap();
        a.swap(col, pivot);
        let d = a[col][col];
        for v in a[col].iter_mut() {
            *v /= d;
        }
        let pivot_row = a[col];
        for (r, row) in a.iter_mut().enumerate() {
            if r != col {
                let f = row[col];
                for (v, p) in row.iter_mut().zip(pivot_row) {
                    *v -= f * p;
                }
            }
        }
    }
    let mut out = vec![0.0; 16];
    for r in 0..4 {
        for c in 0..4 {
            out[c * 4 + r] = a[r][4 + c];
        }
    }
    out
}

fn draw_points(gl: &mut dyn Gl, color: [f32; 4], projection: &[f32; 16]) {
    gl.matrix_mode(MatrixMode::Projection);
    gl.load_matrix(projection);
    gl.matrix_mode(MatrixMode::Modelview);
    gl.viewport(0, 0, N as i32, N as i32);
    gl.color4(color[0], color[1], color[2], color[3]);
    gl.begin(PrimitiveMode::Points);
    for y in 0..N {
        for x in 0..N {
            let n = normal_at(x, y);
            let p = position_at(x, y);
            gl.normal3(n[0], n[1], n[2]);
            gl.vertex3(p[0], p[1], p[2]);
        }
    }
    gl.end();
}

fn setup_common(gl: &mut dyn Gl) {
    gl.matrix_mode(MatrixMode::Modelview);
    gl.load_identity();
    gl.enable(Capability::Lighting);
    gl.enable(Capability::Light(0));
}

type Config = (&'static str, fn(&mut dyn Gl));

fn configs() -> Vec<Config> {
    vec![
        ("directional", |gl| gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0])),
        ("directional specular 50", |gl| {
            gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
            gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
            gl.material(Face::Front, MaterialParam::Shininess, &[50.0]);
        }),
        ("shininess 0 with specular", |gl| {
            gl.material(Face::Front, MaterialParam::Specular, &[0.7, 0.7, 0.7, 1.0]);
        }),
        ("shininess 128", |gl| {
            gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
            gl.material(Face::Front, MaterialParam::Shininess, &[128.0]);
        }),
        ("point light 2,4,6", |gl| {
            gl.light(0, LightParam::Position, &[2.0, 4.0, 6.0, 1.0]);
            gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
            gl.material(Face::Front, MaterialParam::Shininess, &[30.0]);
        }),
        ("attenuated point light", |gl| {
            gl.light(0, LightParam::Position, &[60.0, 40.0, 30.0, 1.0]);
            gl.light(0, LightParam::ConstantAttenuation, &[0.5]);
            gl.light(0, LightParam::LinearAttenuation, &[0.01]);
            gl.light(0, LightParam::QuadraticAttenuation, &[0.0004]);
            gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
            gl.material(Face::Front, MaterialParam::Shininess, &[10.0]);
        }),
        ("attenuated, shininess 0", |gl| {
            gl.light(0, LightParam::Position, &[60.0, 40.0, 30.0, 1.0]);
            gl.light(0, LightParam::LinearAttenuation, &[0.02]);
            gl.material(Face::Front, MaterialParam::Specular, &[0.5, 0.5, 0.5, 1.0]);
        }),
        ("spot light", |gl| {
            gl.light(0, LightParam::Position, &[50.0, 50.0, 40.0, 1.0]);
            gl.light(0, LightParam::SpotDirection, &[0.1, -0.2, -1.0]);
            gl.light(0, LightParam::SpotCutoff, &[40.0]);
            gl.light(0, LightParam::SpotExponent, &[12.0]);
        }),
        ("directional spot", |gl| {
            gl.light(0, LightParam::Position, &[0.2, 0.3, 1.0, 0.0]);
            gl.light(0, LightParam::SpotCutoff, &[60.0]);
            gl.light(0, LightParam::SpotExponent, &[2.0]);
        }),
        ("local viewer", |gl| {
            gl.light_model(LightModelParam::LocalViewer, &[1.0]);
            gl.light(0, LightParam::Position, &[1.0, 2.0, 1.0, 0.0]);
            gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
            gl.material(Face::Front, MaterialParam::Shininess, &[40.0]);
        }),
        ("separate specular, two lights", |gl| {
            gl.light_model(LightModelParam::ColorControl, &[gerel::consts::GL_SEPARATE_SPECULAR_COLOR as f32]);
            gl.enable(Capability::Light(1));
            gl.light(1, LightParam::Position, &[-1.0, 0.5, 1.0, 0.0]);
            gl.light(1, LightParam::Diffuse, &[0.8, 0.2, 0.2, 1.0]);
            gl.light(1, LightParam::Specular, &[1.0, 1.0, 0.0, 1.0]);
            gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
            gl.material(Face::Front, MaterialParam::Shininess, &[60.0]);
        }),
        ("three lights, emission, model ambient", |gl| {
            gl.enable(Capability::Light(1));
            gl.enable(Capability::Light(2));
            gl.light(1, LightParam::Position, &[-1.0, 0.5, 1.0, 0.0]);
            gl.light(1, LightParam::Diffuse, &[0.3, 0.2, 0.9, 1.0]);
            gl.light(2, LightParam::Position, &[30.0, 70.0, 20.0, 1.0]);
            gl.light(2, LightParam::Diffuse, &[0.5, 0.5, 0.1, 1.0]);
            gl.light(2, LightParam::Ambient, &[0.1, 0.05, 0.0, 1.0]);
            gl.light_model(LightModelParam::Ambient, &[0.3, 0.1, 0.1, 1.0]);
            gl.material(Face::Front, MaterialParam::Emission, &[0.1, 0.0, 0.2, 1.0]);
        }),
        ("colour material", |gl| {
            gl.enable(Capability::ColorMaterial);
            gl.color_material(Face::Front, ColorMaterialParam::AmbientAndDiffuse);
        }),
        ("normalize under rotation and non-uniform scale", |gl| {
            gl.enable(Capability::Normalize);
            gl.rotate(30.0, 0.2, 0.3, 1.0);
            gl.scale(1.0, 0.6, 0.8);
        }),
        ("rescale normal under uniform scale", |gl| {
            gl.enable(Capability::RescaleNormal);
            gl.light(0, LightParam::Position, &[2.0, 4.0, 6.0, 1.0]);
            gl.scale(0.7, 0.7, 0.7);
        }),
        ("object-space lighting under rotation", |gl| {
            gl.light(0, LightParam::Position, &[1.0, 1.0, 1.0, 0.0]);
            gl.material(Face::Front, MaterialParam::Specular, &[1.0, 1.0, 1.0, 1.0]);
            gl.material(Face::Front, MaterialParam::Shininess, &[20.0]);
            gl.rotate(40.0, 1.0, 1.0, 0.0);
            gl.translate(0.1, 0.0, 0.0);
        }),
    ]
}

#[test]
fn lit_vertex_colours_are_bit_identical_to_mesa() {
    let color = [0.9, 0.6, 0.3, 0.8];
    let mut failures = Vec::new();
    for (name, config) in configs() {
        let mut ctx = Context::new(N, N);
        setup_common(&mut ctx);
        config(&mut ctx);
        let projection = projection_undoing(&ctx.state.transform.modelview.top().m);

        let mut mesa = OsMesa::with_type(N, N, true).unwrap_or_else(|e| panic!("needs Mesa's OSMesa: {e}"));
        setup_common(&mut *mesa);
        config(&mut *mesa);
        draw_points(&mut *mesa, color, &projection);
        let theirs = mesa.read_rgba_f32();

        ctx.color4(color[0], color[1], color[2], color[3]);
        let vertices: Vec<VertexIn> = (0..N * N)
            .map(|i| VertexIn {
                position: position_at(i % N, i / N),
                normal: normal_at(i % N, i / N),
                color,
                ..VertexIn::with_current(&ctx.state.current)
            })
            .collect();
        let ours = light_vertices(&ctx.state, &vertices);
        let mut differing = 0;
        let mut worst = 0.0f32;
        for (i, lit) in ours.iter().enumerate() {
            let mut c = lit.front;
            if ctx.state.lighting.model.separate_specular {
                for (v, s) in c.iter_mut().zip(lit.front_spec).take(3) {
                    *v = (*v + s).min(1.0);
                }
            }
            let m = &theirs[i * 4..i * 4 + 4];
            if c[..] != m[..] {
                differing += 1;
                worst = worst.max(c.iter().zip(m).map(|(a, b)| (a - b).abs()).fold(0.0, f32::max));
            }
        }
        println!("{name:<48} {differing:>5} of {} differ (largest {worst:e})", N * N);
        if differing > 0 {
            failures.push(name);
        }
    }
    assert!(failures.is_empty(), "configurations whose vertex colours differ from Mesa's: {failures:?}");
}
