//! Texture objects and their images, the per-unit texture state that
//! `glTexEnv`, `glTexGen` and `glEnable(GL_TEXTURE_2D)` set, and what a draw
//! needs to sample them.
//!
//! Images are kept as RGBA8 texels already expanded to the value GL reads from
//! their base format (luminance `L` as `(L, L, L, 1)`, alpha `A` as
//! `(0, 0, 0, A)`, ...), as llvmpipe's 8-bit formats with their sampler-view
//! swizzle give them; the base format is kept for the texture environment.

pub mod env;
pub mod sample;
pub mod stage;
pub mod unpack;

use crate::consts::*;
use std::collections::HashMap;
use std::sync::Arc;

/// Texture units (`GL_MAX_TEXTURE_UNITS`).
pub const MAX_TEXTURE_UNITS: usize = 4;
/// Mipmap levels of a texture of the largest size (`GL_MAX_TEXTURE_SIZE` = 2^(levels-1)).
pub const MAX_TEXTURE_LEVELS: usize = 13;
/// `GL_MAX_TEXTURE_SIZE`.
pub const MAX_TEXTURE_SIZE: i32 = 1 << (MAX_TEXTURE_LEVELS - 1);
/// `GL_MAX_3D_TEXTURE_SIZE`: 256³ RGBA8 texels are 64 MiB (llvmpipe allows
/// 2048, whose 32 GiB no test machine holds).
pub const MAX_3D_TEXTURE_SIZE: i32 = 256;

/// The texture targets gerel samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    /// `GL_TEXTURE_1D`
    Texture1D,
    /// `GL_TEXTURE_2D`
    Texture2D,
    /// `GL_TEXTURE_CUBE_MAP`: six square faces.
    CubeMap,
    /// `GL_TEXTURE_3D`: slices of 2D images.
    Texture3D,
    /// `GL_TEXTURE_RECTANGLE` (GL_ARB_texture_rectangle): one 2D image of
    /// any size, addressed in texels, not mipmapped, clamped.
    Rectangle,
}

/// The faces of a cube map (`GL_TEXTURE_CUBE_MAP_POSITIVE_X` + k, as gallium numbers them).
pub const CUBE_FACES: usize = 6;

impl Target {
    /// The target of a `GLenum`, if it is one.
    pub fn from_gl(e: u32) -> Option<Target> {
        match e {
            GL_TEXTURE_1D => Some(Target::Texture1D),
            GL_TEXTURE_2D => Some(Target::Texture2D),
            GL_TEXTURE_CUBE_MAP => Some(Target::CubeMap),
            GL_TEXTURE_3D => Some(Target::Texture3D),
            GL_TEXTURE_RECTANGLE => Some(Target::Rectangle),
            _ => None,
        }
    }
    /// Index into per-target arrays (and of `Capability::Texture`).
    pub fn index(self) -> usize {
        match self {
            Target::Texture2D => 0,
            Target::Texture1D => 1,
            Target::CubeMap => 2,
            Target::Texture3D => 3,
            Target::Rectangle => 4,
        }
    }
    /// Coordinates it is addressed with (s; s, t; s, t, r); a cube map's
    /// faces are 2D.
    pub fn dims(self) -> usize {
        match self {
            Target::Texture1D => 1,
            Target::Texture2D | Target::CubeMap | Target::Rectangle => 2,
            Target::Texture3D => 3,
        }
    }
    /// Per-target arrays' length.
    pub(crate) const COUNT: usize = 5;
    /// All targets, in GL's precedence (cube map, 3D, rectangle, 2D, 1D).
    pub const ALL: [Target; 5] =
        [Target::CubeMap, Target::Texture3D, Target::Rectangle, Target::Texture2D, Target::Texture1D];
    /// The sampling parameters an object of this target starts with: a
    /// rectangle's are linear and clamped to the edge.
    pub fn initial_params(self) -> SamplerParams {
        let p = SamplerParams::default();
        match self {
            Target::Rectangle => SamplerParams { min_filter: Filter::Linear, wrap: [Wrap::ClampToEdge; 3], ..p },
            _ => p,
        }
    }
}

