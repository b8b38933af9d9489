//! The vertex stage: transform, lighting, primitive assembly and clipping, then
//! hand-off to the rasterizer. One call processes one batch (a `glBegin`/`glEnd`
//! pair or a `glDrawArrays`/`glDrawElements`).

pub mod assemble;
pub mod clip;
pub mod light;
pub mod pieces;
pub mod texcoord;

use crate::consts::{GL_LINE_RESET_TOKEN, GL_LINE_TOKEN, GL_POINT_TOKEN, GL_POLYGON_TOKEN};
use crate::raster::fragment::FragmentOps;
use crate::raster::framebuffer::{Framebuffer, Target};
use crate::raster::line::draw_line;
use crate::raster::point::{Sprite, draw_point};
use crate::raster::setup::{ScreenVertex, Varyings};
use crate::raster::shading::Shading;
use crate::raster::smooth::{draw_smooth_line, draw_smooth_point};
use crate::raster::triangle::{DrawRegion, Facing, draw_triangle, fixed_area, is_front};
use crate::simd::lanes::{self, LANES, each};
use crate::simd::mathfn::{self, fmuladd};
#[cfg(target_arch = "x86_64")]
use crate::simd::x8::F8;
use crate::state::MAX_CLIP_PLANES;
use crate::state::State;
use crate::state::enums::{Face, FrontFace, PolygonMode, PrimitiveMode, ShadeModel};
use crate::state::lighting::Material;
use crate::texture::Textures;
use assemble::{Assembled, Route, assemble};
use clip::{UserPlanes, WindowMap, clip_mask, clip_triangle};
use light::{LightingSetup, LitColors, clamp4};
use std::mem::MaybeUninit;
use texcoord::TexCoordStage;

/// One vertex as the application specified it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VertexIn {
    /// Object-space position.
    pub position: [f32; 4],
    /// Normal.
    pub normal: [f32; 3],
    /// Colour.
    pub color: [f32; 4],
    /// Texture coordinates, per texture unit.
    pub texcoord: [[f32; 4]; crate::texture::MAX_TEXTURE_UNITS],
    /// Edge flag.
    pub edge_flag: bool,
    /// Index of the materials in force at this vertex (`glMaterial` inside `glBegin`).
    pub material: u32,
    /// Secondary colour (`glSecondaryColor`; RGB: only that is added).
    pub secondary: [f32; 3],
    /// Fog coordinate (`glFogCoord`).
    pub fog_coord: f32,
}

impl VertexIn {
    /// A vertex at the origin with the current attributes (what an array
    /// element starts from before its arrays are read).
    pub fn with_current(c: &crate::state::Current) -> Self {
        VertexIn {
            position: [0.0, 0.0, 0.0, 1.0],
            normal: floats(&c.normal),
            color: c.color,
            texcoord: c.texcoord,
            edge_flag: c.edge_flag,
            material: 0,
            secondary: [c.secondary_color[0], c.secondary_color[1], c.secondary_color[2]],
            fog_coord: c.fog_coord,
        }
    }
}

/// One vertex after the vertex stage.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vert {
    /// Clip-space position.
    pub clip: [f32; 4],
    /// Outside-plane bits.
    pub mask: u16,
    /// Index of its texture and fog coordinates in the draw's varyings
    /// (only draws that texture or fog have them).
    pub attr: u32,
    /// Window-space position and colours.
    pub screen: ScreenVertex,
    /// `glEdgeFlag`: the polygon edge starting here is drawn in line and point modes.
    pub edge: bool,
}

/// A batch of vertices waiting for the pipeline, with the materials they reference.
#[derive(Clone, Debug, Default)]
pub struct Batch {
    /// The vertices.
    pub vertices: Vec<VertexIn>,
    /// An indexed draw's primitive sequence: each entry the slot in
    /// `vertices` of the sequence's next vertex, so that a vertex the
    /// indices name several times is fetched, transformed and lit once (as
    /// Mesa's vsplit cache does; a vertex's results depend on it alone, so the
    /// pixels are the same). Empty: the sequence is `vertices` in order.
    pub elements: Vec<u32>,
    /// Material snapshots referenced by `VertexIn::material`.
    pub materials: Vec<[Material; 2]>,
    /// The colour is the same uniform value for every vertex (see
    /// `Context::end`): with lighting off Mesa's fragment shader then reads
    /// it exactly, not interpolated.
    pub uniform_color: bool,
}

impl Batch {
    /// Vertices in the primitive sequence.
    pub fn len(&self) -> usize {
        if self.elements.is_empty() { self.vertices.len() } else { self.elements.len() }
    }

    /// Whether the sequence is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The vertex at position `k` of the sequence.
    pub fn at(&self, k: usize) -> &VertexIn {
        if self.elements.is_empty() { &self.vertices[k] } else { &self.vertices[self.elements[k] as usize] }
    }

    /// Append `v` to the sequence.
    pub fn push(&mut self, v: VertexIn) {
        if !self.elements.is_empty() {
            self.elements.push(self.vertices.len() as u32);
        }
        self.vertices.push(v);
    }
}

/// A copy of an attribute read a float at a time. In immediate mode the
/// normal was stored by `glNormal3f` (three 4-byte stores) just before
/// `glVertex` copies it; a copy in merged 8- or 16-byte loads spans several
/// of those stores, cannot be forwarded from them and waits for them to
/// reach the cache: one stall per vertex, most of `glVertex`'s time (the
/// colour and texture coordinates, copied the same way, are left as they
/// are: read a float at a time, all of them, the vertex went through a
/// spilled copy and `glVertex` was slower).
#[inline(always)]
fn floats<const N: usize>(a: &[f32; N]) -> [f32; N] {
    // SAFETY: each pointer is to an element of `a`, aligned and initialized.
    each(|i| unsafe { std::ptr::read_volatile(&a[i]) })
}

/// Viewport transform in y-down window space, as st/mesa sets llvmpipe's.
pub fn window_map(state: &State, fb_height: usize) -> WindowMap {
    let vp = state.viewport.rect;
    let half_w = 0.5f32 * vp.width as f32;
    let half_h = 0.5f32 * vp.height as f32;
    let [n, f] = state.viewport.depth_range;
    WindowMap {
        scale: [half_w, -half_h, (0.5 * (f - n)) as f32],
        translate: [half_w + vp.x as f32, fb_height as f32 - (half_h + vp.y as f32), (0.5 * (n + f)) as f32],
    }
}

/// `((x·c0 + y·c1) + z·c2) + w·c3`: the MUL/MAD chain of Mesa's transposed transform.
#[inline]
fn transform4(m: &[f32; 16], p: &[f32; 4]) -> [f32; 4] {
    each(|r| {
        let t = p[0] * m[r];
        let t = p[1] * m[4 + r] + t;
        let t = p[2] * m[8 + r] + t;
        p[3] * m[12 + r] + t
    })
}

/// The pixel region a draw may touch: the framebuffer, cut by the scissor.
pub fn draw_region(state: &State, fb: &Framebuffer) -> DrawRegion {
    let (w, h) = (fb.width() as i32, fb.height() as i32);
    let mut r = DrawRegion { x0: 0, y0: 0, x1: w, y1: h };
    if state.raster.scissor_test {
        // In i64: a scissor box may reach from INT_MIN (its origin is any
        // integer) past INT_MAX; the region stays inside the buffer.
        let s = state.raster.scissor;
        let (x, y, hh) = (s.x as i64, s.y as i64, h as i64);
        let inside = |v: i64, hi: i32| v.clamp(0, hi as i64) as i32;
        r.x0 = inside(x, w);
        r.x1 = inside(x + s.width as i64, w);
        r.y0 = inside(hh - (y + s.height as i64), h);
        r.y1 = inside(hh - y, h);
    }
    r
}

