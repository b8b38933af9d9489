//! 4×4 matrices and matrix stacks, computed in `f32` exactly as Mesa's
//! `math/m_matrix.c` computes them (same products, same summation order, same
//! choice of inverse by the matrix's kind), because the normals and light
//! positions derived from them decide lit pixels bit for bit.

/// Column-major 4×4 matrix of `f32`, as OpenGL stores it.
pub type M4 = [f32; 16];

/// The identity matrix.
pub const IDENTITY: M4 = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];

/// What is known about a matrix's shape, accumulated as Mesa's `MAT_FLAG_*` are.
mod flag {
    pub const GENERAL: u32 = 0x1;
    pub const ROTATION: u32 = 0x2;
    pub const TRANSLATION: u32 = 0x4;
    pub const UNIFORM_SCALE: u32 = 0x8;
    pub const GENERAL_SCALE: u32 = 0x10;
    pub const GENERAL_3D: u32 = 0x20;
    pub const PERSPECTIVE: u32 = 0x40;
    pub const SINGULAR: u32 = 0x80;
    pub const GEOMETRY: u32 =
        GENERAL | ROTATION | TRANSLATION | UNIFORM_SCALE | GENERAL_SCALE | GENERAL_3D | PERSPECTIVE | SINGULAR;
    pub const ANGLE_PRESERVING: u32 = ROTATION | TRANSLATION | UNIFORM_SCALE;
    pub const LENGTH_PRESERVING: u32 = ROTATION | TRANSLATION;
    pub const THREE_D: u32 = ROTATION | TRANSLATION | UNIFORM_SCALE | GENERAL_SCALE | GENERAL_3D;
}

/// Only flags within `allowed` are set (Mesa's `TEST_MAT_FLAGS`).
fn only(flags: u32, allowed: u32) -> bool {
    flag::GEOMETRY & !allowed & flags == 0
}

/// Matrix kind, which selects the inverse routine (Mesa's `GLmatrixtype`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    General,
    Identity,
    ThreeDNoRot,
    Perspective,
    TwoD,
    TwoDNoRot,
    ThreeD,
}

/// A matrix with the shape flags Mesa keeps beside it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Matrix {
    /// The elements, column-major.
    pub m: M4,
    flags: u32,
    /// Flags must be recomputed from the elements (after a load or a general multiply).
    flags_from_scratch: bool,
}

impl Default for Matrix {
    fn default() -> Self {
        Matrix::identity()
    }
}

#[inline]
fn at(m: &M4, row: usize, col: usize) -> f32 {
    m[col * 4 + row]
}

/// `a * b`, all 16 terms (Mesa's `matmul4`).
fn matmul4(a: &M4, b: &M4) -> M4 {
    let mut p = [0.0f32; 16];
    for i in 0..4 {
        let (ai0, ai1, ai2, ai3) = (at(a, i, 0), at(a, i, 1), at(a, i, 2), at(a, i, 3));
        for j in 0..4 {
            p[j * 4 + i] = ai0 * at(b, 0, j) + ai1 * at(b, 1, j) + ai2 * at(b, 2, j) + ai3 * at(b, 3, j);
        }
    }
    p
}

/// `a * b` for two affine matrices (Mesa's `matmul34`): the bottom row is skipped.
fn matmul34(a: &M4, b: &M4) -> M4 {
    let mut p = [0.0f32; 16];
    for i in 0..3 {
        let (ai0, ai1, ai2, ai3) = (at(a, i, 0), at(a, i, 1), at(a, i, 2), at(a, i, 3));
        for j in 0..3 {
            p[j * 4 + i] = ai0 * at(b, 0, j) + ai1 * at(b, 1, j) + ai2 * at(b, 2, j);
        }
        p[12 + i] = ai0 * at(b, 0, 3) + ai1 * at(b, 1, 3) + ai2 * at(b, 2, 3) + ai3;
    }
    p[15] = 1.0;
    p
}