/// The base internal format: which components an image has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseFormat {
    /// `GL_ALPHA`
    Alpha,
    /// `GL_LUMINANCE`
    Luminance,
    /// `GL_LUMINANCE_ALPHA`
    LuminanceAlpha,
    /// `GL_INTENSITY`
    Intensity,
    /// `GL_RGB`
    Rgb,
    /// `GL_RGBA`
    Rgba,
    /// `GL_DEPTH_COMPONENT`, with the bits of the format llvmpipe stores it
    /// in (`Z16`, `Z24X8`, `Z32`).
    Depth(u8),
    /// `GL_RED` (GL_ARB_texture_rg).
    Red,
    /// `GL_RG` (GL_ARB_texture_rg).
    Rg,
}

impl BaseFormat {
    /// The base format of an internal format `glTexImage` accepts.
    pub fn of_internal(internal: i32) -> Option<BaseFormat> {
        Some(match internal as u32 {
            GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_ALPHA12 | GL_ALPHA16 => BaseFormat::Alpha,
            1 | GL_LUMINANCE | GL_LUMINANCE4 | GL_LUMINANCE8 | GL_LUMINANCE12 | GL_LUMINANCE16 => BaseFormat::Luminance,
            2
            | GL_LUMINANCE_ALPHA
            | GL_LUMINANCE4_ALPHA4
            | GL_LUMINANCE6_ALPHA2
            | GL_LUMINANCE8_ALPHA8
            | GL_LUMINANCE12_ALPHA4
            | GL_LUMINANCE12_ALPHA12
            | GL_LUMINANCE16_ALPHA16 => BaseFormat::LuminanceAlpha,
            GL_INTENSITY | GL_INTENSITY4 | GL_INTENSITY8 | GL_INTENSITY12 | GL_INTENSITY16 => BaseFormat::Intensity,
            3 | GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12 | GL_RGB16 => BaseFormat::Rgb,
            4 | GL_RGBA | GL_RGBA2 | GL_RGBA4 | GL_RGB5_A1 | GL_RGBA8 | GL_RGB10_A2 | GL_RGBA12 | GL_RGBA16 => {
                BaseFormat::Rgba
            }
            // GL 1.3's generic compressed formats: an implementation may keep
            // them uncompressed (GL_TEXTURE_COMPRESSED stays false), as gerel does.
            GL_COMPRESSED_ALPHA => BaseFormat::Alpha,
            GL_COMPRESSED_LUMINANCE => BaseFormat::Luminance,
            GL_COMPRESSED_LUMINANCE_ALPHA => BaseFormat::LuminanceAlpha,
            GL_COMPRESSED_INTENSITY => BaseFormat::Intensity,
            GL_COMPRESSED_RGB => BaseFormat::Rgb,
            GL_COMPRESSED_RGBA => BaseFormat::Rgba,
            GL_COMPRESSED_RED => BaseFormat::Red,
            GL_COMPRESSED_RG => BaseFormat::Rg,
            GL_DEPTH_COMPONENT16 => BaseFormat::Depth(16),
            // GL_EXT_packed_depth_stencil's formats sample as their depth (the
            // stencil values are not kept: textures do not sample them).
            GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT24 | GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 => BaseFormat::Depth(24),
            GL_DEPTH_COMPONENT32 => BaseFormat::Depth(32),
            GL_DEPTH_COMPONENT32F | GL_DEPTH32F_STENCIL8 => BaseFormat::Depth(DEPTH_FLOAT32),
            GL_RED | GL_R8 | GL_R16 => BaseFormat::Red,
            GL_RG | GL_RG8 | GL_RG16 => BaseFormat::Rg,
            _ => return None,
        })
    }
    /// The `GLenum` of the base format.
    pub fn to_gl(self) -> u32 {
        match self {
            BaseFormat::Alpha => GL_ALPHA,
            BaseFormat::Luminance => GL_LUMINANCE,
            BaseFormat::LuminanceAlpha => GL_LUMINANCE_ALPHA,
            BaseFormat::Intensity => GL_INTENSITY,
            BaseFormat::Rgb => GL_RGB,
            BaseFormat::Rgba => GL_RGBA,
            BaseFormat::Depth(_) => GL_DEPTH_COMPONENT,
            BaseFormat::Red => GL_RED,
            BaseFormat::Rg => GL_RG,
        }
    }
    /// RGBA as GL reads a texel of this format from its stored components
    /// (`c` holds R, G, B, A, with luminance or intensity in R).
    pub fn expand(self, c: [u8; 4]) -> [u8; 4] {
        match self {
            BaseFormat::Alpha => [0, 0, 0, c[3]],
            BaseFormat::Luminance => [c[0], c[0], c[0], 255],
            BaseFormat::LuminanceAlpha => [c[0], c[0], c[0], c[3]],
            BaseFormat::Intensity => [c[0]; 4],
            BaseFormat::Rgb => [c[0], c[1], c[2], 255],
            BaseFormat::Rgba | BaseFormat::Depth(_) => c,
            BaseFormat::Red => [c[0], 0, 0, 255],
            BaseFormat::Rg => [c[0], c[1], 0, 255],
        }
    }
    /// The colour channels an image of this format holds when drawn into
    /// (luminance and intensity take red).
    pub fn stored_channels(self) -> [bool; 4] {
        match self {
            BaseFormat::Rgb => [true, true, true, false],
            BaseFormat::Red | BaseFormat::Luminance | BaseFormat::Intensity => [true, false, false, false],
            BaseFormat::Rg => [true, true, false, false],
            BaseFormat::Alpha => [false, false, false, true],
            BaseFormat::LuminanceAlpha => [true, false, false, true],
            BaseFormat::Rgba | BaseFormat::Depth(_) => [true; 4],
        }
    }
    /// A texel of this format as a framebuffer drawing into the image holds
    /// it, and as reading the framebuffer finds it: the channels the format
    /// has (luminance and intensity in red), 0 for the others, alpha 1.
    pub fn as_drawn(self, texel: [u8; 4]) -> [u8; 4] {
        let c = self.expand(texel);
        match self {
            BaseFormat::Luminance | BaseFormat::Intensity => [c[0], 0, 0, 255],
            BaseFormat::LuminanceAlpha => [c[0], 0, 0, c[3]],
            _ => c,
        }
    }
    /// Bits per component `glGetTexLevelParameter` reports: (R, G, B, A, L, I).
    pub fn sizes(self) -> [i32; 6] {
        match self {
            BaseFormat::Alpha => [0, 0, 0, 8, 0, 0],
            BaseFormat::Luminance => [0, 0, 0, 0, 8, 0],
            BaseFormat::LuminanceAlpha => [0, 0, 0, 8, 8, 0],
            BaseFormat::Intensity => [0, 0, 0, 0, 0, 8],
            BaseFormat::Rgb => [8, 8, 8, 0, 0, 0],
            BaseFormat::Rgba => [8, 8, 8, 8, 0, 0],
            BaseFormat::Depth(_) => [0; 6],
            BaseFormat::Red => [8, 0, 0, 0, 0, 0],
            BaseFormat::Rg => [8, 8, 0, 0, 0, 0],
        }
    }
}

