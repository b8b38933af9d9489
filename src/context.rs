//! `Context`: the whole GL state, the vertex batch being built, and the
//! framebuffer. Commands validate their arguments, record the error GL names
//! for bad ones, and otherwise change state; drawing happens at `glEnd` or at
//! an array draw.

use crate::consts::*;
use crate::gl::{Elements, FloatArrays, Gl};
use crate::list::{Command, DisplayLists, MAX_LIST_NESTING};
use crate::raster::framebuffer::{Framebuffer, unorm8, unorm24};
use crate::state::enums::*;
use crate::state::error::{ErrorFlag, GlError};
use crate::state::lighting::{MAX_LIGHTS, faces};
use crate::state::matrix::Matrix;
use crate::state::raster::Rect;
use crate::state::{MAX_ATTRIB_DEPTH, MAX_CLIP_PLANES, MAX_VERTEX_ATTRIB_STRIDE, MAX_VIEWPORT, State, VIEWPORT_BOUNDS};
use crate::tnl::{self, Batch, VertexIn};

/// While a display list is being compiled, store the call as a closure that
/// makes it again, run it now (unrecorded) only in `GL_COMPILE_AND_EXECUTE`,
/// and return. `let`s copy borrowed arguments into the closure.
macro_rules! compile {
    ($ctx:ident $(, let $own:ident = $val:expr)*; |$c:ident| $body:expr) => {
        if $ctx.lists.recording() {
            $(let $own = $val;)*
            let replay: $crate::list::Replay = Box::new(move |$c: &mut $crate::context::Context| {
                $body;
            });
            if $ctx.lists.executing() {
                $ctx.unrecorded(&*replay);
            }
            $ctx.lists.record($crate::list::Command::Call(replay));
            return;
        }
    };
}

mod accum;
mod buffers;
mod eval;
mod fbo;
mod pixels;
mod queries;
mod readback;
mod select;
mod texture;
mod vertex_attribs;
pub use texture::TexImageArgs;
pub(crate) use texture::quantize_depth;

/// The OpenGL version gerel reports, as a literal (for `concat!`).
macro_rules! gl_version {
    () => {
        "1.5"
    };
}

/// The OpenGL version gerel reports (`major.minor`).
pub const GL_VERSION_NUMBER: &str = gl_version!();

/// The version string `glGetString(GL_VERSION)` returns.
pub const VERSION: &str = concat!(gl_version!(), " gerel ", env!("CARGO_PKG_VERSION"));

/// One client-side array as `gl*Pointer` set it (the address is only
/// dereferenced by the C ABI, which knows its lifetime).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrayPointer {
    /// `glEnableClientState`
    pub enabled: bool,
    /// Components per element.
    pub size: i32,
    /// Component type.
    pub ty: DataType,
    /// Byte stride (0 = tightly packed).
    pub stride: i32,
    /// Address of element 0, or its offset into `buffer`.
    pub address: usize,
    /// The buffer object the array reads (0: client memory; `u32::MAX`: a
    /// buffer since deleted, which draws nothing).
    pub buffer: u32,
}

impl ArrayPointer {
    fn new(size: i32) -> Self {
        ArrayPointer { enabled: false, size, ty: DataType::Float, stride: 0, address: 0, buffer: 0 }
    }
    /// Distance in bytes between consecutive elements.
    pub fn effective_stride(&self) -> usize {
        if self.stride > 0 { self.stride as usize } else { self.size as usize * self.ty.size() }
    }
}

/// Client vertex-array state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientArrays {
    /// `glVertexPointer`
    pub vertex: ArrayPointer,
    /// `glNormalPointer`
    pub normal: ArrayPointer,
    /// `glColorPointer`
    pub color: ArrayPointer,
    /// `glTexCoordPointer`, per texture unit (`glClientActiveTexture`).
    pub texcoord: [ArrayPointer; crate::texture::MAX_TEXTURE_UNITS],
    /// `glEdgeFlagPointer` enable (pointer unused)
    pub edge_flag: ArrayPointer,
    /// `glSecondaryColorPointer`
    pub secondary_color: ArrayPointer,
    /// `glFogCoordPointer`
    pub fog_coord: ArrayPointer,
    /// `glIndexPointer` (never read: see [`ClientArray::Index`])
    pub index: ArrayPointer,
    /// `glLockArraysEXT`'s first element and count (count 0: unlocked). A
    /// hint only: draws read the arrays as they are either way.
    pub locked: (i32, i32),
}

impl Default for ClientArrays {
    fn default() -> Self {
        ClientArrays {
            vertex: ArrayPointer::new(4),
            normal: ArrayPointer::new(3),
            color: ArrayPointer::new(4),
            texcoord: [ArrayPointer::new(4); crate::texture::MAX_TEXTURE_UNITS],
            edge_flag: ArrayPointer::new(1),
            secondary_color: ArrayPointer::new(3),
            fog_coord: ArrayPointer::new(1),
            index: ArrayPointer::new(1),
            locked: (0, 0),
        }
    }
}

/// Which vertex attributes an array draw takes from arrays (the others keep
/// their current values): what a display list stores per vertex.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Fetched {
    /// Normals come from an array.
    pub normal: bool,
    /// Colours come from an array.
    pub color: bool,
    /// Texture coordinates come from an array, by unit (bit i: unit i).
    pub texcoord: u8,
    /// Edge flags come from an array.
    pub edge_flag: bool,
    /// Secondary colours come from an array.
    pub secondary_color: bool,
    /// Fog coordinates come from an array.
    pub fog_coord: bool,
}

impl ClientArrays {
    /// The attributes the enabled arrays supply.
    pub fn fetched(&self) -> Fetched {
        let on = |a: &ArrayPointer| a.enabled && a.address != 0;
        Fetched {
            normal: on(&self.normal),
            color: on(&self.color),
            texcoord: self.texcoord.iter().enumerate().fold(0, |m, (i, a)| if on(a) { m | 1 << i } else { m }),
            edge_flag: on(&self.edge_flag),
            secondary_color: on(&self.secondary_color),
            fog_coord: on(&self.fog_coord),
        }
    }
}

/// A GL context with its own framebuffer.
#[derive(Debug)]
pub struct Context {
    /// The thread this context is current on (`capi::set_current`'s tag; 0:
    /// none): a context is current on one thread at a time. (Only the C
    /// ABI makes contexts current: unread in a build without it.)
    #[cfg_attr(not(feature = "capi"), allow(dead_code))]
    pub(crate) current_on: std::sync::atomic::AtomicU64,
    /// Server state.
    pub state: State,
    /// The framebuffer drawn into.
    pub framebuffer: Framebuffer,
    /// Client vertex arrays.
    pub arrays: ClientArrays,
    begin_mode: Option<PrimitiveMode>,
    /// The open primitive came from a display list (drawn as Mesa draws lists).
    begin_from_list: bool,
    /// Mesa's immediate-mode vertex format (vbo_exec): whether positions and
    /// colours are per-vertex attributes now. A colour is per-vertex when
    /// glColor came while the format had positions (inside glBegin, or after
    /// a glEnd with no state change since); state changes and draws reset the
    /// format, and so does glBegin when it has no positions yet.
    format_has_position: bool,
    format_has_color: bool,
    batch: Batch,
    /// The open primitive's pieces (a long one is drawn as its batch fills).
    pieces: crate::tnl::pieces::Pieces,
    pub(crate) lists: DisplayLists,
    /// Texture objects.
    pub textures: crate::texture::Textures,
    /// Buffer objects.
    pub buffers: crate::buffer::Buffers,
    /// Framebuffer and renderbuffer objects.
    pub fbos: crate::fbo::FramebufferObjects,
    /// Occlusion query objects and the active query.
    queries: queries::Queries,
    /// `glRenderMode`: `GL_RENDER`, `GL_SELECT` or `GL_FEEDBACK`.
    render_mode: u32,
    /// Selection mode's name stack and hit records.
    selection: select::Selection,
    /// Feedback mode's buffer and values.
    feedback: select::Feedback,
    /// The evaluators' maps (`glMap1`, `glMap2`).
    eval_maps: crate::eval::Maps,
    /// The window's framebuffer while a framebuffer object is drawn into.
    window: Option<Box<fbo::WindowFramebuffer>>,
    /// The bound framebuffer object's images changed since `framebuffer`
    /// was assembled from them.
    fbo_stale: bool,
    error: ErrorFlag,
    attrib_stack: Vec<(u32, State)>,
    client_attrib_stack: Vec<ClientArrays>,
}

impl Context {
    /// A context drawing into a new `width`×`height` framebuffer (1..=16384 each).
    pub fn new(width: usize, height: usize) -> Self {
        let w = width.clamp(1, MAX_VIEWPORT as usize);
        let h = height.clamp(1, MAX_VIEWPORT as usize);
        Context {
            state: State::new(w as i32, h as i32),
            framebuffer: Framebuffer::new(w, h),
            arrays: ClientArrays::default(),
            begin_mode: None,
            begin_from_list: false,
            format_has_position: false,
            format_has_color: false,
            batch: Batch::default(),
            current_on: std::sync::atomic::AtomicU64::new(0),
            pieces: crate::tnl::pieces::Pieces::new(PrimitiveMode::Points),
            lists: DisplayLists::default(),
            textures: crate::texture::Textures::default(),
            buffers: crate::buffer::Buffers::default(),
            fbos: Default::default(),
            queries: Default::default(),
            render_mode: GL_RENDER,
            selection: Default::default(),
            feedback: Default::default(),
            eval_maps: Default::default(),
            window: None,
            fbo_stale: false,
            error: ErrorFlag::default(),
            attrib_stack: Vec::new(),
            client_attrib_stack: Vec::new(),
        }
    }

    /// Resize the framebuffer (contents are lost); the viewport is not changed.
    pub fn resize(&mut self, width: usize, height: usize) {
        let w = width.clamp(1, MAX_VIEWPORT as usize);
        let h = height.clamp(1, MAX_VIEWPORT as usize);
        let window = self.window_framebuffer_mut();
        let (depth_bits, stencil_bits) = (window.depth_bits, window.stencil_bits);
        let (double, samples, accum) = (window.double_buffered(), window.sample_count(), window.accum_bits() > 0);
        let alpha = window.has_alpha();
        *window = Framebuffer::with_visual(w, h, depth_bits, stencil_bits);
        window.set_alpha(alpha);
        window.set_double_buffered(double);
        window.set_accum(accum);
        window.set_samples(samples, false);
    }

    /// Give the drawable an accumulation buffer (GLX's configurations with
    /// one, `GLUT_ACCUM`, OSMesa's accumulation bits) or take it away.
    pub fn set_accum(&mut self, accum: bool) {
        self.window_framebuffer_mut().set_accum(accum);
    }

    /// Give the drawable an alpha channel (8 bits) or none: `GLUT_RGB`
    /// windows without `GLUT_ALPHA`, OSMesa's `OSMESA_RGB`/`BGR` buffers.
    /// Without one, alpha reads as 1 and `GL_ALPHA_BITS` is 0.
    pub fn set_alpha(&mut self, alpha: bool) {
        self.window_framebuffer_mut().set_alpha(alpha);
    }

    /// Make the drawable multisampled (GLX's 4× configurations, GLUT_MULTISAMPLE)
    /// with `samples` per pixel, or single-sampled with 0 (contents are lost).
    pub fn set_samples(&mut self, samples: usize) {
        self.window_framebuffer_mut().set_samples(samples, false);
    }

    /// Choose the drawable's buffers: a depth buffer or none, a stencil buffer
    /// or none (contents are lost). OSMesa contexts ask for this.
    pub fn set_visual(&mut self, depth: bool, stencil: bool) {
        let window = self.window_framebuffer_mut();
        let (w, h, accum, alpha) = (window.width(), window.height(), window.accum_bits() > 0, window.has_alpha());
        *window = Framebuffer::with_visual(w, h, if depth { 24 } else { 0 }, if stencil { 8 } else { 0 });
        window.set_alpha(alpha);
        window.set_accum(accum);
    }

    /// Give the drawable a back buffer, drawn into and read from by default
    /// (GLX double-buffered visuals), or take it away (contents are lost).
    pub fn set_double_buffered(&mut self, double: bool) {
        self.window_framebuffer_mut().set_double_buffered(double);
        self.set_window_buffers(if double { ColorBuffer::Back } else { ColorBuffer::Front });
    }

    /// `glIndex*`: the current colour index (allowed inside `glBegin`).
    pub fn index(&mut self, index: f32) {
        compile!(self; |c| c.index(index));
        self.state.current.index = index;
    }

    /// `glClearIndex`.
    pub fn clear_index(&mut self, index: f32) {
        compile!(self; |c| c.clear_index(index));
        if self.outside_begin() {
            self.state.raster.color_index.0 = index;
        }
    }

    /// `glIndexMask`.
    pub fn index_mask(&mut self, mask: u32) {
        compile!(self; |c| c.index_mask(mask));
        if self.outside_begin() {
            self.state.raster.color_index.1 = mask;
        }
    }

    /// `glDrawBuffer`.
    pub fn draw_buffer(&mut self, buffer: ColorBuffer) {
        compile!(self; |c| c.draw_buffer(buffer));
        if !self.outside_begin() {
            return;
        }
        match self.names_buffer(buffer, true) {
            Some(_) => self.state.raster.draw_buffer = buffer,
            None => self.error.set(GlError::InvalidOperation),
        }
    }

