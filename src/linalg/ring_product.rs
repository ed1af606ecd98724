//! The time step's product `y = beta p + M x_m + C x_c` on a ring, by diagonals.
//!
//! Numbered along the ring, the track's mass and damping matrices couple a DOF only to DOFs a
//! few numbers away, counted round the ring (the ring's last node is next to its first). Stored by
//! its cyclic diagonals (`y_i += D_d[i] x[i + d]`, `i + d` modulo `n`), the product has no index
//! arrays and no scattered updates: with `x` padded by copies of its other end, every diagonal is
//! an elementwise multiply-add over consecutive rows, which runs on SIMD lanes. Rows are taken in
//! blocks whose sums stay in registers over all the diagonals (`BLOCK` rows; the diagonals of the
//! mass matrix first, then those of the damping matrix, each in increasing offset, from
//! `beta p_i`): one order of operations on every instruction set ([`super::lanes`]), the same bits.
//! A track that repeats (its sleepers, its piles) repeats its diagonals: each is stored over one
//! period of rows only, found from the values, which keeps the product's operands in the first
//! level of cache instead of streaming `n` values per diagonal from memory every step.
//!
//! ```
//! use darts::linalg::ring_product::{RingDiagonals, RingVectors};
//! // a ring of 5 unit masses (M = I) with dampers 1 between neighbours (C: 2 on the diagonal, -1 beside)
//! let mut entries = Vec::new();
//! for i in 0..5 {
//!     entries.push((i, i, [1.0, 2.0]));
//!     entries.push((i, (i + 1) % 5, [0.0, -1.0]));
//!     entries.push(((i + 1) % 5, i, [0.0, -1.0]));
//! }
//! let product = RingDiagonals::new(5, entries.into_iter()).expect("a ring band");
//! let mut x = RingVectors::new(5, product.reach());
//! let (xm, xc) = x.interiors_mut();
//! xm.copy_from_slice(&[1.0, 2.0, 3.0, 4.0, 5.0]);
//! xc.copy_from_slice(&[0.0, 0.0, 1.0, 0.0, 0.0]); // one damper pair stretched
//! let mut y = vec![0.0; 5];
//! product.mul(&mut x, 0.5, &[2.0; 5], &mut y);
//! assert_eq!(y, [2.0, 2.0, 6.0, 4.0, 6.0]);
//! ```

use super::lanes::Isa;

/// Rows a block of the product sums in registers (eight AVX2 registers: enough independent sums
/// to hide the latency of a fused multiply-add).
const BLOCK: usize = 32;

/// Farthest cyclic offset a diagonal is kept for; a matrix with entries farther is no ring band.
pub const MAX_REACH: usize = 16;

/// The mass and damping matrices by their cyclic diagonals.
#[derive(Clone, Debug)]
pub struct RingDiagonals {
    n: usize,
    reach: usize,
    /// `(matrix, offset)`: 0 mass, 1 damping; `y_i += values[k][i] x_matrix[i + offset]`.
    diagonals: Vec<(usize, isize)>,
    /// The smallest number of rows dividing `n` that every diagonal repeats after (the track's
    /// repeating unit of sleepers, or `n`).
    period: usize,
    /// Per diagonal, in the order of `diagonals`, `stride = period + BLOCK` values: row `i`'s is
    /// at `i % period`, and a block of rows from any row reads consecutive values. Stored once
    /// per period, the diagonals stay in the first level of cache.
    values: Vec<f64>,
    stride: usize,
    isa: Isa,
}

impl RingDiagonals {
    /// From the entries `(row, column, [m, c])` of both triangles (duplicates summed); `None` when
    /// an entry lies farther than [`MAX_REACH`] round the ring from the diagonal.
    pub fn new(n: usize, entries: impl Iterator<Item = (usize, usize, [f64; 2])>) -> Option<Self> {
        let mut kept: Vec<((usize, isize), usize, f64)> = Vec::new();
        for (r, c, v) in entries {
            let offset = cyclic_offset(r, c, n);
            if offset.unsigned_abs() > MAX_REACH {
                return None;
            }
            for (matrix, &value) in v.iter().enumerate() {
                if value != 0.0 {
                    kept.push(((matrix, offset), r, value));
                }
            }
        }
        let mut diagonals: Vec<(usize, isize)> = kept.iter().map(|k| k.0).collect();
        diagonals.sort_unstable();
        diagonals.dedup();
        let mut values = vec![0.0; diagonals.len() * n];
        for (key, r, value) in kept {
            let k = diagonals.binary_search(&key).expect("every kept diagonal is listed");
            values[k * n + r] += value;
        }
        let reach = diagonals.iter().map(|d| d.1.unsigned_abs()).max().unwrap_or(0);
        let period = smallest_period(&values, n);
        let stride = period + BLOCK;
        let mut one_period = vec![0.0; diagonals.len() * stride];
        for (k, row) in one_period.chunks_exact_mut(stride).enumerate() {
            row.iter_mut().enumerate().for_each(|(j, v)| *v = values[k * n + j % period]);
        }
        Some(Self { n, reach, diagonals, period, values: one_period, stride, isa: Isa::detect() })
    }

