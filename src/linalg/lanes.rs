//! Kernels on SIMD lanes, with the instruction set chosen at run time.
//!
//! A kernel's lanes are explicit (arrays of partial sums, combined in a fixed order) and its
//! products fused (`f64::mul_add`, rounded once). It runs in AVX2 and FMA registers where the
//! CPU has them, and on the baseline target elsewhere (a fused multiply-add is then the C
//! library's): both run the same operations in the same order, so both give the same bits, and a
//! result does not depend on the machine, only its speed does. A kernel without intrinsics is
//! compiled twice by `dispatch!`.
//!
//! ```
//! use darts::linalg::lanes::{pair_dot, Isa};
//! let (a, b, r) = (vec![1.0; 20], vec![2.0; 20], vec![0.5; 20]);
//! // sum over k of (3 a_k + 1 b_k) r_k
//! let fast = pair_dot(Isa::detect(), [3.0, 1.0], &a, &b, &r);
//! assert_eq!(fast, 50.0);
//! assert_eq!(fast, pair_dot(Isa::Portable, [3.0, 1.0], &a, &b, &r));
//! ```

/// The instruction set the kernels run with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// The baseline target: any CPU.
    Portable,
    /// x86-64 with AVX2 and FMA (4 lanes of `f64` a register).
    Avx2Fma,
}

impl Isa {
    /// The fastest the CPU runs.
    pub fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
                return Isa::Avx2Fma;
            }
        }
        Isa::Portable
    }

    /// This instruction set if the CPU has it, else [`Isa::Portable`].
    pub fn available(self) -> Self {
        if self == Isa::Portable || Isa::detect() == self {
            self
        } else {
            Isa::Portable
        }
    }
}

/// Defines `pub fn $name(isa: Isa, args...) -> R` that runs `$kernel` (an `#[inline(always)]`
/// function) compiled for `isa`.
macro_rules! dispatch {
    ($(#[$doc:meta])* $vis:vis fn $name:ident => $kernel:ident ($($arg:ident : $ty:ty),*) -> $ret:ty) => {
        $(#[$doc])*
        $vis fn $name(isa: $crate::linalg::lanes::Isa, $($arg: $ty),*) -> $ret {
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2,fma")]
            fn with_avx2_fma($($arg: $ty),*) -> $ret {
                $kernel($($arg),*)
            }
            match isa {
                #[cfg(target_arch = "x86_64")]
                // SAFETY: `Isa::Avx2Fma` is only made by `Isa::detect` on a CPU with AVX2 and
                // FMA, so the instructions this copy is compiled with exist.
                $crate::linalg::lanes::Isa::Avx2Fma => unsafe { with_avx2_fma($($arg),*) },
                _ => $kernel($($arg),*),
            }
        }
    };
}
pub(crate) use dispatch;

/// Lanes of the sums: two AVX2 registers.
const LANES: usize = 8;

/// `a . b` over the common length, in 16 partial sums of fused multiply-adds (four AVX2
/// registers where the caller is compiled for them: enough to hide the latency) combined in a
/// fixed tree, then the remainder in order. Inlined into its caller, whose instruction set it
/// takes; the same bits on every one.
#[inline(always)]
pub fn lane_dot(a: &[f64], b: &[f64]) -> f64 {
    const SUMS: usize = 16;
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0f64; SUMS];
    let (ca, cb) = (a.chunks_exact(SUMS), b.chunks_exact(SUMS));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for t in 0..SUMS {
            acc[t] = x[t].mul_add(y[t], acc[t]);
        }
    }
    let mut width = SUMS;
    while width > 1 {
        width /= 2;
        for t in 0..width {
            acc[t] += acc[t + width];
        }
    }
    let mut s = acc[0];
    for (x, y) in ra.iter().zip(rb) {
        s = x.mul_add(*y, s);
    }
    s
}

dispatch! {
    /// [`lane_dot`] compiled for `isa`: the same bits on every instruction set.
    pub fn dot => lane_dot(a: &[f64], b: &[f64]) -> f64
}

/// `sum_k (s[0] a_k + s[1] b_k) r_k` over the common length of `a`, `b` and `r`.
pub fn pair_dot(isa: Isa, s: [f64; 2], a: &[f64], b: &[f64], r: &[f64]) -> f64 {
    let n = a.len().min(b.len()).min(r.len());
    let (a, b, r) = (&a[..n], &b[..n], &r[..n]);
    match isa {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `Isa::Avx2Fma` is only made by `Isa::detect` on a CPU with AVX2 and FMA.
        Isa::Avx2Fma => unsafe { pair_dot_avx2(s, a, b, r) },
        _ => {
            let lanes = pair_dot_lanes(s, a, b, r);
            pair_dot_finish(s, a, b, r, &lanes)
        }
    }
}

