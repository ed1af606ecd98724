//! The bounds of the run-time inputs, named once: the scenario's checks, the simulation's
//! setters, the FMU's variables (their `min`/`max`) and the C API all use these.

/// Train speed (m/s): from standing to 720 km/h.
pub const SPEED_MAX_M_S: f64 = 200.0;

/// The time step (s).
pub const TIME_STEP_MIN_S: f64 = 1e-6;
pub const TIME_STEP_MAX_S: f64 = 0.1;

/// An irregularity input (extra depth under a wheel, or at the leading wheel), either sign (m).
pub const INPUT_IRREGULARITY_MAX_M: f64 = 0.1;

/// The travelled position of the leading wheel (m) a saved state may hold: more than a train
/// covers in a century, far from where a grid index of the recorded inputs would overflow.
pub const POSITION_MAX_M: f64 = 1e12;

/// The size of a file the model reads (a scenario, a sampled irregularity profile), in bytes.
pub const INPUT_FILE_MAX_BYTES: u64 = 64 << 20;

/// Internal time steps one `fmi2DoStep` takes at most (about a minute of work): a longer
/// communication step is refused before any work (fmi2Discard), so that no host can make the
/// call hang.
pub const MAX_INTERNAL_STEPS_PER_CALL: usize = 1_000_000;
