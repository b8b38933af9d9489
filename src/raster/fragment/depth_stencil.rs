//! The stencil and depth tests of eight fragments, with their writes, as
//! [`FragmentOps::tests_pass`](super::FragmentOps) does them one at a time:
//! the stencil function on `reference & mask` against `stored & mask`, its
//! three actions through the write mask, then the 24-bit depth comparison.

use super::lanes::{F8, Group, I8, compare, unorm};
use super::{DepthOp, FragmentOps, StencilOp};
use crate::raster::framebuffer::Target;
use crate::state::enums::StencilAction;

impl FragmentOps {
    /// Test the live lanes of `g` at depths `z` (before the clamp), update
    /// the buffers, and switch off the lanes that fail.
    #[inline(always)]
    pub(crate) fn test_group(&self, fb: &mut Target<'_>, g: &mut Group, z: F8) {
        let Some(s) = self.stencil else {
            if let Some(d) = self.depth {
                g.live = depth_test(d, fb, g, z, g.live);
            }
            return;
        };
        let stored = g.load_u8(fb.stencil, g.live);
        let stencil_pass = stencil_passes(&s, stored);
        let fail = g.live.and_not(stencil_pass);
        let tested = g.live & stencil_pass;
        let depth_pass = match self.depth {
            Some(d) => depth_test(d, fb, g, z, tested),
            None => tested,
        };
        // Each fragment's action: stencil fail, depth fail or depth pass.
        let on_pass = update(&s, stored, s.ops[2]);
        let on_depth_fail = update(&s, stored, s.ops[1]);
        let on_fail = update(&s, stored, s.ops[0]);
        let new = I8::select(fail, on_fail, I8::select(depth_pass, on_pass, on_depth_fail));
        g.store_u8(new, fb.stencil, stored, g.live);
        g.live = depth_pass;
    }

    /// Whether a fragment that fails the stencil or depth test changes
    /// nothing, whatever came before: no stencil test, or one that keeps
    /// the value on stencil and on depth failure. Then the tests may be
    /// asked before the alpha test (without writing) to spare the colour of
    /// the fragments that would fail them.
    pub(crate) fn failed_tests_change_nothing(&self) -> bool {
        self.stencil.is_none_or(|s| s.ops[0] == StencilAction::Keep && s.ops[1] == StencilAction::Keep)
    }

    /// The live lanes of `g` that would pass the stencil and depth tests at
    /// depths `z`, nothing written.
    #[inline(always)]
    pub(crate) fn group_would_pass(&self, fb: &Target<'_>, g: &Group, z: F8) -> I8 {
        let mut live = g.live;
        if let Some(s) = self.stencil {
            live = live & stencil_passes(&s, g.load_u8(fb.stencil, live));
        }
        if let Some(d) = self.depth {
            let stored = g.load_u32(fb.depth, live);
            live = live & compare(d.func, unorm(z, 16_777_215.0), stored);
        }
        live
    }
}

/// The lanes whose stored stencil value passes: `reference & mask` against `stored & mask`.
#[inline(always)]
fn stencil_passes(s: &StencilOp, stored: I8) -> I8 {
    let mask = I8::splat(s.mask as i32);
    compare(s.func, I8::splat((s.reference & s.mask) as i32), stored & mask)
}

/// [`StencilOp::update`] on eight stencil values.
#[inline(always)]
fn update(s: &StencilOp, stored: I8, action: StencilAction) -> I8 {
    let (one, byte) = (I8::splat(1), I8::splat(0xff));
    let new = match action {
        StencilAction::Keep => return stored,
        StencilAction::Zero => I8::zero(),
        StencilAction::Replace => I8::splat(s.reference as i32),
        StencilAction::Incr => (stored + one).min(byte),
        StencilAction::Decr => (stored - one).max(I8::zero()),
        StencilAction::Invert => !stored & byte,
        StencilAction::IncrWrap => (stored + one) & byte,
        StencilAction::DecrWrap => (stored - one) & byte,
    };
    let write = I8::splat(s.write_mask as i32);
    stored.and_not(write) | (new & write)
}

/// The lanes of `live` whose depth passes, the depth written where they
/// pass and the mask allows.
#[inline(always)]
fn depth_test(d: DepthOp, fb: &mut Target<'_>, g: &Group, z: F8, live: I8) -> I8 {
    let z24 = unorm(z, 16_777_215.0);
    let stored = g.load_u32(fb.depth, live);
    let pass = live & compare(d.func, z24, stored);
    if d.write {
        g.store_u32(z24, fb.depth, stored, pass);
    }
    pass
}
