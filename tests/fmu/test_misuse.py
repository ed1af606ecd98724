"""Misuse: every function in every reachable state against the FMI 2.0 Co-Simulation state table
(section 4.2.4), bad value references and values, bad step arguments, NULL arguments through
ctypes, a wrong GUID or fmuType. Each error is fmi2Error with a logged message; it changes no
value and leaves the instance in the standard's error state (section 2.1.3), from which
fmi2SetFMUstate of a state saved before, or fmi2Reset, brings it back; a fresh instance still
works afterwards."""

import ctypes
from ctypes import POINTER, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

import numpy as np
import pytest
from fmpy.fmi2 import (
    fmi2CallbackFunctions,
    fmi2DoStepStatus,
    fmi2Discard,
    fmi2Error,
    fmi2LastSuccessfulTime,
    fmi2OK,
    fmi2PendingStatus,
    fmi2Terminated,
)

from fmuutil import DT, SCENARIOS, STOP, MessageLog, Slave, assert_close, expect_status, in_error, refused, wheel_names

INST, INIT, DONE, TERM, ERR = "instantiated", "initializationMode", "stepComplete", "terminated", "error"
ALL = {INST, INIT, DONE, TERM, ERR}
READ = {INIT, DONE, TERM, ERR}
WRITE = {INST, INIT, DONE}

# The standard's table (FMI 2.0.4, section 4.2.4), restricted to the states a synchronous FMU
# reaches: which functions may be called in which state.
ALLOWED = {
    "fmi2SetDebugLogging": ALL,
    "fmi2SetupExperiment": {INST},
    "fmi2EnterInitializationMode": {INST},
    "fmi2ExitInitializationMode": {INIT},
    "fmi2Terminate": {DONE},
    "fmi2Reset": ALL,
    "fmi2GetReal": READ,
    "fmi2GetInteger": READ,
    "fmi2GetBoolean": READ,
    "fmi2GetString": READ,
    "fmi2SetReal": WRITE,
    "fmi2SetInteger": WRITE,
    "fmi2SetBoolean": WRITE,
    "fmi2SetString": WRITE,
    "fmi2GetFMUstate": ALL,
    "fmi2SetFMUstate": ALL,
    "fmi2FreeFMUstate": ALL,
    "fmi2SerializedFMUstateSize": ALL,
    "fmi2DeSerializeFMUstate": ALL,
    "fmi2GetDirectionalDerivative": READ,
    "fmi2SetRealInputDerivatives": WRITE,
    "fmi2GetRealOutputDerivatives": {DONE, TERM, ERR},
    "fmi2DoStep": {DONE},
    "fmi2CancelStep": set(),  # only in stepInProgress, which a synchronous step never shows
    "fmi2GetStatus": {DONE, TERM},
    "fmi2GetRealStatus": {DONE, TERM},
    "fmi2GetIntegerStatus": {DONE, TERM},
    "fmi2GetBooleanStatus": {DONE, TERM},
    "fmi2GetStringStatus": {DONE, TERM},
}


@pytest.fixture(autouse=True)
def fresh_instance_still_works(unzipdir, md, ref_run):
    """After each test: a new instance runs the default case as before."""
    yield
    s = Slave(unzipdir, md, name="fresh")
    try:
        s.initialize(stop=STOP)
        rows = s.run(20, DT, wheel_names("contact_force"))
    finally:
        s.free()
    ref = np.array([ref_run[n][:21] for n in wheel_names("contact_force")]).T
    assert np.array_equal(rows, ref)


@pytest.fixture(scope="module")
def serialized(unzipdir, md):
    s = Slave(unzipdir, md)
    s.initialize(stop=STOP)
    s.step(DT)
    state = s.fmu.getFMUstate()
    data = s.fmu.serializeFMUstate(state)
    s.free()
    return data


