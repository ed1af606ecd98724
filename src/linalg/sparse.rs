//! Sparse symmetric matrices (the track's), and faer's general sparse Cholesky factorization.
//!
//! ```
//! use darts::linalg::sparse::{MassDampingStiffness, MatrixKind};
//! // two masses on springs: M = diag(1, 2), C = 0, K = [[2, -1], [-1, 1]] (both triangles)
//! let a = MassDampingStiffness::from_entries(
//!     2,
//!     vec![(0, 0, [1.0, 0.0, 2.0]), (1, 1, [2.0, 0.0, 1.0]), (0, 1, [0.0, 0.0, -1.0]), (1, 0, [0.0, 0.0, -1.0])],
//! );
//! let x = [1.0, 3.0];
//! let mut y = [0.0; 2];
//! a.mul_one(MatrixKind::Stiffness, &x, &mut y);
//! assert_eq!(y, [2.0 - 3.0, -1.0 + 3.0]);
//! a.combination([1.0, 0.0, 1.0]).mul(&x, &mut y); // (M + K) x
//! assert_eq!(y, [1.0 + 2.0 - 3.0, -1.0 + 6.0 + 3.0]);
//! ```
//!
//! The track's mass, damping and stiffness matrices share one sparsity pattern, so they are
//! stored together ([`MassDampingStiffness`]) and multiplied in one pass, and any combination
//! `a M + b C + c K` ([`Combination`]) has that same pattern. In the track's ring numbering the
//! pattern is a band closed by a few entries, and the step's product runs on that band.
//!
//! The time step solves with [`crate::linalg::envelope::EnvelopeCholesky`], made for that band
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
use crate::linalg::lanes::Isa;
use crate::linalg::ring_product::{RingDiagonals, RingVectors};

/// One of the three matrices of [`MassDampingStiffness`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixKind {
    Mass,
    Damping,
    Stiffness,
}

impl MatrixKind {
    /// Index of the matrix in the `[m, c, k]` triples of an entry.
    #[inline]
    pub const fn index(self) -> usize {
        self as usize
    }
}

/// The sparsity pattern of a square matrix in compressed-column form: the rows of the entries
/// stored in each column, sorted (for a symmetric matrix, both triangles).
#[derive(Clone, Copy, Debug)]
pub struct Pattern<'a> {
    n: usize,
    col_ptr: &'a [usize],
    row_idx: &'a [usize],
}

impl<'a> Pattern<'a> {
    /// Dimension.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// `(row, column)` of every stored entry, column by column: the order of the values.
    pub fn entries(&self) -> impl Iterator<Item = (usize, usize)> + 'a {
        let (col_ptr, row_idx) = (self.col_ptr, self.row_idx);
        (0..self.n).flat_map(move |c| row_idx[col_ptr[c]..col_ptr[c + 1]].iter().map(move |&r| (r, c)))
    }
}

/// Mass, damping and stiffness matrices on one symmetric pattern (both triangles stored),
/// in compressed-column form.
#[derive(Clone, Debug)]
pub struct MassDampingStiffness {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    /// `[m, c, k]` for every stored entry.
    values: Vec<[f64; 3]>,
    /// `[m, c]` for every stored entry (the step's product needs only these).
    mass_damping: Vec<[f64; 2]>,
    /// The same `[m, c]` by cyclic diagonals, when the DOF order makes a band round a ring (the
    /// track's ring order).
    ring: Option<RingDiagonals>,
}

