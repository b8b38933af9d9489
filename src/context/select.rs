//! Selection and feedback (`glRenderMode`): the name stack, hits from the
//! primitives that survive clipping and culling, and hit records as Mesa's
//! `feedback.c` writes them; feedback's tokens and vertices.
//!
//! Records are kept here and copied into the application's buffer by the C
//! entry point of `glRenderMode` (the buffer's contents are defined only once
//! selection mode is left), so the core never writes through a raw pointer.

use super::Context;
use crate::consts::*;
use crate::state::error::GlError;

/// `GL_MAX_NAME_STACK_DEPTH` (Mesa's).
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// The selection state.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    /// The application's buffer (`glSelectBuffer`): address and size in values.
    pub buffer: (usize, usize),
    /// Values written since selection mode began (those past the size are dropped).
    records: Vec<u32>,
    /// Values that would have been written (more than the size: overflow).
    count: usize,
    hits: u32,
    names: Vec<u32>,
    /// Nearest and farthest window depth hit since the last record.
    hit: Option<(f32, f32)>,
}

impl Selection {
    fn write(&mut self, v: u32) {
        if self.count < self.buffer.1 {
            self.records.push(v);
        }
        self.count += 1;
    }

    /// `write_hit_record`: depths as `(GLuint)(zscale · z)` with zscale the
    /// float nearest 2³² − 1 (a product of 2³² wraps to 0 as x86 converts it).
    fn write_hit_record(&mut self) {
        let Some((min, max)) = self.hit.take() else { return };
        let zscale = u32::MAX as f32;
        self.write(self.names.len() as u32);
        self.write((zscale * min) as i64 as u32);
        self.write((zscale * max) as i64 as u32);
        for i in 0..self.names.len() {
            self.write(self.names[i]);
        }
        self.hits += 1;
    }

    /// A primitive's vertex at window depth `z` is inside the clip volume.
    pub fn hit(&mut self, z: f32) {
        self.hit = Some(match self.hit {
            None => (z, z),
            Some((lo, hi)) => (lo.min(z), hi.max(z)),
        });
    }
}

/// The feedback state.
#[derive(Clone, Debug, Default)]
pub struct Feedback {
    /// The application's buffer (`glFeedbackBuffer`): address and size in values.
    pub buffer: (usize, usize),
    /// `GL_FEEDBACK_BUFFER_TYPE`.
    pub ty: u32,
    layout: Option<crate::tnl::FeedbackLayout>,
    /// Values written since feedback mode began (those past the size dropped).
    values: Vec<f32>,
    count: usize,
}

impl Feedback {
    /// Append values (counted past the end of the buffer, as Mesa counts them).
    pub fn write(&mut self, values: &[f32]) {
        let room = self.buffer.1.saturating_sub(self.values.len());
        self.values.extend_from_slice(&values[..values.len().min(room)]);
        self.count += values.len();
    }

    /// What a vertex carries under the buffer's type.
    pub fn layout(&self) -> crate::tnl::FeedbackLayout {
        self.layout.unwrap_or(crate::tnl::FeedbackLayout { z: false, w: false, color: false, texture: false })
    }
}

/// What leaving a render mode gives back: `glRenderMode`'s value, and the
/// values to copy into the application's buffer at its address.
pub struct RenderModeResult {
    /// Hits (selection) or values (feedback), or -1 when the buffer
    /// overflowed; 0 leaving GL_RENDER.
    pub value: i32,
    /// The application's selection buffer address and the values for it.
    pub records: Option<(usize, Vec<u32>)>,
    /// The application's feedback buffer address and the values for it.
    pub feedback: Option<(usize, Vec<f32>)>,
}

impl Context {
    /// `glSelectBuffer`: `addr` is the buffer's address, kept as a number.
    pub fn select_buffer(&mut self, size: i32, addr: usize) {
        if !self.outside_begin() {
            return;
        }
        if size < 0 {
            return self.error.set(GlError::InvalidValue);
        }
        if self.render_mode == GL_SELECT {
            return self.error.set(GlError::InvalidOperation);
        }
        self.selection.buffer = (addr, size as usize);
    }

    /// `glRenderMode`.
    pub fn set_render_mode(&mut self, mode: u32) -> RenderModeResult {
        let none = RenderModeResult { value: 0, records: None, feedback: None };
        if !self.outside_begin() {
            return none;
        }
        if !matches!(mode, GL_RENDER | GL_SELECT | GL_FEEDBACK) {
            self.error.set(GlError::InvalidEnum);
            return none;
        }
        // As Mesa: entering a mode whose buffer was never given is an error,
        // and the mode is entered all the same.
        if (mode == GL_SELECT && self.selection.buffer.1 == 0) || (mode == GL_FEEDBACK && self.feedback.buffer.1 == 0) {
            self.error.set(GlError::InvalidOperation);
        }
        let mut result = none;
        if self.render_mode == GL_SELECT {
            let s = &mut self.selection;
            s.write_hit_record();
            result.value = if s.count > s.buffer.1 { -1 } else { s.hits as i32 };
            result.records = Some((s.buffer.0, std::mem::take(&mut s.records)));
            (s.count, s.hits) = (0, 0);
            s.names.clear();
        }
        if self.render_mode == GL_FEEDBACK {
            let f = &mut self.feedback;
            result.value = if f.count > f.buffer.1 { -1 } else { f.count as i32 };
            result.feedback = Some((f.buffer.0, std::mem::take(&mut f.values)));
            f.count = 0;
        }
        self.render_mode = mode;
        result
    }

