//! [`Simulation`]: the state of one run and its time step.

use nalgebra::{DMatrix, DVector};

mod advance;
mod comfort;
mod gaps;
mod persist;

pub use advance::{InputRamps, Interrupted, StepPlan, TooManySteps};

use comfort::RunningComfort;

use super::hht::Hht;
use super::inputs::LeadingProfile;
use super::periodic::{LocatedPoint, PeriodicCompliance};
use super::statics::{solve_static, StaticState};
use crate::contact::{ContactLaw, ContactLawKind};
use crate::error::{check_range, Error, Result};
use crate::limits::{
    HHT_ALPHA_MIN, INPUT_IRREGULARITY_MAX_M, PRESCRIBED_FORCE_MAX_N, SPEED_MAX_M_S, TIME_STEP_MAX_S, TIME_STEP_MIN_S,
};
use crate::linalg::dense::{self, SparseByColumns};
use crate::linalg::envelope::EnvelopeCholesky;
use crate::linalg::lanes::{dispatch, Isa};
use crate::linalg::ring_product::RingVectors;
use crate::model::Model;
use crate::output::{CarbodyOutput, StepOutput, WheelOutput};
use crate::scenario::Scenario;
use crate::track::{RailPoint, SupportKind};

/// What depends on the time step size: factorizations and compliances.
struct StepOperator {
    hht: Hht,
    /// Effective track matrix factor and rail compliance (None: rigid track).
    track: Option<(EnvelopeCholesky, PeriodicCompliance)>,
    /// Inverse of the vehicle's effective matrix (small, dense).
    vehicle_inverse: DMatrix<f64>,
    /// The columns of `vehicle_inverse` at the wheels' DOFs, row by row (`[k * wheels + j]`: row
    /// `k`, wheel `j`; zero for a wheel without a DOF), as the step reads them.
    wheel_columns: Vec<f64>,
    /// Column `g` (`ndof` values) of the inverse of the effective track matrix at the DOF of gap
    /// support `g` (docs/model.md#hanging-sleepers).
    gap_columns: Vec<f64>,
}

impl StepOperator {
    fn new(model: &Model, dt: f64, alpha: f64) -> Result<Self> {
        let hht = Hht::new(dt, alpha);
        let w = hht.effective_weights();
        let mut gap_columns = Vec::new();
        let track = match &model.track {
            Some(t) => {
                let factor = t.factor(w)?;
                let compliance = PeriodicCompliance::new(&factor, &t.rail_dofs, t.period_elements);
                gap_columns = gaps::columns(&factor, &t.gaps);
                Some((factor, compliance))
            }
            None => None,
        };
        let vehicle_inverse = vehicle_inverse(model, w)?;
        let wheel_columns = wheel_columns(model, &vehicle_inverse);
        Ok(Self { hht, track, vehicle_inverse, wheel_columns, gap_columns })
    }

    /// Makes this the operator of step size `dt`, refactoring the track's effective matrix on
    /// the memory of the old one. After an error the operator is unusable.
    fn renew(&mut self, model: &Model, dt: f64, alpha: f64) -> Result<()> {
        let hht = Hht::new(dt, alpha);
        let w = hht.effective_weights();
        if let (Some(t), Some((factor, compliance))) = (&model.track, &mut self.track) {
            factor.refactor(&t.matrices.combination(w))?;
            compliance.refill(factor, &t.rail_dofs);
            self.gap_columns = gaps::columns(factor, &t.gaps);
        }
        self.vehicle_inverse = vehicle_inverse(model, w)?;
        self.wheel_columns = wheel_columns(model, &self.vehicle_inverse);
        self.hht = hht;
        Ok(())
    }
}

/// The inverse of the vehicle's effective matrix of weights `w`.
fn vehicle_inverse(model: &Model, w: [f64; 3]) -> Result<DMatrix<f64>> {
    let v = &model.vehicle;
    let k_eff = &v.mass * w[0] + &v.damping * w[1] + &v.stiffness * w[2];
    if v.ndof() == 0 {
        Ok(k_eff)
    } else {
        k_eff.try_inverse().ok_or_else(|| Error::numerical("singular effective vehicle matrix"))
    }
}

/// [`StepOperator::wheel_columns`] of `inverse`.
fn wheel_columns(model: &Model, inverse: &DMatrix<f64>) -> Vec<f64> {
    let wheels = &model.vehicle.wheels;
    (0..inverse.nrows()).flat_map(|k| wheels.iter().map(move |w| w.dof.map_or(0.0, |d| inverse[(k, d)]))).collect()
}

/// Displacement, velocity and acceleration of a set of DOFs.
#[derive(Clone, Debug, Default)]
struct Motion {
    u: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
}

impl Motion {
    fn at_rest(u: Vec<f64>) -> Self {
        let n = u.len();
        Self { u, v: vec![0.0; n], a: vec![0.0; n] }
    }

    /// Writes the HHT history vectors `x_m, x_c, x_k`.
    fn history(&self, h: &Hht, xm: &mut [f64], xc: &mut [f64], xk: &mut [f64]) {
        for j in 0..self.u.len() {
            (xm[j], xc[j], xk[j]) = h.history(self.u[j], self.v[j], self.a[j]);
        }
    }

    /// Writes `x'_m` and `x'_c` per DOF (the stiffness term is carried by the last right-hand side).
    fn history_without_k(&self, h: &Hht, x: &mut RingVectors, isa: Isa) {
        history_without_k_with(isa, self, h, x)
    }

    /// Advances to the new displacement `u1`.
    fn advance(&mut self, h: &Hht, u1: &[f64], isa: Isa) {
        advance_with(isa, self, h, u1)
    }

    /// [`Self::advance`], then [`Self::history_without_k`] of the new state, in one pass (the
    /// same bits as the two apart).
    fn advance_with_history(&mut self, h: &Hht, u1: &[f64], x: &mut RingVectors, isa: Isa) {
        advance_with_history_with(isa, self, h, u1, x)
    }
}

dispatch! {
    /// [`Motion::history_without_k`] with the instruction set `isa` (elementwise: the same bits).
    fn history_without_k_with => history_without_k_kernel(m: &Motion, h: &Hht, x: &mut RingVectors) -> ()
}