    /// Whether `buffer` is one the framebuffer drawn into (`draw`) or read
    /// from has: a framebuffer object has `GL_COLOR_ATTACHMENT0` (and
    /// `GL_NONE`), the window its front and back buffers.
    fn names_buffer(&self, buffer: ColorBuffer, draw: bool) -> Option<bool> {
        if self.object_bound(draw) {
            return matches!(buffer, ColorBuffer::None | ColorBuffer::ColorAttachment0).then_some(true);
        }
        if buffer == ColorBuffer::ColorAttachment0 {
            return None;
        }
        buffer.plane(self.window_framebuffer().double_buffered())
    }

    /// `glReadBuffer`.
    pub fn read_buffer(&mut self, buffer: ColorBuffer) {
        compile!(self; |c| c.read_buffer(buffer));
        if !self.outside_begin() {
            return;
        }
        // Mesa reads GL_FRONT_AND_BACK as the front buffer.
        match self.names_buffer(buffer, false) {
            Some(_) => self.state.raster.read_buffer = buffer,
            None => self.error.set(GlError::InvalidOperation),
        }
    }

    /// Run `draw` against the colour buffer(s) `glDrawBuffer` names.
    fn with_draw_buffer(&mut self, draw: impl Fn(&mut Self)) {
        // Selection and feedback draw nothing.
        if !self.rendering() || !self.draw_target_ready() {
            return;
        }
        // While an occlusion query is active, each plane's draws count the
        // fragments that pass into its counter.
        let counter = self.queries.counter();
        self.for_each_sample(|c| {
            c.framebuffer.samples_passed = counter.clone();
            c.with_draw_buffer_plane(&draw);
            c.framebuffer.samples_passed = None;
        });
    }

    /// Run `change` on each sample plane of a multisample framebuffer in
    /// turn (`Context::framebuffer` being that plane meanwhile), or once on
    /// a single-sample one.
    pub(crate) fn for_each_sample(&mut self, mut change: impl FnMut(&mut Self)) {
        let Some(mut planes) = self.framebuffer.take_samples() else {
            return change(self);
        };
        for plane in &mut planes {
            std::mem::swap(&mut self.framebuffer, plane);
            change(self);
            std::mem::swap(&mut self.framebuffer, plane);
        }
        self.framebuffer.put_back_samples(planes);
    }

    fn with_draw_buffer_plane(&mut self, draw: &impl Fn(&mut Self)) {
        let buffer = self.state.raster.draw_buffer;
        let double = self.framebuffer.double_buffered();
        if buffer == ColorBuffer::None {
            // No colour buffer: depth (and stencil) still take the fragments.
            let mask = std::mem::take(&mut self.state.raster.color_mask); // all false
            draw(self);
            self.state.raster.color_mask = mask;
        } else if buffer.both(double) {
            // Every fragment goes to both: draw into the back, then into the
            // front from the same depth and stencil, so the same fragments pass.
            let (depth, stencil) = (self.framebuffer.depth.clone(), self.framebuffer.stencil.clone());
            self.framebuffer.select(false);
            draw(self);
            let depth = std::mem::replace(&mut self.framebuffer.depth, depth);
            let stencil = std::mem::replace(&mut self.framebuffer.stencil, stencil);
            self.framebuffer.select(true);
            // The same fragments again: an occlusion query counts them once.
            let counter = self.framebuffer.samples_passed.take();
            draw(self);
            self.framebuffer.samples_passed = counter;
            (self.framebuffer.depth, self.framebuffer.stencil) = (depth, stencil);
        } else {
            self.framebuffer.select(buffer.plane(double).unwrap_or(true));
            draw(self);
        }
    }

    /// A scalar form (`glTexParameterf`, `glTexGenf`, `glLightModelf`, …)
    /// given a vector parameter: `GL_INVALID_ENUM` as GL names it — but
    /// between `glBegin` and `glEnd`, where the command itself is refused
    /// first, `GL_INVALID_OPERATION`; compiled into a list, decided when the
    /// list runs.
    pub fn refuse_vector_pname(&mut self) {
        compile!(self; |c| c.refuse_vector_pname());
        if self.outside_begin_end() {
            self.error.set(GlError::InvalidEnum);
        }
    }

    /// An argument error of a command display lists compile (see
    /// [`Context::refuse_vector_pname`] for scalar forms).
    pub fn command_error(&mut self, e: GlError) {
        compile!(self; |c| c.command_error(e));
        self.error.set(e);
    }

    /// Record an error (the C ABI uses this for enums it cannot convert).
    pub fn record_error(&mut self, e: GlError) {
        self.error.set(e);
    }

    /// Inside `glBegin`/`glEnd`.
    pub fn in_begin(&self) -> bool {
        self.begin_mode.is_some()
    }

    /// `false`, with `GL_INVALID_OPERATION`, between `glBegin` and `glEnd`
    /// (for queries and client-state commands, which flush nothing).
    pub fn outside_begin_end(&mut self) -> bool {
        if self.begin_mode.is_some() {
            self.error.set(GlError::InvalidOperation);
            return false;
        }
        true
    }

    /// For state commands illegal between `glBegin` and `glEnd`: as
    /// [`Context::outside_begin_end`], and outside it the vertex format
    /// starts afresh.
    pub(crate) fn outside_begin(&mut self) -> bool {
        if !self.outside_begin_end() {
            return false;
        }
        // Mesa flushes its vertices (FLUSH_VERTICES) before each such command.
        self.format_has_position = false;
        self.format_has_color = false;
        true
    }

    fn current_matrix(&mut self) -> &mut Matrix {
        self.state.transform.current_stack(self.state.texture.active).top_mut()
    }

    /// `glIsEnabled`.
    pub fn is_enabled(&self, cap: Capability) -> bool {
        let s = &self.state;
        match cap {
            Capability::Lighting => s.lighting.enabled,
            Capability::Light(i) => s.lighting.lights[i as usize].enabled,
            Capability::ColorMaterial => s.lighting.color_material_enabled,
            Capability::Normalize => s.transform.normalize,
            Capability::RescaleNormal => s.transform.rescale_normal,
            Capability::DepthTest => s.raster.depth_test,
            Capability::CullFace => s.raster.cull_enabled,
            Capability::ScissorTest => s.raster.scissor_test,
            Capability::Dither => s.raster.dither,
            Capability::AlphaTest => s.raster.alpha_test,
            Capability::StencilTest => s.raster.stencil_test,
            Capability::Blend => s.raster.blend,
            Capability::ColorLogicOp => s.raster.logic_op_enabled,
            Capability::PolygonOffset(k) => s.raster.polygon_offset_enabled[k as usize],
            Capability::ClipPlane(i) => s.transform.clip_enabled[i as usize],
            Capability::Texture(t) => s.texture.unit().enabled[t as usize],
            Capability::TexGen(k) => s.texture.unit().texgen[k as usize].enabled,
            Capability::Fog => s.fog.enabled,
            Capability::Stored(v) => s.stored_cap(v),
        }
    }

    /// `glIsEnabled` for client arrays.
    pub fn is_array_enabled(&self, array: ClientArray) -> bool {
        self.array(array).enabled
    }

    /// The state of one client array.
    pub fn array(&self, array: ClientArray) -> &ArrayPointer {
        match array {
            ClientArray::Vertex => &self.arrays.vertex,
            ClientArray::Normal => &self.arrays.normal,
            ClientArray::Color => &self.arrays.color,
            ClientArray::TexCoord => &self.arrays.texcoord[self.state.texture.client_active],
            ClientArray::EdgeFlag => &self.arrays.edge_flag,
            ClientArray::SecondaryColor => &self.arrays.secondary_color,
            ClientArray::FogCoord => &self.arrays.fog_coord,
            ClientArray::Index => &self.arrays.index,
        }
    }

    /// Mutable state of one client array.
    pub fn array_mut(&mut self, array: ClientArray) -> &mut ArrayPointer {
        match array {
            ClientArray::Vertex => &mut self.arrays.vertex,
            ClientArray::Normal => &mut self.arrays.normal,
            ClientArray::Color => &mut self.arrays.color,
            ClientArray::TexCoord => &mut self.arrays.texcoord[self.state.texture.client_active],
            ClientArray::EdgeFlag => &mut self.arrays.edge_flag,
            ClientArray::SecondaryColor => &mut self.arrays.secondary_color,
            ClientArray::FogCoord => &mut self.arrays.fog_coord,
            ClientArray::Index => &mut self.arrays.index,
        }
    }

    fn set_capability(&mut self, cap: Capability, on: bool) {
        compile!(self; |c| c.set_capability(cap, on));
        if !self.outside_begin() {
            return;
        }
        let s = &mut self.state;
        match cap {
            Capability::Lighting => s.lighting.enabled = on,
            Capability::Light(i) => s.lighting.lights[i as usize].enabled = on,
            Capability::ColorMaterial => {
                s.lighting.color_material_enabled = on;
                if on {
                    let c = s.current.color;
                    s.lighting.apply_color_material(c);
                }
            }
            Capability::Normalize => s.transform.normalize = on,
            Capability::RescaleNormal => s.transform.rescale_normal = on,
            Capability::DepthTest => s.raster.depth_test = on,
            Capability::CullFace => s.raster.cull_enabled = on,
            Capability::ScissorTest => s.raster.scissor_test = on,
            Capability::Dither => s.raster.dither = on,
            Capability::AlphaTest => s.raster.alpha_test = on,
            Capability::StencilTest => s.raster.stencil_test = on,
            Capability::Blend => s.raster.blend = on,
            Capability::ColorLogicOp => s.raster.logic_op_enabled = on,
            Capability::PolygonOffset(k) => s.raster.polygon_offset_enabled[k as usize] = on,
            Capability::ClipPlane(i) => s.transform.clip_enabled[i as usize] = on,
            Capability::Texture(t) => s.texture.unit_mut().enabled[t as usize] = on,
            Capability::TexGen(k) => s.texture.unit_mut().texgen[k as usize].enabled = on,
            Capability::Fog => s.fog.enabled = on,
            Capability::Stored(v) => match s.stored_caps.iter_mut().find(|(c, _)| *c == v) {
                Some(entry) => entry.1 = on,
                None => s.stored_caps.push((v, on)),
            },
        }
    }

    /// `glEnableClientState` / `glDisableClientState`.
    pub fn set_client_state(&mut self, array: ClientArray, on: bool) {
        if !self.outside_begin_end() {
            return;
        }
        self.array_mut(array).enabled = on;
    }

    /// `gl*Pointer`: validate and store a client array pointer.
    pub fn set_array_pointer(&mut self, array: ClientArray, size: i32, ty: DataType, stride: i32, address: usize) {
        if !self.outside_begin_end() {
            return;
        }
        let sizes: &[i32] = match array {
            ClientArray::Vertex => &[2, 3, 4],
            ClientArray::Normal => &[3],
            ClientArray::Color | ClientArray::SecondaryColor => &[3, 4],
            ClientArray::TexCoord => &[1, 2, 3, 4],
            ClientArray::EdgeFlag | ClientArray::FogCoord | ClientArray::Index => &[1],
        };
        let types: &[DataType] = match array {
            ClientArray::Vertex | ClientArray::TexCoord => {
                &[DataType::Short, DataType::Int, DataType::Float, DataType::Double]
            }
            ClientArray::Normal => &[DataType::Byte, DataType::Short, DataType::Int, DataType::Float, DataType::Double],
            ClientArray::FogCoord => &[DataType::Float, DataType::Double],
            ClientArray::Color | ClientArray::SecondaryColor => &[
                DataType::Byte,
                DataType::UnsignedByte,
                DataType::Short,
                DataType::UnsignedShort,
                DataType::Int,
                DataType::UnsignedInt,
                DataType::Float,
                DataType::Double,
            ],
            ClientArray::EdgeFlag => &[DataType::UnsignedByte],
            ClientArray::Index => {
                &[DataType::UnsignedByte, DataType::Short, DataType::Int, DataType::Float, DataType::Double]
            }
        };
        // Mesa bounds strides by GL_MAX_VERTEX_ATTRIB_STRIDE (2048) in every
        // profile: a larger one is GL_INVALID_VALUE, as a negative one.
        if !sizes.contains(&size) || !(0..=MAX_VERTEX_ATTRIB_STRIDE).contains(&stride) {
            self.error.set(GlError::InvalidValue);
            return;
        }
        if !types.contains(&ty) {
            self.error.set(GlError::InvalidEnum);
            return;
        }
        let buffer = self.buffers.array;
        let p = self.array_mut(array);
        p.size = size;
        p.ty = ty;
        p.stride = stride;
        p.address = address;
        p.buffer = buffer;
    }

