//! Per-fragment operations: depth test and write, colour mask, colour write.
//!
//! The operations a draw needs are folded once per draw into [`FragmentOps`]; a
//! disabled test is `None` and costs nothing per pixel. Stencil, alpha test,
//! blending and fog join here as further optional stages.

use super::framebuffer::{Framebuffer, unorm8, unorm24};
use crate::state::State;
use crate::state::enums::CompareFunc;

/// Depth test settings for a draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthOp {
    /// Comparison.
    pub func: CompareFunc,
    /// `glDepthMask`.
    pub write: bool,
}

/// The fragment stage of one draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentOps {
    /// Depth test, if enabled.
    pub depth: Option<DepthOp>,
    /// Channels written.
    pub color_mask: [bool; 4],
    /// Add the secondary colour (separate specular).
    pub add_secondary: bool,
}

impl FragmentOps {
    /// The operations the state asks for, on a framebuffer with or without a depth buffer.
    pub fn from_state(state: &State, has_depth_buffer: bool) -> Self {
        let r = &state.raster;
        FragmentOps {
            depth: (r.depth_test && has_depth_buffer).then_some(DepthOp { func: r.depth_func, write: r.depth_mask }),
            color_mask: r.color_mask,
            add_secondary: state.lighting.enabled && state.lighting.model.separate_specular,
        }
    }

    /// Process one fragment at buffer index `i` with depth `z` in [0, 1] and colour.
    #[inline(always)]
    pub fn shade(&self, fb: &mut Framebuffer, i: usize, z: f32, color: [f32; 4]) {
        if self.depth_passes(fb, i, z) {
            self.write_color(fb, i, color);
        }
    }

    /// The depth test for the fragment at `i` (writing its depth when it
    /// passes and the mask allows): done before the colour is interpolated, so
    /// hidden fragments cost no colour work. (With no test after it that can
    /// discard a fragment, writing depth here is what GL's order gives; an
    /// alpha or stencil test must come before the write.)
    // Always inlined, so that it is compiled with the caller's target features
    // (see `draw_triangle_fma`).
    #[inline(always)]
    pub fn depth_passes(&self, fb: &mut Framebuffer, i: usize, z: f32) -> bool {
        if let Some(d) = self.depth {
            let z24 = unorm24(z);
            if !d.func.passes(z24, fb.depth[i]) {
                return false;
            }
            if d.write {
                fb.depth[i] = z24;
            }
        }
        true
    }

    /// Write a fragment's colour (8-bit, through the colour mask).
    #[inline(always)]
    pub fn write_color(&self, fb: &mut Framebuffer, i: usize, color: [f32; 4]) {
        let rgba = [unorm8(color[0]), unorm8(color[1]), unorm8(color[2]), unorm8(color[3])];
        if self.color_mask == [true; 4] {
            fb.color[i] = rgba;
        } else {
            let p = &mut fb.color[i];
            for c in 0..4 {
                if self.color_mask[c] {
                    p[c] = rgba[c];
                }
            }
        }
    }
}