impl Matrix {
    /// The identity.
    pub fn identity() -> Self {
        Matrix { m: IDENTITY, flags: 0, flags_from_scratch: false }
    }

    /// A matrix loaded from 16 column-major values (`glLoadMatrix`).
    pub fn from_cols(m: M4) -> Self {
        Matrix { m, flags: flag::GENERAL, flags_from_scratch: true }
    }

    /// `self * other`, choosing the product Mesa chooses for the joined flags.
    pub fn mul(&self, other: &Matrix) -> Matrix {
        let flags = self.flags | other.flags;
        let m = if only(flags, flag::THREE_D) { matmul34(&self.m, &other.m) } else { matmul4(&self.m, &other.m) };
        Matrix { m, flags, flags_from_scratch: self.flags_from_scratch || other.flags_from_scratch }
    }

    fn mult_with_flags(&mut self, m: &M4, flags: u32) {
        self.flags |= flags;
        self.m = if only(self.flags, flag::THREE_D) { matmul34(&self.m, m) } else { matmul4(&self.m, m) };
    }

    /// `glMultMatrix`: a general multiply, flags recomputed later.
    pub fn mult_general(&mut self, m: &M4) {
        self.flags |= flag::GENERAL;
        self.flags_from_scratch = true;
        self.m = matmul4(&self.m, m);
    }

