//! The framebuffer-object commands of [`Context`] (GL_EXT_framebuffer_object,
//! GL_EXT_framebuffer_blit), and the switching of the framebuffer drawn into.
//!
//! `Context::framebuffer` is always the framebuffer drawn into: the window's,
//! or the bound object's images assembled (see [`crate::fbo`]); the window's
//! waits in `Context::window` meanwhile, with its draw and read buffers.

use super::Context;
use crate::consts::*;
use crate::fbo::{Attachment, MAX_RENDERBUFFER_SIZE, MAX_SAMPLES, Point, Renderbuffer, RenderbufferKind};
use crate::raster::framebuffer::Framebuffer;
use crate::state::enums::ColorBuffer;
use crate::state::error::GlError;
use crate::texture::{MAX_TEXTURE_LEVELS, Target, TextureObject};

/// The window's framebuffer and its draw and read buffers, while a
/// framebuffer object is drawn into.
#[derive(Debug)]
pub struct WindowFramebuffer {
    framebuffer: Framebuffer,
    draw_buffer: ColorBuffer,
    read_buffer: ColorBuffer,
}

/// Which bindings a framebuffer target names.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Binding {
    Both,
    Draw,
    Read,
}

impl Context {
    /// The window's framebuffer, whatever is drawn into now.
    pub fn window_framebuffer(&self) -> &Framebuffer {
        self.window.as_ref().map_or(&self.framebuffer, |w| &w.framebuffer)
    }

    /// The window's framebuffer with its samples resolved (what a window
    /// shows and what reading it finds).
    pub fn resolved_window_framebuffer(&mut self) -> &Framebuffer {
        let fb = self.window_framebuffer_mut();
        fb.resolve();
        fb
    }

    /// The same, to change.
    pub fn window_framebuffer_mut(&mut self) -> &mut Framebuffer {
        match self.window.as_mut() {
            Some(w) => &mut w.framebuffer,
            None => &mut self.framebuffer,
        }
    }

    /// The window's draw and read buffers, whatever is drawn into now.
    pub(super) fn set_window_buffers(&mut self, buffer: ColorBuffer) {
        match self.window.as_mut() {
            Some(w) => (w.draw_buffer, w.read_buffer) = (buffer, buffer),
            None => (self.state.raster.draw_buffer, self.state.raster.read_buffer) = (buffer, buffer),
        }
    }

    /// Whether a framebuffer object is drawn into (`draw`) or read from.
    pub(super) fn object_bound(&self, draw: bool) -> bool {
        (if draw { self.fbos.draw } else { self.fbos.read }) != 0
    }

    /// Put what was drawn into the bound framebuffer object back into its
    /// images (before anything reads or changes them).
    pub(crate) fn fbo_flush(&mut self) {
        if self.fbos.draw != 0 && !self.fbo_stale {
            self.fbos.resolve(self.fbos.draw, &self.framebuffer, &mut self.textures);
        }
    }

    /// After a command that changed images: the bound object's are to be
    /// reassembled before the next use.
    pub(crate) fn fbo_changed(&mut self) {
        if self.fbos.draw != 0 {
            self.fbo_stale = true;
        }
    }

    /// Make the framebuffer drawn into current; `false` (with
    /// `GL_INVALID_FRAMEBUFFER_OPERATION`) when it is an incomplete object.
    pub(crate) fn draw_target_ready(&mut self) -> bool {
        if self.fbos.draw == 0 {
            return true;
        }
        if self.fbo_stale {
            self.framebuffer = self.fbos.materialize(self.fbos.draw, &self.textures);
            self.fbo_stale = false;
        }
        if self.fbos.status(self.fbos.draw, &self.textures) != GL_FRAMEBUFFER_COMPLETE {
            self.error.set(GlError::InvalidFramebufferOperation);
            return false;
        }
        true
    }

