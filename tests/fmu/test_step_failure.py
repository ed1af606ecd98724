"""What the FMU does with a step it cannot complete (fmi2Discard, FMI 2.0 section 4.2.2) and with an
input it has to clip (fmi2Warning), through the C functions as a master calls them."""

import numpy as np
from fmpy.fmi1 import FMICallException

from fmpy.fmi2 import fmi2Discard, fmi2LastSuccessfulTime, fmi2OK, fmi2Terminated, fmi2Warning

from fmuutil import DT, Slave, expect_status, wheel_names


def do_step(s, h):
    """fmi2DoStep from the FMU's time; returns its status (fmpy raises for discards and errors)."""
    try:
        return s.fmu.fmi2DoStep(s.fmu.component, s.time, h, 1)
    except FMICallException as e:
        return e.status


def test_a_step_too_long_for_one_call_is_discarded_and_the_master_can_go_on(unzipdir, md):
    """2000 s in one call would be 1.3 million internal steps of 1.5 ms: refused before any work;
    the master rolls back and takes shorter steps, and the run is the one it would have been."""
    names = wheel_names("contact_force") + ["position"]
    plain = Slave(unzipdir, md)
    s = Slave(unzipdir, md)
    try:
        for x in (plain, s):
            x.initialize()
        plain.run(10, DT, names)
        s.run(5, DT, names)
        before = s.get(names)
        saved = s.fmu.getFMUstate()
        n = len(s.log.messages)
        assert do_step(s, 2000.0) == fmi2Discard
        assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == s.time, "nothing was done"
        assert np.array_equal(s.get(names), before), "the outputs of the last successful time"
        assert s.fmu.getBooleanStatus(fmi2Terminated) == 0
        discards = [m for m in s.log.messages[n:] if m[1] == fmi2Discard]
        assert discards and discards[0][2] == "logStatusDiscard", s.log.text(n)
        assert "more than the 1000000 one call takes" in discards[0][3], discards[0][3]
        expect_status(lambda: s.fmu.doStep(currentCommunicationPoint=s.time, communicationStepSize=DT))
        assert "fmi2DoStep must not be called in state stepFailed" in s.log.text(n)
        s.fmu.setFMUstate(saved)
        s.fmu.freeFMUstate(saved)
        rows = s.run(5, DT, names)
        assert np.array_equal(rows[-1], plain.get(names)), "rolled back, the run goes on unchanged"
        assert do_step(s, 2000.0) == fmi2Discard
        s.fmu.terminate()  # or the master ends there
    finally:
        plain.free()
        s.free()


def test_inputs_extrapolated_beyond_their_range_are_clipped_with_a_warning(unzipdir, md):
    s = Slave(unzipdir, md)  # logging off: the warning is logged all the same
    try:
        s.initialize(inputs={"irregularity.leading": 0.09})
        n = len(s.log.messages)
        s.fmu.setRealInputDerivatives(s.vr(["irregularity.leading", "speed"]), [1, 1], [10.0, 1e6])
        assert do_step(s, DT) == fmi2Warning
        s.time += DT
        warnings = [m for m in s.log.messages[n:] if m[1] == fmi2Warning]
        assert [m[2] for m in warnings] == ["logStatusWarning"] * 2, s.log.text(n)
        text = "\n".join(m[3] for m in warnings)
        assert "fmi2DoStep: speed extrapolated with its derivative to 1590 m/s" in text, text
        assert "clipped to 200 m/s" in text, text
        assert "irregularity.leading extrapolated with its derivative to 0.105 m" in text, text
        assert s.get(["irregularity.leading", "speed"]).tolist() == [0.1, 200.0], "the clipped values"
        assert do_step(s, DT) == fmi2OK, "the derivatives held for that step only"
    finally:
        s.free()
