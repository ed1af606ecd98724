//! Sparse symmetric matrices of the track, and faer's general sparse Cholesky factorization.
//!
//! The track's mass, damping and stiffness matrices share one sparsity pattern, so they are
//! stored together ([`TrackMatrices`]) and multiplied in one pass, and any combination
//! `a M + b C + c K` has that same pattern. In the track's ring numbering the pattern is a band
//! closed by a few entries, and the step's product runs on that band.
//!
//! The time step solves with [`crate::solver::envelope::EnvelopeCholesky`], made for that band
//! (1.5x faster per solve than [`SparseCholesky`] on the rigid-slab track, 1.8x on the piled
//! ones). [`SparseCholesky`] (faer, AMD ordering, any pattern) stays as the independent
//! reference the tests check it against.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::reborrow::ReborrowMut;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering,
};
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par, Side};

use crate::error::{Error, Result};

/// Mass, damping and stiffness matrices on one symmetric pattern (both triangles stored),
/// in compressed-column form.
#[derive(Clone, Debug)]
pub struct TrackMatrices {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    /// `[m, c, k]` for every stored entry.
    values: Vec<[f64; 3]>,
    /// `[m, c]` for every stored entry (the step's product needs only these).
    mass_damping: Vec<[f64; 2]>,
    /// The same `[m, c]` as a symmetric band, when the DOF order makes one (the track's ring order).
    band: Option<MassDampingBand>,
}

/// The lower triangle of `[M, C]` as a band of fixed width `w` (row `i`: columns `i - w ..= i`,
/// zero-padded), and the few entries outside it (the ring's closure), for the step's product.
#[derive(Clone, Debug)]
struct MassDampingBand {
    w: usize,
    rows: Vec<[f64; 2]>,
    /// `(i, j, [m, c])` with `j < i - w`.
    far: Vec<(usize, usize, [f64; 2])>,
}

impl MassDampingBand {
    /// Widest band kept; entries farther from the diagonal go to `far`.
    const MAX_WIDTH: usize = 16;

    fn new(n: usize, col_ptr: &[usize], row_idx: &[usize], md: &[[f64; 2]]) -> Option<Self> {
        let lower = || {
            (0..n)
                .flat_map(move |c| (col_ptr[c]..col_ptr[c + 1]).map(move |k| (row_idx[k], c, md[k])))
                .filter(|&(r, c, _)| r >= c)
        };
        let w = lower().map(|(r, c, _)| r - c).filter(|&d| d <= Self::MAX_WIDTH).max().unwrap_or(0).max(1);
        let mut rows = vec![[0.0; 2]; n * (w + 1)];
        let mut far = Vec::new();
        for (r, c, v) in lower() {
            if r - c <= w {
                rows[r * (w + 1) + w - (r - c)] = v;
            } else {
                far.push((r, c, v));
            }
        }
        (far.len() <= n).then_some(Self { w, rows, far })
    }

    /// `y += [M, C] x` (both triangles).
    fn mul_add<const W: usize>(&self, x: &[[f64; 2]], y: &mut [f64]) {
        let w = if W == 0 { self.w } else { W };
        let n = y.len();
        let pair = |v: &[f64; 2], x: &[f64; 2]| v[0] * x[0] + v[1] * x[1];
        // the first W rows (all rows without a compile-time width) entry by entry, the rest with
        // y[i - W .. i] in registers: each row adds to them and stores only the one that is final,
        // so that no row reads back what the rows just before it stored
        let windowed = W > 0 && n > W;
        for (i, row) in self.rows.chunks_exact(w + 1).enumerate().take(if windowed { W } else { n }) {
            for (t, v) in row.iter().enumerate().skip(w.saturating_sub(i)) {
                let j = i + t - w;
                y[i] += pair(v, &x[j]);
                if j != i {
                    y[j] += pair(v, &x[i]);
                }
            }
        }
        if windowed {
            let mut window: [f64; W] = std::array::from_fn(|t| y[t]);
            for (i, row) in self.rows.chunks_exact(W + 1).enumerate().skip(W) {
                let xi = x[i];
                let xs = &x[i - W..=i];
                let mut acc = [0.0; 2];
                for t in 0..=W {
                    acc[0] += row[t][0] * xs[t][0];
                    acc[1] += row[t][1] * xs[t][1];
                }
                for t in 0..W {
                    window[t] += row[t][0] * xi[0] + row[t][1] * xi[1];
                }
                y[i - W] = window[0];
                let yi = y[i] + acc[0] + acc[1];
                window = std::array::from_fn(|t| if t + 1 < W { window[t + 1] } else { yi });
            }
            y[n - W..].copy_from_slice(&window);
        }
        for &(i, j, v) in &self.far {
            y[i] += pair(&v, &x[j]);
            y[j] += pair(&v, &x[i]);
        }
    }
}