    /// The rows after which every diagonal repeats (the track's repeating unit, or `n`).
    pub fn period(&self) -> usize {
        self.period
    }

    /// The farthest offset: the padding a [`RingVectors`] needs.
    pub fn reach(&self) -> usize {
        self.reach
    }

    /// Runs the product with `isa` (a CPU without it: [`Isa::Portable`]); the same bits.
    pub fn set_isa(&mut self, isa: Isa) {
        self.isa = isa.available();
    }

    /// `y = beta p + M x_m + C x_c`, the vectors `x` holds (whose padding it fills first).
    /// Allocates nothing.
    pub fn mul(&self, x: &mut RingVectors, beta: f64, p: &[f64], y: &mut [f64]) {
        assert!(x.n == self.n && x.reach >= self.reach, "the vectors are not of this ring");
        assert!(p.len() == self.n && y.len() == self.n, "the vectors are not of this ring");
        x.close_ring();
        match self.isa {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `Isa::Avx2Fma` is only made by `Isa::detect` on a CPU with AVX2 and FMA.
            Isa::Avx2Fma => unsafe { self.mul_avx2_fma(x, beta, p, y) },
            _ => self.mul_blocks::<false>(x, beta, p, y),
        }
    }

    /// [`Self::mul_blocks`] compiled for AVX2 and FMA, its blocks in registers.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn mul_avx2_fma(&self, x: &RingVectors, beta: f64, p: &[f64], y: &mut [f64]) {
        self.mul_blocks::<true>(x, beta, p, y)
    }

    /// The product in blocks of [`BLOCK`] rows (`AVX2`: [`Self::block_avx2_fma`], which only an
    /// AVX2 and FMA caller may take), the last rows one by one.
    #[inline(always)]
    fn mul_blocks<const AVX2: bool>(&self, x: &RingVectors, beta: f64, p: &[f64], y: &mut [f64]) {
        let n = self.n;
        let full = n / BLOCK * BLOCK;
        for i0 in (0..full).step_by(BLOCK) {
            let start: [f64; BLOCK] = std::array::from_fn(|t| beta * p[i0 + t]);
            let out = &mut y[i0..i0 + BLOCK];
            #[cfg(target_arch = "x86_64")]
            if AVX2 {
                // SAFETY: `AVX2` is set only by `mul_avx2_fma`, which runs on a CPU with AVX2 and FMA.
                unsafe { self.block_avx2_fma(x, i0, start, out) };
                continue;
            }
            out.copy_from_slice(&self.block(x, i0, start));
        }
        for i in full..n {
            let mut acc = beta * p[i];
            for (k, &(matrix, offset)) in self.diagonals.iter().enumerate() {
                acc = self.values[k * self.stride + i % self.period]
                    .mul_add(x.padded(matrix)[(x.reach + i).wrapping_add_signed(offset)], acc);
            }
            y[i] = acc;
        }
    }

    /// The values of diagonal `k` and the `x` it multiplies for the rows `i0..i0 + BLOCK`
    /// (`j0 = i0 % period`).
    #[inline(always)]
    fn operands<'a>(&'a self, x: &'a RingVectors, k: usize, i0: usize, j0: usize) -> (&'a [f64], &'a [f64]) {
        let (matrix, offset) = self.diagonals[k];
        let values = &self.values[k * self.stride + j0..][..BLOCK];
        let xs = &x.padded(matrix)[(x.reach + i0).wrapping_add_signed(offset)..][..BLOCK];
        (values, xs)
    }

    /// Rows `i0..i0 + BLOCK` of the product from their `start`, every diagonal in turn.
    #[inline(always)]
    fn block(&self, x: &RingVectors, i0: usize, start: [f64; BLOCK]) -> [f64; BLOCK] {
        let mut acc = start;
        let j0 = i0 % self.period;
        for k in 0..self.diagonals.len() {
            let (values, xs) = self.operands(x, k, i0, j0);
            for t in 0..BLOCK {
                acc[t] = values[t].mul_add(xs[t], acc[t]);
            }
        }
        acc
    }

    /// [`Self::block`] in AVX2 registers, operation for operation, into `out` (`BLOCK` long).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    fn block_avx2_fma(&self, x: &RingVectors, i0: usize, start: [f64; BLOCK], out: &mut [f64]) {
        use std::arch::x86_64::*;
        const REGISTERS: usize = BLOCK / 4;
        let load = |p: *const f64, r: usize| {
            // SAFETY: every pointer given below is to a slice of BLOCK values, read at
            // 4 r .. 4 r + 4 for r < REGISTERS = BLOCK / 4; unaligned loads are allowed.
            unsafe { _mm256_loadu_pd(p.add(4 * r)) }
        };
        let mut acc: [__m256d; REGISTERS] = std::array::from_fn(|r| load(start.as_ptr(), r));
        let j0 = i0 % self.period;
        // a period dividing the register's 4 lanes (the rigid slab's 2) gives every register of
        // a diagonal the same four values: loaded once, they leave the load ports to `x`
        let one_register = 4 % self.period == 0;
        for k in 0..self.diagonals.len() {
            let (values, xs) = self.operands(x, k, i0, j0);
            if one_register {
                let v = load(values.as_ptr(), 0);
                for (r, a) in acc.iter_mut().enumerate() {
                    *a = _mm256_fmadd_pd(v, load(xs.as_ptr(), r), *a);
                }
                continue;
            }
            for (r, a) in acc.iter_mut().enumerate() {
                *a = _mm256_fmadd_pd(load(values.as_ptr(), r), load(xs.as_ptr(), r), *a);
            }
        }
        let out = &mut out[..BLOCK];
        for (r, a) in acc.iter().enumerate() {
            // SAFETY: as above, into `out`.
            unsafe { _mm256_storeu_pd(out.as_mut_ptr().add(4 * r), *a) };
        }
    }
}

