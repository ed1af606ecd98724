//! The DARTS FMU as the fuzz targets instantiate it: the exported `fmi2*` functions of
//! `darts::fmu`, a resources folder with a small scenario (`fuzz/resources/scenario.toml`: one
//! wheel under a sprung mass on a 12 m ring of 40 elements), and a logger that checks every
//! message it gets.

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::OnceLock;

pub use darts::fmi::types::*;
pub use darts::fmu::*;

/// The committed resources folder (`fuzz/resources`).
pub fn resources_dir() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/resources"))
}

/// `file:///...` of a folder, %-escaping every byte but unreserved ones and `/`.
pub fn file_uri(path: &std::path::Path) -> String {
    let mut uri = String::from("file://");
    for &b in path.as_os_str().as_encoded_bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

/// `fmuResourceLocation` of the resources folder.
pub fn resource_uri() -> &'static CStr {
    static URI: OnceLock<CString> = OnceLock::new();
    URI.get_or_init(|| CString::new(file_uri(&resources_dir())).expect("no NUL in the path"))
}

/// The GUID of the FMU built for the resources' scenario.
pub fn guid() -> &'static CStr {
    static GUID: OnceLock<CString> = OnceLock::new();
    GUID.get_or_init(|| {
        let scenario = darts::Scenario::from_file(resources_dir().join(SCENARIO_FILE)).expect("fuzz scenario");
        let guid = description_for(&scenario).expect("fuzz scenario's description").guid();
        CString::new(guid).expect("GUID")
    })
}

/// Value references of the fuzz FMU (1 wheel, 1 car body): the fixed variables, the wheel's
/// five and the car body's three.
pub const VALUE_REFERENCES: [u32; 18] =
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 1000, 1001, 1002, 1003, 1004, 100_000, 100_001, 100_002];
/// Value references no variable of this FMU has.
pub const BAD_VALUE_REFERENCES: [u32; 8] = [10, 999, 1005, 1010, 1014, 100_003, 100_010, u32::MAX];

/// Messages the logger received (all instances).
pub static MESSAGES: AtomicUsize = AtomicUsize::new(0);

/// The logger: a non-variadic `extern "C"` function with the message as a sixth pointer
/// argument, called through the variadic `fmi2CallbackLogger` type (on x86-64 and AArch64
/// Linux a variadic pointer argument is passed like a fixed one; the FMU's own tests do the
/// same). Checks that every string is NUL-terminated, the format is `"%s"` and the status is
/// one of the standard's.
unsafe extern "C" fn logger(
    _env: *mut c_void,
    name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    let text = |p: *const c_char, what: &str| {
        assert!(!p.is_null(), "the logger got a NULL {what}");
        // SAFETY: the FMU passes NUL-terminated strings (checked by ASan if not).
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    };
    let (name, category, format, message) =
        (text(name, "instance name"), text(category, "category"), text(format, "format"), text(message, "message"));
    assert_eq!(format, "%s", "the message must be the argument of a %s format");
    assert!((fmi2OK..=fmi2Pending).contains(&status), "logger status {status}");
    MESSAGES.fetch_add(1, Ordering::Relaxed);
    if crate::tracing() {
        eprintln!("    log [{name}] {status} {category}: {message}");
    }
}

type FixedLogger = unsafe extern "C" fn(*mut c_void, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char);

/// Callbacks with the checking logger (`logger: false`: no logger, which instantiation refuses).
pub fn callbacks(with_logger: bool) -> fmi2CallbackFunctions {
    // SAFETY: see `logger`.
    let logger = unsafe { std::mem::transmute::<FixedLogger, fmi2CallbackLogger>(logger) };
    fmi2CallbackFunctions {
        logger: with_logger.then_some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

/// A fresh instance of the fuzz FMU (panics if it cannot be made).
pub fn instantiate(name: &CStr, logging_on: bool) -> fmi2Component {
    let functions = callbacks(true);
    // SAFETY: valid arguments; `functions` is only read during the call.
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid().as_ptr(),
            resource_uri().as_ptr(),
            &functions,
            fmi2False,
            logging_on as fmi2Boolean,
        )
    };
    assert!(!c.is_null(), "the fuzz FMU cannot be instantiated");
    c
}

/// Asserts that `status` is one a call may return without a bug: OK, Warning, Discard or Error
/// (Fatal only follows a caught panic, which aborts the fuzz run before; Pending never: steps
/// are synchronous).
pub fn check_status(function: &str, status: fmi2Status) {
    if crate::tracing() {
        eprintln!("  {function} -> {status}");
    }
    assert!((fmi2OK..=fmi2Error).contains(&status), "{function} returned status {status}");
}

/// The FMU's current time (fmi2LastSuccessfulTime), if it can say.
pub fn time(c: fmi2Component) -> Option<f64> {
    let mut t = f64::NAN;
    // SAFETY: `c` is NULL or live; `t` is writable.
    let status = unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t) };
    (status == fmi2OK).then_some(t)
}

/// Copies an FMU state out (`fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate`).
pub fn serialize(c: fmi2Component, state: fmi2FMUstate) -> Option<Vec<u8>> {
    let mut size = 0usize;
    // SAFETY: `c` and `state` are live; the buffer has `size` bytes.
    unsafe {
        if fmi2SerializedFMUstateSize(c, state, &mut size) != fmi2OK {
            return None;
        }
        let mut bytes = vec![0u8; size];
        let status = fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr().cast(), size);
        (status == fmi2OK).then_some(bytes)
    }
}

/// `fmi2GetFMUstate` into a new state.
pub fn get_state(c: fmi2Component) -> Option<fmi2FMUstate> {
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: `c` is live; `state` is writable.
    let status = unsafe { fmi2GetFMUstate(c, &mut state) };
    check_status("fmi2GetFMUstate", status);
    (status == fmi2OK).then_some(state)
}

/// `fmi2DeSerializeFMUstate` of `bytes` into a new state.
pub fn deserialize(c: fmi2Component, bytes: &[u8]) -> Option<fmi2FMUstate> {
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: `c` is live; `bytes` has `len` readable bytes; `state` is writable.
    let status = unsafe { fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut state) };
    check_status("fmi2DeSerializeFMUstate", status);
    (status == fmi2OK).then_some(state)
}

/// `fmi2FreeFMUstate`, which must succeed for a live state.
pub fn free_state(c: fmi2Component, mut state: fmi2FMUstate) {
    // SAFETY: `c` and `state` are live.
    let status = unsafe { fmi2FreeFMUstate(c, &mut state) };
    check_status("fmi2FreeFMUstate", status);
    assert_eq!(status, fmi2OK, "a live FMU state could not be freed");
    assert!(state.is_null(), "fmi2FreeFMUstate left the pointer set");
}