impl MassDampingStiffness {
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
        let (cp, ri) = (&col_ptr, &row_idx);
        let columns = (0..n).flat_map(|c| (cp[c]..cp[c + 1]).map(move |k| (ri[k], c)));
        let ring = RingDiagonals::new(n, columns.zip(&mass_damping).map(|((r, c), v)| (r, c, *v)));
        Self { n, col_ptr, row_idx, values, mass_damping, ring }
    }

    /// Dimension.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Runs the step's product with `isa` (by default the fastest the CPU has); every
    /// instruction set gives the same bits, and one the CPU lacks falls back to [`Isa::Portable`].
    pub fn set_isa(&mut self, isa: Isa) {
        if let Some(ring) = &mut self.ring {
            ring.set_isa(isa);
        }
    }

    /// The rows after which the step's product repeats (the track's repeating unit; `n` for a
    /// track that does not repeat), or `None` when it is not stored by cyclic diagonals.
    pub fn product_period(&self) -> Option<usize> {
        self.ring.as_ref().map(RingDiagonals::period)
    }

    /// The work memory of [`Self::mul_mass_damping`]'s `x_m` and `x_c`.
    pub fn product_vectors(&self) -> RingVectors {
        RingVectors::new(self.n, self.ring.as_ref().map_or(0, RingDiagonals::reach))
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// The sparsity pattern the three matrices share.
    pub fn pattern(&self) -> Pattern<'_> {
        Pattern { n: self.n, col_ptr: &self.col_ptr, row_idx: &self.row_idx }
    }

    /// The matrix `weights[0] M + weights[1] C + weights[2] K`.
    pub fn combination(&self, weights: [f64; 3]) -> Combination<'_> {
        Combination { matrices: self, weights }
    }

    /// Every stored entry as `(row, column, [m, c, k])`, column by column.
    pub fn entries(&self) -> impl Iterator<Item = (usize, usize, &[f64; 3])> + '_ {
        (0..self.n).flat_map(move |c| {
            let range = self.col_ptr[c]..self.col_ptr[c + 1];
            self.row_idx[range.clone()].iter().zip(&self.values[range]).map(move |(&r, v)| (r, c, v))
        })
    }

    /// `y = M x_m + C x_c + beta p`, `x` holding `x_m` and `x_c` ([`Self::product_vectors`]): the
    /// time step's product (see [`crate::solver::hht`]). Allocates nothing.
    pub fn mul_mass_damping(&self, x: &mut RingVectors, beta: f64, p: &[f64], y: &mut [f64]) {
        if let Some(ring) = &self.ring {
            ring.mul(x, beta, p, y);
            return;
        }
        let (xm, xc) = x.interiors();
        for (col, y_col) in y.iter_mut().enumerate().take(self.n) {
            let range = self.col_ptr[col]..self.col_ptr[col + 1];
            // the mass and damping sums apart: two independent chains (one SIMD pair)
            let mut acc = [0.0f64; 2];
            for (&r, v) in self.row_idx[range.clone()].iter().zip(&self.mass_damping[range]) {
                acc[0] += v[0] * xm[r];
                acc[1] += v[1] * xc[r];
            }
            *y_col = beta * p[col] + acc[0] + acc[1];
        }
    }

    /// `y = A x` for one of the matrices.
    pub fn mul_one(&self, which: MatrixKind, x: &[f64], y: &mut [f64]) {
        let which = which.index();
        for (col, y_col) in y.iter_mut().enumerate().take(self.n) {
            let range = self.col_ptr[col]..self.col_ptr[col + 1];
            *y_col = self.row_idx[range.clone()].iter().zip(&self.values[range]).map(|(&r, v)| v[which] * x[r]).sum();
        }
    }
}

/// `w[0] M + w[1] C + w[2] K` of a [`MassDampingStiffness`], on its pattern (no copy is made).
#[derive(Clone, Copy, Debug)]
pub struct Combination<'a> {
    matrices: &'a MassDampingStiffness,
    weights: [f64; 3],
}

impl<'a> Combination<'a> {
    /// Dimension.
    pub fn n(&self) -> usize {
        self.matrices.n
    }

