//! GLU quadrics (libGLU `quad.c`): cylinders, disks, partial disks and spheres,
//! emitted command for command — the same `float` caches filled from `double`
//! angles, the same primitive order, normals and texture coordinates.

use super::PI;
use crate::gl::Gl;
use crate::state::enums::PrimitiveMode;

/// GLU's cache size: at most 239 slices (and stacks).
const CACHE_SIZE: i32 = 240;

/// `GLU_SMOOTH`, `GLU_FLAT`, `GLU_NONE`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Normals {
    /// One normal per vertex.
    Smooth,
    /// One normal per facet.
    Flat,
    /// No normals.
    None,
}

/// `GLU_FILL`, `GLU_LINE`, `GLU_SILHOUETTE`, `GLU_POINT`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawStyle {
    /// Filled polygons.
    Fill,
    /// Lines.
    Line,
    /// Outline lines only.
    Silhouette,
    /// Points.
    Point,
}

/// A quadric's rendering state (`gluNewQuadric` defaults).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quadric {
    /// `gluQuadricNormals`.
    pub normals: Normals,
    /// `gluQuadricTexture`.
    pub texture: bool,
    /// `gluQuadricOrientation`: `GLU_INSIDE` when true.
    pub inside: bool,
    /// `gluQuadricDrawStyle`.
    pub style: DrawStyle,
}

impl Default for Quadric {
    fn default() -> Self {
        Quadric { normals: Normals::Smooth, texture: false, inside: false, style: DrawStyle::Fill }
    }
}

/// A quadric call with bad parameters (`GLU_INVALID_VALUE`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InvalidValue;

fn sin32(a: f32) -> f32 {
    (a as f64).sin() as f32
}

fn cos32(a: f32) -> f32 {
    (a as f64).cos() as f32
}

/// `glTexCoord2f(a, b)` where GLU computes `a` and `b` in `double`.
fn tex(gl: &mut dyn Gl, q: &Quadric, s: f64, t: f64) {
    if q.texture {
        gl.tex_coord4(s as f32, t as f32, 0.0, 1.0);
    }
}

/// `1 - (float) i / n` in `float`.
fn one_minus(i: i32, n: i32) -> f64 {
    (1.0 - i as f32 / n as f32) as f64
}

fn frac(i: i32, n: i32) -> f64 {
    (i as f32 / n as f32) as f64
}

impl Quadric {
    fn normal(&self, gl: &mut dyn Gl, x: f32, y: f32, z: f32) {
        gl.normal3(x, y, z);
    }