    /// `glRotatef` (Mesa's `_math_matrix_rotate`, with its axis-aligned fast paths).
    pub fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        let radians = (angle as f64 * std::f64::consts::PI / 180.0) as f32;
        let (s, c) = (radians.sin(), radians.cos());
        let mut m = IDENTITY;
        let set = |m: &mut M4, r: usize, col: usize, v: f32| m[col * 4 + r] = v;
        let mut optimized = false;
        if x == 0.0 {
            if y == 0.0 {
                if z != 0.0 {
                    optimized = true;
                    set(&mut m, 0, 0, c);
                    set(&mut m, 1, 1, c);
                    let sz = if z < 0.0 { s } else { -s };
                    set(&mut m, 0, 1, sz);
                    set(&mut m, 1, 0, -sz);
                }
            } else if z == 0.0 {
                optimized = true;
                set(&mut m, 0, 0, c);
                set(&mut m, 2, 2, c);
                let sy = if y < 0.0 { -s } else { s };
                set(&mut m, 0, 2, sy);
                set(&mut m, 2, 0, -sy);
            }
        } else if y == 0.0 && z == 0.0 {
            optimized = true;
            set(&mut m, 1, 1, c);
            set(&mut m, 2, 2, c);
            let sx = if x < 0.0 { s } else { -s };
            set(&mut m, 1, 2, sx);
            set(&mut m, 2, 1, -sx);
        }
        if !optimized {
            let mag = (x * x + y * y + z * z).sqrt();
            if mag <= 1.0e-4 || mag.is_nan() {
                return; // no rotation, as Mesa
            }
            let (x, y, z) = (x / mag, y / mag, z / mag);
            let (xx, yy, zz, xy, yz, zx) = (x * x, y * y, z * z, x * y, y * z, z * x);
            let (xs, ys, zs) = (x * s, y * s, z * s);
            let one_c = 1.0 - c;
            set(&mut m, 0, 0, (one_c * xx) + c);
            set(&mut m, 0, 1, (one_c * xy) - zs);
            set(&mut m, 0, 2, (one_c * zx) + ys);
            set(&mut m, 1, 0, (one_c * xy) + zs);
            set(&mut m, 1, 1, (one_c * yy) + c);
            set(&mut m, 1, 2, (one_c * yz) - xs);
            set(&mut m, 2, 0, (one_c * zx) - ys);
            set(&mut m, 2, 1, (one_c * yz) + xs);
            set(&mut m, 2, 2, (one_c * zz) + c);
        }
        self.mult_with_flags(&m, flag::ROTATION);
    }

    /// `glTranslatef`.
    pub fn translate(&mut self, x: f32, y: f32, z: f32) {
        let m = &mut self.m;
        for r in 0..4 {
            m[12 + r] += m[r] * x + m[4 + r] * y + m[8 + r] * z;
        }
        self.flags |= flag::TRANSLATION;
    }

    /// `glScalef`.
    pub fn scale(&mut self, x: f32, y: f32, z: f32) {
        let m = &mut self.m;
        for i in 0..4 {
            m[i] *= x;
            m[4 + i] *= y;
            m[8 + i] *= z;
        }
        if (x - y).abs() < 1e-8 && (x - z).abs() < 1e-8 {
            self.flags |= flag::UNIFORM_SCALE;
        } else {
            self.flags |= flag::GENERAL_SCALE;
        }
    }

    /// `glOrtho`, with the arguments already converted to `f32` as Mesa does.
    pub fn ortho(&mut self, l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) {
        let mut m = [0.0f32; 16];
        m[0] = 2.0 / (r - l);
        m[12] = -(r + l) / (r - l);
        m[5] = 2.0 / (t - b);
        m[13] = -(t + b) / (t - b);
        m[10] = -2.0 / (f - n);
        m[14] = -(f + n) / (f - n);
        m[15] = 1.0;
        self.mult_with_flags(&m, flag::GENERAL_SCALE | flag::TRANSLATION);
    }

    /// `glFrustum`, arguments in `f32` as Mesa does.
    pub fn frustum(&mut self, l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) {
        let mut m = [0.0f32; 16];
        m[0] = (2.0 * n) / (r - l);
        m[5] = (2.0 * n) / (t - b);
        m[8] = (r + l) / (r - l);
        m[9] = (t + b) / (t - b);
        m[10] = -(f + n) / (f - n);
        m[14] = -(2.0 * f * n) / (f - n);
        m[11] = -1.0;
        self.mult_with_flags(&m, flag::PERSPECTIVE);
    }

    /// No rotation, shear or non-uniform scale: lengths are preserved
    /// (Mesa's `_math_matrix_is_length_preserving`).
    pub fn is_length_preserving(&self) -> bool {
        only(self.analysed_flags(), flag::LENGTH_PRESERVING)
    }

    /// The flags after Mesa's analysis (from scratch when they were lost).
    fn analysed_flags(&self) -> u32 {
        if self.flags_from_scratch { analyse_from_scratch(&self.m, self.flags).1 } else { self.flags }
    }

    fn kind(&self) -> (Kind, u32) {
        if self.flags_from_scratch {
            analyse_from_scratch(&self.m, self.flags)
        } else {
            (analyse_from_flags(&self.m, self.flags), self.flags)
        }
    }

    /// The inverse Mesa computes (identity if singular).
    pub fn inverse(&self) -> M4 {
        let (kind, flags) = self.kind();
        let inv = match kind {
            Kind::Identity => Some(IDENTITY),
            Kind::General | Kind::Perspective => invert_general(&self.m),
            Kind::ThreeDNoRot => invert_3d_no_rot(&self.m, flags),
            Kind::TwoDNoRot => invert_2d_no_rot(&self.m, flags),
            Kind::TwoD | Kind::ThreeD => invert_3d(&self.m, flags),
        };
        inv.unwrap_or(IDENTITY)
    }
}

fn analyse_from_flags(m: &M4, flags: u32) -> Kind {
    if only(flags, 0) {
        Kind::Identity
    } else if only(flags, flag::TRANSLATION | flag::UNIFORM_SCALE | flag::GENERAL_SCALE) {
        if m[10] == 1.0 && m[14] == 0.0 { Kind::TwoDNoRot } else { Kind::ThreeDNoRot }
    } else if only(flags, flag::THREE_D) {
        if m[8] == 0.0 && m[9] == 0.0 && m[2] == 0.0 && m[6] == 0.0 && m[10] == 1.0 && m[14] == 0.0 {
            Kind::TwoD
        } else {
            Kind::ThreeD
        }
    } else if m[4] == 0.0
        && m[12] == 0.0
        && m[1] == 0.0
        && m[13] == 0.0
        && m[2] == 0.0
        && m[6] == 0.0
        && m[3] == 0.0
        && m[7] == 0.0
        && m[11] == -1.0
        && m[15] == 0.0
    {
        Kind::Perspective
    } else {
        Kind::General
    }
}