/// The smallest divisor `p` of `n` with `values[k n + i] = values[k n + i - p]` (the same bits) on
/// every diagonal `k` of the `n` values each.
fn smallest_period(values: &[f64], n: usize) -> usize {
    let repeats =
        |p: usize| values.chunks_exact(n).all(|d| d[p..].iter().zip(d).all(|(a, b)| a.to_bits() == b.to_bits()));
    (1..n).find(|&p| n % p == 0 && repeats(p)).unwrap_or(n)
}

/// `c - r` taken round a ring of `n`: in `(-n/2, n/2]`.
fn cyclic_offset(r: usize, c: usize, n: usize) -> isize {
    let d = (c + n - r) % n;
    if 2 * d > n {
        d as isize - n as isize
    } else {
        d as isize
    }
}

/// `x_m` and `x_c` of the product, each padded on both sides with `reach` values of the ring's
/// other end (work memory, allocated once).
#[derive(Clone, Debug)]
pub struct RingVectors {
    n: usize,
    reach: usize,
    mass: Vec<f64>,
    damping: Vec<f64>,
}

impl RingVectors {
    /// Zero vectors for a ring of `n` DOFs and a product of `reach`.
    pub fn new(n: usize, reach: usize) -> Self {
        Self { n, reach, mass: vec![0.0; n + 2 * reach], damping: vec![0.0; n + 2 * reach] }
    }

    /// `(x_m, x_c)` over the DOFs, to be written.
    pub fn interiors_mut(&mut self) -> (&mut [f64], &mut [f64]) {
        let (n, r) = (self.n, self.reach);
        (&mut self.mass[r..r + n], &mut self.damping[r..r + n])
    }

    /// `(x_m, x_c)` over the DOFs.
    pub fn interiors(&self) -> (&[f64], &[f64]) {
        let (n, r) = (self.n, self.reach);
        (&self.mass[r..r + n], &self.damping[r..r + n])
    }

    fn padded(&self, matrix: usize) -> &[f64] {
        if matrix == 0 {
            &self.mass
        } else {
            &self.damping
        }
    }