def in_state(unzipdir, md, state):
    s = Slave(unzipdir, md, name=state)
    if state == INST:
        return s
    s.fmu.setupExperiment(startTime=0.0, stopTime=STOP)
    s.fmu.enterInitializationMode()
    if state == INIT:
        return s
    if state == ERR:
        s.fmu.setString(s.vr(["scenario"]), ["no-such-file.toml"])
        expect_status(s.fmu.exitInitializationMode)
        return s
    s.fmu.exitInitializationMode()
    s.step(DT)
    if state == TERM:
        s.fmu.terminate()
    return s


def calls(s, serialized):
    f, vr = s.fmu, s.vr
    speed, amp = vr(["speed"]), vr(["irregularity.amplitude"])

    def set_state():
        st = f.getFMUstate()
        f.setFMUstate(st)

    def free_state():
        st = f.getFMUstate()
        f.freeFMUstate(st)

    return {
        "fmi2SetDebugLogging": lambda: f.setDebugLogging(True, ["logSolver"]),
        "fmi2SetupExperiment": lambda: f.setupExperiment(startTime=0.0, stopTime=STOP),
        "fmi2EnterInitializationMode": f.enterInitializationMode,
        "fmi2ExitInitializationMode": f.exitInitializationMode,
        "fmi2Terminate": f.terminate,
        "fmi2Reset": f.reset,
        "fmi2GetReal": lambda: f.getReal(amp),
        "fmi2GetInteger": lambda: f.getInteger(vr(["track"])),
        "fmi2GetBoolean": lambda: f.getBoolean(vr(["wheel[1].in_contact"])),
        "fmi2GetString": lambda: f.getString(vr(["scenario"])),
        "fmi2SetReal": lambda: f.setReal(speed, [80.0]),
        "fmi2SetInteger": lambda: f.setInteger(vr(["track"]), [2]),
        "fmi2SetBoolean": lambda: f.setBoolean(vr(["wheel[1].in_contact"]), [True]),
        "fmi2SetString": lambda: f.setString(vr(["scenario"]), ["scenario.toml"]),
        "fmi2GetFMUstate": f.getFMUstate,
        "fmi2SetFMUstate": set_state,
        "fmi2FreeFMUstate": free_state,
        "fmi2SerializedFMUstateSize": lambda: f.serializeFMUstate(f.getFMUstate()),
        "fmi2DeSerializeFMUstate": lambda: f.deSerializeFMUstate(serialized),
        "fmi2GetDirectionalDerivative": lambda: f.getDirectionalDerivative(vr(["position"]), speed, [1.0]),
        "fmi2SetRealInputDerivatives": lambda: f.setRealInputDerivatives(speed, [1], [0.0]),
        "fmi2GetRealOutputDerivatives": lambda: f.getRealOutputDerivatives(vr(["position"]), [1]),
        "fmi2DoStep": lambda: f.doStep(currentCommunicationPoint=s.time, communicationStepSize=DT),
        "fmi2CancelStep": f.cancelStep,
        "fmi2GetStatus": lambda: f.getStatus(fmi2DoStepStatus),
        "fmi2GetRealStatus": lambda: f.getRealStatus(fmi2LastSuccessfulTime),
        "fmi2GetIntegerStatus": lambda: f.getIntegerStatus(fmi2DoStepStatus),
        "fmi2GetBooleanStatus": lambda: f.getBooleanStatus(fmi2Terminated),
        "fmi2GetStringStatus": lambda: f.getStringStatus(fmi2DoStepStatus),
    }




@pytest.mark.parametrize("state", [INST, INIT, DONE, TERM, ERR])
def test_every_function_in_every_state(unzipdir, md, serialized, state):
    assert len(ALLOWED) == 29  # the 34 functions but the 5 without an instance
    for name, allowed in ALLOWED.items():
        s = in_state(unzipdir, md, state)
        try:
            call = calls(s, serialized)[name]
            n = len(s.log.messages)
            if state in allowed:
                try:
                    call()
                except Exception as e:  # some fail for other reasons (no derivatives, fixed parameter...)
                    assert "must not be called" not in s.log.text(n), (name, state, s.log.text(n))
                    assert getattr(e, "status", None) in (fmi2Discard, fmi2Error), (name, state, e)
                    if e.status == fmi2Error:
                        assert s.log.errors(n), (name, state, "an error without a message")
            else:
                e = expect_status(call)
                assert e.function == name or name == "fmi2SerializedFMUstateSize", (e.function, name)
                errors = s.log.errors(n)
                assert errors, (name, state)
                assert errors[0][2] == "logStatusError" and errors[0][0] == state
                assert f"{name} must not be called in state {state}" in errors[0][3], errors[0][3]
                in_error(s)
        finally:
            s.free()


