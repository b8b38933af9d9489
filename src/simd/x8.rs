//! Eight lanes in AVX2 registers: [`F8`] (`f32`) and [`I8`] (`i32`, also
//! the lane masks: all ones or zero), for the fragment pipeline and the
//! vertex stage's lighting (`F8` is a [`super::lanes::Lane`]).
//!
//! Each operation is the scalar one lane by lane — IEEE add, multiply,
//! divide and fused multiply-add; `cvtps2dq`'s round-half-even, which is
//! `f32::round_ties_even` for the in-range values it is used on; `maxps`
//! returning its second operand for a NaN, which is how the scalar clamps
//! `if c > 0 { c.min(1) } else { 0 }` treat one — so a lane's bits are the
//! scalar path's.
//!
//! The methods are `#[inline(always)]` wrappers of intrinsics: they become
//! single instructions inside a function compiled with AVX2 and FMA, and
//! must only be reached from one (the rasterizer checks
//! [`super::host_has_avx2_fma`] before it takes the eight-lane path).
#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;
use std::ops::{Add, BitAnd, BitOr, BitXor, Div, Mul, Not, Sub};

/// Eight `f32` lanes.
#[derive(Clone, Copy, Debug)]
pub struct F8(pub __m256);

/// Eight `i32` lanes; as a mask, each lane all ones (true) or zero.
#[derive(Clone, Copy, Debug)]
pub struct I8(pub __m256i);

// SAFETY (every `unsafe` block below): the intrinsics need AVX2 and FMA,
// which the only callers (the eight-lane path, entered after
// `host_has_avx2_fma`) are compiled with and have checked; loads and stores
// take their pointers from slices whose lengths the caller checked.

impl Default for F8 {
    #[inline(always)]
    fn default() -> F8 {
        F8::splat(0.0)
    }
}

impl Default for I8 {
    #[inline(always)]
    fn default() -> I8 {
        I8::zero()
    }
}

