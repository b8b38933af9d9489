//! What GL 1.4 added to a vertex: the secondary colour (`glSecondaryColor`,
//! added under `GL_COLOR_SUM`), the fog coordinate (`glFogCoord`, used under
//! `GL_FOG_COORDINATE_SOURCE = GL_FOG_COORDINATE`), and the point parameters
//! that size a point by its distance (`glPointParameter`).

use super::Context;
use crate::consts::*;
use crate::list::Command;
use crate::state::error::GlError;

impl Context {
    /// `glSecondaryColor3f` (the other forms convert first, as `glColor`'s).
    pub fn secondary_color(&mut self, r: f32, g: f32, b: f32) {
        if self.lists.recording() && !self.lists.record(Command::SecondaryColor([r, g, b])) {
            return;
        }
        self.state.current.secondary_color = [r, g, b, 1.0];
        // A per-vertex attribute of the vertex format, as a colour is (see
        // `Batch::uniform_color`).
        self.format_has_color = true;
    }

    /// `glFogCoordf`.
    pub fn fog_coord(&mut self, f: f32) {
        compile!(self; |c| c.fog_coord(f));
        self.state.current.fog_coord = f;
    }

    /// `glPointParameterfv` (the integer and scalar forms convert first, as
    /// Mesa's do: a scalar is the first of three values, the others zero).
    pub fn point_parameter(&mut self, pname: u32, values: &[f32]) {
        compile!(self, let values = values.to_vec(); |c| c.point_parameter(pname, &values));
        if !self.outside_begin() {
            return;
        }
        let v0 = values.first().copied().unwrap_or(0.0);
        let p = &mut self.state.raster.point_params;
        match pname {
            GL_POINT_DISTANCE_ATTENUATION if values.len() >= 3 => p.attenuation = [values[0], values[1], values[2]],
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE if v0 < 0.0 => {
                self.error.set(GlError::InvalidValue)
            }
            GL_POINT_SIZE_MIN => p.min = v0,
            GL_POINT_SIZE_MAX => p.max = v0,
            GL_POINT_FADE_THRESHOLD_SIZE => p.fade_threshold = v0,
            _ => self.error.set(GlError::InvalidEnum),
        }
    }

    /// `glLockArraysEXT` (`GL_EXT_compiled_vertex_array`), with Mesa's checks.
    pub fn lock_arrays(&mut self, first: i32, count: i32) {
        if !self.outside_begin_end() {
            return;
        }
        if first < 0 || count <= 0 {
            return self.error.set(GlError::InvalidValue);
        }
        if self.arrays.locked.1 != 0 {
            return self.error.set(GlError::InvalidOperation);
        }
        self.arrays.locked = (first, count);
    }

    /// `glUnlockArraysEXT`.
    pub fn unlock_arrays(&mut self) {
        if !self.outside_begin_end() {
            return;
        }
        if self.arrays.locked.1 == 0 {
            return self.error.set(GlError::InvalidOperation);
        }
        self.arrays.locked = (0, 0);
    }

    /// `glPolygonOffsetEXT`: its bias is in depth-range units, which Mesa
    /// scales by the draw buffer's largest depth value into `glPolygonOffset`'s
    /// (that of a 16-bit buffer when there is none, as Mesa takes it).
    pub fn polygon_offset_ext(&mut self, factor: f32, bias: f32) {
        let bits = if self.framebuffer.depth_bits == 0 { 16 } else { self.framebuffer.depth_bits.min(32) };
        let depth_max = ((1u64 << bits) - 1) as f32;
        crate::gl::Gl::polygon_offset(self, factor, bias * depth_max);
    }

    /// `glFog(GL_FOG_COORDINATE_SOURCE, …)`.
    pub(super) fn fog_coord_source(&mut self, source: u32) {
        match source {
            GL_FOG_COORDINATE => self.state.fog.from_coord = true,
            GL_FRAGMENT_DEPTH => self.state.fog.from_coord = false,
            _ => self.error.set(GlError::InvalidEnum),
        }
    }

