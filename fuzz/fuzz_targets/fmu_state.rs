//! The FMU state deserializer: `fmi2DeSerializeFMUstate` of the input, then `fmi2SetFMUstate`
//! of the state it gives, on one initialized instance of the fuzz FMU (made once per process;
//! every input starts by restoring the same saved state). A state that is accepted is then
//! used: one `fmi2DoStep`, every output got, and saved again, which must restore (a state the
//! FMU wrote itself is never refused) and save to the same bytes.
//!
//! The input is tried as it is, and once more with its length fields made consistent with its
//! size ([`repair`]), so that mutations which insert or remove bytes still reach the model's
//! payload and the simulation state behind it.
//!
//! Seeds: `DARTS_FUZZ_WRITE_SEEDS=fuzz/corpus/fmu_state cargo fuzz run fmu_state -- -runs=0`
//! writes real serialized states (see [`seeds`]).
#![no_main]

use std::sync::{Mutex, OnceLock};

use darts_fuzz::fmu::*;
use libfuzzer_sys::fuzz_target;

/// The instance and the state every input starts from, with the outputs of a step from it.
struct Fixture {
    c: fmi2Component,
    base: fmi2FMUstate,
    reference: Vec<u64>,
}

// SAFETY: the fuzz loop is single-threaded; the pointers are only used from it.
unsafe impl Send for Fixture {}
unsafe impl Sync for Fixture {}

/// One step of the communication grid, 2 internal steps of 1.5 ms.
const STEP: f64 = 3e-3;

fn ok(function: &str, status: fmi2Status) {
    check_status(function, status);
    assert_eq!(status, fmi2OK, "{function} failed on the fixture");
}

