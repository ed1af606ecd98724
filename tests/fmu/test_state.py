"""FMU states: fmi2GetFMUstate / fmi2SetFMUstate rollback, serialization into a fresh instance and
into another process; every continuation is bit-identical to the uninterrupted run."""

import ctypes
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from fmpy.fmi2 import fmi2FMUstate, fmi2LastSuccessfulTime

from fmuutil import DT, ROOT, STOP, Slave, expect_status

SAVE_STEPS, MORE_STEPS = 400, 400  # save at t = 0.6 s, continue 0.6 s


def real_outputs(md):
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


def started(unzipdir, md, steps=SAVE_STEPS, **kw):
    s = Slave(unzipdir, md, **kw)
    s.initialize(stop=STOP)
    s.run(steps, DT, ["position"])
    return s


def test_rollback_gives_identical_outputs(unzipdir, md):
    out = real_outputs(md)
    s = started(unzipdir, md)
    try:
        at_save = s.get(out)
        state = s.fmu.getFMUstate()
        first = s.run(MORE_STEPS, DT, out)
        # change inputs and a tunable parameter, then roll back: they are restored too
        s.set({"speed": 60.0, "irregularity.amplitude": 0.0, "irregularity.leading": 0.001})
        s.fmu.setFMUstate(state)
        assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(SAVE_STEPS * DT, abs=1e-12)
        assert list(s.get(["speed", "irregularity.amplitude", "irregularity.leading"])) == [90.0, 0.003, 0.0]
        assert np.array_equal(s.get(out), at_save)
        s.time = SAVE_STEPS * DT
        again = s.run(MORE_STEPS, DT, out)
        assert np.array_equal(first, again)
        # a state can be set any number of times; overwriting it (fmi2GetFMUstate with *state set)
        # moves it to the current point
        s.fmu.setFMUstate(state)
        s.time = SAVE_STEPS * DT
        s.run(10, DT, ["position"])
        s.fmu.fmi2GetFMUstate(s.fmu.component, ctypes.byref(state))
        later = s.get(out)
        s.run(5, DT, ["position"])
        s.fmu.setFMUstate(state)
        assert np.array_equal(s.get(out), later)
        assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx((SAVE_STEPS + 10) * DT, abs=1e-12)
        # freed: using it is an error, not a crash
        s.fmu.freeFMUstate(state)
        assert state.value is None
        stale = fmi2FMUstate(id(s))  # a pointer this instance never made
        n = len(s.log.messages)
        expect_status(lambda: s.fmu.setFMUstate(stale))
        assert "not created by this instance or was freed" in s.log.text(n)
    finally:
        s.free()


def test_state_before_initialization(unzipdir, md):
    """A state saved in Instantiated brings the instance back there: it can be set up and
    initialized again, and runs as a fresh instance does."""
    out = real_outputs(md)
    fresh = started(unzipdir, md, steps=0)
    ref = fresh.run(20, DT, out)
    fresh.free()
    s = Slave(unzipdir, md)
    try:
        state = s.fmu.getFMUstate()
        s.initialize(stop=STOP, inputs={"speed": 30.0})
        s.run(20, DT, ["position"])
        s.fmu.setFMUstate(state)
        s.initialize(stop=STOP)  # fmi2SetupExperiment is allowed in state instantiated only
        assert np.array_equal(s.run(20, DT, out), ref)
    finally:
        s.free()


def serialized_at_save_point(unzipdir, md, out):
    s = started(unzipdir, md)
    try:
        state = s.fmu.getFMUstate()
        data = s.fmu.serializeFMUstate(state)
        cont = s.run(MORE_STEPS, DT, out)
        s.fmu.freeFMUstate(state)
        return data, cont
    finally:
        s.free()


