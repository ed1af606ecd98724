//! Small dense solves on preallocated memory (the contact Newton iteration runs every step): a
//! general one with partial pivoting, and the Newton system's own symmetric form.
//!
//! ```
//! // row-major [[0, 2], [1, 1]] x = [4, 3] (the first pivot is zero: rows swap)
//! let mut a = [0.0, 2.0, 1.0, 1.0];
//! let mut b = [4.0, 3.0];
//! assert!(darts::linalg::dense::solve_in_place(&mut a, 2, &mut b));
//! assert_eq!(b, [1.0, 2.0]);
//! ```

use super::lanes::{dispatch, Isa};

/// Solves `a x = b` in place (`a` row-major `n x n`, overwritten; `b` becomes `x`) by Gaussian
/// elimination with partial pivoting. Returns `false` for a singular matrix. Allocates nothing.
pub fn solve_in_place(a: &mut [f64], n: usize, b: &mut [f64]) -> bool {
    solve_in_place_with(Isa::Portable, a, n, b)
}

dispatch! {
    /// [`solve_in_place`] with the instruction set `isa` (the same operations: the same bits).
    pub fn solve_in_place_with => solve_kernel(a: &mut [f64], n: usize, b: &mut [f64]) -> bool
}

#[inline(always)]
fn solve_kernel(a: &mut [f64], n: usize, b: &mut [f64]) -> bool {
    for col in 0..n {
        let (mut piv, mut best) = (col, a[col * n + col].abs());
        for r in col + 1..n {
            let v = a[r * n + col].abs();
            if v > best {
                (piv, best) = (r, v);
            }
        }
        if best == 0.0 || !best.is_finite() {
            return false;
        }
        if piv != col {
            for c in 0..n {
                a.swap(col * n + c, piv * n + c);
            }
            b.swap(col, piv);
        }
        let d = a[col * n + col];
        for r in col + 1..n {
            let f = a[r * n + col] / d;
            if f != 0.0 {
                for c in col..n {
                    a[r * n + c] -= f * a[col * n + c];
                }
                b[r] -= f * b[col];
            }
        }
    }
    for col in (0..n).rev() {
        let mut s = b[col];
        for c in col + 1..n {
            s -= a[col * n + c] * b[c];
        }
        b[col] = s / a[col * n + col];
    }
    true
}

/// The nonzero entries of a small dense matrix, by columns: a product that skips the zeros of a
/// vehicle's mass, damping and stiffness matrices (a few per row of 35).
#[derive(Clone, Debug, Default)]
pub struct SparseByColumns {
    nrows: usize,
    ncols: usize,
    /// `(row, column, value)`, column by column, rows increasing.
    entries: Vec<(usize, usize, f64)>,
}

impl SparseByColumns {
    /// From `nrows x ncols` values stored by columns (nalgebra's order).
    pub fn from_column_major(nrows: usize, ncols: usize, values: &[f64]) -> Self {
        assert_eq!(values.len(), nrows * ncols, "not a {nrows} x {ncols} matrix");
        let entries = (0..ncols)
            .flat_map(|c| (0..nrows).map(move |r| (r, c, values[c * nrows + r])))
            .filter(|e| e.2 != 0.0)
            .collect();
        Self { nrows, ncols, entries }
    }

    /// `y += A x`, each `y_i` summed over the columns in order: the bits of a dense product that
    /// adds column after column (nalgebra's `gemv(1, A, x, 1)`) but for the sign of a zero sum.
    pub fn mul_add_into(&self, x: &[f64], y: &mut [f64]) {
        assert!(x.len() == self.ncols && y.len() == self.nrows, "the vectors are not of this matrix");
        for &(r, c, v) in &self.entries {
            y[r] += v * x[c];
        }
    }
}

/// [`solve_identity_plus_scaled_with`] on this machine's instruction set.
pub fn solve_identity_plus_scaled(w: &[f64], n: usize, c: f64, s: &[f64], b: &mut [f64]) -> bool {
    solve_identity_plus_scaled_with(Isa::detect(), w, n, c, s, b)
}