    /// `glGet` of this state (`None`: not one of these names).
    pub(super) fn vertex_attrib_get(&self, pname: u32) -> Option<Vec<f64>> {
        let s = &self.state;
        let a = &self.arrays;
        let p = &s.raster.point_params;
        Some(match pname {
            GL_CURRENT_SECONDARY_COLOR => s.current.secondary_color.iter().map(|&x| x as f64).collect(),
            GL_CURRENT_FOG_COORDINATE => vec![s.current.fog_coord as f64],
            GL_FOG_COORDINATE_SOURCE => {
                vec![if s.fog.from_coord { GL_FOG_COORDINATE } else { GL_FRAGMENT_DEPTH } as f64]
            }
            GL_SECONDARY_COLOR_ARRAY_SIZE => vec![a.secondary_color.size as f64],
            GL_SECONDARY_COLOR_ARRAY_TYPE => vec![a.secondary_color.ty as u32 as f64],
            GL_SECONDARY_COLOR_ARRAY_STRIDE => vec![a.secondary_color.stride as f64],
            GL_FOG_COORDINATE_ARRAY_TYPE => vec![a.fog_coord.ty as u32 as f64],
            GL_FOG_COORDINATE_ARRAY_STRIDE => vec![a.fog_coord.stride as f64],
            GL_EDGE_FLAG_ARRAY_STRIDE => vec![a.edge_flag.stride as f64],
            GL_INDEX_ARRAY_TYPE => vec![a.index.ty as u32 as f64],
            GL_INDEX_ARRAY_STRIDE => vec![a.index.stride as f64],
            GL_POINT_SIZE_MIN => vec![p.min as f64],
            GL_POINT_SIZE_MAX => vec![p.max as f64],
            GL_POINT_FADE_THRESHOLD_SIZE => vec![p.fade_threshold as f64],
            GL_POINT_DISTANCE_ATTENUATION => p.attenuation.iter().map(|&x| x as f64).collect(),
            // Readable, but settable only from GL 2.0 on (Mesa): always upper left.
            GL_POINT_SPRITE_COORD_ORIGIN => vec![GL_UPPER_LEFT as f64],
            GL_ARRAY_ELEMENT_LOCK_FIRST_EXT => vec![a.locked.0 as f64],
            GL_ARRAY_ELEMENT_LOCK_COUNT_EXT => vec![a.locked.1 as f64],
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::Gl;
    use crate::state::enums::Capability;

    #[test]
    fn the_fog_group_keeps_the_fog_coordinate_source_and_the_colour_sum() {
        // GL 1.4's state tables; Mesa's glPopAttrib restores neither.
        let mut c = Context::new(4, 4);
        c.push_attrib(GL_FOG_BIT);
        c.fog(GL_FOG_COORDINATE_SOURCE, &[GL_FOG_COORDINATE as f32]);
        c.set_capability(Capability::Stored(GL_COLOR_SUM), true);
        assert_eq!(c.get(GL_FOG_COORDINATE_SOURCE), Some(vec![GL_FOG_COORDINATE as f64]));
        assert!(c.state.stored_cap(GL_COLOR_SUM));
        c.pop_attrib();
        assert_eq!(c.get(GL_FOG_COORDINATE_SOURCE), Some(vec![GL_FRAGMENT_DEPTH as f64]));
        assert!(!c.state.stored_cap(GL_COLOR_SUM));
        assert_eq!(c.get_error(), GL_NO_ERROR);
    }

    #[test]
    fn attenuated_point_sizes_are_bounded_and_finite() {
        let mut c = Context::new(4, 4);
        c.point_parameter(GL_POINT_DISTANCE_ATTENUATION, &[0.0, 0.0, 1.0]);
        c.point_parameter(GL_POINT_SIZE_MIN, &[2.0]);
        c.point_parameter(GL_POINT_SIZE_MAX, &[30.0]);
        let p = c.state.raster.point_params;
        assert!(p.attenuated());
        assert_eq!(p.attenuated_size(10.0, -1.0), 10.0);
        assert_eq!(p.attenuated_size(10.0, 0.0), 30.0); // 1/√0 = ∞, then the maximum
        assert_eq!(p.attenuated_size(10.0, -100.0), 2.0);
        assert_eq!(p.attenuated_size(10.0, f32::NAN), 2.0); // NaN: max(NaN, 2) = 2
        assert_eq!(p.attenuated_size(10.0, f32::INFINITY), 2.0);
        // A maximum below the minimum: max first, then min (Mesa's order).
        c.point_parameter(GL_POINT_SIZE_MAX, &[1.5]);
        assert_eq!(c.state.raster.point_params.attenuated_size(10.0, -1.0), 1.5);
        assert_eq!(c.state.raster.point_params.fixed_size(10.0), 1.5);
        c.point_parameter(GL_POINT_SIZE_MIN, &[-1.0]);
        assert_eq!(c.get_error(), GL_INVALID_VALUE);
    }
}
