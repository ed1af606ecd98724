//! Envelope (skyline) Cholesky factorization of a track matrix, in ring order.
//!
//! Numbered along the ring (every DOF by its position), the track matrix is a band: a DOF couples
//! only to the DOFs of the neighbouring nodes, except that the last node closes the ring onto the
//! first. Row `i` of the factor `L` is nonzero only from its first coupled column `first[i]` to
//! the diagonal (the envelope: `A = L L^T` makes no fill outside it), so every row is stored as
//! one contiguous slice: a band of a few entries per row, and full rows for the few DOFs of the
//! ring's last node (node 0 is numbered last). Both substitutions then run over contiguous memory
//! without index arrays, with the unknowns of the band window in registers, which is what makes
//! them fast (Bathe, *Finite Element Procedures*, sec. 8.2.3, "active column" storage; here by
//! rows).
//!
//! ```
//! use darts::solver::envelope::EnvelopeCholesky;
//! use darts::solver::sparse::TrackMatrices;
//! // a ring of 5 springs of stiffness 1 between unit masses, each also on a ground spring 1
//! let mut entries = Vec::new();
//! for i in 0..5 {
//!     let j = (i + 1) % 5;
//!     entries.push((i, i, [0.0, 0.0, 3.0]));
//!     entries.push((i, j, [0.0, 0.0, -1.0]));
//!     entries.push((j, i, [0.0, 0.0, -1.0]));
//! }
//! let k = TrackMatrices::from_entries(5, entries);
//! let mut factor = EnvelopeCholesky::new(&k, [0.0, 0.0, 1.0], &[0, 1, 2, 3, 4]).unwrap();
//! let mut u = vec![1.0; 5];
//! factor.solve_in_place(&mut u); // K u = 1: every mass sits on its ground spring alone
//! assert!(u.iter().all(|&x| (x - 1.0).abs() < 1e-14));
//! ```

use super::sparse::TrackMatrices;
use crate::error::{Error, Result};

/// `L` of `A = L L^T` in a given DOF order, with its own work vector, so that solves do not
/// allocate. Factored on the envelope, it is then stored for the substitutions as a band of
/// fixed width `w` (rows `0..band_rows`, zero-padded: loops of one length, so no mispredicted
/// branches in rows of a few entries) and full rows for the rest (the ring's last node).
#[derive(Clone, Debug)]
pub struct EnvelopeCholesky {
    /// `order[k]`: the DOF of the matrix at position `k` of the factor.
    order: Vec<usize>,
    /// Entries below the diagonal on the envelope.
    envelope_len: usize,
    /// Band width: band row `i` holds columns `i - w .. i`.
    w: usize,
    band_rows: usize,
    /// `L[i, j] / L[i, i]`, `w` per band row, then columns `0..i` of each full row. One array
    /// serves both substitutions (the back substitution solves for `L[j, j] x_j`), so each solve
    /// reads the factor twice from cache, not two factors.
    band: Vec<f64>,
    full: Vec<f64>,
    /// `1 / L[k, k]`.
    inv_diag: Vec<f64>,
    /// `w` zeros, then the right-hand side in factor order during a solve.
    work: Vec<f64>,
}