    /// `glRect`: a polygon in the z = 0 plane.
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) {
        compile!(self; |c| c.rect(x1, y1, x2, y2));
        if !self.outside_begin() {
            return;
        }
        self.begin(PrimitiveMode::Polygon);
        self.vertex2(x1, y1);
        self.vertex2(x2, y1);
        self.vertex2(x2, y2);
        self.vertex2(x1, y2);
        self.end();
    }

    /// `glGetError`: the pending error, cleared. Between `glBegin` and `glEnd`
    /// the call itself is an error (`GL_INVALID_OPERATION`) and reports none.
    pub fn take_error(&mut self) -> Option<GlError> {
        if self.in_begin() {
            self.error.set(GlError::InvalidOperation);
            return None;
        }
        self.error.take()
    }

    /// `glGetString`.
    pub fn get_string(&self, name: StringName) -> &'static str {
        match name {
            StringName::Vendor => "gerel\0",
            StringName::Renderer => "gerel software rasterizer\0",
            StringName::Version => concat!(gl_version!(), " gerel ", env!("CARGO_PKG_VERSION"), "\0"),
            // Mesa ends the list with a space; programs that split it (piglit's glinfo) rely on that.
            StringName::Extensions => concat!(
                "GL_ARB_depth_buffer_float GL_ARB_depth_texture GL_ARB_framebuffer_object GL_ARB_map_buffer_range GL_ARB_multisample GL_ARB_multitexture GL_ARB_shadow GL_ARB_texture_border_clamp GL_ARB_texture_env_add ",
                "GL_ARB_texture_cube_map GL_ARB_texture_env_combine ",
                "GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 GL_ARB_texture_mirrored_repeat ",
                "GL_ARB_texture_non_power_of_two GL_ARB_texture_rectangle GL_ARB_texture_rg GL_ARB_transpose_matrix GL_ARB_vertex_buffer_object GL_ARB_window_pos ",
                "GL_ARB_point_parameters GL_ARB_point_sprite GL_EXT_point_parameters GL_EXT_fog_coord GL_EXT_secondary_color GL_EXT_multi_draw_arrays ",
                "GL_EXT_compiled_vertex_array GL_EXT_draw_range_elements GL_MESA_window_pos GL_ARB_occlusion_query ",
                "GL_EXT_blend_color GL_EXT_blend_equation_separate GL_EXT_blend_func_separate GL_EXT_blend_minmax ",
                "GL_EXT_framebuffer_blit GL_EXT_framebuffer_multisample GL_EXT_framebuffer_object GL_EXT_packed_depth_stencil ",
                "GL_EXT_blend_subtract GL_EXT_rescale_normal ",
                "GL_EXT_separate_specular_color GL_EXT_shadow_funcs GL_EXT_texture_cube_map GL_EXT_texture_env_add GL_EXT_texture_env_combine ",
                "GL_EXT_stencil_wrap GL_EXT_texture3D GL_EXT_vertex_array GL_EXT_texture_lod_bias GL_EXT_texture_object GL_NV_blend_square GL_SGIS_generate_mipmap GL_SGIS_texture_edge_clamp ",
                "GL_SGIS_texture_lod GL_ARB_texture_swizzle GL_EXT_texture_swizzle GL_EXT_texture_rectangle GL_NV_texture_rectangle \0"
            ),
        }
    }

    /// `glPixelStorei`.
    pub fn pixel_store(&mut self, pname: PixelStoreParam, value: i32) {
        if !self.outside_begin() {
            return;
        }
        let ps = &mut self.state.pixel_store;
        let align = matches!(pname, PixelStoreParam::PackAlignment | PixelStoreParam::UnpackAlignment);
        let flag = matches!(
            pname,
            PixelStoreParam::UnpackLsbFirst
                | PixelStoreParam::PackLsbFirst
                | PixelStoreParam::PackSwapBytes
                | PixelStoreParam::UnpackSwapBytes
        );
        if (align && ![1, 2, 4, 8].contains(&value)) || (!align && !flag && value < 0) {
            self.error.set(GlError::InvalidValue);
            return;
        }
        match pname {
            PixelStoreParam::PackAlignment => ps.pack_alignment = value,
            PixelStoreParam::PackRowLength => ps.pack_row_length = value,
            PixelStoreParam::PackSkipRows => ps.pack_skip_rows = value,
            PixelStoreParam::PackSkipPixels => ps.pack_skip_pixels = value,
            PixelStoreParam::UnpackAlignment => ps.unpack_alignment = value,
            PixelStoreParam::UnpackRowLength => ps.unpack_row_length = value,
            PixelStoreParam::UnpackSkipRows => ps.unpack_skip_rows = value,
            PixelStoreParam::UnpackSkipPixels => ps.unpack_skip_pixels = value,
            PixelStoreParam::UnpackLsbFirst => ps.unpack_lsb_first = value != 0,
            PixelStoreParam::PackLsbFirst => ps.other_flags[0] = value != 0,
            PixelStoreParam::PackSwapBytes => ps.other_flags[1] = value != 0,
            PixelStoreParam::UnpackSwapBytes => ps.other_flags[2] = value != 0,
            PixelStoreParam::PackImageHeight => ps.images[0] = value,
            PixelStoreParam::PackSkipImages => ps.images[1] = value,
            PixelStoreParam::UnpackImageHeight => ps.images[2] = value,
            PixelStoreParam::UnpackSkipImages => ps.images[3] = value,
        }
    }

    /// `glLineStipple`.
    pub fn line_stipple(&mut self, factor: i32, pattern: u16) {
        compile!(self; |c| c.line_stipple(factor, pattern));
        if self.outside_begin() {
            self.state.raster.line_stipple = (factor.clamp(1, 256) as u32, pattern);
        }
    }

    /// `glPushAttrib`.
    pub fn push_attrib(&mut self, mask: u32) {
        compile!(self; |c| c.push_attrib(mask));
        if !self.outside_begin() {
            return;
        }
        if self.attrib_stack.len() >= MAX_ATTRIB_DEPTH {
            self.error.set(GlError::StackOverflow);
            return;
        }
        self.attrib_stack.push((mask, self.state.clone()));
    }

    /// `glPopAttrib`: restores the groups its push named.
    pub fn pop_attrib(&mut self) {
        compile!(self; |c| c.pop_attrib());
        if !self.outside_begin() {
            return;
        }
        let Some((mask, saved)) = self.attrib_stack.pop() else {
            self.error.set(GlError::StackUnderflow);
            return;
        };
        self.restore_groups(mask, &saved);
    }

    /// `glXCopyContext`: take the attribute groups in `mask` from `from`.
    pub fn copy_state(&mut self, from: &State, mask: u32) {
        self.restore_groups(mask, from);
    }

    /// Set the attribute groups in `mask` (`GL_*_BIT`) to their values in `saved`.
    fn restore_groups(&mut self, mask: u32, saved: &State) {
        let s = &mut self.state;
        let has = |bit: u32| mask & bit != 0;
        if has(GL_CURRENT_BIT) {
            s.current = saved.current;
        }
        if has(GL_ENABLE_BIT) {
            s.lighting.enabled = saved.lighting.enabled;
            for i in 0..MAX_LIGHTS {
                s.lighting.lights[i].enabled = saved.lighting.lights[i].enabled;
            }
            s.lighting.color_material_enabled = saved.lighting.color_material_enabled;
            s.transform.normalize = saved.transform.normalize;
            s.transform.rescale_normal = saved.transform.rescale_normal;
            s.raster.depth_test = saved.raster.depth_test;
            s.raster.cull_enabled = saved.raster.cull_enabled;
            s.raster.scissor_test = saved.raster.scissor_test;
            s.raster.dither = saved.raster.dither;
            s.raster.alpha_test = saved.raster.alpha_test;
            s.raster.stencil_test = saved.raster.stencil_test;
            s.raster.blend = saved.raster.blend;
            s.raster.logic_op_enabled = saved.raster.logic_op_enabled;
            s.raster.polygon_offset_enabled = saved.raster.polygon_offset_enabled;
            s.transform.clip_enabled = saved.transform.clip_enabled;
            for (u, v) in s.texture.units.iter_mut().zip(&saved.texture.units) {
                u.enabled = v.enabled;
                for (g, h) in u.texgen.iter_mut().zip(&v.texgen) {
                    g.enabled = h.enabled;
                }
            }
            s.stored_caps = saved.stored_caps.clone();
        }
        if has(GL_MULTISAMPLE_BIT) {
            s.sample_coverage = saved.sample_coverage;
            for cap in [GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE] {
                s.restore_stored_cap(saved, cap);
            }
        }
        if has(GL_EVAL_BIT) {
            s.eval_grid = saved.eval_grid;
            let caps = (0..9u32).flat_map(|k| [GL_MAP1_COLOR_4 + k, GL_MAP2_COLOR_4 + k]).chain([GL_AUTO_NORMAL]);
            for cap in caps {
                s.restore_stored_cap(saved, cap);
            }
        }
        if has(GL_FOG_BIT) {
            s.fog = saved.fog;
            // In the fog group as well as the enable group (GL 1.4's state
            // tables), though Mesa's glPopAttrib restores it with neither.
            s.restore_stored_cap(saved, GL_COLOR_SUM);
        }
        if has(GL_ENABLE_BIT) {
            s.fog.enabled = saved.fog.enabled;
        }
        if has(GL_TEXTURE_BIT) {
            // Units (enables, bindings, environment, generation) and the
            // active unit; the bound objects' parameters stay as they are now.
            s.texture = saved.texture.clone();
        }
        if has(GL_LIGHTING_BIT) {
            s.lighting = saved.lighting.clone();
            s.raster.shade_model = saved.raster.shade_model;
        }
        if has(GL_VIEWPORT_BIT) {
            s.viewport = saved.viewport;
        }
        if has(GL_TRANSFORM_BIT) {
            s.transform.clip_planes = saved.transform.clip_planes;
            s.transform.clip_enabled = saved.transform.clip_enabled;
            s.transform.mode = saved.transform.mode;
            s.transform.normalize = saved.transform.normalize;
            s.transform.rescale_normal = saved.transform.rescale_normal;
        }
        if has(GL_PIXEL_MODE_BIT) {
            s.raster.read_buffer = saved.raster.read_buffer;
        }
        if has(GL_COLOR_BUFFER_BIT) {
            s.raster.alpha_test = saved.raster.alpha_test;
            s.raster.alpha_func = saved.raster.alpha_func;
            s.raster.blend = saved.raster.blend;
            s.raster.blend_func = saved.raster.blend_func;
            s.raster.blend_equation = saved.raster.blend_equation;
            s.raster.blend_color = saved.raster.blend_color;
            s.raster.logic_op_enabled = saved.raster.logic_op_enabled;
            s.raster.logic_op = saved.raster.logic_op;
            s.raster.draw_buffer = saved.raster.draw_buffer;
            s.raster.clear_color = saved.raster.clear_color;
            s.raster.color_index = saved.raster.color_index;
            s.raster.color_mask = saved.raster.color_mask;
            s.raster.dither = saved.raster.dither;
        }
        if has(GL_ACCUM_BUFFER_BIT) {
            s.raster.clear_accum = saved.raster.clear_accum;
        }
        if has(GL_DEPTH_BUFFER_BIT) {
            s.raster.depth_test = saved.raster.depth_test;
            s.raster.depth_func = saved.raster.depth_func;
            s.raster.depth_mask = saved.raster.depth_mask;
            s.raster.clear_depth = saved.raster.clear_depth;
        }
        if has(GL_STENCIL_BUFFER_BIT) {
            s.raster.stencil_test = saved.raster.stencil_test;
            s.raster.stencil = saved.raster.stencil;
            s.raster.clear_stencil = saved.raster.clear_stencil;
        }
        if has(GL_POLYGON_BIT) {
            s.raster.cull_enabled = saved.raster.cull_enabled;
            s.raster.cull_face = saved.raster.cull_face;
            s.raster.front_face = saved.raster.front_face;
            s.raster.polygon_mode = saved.raster.polygon_mode;
            s.raster.polygon_offset_enabled = saved.raster.polygon_offset_enabled;
            s.raster.polygon_offset = saved.raster.polygon_offset;
            s.restore_stored_cap(saved, GL_POLYGON_STIPPLE);
        }
        if has(GL_POLYGON_STIPPLE_BIT) {
            s.raster.polygon_stipple = saved.raster.polygon_stipple;
        }
        if has(GL_POINT_BIT) {
            s.raster.point_size = saved.raster.point_size;
            s.raster.point_params = saved.raster.point_params;
            s.restore_stored_cap(saved, GL_POINT_SPRITE);
        }
        if has(GL_LINE_BIT) {
            s.raster.line_width = saved.raster.line_width;
            s.raster.line_stipple = saved.raster.line_stipple;
            s.restore_stored_cap(saved, GL_LINE_STIPPLE);
        }
        if has(GL_SCISSOR_BIT) {
            s.raster.scissor_test = saved.raster.scissor_test;
            s.raster.scissor = saved.raster.scissor;
        }
        if has(GL_HINT_BIT) {
            s.raster.hints = saved.raster.hints;
        }
        if has(GL_LIST_BIT) {
            s.list_base = saved.list_base;
        }
    }

    /// `glPushClientAttrib` (the vertex-array group).
    pub fn push_client_attrib(&mut self, _mask: u32) {
        if !self.outside_begin_end() {
            return;
        }
        if self.client_attrib_stack.len() >= MAX_ATTRIB_DEPTH {
            self.error.set(GlError::StackOverflow);
            return;
        }
        self.client_attrib_stack.push(self.arrays);
    }

    /// `glPopClientAttrib`.
    pub fn pop_client_attrib(&mut self) {
        if !self.outside_begin_end() {
            return;
        }
        match self.client_attrib_stack.pop() {
            Some(a) => self.arrays = a,
            None => self.error.set(GlError::StackUnderflow),
        }
    }

    /// `glHint`.
    pub fn hint(&mut self, target: HintTarget, mode: HintMode) {
        compile!(self; |c| c.hint(target, mode));
        if !self.outside_begin() {
            return;
        }
        let i = match target {
            HintTarget::PerspectiveCorrection => 0,
            HintTarget::PointSmooth => 1,
            HintTarget::LineSmooth => 2,
            HintTarget::PolygonSmooth => 3,
            HintTarget::Fog => 4,
        };
        self.state.raster.hints[i] = mode;
    }

    /// `glLoadTransposeMatrixf`.
    pub fn load_transpose_matrix(&mut self, m: &[f32; 16]) {
        self.load_matrix(&transpose(m));
    }

    /// `glMultTransposeMatrixf`.
    pub fn mult_transpose_matrix(&mut self, m: &[f32; 16]) {
        self.mult_matrix(&transpose(m));
    }

    /// `glGetLightfv`: `None` (and `GL_INVALID_ENUM`) for a light index out of range.
    pub fn get_light(&mut self, light: u8, pname: LightParam) -> Option<Vec<f32>> {
        if !self.outside_begin_end() {
            return None;
        }
        if light as usize >= MAX_LIGHTS {
            self.error.set(GlError::InvalidEnum);
            return None;
        }
        let l = &self.state.lighting.lights[light as usize];
        Some(match pname {
            LightParam::Ambient => l.ambient.to_vec(),
            LightParam::Diffuse => l.diffuse.to_vec(),
            LightParam::Specular => l.specular.to_vec(),
            LightParam::Position => l.eye_position.to_vec(),
            LightParam::SpotDirection => l.spot_direction.to_vec(),
            LightParam::SpotExponent => vec![l.spot_exponent],
            LightParam::SpotCutoff => vec![l.spot_cutoff],
            LightParam::ConstantAttenuation => vec![l.attenuation[0]],
            LightParam::LinearAttenuation => vec![l.attenuation[1]],
            LightParam::QuadraticAttenuation => vec![l.attenuation[2]],
        })
    }

    /// `glGetMaterialfv`: `face` must be `GL_FRONT` or `GL_BACK`.
    pub fn get_material(&mut self, face: Face, pname: MaterialParam) -> Option<Vec<f32>> {
        if !self.outside_begin_end() {
            return None;
        }
        let side = match face {
            Face::Front => 0,
            Face::Back => 1,
            Face::FrontAndBack => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        };
        let m = &self.state.lighting.materials[side];
        Some(match pname {
            MaterialParam::Ambient => m.ambient.to_vec(),
            MaterialParam::Diffuse => m.diffuse.to_vec(),
            MaterialParam::Specular => m.specular.to_vec(),
            MaterialParam::Emission => m.emission.to_vec(),
            MaterialParam::Shininess => vec![m.shininess],
            MaterialParam::ColorIndexes => m.color_indexes.to_vec(),
            MaterialParam::AmbientAndDiffuse => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        })
    }

    /// The values of a `glGet` query. `glGet` is a table keyed by raw
    /// enumerants, so this is the one core function that takes one.
    pub fn get(&mut self, pname: u32) -> Option<Vec<f64>> {
        let s = &self.state;
        let b = |v: bool| if v { 1.0 } else { 0.0 };
        let f4 = |v: [f32; 4]| v.iter().map(|&x| x as f64).collect::<Vec<_>>();
        let m16 = |m: &[f32; 16]| m.iter().map(|&x| x as f64).collect::<Vec<_>>();
        let rect = |r: Rect| vec![r.x as f64, r.y as f64, r.width as f64, r.height as f64];
        let light_base = GL_LIGHT0;
        let v = match pname {
            GL_CURRENT_COLOR => f4(s.current.color),
            GL_CURRENT_NORMAL => s.current.normal.iter().map(|&x| x as f64).collect(),
            GL_EDGE_FLAG => vec![b(s.current.edge_flag)],
            GL_MATRIX_MODE => vec![s.transform.mode as u32 as f64],
            GL_MODELVIEW_MATRIX => m16(&s.transform.modelview.top().m),
            GL_PROJECTION_MATRIX => m16(&s.transform.projection.top().m),
            GL_TEXTURE_MATRIX => m16(&s.transform.texture[s.texture.active].top().m),
            GL_TRANSPOSE_MODELVIEW_MATRIX => m16(&transpose(&s.transform.modelview.top().m)),
            GL_TRANSPOSE_PROJECTION_MATRIX => m16(&transpose(&s.transform.projection.top().m)),
            GL_MODELVIEW_STACK_DEPTH => vec![s.transform.modelview.depth() as f64],
            GL_PROJECTION_STACK_DEPTH => vec![s.transform.projection.depth() as f64],
            GL_TEXTURE_STACK_DEPTH => vec![s.transform.texture[s.texture.active].depth() as f64],
            GL_MAX_MODELVIEW_STACK_DEPTH => vec![s.transform.modelview.max_depth() as f64],
            GL_MAX_PROJECTION_STACK_DEPTH => vec![s.transform.projection.max_depth() as f64],
            GL_MAX_TEXTURE_STACK_DEPTH => vec![s.transform.texture[0].max_depth() as f64],
            GL_MAX_ATTRIB_STACK_DEPTH | GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => vec![MAX_ATTRIB_DEPTH as f64],
            GL_ATTRIB_STACK_DEPTH => vec![self.attrib_stack.len() as f64],
            GL_VIEWPORT => rect(s.viewport.rect),
            GL_DEPTH_RANGE => s.viewport.depth_range.to_vec(),
            GL_MAX_VIEWPORT_DIMS => vec![MAX_VIEWPORT as f64; 2],
            GL_MAX_LIGHTS => vec![MAX_LIGHTS as f64],
            GL_LIST_BASE => vec![s.list_base as f64],
            GL_LIST_INDEX => vec![self.lists.open_list().map_or(0.0, |(id, _)| id as f64)],
            GL_LIST_MODE => vec![self.lists.open_list().map_or(0.0, |(_, mode)| mode as u32 as f64)],
            GL_MAX_LIST_NESTING => vec![MAX_LIST_NESTING as f64],
            GL_MAX_CLIP_PLANES => vec![MAX_CLIP_PLANES as f64],
            GL_SUBPIXEL_BITS => vec![8.0],
            GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS | GL_ALPHA_BITS => {
                // The channels the draw buffer holds (a window without alpha,
                // a framebuffer object's RGB or RED image) have 8 bits.
                let channel = (pname - GL_RED_BITS) as usize;
                vec![if self.framebuffer.channels[channel] { 8.0 } else { 0.0 }]
            }
            GL_DEPTH_BITS => vec![self.framebuffer.depth_bits as f64],
            GL_STENCIL_BITS => vec![self.framebuffer.stencil_bits as f64],
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
                vec![self.framebuffer.accum_bits() as f64]
            }
            GL_ACCUM_CLEAR_VALUE => f4(s.raster.clear_accum),
            GL_DOUBLEBUFFER => vec![b(self.framebuffer.double_buffered())],
            GL_DRAW_BUFFER => vec![s.raster.draw_buffer as u32 as f64],
            GL_READ_BUFFER => vec![s.raster.read_buffer as u32 as f64],
            GL_LIGHT_MODEL_AMBIENT => f4(s.lighting.model.ambient),
            GL_LIGHT_MODEL_LOCAL_VIEWER => vec![b(s.lighting.model.local_viewer)],
            GL_LIGHT_MODEL_TWO_SIDE => vec![b(s.lighting.model.two_side)],
            GL_LIGHT_MODEL_COLOR_CONTROL => {
                vec![if s.lighting.model.separate_specular { GL_SEPARATE_SPECULAR_COLOR } else { GL_SINGLE_COLOR }
                    as f64]
            }
            GL_COLOR_MATERIAL_FACE => vec![s.lighting.color_material_face as u32 as f64],
            GL_COLOR_MATERIAL_PARAMETER => vec![s.lighting.color_material_param as u32 as f64],
            GL_SHADE_MODEL => vec![s.raster.shade_model as u32 as f64],
            GL_CULL_FACE_MODE => vec![s.raster.cull_face as u32 as f64],
            GL_FRONT_FACE => vec![s.raster.front_face as u32 as f64],
            GL_POLYGON_MODE => s.raster.polygon_mode.iter().map(|&m| m as u32 as f64).collect(),
            GL_POINT_SIZE => vec![s.raster.point_size as f64],
            // llvmpipe's limits, smooth and aliased alike.
            GL_POINT_SIZE_RANGE | GL_ALIASED_POINT_SIZE_RANGE => vec![1.0, 255.0],
            GL_POINT_SIZE_GRANULARITY => vec![0.125],
            GL_LINE_WIDTH => vec![s.raster.line_width as f64],
            GL_LINE_WIDTH_RANGE | GL_ALIASED_LINE_WIDTH_RANGE => vec![1.0, crate::tnl::MAX_LINE_WIDTH as f64],
            GL_LINE_WIDTH_GRANULARITY => vec![0.125],
            GL_DEPTH_FUNC => vec![s.raster.depth_func as u32 as f64],
            GL_DEPTH_WRITEMASK => vec![b(s.raster.depth_mask)],
            GL_DEPTH_CLEAR_VALUE => vec![s.raster.clear_depth],
            GL_STENCIL_CLEAR_VALUE => vec![s.raster.clear_stencil as f64],
            GL_ALPHA_TEST_FUNC => vec![s.raster.alpha_func.0 as u32 as f64],
            GL_ALPHA_TEST_REF => vec![s.raster.alpha_func.1 as f64],
            GL_BLEND_SRC | GL_BLEND_SRC_RGB => vec![s.raster.blend_func[0] as u32 as f64],
            GL_BLEND_DST | GL_BLEND_DST_RGB => vec![s.raster.blend_func[1] as u32 as f64],
            GL_BLEND_SRC_ALPHA => vec![s.raster.blend_func[2] as u32 as f64],
            GL_BLEND_DST_ALPHA => vec![s.raster.blend_func[3] as u32 as f64],
            GL_BLEND_EQUATION => vec![s.raster.blend_equation[0] as u32 as f64],
            GL_BLEND_EQUATION_ALPHA => vec![s.raster.blend_equation[1] as u32 as f64],
            GL_BLEND_COLOR => s.raster.blend_color.map(f64::from).to_vec(),
            GL_LINE_STIPPLE_PATTERN => vec![s.raster.line_stipple.1 as f64],
            GL_LINE_STIPPLE_REPEAT => vec![s.raster.line_stipple.0 as f64],
            GL_LOGIC_OP_MODE => vec![s.raster.logic_op as u32 as f64],
            GL_POLYGON_OFFSET_FACTOR => vec![s.raster.polygon_offset.0 as f64],
            GL_POLYGON_OFFSET_UNITS => vec![s.raster.polygon_offset.1 as f64],
            GL_STENCIL_FUNC => vec![s.raster.stencil.func as u32 as f64],
            GL_STENCIL_REF => vec![self.stencil_reference() as f64],
            GL_STENCIL_VALUE_MASK => vec![s.raster.stencil.value_mask as f64],
            GL_STENCIL_FAIL => vec![s.raster.stencil.ops[0] as u32 as f64],
            GL_STENCIL_PASS_DEPTH_FAIL => vec![s.raster.stencil.ops[1] as u32 as f64],
            GL_STENCIL_PASS_DEPTH_PASS => vec![s.raster.stencil.ops[2] as u32 as f64],
            GL_STENCIL_WRITEMASK => vec![s.raster.stencil.write_mask as f64],
            GL_COLOR_CLEAR_VALUE => f4(s.raster.clear_color),
            GL_CURRENT_INDEX => vec![s.current.index as f64],
            GL_INDEX_CLEAR_VALUE => vec![s.raster.color_index.0 as f64],
            // The mask as GL's integer query returns it (all ones: -1).
            GL_INDEX_WRITEMASK => vec![s.raster.color_index.1 as i32 as f64],
            GL_COLOR_WRITEMASK => s.raster.color_mask.iter().map(|&m| b(m)).collect(),
            GL_SCISSOR_BOX => rect(s.raster.scissor),
            GL_PACK_ALIGNMENT => vec![s.pixel_store.pack_alignment as f64],
            GL_PACK_ROW_LENGTH => vec![s.pixel_store.pack_row_length as f64],
            GL_PACK_SKIP_ROWS => vec![s.pixel_store.pack_skip_rows as f64],
            GL_PACK_SKIP_PIXELS => vec![s.pixel_store.pack_skip_pixels as f64],
            GL_UNPACK_ALIGNMENT => vec![s.pixel_store.unpack_alignment as f64],
            GL_UNPACK_ROW_LENGTH => vec![s.pixel_store.unpack_row_length as f64],
            GL_UNPACK_SKIP_ROWS => vec![s.pixel_store.unpack_skip_rows as f64],
            GL_UNPACK_SKIP_PIXELS => vec![s.pixel_store.unpack_skip_pixels as f64],
            GL_UNPACK_LSB_FIRST => vec![b(s.pixel_store.unpack_lsb_first)],
            GL_PACK_LSB_FIRST => vec![b(s.pixel_store.other_flags[0])],
            GL_PACK_SWAP_BYTES => vec![b(s.pixel_store.other_flags[1])],
            GL_UNPACK_SWAP_BYTES => vec![b(s.pixel_store.other_flags[2])],
            GL_PACK_IMAGE_HEIGHT => vec![s.pixel_store.images[0] as f64],
            GL_PACK_SKIP_IMAGES => vec![s.pixel_store.images[1] as f64],
            GL_UNPACK_IMAGE_HEIGHT => vec![s.pixel_store.images[2] as f64],
            GL_UNPACK_SKIP_IMAGES => vec![s.pixel_store.images[3] as f64],
            GL_PERSPECTIVE_CORRECTION_HINT => vec![s.raster.hints[0] as u32 as f64],
            GL_POINT_SMOOTH_HINT => vec![s.raster.hints[1] as u32 as f64],
            GL_LINE_SMOOTH_HINT => vec![s.raster.hints[2] as u32 as f64],
            GL_POLYGON_SMOOTH_HINT => vec![s.raster.hints[3] as u32 as f64],
            GL_FOG_HINT => vec![s.raster.hints[4] as u32 as f64],
            GL_VERTEX_ARRAY_SIZE => vec![self.arrays.vertex.size as f64],
            GL_VERTEX_ARRAY_TYPE => vec![self.arrays.vertex.ty as u32 as f64],
            GL_VERTEX_ARRAY_STRIDE => vec![self.arrays.vertex.stride as f64],
            GL_NORMAL_ARRAY_TYPE => vec![self.arrays.normal.ty as u32 as f64],
            GL_NORMAL_ARRAY_STRIDE => vec![self.arrays.normal.stride as f64],
            GL_COLOR_ARRAY_SIZE => vec![self.arrays.color.size as f64],
            GL_COLOR_ARRAY_TYPE => vec![self.arrays.color.ty as u32 as f64],
            GL_COLOR_ARRAY_STRIDE => vec![self.arrays.color.stride as f64],
            GL_TEXTURE_COORD_ARRAY_SIZE => vec![self.array(ClientArray::TexCoord).size as f64],
            GL_TEXTURE_COORD_ARRAY_TYPE => vec![self.array(ClientArray::TexCoord).ty as u32 as f64],
            GL_TEXTURE_COORD_ARRAY_STRIDE => vec![self.array(ClientArray::TexCoord).stride as f64],
            p if (light_base..light_base + 8).contains(&p) => {
                vec![b(s.lighting.lights[(p - light_base) as usize].enabled)]
            }
            // No multisample buffers and no compressed formats (GL 1.3 allows both).
            GL_SAMPLE_BUFFERS => vec![b(self.framebuffer.sample_count() > 0)],
            GL_SAMPLES => vec![self.framebuffer.sample_count() as f64],
            GL_NUM_COMPRESSED_TEXTURE_FORMATS => vec![0.0],
            GL_COMPRESSED_TEXTURE_FORMATS => Vec::new(),
            GL_SAMPLE_COVERAGE_VALUE => vec![s.sample_coverage.0 as f64],
            GL_SAMPLE_COVERAGE_INVERT => vec![b(s.sample_coverage.1)],
            GL_FOG_MODE => vec![s.fog.mode.to_gl() as f64],
            GL_FOG_DENSITY => vec![s.fog.density as f64],
            GL_FOG_START => vec![s.fog.start as f64],
            GL_FOG_END => vec![s.fog.end as f64],
            GL_FOG_INDEX => vec![s.fog.index as f64],
            GL_FOG_COLOR => f4(s.fog.color),
            p if self.texture_get(p).is_some() => self.texture_get(p).unwrap_or_default(),
            p if self.fbo_get(p).is_some() => self.fbo_get(p).unwrap_or_default(),
            p if self.select_get(p).is_some() => self.select_get(p).unwrap_or_default(),
            p if self.eval_get(p).is_some() => self.eval_get(p).unwrap_or_default(),
            p if self.pixel_get(p).is_some() => self.pixel_get(p).unwrap_or_default(),
            p if self.buffer_get(p).is_some() => self.buffer_get(p).unwrap_or_default(),
            p if self.vertex_attrib_get(p).is_some() => self.vertex_attrib_get(p).unwrap_or_default(),
            p => match (Capability::try_from(p), ClientArray::try_from(p)) {
                (Ok(cap), _) => vec![b(self.is_enabled(cap))],
                (_, Ok(a)) => vec![b(self.is_array_enabled(a))],
                _ => {
                    self.error.set(GlError::InvalidEnum);
                    return None;
                }
            },
        };
        Some(v)
    }

    /// `glSampleCoverage`.
    pub fn sample_coverage(&mut self, value: f32, invert: bool) {
        compile!(self; |c| c.sample_coverage(value, invert));
        if self.outside_begin() {
            self.state.sample_coverage = (value.clamp(0.0, 1.0), invert);
        }
    }

    /// `glFogfv` (the integer forms convert first; `GL_FOG_COLOR` normalized).
    pub fn fog(&mut self, pname: u32, values: &[f32]) {
        compile!(self, let values = values.to_vec(); |c| c.fog(pname, &values));
        if !self.outside_begin() {
            return;
        }
        let v0 = values.first().copied().unwrap_or(0.0);
        let f = &mut self.state.fog;
        match pname {
            GL_FOG_MODE => match crate::state::fog::FogMode::from_gl(v0 as u32) {
                Some(m) => f.mode = m,
                None => self.error.set(GlError::InvalidEnum),
            },
            GL_FOG_DENSITY if v0 < 0.0 => self.error.set(GlError::InvalidValue),
            GL_FOG_DENSITY => f.density = v0,
            GL_FOG_START => f.start = v0,
            GL_FOG_END => f.end = v0,
            GL_FOG_INDEX => f.index = v0,
            GL_FOG_COLOR if values.len() >= 4 => f.color = [0, 1, 2, 3].map(|k| values[k].clamp(0.0, 1.0)),
            GL_FOG_COORDINATE_SOURCE => self.fog_coord_source(v0 as u32),
            _ => self.error.set(GlError::InvalidEnum),
        }
    }

    /// `glMultiTexCoord4f(GL_TEXTURE0 + unit, ...)`; `unit` must be a valid unit.
    pub fn multi_tex_coord4(&mut self, unit: usize, t: [f32; 4]) {
        if unit >= crate::texture::MAX_TEXTURE_UNITS {
            return;
        }
        if self.lists.recording() && !self.lists.record(Command::TexCoord(unit as u8, t)) {
            return;
        }
        self.state.current.texcoord[unit] = t;
    }

    /// Append one vertex to the batch, with the current attributes.
    fn emit_vertex(&mut self, position: [f32; 4]) {
        let c = &self.state.current;
        let material = self.batch.materials.len().saturating_sub(1) as u32;
        self.batch.vertices.push(VertexIn { position, material, ..VertexIn::with_current(c) });
        if let Some(carry) = self.pieces.full(&self.batch, &self.state) {
            let mut batch = std::mem::take(&mut self.batch);
            batch.uniform_color = self.batch_color_uniform();
            self.draw_batch(self.pieces.piece_mode(), &batch, self.begin_from_list);
            self.pieces.cut(&mut batch, carry);
            self.batch = batch;
        }
    }

    /// Whether the open primitive's vertices so far all have one colour
    /// (see `Batch::uniform_color`).
    fn batch_color_uniform(&self) -> bool {
        if self.begin_from_list { !self.lists.color_seen() } else { !self.format_has_color }
    }

    /// `glBegin`, from the application or (`from_list`) replayed from a display list.
    pub(crate) fn open_primitive(&mut self, mode: PrimitiveMode, from_list: bool) {
        if self.begin_mode.is_some() {
            return self.error.set(GlError::InvalidOperation);
        }
        // vbo_exec's glBegin: attributes given outside glBegin/glEnd with no
        // positions in the format become current values, not per-vertex.
        if !self.format_has_position {
            self.format_has_color = false;
        }
        self.begin_mode = Some(mode);
        self.pieces = crate::tnl::pieces::Pieces::new(mode);
        self.begin_from_list = from_list;
        self.batch.vertices.clear();
        self.batch.materials.clear();
        self.batch.materials.push(self.state.lighting.materials);
    }

    /// `glGetClipPlane`: the eye-space plane.
    pub fn get_clip_plane(&mut self, i: usize) -> Option<[f64; 4]> {
        if !self.outside_begin() {
            return None;
        }
        if i >= MAX_CLIP_PLANES {
            self.error.set(GlError::InvalidEnum);
            return None;
        }
        Some(self.state.transform.clip_planes[i].map(|v| v as f64))
    }

    /// The stencil reference clamped to the stencil buffer's range (what GL uses and reports).
    pub fn stencil_reference(&self) -> i32 {
        let max = (1i32 << self.framebuffer.stencil_bits.min(8)) - 1;
        self.state.raster.stencil.reference.clamp(0, max.max(0))
    }

    /// `glIsList`.
    pub fn is_list(&mut self, list: u32) -> bool {
        self.outside_begin() && self.lists.exists(list)
    }

    /// `glListBase`.
    pub fn list_base(&mut self, base: u32) {
        compile!(self; |c| c.list_base(base));
        if self.outside_begin() {
            self.state.list_base = base;
        }
    }

    /// `glCallLists`, the names already read from the caller's array (each is
    /// added to the list base when it runs).
    pub fn call_lists(&mut self, offsets: &[u32]) {
        compile!(self, let offsets = offsets.to_vec(); |c| c.call_lists(&offsets));
        for &offset in offsets {
            let id = self.state.list_base.wrapping_add(offset);
            self.execute_list(id);
        }
    }

    /// Compile an array draw into the open display list: GL dereferences the
    /// arrays now, as `glBegin`, one `glArrayElement` per element and `glEnd`
    /// would (only the attributes that come from arrays are stored).
    fn record_fetched(
        &mut self,
        mode: PrimitiveMode,
        count: usize,
        fetched: Fetched,
        fetch: &mut dyn FnMut(usize, &mut VertexIn),
    ) {
        let c = self.state.current;
        let mut body = Vec::with_capacity(count * 2);
        for i in 0..count {
            let mut v = VertexIn::with_current(&c);
            fetch(i, &mut v);
            if fetched.normal {
                body.push(Command::Normal(v.normal));
            }
            if fetched.color {
                body.push(Command::Color(v.color));
            }
            for (u, t) in v.texcoord.iter().enumerate() {
                if fetched.texcoord & (1 << u) != 0 {
                    body.push(Command::TexCoord(u as u8, *t));
                }
            }
            if fetched.edge_flag {
                let flag = v.edge_flag;
                body.push(Command::Call(Box::new(move |c: &mut Context| c.edge_flag(flag))));
            }
            if fetched.secondary_color {
                let [r, g, b] = v.secondary;
                body.push(Command::SecondaryColor([r, g, b]));
            }
            if fetched.fog_coord {
                let f = v.fog_coord;
                body.push(Command::Call(Box::new(move |c: &mut Context| c.fog_coord(f))));
            }
            body.push(Command::Vertex(v.position));
        }
        self.lists.record(Command::Arrays(mode, body));
    }

    /// Run a batch of vertices through the pipeline.
    fn draw_batch(&mut self, mode: PrimitiveMode, batch: &Batch, indexed: bool) {
        if !self.rendering() {
            if self.render_mode == GL_FEEDBACK {
                let layout = self.feedback.layout();
                let values = tnl::feedback(&self.state, &mut self.framebuffer, mode, batch, indexed, layout);
                self.feedback.write(&values);
            } else if let Some((near, far)) =
                tnl::select_depths(&self.state, &mut self.framebuffer, mode, batch, indexed)
            {
                self.selection.hit(near);
                self.selection.hit(far);
            }
            return;
        }
        self.with_draw_buffer(|c| tnl::draw(&c.state, &c.textures, &mut c.framebuffer, mode, batch, indexed));
    }

    /// Draw `count` array elements fetched by `fetch` (position in the
    /// draw → vertex); `index_of`, for an indexed draw, the array element at
    /// a position: a vertex named again soon after is fetched and transformed
    /// once (see [`ElementCache`]). Generic over both, so each caller's
    /// loop calls them inline: as `dyn` calls, one or two a position, they
    /// had been a third of a dense mesh's fetch.
    pub fn draw_fetched<I, F>(
        &mut self,
        mode: PrimitiveMode,
        count: usize,
        index_of: Option<&I>,
        fetched: Fetched,
        fetch: &mut F,
    ) where
        I: Fn(usize) -> usize + ?Sized,
        F: FnMut(usize, &mut VertexIn) + ?Sized,
    {
        // Inside a glBegin being compiled and executed: the error goes into
        // the list too, raised again each time it runs (Mesa's save_DrawArrays).
        if self.begin_mode.is_some() && self.lists.recording() {
            return self.command_error(GlError::InvalidOperation);
        }
        if !self.outside_begin() {
            return;
        }
        if self.lists.recording() {
            self.record_fetched(mode, count, fetched, &mut |k, v| fetch(k, v));
            if !self.lists.executing() {
                return;
            }
        }
        let indexed = index_of.is_some();
        // The batch's buffers kept from draw to draw (as the element table
        // is): its three allocations a draw were 2.6% of the instructions
        // of a frame of small draws (the wire teapot's 640).
        let mut batch = BATCH_SCRATCH.take();
        batch.vertices.clear();
        batch.vertices.reserve(count.min(PIECE_VERTICES));
        batch.elements.clear();
        if indexed {
            batch.elements.reserve(count.min(PIECE_ELEMENTS));
        }
        batch.materials.clear();
        batch.materials.push(self.state.lighting.materials);
        batch.uniform_color = !fetched.color && !fetched.secondary_color;
        let template = VertexIn::with_current(&self.state.current);
        let mut pieces = crate::tnl::pieces::Pieces::new(mode);
        let mut cache = indexed.then(|| {
            let mut table = ELEMENT_CACHE.take();
            table.start();
            table
        });
        for i in 0..count {
            // An indexed draw's element already fetched lately reuses its slot.
            let slot = match (index_of, cache.as_mut()) {
                (Some(index_of), Some(cache)) => Some(cache.slot(index_of(i), batch.vertices.len() as u32)),
                _ => None,
            };
            if slot.is_none_or(|s| s as usize == batch.vertices.len()) {
                // Fetched where it stays: a vertex built aside and pushed had been
                // two calls to memcpy (a tenth of a dense mesh's frame).
                batch.vertices.push(template);
                fetch(i, batch.vertices.last_mut().expect("pushed"));
            }
            batch.elements.extend(slot);
            if i + 1 < count
                && let Some(carry) = pieces.full(&batch, &self.state)
            {
                self.draw_batch(pieces.piece_mode(), &batch, indexed);
                pieces.cut(&mut batch, carry);
                // The slots it knew are gone with the piece.
                if let Some(table) = cache.as_mut() {
                    table.start();
                }
            }
        }
        // GL leaves the current normal/colour undefined after arrays; Mesa keeps the last.
        let mode = pieces.finish(&mut batch);
        self.draw_batch(mode, &batch, indexed);
        if let Some(table) = cache {
            ELEMENT_CACHE.set(table);
        }
        BATCH_SCRATCH.set(batch);
    }
}

