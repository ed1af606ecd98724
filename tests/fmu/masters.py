"""Runs an FMU in one of three co-simulation masters, each in its own way, in a child process:

- fmpy (`simulate_fmu`): sets the start values in Instantiated (fmi2SetupExperiment with the stop
  time first), steps with fmi2DoStep and records the outputs after every step;
- libcosim (libcosimpy): a fixed-step execution (times in integer nanoseconds), start values as
  "initial values" by value reference, a time-series observer per output; libcosim itself decides
  when to initialize (at the first step) and reads the observed outputs in Initialization Mode;
- Ecos (ecospy): a simulation structure with the FMU as an instance and the start values as a
  named parameter set, applied by `init`; values are read by "instance::variable" identifiers.

A master that cannot even load (libcosim aborts the whole process with std::terminate on a model
error) must not take the test session down, hence the child process:

    python masters.py MASTER FMU SPEC.json OUT.npz

SPEC: {"start_values": {name: value}, "steps": N, "dt": seconds, "outputs": [Real outputs]}.
OUT: `time` (N + 1 communication points, the first the start) and `rows` ((N + 1) x outputs). The
child sets nothing in the FMI trace: DARTS_FMI_TRACE (fmi_trace.c) is inherited from the parent.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
MASTERS = ("fmpy", "libcosim", "ecos")
INSTANCE = "darts"
TBB_HINT = (
    "Ecos (ecospy) needs the Debian package libtbb12 at run time (libtbb.so.12): "
    "apt-get update && apt-get install -y libtbb12 (tests/run installs it when run as root)"
)


class MasterFailed(AssertionError):
    """A master's child process failed; the message carries the end of its output."""


# ---------------------------------------------------------------------------------------------
# the parent's side


def run_master(master, fmu, start_values, steps, dt, outputs, workdir, trace=None, timeout=None):
    """Runs `fmu` in `master` in a child process; returns (time, rows). `trace`: a file for the
    FMI call trace of a traced FMU (see traced_fmu)."""
    assert master in MASTERS, master
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    spec = workdir / f"{master}.json"
    out = workdir / f"{master}.npz"
    spec.write_text(json.dumps({"start_values": start_values, "steps": steps, "dt": dt, "outputs": outputs}))
    env = dict(os.environ)
    env.pop("DARTS_FMI_TRACE", None)
    # libcosim and Ecos unpack the FMU under the temporary folder; one that aborts leaves it there
    env["TMPDIR"] = str(workdir)
    if trace is not None:
        env["DARTS_FMI_TRACE"] = str(trace)
        Path(trace).unlink(missing_ok=True)
    p = subprocess.run(
        [sys.executable, str(Path(__file__)), master, str(Path(fmu).resolve()), str(spec), str(out)],
        capture_output=True, text=True, env=env, cwd=workdir, timeout=timeout,
    )
    if p.returncode != 0 or not out.exists():
        text = (p.stdout + p.stderr).strip().splitlines()
        # libcosim's own log is long: its errors and the last lines are what matter
        errors = [line for line in text if "[error]" in line or "what()" in line or "Error" in line][-6:]
        rest = [line for line in text[-8:] if line not in errors]
        tail = "\n".join(errors + (["..."] if errors and rest else []) + rest)
        raise MasterFailed(f"{master} failed (exit status {p.returncode}) on {Path(fmu).name}:\n{tail}")
    data = np.load(out)
    return data["time"], data["rows"]


def compile_trace_library(out):
    """Builds fmi_trace.c into `out` (a shared library) with the system's cc."""
    subprocess.run(
        ["cc", "-shared", "-fPIC", "-O1", "-Wall", "-o", str(out), str(HERE / "fmi_trace.c"), "-ldl", "-lpthread"],
        check=True, capture_output=True, text=True,
    )


def traced_fmu(fmu, out, library):
    """A copy of `fmu` whose binaries/linux64/darts.so is the trace library `library`, with the
    real one beside it as darts_real.so."""
    name = "binaries/linux64/darts.so"
    with zipfile.ZipFile(fmu) as zi, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as zo:
        assert name in zi.namelist(), f"{fmu} has no {name}"
        for item in zi.infolist():
            data = zi.read(item.filename)
            if item.filename == name:
                zo.writestr("binaries/linux64/darts_real.so", data)
                data = Path(library).read_bytes()
            zo.writestr(item, data)
    return out


def read_trace(path):
    """The FMI calls of a trace file, in order (dicts: f, c, s and the arguments)."""
    return [json.loads(line) for line in Path(path).read_text().splitlines() if line.strip()]


# ---------------------------------------------------------------------------------------------
# the child's side: one function per master, each (fmu, spec) -> (time, rows)


def _fmpy(fmu, spec):
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(fmu)
    reals = {v.name for v in md.modelVariables if v.type == "Real"}
    missing = [n for n in spec["outputs"] if n not in reals]
    if missing:
        raise SystemExit(f"no Real outputs {missing} in the FMU")
    steps, dt = spec["steps"], spec["dt"]
    res = simulate_fmu(
        fmu,
        start_values=spec["start_values"],
        stop_time=steps * dt,
        output_interval=dt,
        output=spec["outputs"],
        validate=True,
    )
    return res["time"], np.array([res[n] for n in spec["outputs"]]).T