impl TrackMatrices {
    /// Builds the matrices from `(row, col, [m, c, k])` entries; duplicates are summed.
    /// The caller adds both triangles of every symmetric contribution.
    /// Adds the pattern and every value to `f` (a model's fingerprint).
    pub fn fingerprint(&self, f: &mut crate::bytes::Fingerprint) {
        f.add_usizes([self.n].iter());
        f.add_usizes(self.col_ptr.iter());
        f.add_usizes(self.row_idx.iter());
        f.add_f64s(self.values.as_flattened().iter());
    }

    pub fn from_entries(n: usize, entries: Vec<(usize, usize, [f64; 3])>) -> Self {
        // bucket by column (counting sort), then sort each short column by row
        let mut bucket_start = vec![0usize; n + 1];
        for &(_, c, _) in &entries {
            bucket_start[c + 1] += 1;
        }
        for c in 0..n {
            bucket_start[c + 1] += bucket_start[c];
        }
        let mut fill = bucket_start.clone();
        let mut sorted = vec![(0usize, 0usize, [0.0; 3]); entries.len()];
        for e in entries {
            sorted[fill[e.1]] = e;
            fill[e.1] += 1;
        }
        for c in 0..n {
            sorted[bucket_start[c]..bucket_start[c + 1]].sort_unstable_by_key(|&(r, _, _)| r);
        }
        let entries = sorted;
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::with_capacity(entries.len());
        let mut values: Vec<[f64; 3]> = Vec::with_capacity(entries.len());
        let mut last: Option<(usize, usize)> = None;
        for (r, c, v) in entries {
            if last == Some((r, c)) {
                let slot = values.last_mut().expect("a previous entry exists");
                for t in 0..3 {
                    slot[t] += v[t];
                }
            } else {
                row_idx.push(r);
                values.push(v);
                col_ptr[c + 1] += 1;
                last = Some((r, c));
            }
        }
        for c in 0..n {
            col_ptr[c + 1] += col_ptr[c];
        }
        let mass_damping: Vec<[f64; 2]> = values.iter().map(|v| [v[0], v[1]]).collect();
        let band = MassDampingBand::new(n, &col_ptr, &row_idx, &mass_damping);
        Self { n, col_ptr, row_idx, values, mass_damping, band }
    }