/// The vertices an indexed draw fetched lately, by array element: a
/// direct-mapped table, as Mesa's vsplit keeps one, so an element named
/// again within a few hundred indices (the shared corners of a mesh's
/// triangles) reuses its slot. A miss fetches the vertex again, which
/// changes nothing but the time. One table a thread, kept from draw to
/// draw: a draw (or a piece of one) starts a new generation instead of
/// clearing it — a wire teapot is 640 draws of ten indices, and clearing a
/// 4 KB table for each was 11% of the instructions of `wire_shapes.c`.
#[derive(Default)]
struct ElementCache {
    /// (generation, element + 1, slot) per entry; an entry of another
    /// generation is empty (elements from u32::MAX on are not kept: always
    /// a miss).
    entries: Vec<(u32, u32, u32)>,
    generation: u32,
}

impl ElementCache {
    const SIZE: usize = 512;

    /// Forget every element: the slots they named are gone with the piece.
    fn start(&mut self) {
        self.entries.resize(Self::SIZE, (0, 0, 0));
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            // Wrapped: entries of generation 0 would look current.
            self.entries.fill((0, 0, 0));
            self.generation = 1;
        }
    }

    /// The slot of `element`: the one it was given, or `fresh`, which it
    /// now holds (the caller then fills slot `fresh`).
    fn slot(&mut self, element: usize, fresh: u32) -> u32 {
        let Some(key) = u32::try_from(element).ok().and_then(|e| e.checked_add(1)) else {
            return fresh;
        };
        let entry = &mut self.entries[element % Self::SIZE];
        if entry.0 == self.generation && entry.1 == key {
            return entry.2;
        }
        *entry = (self.generation, key, fresh);
        fresh
    }
}

