//! Eight fragments of one row as the fragment pipeline holds them, in
//! AVX2 registers ([`F8`], [`I8`]): each operation the scalar path's, lane by
//! lane, so that the pixels are the one-at-a-time path's bits.

use crate::raster::setup::Plane;
pub use crate::simd::x8::{F8, I8};
use crate::state::enums::CompareFunc;

/// Fragments per group.
pub const N: usize = 8;

/// `[expr at k = 0, …, n − 1]` by a plain loop: `each!(4, |k| …)`. Not
/// `<[T; N]>::map` nor a function taking a closure: LLVM outlined those, and
/// an outlined helper is compiled without its caller's AVX2, so every
/// intrinsic in it became a call.
macro_rules! each {
    ($n:expr, |$k:ident| $e:expr) => {{
        let mut out = [Default::default(); $n];
        for $k in 0..$n {
            out[$k] = $e;
        }
        out
    }};
}
pub(crate) use each;

/// Eight fragments of row `py`, at x = `px`..`px + 8` — or, when
/// `scatter` names each lane's pixel, eight pixels anywhere (a thin line's,
/// eight along the line).
#[derive(Clone, Copy, Debug)]
pub struct Group {
    /// Buffer index of lane 0.
    pub i: usize,
    /// Lane 0's pixel x.
    pub px: i64,
    /// The row (y down).
    pub py: i64,
    /// Each lane's x as a float.
    pub x: F8,
    /// Each lane's row as a float.
    pub y: F8,
    /// The lanes with a fragment (mask).
    pub live: I8,
    /// Eight values from `i` lie inside the planes, so a group may load and
    /// store all eight (lanes without a fragment written back unchanged:
    /// masked stores were two thirds of the fill time on the AMD machines
    /// this runs on).
    pub whole: bool,
    /// Each lane's own buffer index, for a group whose lanes are not side
    /// by side in one row (`i`, `px` and `py` are then lane 0's, and `whole`
    /// is false); `None`: lane `l` is at `i + l`. The row kernels build
    /// their groups with `None` written out, so the compiler drops the
    /// scattered loads and stores from them.
    pub scatter: Option<[usize; N]>,
}

/// The buffers' values at a group's lanes: side by side from `i` (whole or
/// lane by lane, as [`I8::load_u32`] and its kin), or at each lane's own
/// index.
impl Group {
    /// The depth (or any 32-bit) values of the lanes of `mask`.
    #[inline(always)]
    pub fn load_u32(&self, buf: &[u32], mask: I8) -> I8 {
        match &self.scatter {
            Some(at) => read_at(buf, at, mask, |v| v as i32),
            None => I8::load_u32(buf, self.i, self.whole, mask),
        }
    }

    /// Store the lanes of `mask` of `v` (`old`: what [`Group::load_u32`] found).
    #[inline(always)]
    pub fn store_u32(&self, v: I8, buf: &mut [u32], old: I8, mask: I8) {
        match &self.scatter {
            Some(at) => write_at(v, buf, at, mask, |v| v as u32),
            None => v.store_u32(buf, self.i, self.whole, old, mask),
        }
    }

    /// The packed RGBA8 colours of the lanes of `mask`.
    #[inline(always)]
    pub fn load_rgba(&self, buf: &[[u8; 4]], mask: I8) -> I8 {
        match &self.scatter {
            Some(at) => read_at(buf, at, mask, i32::from_le_bytes),
            None => I8::load_rgba(buf, self.i, self.whole, mask),
        }
    }

    /// Store packed RGBA8 lanes (as [`Group::store_u32`]).
    #[inline(always)]
    pub fn store_rgba(&self, v: I8, buf: &mut [[u8; 4]], old: I8, mask: I8) {
        match &self.scatter {
            Some(at) => write_at(v, buf, at, mask, i32::to_le_bytes),
            None => v.store_rgba(buf, self.i, self.whole, old, mask),
        }
    }

    /// The stencil values of the lanes of `mask`.
    #[inline(always)]
    pub fn load_u8(&self, buf: &[u8], mask: I8) -> I8 {
        match &self.scatter {
            Some(at) => read_at(buf, at, mask, |v| v as i32),
            None => I8::load_u8(buf, self.i, self.whole, mask),
        }
    }

    /// Store the low bytes of the lanes of `mask` (as [`Group::store_u32`]).
    #[inline(always)]
    pub fn store_u8(&self, v: I8, buf: &mut [u8], old: I8, mask: I8) {
        match &self.scatter {
            Some(at) => write_at(v, buf, at, mask, |v| v as u8),
            None => v.store_u8(buf, self.i, self.whole, old, mask),
        }
    }
}

/// `buf[at[l]]` as lanes, for the lanes `l` of `mask` (others zero).
#[inline(always)]
fn read_at<T: Copy>(buf: &[T], at: &[usize; N], mask: I8, to_lane: impl Fn(T) -> i32) -> I8 {
    let mut a = [0i32; N];
    let m = mask.bits();
    for (l, v) in a.iter_mut().enumerate() {
        if m >> l & 1 != 0 {
            *v = to_lane(buf[at[l]]);
        }
    }
    I8::from_array(a)
}

/// `buf[at[l]] = v[l]` for the lanes `l` of `mask`.
#[inline(always)]
fn write_at<T>(v: I8, buf: &mut [T], at: &[usize; N], mask: I8, from_lane: impl Fn(i32) -> T) {
    let (a, m) = (v.to_array(), mask.bits());
    for (l, x) in a.iter().enumerate() {
        if m >> l & 1 != 0 {
            buf[at[l]] = from_lane(*x);
        }
    }
}

/// A plane at the group's eight pixels: `fma(dady, y, fma(dadx, x, a0))`,
/// as [`Plane::at_with`] fused.
#[inline(always)]
pub fn plane(p: &Plane, g: &Group) -> F8 {
    plane_at(p, g.x, g.y)
}

/// A plane at eight pixels (x, y).
#[inline(always)]
pub fn plane_at(p: &Plane, x: F8, y: F8) -> F8 {
    F8::splat(p.dady).mul_add(y, F8::splat(p.dadx).mul_add(x, F8::splat(p.a0)))
}

/// Lanes where `incoming FUNC stored` holds (values of at most 24 bits, so
/// the signed comparisons are exact).
#[inline(always)]
pub fn compare(func: CompareFunc, incoming: I8, stored: I8) -> I8 {
    match func {
        CompareFunc::Never => I8::zero(),
        CompareFunc::Less => stored.gt(incoming),
        CompareFunc::Equal => incoming.eq(stored),
        CompareFunc::Lequal => !incoming.gt(stored),
        CompareFunc::Greater => incoming.gt(stored),
        CompareFunc::Notequal => !incoming.eq(stored),
        CompareFunc::Gequal => !stored.gt(incoming),
        CompareFunc::Always => I8::splat(-1),
    }
}

/// Floats in [0, 1] (clamped, NaN → 0) to `scale`-step integers, rounded
/// half to even: `unorm8` (255) and `unorm24` (2²⁴ − 1) of eight lanes.
#[inline(always)]
pub fn unorm(v: F8, scale: f32) -> I8 {
    (v.clamp01() * F8::splat(scale)).round_to_int()
}

/// `alpha_unorm8` of eight lanes: `x·(255/256) + 2¹⁵`, whose low mantissa
/// byte is the 8-bit value.
#[inline(always)]
pub fn alpha_unorm8(v: F8) -> I8 {
    (v.clamp01() * F8::splat(255.0f32 / 256.0) + F8::splat(32768.0)).to_bits() & I8::splat(0xff)
}