    /// Dimension.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Every stored entry as `(row, column, [m, c, k])`, column by column.
    pub fn entries(&self) -> impl Iterator<Item = (usize, usize, &[f64; 3])> + '_ {
        (0..self.n).flat_map(move |c| {
            let range = self.col_ptr[c]..self.col_ptr[c + 1];
            self.row_idx[range.clone()].iter().zip(&self.values[range]).map(move |(&r, v)| (r, c, v))
        })
    }

    /// `y = M x[.][0] + C x[.][1] + beta p`: the time step's product (see [`crate::solver::hht`]).
    pub fn mul_mass_damping(&self, x: &[[f64; 2]], beta: f64, p: &[f64], y: &mut [f64]) {
        if let Some(band) = &self.band {
            for (yk, pk) in y.iter_mut().zip(p).take(self.n) {
                *yk = beta * pk;
            }
            match band.w {
                1 => band.mul_add::<1>(x, y),
                2 => band.mul_add::<2>(x, y),
                3 => band.mul_add::<3>(x, y),
                4 => band.mul_add::<4>(x, y),
                5 => band.mul_add::<5>(x, y),
                6 => band.mul_add::<6>(x, y),
                7 => band.mul_add::<7>(x, y),
                8 => band.mul_add::<8>(x, y),
                _ => band.mul_add::<0>(x, y),
            }
            return;
        }
        for (col, y_col) in y.iter_mut().enumerate().take(self.n) {
            let range = self.col_ptr[col]..self.col_ptr[col + 1];
            // the mass and damping sums apart: two independent chains (one SIMD pair)
            let mut acc = [0.0f64; 2];
            for (&r, v) in self.row_idx[range.clone()].iter().zip(&self.mass_damping[range]) {
                let xr = x[r];
                acc[0] += v[0] * xr[0];
                acc[1] += v[1] * xr[1];
            }
            *y_col = beta * p[col] + acc[0] + acc[1];
        }
    }

    /// `y = (w[0] M + w[1] C + w[2] K) x`.
    pub fn mul_combination(&self, w: [f64; 3], x: &[f64], y: &mut [f64]) {
        for (col, y_col) in y.iter_mut().enumerate().take(self.n) {
            let range = self.col_ptr[col]..self.col_ptr[col + 1];
            *y_col = self.row_idx[range.clone()]
                .iter()
                .zip(&self.values[range])
                .map(|(&r, v)| (w[0] * v[0] + w[1] * v[1] + w[2] * v[2]) * x[r])
                .sum();
        }
    }

    /// `y = A x` for one of the matrices (`0` mass, `1` damping, `2` stiffness).
    pub fn mul_one(&self, which: usize, x: &[f64], y: &mut [f64]) {
        for (col, y_col) in y.iter_mut().enumerate().take(self.n) {
            let range = self.col_ptr[col]..self.col_ptr[col + 1];
            *y_col = self.row_idx[range.clone()].iter().zip(&self.values[range]).map(|(&r, v)| v[which] * x[r]).sum();
        }
    }

    /// `a[0] M + a[1] C + a[2] K` as a faer matrix (both triangles).
    pub fn combination(&self, a: [f64; 3]) -> SparseColMat<usize, f64> {
        let vals: Vec<f64> = self.values.iter().map(|v| a[0] * v[0] + a[1] * v[1] + a[2] * v[2]).collect();
        // SAFETY of the pattern: columns are sorted by construction and indices are in range.
        let symbolic =
            SymbolicSparseColMat::new_checked(self.n, self.n, self.col_ptr.clone(), None, self.row_idx.clone());
        SparseColMat::new(symbolic, vals)
    }
}

/// A sparse Cholesky factorization `A = L L^T` with its own work memory, so that solves do not
/// allocate. Sequential (`Par::Seq`): no thread pool is ever touched.
pub struct SparseCholesky {
    symbolic: SymbolicCholesky<usize>,
    l_values: Vec<f64>,
    stack: MemBuffer,
}

impl std::fmt::Debug for SparseCholesky {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SparseCholesky").field("n", &self.symbolic.nrows()).finish()
    }
}

