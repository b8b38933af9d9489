//! `trait Gl`: the immediate-mode command set a scene is written against, so the
//! same scene can be rendered by gerel's [`Context`](crate::Context) and by Mesa
//! (the OSMesa reference binding), feeding both the very same commands.

use crate::state::enums::*;

/// Client-side vertex data for one array draw (what freeglut's shapes hand to
/// `glVertexPointer` / `glNormalPointer` / ... with type `GL_FLOAT`).
#[derive(Clone, Copy, Debug)]
pub struct FloatArrays<'a> {
    /// Components per position (2, 3 or 4) and the tightly packed data.
    pub vertex: (i32, &'a [f32]),
    /// Normals, three per vertex.
    pub normal: Option<&'a [f32]>,
    /// Colours: components (3 or 4) and data.
    pub color: Option<(i32, &'a [f32])>,
    /// Texture coordinates: components and data.
    pub texcoord: Option<(i32, &'a [f32])>,
}

/// Which elements an array draw takes.
#[derive(Clone, Copy, Debug)]
pub enum Elements<'a> {
    /// `glDrawArrays(mode, first, count)`.
    Range {
        /// First element.
        first: usize,
        /// Number of elements.
        count: usize,
    },
    /// `glDrawElements(mode, indices.len(), ..., indices)`.
    Indices(&'a [u32]),
}

impl Elements<'_> {
    /// All `n` elements in order.
    pub fn all(n: usize) -> Self {
        Elements::Range { first: 0, count: n }
    }
}

/// The OpenGL 1.x immediate-mode commands, with typed enums.
#[allow(missing_docs)]
pub trait Gl {
    fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32);
    fn depth_range(&mut self, near: f64, far: f64);
    fn matrix_mode(&mut self, mode: MatrixMode);
    fn load_identity(&mut self);
    fn load_matrix(&mut self, m: &[f32; 16]);
    fn mult_matrix(&mut self, m: &[f32; 16]);
    fn push_matrix(&mut self);
    fn pop_matrix(&mut self);
    fn translate(&mut self, x: f32, y: f32, z: f32);
    fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32);
    fn scale(&mut self, x: f32, y: f32, z: f32);
    fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
    fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);

    fn enable(&mut self, cap: Capability);
    fn disable(&mut self, cap: Capability);
    fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32);
    fn clear_depth(&mut self, d: f64);
    fn clear(&mut self, mask: u32);
    fn shade_model(&mut self, model: ShadeModel);
    fn cull_face(&mut self, face: Face);
    fn front_face(&mut self, dir: FrontFace);
    fn polygon_mode(&mut self, face: Face, mode: PolygonMode);
    fn depth_func(&mut self, func: CompareFunc);
    fn depth_mask(&mut self, write: bool);
    fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool);
    fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32);
    fn point_size(&mut self, size: f32);
    /// `glAlphaFunc`.
    fn alpha_func(&mut self, func: CompareFunc, reference: f32);
    /// `glBlendFunc`.
    fn blend_func(&mut self, src: BlendFactor, dst: BlendFactor);
    /// `glBlendFuncSeparate`: colour source, colour destination, alpha source, alpha destination.
    fn blend_func_separate(&mut self, factors: [BlendFactor; 4]);
    /// `glBlendEquationSeparate` (`glBlendEquation` gives both the same).
    fn blend_equation_separate(&mut self, rgb: BlendEquation, alpha: BlendEquation);
    /// `glBlendColor`.
    fn blend_color(&mut self, color: [f32; 4]);
    /// `glLineStipple`.
    fn line_stipple(&mut self, factor: i32, pattern: u16);
    /// `glPolygonStipple` of a 32×32 bitmap (rows of 4 bytes, most significant bit leftmost).
    fn polygon_stipple(&mut self, mask: &[u8; 128]);
    /// `glLogicOp`.
    fn logic_op(&mut self, op: LogicOp);
    /// `glStencilFunc`.
    fn stencil_func(&mut self, func: CompareFunc, reference: i32, mask: u32);
    /// `glStencilOp`: on stencil fail, on depth fail, on depth pass.
    fn stencil_op(&mut self, fail: StencilAction, depth_fail: StencilAction, depth_pass: StencilAction);
    /// `glStencilMask`.
    fn stencil_mask(&mut self, mask: u32);
    /// `glClipPlane(GL_CLIP_PLANE0 + i, equation)`.
    fn clip_plane(&mut self, i: usize, equation: [f64; 4]);
    /// `glPolygonOffset`.
    fn polygon_offset(&mut self, factor: f32, units: f32);
    /// `glClearStencil`.
    fn clear_stencil(&mut self, s: i32);
    fn line_width(&mut self, width: f32);

    fn light(&mut self, light: u8, pname: LightParam, params: &[f32]);
    fn light_model(&mut self, pname: LightModelParam, params: &[f32]);
    fn material(&mut self, face: Face, pname: MaterialParam, params: &[f32]);
    fn color_material(&mut self, face: Face, mode: ColorMaterialParam);

    fn begin(&mut self, mode: PrimitiveMode);
    fn end(&mut self);
    fn vertex4(&mut self, x: f32, y: f32, z: f32, w: f32);
    fn normal3(&mut self, x: f32, y: f32, z: f32);
    fn color4(&mut self, r: f32, g: f32, b: f32, a: f32);
    fn tex_coord4(&mut self, s: f32, t: f32, r: f32, q: f32);
    fn edge_flag(&mut self, flag: bool);

    /// `glDrawArrays` or `glDrawElements` over `arrays` (enabled for the call only).
    fn draw_float_arrays(&mut self, mode: PrimitiveMode, arrays: &FloatArrays<'_>, elements: Elements<'_>);

    /// `glNewList`.
    fn new_list(&mut self, list: u32, mode: ListMode);
    /// `glEndList`.
    fn end_list(&mut self);
    /// `glCallList`.
    fn call_list(&mut self, list: u32);
    /// `glGenLists`.
    fn gen_lists(&mut self, range: i32) -> u32;
    /// `glDeleteLists`.
    fn delete_lists(&mut self, list: u32, range: i32);

    /// `glGenTextures(1, &name)`.
    fn gen_texture(&mut self) -> u32;
    /// `glBindTexture`.
    fn bind_texture(&mut self, target: u32, name: u32);
    /// `glTexImage2D` (`GL_TEXTURE_1D` as `glTexImage1D` with `height` 1), border 0.
    #[allow(clippy::too_many_arguments)]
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
    );
    /// `glRasterPos4f`.
    fn raster_pos(&mut self, position: [f32; 4]);
    /// `glDrawPixels`, rows tightly packed (`GL_UNPACK_ALIGNMENT` 1).
    fn draw_pixels(&mut self, width: i32, height: i32, format: u32, ty: u32, data: &[u8]);
    /// `glBitmap` as freeglut draws a glyph: rows tightly packed, most
    /// significant bit first, whatever the caller's unpack state (which is
    /// left as it was); `data` empty only moves the raster position.
    #[allow(clippy::too_many_arguments)]
    fn bitmap(&mut self, width: i32, height: i32, origin: [f32; 2], advance: [f32; 2], data: &[u8]);
    /// `glTexImage3D` (`GL_TEXTURE_3D` or its proxy), border 0, tightly packed.
    #[allow(clippy::too_many_arguments)]
    fn tex_image_3d(
        &mut self,
        target: u32,
        level: i32,
        internal: i32,
        size: [i32; 3],
        format: u32,
        ty: u32,
        data: &[u8],
    );
    /// `glGenFramebuffers(1, &name)` (framebuffer objects, GL_EXT_framebuffer_object).
    fn gen_framebuffer(&mut self) -> u32;
    /// `glBindFramebuffer`.
    fn bind_framebuffer(&mut self, target: u32, name: u32);
    /// `glFramebufferTexture2D(GL_FRAMEBUFFER, …)`.
    fn framebuffer_texture_2d(&mut self, attachment: u32, textarget: u32, texture: u32, level: i32);
    /// `glGenRenderbuffers(1, &name)`, bound, with `glRenderbufferStorage` of
    /// `internal` and `width`×`height`, attached at `attachment` of the bound framebuffer.
    fn attach_new_renderbuffer(&mut self, attachment: u32, internal: u32, width: i32, height: i32) -> u32;
    /// `glTexParameterfv`.
    fn tex_parameter(&mut self, target: u32, pname: u32, values: &[f32]);
    /// `glTexEnvfv(GL_TEXTURE_ENV, pname, values)`.
    fn tex_env(&mut self, pname: u32, values: &[f32]);
    /// `glTexGenfv`.
    fn tex_gen(&mut self, coord: u32, pname: u32, values: &[f32]);
    /// `glActiveTexture`.
    fn active_texture(&mut self, unit: u32);
    /// `glFogfv`.
    fn fog(&mut self, pname: u32, values: &[f32]);
    /// `glMultiTexCoord4f`.
    fn multi_tex_coord(&mut self, unit: u32, t: [f32; 4]);
    /// The pixel-store modes GLU reads (`retrieveStoreModes`), unpack then
    /// pack: alignment, row length, skip rows, skip pixels, LSB first, swap bytes.
    fn store_modes(&mut self) -> [[i32; 6]; 2];
    /// The unpack modes of 3-D images GLU reads (`retrieveStoreModes3D`):
    /// `GL_UNPACK_IMAGE_HEIGHT`, `GL_UNPACK_SKIP_IMAGES`.
    fn unpack_image_modes(&mut self) -> [i32; 2];
    /// Whether a display list is being compiled (`GL_LIST_INDEX` ≠ 0).
    fn compiling_list(&mut self) -> bool;

    fn finish(&mut self);
    fn get_error(&mut self) -> u32;
    /// `glGetString` as text (empty for an invalid name, which sets the error).
    fn query_string(&mut self, name: u32) -> String;
    /// The colour buffer as `glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE)` returns it.
    fn read_rgba(&mut self) -> Vec<u8>;

    /// `glVertex3f`.
    fn vertex3(&mut self, x: f32, y: f32, z: f32) {
        self.vertex4(x, y, z, 1.0)
    }
    /// `glVertex2f`.
    fn vertex2(&mut self, x: f32, y: f32) {
        self.vertex4(x, y, 0.0, 1.0)
    }
    /// `glColor3f`.
    fn color3(&mut self, r: f32, g: f32, b: f32) {
        self.color4(r, g, b, 1.0)
    }
}

