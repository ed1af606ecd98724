//! Small dense solves on preallocated memory (the contact Newton iteration runs every step).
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
}