impl F8 {
    /// Every lane `v`.
    #[inline(always)]
    pub fn splat(v: f32) -> F8 {
        F8(unsafe { _mm256_set1_ps(v) })
    }
    /// The lanes `0, 1, …, 7` plus `base`.
    #[inline(always)]
    pub fn ramp(base: f32) -> F8 {
        F8(unsafe { _mm256_add_ps(_mm256_set1_ps(base), _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0)) })
    }
    /// Lanes 0, 0, 2, 2, 4, 4, 6, 6: each pair's first lane in both.
    #[inline(always)]
    pub fn even_pairs(self) -> F8 {
        F8(unsafe { _mm256_permute_ps::<0b10_10_00_00>(self.0) })
    }
    /// Lanes 1, 1, 3, 3, 5, 5, 7, 7: each pair's second lane in both.
    #[inline(always)]
    pub fn odd_pairs(self) -> F8 {
        F8(unsafe { _mm256_permute_ps::<0b11_11_01_01>(self.0) })
    }
    /// From an array.
    #[inline(always)]
    pub fn from_array(a: [f32; 8]) -> F8 {
        F8(unsafe { _mm256_loadu_ps(a.as_ptr()) })
    }
    /// `buf[i + l]` for the lanes `l` of `mask` inside `buf` (the others
    /// may hold any value of `buf`, or zero).
    #[inline(always)]
    pub fn load(buf: &[f32], i: usize, mask: I8) -> F8 {
        if let Some(s) = buf.get(i..i.saturating_add(8)) {
            return F8(unsafe { _mm256_loadu_ps(s.as_ptr()) });
        }
        let mut a = [0.0; 8];
        let m = mask.bits();
        for (l, v) in a.iter_mut().enumerate() {
            if m >> l & 1 != 0 {
                *v = buf.get(i + l).copied().unwrap_or(0.0);
            }
        }
        F8::from_array(a)
    }
    /// The colours `buf[i + l]` split into four channels' lanes, for the
    /// lanes `l` of `mask` inside `buf` (the others may hold any value of
    /// `buf`, or zero): eight 4-float loads and a transpose when all eight
    /// are inside.
    #[inline(always)]
    pub fn load_rgba(buf: &[[f32; 4]], i: usize, mask: I8) -> [F8; 4] {
        if let Some(s) = buf.get(i..i.saturating_add(8)) {
            // SAFETY: `s` holds eight colours of four floats.
            unsafe {
                // Colours k and k + 4 in the two halves, then each half's
                // 4×4 transpose. (Written out: closures here may be
                // outlined without AVX2.)
                let p = s.as_ptr().cast::<f32>();
                let a = [
                    _mm256_loadu2_m128(p.add(16), p),
                    _mm256_loadu2_m128(p.add(20), p.add(4)),
                    _mm256_loadu2_m128(p.add(24), p.add(8)),
                    _mm256_loadu2_m128(p.add(28), p.add(12)),
                ];
                let (xy01, zw01) = (_mm256_unpacklo_ps(a[0], a[1]), _mm256_unpackhi_ps(a[0], a[1]));
                let (xy23, zw23) = (_mm256_unpacklo_ps(a[2], a[3]), _mm256_unpackhi_ps(a[2], a[3]));
                return [
                    F8(_mm256_shuffle_ps::<0b01_00_01_00>(xy01, xy23)),
                    F8(_mm256_shuffle_ps::<0b11_10_11_10>(xy01, xy23)),
                    F8(_mm256_shuffle_ps::<0b01_00_01_00>(zw01, zw23)),
                    F8(_mm256_shuffle_ps::<0b11_10_11_10>(zw01, zw23)),
                ];
            }
        }
        let mut a = [[0.0; 8]; 4];
        let m = mask.bits();
        for l in 0..8 {
            if m >> l & 1 != 0 {
                let c = buf.get(i + l).copied().unwrap_or([0.0; 4]);
                for (channel, v) in a.iter_mut().zip(c) {
                    channel[l] = v;
                }
            }
        }
        [F8::from_array(a[0]), F8::from_array(a[1]), F8::from_array(a[2]), F8::from_array(a[3])]
    }
    /// To an array.
    #[inline(always)]
    pub fn to_array(self) -> [f32; 8] {
        let mut a = [0.0; 8];
        unsafe { _mm256_storeu_ps(a.as_mut_ptr(), self.0) };
        a
    }
    /// `self · b + c`, fused.
    #[inline(always)]
    pub fn mul_add(self, b: F8, c: F8) -> F8 {
        F8(unsafe { _mm256_fmadd_ps(self.0, b.0, c.0) })
    }
    /// `maxps(self, o)`: `o` where either is NaN.
    #[inline(always)]
    pub fn max(self, o: F8) -> F8 {
        F8(unsafe { _mm256_max_ps(self.0, o.0) })
    }
    /// `minps(self, o)`: `o` where either is NaN.
    #[inline(always)]
    pub fn min(self, o: F8) -> F8 {
        F8(unsafe { _mm256_min_ps(self.0, o.0) })
    }
    /// `if c > 0 { c.min(1) } else { 0 }` per lane (NaN → 0).
    #[inline(always)]
    pub fn clamp01(self) -> F8 {
        self.max(F8::splat(0.0)).min(F8::splat(1.0))
    }
    /// Round half to even to `i32` (`cvtps2dq` in the default rounding mode).
    #[inline(always)]
    pub fn round_to_int(self) -> I8 {
        I8(unsafe { _mm256_cvtps_epi32(self.0) })
    }
    /// The lanes' bits.
    #[inline(always)]
    pub fn to_bits(self) -> I8 {
        I8(unsafe { _mm256_castps_si256(self.0) })
    }
    /// `self > o` per lane (false for NaN).
    #[inline(always)]
    pub fn gt(self, o: F8) -> I8 {
        I8(unsafe { _mm256_castps_si256(_mm256_cmp_ps::<_CMP_GT_OQ>(self.0, o.0)) })
    }
    /// `self >= o` per lane (false for NaN).
    #[inline(always)]
    pub fn ge(self, o: F8) -> I8 {
        I8(unsafe { _mm256_castps_si256(_mm256_cmp_ps::<_CMP_GE_OQ>(self.0, o.0)) })
    }
    /// `self.is_nan()` per lane.
    #[inline(always)]
    pub fn is_nan(self) -> I8 {
        I8(unsafe { _mm256_castps_si256(_mm256_cmp_ps::<_CMP_UNORD_Q>(self.0, self.0)) })
    }
    /// `if m { a } else { b }` per lane.
    #[inline(always)]
    pub fn select(m: I8, a: F8, b: F8) -> F8 {
        F8(unsafe { _mm256_blendv_ps(b.0, a.0, _mm256_castsi256_ps(m.0)) })
    }
    /// `f32::floor` per lane.
    #[inline(always)]
    pub fn floor(self) -> F8 {
        F8(unsafe { _mm256_floor_ps(self.0) })
    }
    /// `f32::abs` per lane (the sign bit cleared).
    #[inline(always)]
    pub fn abs(self) -> F8 {
        F8(unsafe { _mm256_andnot_ps(_mm256_set1_ps(-0.0), self.0) })
    }
    /// Lanes of these bits.
    #[inline(always)]
    pub fn from_bits(b: I8) -> F8 {
        F8(unsafe { _mm256_castsi256_ps(b.0) })
    }
    /// Truncate to `i32` (`cvttps2dq`: `i32::MIN` for NaN or out of range).
    #[inline(always)]
    pub fn trunc_to_int(self) -> I8 {
        I8(unsafe { _mm256_cvttps_epi32(self.0) })
    }
}