def test_serialized_state_into_a_fresh_instance(unzipdir, md, smooth_unzipdir, smooth_md):
    out = real_outputs(md)
    data, cont = serialized_at_save_point(unzipdir, md, out)
    assert data[:8] == b"RSFMI2ST" and md.guid.encode() in data
    # a fresh instance (never initialized), one initialized for another case and run a while, one
    # on another track (other fixed parameters: the model is rebuilt), one left in state error
    for prepare in ("fresh", "other", "ballasted", "error"):
        b = Slave(unzipdir, md, name="b")
        try:
            if prepare == "other":
                b.initialize(stop=STOP, params={"irregularity.amplitude": 0.001}, inputs={"speed": 40.0})
                b.run(30, DT, ["position"])
            if prepare == "ballasted":
                b.fmu.enterInitializationMode()
                b.fmu.setInteger(b.vr(["track"]), [1])
                b.fmu.exitInitializationMode()
                b.run(30, DT, ["position"])
            if prepare == "error":
                b.fmu.enterInitializationMode()
                b.fmu.setString(b.vr(["scenario"]), ["no-such-file.toml"])
                expect_status(b.fmu.exitInitializationMode)
            state = b.fmu.deSerializeFMUstate(data)
            b.fmu.setFMUstate(state)
            b.fmu.freeFMUstate(state)
            b.time = SAVE_STEPS * DT
            assert np.array_equal(b.run(MORE_STEPS, DT, out), cont), prepare
        finally:
            b.free()
    # damaged or foreign bytes are refused with a message
    b = Slave(unzipdir, md, name="b")
    other = Slave(smooth_unzipdir, smooth_md, name="smooth")
    try:
        for bad, why in (
            (data[:-3], "truncated"),
            (b"XX" + data[2:], "bad magic"),
            (data + b"\0", "unexpected bytes"),
        ):
            n = len(b.log.messages)
            expect_status(lambda: b.fmu.deSerializeFMUstate(bad))
            assert why in b.log.text(n), (why, b.log.text(n))
        expect_status(lambda: other.fmu.deSerializeFMUstate(data))
        assert "GUID" in other.log.text()
    finally:
        b.free()
        other.free()


CHILD = textwrap.dedent(
    """
    import sys
    import numpy as np
    sys.path.insert(0, {tests!r})
    from fmpy import read_model_description
    from fmuutil import Slave
    unzipdir, state_file, out_file, steps, t0, h = sys.argv[1:7]
    md = read_model_description(unzipdir)
    out = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    s = Slave(unzipdir, md, name="child")
    state = s.fmu.deSerializeFMUstate(open(state_file, "rb").read())
    s.fmu.setFMUstate(state)
    s.time = float(t0)
    np.save(out_file, s.run(int(steps), float(h), out))
    s.free()
    print("continued", steps)
    """
)


def test_serialized_state_in_another_process(unzipdir, md, tmp_path):
    out = real_outputs(md)
    data, cont = serialized_at_save_point(unzipdir, md, out)
    state_file, out_file, script = tmp_path / "state.bin", tmp_path / "cont.npy", tmp_path / "child.py"
    state_file.write_bytes(data)
    script.write_text(CHILD.format(tests=str(ROOT / "tests" / "fmu")))
    p = subprocess.run(
        [sys.executable, str(script), str(unzipdir), str(state_file), str(out_file), str(MORE_STEPS),
         repr(SAVE_STEPS * DT), repr(DT)],
        capture_output=True, text=True,
    )
    assert p.returncode == 0, p.stderr
    assert f"continued {MORE_STEPS}" in p.stdout
    assert np.array_equal(np.load(out_file), cont)


def test_state_keeps_the_recorded_leading_profile(smooth_unzipdir, smooth_md):
    """With irregularity.leading fed, the following wheels replay the recorded profile: a state
    carries it, so a restored instance continues identically."""
    from fmuutil import SPEED, X0, cosine

    out = real_outputs(smooth_md)

    def feed(slave, k):
        slave.set({"irregularity.leading": cosine(X0 + SPEED * (k + SAVE_STEPS) * DT)})

    a = Slave(smooth_unzipdir, smooth_md, name="a")
    try:
        a.initialize(stop=STOP, inputs={"irregularity.leading": cosine(X0)})
        a.run(SAVE_STEPS, DT, ["position"], before_step=lambda s, k: feed(s, k - SAVE_STEPS))
        data = a.fmu.serializeFMUstate(a.fmu.getFMUstate())
        cont = a.run(MORE_STEPS, DT, out, before_step=feed)
    finally:
        a.free()
    b = Slave(smooth_unzipdir, smooth_md, name="b")
    try:
        b.fmu.setFMUstate(b.fmu.deSerializeFMUstate(data))
        b.time = SAVE_STEPS * DT
        again = b.run(MORE_STEPS, DT, out, before_step=feed)
    finally:
        b.free()
    assert np.array_equal(again, cont)
    # the last wheel (99.7 m behind) is on the recorded profile by now: it feels it
    f14 = cont[:, out.index("wheel[14].contact_force")]
    assert f14.max() - f14.min() > 20e3
