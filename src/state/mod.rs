//! What the GL commands set: plain data, validated at the command boundary.

pub mod enums;
pub mod error;
pub mod fog;
pub mod lighting;
pub mod matrix;
pub mod pixel;
pub mod raster;

use enums::MatrixMode;
use lighting::Lighting;
use matrix::MatrixStack;
use raster::{RasterState, Rect};

/// Mesa's stack depths.
pub const MAX_MODELVIEW_DEPTH: usize = 32;
/// Mesa's projection stack depth.
pub const MAX_PROJECTION_DEPTH: usize = 32;
/// Mesa's texture stack depth.
pub const MAX_TEXTURE_DEPTH: usize = 10;
/// Mesa's attribute stack depth.
pub const MAX_ATTRIB_DEPTH: usize = 16;
/// User clip planes (llvmpipe's number).
pub const MAX_CLIP_PLANES: usize = 8;
/// Largest framebuffer side.
pub const MAX_VIEWPORT: i32 = 16384;
/// `GL_VIEWPORT_BOUNDS_RANGE`: where a viewport's origin may lie (Mesa's
/// for llvmpipe, twice the largest side either way).
pub const VIEWPORT_BOUNDS: [i32; 2] = [-2 * MAX_VIEWPORT, 2 * MAX_VIEWPORT - 1];
/// `GL_MAX_VERTEX_ATTRIB_STRIDE` (Mesa's).
pub const MAX_VERTEX_ATTRIB_STRIDE: i32 = 2048;

/// The current vertex attributes (`glNormal`, `glColor`, `glTexCoord`, `glEdgeFlag`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Current {
    /// Current normal.
    pub normal: [f32; 3],
    /// Current colour.
    pub color: [f32; 4],
    /// Current texture coordinates, per texture unit.
    pub texcoord: [[f32; 4]; crate::texture::MAX_TEXTURE_UNITS],
    /// Current edge flag.
    pub edge_flag: bool,
    /// Current colour index (`glIndex`: kept and queryable; in RGBA mode it
    /// colours nothing).
    pub index: f32,
    /// `glSecondaryColor` (alpha 1, as Mesa keeps it; only RGB is added).
    pub secondary_color: [f32; 4],
    /// `glFogCoord`.
    pub fog_coord: f32,
}

impl Default for Current {
    fn default() -> Self {
        Current {
            normal: [0.0, 0.0, 1.0],
            color: [1.0; 4],
            texcoord: [[0.0, 0.0, 0.0, 1.0]; crate::texture::MAX_TEXTURE_UNITS],
            edge_flag: true,
            index: 1.0,
            secondary_color: [0.0, 0.0, 0.0, 1.0],
            fog_coord: 0.0,
        }
    }
}

/// Viewport transform and depth range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    /// `glViewport`
    pub rect: Rect,
    /// `glDepthRange` near, far (clamped to [0, 1]).
    pub depth_range: [f64; 2],
}

/// The transform state: matrix stacks and which one commands address.
#[derive(Clone, Debug)]
pub struct Transform {
    /// `glMatrixMode`
    pub mode: MatrixMode,
    /// Modelview stack.
    pub modelview: MatrixStack,
    /// Projection stack.
    pub projection: MatrixStack,
    /// Texture stacks, one per texture unit.
    pub texture: [MatrixStack; crate::texture::MAX_TEXTURE_UNITS],
    /// `GL_NORMALIZE`
    pub normalize: bool,
    /// `GL_RESCALE_NORMAL`
    pub rescale_normal: bool,
    /// `glClipPlane` planes in eye space, as Mesa keeps them.
    pub clip_planes: [[f32; 4]; MAX_CLIP_PLANES],
    /// `GL_CLIP_PLANEi`
    pub clip_enabled: [bool; MAX_CLIP_PLANES],
}

impl Default for Transform {
    fn default() -> Self {
        Transform {
            mode: MatrixMode::Modelview,
            modelview: MatrixStack::new(MAX_MODELVIEW_DEPTH),
            projection: MatrixStack::new(MAX_PROJECTION_DEPTH),
            texture: std::array::from_fn(|_| MatrixStack::new(MAX_TEXTURE_DEPTH)),
            normalize: false,
            rescale_normal: false,
            clip_planes: [[0.0; 4]; MAX_CLIP_PLANES],
            clip_enabled: [false; MAX_CLIP_PLANES],
        }
    }
}

impl Transform {
    /// The stack `glMatrixMode` selects (the texture stack of `unit`, the
    /// active texture unit).
    pub fn current_stack(&mut self, unit: usize) -> &mut MatrixStack {
        match self.mode {
            MatrixMode::Modelview => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.texture[unit],
        }
    }
}