macro_rules! f8_op {
    ($trait:ident, $method:ident, $intrinsic:ident) => {
        impl $trait for F8 {
            type Output = F8;
            #[inline(always)]
            fn $method(self, o: F8) -> F8 {
                F8(unsafe { $intrinsic(self.0, o.0) })
            }
        }
    };
}
f8_op!(Add, add, _mm256_add_ps);
f8_op!(Sub, sub, _mm256_sub_ps);
f8_op!(Mul, mul, _mm256_mul_ps);
f8_op!(Div, div, _mm256_div_ps);

impl I8 {
    /// Every lane `v`.
    #[inline(always)]
    pub fn splat(v: i32) -> I8 {
        I8(unsafe { _mm256_set1_epi32(v) })
    }
    /// Lanes `l < n` true.
    #[inline(always)]
    pub fn first(n: i64) -> I8 {
        let n = n.clamp(0, 8) as i32;
        I8(unsafe { _mm256_cmpgt_epi32(_mm256_set1_epi32(n), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)) })
    }
    /// All lanes false / zero.
    #[inline(always)]
    pub fn zero() -> I8 {
        I8(unsafe { _mm256_setzero_si256() })
    }
    /// From an array.
    #[inline(always)]
    pub fn from_array(a: [i32; 8]) -> I8 {
        I8(unsafe { _mm256_loadu_si256(a.as_ptr().cast()) })
    }
    /// To an array.
    #[inline(always)]
    pub fn to_array(self) -> [i32; 8] {
        let mut a = [0; 8];
        unsafe { _mm256_storeu_si256(a.as_mut_ptr().cast(), self.0) };
        a
    }
    /// Per-lane truth of a mask, one bit per lane.
    #[inline(always)]
    pub fn bits(self) -> u32 {
        unsafe { _mm256_movemask_ps(_mm256_castsi256_ps(self.0)) as u32 }
    }
    /// Whether any lane of a mask is true.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.bits() != 0
    }
    /// `self == o` per lane.
    #[inline(always)]
    pub fn eq(self, o: I8) -> I8 {
        I8(unsafe { _mm256_cmpeq_epi32(self.0, o.0) })
    }
    /// `self > o` per lane (signed).
    #[inline(always)]
    pub fn gt(self, o: I8) -> I8 {
        I8(unsafe { _mm256_cmpgt_epi32(self.0, o.0) })
    }
    /// Signed minimum per lane.
    #[inline(always)]
    pub fn min(self, o: I8) -> I8 {
        I8(unsafe { _mm256_min_epi32(self.0, o.0) })
    }
    /// Signed maximum per lane.
    #[inline(always)]
    pub fn max(self, o: I8) -> I8 {
        I8(unsafe { _mm256_max_epi32(self.0, o.0) })
    }
    /// Low 32 bits of the product per lane.
    #[inline(always)]
    pub fn mul_lo(self, o: I8) -> I8 {
        I8(unsafe { _mm256_mullo_epi32(self.0, o.0) })
    }
    /// Logical shift right by `N` bits.
    #[inline(always)]
    pub fn shr<const N: i32>(self) -> I8 {
        I8(unsafe { _mm256_srli_epi32::<N>(self.0) })
    }
    /// Shift left by `N` bits.
    #[inline(always)]
    pub fn shl<const N: i32>(self) -> I8 {
        I8(unsafe { _mm256_slli_epi32::<N>(self.0) })
    }
    /// `self & !o` per lane.
    #[inline(always)]
    pub fn and_not(self, o: I8) -> I8 {
        I8(unsafe { _mm256_andnot_si256(o.0, self.0) })
    }
    /// `if m { a } else { b }` per lane (by bytes of the mask).
    #[inline(always)]
    pub fn select(m: I8, a: I8, b: I8) -> I8 {
        I8(unsafe { _mm256_blendv_epi8(b.0, a.0, m.0) })
    }
    /// Arithmetic shift right by `N` bits.
    #[inline(always)]
    pub fn sar<const N: i32>(self) -> I8 {
        I8(unsafe { _mm256_srai_epi32::<N>(self.0) })
    }
    /// `v[idx[l]]` for the lanes of `mask` (0 elsewhere); every index of
    /// the mask must be in bounds, which is checked.
    #[inline(always)]
    pub fn gather<T: Copy>(v: &[T], idx: I8, mask: I8) -> I8 {
        const { assert!(size_of::<T>() == 4) };
        let len = I8::splat(v.len().min(i32::MAX as usize) as i32);
        let in_bounds = len.gt(idx) & idx.gt(I8::splat(-1));
        if mask.and_not(in_bounds).any() {
            return I8::zero();
        }
        // SAFETY: every index of the mask lies inside `v` (just checked);
        // lanes off the mask are not read.
        I8(unsafe { _mm256_mask_i32gather_epi32::<4>(_mm256_setzero_si256(), v.as_ptr().cast(), idx.0, mask.0) })
    }
    /// The four bytes of each lane, low first: the channels of packed
    /// RGBA8 lanes (little-endian, as [`I8::load_rgba`] reads them).
    #[inline(always)]
    pub fn bytes(self) -> [I8; 4] {
        let byte = I8::splat(0xff);
        [self & byte, self.shr::<8>() & byte, self.shr::<16>() & byte, self.shr::<24>()]
    }
    /// Packed lanes from four bytes each (values 0..=255), low first: the
    /// inverse of [`I8::bytes`].
    #[inline(always)]
    pub fn from_bytes(b: [I8; 4]) -> I8 {
        b[0] | b[1].shl::<8>() | b[2].shl::<16>() | b[3].shl::<24>()
    }
    /// The mask of one bit per lane (bit `l` for lane `l`).
    #[inline(always)]
    pub fn mask_of_bits(bits: u32) -> I8 {
        let lane_bit = I8::from_array([1, 2, 4, 8, 16, 32, 64, 128]);
        (I8::splat(bits as i32) & lane_bit).gt(I8::zero())
    }
    /// Lanes as floats.
    #[inline(always)]
    pub fn to_f32(self) -> F8 {
        F8(unsafe { _mm256_cvtepi32_ps(self.0) })
    }

    /// Eight `u32` from `buf[i..]`: all eight when `whole`, else the lanes
    /// of `mask` (others zero).
    #[inline(always)]
    pub fn load_u32(buf: &[u32], i: usize, whole: bool, mask: I8) -> I8 {
        load_words(buf, i, whole, mask, |v| v as i32)
    }

    /// Store the lanes of `mask` to `buf[i..]`: when `whole`, all eight
    /// (`old`, what [`I8::load_u32`] found, where the mask is false).
    #[inline(always)]
    pub fn store_u32(self, buf: &mut [u32], i: usize, whole: bool, old: I8, mask: I8) {
        store_words(self, buf, i, whole, old, mask, |v| v as u32)
    }

    /// Eight RGBA8 pixels from `buf[i..]` as packed little-endian lanes (as
    /// [`I8::load_u32`]).
    #[inline(always)]
    pub fn load_rgba(buf: &[[u8; 4]], i: usize, whole: bool, mask: I8) -> I8 {
        load_words(buf, i, whole, mask, i32::from_le_bytes)
    }

    /// Store packed RGBA8 lanes (as [`I8::store_u32`]).
    #[inline(always)]
    pub fn store_rgba(self, buf: &mut [[u8; 4]], i: usize, whole: bool, old: I8, mask: I8) {
        store_words(self, buf, i, whole, old, mask, i32::to_le_bytes)
    }

    /// Eight `u8` from `buf[i..]` widened to lanes (as [`I8::load_u32`]).
    #[inline(always)]
    pub fn load_u8(buf: &[u8], i: usize, whole: bool, mask: I8) -> I8 {
        if whole {
            let s: [u8; 8] = buf[i..i + 8].try_into().unwrap_or([0; 8]);
            I8(unsafe { _mm256_cvtepu8_epi32(_mm_loadl_epi64(s.as_ptr().cast())) })
        } else {
            read_lanes(buf, i, mask, |v| v as i32)
        }
    }

    /// Store the low bytes of the lanes of `mask` to `buf[i..]` (as [`I8::store_u32`]).
    #[inline(always)]
    pub fn store_u8(self, buf: &mut [u8], i: usize, whole: bool, old: I8, mask: I8) {
        let merged = I8::select(mask, self, old);
        if whole {
            let s = &mut buf[i..i + 8];
            // Each lane's low byte, gathered into the low four bytes of each
            // half, the halves' words side by side: one 8-byte store where a
            // byte at a time had been eight extractions and bounds checks.
            // SAFETY: `s` holds the eight bytes stored (the intrinsics: AVX2,
            // which every caller of the eight-wide path has checked).
            unsafe {
                let low_bytes = _mm256_setr_epi8(
                    0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, //
                    0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,
                );
                let b = _mm256_shuffle_epi8(merged.0, low_bytes);
                let packed = _mm_unpacklo_epi32(_mm256_castsi256_si128(b), _mm256_extracti128_si256::<1>(b));
                _mm_storel_epi64(s.as_mut_ptr().cast(), packed);
            }
        } else {
            write_lanes(merged, buf, i, mask, |v| v as u8);
        }
    }
}

