//! Framebuffer and renderbuffer objects (`GL_EXT_framebuffer_object`,
//! `GL_EXT_framebuffer_blit`): the namespaces, the attachments, completeness,
//! and the copies between an object's images and the [`Framebuffer`] it is
//! drawn through.
//!
//! A bound framebuffer object is drawn through an ordinary [`Framebuffer`]
//! assembled from its images (`materialize`) so that every drawing, clearing
//! and reading path works on it unchanged; what was drawn goes back into the
//! images (`resolve`) before anything else can look at them: when another
//! framebuffer is bound, before texture commands and texturing draws, when
//! objects are deleted. Depth is kept at 24 bits while drawn whatever the
//! attachment's format (its own precision is restored on resolve).

use crate::consts::*;
use crate::raster::framebuffer::{Framebuffer, unorm24};
use crate::state::enums::ColorBuffer;
use crate::texture::{BaseFormat, DEPTH_FLOAT32, Target, TextureObject, Textures};
use std::collections::HashMap;

/// Renderbuffers and framebuffers as large as textures (`GL_MAX_RENDERBUFFER_SIZE`).
pub const MAX_RENDERBUFFER_SIZE: i32 = crate::texture::MAX_TEXTURE_SIZE;

/// `GL_MAX_SAMPLES`: multisample renderbuffers have this many samples, as
/// multisample windows do.
pub const MAX_SAMPLES: usize = crate::raster::framebuffer::MULTISAMPLE_SAMPLES;

/// What a renderbuffer's internal format holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RenderbufferKind {
    /// Colour, of this base format.
    Color(BaseFormat),
    /// Depth of this many bits.
    Depth(u8),
    /// Stencil.
    Stencil,
    /// Depth of this many bits and 8-bit stencil (GL_EXT_packed_depth_stencil,
    /// GL_ARB_depth_buffer_float), for the depth and the stencil attachment both.
    DepthStencil(u8),
}

impl RenderbufferKind {
    /// Bits of red, green, blue, alpha, depth and stencil (luminance and
    /// intensity count as red, green and blue, as Mesa reports them).
    pub fn sizes(self) -> [i32; 6] {
        match self {
            RenderbufferKind::Color(b) => {
                let s = b.sizes();
                [s[0].max(s[4]).max(s[5]), s[1].max(s[4]).max(s[5]), s[2].max(s[4]).max(s[5]), s[3].max(s[5]), 0, 0]
            }
            RenderbufferKind::Depth(bits) => [0, 0, 0, 0, crate::texture::depth_size(bits), 0],
            RenderbufferKind::Stencil => [0, 0, 0, 0, 0, 8],
            RenderbufferKind::DepthStencil(bits) => [0, 0, 0, 0, crate::texture::depth_size(bits), 8],
        }
    }

    /// The kind of a `glRenderbufferStorage` internal format (`None`: not one it takes).
    pub fn of_internal(internal: u32) -> Option<RenderbufferKind> {
        Some(match internal {
            GL_DEPTH_COMPONENT16 => RenderbufferKind::Depth(16),
            GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT24 => RenderbufferKind::Depth(24),
            GL_DEPTH_COMPONENT32 => RenderbufferKind::Depth(32),
            GL_DEPTH_COMPONENT32F => RenderbufferKind::Depth(DEPTH_FLOAT32),
            GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 => RenderbufferKind::DepthStencil(24),
            GL_DEPTH32F_STENCIL8 => RenderbufferKind::DepthStencil(DEPTH_FLOAT32),
            GL_STENCIL_INDEX | GL_STENCIL_INDEX1 | GL_STENCIL_INDEX4 | GL_STENCIL_INDEX8 | GL_STENCIL_INDEX16 => {
                RenderbufferKind::Stencil
            }
            // Compressed formats are not renderable.
            f if (GL_COMPRESSED_ALPHA..=GL_COMPRESSED_RGBA).contains(&f)
                || matches!(f, GL_COMPRESSED_RED | GL_COMPRESSED_RG) =>
            {
                return None;
            }
            // Colour-renderable formats: RGB and RGBA ones, and alpha,
            // luminance and intensity as Mesa takes them for the EXT entry points.
            f if !(1..=4).contains(&f) => match BaseFormat::of_internal(f as i32)? {
                BaseFormat::Depth(_) => return None,
                b => RenderbufferKind::Color(b),
            },
            _ => return None,
        })
    }
}

