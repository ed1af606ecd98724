"""Initialization Mode by the letter of FMI 2.0 (sections 2.2.8 and 4.2.4): every variable under
ModelStructure/InitialUnknowns can be got there; its value is the static state for the parameters
and inputs set so far, computed when first asked for and again after a change;
fmi2ExitInitializationMode keeps it; and the declared `dependencies` tell the truth."""

import numpy as np
import pytest

from fmuutil import DT, NWHEELS, SCENARIOS, STATIC_FORCE_12, STATIC_FORCE_2, STOP, X0, Slave, assert_close


def initial_unknowns(md):
    """(variable, the names of its declared dependencies, or None for all knowns)."""
    unknowns = []
    for u in md.initialUnknowns:
        deps = None if u.dependencies is None else [d.name for d in u.dependencies]
        unknowns.append((u.variable, deps))
    return unknowns


def values(s, variables):
    """Every initial unknown's value, by name (Reals, Integers and Booleans)."""
    out = {}
    for v in variables:
        get = {"Real": s.fmu.getReal, "Integer": s.fmu.getInteger, "Boolean": s.fmu.getBoolean}[v.type]
        out[v.name] = get([v.valueReference])[0]
    return out


def in_initialization(unzipdir, md):
    s = Slave(unzipdir, md)
    s.fmu.setupExperiment(startTime=0.0, stopTime=STOP)
    s.fmu.enterInitializationMode()
    return s


def test_every_initial_unknown_is_listed_and_readable(unzipdir, md):
    unknowns = initial_unknowns(md)
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    assert {v.name for v, _ in unknowns} == {v.name for v in outputs}, "the outputs, all calculated"
    s = in_initialization(unzipdir, md)
    try:
        got = values(s, [v for v, _ in unknowns])
        # the static state of the Thalys (docs/model.md): at rest, at its starting position
        assert got["position"] == X0
        forces = np.array([got[f"wheel[{i}].contact_force"] for i in range(1, NWHEELS + 1)])
        assert_close(forces[:12], np.full(12, STATIC_FORCE_12), 1e-3, "static loads of wheels 1-12")
        assert_close(forces[12:], np.full(2, STATIC_FORCE_2), 1e-3, "static loads of wheels 13-14")
        assert all(got[f"wheel[{i}].in_contact"] for i in range(1, NWHEELS + 1))
        assert got["contact_loss_count"] == 0
        assert all(got[n] == 0.0 for n in got if "acceleration" in n), "at rest"
        s.fmu.exitInitializationMode()
        assert values(s, [v for v, _ in unknowns]) == got, "fmi2ExitInitializationMode keeps the values"
    finally:
        s.free()


def test_values_follow_the_parameters_and_inputs_set_so_far(unzipdir, md):
    """Read, change, read again: the same values as an instance that was only ever given the
    changed values, before and after exiting Initialization Mode."""
    # the wheels' displacements follow the irregularity under them; their static contact forces do
    # not (each bogie on its two primary springs, each car body on its two bogies: the loads are
    # set by statics alone), nor the rail under them, but for rounding
    names = ["wheel[1].displacement", "wheel[3].displacement", "wheel[8].displacement", "wheel[8].rail_deflection"]
    changes = [{"wheel[3].irregularity": 0.001}, {"irregularity.amplitude": 0.002}, {"irregularity.leading": -5e-4}]
    s = in_initialization(unzipdir, md)
    fresh = in_initialization(unzipdir, md)
    try:
        first = s.get(names)
        for change in changes:
            s.set(change)
            fresh.set(change)
        changed = s.get(names)
        assert np.all(np.abs(np.subtract(changed[:3], first[:3])) > 1e-4), "the inputs and the amplitude move the wheels"
        assert np.array_equal(changed, fresh.get(names))
        s.fmu.setInteger(s.vr(["track"]), [1])  # ballasted: a parameter rebuilds the model
        fresh.fmu.setInteger(fresh.vr(["track"]), [1])
        ballasted = s.get(names)
        assert np.all(ballasted != changed), "another track, another static state"
        for x in (s, fresh):
            x.fmu.exitInitializationMode()
        assert np.array_equal(s.get(names), ballasted)
        assert np.array_equal(fresh.get(names), ballasted), "no read in between: the same state"
        s.step(DT)
        fresh.step(DT)
        assert np.array_equal(s.get(names), fresh.get(names)), "and the same run"
    finally:
        s.free()
        fresh.free()