#[inline(always)]
fn history_without_k_kernel(m: &Motion, h: &Hht, x: &mut RingVectors) {
    let (xm, xc) = x.interiors_mut();
    let (u, v, a) = (&m.u[..xm.len()], &m.v[..xm.len()], &m.a[..xm.len()]);
    for j in 0..xm.len() {
        [xm[j], xc[j]] = h.history_without_k(u[j], v[j], a[j]);
    }
}

dispatch! {
    /// [`Motion::advance`] with the instruction set `isa` (elementwise: the same bits).
    fn advance_with => advance_kernel(m: &mut Motion, h: &Hht, u1: &[f64]) -> ()
}

dispatch! {
    /// [`Motion::advance_with_history`] with the instruction set `isa` (elementwise: the same bits).
    fn advance_with_history_with => advance_with_history_kernel(m: &mut Motion, h: &Hht, u1: &[f64], x: &mut RingVectors) -> ()
}

#[inline(always)]
fn advance_with_history_kernel(m: &mut Motion, h: &Hht, u1: &[f64], x: &mut RingVectors) {
    let (xm, xc) = x.interiors_mut();
    let n = u1.len();
    let (u, v, a, xm, xc) = (&mut m.u[..n], &mut m.v[..n], &mut m.a[..n], &mut xm[..n], &mut xc[..n]);
    for j in 0..n {
        let (v1, a1) = h.update(u1[j], u[j], v[j], a[j]);
        (u[j], v[j], a[j]) = (u1[j], v1, a1);
        [xm[j], xc[j]] = h.history_without_k(u1[j], v1, a1);
    }
}

#[inline(always)]
fn advance_kernel(m: &mut Motion, h: &Hht, u1: &[f64]) {
    let n = u1.len();
    let (u, v, a) = (&mut m.u[..n], &mut m.v[..n], &mut m.a[..n]);
    for j in 0..n {
        let (v1, a1) = h.update(u1[j], u[j], v[j], a[j]);
        (u[j], v[j], a[j]) = (u1[j], v1, a1);
    }
}

/// Work memory of a step, allocated once.
struct Work {
    x_mass_damping: RingVectors,
    /// `x_mass_damping` holds the history of the current state at the current step size: the
    /// last step wrote it as it advanced (set by [`Simulation::take_step`], used up by the
    /// next step; a state or a step size set otherwise clears it).
    history_ready: bool,
    /// The track's right-hand side: after a step, the one that gave the current displacements.
    rhs: Vec<f64>,
    rhs_next: Vec<f64>,
    u_new: Vec<f64>,
    /// Work memory of the track solves.
    solve: Vec<f64>,
    vm: DVector<f64>,
    vc: DVector<f64>,
    vk: DVector<f64>,
    v_rhs: DVector<f64>,
    v_tmp: DVector<f64>,
    z_new: Vec<f64>,
    points_new: Vec<RailPoint>,
    irregularity_new: Vec<f64>,
    rail_free: Vec<f64>,
    /// The rail points under the wheels, located on the compliance's windows.
    located: Vec<LocatedPoint>,
    delta0: Vec<f64>,
    delta: Vec<f64>,
    trial: Vec<f64>,
    force: Vec<f64>,
    stiffness: Vec<f64>,
    residual: Vec<f64>,
    newton_step: Vec<f64>,
    compliance: Vec<f64>,
    /// The Newton system's general form, where its symmetric form is refused.
    jacobian: Vec<f64>,
    /// The irregularity inputs under the wheels at the start of an [`Simulation::advance`].
    wheel_inputs_at_start: Vec<f64>,
    /// The instruction set of the elementwise loops.
    isa: Isa,
}

/// One simulation run: the model, its state and the work memory of the time step.
///
/// ```no_run
/// let mut sim = darts::Simulation::new(&darts::Scenario::default()).unwrap();
/// while sim.time_s() < 0.3 {
///     sim.step().unwrap();
/// }
/// println!("wheel 8: {} N", sim.output().wheels[7].contact_force_n);
/// ```
pub struct Simulation {
    model: Model,
    law: ContactLaw,
    static_state: StaticState,
    /// The factored static stiffness of the track (None: rigid), for every static solution.
    static_factor: Option<EnvelopeCholesky>,
    op: StepOperator,
    /// The vehicle's mass, damping and stiffness matrices by their nonzeros (the step's products).
    vehicle_matrices: [SparseByColumns; 3],
    time_s: f64,
    /// Time and step count when the step size last changed: `time_s = base + (steps - n) dt`.
    time_base_s: f64,
    steps_base: u64,
    position_m: f64,
    speed_m_s: f64,
    steps: u64,
    track: Motion,
    vehicle: Motion,
    forces: Vec<f64>,
    points: Vec<RailPoint>,
    work: Work,
    output: StepOutput,
    newton_iterations: u64,
    /// Steps in which at least one wheel was out of contact.
    contact_loss_steps: u64,
    /// Operators of other step sizes used before (a small cache).
    spare_operators: Vec<StepOperator>,
    /// External inputs: extra depth under each wheel, and at the leading wheel.
    extra_irregularity_m: Vec<f64>,
    leading_irregularity_m: f64,
    leading_profile: LeadingProfile,
    /// Identifies the model in saved states (`persist::fingerprint`).
    fingerprint: u64,
    /// The running ride comfort of the car bodies since the static start, at the step size.
    comfort: RunningComfort,
}

/// How many operators of other step sizes are kept.
const SPARE_OPERATORS: usize = 4;

const NEWTON_MAX_ITERATIONS: usize = 60;

impl Simulation {
    /// Builds the model of `scenario`, solves its static state and gets ready to step.
    pub fn new(scenario: &Scenario) -> Result<Simulation> {
        let model = Model::build(scenario)?;
        Self::from_model(
            model,
            scenario.effective_time_step_s(),
            scenario.solver.hht_alpha,
            scenario.run.start_position_m,
            scenario.run.speed_m_s,
        )
    }

