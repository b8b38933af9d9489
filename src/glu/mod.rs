//! GLU, as libGLU 9.0 (SGI's code) computes it, written against [`Gl`]:
//! `gluPerspective` in `double`, `gluLookAt` in `float`, the quadrics vertex
//! for vertex with the same caches and the same `float`/`double` mixture, so
//! gerel and Mesa receive identical commands.

pub mod consts;
pub mod mipmap;
pub mod mipmap3d;
pub mod quadric;
pub mod scale;
pub mod tess;

use crate::gl::Gl;

/// GLU's π.
const PI: f64 = std::f64::consts::PI;

/// `gluOrtho2D`.
pub fn ortho_2d(gl: &mut dyn Gl, left: f64, right: f64, bottom: f64, top: f64) {
    gl.ortho(left, right, bottom, top, -1.0, 1.0);
}

/// `gluPerspective`: the matrix in `double`, multiplied with `glMultMatrixd`.
pub fn perspective(gl: &mut dyn Gl, fovy: f64, aspect: f64, z_near: f64, z_far: f64) {
    let radians = fovy / 2.0 * PI / 180.0;
    let delta_z = z_far - z_near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return;
    }
    let cotangent = radians.cos() / sine;
    let mut m = [0.0f64; 16];
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(z_far + z_near) / delta_z;
    m[11] = -1.0;
    m[14] = -2.0 * z_near * z_far / delta_z;
    gl.mult_matrix(&m.map(|v| v as f32));
}

fn normalize_f32(v: &mut [f32; 3]) {
    let r = ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) as f64).sqrt() as f32;
    if r == 0.0 {
        return;
    }
    v.iter_mut().for_each(|c| *c /= r);
}

fn cross_f32(a: &[f32; 3], b: &[f32; 3]) -> [f32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// `gluLookAt`: the basis in `float`, `glMultMatrixf`, then `glTranslated(-eye)`.
#[allow(clippy::too_many_arguments)]
pub fn look_at(gl: &mut dyn Gl, ex: f64, ey: f64, ez: f64, cx: f64, cy: f64, cz: f64, ux: f64, uy: f64, uz: f64) {
    let mut forward = [(cx - ex) as f32, (cy - ey) as f32, (cz - ez) as f32];
    let mut up = [ux as f32, uy as f32, uz as f32];
    normalize_f32(&mut forward);
    let mut side = cross_f32(&forward, &up);
    normalize_f32(&mut side);
    up = cross_f32(&side, &forward);
    let mut m = [0.0f32; 16];
    m[0] = side[0];
    m[4] = side[1];
    m[8] = side[2];
    m[1] = up[0];
    m[5] = up[1];
    m[9] = up[2];
    m[2] = -forward[0];
    m[6] = -forward[1];
    m[10] = -forward[2];
    m[15] = 1.0;
    gl.mult_matrix(&m);
    gl.translate(-ex as f32, -ey as f32, -ez as f32);
}

/// `gluPickMatrix`.
pub fn pick_matrix(gl: &mut dyn Gl, x: f64, y: f64, dx: f64, dy: f64, viewport: [i32; 4]) {
    if dx <= 0.0 || dy <= 0.0 {
        return;
    }
    let [vx, vy, vw, vh] = viewport.map(|v| v as f64);
    gl.translate(((vw - 2.0 * (x - vx)) / dx) as f32, ((vh - 2.0 * (y - vy)) / dy) as f32, 0.0);
    gl.scale((vw / dx) as f32, (vh / dy) as f32, 1.0);
}

fn mult_matrix_vec(m: &[f64; 16], v: [f64; 4]) -> [f64; 4] {
    std::array::from_fn(|i| v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i])
}

fn mult_matrices(a: &[f64; 16], b: &[f64; 16]) -> [f64; 16] {
    std::array::from_fn(|k| {
        let (i, j) = (k / 4, k % 4);
        a[i * 4] * b[j] + a[i * 4 + 1] * b[4 + j] + a[i * 4 + 2] * b[8 + j] + a[i * 4 + 3] * b[12 + j]
    })
}

/// libGLU's `__gluInvertMatrixd` (cofactors, then one division).
fn invert(m: &[f64; 16]) -> Option<[f64; 16]> {
    let (inv, det) = crate::state::matrix::adjugate_and_determinant(m);
    if det == 0.0 {
        return None;
    }
    let det = 1.0 / det;
    Some(inv.map(|v| v * det))
}

