//! Run-time choice of the instruction set for the numeric kernels.
//!
//! The hot loops (map rows, the 3 × 3 closed form, exact sampling, DTFT
//! moments) are plain Rust written so that LLVM vectorises them; each is an
//! `#[inline(always)]` function called through [`dispatch!`], which compiles
//! it a second and third time inside `#[target_feature]` functions for
//! AVX-512F and AVX2 (with FMA) and picks the widest the CPU has. The
//! operations are the same in every build: nothing is contracted into FMAs
//! (Rust never does), and an explicit `mul_add` is the exactly rounded
//! a·b + c on every path (the instruction where the feature is enabled, the
//! library's `fma` otherwise), so the results are identical whichever is
//! chosen.

/// `dispatch!(f(args…))`: calls `f` compiled for AVX-512F or AVX2 + FMA when the CPU
/// has it, else as is, and returns its value.
macro_rules! dispatch {
    ($f:path, $($arg:expr),* $(,)?) => {{
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx512f") {
            #[target_feature(enable = "avx512f")]
            fn widest<R>(f: impl FnOnce() -> R) -> R {
                f()
            }
            // SAFETY: the CPU supports AVX-512F (checked just above).
            return unsafe { widest(|| $f($($arg),*)) };
        }
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            #[target_feature(enable = "avx2,fma")]
            fn wide<R>(f: impl FnOnce() -> R) -> R {
                f()
            }
            // SAFETY: the CPU supports AVX2 and FMA (checked just above).
            return unsafe { wide(|| $f($($arg),*)) };
        }
        $f($($arg),*)
    }};
    ($f:ident($($arg:expr),* $(,)?)) => {
        $crate::simd::dispatch!($f, $($arg),*)
    };
}

pub(crate) use dispatch;
