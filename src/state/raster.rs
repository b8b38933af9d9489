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