/// Solves `(I + c W S) x = b` in place (`b` becomes `x`), with `W` symmetric positive
/// semi-definite (`n x n` row-major) and `S = diag(s)`, `s >= 0`: the contact iteration's Newton
/// system (docs/model.md#contact-iteration), with the instruction set `isa` (the same bits on
/// every one). With `z = S^1/2 x` it is the symmetric `(I + c S^1/2 W S^1/2) z = S^1/2 b`,
/// positive definite with every pivot at least 1 in exact arithmetic, eliminated without pivoting
/// (`L D L^T`: no pivot search, no row swaps, one division a column), on the stack in rows padded
/// to four AVX2 registers (eight beyond 15 unknowns); then `x = b - c W S^1/2 z`. Returns
/// `false`, with `b` unchanged, for more than 31 unknowns (a train and gap supports beyond the
/// wide rows), a stiffness negative or not finite, or a pivot not positive: the caller then
/// solves the general system ([`solve_in_place`]).
pub fn solve_identity_plus_scaled_with(isa: Isa, w: &[f64], n: usize, c: f64, s: &[f64], b: &mut [f64]) -> bool {
    // each width its own function: the narrow rows' stack frame stays small
    if n < NARROW_ROW {
        narrow_rows_with(isa, w, n, c, s, b)
    } else if n < WIDE_ROW {
        wide_rows_with(isa, w, n, c, s, b)
    } else {
        false
    }
}

dispatch! {
    /// [`padded_kernel`] in rows of [`NARROW_ROW`].
    fn narrow_rows_with => narrow_rows_kernel(w: &[f64], n: usize, c: f64, s: &[f64], b: &mut [f64]) -> bool
}

dispatch! {
    /// [`padded_kernel`] in rows of [`WIDE_ROW`].
    fn wide_rows_with => wide_rows_kernel(w: &[f64], n: usize, c: f64, s: &[f64], b: &mut [f64]) -> bool
}

#[inline(always)]
fn narrow_rows_kernel(w: &[f64], n: usize, c: f64, s: &[f64], b: &mut [f64]) -> bool {
    padded_kernel::<NARROW_ROW>(w, n, c, s, b)
}

#[inline(always)]
fn wide_rows_kernel(w: &[f64], n: usize, c: f64, s: &[f64], b: &mut [f64]) -> bool {
    padded_kernel::<WIDE_ROW>(w, n, c, s, b)
}

/// Values in a narrow padded row of [`padded_kernel`]: four AVX2 registers, up to 15 unknowns
/// (the Thalys's 14 wheels).
const NARROW_ROW: usize = 16;

/// Values in a wide padded row: eight AVX2 registers, up to 31 unknowns (longer trains, and gap
/// supports beside the wheels).
const WIDE_ROW: usize = 32;

/// `S^1/2` of the stiffnesses `s` (`n` of them) in `root`; false if one is negative or not finite.
#[inline(always)]
fn square_roots(s: &[f64], root: &mut [f64]) -> bool {
    for (r, &si) in root.iter_mut().zip(s) {
        if !(si >= 0.0 && si.is_finite()) {
            return false;
        }
        *r = si.sqrt();
    }
    true
}

/// `x = b - c W r` for `r = S^1/2 z`: the solution from `z`. `W` being symmetric, `W r` is
/// summed as its rows (its columns) times `r_j`, one elementwise pass per `j`.
#[inline(always)]
fn unscale(w: &[f64], n: usize, c: f64, root: &[f64], z: &[f64], b: &mut [f64]) {
    let b = &mut b[..n];
    for (j, w_row) in w.chunks_exact(n).enumerate().take(n) {
        let r = c * root[j] * z[j];
        for (bi, &wji) in b.iter_mut().zip(w_row) {
            *bi -= r * wji;
        }
    }
}

