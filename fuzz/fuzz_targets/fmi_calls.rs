//! The FMI 2.0 Co-Simulation functions driven by a random sequence of calls and arguments: the
//! input is decoded into at most [`MAX_CALLS`] calls (see [`Call`] for the encoding) on up to two
//! instances of the fuzz FMU, made fresh for every input and freed at its end. Arguments include
//! NaN, infinities and extremes, value references of no variable, wrong counts, strings that
//! are not UTF-8, and NULL wherever the standard's signature has a pointer; never a dangling
//! pointer (freed states and instances are forgotten, as a host must). Every call must return a
//! status of the standard (Fatal only after a panic, which aborts the run first) and never hang.
//!
//! Communication steps are at most [`MAX_STEP`] long (a longer finite step is shortened): the
//! work of a step is proportional to its length over the internal step (>= 1 us), so a step of
//! hours takes hours, which is not a bug.
//!
//! Seeds: `DARTS_FUZZ_WRITE_SEEDS=fuzz/corpus/fmi_calls cargo fuzz run fmi_calls -- -runs=0`.
#![no_main]

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

use darts_fuzz::fmu::*;
use darts_fuzz::input::{Reader, Writer};
use libfuzzer_sys::fuzz_target;

const MAX_CALLS: usize = 64;
/// Longest communication step passed (s).
const MAX_STEP: f64 = 2e-3;
/// FMU states and serialized states kept per input.
const MAX_KEPT: usize = 4;

/// The calls, by their opcode (the input byte modulo the count).
#[derive(Clone, Copy, Debug)]
#[repr(u8)]
#[allow(dead_code)] // made from bytes by `from_byte`
enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializeFmuState,
    DeserializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    Instantiate,
    FreeInstance,
    TypesPlatformAndVersion,
    /// fmi2GetFMUstate, fmi2SetFMUstate of it and the same through serialization: an FMU must
    /// take back a state it has just saved.
    SaveRestoreCheck,
}
const CALLS: u8 = Call::SaveRestoreCheck as u8 + 1;

impl Call {
    fn from_byte(b: u8) -> Call {
        // SAFETY: `Call` is a fieldless `repr(u8)` enum with the values 0 .. CALLS.
        unsafe { std::mem::transmute::<u8, Call>(b % CALLS) }
    }
}

/// Log categories for fmi2SetDebugLogging (`None`: a NULL element).
const CATEGORIES: [Option<&CStr>; 11] = [
    Some(c"logAll"),
    Some(c"logStatusError"),
    Some(c"logStatusWarning"),
    Some(c"logStatusDiscard"),
    Some(c"logStatusFatal"),
    Some(c"logStatusPending"),
    Some(c"logSolver"),
    Some(c"logEvents"),
    Some(c""),
    Some(c"\xff\xfe"),
    None,
];

/// Strings for fmi2SetString (the `scenario` parameter): files in the resources and not,
/// empty, a folder, not UTF-8; `None`: a NULL element. Index `STRING_ABSOLUTE` is the absolute
/// path of `stiff.toml`, `STRING_RAW` takes its bytes from the input.
const STRINGS: [Option<&CStr>; 12] = [
    Some(c"scenario.toml"),
    Some(c"stiff.toml"),
    Some(c"conventional.toml"),
    Some(c"bad.toml"),
    Some(c"missing.toml"),
    Some(c""),
    Some(c"."),
    Some(c"profile.csv"),
    Some(c"\xff\xfe.toml"),
    None,
    Some(c"rigid.toml"),
    Some(c"piles.toml"),
];
const STRING_ABSOLUTE: u8 = STRINGS.len() as u8;
const STRING_RAW: u8 = STRING_ABSOLUTE + 1;

/// One live instance: its FMU states (live until freed here or with the instance).
struct Live {
    c: fmi2Component,
    states: Vec<fmi2FMUstate>,
}

struct Harness<'a> {
    r: Reader<'a>,
    instances: [Option<Live>; 2],
    /// Serialized states (any instance's: the FMUs are the same).
    blobs: Vec<Vec<u8>>,
    /// Keeps the strings of the current call alive.
    keep: Vec<CString>,
}