macro_rules! i8_op {
    ($trait:ident, $method:ident, $intrinsic:ident) => {
        impl $trait for I8 {
            type Output = I8;
            #[inline(always)]
            fn $method(self, o: I8) -> I8 {
                I8(unsafe { $intrinsic(self.0, o.0) })
            }
        }
    };
}
i8_op!(Add, add, _mm256_add_epi32);
i8_op!(Sub, sub, _mm256_sub_epi32);
i8_op!(BitAnd, bitand, _mm256_and_si256);
i8_op!(BitOr, bitor, _mm256_or_si256);
i8_op!(BitXor, bitxor, _mm256_xor_si256);

/// The four 8-bit channels of eight lanes (packed as in an [`I8`]) widened
/// to 16-bit words, so one instruction works on all four channels of
/// eight lanes: llvmpipe's AoS filtering. In two registers, as AVX2's
/// unpacks work within 128-bit halves: `lo` holds lanes 0, 1, 4, 5 and `hi`
/// lanes 2, 3, 6, 7.
#[derive(Clone, Copy, Debug)]
pub struct Bytes16 {
    lo: __m256i,
    hi: __m256i,
}

impl Bytes16 {
    /// Each lane's four bytes, widened.
    #[inline(always)]
    pub fn widen(v: I8) -> Bytes16 {
        let zero = unsafe { _mm256_setzero_si256() };
        Bytes16 { lo: unsafe { _mm256_unpacklo_epi8(v.0, zero) }, hi: unsafe { _mm256_unpackhi_epi8(v.0, zero) } }
    }
    /// Each lane's value (at most 16 bits) on each of its four words.
    #[inline(always)]
    pub fn per_lane(w: I8) -> Bytes16 {
        let twice = unsafe { _mm256_or_si256(w.0, _mm256_slli_epi32::<16>(w.0)) };
        Bytes16 {
            lo: unsafe { _mm256_unpacklo_epi32(twice, twice) },
            hi: unsafe { _mm256_unpackhi_epi32(twice, twice) },
        }
    }
    /// Back to packed bytes (saturating, which values of 0..=255 never need).
    #[inline(always)]
    pub fn narrow(self) -> I8 {
        I8(unsafe { _mm256_packus_epi16(self.lo, self.hi) })
    }
    /// llvmpipe's 8-bit lerp `a + ((w·(b − a) + 128) >> 8)` per word, for
    /// bytes `a`, `b` and weights `w` in 0..=255, as `(a·2⁸ + w·(b − a) +
    /// 128) >> 8` (the same value: `a·2⁸` is a multiple of 2⁸, so the floor
    /// of the shift does not change by it). That sum is `a·(2⁸ − w) + w·b +
    /// 128`, in [0, 65408]: wrapping 16-bit arithmetic gives it exactly, and a
    /// logical shift its floor.
    #[inline(always)]
    pub fn lerp(w: Bytes16, a: Bytes16, b: Bytes16) -> Bytes16 {
        #[inline(always)]
        fn half(w: __m256i, a: __m256i, b: __m256i) -> __m256i {
            unsafe {
                let scaled = _mm256_slli_epi16::<8>(a);
                let step = _mm256_mullo_epi16(w, _mm256_sub_epi16(b, a));
                let sum = _mm256_add_epi16(_mm256_add_epi16(scaled, step), _mm256_set1_epi16(128));
                _mm256_srli_epi16::<8>(sum)
            }
        }
        Bytes16 { lo: half(w.lo, a.lo, b.lo), hi: half(w.hi, a.hi, b.hi) }
    }
}

