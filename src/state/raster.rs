//! Rasterization and per-fragment state: culling, polygon modes, depth, masks,
//! scissor, clear values, point and line sizes, hints.

use super::enums::{
    BlendEquation, BlendFactor, ColorBuffer, CompareFunc, Face, FrontFace, HintMode, LogicOp, PolygonMode, ShadeModel,
    StencilAction,
};

/// A rectangle in window coordinates (GL's y-up convention).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    /// Left.
    pub x: i32,
    /// Bottom.
    pub y: i32,
    /// Width.
    pub width: i32,
    /// Height.
    pub height: i32,
}

/// What decides which fragments a primitive makes and how they are written.
#[derive(Clone, Debug, PartialEq)]
pub struct RasterState {
    /// `glShadeModel`
    pub shade_model: ShadeModel,
    /// `GL_CULL_FACE`
    pub cull_enabled: bool,
    /// `glCullFace`
    pub cull_face: Face,
    /// `glFrontFace`
    pub front_face: FrontFace,
    /// `glPolygonMode` for front and back faces.
    pub polygon_mode: [PolygonMode; 2],
    /// `glPointSize`
    pub point_size: f32,
    /// `glPointParameter`: `GL_POINT_SIZE_MIN`, `GL_POINT_SIZE_MAX`,
    /// `GL_POINT_FADE_THRESHOLD_SIZE` (kept and queryable: llvmpipe fades
    /// nothing) and `GL_POINT_DISTANCE_ATTENUATION`.
    pub point_params: PointParams,
    /// `glLineWidth`
    pub line_width: f32,
    /// `glLineStipple`: repeat factor (clamped to 1..=256) and 16-bit pattern.
    pub line_stipple: (u32, u16),
    /// `GL_DEPTH_TEST`
    pub depth_test: bool,
    /// `glDepthFunc`
    pub depth_func: CompareFunc,
    /// `glDepthMask`
    pub depth_mask: bool,
    /// `glColorMask` (r, g, b, a)
    pub color_mask: [bool; 4],
    /// `GL_SCISSOR_TEST`
    pub scissor_test: bool,
    /// `glScissor`
    pub scissor: Rect,
    /// `glClearColor`
    pub clear_color: [f32; 4],
    /// `glClearAccum`, each in [-1, 1].
    pub clear_accum: [f32; 4],
    /// `glClearIndex` and `glIndexMask`: colour-index state, kept and
    /// queryable (an RGBA drawable has no use for it).
    pub color_index: (f32, u32),
    /// `glClearDepth`
    pub clear_depth: f64,
    /// `glClearStencil`
    pub clear_stencil: i32,
    /// `GL_DITHER` (stored; RGBA8 output does not dither)
    pub dither: bool,
    /// `glHint` values, by target: perspective, point, line, polygon, fog.
    pub hints: [HintMode; 5],
    /// `GL_ALPHA_TEST`
    pub alpha_test: bool,
    /// `glAlphaFunc`: comparison and reference (clamped to [0, 1]).
    pub alpha_func: (CompareFunc, f32),
    /// `GL_STENCIL_TEST`
    pub stencil_test: bool,
    /// `glStencilFunc`, `glStencilOp`, `glStencilMask`.
    pub stencil: Stencil,
    /// `GL_BLEND`
    pub blend: bool,
    /// `glBlendFuncSeparate`: source and destination factors of the colour,
    /// then of alpha (`glBlendFunc` sets both pairs).
    pub blend_func: [BlendFactor; 4],
    /// `glBlendEquationSeparate`: of the colour, then of alpha.
    pub blend_equation: [BlendEquation; 2],
    /// `glBlendColor`, clamped to [0, 1].
    pub blend_color: [f32; 4],
    /// `glPolygonStipple`: row y (from the window's bottom, mod 32) has bit x
    /// (mod 32) set where filled polygons draw.
    pub polygon_stipple: [u32; 32],
    /// `GL_COLOR_LOGIC_OP`
    pub logic_op_enabled: bool,
    /// `glLogicOp`
    pub logic_op: LogicOp,
    /// `GL_POLYGON_OFFSET_FILL`, `_LINE`, `_POINT`.
    pub polygon_offset_enabled: [bool; 3],
    /// `glPolygonOffset`: factor and units.
    pub polygon_offset: (f32, f32),
    /// `glDrawBuffer`.
    pub draw_buffer: ColorBuffer,
    /// `glReadBuffer`.
    pub read_buffer: ColorBuffer,
}

/// `glPointParameter`'s state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointParams {
    /// `GL_POINT_SIZE_MIN`
    pub min: f32,
    /// `GL_POINT_SIZE_MAX`
    pub max: f32,
    /// `GL_POINT_FADE_THRESHOLD_SIZE`
    pub fade_threshold: f32,
    /// `GL_POINT_DISTANCE_ATTENUATION`: (a, b, c) of `1 / √(a + b·d + c·d²)`.
    pub attenuation: [f32; 3],
    /// `glTexEnv(GL_POINT_SPRITE, GL_COORD_REPLACE, …)`, a bit per texture
    /// unit (point state, as Mesa keeps it: `GL_POINT_BIT` saves it).
    pub coord_replace: u8,
}

