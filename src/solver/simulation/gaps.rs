//! The gap supports of hanging sleepers in the time step and the static state
//! (docs/model.md#hanging-sleepers): unknowns of the contact iteration beside the wheels, with
//! their compliance from a column of the inverse effective track matrix each.

use super::{Simulation, StaticState, Work};
use crate::error::{Error, Result};
use crate::linalg::envelope::EnvelopeCholesky;
use crate::linalg::lanes::dot;
use crate::linalg::sparse::MassDampingStiffness;
use crate::solver::statics::solve_static;
use crate::track::GapSpring;

/// The columns of `A^-1` at the gaps' DOFs (`gaps.len()` columns of `factor.n()` values).
pub(super) fn columns(factor: &EnvelopeCholesky, gaps: &[GapSpring]) -> Vec<f64> {
    let n = factor.n();
    let mut columns = vec![0.0; n * gaps.len()];
    let mut work = vec![0.0; factor.solve_work_len()];
    for (g, gap) in gaps.iter().enumerate() {
        let column = &mut columns[g * n..(g + 1) * n];
        column[gap.dof] = 1.0;
        factor.solve_in_place(column, &mut work);
    }
    columns
}

/// Fills the compliance of the gap supports (unknowns `nw..`) with the wheels and each other, and
/// their free compressions. A gap's force `G` pushes its mass up, a wheel's `F` the rail down:
/// `W[wheel i][gap g] = -N(x_i) A^-1 e_g`, `W[gap g][gap h] = (A^-1)[s_g, s_h]`, and
/// `delta0_g = u_free[s_g] - gap_g` with `u_free[s_g] = (A^-1 e_g) . rhs`.
pub(super) fn fill_compliance(gaps: &[GapSpring], columns: &[f64], w: &mut Work, nw: usize) {
    let n = nw + gaps.len();
    let ndof = w.u_new.len();
    for (g, gap) in gaps.iter().enumerate() {
        let column = &columns[g * ndof..(g + 1) * ndof];
        let row = nw + g;
        // the free displacement of the gap's mass, e_g . A^-1 rhs = (A^-1 e_g) . rhs
        w.delta0[row] = dot(w.isa, column, &w.rhs) - gap.gap_m;
        for i in 0..nw {
            let c = -w.points_new[i].interpolate(column);
            w.compliance[i * n + row] = c;
            w.compliance[row * n + i] = c;
        }
        // `(A^-1)[s_g, s_h]` for `h >= g` on both sides: `W` symmetric to the bit, as its
        // symmetric Newton solve reads it
        for (h, other) in gaps.iter().enumerate().skip(g) {
            let c = column[other.dof];
            w.compliance[row * n + nw + h] = c;
            w.compliance[(nw + h) * n + row] = c;
        }
    }
}

/// Most passes of the static state's search for the gaps that are closed.
const ACTIVE_SET_PASSES: usize = 50;

impl Simulation {
    /// The static state with the gap supports: the gaps closed in `st` (the state without them)
    /// become linear springs with their offset (`K + k e e^T`, load `k gap e`), until the set of
    /// closed gaps no longer changes. Sets the gaps' static forces in `self.forces`.
    pub(super) fn settle_on_gaps(&mut self, mut st: StaticState, ground: &[f64]) -> Result<StaticState> {
        let Some(t) = &self.model.track else { return Ok(st) };
        let nw = st.forces.len();
        let base = st.clone();
        let mut closed: Vec<bool> = t.gaps.iter().map(|g| st.track_u[g.dof] > g.gap_m).collect();
        for _ in 0..ACTIVE_SET_PASSES {
            if closed.iter().any(|&c| c) {
                let mut entries: Vec<_> = t.matrices.entries().map(|(r, c, v)| (r, c, *v)).collect();
                let mut load = if t.settlement_load.is_empty() { vec![0.0; t.ndof] } else { t.settlement_load.clone() };
                for (g, _) in t.gaps.iter().zip(&closed).filter(|(_, &c)| c) {
                    entries.push((g.dof, g.dof, [0.0, 0.0, g.stiffness_n_m]));
                    load[g.dof] += g.stiffness_n_m * g.gap_m;
                }
                let stiffness = MassDampingStiffness::from_entries(t.ndof, entries);
                let factor = EnvelopeCholesky::factor(&t.envelope, &stiffness.combination([0.0, 0.0, 1.0]))?;
                factor.solve_in_place(&mut load, &mut vec![0.0; factor.solve_work_len()]);
                let settled: Vec<f64> =
                    ground.iter().zip(&self.points).map(|(r, p)| r + p.interpolate(&load)).collect();
                st = solve_static(&self.model.vehicle, Some(&factor), &self.points, &settled, &self.law)?;
                if st.track_u.is_empty() {
                    st.track_u = load;
                } else {
                    st.track_u.iter_mut().zip(&load).for_each(|(u, s)| *u += s);
                }
            } else {
                st = base.clone();
            }
            let now: Vec<bool> = t.gaps.iter().map(|g| st.track_u[g.dof] > g.gap_m).collect();
            if now == closed {
                for (k, g) in t.gaps.iter().enumerate() {
                    self.forces[nw + k] = g.force_and_stiffness(st.track_u[g.dof] - g.gap_m).0;
                }
                return Ok(st);
            }
            closed = now;
        }
        Err(Error::numerical("the static state of the hanging sleepers did not settle"))
    }
}