    /// Run `read` with `Context::framebuffer` being the read framebuffer
    /// (which differs from the draw one only under GL_EXT_framebuffer_blit's
    /// separate bindings); `None` when it is incomplete.
    pub(crate) fn with_read_framebuffer<R>(&mut self, read: impl FnOnce(&mut Self) -> R) -> Option<R> {
        if !self.draw_target_ready_for_read() {
            return None;
        }
        // A multisample framebuffer is read through its resolve.
        self.window_framebuffer_mut().resolve();
        if self.fbos.read == self.fbos.draw {
            self.framebuffer.resolve();
            return Some(read(self));
        }
        self.fbo_flush();
        let source = if self.fbos.read == 0 {
            self.window_framebuffer().clone()
        } else {
            self.fbos.materialize(self.fbos.read, &self.textures)
        };
        let drawn = std::mem::replace(&mut self.framebuffer, source);
        self.framebuffer.resolve();
        let (draw_state, read_state) = (self.state.raster.draw_buffer, self.state.raster.read_buffer);
        self.state.raster.read_buffer = self.read_buffer_of(self.fbos.read);
        let r = read(self);
        self.framebuffer = drawn;
        (self.state.raster.draw_buffer, self.state.raster.read_buffer) = (draw_state, read_state);
        Some(r)
    }

    fn draw_target_ready_for_read(&mut self) -> bool {
        if self.fbos.read != self.fbos.draw {
            let ok = self.fbos.read == 0 || self.fbos.status(self.fbos.read, &self.textures) == GL_FRAMEBUFFER_COMPLETE;
            if !ok {
                self.error.set(GlError::InvalidFramebufferOperation);
            }
            return ok && (self.fbos.draw == 0 || !self.fbo_stale || self.draw_target_ready());
        }
        self.draw_target_ready()
    }

    fn read_buffer_of(&self, name: u32) -> ColorBuffer {
        match name {
            0 => self.window.as_ref().map_or(self.state.raster.read_buffer, |w| w.read_buffer),
            n => self.fbos.framebuffers.get(&n).map_or(ColorBuffer::ColorAttachment0, |f| f.read_buffer),
        }
    }

    /// `glGenFramebuffers` / `glGenRenderbuffers`.
    pub fn gen_fbo_names(&mut self, n: i32, renderbuffers: bool) -> Vec<u32> {
        if n < 0 {
            self.error.set(GlError::InvalidValue);
            return Vec::new();
        }
        self.fbos.generate(n as usize, renderbuffers)
    }

    fn binding(&mut self, target: u32) -> Option<Binding> {
        let b = match target {
            GL_FRAMEBUFFER => Some(Binding::Both),
            GL_DRAW_FRAMEBUFFER => Some(Binding::Draw),
            GL_READ_FRAMEBUFFER => Some(Binding::Read),
            _ => None,
        };
        if b.is_none() {
            self.error.set(GlError::InvalidEnum);
        }
        b
    }

    /// `glBindFramebuffer`: an unused name becomes a new object (as the EXT
    /// entry points allow).
    pub fn bind_framebuffer(&mut self, target: u32, name: u32) {
        if !self.outside_begin() {
            return;
        }
        let Some(binding) = self.binding(target) else { return };
        if name != 0 {
            self.fbos.framebuffers.entry(name).or_default();
            self.fbos.note_name(name, false);
        }
        if binding != Binding::Read {
            self.switch_draw_framebuffer(name);
        }
        if binding != Binding::Draw {
            self.fbos.read = name;
        }
    }

