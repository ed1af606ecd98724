//! Saving and restoring a simulation's state to and from bytes (FMU states, the C API).

use super::Simulation;
use crate::bytes::{ByteReader, ByteWriter, Fingerprint};
use crate::contact::ContactLaw;
use crate::error::{Error, Result};
use crate::limits::{POSITION_MAX_M, TIME_STEP_MAX_S, TIME_STEP_MIN_S};
use crate::model::Model;

/// The format: magic and version (`DARTSst` and a digit), then the model's fingerprint.
/// Version 3 added the running ride comfort (its filters and window) at the end.
const MAGIC: u64 = u64::from_le_bytes(*b"DARTSst3");

/// What a saved state must be restored into: the track's matrices and ring numbering, the
/// vehicle's matrices and wheels, the contact law and the HHT parameter (everything but the
/// irregularity profile and the time step, which may change during a run).
pub(super) fn fingerprint(model: &Model, law: &ContactLaw, alpha: f64) -> u64 {
    let mut f = Fingerprint::default();
    f.add_f64(model.ring_length_m);
    f.add_f64(alpha);
    if let Some(t) = &model.track {
        t.matrices.fingerprint(&mut f);
        f.add_usizes(t.rail_dofs.as_flattened().iter());
        f.add_usizes([t.ndof, t.period_elements].iter());
    }
    let v = &model.vehicle;
    for m in [&v.mass, &v.damping, &v.stiffness] {
        f.add_f64s(m.as_slice().iter());
    }
    f.add_f64s(v.gravity_load.as_slice().iter());
    for w in &v.wheels {
        f.add_f64s([w.offset_m, w.prescribed_force_n].iter());
        f.add_u64(w.dof.map_or(u64::MAX, |d| d as u64));
    }
    match law {
        ContactLaw::Hertz { c_h } => f.add_f64(*c_h),
        ContactLaw::Linear { f0, delta0, k } => {
            for v in [f0, delta0, k] {
                f.add_f64s(v.iter());
            }
        }
    }
    f.value()
}

impl Simulation {
    /// The complete dynamic state as bytes: time, position, speed, every displacement, velocity
    /// and acceleration, contact forces, inputs, the time step and the running ride comfort. Restoring it with
    /// [`Simulation::restore_state`] into a simulation of the same scenario continues exactly.
    pub fn save_state(&self) -> Vec<u8> {
        let mut w = ByteWriter::default();
        w.put_u64(MAGIC);
        w.put_u64(self.fingerprint);
        self.write_shape(&mut w);
        w.put_f64(self.op.hht.dt);
        w.put_f64(self.time_s);
        w.put_u64(self.steps);
        w.put_f64(self.time_base_s);
        w.put_u64(self.steps_base);
        w.put_f64(self.position_m);
        w.put_f64(self.speed_m_s);
        for m in [&self.track, &self.vehicle] {
            w.put_f64s(&m.u);
            w.put_f64s(&m.v);
            w.put_f64s(&m.a);
        }
        w.put_f64s(&self.work.rhs);
        w.put_f64s(&self.forces);
        w.put_f64s(&self.static_state.forces);
        w.put_f64s(&self.extra_irregularity_m);
        w.put_f64(self.leading_irregularity_m);
        w.put_u64(self.newton_iterations);
        w.put_u64(self.contact_loss_steps);
        match self.leading_profile.last() {
            Some((x, r)) => {
                w.put_u64(1);
                w.put_f64(x);
                w.put_f64(r);
            }
            None => w.put_u64(0),
        }
        let samples: Vec<(i64, f64)> = self.leading_profile.samples().collect();
        w.put_u64(samples.len() as u64);
        for (g, d) in samples {
            w.put_i64(g);
            w.put_f64(d);
        }
        self.comfort.write_state(&mut w);
        w.into_bytes()
    }

    fn write_shape(&self, w: &mut ByteWriter) {
        w.put_u64(self.track.u.len() as u64);
        w.put_u64(self.vehicle.u.len() as u64);
        w.put_u64(self.forces.len() as u64);
    }

    /// Restores a state saved by [`Simulation::save_state`]; fails (leaving this simulation
    /// unchanged) for bytes of another model or corrupt bytes.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut target = self.state_target();
        target.read_state(bytes)?;
        self.apply(target)
    }

    fn state_target(&self) -> StateTarget {
        StateTarget {
            fingerprint: self.fingerprint,
            track: self.track.clone(),
            vehicle: self.vehicle.clone(),
            rhs: self.work.rhs.clone(),
            forces: self.forces.clone(),
            static_forces: self.static_state.forces.clone(),
            extra: self.extra_irregularity_m.clone(),
            carbodies: self.model.vehicle.carbodies.len(),
            ..StateTarget::default()
        }
    }
}

/// The restored values, checked before they replace the simulation's.
#[derive(Default)]
struct StateTarget {
    fingerprint: u64,
    dt: f64,
    time_s: f64,
    steps: u64,
    time_base_s: f64,
    steps_base: u64,
    position_m: f64,
    speed_m_s: f64,
    track: super::Motion,
    vehicle: super::Motion,
    rhs: Vec<f64>,
    forces: Vec<f64>,
    static_forces: Vec<f64>,
    extra: Vec<f64>,
    leading: f64,
    newton_iterations: u64,
    contact_loss_steps: u64,
    last: Option<(f64, f64)>,
    samples: Vec<(i64, f64)>,
    carbodies: usize,
    comfort: Option<super::RunningComfort>,
}

impl StateTarget {
    fn read_state(&mut self, bytes: &[u8]) -> Result<()> {
        self.read(bytes).map_err(|m| Error::invalid("state", m))
    }