fn analyse_from_scratch(m: &M4, flags: u32) -> (Kind, u32) {
    let zero = |bits: &[usize]| bits.iter().all(|&i| m[i] == 0.0);
    let one = |bits: &[usize]| bits.iter().all(|&i| m[i] == 1.0);
    let sq = |x: f32| x * x;
    let mut flags = flags & !flag::GEOMETRY;
    if !zero(&[12, 13, 14]) {
        flags |= flag::TRANSLATION;
    }
    let bottom_zero = zero(&[3, 7, 11]) && one(&[15]);
    let kind;
    if zero(&[1, 2, 3, 4, 6, 7, 8, 9, 11, 12, 13, 14]) && one(&[0, 5, 10, 15]) {
        kind = Kind::Identity;
    } else if zero(&[4, 8, 1, 9, 2, 6, 14]) && one(&[10]) && bottom_zero {
        kind = Kind::TwoDNoRot;
        if !one(&[0, 5]) {
            flags |= flag::GENERAL_SCALE;
        }
    } else if zero(&[8, 9, 2, 6, 14]) && one(&[10]) && bottom_zero {
        let mm = m[0] * m[0] + m[1] * m[1];
        let m4m4 = m[4] * m[4] + m[5] * m[5];
        let mm4 = m[0] * m[4] + m[1] * m[5];
        kind = Kind::TwoD;
        if sq(mm - 1.0) > sq(1e-6) || sq(m4m4 - 1.0) > sq(1e-6) {
            flags |= flag::GENERAL_SCALE;
        }
        flags |= if sq(mm4) > sq(1e-6) { flag::GENERAL_3D } else { flag::ROTATION };
    } else if zero(&[4, 8, 1, 9, 2, 6]) && bottom_zero {
        kind = Kind::ThreeDNoRot;
        if sq(m[0] - m[5]) < sq(1e-6) && sq(m[0] - m[10]) < sq(1e-6) {
            if sq(m[0] - 1.0) > sq(1e-6) {
                flags |= flag::UNIFORM_SCALE;
            }
        } else {
            flags |= flag::GENERAL_SCALE;
        }
    } else if bottom_zero {
        let dot3 = |a: usize, b: usize| m[a] * m[b] + m[a + 1] * m[b + 1] + m[a + 2] * m[b + 2];
        let (c1, c2, c3, d1) = (dot3(0, 0), dot3(4, 4), dot3(8, 8), dot3(0, 4));
        kind = Kind::ThreeD;
        if sq(c1 - c2) < sq(1e-6) && sq(c1 - c3) < sq(1e-6) {
            if sq(c1 - 1.0) > sq(1e-6) {
                flags |= flag::UNIFORM_SCALE;
            }
        } else {
            flags |= flag::GENERAL_SCALE;
        }
        if sq(d1) < sq(1e-6) {
            let cp =
                [m[1] * m[6] - m[2] * m[5] - m[8], m[2] * m[4] - m[0] * m[6] - m[9], m[0] * m[5] - m[1] * m[4] - m[10]];
            let len2 = cp[0] * cp[0] + cp[1] * cp[1] + cp[2] * cp[2];
            flags |= if len2 < sq(1e-6) { flag::ROTATION } else { flag::GENERAL_3D };
        } else {
            flags |= flag::GENERAL_3D;
        }
    } else if zero(&[4, 12, 1, 13, 2, 6, 3, 7, 15]) && m[11] == -1.0 {
        kind = Kind::Perspective;
        flags |= flag::GENERAL;
    } else {
        kind = Kind::General;
        flags |= flag::GENERAL;
    }
    (kind, flags)
}