/// Run the vertex stage and rasterize a batch drawn as `mode` (`indexed` for
/// `glDrawElements`).
pub fn draw(
    state: &State,
    textures: &Textures,
    fb: &mut Framebuffer,
    mode: PrimitiveMode,
    batch: &Batch,
    indexed: bool,
) {
    draw_or_select(state, textures, fb, mode, batch, indexed, None)
}

/// Selection mode's draw: nothing is rasterized; the nearest and farthest
/// window depth of the vertices of every primitive that survives clipping
/// and culling (`None`: no hit), as Mesa's selection stage records them.
pub fn select_depths(
    state: &State,
    fb: &mut Framebuffer,
    mode: PrimitiveMode,
    batch: &Batch,
    indexed: bool,
) -> Option<(f32, f32)> {
    let hits = std::cell::Cell::new(None);
    draw_or_select(state, &Textures::default(), fb, mode, batch, indexed, Some(Capture::Select(&hits)));
    hits.get()
}

/// What a feedback vertex carries (`glFeedbackBuffer`'s type).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FeedbackLayout {
    /// Window z follows x and y (all but `GL_2D`).
    pub z: bool,
    /// Clip w follows (`GL_4D_COLOR_TEXTURE`).
    pub w: bool,
    /// The RGBA colour follows.
    pub color: bool,
    /// Unit 0's texture coordinates follow.
    pub texture: bool,
}

/// Feedback mode's draw: nothing is rasterized; each primitive that
/// survives clipping and culling is written as tokens and vertices (Mesa's
/// feedback stage: triangles as `GL_POLYGON_TOKEN 3`, lines with
/// `GL_LINE_RESET_TOKEN` where the stipple restarts).
pub fn feedback(
    state: &State,
    fb: &mut Framebuffer,
    mode: PrimitiveMode,
    batch: &Batch,
    indexed: bool,
    layout: FeedbackLayout,
) -> Vec<f32> {
    let out = std::cell::RefCell::new(Vec::new());
    draw_or_select(state, &Textures::default(), fb, mode, batch, indexed, Some(Capture::Feedback(&out, layout)));
    out.into_inner()
}