    /// Builds from an assembled model.
    pub fn from_model(model: Model, dt: f64, alpha: f64, start_position_m: f64, speed_m_s: f64) -> Result<Simulation> {
        check_range("solver.time_step_s", dt, TIME_STEP_MIN_S, TIME_STEP_MAX_S)?;
        check_range("solver.hht_alpha", alpha, HHT_ALPHA_MIN, 0.0)?;
        check_range("run.speed_m_s", speed_m_s, 0.0, SPEED_MAX_M_S)?;
        let nw = model.vehicle.wheels.len();
        // the unknowns of the contact iteration: the wheels' forces, then the gap supports'
        let n = nw + model.track.as_ref().map_or(0, |t| t.gaps.len());
        let nv = model.vehicle.ndof();
        let points: Vec<RailPoint> =
            model.vehicle.wheels.iter().map(|w| rail_point(&model, start_position_m - w.offset_m)).collect();
        let irregularity: Vec<f64> =
            model.vehicle.wheels.iter().map(|w| model.irregularity.depth(start_position_m - w.offset_m)).collect();

        // The static loads on a smooth rail define the linearised law.
        let hertz = model.hertz();
        let static_factor = static_factor(&model)?;
        let law = match model.contact_kind {
            ContactLawKind::Hertz => hertz,
            ContactLawKind::Linear => {
                let smooth = vec![0.0; nw];
                let nominal = solve_static(&model.vehicle, static_factor.as_ref(), &points, &smooth, &hertz)?;
                ContactLaw::linearised(model.hertz_constant, &nominal.forces)
            }
        };
        let static_state = StaticState { z: DVector::zeros(nv), forces: vec![0.0; nw], track_u: Vec::new() };
        let op = StepOperator::new(&model, dt, alpha)?;
        let fingerprint = persist::fingerprint(&model, &law, alpha);
        let ndof = model.track.as_ref().map_or(0, |t| t.ndof);
        let track = Motion::at_rest(vec![0.0; ndof]);
        let vehicle = Motion::at_rest(vec![0.0; nv]);
        let dv = || DVector::zeros(nv);
        let work = Work {
            x_mass_damping: match &model.track {
                Some(t) => t.matrices.product_vectors(),
                None => RingVectors::new(0, 0),
            },
            history_ready: false,
            rhs: vec![0.0; ndof],
            rhs_next: vec![0.0; ndof],
            u_new: vec![0.0; ndof],
            solve: vec![0.0; model.track.as_ref().map_or(0, |t| t.envelope.solve_work_len())],
            vm: dv(),
            vc: dv(),
            vk: dv(),
            v_rhs: dv(),
            v_tmp: dv(),
            z_new: vec![0.0; nv],
            points_new: points.clone(),
            irregularity_new: irregularity.clone(),
            rail_free: vec![0.0; nw],
            located: vec![LocatedPoint::default(); nw],
            delta0: vec![0.0; n],
            delta: vec![0.0; n],
            trial: vec![0.0; n],
            force: vec![0.0; n],
            stiffness: vec![0.0; n],
            residual: vec![0.0; n],
            newton_step: vec![0.0; n],
            compliance: vec![0.0; n * n],
            jacobian: vec![0.0; n * n],
            wheel_inputs_at_start: vec![0.0; nw],
            isa: Isa::detect(),
        };
        let output = StepOutput {
            time_s: 0.0,
            position_m: start_position_m,
            wheels: vec![WheelOutput::default(); nw],
            carbodies: vec![CarbodyOutput::default(); model.vehicle.carbodies.len()],
        };
        let train_length = model.vehicle.wheels.iter().map(|w| w.offset_m).fold(0.0, f64::max);
        let comfort = RunningComfort::new(model.vehicle.carbodies.len(), dt, 0.0);
        let by_columns = |m: &DMatrix<f64>| SparseByColumns::from_column_major(m.nrows(), m.ncols(), m.as_slice());
        let v = &model.vehicle;
        let vehicle_matrices = [by_columns(&v.mass), by_columns(&v.damping), by_columns(&v.stiffness)];
        let mut sim = Simulation {
            vehicle_matrices,
            forces: vec![0.0; n],
            contact_loss_steps: 0,
            spare_operators: Vec::new(),
            extra_irregularity_m: vec![0.0; nw],
            leading_irregularity_m: 0.0,
            leading_profile: LeadingProfile::new(train_length),
            static_state,
            static_factor,
            model,
            law,
            op,
            time_s: 0.0,
            time_base_s: 0.0,
            steps_base: 0,
            position_m: start_position_m,
            speed_m_s,
            steps: 0,
            track,
            vehicle,
            points,
            work,
            output,
            newton_iterations: 0,
            fingerprint,
            comfort,
        };
        sim.settle()?;
        Ok(sim)
    }

    /// Puts the train at rest in its static state at the current position, with the current
    /// irregularity inputs (docs/model.md#static-solution: the start of every run). Also used when inputs change
    /// before the first step (FMU initialization).
    pub fn settle(&mut self) -> Result<()> {
        let x = self.position_m;
        self.leading_profile.clear();
        self.leading_profile.record(x, self.leading_irregularity_m);
        for (i, wheel) in self.model.vehicle.wheels.iter().enumerate() {
            self.points[i] = rail_point(&self.model, x - wheel.offset_m);
            self.work.irregularity_new[i] = self.irregularity_under(i, x);
        }
        let factor = self.static_factor.as_ref();
        // a settled ground deflects the track before the train is on it: the rail under the
        // wheels starts that much lower (docs/model.md#settlement)
        let settled = self.settled_track();
        let mut ground = self.work.irregularity_new.clone();
        if let Some(u_s) = &settled {
            ground.iter_mut().zip(&self.points).for_each(|(r, p)| *r += p.interpolate(u_s));
        }
        let mut st = solve_static(&self.model.vehicle, factor, &self.points, &ground, &self.law)?;
        if let Some(u_s) = &settled {
            if st.track_u.is_empty() {
                st.track_u = u_s.clone();
            } else {
                st.track_u.iter_mut().zip(u_s).for_each(|(u, s)| *u += s);
            }
        }
        let nw = st.forces.len();
        if self.forces.len() > nw {
            let irregularity = self.work.irregularity_new.clone();
            st = self.settle_on_gaps(st, &irregularity)?;
        }
        self.track =
            Motion::at_rest(if st.track_u.is_empty() { vec![0.0; self.track.u.len()] } else { st.track_u.clone() });
        self.vehicle = Motion::at_rest(st.z.iter().copied().collect());
        self.forces[..nw].copy_from_slice(&st.forces);
        self.static_state = st;
        self.work.points_new.copy_from_slice(&self.points);
        self.refresh_track_rhs();
        self.comfort = RunningComfort::new(self.model.vehicle.carbodies.len(), self.op.hht.dt, self.time_s);
        self.fill_output();
        self.comfort.resume_at(self.time_s, &mut self.output.carbodies);
        Ok(())
    }

