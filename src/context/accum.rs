//! The accumulation buffer (`glAccum`, `glClearAccum`) of [`Context`], with
//! Mesa's arithmetic (`main/accum.c`): signed 16-bit channels, values
//! scaled by 32767 and truncated toward zero, the colour buffer read as
//! `c · f32(1/255)` and written back rounded half to even; every operation
//! covers the drawable cut by the scissor.

use super::Context;
use crate::consts::*;
use crate::raster::framebuffer::unorm8;
use crate::state::error::GlError;

const INV_255: f32 = (1.0f64 / 255.0) as f32;

/// Mesa's `FLOAT_TO_SHORT`, for the clear value.
fn float_to_short(x: f32) -> i16 {
    (((65535.0f32 * x) as i32 - 1) / 2) as i16
}

/// A C float-to-short cast for the values Mesa's loops produce (C's
/// conversion keeps the low 16 bits of the integer part).
fn to_short(x: f32) -> i16 {
    x as i32 as i16
}

impl Context {
    /// `glClearAccum`.
    pub fn clear_accum(&mut self, r: f32, g: f32, b: f32, a: f32) {
        compile!(self; |c| c.clear_accum(r, g, b, a));
        if self.outside_begin() {
            self.state.raster.clear_accum = [r, g, b, a].map(|v| v.clamp(-1.0, 1.0));
        }
    }

    /// The accumulation part of `glClear`, over `rect` (y-down, half-open).
    pub(super) fn clear_accum_buffer(&mut self, rect: (usize, usize, usize, usize)) {
        let value = self.state.raster.clear_accum.map(float_to_short);
        let fb = &mut self.framebuffer;
        if fb.accum.is_empty() {
            return;
        }
        let (x0, y0, x1, y1) = rect;
        for y in y0..y1 {
            let row = y * fb.width();
            fb.accum[row + x0..row + x1].fill(value);
        }
    }

    /// `glAccum`.
    pub fn accum(&mut self, op: u32, value: f32) {
        compile!(self; |c| c.accum(op, value));
        if !self.outside_begin() {
            return;
        }
        if !matches!(op, GL_ACCUM | GL_LOAD | GL_RETURN | GL_MULT | GL_ADD) {
            return self.error.set(GlError::InvalidEnum);
        }
        // Framebuffer objects have no accumulation buffer.
        if self.framebuffer.accum.is_empty() || self.fbos.draw != 0 || self.fbos.read != self.fbos.draw {
            return self.error.set(GlError::InvalidOperation);
        }
        if !self.rendering() {
            return;
        }
        let region = crate::tnl::draw_region(&self.state, &self.framebuffer);
        if region.x0 >= region.x1 || region.y0 >= region.y1 {
            return;
        }
        let rect = (region.x0 as usize, region.y0 as usize, region.x1 as usize, region.y1 as usize);
        match op {
            GL_ADD if value != 0.0 => {
                let incr = to_short(value * 32767.0);
                self.each_accum(rect, |acc| acc.map(|a| a.wrapping_add(incr)));
            }
            GL_MULT if value != 1.0 => self.each_accum(rect, |acc| acc.map(|a| to_short(a as f32 * value))),
            GL_ACCUM if value != 0.0 => self.accumulate(rect, value, false),
            GL_LOAD => self.accumulate(rect, value, true),
            GL_RETURN => self.accum_return(rect, value),
            _ => {}
        }
    }

    /// Replace each accumulation value in `rect` by `f(value)`.
    fn each_accum(&mut self, rect: (usize, usize, usize, usize), f: impl Fn([i16; 4]) -> [i16; 4]) {
        let (x0, y0, x1, y1) = rect;
        let w = self.framebuffer.width();
        for y in y0..y1 {
            for a in &mut self.framebuffer.accum[y * w + x0..y * w + x1] {
                *a = f(*a);
            }
        }
    }

    /// `GL_LOAD` (`load`) or `GL_ACCUM`: the read buffer's colours times
    /// `value` into (or onto) the accumulation buffer.
    fn accumulate(&mut self, rect: (usize, usize, usize, usize), value: f32, load: bool) {
        self.framebuffer.resolve();
        let front = self.state.raster.read_buffer.plane(self.framebuffer.double_buffered()).unwrap_or(true);
        // The accumulation buffer is taken out while the colours are read.
        let mut accum = std::mem::take(&mut self.framebuffer.accum);
        let colors = self.framebuffer.read_plane(front);
        let scale = value * 32767.0;
        let (x0, y0, x1, y1) = rect;
        let w = self.framebuffer.width();
        for y in y0..y1 {
            for i in y * w + x0..y * w + x1 {
                let add: [i16; 4] = colors[i].map(|c| to_short(c as f32 * INV_255 * scale));
                accum[i] = if load { add } else { std::array::from_fn(|k| accum[i][k].wrapping_add(add[k])) };
            }
        }
        self.framebuffer.accum = accum;
    }

    /// `GL_RETURN`: the accumulation values times `value` into the colour
    /// buffers drawn into, through the colour mask.
    fn accum_return(&mut self, rect: (usize, usize, usize, usize), value: f32) {
        let accum = std::mem::take(&mut self.framebuffer.accum);
        let scale = value / 32767.0;
        let (x0, y0, x1, y1) = rect;
        self.with_draw_buffer(|c| {
            let mask = c.framebuffer.writable(c.state.raster.color_mask);
            let w = c.framebuffer.width();
            for y in y0..y1 {
                let row = y * w + x0..y * w + x1;
                for (p, acc) in c.framebuffer.color[row.clone()].iter_mut().zip(&accum[row]) {
                    for k in 0..4 {
                        if mask[k] {
                            p[k] = unorm8(acc[k] as f32 * scale);
                        }
                    }
                }
            }
        });
        self.framebuffer.accum = accum;
    }
}
