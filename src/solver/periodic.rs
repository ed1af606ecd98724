//! Rail compliance of a periodic ring from a few solves, and the free rail deflection under a
//! wheel from the same columns (docs/model.md#track-solves).
//!
//! The track repeats every `p` elements round the ring, so its effective matrix commutes with a
//! shift by `p` nodes and so does its inverse: `A^-1[a + p, b + p] = A^-1[a, b]`. The columns of
//! `A^-1` for the rail DOFs of the first period (`2 p` solves, once per time-step size) then give
//! the compliance between any two rail points, so the contact iteration needs no solve at all.
//! A track that does not repeat has `p = elements` (all rail columns).
//!
//! The same columns over every DOF give the rail deflection a right-hand side `b` makes at a
//! rail point without solving: `N^T A^-1 b = (A^-1 N)^T b`, `A` symmetric. The DOFs are numbered
//! along the ring (track/mod.rs), so a shift by `p` nodes is a cyclic shift of the DOF numbers,
//! and a column decays away from its DOF (the effective matrix is dominated by the mass term
//! `M / (beta dt^2)`: a beam on a stiff foundation): it is kept on the window where it exceeds
//! [`COLUMN_CUTOFF`] of its peak, which leaves the sum unchanged but for rounding.
//!
//! ```
//! use darts::solver::{hht::Hht, periodic::PeriodicCompliance};
//! let t = darts::Model::build(&darts::Scenario::default())?.track.unwrap();
//! let factor = t.factor(Hht::new(0.0015, -0.1).effective_weights())?;
//! let g = PeriodicCompliance::new(&factor, &t.rail_dofs, t.period_elements);
//! // a unit force at 30 m: the deflection there is the compliance, from the solve or the columns
//! let p = t.rail_point(30.0);
//! let mut b = vec![0.0; t.ndof];
//! p.dofs().iter().zip(&p.shape).for_each(|(&d, &s)| b[d] += s);
//! let from_columns = g.deflection(&p, &b);
//! factor.solve_in_place(&mut b, &mut vec![0.0; factor.solve_work_len()]);
//! assert!((from_columns - p.interpolate(&b)).abs() < 1e-14 * g.between(&p, &p));
//! # Ok::<(), darts::Error>(())
//! ```

use crate::linalg::envelope::EnvelopeCholesky;
use crate::linalg::lanes::{pair_dot, Isa};
use crate::track::RailPoint;

/// A column entry below this fraction of the column's largest is left out of the window: the
/// terms it drops are below the rounding of the sum.
pub const COLUMN_CUTOFF: f64 = 1e-18;

/// Rail rows of the inverse for the rail DOFs of one period, and the columns over every DOF on
/// their windows.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicCompliance {
    nodes: usize,
    period: usize,
    /// Column `2 j + t` (node `j < period`, DOF type `t`) holds rows `0..2 nodes`.
    columns: Vec<f64>,
    /// Track DOFs.
    ndof: usize,
    /// DOFs per period: a shift by `period` nodes adds this to every DOF (modulo `ndof`).
    period_dofs: usize,
    /// The deflection DOF of node `j` of the first period.
    node_dofs: Vec<usize>,
    /// Per node `j` of the first period: its window's start before its deflection DOF, and the
    /// range in `window_values` of the window of its `w` column, followed by its `theta` column's.
    windows: Vec<(usize, std::ops::Range<usize>)>,
    window_values: Vec<f64>,
    isa: Isa,
}

impl PeriodicCompliance {
    /// `2 period` solves with `factor`; `rail_dofs[node]` are the track DOFs `[w, theta]`. A
    /// `period` whose shift does not map the DOF numbers onto themselves takes every node.
    pub fn new(factor: &EnvelopeCholesky, rail_dofs: &[[usize; 2]], period: usize) -> Self {
        let nodes = rail_dofs.len();
        let ndof = factor.n();
        let period = if shifts_dofs_cyclically(rail_dofs, period, ndof) { period } else { nodes };
        let mut compliance = Self {
            nodes,
            period,
            columns: vec![0.0; 2 * period * 2 * nodes],
            ndof,
            period_dofs: ndof * period / nodes,
            node_dofs: (0..period).map(|j| rail_dofs[j][0]).collect(),
            windows: Vec::with_capacity(period),
            window_values: Vec::new(),
            isa: Isa::detect(),
        };
        compliance.refill(factor, rail_dofs);
        compliance
    }

    /// The same for another factor of the track (another step size), on this memory.
    pub fn refill(&mut self, factor: &EnvelopeCholesky, rail_dofs: &[[usize; 2]]) {
        let n = factor.n();
        let rows = 2 * self.nodes;
        let mut work = vec![0.0; factor.solve_work_len()];
        self.windows.clear();
        self.window_values.clear();
        let mut pair = [vec![0.0; n], vec![0.0; n]];
        for j in 0..self.period {
            for (t, column) in pair.iter_mut().enumerate() {
                column.iter_mut().for_each(|x| *x = 0.0);
                column[rail_dofs[j][t]] = 1.0;
                factor.solve_in_place(column, &mut work);
                let b = 2 * j + t;
                for (r, c) in self.columns[b * rows..(b + 1) * rows].iter_mut().enumerate() {
                    *c = column[rail_dofs[r / 2][r % 2]];
                }
            }
            self.keep_window(self.node_dofs[j], &pair);
        }
    }