/// Where selection and feedback put what a draw would have rasterized.
#[derive(Clone, Copy)]
enum Capture<'a> {
    /// Selection: the depth range of the hits.
    Select(&'a std::cell::Cell<Option<(f32, f32)>>),
    /// Feedback: the values written, and what a vertex carries.
    Feedback(&'a std::cell::RefCell<Vec<f32>>, FeedbackLayout),
}

fn draw_or_select(
    state: &State,
    textures: &Textures,
    fb: &mut Framebuffer,
    mode: PrimitiveMode,
    batch: &Batch,
    indexed: bool,
    select: Option<Capture>,
) {
    if batch.is_empty() {
        return;
    }
    let mut map = window_map(state, fb.height());
    // A sample plane of a multisample framebuffer: the primitives move so
    // that its sample position falls on the pixel centres.
    if let Some(slot) = fb.sample.filter(|_| state.stored_cap(crate::consts::GL_MULTISAMPLE)) {
        map.translate[0] += slot.offset[0];
        map.translate[1] += slot.offset[1];
    }
    let user = user_planes(state);
    let feedback = matches!(select, Some(Capture::Feedback(..)));
    let shading = match select {
        None => Shading::new(state, textures),
        // Feedback carries unit 0's coordinates through clipping, untextured.
        Some(Capture::Feedback(..)) => Some(Shading { texturing: None, fog: None, coverage: None }),
        Some(Capture::Select(_)) => None,
    };
    let coords = if feedback {
        Some(TexCoordStage::new(state, &[0]))
    } else {
        shading
            .as_ref()
            .and_then(|s| s.texturing.as_ref())
            .map(|t| TexCoordStage::new(state, &t.units.iter().map(|u| u.unit).collect::<Vec<_>>()))
    };
    // The transformed vertices go into a buffer kept from draw to draw: a
    // large batch would otherwise fault in fresh pages for them every frame.
    let mut verts = VERT_SCRATCH.with(|v| std::mem::take(&mut *v.borrow_mut()));
    let mut varyings = Vec::new();
    vertex_stage(state, &map, batch, &user, coords.as_ref(), &mut verts, shading.is_some().then_some(&mut varyings));
    let shading = shading.as_ref().map(|s| (s, std::cell::RefCell::new(varyings)));
    let shading = shading.as_ref().map(|(s, v)| (*s, v));
    draw_verts(state, fb, mode, batch, indexed, &verts, shading, map, user, select);
    VERT_SCRATCH.with(|v| *v.borrow_mut() = verts);
}

thread_local! {
    /// The vertex stage's output buffer, reused across draws.
    static VERT_SCRATCH: std::cell::RefCell<Vec<Vert>> = const { std::cell::RefCell::new(Vec::new()) };
    /// The assembled primitives' buffer, reused across draws.
    static PRIM_SCRATCH: std::cell::RefCell<Assembled> = std::cell::RefCell::new(Assembled::default());
}

/// Assemble and rasterize transformed vertices.
#[allow(clippy::too_many_arguments)]
fn draw_verts(
    state: &State,
    fb: &mut Framebuffer,
    mode: PrimitiveMode,
    batch: &Batch,
    indexed: bool,
    verts: &[Vert],
    shading: Option<(&Shading, &std::cell::RefCell<Vec<Varyings>>)>,
    map: WindowMap,
    user: UserPlanes,
    select: Option<Capture>,
) {
    let n = batch.len();
    let any_clipped = verts.iter().any(|v| v.mask != 0);
    let route = Route {
        indexed,
        pipeline: any_clipped || state.raster.polygon_mode != [PolygonMode::Fill; 2],
        flat: state.raster.shade_model == ShadeModel::Flat,
    };
    // Kept from draw to draw, as the vertices are (a large batch's
    // primitives would fault in fresh pages every frame).
    let mut prims = PRIM_SCRATCH.with(|p| std::mem::take(&mut *p.borrow_mut()));
    prims.tris.clear();
    prims.lines.clear();
    prims.points.clear();
    assemble(mode, n, route, &mut prims);
    if !batch.elements.is_empty() {
        // Positions in the sequence to the slots of the vertices there.
        let slot = |k: &mut u32| *k = batch.elements[*k as usize];
        prims.tris.iter_mut().for_each(|t| t.v.iter_mut().for_each(slot));
        prims.lines.iter_mut().for_each(|l| l.iter_mut().for_each(slot));
        prims.points.iter_mut().for_each(slot);
    }
    let mut ops = FragmentOps::from_state(state, fb);
    // llvmpipe's draw pipeline runs for unfilled polygons and stippling.
    let draw_pipeline = draw_module_pipeline(state);
    let draw_offset =
        draw_pipeline.then(|| [0, 1, 2].map(|mode| crate::raster::fragment::draw_stage_offset(state, mode)));
    if draw_pipeline {
        ops.polygon_offset = None;
    }
    let region = draw_region(state, fb);
    // Selection ignores the scissor (it is a fragment test).
    if select.is_none() && (region.x0 >= region.x1 || region.y0 >= region.y1) {
        return;
    }
    let raster = &state.raster;
    let flat = raster.shade_model == ShadeModel::Flat;
    let facing = Facing {
        ccw_is_front: raster.front_face == FrontFace::Ccw,
        cull_front: raster.cull_enabled && matches!(raster.cull_face, Face::Front | Face::FrontAndBack),
        cull_back: raster.cull_enabled && matches!(raster.cull_face, Face::Back | Face::FrontAndBack),
    };
    let two_side = state.lighting.enabled && state.lighting.model.two_side;
    let constant_color = flat || (batch.uniform_color && !state.lighting.enabled);
    let sprite = state
        .stored_cap(crate::consts::GL_POINT_SPRITE)
        .then_some(Sprite { coord_replace: raster.point_params.coord_replace, flat });
    let ctx = DrawContext {
        fill: Fill { ops, region, facing, flat, constant_color, two_side, user, map },
        point_size: raster.point_params.fixed_size(raster.point_size),
        point_size_per_vertex: raster.point_params.attenuated(),
        // st/mesa clamps the width it gives llvmpipe to [MinLineWidth,
        // MaxLineWidth], 1 and 255 for it (glGetFloatv still reads the width set).
        line_width: raster.line_width.clamp(1.0, MAX_LINE_WIDTH),
        smooth: {
            // llvmpipe's smooth primitives are single-sample ones (st/mesa
            // turns line_smooth and point_smooth off when multisampling).
            let multisample = fb.samples_per_pixel() > 0 && state.stored_cap(crate::consts::GL_MULTISAMPLE);
            let on = |cap| state.stored_cap(cap) && !multisample && select.is_none();
            // Nor are sprites smooth (st/mesa's point_smooth).
            (on(crate::consts::GL_LINE_SMOOTH), on(crate::consts::GL_POINT_SMOOTH) && sprite.is_none())
        },
        sprite,
        polygon_mode: raster.polygon_mode,
        stipple: state.stored_cap(crate::consts::GL_LINE_STIPPLE).then_some(raster.line_stipple),
        draw_offset,
        stipple_counter: std::cell::Cell::new(0),
        shading,
        select,
        height: fb.height() as f32,
    };
    let mut target = fb.target();
    let fb = &mut target;
    // Filled triangles with enough work to pay for more threads: bands of
    // rows, each drawing its triangles into its own rows (the same pixels: a
    // pixel's fragments arrive in the same order).
    let bandable = ctx.select.is_none()
        && !draw_pipeline
        && ctx.polygon_mode == [PolygonMode::Fill; 2]
        && prims.lines.is_empty()
        && prims.points.is_empty();
    if let Some(large) = bandable.then(|| band::worth_it(&prims.tris, verts, region)).flatten() {
        band::draw(ctx.fill, target, &prims.tris, verts, any_clipped, ctx.shading, large);
        PRIM_SCRATCH.with(|p| *p.borrow_mut() = prims);
        return;
    }
    for (k, t) in prims.tris.iter().enumerate() {
        // Outlines restart the line stipple where draw's decomposition says:
        // every triangle, each quad's first, a polygon's first only.
        let restart = match mode {
            PrimitiveMode::Quads | PrimitiveMode::QuadStrip => k % 2 == 0,
            PrimitiveMode::Polygon => k == 0,
            _ => true,
        };
        if restart {
            ctx.stipple_counter.set(0);
        }
        let tri = lanes::map(t.v, |i| &verts[i as usize]);
        ctx.triangle(fb, tri, t.edges);
    }
    // draw's decomposition restarts the stipple at every line of GL_LINES,
    // once for a strip or loop.
    let restart_each = mode == PrimitiveMode::Lines;
    for (k, l) in prims.lines.iter().enumerate() {
        if k == 0 || restart_each {
            ctx.stipple_counter.set(0);
        }
        ctx.line(fb, &verts[l[0] as usize], &verts[l[1] as usize]);
    }
    for &p in &prims.points {
        ctx.point(fb, &verts[p as usize]);
    }
    PRIM_SCRATCH.with(|p| *p.borrow_mut() = prims);
}

/// Whether llvmpipe draws a triangle through the draw module's pipeline
/// (`llvmpipe_create_rasterizer_state`): unfilled polygons or stippling.
fn draw_module_pipeline(state: &State) -> bool {
    use crate::consts::{GL_LINE_STIPPLE, GL_POLYGON_STIPPLE};
    state.raster.polygon_mode != [PolygonMode::Fill; 2]
        || state.stored_cap(GL_POLYGON_STIPPLE)
        || state.stored_cap(GL_LINE_STIPPLE)
}

/// The lit colours of `vertices` under `state` (lighting must be enabled), as
/// the vertex stage computes them; for tests that compare them with Mesa's.
pub fn light_vertices(state: &State, vertices: &[VertexIn]) -> Vec<LitColors> {
    let mv = state.transform.modelview.top();
    let setup = LightingSetup::new(&state.lighting, mv, state.transform.normalize, state.transform.rescale_normal);
    vertices
        .iter()
        .map(|v| {
            let eye = transform4(&mv.m, &v.position);
            let mut lit = LitColors::default();
            setup.shade(setup.prepare_normal(v.normal), eye, v.color, &state.lighting.materials, &mut lit);
            lit
        })
        .collect()
}

/// Transform and light every vertex of the batch.
/// The enabled clip planes in clip space: each eye-space plane times the
/// inverse of the current projection (`_mesa_update_clip_plane`).
fn user_planes(state: &State) -> UserPlanes {
    let t = &state.transform;
    let mut user = UserPlanes::default();
    if t.clip_enabled.contains(&true) {
        let inverse = t.projection.top().inverse();
        for i in 0..MAX_CLIP_PLANES {
            if t.clip_enabled[i] {
                user.enabled |= 1 << i;
                user.planes[i] = crate::state::matrix::transform_vector(t.clip_planes[i], &inverse);
            }
        }
    }
    user
}

/// llvmpipe's widest line (`PIPE_CAPF_MAX_LINE_WIDTH`, as smooth ones), which
/// `GL_ALIASED_LINE_WIDTH_RANGE` reports.
pub const MAX_LINE_WIDTH: f32 = 255.0;

/// Vertices of a batch from which the vertex stage runs on the rasterizer
/// threads, in pieces of [`VERTEX_PIECE`] (a vertex costs 20-40 ns; the
/// hand-off to a spinning worker ~0.4 µs, to a parked one 50–90 µs).
const PARALLEL_VERTICES: usize = 512;

/// Vertices of a batch worth waking parked rasterizer threads for (0.1 ms
/// of work or more; a parked worker starts 50–90 µs after the wake-up, see
/// `workers::run`).
const WAKING_VERTICES: usize = 4_096;

/// Vertices per piece of a parallel vertex stage (a multiple of [`LANES`]).
const VERTEX_PIECE: usize = 256;

/// Transform and light every vertex of the batch into `out` (and its
/// texture and fog coordinates into `var`), on several threads for a large
/// batch: each vertex is computed alone, so the split changes no bit.
fn vertex_stage(
    state: &State,
    map: &WindowMap,
    batch: &Batch,
    user: &UserPlanes,
    tex: Option<&TexCoordStage>,
    out: &mut Vec<Vert>,
    mut var: Option<&mut Vec<Varyings>>,
) {
    let n = batch.vertices.len();
    let setup = VertexSetup::new(state, map, batch, user, tex);
    out.clear();
    out.reserve(n);
    if let Some(vs) = var.as_deref_mut() {
        vs.clear();
        vs.reserve(n);
    }
    {
        let outs = &mut out.spare_capacity_mut()[..n];
        let vars = var.as_deref_mut().map(|v| &mut v.spare_capacity_mut()[..n]);
        if n >= PARALLEL_VERTICES && crate::raster::workers::shares(n >= WAKING_VERTICES) {
            let mut vars = vars.map(|v| v.chunks_mut(VERTEX_PIECE));
            let pieces: Vec<_> = outs
                .chunks_mut(VERTEX_PIECE)
                .enumerate()
                .map(|(k, o)| std::sync::Mutex::new((k * VERTEX_PIECE, o, vars.as_mut().and_then(|v| v.next()))))
                .collect();
            crate::raster::workers::run(pieces.len(), 0, n >= WAKING_VERTICES, &|k| {
                let mut piece = pieces[k].lock().unwrap_or_else(|e| e.into_inner());
                let (first, o, v) = &mut *piece;
                setup.run(*first, o, v.as_deref_mut());
            });
        } else {
            setup.run(0, outs, vars);
        }
    }
    // SAFETY: `run` wrote every slot of the slices it was given, and they
    // cover `0..n` of both buffers; a piece that panicked would have made
    // `workers::run` panic before this point.
    unsafe {
        out.set_len(n);
        if let Some(vs) = var {
            vs.set_len(n);
        }
    }
}

/// What the vertex stage derives from the state once per batch.
struct VertexSetup<'a> {
    state: &'a State,
    map: &'a WindowMap,
    batch: &'a Batch,
    user: &'a UserPlanes,
    tex: Option<&'a TexCoordStage>,
    mv: crate::state::matrix::Matrix,
    mvp: crate::state::matrix::Matrix,
    lighting: Option<LightingSetup>,
    need_eye: bool,
    /// Compiled for FMA and SSE4.1 (checked once per batch).
    fma: bool,
}

