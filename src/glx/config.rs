//! GLX visuals and framebuffer configurations: what gerel can draw into on a
//! screen, and the attribute matching of `glXChooseVisual` / `glXChooseFBConfig`.
//!
//! Every TrueColor visual of 15 bits or more can be drawn into (gerel renders
//! RGBA8 in memory and converts when presenting). Each visual gives sixteen
//! configurations: without and with 8 alpha bits, double- and
//! single-buffered, single-sample and 4× multisample, without and with a
//! 16-bit accumulation buffer, all with 24 depth and 8 stencil bits.

use super::xlib::XVisualInfo;
use std::ffi::c_int;

/// GLX attribute and value names (GL/glx.h).
#[allow(missing_docs)]
pub mod names {
    pub const GLX_USE_GL: i32 = 1;
    pub const GLX_BUFFER_SIZE: i32 = 2;
    pub const GLX_LEVEL: i32 = 3;
    pub const GLX_RGBA: i32 = 4;
    pub const GLX_DOUBLEBUFFER: i32 = 5;
    pub const GLX_STEREO: i32 = 6;
    pub const GLX_AUX_BUFFERS: i32 = 7;
    pub const GLX_RED_SIZE: i32 = 8;
    pub const GLX_GREEN_SIZE: i32 = 9;
    pub const GLX_BLUE_SIZE: i32 = 10;
    pub const GLX_ALPHA_SIZE: i32 = 11;
    pub const GLX_DEPTH_SIZE: i32 = 12;
    pub const GLX_STENCIL_SIZE: i32 = 13;
    pub const GLX_ACCUM_RED_SIZE: i32 = 14;
    pub const GLX_ACCUM_GREEN_SIZE: i32 = 15;
    pub const GLX_ACCUM_BLUE_SIZE: i32 = 16;
    pub const GLX_ACCUM_ALPHA_SIZE: i32 = 17;
    pub const GLX_CONFIG_CAVEAT: i32 = 0x20;
    pub const GLX_X_VISUAL_TYPE: i32 = 0x22;
    pub const GLX_TRANSPARENT_TYPE: i32 = 0x23;
    pub const GLX_TRANSPARENT_INDEX_VALUE: i32 = 0x24;
    pub const GLX_TRANSPARENT_RED_VALUE: i32 = 0x25;
    pub const GLX_TRANSPARENT_GREEN_VALUE: i32 = 0x26;
    pub const GLX_TRANSPARENT_BLUE_VALUE: i32 = 0x27;
    pub const GLX_TRANSPARENT_ALPHA_VALUE: i32 = 0x28;
    pub const GLX_DONT_CARE: i32 = -1;
    pub const GLX_NONE: i32 = 0x8000;
    pub const GLX_TRUE_COLOR: i32 = 0x8002;
    pub const GLX_VISUAL_ID: i32 = 0x800B;
    pub const GLX_SCREEN: i32 = 0x800C;
    pub const GLX_DRAWABLE_TYPE: i32 = 0x8010;
    pub const GLX_RENDER_TYPE: i32 = 0x8011;
    pub const GLX_X_RENDERABLE: i32 = 0x8012;
    pub const GLX_FBCONFIG_ID: i32 = 0x8013;
    pub const GLX_RGBA_TYPE: i32 = 0x8014;
    pub const GLX_MAX_PBUFFER_WIDTH: i32 = 0x8016;
    pub const GLX_MAX_PBUFFER_HEIGHT: i32 = 0x8017;
    pub const GLX_MAX_PBUFFER_PIXELS: i32 = 0x8018;
    pub const GLX_PRESERVED_CONTENTS: i32 = 0x801B;
    pub const GLX_LARGEST_PBUFFER: i32 = 0x801C;
    pub const GLX_WIDTH: i32 = 0x801D;
    pub const GLX_HEIGHT: i32 = 0x801E;
    pub const GLX_WINDOW_BIT: i32 = 1;
    pub const GLX_PIXMAP_BIT: i32 = 2;
    pub const GLX_RGBA_BIT: i32 = 1;
    pub const GLX_SAMPLE_BUFFERS: i32 = 100_000;
    pub const GLX_SAMPLES: i32 = 100_001;
    pub const GLX_BAD_SCREEN: i32 = 1;
    pub const GLX_BAD_ATTRIBUTE: i32 = 2;
    pub const GLX_BAD_VISUAL: i32 = 4;
    pub const GLX_BAD_VALUE: i32 = 6;
}
use names::*;

