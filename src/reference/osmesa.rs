//! Mesa's OSMesa, loaded at run time (`libOSMesa.so.8`), behind the same
//! [`Gl`] trait as gerel's [`Context`](crate::Context): the reference renderer of
//! the differential tests and benchmarks. The driver (llvmpipe or softpipe) is
//! Mesa's choice from `GALLIUM_DRIVER`, read when the first context is made.

use crate::consts::*;
use crate::gl::{Elements, FloatArrays, Gl};
use crate::state::enums::*;
use libloading::Library;
use std::ffi::c_void;

macro_rules! gl_table {
    ($($name:ident : fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        #[allow(non_snake_case)]
        struct Table { $($name: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)* }
        impl Table {
            #[allow(non_snake_case)]
            fn load(lib: &Library) -> Result<Table, String> {
                // SAFETY: each symbol is looked up by its GL name and given the
                // signature of the Khronos header.
                unsafe {
                    Ok(Table { $($name: *lib
                        .get::<unsafe extern "C" fn($($arg),*) $(-> $ret)?>(concat!(stringify!($name), "\0").as_bytes())
                        .map_err(|e| format!("{}: {e}", stringify!($name)))?,)* })
                }
            }
        }
    };
}

gl_table! {
    OSMesaCreateContextExt: fn(u32, i32, i32, i32, *mut c_void) -> *mut c_void;
    OSMesaMakeCurrent: fn(*mut c_void, *mut c_void, u32, i32, i32) -> u8;
    OSMesaDestroyContext: fn(*mut c_void);
    glViewport: fn(i32, i32, i32, i32);
    glDepthRange: fn(f64, f64);
    glMatrixMode: fn(u32);
    glLoadIdentity: fn();
    glLoadMatrixf: fn(*const f32);
    glMultMatrixf: fn(*const f32);
    glPushMatrix: fn();
    glPopMatrix: fn();
    glTranslatef: fn(f32, f32, f32);
    glRotatef: fn(f32, f32, f32, f32);
    glScalef: fn(f32, f32, f32);
    glOrtho: fn(f64, f64, f64, f64, f64, f64);
    glFrustum: fn(f64, f64, f64, f64, f64, f64);
    glEnable: fn(u32);
    glDisable: fn(u32);
    glClearColor: fn(f32, f32, f32, f32);
    glClearDepth: fn(f64);
    glClear: fn(u32);
    glShadeModel: fn(u32);
    glCullFace: fn(u32);
    glFrontFace: fn(u32);
    glPolygonMode: fn(u32, u32);
    glDepthFunc: fn(u32);
    glDepthMask: fn(u8);
    glColorMask: fn(u8, u8, u8, u8);
    glScissor: fn(i32, i32, i32, i32);
    glPointSize: fn(f32);
    glAlphaFunc: fn(u32, f32);
    glBlendFunc: fn(u32, u32);
    glLogicOp: fn(u32);
    glBlendFuncSeparate: fn(u32, u32, u32, u32);
    glBlendEquationSeparate: fn(u32, u32);
    glBlendColor: fn(f32, f32, f32, f32);
    glPolygonStipple: fn(*const u8);
    glLineStipple: fn(i32, u16);
    glStencilFunc: fn(u32, i32, u32);
    glStencilOp: fn(u32, u32, u32);
    glStencilMask: fn(u32);
    glClearStencil: fn(i32);
    glPolygonOffset: fn(f32, f32);
    glClipPlane: fn(u32, *const f64);
    glLineWidth: fn(f32);
    glLightfv: fn(u32, u32, *const f32);
    glLightModelfv: fn(u32, *const f32);
    glMaterialfv: fn(u32, u32, *const f32);
    glColorMaterial: fn(u32, u32);
    glBegin: fn(u32);
    glEnd: fn();
    glVertex4f: fn(f32, f32, f32, f32);
    glNormal3f: fn(f32, f32, f32);
    glColor4f: fn(f32, f32, f32, f32);
    glTexCoord4f: fn(f32, f32, f32, f32);
    glEdgeFlag: fn(u8);
    glEnableClientState: fn(u32);
    glDisableClientState: fn(u32);
    glVertexPointer: fn(i32, u32, i32, *const c_void);
    glNormalPointer: fn(u32, i32, *const c_void);
    glColorPointer: fn(i32, u32, i32, *const c_void);
    glTexCoordPointer: fn(i32, u32, i32, *const c_void);
    glGenTextures: fn(i32, *mut u32);
    glBindTexture: fn(u32, u32);
    glTexImage1D: fn(u32, i32, i32, i32, i32, u32, u32, *const c_void);
    glTexImage2D: fn(u32, i32, i32, i32, i32, i32, u32, u32, *const c_void);
    glTexImage3D: fn(u32, i32, i32, i32, i32, i32, i32, u32, u32, *const c_void);
    glGenFramebuffers: fn(i32, *mut u32);
    glBindFramebuffer: fn(u32, u32);
    glFramebufferTexture2D: fn(u32, u32, u32, u32, i32);
    glGenRenderbuffers: fn(i32, *mut u32);
    glBindRenderbuffer: fn(u32, u32);
    glRenderbufferStorage: fn(u32, u32, i32, i32);
    glFramebufferRenderbuffer: fn(u32, u32, u32, u32);
    glTexParameterfv: fn(u32, u32, *const f32);
    glTexEnvfv: fn(u32, u32, *const f32);
    glTexGenfv: fn(u32, u32, *const f32);
    glActiveTexture: fn(u32);
    glFogfv: fn(u32, *const f32);
    glMultiTexCoord4f: fn(u32, f32, f32, f32, f32);
    glDrawArrays: fn(u32, i32, i32);
    glDrawElements: fn(u32, i32, u32, *const c_void);
    glNewList: fn(u32, u32);
    glEndList: fn();
    glCallList: fn(u32);
    glGenLists: fn(i32) -> u32;
    glDeleteLists: fn(u32, i32);
    glFinish: fn();
    glGetError: fn() -> u32;
    glGetString: fn(u32) -> *const u8;
    glReadPixels: fn(i32, i32, i32, i32, u32, u32, *mut c_void);
    glPixelStorei: fn(u32, i32);
    glRasterPos4f: fn(f32, f32, f32, f32);
    glDrawPixels: fn(i32, i32, u32, u32, *const c_void);
    glBitmap: fn(i32, i32, f32, f32, f32, f32, *const u8);
    glPushClientAttrib: fn(u32);
    glPopClientAttrib: fn();
    glGetIntegerv: fn(u32, *mut i32);
    OSMesaGetIntegerv: fn(i32, *mut i32);
}

/// Mesa's GL functions, loaded from `libOSMesa.so.8`, acting on whatever
/// OSMesa context is current on this thread.
pub struct MesaGl {
    gl: Table,
    _lib: Library,
}

impl MesaGl {
    /// Load `libOSMesa.so.8` (once per process; later loads share it).
    pub fn load() -> Result<MesaGl, String> {
        // SAFETY: loading Mesa runs its initialisers, which have no preconditions.
        let lib = unsafe { Library::new("libOSMesa.so.8") }
            .map_err(|e| format!("cannot load libOSMesa.so.8 ({e}); install it with `apt-get install libosmesa6`"))?;
        let gl = Table::load(&lib)?;
        Ok(MesaGl { gl, _lib: lib })
    }

    /// Size of the current OSMesa buffer.
    fn current_size(&self) -> (usize, usize) {
        const OSMESA_WIDTH: i32 = 0x20;
        const OSMESA_HEIGHT: i32 = 0x21;
        let (mut w, mut h) = (0i32, 0i32);
        // SAFETY: plain queries into two ints.
        unsafe {
            (self.gl.OSMesaGetIntegerv)(OSMESA_WIDTH, &mut w);
            (self.gl.OSMesaGetIntegerv)(OSMESA_HEIGHT, &mut h);
        }
        (w.max(0) as usize, h.max(0) as usize)
    }

    fn read(&mut self, ty: u32, bytes_per_channel: usize) -> Vec<u8> {
        let (w, h) = self.current_size();
        let mut out = vec![0u8; w * h * 4 * bytes_per_channel];
        // SAFETY: `out` holds the whole current buffer in the requested type.
        unsafe {
            (self.gl.glFinish)();
            (self.gl.glPixelStorei)(GL_PACK_ALIGNMENT, 1);
            (self.gl.glReadPixels)(0, 0, w as i32, h as i32, GL_RGBA, ty, out.as_mut_ptr().cast());
        }
        out
    }

    /// `glReadPixels(GL_RGBA, GL_FLOAT)` of the whole current buffer.
    pub fn read_rgba_f32(&mut self) -> Vec<f32> {
        self.read(GL_FLOAT, 4).chunks(4).map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]])).collect()
    }
}