/// The depth "bits" of a 32-bit float depth format (GL_ARB_depth_buffer_float):
/// its values are kept as they are, not quantized.
pub const DEPTH_FLOAT32: u8 = u8::MAX;

/// The size GL reports for depth of `bits` (32 for a float format).
pub fn depth_size(bits: u8) -> i32 {
    if bits == DEPTH_FLOAT32 { 32 } else { bits as i32 }
}

/// One mipmap level.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width in texels (border stripped, as Mesa strips it for gallium).
    pub width: usize,
    /// Height in texels (1 for 1D).
    pub height: usize,
    /// Depth in texels, the number of slices (`GL_TEXTURE_DEPTH`; 1 but for 3D).
    pub slices: usize,
    /// The internal format as the application gave it (`GL_TEXTURE_INTERNAL_FORMAT`).
    pub internal_format: i32,
    /// Its base format.
    pub base: BaseFormat,
    /// The border width given (0 or 1) — the border itself is dropped.
    pub border: i32,
    /// Texels, row by row from the bottom (t = 0), slice after slice (r = 0
    /// first), expanded to RGBA (for a depth image, its depth in 8 bits as
    /// luminance).
    pub texels: Vec<[u8; 4]>,
    /// A depth image's values as the sampler reads them (empty for colour).
    pub depth: Vec<f32>,
}

/// `GL_TEXTURE_MIN_FILTER` / `GL_TEXTURE_MAG_FILTER` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    /// `GL_NEAREST`
    Nearest,
    /// `GL_LINEAR`
    Linear,
    /// `GL_NEAREST_MIPMAP_NEAREST`
    NearestMipmapNearest,
    /// `GL_LINEAR_MIPMAP_NEAREST`
    LinearMipmapNearest,
    /// `GL_NEAREST_MIPMAP_LINEAR`
    NearestMipmapLinear,
    /// `GL_LINEAR_MIPMAP_LINEAR`
    LinearMipmapLinear,
}