    /// `gluCylinder`.
    pub fn cylinder(
        &self,
        gl: &mut dyn Gl,
        base: f64,
        top: f64,
        height: f64,
        slices: i32,
        stacks: i32,
    ) -> Result<(), InvalidValue> {
        let slices = slices.min(CACHE_SIZE - 1);
        if slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0 {
            return Err(InvalidValue);
        }
        let delta_radius = (base - top) as f32;
        let length = ((delta_radius * delta_radius) as f64 + height * height).sqrt() as f32;
        if length == 0.0 {
            return Err(InvalidValue);
        }
        let need2 = self.normals == Normals::Smooth || (self.normals == Normals::Flat && self.style == DrawStyle::Line);
        let need3 = self.normals == Normals::Flat && self.style != DrawStyle::Point;
        let z_normal = delta_radius / length;
        let xy_ratio = (height / length as f64) as f32;
        let n = slices as usize + 1;
        let (mut sin1, mut cos1) = (vec![0.0f32; n], vec![0.0f32; n]);
        let (mut sin2, mut cos2) = (vec![0.0f32; n], vec![0.0f32; n]);
        let (mut sin3, mut cos3) = (vec![0.0f32; n], vec![0.0f32; n]);
        let sign = if self.inside { -1.0f32 } else { 1.0 };
        for i in 0..slices as usize {
            let angle = (2.0 * PI * i as f64 / slices as f64) as f32;
            if need2 {
                sin2[i] = ((sign * xy_ratio) as f64 * (angle as f64).sin()) as f32;
                cos2[i] = ((sign * xy_ratio) as f64 * (angle as f64).cos()) as f32;
            }
            sin1[i] = sin32(angle);
            cos1[i] = cos32(angle);
        }
        if need3 {
            for i in 0..slices as usize {
                let angle = (2.0 * PI * (i as f64 - 0.5) / slices as f64) as f32;
                sin3[i] = ((sign * xy_ratio) as f64 * (angle as f64).sin()) as f32;
                cos3[i] = ((sign * xy_ratio) as f64 * (angle as f64).cos()) as f32;
            }
        }
        let s = slices as usize;
        for c in [&mut sin1, &mut cos1, &mut sin2, &mut cos2, &mut sin3, &mut cos3] {
            c[s] = c[0];
        }
        let z_at = |j: i32| (j as f64 * height / stacks as f64) as f32;
        let r_at = |j: i32| (base - (delta_radius * (j as f32 / stacks as f32)) as f64) as f32;
        let side_normal = |gl: &mut dyn Gl, i: usize| match self.normals {
            Normals::Flat => self.normal(gl, sin3[i], cos3[i], z_normal),
            Normals::Smooth => self.normal(gl, sin2[i], cos2[i], z_normal),
            Normals::None => {}
        };
        match self.style {
            DrawStyle::Fill => {
                for j in 0..stacks {
                    let (z_low, z_high) = (z_at(j), z_at(j + 1));
                    let (r_low, r_high) = (r_at(j), r_at(j + 1));
                    gl.begin(PrimitiveMode::QuadStrip);
                    for i in 0..=s {
                        side_normal(gl, i);
                        let low = |gl: &mut dyn Gl| {
                            tex(gl, self, one_minus(i as i32, slices), frac(j, stacks));
                            gl.vertex3(r_low * sin1[i], r_low * cos1[i], z_low);
                        };
                        let high = |gl: &mut dyn Gl| {
                            tex(gl, self, one_minus(i as i32, slices), frac(j + 1, stacks));
                            gl.vertex3(r_high * sin1[i], r_high * cos1[i], z_high);
                        };
                        if self.inside {
                            high(gl);
                            low(gl);
                        } else {
                            low(gl);
                            high(gl);
                        }
                    }
                    gl.end();
                }
            }
            DrawStyle::Point => {
                gl.begin(PrimitiveMode::Points);
                for i in 0..s {
                    if self.normals != Normals::None {
                        self.normal(gl, sin2[i], cos2[i], z_normal);
                    }
                    for j in 0..=stacks {
                        let r = r_at(j);
                        tex(gl, self, one_minus(i as i32, slices), frac(j, stacks));
                        gl.vertex3(r * sin1[i], r * cos1[i], z_at(j));
                    }
                }
                gl.end();
            }
            DrawStyle::Line | DrawStyle::Silhouette => {
                let rings: Vec<i32> = if self.style == DrawStyle::Line {
                    (1..stacks).chain([0, stacks]).collect()
                } else {
                    vec![0, stacks]
                };
                for j in rings {
                    let (z, r) = (z_at(j), r_at(j));
                    gl.begin(PrimitiveMode::LineStrip);
                    for i in 0..=s {
                        side_normal(gl, i);
                        tex(gl, self, one_minus(i as i32, slices), frac(j, stacks));
                        gl.vertex3(r * sin1[i], r * cos1[i], z);
                    }
                    gl.end();
                }
                for i in 0..s {
                    if self.normals != Normals::None {
                        self.normal(gl, sin2[i], cos2[i], 0.0);
                    }
                    gl.begin(PrimitiveMode::LineStrip);
                    for j in 0..=stacks {
                        let r = r_at(j);
                        tex(gl, self, one_minus(i as i32, slices), frac(j, stacks));
                        gl.vertex3(r * sin1[i], r * cos1[i], z_at(j));
                    }
                    gl.end();
                }
            }
        }
        Ok(())
    }

    /// `gluDisk`.
    pub fn disk(&self, gl: &mut dyn Gl, inner: f64, outer: f64, slices: i32, loops: i32) -> Result<(), InvalidValue> {
        self.partial_disk(gl, inner, outer, slices, loops, 0.0, 360.0)
    }