    /// The static deflection of the track under the load of its settled ground alone (None:
    /// no settlement).
    fn settled_track(&self) -> Option<Vec<f64>> {
        match (&self.model.track, &self.static_factor) {
            (Some(t), Some(factor)) if !t.settlement_load.is_empty() => {
                let mut u = t.settlement_load.clone();
                factor.solve_in_place(&mut u, &mut vec![0.0; factor.solve_work_len()]);
                Some(u)
            }
            _ => None,
        }
    }

    /// Sets the track's right-hand side to `K_eff u` (after the state or the step size changed),
    /// and leaves the history of the next step to it.
    fn refresh_track_rhs(&mut self) {
        self.work.history_ready = false;
        if let Some(t) = &self.model.track {
            t.matrices.combination(self.op.hht.effective_weights()).mul(&self.track.u, &mut self.work.rhs);
        }
    }

    /// Irregularity under wheel `i` with the leading wheel at travelled position `x_lead`: the
    /// scenario's profile plus the inputs, and the wheel's flats (allocates nothing).
    fn irregularity_under(&self, i: usize, x_lead: f64) -> f64 {
        let s = self.model.vehicle.wheels[i].offset_m;
        let replayed = if s == 0.0 { self.leading_irregularity_m } else { self.leading_profile.depth_at(x_lead - s) };
        let r = self.model.irregularity.depth(x_lead - s) + self.extra_irregularity_m[i] + replayed;
        if self.model.wheel_flats.is_none() {
            r
        } else {
            r + self.model.wheel_flats.depth(i, x_lead)
        }
    }

    /// The assembled model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Simulated time (s).
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Total Newton iterations on the contact forces so far.
    pub fn newton_iterations(&self) -> u64 {
        self.newton_iterations
    }

    /// The outputs of the last step (at t = 0: the static state).
    pub fn output(&self) -> &StepOutput {
        &self.output
    }

    /// Contact forces of the static initial state (N).
    pub fn static_contact_forces(&self) -> &[f64] {
        &self.static_state.forces
    }

    /// The forces of the gap supports (hanging sleepers, N, pushing up; docs/model.md#hanging-sleepers),
    /// in the order of `model().track.gaps`.
    pub fn gap_forces(&self) -> &[f64] {
        &self.forces[self.points.len()..]
    }

    /// The static initial state.
    pub fn static_state(&self) -> &StaticState {
        &self.static_state
    }

    /// Why the running ride comfort (`CarbodyOutput::comfort_ccz_m_s2`) is not computed at the
    /// current step size, which is not below `COMFORT_TIME_STEP_MAX_S` (None: it is computed).
    pub fn comfort_warning(&self) -> Option<&str> {
        self.comfort.warning()
    }

    /// Time step size (s).
    pub fn time_step_s(&self) -> f64 {
        self.op.hht.dt
    }

    /// Current speed (m/s).
    pub fn speed_m_s(&self) -> f64 {
        self.speed_m_s
    }

    /// Sets the speed for the following steps.
    pub fn set_speed(&mut self, speed_m_s: f64) -> Result<()> {
        check_range("speed", speed_m_s, 0.0, SPEED_MAX_M_S)?;
        self.speed_m_s = speed_m_s;
        Ok(())
    }

    /// Sets the force of moving-force wheel `i` (N, downward) for the following steps: a force
    /// that varies in time, such as the harmonic force of a receptance check
    /// (docs/model.md#frequency-domain). The force is model data, not state: a saved state
    /// does not hold it, and restoring one keeps the force set last.
    pub fn set_prescribed_force(&mut self, i: usize, force_n: f64) -> Result<()> {
        let wheels = &mut self.model.vehicle.wheels;
        let n = wheels.len();
        let Some(wheel) = wheels.get_mut(i) else {
            return Err(Error::invalid("wheel", format!("wheel index {i} is outside [0, {n})")));
        };
        if wheel.dof.is_some() {
            return Err(Error::invalid(
                "wheel",
                format!("wheel index {i} is a wheel of a vehicle, not a prescribed force"),
            ));
        }
        check_range("prescribed force", force_n, 0.0, PRESCRIBED_FORCE_MAX_N)?;
        wheel.prescribed_force_n = force_n;
        Ok(())
    }

    /// Changes the time step size. The effective matrices are factored once per step size: the
    /// last few sizes are kept, and a size within 1e-12 of a kept one reuses it (a new size,
    /// with as many kept as are, takes the memory of the oldest).
    pub fn set_time_step(&mut self, dt: f64) -> Result<()> {
        check_range("time step", dt, TIME_STEP_MIN_S, TIME_STEP_MAX_S)?;
        let same = |a: f64| (a - dt).abs() <= 1e-12 * dt;
        if same(self.op.hht.dt) {
            return Ok(());
        }
        let alpha = self.op.hht.alpha;
        let op = match self.spare_operators.iter().position(|o| same(o.hht.dt)) {
            Some(k) => self.spare_operators.remove(k),
            None if self.spare_operators.len() == SPARE_OPERATORS => {
                let mut oldest = self.spare_operators.remove(0);
                oldest.renew(&self.model, dt, alpha)?;
                oldest
            }
            None => StepOperator::new(&self.model, dt, alpha)?,
        };
        let old = std::mem::replace(&mut self.op, op);
        if self.comfort.warning().is_some() {
            // the comfort goes on at its own period through any step size; one that could not
            // run at a coarse step starts at a step it can run at
            let fresh = RunningComfort::new(self.model.vehicle.carbodies.len(), dt, self.time_s);
            if fresh.warning().is_none() {
                self.comfort = fresh;
            }
        }
        self.time_base_s = self.time_s;
        self.steps_base = self.steps;
        self.refresh_track_rhs();
        if self.spare_operators.len() == SPARE_OPERATORS {
            self.spare_operators.remove(0);
        }
        self.spare_operators.push(old);
        Ok(())
    }

