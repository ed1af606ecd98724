//! Seed scenarios for the TOML targets: every table and every kind of train, track, contact law
//! and irregularity component at least once, the project's test scenarios and `darts defaults`.

use std::path::Path;

/// Hand-written scenarios (name, text).
const SCENARIOS: &[(&str, &str)] = &[
    ("empty", ""),
    ("readme", include_str!("../seeds/readme.toml")),
    (
        "run_solver",
        "[run]\nspeed_m_s = 30.0\nduration_s = 1.0\nstart_position_m = 7.5\nreport_window_s = 0.25\n\
         [solver]\ntime_step_s = 0.001\nhht_alpha = -0.3\nsteps_per_wavelength = 0.0\n",
    ),
    (
        "thalys",
        "[train]\nkind = \"thalys\"\ngravity_m_s2 = 9.81\n[train.thalys]\ncar_body_pitch_inertia_kgm2 = 1.0e6\n",
    ),
    (
        "conventional",
        "[train]\nkind = \"conventional\"\n[train.conventional]\nvehicles = 3\ncar_body_mass_kg = 20000.0\n\
         car_body_pitch_inertia_kgm2 = 9.0e5\nbogie_distance_m = 17.5\nbogie_wheelbase_m = 2.6\n\
         bogie_pitch_inertia_kgm2 = 800.0\nprimary_damping_Ns_m = 0.0\n",
    ),
    (
        "sprung_wheel",
        "[train]\nkind = \"sprung-wheel\"\n[train.sprung_wheel]\nwheel_mass_kg = 900.0\nsprung_mass_kg = 7000.0\n\
         stiffness_N_m = 1.0e6\ndamping_Ns_m = 0.0\n[track]\nkind = \"rigid\"\n",
    ),
    (
        "moving_force",
        "[train]\nkind = \"moving-force\"\n[train.moving_force]\nforces_N = [83350.0, 83350.0, 50000.0]\n\
         offsets_m = [0.0, 3.0, 17.0]\n[track]\nlength_m = 30.0\nelements = 200\n",
    ),
    (
        "ballasted",
        "[track]\nkind = \"ballasted\"\nlength_m = 12.0\nelements = 40\n[track.ballasted]\n\
         ballast_support_length = \"sleeper-spacing\"\nsleeper_spacing_m = 0.6\nsleeper_width_m = 0.2\n",
    ),
    (
        "piles",
        "[track]\nkind = \"ers-piles\"\nlength_m = 24.0\nelements = 80\n[track.slab]\npile_spacing_m = 4.8\n\
         pile_offset_m = 0.6\npile_stiffness_N_m = 1.0e9\n[track.ers]\nfill_stiffness_N_m2 = 1.0e8\n",
    ),
    ("piles_3m", "[track]\nkind = \"ers-piles-3m\"\nlength_m = 30.0\nelements = 100\n[track.slab]\npile_spacing_m = 3.0\n"),
    ("piles_6m", "[track]\nkind = \"ers-piles-6m\"\nlength_m = 36.0\nelements = 60\n"),
    (
        "contact",
        "[contact]\nlaw = \"linear\"\nwheel_radius_m = 0.46\nhertz_constant_N_m1_5 = 9.0e10\n",
    ),
    (
        "irregularity_all",
        "[track]\nlength_m = 12.0\nelements = 40\n\
         [[irregularity]]\nkind = \"none\"\n\
         [[irregularity]]\nkind = \"cosine\"\namplitude_m = 0.002\nwavelength_m = 3.0\n\
         [[irregularity]]\nkind = \"sampled\"\nfile = \"profile.csv\"\nscale = 0.001\n\
         [[irregularity]]\nkind = \"random\"\nspectrum = \"fra-4\"\nseed = 3\nmin_wavelength_m = 0.5\n\
         max_wavelength_m = 12.0\n",
    ),
    (
        "random_spectra",
        "[track]\nlength_m = 25.0\nelements = 50\n\
         [[irregularity]]\nkind = \"random\"\nspectrum = \"german-high\"\nmin_wavelength_m = 1.0\nmax_wavelength_m = 25.0\n\
         [[irregularity]]\nkind = \"random\"\nspectrum = \"german-low\"\nseed = 18446744073709551615\n\
         min_wavelength_m = 2.5\nmax_wavelength_m = 5.0\n\
         [[irregularity]]\nkind = \"random\"\nspectrum = \"fra-1\"\nmin_wavelength_m = 5.0\nmax_wavelength_m = 25.0\n",
    ),
    ("inline_tables", "track = { kind = \"rigid\", length_m = 15.0 }\nirregularity = [{ kind = \"cosine\", amplitude_m = 0.001, wavelength_m = 15.0 }]\nrun = { speed_m_s = 0.0 }\n"),
    ("out_of_range", "[run]\nspeed_m_s = nan\n[solver]\ntime_step_s = inf\n"),
    ("unknown_key", "[run]\nsped_m_s = 60.0\n"),
];

/// Seeds for `scenario_toml` and `capi_toml`: the scenarios above, `darts defaults`, the
/// project's test scenarios and the fuzz resources.
pub fn toml() -> Vec<(String, Vec<u8>)> {
    let mut out: Vec<(String, Vec<u8>)> =
        SCENARIOS.iter().map(|(n, t)| (format!("{n}.toml"), t.as_bytes().to_vec())).collect();
    out.push(("defaults.toml".into(), darts::Scenario::default().to_toml_string().into_bytes()));
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for (dir, prefix) in [(root.join("../tests/fmu/scenarios"), "fmu_"), (root.join("resources"), "resources_")] {
        let mut files: Vec<_> = std::fs::read_dir(&dir).expect("scenario folder").flatten().map(|e| e.path()).collect();
        files.sort();
        for p in files.into_iter().filter(|p| p.extension().is_some_and(|e| e == "toml")) {
            let name = format!("{prefix}{}", p.file_name().unwrap().to_string_lossy());
            out.push((name, std::fs::read(&p).expect("scenario file")));
        }
    }
    out
}
