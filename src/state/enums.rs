//! Typed Rust enums for every `GLenum` the core accepts.
//!
//! Each enum converts from its `GLenum` with `TryFrom<u32>`; a value outside the
//! set is the caller's `GL_INVALID_ENUM`. Below the C ABI nothing sees a raw enum.

use crate::consts::*;

/// Declares a `#[repr(u32)]` enum whose discriminants are GL enumerants, with a
/// `TryFrom<u32>` that rejects everything else.
macro_rules! gl_enum {
    ($(#[$meta:meta])* pub enum $name:ident { $($(#[$vmeta:meta])* $variant:ident = $value:expr),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[repr(u32)]
        pub enum $name { $($(#[$vmeta])* $variant = $value),+ }
        impl TryFrom<u32> for $name {
            type Error = InvalidEnum;
            fn try_from(value: u32) -> Result<Self, InvalidEnum> {
                match value {
                    $(v if v == $value => Ok($name::$variant),)+
                    _ => Err(InvalidEnum),
                }
            }
        }
        impl From<$name> for u32 {
            fn from(value: $name) -> u32 { value as u32 }
        }
    };
}

/// A `GLenum` outside the set a command accepts: `GL_INVALID_ENUM`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InvalidEnum;

gl_enum! {
    /// What `glBegin` assembles.
    pub enum PrimitiveMode {
        /// `GL_POINTS`
        Points = GL_POINTS,
        /// `GL_LINES`
        Lines = GL_LINES,
        /// `GL_LINE_LOOP`
        LineLoop = GL_LINE_LOOP,
        /// `GL_LINE_STRIP`
        LineStrip = GL_LINE_STRIP,
        /// `GL_TRIANGLES`
        Triangles = GL_TRIANGLES,
        /// `GL_TRIANGLE_STRIP`
        TriangleStrip = GL_TRIANGLE_STRIP,
        /// `GL_TRIANGLE_FAN`
        TriangleFan = GL_TRIANGLE_FAN,
        /// `GL_QUADS`
        Quads = GL_QUADS,
        /// `GL_QUAD_STRIP`
        QuadStrip = GL_QUAD_STRIP,
        /// `GL_POLYGON`
        Polygon = GL_POLYGON,
    }
}

gl_enum! {
    /// The matrix stack `glMatrixMode` selects.
    pub enum MatrixMode {
        /// `GL_MODELVIEW`
        Modelview = GL_MODELVIEW,
        /// `GL_PROJECTION`
        Projection = GL_PROJECTION,
        /// `GL_TEXTURE`
        Texture = GL_TEXTURE,
    }
}

/// A capability of `glEnable` / `glDisable` / `glIsEnabled`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Capability {
    /// `GL_LIGHTING`
    Lighting,
    /// `GL_LIGHTi`
    Light(u8),
    /// `GL_COLOR_MATERIAL`
    ColorMaterial,
    /// `GL_NORMALIZE`
    Normalize,
    /// `GL_RESCALE_NORMAL`
    RescaleNormal,
    /// `GL_DEPTH_TEST`
    DepthTest,
    /// `GL_CULL_FACE`
    CullFace,
    /// `GL_SCISSOR_TEST`
    ScissorTest,
    /// `GL_DITHER` (accepted and stored; an RGBA8 target does not dither)
    Dither,
    /// `GL_ALPHA_TEST`
    AlphaTest,
    /// `GL_STENCIL_TEST`
    StencilTest,
    /// `GL_BLEND`
    Blend,
    /// `GL_COLOR_LOGIC_OP`
    ColorLogicOp,
    /// `GL_POLYGON_OFFSET_FILL`, `GL_POLYGON_OFFSET_LINE`, `GL_POLYGON_OFFSET_POINT` (0, 1, 2)
    PolygonOffset(u8),
    /// `GL_CLIP_PLANEi`
    ClipPlane(u8),
    /// `GL_TEXTURE_2D` (0), `GL_TEXTURE_1D` (1) or `GL_TEXTURE_CUBE_MAP` (2) of the active texture unit.
    Texture(u8),
    /// `GL_TEXTURE_GEN_S`, `_T`, `_R`, `_Q` (0..3) of the active texture unit.
    TexGen(u8),
    /// `GL_FOG`
    Fog,
    /// Accepted and stored; the feature itself comes later (blend, stencil, ...).
    Stored(u32),
}

impl TryFrom<u32> for Capability {
    type Error = InvalidEnum;
    fn try_from(value: u32) -> Result<Self, InvalidEnum> {
        Ok(match value {
            GL_LIGHTING => Capability::Lighting,
            v if (GL_LIGHT0..GL_LIGHT0 + 8).contains(&v) => Capability::Light((v - GL_LIGHT0) as u8),
            GL_COLOR_MATERIAL => Capability::ColorMaterial,
            GL_NORMALIZE => Capability::Normalize,
            GL_RESCALE_NORMAL => Capability::RescaleNormal,
            GL_DEPTH_TEST => Capability::DepthTest,
            GL_CULL_FACE => Capability::CullFace,
            GL_SCISSOR_TEST => Capability::ScissorTest,
            GL_DITHER => Capability::Dither,
            GL_ALPHA_TEST => Capability::AlphaTest,
            GL_STENCIL_TEST => Capability::StencilTest,
            GL_BLEND => Capability::Blend,
            GL_COLOR_LOGIC_OP => Capability::ColorLogicOp,
            GL_TEXTURE_2D => Capability::Texture(0),
            GL_TEXTURE_1D => Capability::Texture(1),
            GL_TEXTURE_CUBE_MAP => Capability::Texture(2),
            GL_TEXTURE_3D => Capability::Texture(3),
            GL_TEXTURE_RECTANGLE => Capability::Texture(4),
            GL_TEXTURE_GEN_S => Capability::TexGen(0),
            GL_TEXTURE_GEN_T => Capability::TexGen(1),
            GL_TEXTURE_GEN_R => Capability::TexGen(2),
            GL_TEXTURE_GEN_Q => Capability::TexGen(3),
            GL_FOG => Capability::Fog,
            GL_MULTISAMPLE
            | GL_SAMPLE_ALPHA_TO_COVERAGE
            | GL_SAMPLE_ALPHA_TO_ONE
            | GL_SAMPLE_COVERAGE
            | GL_INDEX_LOGIC_OP
            | GL_POINT_SMOOTH
            | GL_POINT_SPRITE
            | GL_LINE_SMOOTH
            | GL_LINE_STIPPLE
            | GL_POLYGON_SMOOTH
            | GL_POLYGON_STIPPLE
            | GL_COLOR_SUM
            | GL_AUTO_NORMAL => Capability::Stored(value),
            v if (GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4).contains(&v)
                || (GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4).contains(&v) =>
            {
                Capability::Stored(v)
            }
            GL_POLYGON_OFFSET_FILL => Capability::PolygonOffset(0),
            GL_POLYGON_OFFSET_LINE => Capability::PolygonOffset(1),
            GL_POLYGON_OFFSET_POINT => Capability::PolygonOffset(2),
            v if (GL_CLIP_PLANE0..GL_CLIP_PLANE0 + crate::state::MAX_CLIP_PLANES as u32).contains(&v) => {
                Capability::ClipPlane((v - GL_CLIP_PLANE0) as u8)
            }
            _ => return Err(InvalidEnum),
        })
    }
}

gl_enum! {
    /// A client-side vertex array of `glEnableClientState`.
    pub enum ClientArray {
        /// `GL_VERTEX_ARRAY`
        Vertex = GL_VERTEX_ARRAY,
        /// `GL_NORMAL_ARRAY`
        Normal = GL_NORMAL_ARRAY,
        /// `GL_COLOR_ARRAY`
        Color = GL_COLOR_ARRAY,
        /// `GL_TEXTURE_COORD_ARRAY`
        TexCoord = GL_TEXTURE_COORD_ARRAY,
        /// `GL_EDGE_FLAG_ARRAY`
        EdgeFlag = GL_EDGE_FLAG_ARRAY,
        /// `GL_SECONDARY_COLOR_ARRAY`
        SecondaryColor = GL_SECONDARY_COLOR_ARRAY,
        /// `GL_FOG_COORDINATE_ARRAY`
        FogCoord = GL_FOG_COORDINATE_ARRAY,
        /// `GL_INDEX_ARRAY` (kept and queryable: colour indices colour
        /// nothing in RGBA mode, gerel's only one)
        Index = GL_INDEX_ARRAY,
    }
}

gl_enum! {
    /// Component type of a vertex array or index array.
    pub enum DataType {
        /// `GL_BYTE`
        Byte = GL_BYTE,
        /// `GL_UNSIGNED_BYTE`
        UnsignedByte = GL_UNSIGNED_BYTE,
        /// `GL_SHORT`
        Short = GL_SHORT,
        /// `GL_UNSIGNED_SHORT`
        UnsignedShort = GL_UNSIGNED_SHORT,
        /// `GL_INT`
        Int = GL_INT,
        /// `GL_UNSIGNED_INT`
        UnsignedInt = GL_UNSIGNED_INT,
        /// `GL_FLOAT`
        Float = GL_FLOAT,
        /// `GL_DOUBLE`
        Double = GL_DOUBLE,
    }
}

impl DataType {
    /// Size of one component in bytes.
    pub fn size(self) -> usize {
        match self {
            DataType::Byte | DataType::UnsignedByte => 1,
            DataType::Short | DataType::UnsignedShort => 2,
            DataType::Int | DataType::UnsignedInt | DataType::Float => 4,
            DataType::Double => 8,
        }
    }
}

gl_enum! {
    /// A face selector (`glCullFace`, `glMaterial`, `glPolygonMode`, `glColorMaterial`).
    pub enum Face {
        /// `GL_FRONT`
        Front = GL_FRONT,
        /// `GL_BACK`
        Back = GL_BACK,
        /// `GL_FRONT_AND_BACK`
        FrontAndBack = GL_FRONT_AND_BACK,
    }
}

gl_enum! {
    /// Which winding is front-facing.
    pub enum FrontFace {
        /// `GL_CW`
        Cw = GL_CW,
        /// `GL_CCW`
        Ccw = GL_CCW,
    }
}

gl_enum! {
    /// How a polygon is rasterized.
    pub enum PolygonMode {
        /// `GL_POINT`
        Point = GL_POINT,
        /// `GL_LINE`
        Line = GL_LINE,
        /// `GL_FILL`
        Fill = GL_FILL,
    }
}

gl_enum! {
    /// `glShadeModel`.
    pub enum ShadeModel {
        /// `GL_FLAT`
        Flat = GL_FLAT,
        /// `GL_SMOOTH`
        Smooth = GL_SMOOTH,
    }
}

gl_enum! {
    /// Depth (and later stencil / alpha) comparison.
    pub enum CompareFunc {
        /// `GL_NEVER`
        Never = GL_NEVER,
        /// `GL_LESS`
        Less = GL_LESS,
        /// `GL_EQUAL`
        Equal = GL_EQUAL,
        /// `GL_LEQUAL`
        Lequal = GL_LEQUAL,
        /// `GL_GREATER`
        Greater = GL_GREATER,
        /// `GL_NOTEQUAL`
        Notequal = GL_NOTEQUAL,
        /// `GL_GEQUAL`
        Gequal = GL_GEQUAL,
        /// `GL_ALWAYS`
        Always = GL_ALWAYS,
    }
}

impl CompareFunc {
    /// Does a fragment with value `incoming` pass against `stored`?
    #[inline]
    pub fn passes(self, incoming: u32, stored: u32) -> bool {
        self.passes_by(incoming.cmp(&stored))
    }

    /// Does `incoming` pass against `stored`, in floating point (a NaN fails
    /// every comparison but `GL_NOTEQUAL` and `GL_ALWAYS`)?
    #[inline]
    pub fn passes_f32(self, incoming: f32, stored: f32) -> bool {
        match incoming.partial_cmp(&stored) {
            Some(o) => self.passes_by(o),
            None => matches!(self, CompareFunc::Notequal | CompareFunc::Always),
        }
    }

    #[inline]
    fn passes_by(self, o: std::cmp::Ordering) -> bool {
        use std::cmp::Ordering::*;
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => o == Less,
            CompareFunc::Equal => o == Equal,
            CompareFunc::Lequal => o != Greater,
            CompareFunc::Greater => o == Greater,
            CompareFunc::Notequal => o != Equal,
            CompareFunc::Gequal => o != Less,
            CompareFunc::Always => true,
        }
    }
}

gl_enum! {
    /// A parameter of `glLight`.
    pub enum LightParam {
        /// `GL_AMBIENT`
        Ambient = GL_AMBIENT,
        /// `GL_DIFFUSE`
        Diffuse = GL_DIFFUSE,
        /// `GL_SPECULAR`
        Specular = GL_SPECULAR,
        /// `GL_POSITION`
        Position = GL_POSITION,
        /// `GL_SPOT_DIRECTION`
        SpotDirection = GL_SPOT_DIRECTION,
        /// `GL_SPOT_EXPONENT`
        SpotExponent = GL_SPOT_EXPONENT,
        /// `GL_SPOT_CUTOFF`
        SpotCutoff = GL_SPOT_CUTOFF,
        /// `GL_CONSTANT_ATTENUATION`
        ConstantAttenuation = GL_CONSTANT_ATTENUATION,
        /// `GL_LINEAR_ATTENUATION`
        LinearAttenuation = GL_LINEAR_ATTENUATION,
        /// `GL_QUADRATIC_ATTENUATION`
        QuadraticAttenuation = GL_QUADRATIC_ATTENUATION,
    }
}

impl LightParam {
    /// How many values the parameter takes.
    pub fn count(self) -> usize {
        match self {
            LightParam::Ambient | LightParam::Diffuse | LightParam::Specular | LightParam::Position => 4,
            LightParam::SpotDirection => 3,
            _ => 1,
        }
    }
}

gl_enum! {
    /// A parameter of `glMaterial`.
    pub enum MaterialParam {
        /// `GL_AMBIENT`
        Ambient = GL_AMBIENT,
        /// `GL_DIFFUSE`
        Diffuse = GL_DIFFUSE,
        /// `GL_SPECULAR`
        Specular = GL_SPECULAR,
        /// `GL_EMISSION`
        Emission = GL_EMISSION,
        /// `GL_SHININESS`
        Shininess = GL_SHININESS,
        /// `GL_AMBIENT_AND_DIFFUSE`
        AmbientAndDiffuse = GL_AMBIENT_AND_DIFFUSE,
        /// `GL_COLOR_INDEXES` (accepted, unused in RGBA mode)
        ColorIndexes = GL_COLOR_INDEXES,
    }
}

impl MaterialParam {
    /// How many values the parameter takes.
    pub fn count(self) -> usize {
        match self {
            MaterialParam::Shininess => 1,
            MaterialParam::ColorIndexes => 3,
            _ => 4,
        }
    }
}

gl_enum! {
    /// A parameter of `glLightModel`.
    pub enum LightModelParam {
        /// `GL_LIGHT_MODEL_AMBIENT`
        Ambient = GL_LIGHT_MODEL_AMBIENT,
        /// `GL_LIGHT_MODEL_LOCAL_VIEWER`
        LocalViewer = GL_LIGHT_MODEL_LOCAL_VIEWER,
        /// `GL_LIGHT_MODEL_TWO_SIDE`
        TwoSide = GL_LIGHT_MODEL_TWO_SIDE,
        /// `GL_LIGHT_MODEL_COLOR_CONTROL`
        ColorControl = GL_LIGHT_MODEL_COLOR_CONTROL,
    }
}

gl_enum! {
    /// Which material colour follows `glColor` under `GL_COLOR_MATERIAL`.
    pub enum ColorMaterialParam {
        /// `GL_AMBIENT`
        Ambient = GL_AMBIENT,
        /// `GL_DIFFUSE`
        Diffuse = GL_DIFFUSE,
        /// `GL_SPECULAR`
        Specular = GL_SPECULAR,
        /// `GL_EMISSION`
        Emission = GL_EMISSION,
        /// `GL_AMBIENT_AND_DIFFUSE`
        AmbientAndDiffuse = GL_AMBIENT_AND_DIFFUSE,
    }
}

gl_enum! {
    /// Parameters of `glPixelStore`.
    pub enum PixelStoreParam {
        /// `GL_PACK_ALIGNMENT`
        PackAlignment = GL_PACK_ALIGNMENT,
        /// `GL_PACK_ROW_LENGTH`
        PackRowLength = GL_PACK_ROW_LENGTH,
        /// `GL_PACK_SKIP_ROWS`
        PackSkipRows = GL_PACK_SKIP_ROWS,
        /// `GL_PACK_SKIP_PIXELS`
        PackSkipPixels = GL_PACK_SKIP_PIXELS,
        /// `GL_UNPACK_ALIGNMENT`
        UnpackAlignment = GL_UNPACK_ALIGNMENT,
        /// `GL_UNPACK_ROW_LENGTH`
        UnpackRowLength = GL_UNPACK_ROW_LENGTH,
        /// `GL_UNPACK_SKIP_ROWS`
        UnpackSkipRows = GL_UNPACK_SKIP_ROWS,
        /// `GL_UNPACK_SKIP_PIXELS`
        UnpackSkipPixels = GL_UNPACK_SKIP_PIXELS,
        /// `GL_UNPACK_LSB_FIRST`
        UnpackLsbFirst = GL_UNPACK_LSB_FIRST,
        /// `GL_PACK_LSB_FIRST`
        PackLsbFirst = GL_PACK_LSB_FIRST,
        /// `GL_PACK_SWAP_BYTES`
        PackSwapBytes = GL_PACK_SWAP_BYTES,
        /// `GL_UNPACK_SWAP_BYTES`
        UnpackSwapBytes = GL_UNPACK_SWAP_BYTES,
        /// `GL_PACK_IMAGE_HEIGHT` (3D images)
        PackImageHeight = GL_PACK_IMAGE_HEIGHT,
        /// `GL_PACK_SKIP_IMAGES`
        PackSkipImages = GL_PACK_SKIP_IMAGES,
        /// `GL_UNPACK_IMAGE_HEIGHT`
        UnpackImageHeight = GL_UNPACK_IMAGE_HEIGHT,
        /// `GL_UNPACK_SKIP_IMAGES`
        UnpackSkipImages = GL_UNPACK_SKIP_IMAGES,
    }
}

gl_enum! {
    /// Targets of `glHint`.
    pub enum HintTarget {
        /// `GL_PERSPECTIVE_CORRECTION_HINT`
        PerspectiveCorrection = GL_PERSPECTIVE_CORRECTION_HINT,
        /// `GL_POINT_SMOOTH_HINT`
        PointSmooth = GL_POINT_SMOOTH_HINT,
        /// `GL_LINE_SMOOTH_HINT`
        LineSmooth = GL_LINE_SMOOTH_HINT,
        /// `GL_POLYGON_SMOOTH_HINT`
        PolygonSmooth = GL_POLYGON_SMOOTH_HINT,
        /// `GL_FOG_HINT`
        Fog = GL_FOG_HINT,
    }
}

gl_enum! {
    /// Modes of `glHint`.
    pub enum HintMode {
        /// `GL_DONT_CARE`
        DontCare = GL_DONT_CARE,
        /// `GL_FASTEST`
        Fastest = GL_FASTEST,
        /// `GL_NICEST`
        Nicest = GL_NICEST,
    }
}

gl_enum! {
    /// `glGetString` names.
    pub enum StringName {
        /// `GL_VENDOR`
        Vendor = GL_VENDOR,
        /// `GL_RENDERER`
        Renderer = GL_RENDERER,
        /// `GL_VERSION`
        Version = GL_VERSION,
        /// `GL_EXTENSIONS`
        Extensions = GL_EXTENSIONS,
    }
}

gl_enum! {
    /// Formats of `glInterleavedArrays`.
    pub enum InterleavedFormat {
        /// `GL_V2F`
        V2f = GL_V2F,
        /// `GL_V3F`
        V3f = GL_V3F,
        /// `GL_C4UB_V2F`
        C4ubV2f = GL_C4UB_V2F,
        /// `GL_C4UB_V3F`
        C4ubV3f = GL_C4UB_V3F,
        /// `GL_C3F_V3F`
        C3fV3f = GL_C3F_V3F,
        /// `GL_N3F_V3F`
        N3fV3f = GL_N3F_V3F,
        /// `GL_C4F_N3F_V3F`
        C4fN3fV3f = GL_C4F_N3F_V3F,
        /// `GL_T2F_V3F`
        T2fV3f = GL_T2F_V3F,
        /// `GL_T4F_V4F`
        T4fV4f = GL_T4F_V4F,
        /// `GL_T2F_C4UB_V3F`
        T2fC4ubV3f = GL_T2F_C4UB_V3F,
        /// `GL_T2F_C3F_V3F`
        T2fC3fV3f = GL_T2F_C3F_V3F,
        /// `GL_T2F_N3F_V3F`
        T2fN3fV3f = GL_T2F_N3F_V3F,
        /// `GL_T2F_C4F_N3F_V3F`
        T2fC4fN3fV3f = GL_T2F_C4F_N3F_V3F,
        /// `GL_T4F_C4F_N3F_V4F`
        T4fC4fN3fV4f = GL_T4F_C4F_N3F_V4F,
    }
}

gl_enum! {
    /// `glNewList`'s mode.
    pub enum ListMode {
        /// `GL_COMPILE`: record only.
        Compile = GL_COMPILE,
        /// `GL_COMPILE_AND_EXECUTE`: record and run each command now.
        CompileAndExecute = GL_COMPILE_AND_EXECUTE,
    }
}

gl_enum! {
    /// `glDrawBuffer` / `glReadBuffer` names.
    pub enum ColorBuffer {
        /// `GL_NONE`
        None = GL_NONE,
        /// `GL_FRONT_LEFT`
        FrontLeft = GL_FRONT_LEFT,
        /// `GL_FRONT_RIGHT`
        FrontRight = GL_FRONT_RIGHT,
        /// `GL_BACK_LEFT`
        BackLeft = GL_BACK_LEFT,
        /// `GL_BACK_RIGHT`
        BackRight = GL_BACK_RIGHT,
        /// `GL_FRONT`
        Front = GL_FRONT,
        /// `GL_BACK`
        Back = GL_BACK,
        /// `GL_LEFT`
        Left = GL_LEFT,
        /// `GL_RIGHT`
        Right = GL_RIGHT,
        /// `GL_FRONT_AND_BACK`
        FrontAndBack = GL_FRONT_AND_BACK,
        /// `GL_AUX0`
        Aux0 = GL_AUX0,
        /// `GL_AUX1`
        Aux1 = GL_AUX1,
        /// `GL_AUX2`
        Aux2 = GL_AUX2,
        /// `GL_AUX3`
        Aux3 = GL_AUX3,
        /// `GL_COLOR_ATTACHMENT0`: a framebuffer object's colour image.
        ColorAttachment0 = GL_COLOR_ATTACHMENT0,
    }
}

impl ColorBuffer {
    /// The colour buffer it names on a mono drawable without aux buffers:
    /// `Some(true)` the front, `Some(false)` the back (only if `double`),
    /// `None` a buffer the drawable lacks (`GL_INVALID_OPERATION`).
    /// `GL_NONE`, `GL_LEFT` and `GL_FRONT_AND_BACK` name the front here (see
    /// [`ColorBuffer::both`]).
    pub fn plane(self, double: bool) -> Option<bool> {
        match self {
            ColorBuffer::None | ColorBuffer::FrontLeft | ColorBuffer::Front | ColorBuffer::Left => Some(true),
            // A framebuffer object's one colour image.
            ColorBuffer::ColorAttachment0 => Some(true),
            ColorBuffer::FrontAndBack => Some(true),
            ColorBuffer::BackLeft | ColorBuffer::Back if double => Some(false),
            _ => None,
        }
    }

    /// It names both colour buffers of a double-buffered mono drawable.
    pub fn both(self, double: bool) -> bool {
        double && matches!(self, ColorBuffer::FrontAndBack | ColorBuffer::Left)
    }
}

gl_enum! {
    /// A factor of `glBlendFunc`.
    pub enum BlendFactor {
        /// `GL_ZERO`
        Zero = GL_ZERO,
        /// `GL_ONE`
        One = GL_ONE,
        /// `GL_SRC_COLOR`
        SrcColor = GL_SRC_COLOR,
        /// `GL_ONE_MINUS_SRC_COLOR`
        OneMinusSrcColor = GL_ONE_MINUS_SRC_COLOR,
        /// `GL_SRC_ALPHA`
        SrcAlpha = GL_SRC_ALPHA,
        /// `GL_ONE_MINUS_SRC_ALPHA`
        OneMinusSrcAlpha = GL_ONE_MINUS_SRC_ALPHA,
        /// `GL_DST_ALPHA`
        DstAlpha = GL_DST_ALPHA,
        /// `GL_ONE_MINUS_DST_ALPHA`
        OneMinusDstAlpha = GL_ONE_MINUS_DST_ALPHA,
        /// `GL_DST_COLOR`
        DstColor = GL_DST_COLOR,
        /// `GL_ONE_MINUS_DST_COLOR`
        OneMinusDstColor = GL_ONE_MINUS_DST_COLOR,
        /// `GL_SRC_ALPHA_SATURATE`
        SrcAlphaSaturate = GL_SRC_ALPHA_SATURATE,
        /// `GL_CONSTANT_COLOR` (GL_EXT_blend_color)
        ConstantColor = GL_CONSTANT_COLOR,
        /// `GL_ONE_MINUS_CONSTANT_COLOR`
        OneMinusConstantColor = GL_ONE_MINUS_CONSTANT_COLOR,
        /// `GL_CONSTANT_ALPHA`
        ConstantAlpha = GL_CONSTANT_ALPHA,
        /// `GL_ONE_MINUS_CONSTANT_ALPHA`
        OneMinusConstantAlpha = GL_ONE_MINUS_CONSTANT_ALPHA,
    }
}

gl_enum! {
    /// How `glBlendEquation` combines the weighted source and destination.
    pub enum BlendEquation {
        /// `GL_FUNC_ADD`
        Add = GL_FUNC_ADD,
        /// `GL_FUNC_SUBTRACT`: source − destination
        Subtract = GL_FUNC_SUBTRACT,
        /// `GL_FUNC_REVERSE_SUBTRACT`: destination − source
        ReverseSubtract = GL_FUNC_REVERSE_SUBTRACT,
        /// `GL_MIN` (factors ignored)
        Min = GL_MIN,
        /// `GL_MAX` (factors ignored)
        Max = GL_MAX,
    }
}

gl_enum! {
    /// What `glStencilOp` does to a stencil value.
    pub enum StencilAction {
        /// `GL_KEEP`
        Keep = GL_KEEP,
        /// `GL_ZERO`
        Zero = GL_ZERO,
        /// `GL_REPLACE`
        Replace = GL_REPLACE,
        /// `GL_INCR` (saturating)
        Incr = GL_INCR,
        /// `GL_DECR` (saturating)
        Decr = GL_DECR,
        /// `GL_INVERT`
        Invert = GL_INVERT,
        /// `GL_INCR_WRAP` (GL_EXT_stencil_wrap)
        IncrWrap = GL_INCR_WRAP,
        /// `GL_DECR_WRAP`
        DecrWrap = GL_DECR_WRAP,
    }
}

gl_enum! {
    /// `glLogicOp`'s operation on the source and destination bits.
    pub enum LogicOp {
        /// `GL_CLEAR`
        Clear = GL_CLEAR,
        /// `GL_AND`
        And = GL_AND,
        /// `GL_AND_REVERSE`
        AndReverse = GL_AND_REVERSE,
        /// `GL_COPY`
        Copy = GL_COPY,
        /// `GL_AND_INVERTED`
        AndInverted = GL_AND_INVERTED,
        /// `GL_NOOP`
        Noop = GL_NOOP,
        /// `GL_XOR`
        Xor = GL_XOR,
        /// `GL_OR`
        Or = GL_OR,
        /// `GL_NOR`
        Nor = GL_NOR,
        /// `GL_EQUIV`
        Equiv = GL_EQUIV,
        /// `GL_INVERT`
        Invert = GL_INVERT,
        /// `GL_OR_REVERSE`
        OrReverse = GL_OR_REVERSE,
        /// `GL_COPY_INVERTED`
        CopyInverted = GL_COPY_INVERTED,
        /// `GL_OR_INVERTED`
        OrInverted = GL_OR_INVERTED,
        /// `GL_NAND`
        Nand = GL_NAND,
        /// `GL_SET`
        Set = GL_SET,
    }
}
