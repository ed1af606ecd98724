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
//! use std::sync::Arc;
//! use darts::linalg::envelope::{EnvelopeCholesky, EnvelopeStructure};
//! use darts::linalg::sparse::MassDampingStiffness;
//! // a ring of 5 springs of stiffness 1 between unit masses, each also on a ground spring 1
//! let mut entries = Vec::new();
//! for i in 0..5 {
//!     let j = (i + 1) % 5;
//!     entries.push((i, i, [1.0, 0.0, 3.0]));
//!     entries.push((i, j, [0.0, 0.0, -1.0]));
//!     entries.push((j, i, [0.0, 0.0, -1.0]));
//! }
//! let a = MassDampingStiffness::from_entries(5, entries);
//! // the structure once, for every combination of the matrices (they share the pattern)
//! let structure = Arc::new(EnvelopeStructure::new(a.pattern(), &[0, 1, 2, 3, 4])?);
//! let mut factor = EnvelopeCholesky::factor(&structure, &a.combination([0.0, 0.0, 1.0]))?;
//! let mut work = vec![0.0; factor.solve_work_len()];
//! let mut u = vec![1.0; 5];
//! factor.solve_in_place(&mut u, &mut work); // K u = 1: every mass sits on its ground spring alone
//! assert!(u.iter().all(|&x| (x - 1.0).abs() < 1e-14));
//! // another combination on the same memory: (M + K) u = 2
//! factor.refactor(&a.combination([1.0, 0.0, 1.0]))?;
//! let mut u = vec![2.0; 5];
//! factor.solve_in_place(&mut u, &mut work);
//! assert!(u.iter().all(|&x| (x - 1.0).abs() < 1e-14));
//! # Ok::<(), darts::Error>(())
//! ```

use std::sync::Arc;

use super::band_chains::{BandChains, PARTS};
use super::lanes::{lane_dot, Isa};
use super::sparse::{Combination, Pattern};
use crate::error::{Error, Result};

/// Where the factorization puts a stored entry of the matrix (its row and column in factor
/// order).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot {
    /// On the diagonal, at this position.
    Diagonal(usize),
    /// Below the diagonal, at this offset of the envelope storage.
    Lower(usize),
    /// Above the diagonal: the factor reads the lower triangle only.
    Upper,
}

/// The symbolic part of the factorization: the DOF order, the envelope of `L` (the first column
/// of every row), and the split of `L` into the band and the full rows of the substitutions.
/// It depends only on the sparsity pattern, so it is made once (per track) and shared by the
/// factors of every combination of the matrices.
#[derive(Clone, Debug)]
pub struct EnvelopeStructure {
    /// `order[k]`: the DOF of the matrix at position `k` of the factor.
    order: Vec<usize>,
    /// `first[i]`: the first column of row `i` of `L` (row `i` holds columns `first[i]..i`).
    first: Vec<usize>,
    /// `start[i]`: the offset of row `i` in the envelope storage; `start[n]` its length.
    start: Vec<usize>,
    /// The slot of every stored entry of the pattern, in its order.
    slots: Vec<Slot>,
    /// Band width: band row `i` holds columns `i - w .. i`.
    w: usize,
    band_rows: usize,
    /// `order` is `0..n` (the track's ring numbering): the solves read and write in place.
    identity_order: bool,
}

impl EnvelopeStructure {
    /// Analyses a symmetric pattern (both triangles stored) with the DOFs taken in `order` (a
    /// permutation of `0..pattern.n()`; ring order keeps the envelope small).
    pub fn new(pattern: Pattern<'_>, order: &[usize]) -> Result<Self> {
        let position = positions(order, pattern.n())?;
        let first = first_columns(pattern, &position);
        let start = row_starts(&first);
        let slots = slots(pattern, &position, &first, &start);
        let (band_rows, w) = band_split(&first);
        let identity_order = order.iter().enumerate().all(|(k, &d)| k == d);
        Ok(Self { order: order.to_vec(), first, start, slots, w, band_rows, identity_order })
    }