/// Instantiates the FMU and initializes it (start 0, no stop time), with a leading irregularity
/// input so that the simulation state records a profile.
fn initialized(name: &std::ffi::CStr) -> fmi2Component {
    let c = instantiate(name, false);
    // SAFETY: `c` is live; value arrays of one element.
    unsafe {
        ok("fmi2SetupExperiment", fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
        ok("fmi2EnterInitializationMode", fmi2EnterInitializationMode(c));
        ok("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c));
    }
    c
}

fn set_real(c: fmi2Component, vr: u32, value: f64) {
    // SAFETY: `c` is live; arrays of one element.
    ok("fmi2SetReal", unsafe { fmi2SetReal(c, &vr, 1, &value) });
}

fn step(c: fmi2Component, t: f64, h: f64) {
    // SAFETY: `c` is live.
    ok("fmi2DoStep", unsafe { fmi2DoStep(c, t, h, fmi2False) });
}

impl Fixture {
    fn new() -> Fixture {
        let c = initialized(c"fmu_state");
        set_real(c, 7, 0.0005); // irregularity.leading
        step(c, 0.0, STEP);
        step(c, STEP, STEP);
        let base = get_state(c).expect("the fixture's state");
        let reference = step_outputs(c);
        // SAFETY: live instance and state.
        ok("fmi2SetFMUstate (fixture)", unsafe { fmi2SetFMUstate(c, base) });
        Fixture { c, base, reference }
    }

    /// Restores the saved state; whatever happened before, the instance must take it.
    fn restore(&mut self, after: &str) {
        // SAFETY: `self.c` and `self.base` are live.
        let status = unsafe { fmi2SetFMUstate(self.c, self.base) };
        check_status("fmi2SetFMUstate (fixture)", status);
        // the same state must give the same step, to the bit
        let same = status == fmi2OK && {
            let outputs = step_outputs(self.c);
            // SAFETY: as above.
            let again = unsafe { fmi2SetFMUstate(self.c, self.base) };
            check_status("fmi2SetFMUstate (fixture)", again);
            again == fmi2OK && outputs == self.reference
        };
        if same {
            return;
        }
        if darts_fuzz::tolerated("stale-simulation") {
            // known bug (see fuzz/README.md): start again from a new instance
            // SAFETY: a live instance, replaced here.
            unsafe { fmi2FreeInstance(self.c) };
            *self = Fixture::new();
            return;
        }
        if status == fmi2OK {
            panic!("after {after}, a step from the fixture's state gives other outputs than before");
        }
        panic!("after {after}, the instance no longer takes back a state it saved (status {status})");
    }
}

fn fixture() -> std::sync::MutexGuard<'static, Fixture> {
    static FIXTURE: OnceLock<Mutex<Fixture>> = OnceLock::new();
    FIXTURE.get_or_init(|| Mutex::new(Fixture::new())).lock().unwrap_or_else(|p| p.into_inner())
}

/// The Real outputs (as bits) after one step from the current state at its time.
fn step_outputs(c: fmi2Component) -> Vec<u64> {
    let t = time(c).expect("the fixture's time");
    step(c, t, STEP);
    let vrs = [8u32, 1001, 1002, 1003, 100_000, 100_001, 100_002];
    let mut values = [0.0f64; 7];
    // SAFETY: arrays of 7 elements.
    ok("fmi2GetReal", unsafe { fmi2GetReal(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) });
    values.iter().map(|v| v.to_bits()).collect()
}

/// Every output of the FMU, got one by one.
fn get_all(c: fmi2Component) {
    for vr in VALUE_REFERENCES {
        let (mut r, mut i, mut b) = (0.0f64, 0i32, 0 as fmi2Boolean);
        let mut s: fmi2String = std::ptr::null();
        // SAFETY: `c` is live; one-element arrays.
        unsafe {
            check_status("fmi2GetReal", fmi2GetReal(c, &vr, 1, &mut r));
            check_status("fmi2GetInteger", fmi2GetInteger(c, &vr, 1, &mut i));
            check_status("fmi2GetBoolean", fmi2GetBoolean(c, &vr, 1, &mut b));
            if fmi2GetString(c, &vr, 1, &mut s) == fmi2OK {
                assert!(!s.is_null(), "fmi2GetString gave NULL");
                let _ = std::ffi::CStr::from_ptr(s).to_bytes().len();
            }
        }
    }
}

/// Deserializes `bytes`, sets the state and, if accepted, uses it; then the instance must
/// still take back the fixture's state.
fn run(f: &mut Fixture, bytes: &[u8]) {
    f.restore("the previous input");
    let accepted = set_and_use(f, bytes);
    f.restore(if accepted { "an accepted state" } else { "a refused state" });
}

fn set_and_use(f: &Fixture, bytes: &[u8]) -> bool {
    let Some(state) = deserialize(f.c, bytes) else { return false };
    // SAFETY: `state` is live.
    let status = unsafe { fmi2SetFMUstate(f.c, state) };
    check_status("fmi2SetFMUstate", status);
    free_state(f.c, state);
    if status != fmi2OK {
        return false;
    }
    get_all(f.c);
    // a state the FMU wrote must restore, and save to the same bytes again
    let saved = get_state(f.c).expect("fmi2GetFMUstate after fmi2SetFMUstate");
    let first = serialize(f.c, saved).expect("serializing a state the FMU made");
    free_state(f.c, saved);
    let again = deserialize(f.c, &first).expect("deserializing a state the FMU serialized");
    // SAFETY: `again` is live.
    let status = unsafe { fmi2SetFMUstate(f.c, again) };
    check_status("fmi2SetFMUstate", status);
    assert_eq!(status, fmi2OK, "the FMU refused a state it had saved itself");
    free_state(f.c, again);
    let resaved = get_state(f.c).expect("fmi2GetFMUstate");
    let second = serialize(f.c, resaved).expect("serializing");
    free_state(f.c, resaved);
    assert!(first == second, "saving, restoring and saving again gave other bytes");
    // and a step from it (state and time decide whether it is allowed)
    if (darts_fuzz::tolerated("step-count-overflow") && step_counts_overflow(bytes))
        || (darts_fuzz::tolerated("leading-profile-overflow") && profile_overflow(bytes))
    {
        return true; // known bugs (fuzz/README.md)
    }
    if let Some(t) = time(f.c) {
        // SAFETY: `f.c` is live.
        check_status("fmi2DoStep", unsafe { fmi2DoStep(f.c, t, STEP, fmi2False) });
        get_all(f.c);
    }
    true
}

fuzz_target!(
    init: {
        darts_fuzz::write_seeds_if_asked(seeds);
    },
    |data: &[u8]| {
        let mut f = fixture();
        run(&mut f, data);
        if let Some(fixed) = repair(data) {
            if fixed != data {
                run(&mut f, &fixed);
            }
        }
    }
);

/// Little-endian reads at a cursor for [`repair`]; `None` past the end.
struct Cursor<'a> {
    b: &'a [u8],
    pos: usize,
}

