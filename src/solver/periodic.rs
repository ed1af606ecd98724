//! Rail compliance of a periodic ring from a few solves, and the free rail deflection under a
//! wheel from the same columns (docs/model.md#track-solves).
//!
//! The track repeats every `p` elements round the ring, so its effective matrix commutes with a
//! shift by `p` nodes and so does its inverse: `A^-1[a + p, b + p] = A^-1[a, b]`. The columns of
//! `A^-1` for the rail DOFs of the first period (`2 p` solves, once per time-step size) then give
//! the compliance between any two rail points, so the contact iteration needs no solve at all.
//! A track that does not repeat has `p = elements` (every node's columns).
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

/// The columns of the inverse for the rail DOFs of one period, over every DOF, on their windows.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicCompliance {
    period: usize,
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
            period,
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
        let mut work = vec![0.0; factor.solve_work_len()];
        self.windows.clear();
        self.window_values.clear();
        let mut pair = [vec![0.0; n], vec![0.0; n]];
        for j in 0..self.period {
            for (t, column) in pair.iter_mut().enumerate() {
                column.iter_mut().for_each(|x| *x = 0.0);
                column[rail_dofs[j][t]] = 1.0;
                factor.solve_in_place(column, &mut work);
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

    /// Deflection at point `a` under a unit force at point `b`: `N_a A^-1 N_b^T`, from the windows
    /// of the columns at b's DOFs (an entry outside a window is below the cutoff: zero).
    pub fn between(&self, a: &RailPoint, b: &RailPoint) -> f64 {
        self.between_located(&self.locate(a), &self.locate(b))
    }

    /// [`Self::between`] of two points located on their windows.
    #[inline]
    pub fn between_located(&self, a: &LocatedPoint, b: &LocatedPoint) -> f64 {
        let n = self.ndof;
        let mut s = 0.0;
        for node in &b.nodes {
            if node.shape == [0.0, 0.0] {
                continue;
            }
            let (w, theta) = self.columns(node);
            // a's DOF on the window (a conditional subtraction, no division)
            let at = |column: &[f64], d: usize| {
                let k = d + n - node.start;
                let k = if k >= n { k - n } else { k };
                column.get(k).copied().unwrap_or(0.0)
            };
            let [d0, d1, d2, d3] = a.dofs;
            for (column, &sb) in [w, theta].into_iter().zip(&node.shape) {
                if sb == 0.0 {
                    continue;
                }
                let col = a.shape[0] * at(column, d0)
                    + a.shape[1] * at(column, d1)
                    + a.shape[2] * at(column, d2)
                    + a.shape[3] * at(column, d3);
                s += sb * col;
            }
        }
        s
    }

    /// Where the columns of `p`'s two nodes are kept, found once for every [`Self::between_located`]
    /// and [`Self::deflection_located`] of the point (the divisions of the ring's arithmetic are here).
    #[inline]
    pub fn locate(&self, p: &RailPoint) -> LocatedPoint {
        let [a, b, c, d] = p.shape;
        let node = |node: usize, shape: [f64; 2]| {
            let j = node % self.period;
            let shift = node / self.period * self.period_dofs;
            let (behind, range) = &self.windows[j];
            let n = self.ndof;
            NodeWindow {
                start: (self.node_dofs[j] + shift + n - behind) % n,
                values: range.start,
                len: range.len() / 2,
                shape,
            }
        };
        LocatedPoint { nodes: [node(p.node, [a, b]), node(p.next, [c, d])], dofs: p.dofs, shape: p.shape }
    }

    /// The `w` and `theta` columns of a node on its window.
    #[inline]
    fn columns(&self, node: &NodeWindow) -> (&[f64], &[f64]) {
        self.window_values[node.values..node.values + 2 * node.len].split_at(node.len)
    }

    /// The rail deflection at `p` of `A^-1 rhs` (`rhs` over every track DOF), from the windows
    /// of the columns at its DOFs: `sum_k N_k (A^-1 e_k) . rhs`. Allocates nothing.
    pub fn deflection(&self, p: &RailPoint, rhs: &[f64]) -> f64 {
        self.deflection_located(&self.locate(p), rhs)
    }

    /// [`Self::deflection`] at a point located on its windows.
    #[inline]
    pub fn deflection_located(&self, p: &LocatedPoint, rhs: &[f64]) -> f64 {
        let [first, second] = &p.nodes;
        self.node_dot(first, rhs) + self.node_dot(second, rhs)
    }

    /// `(A^-1 (s_w e_w + s_theta e_theta)) . rhs` at the rail DOFs of a node, on its window.
    fn node_dot(&self, node: &NodeWindow, rhs: &[f64]) -> f64 {
        if node.shape == [0.0, 0.0] {
            return 0.0;
        }
        let (w, theta) = self.columns(node);
        let first = w.len().min(self.ndof - node.start);
        let ((w0, w1), (t0, t1)) = (w.split_at(first), theta.split_at(first));
        pair_dot(self.isa, node.shape, w0, t0, &rhs[node.start..]) + pair_dot(self.isa, node.shape, w1, t1, rhs)
    }
}

/// A rail point located on the windows of its nodes' columns ([`PeriodicCompliance::locate`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LocatedPoint {
    nodes: [NodeWindow; 2],
    dofs: [usize; 4],
    shape: [f64; 4],
}

/// One node of a [`LocatedPoint`]: the DOF its window starts at, where its columns start in
/// `window_values` and their length, and the point's shape factors `[w, theta]` at the node.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct NodeWindow {
    start: usize,
    values: usize,
    len: usize,
    shape: [f64; 2],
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