    /// Draw into framebuffer `name` from now on (0: the window's).
    fn switch_draw_framebuffer(&mut self, name: u32) {
        let old = self.fbos.draw;
        if old == name && !self.fbo_stale {
            return;
        }
        self.fbo_flush();
        // Each framebuffer keeps its own draw and read buffers.
        let (draw_buffer, read_buffer) = (self.state.raster.draw_buffer, self.state.raster.read_buffer);
        if old != 0
            && let Some(f) = self.fbos.framebuffers.get_mut(&old)
        {
            (f.draw_buffer, f.read_buffer) = (draw_buffer, read_buffer);
        }
        let assembled = (name != 0).then(|| self.fbos.materialize(name, &self.textures));
        match assembled {
            None => {
                if let Some(w) = self.window.take() {
                    self.framebuffer = w.framebuffer;
                    (self.state.raster.draw_buffer, self.state.raster.read_buffer) = (w.draw_buffer, w.read_buffer);
                }
            }
            Some(fb) => {
                let previous = std::mem::replace(&mut self.framebuffer, fb);
                if old == 0 {
                    self.window = Some(Box::new(WindowFramebuffer { framebuffer: previous, draw_buffer, read_buffer }));
                }
                let f = self.fbos.framebuffers.get(&name).cloned().unwrap_or_default();
                (self.state.raster.draw_buffer, self.state.raster.read_buffer) = (f.draw_buffer, f.read_buffer);
            }
        }
        self.fbos.draw = name;
        self.fbo_stale = false;
    }

    /// `glDeleteFramebuffers`: a bound one is unbound first.
    pub fn delete_framebuffers(&mut self, names: &[u32]) {
        if !self.outside_begin() {
            return;
        }
        for &name in names.iter().filter(|&&n| n != 0) {
            if self.fbos.draw == name {
                self.switch_draw_framebuffer(0);
            }
            if self.fbos.read == name {
                self.fbos.read = 0;
            }
            self.fbos.framebuffers.remove(&name);
        }
    }

    /// `glIsFramebuffer`.
    pub fn is_framebuffer(&mut self, name: u32) -> bool {
        self.outside_begin() && self.fbos.framebuffers.contains_key(&name)
    }

    /// `glCheckFramebufferStatus` (0 with `GL_INVALID_ENUM` for a bad target).
    pub fn check_framebuffer_status(&mut self, target: u32) -> u32 {
        if !self.outside_begin() {
            return 0;
        }
        let Some(b) = self.binding(target) else { return 0 };
        let name = if b == Binding::Read { self.fbos.read } else { self.fbos.draw };
        if name == self.fbos.draw {
            // The draw and read buffers of the bound object are in the context state.
            if let Some(f) = self.fbos.framebuffers.get_mut(&name) {
                (f.draw_buffer, f.read_buffer) = (self.state.raster.draw_buffer, self.state.raster.read_buffer);
            }
        }
        self.fbos.status(name, &self.textures)
    }

    /// The object a framebuffer command changes: the one bound to `target`
    /// (`GL_INVALID_OPERATION` when that is the window's).
    fn target_object(&mut self, target: u32) -> Option<u32> {
        let b = self.binding(target)?;
        let name = if b == Binding::Read { self.fbos.read } else { self.fbos.draw };
        if name == 0 {
            self.error.set(GlError::InvalidOperation);
            return None;
        }
        Some(name)
    }

    /// Attach `a` at `point` of the object bound to `target`.
    fn attach(&mut self, target: u32, point: Point, a: Option<Attachment>) {
        let Some(name) = self.target_object(target) else { return };
        self.fbo_flush();
        if let Some(f) = self.fbos.framebuffers.get_mut(&name) {
            f.set(point, a);
        }
        if name == self.fbos.draw {
            self.fbo_stale = true;
            self.draw_target_ready_quietly();
        }
    }

    /// Reassemble the drawn framebuffer now (sizes follow the attachments).
    fn draw_target_ready_quietly(&mut self) {
        if self.fbos.draw != 0 && self.fbo_stale {
            self.framebuffer = self.fbos.materialize(self.fbos.draw, &self.textures);
            self.fbo_stale = false;
        }
    }