    fn read(&mut self, bytes: &[u8]) -> std::result::Result<(), String> {
        let mut r = ByteReader::new(bytes);
        let magic = r.get_u64()?.to_le_bytes();
        if magic[..7] != MAGIC.to_le_bytes()[..7] {
            return Err("these bytes are not a DARTS simulation state".into());
        }
        if magic != MAGIC.to_le_bytes() {
            let (theirs, ours) = (magic[7] as char, MAGIC.to_le_bytes()[7] as char);
            return Err(format!("the state has format version {theirs}, this version of DARTS reads {ours}"));
        }
        let fingerprint = r.get_u64()?;
        if fingerprint != self.fingerprint {
            return Err(format!(
                "the state is of another model (fingerprint {fingerprint:016x}, this simulation's is {:016x}): \
                 another track, train, contact law or HHT parameter",
                self.fingerprint
            ));
        }
        let shape = [r.get_u64()?, r.get_u64()?, r.get_u64()?];
        let mine = [self.track.u.len() as u64, self.vehicle.u.len() as u64, self.forces.len() as u64];
        if shape != mine {
            return Err(format!(
                "the state is of another model ({shape:?} track/vehicle/wheel unknowns, this one has {mine:?})"
            ));
        }
        self.dt = r.get_f64()?;
        self.time_s = r.get_f64()?;
        self.steps = r.get_u64()?;
        self.time_base_s = r.get_f64()?;
        self.steps_base = r.get_u64()?;
        self.position_m = r.get_f64()?;
        self.speed_m_s = r.get_f64()?;
        for m in [&mut self.track, &mut self.vehicle] {
            r.get_f64s_into(&mut m.u, "displacements")?;
            r.get_f64s_into(&mut m.v, "velocities")?;
            r.get_f64s_into(&mut m.a, "accelerations")?;
        }
        r.get_f64s_into(&mut self.rhs, "track right-hand side")?;
        r.get_f64s_into(&mut self.forces, "contact forces")?;
        r.get_f64s_into(&mut self.static_forces, "static contact forces")?;
        r.get_f64s_into(&mut self.extra, "wheel irregularities")?;
        self.leading = r.get_f64()?;
        self.newton_iterations = r.get_u64()?;
        self.contact_loss_steps = r.get_u64()?;
        self.last = match r.get_u64()? {
            0 => None,
            1 => Some((r.get_f64()?, r.get_f64()?)),
            _ => return Err("corrupt state (leading profile)".into()),
        };
        let n = r.get_u64()? as usize;
        if n > bytes.len() / 16 {
            return Err("corrupt state (leading profile length)".into());
        }
        self.samples = (0..n).map(|_| Ok((r.get_i64()?, r.get_f64()?))).collect::<std::result::Result<_, String>>()?;
        self.comfort = Some(super::RunningComfort::read_state(&mut r, self.carbodies)?);
        r.finish().map_err(|_| "the state has trailing bytes".to_string())?;
        let scalars = [self.dt, self.time_s, self.time_base_s, self.position_m, self.speed_m_s, self.leading];
        let motions = [&self.track, &self.vehicle].into_iter().flat_map(|m| [&m.u, &m.v, &m.a]);
        let vectors = motions.chain([&self.rhs, &self.forces, &self.static_forces, &self.extra]);
        let samples = self.samples.iter().map(|(_, d)| d);
        let finite = scalars.iter().chain(vectors.flatten()).chain(samples).all(|v| v.is_finite());
        if !finite || !(TIME_STEP_MIN_S..=TIME_STEP_MAX_S).contains(&self.dt) {
            return Err("corrupt state (non-finite values)".into());
        }
        let positions = std::iter::once(self.position_m).chain(self.last.map(|(x, _)| x));
        if positions.into_iter().any(|x| x.abs() > POSITION_MAX_M) {
            return Err(format!("corrupt state (a position beyond {POSITION_MAX_M} m)"));
        }
        if self.steps < self.steps_base {
            return Err(format!(
                "corrupt state (step {} before the step size changed at {})",
                self.steps, self.steps_base
            ));
        }
        Ok(())
    }
}

impl Simulation {
    fn apply(&mut self, t: StateTarget) -> Result<()> {
        self.set_time_step(t.dt)?;
        self.time_s = t.time_s;
        self.steps = t.steps;
        self.time_base_s = t.time_base_s;
        self.steps_base = t.steps_base;
        self.position_m = t.position_m;
        self.speed_m_s = t.speed_m_s;
        self.track = t.track;
        self.vehicle = t.vehicle;
        self.work.rhs = t.rhs;
        // the next step's history is that of the restored motion
        self.work.history_ready = false;
        self.forces = t.forces;
        self.static_state.forces = t.static_forces;
        self.extra_irregularity_m = t.extra;
        self.leading_irregularity_m = t.leading;
        self.newton_iterations = t.newton_iterations;
        self.contact_loss_steps = t.contact_loss_steps;
        self.leading_profile.restore(&t.samples, t.last);
        if let Some(comfort) = t.comfort {
            self.comfort = comfort;
        }
        let x = self.position_m;
        for (i, wheel) in self.model.vehicle.wheels.iter().enumerate() {
            self.points[i] = super::rail_point(&self.model, x - wheel.offset_m);
        }
        for i in 0..self.points.len() {
            self.work.irregularity_new[i] = self.irregularity_under(i, x);
        }
        self.work.points_new.copy_from_slice(&self.points);
        self.fill_output();
        // the comfort's last step is the restored one, its accelerations those of the restored motion
        self.comfort.resume_at(self.time_s, &mut self.output.carbodies);
        Ok(())
    }
}