/// `gluProject`: window coordinates of an object point, or `None`.
pub fn project(obj: [f64; 3], model: &[f64; 16], proj: &[f64; 16], viewport: [i32; 4]) -> Option<[f64; 3]> {
    let eye = mult_matrix_vec(model, [obj[0], obj[1], obj[2], 1.0]);
    let mut c = mult_matrix_vec(proj, eye);
    if c[3] == 0.0 {
        return None;
    }
    for k in 0..3 {
        c[k] /= c[3];
        c[k] = c[k] * 0.5 + 0.5;
    }
    Some([c[0] * viewport[2] as f64 + viewport[0] as f64, c[1] * viewport[3] as f64 + viewport[1] as f64, c[2]])
}

/// `gluUnProject`: object coordinates of a window point, or `None`.
pub fn un_project(win: [f64; 3], model: &[f64; 16], proj: &[f64; 16], viewport: [i32; 4]) -> Option<[f64; 3]> {
    let out = un_project_clip([win[0], win[1], win[2], 1.0], model, proj, viewport)?;
    Some([out[0] / out[3], out[1] / out[3], out[2] / out[3]])
}

/// `gluUnProject4`: window x, y, depth (within `near`..`far`) and clip w back
/// to homogeneous object coordinates — not divided by w, as libGLU leaves them.
pub fn un_project4(
    win: [f64; 4],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: [i32; 4],
    near: f64,
    far: f64,
) -> Option<[f64; 4]> {
    un_project_clip([win[0], win[1], (win[2] - near) / (far - near), win[3]], model, proj, viewport)
}

/// Window x, y and depth in 0..1 (with w) through the inverse of
/// projection × modelview; `None` when it is singular or w comes out 0.
fn un_project_clip(win: [f64; 4], model: &[f64; 16], proj: &[f64; 16], viewport: [i32; 4]) -> Option<[f64; 4]> {
    let m = invert(&mult_matrices(model, proj))?;
    let mut v = win;
    v[0] = (v[0] - viewport[0] as f64) / viewport[2] as f64;
    v[1] = (v[1] - viewport[1] as f64) / viewport[3] as f64;
    for c in v.iter_mut().take(3) {
        *c = *c * 2.0 - 1.0;
    }
    let out = mult_matrix_vec(&m, v);
    (out[3] != 0.0).then_some(out)
}

/// `gluErrorString`: GL and GLU error names as libGLU spells them.
pub fn error_string(code: u32) -> Option<&'static str> {
    Some(match code {
        0 => "no error\0",
        0x0500 => "invalid enumerant\0",
        0x0501 => "invalid value\0",
        0x0502 => "invalid operation\0",
        0x0503 => "stack overflow\0",
        0x0504 => "stack underflow\0",
        0x0505 => "out of memory\0",
        0x0506 => "invalid framebuffer operation\0",
        100900 => "invalid enumerant\0",
        100901 => "invalid value\0",
        100902 => "out of memory\0",
        100903 => "incompatible gl version\0",
        100904 => "invalid operation\0",
        GLU_NURBS_ERROR1..=GLU_NURBS_ERROR37 => NURBS_ERRORS[(code - GLU_NURBS_ERROR1) as usize],
        GLU_TESS_ERROR1..=GLU_TESS_ERROR6 => TESS_ERRORS[(code - GLU_TESS_ERROR1) as usize],
        _ => return None,
    })
}

use consts::{GLU_NURBS_ERROR1, GLU_NURBS_ERROR37, GLU_TESS_ERROR1, GLU_TESS_ERROR6};

/// libGLU's messages for `GLU_TESS_ERROR1` … `6`.
const TESS_ERRORS: [&str; 6] = [
    "gluTessBeginPolygon() must precede a gluTessEndPolygon()\0",
    "gluTessBeginContour() must precede a gluTessEndContour()\0",
    "gluTessEndPolygon() must follow a gluTessBeginPolygon()\0",
    "gluTessEndContour() must follow a gluTessBeginContour()\0",
    "a coordinate is too large\0",
    "need combine callback\0",
];

