"""The default FMU in three co-simulation masters, fmpy, libcosim (libcosimpy) and Ecos (ecospy),
each run its own way (masters.py): the same case gives the same outputs in all three and the
rows of `darts simulate --out`, and each master's own initialization works, which a trace of its
FMI calls (fmi_trace.c) shows.

libcosim and Ecos ignore Enumeration variables (libcosim warns "Enumeration variable type not
supported", Ecos "No variable named 'track' of type int"), so they change the track through the
`scenario` file parameter, a String; fmpy sets the `track` enumeration itself."""

import numpy as np
import pytest

from fmuutil import (
    DT,
    NWHEELS,
    SCENARIOS,
    STATIC_FORCE_12,
    STATIC_FORCE_2,
    Slave,
    assert_close,
    darts_simulate,
    output_pairs,
    wheel_names,
)
from masters import MasterFailed, compile_trace_library, read_trace, run_master, traced_fmu

STEPS = 400  # of 1.5 ms: 0.6 s, the leading wheel through the dip
DURATION = STEPS * DT
# Every Real output (position, per wheel contact force, rail deflection and displacement, per car
# body three accelerations) and its CSV column.
PAIRS = output_pairs()
OUTPUTS = [v for v, _ in PAIRS]
REL = 1e-9
# The absolute floor, 1e-9 of the largest magnitude of a column over the run (1e-4 N for a contact
# force, a few 1e-12 m for a rail deflection, ~1e-8 m/s2 for an acceleration): a solver's rounding
# error scales with a signal's amplitude, not with its value where it crosses zero, as the car
# body accelerations and the unloaded parts of the deflections do; 1e-9 relative alone would ask
# for exact zeros there.
FLOOR = 1e-9

BALLASTED_60 = SCENARIOS / "ballasted_60.toml"  # track ballasted, 60 m/s, cosine L 3 m, A 1.5 mm
# case -> (start values, arguments of `darts simulate` for the same run)
CASES = {
    "default": ({}, []),
    # an input (speed) and a tunable parameter (the cosine's amplitude)
    "speed_amplitude": (
        {"speed": 60.0, "irregularity.amplitude": 0.002},
        ["--speed", 60, "--amplitude", 0.002, "--wavelength", 12.5],
    ),
    # another track through the String parameter `scenario`, the route every master has
    "scenario": ({"scenario": str(BALLASTED_60)}, [BALLASTED_60]),
}
# The `scenario` case with the track as the Enumeration start value instead: fmpy only.
ENUMERATION = {"track": 1, "speed": 60.0, "irregularity.wavelength": 3.0, "irregularity.amplitude": 0.0015}
OTHERS = ("libcosim", "ecos")


@pytest.fixture(scope="module")
def run(fmu_path, tmp_path_factory):
    """run(master, case name or start values) -> (time, rows), each run once per module; a
    master's failure is raised again, with its message, for every test that needs that run."""
    cache = {}

    def get(master, case):
        start = CASES[case][0] if isinstance(case, str) else case
        key = (master, repr(sorted(start.items())))
        if key not in cache:
            try:
                cache[key] = run_master(master, fmu_path, start, STEPS, DT, OUTPUTS, tmp_path_factory.mktemp(master))
            except MasterFailed as e:
                cache[key] = str(e)
        if isinstance(cache[key], str):
            raise MasterFailed(cache[key])
        return cache[key]

    return get


@pytest.fixture(scope="module")
def csv_rows(tmp_path_factory):
    """case -> the `darts simulate --out` table of that case over 0.6 s."""
    cache = {}

    def get(case):
        if case not in cache:
            path = tmp_path_factory.mktemp("masters_csv") / f"{case}.csv"
            cache[case] = darts_simulate(path, *CASES[case][1], "--duration", DURATION)
        return cache[case]

    return get