    /// `gluPartialDisk`.
    #[allow(clippy::too_many_arguments)]
    pub fn partial_disk(
        &self,
        gl: &mut dyn Gl,
        inner: f64,
        outer: f64,
        slices: i32,
        loops: i32,
        mut start: f64,
        mut sweep: f64,
    ) -> Result<(), InvalidValue> {
        let slices = slices.min(CACHE_SIZE - 1);
        if slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer {
            return Err(InvalidValue);
        }
        if !(-360.0..=360.0).contains(&sweep) {
            sweep = 360.0;
        }
        if sweep < 0.0 {
            start += sweep;
            sweep = -sweep;
        }
        let s = slices as usize;
        let slices2 = if sweep == 360.0 { s } else { s + 1 };
        let delta_radius = (outer - inner) as f32;
        let angle_offset = (start / 180.0 * PI) as f32;
        let (mut sin1, mut cos1) = (vec![0.0f32; s + 1], vec![0.0f32; s + 1]);
        for i in 0..=s {
            let angle = (angle_offset as f64 + ((PI * sweep) / 180.0) * i as f64 / slices as f64) as f32;
            sin1[i] = sin32(angle);
            cos1[i] = cos32(angle);
        }
        if sweep == 360.0 {
            sin1[s] = sin1[0];
            cos1[s] = cos1[0];
        }
        if self.normals != Normals::None {
            self.normal(gl, 0.0, 0.0, if self.inside { -1.0 } else { 1.0 });
        }
        let r_at = |j: i32| (outer - (delta_radius * (j as f32 / loops as f32)) as f64) as f32;
        let tex_at = |r: f32| if self.texture { (r as f64 / outer / 2.0) as f32 } else { 0.0 };
        let ring_vertex = |gl: &mut dyn Gl, r: f32, t: f32, i: usize| {
            tex(gl, self, (t * sin1[i]) as f64 + 0.5, (t * cos1[i]) as f64 + 0.5);
            gl.vertex3(r * sin1[i], r * cos1[i], 0.0);
        };
        match self.style {
            DrawStyle::Fill => {
                let finish = if inner == 0.0 {
                    gl.begin(PrimitiveMode::TriangleFan);
                    tex(gl, self, 0.5, 0.5);
                    gl.vertex3(0.0, 0.0, 0.0);
                    let r = r_at(loops - 1);
                    let t = tex_at(r);
                    if self.inside {
                        (0..=s).for_each(|i| ring_vertex(gl, r, t, i));
                    } else {
                        (0..=s).rev().for_each(|i| ring_vertex(gl, r, t, i));
                    }
                    gl.end();
                    loops - 1
                } else {
                    loops
                };
                for j in 0..finish {
                    let (r_low, r_high) = (r_at(j), r_at(j + 1));
                    let (t_low, t_high) = (tex_at(r_low), tex_at(r_high));
                    gl.begin(PrimitiveMode::QuadStrip);
                    for i in 0..=s {
                        if self.inside {
                            ring_vertex(gl, r_high, t_high, i);
                            ring_vertex(gl, r_low, t_low, i);
                        } else {
                            ring_vertex(gl, r_low, t_low, i);
                            ring_vertex(gl, r_high, t_high, i);
                        }
                    }
                    gl.end();
                }
            }
            DrawStyle::Point => {
                gl.begin(PrimitiveMode::Points);
                for i in 0..slices2 {
                    for j in 0..=loops {
                        let r = r_at(j);
                        ring_vertex(gl, r, tex_at(r), i);
                    }
                }
                gl.end();
            }
            DrawStyle::Line if inner == outer => {
                gl.begin(PrimitiveMode::LineStrip);
                for i in 0..=s {
                    tex(gl, self, (sin1[i] / 2.0) as f64 + 0.5, (cos1[i] / 2.0) as f64 + 0.5);
                    gl.vertex3((inner * sin1[i] as f64) as f32, (inner * cos1[i] as f64) as f32, 0.0);
                }
                gl.end();
            }
            DrawStyle::Line => {
                for j in 0..=loops {
                    let r = r_at(j);
                    let t = tex_at(r);
                    gl.begin(PrimitiveMode::LineStrip);
                    (0..=s).for_each(|i| ring_vertex(gl, r, t, i));
                    gl.end();
                }
                for i in 0..slices2 {
                    gl.begin(PrimitiveMode::LineStrip);
                    for j in 0..=loops {
                        let r = r_at(j);
                        ring_vertex(gl, r, tex_at(r), i);
                    }
                    gl.end();
                }
            }
            DrawStyle::Silhouette => {
                if sweep < 360.0 {
                    for i in [0, s] {
                        gl.begin(PrimitiveMode::LineStrip);
                        for j in 0..=loops {
                            let r = r_at(j);
                            ring_vertex(gl, r, tex_at(r), i);
                        }
                        gl.end();
                    }
                }
                for j in [0, loops] {
                    let r = r_at(j);
                    let t = tex_at(r);
                    gl.begin(PrimitiveMode::LineStrip);
                    (0..=s).for_each(|i| ring_vertex(gl, r, t, i));
                    gl.end();
                    if inner == outer {
                        break;
                    }
                }
            }
        }
        Ok(())
    }