/// One framebuffer configuration (a `GLXFBConfig` points at one).
#[derive(Clone, Copy, Debug)]
pub struct Config {
    /// `GLX_FBCONFIG_ID`: 1, 2, … per screen.
    pub id: i32,
    /// The X visual it draws into.
    pub visual: XVisualInfo,
    /// Has a back buffer.
    pub double: bool,
    /// Samples per pixel of a multisample configuration, else 0.
    pub samples: u8,
    /// Has a 16-bit-a-channel accumulation buffer.
    pub accum: bool,
    /// Has 8 alpha bits; without them alpha reads as 1, as in Mesa's
    /// configurations without alpha, which its chooser ranks first when a
    /// request asks for no alpha (GLX 1.4 §3.3.3's "larger, or zero"
    /// colour sizes): what a `GLX_RGBA` program without `GLX_ALPHA_SIZE` gets.
    pub alpha: bool,
}

impl Config {
    fn channel_bits(mask: u64) -> i32 {
        mask.count_ones() as i32
    }

    /// Alpha bits (held in memory; what the X visual shows is RGB).
    fn alpha_bits(&self) -> i32 {
        if self.alpha { 8 } else { 0 }
    }

    /// The value of attribute `name`, or `None` for an unknown one.
    pub fn attribute(&self, name: i32) -> Option<i32> {
        let v = &self.visual;
        let (r, g, b) =
            (Self::channel_bits(v.red_mask), Self::channel_bits(v.green_mask), Self::channel_bits(v.blue_mask));
        Some(match name {
            GLX_USE_GL | GLX_RGBA | GLX_X_RENDERABLE => 1,
            GLX_BUFFER_SIZE => r + g + b + self.alpha_bits(),
            GLX_LEVEL | GLX_STEREO | GLX_AUX_BUFFERS => 0,
            GLX_DOUBLEBUFFER => self.double as i32,
            GLX_RED_SIZE => r,
            GLX_GREEN_SIZE => g,
            GLX_BLUE_SIZE => b,
            GLX_ALPHA_SIZE => self.alpha_bits(),
            GLX_DEPTH_SIZE => 24,
            GLX_STENCIL_SIZE => 8,
            GLX_ACCUM_RED_SIZE | GLX_ACCUM_GREEN_SIZE | GLX_ACCUM_BLUE_SIZE | GLX_ACCUM_ALPHA_SIZE => {
                if self.accum {
                    16
                } else {
                    0
                }
            }
            GLX_SAMPLE_BUFFERS => (self.samples > 0) as i32,
            GLX_SAMPLES => self.samples as i32,
            GLX_CONFIG_CAVEAT | GLX_TRANSPARENT_TYPE => GLX_NONE,
            GLX_TRANSPARENT_INDEX_VALUE
            | GLX_TRANSPARENT_RED_VALUE
            | GLX_TRANSPARENT_GREEN_VALUE
            | GLX_TRANSPARENT_BLUE_VALUE
            | GLX_TRANSPARENT_ALPHA_VALUE => 0,
            GLX_X_VISUAL_TYPE => GLX_TRUE_COLOR,
            GLX_VISUAL_ID => v.visualid as i32,
            GLX_SCREEN => v.screen,
            GLX_DRAWABLE_TYPE => GLX_WINDOW_BIT | GLX_PIXMAP_BIT,
            GLX_RENDER_TYPE => GLX_RGBA_BIT,
            GLX_FBCONFIG_ID => self.id,
            GLX_MAX_PBUFFER_WIDTH | GLX_MAX_PBUFFER_HEIGHT | GLX_MAX_PBUFFER_PIXELS => 0,
            _ => return None,
        })
    }
}

/// Samples per pixel of gerel's multisample configurations.
const MULTISAMPLE_SAMPLES: u8 = crate::raster::framebuffer::MULTISAMPLE_SAMPLES as u8;