def _libcosim(fmu, spec):
    from ctypes import POINTER, c_double, c_int, c_int64, c_size_t, c_uint32

    from libcosimpy._internal import libcosimc, wrap_function
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    steps, dt = spec["steps"], spec["dt"]
    dt_ns = round(dt * 1e9)
    if abs(dt_ns * 1e-9 - dt) > 1e-15:
        raise SystemExit(f"libcosim counts time in nanoseconds: {dt} s is not a whole number of them")
    execution = CosimExecution.from_step_size(step_size=dt_ns)
    slave = CosimLocalSlave(fmu_path=str(fmu), instance_name=INSTANCE)
    index = execution.add_local_slave(local_slave=slave)
    if index < 0:
        raise SystemExit(f"libcosim could not add {fmu}")
    variables = {v.name.decode(): v for v in execution.slave_variables(index)}
    setters = {
        CosimVariableType.REAL.value: execution.real_initial_value,
        CosimVariableType.INTEGER.value: execution.integer_initial_value,
        CosimVariableType.BOOLEAN.value: execution.boolean_initial_value,
        CosimVariableType.STRING.value: execution.string_initial_value,
    }
    for name, value in spec["start_values"].items():
        if name not in variables:
            # libcosim drops the variables of types it does not know (Enumeration)
            raise SystemExit(f"libcosim does not expose `{name}` (it knows {len(variables)} variables)")
        v = variables[name]
        if not setters[v.type](index, v.reference, value):
            raise SystemExit(f"libcosim refused the initial value {value!r} of `{name}`")

    observer = CosimObserver.create_time_series()
    execution.add_observer(observer=observer)
    refs = []
    for name in spec["outputs"]:
        v = variables[name]
        if v.type != CosimVariableType.REAL.value:
            raise SystemExit(f"`{name}` is no Real")
        observer.start_time_series(index, v.reference, CosimVariableType.REAL)
        refs.append(v.reference)
    if not execution.step(steps):
        from libcosimpy._internal import get_last_error_message

        raise SystemExit(f"libcosim's step failed: {get_last_error_message()}")

    # libcosimpy's time_series_real_samples trims its answer by the number of step numbers equal
    # to 0, which drops a sample once step 0 is among them: the C function is called directly.
    samples = wrap_function(
        lib=libcosimc(),
        funcname="cosim_observer_slave_get_real_samples",
        argtypes=[POINTER(CosimObserver), c_int, c_uint32, c_int64, c_size_t,
                  POINTER(c_double), POINTER(c_int64), POINTER(c_int64)],
        restype=c_int64,
    )
    n = steps + 1
    rows, time = np.empty((n, len(refs))), None
    for j, ref in enumerate(refs):
        values, step_numbers, times = (c_double * n)(), (c_int64 * n)(), (c_int64 * n)()
        got = samples(observer.ptr(), index, ref, 0, n, values, step_numbers, times)
        if got != n or list(step_numbers) != list(range(n)):
            raise SystemExit(f"libcosim's observer gave {got} samples of `{spec['outputs'][j]}`, steps "
                             f"{list(step_numbers)[:5]}..., expected steps 0..{steps}")
        rows[:, j] = values
        t = np.array(times, dtype=np.int64)
        if time is None:
            time = t
        elif not np.array_equal(time, t):
            raise SystemExit("libcosim's observer gave different time points for different outputs")
    return time * 1e-9, rows


def _ecos(fmu, spec):
    try:
        from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure
    except OSError as e:
        if "libtbb" in str(e):
            raise SystemExit(f"{TBB_HINT}\n({e})")
        raise

    EcosLib.set_log_level("warn")
    steps, dt = spec["steps"], spec["dt"]
    ident = lambda name: f"{INSTANCE}::{name}"  # noqa: E731
    structure = EcosSimulationStructure()
    structure.add_model(INSTANCE, str(fmu))
    parameters = {ident(k): v for k, v in spec["start_values"].items()}
    if parameters:
        structure.add_parameter_set("start", parameters)
    sim = EcosSimulation(structure=structure, step_size=dt)
    if not sim.init(0, "start" if parameters else None):
        raise SystemExit(f"Ecos could not initialize: {EcosLib.get_last_error()}")
    # Ecos only warns about a parameter it cannot find (an Enumeration, say): each one is read back
    getters = {float: sim.get_real, int: sim.get_integer, bool: sim.get_bool, str: sim.get_string}
    for name, value in spec["start_values"].items():
        try:
            got = getters[type(value)](ident(name))
        except Exception as e:
            raise SystemExit(f"Ecos did not set `{name}`: {e}")
        if got != value:
            raise SystemExit(f"Ecos set `{name}` to {got!r}, not {value!r}")
    names = [ident(n) for n in spec["outputs"]]
    time, rows = [sim.get_time()], [[sim.get_real(n) for n in names]]
    for _ in range(steps):
        time.append(sim.step(1))
        rows.append([sim.get_real(n) for n in names])
    sim.terminate()
    sim.free()
    structure.free()
    return np.array(time), np.array(rows)


def main(argv):
    master, fmu, spec_path, out = argv
    spec = json.loads(Path(spec_path).read_text())
    time, rows = {"fmpy": _fmpy, "libcosim": _libcosim, "ecos": _ecos}[master](fmu, spec)
    np.savez(out, time=np.asarray(time, float), rows=np.asarray(rows, float))


if __name__ == "__main__":
    main(sys.argv[1:])