def test_bad_value_references(unzipdir, md):
    cases = [
        (lambda f, s: f.getReal([99999]), "no Real variable has value reference 99999"),
        (lambda f, s: f.getReal([10]), "no Real variable has value reference 10"),
        (lambda f, s: f.getReal(s.vr(["wheel[1].in_contact"])), "no Real variable has value reference 1004"),
        (lambda f, s: f.getInteger(s.vr(["speed"])), "no Integer variable has value reference 6"),
        (lambda f, s: f.getBoolean([1001]), "no Boolean variable has value reference 1001"),
        (lambda f, s: f.getString([0]), "no String variable has value reference 0"),
        (lambda f, s: f.getReal([1140]), "no Real variable has value reference 1140"),  # wheel 15
        (lambda f, s: f.setReal([123456], [1.0]), "no Real variable has value reference 123456"),
        (lambda f, s: f.setReal(s.vr(["position"]), [1.0]), "only inputs and parameters can be set"),
        # one bad reference in a list: nothing is set
        (lambda f, s: f.setReal(s.vr(["speed"]) + [99999], [60.0, 1.0]), "value reference 99999"),
    ]
    for call, message in cases:
        s = in_state(unzipdir, md, DONE)
        try:
            refused(s, lambda: call(s.fmu, s), message)
            assert s.get(["speed"])[0] == 90.0
            s.step(DT)
        finally:
            s.free()


@pytest.mark.parametrize(
    "name, value, message",
    [
        ("speed", float("nan"), "NaN is not a finite Real"),
        ("speed", float("inf"), "inf is not a finite Real"),
        ("speed", float("-inf"), "-inf is not a finite Real"),
        ("speed", -1.0, "-1 is outside [0, 200]"),
        ("speed", 250.0, "250 is outside [0, 200]"),
        ("wheel[3].irregularity", 0.5, "0.5 is outside [-0.1, 0.1]"),
        ("irregularity.leading", float("nan"), "NaN is not a finite Real"),
        ("irregularity.amplitude", -0.001, "-0.001 is outside [0, 0.1]"),
    ],
)
def test_bad_real_values(unzipdir, md, ref_run, name, value, message):
    """Refused before anything changes: back from state error, the run goes on exactly as the
    default one."""
    s = in_state(unzipdir, md, DONE)
    try:
        before = s.get([name])[0]
        refused(s, lambda: s.set({name: value}), f"variable `{name}`", message)
        assert s.get([name])[0] == before
        rows = s.run(10, DT, ["wheel[8].contact_force"])
        assert np.array_equal(rows[:, 0], ref_run["wheel[8].contact_force"][1:12])
    finally:
        s.free()


def test_bad_values_before_initialization(unzipdir, md):
    for call, name, message in [
        (lambda s: s.fmu.setInteger(s.vr(["track"]), [9]), "track", "9 is not an item of enumeration `TrackType`"),
        (lambda s: s.fmu.setInteger(s.vr(["contact"]), [0]), "contact", "0 is not an item of enumeration `Cont"),
        (lambda s: s.set({"solver.time_step": 0.0}), "solver.time_step", "0 is outside [0.000001, 0.1]"),
        (lambda s: s.set({"irregularity.wavelength": 7.0}), "irregularity.wavelength", "must divide the ring"),
    ]:
        s = in_state(unzipdir, md, INIT)
        try:
            def get():
                return s.fmu.getInteger(s.vr([name])) if name in ("track", "contact") else list(s.get([name]))

            before = get()
            refused(s, lambda: call(s), message)
            assert get() == before
            s.fmu.exitInitializationMode()
            s.step(DT)
        finally:
            s.free()


