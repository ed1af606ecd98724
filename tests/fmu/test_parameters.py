"""Parameters: start values in display units, fixed parameters before initialization (checked
against the command line), the `scenario` file parameter, and tunable parameters mid-run."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from fmuutil import (
    DT,
    SCENARIOS,
    STATIC_FORCE_12,
    STOP,
    X0,
    Slave,
    assert_close,
    darts_simulate,
    expect_status,
    output_pairs,
    refused,
    wheel_names,
)
from test_outputs import compare_with_csv


def test_start_values_in_display_units(fmu_path, tmp_path):
    """fmpy converts (value, display unit) with the unit definitions: 216 km/h is 60 m/s, 1.5 mm
    is 0.0015 m; the runs are those of the SI values and of the command line."""
    si = simulate_fmu(str(fmu_path), output_interval=DT, start_values={"speed": 60.0, "irregularity.amplitude": 0.0015})
    shown = simulate_fmu(
        str(fmu_path), output_interval=DT, start_values={"speed": (216, "km/h"), "irregularity.amplitude": (1.5, "mm")}
    )
    for name in si.dtype.names:
        assert np.array_equal(si[name], shown[name]), name
    assert shown["position"][-1] == pytest.approx(X0 + 60.0 * STOP, abs=1e-9)
    csv = darts_simulate(tmp_path / "v60.csv", "--speed", 60, "--amplitude", 0.0015, "--wavelength", 12.5)
    compare_with_csv(shown, csv, output_pairs())
    with pytest.raises(Exception, match="not defined"):
        simulate_fmu(str(fmu_path), stop_time=0.003, start_values={"speed": (1, "mph")})


def test_fixed_parameters_before_initialization(fmu_path, tmp_path):
    """track (enumeration), contact (enumeration) and solver.time_step set as start values give
    the command line's run of the same case."""
    res = simulate_fmu(
        str(fmu_path),
        output_interval=DT,
        stop_time=1.2,
        start_values={"track": 1, "contact": 2, "solver.time_step": DT / 2},
    )
    csv = darts_simulate(
        tmp_path / "ballasted.csv", "--track", "ballasted", "--contact", "linear", "--time-step", DT / 2,
        "--duration", 1.2,
    )
    compare_with_csv(res, csv, output_pairs(), stride_s=DT / 2)


def test_scenario_parameter(fmu_path, tmp_path):
    """`scenario` = an absolute TOML file: its settings that are no FMU parameters (fill stiffness,
    start position) apply; the run is the command line's on that file."""
    path = SCENARIOS / "stiff_fill.toml"
    res = simulate_fmu(str(fmu_path), output_interval=DT, start_values={"scenario": str(path)})
    csv = darts_simulate(tmp_path / "stiff.csv", path)
    assert res["position"][0] == 37.5
    compare_with_csv(res, csv, output_pairs())


def test_scenario_file_decides_the_parameters_the_master_leaves_alone(fmu_path, tmp_path):
    """A `scenario` file's track, speed and cosine apply unless the master sets those parameters:
    alone it is the command line's run of the file; with `speed` and `track` set by the master
    those win and the rest (the 3 m cosine) still comes from the file."""
    path = SCENARIOS / "ballasted_60.toml"
    res = simulate_fmu(str(fmu_path), output_interval=DT, stop_time=1.2, start_values={"scenario": str(path)})
    assert res["position"][-1] == pytest.approx(X0 + 60.0 * 1.2, abs=1e-9)
    compare_with_csv(res, darts_simulate(tmp_path / "b60.csv", path), output_pairs())
    mixed = simulate_fmu(
        str(fmu_path),
        output_interval=DT,
        stop_time=1.2,
        start_values={"scenario": str(path), "speed": 30.0, "track": 2},
    )
    assert mixed["position"][-1] == pytest.approx(X0 + 30.0 * 1.2, abs=1e-9)
    csv = darts_simulate(tmp_path / "r30.csv", path, "--speed", 30, "--track", "ers-rigid")
    compare_with_csv(mixed, csv, output_pairs())


def test_a_refused_parameter_leaves_a_scenario_file_in_charge(unzipdir, md):
    """A refused value is not remembered as set by the master: after the refusal and the way back
    from state error, the file's cosine (3 m, the ballasted_60 file's) still applies."""
    s = Slave(unzipdir, md)
    try:
        s.fmu.setupExperiment(startTime=0.0, stopTime=STOP)
        s.fmu.enterInitializationMode()
        s.fmu.setString(s.vr(["scenario"]), [str(SCENARIOS / "ballasted_60.toml")])
        refused(s, lambda: s.set({"irregularity.wavelength": 7.0}), "must divide the ring length")
        s.fmu.exitInitializationMode()
        assert s.get(["irregularity.wavelength", "speed"]).tolist() == [3.0, 60.0]
    finally:
        s.free()


