//! Arrays built by plain loops. `std::array::from_fn` and `<[T; N]>::map`
//! go through helpers that are not always inlined, and an outlined helper is
//! compiled without its caller's target features: in the FMA/AVX2 functions
//! of the vertex stage and the rasterizer each fused multiply-add in one
//! became a call to a software `fmaf`, and nothing in it vectorized. These
//! are inlined into the caller.

/// `[f(0), f(1), …]`: `std::array::from_fn` as a plain loop.
#[inline(always)]
pub fn each<T: Copy, const N: usize>(mut f: impl FnMut(usize) -> T) -> [T; N] {
    let first = f(0);
    let mut out = [first; N];
    for (i, o) in out.iter_mut().enumerate().skip(1) {
        *o = f(i);
    }
    out
}

/// `a.map(f)` as a plain loop (see [`each`]).
#[inline(always)]
pub fn map<A: Copy, B: Copy, const N: usize>(a: [A; N], f: impl Fn(A) -> B) -> [B; N] {
    each(|i| f(a[i]))
}
