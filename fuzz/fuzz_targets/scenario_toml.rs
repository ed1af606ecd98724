//! The scenario TOML parser and its validation: any bytes into `Scenario::from_toml_str`, then,
//! for a scenario that parses, the checks of every table that `Model::build` makes (without the
//! static solution and factorisations of `Simulation::new`, too slow to fuzz), the FMU's model
//! description of it (what `fmi2Instantiate` computes from `resources/scenario.toml`), and the
//! round trip through `Scenario::to_toml_string` that `darts fmu` packages. Nothing may panic.
#![no_main]

use std::path::PathBuf;

use darts::irregularity::{Irregularity, IrregularitySpec};
use darts::{Model, Scenario};
use libfuzzer_sys::fuzz_target;

/// Sampled profiles are read relative to the fuzz resources (`profile.csv` exists there).
fn base_dir() -> PathBuf {
    darts_fuzz::fmu::resources_dir()
}

/// Largest grid of a random profile (`MAX_GRID` of src/irregularity/random.rs) and its points
/// per shortest wavelength.
const MAX_GRID: f64 = (1u64 << 22) as f64;
const POINTS_PER_MIN_WAVELENGTH: f64 = 64.0;

/// Whether building this component should cost little: a random profile's harmonics and grid
/// grow with ring / shortest wavelength, so only short rings or fine profiles that the grid
/// limit refuses (which must be refused before any work) are built; a sampled file must be a
/// plain name inside the base folder (no absolute path or `..`: the fuzzer must not read
/// /dev/zero or a FIFO).
fn cheap_component(c: &IrregularitySpec, ring: f64) -> bool {
    match c {
        IrregularitySpec::Random { min_wavelength_m, .. } => {
            let waves = ring / min_wavelength_m;
            // known bug (fuzz/README.md): the refusal comes after the work
            let refused = POINTS_PER_MIN_WAVELENGTH * waves > MAX_GRID;
            waves <= 256.0 || (refused && !darts_fuzz::tolerated("random-profile-refused-late"))
        }
        IrregularitySpec::Sampled { file, .. } => {
            let mut parts = file.components();
            matches!((parts.next(), parts.next()), (Some(std::path::Component::Normal(_)), None))
        }
        _ => true,
    }
}

fn check(text: &str) {
    let Ok(s) = Scenario::from_toml_str(text, base_dir()) else { return };
    let ring = s.track.length_m;
    let small_track = s.track.elements <= 2000 && ring <= 500.0;
    let cheap_irregularity = s.irregularity.iter().all(|c| cheap_component(c, ring));
    if small_track && cheap_irregularity {
        let _ = Model::build(&s);
    } else {
        // the same checks without the expensive parts (in the order of `Model::build`: the
        // irregularity only on a valid ring)
        let track = s.track.description();
        let _ = s.train.build();
        let _ = s.contact.hertz_constant();
        if track.is_ok() {
            let cheap: Vec<_> = s.irregularity.iter().filter(|c| cheap_component(c, ring)).cloned().collect();
            let _ = Irregularity::build(&cheap, ring, &s.base_dir);
        }
    }
    let _ = s.effective_time_step_s();
    let _ = s.steps();
    let _ = s.first_cosine();
    if let Ok(d) = darts::fmu::description_for(&s) {
        let _ = d.validate();
        let _ = d.guid();
    }
    // what `darts fmu` writes into resources/scenario.toml must read back as the same scenario
    let written = s.to_toml_string();
    let reread = Scenario::from_toml_str(&written, base_dir())
        .unwrap_or_else(|e| panic!("the written scenario does not parse: {e}\n{written}"));
    assert_eq!(reread.to_toml_string(), written, "the scenario changed in a write-read round trip");
}

fuzz_target!(
    init: {
        darts_fuzz::write_seeds_if_asked(darts_fuzz::seeds::toml);
    },
    |data: &[u8]| {
        if let Ok(text) = std::str::from_utf8(data) {
            check(text);
        } else {
            // the parser takes &str: bytes that are not UTF-8 become replacement characters
            check(&String::from_utf8_lossy(data));
        }
    }
);