    /// Steps so far in which at least one wheel was out of contact (or, with the linear law,
    /// pulled on the rail).
    pub fn contact_loss_steps(&self) -> u64 {
        self.contact_loss_steps
    }

    /// Sets an extra irregularity depth under wheel `i` (m), added to the scenario's.
    pub fn set_wheel_irregularity(&mut self, i: usize, depth_m: f64) -> Result<()> {
        let n = self.extra_irregularity_m.len();
        if i >= n {
            return Err(Error::invalid("wheel", format!("wheel index {i} is outside [0, {})", n)));
        }
        check_range("wheel irregularity", depth_m, -INPUT_IRREGULARITY_MAX_M, INPUT_IRREGULARITY_MAX_M)?;
        self.extra_irregularity_m[i] = depth_m;
        Ok(())
    }

    /// Sets the extra depth met by the leading wheel (m); every following wheel meets it again
    /// at the same track position.
    pub fn set_leading_irregularity(&mut self, depth_m: f64) -> Result<()> {
        check_range("leading irregularity", depth_m, -INPUT_IRREGULARITY_MAX_M, INPUT_IRREGULARITY_MAX_M)?;
        self.leading_irregularity_m = depth_m;
        Ok(())
    }

    /// Replaces the scenario's irregularity profile (for the following steps); returns the old one.
    pub fn set_irregularity(
        &mut self,
        irregularity: crate::irregularity::Irregularity,
    ) -> crate::irregularity::Irregularity {
        std::mem::replace(&mut self.model.irregularity, irregularity)
    }

    /// Track displacements (free DOFs, rail first: `2 node + {0: deflection, 1: rotation}`).
    pub fn track_displacements(&self) -> &[f64] {
        &self.track.u
    }

    /// Vehicle coordinates.
    pub fn vehicle_displacements(&self) -> &[f64] {
        &self.vehicle.u
    }

    /// Rail deflection at ring position `x` (m); 0 on a rigid track.
    pub fn rail_deflection_at(&self, x: f64) -> f64 {
        match &self.model.track {
            Some(t) => t.rail_point(x).interpolate(&self.track.u),
            None => 0.0,
        }
    }

    /// Seconds per solve with the factored effective track matrix, timed over `repeats` solves
    /// (the unit cost the step is measured against by `darts bench`); `None` on a rigid track.
    pub fn time_track_solve(&mut self, repeats: usize) -> Option<f64> {
        let (factor, _) = self.op.track.as_ref()?;
        let mut x = self.work.rhs.clone();
        x.iter_mut().enumerate().for_each(|(i, v)| *v = (i % 7) as f64);
        let work = &mut self.work.solve;
        let start = std::time::Instant::now();
        for _ in 0..repeats.max(1) {
            factor.solve_in_place(&mut x, work);
        }
        Some(start.elapsed().as_secs_f64() / repeats.max(1) as f64)
    }

    /// Advances one time step. Allocates nothing. On failure (the contact iteration does not
    /// converge, or the state is no longer finite: [`Error::Numerical`]) the simulation is left
    /// exactly as it was before the call.
    pub fn step(&mut self) -> Result<()> {
        let h = self.op.hht;
        let x_new = self.position_m + h.dt * self.speed_m_s;
        self.place_wheels(x_new);
        self.track_free_response(&h);
        self.vehicle_free_response(&h);
        let t = self.time_s + h.dt;
        if !self.solve_contact_forces(&h) {
            self.abandon_step();
            return Err(Error::numerical(format!("the contact iteration did not converge at t = {t:.6} s")));
        }
        self.respond_to_contact_forces(&h);
        if !self.new_state_is_finite() {
            self.abandon_step();
            return Err(Error::numerical(format!("the state is no longer finite at t = {t:.6} s")));
        }
        self.take_step(&h, x_new);
        Ok(())
    }

    /// The wheels with the leading one at `x_new`: records the leading wheel's input, and
    /// finds the irregularity and the rail point under each wheel.
    fn place_wheels(&mut self, x_new: f64) {
        let nw = self.model.vehicle.wheels.len();
        self.leading_profile.record(x_new, self.leading_irregularity_m);
        for i in 0..nw {
            let r = self.irregularity_under(i, x_new);
            self.work.irregularity_new[i] = r;
        }
        let w = &mut self.work;
        for (i, wheel) in self.model.vehicle.wheels.iter().enumerate() {
            if let Some(t) = &self.model.track {
                w.points_new[i] = t.rail_point(x_new - wheel.offset_m);
            }
        }
    }

    /// The track's free response to its history and to the old contact forces: its right-hand
    /// side, the rail under each wheel (from the columns of the inverse: no solve), and the rail
    /// compliance between the wheels (zero on a rigid track).
    fn track_free_response(&mut self, h: &Hht) {
        let nw = self.model.vehicle.wheels.len();
        let w = &mut self.work;
        if let (Some(t), Some((_, compliance))) = (&self.model.track, &self.op.track) {
            if !std::mem::take(&mut w.history_ready) {
                self.track.history_without_k(h, &mut w.x_mass_damping, w.isa);
            }
            t.matrices.mul_mass_damping(&mut w.x_mass_damping, h.previous_rhs_weight(), &w.rhs, &mut w.rhs_next);
            std::mem::swap(&mut w.rhs, &mut w.rhs_next);
            // a constant load enters each step's right-hand side once: (1 + alpha) F - alpha F
            w.rhs.iter_mut().zip(&t.settlement_load).for_each(|(r, f)| *r += f);
            for (p, f) in self.points.iter().zip(&self.forces) {
                for (d, s) in p.dofs().iter().zip(&p.shape) {
                    w.rhs[*d] -= h.alpha * f * s;
                }
            }
            // a gap support pushes its mass up: -(-alpha G)
            for (g, f) in t.gaps.iter().zip(&self.forces[nw..]) {
                w.rhs[g.dof] += h.alpha * f;
            }
            // the rail under the wheels from the columns of the inverse, not a solve
            let n = self.forces.len();
            for (located, p) in w.located.iter_mut().zip(&w.points_new) {
                *located = compliance.locate(p);
            }
            for i in 0..nw {
                w.rail_free[i] = compliance.deflection_located(&w.located[i], &w.rhs);
                for j in i..nw {
                    let g = compliance.between_located(&w.located[i], &w.located[j]);
                    w.compliance[i * n + j] = g;
                    w.compliance[j * n + i] = g;
                }
            }
            if n > nw {
                gaps::fill_compliance(&t.gaps, &self.op.gap_columns, w, nw);
            }
        } else {
            w.rail_free.iter_mut().for_each(|x| *x = 0.0);
            w.compliance.iter_mut().for_each(|x| *x = 0.0);
        }
    }