def test_scenario_of_another_train_is_an_error(unzipdir, md):
    """A scenario file whose train has other wheels: fmi2ExitInitializationMode fails with a
    message naming both counts; the instance is then in state error until fmi2Reset."""
    s = Slave(unzipdir, md)
    try:
        s.fmu.setupExperiment(startTime=0.0, stopTime=STOP)
        s.fmu.enterInitializationMode()
        s.fmu.setString(s.vr(["scenario"]), [str(SCENARIOS / "conventional.toml")])
        expect_status(s.fmu.exitInitializationMode)
        text = s.log.text()
        assert "8 wheels and 2 car bodies" in text and "built for 14 and 5" in text, text
        n = len(s.log.messages)
        expect_status(lambda: s.fmu.doStep(0.0, DT))
        assert "must not be called in state error" in s.log.text(n)
        s.fmu.reset()
        s.initialize(stop=STOP)
        rows = s.run(10, DT, wheel_names("contact_force"))
        assert_close(rows[0][:12], np.full(12, STATIC_FORCE_12), 5e-4, "static forces after the reset")
        missing = Slave(unzipdir, md)
        missing.fmu.enterInitializationMode()
        missing.fmu.setString(missing.vr(["scenario"]), ["no-such-file.toml"])
        expect_status(missing.fmu.exitInitializationMode)
        assert "no-such-file.toml" in missing.log.text()
        missing.free()
    finally:
        s.free()


def window_maxima(rows, static, width):
    dev = np.abs(rows - static) / static
    return np.array([dev[k:k + width].max() for k in range(0, len(rows) - 1, width)])


def test_amplitude_set_to_zero_mid_run(unzipdir, md):
    """irregularity.amplitude is tunable: set to 0 at t = 1.2 s, the rail becomes smooth at once
    (a step of up to 6 mm under each wheel: a hard impact), after which the contact forces settle
    toward static (within 10 % 2 s later); a run that keeps the amplitude stays at about +-40 %."""
    out = wheel_names("contact_force")
    runs = {}
    for zero in (True, False):
        s = Slave(unzipdir, md)
        try:
            s.initialize(stop=3.6)
            first = s.run(800, DT, out)
            if zero:
                s.set({"irregularity.amplitude": 0.0})
                assert s.get(["irregularity.amplitude"])[0] == 0.0
            runs[zero] = (first[0], s.run(1600, DT, out))
        finally:
            s.free()
    static, smooth = runs[True]
    maxima = window_maxima(smooth[1:], static, 100)  # 0.15 s windows after the change
    assert maxima[0] > 1.0  # the impact
    assert np.all(np.diff(maxima) < 0), maxima
    assert maxima[-1] < 0.1, maxima
    kept = window_maxima(runs[False][1][1:], static, 100)
    assert kept.min() > 0.2, kept


def test_wavelength_changes_mid_run(unzipdir, md):
    s = Slave(unzipdir, md)
    try:
        s.initialize(stop=STOP)
        s.run(100, DT, ["position"])
        s.set({"irregularity.wavelength": 25.0})  # 150 / 25 = 6 waves round the ring: fine
        e = refused(s, lambda: s.set({"irregularity.wavelength": 7.0}), "irregularity.wavelength",
                    "must divide the ring length")
        assert e.function == "fmi2SetReal"
        assert s.get(["irregularity.wavelength"])[0] == 25.0  # unchanged
        rows = s.run(10, DT, ["position"])  # running again
        assert rows[-1][0] == pytest.approx(X0 + 110 * DT * 90.0)
    finally:
        s.free()


@pytest.mark.parametrize(
    "name, setter, value",
    [
        ("solver.time_step", "setReal", 0.001),
        ("track", "setInteger", 1),
        ("contact", "setInteger", 2),
        ("scenario", "setString", "scenario.toml"),
    ],
)
def test_fixed_parameter_after_initialization_is_an_error(unzipdir, md, name, setter, value):
    s = Slave(unzipdir, md)
    try:
        s.initialize(stop=STOP)
        s.step(DT)
        vr = s.vr([name])
        refused(s, lambda: getattr(s.fmu, setter)(vr, [value]), f"`{name}`",
                "can be set only before fmi2ExitInitializationMode")
        s.step(DT)  # back from state error, the instance goes on
        if name == "solver.time_step":
            assert s.get([name])[0] == DT
    finally:
        s.free()