    /// Dimension.
    pub fn n(&self) -> usize {
        self.order.len()
    }

    /// Stored entries of `L` below the diagonal, on the envelope.
    pub fn envelope_len(&self) -> usize {
        self.start[self.n()]
    }

    /// The band width and the number of full rows of the substitutions.
    pub fn band_width_and_full_rows(&self) -> (usize, usize) {
        (self.w, self.n() - self.band_rows)
    }

    /// Length of the work memory a solve needs ([`EnvelopeCholesky::solve_in_place`]).
    pub fn solve_work_len(&self) -> usize {
        // the band's parts side by side take at most its rows (`BandChains::lanes_len`)
        self.w + self.n() + self.band_rows
    }

    /// Entries of the full rows `band_rows..n` (columns `0..i` of row `i`).
    fn full_len(&self) -> usize {
        (self.band_rows..self.n()).sum()
    }
}

/// `position[d]`: the position of DOF `d` in `order`, which must be a permutation of `0..n`.
fn positions(order: &[usize], n: usize) -> Result<Vec<usize>> {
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
    Ok(position)
}

/// The envelope: the first column coupled to each row from the left, in factor order (the
/// diagonal for a row coupled to none).
fn first_columns(pattern: Pattern<'_>, position: &[usize]) -> Vec<usize> {
    let mut first: Vec<usize> = (0..pattern.n()).collect();
    for (r, c) in pattern.entries() {
        let (i, j) = (position[r], position[c]);
        if j < i {
            first[i] = first[i].min(j);
        }
    }
    first
}

/// Offsets of the rows in the envelope storage (row `i`: `i - first[i]` entries), and its length.
fn row_starts(first: &[usize]) -> Vec<usize> {
    let n = first.len();
    let mut start = Vec::with_capacity(n + 1);
    start.push(0);
    for (k, &f) in first.iter().enumerate() {
        start.push(start[k] + (k - f));
    }
    start
}

/// Where each stored entry of the pattern goes in the factor.
fn slots(pattern: Pattern<'_>, position: &[usize], first: &[usize], start: &[usize]) -> Vec<Slot> {
    pattern
        .entries()
        .map(|(r, c)| {
            let (i, j) = (position[r], position[c]);
            if i == j {
                Slot::Diagonal(i)
            } else if j < i {
                Slot::Lower(start[i] + j - first[i])
            } else {
                Slot::Upper
            }
        })
        .collect()
}

/// Band rows `0..r` of width `max(i - first[i])`, full rows `r..n`: the `r` of least storage.
/// Returns `(r, width)`.
fn band_split(first: &[usize]) -> (usize, usize) {
    let n = first.len();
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
    (band_rows, w.max(1))
}

/// `L` of `A = L L^T` on an [`EnvelopeStructure`] (the numeric part of the factorization).
/// Factored on the envelope, it is then stored for the substitutions as a band of fixed width
/// `w` (rows `0..band_rows`, zero-padded: loops of one length, so no mispredicted branches in
/// rows of a few entries) and full rows for the rest (the ring's last node). Solves read it
/// only, with work memory of the caller, and allocate nothing.
#[derive(Clone, Debug)]
pub struct EnvelopeCholesky {
    structure: Arc<EnvelopeStructure>,
    /// `L` below the diagonal by rows on the envelope (kept for [`EnvelopeCholesky::refactor`]).
    envelope: Vec<f64>,
    /// The diagonal of `A` (likewise).
    diag: Vec<f64>,
    /// `L[i, j] / L[i, i]`, `w` per band row (columns `i - w .. i`, zero-padded): the forward
    /// substitution's rows (the back substitution solves for `L[j, j] x_j`).
    band: Vec<f64>,
    /// The band by columns for the back substitution: row `j` holds `L[j + w - t, j] / L[j + w - t, j + w - t]`
    /// for `t` in `0..w` (zero past the band rows), the farthest first.
    band_by_columns: Vec<f64>,
    /// `L[i, j] / L[i, i]` over columns `0..i` of each full row `i` (both substitutions).
    full: Vec<f64>,
    /// The band's substitutions cut into chains on SIMD lanes (None: a band too short or too
    /// wide to cut), and the full rows' band columns in the order of its parts side by side.
    chains: Option<BandChains>,
    full_by_lanes: Vec<f64>,
    /// `inv_diag` of the band's parts side by side.
    inv_diag_by_lanes: Vec<f64>,
    /// `1 / L[k, k]`.
    inv_diag: Vec<f64>,
    /// The instruction set of the solves.
    isa: Isa,
}