impl SparseCholesky {
    /// Factors the symmetric positive definite `a` (fill-reducing AMD ordering).
    pub fn new(a: &SparseColMat<usize, f64>) -> Result<Self> {
        let symbolic = factorize_symbolic_cholesky(
            a.symbolic(),
            Side::Upper,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| Error::numerical(format!("symbolic Cholesky of the track matrix: {e:?}")))?;
        let mut l_values = vec![0.0; symbolic.len_val()];
        let mut work = MemBuffer::new(symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()));
        symbolic
            .factorize_numeric_llt(
                &mut l_values,
                a.as_ref(),
                Side::Upper,
                Default::default(),
                Par::Seq,
                MemStack::new(&mut work),
                Default::default(),
            )
            .map_err(|e| {
                Error::numerical(format!(
                    "the track matrix is not positive definite (is every layer supported?): {e:?}"
                ))
            })?;
        let stack = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq));
        Ok(Self { symbolic, l_values, stack })
    }

    /// Dimension.
    pub fn n(&self) -> usize {
        self.symbolic.nrows()
    }

    /// Overwrites `rhs` with `A^-1 rhs`; allocates nothing.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        let n = rhs.len();
        let mut mat = MatMut::from_column_major_slice_mut(rhs, n, 1);
        LltRef::new(&self.symbolic, &self.l_values).solve_in_place_with_conj(
            Conj::No,
            mat.rb_mut(),
            Par::Seq,
            MemStack::new(&mut self.stack),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_product_of_a_wide_band_equals_the_column_products() {
        let m = crate::solver::envelope::tests::wide_band(60);
        assert!(m.band.as_ref().is_some_and(|b| b.w > 8), "the width is not compiled in");
        let pairs: Vec<[f64; 2]> = (0..60).map(|i| [(i % 5) as f64 - 2.0, (i % 3) as f64]).collect();
        let p: Vec<f64> = (0..60).map(|i| i as f64 * 0.1).collect();
        let mut y = vec![0.0; 60];
        m.mul_mass_damping(&pairs, 2.0, &p, &mut y);
        let xm: Vec<f64> = pairs.iter().map(|v| v[0]).collect();
        let xc: Vec<f64> = pairs.iter().map(|v| v[1]).collect();
        let (mut a, mut b) = (vec![0.0; 60], vec![0.0; 60]);
        m.mul_one(0, &xm, &mut a);
        m.mul_one(1, &xc, &mut b);
        for i in 0..60 {
            assert!((y[i] - (a[i] + b[i] + 2.0 * p[i])).abs() < 1e-12, "{i}");
        }
    }

    #[test]
    fn fused_product_and_solve_agree_with_dense() {
        // a small ring-like SPD matrix
        let n = 6;
        let mut e = Vec::new();
        for i in 0..n {
            let j = (i + 1) % n;
            e.push((i, i, [2.0, 0.5, 4.0]));
            e.push((i, j, [0.3, 0.1, -1.0]));
            e.push((j, i, [0.3, 0.1, -1.0]));
        }
        let m = TrackMatrices::from_entries(n, e);
        let x: Vec<f64> = (0..n).map(|i| 1.0 + i as f64).collect();
        let mut y = vec![0.0; n];
        m.mul_combination([1.0, 1.0, 1.0], &x, &mut y);
        let mut z = vec![0.0; n];
        let pairs: Vec<[f64; 2]> = x.iter().map(|&v| [v, v]).collect();
        let p: Vec<f64> = (0..n).map(|i| i as f64).collect();
        m.mul_mass_damping(&pairs, 0.5, &p, &mut z);
        let mut k = vec![0.0; n];
        m.mul_one(2, &x, &mut k);
        for i in 0..n {
            assert!((z[i] - (y[i] - k[i] + 0.5 * p[i])).abs() < 1e-12);
        }
        for i in 0..n {
            let l = (i + n - 1) % n;
            let r = (i + 1) % n;
            let expect = (2.0 + 0.5 + 4.0) * x[i] + (0.3 + 0.1 - 1.0) * (x[l] + x[r]);
            assert!((y[i] - expect).abs() < 1e-12);
        }
        let a = m.combination([0.0, 0.0, 1.0]);
        let mut chol = SparseCholesky::new(&a).unwrap();
        let mut b = y.clone();
        m.mul_one(2, &x, &mut b);
        chol.solve_in_place(&mut b);
        for i in 0..n {
            assert!((b[i] - x[i]).abs() < 1e-12, "{} vs {}", b[i], x[i]);
        }
    }
}