impl Not for I8 {
    type Output = I8;
    #[inline(always)]
    fn not(self) -> I8 {
        I8(unsafe { _mm256_xor_si256(self.0, _mm256_set1_epi32(-1)) })
    }
}

/// Eight 4-byte values from `buf[i..]`: one load when `whole`, else the
/// lanes of `mask` one by one.
#[inline(always)]
fn load_words<T: Copy>(buf: &[T], i: usize, whole: bool, mask: I8, to_lane: impl Fn(T) -> i32) -> I8 {
    const { assert!(size_of::<T>() == 4) };
    if whole {
        let s = &buf[i..i + 8];
        I8(unsafe { _mm256_loadu_si256(s.as_ptr().cast()) })
    } else {
        read_lanes(buf, i, mask, to_lane)
    }
}

/// Store the lanes of `mask` as 4-byte values to `buf[i..]`: when `whole`,
/// all eight in one store (`old` where the mask is false).
#[inline(always)]
fn store_words<T>(v: I8, buf: &mut [T], i: usize, whole: bool, old: I8, mask: I8, from_lane: impl Fn(i32) -> T) {
    const { assert!(size_of::<T>() == 4) };
    if whole {
        let s = &mut buf[i..i + 8];
        let v = I8::select(mask, v, old);
        unsafe { _mm256_storeu_si256(s.as_mut_ptr().cast(), v.0) };
    } else {
        write_lanes(v, buf, i, mask, from_lane);
    }
}