/// The configurations of one screen, from its TrueColor visuals: without
/// alpha, without an accumulation buffer and single-sample first (what a
/// request that asks for none of them finds, as on Mesa),
/// double-buffered before single-buffered, in the server's visual order.
pub fn configs_for(visuals: &[XVisualInfo]) -> Vec<Config> {
    let mut out = Vec::with_capacity(visuals.len() * 16);
    for alpha in [false, true] {
        for accum in [false, true] {
            for samples in [0, MULTISAMPLE_SAMPLES] {
                for double in [true, false] {
                    for v in visuals {
                        out.push(Config { id: out.len() as i32 + 1, visual: *v, double, samples, accum, alpha });
                    }
                }
            }
        }
    }
    out
}

/// Attribute/value pairs of a `glXChooseFBConfig` list (or of
/// `glXChooseVisual`'s, where booleans stand alone), up to `None` (0).
///
/// # Safety
/// `list` is null or a list ended by 0, as GLX requires.
pub unsafe fn read_attributes(list: *const c_int, booleans_alone: bool) -> Vec<(i32, i32)> {
    let mut out = Vec::new();
    if list.is_null() {
        return out;
    }
    let mut i = 0;
    // SAFETY: the list is read up to its terminating 0 (capped to stay finite).
    unsafe {
        while i < 4096 {
            let name = *list.add(i);
            if name == 0 {
                break;
            }
            let stands_alone = booleans_alone && matches!(name, GLX_USE_GL | GLX_RGBA | GLX_DOUBLEBUFFER | GLX_STEREO);
            if stands_alone {
                out.push((name, 1));
                i += 1;
            } else {
                out.push((name, *list.add(i + 1)));
                i += 2;
            }
        }
    }
    out
}

/// Whether `config` satisfies every requested attribute: sizes are minimums,
/// the rest must match exactly; `GLX_DONT_CARE` matches anything.
/// `Err` names an attribute gerel does not know (`GLX_BAD_ATTRIBUTE`).
pub fn satisfies(config: &Config, wanted: &[(i32, i32)], fb_config_rules: bool) -> Result<bool, i32> {
    for &(name, value) in wanted {
        if value == GLX_DONT_CARE && fb_config_rules {
            continue;
        }
        let ok = match name {
            GLX_BUFFER_SIZE | GLX_RED_SIZE | GLX_GREEN_SIZE | GLX_BLUE_SIZE | GLX_ALPHA_SIZE | GLX_DEPTH_SIZE
            | GLX_STENCIL_SIZE | GLX_ACCUM_RED_SIZE | GLX_ACCUM_GREEN_SIZE | GLX_ACCUM_BLUE_SIZE
            | GLX_ACCUM_ALPHA_SIZE | GLX_AUX_BUFFERS | GLX_SAMPLE_BUFFERS | GLX_SAMPLES => {
                config.attribute(name).is_some_and(|have| have >= value)
            }
            GLX_DRAWABLE_TYPE | GLX_RENDER_TYPE => config.attribute(name).is_some_and(|have| have & value == value),
            GLX_FBCONFIG_ID | GLX_VISUAL_ID | GLX_X_VISUAL_TYPE | GLX_CONFIG_CAVEAT | GLX_TRANSPARENT_TYPE => {
                config.attribute(name) == Some(value)
            }
            // glXChooseVisual's booleans: present means "required".
            GLX_USE_GL | GLX_RGBA if !fb_config_rules => true,
            GLX_X_RENDERABLE => value == 0 || config.attribute(name) == Some(1),
            GLX_DOUBLEBUFFER | GLX_STEREO | GLX_LEVEL => config.attribute(name) == Some(value),
            GLX_TRANSPARENT_INDEX_VALUE
            | GLX_TRANSPARENT_RED_VALUE
            | GLX_TRANSPARENT_GREEN_VALUE
            | GLX_TRANSPARENT_BLUE_VALUE
            | GLX_TRANSPARENT_ALPHA_VALUE
            | GLX_MAX_PBUFFER_WIDTH
            | GLX_MAX_PBUFFER_HEIGHT
            | GLX_MAX_PBUFFER_PIXELS => true,
            _ => return Err(name),
        };
        if !ok {
            return Ok(false);
        }
    }
    Ok(true)
}