    /// `gluSphere`.
    pub fn sphere(&self, gl: &mut dyn Gl, radius: f64, slices: i32, stacks: i32) -> Result<(), InvalidValue> {
        let slices = slices.min(CACHE_SIZE - 1);
        let stacks = stacks.min(CACHE_SIZE - 1);
        if slices < 2 || stacks < 1 || radius < 0.0 {
            return Err(InvalidValue);
        }
        let need2 = self.normals == Normals::Smooth || (self.normals == Normals::Flat && self.style == DrawStyle::Line);
        let need3 = self.normals == Normals::Flat && self.style != DrawStyle::Point;
        let (s, t) = (slices as usize, stacks as usize);
        // GLU's caches are fixed arrays of CACHE_SIZE; reads past what it filled
        // (a quirk for some parameter combinations) see zeros here.
        let z = vec![0.0f32; CACHE_SIZE as usize + 1];
        let (mut sin1a, mut cos1a, mut sin2a, mut cos2a, mut sin3a, mut cos3a) =
            (z.clone(), z.clone(), z.clone(), z.clone(), z.clone(), z.clone());
        let (mut sin1b, mut cos1b, mut sin2b, mut cos2b, mut sin3b, mut cos3b) =
            (z.clone(), z.clone(), z.clone(), z.clone(), z.clone(), z);
        let sign = if self.inside { -1.0f32 } else { 1.0 };
        for i in 0..s {
            let angle = (2.0 * PI * i as f64 / slices as f64) as f32;
            sin1a[i] = sin32(angle);
            cos1a[i] = cos32(angle);
            if need2 {
                sin2a[i] = sin1a[i];
                cos2a[i] = cos1a[i];
            }
        }
        for j in 0..=t {
            let angle = (PI * j as f64 / stacks as f64) as f32;
            if need2 {
                sin2b[j] = sign * sin32(angle);
                cos2b[j] = sign * cos32(angle);
            }
            sin1b[j] = (radius * (angle as f64).sin()) as f32;
            cos1b[j] = (radius * (angle as f64).cos()) as f32;
        }
        sin1b[0] = 0.0;
        sin1b[t] = 0.0;
        if need3 {
            for i in 0..s {
                let angle = (2.0 * PI * (i as f64 - 0.5) / slices as f64) as f32;
                sin3a[i] = sin32(angle);
                cos3a[i] = cos32(angle);
            }
            for j in 0..=t {
                let angle = (PI * (j as f64 - 0.5) / stacks as f64) as f32;
                sin3b[j] = sign * sin32(angle);
                cos3b[j] = sign * cos32(angle);
            }
        }
        sin1a[s] = sin1a[0];
        cos1a[s] = cos1a[0];
        if need2 {
            sin2a[s] = sin2a[0];
            cos2a[s] = cos2a[0];
        }
        if need3 {
            sin3a[s] = sin3a[0];
            cos3a[s] = cos3a[0];
        }
        let tc = |gl: &mut dyn Gl, i: usize, j: usize| {
            tex(gl, self, one_minus(i as i32, slices), one_minus(j as i32, stacks))
        };
        match self.style {
            DrawStyle::Fill => {
                let (start, finish) = if !self.texture {
                    // The poles as triangle fans.
                    for pole in [0usize, 1] {
                        let (ring, st3) = if pole == 0 { (1, 1) } else { (t - 1, t) };
                        let sintemp2 = sin1b[ring];
                        let z_high = cos1b[ring];
                        let (sintemp3, costemp3) = match self.normals {
                            Normals::Flat => (sin3b[st3], cos3b[st3]),
                            Normals::Smooth => {
                                let k = if pole == 0 { 0 } else { t };
                                self.normal(gl, sin2a[k] * sin2b[k], cos2a[k] * sin2b[k], cos2b[k]);
                                (sin2b[ring], cos2b[ring])
                            }
                            Normals::None => (0.0, 0.0),
                        };
                        gl.begin(PrimitiveMode::TriangleFan);
                        gl.vertex3(0.0, 0.0, if pole == 0 { radius as f32 } else { -radius as f32 });
                        // Walking down (i = slices..0) is the outside order at the top
                        // and the inside order at the bottom.
                        let downward = (pole == 0) != self.inside;
                        let order: Vec<usize> = if downward { (0..=s).rev().collect() } else { (0..=s).collect() };
                        for i in order {
                            match self.normals {
                                Normals::Smooth => self.normal(gl, sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3),
                                Normals::Flat if downward => {
                                    if i != s {
                                        self.normal(gl, sin3a[i + 1] * sintemp3, cos3a[i + 1] * sintemp3, costemp3);
                                    }
                                }
                                Normals::Flat => self.normal(gl, sin3a[i] * sintemp3, cos3a[i] * sintemp3, costemp3),
                                Normals::None => {}
                            }
                            gl.vertex3(sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high);
                        }
                        gl.end();
                    }
                    (1, t - 1)
                } else {
                    (0, t)
                };
                for j in start..finish {
                    let (z_low, z_high) = (cos1b[j], cos1b[j + 1]);
                    let (sintemp1, sintemp2) = (sin1b[j], sin1b[j + 1]);
                    let (mut sintemp3, mut costemp3, mut sintemp4, mut costemp4) = (0.0, 0.0, 0.0, 0.0);
                    match self.normals {
                        Normals::Flat => (sintemp4, costemp4) = (sin3b[j + 1], cos3b[j + 1]),
                        Normals::Smooth if !self.inside => {
                            (sintemp3, costemp3, sintemp4, costemp4) = (sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j])
                        }
                        Normals::Smooth => {
                            (sintemp3, costemp3, sintemp4, costemp4) = (sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1])
                        }
                        Normals::None => {}
                    }
                    gl.begin(PrimitiveMode::QuadStrip);
                    for i in 0..=s {
                        if self.normals == Normals::Smooth {
                            self.normal(gl, sin2a[i] * sintemp3, cos2a[i] * sintemp3, costemp3);
                        }
                        if self.inside {
                            tc(gl, i, j);
                            gl.vertex3(sintemp1 * sin1a[i], sintemp1 * cos1a[i], z_low);
                        } else {
                            tc(gl, i, j + 1);
                            gl.vertex3(sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high);
                        }
                        match self.normals {
                            Normals::Smooth => self.normal(gl, sin2a[i] * sintemp4, cos2a[i] * sintemp4, costemp4),
                            Normals::Flat => self.normal(gl, sin3a[i] * sintemp4, cos3a[i] * sintemp4, costemp4),
                            Normals::None => {}
                        }
                        if self.inside {
                            tc(gl, i, j + 1);
                            gl.vertex3(sintemp2 * sin1a[i], sintemp2 * cos1a[i], z_high);
                        } else {
                            tc(gl, i, j);
                            gl.vertex3(sintemp1 * sin1a[i], sintemp1 * cos1a[i], z_low);
                        }
                    }
                    gl.end();
                }
            }
            DrawStyle::Point => {
                gl.begin(PrimitiveMode::Points);
                for j in 0..=t {
                    let (sintemp1, costemp1) = (sin1b[j], cos1b[j]);
                    let (sintemp2, costemp2) = (sin2b[j], cos2b[j]);
                    for i in 0..s {
                        if self.normals != Normals::None {
                            self.normal(gl, sin2a[i] * sintemp2, cos2a[i] * sintemp2, costemp2);
                        }
                        tc(gl, i, j);
                        gl.vertex3(sintemp1 * sin1a[i], sintemp1 * cos1a[i], costemp1);
                    }
                }
                gl.end();
            }
            DrawStyle::Line | DrawStyle::Silhouette => {
                for j in 1..t {
                    let (sintemp1, costemp1) = (sin1b[j], cos1b[j]);
                    let (sintemp2, costemp2) = (sin2b[j], cos2b[j]);
                    gl.begin(PrimitiveMode::LineStrip);
                    for i in 0..=s {
                        match self.normals {
                            Normals::Flat => self.normal(gl, sin3a[i] * sintemp2, cos3a[i] * sintemp2, costemp2),
                            Normals::Smooth => self.normal(gl, sin2a[i] * sintemp2, cos2a[i] * sintemp2, costemp2),
                            Normals::None => {}
                        }
                        tc(gl, i, j);
                        gl.vertex3(sintemp1 * sin1a[i], sintemp1 * cos1a[i], costemp1);
                    }
                    gl.end();
                }
                for i in 0..s {
                    let (sintemp1, costemp1) = (sin1a[i], cos1a[i]);
                    let (sintemp2, costemp2) = (sin2a[i], cos2a[i]);
                    gl.begin(PrimitiveMode::LineStrip);
                    for j in 0..=t {
                        match self.normals {
                            Normals::Flat => self.normal(gl, sintemp2 * sin3b[j], costemp2 * sin3b[j], cos3b[j]),
                            Normals::Smooth => self.normal(gl, sintemp2 * sin2b[j], costemp2 * sin2b[j], cos2b[j]),
                            Normals::None => {}
                        }
                        tc(gl, i, j);
                        gl.vertex3(sintemp1 * sin1b[j], costemp1 * sin1b[j], cos1b[j]);
                    }
                    gl.end();
                }
            }
        }
        Ok(())
    }
}