impl EnvelopeCholesky {
    /// Factors the symmetric positive definite `a`, whose pattern `structure` analysed.
    pub fn factor(structure: &Arc<EnvelopeStructure>, a: &Combination<'_>) -> Result<Self> {
        let s = structure;
        let mut factor = Self {
            structure: Arc::clone(structure),
            envelope: vec![0.0; s.envelope_len()],
            diag: vec![0.0; s.n()],
            band: vec![0.0; s.band_rows * s.w],
            band_by_columns: vec![0.0; s.band_rows * s.w],
            full: vec![0.0; s.full_len()],
            chains: None,
            full_by_lanes: Vec::new(),
            inv_diag_by_lanes: Vec::new(),
            inv_diag: vec![0.0; s.n()],
            isa: Isa::detect(),
        };
        factor.refactor(a)?;
        Ok(factor)
    }

    /// Factors `a` (of the pattern the structure analysed) on this factor's memory. After an
    /// error the factor holds no factorization until a call succeeds.
    pub fn refactor(&mut self, a: &Combination<'_>) -> Result<()> {
        let s = &*self.structure;
        if a.n() != s.n() || a.pattern().nnz() != s.slots.len() {
            return Err(Error::numerical("the matrix does not have the pattern its factor's structure analysed"));
        }
        self.scatter(a);
        self.factor_rows()?;
        self.store_for_substitutions();
        Ok(())
    }

    /// Puts the diagonal of `a` and its lower triangle on the envelope, in factor order.
    fn scatter(&mut self, a: &Combination<'_>) {
        self.envelope.iter_mut().for_each(|x| *x = 0.0);
        self.diag.iter_mut().for_each(|x| *x = 0.0);
        for (slot, value) in self.structure.slots.iter().zip(a.values()) {
            match *slot {
                Slot::Diagonal(i) => self.diag[i] += value,
                Slot::Lower(k) => self.envelope[k] += value,
                Slot::Upper => {}
            }
        }
    }