def compare(rows, expected, what):
    """Every output column of `rows` against `expected` (same shape) to REL, with the floor."""
    for j, name in enumerate(OUTPUTS):
        floor = FLOOR * np.max(np.abs(expected[:, j]))
        assert_close(rows[:, j], expected[:, j], REL, f"{what}: {name}", floor=floor)


def check_time(master, time):
    assert len(time) == STEPS + 1, f"{master}: {len(time)} communication points, expected {STEPS + 1}"
    assert_close(time, np.arange(STEPS + 1) * DT, 0, f"{master}: communication points", floor=1e-12)


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("master", OTHERS)
def test_master_matches_fmpy(run, master, case):
    """libcosim and Ecos give fmpy's outputs, at every communication point."""
    time, rows = run(master, case)
    ref_time, ref = run("fmpy", case)
    check_time(master, time)
    check_time("fmpy", ref_time)
    compare(rows, ref, f"{master} vs fmpy, {case}")


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("master", ("fmpy",) + OTHERS)
def test_master_matches_the_command_line(run, csv_rows, master, case):
    """Each master's outputs are the rows of `darts simulate --out` at the same times (the CSV may
    have more rows: the solver refines its step for short wavelengths, as on the 3 m cosine)."""
    time, rows = run(master, case)
    csv = csv_rows(case)
    stride = csv["time_s"][1] - csv["time_s"][0]
    k = np.rint(time / stride).astype(int)
    assert k[-1] == len(csv) - 1, f"{master} ends at {time[-1]} s, the CSV at {csv['time_s'][-1]} s"
    assert_close(time, csv["time_s"][k], 0, f"{master}: time", floor=1e-9)
    expected = np.array([csv[col][k] for _, col in PAIRS]).T
    compare(rows, expected, f"{master} vs darts simulate, {case}")


@pytest.mark.parametrize("master", OTHERS)
def test_track_through_the_scenario_file_is_the_enumeration(run, master):
    """The `scenario` route of libcosim and Ecos gives fmpy's run with the `track` enumeration,
    speed and cosine set as start values instead."""
    time, rows = run(master, "scenario")
    _, ref = run("fmpy", ENUMERATION)
    compare(rows, ref, f"{master} (scenario file) vs fmpy (track = 1)")


def after_initialization(unzipdir, md, start_values):
    """The FMU's outputs right after fmi2ExitInitializationMode, start values set in
    Initialization Mode (through fmpy's FMU2Slave directly)."""
    s = Slave(unzipdir, md)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        for name, value in start_values.items():
            vr = s.vr([name])
            if isinstance(value, str):
                s.fmu.setString(vr, [value])
            elif isinstance(value, int):
                s.fmu.setInteger(vr, [value])
            else:
                s.fmu.setReal(vr, [value])
        s.fmu.exitInitializationMode()
        return s.get(OUTPUTS)
    finally:
        s.free()


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("master", ("fmpy",) + OTHERS)
def test_first_row_is_the_static_state(run, unzipdir, md, master, case):
    """What a master reports at t = 0 is the FMU's output after fmi2ExitInitializationMode: the
    static state, contact forces 83.35 kN on wheels 1-12 and 50.07 kN on 13-14 (0.1 %)."""
    time, rows = run(master, case)
    assert time[0] == 0.0
    forces = rows[0, [OUTPUTS.index(n) for n in wheel_names("contact_force")]]
    assert_close(forces[:12], np.full(12, STATIC_FORCE_12), 1e-3, f"{master}, {case}: wheels 1-12 at t = 0")
    assert_close(forces[12:], np.full(2, STATIC_FORCE_2), 1e-3, f"{master}, {case}: wheels 13-14 at t = 0")
    expected = after_initialization(unzipdir, md, CASES[case][0])
    assert_close(rows[0], expected, 1e-12, f"{master}, {case}: t = 0 vs after initialization", floor=1e-15)


# ---------------------------------------------------------------------------------------------
# how each master initializes, from the trace of its FMI calls