impl<'a> VertexSetup<'a> {
    fn new(
        state: &'a State,
        map: &'a WindowMap,
        batch: &'a Batch,
        user: &'a UserPlanes,
        tex: Option<&'a TexCoordStage>,
    ) -> Self {
        let mv = *state.transform.modelview.top();
        let mvp = state.transform.projection.top().mul(&mv);
        let lighting = state.lighting.enabled.then(|| {
            let t = &state.transform;
            LightingSetup::with_materials(&state.lighting, &mv, t.normalize, t.rescale_normal, &batch.materials)
        });
        let need_eye = lighting.as_ref().is_some_and(|l| l.needs_eye_position()) || tex.is_some_and(|t| t.needs_eye);
        #[cfg(target_arch = "x86_64")]
        let fma = mathfn::host_has_fma() && std::arch::is_x86_feature_detected!("sse4.1");
        #[cfg(not(target_arch = "x86_64"))]
        let fma = false;
        VertexSetup { state, map, batch, user, tex, mv, mvp, lighting, need_eye, fma }
    }

    /// Vertices `first..first + out.len()` of the batch into `out` (and `var`,
    /// as long); on an x86-64 with FMA and SSE4.1 compiled for them, so the
    /// lighting's fused multiply-adds and floors are instructions rather than
    /// libm's software `fmaf` and `floorf` (the same results: both round once).
    fn run(&self, first: usize, out: &mut [MaybeUninit<Vert>], var: Option<&mut [MaybeUninit<Varyings>]>) {
        #[cfg(target_arch = "x86_64")]
        if self.fma {
            // SAFETY: the CPU has FMA and SSE4.1 (`VertexSetup::new` checked).
            return unsafe { vertex_range_fma(self, first, out, var) };
        }
        vertex_range(self, first, out, var)
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma,sse4.1")]
unsafe fn vertex_range_fma(
    setup: &VertexSetup,
    first: usize,
    out: &mut [MaybeUninit<Vert>],
    var: Option<&mut [MaybeUninit<Varyings>]>,
) {
    vertex_range(setup, first, out, var)
}

/// The vertex stage for vertices `first..first + out.len()`: every slot of
/// `out` (and of `var`) is written.
#[inline(always)]
fn vertex_range(
    setup: &VertexSetup,
    first: usize,
    out: &mut [MaybeUninit<Vert>],
    var: Option<&mut [MaybeUninit<Varyings>]>,
) {
    let VertexSetup { state, map, batch, user, tex, mv, mvp, ref lighting, need_eye, .. } = *setup;
    let fog = state.fog.enabled;
    let fog_from_coord = state.fog.from_coord;
    // With lighting off the colour sum adds the vertices' own secondary colour.
    let secondary = lighting.is_none() && state.stored_cap(crate::consts::GL_COLOR_SUM);
    let points = &state.raster.point_params;
    let attenuated = points.attenuated();
    // Without an eye position the fog's z is one DP4 with the modelview's
    // third row (ffvertex_prog's get_eye_position_z).
    let mv_row2 = [mv.m[2], mv.m[6], mv.m[10], mv.m[14]];
    let mut lit = LitColors::default();
    let mut var = var;
    // Lighting eight vertices at a time where the host has AVX2 and the
    // materials are the batch's (see lanes.rs: the same bits per vertex).
    let lanes = lighting.as_ref().filter(|l| l.lanes_allowed() && crate::simd::host_has_avx2_fma());
    let mut lit_lanes = [LitColors::default(); LANES];
    let vertices = &batch.vertices[first..first + out.len()];
    let mut slot = 0;
    // A plain loop, not an iterator adapter: a closure would be compiled
    // without the caller's target features (and call libm's `fmaf`).
    for group in vertices.chunks(LANES) {
        // Eye positions once per vertex, for the lanes and the rest alike.
        let mut eyes = [[0.0f32; 4]; LANES];
        if need_eye {
            for (eye, v) in eyes.iter_mut().zip(group) {
                *eye = transform4(&mv.m, &v.position);
            }
        }
        let material = group[0].material;
        let in_lanes = lanes.filter(|_| group.len() == LANES && group.iter().all(|v| v.material == material));
        if let Some(setup) = in_lanes {
            let materials = batch.materials.get(material as usize).unwrap_or(&state.lighting.materials);
            // SAFETY: `lanes` exists only on a host with AVX2 and FMA.
            #[cfg(target_arch = "x86_64")]
            unsafe {
                light_in_lanes(setup, group, &eyes, materials, &mut lit_lanes)
            };
        }
        for (k, v) in group.iter().enumerate() {
            let clip = transform4(&mvp.m, &v.position);
            let mut screen = ScreenVertex::default();
            let eye = eyes[k];
            match lighting {
                Some(setup) => {
                    if in_lanes.is_some() {
                        lit = lit_lanes[k];
                    } else {
                        let normal = setup.prepare_normal(v.normal);
                        let materials = batch.materials.get(v.material as usize).unwrap_or(&state.lighting.materials);
                        setup.shade(normal, eye, v.color, materials, &mut lit);
                    }
                    screen.color = lit.front;
                    screen.spec = lit.front_spec;
                    screen.back = lit.back;
                    screen.back_spec = lit.back_spec;
                }
                None => {
                    screen.color = clamp4(v.color);
                    if secondary {
                        let [r, g, b] = v.secondary;
                        screen.spec = clamp4([r, g, b, 0.0]);
                    }
                }
            }
            // Eye-space z, once, for whichever of the point size and the fog takes it.
            let eye_z = if !attenuated && (!fog || fog_from_coord) {
                0.0
            } else if need_eye {
                eye[2]
            } else {
                texcoord::dp4(&v.position, &mv_row2)
            };
            if attenuated {
                screen.size = points.attenuated_size(state.raster.point_size, eye_z);
            }
            let mut attr = 0;
            if let Some(vs) = var.as_deref_mut() {
                let mut varyings = Varyings::default();
                if let Some(t) = tex {
                    t.compute(&v.position, &eye, v.normal, &v.texcoord, &mut varyings.tex, state.transform.normalize);
                }
                if fog {
                    varyings.fog = if fog_from_coord { v.fog_coord } else { eye_z }.abs();
                }
                attr = (first + slot) as u32;
                vs[slot] = MaybeUninit::new(varyings);
            }
            // The JIT's viewport: x * (1/w), then fmuladd with scale and translate.
            let oow = 1.0 / clip[3];
            screen.x = fmuladd(clip[0] * oow, map.scale[0], map.translate[0]);
            screen.y = fmuladd(clip[1] * oow, map.scale[1], map.translate[1]);
            screen.z = fmuladd(clip[2] * oow, map.scale[2], map.translate[2]);
            screen.oow = oow;
            out[slot] = MaybeUninit::new(Vert { clip, mask: clip_mask(&clip, user), attr, screen, edge: v.edge_flag });
            slot += 1;
        }
    }
}

/// Light eight vertices in lanes ([`LightingSetup::shade_lanes`]) into `out`;
/// `eyes` are their eye-space positions (computed when the lighting needs them).
///
/// # Safety
/// The host has AVX2 and FMA ([`crate::simd::host_has_avx2_fma`]; elsewhere it
/// is never called, as that answers no).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn light_in_lanes(
    setup: &LightingSetup,
    group: &[VertexIn],
    eyes: &[[f32; 4]; LANES],
    materials: &[Material; 2],
    out: &mut [LitColors; LANES],
) {
    let normal = each(|c| F8::from_array(each(|k| group[k].normal[c])));
    let eye =
        if setup.needs_eye_position() { each(|c| F8::from_array(each(|k| eyes[k][c]))) } else { [F8::splat(0.0); 4] };
    let lit = setup.shade_lanes(setup.prepare_normal(normal), eye, materials);
    // Plain loops (`lanes::map`), not `<[T; N]>::map`, whose outlined
    // helper would be compiled without AVX2 (see simd::unrolled).
    let arrays = |v: &[F8; 4]| lanes::map(*v, |c| c.to_array());
    let (front, front_spec, back, back_spec) =
        (arrays(&lit.front), arrays(&lit.front_spec), arrays(&lit.back), arrays(&lit.back_spec));
    let channel = |v: &[[f32; LANES]; 4], k: usize| each(|c| v[c][k]);
    for (k, o) in out.iter_mut().enumerate() {
        *o = LitColors {
            front: channel(&front, k),
            front_spec: channel(&front_spec, k),
            back: channel(&back, k),
            back_spec: channel(&back_spec, k),
        };
    }
}

/// `screen_interp`: every field of a window-space vertex at `t` from `a` to `b`.
fn lerp_screen(a: &ScreenVertex, b: &ScreenVertex, t: f32) -> ScreenVertex {
    let l = |x: f32, y: f32| x + t * (y - x);
    let l4 = |x: [f32; 4], y: [f32; 4]| each(|k| l(x[k], y[k]));
    ScreenVertex {
        x: l(a.x, b.x),
        y: l(a.y, b.y),
        z: l(a.z, b.z),
        oow: l(a.oow, b.oow),
        color: l4(a.color, b.color),
        spec: l4(a.spec, b.spec),
        back: l4(a.back, b.back),
        back_spec: l4(a.back_spec, b.back_spec),
        size: l(a.size, b.size),
    }
}

/// The same for a vertex's texture and fog coordinates.
fn lerp_varyings(a: &Varyings, b: &Varyings, t: f32) -> Varyings {
    let l = |x: f32, y: f32| x + t * (y - x);
    Varyings { tex: each(|u| each(|k| l(a.tex[u][k], b.tex[u][k]))), fog: l(a.fog, b.fog) }
}

/// What rasterizing the primitives of one draw needs.
struct DrawContext<'a> {
    /// What filled triangles need (all a band thread is given).
    fill: Fill,
    /// Every point's size, unless the vertex stage computed one per vertex.
    point_size: f32,
    point_size_per_vertex: bool,
    line_width: f32,
    /// `GL_LINE_SMOOTH` and `GL_POINT_SMOOTH` take effect
    /// ([`crate::raster::smooth`]).
    smooth: (bool, bool),
    /// `GL_POINT_SPRITE` is on: points are drawn as sprites.
    sprite: Option<Sprite>,
    polygon_mode: [PolygonMode; 2],
    /// `glLineStipple`'s factor and pattern while `GL_LINE_STIPPLE` is on.
    stipple: Option<(u32, u16)>,
    /// When llvmpipe hands triangles to the draw module's pipeline (unfilled
    /// polygons, stippling): the polygon offset its offset stage gives a
    /// triangle drawn filled, as lines, as points (`GL_POLYGON_OFFSET_FILL`,
    /// `_LINE`, `_POINT` each), moving the vertices; llvmpipe's rasterizer
    /// then offsets nothing. `None`: the rasterizer offsets filled triangles.
    draw_offset: Option<[Option<(f32, f32)>; 3]>,
    /// Pixels of stipple pattern used since the primitive began (draw's
    /// stipple stage counter).
    stipple_counter: std::cell::Cell<u32>,
    /// Selection or feedback: where what would be drawn goes instead.
    select: Option<Capture<'a>>,
    /// The window's height (feedback reports GL's y, from the bottom).
    height: f32,
    /// Texturing and fog, if the draw has either, with its vertices'
    /// varyings (the clipper appends to them).
    shading: Option<(&'a Shading, &'a std::cell::RefCell<Vec<Varyings>>)>,
}