# a value for every known whose effect is checked: one instance each
PERTURBATIONS = {
    "track": ("Integer", 1),
    "contact": ("Integer", 2),
    "solver.time_step": ("Real", 0.001),
    "scenario": ("String", str(SCENARIOS / "smooth.toml")),
    "irregularity.amplitude": ("Real", 0.001),
    "irregularity.wavelength": ("Real", 25.0),
    "speed": ("Real", 60.0),
    "irregularity.leading": ("Real", 0.002),
    "wheel[5].irregularity": ("Real", 0.002),
}


def test_declared_dependencies_tell_the_truth(unzipdir, md):
    """Changing a known changes only the initial unknowns that declare it, and each declared one
    among those checked changes something."""
    unknowns = initial_unknowns(md)
    variables = [v for v, _ in unknowns]
    s = in_initialization(unzipdir, md)
    try:
        base = values(s, variables)
    finally:
        s.free()
    for known, (kind, value) in PERTURBATIONS.items():
        s = in_initialization(unzipdir, md)
        try:
            setter = {"Integer": s.fmu.setInteger, "Real": s.fmu.setReal, "String": s.fmu.setString}[kind]
            setter(s.vr([known]), [value])
            got = values(s, variables)
        finally:
            s.free()
        changed = {n for n in got if got[n] != base[n]}
        declared = {v.name for v, deps in unknowns if deps is None or known in deps}
        assert changed <= declared, (known, sorted(changed - declared))
        if any(deps is not None and known in deps for _, deps in unknowns):
            assert changed, f"{known} is declared but changes nothing"


def test_a_scenario_file_is_read_in_initialization_mode(unzipdir, md):
    """An initial unknown got after `scenario` is set is that file's static state; a broken file
    is an error there, not only at fmi2ExitInitializationMode."""
    s = in_initialization(unzipdir, md)
    try:
        s.fmu.setString(s.vr(["scenario"]), [str(SCENARIOS / "smooth.toml")])
        forces = s.get([f"wheel[{i}].contact_force" for i in range(1, NWHEELS + 1)])
        assert_close(forces[:12], np.full(12, STATIC_FORCE_12), 1e-3, "smooth rail: the static loads")
        assert s.get(["irregularity.amplitude"])[0] == 0.0, "the file's parameters are reported once read"
    finally:
        s.free()
    s = in_initialization(unzipdir, md)
    try:
        s.fmu.setString(s.vr(["scenario"]), ["no-such-file.toml"])
        with pytest.raises(Exception):
            s.get(["position"])
        assert "no-such-file.toml" in s.log.text()
    finally:
        s.free()


def serialized(s):
    state = s.fmu.getFMUstate()
    try:
        return bytes(s.fmu.serializeFMUstate(state))
    finally:
        s.fmu.freeFMUstate(state)


def test_a_refused_get_reads_no_value(unzipdir, md):
    """A getter whose later value reference is unknown is refused before any value is computed:
    the scenario file set is not read, the instance saves to the same bytes but for its state
    (now error)."""
    s = in_initialization(unzipdir, md)
    try:
        s.fmu.setString(s.vr(["scenario"]), [str(SCENARIOS / "smooth.toml")])
        before = serialized(s)
        with pytest.raises(Exception):
            s.fmu.getReal(s.vr(["wheel[1].contact_force"]) + [999999])
        assert "vr[1]: no Real variable has value reference 999999" in s.log.text()
        after = serialized(s)
        assert len(after) == len(before)
        differing = sum(a != b for a, b in zip(before, after))
        assert differing == 1, f"{differing} bytes differ: only the state machine's state may"
    finally:
        s.free()