/// Mesa's `util_invert_mat4x4` (cofactor expansion in float).
fn invert_general(m: &M4) -> Option<M4> {
    let (inv, det) = adjugate_and_determinant(m);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let det = 1.0 / det;
    Some(inv.map(|v| v * det))
}

/// The cofactor expansion of a column-major 4×4 matrix that Mesa's
/// `util_invert_mat4x4` (in f32) and libGLU's `__gluInvertMatrixd` (in f64)
/// both use, term for term: the adjugate and the determinant. The inverse is
/// the adjugate times `1 / det`; each caller decides which determinants it
/// refuses.
pub fn adjugate_and_determinant<T>(m: &[T; 16]) -> ([T; 16], T)
where
    T: Copy
        + std::ops::Add<Output = T>
        + std::ops::Sub<Output = T>
        + std::ops::Mul<Output = T>
        + std::ops::Neg<Output = T>,
{
    let mut inv = *m; // every entry is overwritten below
    inv[0] =
        m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] + m[13] * m[6] * m[11]
            - m[13] * m[7] * m[10];
    inv[4] =
        -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] - m[12] * m[6] * m[11]
            + m[12] * m[7] * m[10];
    inv[8] =
        m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] + m[12] * m[5] * m[11]
            - m[12] * m[7] * m[9];
    inv[12] =
        -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] - m[12] * m[5] * m[10]
            + m[12] * m[6] * m[9];
    inv[1] =
        -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] - m[13] * m[2] * m[11]
            + m[13] * m[3] * m[10];
    inv[5] =
        m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] + m[12] * m[2] * m[11]
            - m[12] * m[3] * m[10];
    inv[9] =
        -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] - m[12] * m[1] * m[11]
            + m[12] * m[3] * m[9];
    inv[13] =
        m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] + m[12] * m[1] * m[10]
            - m[12] * m[2] * m[9];
    inv[2] =
        m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] + m[13] * m[2] * m[7]
            - m[13] * m[3] * m[6];
    inv[6] =
        -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] - m[12] * m[2] * m[7]
            + m[12] * m[3] * m[6];
    inv[10] =
        m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] + m[12] * m[1] * m[7]
            - m[12] * m[3] * m[5];
    inv[14] =
        -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] - m[12] * m[1] * m[6]
            + m[12] * m[2] * m[5];
    inv[3] =
        -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] - m[9] * m[2] * m[7]
            + m[9] * m[3] * m[6];
    inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] + m[8] * m[2] * m[7]
        - m[8] * m[3] * m[6];
    inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] - m[8] * m[1] * m[7]
        + m[8] * m[3] * m[5];
    inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] + m[8] * m[1] * m[6]
        - m[8] * m[2] * m[5];
    let det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    (inv, det)
}

fn invert_3d_general(m: &M4) -> Option<M4> {
    let a = |r, c| at(m, r, c);
    let (mut pos, mut neg) = (0.0f32, 0.0f32);
    for t in [
        a(0, 0) * a(1, 1) * a(2, 2),
        a(1, 0) * a(2, 1) * a(0, 2),
        a(2, 0) * a(0, 1) * a(1, 2),
        -a(2, 0) * a(1, 1) * a(0, 2),
        -a(1, 0) * a(0, 1) * a(2, 2),
        -a(0, 0) * a(2, 1) * a(1, 2),
    ] {
        if t >= 0.0 { pos += t } else { neg += t }
    }
    let det = pos + neg;
    if det.abs() < 1e-25 || det.is_nan() {
        return None;
    }
    let det = 1.0 / det;
    let mut out = IDENTITY;
    let mut set = |r: usize, c: usize, v: f32| out[c * 4 + r] = v;
    set(0, 0, (a(1, 1) * a(2, 2) - a(2, 1) * a(1, 2)) * det);
    set(0, 1, -(a(0, 1) * a(2, 2) - a(2, 1) * a(0, 2)) * det);
    set(0, 2, (a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2)) * det);
    set(1, 0, -(a(1, 0) * a(2, 2) - a(2, 0) * a(1, 2)) * det);
    set(1, 1, (a(0, 0) * a(2, 2) - a(2, 0) * a(0, 2)) * det);
    set(1, 2, -(a(0, 0) * a(1, 2) - a(1, 0) * a(0, 2)) * det);
    set(2, 0, (a(1, 0) * a(2, 1) - a(2, 0) * a(1, 1)) * det);
    set(2, 1, -(a(0, 0) * a(2, 1) - a(2, 0) * a(0, 1)) * det);
    set(2, 2, (a(0, 0) * a(1, 1) - a(1, 0) * a(0, 1)) * det);
    translation_part(m, &mut out);
    Some(out)
}