/// An OSMesa context rendering into its own buffer (RGBA8, or RGBA float).
pub struct OsMesa {
    mesa: MesaGl,
    ctx: *mut c_void,
    buffer: Vec<f32>,
    float: bool,
    dims: (usize, usize),
}

impl OsMesa {
    /// Load `libOSMesa.so.8` and make a `width`×`height` RGBA context with 24-bit
    /// depth and 8-bit stencil current on this thread.
    pub fn new(width: usize, height: usize) -> Result<OsMesa, String> {
        Self::with_type(width, height, false)
    }

    /// Like [`OsMesa::new`], with a `GL_FLOAT` RGBA colour buffer when `float`:
    /// fragment colours are then stored unquantized (for diagnosing 1-ulp differences).
    pub fn with_type(width: usize, height: usize, float: bool) -> Result<OsMesa, String> {
        Self::create(width, height, float, false)
    }

    /// Like [`OsMesa::new`], with a 16-bit accumulation buffer when `accum`
    /// (a `GLUT_ACCUM` window).
    pub fn with_accum(width: usize, height: usize, accum: bool) -> Result<OsMesa, String> {
        Self::create(width, height, false, accum)
    }

    fn create(width: usize, height: usize, float: bool, accum: bool) -> Result<OsMesa, String> {
        let mesa = MesaGl::load()?;
        const OSMESA_RGBA: u32 = GL_RGBA;
        let accum_bits = if accum { 16 } else { 0 };
        // SAFETY: plain OSMesa call with valid arguments.
        let ctx = unsafe { (mesa.gl.OSMesaCreateContextExt)(OSMESA_RGBA, 24, 8, accum_bits, std::ptr::null_mut()) };
        if ctx.is_null() {
            return Err("OSMesaCreateContextExt failed".into());
        }
        let mut m = OsMesa { mesa, ctx, buffer: Vec::new(), float, dims: (0, 0) };
        m.resize(width, height)?;
        Ok(m)
    }