/// Clip a triangle and hand each triangle of the result to `emit` with its
/// boundary edges; nothing when all three vertices are outside one plane.
#[inline]
fn clipped(
    tri: [&Vert; 3],
    edges: [bool; 3],
    map: &WindowMap,
    flat: bool,
    user: &UserPlanes,
    var: Option<&std::cell::RefCell<Vec<Varyings>>>,
    mut emit: impl FnMut([&Vert; 3], [bool; 3]),
) {
    let mask = tri[0].mask | tri[1].mask | tri[2].mask;
    if tri[0].mask & tri[1].mask & tri[2].mask != 0 {
        return;
    }
    if mask == 0 {
        return emit(tri, edges);
    }
    let poly = {
        let mut var = var.map(|v| v.borrow_mut());
        clip_triangle(tri, edges, mask, map, flat, user, var.as_deref_mut())
    };
    let (v, boundary) = (&poly.verts, &poly.boundary);
    let n = v.len();
    for i in 2..n {
        // emit_poly: (v[i-1], v[i], v0), the provoking vertex last; of the
        // fan's edges only the polygon's own can be boundaries.
        let edges = [boundary[i - 1], i == n - 1 && boundary[i], i == 2 && boundary[0]];
        emit([&v[i - 1], &v[i], &v[0]], edges);
    }
}

/// What a filled, unshaded, unselected triangle needs: a draw's state for
/// [`band`] threads (plain values, so it may cross to another thread).
#[derive(Clone, Copy)]
struct Fill {
    ops: FragmentOps,
    region: DrawRegion,
    facing: Facing,
    flat: bool,
    /// Colour planes are constants: flat shading, or one uniform colour.
    constant_color: bool,
    two_side: bool,
    /// The enabled user clip planes.
    user: UserPlanes,
    map: WindowMap,
}

impl Fill {
    /// Rasterize one triangle in window space, with its varyings if the draw is shaded.
    fn rasterize(&self, fb: &mut Target<'_>, s: [&ScreenVertex; 3], tex: Option<(&Shading, [&Varyings; 3])>) {
        draw_triangle(fb, &self.ops, self.region, &self.facing, s, self.constant_color, self.two_side, tex)
    }
}

/// Several threads rasterizing one draw's filled triangles, each band of
/// rows by one thread ([`crate::raster::bins`]).
mod band {
    use super::{Fill, Vert, clipped};
    use crate::raster::bins::Bins;
    use crate::raster::framebuffer::Target;
    use crate::raster::setup::Varyings;
    use crate::raster::shading::Shading;
    use crate::raster::triangle::DrawRegion;
    use crate::raster::workers;
    use crate::tnl::assemble::Tri;
    use std::cell::RefCell;
    use std::sync::Mutex;

    /// Work, in pixels of triangle bounding boxes plus [`TRIANGLE_PIXELS`]
    /// per triangle, below which a draw stays on its thread: binning and the
    /// hand-off cost more than a second thread saves. Measured on the 2-core
    /// CI machine: `lecture_sphere`'s 16 strips of ~5,000 pixels each, banded
    /// from this threshold, take 0.50 ms a frame against 0.66 on one thread
    /// (a threshold of 64,000, which leaves them on one, 0.68).
    const MIN_WORK: i64 = 4_000;

