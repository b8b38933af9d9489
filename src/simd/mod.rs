//! The one place for SIMD and CPU features: lanes that run one value or
//! eight ([`lanes`]), gallivm's transcendental functions over them
//! ([`mathfn`]), arrays built by plain loops ([`unrolled`]), and the host's
//! features, detected once. The vertex stage (`tnl`) and the rasterizer
//! (`raster`) both take them from here.

pub mod lanes;
pub mod mathfn;
pub mod unrolled;
#[cfg(target_arch = "x86_64")]
pub(crate) mod x8;

pub use mathfn::host_has_fma;

/// Whether the host runs eight lanes as vectors (AVX2 and FMA), asked once.
pub fn host_has_avx2_fma() -> bool {
    static WIDE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *WIDE.get_or_init(|| {
        #[cfg(target_arch = "x86_64")]
        {
            std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            false
        }
    })
}