def test_bad_step_arguments(unzipdir, md, ref_run):
    for t, h, message in [
        (0.0, DT, "currentCommunicationPoint 0 differs from the FMU's time 0.0015"),
        (DT, 0.0, "communicationStepSize 0 must be finite and positive"),
        (DT, -DT, "must be finite and positive"),
        (DT, float("nan"), "must be finite and positive"),
        (float("nan"), DT, "currentCommunicationPoint NaN"),
        (DT, 3.0, "goes beyond stopTime 2.4"),
    ]:
        s = in_state(unzipdir, md, DONE)  # at t = DT
        try:
            refused(s, lambda: s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h), message)
            # nothing moved: the next step is the default run's second one
            s.step(DT)
            assert s.get(["wheel[8].contact_force"])[0] == ref_run["wheel[8].contact_force"][2]
            assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(2 * DT)
        finally:
            s.free()
    s = Slave(unzipdir, md)
    try:
        n = len(s.log.messages)
        expect_status(lambda: s.fmu.setupExperiment(startTime=1.0, stopTime=0.5))
        assert "startTime 1 must be finite and stopTime 0.5 finite and >= startTime" in s.log.text(n)
        s.fmu.reset()
        s.initialize(stop=STOP)
    finally:
        s.free()


def test_status_inquiries_and_debug_logging(unzipdir, md):
    s = Slave(unzipdir, md, name="logged", logging_on=False)
    try:
        s.initialize(stop=STOP)
        assert not [m for m in s.log.messages if m[2] == "logSolver"]
        refused(s, lambda: s.fmu.setDebugLogging(True, ["logNoSuchCategory"]),
                "unknown log category `logNoSuchCategory`", "logSolver")
        s.fmu.setDebugLogging(True, ["logSolver"])
        s.step(DT)
        solver = [m for m in s.log.messages if m[2] == "logSolver"]
        assert solver and "1 internal steps" in solver[-1][3] and solver[-1][1] == fmi2OK
        assert solver[-1][3].startswith("fmi2DoStep: "), "a model's message names the function"
        assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(DT)
        assert s.fmu.getBooleanStatus(fmi2Terminated) == 0
        for kind in (fmi2DoStepStatus, fmi2PendingStatus):
            expect_status(lambda: s.fmu.getStatus(kind), status=fmi2Discard)
        n = len(s.log.messages)
        s.fmu.setDebugLogging(False, [])
        s.step(DT)
        assert not [m for m in s.log.messages[n:] if m[2] == "logSolver"]
        # every message so far came through the "%s" format, never as a format itself
        assert s.log.formats == {"%s"}
        assert {m[0] for m in s.log.messages} == {"logged"}
    finally:
        s.free()
    on = Slave(unzipdir, md, name="on", logging_on=True)
    try:
        on.initialize(stop=STOP)
        assert "initialized: ers-rigid track, hertz contact" in on.log.text()
    finally:
        on.free()


def test_reset_and_terminate(unzipdir, md, ref_run):
    s = in_state(unzipdir, md, TERM)
    try:
        assert s.get(["position"])[0] == pytest.approx(120.0 + 90.0 * DT)  # readable after terminate
        s.fmu.reset()
        s.initialize(stop=STOP)
        rows = s.run(5, DT, ["wheel[8].contact_force"])
        assert np.array_equal(rows[:, 0], ref_run["wheel[8].contact_force"][:6])
    finally:
        s.free()


# ---- the C interface directly: NULL arguments, GUID, fmuType ------------------------------------