    /// Work worth waking parked threads for (0.1–0.2 ms at 5–10 ns a
    /// fragment; a parked worker starts 50–90 µs after the wake-up, see
    /// `workers::run`): a lecture sphere's textured strips, or its first
    /// draws when the frame's clear was too small to wake them.
    const WAKING_WORK: i64 = 20_000;

    /// A triangle's set-up, in pixels of fill: what a pixel-less triangle of
    /// a dense mesh costs the rasterizer.
    const TRIANGLE_PIXELS: i64 = 16;

    /// Triangles whose bounding boxes estimate a draw's pixels: a draw of
    /// more is sampled at this many, evenly spread (measuring every one of
    /// 100,000 immediate-mode triangles cost a tenth of the frame).
    const SAMPLED: usize = 256;

    /// Whether the draw has enough work for the pool's threads (and then
    /// whether enough to wake them, see [`WAKING_WORK`]): the
    /// triangles' bounding boxes inside the region, summed over a sample of
    /// them and scaled to them all. Only speed depends on it.
    pub fn worth_it(tris: &[Tri], verts: &[Vert], region: DrawRegion) -> Option<bool> {
        if workers::threads() < 2 {
            return None;
        }
        let stride = tris.len().div_ceil(SAMPLED).max(1);
        let mut pixels = 0i64;
        for t in tris.iter().step_by(stride) {
            let s = t.v.map(|i| &verts[i as usize].screen);
            // Clipped vertices count as the whole region (clamped below).
            let lo = |a: f32, b: f32, c: f32| a.min(b).min(c);
            let hi = |a: f32, b: f32, c: f32| a.max(b).max(c);
            let (x0, x1) = (lo(s[0].x, s[1].x, s[2].x), hi(s[0].x, s[1].x, s[2].x));
            let (y0, y1) = (lo(s[0].y, s[1].y, s[2].y), hi(s[0].y, s[1].y, s[2].y));
            let clamp = |v: f32, a: i32, b: i32| if v.is_nan() { b as i64 } else { v.clamp(a as f32, b as f32) as i64 };
            let w = clamp(x1, region.x0, region.x1) - clamp(x0, region.x0, region.x1);
            let h = clamp(y1, region.y0, region.y1) - clamp(y0, region.y0, region.y1);
            pixels += w.max(0) * h.max(0);
        }
        let work = pixels.saturating_mul(stride as i64).saturating_add(tris.len() as i64 * TRIANGLE_PIXELS);
        let large = work >= WAKING_WORK;
        (work >= MIN_WORK && workers::shares(large)).then_some(large)
    }

    thread_local! {
        /// The bins of each part of a draw's triangles, kept from draw to draw.
        static BINS: RefCell<Vec<Bins>> = const { RefCell::new(Vec::new()) };
    }

    /// Triangles a part of a draw binned by one thread holds at least: fewer
    /// are binned by the caller alone (a hand-off to a spinning worker costs
    /// about what binning 200 triangles does).
    const BIN_PART: usize = 8_192;

    /// Draw `tris` with `fill` (and `shading`, the draw's varyings) into
    /// `target`. Triangles that cross a clip plane are clipped here first,
    /// their new vertices (and varyings) kept beside the draw's; a draw with
    /// no vertex outside a plane (`clipping` false) is binned in parts on
    /// the pool's threads, each part into bins of its own, and every band
    /// then draws the parts' triangles part after part — the command order.
    /// `large`: worth waking parked threads for.
    pub fn draw(
        fill: Fill,
        target: Target<'_>,
        tris: &[Tri],
        verts: &[Vert],
        clipping: bool,
        shading: Option<(&Shading, &RefCell<Vec<Varyings>>)>,
        large: bool,
    ) {
        let mut parts = BINS.with(|b| std::mem::take(&mut *b.borrow_mut()));
        let count = if clipping { 1 } else { (tris.len() / BIN_PART).clamp(1, 2 * workers::threads()) };
        if parts.len() < count {
            parts.resize_with(count, Bins::default);
        }
        let parts_used = &mut parts[..count];
        parts_used.iter_mut().for_each(|b| b.reset(fill.region));
        let mut extra: Vec<Vert> = Vec::new();
        let base = verts.len() as u32;
        let var = shading.map(|(_, v)| v);
        // A triangle inside every plane goes to its bands as it is.
        let bin_inside = |bins: &mut Bins, t: &Tri| {
            let (lo, hi) = y_range(t.v.map(|i| &verts[i as usize]));
            bins.add(t.v, lo, hi);
        };
        if count == 1 {
            let bins = &mut parts_used[0];
            for t in tris {
                let tri = t.v.map(|i| &verts[i as usize]);
                if tri[0].mask | tri[1].mask | tri[2].mask == 0 {
                    bin_inside(bins, t);
                    continue;
                }
                clipped(tri, [true; 3], &fill.map, fill.flat, &fill.user, var, |c, _| {
                    let first = base + extra.len() as u32;
                    extra.extend(c.iter().map(|v| **v));
                    let (lo, hi) = y_range(c);
                    bins.add([first, first + 1, first + 2], lo, hi);
                });
            }
        } else {
            let per_part = tris.len().div_ceil(count);
            let cells: Vec<Mutex<&mut Bins>> = parts_used.iter_mut().map(Mutex::new).collect();
            workers::run(count, 0, large, &|k| {
                let mut bins = cells[k].lock().unwrap_or_else(|e| e.into_inner());
                let part = &tris[(k * per_part).min(tris.len())..((k + 1) * per_part).min(tris.len())];
                part.iter().for_each(|t| bin_inside(&mut bins, t));
            });
        }
        let parts_used = &parts[..count];
        let vert = |i: u32| if i < base { &verts[i as usize] } else { &extra[(i - base) as usize] };
        let varyings = var.map(|v| v.borrow());
        let shading = shading.map(|(sh, _)| sh).zip(varyings.as_deref().map(Vec::as_slice));
        // Each band's rows, to be taken by the thread that draws the band
        // (every part has the same bands).
        let bands = &parts_used[0];
        let mut rest = Some(target);
        let targets: Vec<Mutex<Option<Target<'_>>>> = (0..bands.len())
            .map(|k| {
                let (_, end) = bands.rows(k);
                let (band, after) = rest.take().map(|t| t.split_rows(end as usize)).unzip();
                rest = after;
                Mutex::new(band)
            })
            .collect();
        workers::run(bands.len(), bands.first_band(), large, &|k| {
            let Some(mut fb) = targets[k].lock().unwrap_or_else(|e| e.into_inner()).take() else { return };
            let (y0, y1) = bands.rows(k);
            let fill = Fill { region: DrawRegion { y0, y1, ..fill.region }, ..fill };
            for t in parts_used.iter().flat_map(|bins| bins.band(k)) {
                let v = t.map(vert);
                let tex = shading.map(|(sh, var)| (sh, v.map(|p| &var[p.attr as usize])));
                fill.rasterize(&mut fb, [&v[0].screen, &v[1].screen, &v[2].screen], tex);
            }
        });
        drop(targets);
        BINS.with(|b| *b.borrow_mut() = parts);
    }

    /// The lowest and highest window y of a triangle's vertices.
    fn y_range(s: [&Vert; 3]) -> (f32, f32) {
        let y = s.map(|v| v.screen.y);
        (y[0].min(y[1]).min(y[2]), y[0].max(y[1]).max(y[2]))
    }
}