    /// The Cholesky recurrences on the envelope, in place; the inverse pivots to `inv_diag`.
    fn factor_rows(&mut self) -> Result<()> {
        let EnvelopeStructure { order, first, start, .. } = &*self.structure;
        let (l, diag, inv_diag) = (&mut self.envelope, &self.diag, &mut self.inv_diag);
        // Row by row: L[i, j] = (A[i, j] - L[i, ..j] . L[j, ..j]) / L[j, j] over the common
        // envelope, then L[i, i] = sqrt(A[i, i] - |L[i, ..i]|^2).
        for i in 0..order.len() {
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
        Ok(())
    }

    /// Copies `L[i, j] / L[i, i]` from the envelope to the band rows and the full rows.
    fn store_for_substitutions(&mut self) {
        let EnvelopeStructure { first, start, w, band_rows, .. } = &*self.structure;
        let (w, band_rows, n) = (*w, *band_rows, first.len());
        let (l, inv_diag) = (&self.envelope, &self.inv_diag);
        let entry = |i: usize, j: usize| -> f64 {
            if j >= first[i] {
                l[start[i] + j - first[i]] * inv_diag[i]
            } else {
                0.0
            }
        };
        for (i, row) in self.band.chunks_exact_mut(w).enumerate().take(band_rows) {
            for (t, x) in row.iter_mut().enumerate() {
                // column i - w + t
                *x = (i + t).checked_sub(w).map_or(0.0, |j| entry(i, j));
            }
        }
        let band = &self.band;
        for (j, row) in self.band_by_columns.chunks_exact_mut(w).enumerate() {
            for (t, x) in row.iter_mut().enumerate() {
                let i = j + w - t;
                *x = if i < band_rows { band[i * w + t] } else { 0.0 };
            }
        }
        let full = (band_rows..n).flat_map(|i| (0..i).map(move |j| (i, j)));
        for (x, (i, j)) in self.full.iter_mut().zip(full) {
            *x = entry(i, j);
        }
        match &mut self.chains {
            Some(chains) => chains.refill(&self.band, &self.band_by_columns),
            None => self.chains = BandChains::new(&self.band, &self.band_by_columns, w, band_rows),
        }
        if let Some(chains) = &self.chains {
            let lanes = chains.lanes_len();
            self.inv_diag_by_lanes.resize(lanes, 0.0);
            for j in chains.head()..chains.head() + lanes {
                self.inv_diag_by_lanes[chains.lane_of(j)] = self.inv_diag[j];
            }
            self.full_by_lanes.resize((n - band_rows) * lanes, 0.0);
            let mut offset = 0;
            for (r, i) in (band_rows..n).enumerate() {
                let row = &self.full[offset..offset + i];
                offset += i;
                for (j, &x) in row.iter().enumerate().take(band_rows).skip(chains.head()) {
                    self.full_by_lanes[r * lanes + chains.lane_of(j)] = x;
                }
            }
        }
    }

    /// Runs the solves with `isa` (by default the fastest the CPU has); every instruction set
    /// gives the same bits, and one the CPU lacks falls back to [`Isa::Portable`].
    pub fn set_isa(&mut self, isa: Isa) {
        self.isa = isa.available();
    }

    /// The symbolic part.
    pub fn structure(&self) -> &Arc<EnvelopeStructure> {
        &self.structure
    }

    /// Dimension.
    pub fn n(&self) -> usize {
        self.structure.n()
    }

    /// Length of the work memory [`EnvelopeCholesky::solve_in_place`] needs.
    pub fn solve_work_len(&self) -> usize {
        self.structure.solve_work_len()
    }

    /// Overwrites `rhs` with `A^-1 rhs`, with `work` (at least [`Self::solve_work_len`] long) as
    /// its scratch memory; allocates nothing.
    ///
    /// Both substitutions are recurrences from row to row. The rows are scaled by the pivots, so
    /// every row is a sum of fused multiply-adds (one rounding each: the same bits with or without
    /// FMA instructions, [`super::lanes`]), and the band rows run with a fixed width.
    pub fn solve_in_place(&self, rhs: &mut [f64], work: &mut [f64]) {
        self.solve_from(None, rhs, work)
    }

    /// Writes `A^-1 b` into `x` (the same bits as [`Self::solve_in_place`] on a copy of `b`,
    /// without the copy); `work` as there.
    pub fn solve_into(&self, b: &[f64], x: &mut [f64], work: &mut [f64]) {
        assert!(b.len() == self.n(), "the right-hand side has {} entries, not {}", b.len(), self.n());
        self.solve_from(Some(b), x, work)
    }

    /// `x = A^-1 b`, `b` being `x` itself when `None`: every substitution reads its right-hand
    /// side into `work` before it writes `x`.
    fn solve_from(&self, b: Option<&[f64]>, x: &mut [f64], work: &mut [f64]) {
        let len = self.solve_work_len();
        assert!(x.len() == self.n(), "the solution has {} entries, not {}", x.len(), self.n());
        assert!(work.len() >= len, "the solve's work memory has {} entries, not {len}", work.len());
        let work = &mut work[..len];
        match self.isa {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `Isa::Avx2Fma` is only made by `Isa::detect` on a CPU with AVX2 and FMA.
            Isa::Avx2Fma => unsafe { self.solve_avx2_fma(b, x, work) },
            _ => self.solve_any_width(b, x, work),
        }
    }

    /// [`Self::solve_any_width`] compiled for AVX2 and FMA (the same operations: the same bits).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn solve_avx2_fma(&self, b: Option<&[f64]>, x: &mut [f64], work: &mut [f64]) {
        self.solve_any_width(b, x, work)
    }