impl Filter {
    /// The filter of a `GLenum`.
    pub fn from_gl(e: u32) -> Option<Filter> {
        Some(match e {
            GL_NEAREST => Filter::Nearest,
            GL_LINEAR => Filter::Linear,
            GL_NEAREST_MIPMAP_NEAREST => Filter::NearestMipmapNearest,
            GL_LINEAR_MIPMAP_NEAREST => Filter::LinearMipmapNearest,
            GL_NEAREST_MIPMAP_LINEAR => Filter::NearestMipmapLinear,
            GL_LINEAR_MIPMAP_LINEAR => Filter::LinearMipmapLinear,
            _ => return None,
        })
    }
    /// The `GLenum`.
    pub fn to_gl(self) -> u32 {
        match self {
            Filter::Nearest => GL_NEAREST,
            Filter::Linear => GL_LINEAR,
            Filter::NearestMipmapNearest => GL_NEAREST_MIPMAP_NEAREST,
            Filter::LinearMipmapNearest => GL_LINEAR_MIPMAP_NEAREST,
            Filter::NearestMipmapLinear => GL_NEAREST_MIPMAP_LINEAR,
            Filter::LinearMipmapLinear => GL_LINEAR_MIPMAP_LINEAR,
        }
    }
    /// Whether texels within a level are blended (the image filter is linear).
    pub fn image_linear(self) -> bool {
        matches!(self, Filter::Linear | Filter::LinearMipmapNearest | Filter::LinearMipmapLinear)
    }
    /// How levels are chosen.
    pub fn mip(self) -> MipFilter {
        match self {
            Filter::Nearest | Filter::Linear => MipFilter::None,
            Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => MipFilter::Nearest,
            Filter::NearestMipmapLinear | Filter::LinearMipmapLinear => MipFilter::Linear,
        }
    }
}

/// Level selection of a minification filter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MipFilter {
    /// Base level only.
    None,
    /// The nearest level.
    Nearest,
    /// Blend of the two nearest levels.
    Linear,
}

/// `GL_TEXTURE_WRAP_*` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrap {
    /// `GL_REPEAT`
    Repeat,
    /// `GL_CLAMP`
    Clamp,
    /// `GL_CLAMP_TO_EDGE`
    ClampToEdge,
    /// `GL_CLAMP_TO_BORDER`
    ClampToBorder,
    /// `GL_MIRRORED_REPEAT`
    MirroredRepeat,
}

impl Wrap {
    /// The wrap mode of a `GLenum`.
    pub fn from_gl(e: u32) -> Option<Wrap> {
        Some(match e {
            GL_REPEAT => Wrap::Repeat,
            GL_CLAMP => Wrap::Clamp,
            GL_CLAMP_TO_EDGE => Wrap::ClampToEdge,
            GL_CLAMP_TO_BORDER => Wrap::ClampToBorder,
            GL_MIRRORED_REPEAT => Wrap::MirroredRepeat,
            _ => return None,
        })
    }
    /// The `GLenum`.
    pub fn to_gl(self) -> u32 {
        match self {
            Wrap::Repeat => GL_REPEAT,
            Wrap::Clamp => GL_CLAMP,
            Wrap::ClampToEdge => GL_CLAMP_TO_EDGE,
            Wrap::ClampToBorder => GL_CLAMP_TO_BORDER,
            Wrap::MirroredRepeat => GL_MIRRORED_REPEAT,
        }
    }
}