impl DrawContext<'_> {
    fn triangle(&self, fb: &mut Target<'_>, tri: [&Vert; 3], edges: [bool; 3]) {
        let var = self.shading.map(|(_, v)| v);
        clipped(tri, edges, &self.fill.map, self.fill.flat, &self.fill.user, var, |t, e| self.setup_triangle(fb, t, e));
    }

    fn setup_triangle(&self, fb: &mut Target<'_>, tri: [&Vert; 3], edges: [bool; 3]) {
        let s = [&tri[0].screen, &tri[1].screen, &tri[2].screen];
        if let Some(capture) = self.select {
            // Culled triangles (zero-area ones too, when culling) make no hit.
            let (area, _) = fixed_area(s);
            let culling = self.fill.facing.cull_front || self.fill.facing.cull_back;
            if culling && (area == 0 || self.facing_culls(area)) {
                return;
            }
            if let Capture::Feedback(out, layout) = capture {
                return self.feedback_triangle(out, layout, tri, edges, area);
            }
            return s.iter().for_each(|v| self.hit(v.z));
        }
        let var = self.shading.map(|(sh, v)| (sh, v.borrow()));
        let attrs = |k: usize| var.as_ref().map(|(sh, v)| (*sh, &v[tri[k].attr as usize]));
        let mode = if self.polygon_mode == [PolygonMode::Fill; 2] {
            PolygonMode::Fill
        } else {
            let (area, _) = fixed_area(s);
            if area == 0 {
                return;
            }
            let front = is_front(area, &self.fill.facing);
            if (front && self.fill.facing.cull_front) || (!front && self.fill.facing.cull_back) {
                return;
            }
            self.polygon_mode[usize::from(!front)]
        };
        // draw's offset stage moves a triangle's vertices before it is
        // filled, outlined or drawn as points.
        let offset = self.draw_offset.and_then(|o| match mode {
            PolygonMode::Fill => o[0],
            PolygonMode::Line => o[1],
            PolygonMode::Point => o[2],
        });
        let moved = offset.map(|o| {
            let dz = crate::raster::fragment::draw_stage_depth_offset(s.map(|v| [v.x, v.y, v.z]), o);
            s.map(|v| ScreenVertex { z: (v.z + dz).clamp(0.0, 1.0), ..*v })
        });
        let s = match &moved {
            Some(m) => [&m[0], &m[1], &m[2]],
            None => s,
        };
        match mode {
            PolygonMode::Fill => {
                self.fill.rasterize(fb, s, var.as_ref().map(|(sh, v)| (*sh, tri.map(|t| &v[t.attr as usize]))))
            }
            // Mesa's unfilled stage: an edge (or its first vertex) is drawn when it is a
            // polygon boundary and the vertex starting it has its edge flag set;
            // lines in the order v2→v0, v0→v1, v1→v2.
            PolygonMode::Line => {
                for k in [2, 0, 1] {
                    if edges[k] && tri[k].edge {
                        let (a, b) = (s[k], s[(k + 1) % 3]);
                        let mut b2 = *b;
                        if self.fill.flat {
                            b2.color = s[2].color;
                            b2.spec = s[2].spec;
                        }
                        self.stippled_line(
                            fb,
                            [a, &b2],
                            attrs(k).zip(attrs((k + 1) % 3)).map(|((sh, va), (_, vb))| (sh, [va, vb])),
                        );
                    }
                }
            }
            PolygonMode::Point => {
                for (k, v) in s.iter().enumerate() {
                    if edges[k] && tri[k].edge {
                        let colors = if self.fill.flat { (s[2].color, s[2].spec) } else { (v.color, v.spec) };
                        self.draw_point(fb, v, colors, attrs(k));
                    }
                }
            }
        }
    }

    fn line(&self, fb: &mut Target<'_>, a: &Vert, b: &Vert) {
        // Lines are clipped against the whole view volume and the user
        // planes: llvmpipe keeps no x/y guard band for them when the
        // drawable has a depth buffer, and a smooth line's end caps are where
        // the volume cuts it. Only the planes an end lies outside (the vertex
        // stage's outcodes) can cut the segment, as in Mesa's do_clip_line.
        if a.mask & b.mask != 0 || !a.clip.iter().chain(&b.clip).all(|c| c.is_finite()) {
            return;
        }
        let (mut a, mut b, provoking) = (*a, *b, b.screen);
        let mut planes = a.mask | b.mask;
        while planes != 0 {
            let plane = planes.trailing_zeros() as usize;
            planes &= planes - 1;
            let da = clip::plane_distance(&a.clip, plane, &self.fill.user);
            let db = clip::plane_distance(&b.clip, plane, &self.fill.user);
            if !(da.is_finite() && db.is_finite()) || (da < 0.0 && db < 0.0) {
                return;
            }
            let mut var = self.shading.map(|(_, v)| v.borrow_mut());
            if da < 0.0 {
                a = clip::interpolate(da / (da - db), &a, &b, &self.fill.map, var.as_deref_mut());
            } else if db < 0.0 {
                b = clip::interpolate(db / (db - da), &b, &a, &self.fill.map, var.as_deref_mut());
            }
        }
        if a.clip[3] <= 0.0 || b.clip[3] <= 0.0 {
            return;
        }
        if self.fill.flat {
            // A flat line keeps its last vertex's colours where clipping cut
            // that end (clip_line's copy_flat).
            let s = &mut b.screen;
            (s.color, s.spec, s.back, s.back_spec) =
                (provoking.color, provoking.spec, provoking.back, provoking.back_spec);
        }
        if let Some(Capture::Feedback(out, layout)) = self.select {
            // Mesa's feedback stage marks a reset only where draw's unfilled
            // stage restarts the stipple (outlines), never for lines.
            out.borrow_mut().push(GL_LINE_TOKEN as f32);
            self.feedback_vertex(out, layout, &a);
            return self.feedback_vertex(out, layout, &b);
        }
        if self.select.is_some() {
            self.hit(a.screen.z);
            return self.hit(b.screen.z);
        }
        let var = self.shading.map(|(sh, v)| (sh, v.borrow()));
        let attrs = var.as_ref().map(|(sh, v)| (*sh, [&v[a.attr as usize], &v[b.attr as usize]]));
        self.stippled_line(fb, [&a.screen, &b.screen], attrs);
    }

    /// Selection: a vertex at window depth `z` of a primitive inside the clip volume.
    fn hit(&self, z: f32) {
        if let Some(Capture::Select(sel)) = self.select {
            sel.set(Some(sel.get().map_or((z, z), |(lo, hi)| (lo.min(z), hi.max(z)))));
        }
    }

    /// Feedback of one vertex: window x, y (GL's, from the bottom), z, clip
    /// w, the colour its face is lit with, unit 0's texture coordinates.
    fn feedback_vertex(&self, out: &std::cell::RefCell<Vec<f32>>, layout: FeedbackLayout, v: &Vert) {
        let mut o = out.borrow_mut();
        let s = &v.screen;
        o.extend([s.x, self.height - s.y]);
        if layout.z {
            o.push(s.z);
        }
        if layout.w {
            o.push(v.clip[3]);
        }
        if layout.color {
            o.extend(s.color);
        }
        if layout.texture {
            let t = self.shading.map_or([0.0, 0.0, 0.0, 1.0], |(_, vs)| vs.borrow()[v.attr as usize].tex[0]);
            o.extend(t);
        }
    }

    /// Feedback of a triangle: as a polygon when filled, else its outline's
    /// lines or its points (the edges Mesa's unfilled stage draws).
    fn feedback_triangle(
        &self,
        out: &std::cell::RefCell<Vec<f32>>,
        layout: FeedbackLayout,
        tri: [&Vert; 3],
        edges: [bool; 3],
        area: i64,
    ) {
        let mode = if self.polygon_mode == [PolygonMode::Fill; 2] {
            PolygonMode::Fill
        } else {
            self.polygon_mode[usize::from(!is_front(area, &self.fill.facing))]
        };
        match mode {
            PolygonMode::Fill => {
                out.borrow_mut().extend([GL_POLYGON_TOKEN as f32, 3.0]);
                for v in tri {
                    self.feedback_vertex(out, layout, v);
                }
            }
            PolygonMode::Line => {
                // An outline that restarts the stipple starts with a reset token.
                for k in [2, 0, 1] {
                    if edges[k] && tri[k].edge {
                        let token = if self.stipple_counter.get() == 0 { GL_LINE_RESET_TOKEN } else { GL_LINE_TOKEN };
                        self.stipple_counter.set(1);
                        out.borrow_mut().push(token as f32);
                        self.feedback_vertex(out, layout, tri[k]);
                        self.feedback_vertex(out, layout, tri[(k + 1) % 3]);
                    }
                }
            }
            PolygonMode::Point => {
                for k in 0..3 {
                    if edges[k] && tri[k].edge {
                        out.borrow_mut().push(GL_POINT_TOKEN as f32);
                        self.feedback_vertex(out, layout, tri[k]);
                    }
                }
            }
        }
    }

    /// Whether culling removes a triangle of signed fixed-point `area`.
    fn facing_culls(&self, area: i64) -> bool {
        let front = is_front(area, &self.fill.facing);
        (front && self.fill.facing.cull_front) || (!front && self.fill.facing.cull_back)
    }

    /// A line through the stipple, as draw's stipple stage cuts it: the
    /// pattern advances one bit per pixel of the major axis (factor pixels a
    /// bit), and each run of set bits is drawn as its own segment, its ends
    /// interpolated in window space.
    fn stippled_line(
        &self,
        fb: &mut Target<'_>,
        [a, b]: [&ScreenVertex; 2],
        attrs: Option<(&Shading, [&Varyings; 2])>,
    ) {
        let draw = |fb: &mut Target<'_>, p: &ScreenVertex, q: &ScreenVertex, at: Option<(&Shading, [&Varyings; 2])>| {
            let (ops, region, flat) = (&self.fill.ops, self.fill.region, self.fill.constant_color);
            if !(self.smooth.0 && draw_smooth_line(fb, ops, region, p, q, self.line_width, flat, at)) {
                draw_line(fb, ops, region, p, q, self.line_width, flat, at)
            }
        };
        let Some((factor, pattern)) = self.stipple else {
            return draw(fb, a, b, attrs);
        };
        // st/mesa's line_rectangular (set for smooth lines): the pattern
        // runs along the Euclidean length, else along the major axis.
        let (dx, dy) = ((a.x - b.x).abs(), (a.y - b.y).abs());
        let length = if self.smooth.0 { (dx * dx + dy * dy).sqrt() } else { dx.max(dy) };
        let pixels = if length.is_finite() { length.ceil() as u32 } else { 0 };
        let counter = self.stipple_counter.get();
        let on = |i: u32| pattern >> ((counter.wrapping_add(i) / factor) & 0xf) & 1 != 0;
        // emit_segment: an end inside the line is interpolated, an end of the line kept.
        let segment = |fb: &mut Target<'_>, t0: f32, t1: f32| {
            let p = if t0 > 0.0 { lerp_screen(a, b, t0) } else { *a };
            let mut q = if t1 < 1.0 { lerp_screen(a, b, t1) } else { *b };
            if self.fill.constant_color {
                // Flat or uniform colour: the line's own (its last vertex's) colour.
                (q.color, q.spec) = (b.color, b.spec);
            }
            match attrs {
                None => draw(fb, &p, &q, None),
                Some((sh, [va, vb])) => {
                    let vp = if t0 > 0.0 { lerp_varyings(va, vb, t0) } else { *va };
                    let vq = if t1 < 1.0 { lerp_varyings(va, vb, t1) } else { *vb };
                    draw(fb, &p, &q, Some((sh, [&vp, &vq])));
                }
            }
        };
        let (mut state, mut start) = (false, 0.0f32);
        for i in 0..pixels {
            let bit = on(i);
            if bit != state {
                if state {
                    segment(fb, start / length, i as f32 / length);
                } else {
                    start = i as f32;
                }
                state = bit;
            }
        }
        if state && start < length {
            segment(fb, start / length, 1.0);
        }
        self.stipple_counter.set(counter.wrapping_add(pixels));
    }

    fn point(&self, fb: &mut Target<'_>, v: &Vert) {
        // Outside near, far or a user plane: gone (x and y by the region).
        if v.mask & !0b1111 != 0 || v.clip[3].is_nan() || v.clip[3] <= 0.0 {
            return;
        }
        if let Some(Capture::Feedback(out, layout)) = self.select {
            out.borrow_mut().push(GL_POINT_TOKEN as f32);
            return self.feedback_vertex(out, layout, v);
        }
        if self.select.is_some() {
            return self.hit(v.screen.z);
        }
        let var = self.shading.map(|(sh, vs)| (sh, vs.borrow()));
        let attrs = var.as_ref().map(|(sh, vs)| (*sh, &vs[v.attr as usize]));
        self.draw_point(fb, &v.screen, (v.screen.color, v.screen.spec), attrs);
    }

    /// Draw the point at `s` in `colors` (primary, secondary), smooth or not.
    fn draw_point(
        &self,
        fb: &mut Target<'_>,
        s: &ScreenVertex,
        colors: ([f32; 4], [f32; 4]),
        attrs: Option<(&Shading, &Varyings)>,
    ) {
        let (ops, region, size) = (&self.fill.ops, self.fill.region, self.point_size(s));
        let sized = (size, self.point_size_per_vertex);
        if !(self.smooth.1 && draw_smooth_point(fb, ops, region, s, sized, self.fill.constant_color, colors, attrs)) {
            draw_point(fb, ops, region, s, size, colors, attrs, self.sprite);
        }
    }

    /// The size a point at `v` is drawn.
    fn point_size(&self, v: &ScreenVertex) -> f32 {
        if self.point_size_per_vertex { v.size } else { self.point_size }
    }
}