/// Pixel pack and unpack parameters (`glPixelStore`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStore {
    /// `GL_PACK_ALIGNMENT`
    pub pack_alignment: i32,
    /// `GL_PACK_ROW_LENGTH`
    pub pack_row_length: i32,
    /// `GL_PACK_SKIP_ROWS`
    pub pack_skip_rows: i32,
    /// `GL_PACK_SKIP_PIXELS`
    pub pack_skip_pixels: i32,
    /// `GL_UNPACK_ALIGNMENT`
    pub unpack_alignment: i32,
    /// `GL_UNPACK_ROW_LENGTH`
    pub unpack_row_length: i32,
    /// `GL_UNPACK_SKIP_ROWS`
    pub unpack_skip_rows: i32,
    /// `GL_UNPACK_SKIP_PIXELS`
    pub unpack_skip_pixels: i32,
    /// `GL_UNPACK_LSB_FIRST` (bitmaps: bit 0 is the leftmost pixel).
    pub unpack_lsb_first: bool,
    /// `GL_PACK_LSB_FIRST`, `GL_PACK_SWAP_BYTES`, `GL_UNPACK_SWAP_BYTES` (stored).
    pub other_flags: [bool; 3],
    /// `GL_PACK_IMAGE_HEIGHT`, `GL_PACK_SKIP_IMAGES`, `GL_UNPACK_IMAGE_HEIGHT`,
    /// `GL_UNPACK_SKIP_IMAGES`: how 3D images' slices are laid out.
    pub images: [i32; 4],
}

impl State {
    /// Whether a capability gerel keeps only as a flag (`Capability::Stored`) is on.
    pub fn stored_cap(&self, cap: u32) -> bool {
        self.stored_caps.iter().any(|&(c, on)| c == cap && on)
    }
    /// Take the stored capability `cap` from `saved` (`glPopAttrib`).
    pub fn restore_stored_cap(&mut self, saved: &State, cap: u32) {
        let was = saved.stored_cap(cap);
        self.stored_caps.retain(|&(c, _)| c != cap);
        self.stored_caps.push((cap, was));
    }
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore {
            pack_alignment: 4,
            pack_row_length: 0,
            pack_skip_rows: 0,
            pack_skip_pixels: 0,
            unpack_alignment: 4,
            unpack_row_length: 0,
            unpack_skip_rows: 0,
            unpack_skip_pixels: 0,
            unpack_lsb_first: false,
            other_flags: [false; 3],
            images: [0; 4],
        }
    }
}

/// The server-side GL state that `glPushAttrib` can save, grouped as GL groups it.
#[derive(Clone, Debug)]
pub struct State {
    /// Current vertex attributes.
    pub current: Current,
    /// Matrices.
    pub transform: Transform,
    /// Viewport.
    pub viewport: Viewport,
    /// Lighting.
    pub lighting: Lighting,
    /// Rasterization and fragment operations.
    pub raster: RasterState,
    /// Pixel storage.
    pub pixel_store: PixelStore,
    /// Capabilities accepted but not yet implemented, with their on/off value.
    pub stored_caps: Vec<(u32, bool)>,
    /// `glListBase`: added to each name `glCallLists` runs.
    pub list_base: u32,
    /// Texture units: enables, bindings, environment, coordinate generation.
    pub texture: crate::texture::TextureState,
    /// The raster position and the pixel-rectangle state.
    pub pixel: pixel::PixelState,
    /// `glFog`.
    pub fog: fog::Fog,
    /// `glSampleCoverage`: value (clamped) and invert (stored: no multisample buffers).
    pub sample_coverage: (f32, bool),
    /// `glMapGrid1`/`glMapGrid2`.
    pub eval_grid: crate::eval::Grid,
}

impl State {
    /// GL's initial state for a `width`×`height` drawable.
    pub fn new(width: i32, height: i32) -> Self {
        State {
            current: Current::default(),
            transform: Transform::default(),
            viewport: Viewport { rect: Rect { x: 0, y: 0, width, height }, depth_range: [0.0, 1.0] },
            lighting: Lighting::default(),
            raster: RasterState::new(width, height),
            pixel_store: PixelStore::default(),
            // GL_MULTISAMPLE starts enabled (it does nothing without
            // multisample buffers, which gerel's visuals have not).
            stored_caps: vec![(crate::consts::GL_MULTISAMPLE, true)],
            list_base: 0,
            texture: crate::texture::TextureState::default(),
            pixel: pixel::PixelState::initial(),
            fog: fog::Fog::default(),
            sample_coverage: (1.0, false),
            eval_grid: Default::default(),
        }
    }
}
