//! The raster position (`glRasterPos`, `glWindowPos`) and the state of pixel
//! rectangles (`glPixelZoom`, `glPixelTransfer`, `glPixelMap`).

use crate::texture::MAX_TEXTURE_UNITS;

/// The current raster position and what it carries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPos {
    /// Window x, y (GL's, y up), depth in [0, 1], and w as Mesa keeps it (1/w_clip).
    pub window: [f32; 4],
    /// `GL_CURRENT_RASTER_POSITION_VALID`.
    pub valid: bool,
    /// `GL_CURRENT_RASTER_COLOR` (lit when lighting is on).
    pub color: [f32; 4],
    /// `GL_CURRENT_RASTER_SECONDARY_COLOR`.
    pub secondary: [f32; 4],
    /// `GL_CURRENT_RASTER_TEXTURE_COORDS`, per unit.
    pub texcoords: [[f32; 4]; MAX_TEXTURE_UNITS],
    /// `GL_CURRENT_RASTER_DISTANCE`: eye-space distance.
    pub distance: f32,
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos {
            window: [0.0, 0.0, 0.0, 1.0],
            valid: true,
            color: [1.0; 4],
            secondary: [0.0, 0.0, 0.0, 1.0],
            texcoords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            distance: 0.0,
        }
    }
}

/// `glPixelTransfer` scales and biases (the colour-index shifts and the
/// map switches are stored).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelTransfer {
    /// `GL_RED_SCALE` ... `GL_ALPHA_SCALE`.
    pub scale: [f32; 4],
    /// `GL_RED_BIAS` ... `GL_ALPHA_BIAS`.
    pub bias: [f32; 4],
    /// `GL_DEPTH_SCALE`, `GL_DEPTH_BIAS`.
    pub depth: [f32; 2],
    /// `GL_MAP_COLOR`: colours go through the R/G/B/A to R/G/B/A maps.
    pub map_color: bool,
    /// `GL_MAP_STENCIL`, `GL_INDEX_SHIFT`, `GL_INDEX_OFFSET`.
    pub map_stencil: bool,
    /// `GL_INDEX_SHIFT`.
    pub index_shift: i32,
    /// `GL_INDEX_OFFSET`.
    pub index_offset: i32,
}

impl Default for PixelTransfer {
    fn default() -> Self {
        PixelTransfer {
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth: [1.0, 0.0],
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
        }
    }
}

impl PixelTransfer {
    /// Whether colours are changed at all (the plain path can skip this).
    pub fn is_identity(&self) -> bool {
        self.scale == [1.0; 4] && self.bias == [0.0; 4] && !self.map_color
    }

    /// A colour scaled and biased, then through the R/G/B/A maps when
    /// `GL_MAP_COLOR` (whose lookup clamps), then clamped to [0, 1] when
    /// `clamp` (`_mesa_apply_rgba_transfer_ops`; reads into floats do not clamp).
    pub fn color(&self, maps: &PixelMaps, c: [f32; 4], clamp: bool) -> [f32; 4] {
        let mut out: [f32; 4] = std::array::from_fn(|k| c[k] * self.scale[k] + self.bias[k]);
        if self.map_color {
            // GL_PIXEL_MAP_R_TO_R ... A_TO_A are maps 6..9.
            out = std::array::from_fn(|k| maps.lookup(6 + k, out[k]));
        }
        if clamp { out.map(|v| v.clamp(0.0, 1.0)) } else { out }
    }

    /// A colour or stencil index shifted by `GL_INDEX_SHIFT` (left when
    /// positive) and offset by `GL_INDEX_OFFSET`.
    pub fn shift_index(&self, v: i64) -> i64 {
        let shifted =
            if self.index_shift >= 0 { v << self.index_shift.min(62) } else { v >> (-self.index_shift).min(62) };
        shifted + self.index_offset as i64
    }
}

/// The ten pixel maps of `glPixelMap`, by `GL_PIXEL_MAP_I_TO_I` order.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelMaps {
    /// Each map's entries (GL's initial maps have one entry, 0).
    pub maps: [Vec<f32>; 10],
}

impl Default for PixelMaps {
    fn default() -> Self {
        PixelMaps { maps: std::array::from_fn(|_| vec![0.0]) }
    }
}

impl PixelMaps {
    /// Look `v` (in [0, 1]) up in map `k` as GL does: index round(v·(n−1)).
    pub fn lookup(&self, k: usize, v: f32) -> f32 {
        let m = &self.maps[k];
        // _mesa_map_rgba: the entry nearest, halves to even (lroundevenf).
        let i = (v.clamp(0.0, 1.0) * (m.len() - 1) as f32).round_ties_even() as usize;
        m[i.min(m.len() - 1)]
    }
    /// `GL_PIXEL_MAP_S_TO_S`'s entry for stencil value `s` (the map's size is
    /// a power of two: `s` masked to it), as a stencil byte.
    pub fn stencil_entry(&self, s: u8) -> u8 {
        let m = &self.maps[1];
        m[s as usize & (m.len() - 1)] as u8
    }
}

/// Largest `glPixelMap` size (`GL_MAX_PIXEL_MAP_TABLE`, Mesa's).
pub const MAX_PIXEL_MAP_TABLE: usize = 256;

/// Everything pixel rectangles read.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PixelState {
    /// The raster position.
    pub raster: RasterPos,
    /// `glPixelZoom` x and y.
    pub zoom: [f32; 2],
    /// `glPixelTransfer`.
    pub transfer: PixelTransfer,
    /// `glPixelMap`.
    pub maps: PixelMaps,
}

impl PixelState {
    /// GL's initial pixel state.
    pub fn initial() -> Self {
        PixelState { zoom: [1.0, 1.0], ..Default::default() }
    }
}