/// The symmetric matrix in rows of `ROW` values with `S^1/2 b` in the last column (`n < ROW`),
/// eliminated without pivoting by whole rows (a few full-width operations a row, no short loops),
/// then substituted back by whole-row dot products whose unknowns not yet found are zero. The
/// columns left of the diagonal keep the elimination's rounding residues; each meets a zero
/// unknown.
#[inline(always)]
fn padded_kernel<const ROW: usize>(w: &[f64], n: usize, c: f64, s: &[f64], b: &mut [f64]) -> bool {
    let last = ROW - 1;
    debug_assert!(n < ROW);
    let mut root = [0.0; ROW];
    if !square_roots(&s[..n], &mut root[..n]) {
        return false;
    }
    let mut a = [[0.0; ROW]; ROW];
    for (i, (row, w_row)) in a.iter_mut().zip(w.chunks_exact(n)).enumerate().take(n) {
        let ci = c * root[i];
        for ((x, &wij), &rj) in row.iter_mut().zip(w_row).zip(&root) {
            *x = ci * wij * rj;
        }
        row[i] += 1.0;
        row[last] = root[i] * b[i];
    }
    let mut inverse = [0.0; ROW];
    for k in 0..n {
        let d = a[k][k];
        if !(d > 0.0 && d.is_finite()) {
            return false;
        }
        inverse[k] = 1.0 / d;
        let pivot_row = a[k];
        for row in &mut a[k + 1..n] {
            let l = row[k] * inverse[k];
            for (x, &p) in row.iter_mut().zip(&pivot_row) {
                *x -= l * p;
            }
        }
    }
    let mut z = [0.0; ROW];
    for i in (0..n).rev() {
        z[i] = (a[i][last] - row_dot(&a[i], &z)) * inverse[i];
    }
    unscale(w, n, c, &root[..n], &z[..n], b);
    true
}

/// `a . x` over a padded row, in four partial sums (a register's lanes) combined in a fixed order.
#[inline(always)]
fn row_dot<const ROW: usize>(a: &[f64; ROW], x: &[f64; ROW]) -> f64 {
    let mut sums = [0.0; 4];
    for (a4, x4) in a.chunks_exact(4).zip(x.chunks_exact(4)) {
        for t in 0..4 {
            sums[t] += a4[t] * x4[t];
        }
    }
    (sums[0] + sums[2]) + (sums[1] + sums[3])
}

