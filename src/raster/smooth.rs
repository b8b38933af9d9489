//! Smooth lines and points (`GL_LINE_SMOOTH`, `GL_POINT_SMOOTH` without
//! multisampling) as llvmpipe draws them: Mesa's draw module
//! (`draw_pipe_aaline.c`, `draw_pipe_aapoint.c`) turns each into a quad of
//! two triangles, drawn by the usual triangle rasterizer with no culling,
//! offset or polygon stipple, whose vertices carry four more values in a
//! free texture-coordinate slot; the fragment shader, lowered by
//! `nir_lower_aaline_fs`/`nir_lower_aapoint_fs`, changes alpha by them
//! (the [`Coverage`] stage, after fog). Only alpha changes, so without
//! blending a smooth line is a wide opaque one.
//!
//! A draw whose four texture units are all enabled has no free slot: its
//! smooth primitives are drawn aliased.

use super::fragment::FragmentOps;
use super::framebuffer::Target;
use super::setup::{ScreenVertex, Varyings};
use super::shading::{Coverage, CoverageStage, Shading};
use super::triangle::{DrawRegion, Facing, draw_triangle};

/// The quads' triangles are never culled (`draw_get_rasterizer_no_cull`).
const NO_CULL: Facing = Facing { ccw_is_front: true, cull_front: false, cull_back: false };

/// The draw's fragment stage for the quads: no polygon offset or stipple
/// (the no-cull rasterizer state keeps neither), one fragment at a time.
fn quad_ops(ops: &FragmentOps) -> FragmentOps {
    FragmentOps { polygon_offset: None, polygon_stipple: None, wide: None, ..*ops }
}

/// The draw's shading with a coverage stage of `kind` in a free slot.
fn with_coverage(shading: Option<&Shading>, kind: Coverage) -> Option<(Shading, usize)> {
    let slot = Shading::free_slot(shading)?;
    let mut s = shading.cloned().unwrap_or(Shading { texturing: None, fog: None, coverage: None });
    s.coverage = Some(CoverageStage { slot, kind });
    Some((s, slot))
}

/// Draw the line `a`–`b` (window space, already clipped) `width` wide as
/// `aaline_line` widens it; `false` (nothing drawn) when no slot is free.
/// `flat`: the colour is the same constant at both ends.
#[allow(clippy::too_many_arguments)]
pub fn draw_smooth_line(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    a: &ScreenVertex,
    b: &ScreenVertex,
    width: f32,
    flat: bool,
    tex: Option<(&Shading, [&Varyings; 2])>,
) -> bool {
    let Some((shading, slot)) = with_coverage(tex.map(|t| t.0), Coverage::Line) else {
        return false;
    };
    // st/mesa clamps a smooth line's width to [1, 255] (MinLineWidthAA,
    // MaxLineWidthAA); NaN to 1.
    let lw = if width >= 1.0 { width.min(255.0) } else { 1.0 };
    let half_width = if lw <= 1.0 { 1.0 } else { 0.5 * lw + 0.5 };
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let angle = dy.atan2(dx);
    let (c_a, s_a) = (angle.cos(), angle.sin());
    let half = 0.5 * (dx * dx + dy * dy).sqrt();
    // Short segments: coverage that falls to 0 with the length.
    let half_length = if half < 0.5 { 2.0 * half } else { half + 0.5 };
    let (t_w, t_l) = (half_width, 0.5f32);
    let mut v = [*a, *a, *b, *b];
    if flat {
        // The flat-shading stage before the aaline one gives both ends the
        // line's (its last vertex's) colour.
        for p in &mut v[..2] {
            (p.color, p.spec) = (b.color, b.spec);
        }
    }
    let offsets = [
        (-t_l * c_a - t_w * s_a, -t_l * s_a + t_w * c_a),
        (-t_l * c_a - -t_w * s_a, -t_l * s_a + -t_w * c_a),
        (t_l * c_a - t_w * s_a, t_l * s_a + t_w * c_a),
        (t_l * c_a - -t_w * s_a, t_l * s_a + -t_w * c_a),
    ];
    for (p, (ox, oy)) in v.iter_mut().zip(offsets) {
        p.x += ox;
        p.y += oy;
    }
    let values = [
        [-half_width, half_width, -half_length, half_length],
        [half_width, half_width, -half_length, half_length],
        [-half_width, half_width, half_length, half_length],
        [half_width, half_width, half_length, half_length],
    ];
    let ends = tex.map_or([Varyings::default(); 2], |(_, [va, vb])| [*va, *vb]);
    let var: [Varyings; 4] = std::array::from_fn(|i| {
        let mut e = ends[i / 2];
        e.tex[slot] = values[i];
        e
    });
    let ops = quad_ops(ops);
    for [i, j, k] in [[2, 1, 0], [3, 1, 2]] {
        let sv = [&v[i], &v[j], &v[k]];
        draw_triangle(fb, &ops, region, &NO_CULL, sv, flat, false, Some((&shading, [&var[i], &var[j], &var[k]])));
    }
    true
}

/// Draw the point `v` as `aapoint_point` makes it, a square of radius
/// `size / 2` (at least 1 unless `attenuated`, whose size is the vertex's
/// own); `false` (nothing drawn) when no slot is free. `flat`: its colour is
/// a constant (else interpolated over the quad as any varying).
#[allow(clippy::too_many_arguments)]
pub fn draw_smooth_point(
    fb: &mut Target<'_>,
    ops: &FragmentOps,
    region: DrawRegion,
    v: &ScreenVertex,
    (size, attenuated): (f32, bool),
    flat: bool,
    (color, secondary): ([f32; 4], [f32; 4]),
    tex: Option<(&Shading, &Varyings)>,
) -> bool {
    let Some((shading, slot)) = with_coverage(tex.map(|t| t.0), Coverage::Point) else {
        return false;
    };
    let radius = if attenuated || size > 2.0 { 0.5 * size } else { 1.0 };
    let k = 1.0 / radius;
    let k = 1.0 - 2.0 * k + k * k;
    let mut centre = *v;
    (centre.color, centre.spec) = (color, secondary);
    let mut q = [centre; 4];
    for (p, (sx, sy)) in q.iter_mut().zip([(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]) {
        p.x = if sx < 0.0 { p.x - radius } else { p.x + radius };
        p.y = if sy < 0.0 { p.y - radius } else { p.y + radius };
    }
    let base = tex.map_or(Varyings::default(), |(_, var)| *var);
    let var: [Varyings; 4] = std::array::from_fn(|i| {
        let mut e = base;
        let (s, t) = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)][i];
        e.tex[slot] = [s, t, k, 1.0];
        e
    });
    let ops = quad_ops(ops);
    for [i, j, l] in [[0, 1, 2], [0, 2, 3]] {
        let sv = [&q[i], &q[j], &q[l]];
        draw_triangle(fb, &ops, region, &NO_CULL, sv, flat, false, Some((&shading, [&var[i], &var[j], &var[l]])));
    }
    true
}