/// The sampling parameters of a texture object (`glTexParameter`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SamplerParams {
    /// `GL_TEXTURE_MIN_FILTER`
    pub min_filter: Filter,
    /// `GL_TEXTURE_MAG_FILTER` (`Nearest` or `Linear`)
    pub mag_filter: Filter,
    /// `GL_TEXTURE_WRAP_S`, `_T`, `_R` (r is kept for 3D textures to come).
    pub wrap: [Wrap; 3],
    /// `GL_TEXTURE_BORDER_COLOR`
    pub border_color: [f32; 4],
    /// `GL_TEXTURE_MIN_LOD`, `GL_TEXTURE_MAX_LOD`.
    pub lod_range: [f32; 2],
    /// `GL_TEXTURE_BASE_LEVEL`, `GL_TEXTURE_MAX_LEVEL`.
    pub levels: [i32; 2],
    /// `GL_TEXTURE_LOD_BIAS` (of the object, GL 1.4).
    pub lod_bias: f32,
    /// `GL_TEXTURE_PRIORITY`
    pub priority: f32,
    /// `GL_GENERATE_MIPMAP`
    pub generate_mipmap: bool,
    /// `GL_TEXTURE_COMPARE_MODE` is `GL_COMPARE_R_TO_TEXTURE`: depth textures
    /// return the comparison of r with the texel.
    pub compare: bool,
    /// `GL_TEXTURE_COMPARE_FUNC`.
    pub compare_func: crate::state::enums::CompareFunc,
    /// `GL_DEPTH_TEXTURE_MODE`: how a depth value reads (luminance, intensity, alpha).
    pub depth_mode: BaseFormat,
    /// `GL_TEXTURE_SWIZZLE_R/G/B/A` (GL_EXT_texture_swizzle): what each
    /// channel of a sample reads.
    pub swizzle: [Swizzle; 4],
}

/// One channel's source under `GL_TEXTURE_SWIZZLE_*`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Swizzle {
    /// The sample's red, green, blue or alpha (0–3).
    Channel(u8),
    /// `GL_ZERO`
    Zero,
    /// `GL_ONE`
    One,
}

impl Swizzle {
    /// The identity: red, green, blue, alpha.
    pub const IDENTITY: [Swizzle; 4] =
        [Swizzle::Channel(0), Swizzle::Channel(1), Swizzle::Channel(2), Swizzle::Channel(3)];
    /// The source a `GLenum` names.
    pub fn from_gl(e: u32) -> Option<Swizzle> {
        Some(match e {
            GL_RED => Swizzle::Channel(0),
            GL_GREEN => Swizzle::Channel(1),
            GL_BLUE => Swizzle::Channel(2),
            GL_ALPHA => Swizzle::Channel(3),
            GL_ZERO => Swizzle::Zero,
            GL_ONE => Swizzle::One,
            _ => return None,
        })
    }
    /// Its `GLenum`.
    pub fn to_gl(self) -> u32 {
        match self {
            Swizzle::Channel(c) => [GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA][c as usize & 3],
            Swizzle::Zero => GL_ZERO,
            Swizzle::One => GL_ONE,
        }
    }
    /// Apply a swizzle to an RGBA sample.
    pub fn apply(swizzle: &[Swizzle; 4], c: [f32; 4]) -> [f32; 4] {
        swizzle.map(|s| match s {
            Swizzle::Channel(k) => c[k as usize & 3],
            Swizzle::Zero => 0.0,
            Swizzle::One => 1.0,
        })
    }
}

impl Default for SamplerParams {
    fn default() -> Self {
        SamplerParams {
            min_filter: Filter::NearestMipmapLinear,
            mag_filter: Filter::Linear,
            wrap: [Wrap::Repeat; 3],
            border_color: [0.0; 4],
            lod_range: [-1000.0, 1000.0],
            levels: [0, 1000],
            lod_bias: 0.0,
            priority: 1.0,
            generate_mipmap: false,
            compare: false,
            compare_func: crate::state::enums::CompareFunc::Lequal,
            depth_mode: BaseFormat::Luminance,
            swizzle: Swizzle::IDENTITY,
        }
    }
}

/// A texture object: its images and sampling parameters.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TextureObject {
    /// The target it was first bound to (`None` until then).
    pub target: Option<Target>,
    /// Mipmap levels, level 0 first.
    pub levels: Vec<Option<Image>>,
    /// `glTexParameter` state.
    pub params: SamplerParams,
}

impl TextureObject {
    /// Level `i`, if it has an image.
    pub fn level(&self, i: usize) -> Option<&Image> {
        self.levels.get(i).and_then(|l| l.as_ref())
    }

    /// Put `image` at `level`.
    pub fn set_level(&mut self, level: usize, image: Image) {
        if self.levels.len() <= level {
            self.levels.resize(level + 1, None);
        }
        self.levels[level] = Some(image);
    }