    /// The sparsity pattern.
    pub fn pattern(&self) -> Pattern<'a> {
        self.matrices.pattern()
    }

    /// The value of every stored entry, in the order of [`Pattern::entries`].
    pub fn values(&self) -> impl Iterator<Item = f64> + 'a {
        let w = self.weights;
        self.matrices.values.iter().map(move |v| w[0] * v[0] + w[1] * v[1] + w[2] * v[2])
    }

    /// `y = A x`.
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        let (a, w) = (self.matrices, self.weights);
        for (col, y_col) in y.iter_mut().enumerate().take(a.n) {
            let range = a.col_ptr[col]..a.col_ptr[col + 1];
            *y_col = a.row_idx[range.clone()]
                .iter()
                .zip(&a.values[range])
                .map(|(&r, v)| (w[0] * v[0] + w[1] * v[1] + w[2] * v[2]) * x[r])
                .sum();
        }
    }

    /// The matrix as a faer matrix (both triangles).
    pub fn to_faer(&self) -> SparseColMat<usize, f64> {
        let a = self.matrices;
        // SAFETY of the pattern: columns are sorted by construction and indices are in range.
        let symbolic = SymbolicSparseColMat::new_checked(a.n, a.n, a.col_ptr.clone(), None, a.row_idx.clone());
        SparseColMat::new(symbolic, self.values().collect())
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
    fn ring_product_of_a_wide_band_equals_the_column_products() {
        let m = crate::linalg::envelope::tests::wide_band(60);
        assert!(m.ring.as_ref().is_some_and(|r| r.reach() == 10), "a ring band 10 wide");
        let xm: Vec<f64> = (0..60).map(|i| (i % 5) as f64 - 2.0).collect();
        let xc: Vec<f64> = (0..60).map(|i| (i % 3) as f64).collect();
        let p: Vec<f64> = (0..60).map(|i| i as f64 * 0.1).collect();
        let mut x = m.product_vectors();
        x.interiors_mut().0.copy_from_slice(&xm);
        x.interiors_mut().1.copy_from_slice(&xc);
        let mut y = vec![0.0; 60];
        m.mul_mass_damping(&mut x, 2.0, &p, &mut y);
        let (mut a, mut b) = (vec![0.0; 60], vec![0.0; 60]);
        m.mul_one(MatrixKind::Mass, &xm, &mut a);
        m.mul_one(MatrixKind::Damping, &xc, &mut b);
        for i in 0..60 {
            assert!((y[i] - (a[i] + b[i] + 2.0 * p[i])).abs() < 1e-12, "{i}");
        }
    }

    /// The products and the solves against dense computations with the same matrices (nalgebra,
    /// built from the entries given, not from the sparse storage): a ring with a mass hanging
    /// under one node, entries of different values everywhere and one duplicate to be summed.
    #[test]
    fn products_and_solves_agree_with_dense() {
        use nalgebra::{DMatrix, DVector};
        let n = 7;
        let mut e = Vec::new();
        let mut sym = |i: usize, j: usize, v: [f64; 3]| {
            e.push((i, j, v));
            if i != j {
                e.push((j, i, v));
            }
        };
        for i in 0..6 {
            let (j, s) = ((i + 1) % 6, i as f64);
            sym(i, i, [2.0 + 0.1 * s, 0.5 + 0.03 * s, 4.0 + 0.7 * s]);
            sym(i, j, [0.3 - 0.02 * s, 0.1 + 0.01 * s, -1.0 - 0.05 * s]);
        }
        sym(2, 6, [0.0, -0.2, -1.5]);
        sym(6, 6, [1.5, 0.4, 2.0]);
        sym(6, 6, [0.25, 0.0, 0.5]); // a duplicate: summed
        let dense: Vec<DMatrix<f64>> = (0..3)
            .map(|t| {
                let mut d = DMatrix::zeros(n, n);
                for &(i, j, v) in &e {
                    d[(i, j)] += v[t];
                }
                d
            })
            .collect();
        let m = MassDampingStiffness::from_entries(n, e);
        assert_eq!(m.nnz(), 6 * 3 + 2 + 1);
        let close = |a: &[f64], b: &DVector<f64>, what: &str| {
            let scale = b.amax().max(1.0);
            for (i, (p, q)) in a.iter().zip(b.iter()).enumerate() {
                assert!((p - q).abs() <= 1e-13 * scale, "{what}, row {i}: {p} vs {q}");
            }
        };
        let x: Vec<f64> = (0..n).map(|i| 1.0 + i as f64 * (if i % 2 == 0 { 0.5 } else { -0.75 })).collect();
        let xd = DVector::from_column_slice(&x);
        let mut y = vec![0.0; n];
        for (kind, d) in [MatrixKind::Mass, MatrixKind::Damping, MatrixKind::Stiffness].into_iter().zip(&dense) {
            m.mul_one(kind, &x, &mut y);
            close(&y, &(d * &xd), &format!("{kind:?} x"));
        }
        let w = [4.0, 2.0, 1.0];
        let a = &dense[0] * w[0] + &dense[1] * w[1] + &dense[2] * w[2];
        m.combination(w).mul(&x, &mut y);
        close(&y, &(&a * &xd), "(4 M + 2 C + K) x");
        // the step's product: M x_m + C x_c + beta p
        let xc: Vec<f64> = x.iter().map(|v| 0.5 - v).collect();
        let p: Vec<f64> = (0..n).map(|i| i as f64 - 2.0).collect();
        let mut vectors = m.product_vectors();
        vectors.interiors_mut().0.copy_from_slice(&x);
        vectors.interiors_mut().1.copy_from_slice(&xc);
        m.mul_mass_damping(&mut vectors, 0.5, &p, &mut y);
        let expect =
            &dense[0] * &xd + &dense[1] * DVector::from_column_slice(&xc) + DVector::from_column_slice(&p) * 0.5;
        close(&y, &expect, "M x_m + C x_c + p / 2");
        // solves of A x = b: faer's and the envelope factor against nalgebra's dense Cholesky
        let b: Vec<f64> = (0..n).map(|i| ((i * 5) % 7) as f64 - 3.0).collect();
        let x_dense = a.clone().cholesky().expect("SPD").solve(&DVector::from_column_slice(&b));
        let mut x_faer = b.clone();
        SparseCholesky::new(&m.combination(w).to_faer()).unwrap().solve_in_place(&mut x_faer);
        close(&x_faer, &x_dense, "faer's solve");
        let order: Vec<usize> = (0..n).collect();
        let structure =
            std::sync::Arc::new(crate::linalg::envelope::EnvelopeStructure::new(m.pattern(), &order).unwrap());
        let f = crate::linalg::envelope::EnvelopeCholesky::factor(&structure, &m.combination(w)).unwrap();
        let mut x_env = b.clone();
        f.solve_in_place(&mut x_env, &mut vec![0.0; f.solve_work_len()]);
        close(&x_env, &x_dense, "the envelope solve");
    }
}