impl EnvelopeCholesky {
    /// Factors `weights[0] M + weights[1] C + weights[2] K` of `a`, with the DOFs taken in
    /// `order` (a permutation of `0..a.n()`; ring order keeps the envelope small).
    pub fn new(a: &TrackMatrices, weights: [f64; 3], order: &[usize]) -> Result<Self> {
        let n = a.n();
        let mut position = vec![usize::MAX; n];
        for (k, &d) in order.iter().enumerate() {
            if d >= n || position[d] != usize::MAX {
                return Err(Error::numerical("the factor's DOF order is not a permutation"));
            }
            position[d] = k;
        }
        if order.len() != n {
            return Err(Error::numerical("the factor's DOF order is not a permutation"));
        }
        let mut first: Vec<usize> = (0..n).collect();
        for (r, c, _) in a.entries() {
            let (i, j) = (position[r], position[c]);
            if j < i {
                first[i] = first[i].min(j);
            }
        }
        let mut start = Vec::with_capacity(n + 1);
        start.push(0);
        for (k, &f) in first.iter().enumerate() {
            start.push(start[k] + (k - f));
        }
        let mut l = vec![0.0; start[n]];
        let mut diag = vec![0.0; n];
        for (r, c, v) in a.entries() {
            let (i, j) = (position[r], position[c]);
            let value = weights[0] * v[0] + weights[1] * v[1] + weights[2] * v[2];
            if i == j {
                diag[i] += value;
            } else if j < i {
                l[start[i] + j - first[i]] += value;
            }
        }

        // Row by row: L[i, j] = (A[i, j] - L[i, ..j] . L[j, ..j]) / L[j, j] over the common
        // envelope, then L[i, i] = sqrt(A[i, i] - |L[i, ..i]|^2).
        let mut inv_diag = vec![0.0; n];
        for i in 0..n {
            let (done, rest) = l.split_at_mut(start[i]);
            let row_i = &mut rest[..i - first[i]];
            let fi = first[i];
            for j in fi..i {
                let fj = first[j];
                let k0 = fi.max(fj);
                let row_j = &done[start[j]..start[j + 1]];
                let s = dot(&row_i[k0 - fi..j - fi], &row_j[k0 - fj..]);
                row_i[j - fi] = (row_i[j - fi] - s) * inv_diag[j];
            }
            let pivot = diag[i] - dot(row_i, row_i);
            if !(pivot > 0.0 && pivot.is_finite()) {
                return Err(Error::numerical(format!(
                    "the track matrix is not positive definite at DOF {} (is every layer supported?)",
                    order[i]
                )));
            }
            inv_diag[i] = 1.0 / pivot.sqrt();
        }

        // Band rows 0..r of width max(i - first[i]), full rows r..n: the r of least storage.
        let mut best = (usize::MAX, 0, 0);
        let mut width = 0;
        let full_after: Vec<usize> = {
            let mut v = vec![0usize; n + 1];
            for i in (0..n).rev() {
                v[i] = v[i + 1] + i;
            }
            v
        };
        for r in 0..=n {
            let cost = r * width + full_after[r];
            if cost < best.0 {
                best = (cost, r, width);
            }
            if r < n {
                width = width.max(r - first[r]);
            }
        }
        let (_, band_rows, w) = best;
        let w = w.max(1);
        let entry = |i: usize, j: usize| -> f64 {
            if j >= first[i] {
                l[start[i] + j - first[i]] * inv_diag[i]
            } else {
                0.0
            }
        };
        let mut band = vec![0.0; band_rows * w];
        for i in 0..band_rows {
            for t in 0..w {
                // column i - w + t
                if let Some(j) = (i + t).checked_sub(w) {
                    band[i * w + t] = entry(i, j);
                }
            }
        }
        let full = (band_rows..n).flat_map(|i| (0..i).map(move |j| (i, j))).map(|(i, j)| entry(i, j)).collect();
        Ok(Self {
            order: order.to_vec(),
            envelope_len: start[n],
            w,
            band_rows,
            band,
            full,
            inv_diag,
            work: vec![0.0; w + n],
        })
    }

    /// Dimension.
    pub fn n(&self) -> usize {
        self.order.len()
    }

    /// Stored entries of `L` below the diagonal, on the envelope.
    pub fn envelope_len(&self) -> usize {
        self.envelope_len
    }

    /// The band width and the number of full rows of the substitutions.
    pub fn band_width_and_full_rows(&self) -> (usize, usize) {
        (self.w, self.n() - self.band_rows)
    }