thread_local! {
    /// The element table of indexed draws ([`ElementCache`]), taken by a
    /// draw and given back.
    static ELEMENT_CACHE: std::cell::Cell<ElementCache> = std::cell::Cell::new(ElementCache::default());
    /// The vertex batch of array draws, taken by a draw and given back.
    static BATCH_SCRATCH: std::cell::Cell<Batch> = std::cell::Cell::new(Batch::default());
}

use crate::tnl::pieces::{PIECE_ELEMENTS, PIECE_VERTICES};

fn transpose(m: &[f32; 16]) -> [f32; 16] {
    std::array::from_fn(|i| m[(i % 4) * 4 + i / 4])
}

/// Whether `bytes` (`None`: more than `usize` holds) can be allocated now:
/// tried, and freed at once, before storage of a size the application chose
/// is made, so that storage too large for the memory left is
/// `GL_OUT_OF_MEMORY` rather than an abort of the program (Rust's allocation
/// failure). The allocations that follow are of the sizes tried.
pub(crate) fn can_allocate(bytes: Option<usize>) -> bool {
    bytes.is_some_and(|b| Vec::<u8>::new().try_reserve_exact(b).is_ok())
}

fn finite_f32(v: f64) -> f32 {
    v as f32
}

impl Gl for Context {
    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        compile!(self; |c| c.viewport(x, y, width, height));
        if !self.outside_begin() {
            return;
        }
        if width < 0 || height < 0 {
            self.error.set(GlError::InvalidValue);
            return;
        }
        // The origin within GL_VIEWPORT_BOUNDS_RANGE, as Mesa clamps it.
        let (x, y) = (x.clamp(VIEWPORT_BOUNDS[0], VIEWPORT_BOUNDS[1]), y.clamp(VIEWPORT_BOUNDS[0], VIEWPORT_BOUNDS[1]));
        self.state.viewport.rect = Rect { x, y, width: width.min(MAX_VIEWPORT), height: height.min(MAX_VIEWPORT) };
    }

    fn depth_range(&mut self, near: f64, far: f64) {
        compile!(self; |c| c.depth_range(near, far));
        if self.outside_begin() {
            self.state.viewport.depth_range = [near.clamp(0.0, 1.0), far.clamp(0.0, 1.0)];
        }
    }

    fn matrix_mode(&mut self, mode: MatrixMode) {
        compile!(self; |c| c.matrix_mode(mode));
        if self.outside_begin() {
            self.state.transform.mode = mode;
        }
    }

    fn load_identity(&mut self) {
        compile!(self; |c| c.load_identity());
        if self.outside_begin() {
            *self.current_matrix() = Matrix::identity();
        }
    }

    fn load_matrix(&mut self, m: &[f32; 16]) {
        compile!(self, let m = *m; |c| c.load_matrix(&m));
        if self.outside_begin() {
            *self.current_matrix() = Matrix::from_cols(*m);
        }
    }

    fn mult_matrix(&mut self, m: &[f32; 16]) {
        compile!(self, let m = *m; |c| c.mult_matrix(&m));
        if self.outside_begin() {
            self.current_matrix().mult_general(m);
        }
    }

    fn push_matrix(&mut self) {
        compile!(self; |c| c.push_matrix());
        if self.outside_begin() && !self.state.transform.current_stack(self.state.texture.active).push() {
            self.error.set(GlError::StackOverflow);
        }
    }

    fn pop_matrix(&mut self) {
        compile!(self; |c| c.pop_matrix());
        if self.outside_begin() && !self.state.transform.current_stack(self.state.texture.active).pop() {
            self.error.set(GlError::StackUnderflow);
        }
    }

    fn translate(&mut self, x: f32, y: f32, z: f32) {
        compile!(self; |c| c.translate(x, y, z));
        if self.outside_begin() {
            self.current_matrix().translate(x, y, z);
        }
    }

    fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        compile!(self; |c| c.rotate(angle, x, y, z));
        if self.outside_begin() {
            self.current_matrix().rotate(angle, x, y, z);
        }
    }

    fn scale(&mut self, x: f32, y: f32, z: f32) {
        compile!(self; |c| c.scale(x, y, z));
        if self.outside_begin() {
            self.current_matrix().scale(x, y, z);
        }
    }

    fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        compile!(self; |c| c.ortho(l, r, b, t, n, f));
        if !self.outside_begin() {
            return;
        }
        if l == r || b == t || n == f {
            self.error.set(GlError::InvalidValue);
            return;
        }
        let a = [l, r, b, t, n, f].map(finite_f32);
        self.current_matrix().ortho(a[0], a[1], a[2], a[3], a[4], a[5]);
    }

    fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        compile!(self; |c| c.frustum(l, r, b, t, n, f));
        if !self.outside_begin() {
            return;
        }
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            self.error.set(GlError::InvalidValue);
            return;
        }
        let a = [l, r, b, t, n, f].map(finite_f32);
        self.current_matrix().frustum(a[0], a[1], a[2], a[3], a[4], a[5]);
    }

    fn enable(&mut self, cap: Capability) {
        self.set_capability(cap, true);
    }

    fn disable(&mut self, cap: Capability) {
        self.set_capability(cap, false);
    }

    fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        compile!(self; |c| c.clear_color(r, g, b, a));
        if self.outside_begin() {
            self.state.raster.clear_color = [r, g, b, a].map(|c| c.clamp(0.0, 1.0));
        }
    }

    fn clear_depth(&mut self, d: f64) {
        compile!(self; |c| c.clear_depth(d));
        if self.outside_begin() {
            self.state.raster.clear_depth = d.clamp(0.0, 1.0);
        }
    }

    fn clear(&mut self, mask: u32) {
        compile!(self; |c| c.clear(mask));
        if !self.outside_begin() {
            return;
        }
        let known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            self.error.set(GlError::InvalidValue);
            return;
        }
        // Mesa clears only in GL_RENDER mode.
        if !self.rendering() || !self.draw_target_ready() {
            return;
        }
        let region = tnl::draw_region(&self.state, &self.framebuffer);
        if region.x0 >= region.x1 || region.y0 >= region.y1 {
            return;
        }
        let rect = (region.x0 as usize, region.y0 as usize, region.x1 as usize, region.y1 as usize);
        if mask & GL_COLOR_BUFFER_BIT != 0 {
            self.with_draw_buffer(|c| {
                let r = &c.state.raster;
                let mask = c.framebuffer.writable(r.color_mask);
                c.framebuffer.clear_color(rect, r.clear_color.map(unorm8), mask);
            });
        }
        let r = &self.state.raster;
        if mask & GL_DEPTH_BUFFER_BIT != 0 && r.depth_mask {
            self.framebuffer.clear_depth(rect, unorm24(r.clear_depth as f32));
        }
        if mask & GL_STENCIL_BUFFER_BIT != 0 {
            self.framebuffer.clear_stencil(rect, r.clear_stencil as u8, r.stencil.write_mask as u8);
        }
        if mask & GL_ACCUM_BUFFER_BIT != 0 {
            self.clear_accum_buffer(rect);
        }
    }

    fn shade_model(&mut self, model: ShadeModel) {
        compile!(self; |c| c.shade_model(model));
        if self.outside_begin() {
            self.state.raster.shade_model = model;
        }
    }

    fn cull_face(&mut self, face: Face) {
        compile!(self; |c| c.cull_face(face));
        if self.outside_begin() {
            self.state.raster.cull_face = face;
        }
    }

    fn front_face(&mut self, dir: FrontFace) {
        compile!(self; |c| c.front_face(dir));
        if self.outside_begin() {
            self.state.raster.front_face = dir;
        }
    }

    fn polygon_mode(&mut self, face: Face, mode: PolygonMode) {
        compile!(self; |c| c.polygon_mode(face, mode));
        if self.outside_begin() {
            for &side in faces(face) {
                self.state.raster.polygon_mode[side] = mode;
            }
        }
    }

    fn depth_func(&mut self, func: CompareFunc) {
        compile!(self; |c| c.depth_func(func));
        if self.outside_begin() {
            self.state.raster.depth_func = func;
        }
    }

    fn depth_mask(&mut self, write: bool) {
        compile!(self; |c| c.depth_mask(write));
        if self.outside_begin() {
            self.state.raster.depth_mask = write;
        }
    }

    fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        compile!(self; |c| c.color_mask(r, g, b, a));
        if self.outside_begin() {
            self.state.raster.color_mask = [r, g, b, a];
        }
    }

    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        compile!(self; |c| c.scissor(x, y, width, height));
        if !self.outside_begin() {
            return;
        }
        if width < 0 || height < 0 {
            self.error.set(GlError::InvalidValue);
            return;
        }
        self.state.raster.scissor = Rect { x, y, width, height };
    }

    fn point_size(&mut self, size: f32) {
        compile!(self; |c| c.point_size(size));
        if !self.outside_begin() {
            return;
        }
        if size.is_nan() || size <= 0.0 {
            self.error.set(GlError::InvalidValue);
            return;
        }
        self.state.raster.point_size = size;
    }

    fn line_width(&mut self, width: f32) {
        compile!(self; |c| c.line_width(width));
        if !self.outside_begin() {
            return;
        }
        if width.is_nan() || width <= 0.0 {
            self.error.set(GlError::InvalidValue);
            return;
        }
        self.state.raster.line_width = width;
    }

    fn light(&mut self, light: u8, pname: LightParam, params: &[f32]) {
        compile!(self, let p = params.to_vec(); |c| c.light(light, pname, &p));
        if !self.outside_begin() {
            return;
        }
        if light as usize >= MAX_LIGHTS {
            self.error.set(GlError::InvalidEnum);
            return;
        }
        if params.len() < pname.count() {
            self.error.set(GlError::InvalidValue);
            return;
        }
        let p = params;
        let v = p[0];
        match pname {
            LightParam::SpotExponent if !(0.0..=128.0).contains(&v) => {
                return self.error.set(GlError::InvalidValue);
            }
            LightParam::SpotCutoff if !((0.0..=90.0).contains(&v) || v == 180.0) => {
                return self.error.set(GlError::InvalidValue);
            }
            LightParam::ConstantAttenuation | LightParam::LinearAttenuation | LightParam::QuadraticAttenuation
                if v.is_nan() || v < 0.0 =>
            {
                return self.error.set(GlError::InvalidValue);
            }
            _ => {}
        }
        let mv = self.state.transform.modelview.top().m;
        let l = &mut self.state.lighting.lights[light as usize];
        match pname {
            LightParam::Ambient => l.ambient = [p[0], p[1], p[2], p[3]],
            LightParam::Diffuse => l.diffuse = [p[0], p[1], p[2], p[3]],
            LightParam::Specular => l.specular = [p[0], p[1], p[2], p[3]],
            LightParam::Position => l.set_position(&mv, [p[0], p[1], p[2], p[3]]),
            LightParam::SpotDirection => l.set_spot_direction(&mv, [p[0], p[1], p[2]]),
            LightParam::SpotExponent => l.spot_exponent = v,
            LightParam::SpotCutoff => l.spot_cutoff = v,
            LightParam::ConstantAttenuation => l.attenuation[0] = v,
            LightParam::LinearAttenuation => l.attenuation[1] = v,
            LightParam::QuadraticAttenuation => l.attenuation[2] = v,
        }
    }

    fn light_model(&mut self, pname: LightModelParam, params: &[f32]) {
        compile!(self, let p = params.to_vec(); |c| c.light_model(pname, &p));
        if !self.outside_begin() {
            return;
        }
        let need = if pname == LightModelParam::Ambient { 4 } else { 1 };
        if params.len() < need {
            self.error.set(GlError::InvalidValue);
            return;
        }
        let m = &mut self.state.lighting.model;
        match pname {
            LightModelParam::Ambient => m.ambient = [params[0], params[1], params[2], params[3]],
            LightModelParam::LocalViewer => m.local_viewer = params[0] != 0.0,
            LightModelParam::TwoSide => m.two_side = params[0] != 0.0,
            LightModelParam::ColorControl => match params[0] as u32 {
                GL_SINGLE_COLOR => m.separate_specular = false,
                GL_SEPARATE_SPECULAR_COLOR => m.separate_specular = true,
                _ => self.error.set(GlError::InvalidEnum),
            },
        }
    }

    fn material(&mut self, face: Face, pname: MaterialParam, params: &[f32]) {
        compile!(self, let p = params.to_vec(); |c| c.material(face, pname, &p));
        if params.len() < pname.count() {
            self.error.set(GlError::InvalidValue);
            return;
        }
        if pname == MaterialParam::Shininess && !(0.0..=128.0).contains(&params[0]) {
            self.error.set(GlError::InvalidValue);
            return;
        }
        let p = params;
        for &side in faces(face) {
            let m = &mut self.state.lighting.materials[side];
            let c4 = || [p[0], p[1], p[2], p[3]];
            match pname {
                MaterialParam::Ambient => m.ambient = c4(),
                MaterialParam::Diffuse => m.diffuse = c4(),
                MaterialParam::Specular => m.specular = c4(),
                MaterialParam::Emission => m.emission = c4(),
                MaterialParam::Shininess => m.shininess = p[0],
                MaterialParam::AmbientAndDiffuse => {
                    m.ambient = c4();
                    m.diffuse = c4();
                }
                MaterialParam::ColorIndexes => m.color_indexes = [p[0], p[1], p[2]],
            }
        }
        // What colour material tracks keeps the current colour (Mesa ignores
        // glMaterial for those parameters while it is enabled).
        let color = self.state.current.color;
        self.state.lighting.apply_color_material(color);
        if self.in_begin() {
            // glMaterial between glBegin and glEnd applies from the next vertex on.
            // One equal to the last is not repeated: a primitive whose glMaterial
            // calls change nothing keeps one snapshot and is lit in lanes.
            let now = self.state.lighting.materials;
            if self.batch.materials.last() != Some(&now) {
                self.batch.materials.push(now);
            }
        }
    }

    fn color_material(&mut self, face: Face, mode: ColorMaterialParam) {
        compile!(self; |c| c.color_material(face, mode));
        if !self.outside_begin() {
            return;
        }
        self.state.lighting.color_material_face = face;
        self.state.lighting.color_material_param = mode;
        if self.state.lighting.color_material_enabled {
            let c = self.state.current.color;
            self.state.lighting.apply_color_material(c);
        }
    }

    fn begin(&mut self, mode: PrimitiveMode) {
        if self.lists.recording() && !self.lists.record(Command::Begin(mode)) {
            return;
        }
        self.open_primitive(mode, false);
    }

    fn end(&mut self) {
        if self.lists.recording() && !self.lists.record(Command::End) {
            return;
        }
        if self.begin_mode.take().is_none() {
            self.error.set(GlError::InvalidOperation);
            return;
        }
        let mut batch = std::mem::take(&mut self.batch);
        batch.uniform_color = self.batch_color_uniform();
        let mode = self.pieces.finish(&mut batch);
        self.draw_batch(mode, &batch, self.begin_from_list);
        self.batch = batch;
    }

    fn vertex4(&mut self, x: f32, y: f32, z: f32, w: f32) {
        if self.lists.recording() && !self.lists.record(Command::Vertex([x, y, z, w])) {
            return;
        }
        // Outside glBegin/glEnd a vertex is undefined behaviour in GL; Mesa ignores it.
        if self.in_begin() {
            self.format_has_position = true;
            self.emit_vertex([x, y, z, w]);
        }
    }

    fn normal3(&mut self, x: f32, y: f32, z: f32) {
        if self.lists.recording() && !self.lists.record(Command::Normal([x, y, z])) {
            return;
        }
        self.state.current.normal = [x, y, z];
    }

    fn color4(&mut self, r: f32, g: f32, b: f32, a: f32) {
        if self.lists.recording() && !self.lists.record(Command::Color([r, g, b, a])) {
            return;
        }
        self.state.current.color = [r, g, b, a];
        self.format_has_color = true;
        if self.state.lighting.color_material_enabled {
            self.state.lighting.apply_color_material([r, g, b, a]);
        }
    }

    fn tex_coord4(&mut self, s: f32, t: f32, r: f32, q: f32) {
        self.multi_tex_coord4(0, [s, t, r, q]);
    }

    fn edge_flag(&mut self, flag: bool) {
        compile!(self; |c| c.edge_flag(flag));
        self.state.current.edge_flag = flag;
    }

    fn draw_float_arrays(&mut self, mode: PrimitiveMode, arrays: &FloatArrays<'_>, elements: Elements<'_>) {
        let vsize = arrays.vertex.0.clamp(2, 4) as usize;
        let (indices, first, count) = match elements {
            Elements::Range { first, count } => (None, first, count),
            Elements::Indices(ix) => (Some(ix), 0, ix.len()),
        };
        let get = |data: &[f32], size: usize, i: usize, default: [f32; 4]| -> Option<[f32; 4]> {
            let s = data.get(i * size..i * size + size)?;
            let mut out = default;
            out[..size].copy_from_slice(s);
            Some(out)
        };
        let fetched = Fetched {
            normal: arrays.normal.is_some(),
            color: arrays.color.is_some(),
            texcoord: arrays.texcoord.is_some() as u8,
            ..Fetched::default()
        };
        let index_of = indices.map(|ix| move |k: usize| ix[k] as usize);
        self.draw_fetched(mode, count, index_of.as_ref(), fetched, &mut |k, v| {
            let i = indices.map_or(first + k, |ix| ix[k] as usize);
            if let Some(p) = get(arrays.vertex.1, vsize, i, [0.0, 0.0, 0.0, 1.0]) {
                v.position = p;
            } else {
                v.position = [f32::NAN; 4]; // out of range: the primitive is dropped
            }
            if let Some(n) = arrays.normal.and_then(|d| get(d, 3, i, [0.0; 4])) {
                v.normal = [n[0], n[1], n[2]];
            }
            if let Some(c) = arrays.color.and_then(|(s, d)| get(d, s as usize, i, [0.0, 0.0, 0.0, 1.0])) {
                v.color = c;
            }
            if let Some(t) = arrays.texcoord.and_then(|(s, d)| get(d, s as usize, i, [0.0, 0.0, 0.0, 1.0])) {
                v.texcoord[0] = t;
            }
        });
    }

    fn alpha_func(&mut self, func: CompareFunc, reference: f32) {
        compile!(self; |c| c.alpha_func(func, reference));
        if self.outside_begin() {
            // Mesa keeps the reference clamped for fixed-point colour buffers.
            self.state.raster.alpha_func = (func, reference.clamp(0.0, 1.0));
        }
    }

    fn blend_func(&mut self, src: BlendFactor, dst: BlendFactor) {
        self.blend_func_separate([src, dst, src, dst]);
    }

    fn blend_func_separate(&mut self, factors: [BlendFactor; 4]) {
        compile!(self; |c| c.blend_func_separate(factors));
        if self.outside_begin() {
            self.state.raster.blend_func = factors;
        }
    }

    fn blend_equation_separate(&mut self, rgb: BlendEquation, alpha: BlendEquation) {
        compile!(self; |c| c.blend_equation_separate(rgb, alpha));
        if self.outside_begin() {
            self.state.raster.blend_equation = [rgb, alpha];
        }
    }

    fn line_stipple(&mut self, factor: i32, pattern: u16) {
        Context::line_stipple(self, factor, pattern)
    }

    fn polygon_stipple(&mut self, mask: &[u8; 128]) {
        let ps = crate::state::PixelStore { unpack_alignment: 4, ..Default::default() };
        self.with_unpack(ps, |c| Context::polygon_stipple(c, mask));
    }

    fn blend_color(&mut self, color: [f32; 4]) {
        compile!(self; |c| c.blend_color(color));
        if self.outside_begin() {
            self.state.raster.blend_color = color.map(|x| x.clamp(0.0, 1.0));
        }
    }

    fn logic_op(&mut self, op: LogicOp) {
        compile!(self; |c| c.logic_op(op));
        if self.outside_begin() {
            self.state.raster.logic_op = op;
        }
    }

    fn stencil_func(&mut self, func: CompareFunc, reference: i32, mask: u32) {
        compile!(self; |c| c.stencil_func(func, reference, mask));
        if self.outside_begin() {
            let st = &mut self.state.raster.stencil;
            (st.func, st.reference, st.value_mask) = (func, reference, mask);
        }
    }

    fn stencil_op(&mut self, fail: StencilAction, depth_fail: StencilAction, depth_pass: StencilAction) {
        compile!(self; |c| c.stencil_op(fail, depth_fail, depth_pass));
        if self.outside_begin() {
            self.state.raster.stencil.ops = [fail, depth_fail, depth_pass];
        }
    }

    fn stencil_mask(&mut self, mask: u32) {
        compile!(self; |c| c.stencil_mask(mask));
        if self.outside_begin() {
            self.state.raster.stencil.write_mask = mask;
        }
    }

    fn clear_stencil(&mut self, s: i32) {
        compile!(self; |c| c.clear_stencil(s));
        if self.outside_begin() {
            self.state.raster.clear_stencil = s;
        }
    }

    fn polygon_offset(&mut self, factor: f32, units: f32) {
        compile!(self; |c| c.polygon_offset(factor, units));
        if self.outside_begin() {
            self.state.raster.polygon_offset = (factor, units);
        }
    }

    fn clip_plane(&mut self, i: usize, equation: [f64; 4]) {
        compile!(self; |c| c.clip_plane(i, equation));
        if !self.outside_begin() {
            return;
        }
        if i >= MAX_CLIP_PLANES {
            return self.error.set(GlError::InvalidEnum);
        }
        let inverse = self.state.transform.modelview.top().inverse();
        self.state.transform.clip_planes[i] =
            crate::state::matrix::transform_vector(equation.map(|v| v as f32), &inverse);
    }

    fn new_list(&mut self, list: u32, mode: ListMode) {
        if !self.outside_begin() {
            return;
        }
        if list == 0 {
            return self.error.set(GlError::InvalidValue);
        }
        if !self.lists.open(list, mode) {
            self.error.set(GlError::InvalidOperation);
        }
    }

    fn end_list(&mut self) {
        // Mesa reports a list closed inside an executed glBegin, and closes it.
        if self.in_begin() && self.lists.executing() {
            self.error.set(GlError::InvalidOperation);
        }
        if !self.lists.close() {
            self.error.set(GlError::InvalidOperation);
        }
    }

    fn call_list(&mut self, list: u32) {
        compile!(self; |c| c.call_list(list));
        if list == 0 {
            return self.error.set(GlError::InvalidValue);
        }
        self.execute_list(list);
    }

    fn gen_lists(&mut self, range: i32) -> u32 {
        if !self.outside_begin() {
            return 0;
        }
        if range < 0 {
            self.error.set(GlError::InvalidValue);
            return 0;
        }
        self.lists.reserve(range as u32)
    }

    fn delete_lists(&mut self, list: u32, range: i32) {
        if !self.outside_begin() {
            return;
        }
        if range < 0 {
            return self.error.set(GlError::InvalidValue);
        }
        self.lists.delete(list, range as u32);
    }

    fn gen_texture(&mut self) -> u32 {
        self.gen_textures(1).first().copied().unwrap_or(0)
    }

    fn bind_texture(&mut self, target: u32, name: u32) {
        Context::bind_texture(self, target, name)
    }

    fn tex_image_2d(
        &mut self,
        target: u32,
        level: i32,
        internal: i32,
        width: i32,
        height: i32,
        format: u32,
        ty: u32,
        data: &[u8],
    ) {
        let a = TexImageArgs {
            target,
            level,
            internal_format: internal,
            offset: [0; 3],
            size: [width, height, 1],
            border: 0,
            format,
            ty,
        };
        // Tightly packed rows, as the trait promises (whatever the caller's
        // row length and skips: gluBuild2DMipmaps had read its image twice so).
        let ps = self.tight_unpack();
        self.with_unpack(ps, |c| c.tex_image(a, Some(data)));
    }

    fn raster_pos(&mut self, position: [f32; 4]) {
        Context::raster_pos(self, position);
    }

    fn draw_pixels(&mut self, width: i32, height: i32, format: u32, ty: u32, data: &[u8]) {
        // Tightly packed rows, as the trait promises.
        let ps = self.tight_unpack();
        self.with_unpack(ps, |c| Context::draw_pixels(c, width, height, format, ty, data));
    }

    fn bitmap(&mut self, width: i32, height: i32, [xo, yo]: [f32; 2], [xm, ym]: [f32; 2], data: &[u8]) {
        let mut ps = crate::state::PixelStore {
            unpack_alignment: 1,
            unpack_row_length: 0,
            unpack_skip_rows: 0,
            unpack_skip_pixels: 0,
            unpack_lsb_first: false,
            ..self.state.pixel_store
        };
        ps.other_flags[2] = false; // GL_UNPACK_SWAP_BYTES
        self.with_unpack(ps, |c| Context::bitmap(c, width, height, xo, yo, xm, ym, data));
    }

    fn tex_image_3d(
        &mut self,
        target: u32,
        level: i32,
        internal: i32,
        size: [i32; 3],
        format: u32,
        ty: u32,
        data: &[u8],
    ) {
        let a = TexImageArgs { target, level, internal_format: internal, offset: [0; 3], size, border: 0, format, ty };
        let ps = self.tight_unpack();
        self.with_unpack(ps, |c| c.tex_image(a, Some(data)));
    }

    fn gen_framebuffer(&mut self) -> u32 {
        self.gen_fbo_names(1, false)[0]
    }

    fn bind_framebuffer(&mut self, target: u32, name: u32) {
        Context::bind_framebuffer(self, target, name)
    }

    fn framebuffer_texture_2d(&mut self, attachment: u32, textarget: u32, texture: u32, level: i32) {
        self.framebuffer_texture(GL_FRAMEBUFFER, attachment, textarget, texture, level, 0, 2)
    }

    fn attach_new_renderbuffer(&mut self, attachment: u32, internal: u32, width: i32, height: i32) -> u32 {
        let name = self.gen_fbo_names(1, true)[0];
        self.bind_renderbuffer(GL_RENDERBUFFER, name);
        self.renderbuffer_storage(GL_RENDERBUFFER, internal, width, height);
        self.framebuffer_renderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, name);
        name
    }

    fn tex_parameter(&mut self, target: u32, pname: u32, values: &[f32]) {
        Context::tex_parameter(self, target, pname, values)
    }

    fn tex_env(&mut self, pname: u32, values: &[f32]) {
        Context::tex_env(self, GL_TEXTURE_ENV, pname, values)
    }

    fn tex_gen(&mut self, coord: u32, pname: u32, values: &[f32]) {
        Context::tex_gen(self, coord, pname, &values.iter().map(|&v| v as f64).collect::<Vec<_>>())
    }

    fn active_texture(&mut self, unit: u32) {
        Context::active_texture(self, unit)
    }

    fn fog(&mut self, pname: u32, values: &[f32]) {
        Context::fog(self, pname, values)
    }

    fn compiling_list(&mut self) -> bool {
        self.lists.recording()
    }

    fn unpack_image_modes(&mut self) -> [i32; 2] {
        let images = self.state.pixel_store.images;
        [images[2], images[3]]
    }

    fn store_modes(&mut self) -> [[i32; 6]; 2] {
        let ps = &self.state.pixel_store;
        let [pack_lsb, pack_swap, unpack_swap] = ps.other_flags.map(i32::from);
        [
            [
                ps.unpack_alignment,
                ps.unpack_row_length,
                ps.unpack_skip_rows,
                ps.unpack_skip_pixels,
                ps.unpack_lsb_first as i32,
                unpack_swap,
            ],
            [ps.pack_alignment, ps.pack_row_length, ps.pack_skip_rows, ps.pack_skip_pixels, pack_lsb, pack_swap],
        ]
    }

    fn multi_tex_coord(&mut self, unit: u32, t: [f32; 4]) {
        if let Some(u) = unit.checked_sub(GL_TEXTURE0) {
            self.multi_tex_coord4(u as usize, t);
        }
    }

    fn finish(&mut self) {
        if !self.outside_begin_end() {
            return;
        }
        self.format_has_position = false;
        self.format_has_color = false;
    }

    fn get_error(&mut self) -> u32 {
        // Between glBegin and glEnd glGetError is itself an error (GL 1.5
        // §2.5): it records GL_INVALID_OPERATION and returns 0, as Mesa's.
        if !self.outside_begin_end() {
            return GL_NO_ERROR;
        }
        self.take_error().map_or(GL_NO_ERROR, |e| e as u32)
    }

    fn query_string(&mut self, name: u32) -> String {
        match StringName::try_from(name) {
            Ok(n) => Context::get_string(self, n).trim_end_matches('\0').to_string(),
            Err(_) => {
                self.record_error(GlError::InvalidEnum);
                String::new()
            }
        }
    }

    fn read_rgba(&mut self) -> Vec<u8> {
        self.framebuffer.resolve();
        self.framebuffer.rgba_bottom_up()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colour_material_tracks_the_current_colour_from_the_moment_it_is_enabled() {
        // GL 1.5 §2.14.3: while GL_COLOR_MATERIAL is enabled the chosen
        // parameters are the current colour, from glEnable on. Mesa keeps an
        // earlier glMaterial's value instead when no glColor follows (vbo
        // copies its stale material "attribute" back at the next flush, and
        // ffvertex_prog reads the material state when the colour is not a
        // per-vertex input); gerel follows GL, as drivers on hardware do.
        let mut c = Context::new(4, 4);
        let diffuse = |c: &mut Context| c.get_material(Face::Front, MaterialParam::Diffuse).unwrap();
        c.material(Face::Front, MaterialParam::Diffuse, &[0.5, 0.5, 0.5, 1.0]);
        c.color_material(Face::Front, ColorMaterialParam::Diffuse);
        c.set_capability(Capability::ColorMaterial, true);
        assert_eq!(diffuse(&mut c), [1.0; 4]);
        // A glMaterial of a tracked parameter does not outlive the tracking.
        c.material(Face::Front, MaterialParam::Diffuse, &[0.5, 0.5, 0.5, 1.0]);
        assert_eq!(diffuse(&mut c), [1.0; 4]);
        c.color4(0.25, 0.5, 0.75, 1.0);
        assert_eq!(diffuse(&mut c), [0.25, 0.5, 0.75, 1.0]);
        // Disabled, the last tracked colour stays.
        c.set_capability(Capability::ColorMaterial, false);
        c.color4(1.0, 0.0, 0.0, 1.0);
        assert_eq!(diffuse(&mut c), [0.25, 0.5, 0.75, 1.0]);
        assert_eq!(c.get_material(Face::Front, MaterialParam::Ambient).unwrap(), [0.2, 0.2, 0.2, 1.0]);
        assert_eq!(c.get_error(), GL_NO_ERROR);
    }

    #[test]
    fn a_glmaterial_inside_begin_that_changes_nothing_keeps_one_snapshot() {
        // More than one snapshot lights the primitive one vertex at a time.
        let mut c = Context::new(4, 4);
        let red = [1.0, 0.0, 0.0, 1.0];
        c.material(Face::Front, MaterialParam::Diffuse, &red);
        c.begin(PrimitiveMode::Triangles);
        for _ in 0..3 {
            c.material(Face::Front, MaterialParam::Diffuse, &red);
            c.vertex3(0.0, 0.0, 0.0);
        }
        assert_eq!(c.batch.materials.len(), 1);
        c.material(Face::Front, MaterialParam::Diffuse, &[0.0, 1.0, 0.0, 1.0]);
        c.vertex3(0.0, 0.0, 0.0);
        assert_eq!(c.batch.materials.len(), 2);
        assert_eq!(c.batch.vertices.iter().map(|v| v.material).collect::<Vec<_>>(), [0, 0, 0, 1]);
        c.end();
        assert_eq!(c.get_error(), GL_NO_ERROR);
    }

    #[test]
    fn point_sprite_state_is_mesas() {
        // GL_ARB_point_sprite: the enable and each unit's GL_COORD_REPLACE,
        // point state saved by GL_POINT_BIT; Mesa's errors for bad values.
        let mut c = Context::new(4, 4);
        let sprite = Capability::try_from(GL_POINT_SPRITE).unwrap();
        assert!(!c.is_enabled(sprite));
        c.set_capability(sprite, true);
        assert_eq!(c.get(GL_POINT_SPRITE), Some(vec![1.0]));
        c.active_texture(GL_TEXTURE1);
        c.tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE, &[1.0]);
        assert_eq!(c.get_tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE), Some(vec![1.0]));
        c.active_texture(GL_TEXTURE0);
        assert_eq!(c.get_tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE), Some(vec![0.0]));
        assert_eq!(c.get_error(), GL_NO_ERROR);
        c.tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE, &[2.0]);
        assert_eq!(c.get_error(), GL_INVALID_VALUE);
        c.tex_env(GL_POINT_SPRITE, GL_TEXTURE_ENV_MODE, &[GL_MODULATE as f32]);
        assert_eq!(c.get_error(), GL_INVALID_ENUM);
        // The origin reads back, but is GL 2.0's to set.
        assert_eq!(c.get(GL_POINT_SPRITE_COORD_ORIGIN), Some(vec![GL_UPPER_LEFT as f64]));
        c.point_parameter(GL_POINT_SPRITE_COORD_ORIGIN, &[GL_LOWER_LEFT as f32]);
        assert_eq!(c.get_error(), GL_INVALID_ENUM);
        c.push_attrib(GL_POINT_BIT);
        c.set_capability(sprite, false);
        c.tex_env(GL_POINT_SPRITE, GL_COORD_REPLACE, &[1.0]);
        c.pop_attrib();
        assert!(c.is_enabled(sprite));
        assert_eq!(c.state.raster.point_params.coord_replace, 0b10);
        assert_eq!(c.get_error(), GL_NO_ERROR);
    }

    /// Found by tests/fuzz.rs: a line wider than 255 had overflowed its
    /// fixed-point width (and drawn wider than llvmpipe, which st/mesa
    /// clamps to 255); the width set still reads back.
    #[test]
    fn lines_are_at_most_255_wide_as_llvmpipe_draws_them() {
        let draw = |width: f32| {
            let mut c = Context::new(600, 600);
            c.ortho(0.0, 600.0, 0.0, 600.0, -1.0, 1.0);
            c.line_width(width);
            c.begin(PrimitiveMode::Lines);
            c.vertex2(10.0, 300.0);
            c.vertex2(590.0, 300.0);
            c.end();
            assert_eq!(c.get_error(), GL_NO_ERROR);
            (c.read_rgba(), c.state.raster.line_width)
        };
        let (widest, _) = draw(255.0);
        for width in [256.0, 1e6, 1e30, f32::MAX, f32::INFINITY] {
            let (pixels, kept) = draw(width);
            assert!(pixels == widest, "width {width}");
            assert_eq!(kept, width);
        }
        let lit = |p: &[u8]| p.chunks(4).filter(|px| px[0] > 0).count();
        assert_eq!(lit(&widest), 580 * 255);
    }

    /// Found by tests/fuzz.rs: a scissor box from INT_MIN overflowed the
    /// draw region's arithmetic; a blit of INT_MIN..INT_MAX visited 2⁶⁴
    /// destination pixels, most of them outside the buffer.
    #[test]
    fn boxes_at_the_integer_limits_are_clipped_before_any_arithmetic() {
        let mut c = Context::new(8, 8);
        c.scissor(i32::MIN, i32::MIN, i32::MAX, i32::MAX);
        c.set_capability(Capability::ScissorTest, true);
        let region = crate::tnl::draw_region(&c.state, &c.framebuffer);
        assert!(region.x0 >= region.x1 || region.y0 >= region.y1, "nothing of the buffer is inside");
        c.scissor(-4, -4, i32::MAX, i32::MAX);
        let region = crate::tnl::draw_region(&c.state, &c.framebuffer);
        assert_eq!((region.x0, region.x1, region.y0, region.y1), (0, 8, 0, 8));
        c.set_capability(Capability::ScissorTest, false);
        c.clear_color(1.0, 0.0, 0.0, 1.0);
        c.clear(GL_COLOR_BUFFER_BIT);
        let start = std::time::Instant::now();
        c.blit_framebuffer([0, 0, 8, 8], [i32::MIN, i32::MIN, i32::MAX, i32::MAX], GL_COLOR_BUFFER_BIT, GL_NEAREST);
        assert_eq!(c.get_error(), GL_NO_ERROR);
        assert!(start.elapsed() < std::time::Duration::from_secs(5), "the blit visits only the buffer's pixels");
    }

    #[test]
    fn a_list_called_inside_begin_runs_as_if_its_commands_were_issued_there() {
        // GL 1.5 §5.4: glCallList executes the list's commands in order. Its
        // glShadeModel and glBegin are errors between glBegin and glEnd, its
        // vertices join the outer primitive and its glEnd ends it. (Mesa's
        // vbo refuses the compiled glBegin…glEnd block whole and drops its
        // vertices; gerel follows GL.)
        let mut c = Context::new(4, 4);
        c.ortho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0);
        let list = c.gen_lists(1);
        c.new_list(list, ListMode::Compile);
        c.shade_model(ShadeModel::Flat);
        c.begin(PrimitiveMode::Triangles);
        c.vertex2(4.0, 0.0);
        c.vertex2(4.0, 4.0);
        c.end();
        c.end_list();
        c.begin(PrimitiveMode::Triangles);
        c.vertex2(0.0, 0.0);
        c.call_list(list);
        assert!(!c.in_begin(), "the list's glEnd ended the outer primitive");
        c.end();
        assert_eq!(c.get_error(), GL_INVALID_OPERATION);
        assert_eq!(c.get(GL_SHADE_MODEL), Some(vec![GL_SMOOTH as f64]));
        // The triangle (0,0), (4,0), (4,4) was drawn: white below the diagonal.
        let rgba = c.read_rgba();
        let lit = |x: usize, y: usize| rgba[(y * 4 + x) * 4] == 255;
        assert!(lit(3, 0) && !lit(0, 3), "the outer triangle with the list's vertices");
    }

    #[test]
    fn get_error_between_begin_and_end_is_itself_an_error() {
        let mut c = Context::new(4, 4);
        c.begin(PrimitiveMode::Points);
        c.clear(GL_COLOR_BUFFER_BIT); // an error, kept
        assert_eq!(c.get_error(), GL_NO_ERROR);
        c.end();
        assert_eq!(c.get_error(), GL_INVALID_OPERATION);
        assert_eq!(c.get_error(), GL_NO_ERROR);
    }
}