impl Harness<'_> {
    /// An instance argument: mostly the first, sometimes the second, sometimes NULL.
    fn component(&mut self) -> (usize, fmi2Component) {
        let k = match self.r.u8() % 8 {
            0..=5 => 0,
            6 => 1,
            _ => return (2, null_mut()),
        };
        (k, self.instances[k].as_ref().map_or(null_mut(), |l| l.c))
    }

    /// A live FMU state of any instance, or NULL.
    fn state(&mut self) -> fmi2FMUstate {
        let b = self.r.u8();
        let all: Vec<fmi2FMUstate> = self.instances.iter().flatten().flat_map(|l| l.states.iter().copied()).collect();
        if b % 8 == 7 || all.is_empty() {
            null_mut()
        } else {
            all[b as usize % all.len()]
        }
    }

    fn value_reference(&mut self) -> u32 {
        let b = self.r.u8();
        match b {
            0..=199 => VALUE_REFERENCES[b as usize % VALUE_REFERENCES.len()],
            200..=249 => BAD_VALUE_REFERENCES[b as usize % BAD_VALUE_REFERENCES.len()],
            _ => self.r.u32(),
        }
    }

    /// A count and value references (`None`: a NULL array, possibly with a count > 0).
    fn value_references(&mut self) -> (usize, Option<Vec<u32>>) {
        let b = self.r.u8();
        let n = (b % 6) as usize;
        if b >= 240 {
            return (n, None);
        }
        (n, Some((0..n).map(|_| self.value_reference()).collect()))
    }

    /// Whether an out-array is passed as NULL (1 in 16).
    fn null(&mut self) -> bool {
        self.r.u8() % 16 == 15
    }

    fn boolean(&mut self) -> fmi2Boolean {
        match self.r.u8() % 8 {
            0..=2 => fmi2False,
            3..=5 => fmi2True,
            6 => 2,
            _ => -1,
        }
    }

    fn string(&mut self) -> fmi2String {
        let b = self.r.u8() % (STRING_RAW + 1);
        let s = match b {
            STRING_ABSOLUTE => {
                CString::new(resources_dir().join("stiff.toml").into_os_string().into_encoded_bytes()).unwrap()
            }
            // any bytes but NUL (a C string) and `/` (no path leaves the resources: the fuzzer
            // must not open /dev/zero or a FIFO)
            STRING_RAW => {
                let n = self.r.u8() as usize % 32;
                let bytes = self.r.bytes(n).iter().map(|&c| if c == 0 || c == b'/' { b'_' } else { c }).collect();
                CString::new::<Vec<u8>>(bytes).unwrap()
            }
            k => match STRINGS[k as usize] {
                Some(s) => s.to_owned(),
                None => return null(),
            },
        };
        self.keep.push(s);
        self.keep.last().unwrap().as_ptr()
    }

    /// A communication step size: the special Reals, finite positive ones at most `MAX_STEP`.
    fn step_size(&mut self) -> f64 {
        let h = self.r.real();
        if h.is_finite() && h > MAX_STEP {
            MAX_STEP * (h / MAX_STEP).fract().max(1e-3)
        } else {
            h
        }
    }

    fn forget_instance(&mut self, k: usize) {
        if let Some(live) = self.instances[k].take() {
            // SAFETY: a live instance, forgotten here.
            unsafe { fmi2FreeInstance(live.c) };
        }
    }

    /// Remembers a new FMU state of instance `k` (the oldest is freed if too many are kept).
    fn keep_state(&mut self, k: usize, state: fmi2FMUstate) {
        let live = self.instances[k].as_mut().expect("live instance");
        if !live.states.contains(&state) {
            live.states.push(state);
        }
        if live.states.len() > MAX_KEPT {
            let old = live.states.remove(0);
            free_state(live.c, old);
        }
    }

    fn keep_blob(&mut self, blob: Vec<u8>) {
        self.blobs.push(blob);
        if self.blobs.len() > MAX_KEPT {
            self.blobs.remove(0);
        }
    }

    fn run(&mut self, call: Call) {
        if darts_fuzz::tracing() {
            eprintln!("{call:?}");
        }
        self.keep.clear();
        // SAFETY (all calls): instances are live or NULL; states are live or NULL; every array
        // has the count it is passed with (or is NULL); strings are NUL-terminated or NULL.
        unsafe {
            match call {
                Call::SetDebugLogging => {
                    let (_, c) = self.component();
                    let on = self.boolean();
                    let b = self.r.u8();
                    let n = (b % 5) as usize;
                    let status = if b >= 240 {
                        fmi2SetDebugLogging(c, on, n, null())
                    } else {
                        let names: Vec<fmi2String> =
                            (0..n).map(|_| self.r.pick(&CATEGORIES).map_or(null(), |s| s.as_ptr())).collect();
                        fmi2SetDebugLogging(c, on, n, if n == 0 { null() } else { names.as_ptr() })
                    };
                    check_status("fmi2SetDebugLogging", status);
                }
                Call::SetupExperiment => {
                    let (_, c) = self.component();
                    let (tol_defined, tol) = (self.boolean(), self.r.real());
                    let start = self.r.real();
                    let (stop_defined, stop) = (self.boolean(), self.r.real());
                    let status = fmi2SetupExperiment(c, tol_defined, tol, start, stop_defined, stop);
                    check_status("fmi2SetupExperiment", status);
                }
                Call::EnterInitializationMode => {
                    let (_, c) = self.component();
                    check_status("fmi2EnterInitializationMode", fmi2EnterInitializationMode(c));
                }
                Call::ExitInitializationMode => {
                    let (_, c) = self.component();
                    check_status("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c));
                }
                Call::Terminate => {
                    let (_, c) = self.component();
                    check_status("fmi2Terminate", fmi2Terminate(c));
                }
                Call::Reset => {
                    let (_, c) = self.component();
                    check_status("fmi2Reset", fmi2Reset(c));
                }
                Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => {
                    let (_, c) = self.component();
                    let (n, vrs) = self.value_references();
                    let vr = vrs.as_ref().map_or(null(), |v| v.as_ptr());
                    let null_out = self.null();
                    match call {
                        Call::GetReal => {
                            let mut out = vec![0.0f64; n];
                            let p = if null_out { null_mut() } else { out.as_mut_ptr() };
                            check_status("fmi2GetReal", fmi2GetReal(c, vr, n, p));
                        }
                        Call::GetInteger => {
                            let mut out = vec![0i32; n];
                            let p = if null_out { null_mut() } else { out.as_mut_ptr() };
                            check_status("fmi2GetInteger", fmi2GetInteger(c, vr, n, p));
                        }
                        Call::GetBoolean => {
                            let mut out = vec![0 as fmi2Boolean; n];
                            let p = if null_out { null_mut() } else { out.as_mut_ptr() };
                            check_status("fmi2GetBoolean", fmi2GetBoolean(c, vr, n, p));
                        }
                        _ => {
                            let mut out: Vec<fmi2String> = vec![null(); n];
                            let p = if null_out { null_mut() } else { out.as_mut_ptr() };
                            let status = fmi2GetString(c, vr, n, p);
                            check_status("fmi2GetString", status);
                            if status == fmi2OK && !null_out {
                                for s in out {
                                    assert!(!s.is_null(), "fmi2GetString returned fmi2OK and a NULL string");
                                    // the strings are valid until the next call: read them now
                                    let _ = CStr::from_ptr(s).to_bytes().len();
                                }
                            }
                        }
                    }
                }
                Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::SetString => {
                    let (_, c) = self.component();
                    let (n, vrs) = self.value_references();
                    let vr = vrs.as_ref().map_or(null(), |v| v.as_ptr());
                    let null_values = self.null();
                    match call {
                        Call::SetReal => {
                            let values: Vec<f64> = (0..n).map(|_| self.r.real()).collect();
                            let p = if null_values { null() } else { values.as_ptr() };
                            check_status("fmi2SetReal", fmi2SetReal(c, vr, n, p));
                        }
                        Call::SetInteger => {
                            let values: Vec<i32> = (0..n).map(|_| self.r.integer()).collect();
                            let p = if null_values { null() } else { values.as_ptr() };
                            check_status("fmi2SetInteger", fmi2SetInteger(c, vr, n, p));
                        }
                        Call::SetBoolean => {
                            let values: Vec<fmi2Boolean> = (0..n).map(|_| self.r.integer()).collect();
                            let p = if null_values { null() } else { values.as_ptr() };
                            check_status("fmi2SetBoolean", fmi2SetBoolean(c, vr, n, p));
                        }
                        _ => {
                            let values: Vec<fmi2String> = (0..n).map(|_| self.string()).collect();
                            let p = if null_values { null() } else { values.as_ptr() };
                            check_status("fmi2SetString", fmi2SetString(c, vr, n, p));
                        }
                    }
                }
                Call::GetFmuState => {
                    let (k, c) = self.component();
                    match self.r.u8() % 4 {
                        0 | 1 => {
                            let mut state: fmi2FMUstate = null_mut();
                            let status = fmi2GetFMUstate(c, &mut state);
                            check_status("fmi2GetFMUstate", status);
                            if status == fmi2OK {
                                assert!(!state.is_null(), "fmi2GetFMUstate returned fmi2OK and NULL");
                                self.keep_state(k, state);
                            }
                        }
                        2 => {
                            // overwrite a state (of this instance or another: refused then)
                            let mut state = self.state();
                            let before = state;
                            let status = fmi2GetFMUstate(c, &mut state);
                            check_status("fmi2GetFMUstate", status);
                            if status == fmi2OK && !before.is_null() {
                                assert_eq!(state, before, "overwriting a state moved it");
                            } else if status == fmi2OK {
                                self.keep_state(k, state);
                            }
                        }
                        _ => check_status("fmi2GetFMUstate", fmi2GetFMUstate(c, null_mut())),
                    }
                }
                Call::SetFmuState => {
                    let (_, c) = self.component();
                    let state = self.state();
                    check_status("fmi2SetFMUstate", fmi2SetFMUstate(c, state));
                }
                Call::FreeFmuState => {
                    let (_, c) = self.component();
                    match self.r.u8() % 4 {
                        0 | 1 => {
                            let mut state = self.state();
                            let before = state;
                            let status = fmi2FreeFMUstate(c, &mut state);
                            check_status("fmi2FreeFMUstate", status);
                            if state.is_null() && !before.is_null() {
                                // freed: forget it
                                for live in self.instances.iter_mut().flatten() {
                                    live.states.retain(|&s| s != before);
                                }
                            } else {
                                assert_eq!(state, before, "a failed fmi2FreeFMUstate changed the pointer");
                            }
                        }
                        2 => {
                            let mut state: fmi2FMUstate = null_mut();
                            check_status("fmi2FreeFMUstate", fmi2FreeFMUstate(c, &mut state));
                        }
                        _ => check_status("fmi2FreeFMUstate", fmi2FreeFMUstate(c, null_mut())),
                    }
                }
                Call::SerializeFmuState => {
                    let (_, c) = self.component();
                    let state = self.state();
                    let mode = self.r.u8() % 6;
                    let mut size = 0usize;
                    let size_ptr = if mode == 5 { null_mut() } else { &mut size as *mut usize };
                    let status = fmi2SerializedFMUstateSize(c, state, size_ptr);
                    check_status("fmi2SerializedFMUstateSize", status);
                    if status != fmi2OK {
                        return;
                    }
                    let size = match mode {
                        1 => size + 1,
                        2 => size.saturating_sub(1),
                        3 => 0,
                        _ => size,
                    };
                    let mut buffer = vec![0u8; size];
                    let p = if mode == 4 { null_mut() } else { buffer.as_mut_ptr().cast::<fmi2Byte>() };
                    let status = fmi2SerializeFMUstate(c, state, p, size);
                    check_status("fmi2SerializeFMUstate", status);
                    if status == fmi2OK && !p.is_null() {
                        self.keep_blob(buffer);
                    }
                }
                Call::DeserializeFmuState => {
                    let (k, c) = self.component();
                    let mode = self.r.u8() % 5;
                    let bytes: Option<Vec<u8>> = match mode {
                        0 | 1 if !self.blobs.is_empty() => {
                            let mut blob = self.blobs[self.r.u8() as usize % self.blobs.len()].clone();
                            let (at, flip, cut) = (self.r.u16() as usize, self.r.u8(), self.r.u8());
                            if !blob.is_empty() {
                                let i = at % blob.len();
                                blob[i] ^= flip;
                            }
                            if mode == 1 {
                                blob.truncate(blob.len().saturating_sub(cut as usize));
                            }
                            Some(blob)
                        }
                        2 => {
                            let n = self.r.u8() as usize;
                            Some(self.r.bytes(n).to_vec())
                        }
                        _ => None,
                    };
                    let null_out = self.null();
                    let mut state: fmi2FMUstate = null_mut();
                    let out = if null_out { null_mut() } else { &mut state as *mut fmi2FMUstate };
                    let status = match &bytes {
                        Some(b) => fmi2DeSerializeFMUstate(c, b.as_ptr().cast(), b.len(), out),
                        None => fmi2DeSerializeFMUstate(c, null(), (self.r.u8() % 3) as usize, out),
                    };
                    check_status("fmi2DeSerializeFMUstate", status);
                    if status == fmi2OK && !null_out {
                        assert!(!state.is_null(), "fmi2DeSerializeFMUstate returned fmi2OK and NULL");
                        self.keep_state(k, state);
                    }
                }
                Call::GetDirectionalDerivative => {
                    let (_, c) = self.component();
                    let (nu, nk) = ((self.r.u8() % 3) as usize, (self.r.u8() % 3) as usize);
                    let status = fmi2GetDirectionalDerivative(c, null(), nu, null(), nk, null(), null_mut());
                    check_status("fmi2GetDirectionalDerivative", status);
                }
                Call::SetRealInputDerivatives => {
                    let (_, c) = self.component();
                    let (n, vrs) = self.value_references();
                    let vr = vrs.as_ref().map_or(null(), |v| v.as_ptr());
                    let orders: Vec<i32> = (0..n).map(|_| self.r.integer()).collect();
                    let values: Vec<f64> = (0..n).map(|_| self.r.real()).collect();
                    let (null_orders, null_values) = (self.null(), self.null());
                    let status = fmi2SetRealInputDerivatives(
                        c,
                        vr,
                        n,
                        if null_orders { null() } else { orders.as_ptr() },
                        if null_values { null() } else { values.as_ptr() },
                    );
                    check_status("fmi2SetRealInputDerivatives", status);
                }
                Call::GetRealOutputDerivatives => {
                    let (_, c) = self.component();
                    let (vr, order, mut value) = (0u32, 1i32, 0.0f64);
                    let status = if self.null() {
                        fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut())
                    } else {
                        fmi2GetRealOutputDerivatives(c, &vr, 1, &order, &mut value)
                    };
                    check_status("fmi2GetRealOutputDerivatives", status);
                }
                Call::DoStep => {
                    let (_, c) = self.component();
                    let now = time(c).unwrap_or(0.0);
                    let t = match self.r.u8() % 8 {
                        0..=4 => now,
                        5 => now + now.abs().max(1.0) * 1e-10 * (self.r.u8() as f64 - 128.0),
                        _ => self.r.real(),
                    };
                    let h = self.step_size();
                    let no_set_prior = self.boolean();
                    check_status("fmi2DoStep", fmi2DoStep(c, t, h, no_set_prior));
                }
                Call::CancelStep => {
                    let (_, c) = self.component();
                    check_status("fmi2CancelStep", fmi2CancelStep(c));
                }
                Call::GetStatus
                | Call::GetRealStatus
                | Call::GetIntegerStatus
                | Call::GetBooleanStatus
                | Call::GetStringStatus => {
                    let (_, c) = self.component();
                    let kind = self.r.integer();
                    let null_out = self.null();
                    let status = match call {
                        Call::GetStatus => {
                            let mut v = 0;
                            fmi2GetStatus(c, kind, if null_out { null_mut() } else { &mut v })
                        }
                        Call::GetRealStatus => {
                            let mut v = 0.0;
                            fmi2GetRealStatus(c, kind, if null_out { null_mut() } else { &mut v })
                        }
                        Call::GetIntegerStatus => {
                            let mut v = 0;
                            fmi2GetIntegerStatus(c, kind, if null_out { null_mut() } else { &mut v })
                        }
                        Call::GetBooleanStatus => {
                            let mut v = 0;
                            fmi2GetBooleanStatus(c, kind, if null_out { null_mut() } else { &mut v })
                        }
                        _ => {
                            let mut v: fmi2String = null();
                            fmi2GetStringStatus(c, kind, if null_out { null_mut() } else { &mut v })
                        }
                    };
                    check_status("fmi2Get*Status", status);
                }
                Call::Instantiate => self.instantiate(),
                Call::FreeInstance => {
                    let (k, c) = self.component();
                    if c.is_null() {
                        fmi2FreeInstance(null_mut());
                    } else {
                        self.forget_instance(k);
                    }
                }
                Call::TypesPlatformAndVersion => {
                    assert_eq!(CStr::from_ptr(fmi2GetTypesPlatform()), c"default");
                    assert_eq!(CStr::from_ptr(fmi2GetVersion()), c"2.0");
                }
                Call::SaveRestoreCheck => {
                    let (k, c) = self.component();
                    if c.is_null() {
                        return;
                    }
                    let Some(state) = get_state(c) else {
                        // known bug (fuzz/README.md): a track kind that is no item of `track`
                        assert!(darts_fuzz::tolerated("track-kind-state"), "fmi2GetFMUstate failed");
                        return;
                    };
                    let status = fmi2SetFMUstate(c, state);
                    check_status("fmi2SetFMUstate", status);
                    assert_eq!(status, fmi2OK, "the FMU refused the state it had just saved");
                    let blob = serialize(c, state).expect("serializing a state of this instance");
                    let again = deserialize(c, &blob).expect("deserializing a state this FMU serialized");
                    let status = fmi2SetFMUstate(c, again);
                    check_status("fmi2SetFMUstate", status);
                    assert_eq!(status, fmi2OK, "the FMU refused the state it had just serialized");
                    free_state(c, again);
                    self.keep_state(k, state);
                    self.keep_blob(blob);
                }
            }
        }
    }

    /// fmi2Instantiate with arguments from the input into slot 0 or 1 (what was there is freed).
    unsafe fn instantiate(&mut self) {
        let k = (self.r.u8() & 1) as usize;
        let name = match self.r.u8() % 8 {
            7 => null(),
            6 => c"\xff".as_ptr(),
            _ => c"second".as_ptr(),
        };
        let fmu_type = match self.r.u8() % 8 {
            0..=5 => fmi2CoSimulation,
            6 => fmi2ModelExchange,
            _ => self.r.integer(),
        };
        let own = guid().to_owned();
        let mut other = own.clone().into_bytes();
        other[1] ^= 1;
        let other = CString::new(other).unwrap();
        let guid = match self.r.u8() % 8 {
            0..=3 => own.as_ptr(),
            4 => other.as_ptr(),
            5 => c"".as_ptr(),
            6 => c"\xff".as_ptr(),
            _ => null(),
        };
        // never the default scenario's GUID: that instance would build the Thalys on 1000
        // elements at initialization, too slow to fuzz
        let dir = resources_dir().into_os_string().into_string().expect("UTF-8 resources path");
        let uri = resource_uri().to_str().unwrap();
        let location: Option<String> = match self.r.u8() % 12 {
            0..=4 => Some(uri.to_string()),
            5 => Some(dir.clone()),
            6 => Some(format!("file:{dir}")),
            7 => Some(format!("file://localhost{dir}")),
            8 => Some(uri.replacen("resources", "resource%73", 1)),
            9 => Some(format!("{uri}%zz")),
            10 => Some(format!("{uri}%ff")),
            _ => None,
        };
        let location = location.map(|l| CString::new(l).unwrap());
        let location_ptr = location.as_ref().map_or(null(), |l| l.as_ptr());
        let callbacks_mode = self.r.u8() % 8;
        let functions = callbacks(callbacks_mode != 6);
        let functions_ptr = if callbacks_mode == 7 { null() } else { &functions as *const fmi2CallbackFunctions };
        let (visible, logging_on) = (self.boolean(), self.boolean());
        self.forget_instance(k);
        let c = fmi2Instantiate(name, fmu_type, guid, location_ptr, functions_ptr, visible, logging_on);
        if darts_fuzz::tracing() {
            eprintln!("  fmi2Instantiate -> {c:?}");
        }
        if !c.is_null() {
            self.instances[k] = Some(Live { c, states: Vec::new() });
        }
    }
}