    /// Copies the ends round the ring into the padding.
    fn close_ring(&mut self) {
        let (n, r) = (self.n, self.reach);
        if n == 0 {
            return;
        }
        for v in [&mut self.mass, &mut self.damping] {
            for k in 0..r {
                v[k] = v[r + (k + n - r % n) % n];
                v[r + n + k] = v[r + k % n];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A ring of 37 DOFs with entries up to 5 apart, across the ring's closure too: the product
    /// against the entries summed one by one, on every instruction set with the same bits; an
    /// entry farther than the reach is no ring band.
    #[test]
    fn the_product_equals_the_entries_on_every_instruction_set() {
        let n = 37;
        let mut entries = Vec::new();
        for i in 0..n {
            for d in 0..=5usize {
                let j = (i + d) % n;
                let v = [1.0 + (i * 7 % 11) as f64 / (d + 1) as f64, if d % 2 == 0 { 0.3 * d as f64 } else { 0.0 }];
                entries.push((i, j, v));
                if d > 0 {
                    entries.push((j, i, v));
                }
            }
        }
        let xm: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let xc: Vec<f64> = (0..n).map(|i| (i as f64 * 0.11).cos()).collect();
        let p: Vec<f64> = (0..n).map(|i| i as f64 - 5.0).collect();
        let mut expect: Vec<f64> = p.iter().map(|v| 0.25 * v).collect();
        for &(r, c, v) in &entries {
            expect[r] += v[0] * xm[c] + v[1] * xc[c];
        }
        let mut product = RingDiagonals::new(n, entries.iter().copied()).unwrap();
        assert_eq!(product.reach(), 5);
        let mut x = RingVectors::new(n, product.reach());
        let (m, c) = x.interiors_mut();
        m.copy_from_slice(&xm);
        c.copy_from_slice(&xc);
        let mut results = Vec::new();
        for isa in [Isa::Portable, Isa::detect()] {
            product.set_isa(isa);
            let mut y = vec![0.0; n];
            product.mul(&mut x, 0.25, &p, &mut y);
            for i in 0..n {
                assert!(
                    (y[i] - expect[i]).abs() < 1e-12 * (1.0 + expect[i].abs()),
                    "{isa:?} row {i}: {} vs {}",
                    y[i],
                    expect[i]
                );
            }
            results.push(y);
        }
        assert!(results[0].iter().zip(&results[1]).all(|(a, b)| a.to_bits() == b.to_bits()));
        let far = entries.iter().copied().chain([(0, 18, [1.0, 0.0]), (18, 0, [1.0, 0.0])]);
        assert!(RingDiagonals::new(n, far).is_none(), "an entry 18 apart on a ring of 37");
    }

    /// A ring of 8 units of 3 DOFs (a repeating track) is stored by one period; the product over
    /// rows in blocks and one by one still equals the entries summed. One entry changed in one
    /// unit breaks the period: the ring is stored whole.
    #[test]
    fn a_repeating_ring_is_stored_by_one_period() {
        let (unit, units) = (3, 8);
        let n = unit * units;
        let mut entries = Vec::new();
        for i in 0..n {
            for d in 0..=4usize {
                let j = (i + d) % n;
                let v = [2.0 + (i % unit) as f64 + d as f64, if d == 1 { -0.5 * (i % unit + 1) as f64 } else { 0.0 }];
                entries.push((i, j, v));
                if d > 0 {
                    entries.push((j, i, v));
                }
            }
        }
        let xm: Vec<f64> = (0..n).map(|i| (i as f64 * 0.29).sin()).collect();
        let xc: Vec<f64> = (0..n).map(|i| (i as f64 * 0.13).cos()).collect();
        let product_of = |entries: &[(usize, usize, [f64; 2])]| {
            let product = RingDiagonals::new(n, entries.iter().copied()).unwrap();
            let mut x = RingVectors::new(n, product.reach());
            let (m, c) = x.interiors_mut();
            m.copy_from_slice(&xm);
            c.copy_from_slice(&xc);
            let mut y = vec![0.0; n];
            product.mul(&mut x, 0.0, &vec![0.0; n], &mut y);
            let mut expect = vec![0.0; n];
            for &(r, c, v) in entries {
                expect[r] += v[0] * xm[c] + v[1] * xc[c];
            }
            assert!(y.iter().zip(&expect).all(|(a, b)| (a - b).abs() < 1e-12 * (1.0 + b.abs())), "{y:?} {expect:?}");
            product.period()
        };
        assert_eq!(product_of(&entries), unit);
        entries[7].2[0] += 1.0;
        assert_eq!(product_of(&entries), n);
    }
}
