"""The FMU's outputs against the `darts simulate` command on the same case."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from fmuutil import (
    DT,
    NWHEELS,
    OFFSETS,
    SCENARIOS,
    STATIC_FORCE_12,
    STATIC_FORCE_2,
    X0,
    assert_close,
    cosine,
    darts_simulate,
    output_pairs,
    wheel_names,
)


def compare_with_csv(res, csv, pairs, stride_s=None, rel=1e-12):
    """Every output of `res` (fmpy result) at every output point against the CSV row of the same
    time (rows `stride_s` apart: by default the CSV's own time step); the absolute floor is 1e-12
    of the column's largest value (values that cross zero)."""
    if stride_s is None:
        stride_s = csv["time_s"][1] - csv["time_s"][0]
    k = np.rint(res["time"] / stride_s).astype(int)
    assert_close(res["time"], csv["time_s"][k], 0, "time", floor=1e-9)
    for var, col in pairs:
        expected = csv[col][k]
        assert_close(res[var], expected, rel, var, floor=rel * np.max(np.abs(csv[col])))


def test_static_contact_forces_at_t0(ref_run):
    f0 = np.array([ref_run[n][0] for n in wheel_names("contact_force")])
    assert ref_run["time"][0] == 0.0
    assert_close(f0[:12], np.full(12, STATIC_FORCE_12), 5e-4, "wheels 1-12")
    assert_close(f0[12:], np.full(2, STATIC_FORCE_2), 5e-4, "wheels 13-14")
    # the dead weight per rail, 112,162.5 kg, is carried by the wheels
    assert abs(f0.sum() - 112_162.5 * 9.81) < 1e-6 * f0.sum()


def test_wheel_offsets_match_the_train(ref_csv):
    """The geometry the input tests rely on: the CSV's irregularity under wheel i at t = 0 is the
    scenario cosine at 120 m - s_i."""
    r0 = np.array([ref_csv[f"wheel{i}_irregularity_m"][0] for i in range(1, NWHEELS + 1)])
    assert_close(r0, cosine(X0 - OFFSETS), 1e-9, "irregularity at t = 0", floor=1e-15)
    # and at the end of the run, with the leading wheel at `position`
    x = ref_csv["position_m"][-1]
    r1 = np.array([ref_csv[f"wheel{i}_irregularity_m"][-1] for i in range(1, NWHEELS + 1)])
    assert_close(r1, cosine(x - OFFSETS), 1e-9, "irregularity at t = 2.4 s", floor=1e-15)


def test_default_run_matches_the_command_line(ref_run, ref_csv):
    assert len(ref_run) == len(ref_csv) == 1601
    compare_with_csv(ref_run, ref_csv, output_pairs())
    for i in range(1, NWHEELS + 1):
        assert np.array_equal(ref_run[f"wheel[{i}].in_contact"], ref_csv[f"wheel{i}_in_contact"] != 0)
    assert ref_run["contact_loss_count"][-1] == 0


@pytest.mark.parametrize("interval", [2 * DT, 3 * DT], ids=["3ms", "4.5ms"])
def test_longer_communication_steps_match_the_command_line(fmu_path, ref_csv, interval):
    res = simulate_fmu(str(fmu_path), output_interval=interval)
    # 0.0045 does not divide 2.4 s: the last step is shorter and ends at the stop time
    assert res["time"][-1] == pytest.approx(2.4, abs=1e-12)
    assert len(res) == int(np.ceil(2.4 / interval - 1e-9)) + 1
    compare_with_csv(res, ref_csv, output_pairs())


def test_fmpy_default_output_interval(fmu_path, ref_csv):
    """No output interval: fmpy takes the default experiment's 1.5 ms and doubles it while there
    would be more than 1000 points, so 3 ms; each point still matches the command line."""
    res = simulate_fmu(str(fmu_path))
    assert np.allclose(np.diff(res["time"]), 2 * DT, atol=1e-12)
    compare_with_csv(res, ref_csv, output_pairs()[:10])


def test_another_train_matches_the_command_line(conventional_fmu, tmp_path):
    """An FMU packaged for two conventional vehicles (8 wheels, 2 car bodies) on ballasted track
    with the linear law: its default experiment and outputs are the command line's."""
    csv = darts_simulate(tmp_path / "conv.csv", SCENARIOS / "conventional.toml")
    res = simulate_fmu(str(conventional_fmu), output_interval=DT)
    assert res["time"][-1] == pytest.approx(1.2)
    assert len(res) == len(csv) == 801
    assert "wheel[9].contact_force" not in res.dtype.names
    compare_with_csv(res, csv, output_pairs(nwheels=8, nbodies=2))


def test_contact_loss_outputs_match_the_command_line(fmu_path, tmp_path):
    """L 3 m, A 1.5 mm at 90 m/s with the Hertz law: the wheels hop. The FMU refines its internal
    step to 0.75 ms as the command line does (two internal steps per 1.5 ms communication step);
    in_contact and contact_loss_count (internal steps with a wheel in the air) agree."""
    csv = darts_simulate(tmp_path / "hop.csv", "--wavelength", 3, "--amplitude", 0.0015)
    assert np.allclose(np.diff(csv["time_s"]), DT / 2)
    res = simulate_fmu(
        str(fmu_path),
        output_interval=DT,
        start_values={"irregularity.wavelength": 3.0, "irregularity.amplitude": 0.0015},
    )
    compare_with_csv(res, csv, output_pairs()[:1 + 3 * NWHEELS], stride_s=DT / 2, rel=1e-12)
    k = np.rint(res["time"] / (DT / 2)).astype(int)
    in_contact = np.array([csv[f"wheel{i}_in_contact"] != 0 for i in range(1, NWHEELS + 1)]).T
    for i in range(NWHEELS):
        assert np.array_equal(res[f"wheel[{i + 1}].in_contact"], in_contact[k, i])
    lost = np.cumsum(~in_contact.all(axis=1))
    assert lost[-1] > 1000  # out of contact most of the time
    assert np.array_equal(res["contact_loss_count"], lost[k])


def test_variable_communication_steps(unzipdir, md, ref_csv):
    """canHandleVariableCommunicationStepSize: steps of 1.5, 3 and 4.5 ms in turn (whole internal
    steps) give the command line's values at every point."""
    from fmuutil import Slave

    names = [p[0] for p in output_pairs()]
    s = Slave(unzipdir, md)
    try:
        s.initialize(stop=2.4)
        rows, ks, k = [s.get(names)], [0], 0
        pattern = [1, 2, 3, 2, 1, 3]
        while k < 1600:
            n = min(pattern[len(ks) % len(pattern)], 1600 - k)
            s.fmu.doStep(currentCommunicationPoint=k * DT, communicationStepSize=n * DT)
            k += n
            rows.append(s.get(names))
            ks.append(k)
    finally:
        s.free()
    rows = np.array(rows)
    for j, (var, col) in enumerate(output_pairs()):
        expected = ref_csv[col][ks]
        assert_close(rows[:, j], expected, 1e-12, var, floor=1e-12 * np.max(np.abs(ref_csv[col])))


def test_start_time_shifts_the_run(fmu_path, ref_run):
    """startTime 10 s: the same run, 10 s later. Not bit-identical: fmpy's steps t_k+1 - t_k near
    10 s differ from 1.5 ms by ~1e-12 relative, past the 1e-12 within which the solver reuses its
    factored step, so some steps use dt (1 - 1.1e-12); the outputs agree to 1e-9."""
    res = simulate_fmu(str(fmu_path), start_time=10.0, stop_time=10.6, output_interval=DT)
    assert res["time"][0] == 10.0 and res["time"][-1] == pytest.approx(10.6)
    n = len(res)
    assert n == 401
    for name in ["position"] + wheel_names("contact_force"):
        assert_close(res[name], ref_run[name][:n], 1e-9, name)


def test_resources_in_a_folder_with_spaces_and_non_ascii(smooth_fmu, tmp_path):
    """fmpy passes resources as a file URI with %-escapes: the FMU decodes it and finds its
    scenario (the smooth FMU would not instantiate with the default scenario: other GUID)."""
    import fmpy

    folder = tmp_path / "a folder with spaces, 100% ü"
    folder.mkdir()
    unzipdir = fmpy.extract(str(smooth_fmu), unzipdir=str(folder))
    res = simulate_fmu(unzipdir, stop_time=0.15, output_interval=DT)
    direct = simulate_fmu(str(smooth_fmu), stop_time=0.15, output_interval=DT)
    for name in res.dtype.names:
        assert np.array_equal(res[name], direct[name]), name