impl Cursor<'_> {
    fn skip(&mut self, n: usize) -> Option<()> {
        self.pos = self.pos.checked_add(n).filter(|&p| p <= self.b.len())?;
        Some(())
    }
    fn u8(&mut self) -> Option<u8> {
        let v = *self.b.get(self.pos)?;
        self.pos += 1;
        Some(v)
    }
    fn u32(&mut self) -> Option<u32> {
        let v = u32::from_le_bytes(self.b.get(self.pos..self.pos + 4)?.try_into().ok()?);
        self.pos += 4;
        Some(v)
    }
    fn u64(&mut self) -> Option<u64> {
        let v = u64::from_le_bytes(self.b.get(self.pos..self.pos + 8)?.try_into().ok()?);
        self.pos += 8;
        Some(v)
    }
    fn f64s(&mut self) -> Option<()> {
        let n = usize::try_from(self.u64()?).ok()?;
        self.skip(n.checked_mul(8)?)
    }
}

/// Offset of the simulation state in a serialized FMU state (`None`: there is none).
fn simulation_state(data: &[u8]) -> Option<usize> {
    let mut c = Cursor { b: data, pos: 0 };
    c.skip(12)?;
    let guid = c.u32()? as usize;
    c.skip(guid)?;
    c.skip(1 + 8 + 8 + 3 * 9 + 8)?;
    c.skip(4 + 1 + 8)?;
    let file = c.u32()? as usize;
    c.skip(file)?;
    for _ in 0..3 {
        c.f64s()?;
    }
    c.skip(8)?;
    (c.u8()? == 1).then_some(c.pos + 8)
}

/// Whether the simulation state's step counters make a step overflow (fewer steps than at the
/// last change of the time step, or a counter at its largest value: bug step-count-overflow).
fn step_counts_overflow(data: &[u8]) -> bool {
    let Some(sim) = simulation_state(data) else { return false };
    let mut c = Cursor { b: data, pos: sim + 8 + 24 + 16 };
    let (Some(steps), Some(_), Some(steps_base)) = (c.u64(), c.u64(), c.u64()) else { return false };
    steps < steps_base || steps == u64::MAX || {
        c.skip(16);
        (0..10).all(|_| c.f64s().is_some()) && {
            c.skip(8);
            let (newton, loss) = (c.u64().unwrap_or(0), c.u64().unwrap_or(0));
            newton > u64::MAX / 2 || loss == u64::MAX
        }
    }
}

/// Whether the position or the last point of the leading-wheel profile is so far out that
/// its grid index (1 cm) overflows an i64 (bug leading-profile-overflow).
fn profile_overflow(data: &[u8]) -> bool {
    let far = |x: f64| x.abs() >= 9e16;
    let Some(sim) = simulation_state(data) else { return false };
    let mut c = Cursor { b: data, pos: sim + 8 + 24 + 40 };
    let position = f64::from_bits(c.u64().unwrap_or(0));
    if far(position) {
        return true;
    }
    c.skip(8);
    (0..10).all(|_| c.f64s().is_some()) && {
        c.skip(24);
        c.u64() == Some(1) && far(f64::from_bits(c.u64().unwrap_or(0)))
    }
}

fn put_u64(b: &mut [u8], at: usize, v: u64) {
    b[at..at + 8].copy_from_slice(&v.to_le_bytes());
}

/// The input with its length fields set to what its size allows: the FMU payload's length
/// (layer format, `src/fmi/state.rs`), the simulation state's length (model payload,
/// `src/fmu/mod.rs`) and the number of leading-profile samples (simulation state,
/// `src/solver/simulation/persist.rs`), cutting what does not fit. `None` if the input is too
/// short to have them.
fn repair(data: &[u8]) -> Option<Vec<u8>> {
    let mut b = data.to_vec();
    let mut c = Cursor { b: data, pos: 0 };
    c.skip(12)?; // magic, format version
    let guid = c.u32()? as usize;
    c.skip(guid)?;
    c.skip(1 + 8 + 8 + 3 * 9)?; // state, time, start, (stop, tolerance, fixed step)
    let payload_len_at = c.pos;
    c.skip(8)?;
    put_u64(&mut b, payload_len_at, (data.len() - c.pos) as u64);
    // the model payload
    c.skip(4 + 1 + 8)?; // track, contact, time step
    let file = c.u32()? as usize;
    c.skip(file)?;
    for _ in 0..3 {
        c.f64s()?;
    }
    c.skip(8)?; // start time
    if c.u8()? != 1 {
        b.truncate(c.pos);
        let payload_len = b.len() - payload_len_at - 8;
        put_u64(&mut b, payload_len_at, payload_len as u64);
        return Some(b);
    }
    let sim_len_at = c.pos;
    c.skip(8)?;
    let sim_start = c.pos;
    put_u64(&mut b, sim_len_at, (data.len() - sim_start) as u64);
    // the simulation state
    c.skip(8 + 24 + 7 * 8)?; // magic, shape, dt, time, steps, time base, steps base, position, speed
    for _ in 0..10 {
        c.f64s()?; // track and vehicle u, v, a; rhs, forces, static forces, wheel inputs
    }
    c.skip(8 * 3)?; // leading input, Newton iterations, contact loss steps
    let tag = c.u64()?;
    if tag == 1 {
        c.skip(16)?;
    }
    let samples_at = c.pos;
    c.skip(8)?;
    let samples = (data.len() - c.pos) / 16;
    put_u64(&mut b, samples_at, samples as u64);
    b.truncate(c.pos + 16 * samples);
    let sim_len = b.len() - sim_start;
    put_u64(&mut b, sim_len_at, sim_len as u64);
    let payload_len = b.len() - payload_len_at - 8;
    put_u64(&mut b, payload_len_at, payload_len as u64);
    Some(b)
}