/// `glXChooseVisual`'s request: single-buffered unless `GLX_DOUBLEBUFFER` is
/// given. Without `GLX_RGBA` GLX would ask for colour index, which gerel does
/// not have; like Mesa's libGL (whose chooser then leaves the render type
/// unconstrained) it answers with an RGBA visual.
pub fn visual_request(attrs: &[(i32, i32)]) -> Vec<(i32, i32)> {
    let mut request = attrs.to_vec();
    if !attrs.iter().any(|&(n, _)| n == GLX_DOUBLEBUFFER) {
        request.push((GLX_DOUBLEBUFFER, 0));
    }
    request
}

#[cfg(test)]
mod tests {
    use super::*;

    fn visual(depth: i32) -> XVisualInfo {
        XVisualInfo {
            visual: std::ptr::null_mut(),
            visualid: 0x21,
            screen: 0,
            depth,
            class: 4,
            red_mask: 0xff0000,
            green_mask: 0xff00,
            blue_mask: 0xff,
            colormap_size: 256,
            bits_per_rgb: 8,
        }
    }

    #[test]
    fn choose_visual_lists_parse_booleans_alone() {
        let list = [GLX_RGBA, GLX_RED_SIZE, 1, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 1, 0];
        let attrs = unsafe { read_attributes(list.as_ptr(), true) };
        assert_eq!(attrs, vec![(GLX_RGBA, 1), (GLX_RED_SIZE, 1), (GLX_DOUBLEBUFFER, 1), (GLX_DEPTH_SIZE, 1)]);
        let request = visual_request(&attrs);
        let configs = configs_for(&[visual(24)]);
        let fits: Vec<bool> = configs.iter().map(|c| satisfies(c, &request, false).unwrap()).collect();
        assert_eq!(fits, [true, false].repeat(8)); // the double-buffered ones, without and with alpha
        assert!(!configs[0].alpha && configs[8].alpha); // those without alpha first, as Mesa ranks them
        let multisample = visual_request(&[(GLX_RGBA, 1), (GLX_SAMPLE_BUFFERS, 1), (GLX_SAMPLES, 2)]);
        let fits: Vec<bool> = configs.iter().map(|c| satisfies(c, &multisample, false).unwrap()).collect();
        assert_eq!(fits, [false, false, false, true].repeat(4)); // single-buffered, 4 samples
        assert_eq!(configs[3].attribute(GLX_SAMPLES), Some(4));
    }

    #[test]
    fn unmet_and_unknown_requests() {
        let c = configs_for(&[visual(24)])[0];
        assert_eq!(satisfies(&c, &[(GLX_ALPHA_SIZE, 1)], true), Ok(false)); // the first have none
        assert_eq!(c.attribute(GLX_BUFFER_SIZE), Some(24));
        let with_alpha = configs_for(&[visual(24)])[8];
        assert_eq!(satisfies(&with_alpha, &[(GLX_ALPHA_SIZE, 8)], true), Ok(true)); // alpha in memory
        assert_eq!(with_alpha.attribute(GLX_BUFFER_SIZE), Some(32));
        assert_eq!(satisfies(&with_alpha, &[(GLX_ALPHA_SIZE, 9)], true), Ok(false));
        assert_eq!(satisfies(&c, &[(GLX_STEREO, 1)], true), Ok(false));
        assert_eq!(satisfies(&c, &[(GLX_ACCUM_RED_SIZE, 1)], true), Ok(false));
        let with_accum = configs_for(&[visual(24)])[4];
        assert_eq!(satisfies(&with_accum, &[(GLX_ACCUM_RED_SIZE, 16)], true), Ok(true));
        assert_eq!(satisfies(&c, &[(GLX_DOUBLEBUFFER, GLX_DONT_CARE)], true), Ok(true));
        assert_eq!(satisfies(&c, &[(0x7777, 1)], true), Err(0x7777));
    }
}