    /// Give the context a new `width`×`height` buffer and make it current.
    pub fn resize(&mut self, width: usize, height: usize) -> Result<(), String> {
        self.buffer = vec![0f32; width * height * 4];
        self.dims = (width, height);
        self.make_current()
    }

    /// Make this context (and its buffer) current on this thread.
    pub fn make_current(&mut self) -> Result<(), String> {
        let ty = if self.float { GL_FLOAT } else { GL_UNSIGNED_BYTE };
        let (w, h) = (self.width(), self.height());
        // SAFETY: the buffer is large enough for either type and outlives the binding.
        let ok = unsafe {
            (self.mesa.gl.OSMesaMakeCurrent)(self.ctx, self.buffer.as_mut_ptr().cast(), ty, w as i32, h as i32)
        };
        if ok == 0 { Err("OSMesaMakeCurrent failed".into()) } else { Ok(()) }
    }

    /// The buffer's width in pixels.
    pub fn width(&self) -> usize {
        self.dims.0
    }
    /// The buffer's height in pixels.
    pub fn height(&self) -> usize {
        self.dims.1
    }
}

impl std::ops::Deref for OsMesa {
    type Target = MesaGl;
    fn deref(&self) -> &MesaGl {
        &self.mesa
    }
}

impl std::ops::DerefMut for OsMesa {
    fn deref_mut(&mut self) -> &mut MesaGl {
        &mut self.mesa
    }
}

impl Drop for OsMesa {
    fn drop(&mut self) {
        // SAFETY: the context was created by this library and is destroyed once.
        unsafe { (self.mesa.gl.OSMesaDestroyContext)(self.ctx) }
    }
}

fn cap(c: Capability) -> u32 {
    c.to_gl()
}