impl Capability {
    /// The `GLenum` of the capability.
    pub fn to_gl(self) -> u32 {
        use crate::consts::*;
        match self {
            Capability::Lighting => GL_LIGHTING,
            Capability::Light(i) => GL_LIGHT0 + i as u32,
            Capability::ColorMaterial => GL_COLOR_MATERIAL,
            Capability::Normalize => GL_NORMALIZE,
            Capability::RescaleNormal => GL_RESCALE_NORMAL,
            Capability::DepthTest => GL_DEPTH_TEST,
            Capability::CullFace => GL_CULL_FACE,
            Capability::ScissorTest => GL_SCISSOR_TEST,
            Capability::Dither => GL_DITHER,
            Capability::AlphaTest => GL_ALPHA_TEST,
            Capability::StencilTest => GL_STENCIL_TEST,
            Capability::Blend => GL_BLEND,
            Capability::ColorLogicOp => GL_COLOR_LOGIC_OP,
            Capability::PolygonOffset(0) => GL_POLYGON_OFFSET_FILL,
            Capability::PolygonOffset(1) => GL_POLYGON_OFFSET_LINE,
            Capability::PolygonOffset(_) => GL_POLYGON_OFFSET_POINT,
            Capability::ClipPlane(i) => GL_CLIP_PLANE0 + i as u32,
            Capability::Texture(0) => GL_TEXTURE_2D,
            Capability::Texture(1) => GL_TEXTURE_1D,
            Capability::Texture(2) => GL_TEXTURE_CUBE_MAP,
            Capability::Texture(3) => GL_TEXTURE_3D,
            Capability::Texture(_) => GL_TEXTURE_RECTANGLE,
            Capability::TexGen(k) => GL_TEXTURE_GEN_S + k as u32,
            Capability::Fog => GL_FOG,
            Capability::Stored(v) => v,
        }
    }
}