    /// The substitutions for the band width, `work` as long as the solve needs.
    #[inline(always)]
    fn solve_any_width(&self, b: Option<&[f64]>, x: &mut [f64], work: &mut [f64]) {
        match self.structure.w {
            1 => self.solve_with::<1>(b, x, work),
            2 => self.solve_with::<2>(b, x, work),
            3 => self.solve_with::<3>(b, x, work),
            4 => self.solve_with::<4>(b, x, work),
            5 => self.solve_with::<5>(b, x, work),
            6 => self.solve_with::<6>(b, x, work),
            7 => self.solve_with::<7>(b, x, work),
            8 => self.solve_with::<8>(b, x, work),
            _ => self.solve_with::<0>(b, x, work),
        }
    }

    /// The substitutions with band width `W` known at compile time (`W = 0`: `w` at run time).
    /// `work`: `w` zeros, then the right-hand side in factor order.
    #[inline(always)]
    fn solve_with<const W: usize>(&self, b: Option<&[f64]>, rhs: &mut [f64], work: &mut [f64]) {
        let EnvelopeStructure { order, band_rows, .. } = &*self.structure;
        let band_rows = *band_rows;
        let w = if W == 0 { self.structure.w } else { W };
        if let (Some(chains), true) = (&self.chains, W > 0) {
            return self.solve_chained::<W>(chains, b, rhs, work);
        }
        let n = order.len();
        let input = b.unwrap_or(rhs);
        let work = &mut work[..w + n];
        let (pad, y) = work.split_at_mut(w);
        pad.iter_mut().for_each(|x| *x = 0.0);
        if self.structure.identity_order {
            for ((yk, r), s) in y.iter_mut().zip(input).zip(&self.inv_diag) {
                *yk = r * s;
            }
        } else {
            for ((yk, &d), s) in y.iter_mut().zip(order).zip(&self.inv_diag) {
                *yk = input[d] * s;
            }
        }
        let z = work;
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
        for i in band_rows..n {
            let row = &self.full[offset..offset + i];
            offset += i;
            let (before, at) = z.split_at_mut(w + i);
            at[0] -= dot(row, &before[w..]);
        }
        // L^T x = z for y_j = L_jj x_j: y_j = z_j - sum_i (L_ij / L_ii) y_i, as columns of L^T
        // from the last row up; x_j = y_j / L_jj at the end.
        for i in (band_rows..n).rev() {
            offset -= i;
            let row = &self.full[offset..offset + i];
            let (before, at) = z.split_at_mut(w + i);
            let yi = at[0];
            for (zj, l) in before[w..].iter_mut().zip(row) {
                *zj -= l * yi;
            }
        }
        // The band rows: y_j from the w unknowns after it, held in registers (the band by columns).
        if W > 0 {
            backward_in_registers::<W>(&self.band_by_columns, z);
        } else {
            for (i, row) in self.band.chunks_exact(w).enumerate().rev() {
                let (before, at) = z.split_at_mut(w + i);
                let yi = at[0];
                for (zj, l) in before[i..].iter_mut().zip(row) {
                    *zj -= l * yi;
                }
            }
        }
        if self.structure.identity_order {
            for ((r, zk), s) in rhs.iter_mut().zip(&z[w..]).zip(&self.inv_diag) {
                *r = zk * s;
            }
        } else {
            for ((zk, &d), s) in z[w..].iter().zip(order).zip(&self.inv_diag) {
                rhs[d] = zk * s;
            }
        }
    }
}