#[cfg(test)]
mod tests {
    #[test]
    fn solves_a_pivoting_system() {
        let mut a = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0];
        let x = [1.0, -2.0, 0.5];
        let mut b = [0.0; 3];
        for r in 0..3 {
            b[r] = (0..3).map(|c| a[r * 3 + c] * x[c]).sum();
        }
        assert!(super::solve_in_place(&mut a, 3, &mut b));
        for i in 0..3 {
            assert!((b[i] - x[i]).abs() < 1e-14);
        }
        let mut s = [1.0, 2.0, 2.0, 4.0];
        assert!(!super::solve_in_place(&mut s, 2, &mut [1.0, 1.0]));
    }

    /// The instruction set of this machine gives the portable solve's bits.
    #[test]
    fn every_instruction_set_gives_the_same_bits() {
        let n = 14;
        let a: Vec<f64> =
            (0..n * n).map(|k| ((k * 7919) % 103) as f64 / 17.0 + if k % (n + 1) == 0 { 9.0 } else { 0.0 }).collect();
        let b: Vec<f64> = (0..n).map(|k| k as f64 - 6.5).collect();
        let (mut a1, mut b1, mut a2, mut b2) = (a.clone(), b.clone(), a, b);
        assert!(super::solve_in_place_with(super::Isa::Portable, &mut a1, n, &mut b1));
        assert!(super::solve_in_place_with(super::Isa::detect(), &mut a2, n, &mut b2));
        assert!(b1.iter().zip(&b2).all(|(p, q)| p.to_bits() == q.to_bits()));
    }

    /// The product by the nonzeros is nalgebra's dense `gemv(1, A, x, 1)`, bit for bit.
    #[test]
    fn the_sparse_product_is_the_dense_one() {
        let (r, c) = (9, 7);
        let a = nalgebra::DMatrix::from_fn(
            r,
            c,
            |i, j| if (i * 3 + j) % 4 == 0 { (i as f64 - j as f64) / 3.0 } else { 0.0 },
        );
        let x = nalgebra::DVector::from_fn(c, |i, _| 0.7 - i as f64 / 9.0);
        let mut dense = nalgebra::DVector::from_fn(r, |i, _| 1.0 + i as f64 / 7.0);
        let mut sparse = dense.clone();
        dense.gemv(1.0, &a, &x, 1.0);
        let by_columns = super::SparseByColumns::from_column_major(r, c, a.as_slice());
        by_columns.mul_add_into(x.as_slice(), sparse.as_mut_slice());
        assert!(dense.iter().zip(&sparse).all(|(p, q)| p.to_bits() == q.to_bits()), "{dense} {sparse}");
        assert_eq!(by_columns.entries.len(), a.iter().filter(|v| **v != 0.0).count());
    }

    /// A symmetric positive semi-definite `W` (a Gram matrix of rank `n - 2`), stiffnesses with
    /// zeros among them (wheels out of contact), `c = 1.3`.
    fn newton_system(n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let v: Vec<f64> = (0..n * (n - 2)).map(|k| ((k * 7919) % 101) as f64 / 50.0 - 1.0).collect();
        let w = (0..n * n)
            .map(|k| {
                let (i, j) = (k / n, k % n);
                1e-9 * (0..n - 2).map(|m| v[i * (n - 2) + m] * v[j * (n - 2) + m]).sum::<f64>()
            })
            .collect();
        let s = (0..n).map(|i| if i % 5 == 3 { 0.0 } else { 1e9 * (1.0 + i as f64) }).collect();
        let b = (0..n).map(|i| (i as f64 - 5.5) * 1e-5).collect();
        (w, s, b)
    }

    /// `(I + c W S) x = b` solved in its symmetric form is the general solve's `x` (to rounding),
    /// on every instruction set bit for bit, up to 31 unknowns; a negative stiffness, and more
    /// unknowns (the caller's general solve), are refused with `b` untouched.
    #[test]
    fn the_symmetric_newton_solve_is_the_general_one() {
        // 14: the Thalys; 15, 31: the most the rows of 16 and 32 take; 17: the Thalys on three
        // hanging sleepers; 26: the Thalys of 10 coaches
        for n in [3, 14, 15, 16, 17, 26, 31] {
            symmetric_newton_solve_of(n);
        }
        let (w, s, b) = newton_system(32);
        let mut y = b.clone();
        assert!(!super::solve_identity_plus_scaled(&w, 32, 1.3, &s, &mut y));
        assert_eq!(y, b);
    }

    fn symmetric_newton_solve_of(n: usize) {
        let c = 1.3;
        let (w, s, b) = newton_system(n);
        let mut general: Vec<f64> = (0..n * n).map(|k| c * w[k] * s[k % n] + f64::from(k % (n + 1) == 0)).collect();
        let mut x = b.clone();
        assert!(super::solve_in_place(&mut general, n, &mut x));
        let mut by_isa = Vec::new();
        for isa in [super::Isa::Portable, super::Isa::detect()] {
            let mut y = b.clone();
            assert!(super::solve_identity_plus_scaled_with(isa, &w, n, c, &s, &mut y));
            let scale = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            for (p, q) in x.iter().zip(&y) {
                assert!((p - q).abs() <= 1e-12 * scale, "{p} against {q}");
            }
            by_isa.push(y);
        }
        assert!(by_isa[0].iter().zip(&by_isa[1]).all(|(p, q)| p.to_bits() == q.to_bits()));
        let mut negative = s.clone();
        negative[n / 2] = -1.0;
        let mut y = b.clone();
        assert!(!super::solve_identity_plus_scaled(&w, n, c, &negative, &mut y));
        assert_eq!(y, b);
    }
}