TRACE_START = {"speed": 60.0, "irregularity.amplitude": 0.002, "scenario": str(BALLASTED_60)}
TRACE_OUTPUTS = ["wheel[1].contact_force", "wheel[13].contact_force", "carbody[1].acceleration_front"]
TRACE_STEPS = 3


@pytest.fixture(scope="module")
def traced(fmu_path, tmp_path_factory):
    """The default FMU with fmi_trace.c as its binary."""
    d = tmp_path_factory.mktemp("traced")
    compile_trace_library(d / "fmi_trace.so")
    return traced_fmu(fmu_path, d / "darts_traced.fmu", d / "fmi_trace.so")


def states(calls):
    """Each call with the FMU's state when it was made (the Co-Simulation state machine)."""
    state, out = "none", []
    after = {
        "fmi2Instantiate": "instantiated",
        "fmi2EnterInitializationMode": "initializationMode",
        "fmi2ExitInitializationMode": "stepComplete",
        "fmi2Terminate": "terminated",
        "fmi2FreeInstance": "freed",
    }
    for c in calls:
        out.append((state, c))
        if c["s"] in (0, 1):
            state = after.get(c["f"], state)
        elif c["s"] >= 3:
            state = "error"
    return out


@pytest.fixture(scope="module")
def trace_of(traced, md, tmp_path_factory):
    """trace_of(master) -> (calls, value references): the calls `master` made on the traced FMU
    (3 steps, TRACE_START), each with the state it was made in, run once per module. Fails with
    the master's own message (and the failed calls) when the run fails, and when a call did not
    return fmi2OK, the run did not start with fmi2Instantiate and end with fmi2FreeInstance, or a
    start value was not set."""
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    cache = {}

    def get(master):
        if master not in cache:
            cache[master] = _traced_run(master, traced, vrs, tmp_path_factory.mktemp(f"trace_{master}"))
        if isinstance(cache[master], str):
            raise MasterFailed(cache[master])
        return cache[master], vrs

    return get


def _traced_run(master, traced, vrs, workdir):
    trace = workdir / f"{master}.trace"
    try:
        run_master(master, traced, TRACE_START, TRACE_STEPS, DT, TRACE_OUTPUTS, workdir, trace=trace)
    except MasterFailed as e:
        failed = [c for c in read_trace(trace) if c["s"] not in (0, 1)] if trace.exists() else []
        return f"{e}\nfailed FMI calls: {failed}"
    calls = states(read_trace(trace))
    bad = [c for _, c in calls if c["s"] not in (0, 1)]
    if bad:
        return f"{master}: FMI calls that did not return fmi2OK: {bad}"
    names = [c["f"] for _, c in calls]
    if names[0] != "fmi2Instantiate" or names[-1] != "fmi2FreeInstance" or names.count("fmi2DoStep") != TRACE_STEPS:
        return f"{master}: unexpected call sequence {names}"
    for name, value in TRACE_START.items():
        sets = [c for _, c in calls if c["f"].startswith("fmi2Set") and vrs[name] in c.get("vr", [])]
        if not sets:
            return f"{master} never set `{name}`"
        last = sets[-1]
        if last["v"][last["vr"].index(vrs[name])] != value:
            return f"{master} set `{name}` last with {last}, not to {value!r}"
    return calls


def where(calls, function, vr=None):
    """The states in which `function` was called (on value reference `vr`)."""
    return [st for st, c in calls if c["f"] == function and (vr is None or vr in c.get("vr", []))]