    /// The vehicle's free response to gravity, its history and the old contact forces.
    fn vehicle_free_response(&mut self, h: &Hht) {
        let v = &self.model.vehicle;
        if v.ndof() == 0 {
            return;
        }
        let w = &mut self.work;
        let (vm, vc, vk) = (w.vm.as_mut_slice(), w.vc.as_mut_slice(), w.vk.as_mut_slice());
        self.vehicle.history(h, vm, vc, vk);
        w.v_rhs.copy_from(&v.gravity_load);
        let [mass, damping, stiffness] = &self.vehicle_matrices;
        mass.mul_add_into(w.vm.as_slice(), w.v_rhs.as_mut_slice());
        damping.mul_add_into(w.vc.as_slice(), w.v_rhs.as_mut_slice());
        stiffness.mul_add_into(w.vk.as_slice(), w.v_rhs.as_mut_slice());
        for (wheel, f) in v.wheels.iter().zip(&self.forces) {
            if let Some(d) = wheel.dof {
                w.v_rhs[d] += h.alpha * f;
            }
        }
        w.v_tmp.gemv(1.0, &self.op.vehicle_inverse, &w.v_rhs, 0.0);
    }

    /// The contact forces at the new time (prescribed for a moving load), in `work.force`;
    /// false when the contact iteration did not converge.
    fn solve_contact_forces(&mut self, h: &Hht) -> bool {
        let v = &self.model.vehicle;
        let nw = v.wheels.len();
        let n = self.forces.len();
        let w = &mut self.work;
        let prescribed = v.is_moving_force();
        if prescribed {
            for (i, wheel) in v.wheels.iter().enumerate() {
                w.force[i] = wheel.prescribed_force_n;
                w.stiffness[i] = 0.0;
                // the wheel's row only carries its force into the gaps' equations
                w.delta0[i] = 0.0;
            }
            if n == nw {
                return true;
            }
        } else {
            for (i, wheel) in v.wheels.iter().enumerate() {
                let di = wheel.dof.expect("dynamic wheel");
                w.delta0[i] = w.v_tmp[di] - w.rail_free[i] - w.irregularity_new[i];
                let row = &self.op.wheel_columns[di * nw..(di + 1) * nw];
                for (c, &g) in w.compliance[i * n..i * n + nw].iter_mut().zip(row) {
                    *c += g;
                }
            }
        }
        let gaps = self.model.track.as_ref().map_or(&[][..], |t| &t.gaps[..]);
        let laws = PointLaws { contact: &self.law, wheels: &v.wheels, prescribed, gaps };
        match solve_contact(&laws, 1.0 + h.alpha, n, w, &self.forces) {
            Some(iterations) => {
                self.newton_iterations += iterations as u64;
                true
            }
            None => false,
        }
    }

    /// The track's and the vehicle's new displacements, their response to the new contact
    /// forces added (in `work.u_new` and `work.z_new`).
    fn respond_to_contact_forces(&mut self, h: &Hht) {
        let c1 = 1.0 + h.alpha;
        let v = &self.model.vehicle;
        let w = &mut self.work;
        if let (Some((factor, _)), Some(t)) = (&self.op.track, &self.model.track) {
            for (p, f) in w.points_new.iter().zip(&w.force) {
                for (d, s) in p.dofs().iter().zip(&p.shape) {
                    w.rhs[*d] += c1 * f * s;
                }
            }
            for (g, f) in t.gaps.iter().zip(&w.force[w.points_new.len()..]) {
                w.rhs[g.dof] -= c1 * f;
            }
            factor.solve_into(&w.rhs, &mut w.u_new, &mut w.solve);
        }
        let nw = v.wheels.len();
        for k in 0..v.ndof() {
            let row = &self.op.wheel_columns[k * nw..(k + 1) * nw];
            let mut z = w.v_tmp[k];
            for (g, f) in row.iter().zip(&w.force) {
                z -= c1 * g * f;
            }
            w.z_new[k] = z;
        }
    }

    /// The new state is finite: a state that is not spreads through the solve to every DOF, so
    /// the rail under the wheels, the forces and the vehicle tell.
    fn new_state_is_finite(&self) -> bool {
        let w = &self.work;
        let track_finite =
            self.model.track.is_none() || w.points_new.iter().all(|p| p.interpolate(&w.u_new).is_finite());
        track_finite && w.force.iter().chain(&w.z_new).all(|x| x.is_finite())
    }

    /// Moves to the new state: displacements, velocities, accelerations, forces, position, time.
    fn take_step(&mut self, h: &Hht, x_new: f64) {
        let w = &mut self.work;
        if self.model.track.is_some() {
            self.track.advance_with_history(h, &w.u_new, &mut w.x_mass_damping, w.isa);
            w.history_ready = true;
        }
        if self.model.vehicle.ndof() > 0 {
            self.vehicle.advance(h, &w.z_new, w.isa);
        }
        self.forces.copy_from_slice(&w.force);
        if self.forces[..self.points.len()].iter().any(|&f| f <= 0.0) {
            self.contact_loss_steps += 1;
        }
        self.points.copy_from_slice(&w.points_new);
        self.position_m = x_new;
        self.steps += 1;
        self.time_s = self.time_base_s + (self.steps - self.steps_base) as f64 * h.dt;
        self.fill_output();
        self.comfort.advance_to(self.time_s, &mut self.output.carbodies);
    }