    /// Overwrites `rhs` with `A^-1 rhs`; allocates nothing.
    ///
    /// Both substitutions are recurrences from row to row. The rows are scaled by the pivots, so
    /// every row is a multiply-add sum, and the band rows run with a fixed width.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        match self.w {
            1 => self.solve_with::<1>(rhs),
            2 => self.solve_with::<2>(rhs),
            3 => self.solve_with::<3>(rhs),
            4 => self.solve_with::<4>(rhs),
            5 => self.solve_with::<5>(rhs),
            6 => self.solve_with::<6>(rhs),
            7 => self.solve_with::<7>(rhs),
            8 => self.solve_with::<8>(rhs),
            _ => self.solve_with::<0>(rhs),
        }
    }

    /// The substitutions with band width `W` known at compile time (`W = 0`: `self.w` at run time).
    fn solve_with<const W: usize>(&mut self, rhs: &mut [f64]) {
        let w = if W == 0 { self.w } else { W };
        let n = self.order.len();
        let (pad, y) = self.work.split_at_mut(w);
        pad.iter_mut().for_each(|x| *x = 0.0);
        for ((yk, &d), s) in y.iter_mut().zip(&self.order).zip(&self.inv_diag) {
            *yk = rhs[d] * s;
        }
        let z = &mut self.work;
        // L z = b: z_i = b_i / L_ii - sum_j (L_ij / L_ii) z_j; band row i reads z[i - w .. i],
        // which is work[i .. i + w]. With the width known at compile time the last w unknowns
        // stay in registers.
        if W > 0 {
            forward_in_registers::<W>(&self.band, z);
        } else {
            for (i, row) in self.band.chunks_exact(w).enumerate() {
                let (before, at) = z.split_at_mut(w + i);
                at[0] -= dot(row, &before[i..]);
            }
        }
        let mut offset = 0;
        for i in self.band_rows..n {
            let row = &self.full[offset..offset + i];
            offset += i;
            let (before, at) = z.split_at_mut(w + i);
            at[0] -= dot(row, &before[w..]);
        }
        // L^T x = z for y_j = L_jj x_j: y_j = z_j - sum_i (L_ij / L_ii) y_i, as columns of L^T
        // from the last row up; x_j = y_j / L_jj at the end.
        for i in (self.band_rows..n).rev() {
            offset -= i;
            let row = &self.full[offset..offset + i];
            let (before, at) = z.split_at_mut(w + i);
            let yi = at[0];
            for (zj, l) in before[w..].iter_mut().zip(row) {
                *zj -= l * yi;
            }
        }
        // Likewise the unknowns each band row updates.
        if W > 0 {
            backward_in_registers::<W>(&self.band, z, self.band_rows);
        } else {
            for (i, row) in self.band.chunks_exact(w).enumerate().rev() {
                let (before, at) = z.split_at_mut(w + i);
                let yi = at[0];
                for (zj, l) in before[i..].iter_mut().zip(row) {
                    *zj -= l * yi;
                }
            }
        }
        for (zk, s) in z[w..].iter_mut().zip(&self.inv_diag) {
            *zk *= s;
        }
        for (zk, &d) in z[w..].iter().zip(&self.order) {
            rhs[d] = *zk;
        }
    }
}

/// Forward substitution of the band rows with the last `W` unknowns held in registers, so that
/// no row reads back what the rows just before it stored (a wide load over recent narrow stores
/// stalls until they reach the cache). `z` is `W` zeros, then the right-hand side.
#[inline(always)]
fn forward_in_registers<const W: usize>(band: &[f64], z: &mut [f64]) {
    let mut window = [0.0f64; W]; // z[i - W .. i]
    for (i, row) in band.chunks_exact(W).enumerate() {
        let mut acc = z[W + i];
        for t in 0..W {
            acc -= row[t] * window[t];
        }
        z[W + i] = acc;
        window = std::array::from_fn(|t| if t + 1 < W { window[t + 1] } else { acc });
    }
}

/// Back substitution of the band rows (the full rows done), with the `W` unknowns that row `i`
/// updates held in registers: one load and one store a row.
#[inline(always)]
fn backward_in_registers<const W: usize>(band: &[f64], z: &mut [f64], rows: usize) {
    let Some(last) = rows.checked_sub(1) else { return };
    let mut window: [f64; W] = std::array::from_fn(|t| z[last + t]); // y[i - W .. i] = work[i .. i + W]
    let mut current = z[W + last];
    for (i, row) in band.chunks_exact(W).enumerate().rev() {
        z[W + i] = current;
        for t in 0..W {
            window[t] -= row[t] * current;
        }
        let next = window[W - 1];
        let incoming = if i > 0 { z[i - 1] } else { 0.0 };
        window = std::array::from_fn(|t| if t == 0 { incoming } else { window[t - 1] });
        current = next;
    }
}