def test_fmpy_sets_start_values_when_instantiated(trace_of):
    """fmpy: fmi2SetupExperiment with the stop time, then every start value in Instantiated, none
    in Initialization Mode, and no output read before fmi2ExitInitializationMode."""
    calls, vrs = trace_of("fmpy")
    setup = [c for _, c in calls if c["f"] == "fmi2SetupExperiment"]
    assert len(setup) == 1 and setup[0]["stopTimeDefined"] == 1
    assert setup[0]["stopTime"] == pytest.approx(TRACE_STEPS * DT, abs=1e-15)
    for name in TRACE_START:
        assert set(where(calls, "fmi2SetReal", vrs[name]) + where(calls, "fmi2SetString", vrs[name])) == {"instantiated"}
    assert "initializationMode" not in where(calls, "fmi2GetReal")


def test_libcosim_reads_outputs_in_initialization_mode(trace_of):
    """libcosim: parameters in Instantiated (before fmi2SetupExperiment), then in Initialization
    Mode it reads the observed outputs, sets every start value (again) and reads them once more
    before fmi2ExitInitializationMode. What it reads there is the static state of the parameters
    set so far: 83.35 kN on wheels 1-12, 50.07 kN on 13-14 (0.1 %)."""
    calls, vrs = trace_of("libcosim")
    for name in ("irregularity.amplitude", "scenario"):
        f = "fmi2SetString" if name == "scenario" else "fmi2SetReal"
        assert "instantiated" in where(calls, f, vrs[name]), f"libcosim did not set `{name}` when instantiated"
    assert "initializationMode" in where(calls, "fmi2SetReal", vrs["speed"])
    got = [c for st, c in calls if st == "initializationMode" and c["f"] == "fmi2GetReal"]
    assert got, "libcosim read no output in Initialization Mode"
    # the first read comes before the input `speed` is set: the FMU answers with what it has
    order = [c["f"] if c["f"] != "fmi2SetReal" or vrs["speed"] not in c["vr"] else "speed" for _, c in calls]
    assert order.index("fmi2GetReal") < order.index("speed") < order.index("fmi2ExitInitializationMode"), order
    for c in got:
        values = dict(zip(c["vr"], c["v"]))
        assert set(values) >= {vrs[n] for n in TRACE_OUTPUTS}, c
        f1, f13 = values[vrs["wheel[1].contact_force"]], values[vrs["wheel[13].contact_force"]]
        assert f1 == pytest.approx(STATIC_FORCE_12, rel=1e-3), c
        assert f13 == pytest.approx(STATIC_FORCE_2, rel=1e-3), c


def test_ecos_sets_start_values_in_initialization_mode(trace_of):
    """Ecos: fmi2SetupExperiment without a stop time, the parameter set applied in Initialization
    Mode only, and the outputs read after fmi2ExitInitializationMode (before and after each step
    it reads every variable it was asked for)."""
    calls, vrs = trace_of("ecos")
    setup = [c for _, c in calls if c["f"] == "fmi2SetupExperiment"]
    assert len(setup) == 1 and setup[0]["stopTimeDefined"] == 0
    for name in TRACE_START:
        assert set(where(calls, "fmi2SetReal", vrs[name]) + where(calls, "fmi2SetString", vrs[name])) == {
            "initializationMode"
        }
    gets = where(calls, "fmi2GetReal", vrs["wheel[1].contact_force"])
    assert gets and set(gets) == {"stepComplete"}


@pytest.mark.parametrize("master", ("fmpy",) + OTHERS)
def test_master_steps_on_a_fixed_grid(trace_of, master):
    """Every master steps from 0 in steps of 1.5 ms (to ~1e-16 s: libcosim's nanosecond clock
    and Ecos' running sum round differently), never restoring an FMU state."""
    calls, _ = trace_of(master)
    steps = [c for _, c in calls if c["f"] == "fmi2DoStep"]
    assert_close([c["t"] for c in steps], np.arange(TRACE_STEPS) * DT, 0, f"{master}: t", floor=1e-15)
    assert_close([c["h"] for c in steps], np.full(TRACE_STEPS, DT), 0, f"{master}: h", floor=1e-15)
    assert not [c for _, c in calls if c["f"] in ("fmi2SetFMUstate", "fmi2Reset")]