/// One renderbuffer: its storage in the layout of [`Framebuffer`]'s planes.
#[derive(Clone, Debug, Default)]
pub struct Renderbuffer {
    /// `GL_RENDERBUFFER_INTERNAL_FORMAT` (`GL_RGBA` until storage is given).
    pub internal_format: u32,
    /// What it holds (`None` before `glRenderbufferStorage`).
    pub kind: Option<RenderbufferKind>,
    /// Width.
    pub width: usize,
    /// Height.
    pub height: usize,
    /// Colour, top row first.
    pub color: Vec<[u8; 4]>,
    /// Depth, 24 bits, top row first.
    pub depth: Vec<u32>,
    /// Stencil, top row first.
    pub stencil: Vec<u8>,
    /// `GL_RENDERBUFFER_SAMPLES`: 0, or the samples per pixel of a
    /// multisample renderbuffer, whose storage holds one plane per sample.
    pub samples: usize,
}

impl Renderbuffer {
    /// The base format of a colour renderbuffer's storage (RGBA for others).
    fn color_format(&self) -> BaseFormat {
        match self.kind {
            Some(RenderbufferKind::Color(b)) => b,
            _ => BaseFormat::Rgba,
        }
    }
    /// Where sample `sample`'s plane starts in the storage.
    fn sample_offset(&self, sample: usize) -> usize {
        if self.samples == 0 { 0 } else { sample.min(self.samples - 1) * self.width * self.height }
    }
}

/// What an attachment point holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Attachment {
    /// A renderbuffer, by name.
    Renderbuffer(u32),
    /// A texture image.
    Texture {
        /// The texture's name.
        name: u32,
        /// Its target.
        target: Target,
        /// The cube face (0 for other targets).
        face: usize,
        /// The mipmap level.
        level: usize,
        /// The slice of a 3D texture.
        zoffset: usize,
    },
}

/// The attachment points gerel has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Point {
    /// `GL_COLOR_ATTACHMENT0` (`GL_MAX_COLOR_ATTACHMENTS` is 1).
    Color,
    /// `GL_DEPTH_ATTACHMENT`.
    Depth,
    /// `GL_STENCIL_ATTACHMENT`.
    Stencil,
}

impl Point {
    /// The point an attachment enum names.
    pub fn from_gl(e: u32) -> Option<Point> {
        match e {
            GL_COLOR_ATTACHMENT0 => Some(Point::Color),
            GL_DEPTH_ATTACHMENT => Some(Point::Depth),
            GL_STENCIL_ATTACHMENT => Some(Point::Stencil),
            _ => None,
        }
    }
    fn index(self) -> usize {
        self as usize
    }
}

/// One framebuffer object.
#[derive(Clone, Debug)]
pub struct FramebufferObject {
    /// Colour, depth and stencil attachments.
    pub attachments: [Option<Attachment>; 3],
    /// Its `glDrawBuffer` and `glReadBuffer` (per framebuffer, as GL 2.0 has them).
    pub draw_buffer: ColorBuffer,
    /// See `draw_buffer`.
    pub read_buffer: ColorBuffer,
}

impl Default for FramebufferObject {
    fn default() -> Self {
        FramebufferObject {
            attachments: [None; 3],
            draw_buffer: ColorBuffer::ColorAttachment0,
            read_buffer: ColorBuffer::ColorAttachment0,
        }
    }
}

impl FramebufferObject {
    /// The attachment at `point`.
    pub fn get(&self, point: Point) -> Option<Attachment> {
        self.attachments[point.index()]
    }
    /// Set or clear the attachment at `point`.
    pub fn set(&mut self, point: Point, a: Option<Attachment>) {
        self.attachments[point.index()] = a;
    }
}

/// What one attached image is: its size and what it holds.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ImageInfo {
    width: usize,
    height: usize,
    kind: RenderbufferKind,
    internal_format: u32,
}

/// The namespaces and bindings.
#[derive(Clone, Debug, Default)]
pub struct FramebufferObjects {
    /// Framebuffer objects by name.
    pub framebuffers: HashMap<u32, FramebufferObject>,
    /// Renderbuffers by name.
    pub renderbuffers: HashMap<u32, Renderbuffer>,
    /// `GL_DRAW_FRAMEBUFFER_BINDING` (0: the window's).
    pub draw: u32,
    /// `GL_READ_FRAMEBUFFER_BINDING`.
    pub read: u32,
    /// `GL_RENDERBUFFER_BINDING`.
    pub renderbuffer: u32,
    /// The largest framebuffer and renderbuffer names ever used.
    largest_names: (u32, u32),
}