@pytest.fixture(scope="module")
def lib(unzipdir):
    so = ctypes.CDLL(str(unzipdir / "binaries" / "linux64" / "darts.so"))
    so.fmi2Instantiate.restype = c_void_p
    so.fmi2Instantiate.argtypes = [c_char_p, c_int, c_char_p, c_char_p, POINTER(fmi2CallbackFunctions), c_int, c_int]
    so.fmi2FreeInstance.argtypes = [c_void_p]
    so.fmi2FreeInstance.restype = None
    so.fmi2GetReal.argtypes = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]
    so.fmi2SetReal.argtypes = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]
    so.fmi2SetString.argtypes = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_char_p)]
    so.fmi2DoStep.argtypes = [c_void_p, c_double, c_double, c_int]
    so.fmi2SetupExperiment.argtypes = [c_void_p, c_int, c_double, c_double, c_int, c_double]
    for name in ("fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset"):
        getattr(so, name).argtypes = [c_void_p]
    so.fmi2GetFMUstate.argtypes = [c_void_p, POINTER(c_void_p)]
    so.fmi2SetFMUstate.argtypes = [c_void_p, c_void_p]
    so.fmi2FreeFMUstate.argtypes = [c_void_p, POINTER(c_void_p)]
    so.fmi2SerializedFMUstateSize.argtypes = [c_void_p, c_void_p, POINTER(c_size_t)]
    so.fmi2SetDebugLogging.argtypes = [c_void_p, c_int, c_size_t, POINTER(c_char_p)]
    so.fmi2GetRealStatus.argtypes = [c_void_p, c_int, POINTER(c_double)]
    so.fmi2GetTypesPlatform.restype = c_char_p
    so.fmi2GetVersion.restype = c_char_p
    return so


def resources(unzipdir):
    return (unzipdir / "resources").as_uri().encode()


def test_versions(lib):
    assert lib.fmi2GetTypesPlatform() == b"default"
    assert lib.fmi2GetVersion() == b"2.0"


def test_instantiate_refusals(lib, unzipdir, md, smooth_md):
    log = MessageLog()
    guid, res = md.guid.encode(), resources(unzipdir)
    cases = [
        (dict(name=None), "instanceName is NULL"),
        (dict(guid=b"{00000000-0000-0000-0000-000000000000}"), "wrong GUID {00000000-0000-0000-0000-000000000000}"),
        (dict(guid=None), "fmuGUID is NULL"),
        (dict(fmu_type=0), "fmuType 0 is not supported: this FMU is Co-Simulation only"),
        (dict(fmu_type=7), "fmuType 7 is not supported"),
        # without resources the FMU is the default scenario's: the smooth FMU's GUID does not match
        (dict(res=None, guid=smooth_md.guid.encode()), "wrong GUID"),
    ]
    for change, message in cases:
        a = dict(name=b"bad", fmu_type=1, guid=guid, res=res)
        a.update(change)
        n = len(log.messages)
        c = lib.fmi2Instantiate(a["name"], a["fmu_type"], a["guid"], a["res"], ctypes.byref(log.callbacks), 0, 0)
        assert c is None, change
        errors = log.errors(n)
        assert errors and message in errors[0][3], (change, log.text(n))
        assert errors[0][3].startswith("fmi2Instantiate: ")
    # no callbacks at all, or no logger in them: NULL, and nothing to log through
    assert lib.fmi2Instantiate(b"x", 1, guid, res, None, 0, 0) is None
    assert lib.fmi2Instantiate(b"x", 1, guid, res, ctypes.byref(fmi2CallbackFunctions()), 0, 0) is None
    # the default FMU without resources is the default scenario: it instantiates
    c = lib.fmi2Instantiate(b"nores", 1, guid, None, ctypes.byref(log.callbacks), 0, 0)
    assert c is not None
    lib.fmi2FreeInstance(c)