    /// Takes back what a failed [`step`](Self::step) changed before it failed (the track's
    /// right-hand side and the leading wheel's recorded input): the simulation is as before it.
    fn abandon_step(&mut self) {
        if self.model.track.is_some() {
            std::mem::swap(&mut self.work.rhs, &mut self.work.rhs_next);
        }
        self.leading_profile.undo_record();
    }

    fn fill_output(&mut self) {
        let v = &self.model.vehicle;
        let track = self.model.track.as_ref();
        self.output.time_s = self.time_s;
        self.output.position_m = self.position_m;
        for (i, wheel) in v.wheels.iter().enumerate() {
            let f = self.forces[i];
            let rail = if self.model.track.is_some() { self.points[i].interpolate(&self.track.u) } else { 0.0 };
            let o = &mut self.output.wheels[i];
            o.contact_force_n = f;
            o.rail_deflection_m = rail;
            o.displacement_m = wheel.dof.map_or(rail, |d| self.vehicle.u[d]);
            o.irregularity_m = self.work.irregularity_new[i];
            o.in_contact = f > 0.0;
            if let Some(t) = track {
                let m = &self.track;
                let gap_forces = &self.forces[v.wheels.len()..];
                let x = self.position_m - wheel.offset_m;
                let moment = t.rail_bending_moment(x, f, &m.u, &m.v, &m.a);
                o.rail_bending_moment_Nm = moment;
                o.rail_foot_stress_Pa = t.rail_foot_stress_pa(x, moment);
                let s = t.support_forces(x, &m.u, &m.v, &m.a, gap_forces);
                o.ballast_pressure_Pa = s.ballast_pressure_pa();
                o.sleeper_displacement_m = s.sleeper_displacement_m;
                o.ballast_force_n = s.values[SupportKind::Ballast.index()];
                o.pad_force_n = s.values[SupportKind::Pad.index()];
                o.fill_force_n_m = s.values[SupportKind::Fill.index()];
                o.pile_force_n = s.values[SupportKind::Pile.index()];
            }
        }
        for c in 0..v.carbodies.len() {
            // the running comfort's `Cc,z` is written by the comfort when it takes this step
            let [front, centre, rear] = self.carbody_accelerations(c);
            let o = &mut self.output.carbodies[c];
            (o.acceleration_front_m_s2, o.acceleration_centre_m_s2, o.acceleration_rear_m_s2) = (front, centre, rear);
        }
    }

    /// The vertical accelerations of car body `c` at its front, centre and rear (m/s²).
    fn carbody_accelerations(&self, c: usize) -> [f64; 3] {
        let body = &self.model.vehicle.carbodies[c];
        std::array::from_fn(|k| body.points[k].iter().map(|&(d, s)| s * self.vehicle.a[d]).sum::<f64>())
    }
}

/// The factored static stiffness of the track (None for a rigid rail).
fn static_factor(model: &Model) -> Result<Option<EnvelopeCholesky>> {
    match &model.track {
        Some(t) => Ok(Some(t.factor([0.0, 0.0, 1.0])?)),
        None => Ok(None),
    }
}

fn rail_point(model: &Model, x: f64) -> RailPoint {
    match &model.track {
        Some(t) => t.rail_point(x),
        None => RailPoint { node: 0, next: 0, shape: [0.0; 4], dofs: [0; 4] },
    }
}

/// The force laws of the contact iteration's unknowns: the wheels' contact law (or their
/// prescribed forces), then the gap supports'.
struct PointLaws<'a> {
    contact: &'a ContactLaw,
    wheels: &'a [crate::vehicle::Wheel],
    prescribed: bool,
    gaps: &'a [crate::track::GapSpring],
}

impl PointLaws<'_> {
    #[inline]
    fn force_and_stiffness(&self, i: usize, delta: f64) -> (f64, f64) {
        match self.wheels.get(i) {
            Some(wheel) if self.prescribed => (wheel.prescribed_force_n, 0.0),
            Some(_) => self.contact.force_and_stiffness(i, delta),
            None => self.gaps[i - self.wheels.len()].force_and_stiffness(delta),
        }
    }
}