impl FramebufferObjects {
    /// Names for `glGenFramebuffers` (`renderbuffers` false) or
    /// `glGenRenderbuffers`: after the largest name the namespace has ever
    /// held, as Mesa's hash tables hand them out (deleted names are not
    /// reused while larger ones exist).
    pub fn generate(&mut self, n: usize, renderbuffers: bool) -> Vec<u32> {
        let first = self.largest_name(renderbuffers).saturating_add(1);
        let names: Vec<u32> = (first..first.saturating_add(n as u32)).collect();
        self.note_name(names.last().copied().unwrap_or(0), renderbuffers);
        names
    }

    /// Remember that `name` was used in a namespace (for [`Self::generate`]).
    pub fn note_name(&mut self, name: u32, renderbuffers: bool) {
        let largest = if renderbuffers { &mut self.largest_names.1 } else { &mut self.largest_names.0 };
        *largest = (*largest).max(name);
    }

    fn largest_name(&self, renderbuffers: bool) -> u32 {
        if renderbuffers { self.largest_names.1 } else { self.largest_names.0 }
    }

    fn image_info(&self, a: Attachment, textures: &Textures) -> Option<ImageInfo> {
        match a {
            Attachment::Renderbuffer(name) => {
                let rb = self.renderbuffers.get(&name)?;
                Some(ImageInfo {
                    width: rb.width,
                    height: rb.height,
                    kind: rb.kind?,
                    internal_format: rb.internal_format,
                })
            }
            Attachment::Texture { name, target, face, level, .. } => {
                let img = textures.get(target, name)?.level(TextureObject::slot(face, level))?;
                let kind = match img.base {
                    BaseFormat::Depth(bits) => RenderbufferKind::Depth(bits),
                    b => RenderbufferKind::Color(b),
                };
                Some(ImageInfo {
                    width: img.width,
                    height: img.height,
                    kind,
                    internal_format: img.internal_format as u32,
                })
            }
        }
    }

    /// The sizes `GL_FRAMEBUFFER_ATTACHMENT_{RED…STENCIL}_SIZE` report for
    /// an attached image (`None`: it no longer exists).
    pub fn attachment_sizes(&self, a: Attachment, textures: &Textures) -> Option<[i32; 6]> {
        match a {
            Attachment::Renderbuffer(name) => self.renderbuffers.get(&name).map(Self::renderbuffer_sizes),
            Attachment::Texture { .. } => Some(self.image_info(a, textures)?.kind.sizes()),
        }
    }

    /// `glCheckFramebufferStatus` of framebuffer `name` (0 is complete), by
    /// GL_ARB_framebuffer_object's rules as Mesa applies them once it has
    /// that extension: images may differ in size (the smallest is drawn
    /// into) and colour format, not in samples.
    pub fn status(&self, name: u32, textures: &Textures) -> u32 {
        let Some(f) = self.framebuffers.get(&name) else { return GL_FRAMEBUFFER_COMPLETE };
        let mut samples = None;
        let mut any = false;
        for (k, a) in f.attachments.iter().enumerate() {
            let Some(a) = *a else { continue };
            any = true;
            let Some(info) = self.image_info(a, textures) else { return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT };
            if !fits_point(k, info.kind) || info.width == 0 || info.height == 0 {
                return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
            }
            let image_samples = match a {
                Attachment::Renderbuffer(rb) => self.renderbuffers.get(&rb).map_or(0, |rb| rb.samples),
                Attachment::Texture { .. } => 0,
            };
            match samples {
                None => samples = Some(image_samples),
                Some(s) if s != image_samples => return GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE,
                _ => {}
            }
        }
        if !any {
            return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
        }
        let color = f.attachments[0].is_some();
        if f.draw_buffer == ColorBuffer::ColorAttachment0 && !color {
            return GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER;
        }
        if f.read_buffer == ColorBuffer::ColorAttachment0 && !color {
            return GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER;
        }
        GL_FRAMEBUFFER_COMPLETE
    }

