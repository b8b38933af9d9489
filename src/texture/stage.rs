//! The texturing of one draw: which units sample what, and the per-fragment
//! chain from the primary colour through each unit's environment.

use super::env::{self, Combiner, Inputs};
use super::sample::{Lod, Sampler};
use super::{MAX_TEXTURE_UNITS, Target, Textures};
use crate::state::State;

/// One enabled unit with a complete texture.
#[derive(Clone, Debug)]
pub struct UnitStage {
    /// The unit's index.
    pub unit: usize,
    /// Its texture.
    pub sampler: Sampler,
    /// RGB and alpha combiners for the texture's base format.
    pub rgb: Combiner,
    /// Alpha combiner.
    pub alpha: Combiner,
    /// `GL_TEXTURE_ENV_COLOR`.
    pub constant: [f32; 4],
    /// Which of [`env::PRESETS`] the combiners are (its index + 1), or 0:
    /// decided once here for the fragment kernels (see [`env::preset`]).
    pub preset: u8,
}

impl UnitStage {
    /// Unit `unit` sampling `sampler`, combining with `rgb` and `alpha`.
    pub fn new(unit: usize, sampler: Sampler, rgb: Combiner, alpha: Combiner, constant: [f32; 4]) -> Self {
        UnitStage { unit, sampler, rgb, alpha, constant, preset: env::preset(&rgb, &alpha) }
    }
}

/// The texture units a draw uses, in unit order.
#[derive(Clone, Debug)]
pub struct Texturing {
    /// The enabled units.
    pub units: Vec<UnitStage>,
}

impl Texturing {
    /// The texturing of a draw, or `None` when no unit is enabled with a
    /// complete texture (texturing then costs nothing).
    pub fn new(state: &State, textures: &Textures) -> Option<Texturing> {
        let mut units = Vec::new();
        for (i, u) in state.texture.units.iter().enumerate() {
            // GL's precedence: the first enabled target with a complete texture
            // (Mesa's update_ff_texture_state).
            let found = Target::ALL.iter().find_map(|&target| {
                if !u.enabled[target.index()] {
                    return None;
                }
                let obj = textures.get(target, u.bound[target.index()])?;
                let levels = obj.complete_levels(target)?;
                Some((target, obj.clone(), levels))
            });
            let Some((target, obj, levels)) = found else { continue };
            let base = obj.level(*levels.start()).map(|img| img.base)?;
            // A depth texture combines as its GL_DEPTH_TEXTURE_MODE says.
            let base = if let super::BaseFormat::Depth(_) = base { obj.params.depth_mode } else { base };
            let (rgb, alpha) = u.env.derived(base);
            let sampler = Sampler::new(obj, target, levels, u.env.lod_bias);
            units.push(UnitStage::new(i, sampler, rgb, alpha, u.env.color.map(|c| c.clamp(0.0, 1.0))));
        }
        (!units.is_empty()).then_some(Texturing { units })
    }

    /// Whether any unit's sample depends on the level of detail.
    pub fn needs_lod(&self) -> bool {
        self.units.iter().any(|u| u.sampler.needs_lod())
    }

    /// The fragment colour after the texture environments: `coords[k]` are
    /// unit k's projected (s, t, r) at this fragment (indexed like `units`),
    /// `lods[k]` its level of detail where the sampler needs one.
    #[inline(always)]
    pub fn shade(&self, primary: [f32; 4], coords: &[[f32; 3]], lods: &[Option<Lod>]) -> [f32; 4] {
        let mut texels = [[0.0f32; 4]; MAX_TEXTURE_UNITS];
        for (k, u) in self.units.iter().enumerate() {
            let [s, t, r] = coords[k];
            texels[u.unit] = u.sampler.sample(s, t, r, lods.get(k).copied().flatten());
        }
        let mut previous = primary;
        for u in &self.units {
            let inputs = Inputs { texels: &texels, unit: u.unit, constant: u.constant, primary, previous };
            previous = env::apply(&u.rgb, &u.alpha, &inputs);
        }
        previous
    }
}