/// `buf[i + l]` as lanes, for the lanes `l` of `mask` (others zero): the
/// per-lane loads of a group at the end of the planes.
#[inline(always)]
fn read_lanes<T: Copy>(buf: &[T], i: usize, mask: I8, to_lane: impl Fn(T) -> i32) -> I8 {
    let mut a = [0i32; 8];
    let m = mask.bits();
    for (l, v) in a.iter_mut().enumerate() {
        if m >> l & 1 != 0 {
            *v = to_lane(buf[i + l]);
        }
    }
    I8::from_array(a)
}

/// `buf[i + l] = v[l]` for the lanes `l` of `mask` (the per-lane stores).
#[inline(always)]
fn write_lanes<T>(v: I8, buf: &mut [T], i: usize, mask: I8, from_lane: impl Fn(i32) -> T) {
    let (a, m) = (v.to_array(), mask.bits());
    for (l, x) in a.iter().enumerate() {
        if m >> l & 1 != 0 {
            buf[i + l] = from_lane(*x);
        }
    }
}

impl std::ops::Neg for F8 {
    type Output = F8;
    /// The sign bit flipped, as the scalar `-a`.
    #[inline(always)]
    fn neg(self) -> F8 {
        F8(unsafe { _mm256_xor_ps(self.0, _mm256_set1_ps(-0.0)) })
    }
}