    /// The slot of (face, level) in `levels`: a cube map's faces follow one
    /// another, `MAX_TEXTURE_LEVELS` apart; other targets have face 0 only.
    pub fn slot(face: usize, level: usize) -> usize {
        face * MAX_TEXTURE_LEVELS + level
    }

    /// The levels a draw samples, base first, when the texture is complete
    /// for its filters (GL 1.5 §3.8.10) — for a cube map every face, square
    /// and alike; `None` when it is not.
    pub fn complete_levels(&self, target: Target) -> Option<std::ops::RangeInclusive<usize>> {
        let p = &self.params;
        let base = p.levels[0].max(0) as usize;
        let img = self.level(base)?;
        if img.width == 0 || img.height == 0 || img.slices == 0 {
            return None;
        }
        let top = if p.min_filter.mip() == MipFilter::None {
            base
        } else {
            let largest = img.width.max(if target == Target::Texture1D { 1 } else { img.height }).max(img.slices);
            let log2 = usize::BITS - 1 - largest.leading_zeros();
            (base + log2 as usize).min(p.levels[1].max(0) as usize)
        };
        if top < base {
            return None;
        }
        let faces = if target == Target::CubeMap { CUBE_FACES } else { 1 };
        if target == Target::CubeMap && img.width != img.height {
            return None;
        }
        for face in 0..faces {
            let (mut w, mut h, mut d) = (img.width, img.height, img.slices);
            for l in base..=top {
                if l > base {
                    (w, h, d) = ((w / 2).max(1), (h / 2).max(1), (d / 2).max(1));
                }
                match self.level(Self::slot(face, l)) {
                    Some(i)
                        if i.width == w
                            && i.height == h
                            && i.slices == d
                            && i.internal_format == img.internal_format => {}
                    _ => return None,
                }
            }
        }
        Some(base..=top)
    }
}

/// `glBindTexture` of a name that belongs to another target (`GL_INVALID_OPERATION`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WrongTarget;

/// The texture namespace: objects by name, name 0 being each target's default.
#[derive(Clone, Debug, Default)]
pub struct Textures {
    objects: HashMap<u32, Arc<TextureObject>>,
    /// The largest name generated or bound so far.
    largest_name: u32,
    /// The default textures (name 0), by target index.
    defaults: [Arc<TextureObject>; Target::COUNT],
    /// `GL_PROXY_TEXTURE_2D`, `_1D` and `_CUBE_MAP`: image sizes and formats only.
    pub proxies: [TextureObject; Target::COUNT],
}

impl Textures {
    /// Reserve `n` unused names: after the largest name ever used, as Mesa's
    /// texture namespace hands them out (it reuses none while names remain).
    /// Nothing is kept per name until it is bound (a set of the names
    /// generated had taken 3.4 s and 280 MB for 2²⁴ of them).
    pub fn generate(&mut self, n: usize) -> Vec<u32> {
        let first = self.largest_name.saturating_add(1);
        let names: Vec<u32> = (first..first.saturating_add(n as u32)).collect();
        self.largest_name = names.last().copied().unwrap_or(self.largest_name);
        names
    }

    /// The object named `name` for `target` (0: the default one), created on
    /// first bind; `Err` if the name already belongs to another target.
    pub fn bind(&mut self, target: Target, name: u32) -> Result<Arc<TextureObject>, WrongTarget> {
        if name == 0 {
            let d = &mut self.defaults[target.index()];
            if d.target.is_none() {
                let o = Arc::make_mut(d);
                o.target = Some(target);
                o.params = target.initial_params();
            }
            return Ok(d.clone());
        }
        self.largest_name = self.largest_name.max(name);
        let obj = self.objects.entry(name).or_insert_with(|| Arc::new(TextureObject::default()));
        match obj.target {
            Some(t) if t != target => return Err(WrongTarget),
            Some(_) => {}
            None => {
                let o = Arc::make_mut(obj);
                o.target = Some(target);
                o.params = target.initial_params();
            }
        }
        Ok(obj.clone())
    }

    /// Forget `name` (it becomes free again).
    pub fn delete(&mut self, name: u32) -> bool {
        name != 0 && self.objects.remove(&name).is_some()
    }

    /// `glIsTexture`: a name that has been bound and not deleted.
    pub fn is_texture(&self, name: u32) -> bool {
        self.objects.contains_key(&name)
    }