    /// `glFeedbackBuffer`: `addr` is the buffer's address, kept as a number.
    pub fn feedback_buffer(&mut self, size: i32, ty: u32, addr: usize) {
        if !self.outside_begin() {
            return;
        }
        if self.render_mode == GL_FEEDBACK {
            return self.error.set(GlError::InvalidOperation);
        }
        if size < 0 || (addr == 0 && size > 0) {
            return self.error.set(GlError::InvalidValue);
        }
        let layout = |z, w, color, texture| crate::tnl::FeedbackLayout { z, w, color, texture };
        let layout = match ty {
            GL_2D => layout(false, false, false, false),
            GL_3D => layout(true, false, false, false),
            GL_3D_COLOR => layout(true, false, true, false),
            GL_3D_COLOR_TEXTURE => layout(true, false, true, true),
            GL_4D_COLOR_TEXTURE => layout(true, true, true, true),
            _ => return self.error.set(GlError::InvalidEnum),
        };
        self.feedback = Feedback { buffer: (addr, size as usize), ty, layout: Some(layout), ..Default::default() };
    }

    /// `glPassThrough`: a marker in the feedback buffer.
    pub fn pass_through(&mut self, token: f32) {
        compile!(self; |c| c.pass_through(token));
        if self.outside_begin() && self.render_mode == GL_FEEDBACK {
            self.feedback.write(&[GL_PASS_THROUGH_TOKEN as f32, token]);
        }
    }

    /// In feedback mode, a pixel rectangle's or bitmap's token and the raster
    /// position's vertex (when it is valid), as Mesa writes them.
    pub(crate) fn feedback_raster_token(&mut self, token: u32) {
        let rp = self.state.pixel.raster;
        if self.render_mode != GL_FEEDBACK || !rp.valid {
            return;
        }
        let l = self.feedback.layout();
        let mut v = vec![token as f32, rp.window[0], rp.window[1]];
        if l.z {
            v.push(rp.window[2]);
        }
        if l.w {
            v.push(rp.window[3]);
        }
        if l.color {
            v.extend(rp.color);
        }
        if l.texture {
            v.extend(rp.texcoords[0]);
        }
        self.feedback.write(&v);
    }

    /// Name-stack commands act only in selection mode, and first record a
    /// pending hit.
    fn names_command(&mut self) -> bool {
        if !self.outside_begin() || self.render_mode != GL_SELECT {
            return false;
        }
        self.selection.write_hit_record();
        true
    }

    /// `glInitNames`.
    pub fn init_names(&mut self) {
        compile!(self; |c| c.init_names());
        if self.names_command() {
            self.selection.names.clear();
        }
    }

    /// `glPushName`.
    pub fn push_name(&mut self, name: u32) {
        compile!(self; |c| c.push_name(name));
        if self.names_command() {
            if self.selection.names.len() >= MAX_NAME_STACK_DEPTH {
                return self.error.set(GlError::StackOverflow);
            }
            self.selection.names.push(name);
        }
    }

    /// `glPopName`.
    pub fn pop_name(&mut self) {
        compile!(self; |c| c.pop_name());
        if self.names_command() && self.selection.names.pop().is_none() {
            self.error.set(GlError::StackUnderflow);
        }
    }

    /// `glLoadName`.
    pub fn load_name(&mut self, name: u32) {
        compile!(self; |c| c.load_name(name));
        if self.names_command() {
            match self.selection.names.last_mut() {
                Some(top) => *top = name,
                None => self.error.set(GlError::InvalidOperation),
            }
        }
    }

    /// Whether drawing rasterizes (GL_RENDER) or only selects.
    pub(crate) fn rendering(&self) -> bool {
        self.render_mode == GL_RENDER
    }

    /// The selection queries of `glGet`.
    pub(super) fn select_get(&self, pname: u32) -> Option<Vec<f64>> {
        Some(match pname {
            GL_RENDER_MODE => vec![self.render_mode as f64],
            GL_NAME_STACK_DEPTH => vec![self.selection.names.len() as f64],
            GL_MAX_NAME_STACK_DEPTH => vec![MAX_NAME_STACK_DEPTH as f64],
            GL_SELECTION_BUFFER_SIZE => vec![self.selection.buffer.1 as f64],
            GL_FEEDBACK_BUFFER_SIZE => vec![self.feedback.buffer.1 as f64],
            GL_FEEDBACK_BUFFER_TYPE => vec![self.feedback.ty as f64],
            _ => return None,
        })
    }
}