/// Newton's method on the compressions `delta = delta0 - c1 W f(delta)`, with `W` (in
/// `work.compliance`) the summed rail and vehicle compliance between the wheels and the gap
/// supports. Leaves the forces in `work.force`; returns the iterations, or `None` when it did not
/// converge.
fn solve_contact(law: &PointLaws<'_>, c1: f64, n: usize, w: &mut Work, old_forces: &[f64]) -> Option<usize> {
    // start from the old forces
    for i in 0..n {
        let wf: f64 = (0..n).map(|j| w.compliance[i * n + j] * old_forces[j]).sum();
        w.delta[i] = w.delta0[i] - c1 * wf;
    }
    let scale = w.delta0.iter().fold(1e-7_f64, |m, d| m.max(d.abs()));
    let residual = |delta: &[f64], force: &mut [f64], stiffness: &mut [f64], r: &mut [f64], comp: &[f64]| -> f64 {
        for i in 0..n {
            (force[i], stiffness[i]) = law.force_and_stiffness(i, delta[i]);
        }
        let mut norm: f64 = 0.0;
        for i in 0..n {
            let wf: f64 = (0..n).map(|j| comp[i * n + j] * force[j]).sum();
            r[i] = delta[i] - w.delta0[i] + c1 * wf;
            // a NaN residual must not pass for a small one (f64::max would drop it)
            if r[i].is_nan() || r[i].abs() > norm {
                norm = r[i].abs();
            }
        }
        norm
    };
    let mut norm = residual(&w.delta, &mut w.force, &mut w.stiffness, &mut w.residual, &w.compliance);
    for iteration in 0..NEWTON_MAX_ITERATIONS {
        if norm <= 1e-13 * scale {
            return Some(iteration);
        }
        for i in 0..n {
            w.newton_step[i] = -w.residual[i];
        }
        // the Jacobian I + c1 W S in its symmetric form; the general solve if that is refused
        if !dense::solve_identity_plus_scaled_with(w.isa, &w.compliance, n, c1, &w.stiffness, &mut w.newton_step) {
            for i in 0..n {
                for j in 0..n {
                    w.jacobian[i * n + j] =
                        c1 * w.compliance[i * n + j] * w.stiffness[j] + if i == j { 1.0 } else { 0.0 };
                }
            }
            if !dense::solve_in_place_with(w.isa, &mut w.jacobian, n, &mut w.newton_step) {
                return None;
            }
        }
        let mut lambda = 1.0;
        loop {
            for i in 0..n {
                w.trial[i] = w.delta[i] + lambda * w.newton_step[i];
            }
            let trial_norm = residual(&w.trial, &mut w.force, &mut w.stiffness, &mut w.residual, &w.compliance);
            if trial_norm < norm || lambda < 1e-6 {
                norm = trial_norm;
                w.delta.copy_from_slice(&w.trial);
                break;
            }
            lambda *= 0.5;
        }
    }
    (norm <= 1e-10 * scale).then_some(NEWTON_MAX_ITERATIONS)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A step that fails leaves the simulation exactly as before it: the same saved state, and
    /// the same next steps once the failure's cause is gone.
    #[test]
    fn a_step_whose_contact_iteration_fails_changes_nothing() {
        let mut sim = Simulation::new(&Scenario::default()).unwrap();
        sim.set_leading_irregularity(1e-3).unwrap();
        (0..20).for_each(|_| sim.step().unwrap());
        let before = sim.save_state();
        let output = sim.output().clone();
        let mut reference = Simulation::new(&Scenario::default()).unwrap();
        reference.restore_state(&before).unwrap();
        // no law a scenario can give fails to converge; this one stands in: it gives no number
        let nw = sim.forces.len();
        let good = std::mem::replace(
            &mut sim.law,
            ContactLaw::Linear { f0: vec![f64::NAN; nw], delta0: vec![0.0; nw], k: vec![1e9; nw] },
        );
        let e = sim.step().unwrap_err();
        assert!(
            matches!(e, Error::Numerical(_)) && e.to_string().contains("did not converge at t = 0.031500 s"),
            "{e}"
        );
        assert_eq!(sim.save_state(), before, "the state is as before the step");
        assert_eq!(sim.output(), &output);
        sim.law = good;
        for _ in 0..20 {
            sim.step().unwrap();
            reference.step().unwrap();
        }
        assert_eq!(sim.save_state(), reference.save_state(), "and it goes on as if nothing happened");
    }

    /// The update that writes the next step's history as it goes is the update, then the history
    /// of the new state, bit for bit on every instruction set.
    #[test]
    fn advancing_with_the_history_is_advancing_then_the_history() {
        let (n, reach) = (37, 3);
        let state = |k: usize| (0..n).map(|j| ((j * 7919 + k) % 101) as f64 / 13.0 - 3.0).collect::<Vec<f64>>();
        let motion = Motion { u: state(1), v: state(2), a: state(3) };
        let u1 = state(4);
        let h = Hht::new(0.0015, -0.1);
        for isa in [Isa::Portable, Isa::detect()] {
            let (mut apart, mut fused) = (motion.clone(), motion.clone());
            let (mut x_apart, mut x_fused) = (RingVectors::new(n, reach), RingVectors::new(n, reach));
            apart.advance(&h, &u1, isa);
            apart.history_without_k(&h, &mut x_apart, isa);
            fused.advance_with_history(&h, &u1, &mut x_fused, isa);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            for (p, q) in [(&apart.u, &fused.u), (&apart.v, &fused.v), (&apart.a, &fused.a)] {
                assert_eq!(bits(p), bits(q), "{isa:?}");
            }
            let (xa, xf) = (x_apart.interiors(), x_fused.interiors());
            assert_eq!((bits(xa.0), bits(xa.1)), (bits(xf.0), bits(xf.1)), "{isa:?}");
        }
    }

    /// An operator renewed for another step size (its track factor refactored) is the operator
    /// made afresh for it, bit for bit.
    #[test]
    fn a_renewed_step_operator_equals_a_new_one() {
        for track in [crate::track::TrackKind::Ballasted, crate::track::TrackKind::ErsPiles3m] {
            let mut s = Scenario::default();
            s.track.kind = track;
            let model = Model::build(&s).unwrap();
            let mut op = StepOperator::new(&model, 0.0015, -0.1).unwrap();
            op.renew(&model, 0.0007, -0.1).unwrap();
            let fresh = StepOperator::new(&model, 0.0007, -0.1).unwrap();
            assert_eq!((op.hht, &op.vehicle_inverse), (fresh.hht, &fresh.vehicle_inverse));
            let ((f, c), (g, d)) = (op.track.as_ref().unwrap(), fresh.track.as_ref().unwrap());
            assert_eq!(c, d, "{track:?}: the rail compliance");
            let b: Vec<f64> = (0..f.n()).map(|i| (i % 11) as f64 - 5.0).collect();
            let (mut x, mut y, mut work) = (b.clone(), b, vec![0.0; f.solve_work_len()]);
            f.solve_in_place(&mut x, &mut work);
            g.solve_in_place(&mut y, &mut work);
            assert_eq!(x, y, "{track:?}: the track solve");
        }
    }

    /// Forces that need no iteration (a moving load) on a track whose state is no longer finite:
    /// the step is refused and the state kept.
    #[test]
    fn a_step_to_a_state_that_is_not_finite_changes_nothing() {
        let mut s = Scenario::default();
        s.train.kind = crate::vehicle::TrainKind::MovingForce;
        let mut sim = Simulation::new(&s).unwrap();
        (0..5).for_each(|_| sim.step().unwrap());
        let far = sim.track.u.len() / 2;
        sim.track.u[far] = f64::NAN; // as a corrupted state would be
        sim.work.history_ready = false; // the state is set apart from a step
        let before = sim.save_state();
        let e = sim.step().unwrap_err();
        assert!(e.to_string().contains("the state is no longer finite at t = 0.009000 s"), "{e}");
        assert_eq!(sim.save_state(), before);
    }
}