    /// The object bound under `name` for `target`.
    pub fn get(&self, target: Target, name: u32) -> Option<&Arc<TextureObject>> {
        if name == 0 { Some(&self.defaults[target.index()]) } else { self.objects.get(&name) }
    }

    /// The object to modify for `target` / `name`.
    pub fn get_mut(&mut self, target: Target, name: u32) -> Option<&mut TextureObject> {
        let arc = if name == 0 { Some(&mut self.defaults[target.index()]) } else { self.objects.get_mut(&name) }?;
        Some(Arc::make_mut(arc))
    }
}

/// `glTexGen` state of one coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGen {
    /// `GL_TEXTURE_GEN_S` ... enabled.
    pub enabled: bool,
    /// `GL_TEXTURE_GEN_MODE`
    pub mode: TexGenMode,
    /// `GL_OBJECT_PLANE`
    pub object_plane: [f32; 4],
    /// `GL_EYE_PLANE`, in eye space (transformed at specification).
    pub eye_plane: [f32; 4],
}

/// `GL_TEXTURE_GEN_MODE` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TexGenMode {
    /// `GL_OBJECT_LINEAR`
    ObjectLinear,
    /// `GL_EYE_LINEAR`
    EyeLinear,
    /// `GL_SPHERE_MAP`
    SphereMap,
    /// `GL_NORMAL_MAP`
    NormalMap,
    /// `GL_REFLECTION_MAP`
    ReflectionMap,
}

impl TexGenMode {
    /// The mode of a `GLenum`.
    pub fn from_gl(e: u32) -> Option<TexGenMode> {
        Some(match e {
            GL_OBJECT_LINEAR => TexGenMode::ObjectLinear,
            GL_EYE_LINEAR => TexGenMode::EyeLinear,
            GL_SPHERE_MAP => TexGenMode::SphereMap,
            GL_NORMAL_MAP => TexGenMode::NormalMap,
            GL_REFLECTION_MAP => TexGenMode::ReflectionMap,
            _ => return None,
        })
    }
    /// The `GLenum`.
    pub fn to_gl(self) -> u32 {
        match self {
            TexGenMode::ObjectLinear => GL_OBJECT_LINEAR,
            TexGenMode::EyeLinear => GL_EYE_LINEAR,
            TexGenMode::SphereMap => GL_SPHERE_MAP,
            TexGenMode::NormalMap => GL_NORMAL_MAP,
            TexGenMode::ReflectionMap => GL_REFLECTION_MAP,
        }
    }
}

/// One texture unit's state (what `GL_TEXTURE_BIT` saves, with the bindings).
#[derive(Clone, Debug, PartialEq)]
pub struct TextureUnit {
    /// `glEnable(GL_TEXTURE_2D)`, `_1D`, `_CUBE_MAP`, by target index.
    pub enabled: [bool; Target::COUNT],
    /// Bound names, by target index.
    pub bound: [u32; Target::COUNT],
    /// `glTexEnv` state.
    pub env: env::TexEnv,
    /// `glTexGen` for s, t, r, q.
    pub texgen: [TexGen; 4],
}

impl Default for TextureUnit {
    fn default() -> Self {
        let plane = |i: usize| std::array::from_fn(|k| if k == i { 1.0 } else { 0.0 });
        TextureUnit {
            enabled: [false; Target::COUNT],
            bound: [0; Target::COUNT],
            env: env::TexEnv::default(),
            texgen: std::array::from_fn(|i| {
                let p = if i < 2 { plane(i) } else { [0.0; 4] };
                TexGen { enabled: false, mode: TexGenMode::EyeLinear, object_plane: p, eye_plane: p }
            }),
        }
    }
}

/// The texture state of the context.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureState {
    /// `glActiveTexture`
    pub active: usize,
    /// `glClientActiveTexture`
    pub client_active: usize,
    /// The units.
    pub units: [TextureUnit; MAX_TEXTURE_UNITS],
}

impl Default for TextureState {
    fn default() -> Self {
        TextureState { active: 0, client_active: 0, units: std::array::from_fn(|_| TextureUnit::default()) }
    }
}

impl TextureState {
    /// The active unit.
    pub fn unit(&self) -> &TextureUnit {
        &self.units[self.active]
    }
    /// The active unit, to change.
    pub fn unit_mut(&mut self) -> &mut TextureUnit {
        &mut self.units[self.active]
    }
}