/// [`pair_dot`] in AVX2 registers, its last terms too.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn pair_dot_avx2(s: [f64; 2], a: &[f64], b: &[f64], r: &[f64]) -> f64 {
    let lanes = pair_dot_lanes_avx2(s, a, b, r);
    pair_dot_finish(s, a, b, r, &lanes)
}

/// The lanes' partial sums in a fixed order.
#[inline(always)]
fn sum_lanes(acc: &[f64; LANES]) -> f64 {
    ((acc[0] + acc[4]) + (acc[1] + acc[5])) + ((acc[2] + acc[6]) + (acc[3] + acc[7]))
}

/// The lanes' sums `(partial sums, length covered)` combined, and the terms after them.
#[inline(always)]
fn pair_dot_finish(s: [f64; 2], a: &[f64], b: &[f64], r: &[f64], lanes: &([f64; LANES], usize)) -> f64 {
    let mut sum = sum_lanes(&lanes.0);
    for k in lanes.1..a.len() {
        sum = s[1].mul_add(b[k], s[0] * a[k]).mul_add(r[k], sum);
    }
    sum
}

/// The partial sums of [`pair_dot`] over its whole chunks of [`LANES`], and the length they cover.
#[inline(always)]
fn pair_dot_lanes(s: [f64; 2], a: &[f64], b: &[f64], r: &[f64]) -> ([f64; LANES], usize) {
    let mut acc = [0.0f64; LANES];
    for ((x, y), z) in a.chunks_exact(LANES).zip(b.chunks_exact(LANES)).zip(r.chunks_exact(LANES)) {
        for t in 0..LANES {
            acc[t] = s[1].mul_add(y[t], s[0] * x[t]).mul_add(z[t], acc[t]);
        }
    }
    (acc, a.len() / LANES * LANES)
}

/// [`pair_dot_lanes`] in AVX2 registers, operation for operation.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
fn pair_dot_lanes_avx2(s: [f64; 2], a: &[f64], b: &[f64], r: &[f64]) -> ([f64; LANES], usize) {
    use std::arch::x86_64::*;
    let (s0, s1) = (_mm256_set1_pd(s[0]), _mm256_set1_pd(s[1]));
    let (mut low, mut high) = (_mm256_setzero_pd(), _mm256_setzero_pd());
    let chunks = a.len().min(b.len()).min(r.len()) / LANES;
    let (pa, pb, pr) = (a.as_ptr(), b.as_ptr(), r.as_ptr());
    for c in 0..chunks {
        let k = c * LANES;
        // SAFETY: `k + LANES <= chunks * LANES` is within each slice, and unaligned loads are allowed.
        let [x0, x1, y0, y1, z0, z1] = unsafe {
            [pa.add(k), pa.add(k + 4), pb.add(k), pb.add(k + 4), pr.add(k), pr.add(k + 4)].map(|p| _mm256_loadu_pd(p))
        };
        low = _mm256_fmadd_pd(_mm256_fmadd_pd(s1, y0, _mm256_mul_pd(s0, x0)), z0, low);
        high = _mm256_fmadd_pd(_mm256_fmadd_pd(s1, y1, _mm256_mul_pd(s0, x1)), z1, high);
    }
    let mut acc = [0.0f64; LANES];
    // SAFETY: `acc` holds 8 values, two registers' worth.
    unsafe {
        _mm256_storeu_pd(acc.as_mut_ptr(), low);
        _mm256_storeu_pd(acc.as_mut_ptr().add(4), high);
    }
    (acc, chunks * LANES)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both compiled copies give the same bits, at every length round the lanes.
    #[test]
    fn the_copies_agree_bit_for_bit() {
        for n in [0, 1, 7, 8, 9, 63, 64, 65, 700] {
            let a: Vec<f64> = (0..n).map(|k| ((k * 7919) % 101) as f64 / 7.0 - 3.0).collect();
            let b: Vec<f64> = (0..n).map(|k| ((k * 104729) % 97) as f64 / 3.0 - 9.0).collect();
            let r: Vec<f64> = (0..n).map(|k| (k as f64 * 0.37).sin()).collect();
            let s = [1.0 / 3.0, -2.0 / 7.0];
            let portable = pair_dot(Isa::Portable, s, &a, &b, &r);
            assert_eq!(portable.to_bits(), pair_dot(Isa::detect(), s, &a, &b, &r).to_bits(), "n {n}");
            let plain: f64 = (0..n).map(|k| (s[0] * a[k] + s[1] * b[k]) * r[k]).sum();
            assert!((portable - plain).abs() <= 1e-13 * (1.0 + plain.abs()), "n {n}: {portable} vs {plain}");
            let (fast, one) = (dot(Isa::detect(), &a, &r), dot(Isa::Portable, &a, &r));
            assert_eq!(fast.to_bits(), one.to_bits(), "dot, n {n}");
            let plain: f64 = (0..n).map(|k| a[k] * r[k]).sum();
            assert!((fast - plain).abs() <= 1e-13 * (1.0 + plain.abs()), "dot, n {n}: {fast} vs {plain}");
        }
    }
}