/// `a . b` over the shorter length, with four partial sums so that long rows pipeline.
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for t in 0..4 {
            acc[t] += x[t] * y[t];
        }
    }
    let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for (x, y) in ra.iter().zip(rb) {
        s += x * y;
    }
    s
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::solver::sparse::SparseCholesky;

    /// A ring of 2-DOF nodes with a mass hanging under every third node, numbered layer-major
    /// (as the track is), factored in ring order and in the numbering order.
    fn ring(nodes: usize) -> (TrackMatrices, Vec<usize>) {
        let masses = nodes / 3;
        let mut e = Vec::new();
        let mut sym = |i: usize, j: usize, v: [f64; 3]| {
            e.push((i, j, v));
            if i != j {
                e.push((j, i, v));
            }
        };
        for i in 0..nodes {
            let j = (i + 1) % nodes;
            sym(2 * i, 2 * i, [2.0, 0.3, 12.0]);
            sym(2 * i + 1, 2 * i + 1, [0.1, 0.0, 4.0]);
            sym(2 * i, 2 * j, [0.5, -0.1, -6.0]);
            sym(2 * i, 2 * j + 1, [0.0, 0.0, 3.0]);
            sym(2 * i + 1, 2 * j, [0.0, 0.0, -3.0]);
            sym(2 * i + 1, 2 * j + 1, [0.02, 0.0, 1.0]);
        }
        for m in 0..masses {
            let (r, s) = (2 * 3 * m, 2 * nodes + m);
            sym(r, r, [0.0, 0.0, 5.0]);
            sym(s, s, [3.0, 0.2, 7.0]);
            sym(r, s, [0.0, 0.0, -5.0]);
        }
        let mut order = Vec::new();
        for i in 0..nodes {
            order.extend([2 * i, 2 * i + 1]);
            if i % 3 == 0 && i / 3 < masses {
                order.push(2 * nodes + i / 3);
            }
        }
        (TrackMatrices::from_entries(2 * nodes + masses, e), order)
    }

    #[test]
    fn solves_agree_with_faer_in_any_order() {
        let (a, ring_order) = ring(31);
        let n = a.n();
        let natural: Vec<usize> = (0..n).collect();
        let w = [4.0, 2.0, 1.0];
        let mut reference = SparseCholesky::new(&a.combination(w)).unwrap();
        let b: Vec<f64> = (0..n).map(|i| ((i * 7919) % 23) as f64 - 11.0).collect();
        let mut x_ref = b.clone();
        reference.solve_in_place(&mut x_ref);
        for order in [&ring_order, &natural] {
            let mut f = EnvelopeCholesky::new(&a, w, order).unwrap();
            let mut x = b.clone();
            f.solve_in_place(&mut x);
            for (p, q) in x.iter().zip(&x_ref) {
                assert!((p - q).abs() < 1e-12 * q.abs().max(1.0), "{p} vs {q}");
            }
            // and A x = b
            let mut ax = vec![0.0; n];
            a.mul_combination(w, &x, &mut ax);
            for (p, q) in ax.iter().zip(&b) {
                assert!((p - q).abs() < 1e-10, "{p} vs {q}");
            }
        }
        // ring order: a band plus the full rows of the last node (3 DOFs at most)
        let f = EnvelopeCholesky::new(&a, w, &ring_order).unwrap();
        assert!(f.envelope_len() < 8 * n + 3 * n, "{}", f.envelope_len());
    }

    /// A band of half-width 10 (wider than the widths compiled in), closed into a ring.
    pub(crate) fn wide_band(n: usize) -> TrackMatrices {
        let mut e = Vec::new();
        for i in 0..n {
            e.push((i, i, [3.0, 0.5, 40.0]));
            for d in 1..=10 {
                let j = (i + d) % n;
                let v = [0.1 / d as f64, 0.02, -1.0 / d as f64];
                e.push((i, j, v));
                e.push((j, i, v));
            }
        }
        TrackMatrices::from_entries(n, e)
    }

    #[test]
    fn wide_bands_solve_without_a_compile_time_width() {
        let a = wide_band(60);
        let w = [1.0, 1.0, 1.0];
        let order: Vec<usize> = (0..60).collect();
        let mut f = EnvelopeCholesky::new(&a, w, &order).unwrap();
        assert!(f.band_width_and_full_rows().0 > 8, "{:?}", f.band_width_and_full_rows());
        let b: Vec<f64> = (0..60).map(|i| (i % 7) as f64 - 3.0).collect();
        let mut x = b.clone();
        f.solve_in_place(&mut x);
        let mut ax = vec![0.0; 60];
        a.mul_combination(w, &x, &mut ax);
        for (p, q) in ax.iter().zip(&b) {
            assert!((p - q).abs() < 1e-10, "{p} vs {q}");
        }
    }

    #[test]
    fn rejects_bad_orders_and_indefinite_matrices() {
        let (a, order) = ring(9);
        assert!(EnvelopeCholesky::new(&a, [0.0, 0.0, 1.0], &order[1..]).is_err());
        let mut twice = order.clone();
        twice[1] = twice[0];
        assert!(EnvelopeCholesky::new(&a, [0.0, 0.0, 1.0], &twice).is_err());
        let e = EnvelopeCholesky::new(&a, [0.0, 0.0, -1.0], &order).unwrap_err();
        assert!(e.to_string().contains("not positive definite"), "{e}");
    }
}