    /// Keeps the window round `dof` where either column of a node exceeds the cutoff.
    fn keep_window(&mut self, dof: usize, columns: &[Vec<f64>; 2]) {
        let n = self.ndof;
        let (mut ahead, mut behind) = (0, 0);
        for column in columns {
            let peak = column.iter().fold(0.0f64, |m, c| m.max(c.abs()));
            let kept = |k: usize| column[(dof + k) % n].abs() > COLUMN_CUTOFF * peak;
            ahead = ahead.max((0..n / 2 + 1).rev().find(|&k| kept(k)).unwrap_or(0));
            behind = behind.max((0..n / 2 + 1).rev().find(|&k| kept(n - k)).unwrap_or(0));
        }
        let (behind, len) = if ahead + behind + 1 >= n { (0, n) } else { (behind, ahead + behind + 1) };
        let start = self.window_values.len();
        for column in columns {
            self.window_values.extend((0..len).map(|k| column[(dof + n - behind + k) % n]));
        }
        self.windows.push((behind, start..start + 2 * len));
    }

    /// Runs [`Self::deflection`] with `isa` (by default the fastest the CPU has); every
    /// instruction set gives the same bits, and one the CPU lacks falls back to [`Isa::Portable`].
    pub fn set_isa(&mut self, isa: Isa) {
        self.isa = isa.available();
    }

    /// `A^-1` between rail DOF `(node_a, t_a)` and rail DOF `(node_b, t_b)`.
    #[inline]
    pub fn entry(&self, node_a: usize, t_a: usize, node_b: usize, t_b: usize) -> f64 {
        let shift = node_b - node_b % self.period;
        let nb = node_b - shift;
        let na = (node_a + self.nodes - shift) % self.nodes;
        self.columns[(2 * nb + t_b) * 2 * self.nodes + 2 * na + t_a]
    }

    /// Deflection at point `a` under a unit force at point `b`.
    #[inline]
    pub fn between(&self, a: &RailPoint, b: &RailPoint) -> f64 {
        // the columns of b's nodes, in the first period, and the shift that brings them there
        // (the rows moved back by it: a conditional subtraction, no division per entry)
        let mut s = 0.0;
        for (b_node, b_shape) in [(b.node, [b.shape[0], b.shape[1]]), (b.next, [b.shape[2], b.shape[3]])] {
            if b_shape == [0.0, 0.0] {
                continue;
            }
            let nb = b_node % self.period;
            let shift = b_node - nb;
            let row = |node_a: usize| {
                let na = node_a + self.nodes - shift;
                if na >= self.nodes {
                    na - self.nodes
                } else {
                    na
                }
            };
            let (ra, rn) = (2 * row(a.node), 2 * row(a.next));
            for (tb, &sb) in b_shape.iter().enumerate() {
                if sb == 0.0 {
                    continue;
                }
                let column = &self.columns[(2 * nb + tb) * 2 * self.nodes..][..2 * self.nodes];
                let col = a.shape[0] * column[ra]
                    + a.shape[1] * column[ra + 1]
                    + a.shape[2] * column[rn]
                    + a.shape[3] * column[rn + 1];
                s += sb * col;
            }
        }
        s
    }

    /// The rail deflection at `p` of `A^-1 rhs` (`rhs` over every track DOF), from the windows
    /// of the columns at its DOFs: `sum_k N_k (A^-1 e_k) . rhs`. Allocates nothing.
    #[inline]
    pub fn deflection(&self, p: &RailPoint, rhs: &[f64]) -> f64 {
        let [a, b, c, d] = p.shape;
        self.node_dot(p.node, [a, b], rhs) + self.node_dot(p.next, [c, d], rhs)
    }

    /// `(A^-1 (s_w e_w + s_theta e_theta)) . rhs` at the rail DOFs of `node`, on its window.
    fn node_dot(&self, node: usize, s: [f64; 2], rhs: &[f64]) -> f64 {
        if s == [0.0, 0.0] {
            return 0.0;
        }
        let j = node % self.period;
        let shift = node / self.period * self.period_dofs;
        let (behind, range) = &self.windows[j];
        let (w, theta) = self.window_values[range.clone()].split_at(range.len() / 2);
        let n = self.ndof;
        let start = (self.node_dofs[j] + shift + n - behind) % n;
        let first = w.len().min(n - start);
        let ((w0, w1), (t0, t1)) = (w.split_at(first), theta.split_at(first));
        pair_dot(self.isa, s, w0, t0, &rhs[start..]) + pair_dot(self.isa, s, w1, t1, rhs)
    }
}

/// The shift by `period` nodes maps every rail DOF onto the one `period` nodes on, by adding the
/// same number modulo `ndof` (as it does every DOF of a track numbered along the ring).
fn shifts_dofs_cyclically(rail_dofs: &[[usize; 2]], period: usize, ndof: usize) -> bool {
    let nodes = rail_dofs.len();
    if period == 0 || nodes % period != 0 || (ndof * period) % nodes != 0 {
        return false;
    }
    let step = ndof * period / nodes;
    (0..nodes).all(|n| {
        let base = rail_dofs[n % period];
        (0..2).all(|t| rail_dofs[n][t] == (base[t] + n / period * step) % ndof)
    })
}