    /// The [`Framebuffer`] framebuffer object `name` is drawn through, its
    /// planes filled from the attached images (1×1 when nothing is attached).
    pub fn materialize(&self, name: u32, textures: &Textures) -> Framebuffer {
        let f = self.framebuffers.get(&name).cloned().unwrap_or_default();
        // An image that does not fit its attachment point (a stencil image
        // as the depth attachment) makes the framebuffer incomplete, so
        // nothing is drawn; it is not a plane of it either.
        let infos = std::array::from_fn::<_, 3, _>(|k| {
            f.attachments[k].and_then(|a| self.image_info(a, textures)).filter(|i| fits_point(k, i.kind))
        });
        let (w, h) = infos
            .iter()
            .flatten()
            .fold(None, |acc: Option<(usize, usize)>, i| {
                Some(acc.map_or((i.width, i.height), |(w, h)| (w.min(i.width), h.min(i.height))))
            })
            .unwrap_or((1, 1));
        let (w, h) = (w.max(1), h.max(1));
        // What GL_DEPTH_BITS reports (drawing is at 24 bits whatever it is).
        let depth_bits = match infos[1].map(|i| i.kind) {
            Some(RenderbufferKind::Depth(bits) | RenderbufferKind::DepthStencil(bits)) => {
                crate::texture::depth_size(bits) as u8
            }
            _ => 0,
        };
        let stencil_bits = if infos[2].is_some() { 8 } else { 0 };
        let mut fb = Framebuffer::with_visual(w, h, depth_bits, stencil_bits);
        if let Some(RenderbufferKind::Color(format)) = infos[0].map(|i| i.kind) {
            fb.channels = format.stored_channels();
        }
        let samples = self.samples_of(&f);
        fb.set_samples(samples, true);
        match fb.take_samples() {
            Some(mut planes) => {
                for (s, plane) in planes.iter_mut().enumerate() {
                    self.copy_in(&f, plane, s, textures);
                }
                fb.put_back_samples(planes);
            }
            None => self.copy_in(&f, &mut fb, 0, textures),
        }
        fb
    }

    /// Which of `f`'s attachments hold an image that fits its point (see
    /// [`fits_point`]): those copied in and out.
    fn fitting_attachments(&self, f: &FramebufferObject, textures: &Textures) -> [bool; 3] {
        std::array::from_fn(|k| {
            f.attachments[k].and_then(|a| self.image_info(a, textures)).is_some_and(|i| fits_point(k, i.kind))
        })
    }

    /// Samples per pixel of a framebuffer object: its renderbuffers'
    /// (completeness makes them agree), 0 for single-sample images.
    fn samples_of(&self, f: &FramebufferObject) -> usize {
        f.attachments
            .iter()
            .flatten()
            .find_map(|a| match a {
                Attachment::Renderbuffer(rb) => self.renderbuffers.get(rb).map(|rb| rb.samples),
                Attachment::Texture { .. } => None,
            })
            .unwrap_or(0)
    }

    /// Fill `fb` (or one sample plane of it: sample `sample` of
    /// multisample renderbuffers) from the images attached to `f`.
    fn copy_in(&self, f: &FramebufferObject, fb: &mut Framebuffer, sample: usize, textures: &Textures) {
        let (w, h) = (fb.width(), fb.height());
        let fits = self.fitting_attachments(f, textures);
        for (k, a) in f.attachments.iter().enumerate() {
            if !fits[k] {
                continue;
            }
            match *a {
                Some(Attachment::Renderbuffer(rb)) => {
                    let Some(rb) = self.renderbuffers.get(&rb) else { continue };
                    let (base, format) = (rb.sample_offset(sample), rb.color_format());
                    for y in 0..h.min(rb.height) {
                        for x in 0..w.min(rb.width) {
                            let (to, from) = (y * w + x, base + y * rb.width + x);
                            match k {
                                0 => fb.color[to] = format.as_drawn(rb.color[from]),
                                1 => fb.depth[to] = rb.depth[from],
                                _ => fb.stencil[to] = rb.stencil[from],
                            }
                        }
                    }
                }
                Some(Attachment::Texture { name, target, face, level, zoffset }) => {
                    let Some(img) = textures.get(target, name).and_then(|t| t.level(TextureObject::slot(face, level)))
                    else {
                        continue;
                    };
                    let slice = zoffset.min(img.slices.saturating_sub(1)) * img.width * img.height;
                    // Texture rows run from the bottom; framebuffer rows from the top.
                    for y in 0..h.min(img.height) {
                        for x in 0..w.min(img.width) {
                            let (to, from) = ((h - 1 - y) * w + x, slice + y * img.width + x);
                            if k == 0 {
                                fb.color[to] = img.base.as_drawn(img.texels[from]);
                            } else if let Some(&z) = img.depth.get(from) {
                                fb.depth[to] = unorm24(z);
                            }
                        }
                    }
                }
                None => {}
            }
        }
    }