impl EnvelopeCholesky {
    /// The substitutions with the band's cut into chains ([`BandChains`]): the head rows and the
    /// full rows in `work[..W + n]` (row `i` at `W + i`), the band's parts side by side after it.
    #[inline(always)]
    fn solve_chained<const W: usize>(&self, chains: &BandChains, b: Option<&[f64]>, rhs: &mut [f64], work: &mut [f64]) {
        let EnvelopeStructure { order, band_rows, identity_order, .. } = &*self.structure;
        let (band_rows, n, head) = (*band_rows, order.len(), chains.head());
        let dof = |k: usize| if *identity_order { k } else { order[k] };
        let (z, lanes) = work.split_at_mut(W + n);
        let lanes = &mut lanes[..chains.lanes_len()];
        let part_rows = lanes.len() / PARTS;
        z[..W].iter_mut().for_each(|x| *x = 0.0);
        let input = b.unwrap_or(rhs);
        for i in (0..head).chain(band_rows..n) {
            z[W + i] = input[dof(i)] * self.inv_diag[i];
        }
        // the band's row `head + p part_rows + k` is lane `p` of step `k` (the order's branch
        // out of the loops: each map compiled on its own)
        let inv_diag_by_lanes = &self.inv_diag_by_lanes[..lanes.len()];
        let in_order = |k: usize, p: usize| head + p * part_rows + k;
        let reordered = |k: usize, p: usize| order[head + p * part_rows + k];
        if *identity_order {
            scale_into_parts(input, inv_diag_by_lanes, lanes, in_order);
        } else {
            scale_into_parts(input, inv_diag_by_lanes, lanes, reordered);
        }
        // L z = b: the head rows, the band's parts, then the full rows
        for (i, row) in self.band.chunks_exact(W).take(head).enumerate() {
            let mut acc = z[W + i];
            for t in 0..W {
                acc = (-row[t]).mul_add(z[i + t], acc);
            }
            z[W + i] = acc;
        }
        chains.forward(self.isa, &z[head..head + W], lanes);
        let by_lanes = lanes.len();
        let mut offset = 0;
        for (r, i) in (band_rows..n).enumerate() {
            let row = &self.full[offset..offset + i];
            offset += i;
            let s = lane_dot(&self.full_by_lanes[r * by_lanes..][..by_lanes], lanes)
                + lane_dot(&row[..head], &z[W..W + head])
                + lane_dot(&row[band_rows..], &z[W + band_rows..W + i]);
            z[W + i] -= s;
        }
        // L^T y = z: the full rows from the last up, the band's parts, then the head rows
        for (r, i) in (band_rows..n).enumerate().rev() {
            offset -= i;
            let row = &self.full[offset..offset + i];
            let yi = z[W + i];
            let (before, _) = z.split_at_mut(W + i);
            for (zj, l) in before[W..W + head].iter_mut().zip(&row[..head]) {
                *zj -= l * yi;
            }
            for (zj, l) in lanes.iter_mut().zip(&self.full_by_lanes[r * by_lanes..][..by_lanes]) {
                *zj -= l * yi;
            }
            for (zj, l) in before[W + band_rows..].iter_mut().zip(&row[band_rows..]) {
                *zj -= l * yi;
            }
        }
        chains.backward(self.isa, lanes);
        // the head rows read the first rows of the first part
        for k in 0..W {
            z[W + head + k] = lanes[k * PARTS];
        }
        for (j, row) in self.band_by_columns.chunks_exact(W).take(head).enumerate().rev() {
            let mut acc = z[W + j];
            for t in 0..W {
                acc = (-row[t]).mul_add(z[2 * W + j - t], acc);
            }
            z[W + j] = acc;
        }
        for i in (0..head).chain(band_rows..n) {
            rhs[dof(i)] = z[W + i] * self.inv_diag[i];
        }
        if *identity_order {
            scale_out_of_parts(lanes, inv_diag_by_lanes, rhs, in_order);
        } else {
            scale_out_of_parts(lanes, inv_diag_by_lanes, rhs, reordered);
        }
    }
}

/// `lanes[k][p] = rhs[dof(k, p)] inv[k][p]`: the band's parts side by side, scaled by the pivots.
#[inline(always)]
fn scale_into_parts(rhs: &[f64], inv: &[f64], lanes: &mut [f64], dof: impl Fn(usize, usize) -> usize) {
    for (k, (lane, inv)) in lanes.chunks_exact_mut(PARTS).zip(inv.chunks_exact(PARTS)).enumerate() {
        for p in 0..PARTS {
            lane[p] = rhs[dof(k, p)] * inv[p];
        }
    }
}

