//! The hot kernels run on the CPU's wider vector unit when it has one: run-time dispatch to
//! an AVX2 build of a kernel.
//!
//! The release build targets baseline x86-64 (SSE2, two `f64` lanes), so that one binary
//! runs on any x86-64 CPU. The kernels that dominate a time step are compiled a second
//! time with AVX2 enabled (four lanes): the element's force and tangent (global-solver's
//! transformation of four elements at once, one per lane of a four-`f64` scalar), the block
//! factorisation of the line matrix, the mass products, the seabed's Gauss-point tangent,
//! the Morison load and the hysteretic law's slider pass. The AVX2 build is chosen at run
//! time when the CPU has it (`is_x86_feature_detected!`, cached by the standard library),
//! the way faer's `pulp` dispatches its kernels. A kernel is an `#[inline(always)]` body called through
//! [`dispatch`]: the closure and the body are inlined into both builds, so each build is the
//! whole kernel (a callee that is not inlined stays in the baseline build).
//!
//! Only the vector width changes. Rust never contracts `a·b + c` into a fused multiply–add
//! and never reassociates floating-point sums, so both builds perform the same IEEE
//! operations in the same order and give the same bits: [`baseline`] runs a computation with
//! every kernel in its baseline build, the reference of the bit-for-bit tests (global-solver's
//! `simd_tests.rs` compares whole runs). FMA is not enabled.

use std::cell::Cell;

thread_local! {
    /// Set by [`baseline`]: every kernel dispatched on this thread runs its baseline build.
    static BASELINE_ONLY: Cell<bool> = const { Cell::new(false) };
}

#[cfg(test)]
thread_local! {
    /// The AVX2 builds run on this thread (this module's tests check which build ran).
    static AVX2_CALLS: Cell<u64> = const { Cell::new(0) };
}

/// Run `kernel` in its AVX2 build when the CPU has AVX2 (and the thread is not inside
/// [`baseline`]), else in its baseline build.
#[inline(always)]
pub fn dispatch<R>(kernel: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    {
        if !BASELINE_ONLY.with(Cell::get) && dispatches_to_avx2() {
            // SAFETY: the CPU supports AVX2 (checked just above), the only feature `avx2`
            // is compiled with.
            return unsafe { avx2(kernel) };
        }
    }
    kernel()
}

/// `kernel` compiled with AVX2 (its inlined body: the vector width of every loop doubles).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn avx2<R>(kernel: impl FnOnce() -> R) -> R {
    #[cfg(test)]
    AVX2_CALLS.with(|n| n.set(n.get() + 1));
    kernel()
}

/// Run `work` with every kernel it dispatches on this thread in its baseline build, whatever
/// the CPU (the reference of the tests that compare the builds bit for bit).
pub fn baseline<R>(work: impl FnOnce() -> R) -> R {
    /// Restores the flag when `work` returns or unwinds.
    struct Restore(bool);
    impl Drop for Restore {
        fn drop(&mut self) {
            BASELINE_ONLY.with(|b| b.set(self.0));
        }
    }
    let _restore = Restore(BASELINE_ONLY.with(|b| b.replace(true)));
    work()
}

/// Whether [`dispatch`] picks the AVX2 build on this CPU (outside [`baseline`]).
#[inline(always)]
pub fn dispatches_to_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn avx2_calls() -> u64 {
        AVX2_CALLS.with(Cell::get)
    }

    /// A dot product that both builds vectorise (lane-wise partial sums in a fixed order).
    #[inline(always)]
    fn lanes(x: &[f64; 64], y: &[f64; 64]) -> [f64; 4] {
        let mut s = [0.0; 4];
        for (xc, yc) in x.chunks_exact(4).zip(y.chunks_exact(4)) {
            for k in 0..4 {
                s[k] += xc[k] * yc[k];
            }
        }
        s
    }

    /// `dispatch` runs the AVX2 build on a CPU with AVX2, `baseline` never does (also when
    /// nested, and the flag is restored after it), and both give the same bits.
    #[test]
    fn baseline_suppresses_the_avx2_build_and_both_agree() {
        let x: [f64; 64] = std::array::from_fn(|i| (i as f64 * 0.37).sin() * 1e3);
        let y: [f64; 64] = std::array::from_fn(|i| (i as f64 * 1.91).cos() / 7.0);
        let n0 = avx2_calls();
        let fast = dispatch(|| lanes(&x, &y));
        let n1 = avx2_calls();
        assert_eq!(n1 - n0, u64::from(dispatches_to_avx2()));
        let slow = baseline(|| dispatch(|| lanes(&x, &y)));
        let nested = baseline(|| baseline(|| dispatch(|| lanes(&x, &y))));
        assert_eq!(avx2_calls(), n1, "no AVX2 build inside baseline");
        dispatch(|| lanes(&x, &y));
        assert_eq!(avx2_calls() - n1, u64::from(dispatches_to_avx2()));
        assert_eq!(fast.map(f64::to_bits), slow.map(f64::to_bits));
        assert_eq!(nested.map(f64::to_bits), slow.map(f64::to_bits));
    }
}