fn translation_part(m: &M4, out: &mut M4) {
    for r in 0..3 {
        out[12 + r] = -(at(m, 0, 3) * at(out, r, 0) + at(m, 1, 3) * at(out, r, 1) + at(m, 2, 3) * at(out, r, 2));
    }
}

fn invert_3d(m: &M4, flags: u32) -> Option<M4> {
    if !only(flags, flag::ANGLE_PRESERVING) {
        return invert_3d_general(m);
    }
    let mut out = IDENTITY;
    if flags & flag::UNIFORM_SCALE != 0 {
        let scale = at(m, 0, 0) * at(m, 0, 0) + at(m, 0, 1) * at(m, 0, 1) + at(m, 0, 2) * at(m, 0, 2);
        if scale == 0.0 {
            return None;
        }
        let scale = 1.0 / scale;
        for r in 0..3 {
            for c in 0..3 {
                out[r * 4 + c] = scale * at(m, r, c);
            }
        }
    } else if flags & flag::ROTATION != 0 {
        for r in 0..3 {
            for c in 0..3 {
                out[r * 4 + c] = at(m, r, c);
            }
        }
    } else {
        out[12] = -m[12];
        out[13] = -m[13];
        out[14] = -m[14];
        return Some(out);
    }
    if flags & flag::TRANSLATION != 0 {
        translation_part(m, &mut out);
    }
    Some(out)
}

fn invert_3d_no_rot(m: &M4, flags: u32) -> Option<M4> {
    if m[0] == 0.0 || m[5] == 0.0 || m[10] == 0.0 {
        return None;
    }
    let mut out = IDENTITY;
    out[0] = 1.0 / m[0];
    out[5] = 1.0 / m[5];
    out[10] = 1.0 / m[10];
    if flags & flag::TRANSLATION != 0 {
        out[12] = -(m[12] * out[0]);
        out[13] = -(m[13] * out[5]);
        out[14] = -(m[14] * out[10]);
    }
    Some(out)
}

fn invert_2d_no_rot(m: &M4, flags: u32) -> Option<M4> {
    if m[0] == 0.0 || m[5] == 0.0 {
        return None;
    }
    let mut out = IDENTITY;
    out[0] = 1.0 / m[0];
    out[5] = 1.0 / m[5];
    if flags & flag::TRANSLATION != 0 {
        out[12] = -(m[12] * out[0]);
        out[13] = -(m[13] * out[5]);
    }
    Some(out)
}

/// A matrix stack with Mesa's depth limit.
#[derive(Clone, Debug)]
pub struct MatrixStack {
    stack: Vec<Matrix>,
    max_depth: usize,
}