    /// Put what was drawn into `fb` back into the images of framebuffer
    /// object `name` (each sample into its own of multisample renderbuffers).
    pub fn resolve(&mut self, name: u32, fb: &Framebuffer, textures: &mut Textures) {
        let Some(f) = self.framebuffers.get(&name).cloned() else { return };
        match fb.sample_planes() {
            Some(planes) => {
                for (s, plane) in planes.iter().enumerate() {
                    self.copy_out(&f, plane, s, textures);
                }
            }
            None => self.copy_out(&f, fb, 0, textures),
        }
    }

    fn copy_out(&mut self, f: &FramebufferObject, fb: &Framebuffer, sample: usize, textures: &mut Textures) {
        let (w, h) = (fb.width(), fb.height());
        let fits = self.fitting_attachments(f, textures);
        for (k, a) in f.attachments.iter().enumerate() {
            if !fits[k] {
                continue;
            }
            match *a {
                Some(Attachment::Renderbuffer(rb)) => {
                    let Some(rb) = self.renderbuffers.get_mut(&rb) else { continue };
                    // A colour image keeps what its format holds (missing
                    // channels read as 0, alpha as 1).
                    let (base, format) = (rb.sample_offset(sample), rb.color_format());
                    for y in 0..h.min(rb.height) {
                        for x in 0..w.min(rb.width) {
                            let (from, to) = (y * w + x, base + y * rb.width + x);
                            match k {
                                0 => rb.color[to] = format.expand(fb.color[from]),
                                1 => rb.depth[to] = fb.depth[from],
                                _ => rb.stencil[to] = fb.stencil[from],
                            }
                        }
                    }
                }
                // A texture image has one sample: the first plane's.
                Some(Attachment::Texture { .. }) if sample > 0 => {}
                Some(Attachment::Texture { name, target, face, level, zoffset }) => {
                    let Some(obj) = textures.get_mut(target, name) else { continue };
                    let Some(Some(img)) = obj.levels.get_mut(TextureObject::slot(face, level)) else { continue };
                    let slice = zoffset.min(img.slices.saturating_sub(1)) * img.width * img.height;
                    let bits = if let BaseFormat::Depth(bits) = img.base { bits } else { 0 };
                    for y in 0..h.min(img.height) {
                        for x in 0..w.min(img.width) {
                            let (from, to) = ((h - 1 - y) * w + x, slice + y * img.width + x);
                            if k == 0 {
                                img.texels[to] = img.base.expand(fb.color[from]);
                            } else if bits > 0 {
                                let z = crate::context::quantize_depth(fb.depth[from] as f32 / 16_777_215.0, bits);
                                img.depth[to] = z;
                                let l = crate::texture::unpack::float_to_unorm8(z);
                                img.texels[to] = [l, l, l, 255];
                            }
                        }
                    }
                }
                None => {}
            }
        }
    }

    /// Whether framebuffer `name` has a texture image attached.
    pub fn has_texture(&self, name: u32) -> bool {
        self.framebuffers
            .get(&name)
            .is_some_and(|f| f.attachments.iter().any(|a| matches!(a, Some(Attachment::Texture { .. }))))
    }

    /// Detach a deleted texture (`texture` true) or renderbuffer from every framebuffer.
    pub fn detach(&mut self, name: u32, texture: bool) {
        for f in self.framebuffers.values_mut() {
            for a in f.attachments.iter_mut() {
                let hit = match a {
                    Some(Attachment::Texture { name: n, .. }) => texture && *n == name,
                    Some(Attachment::Renderbuffer(n)) => !texture && *n == name,
                    None => false,
                };
                if hit {
                    *a = None;
                }
            }
        }
    }

    /// The sizes `GL_RENDERBUFFER_*_SIZE` report for a renderbuffer.
    pub fn renderbuffer_sizes(rb: &Renderbuffer) -> [i32; 6] {
        rb.kind.map_or([0; 6], RenderbufferKind::sizes)
    }
}

/// Whether an image of `kind` fits attachment point `k` (0 colour, 1 depth,
/// 2 stencil).
fn fits_point(k: usize, kind: RenderbufferKind) -> bool {
    matches!(
        (k, kind),
        (0, RenderbufferKind::Color(_))
            | (1, RenderbufferKind::Depth(_) | RenderbufferKind::DepthStencil(_))
            | (2, RenderbufferKind::Stencil | RenderbufferKind::DepthStencil(_))
    )
}