/// The largest point llvmpipe draws (`LP_MAX_POINT_WIDTH`), which is also
/// Mesa's initial `GL_POINT_SIZE_MAX`.
pub const MAX_POINT_SIZE: f32 = 255.0;

/// The smallest point size llvmpipe reports (`PIPE_CAPF_MIN_POINT_SIZE`).
const MIN_IMPL_POINT_SIZE: f32 = 1.0;

impl Default for PointParams {
    fn default() -> Self {
        PointParams {
            min: 0.0,
            max: MAX_POINT_SIZE,
            fade_threshold: 1.0,
            attenuation: [1.0, 0.0, 0.0],
            coord_replace: 0,
        }
    }
}

/// C's `CLAMP(x, lo, hi)`: `lo` when below it, else `hi` when above (no
/// panic when `lo > hi`, unlike `f32::clamp`; a NaN `x` stays NaN).
fn c_clamp(x: f32, lo: f32, hi: f32) -> f32 {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}

impl PointParams {
    /// Whether the size varies with the distance (Mesa's `_Attenuated`): the
    /// vertex stage then computes each point's size.
    pub fn attenuated(&self) -> bool {
        self.attenuation != [1.0, 0.0, 0.0]
    }

    /// The size of every point when not attenuated: st/mesa's rasterizer
    /// state clamps `glPointSize` by the minimum and maximum.
    pub fn fixed_size(&self, size: f32) -> f32 {
        c_clamp(size, self.min, self.max)
    }

    /// The size of a point `eye_z` deep in eye space when attenuated, as
    /// ffvertex_prog's `build_atten_pointsize` computes it: `d = |z|`,
    /// `a + d·(b + d·c)` in unfused multiply-adds, `size · rsq(…)`, then
    /// `max` with the minimum and `min` with the maximum (each bounded by
    /// the implementation's 1 and 255, `STATE_POINT_SIZE_CLAMPED`).
    pub fn attenuated_size(&self, size: f32, eye_z: f32) -> f32 {
        let [a, b, c] = self.attenuation;
        let d = eye_z.abs();
        let factor = d * (d * c + b) + a;
        let s = size * (1.0 / factor.abs().sqrt());
        s.max(self.min.max(MIN_IMPL_POINT_SIZE)).min(self.max.min(MAX_POINT_SIZE))
    }
}

impl RasterState {
    /// GL's initial state for a window of the given size.
    pub fn new(width: i32, height: i32) -> Self {
        RasterState {
            shade_model: ShadeModel::Smooth,
            cull_enabled: false,
            cull_face: Face::Back,
            front_face: FrontFace::Ccw,
            polygon_mode: [PolygonMode::Fill; 2],
            point_size: 1.0,
            point_params: PointParams::default(),
            line_width: 1.0,
            line_stipple: (1, 0xffff),
            depth_test: false,
            depth_func: CompareFunc::Less,
            depth_mask: true,
            color_mask: [true; 4],
            scissor_test: false,
            scissor: Rect { x: 0, y: 0, width, height },
            clear_color: [0.0; 4],
            color_index: (0.0, u32::MAX),
            clear_accum: [0.0; 4],
            clear_depth: 1.0,
            clear_stencil: 0,
            dither: true,
            hints: [HintMode::DontCare; 5],
            alpha_test: false,
            alpha_func: (CompareFunc::Always, 0.0),
            stencil_test: false,
            stencil: Stencil::default(),
            blend: false,
            blend_func: [BlendFactor::One, BlendFactor::Zero, BlendFactor::One, BlendFactor::Zero],
            blend_equation: [BlendEquation::Add; 2],
            blend_color: [0.0; 4],
            polygon_stipple: [u32::MAX; 32],
            logic_op_enabled: false,
            logic_op: LogicOp::Copy,
            polygon_offset_enabled: [false; 3],
            polygon_offset: (0.0, 0.0),
            draw_buffer: ColorBuffer::Front,
            read_buffer: ColorBuffer::Front,
        }
    }
}

/// The stencil test's settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Stencil {
    /// `glStencilFunc` comparison.
    pub func: CompareFunc,
    /// `glStencilFunc` reference (as given; clamped to the buffer's range when used).
    pub reference: i32,
    /// `glStencilFunc` mask.
    pub value_mask: u32,
    /// `glStencilOp`: when the stencil test fails, when it passes and the depth test fails, when both pass.
    pub ops: [StencilAction; 3],
    /// `glStencilMask`
    pub write_mask: u32,
}

impl Default for Stencil {
    fn default() -> Self {
        Stencil {
            func: CompareFunc::Always,
            reference: 0,
            value_mask: u32::MAX,
            ops: [StencilAction::Keep; 3],
            write_mask: u32::MAX,
        }
    }
}