/// The vertex stage's lanes ([`super::lanes::Lane`]) in AVX2 registers.
/// Each method is the scalar `f32` operation lane by lane. `f32::max`/`min`
/// (IEEE maxNum/minNum: a NaN operand gives the other) are `maxps(self, o)`
/// with a NaN `o` replaced by `self`. Which zero `max(-0.0, 0.0)` gives IEEE
/// leaves open, and LLVM's scalar lowering picks by what it can prove of the
/// operands; for `x.max(constant)`, the only form the lighting uses, it emits
/// `maxss(x, constant)` — the constant's zero, as here. `f32::clamp` is its
/// two compares and selects. (The inherent [`F8::max`]/[`F8::min`] are the
/// bare instructions, for the fragment pipeline's clamps.)
impl super::lanes::Lane for F8 {
    type Mask = I8;
    #[inline(always)]
    fn splat(v: f32) -> Self {
        F8::splat(v)
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        F8::select(o.is_nan(), self, self.max(o))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        F8::select(o.is_nan(), self, self.min(o))
    }
    #[inline(always)]
    fn clamp(self, lo: f32, hi: f32) -> Self {
        let (lo, hi) = (F8::splat(lo), F8::splat(hi));
        let x = F8::select(lo.gt(self), lo, self);
        F8::select(x.gt(hi), hi, x)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F8::abs(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F8(unsafe { _mm256_sqrt_ps(self.0) })
    }
    #[inline(always)]
    fn fmuladd(self, b: Self, c: Self) -> Self {
        // F8 runs only on hosts with FMA, where `mathfn::fmuladd` fuses.
        self.mul_add(b, c)
    }
    #[inline(always)]
    fn floor(self) -> Self {
        F8::floor(self)
    }
    #[inline(always)]
    fn pow2i(self) -> Self {
        // Exact for the integers [-127, 128] it is given: (v + 127) << 23.
        let e = unsafe { _mm256_add_epi32(_mm256_cvttps_epi32(self.0), _mm256_set1_epi32(127)) };
        F8(unsafe { _mm256_castsi256_ps(_mm256_slli_epi32::<23>(e)) })
    }
    #[inline(always)]
    fn exponent_mantissa(self) -> (Self, Self) {
        let bits = self.to_bits().0;
        let exponent = unsafe {
            _mm256_sub_epi32(
                _mm256_srli_epi32::<23>(_mm256_and_si256(bits, _mm256_set1_epi32(0x7f80_0000))),
                _mm256_set1_epi32(127),
            )
        };
        let mantissa = unsafe {
            _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x007f_ffff)), _mm256_set1_epi32(0x3f80_0000))
        };
        (F8(unsafe { _mm256_cvtepi32_ps(exponent) }), F8::from_bits(I8(mantissa)))
    }
    #[inline(always)]
    fn is_nan(self) -> Self::Mask {
        F8::is_nan(self)
    }
    #[inline(always)]
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask {
        a | b
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Self::Mask {
        F8::gt(self, o)
    }
    #[inline(always)]
    fn ge(self, o: Self) -> Self::Mask {
        F8::ge(self, o)
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self::Mask {
        I8(unsafe { _mm256_castps_si256(_mm256_cmp_ps::<_CMP_EQ_OQ>(self.0, o.0)) })
    }
    #[inline(always)]
    fn select(m: Self::Mask, a: Self, b: Self) -> Self {
        F8::select(m, a, b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_load_split_into_channels_whole_or_lane_by_lane() {
        if !crate::simd::host_has_avx2_fma() {
            return;
        }
        let buf: Vec<[f32; 4]> = (0..12).map(|k| [k as f32, 100.0 + k as f32, 200.0 + k as f32, -(k as f32)]).collect();
        let depths: Vec<f32> = (0..12).map(|k| 0.5 + k as f32).collect();
        let all = I8::splat(-1);
        // Whole (from 2 and from 4, the last eight), then past the end: the
        // lanes inside, by the mask.
        for i in [2, 4, 7] {
            let mask = if i + 8 <= buf.len() { all } else { I8::first(buf.len() as i64 - i as i64) };
            let c = F8::load_rgba(&buf, i, mask).map(F8::to_array);
            let z = F8::load(&depths, i, mask).to_array();
            for l in 0..(buf.len() - i).min(8) {
                assert_eq!([c[0][l], c[1][l], c[2][l], c[3][l]], buf[i + l], "from {i}, lane {l}");
                assert_eq!(z[l], depths[i + l], "from {i}, lane {l}");
            }
        }
    }

    #[test]
    fn stored_bytes_are_the_lanes_low_bytes_where_the_mask_is_set() {
        if !crate::simd::host_has_avx2_fma() {
            return;
        }
        let v = I8::from_array([0x101, 2, 0x3ff, 4, 5, 6, 7, 0x1_0008]);
        let old = I8::from_array([10, 20, 30, 40, 50, 60, 70, 80]);
        let mask = I8::from_array([-1, 0, -1, -1, 0, 0, -1, -1]);
        for whole in [true, false] {
            let mut buf = [99u8; 12];
            v.store_u8(&mut buf, 2, whole, old, mask);
            // Unmasked lanes: `old` when whole (one store), untouched otherwise.
            let (b, f) = if whole { (20, 50) } else { (99, 99) };
            assert_eq!(buf, [99, 99, 1, b, 0xff, 4, f, if whole { 60 } else { 99 }, 7, 8, 99, 99], "whole {whole}");
        }
    }
}