/// Real serialized states of the fuzz FMU, each after another history.
fn seeds() -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut save = |name: &str, c: fmi2Component| {
        let state = get_state(c).expect("a state");
        out.push((format!("{name}.state"), serialize(c, state).expect("serialized")));
        free_state(c, state);
    };
    // SAFETY: the instances are live until freed at the end of each block.
    unsafe {
        let c = instantiate(c"seed", false);
        save("instantiated", c);
        ok("fmi2SetupExperiment", fmi2SetupExperiment(c, fmi2True, 1e-4, 0.5, fmi2True, 2.0));
        ok("fmi2EnterInitializationMode", fmi2EnterInitializationMode(c));
        let (track, contact) = (0u32, 1u32);
        ok("fmi2SetInteger", fmi2SetInteger(c, &track, 1, &1)); // ballasted
        ok("fmi2SetInteger", fmi2SetInteger(c, &contact, 1, &2)); // linear
        set_real(c, 2, 1e-3); // solver.time_step
        set_real(c, 4, 0.002); // irregularity.amplitude
        set_real(c, 5, 6.0); // irregularity.wavelength
        set_real(c, 1000, 0.0001); // wheel[1].irregularity
        save("initialization_mode", c);
        ok("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c));
        save("ballasted_linear_start", c);
        step(c, 0.5, 2e-3);
        save("ballasted_linear_step", c);
        fmi2FreeInstance(c);

        let c = initialized(c"seed");
        save("initialized", c);
        set_real(c, 7, 0.0005);
        step(c, 0.0, STEP);
        step(c, STEP, STEP);
        save("leading_input", c);
        let (vr, order, value) = ([6u32, 7, 1000], [1i32, 1, 1], [-100.0f64, 0.01, -0.02]);
        ok("fmi2SetRealInputDerivatives", fmi2SetRealInputDerivatives(c, vr.as_ptr(), 3, order.as_ptr(), value.as_ptr()));
        save("input_derivatives", c);
        step(c, 2.0 * STEP, 0.01);
        save("after_derivatives", c);
        let (dt, value) = (2u32, 0.05f64); // a fixed parameter after initialization: refused
        check_status("fmi2SetReal", fmi2SetReal(c, &dt, 1, &value));
        ok("fmi2Terminate", fmi2Terminate(c));
        save("terminated", c);
        fmi2FreeInstance(c);

        // initialization fails (a scenario file of another train): state error, no simulation
        let c = instantiate(c"seed", false);
        ok("fmi2EnterInitializationMode", fmi2EnterInitializationMode(c));
        let (vr, file) = (3u32, c"conventional.toml");
        ok("fmi2SetString", fmi2SetString(c, &vr, 1, &file.as_ptr()));
        check_status("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c));
        save("error", c);
        fmi2FreeInstance(c);

        // a scenario file of the same train
        let c = instantiate(c"seed", false);
        ok("fmi2EnterInitializationMode", fmi2EnterInitializationMode(c));
        let file = c"stiff.toml";
        ok("fmi2SetString", fmi2SetString(c, &vr, 1, &file.as_ptr()));
        ok("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c));
        step(c, 0.0, STEP);
        save("scenario_file", c);
        fmi2FreeInstance(c);
    }
    // the repaired form of a truncated state, as the fuzzer sees it
    let (_, last) = out.last().cloned().expect("seeds");
    if let Some(fixed) = repair(&last[..last.len() - 20]) {
        out.push(("scenario_file_truncated.state".into(), fixed));
    }
    out
}
