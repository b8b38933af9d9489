//! Light sources, materials and the light model: what `glLight`, `glMaterial`,
//! `glLightModel` and `glColorMaterial` set, with the GL defaults the lecture lists.

use super::enums::{ColorMaterialParam, Face};
use super::matrix::{M4, transform_point};

/// Number of lights (`GL_MAX_LIGHTS`).
pub const MAX_LIGHTS: usize = 8;

/// One light source, stored as GL stores it: position and spot direction in eye space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Whether `GL_LIGHTi` is enabled.
    pub enabled: bool,
    /// `GL_AMBIENT`
    pub ambient: [f32; 4],
    /// `GL_DIFFUSE`
    pub diffuse: [f32; 4],
    /// `GL_SPECULAR`
    pub specular: [f32; 4],
    /// `GL_POSITION`, transformed by the modelview matrix current at the call.
    pub eye_position: [f32; 4],
    /// `GL_SPOT_DIRECTION`, transformed by the modelview's upper 3×3 at the call.
    pub spot_direction: [f32; 3],
    /// `GL_SPOT_EXPONENT`
    pub spot_exponent: f32,
    /// `GL_SPOT_CUTOFF`
    pub spot_cutoff: f32,
    /// `GL_CONSTANT_ATTENUATION`, `GL_LINEAR_ATTENUATION`, `GL_QUADRATIC_ATTENUATION`
    pub attenuation: [f32; 3],
}

impl Light {
    /// GL's defaults; light 0 is white, the others black.
    pub fn default_for(index: usize) -> Self {
        let bright = if index == 0 { [1.0, 1.0, 1.0, 1.0] } else { [0.0, 0.0, 0.0, 1.0] };
        Light {
            enabled: false,
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: bright,
            specular: bright,
            eye_position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }

    /// `cos(cutoff)` as Mesa stores it (`cosf` of the double angle, negatives to 0).
    pub fn cos_cutoff(&self) -> f32 {
        if self.spot_cutoff == 180.0 {
            return 0.0;
        }
        let c = ((self.spot_cutoff as f64 * std::f64::consts::PI / 180.0) as f32).cos();
        if c < 0.0 { 0.0 } else { c }
    }

    /// A point (or spot) light rather than a directional one.
    pub fn is_positional(&self) -> bool {
        self.eye_position[3] != 0.0
    }

    /// A spot light (cutoff below 180°).
    pub fn is_spot(&self) -> bool {
        self.spot_cutoff != 180.0
    }

    /// Attenuation other than the trivial `1/(1 + 0 d + 0 d²)`.
    pub fn is_attenuated(&self) -> bool {
        self.attenuation != [1.0, 0.0, 0.0]
    }

    /// Set the position from object coordinates under `modelview`.
    pub fn set_position(&mut self, modelview: &M4, p: [f32; 4]) {
        self.eye_position = transform_point(modelview, p);
    }

    /// Set the spot direction from object coordinates under `modelview`.
    pub fn set_spot_direction(&mut self, m: &M4, d: [f32; 3]) {
        self.spot_direction = [
            d[0] * m[0] + d[1] * m[4] + d[2] * m[8],
            d[0] * m[1] + d[1] * m[5] + d[2] * m[9],
            d[0] * m[2] + d[1] * m[6] + d[2] * m[10],
        ];
    }
}

/// The material of one face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// `GL_AMBIENT`
    pub ambient: [f32; 4],
    /// `GL_DIFFUSE`
    pub diffuse: [f32; 4],
    /// `GL_SPECULAR`
    pub specular: [f32; 4],
    /// `GL_EMISSION`
    pub emission: [f32; 4],
    /// `GL_SHININESS`
    pub shininess: f32,
    /// `GL_COLOR_INDEXES` (stored only)
    pub color_indexes: [f32; 3],
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
            color_indexes: [0.0, 1.0, 1.0],
        }
    }
}

impl Material {
    /// Copy the colour `glColor` gives into what `GL_COLOR_MATERIAL` tracks.
    pub fn track_color(&mut self, which: ColorMaterialParam, color: [f32; 4]) {
        match which {
            ColorMaterialParam::Ambient => self.ambient = color,
            ColorMaterialParam::Diffuse => self.diffuse = color,
            ColorMaterialParam::Specular => self.specular = color,
            ColorMaterialParam::Emission => self.emission = color,
            ColorMaterialParam::AmbientAndDiffuse => {
                self.ambient = color;
                self.diffuse = color;
            }
        }
    }
}

/// Everything lighting needs besides the per-light state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    /// `GL_LIGHT_MODEL_AMBIENT`
    pub ambient: [f32; 4],
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`
    pub local_viewer: bool,
    /// `GL_LIGHT_MODEL_TWO_SIDE`
    pub two_side: bool,
    /// `GL_LIGHT_MODEL_COLOR_CONTROL` is `GL_SEPARATE_SPECULAR_COLOR`
    pub separate_specular: bool,
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel { ambient: [0.2, 0.2, 0.2, 1.0], local_viewer: false, two_side: false, separate_specular: false }
    }
}

/// The lighting state of a context.
#[derive(Clone, Debug, PartialEq)]
pub struct Lighting {
    /// `GL_LIGHTING`
    pub enabled: bool,
    /// The eight lights.
    pub lights: [Light; MAX_LIGHTS],
    /// Front and back materials.
    pub materials: [Material; 2],
    /// The light model.
    pub model: LightModel,
    /// `GL_COLOR_MATERIAL`
    pub color_material_enabled: bool,
    /// `glColorMaterial` face.
    pub color_material_face: Face,
    /// `glColorMaterial` parameter.
    pub color_material_param: ColorMaterialParam,
}

impl Default for Lighting {
    fn default() -> Self {
        Lighting {
            enabled: false,
            lights: std::array::from_fn(Light::default_for),
            materials: [Material::default(); 2],
            model: LightModel::default(),
            color_material_enabled: false,
            color_material_face: Face::FrontAndBack,
            color_material_param: ColorMaterialParam::AmbientAndDiffuse,
        }
    }
}

impl Lighting {
    /// Apply the current colour to the tracked material(s), as GL does while
    /// `GL_COLOR_MATERIAL` is on.
    pub fn apply_color_material(&mut self, color: [f32; 4]) {
        if !self.color_material_enabled {
            return;
        }
        let which = self.color_material_param;
        for side in faces(self.color_material_face) {
            self.materials[*side].track_color(which, color);
        }
    }
}

/// Material indices (0 front, 1 back) a face selector names.
pub fn faces(face: Face) -> &'static [usize] {
    match face {
        Face::Front => &[0],
        Face::Back => &[1],
        Face::FrontAndBack => &[0, 1],
    }
}