/// `glRasterPos`: the current attributes at object position `position` taken
/// through the vertex stage as a vertex would be (transform, lighting,
/// texture coordinates); invalid when the point is clipped (frustum or user
/// planes), as Mesa's feedback stage finds.
pub fn raster_position(state: &State, fb_height: usize, position: [f32; 4]) -> crate::state::pixel::RasterPos {
    let mut rp = state.pixel.raster;
    let map = window_map(state, fb_height);
    let user = user_planes(state);
    let mut v = VertexIn::with_current(&state.current);
    v.position = position;
    let batch = Batch {
        vertices: vec![v],
        elements: Vec::new(),
        materials: vec![state.lighting.materials],
        uniform_color: false,
    };
    let all_units: Vec<usize> = (0..crate::texture::MAX_TEXTURE_UNITS).collect();
    let coords = TexCoordStage::new(state, &all_units);
    let mut verts = Vec::with_capacity(1);
    let mut varyings = Vec::with_capacity(1);
    vertex_stage(state, &map, &batch, &user, Some(&coords), &mut verts, Some(&mut varyings));
    let Some(out) = verts.pop() else {
        return rp;
    };
    if out.mask != 0 || !out.clip.iter().all(|c| c.is_finite()) {
        rp.valid = false;
        return rp;
    }
    let s = &out.screen;
    rp.valid = true;
    rp.window = [s.x, fb_height as f32 - s.y, s.z, s.oow];
    rp.color = s.color;
    // Unlit, Mesa's raster secondary colour is the current one as it is.
    rp.secondary = if state.lighting.enabled { s.spec } else { state.current.secondary_color };
    rp.texcoords = varyings.first().map_or(rp.texcoords, |v| v.tex);
    let eye = transform4(&state.transform.modelview.top().m, &position);
    // The fog coordinate Mesa keeps for the raster position: |z| in eye
    // space, or the current fog coordinate as it is (`_mesa_RasterPos`).
    rp.distance = if state.fog.from_coord { state.current.fog_coord } else { eye[2].abs() };
    rp
}