/// `rhs[dof(k, p)] = lanes[k][p] inv[k][p]`: back from the parts side by side.
#[inline(always)]
fn scale_out_of_parts(lanes: &[f64], inv: &[f64], rhs: &mut [f64], dof: impl Fn(usize, usize) -> usize) {
    for (k, (lane, inv)) in lanes.chunks_exact(PARTS).zip(inv.chunks_exact(PARTS)).enumerate() {
        for p in 0..PARTS {
            rhs[dof(k, p)] = lane[p] * inv[p];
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
            acc = (-row[t]).mul_add(window[t], acc);
        }
        z[W + i] = acc;
        window = std::array::from_fn(|t| if t + 1 < W { window[t + 1] } else { acc });
    }
}

/// Back substitution of the band rows (the full rows done) by columns of `L`: `y_j = z_j - sum_t
/// band_by_columns[j][t] y_{j + w - t}`, from the last row up, with the `W` unknowns after row `j`
/// in registers; the farthest is taken first, the nearest (the one just found) last, so that one
/// fused multiply-add a row is on the recurrence's path.
#[inline(always)]
fn backward_in_registers<const W: usize>(band_by_columns: &[f64], z: &mut [f64]) {
    // y[j + W - t] for the row below: past the band rows the columns are zero
    let mut window = [0.0f64; W];
    for (j, row) in band_by_columns.chunks_exact(W).enumerate().rev() {
        let mut acc = z[W + j];
        for t in 0..W {
            acc = (-row[t]).mul_add(window[t], acc);
        }
        z[W + j] = acc;
        window = std::array::from_fn(|t| if t + 1 < W { window[t + 1] } else { acc });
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
    use crate::linalg::sparse::{MassDampingStiffness, SparseCholesky};

    /// Analyses `a` in `order` and factors its combination `w`.
    fn factor(a: &MassDampingStiffness, w: [f64; 3], order: &[usize]) -> Result<EnvelopeCholesky> {
        let structure = Arc::new(EnvelopeStructure::new(a.pattern(), order)?);
        EnvelopeCholesky::factor(&structure, &a.combination(w))
    }

    /// `A^-1 b` with a work vector of the length asked for.
    fn solve(f: &EnvelopeCholesky, b: &[f64]) -> Vec<f64> {
        let mut x = b.to_vec();
        f.solve_in_place(&mut x, &mut vec![0.0; f.solve_work_len()]);
        x
    }

    /// A ring of 2-DOF nodes with a mass hanging under every third node, numbered layer-major
    /// (as the track is), factored in ring order and in the numbering order.
    fn ring(nodes: usize) -> (MassDampingStiffness, Vec<usize>) {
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
        (MassDampingStiffness::from_entries(2 * nodes + masses, e), order)
    }

    #[test]
    fn solves_agree_with_faer_in_any_order() {
        // 31 nodes: the band substituted whole; 211: cut into chains (`BandChains`)
        for nodes in [31, 211] {
            let (a, ring_order) = ring(nodes);
            let n = a.n();
            let natural: Vec<usize> = (0..n).collect();
            let w = [4.0, 2.0, 1.0];
            let mut reference = SparseCholesky::new(&a.combination(w).to_faer()).unwrap();
            let b: Vec<f64> = (0..n).map(|i| ((i * 7919) % 23) as f64 - 11.0).collect();
            let mut x_ref = b.clone();
            reference.solve_in_place(&mut x_ref);
            for order in [&ring_order, &natural] {
                let f = factor(&a, w, order).unwrap();
                let x = solve(&f, &b);
                for (p, q) in x.iter().zip(&x_ref) {
                    assert!((p - q).abs() < 1e-12 * q.abs().max(1.0), "{nodes} nodes: {p} vs {q}");
                }
                // and A x = b
                let mut ax = vec![0.0; n];
                a.combination(w).mul(&x, &mut ax);
                for (p, q) in ax.iter().zip(&b) {
                    assert!((p - q).abs() < 1e-10, "{nodes} nodes: {p} vs {q}");
                }
                if std::ptr::eq(order, &ring_order) {
                    assert_eq!(f.chains.is_some(), nodes == 211, "{nodes} nodes in ring order");
                }
            }
        }
        let (a, ring_order) = ring(31);
        let (n, w) = (a.n(), [4.0, 2.0, 1.0]);
        // ring order: a band plus the full rows of the last node (3 DOFs at most)
        let f = factor(&a, w, &ring_order).unwrap();
        assert!(f.structure().envelope_len() < 8 * n + 3 * n, "{}", f.structure().envelope_len());
    }

    /// A factor refactored with another combination on its memory is the factor made afresh
    /// for it, bit for bit; a solve with a longer work vector, or with one used before, is the same.
    #[test]
    fn a_refactored_factor_equals_a_new_one() {
        let (a, order) = ring(31);
        let n = a.n();
        let b: Vec<f64> = (0..n).map(|i| ((i * 31) % 17) as f64 - 8.0).collect();
        let mut f = factor(&a, [0.0, 0.0, 1.0], &order).unwrap();
        let before = solve(&f, &b);
        for w in [[4.0, 2.0, 1.0], [0.0, 0.0, 1.0], [1e6, 2e3, 1.1]] {
            f.refactor(&a.combination(w)).unwrap();
            let fresh = EnvelopeCholesky::factor(f.structure(), &a.combination(w)).unwrap();
            assert_eq!((&f.band, &f.full, &f.inv_diag), (&fresh.band, &fresh.full, &fresh.inv_diag), "{w:?}");
            let mut x = b.clone();
            let mut work = vec![f64::NAN; f.solve_work_len() + 5];
            f.solve_in_place(&mut x, &mut work);
            assert_eq!(x, solve(&fresh, &b), "{w:?}");
            f.solve_in_place(&mut x, &mut work); // work left as the last solve left it
            assert_eq!(x, solve(&fresh, &solve(&fresh, &b)), "{w:?}");
        }
        f.refactor(&a.combination([0.0, 0.0, 1.0])).unwrap();
        assert_eq!(solve(&f, &b), before, "back to the first matrix");
        // a matrix of another pattern is refused
        let other = wide_band(n);
        assert!(f.refactor(&other.combination([0.0, 0.0, 1.0])).is_err());
    }

    /// A band of half-width 10 (wider than the widths compiled in), closed into a ring.
    pub(crate) fn wide_band(n: usize) -> MassDampingStiffness {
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
        MassDampingStiffness::from_entries(n, e)
    }

    #[test]
    fn wide_bands_solve_without_a_compile_time_width() {
        let a = wide_band(60);
        let w = [1.0, 1.0, 1.0];
        let order: Vec<usize> = (0..60).collect();
        let f = factor(&a, w, &order).unwrap();
        let structure = f.structure();
        assert!(structure.band_width_and_full_rows().0 > 8, "{:?}", structure.band_width_and_full_rows());
        let b: Vec<f64> = (0..60).map(|i| (i % 7) as f64 - 3.0).collect();
        let x = solve(&f, &b);
        let mut ax = vec![0.0; 60];
        a.combination(w).mul(&x, &mut ax);
        for (p, q) in ax.iter().zip(&b) {
            assert!((p - q).abs() < 1e-10, "{p} vs {q}");
        }
    }

    #[test]
    fn rejects_bad_orders_and_indefinite_matrices() {
        let (a, order) = ring(9);
        assert!(EnvelopeStructure::new(a.pattern(), &order[1..]).is_err());
        let mut twice = order.clone();
        twice[1] = twice[0];
        assert!(EnvelopeStructure::new(a.pattern(), &twice).is_err());
        let e = factor(&a, [0.0, 0.0, -1.0], &order).unwrap_err();
        assert!(e.to_string().contains("not positive definite"), "{e}");
    }
}