// SAFETY (for every method below): each call passes values of the types the GL
// function takes, and pointers only to live slices of the right length.
impl Gl for MesaGl {
    fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) {
        unsafe { (self.gl.glViewport)(x, y, w, h) }
    }
    fn depth_range(&mut self, n: f64, f: f64) {
        unsafe { (self.gl.glDepthRange)(n, f) }
    }
    fn matrix_mode(&mut self, m: MatrixMode) {
        unsafe { (self.gl.glMatrixMode)(m as u32) }
    }
    fn load_identity(&mut self) {
        unsafe { (self.gl.glLoadIdentity)() }
    }
    fn load_matrix(&mut self, m: &[f32; 16]) {
        unsafe { (self.gl.glLoadMatrixf)(m.as_ptr()) }
    }
    fn mult_matrix(&mut self, m: &[f32; 16]) {
        unsafe { (self.gl.glMultMatrixf)(m.as_ptr()) }
    }
    fn push_matrix(&mut self) {
        unsafe { (self.gl.glPushMatrix)() }
    }
    fn pop_matrix(&mut self) {
        unsafe { (self.gl.glPopMatrix)() }
    }
    fn translate(&mut self, x: f32, y: f32, z: f32) {
        unsafe { (self.gl.glTranslatef)(x, y, z) }
    }
    fn rotate(&mut self, a: f32, x: f32, y: f32, z: f32) {
        unsafe { (self.gl.glRotatef)(a, x, y, z) }
    }
    fn scale(&mut self, x: f32, y: f32, z: f32) {
        unsafe { (self.gl.glScalef)(x, y, z) }
    }
    fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        unsafe { (self.gl.glOrtho)(l, r, b, t, n, f) }
    }
    fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        unsafe { (self.gl.glFrustum)(l, r, b, t, n, f) }
    }
    fn enable(&mut self, c: Capability) {
        unsafe { (self.gl.glEnable)(cap(c)) }
    }
    fn disable(&mut self, c: Capability) {
        unsafe { (self.gl.glDisable)(cap(c)) }
    }
    fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        unsafe { (self.gl.glClearColor)(r, g, b, a) }
    }
    fn clear_depth(&mut self, d: f64) {
        unsafe { (self.gl.glClearDepth)(d) }
    }
    fn clear(&mut self, mask: u32) {
        unsafe { (self.gl.glClear)(mask) }
    }
    fn shade_model(&mut self, m: ShadeModel) {
        unsafe { (self.gl.glShadeModel)(m as u32) }
    }
    fn cull_face(&mut self, f: Face) {
        unsafe { (self.gl.glCullFace)(f as u32) }
    }
    fn front_face(&mut self, d: FrontFace) {
        unsafe { (self.gl.glFrontFace)(d as u32) }
    }
    fn polygon_mode(&mut self, f: Face, m: PolygonMode) {
        unsafe { (self.gl.glPolygonMode)(f as u32, m as u32) }
    }
    fn depth_func(&mut self, f: CompareFunc) {
        unsafe { (self.gl.glDepthFunc)(f as u32) }
    }
    fn depth_mask(&mut self, w: bool) {
        unsafe { (self.gl.glDepthMask)(w as u8) }
    }
    fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        unsafe { (self.gl.glColorMask)(r as u8, g as u8, b as u8, a as u8) }
    }
    fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32) {
        unsafe { (self.gl.glScissor)(x, y, w, h) }
    }
    fn point_size(&mut self, s: f32) {
        unsafe { (self.gl.glPointSize)(s) }
    }
    fn line_width(&mut self, w: f32) {
        unsafe { (self.gl.glLineWidth)(w) }
    }
    fn light(&mut self, light: u8, p: LightParam, v: &[f32]) {
        let mut buf = [0.0f32; 4];
        buf[..v.len().min(4)].copy_from_slice(&v[..v.len().min(4)]);
        unsafe { (self.gl.glLightfv)(GL_LIGHT0 + light as u32, p as u32, buf.as_ptr()) }
    }
    fn light_model(&mut self, p: LightModelParam, v: &[f32]) {
        let mut buf = [0.0f32; 4];
        buf[..v.len().min(4)].copy_from_slice(&v[..v.len().min(4)]);
        unsafe { (self.gl.glLightModelfv)(p as u32, buf.as_ptr()) }
    }
    fn material(&mut self, f: Face, p: MaterialParam, v: &[f32]) {
        let mut buf = [0.0f32; 4];
        buf[..v.len().min(4)].copy_from_slice(&v[..v.len().min(4)]);
        unsafe { (self.gl.glMaterialfv)(f as u32, p as u32, buf.as_ptr()) }
    }
    fn color_material(&mut self, f: Face, m: ColorMaterialParam) {
        unsafe { (self.gl.glColorMaterial)(f as u32, m as u32) }
    }
    fn begin(&mut self, m: PrimitiveMode) {
        unsafe { (self.gl.glBegin)(m as u32) }
    }
    fn end(&mut self) {
        unsafe { (self.gl.glEnd)() }
    }
    fn vertex4(&mut self, x: f32, y: f32, z: f32, w: f32) {
        unsafe { (self.gl.glVertex4f)(x, y, z, w) }
    }
    fn normal3(&mut self, x: f32, y: f32, z: f32) {
        unsafe { (self.gl.glNormal3f)(x, y, z) }
    }
    fn color4(&mut self, r: f32, g: f32, b: f32, a: f32) {
        unsafe { (self.gl.glColor4f)(r, g, b, a) }
    }
    fn tex_coord4(&mut self, s: f32, t: f32, r: f32, q: f32) {
        unsafe { (self.gl.glTexCoord4f)(s, t, r, q) }
    }
    fn edge_flag(&mut self, f: bool) {
        unsafe { (self.gl.glEdgeFlag)(f as u8) }
    }
    fn draw_float_arrays(&mut self, mode: PrimitiveMode, a: &FloatArrays<'_>, elements: Elements<'_>) {
        let g = &self.gl;
        unsafe {
            (g.glEnableClientState)(GL_VERTEX_ARRAY);
            (g.glVertexPointer)(a.vertex.0, GL_FLOAT, 0, a.vertex.1.as_ptr().cast());
            if let Some(n) = a.normal {
                (g.glEnableClientState)(GL_NORMAL_ARRAY);
                (g.glNormalPointer)(GL_FLOAT, 0, n.as_ptr().cast());
            }
            if let Some((s, c)) = a.color {
                (g.glEnableClientState)(GL_COLOR_ARRAY);
                (g.glColorPointer)(s, GL_FLOAT, 0, c.as_ptr().cast());
            }
            if let Some((s, t)) = a.texcoord {
                (g.glEnableClientState)(GL_TEXTURE_COORD_ARRAY);
                (g.glTexCoordPointer)(s, GL_FLOAT, 0, t.as_ptr().cast());
            }
            match elements {
                Elements::Indices(ix) => {
                    (g.glDrawElements)(mode as u32, ix.len() as i32, GL_UNSIGNED_INT, ix.as_ptr().cast())
                }
                Elements::Range { first, count } => (g.glDrawArrays)(mode as u32, first as i32, count as i32),
            }
            for array in [GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY] {
                (g.glDisableClientState)(array);
            }
        }
    }
    fn alpha_func(&mut self, func: CompareFunc, reference: f32) {
        unsafe { (self.gl.glAlphaFunc)(func as u32, reference) }
    }
    fn blend_func(&mut self, src: BlendFactor, dst: BlendFactor) {
        unsafe { (self.gl.glBlendFunc)(src as u32, dst as u32) }
    }
    fn blend_func_separate(&mut self, f: [BlendFactor; 4]) {
        unsafe { (self.gl.glBlendFuncSeparate)(f[0] as u32, f[1] as u32, f[2] as u32, f[3] as u32) }
    }
    fn blend_equation_separate(&mut self, rgb: BlendEquation, alpha: BlendEquation) {
        unsafe { (self.gl.glBlendEquationSeparate)(rgb as u32, alpha as u32) }
    }
    fn line_stipple(&mut self, factor: i32, pattern: u16) {
        unsafe { (self.gl.glLineStipple)(factor, pattern) }
    }
    fn polygon_stipple(&mut self, mask: &[u8; 128]) {
        unsafe { (self.gl.glPolygonStipple)(mask.as_ptr()) }
    }
    fn blend_color(&mut self, c: [f32; 4]) {
        unsafe { (self.gl.glBlendColor)(c[0], c[1], c[2], c[3]) }
    }
    fn logic_op(&mut self, op: LogicOp) {
        unsafe { (self.gl.glLogicOp)(op as u32) }
    }
    fn stencil_func(&mut self, func: CompareFunc, reference: i32, mask: u32) {
        unsafe { (self.gl.glStencilFunc)(func as u32, reference, mask) }
    }
    fn stencil_op(&mut self, fail: StencilAction, depth_fail: StencilAction, depth_pass: StencilAction) {
        unsafe { (self.gl.glStencilOp)(fail as u32, depth_fail as u32, depth_pass as u32) }
    }
    fn stencil_mask(&mut self, mask: u32) {
        unsafe { (self.gl.glStencilMask)(mask) }
    }
    fn clip_plane(&mut self, i: usize, equation: [f64; 4]) {
        unsafe { (self.gl.glClipPlane)(GL_CLIP_PLANE0 + i as u32, equation.as_ptr()) }
    }
    fn polygon_offset(&mut self, factor: f32, units: f32) {
        unsafe { (self.gl.glPolygonOffset)(factor, units) }
    }
    fn clear_stencil(&mut self, s: i32) {
        unsafe { (self.gl.glClearStencil)(s) }
    }
    fn new_list(&mut self, list: u32, mode: ListMode) {
        unsafe { (self.gl.glNewList)(list, mode as u32) }
    }
    fn end_list(&mut self) {
        unsafe { (self.gl.glEndList)() }
    }
    fn call_list(&mut self, list: u32) {
        unsafe { (self.gl.glCallList)(list) }
    }
    fn gen_lists(&mut self, range: i32) -> u32 {
        unsafe { (self.gl.glGenLists)(range) }
    }
    fn delete_lists(&mut self, list: u32, range: i32) {
        unsafe { (self.gl.glDeleteLists)(list, range) }
    }
    fn gen_texture(&mut self) -> u32 {
        let mut name = 0;
        unsafe { (self.gl.glGenTextures)(1, &mut name) };
        name
    }
    fn bind_texture(&mut self, target: u32, name: u32) {
        unsafe { (self.gl.glBindTexture)(target, name) }
    }
    fn gen_framebuffer(&mut self) -> u32 {
        let mut name = 0;
        unsafe { (self.gl.glGenFramebuffers)(1, &mut name) };
        name
    }
    fn bind_framebuffer(&mut self, target: u32, name: u32) {
        unsafe { (self.gl.glBindFramebuffer)(target, name) }
    }
    fn framebuffer_texture_2d(&mut self, attachment: u32, textarget: u32, texture: u32, level: i32) {
        unsafe { (self.gl.glFramebufferTexture2D)(GL_FRAMEBUFFER, attachment, textarget, texture, level) }
    }
    fn attach_new_renderbuffer(&mut self, attachment: u32, internal: u32, width: i32, height: i32) -> u32 {
        let mut name = 0;
        unsafe {
            (self.gl.glGenRenderbuffers)(1, &mut name);
            (self.gl.glBindRenderbuffer)(GL_RENDERBUFFER, name);
            (self.gl.glRenderbufferStorage)(GL_RENDERBUFFER, internal, width, height);
            (self.gl.glFramebufferRenderbuffer)(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, name);
        }
        name
    }
    fn tex_image_3d(
        &mut self,
        target: u32,
        level: i32,
        internal: i32,
        [w, h, d]: [i32; 3],
        format: u32,
        ty: u32,
        data: &[u8],
    ) {
        unsafe {
            (self.gl.glPixelStorei)(GL_UNPACK_ALIGNMENT, 1);
            (self.gl.glTexImage3D)(target, level, internal, w, h, d, 0, format, ty, data.as_ptr().cast());
            (self.gl.glPixelStorei)(GL_UNPACK_ALIGNMENT, 4);
        }
    }
    fn raster_pos(&mut self, [x, y, z, w]: [f32; 4]) {
        unsafe { (self.gl.glRasterPos4f)(x, y, z, w) }
    }
    fn draw_pixels(&mut self, width: i32, height: i32, format: u32, ty: u32, data: &[u8]) {
        // Tightly packed rows, as the trait promises.
        unsafe {
            (self.gl.glPixelStorei)(GL_UNPACK_ALIGNMENT, 1);
            (self.gl.glDrawPixels)(width, height, format, ty, data.as_ptr().cast());
            (self.gl.glPixelStorei)(GL_UNPACK_ALIGNMENT, 4);
        }
    }
    fn bitmap(&mut self, width: i32, height: i32, [xo, yo]: [f32; 2], [xm, ym]: [f32; 2], data: &[u8]) {
        // As freeglut draws a glyph: the unpack state at its defaults but for
        // an alignment of 1, the caller's restored after.
        unsafe {
            (self.gl.glPushClientAttrib)(GL_CLIENT_PIXEL_STORE_BIT);
            for pname in [
                GL_UNPACK_SWAP_BYTES,
                GL_UNPACK_LSB_FIRST,
                GL_UNPACK_ROW_LENGTH,
                GL_UNPACK_SKIP_ROWS,
                GL_UNPACK_SKIP_PIXELS,
            ] {
                (self.gl.glPixelStorei)(pname, 0);
            }
            (self.gl.glPixelStorei)(GL_UNPACK_ALIGNMENT, 1);
            let data = if data.is_empty() { std::ptr::null() } else { data.as_ptr() };
            (self.gl.glBitmap)(width, height, xo, yo, xm, ym, data);
            (self.gl.glPopClientAttrib)();
        }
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
        // Tightly packed rows, as the trait promises.
        unsafe {
            (self.gl.glPixelStorei)(GL_UNPACK_ALIGNMENT, 1);
            if target == GL_TEXTURE_1D {
                (self.gl.glTexImage1D)(target, level, internal, width, 0, format, ty, data.as_ptr().cast());
            } else {
                (self.gl.glTexImage2D)(target, level, internal, width, height, 0, format, ty, data.as_ptr().cast());
            }
            (self.gl.glPixelStorei)(GL_UNPACK_ALIGNMENT, 4);
        }
    }
    fn tex_parameter(&mut self, target: u32, pname: u32, values: &[f32]) {
        let mut v = [0.0f32; 4];
        v[..values.len().min(4)].copy_from_slice(&values[..values.len().min(4)]);
        unsafe { (self.gl.glTexParameterfv)(target, pname, v.as_ptr()) }
    }
    fn tex_env(&mut self, pname: u32, values: &[f32]) {
        let mut v = [0.0f32; 4];
        v[..values.len().min(4)].copy_from_slice(&values[..values.len().min(4)]);
        unsafe { (self.gl.glTexEnvfv)(GL_TEXTURE_ENV, pname, v.as_ptr()) }
    }
    fn tex_gen(&mut self, coord: u32, pname: u32, values: &[f32]) {
        let mut v = [0.0f32; 4];
        v[..values.len().min(4)].copy_from_slice(&values[..values.len().min(4)]);
        unsafe { (self.gl.glTexGenfv)(coord, pname, v.as_ptr()) }
    }
    fn fog(&mut self, pname: u32, values: &[f32]) {
        let mut v = [0.0f32; 4];
        v[..values.len().min(4)].copy_from_slice(&values[..values.len().min(4)]);
        unsafe { (self.gl.glFogfv)(pname, v.as_ptr()) }
    }
    fn active_texture(&mut self, unit: u32) {
        unsafe { (self.gl.glActiveTexture)(unit) }
    }
    fn compiling_list(&mut self) -> bool {
        let mut index = 0;
        unsafe { (self.gl.glGetIntegerv)(GL_LIST_INDEX, &mut index) };
        index != 0
    }

    fn unpack_image_modes(&mut self) -> [i32; 2] {
        [GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES].map(|name| {
            let mut v = 0;
            unsafe { (self.gl.glGetIntegerv)(name, &mut v) };
            v
        })
    }
    fn store_modes(&mut self) -> [[i32; 6]; 2] {
        let names = [
            [GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS],
            [GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS],
        ];
        let flags = [[GL_UNPACK_LSB_FIRST, GL_UNPACK_SWAP_BYTES], [GL_PACK_LSB_FIRST, GL_PACK_SWAP_BYTES]];
        let mut get = |n| {
            let mut v = 0;
            unsafe { (self.gl.glGetIntegerv)(n, &mut v) };
            v
        };
        [0, 1].map(|d| {
            let [a, b, c, e] = names[d].map(&mut get);
            let [f, g] = flags[d].map(&mut get);
            [a, b, c, e, f, g]
        })
    }
    fn multi_tex_coord(&mut self, unit: u32, t: [f32; 4]) {
        unsafe { (self.gl.glMultiTexCoord4f)(unit, t[0], t[1], t[2], t[3]) }
    }
    fn finish(&mut self) {
        unsafe { (self.gl.glFinish)() }
    }
    fn get_error(&mut self) -> u32 {
        unsafe { (self.gl.glGetError)() }
    }
    fn query_string(&mut self, name: u32) -> String {
        let p = unsafe { (self.gl.glGetString)(name) };
        if p.is_null() {
            return String::new();
        }
        // SAFETY: Mesa returns a NUL-terminated static string.
        unsafe { std::ffi::CStr::from_ptr(p.cast()) }.to_string_lossy().into_owned()
    }
    fn read_rgba(&mut self) -> Vec<u8> {
        self.read(GL_UNSIGNED_BYTE, 1)
    }
}