impl MatrixStack {
    /// A stack holding the identity, at most `max_depth` deep.
    pub fn new(max_depth: usize) -> Self {
        MatrixStack { stack: vec![Matrix::identity()], max_depth }
    }
    /// The current (top) matrix.
    pub fn top(&self) -> &Matrix {
        self.stack.last().expect("a matrix stack is never empty")
    }
    /// The current matrix, for modification.
    pub fn top_mut(&mut self) -> &mut Matrix {
        self.stack.last_mut().expect("a matrix stack is never empty")
    }
    /// Depth, 1 when only the base matrix is there.
    pub fn depth(&self) -> usize {
        self.stack.len()
    }
    /// Largest depth.
    pub fn max_depth(&self) -> usize {
        self.max_depth
    }
    /// `glPushMatrix`; false on overflow.
    pub fn push(&mut self) -> bool {
        if self.stack.len() >= self.max_depth {
            return false;
        }
        let top = *self.top();
        self.stack.push(top);
        true
    }
    /// `glPopMatrix`; false on underflow.
    pub fn pop(&mut self) -> bool {
        if self.stack.len() <= 1 {
            return false;
        }
        self.stack.pop();
        true
    }
}

/// `_mesa_transform_vector`: the row vector `v` times `m`, each component
/// summed left to right — how Mesa carries a plane into another space.
pub fn transform_vector(v: [f32; 4], m: &M4) -> [f32; 4] {
    std::array::from_fn(|j| v[0] * m[4 * j] + v[1] * m[4 * j + 1] + v[2] * m[4 * j + 2] + v[3] * m[4 * j + 3])
}

/// Transform a point by a column-major matrix, summing as Mesa's `TRANSFORM_POINT`.
pub fn transform_point(m: &M4, p: [f32; 4]) -> [f32; 4] {
    let mut q = [0.0; 4];
    for (r, out) in q.iter_mut().enumerate() {
        *out = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r] * p[3];
    }
    q
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &M4, b: &[f64; 16], tol: f64) -> bool {
        a.iter().zip(b.iter()).all(|(x, y)| (*x as f64 - y).abs() <= tol)
    }

    #[test]
    fn rotation_about_z_matches_exact_formula() {
        let mut m = Matrix::identity();
        m.rotate(30.0, 0.0, 0.0, 1.0);
        let (s, c) = (30f64.to_radians().sin(), 30f64.to_radians().cos());
        let exact = [c, s, 0.0, 0.0, -s, c, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        assert!(close(&m.m, &exact, 1e-7));
    }

    #[test]
    fn general_axis_rotation_is_orthonormal() {
        let mut m = Matrix::identity();
        m.rotate(47.0, 1.0, 2.0, 3.0);
        let p = matmul4(&m.m, &m.inverse());
        let id: [f64; 16] = IDENTITY.map(|v| v as f64);
        assert!(close(&p, &id, 1e-6));
    }

    #[test]
    fn inverse_of_each_kind_is_an_inverse() {
        let mut cases = Vec::new();
        let mut a = Matrix::identity();
        a.translate(1.0, 2.0, 3.0);
        cases.push(a);
        let mut b = Matrix::identity();
        b.scale(2.0, 3.0, 4.0);
        b.translate(1.0, -1.0, 0.5);
        cases.push(b);
        let mut c = Matrix::identity();
        c.rotate(33.0, 0.3, 0.5, 0.1);
        c.scale(2.0, 2.0, 2.0);
        c.translate(0.0, 1.0, 5.0);
        cases.push(c);
        let mut d = Matrix::identity();
        d.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        cases.push(d);
        let mut e = Matrix::from_cols([1.0, 2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.5, 0.0, 3.0, 0.0, 1.0, 1.0, 1.0, 1.0]);
        e.scale(1.0, 2.0, 1.0);
        cases.push(e);
        let id: [f64; 16] = IDENTITY.map(|v| v as f64);
        for m in cases {
            assert!(close(&matmul4(&m.m, &m.inverse()), &id, 1e-5), "{m:?}");
        }
    }

    #[test]
    fn singular_matrix_inverts_to_identity() {
        let mut m = Matrix::identity();
        m.scale(0.0, 1.0, 1.0);
        assert_eq!(m.inverse(), IDENTITY);
    }

    #[test]
    fn stack_limits() {
        let mut s = MatrixStack::new(2);
        assert!(s.push());
        assert!(!s.push());
        assert!(s.pop());
        assert!(!s.pop());
    }
}