def test_null_arguments(lib, unzipdir, md):
    log = MessageLog()
    vr = (c_uint * 1)(md.modelVariables[8].valueReference)  # position
    assert md.modelVariables[8].name == "position"
    value = (c_double * 1)()

    def initialized():
        c = lib.fmi2Instantiate(b"nulls", 1, md.guid.encode(), resources(unzipdir), ctypes.byref(log.callbacks), 0, 0)
        assert c is not None
        assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, STOP) == fmi2OK
        assert lib.fmi2EnterInitializationMode(c) == fmi2OK
        assert lib.fmi2ExitInitializationMode(c) == fmi2OK
        return c

    cases = [
        (lambda c: lib.fmi2GetReal(c, None, 1, value), "argument vr[] is NULL (n = 1)"),
        (lambda c: lib.fmi2GetReal(c, vr, 1, None), "argument value[] is NULL (n = 1)"),
        (lambda c: lib.fmi2SetReal(c, None, 1, value), "argument vr[] is NULL"),
        (lambda c: lib.fmi2SetString(c, (c_uint * 1)(3), 1, (c_char_p * 1)(None)), "argument value[0] is NULL"),
        (lambda c: lib.fmi2GetFMUstate(c, None), "argument FMUstate is NULL"),
        (lambda c: lib.fmi2SetFMUstate(c, None), "argument FMUstate is NULL"),
        (lambda c: lib.fmi2SerializedFMUstateSize(c, None, None), "argument size is NULL"),
        (lambda c: lib.fmi2SetDebugLogging(c, 1, 2, None), "argument categories[] is NULL"),
        (lambda c: lib.fmi2GetRealStatus(c, fmi2LastSuccessfulTime, None), "argument value is NULL"),
    ]
    for call, message in cases:
        c = initialized()
        try:
            saved = c_void_p()
            assert lib.fmi2GetFMUstate(c, ctypes.byref(saved)) == fmi2OK
            n = len(log.messages)
            assert call(c) == fmi2Error, message
            assert message in log.text(n), (message, log.text(n))
            assert lib.fmi2DoStep(c, 0.0, DT, 1) == fmi2Error, "in state error"
            assert "fmi2DoStep must not be called in state error" in log.text(n)
            assert lib.fmi2SetFMUstate(c, saved) == fmi2OK
            assert lib.fmi2FreeFMUstate(c, ctypes.byref(saved)) == fmi2OK
            assert lib.fmi2DoStep(c, 0.0, DT, 1) == fmi2OK, "back from state error"
        finally:
            lib.fmi2FreeInstance(c)
    c = initialized()
    try:
        # zero-length arrays may be NULL; a NULL FMUstate pointer to free is ignored
        assert lib.fmi2GetReal(c, None, 0, None) == fmi2OK
        assert lib.fmi2FreeFMUstate(c, None) == fmi2OK
        assert lib.fmi2DoStep(c, 0.0, DT, 1) == fmi2OK
        assert lib.fmi2GetReal(c, vr, 1, value) == fmi2OK
        assert value[0] == pytest.approx(120.0 + 90.0 * DT)
    finally:
        lib.fmi2FreeInstance(c)
    # no instance, or one already freed: fmi2Error, nothing to log with, nothing read
    for gone in (None, c):
        n = len(log.messages)
        assert lib.fmi2DoStep(gone, 0.0, DT, 1) == fmi2Error
        assert lib.fmi2GetReal(gone, vr, 1, value) == fmi2Error
        assert lib.fmi2SetupExperiment(gone, 0, 0.0, 0.0, 0, 0.0) == fmi2Error
        assert lib.fmi2Terminate(gone) == fmi2Error
        assert lib.fmi2Reset(gone) == fmi2Error
        lib.fmi2FreeInstance(gone)
        assert len(log.messages) == n


def test_scenario_failure_puts_the_instance_in_error(unzipdir, md):
    s = in_state(unzipdir, md, ERR)
    try:
        assert "no-such-file.toml" in s.log.text()
        assert s.get(["speed"])[0] == 90.0  # values can still be read for debugging
        s.fmu.reset()
        s.initialize(stop=STOP)
        s.step(DT)
    finally:
        s.free()


def test_other_scenario_files(unzipdir, md):
    """A scenario file of another train fails initialization with a message; so does a broken one."""
    for path, message in [
        (SCENARIOS / "conventional.toml", "describes 8 wheels and 2 car bodies"),
        (SCENARIOS / "smooth.toml", None),  # same train: fine
    ]:
        s = Slave(unzipdir, md)
        try:
            s.fmu.enterInitializationMode()
            s.fmu.setString(s.vr(["scenario"]), [str(path)])
            if message:
                expect_status(s.fmu.exitInitializationMode)
                assert message in s.log.text()
            else:
                s.fmu.exitInitializationMode()
                s.step(DT)
                assert_close(s.get(["position"]), [120.0 + 90.0 * DT], 1e-15, "position")
        finally:
            s.free()