/// libGLU's messages for `GLU_NURBS_ERROR1` … `37` (its spelling kept).
const NURBS_ERRORS: [&str; 37] = [
    "spline order un-supported\0",
    "too few knots\0",
    "valid knot range is empty\0",
    "decreasing knot sequence knot\0",
    "knot multiplicity greater than order of spline\0",
    "gluEndCurve() must follow gluBeginCurve()\0",
    "gluBeginCurve() must precede gluEndCurve()\0",
    "missing or extra geometric data\0",
    "can't draw piecewise linear trimming curves\0",
    "missing or extra domain data\0",
    "missing or extra domain data\0",
    "gluEndTrim() must precede gluEndSurface()\0",
    "gluBeginSurface() must precede gluEndSurface()\0",
    "curve of improper type passed as trim curve\0",
    "gluBeginSurface() must precede gluBeginTrim()\0",
    "gluEndTrim() must follow gluBeginTrim()\0",
    "gluBeginTrim() must precede gluEndTrim()\0",
    "invalid or missing trim curve\0",
    "gluBeginTrim() must precede gluPwlCurve()\0",
    "piecewise linear trimming curve referenced twice\0",
    "piecewise linear trimming curve and nurbs curve mixed\0",
    "improper usage of trim data type\0",
    "nurbs curve referenced twice\0",
    "nurbs curve and piecewise linear trimming curve mixed\0",
    "nurbs surface referenced twice\0",
    "invalid property\0",
    "gluEndSurface() must follow gluBeginSurface()\0",
    "intersecting or misoriented trim curves\0",
    "intersecting trim curves\0",
    "UNUSED\0",
    "unconnected trim curves\0",
    "unknown knot error\0",
    "negative vertex count encountered\0",
    "negative byte-stride encounteed\0",
    "unknown type descriptor\0",
    "null control point reference\0",
    "duplicate point on piecewise linear trimming curve\0",
];

/// `gluCheckExtension` and `glutExtensionSupported`: `name` is one of the
/// space-separated words of `list` (a prefix of a longer name does not count).
pub fn extension_listed(name: &str, list: &str) -> bool {
    !name.is_empty() && !name.contains(' ') && list.split(' ').any(|w| w == name)
}

/// `gluGetString`: `GLU_VERSION` and `GLU_EXTENSIONS`.
pub fn get_string(name: u32) -> Option<&'static str> {
    match name {
        100800 => Some("1.3\0"),
        100801 => Some("GLU_EXT_object_space_tess GLU_EXT_nurbs_tessellator\0"),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn project_and_unproject_are_inverse() {
        let model = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.5, -0.25, -3.0, 1.0];
        let n = 1.0f64;
        let f = 10.0f64;
        let proj = [
            1.5,
            0.0,
            0.0,
            0.0,
            0.0,
            2.0,
            0.0,
            0.0,
            0.0,
            0.0,
            -(f + n) / (f - n),
            -1.0,
            0.0,
            0.0,
            -2.0 * f * n / (f - n),
            0.0,
        ];
        let vp = [0, 0, 640, 480];
        let w = project([0.3, 0.2, -0.1], &model, &proj, vp).unwrap();
        let o = un_project(w, &model, &proj, vp).unwrap();
        for (a, b) in o.iter().zip([0.3, 0.2, -0.1]) {
            assert!((a - b).abs() < 1e-9);
        }
    }

    #[test]
    fn un_project4_keeps_w_and_maps_the_depth_range() {
        let id = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        // Window (75, 50) in a 100x100 viewport at (25, 0); depth 0.75 within 0.5..1 is NDC 0.
        let o = un_project4([75.0, 50.0, 0.75, 2.0], &id, &id, [25, 0, 100, 100], 0.5, 1.0).unwrap();
        assert_eq!(o, [0.0, 0.0, 0.0, 2.0]);
        assert_eq!(un_project4([0.0; 4], &id, &[0.0; 16], [0, 0, 1, 1], 0.0, 1.0), None);
    }

    #[test]
    fn extensions_match_whole_words_only() {
        let list = "GL_EXT_rescale_normal GL_EXT_separate_specular_color";
        assert!(extension_listed("GL_EXT_rescale_normal", list));
        assert!(!extension_listed("GL_EXT_rescale", list));
        assert!(!extension_listed("", list));
        assert!(!extension_listed("GL_EXT_rescale_normal GL_EXT_separate_specular_color", list));
    }

    #[test]
    fn error_strings() {
        assert_eq!(error_string(0x0501), Some("invalid value\0"));
        assert_eq!(error_string(12345), None);
    }
}