    /// The points an attachment enum names: `GL_DEPTH_STENCIL_ATTACHMENT`
    /// (GL_ARB_framebuffer_object) is the depth and the stencil point both.
    fn attachment_points(&mut self, attachment: u32) -> Option<&'static [Point]> {
        let p: &'static [Point] = match attachment {
            GL_DEPTH_STENCIL_ATTACHMENT => &[Point::Depth, Point::Stencil],
            GL_COLOR_ATTACHMENT0 => &[Point::Color],
            GL_DEPTH_ATTACHMENT => &[Point::Depth],
            GL_STENCIL_ATTACHMENT => &[Point::Stencil],
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        };
        Some(p)
    }

    /// Attach `a` at each of `points` of the object bound to `target`.
    fn attach_all(&mut self, target: u32, points: &[Point], a: Option<Attachment>) {
        for &point in points {
            self.attach(target, point, a);
        }
    }

    /// `glFramebufferTexture1D` / `2D` / `3D`; `textarget` is the image
    /// target (a cube face for cube maps), `dims` which command it was.
    #[allow(clippy::too_many_arguments)]
    pub fn framebuffer_texture(
        &mut self,
        target: u32,
        attachment: u32,
        textarget: u32,
        texture: u32,
        level: i32,
        zoffset: i32,
        dims: usize,
    ) {
        if !self.outside_begin() {
            return;
        }
        let Some(points) = self.attachment_points(attachment) else { return };
        if texture == 0 {
            return self.attach_all(target, points, None);
        }
        let (t, face) = match textarget {
            GL_TEXTURE_1D if dims == 1 => (Target::Texture1D, 0),
            GL_TEXTURE_2D if dims == 2 => (Target::Texture2D, 0),
            GL_TEXTURE_RECTANGLE if dims == 2 => (Target::Rectangle, 0),
            GL_TEXTURE_3D if dims == 3 => (Target::Texture3D, 0),
            f if dims == 2 && (GL_TEXTURE_CUBE_MAP_POSITIVE_X..GL_TEXTURE_CUBE_MAP_POSITIVE_X + 6).contains(&f) => {
                (Target::CubeMap, (f - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize)
            }
            _ => return self.error.set(GlError::InvalidOperation),
        };
        // The texture must exist and belong to that target.
        if self.textures.get(t, texture).is_none() || !self.textures.is_texture(texture) {
            return self.error.set(GlError::InvalidOperation);
        }
        if level < 0 || level as usize >= MAX_TEXTURE_LEVELS || zoffset < 0 {
            return self.error.set(GlError::InvalidValue);
        }
        let a =
            Attachment::Texture { name: texture, target: t, face, level: level as usize, zoffset: zoffset as usize };
        self.attach_all(target, points, Some(a));
    }

    /// `glFramebufferTextureLayer`: layer `layer` of a 3D texture (the only
    /// layered textures gerel has).
    pub fn framebuffer_texture_layer(&mut self, target: u32, attachment: u32, texture: u32, level: i32, layer: i32) {
        if !self.outside_begin() {
            return;
        }
        if texture != 0 && self.textures.get(Target::Texture3D, texture).is_none() {
            let exists = self.textures.is_texture(texture);
            return self.error.set(if exists { GlError::InvalidOperation } else { GlError::InvalidValue });
        }
        self.framebuffer_texture(target, attachment, GL_TEXTURE_3D, texture, level, layer, 3);
    }

    /// `glFramebufferRenderbuffer`.
    pub fn framebuffer_renderbuffer(&mut self, target: u32, attachment: u32, rb_target: u32, renderbuffer: u32) {
        if !self.outside_begin() {
            return;
        }
        let Some(points) = self.attachment_points(attachment) else { return };
        if rb_target != GL_RENDERBUFFER {
            return self.error.set(GlError::InvalidEnum);
        }
        if renderbuffer != 0 && !self.fbos.renderbuffers.contains_key(&renderbuffer) {
            return self.error.set(GlError::InvalidOperation);
        }
        self.attach_all(target, points, (renderbuffer != 0).then_some(Attachment::Renderbuffer(renderbuffer)));
    }

    /// `glGetFramebufferAttachmentParameteriv`.
    pub fn get_framebuffer_attachment_parameter(&mut self, target: u32, attachment: u32, pname: u32) -> Option<i32> {
        let b = self.binding(target)?;
        if (if b == Binding::Read { self.fbos.read } else { self.fbos.draw }) == 0 {
            return self.window_attachment_parameter(attachment, pname);
        }
        let name = self.target_object(target)?;
        let points = self.attachment_points(attachment)?;
        let f = self.fbos.framebuffers.get(&name).cloned().unwrap_or_default();
        let a = f.get(points[0]);
        // Of GL_DEPTH_STENCIL_ATTACHMENT only one image both points share.
        if points.iter().any(|&p| f.get(p) != a) {
            self.error.set(GlError::InvalidOperation);
            return None;
        }
        let sizes = a.and_then(|a| self.fbos.attachment_sizes(a, &self.textures));
        let value = match (pname, a) {
            (GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, None) => GL_NONE as i32,
            (GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, Some(Attachment::Renderbuffer(_))) => GL_RENDERBUFFER as i32,
            (GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, Some(Attachment::Texture { .. })) => GL_TEXTURE as i32,
            (GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, None) => 0,
            (GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, Some(Attachment::Renderbuffer(n))) => n as i32,
            (GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, Some(Attachment::Texture { name, .. })) => name as i32,
            (GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, Some(Attachment::Texture { level, .. })) => level as i32,
            (GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE, Some(Attachment::Texture { target, face, .. })) => {
                if target == Target::CubeMap {
                    (GL_TEXTURE_CUBE_MAP_POSITIVE_X + face as u32) as i32
                } else {
                    0
                }
            }
            // GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER has the same value.
            (GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_3D_ZOFFSET_EXT, Some(Attachment::Texture { zoffset, .. })) => {
                zoffset as i32
            }
            (GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE..=GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, Some(_)) => {
                sizes.map_or(0, |s| s[(pname - GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE) as usize])
            }
            // Of both depth and stencil the type is undefined (GL 3.0 §6.1.19).
            (GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, Some(_)) if points.len() > 1 => {
                self.error.set(GlError::InvalidOperation);
                return None;
            }
            // A stencil-only image's is an index; a packed one's stencil is
            // typed as its depth (Mesa's format datatype).
            (GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, Some(_)) if sizes.is_some_and(|s| s[4] == 0 && s[5] > 0) => {
                GL_INDEX as i32
            }
            (GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, Some(_)) => GL_UNSIGNED_NORMALIZED as i32,
            (GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING, Some(_)) => GL_LINEAR as i32,
            _ => {
                // Other names, or texture names of a renderbuffer (or of nothing).
                self.error.set(if a.is_none() { GlError::InvalidOperation } else { GlError::InvalidEnum });
                return None;
            }
        };
        Some(value)
    }

    /// `glGetFramebufferAttachmentParameteriv` of the window's framebuffer
    /// (GL_ARB_framebuffer_object, as Mesa answers it): its colour buffers,
    /// depth and stencil by `GL_FRONT_LEFT`…, `GL_DEPTH`, `GL_STENCIL`; of
    /// type `GL_FRAMEBUFFER_DEFAULT`, or `GL_NONE` for a buffer it lacks.
    fn window_attachment_parameter(&mut self, attachment: u32, pname: u32) -> Option<i32> {
        let fb = self.window_framebuffer();
        let (depth, stencil) = (fb.depth_bits as i32, fb.stencil_bits as i32);
        // Depth and stencil together are one packed buffer: each names both
        // sizes. A single-buffered window's back is its front (as Mesa finds it).
        let packed = [0, 0, 0, 0, depth, stencil];
        let sizes = match attachment {
            GL_FRONT | GL_FRONT_LEFT | GL_BACK | GL_BACK_LEFT => Some([8, 8, 8, 8, 0, 0]),
            GL_FRONT_RIGHT | GL_BACK_RIGHT => None,
            GL_DEPTH => (depth > 0).then_some(packed),
            GL_STENCIL => (stencil > 0).then_some(packed),
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        };
        let value = match (pname, sizes) {
            (GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, Some(_)) => GL_FRAMEBUFFER_DEFAULT as i32,
            (GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, None) => GL_NONE as i32,
            (GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE..=GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, Some(s)) => {
                s[(pname - GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE) as usize]
            }
            // Depth and stencil share one packed buffer, typed as its depth.
            (GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, Some(_)) if attachment == GL_STENCIL && depth == 0 => {
                GL_INDEX as i32
            }
            (GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, Some(_)) => GL_UNSIGNED_NORMALIZED as i32,
            (GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING, Some(_)) => GL_LINEAR as i32,
            (_, None) => {
                self.error.set(GlError::InvalidOperation);
                return None;
            }
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        };
        Some(value)
    }

    /// `glBindRenderbuffer`.
    pub fn bind_renderbuffer(&mut self, target: u32, name: u32) {
        if target != GL_RENDERBUFFER {
            return self.error.set(GlError::InvalidEnum);
        }
        if name != 0 {
            self.fbos.note_name(name, true);
            self.fbos
                .renderbuffers
                .entry(name)
                .or_insert_with(|| Renderbuffer { internal_format: GL_RGBA, ..Default::default() });
        }
        self.fbos.renderbuffer = name;
    }

    /// `glDeleteRenderbuffers`: detached from every framebuffer first.
    pub fn delete_renderbuffers(&mut self, names: &[u32]) {
        self.fbo_flush();
        for &name in names.iter().filter(|&&n| n != 0) {
            if self.fbos.renderbuffers.remove(&name).is_some() {
                self.fbos.detach(name, false);
                self.fbo_changed();
            }
            if self.fbos.renderbuffer == name {
                self.fbos.renderbuffer = 0;
            }
        }
        self.draw_target_ready_quietly();
    }

    /// `glIsRenderbuffer`.
    pub fn is_renderbuffer(&mut self, name: u32) -> bool {
        self.fbos.renderbuffers.contains_key(&name)
    }

    /// `glRenderbufferStorage`: storage of undefined contents (zero here).
    pub fn renderbuffer_storage(&mut self, target: u32, internal: u32, width: i32, height: i32) {
        self.renderbuffer_storage_multisample(target, 0, internal, width, height);
    }

    /// `glRenderbufferStorageMultisample`: `samples` is a minimum; 1 to
    /// `GL_MAX_SAMPLES` give gerel's one multisample count.
    pub fn renderbuffer_storage_multisample(
        &mut self,
        target: u32,
        samples: i32,
        internal: u32,
        width: i32,
        height: i32,
    ) {
        if !self.outside_begin() {
            return;
        }
        if target != GL_RENDERBUFFER {
            return self.error.set(GlError::InvalidEnum);
        }
        let Some(kind) = RenderbufferKind::of_internal(internal) else {
            return self.error.set(GlError::InvalidEnum);
        };
        if !(0..=MAX_RENDERBUFFER_SIZE).contains(&width)
            || !(0..=MAX_RENDERBUFFER_SIZE).contains(&height)
            || !(0..=MAX_SAMPLES as i32).contains(&samples)
        {
            return self.error.set(GlError::InvalidValue);
        }
        let name = self.fbos.renderbuffer;
        if name == 0 {
            return self.error.set(GlError::InvalidOperation);
        }
        self.fbo_flush();
        let samples = if samples > 0 { MAX_SAMPLES } else { 0 };
        let n = width as usize * height as usize * samples.max(1);
        // Colour (4 bytes), depth (4) and stencil (1) a sample at most.
        if !crate::context::can_allocate(n.checked_mul(9)) {
            return self.error.set(GlError::OutOfMemory);
        }
        let holds = |yes: bool| if yes { n } else { 0 };
        let rb = Renderbuffer {
            internal_format: internal,
            kind: Some(kind),
            width: width as usize,
            height: height as usize,
            // Undefined contents: zero, with what the format lacks as it reads.
            color: match kind {
                RenderbufferKind::Color(format) => vec![format.expand([0; 4]); n],
                _ => Vec::new(),
            },
            depth: vec![0; holds(matches!(kind, RenderbufferKind::Depth(_) | RenderbufferKind::DepthStencil(_)))],
            stencil: vec![0; holds(matches!(kind, RenderbufferKind::Stencil | RenderbufferKind::DepthStencil(_)))],
            samples,
        };
        self.fbos.renderbuffers.insert(name, rb);
        self.fbo_changed();
        self.draw_target_ready_quietly();
    }

    /// `glGetRenderbufferParameteriv`.
    pub fn get_renderbuffer_parameter(&mut self, target: u32, pname: u32) -> Option<i32> {
        if target != GL_RENDERBUFFER {
            self.error.set(GlError::InvalidEnum);
            return None;
        }
        let Some(rb) = self.fbos.renderbuffers.get(&self.fbos.renderbuffer) else {
            self.error.set(GlError::InvalidOperation);
            return None;
        };
        let sizes = crate::fbo::FramebufferObjects::renderbuffer_sizes(rb);
        Some(match pname {
            GL_RENDERBUFFER_WIDTH => rb.width as i32,
            GL_RENDERBUFFER_HEIGHT => rb.height as i32,
            GL_RENDERBUFFER_INTERNAL_FORMAT => rb.internal_format as i32,
            GL_RENDERBUFFER_RED_SIZE => sizes[0],
            GL_RENDERBUFFER_GREEN_SIZE => sizes[1],
            GL_RENDERBUFFER_BLUE_SIZE => sizes[2],
            GL_RENDERBUFFER_ALPHA_SIZE => sizes[3],
            GL_RENDERBUFFER_DEPTH_SIZE => sizes[4],
            GL_RENDERBUFFER_STENCIL_SIZE => sizes[5],
            GL_RENDERBUFFER_SAMPLES => rb.samples as i32,
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        })
    }

    /// `glGenerateMipmap`: the levels below the base from it, as
    /// `GL_GENERATE_MIPMAP` makes them.
    pub fn generate_mipmap(&mut self, target: u32) {
        if !self.outside_begin() {
            return;
        }
        let Some(t) = Target::from_gl(target) else {
            return self.error.set(GlError::InvalidEnum);
        };
        self.fbo_flush();
        let name = self.state.texture.unit().bound[t.index()];
        if let Some(obj) = self.textures.get_mut(t, name) {
            let base = obj.params.levels[0].max(0) as usize;
            for face in 0..if t == Target::CubeMap { 6 } else { 1 } {
                let slot = TextureObject::slot(face, base);
                if obj.level(slot).is_some() {
                    super::texture::generate_mipmaps(obj, slot);
                }
            }
        }
        self.fbo_changed();
    }

    /// `glBlitFramebuffer`: a rectangle of the read framebuffer scaled into
    /// one of the draw framebuffer (colour by the filter, depth and stencil
    /// nearest), under the scissor.
    #[allow(clippy::too_many_arguments)]
    pub fn blit_framebuffer(&mut self, src: [i32; 4], dst: [i32; 4], mask: u32, filter: u32) {
        if !self.outside_begin() {
            return;
        }
        if mask & !(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT) != 0 {
            return self.error.set(GlError::InvalidValue);
        }
        if filter != GL_NEAREST && filter != GL_LINEAR {
            return self.error.set(GlError::InvalidEnum);
        }
        if filter == GL_LINEAR && mask & (GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT) != 0 {
            return self.error.set(GlError::InvalidOperation);
        }
        if !self.draw_target_ready() {
            return;
        }
        let Some(source) = self.with_read_framebuffer(|c| (c.framebuffer.clone(), c.state.raster.read_buffer)) else {
            return;
        };
        let (mut source, read_buffer) = source;
        // GL 3.0 §4.3.3: into a multisample framebuffer only from one of the
        // same sample count, and a multisample source's rectangle unscaled.
        let (from, to) = (source.sample_count(), self.framebuffer.sample_count());
        let extent = |r: [i32; 4], k: usize| r[k + 2] as i64 - r[k] as i64;
        let same_rect = extent(src, 0) == extent(dst, 0) && extent(src, 1) == extent(dst, 1);
        if (to > 0 && from != to) || (from > 0 && !same_rect) {
            return self.error.set(GlError::InvalidOperation);
        }
        let region = crate::tnl::draw_region(&self.state, &self.framebuffer);
        let front = read_buffer.plane(source.double_buffered()).unwrap_or(true);
        // Between multisample framebuffers of one sample count each sample
        // is copied to its own; otherwise the source's resolve goes to
        // every sample of the destination.
        let source_samples = source.take_samples().filter(|p| p.len() == self.framebuffer.sample_count());
        self.for_each_sample(|c| {
            let sample = c.framebuffer.sample.map(|s| s.index);
            let from = match (&source_samples, sample) {
                (Some(planes), Some(k)) => &planes[k],
                _ => &source,
            };
            blit_pixels(&mut c.framebuffer, from, from.read_plane(front), region, src, dst, mask);
        });
    }

    /// The framebuffer-object queries of `glGet`.
    pub(super) fn fbo_get(&self, pname: u32) -> Option<Vec<f64>> {
        Some(match pname {
            GL_FRAMEBUFFER_BINDING => vec![self.fbos.draw as f64],
            GL_READ_FRAMEBUFFER_BINDING => vec![self.fbos.read as f64],
            GL_RENDERBUFFER_BINDING => vec![self.fbos.renderbuffer as f64],
            GL_MAX_COLOR_ATTACHMENTS => vec![1.0],
            GL_MAX_RENDERBUFFER_SIZE => vec![MAX_RENDERBUFFER_SIZE as f64],
            GL_MAX_SAMPLES => vec![MAX_SAMPLES as f64],
            _ => return None,
        })
    }
}