fuzz_target!(
    init: {
        darts_fuzz::write_seeds_if_asked(seeds);
    },
    |data: &[u8]| {
        let mut h = Harness { r: Reader::new(data), instances: [None, None], blobs: Vec::new(), keep: Vec::new() };
        let logging_on = h.r.u8() & 1 == 1;
        let c = instantiate(c"fmi_calls", logging_on);
        h.instances[0] = Some(Live { c, states: Vec::new() });
        let mut calls = 0;
        while !h.r.is_empty() && calls < MAX_CALLS {
            let call = Call::from_byte(h.r.u8());
            h.run(call);
            calls += 1;
        }
        for k in 0..2 {
            h.forget_instance(k);
        }
    }
);

/// Sequences of calls in the encoding `Harness` reads, for the seed corpus.
fn seeds() -> Vec<(String, Vec<u8>)> {
    // instance argument: 0 = the first instance, 6 = the second, 7 = NULL
    const I0: u8 = 0;
    fn call(w: &mut Writer, c: Call) -> &mut Writer {
        w.u8(c as u8)
    }
    fn vrs<'w>(w: &'w mut Writer, list: &[u32]) -> &'w mut Writer {
        w.u8(list.len() as u8);
        for vr in list {
            match VALUE_REFERENCES.iter().position(|v| v == vr) {
                Some(k) => w.u8(k as u8),
                None => w.u8(255).u32(*vr),
            };
        }
        w
    }
    let setup = |w: &mut Writer, start: f64, stop: Option<f64>| {
        call(w, Call::SetupExperiment).u8(I0).u8(0).real(0.0).real(start);
        match stop {
            Some(s) => w.u8(3).real(s),
            None => w.u8(0).real(0.0),
        };
    };
    let init = |w: &mut Writer| {
        call(w, Call::EnterInitializationMode).u8(I0);
        call(w, Call::ExitInitializationMode).u8(I0);
    };
    // DoStep at the FMU's time
    let step = |w: &mut Writer, h: f64| {
        call(w, Call::DoStep).u8(I0).u8(0).real(h).u8(0);
    };
    let get_all = |w: &mut Writer| {
        let lists: [(Call, &[u32]); 5] = [
            (Call::GetReal, &[2, 4, 5, 6, 8]),
            (Call::GetReal, &[1001, 1002, 1003, 100_000, 100_002]),
            (Call::GetInteger, &[0, 1, 9]),
            (Call::GetBoolean, &[1004]),
            (Call::GetString, &[3]),
        ];
        for (c, list) in lists {
            call(w, c).u8(I0);
            vrs(w, list).u8(0);
        }
    };
    let set_real = |w: &mut Writer, vr: u32, v: f64| {
        call(w, Call::SetReal).u8(I0);
        vrs(w, &[vr]).u8(0).real(v);
    };
    let mut out = Vec::new();
    let mut add = |name: &str, w: Writer| out.push((format!("{name}.calls"), w.into_bytes()));

    let mut w = Writer::default();
    w.u8(1); // logging on
    setup(&mut w, 0.0, Some(0.01));
    init(&mut w);
    step(&mut w, 1.5e-3);
    get_all(&mut w);
    step(&mut w, 1.5e-3);
    call(&mut w, Call::Terminate).u8(I0);
    call(&mut w, Call::Reset).u8(I0);
    add("run", w);

    let mut w = Writer::default();
    w.u8(0);
    call(&mut w, Call::SetDebugLogging).u8(I0).u8(3).u8(2).u8(0).u8(6);
    call(&mut w, Call::EnterInitializationMode).u8(I0);
    call(&mut w, Call::SetInteger).u8(I0);
    vrs(&mut w, &[0, 1]).u8(0).integer(1).integer(2); // ballasted, linear
    set_real(&mut w, 2, 1e-3);
    set_real(&mut w, 5, 6.0);
    call(&mut w, Call::ExitInitializationMode).u8(I0);
    set_real(&mut w, 7, 0.001);
    set_real(&mut w, 4, 0.002);
    step(&mut w, 2e-3);
    get_all(&mut w);
    add("parameters", w);

    let mut w = Writer::default();
    w.u8(0);
    init(&mut w);
    step(&mut w, 1e-3);
    call(&mut w, Call::GetFmuState).u8(I0).u8(0);
    call(&mut w, Call::SerializeFmuState).u8(I0).u8(0).u8(0);
    step(&mut w, 1e-3);
    call(&mut w, Call::SetFmuState).u8(I0).u8(0);
    call(&mut w, Call::DeserializeFmuState).u8(I0).u8(0).u8(0).u16(0).u8(0).u8(0).u8(0);
    call(&mut w, Call::SetFmuState).u8(I0).u8(1);
    call(&mut w, Call::SaveRestoreCheck).u8(I0);
    call(&mut w, Call::FreeFmuState).u8(I0).u8(0).u8(0);
    step(&mut w, 1e-3);
    add("states", w);

    let mut w = Writer::default();
    w.u8(0);
    call(&mut w, Call::EnterInitializationMode).u8(I0);
    call(&mut w, Call::SetString).u8(I0);
    vrs(&mut w, &[3]).u8(0).u8(1); // stiff.toml
    call(&mut w, Call::ExitInitializationMode).u8(I0);
    call(&mut w, Call::SetRealInputDerivatives).u8(I0);
    vrs(&mut w, &[6, 7, 1000]).integer(1).integer(1).integer(1).real(-10.0).real(0.1).real(-0.1).u8(0).u8(0);
    step(&mut w, 2e-3);
    for c in [Call::GetStatus, Call::GetRealStatus, Call::GetIntegerStatus, Call::GetBooleanStatus, Call::GetStringStatus]
    {
        call(&mut w, c).u8(I0).integer(2).u8(0);
        call(&mut w, c).u8(I0).integer(3).u8(0);
    }
    call(&mut w, Call::GetDirectionalDerivative).u8(I0).u8(1).u8(1);
    call(&mut w, Call::GetRealOutputDerivatives).u8(I0).u8(0);
    call(&mut w, Call::CancelStep).u8(I0);
    add("scenario_file", w);

    let mut w = Writer::default();
    w.u8(0);
    call(&mut w, Call::Instantiate).u8(1).u8(0).u8(0).u8(0).u8(0).u8(0).u8(3).u8(3);
    call(&mut w, Call::EnterInitializationMode).u8(6);
    call(&mut w, Call::ExitInitializationMode).u8(6);
    call(&mut w, Call::DoStep).u8(6).u8(0).real(1e-3).u8(0);
    call(&mut w, Call::GetFmuState).u8(6).u8(0);
    call(&mut w, Call::SetFmuState).u8(I0).u8(0); // another instance's state: refused
    call(&mut w, Call::FreeInstance).u8(6);
    call(&mut w, Call::TypesPlatformAndVersion);
    add("two_instances", w);

    let mut w = Writer::default();
    w.u8(0);
    setup(&mut w, f64::NAN, Some(f64::INFINITY));
    setup(&mut w, 1e300, None);
    init(&mut w);
    call(&mut w, Call::DoStep).u8(I0).u8(7).real(f64::NAN).real(f64::NAN).u8(0);
    step(&mut w, -1.0);
    step(&mut w, 5e-324);
    set_real(&mut w, 6, f64::INFINITY);
    set_real(&mut w, 5, 0.01);
    step(&mut w, 1e-3);
    add("edges", w);
    out
}