/// `glBlitFramebuffer`'s copy of rectangle `src` of `source` (colour from
/// `color`) to `dst` of `fb`, nearest, inside `region`.
fn blit_pixels(
    fb: &mut Framebuffer,
    source: &Framebuffer,
    color: &[[u8; 4]],
    region: crate::raster::triangle::DrawRegion,
    src: [i32; 4],
    dst: [i32; 4],
    mask: u32,
) {
    let [sx0, sy0, sx1, sy1] = src.map(|v| v as f32);
    let [dx0, dy0, dx1, dy1] = dst;
    let (sw, sh) = (source.width() as i32, source.height() as i32);
    let h = fb.height() as i32;
    let channels = fb.writable([true; 4]);
    // Only the destination pixels inside the region are visited (a
    // rectangle of INT_MIN..INT_MAX is the region's few pixels, not 2⁶⁴
    // steps); rows count from the top inside the region.
    let xs = dx0.min(dx1).max(region.x0)..dx0.max(dx1).min(region.x1);
    let ys = dy0.min(dy1).max(h - region.y1)..dy0.max(dy1).min(h - region.y0);
    // The destination's extents, which overflow i32 for such rectangles.
    let (dw, dh) = ((dx1 as i64 - dx0 as i64) as f32, (dy1 as i64 - dy0 as i64) as f32);
    for dy in ys {
        for dx in xs.clone() {
            // The source point the destination pixel's centre maps to.
            let u = sx0 + (dx as f32 + 0.5 - dx0 as f32) * (sx1 - sx0) / dw;
            let v = sy0 + (dy as f32 + 0.5 - dy0 as f32) * (sy1 - sy0) / dh;
            let (x, y) = (u.floor() as i32, v.floor() as i32);
            if x < 0 || y < 0 || x >= sw || y >= sh {
                continue;
            }
            let from = source.index(x as usize, (sh - 1 - y) as usize);
            let to = fb.index(dx as usize, (h - 1 - dy) as usize);
            if mask & GL_COLOR_BUFFER_BIT != 0 {
                // Only what the destination image holds (GL_RGB8, GL_R8, …).
                let (p, src) = (&mut fb.color[to], color[from]);
                for c in 0..4 {
                    if channels[c] {
                        p[c] = src[c];
                    }
                }
            }
            if mask & GL_DEPTH_BUFFER_BIT != 0 && fb.depth_bits > 0 && source.depth_bits > 0 {
                fb.depth[to] = source.depth[from];
            }
            if mask & GL_STENCIL_BUFFER_BIT != 0 && fb.stencil_bits > 0 && source.stencil_bits > 0 {
                fb.stencil[to] = source.stencil[from];
            }
        }
    }
}
