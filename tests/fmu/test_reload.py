"""1000 cycles of dlopen, fmi2Instantiate, 10 fmi2DoStep, fmi2FreeInstance and dlclose in one
process (reload.c): no crash, flat resident memory, and the library really unloads at each
dlclose (a Rust cdylib that registered a thread-local destructor would stay mapped). The same,
fewer cycles, on one long-lived worker thread, as in a master whose worker threads call the FMU."""

import json
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(__file__).resolve().parent / "reload.c"
WARMUP = 20
# 1 MB: a leak of even 1 kB a cycle shows over the cycles after the warm-up. Both are measured
# after malloc_trim with one malloc arena (reload.c): glibc's caching of freed memory is no leak.
MAX_GROWTH_KB = 1024


@pytest.fixture(scope="module")
def reload_exe(tmp_path_factory):
    exe = tmp_path_factory.mktemp("reload") / "reload"
    cc = subprocess.run(["cc", "-O1", "-Wall", "-o", str(exe), str(SOURCE), "-ldl", "-lpthread"], capture_output=True,
                        text=True)
    assert cc.returncode == 0, f"cc failed:\n{cc.stderr}"
    return exe


@pytest.mark.parametrize("where, cycles", [("main", 1000), ("thread", 200)])
def test_reload_cycles(reload_exe, unzipdir, where, cycles):
    p = subprocess.run([str(reload_exe), str(Path(unzipdir).resolve()), str(cycles), str(WARMUP), where],
                       capture_output=True, text=True)
    assert p.returncode == 0, f"reload exited with {p.returncode}:\n{p.stderr[-3000:]}"
    r = json.loads(p.stdout)
    assert r["cycles"] == cycles and r["warmup"] == WARMUP, r
    assert r["errors"] == 0, f"the FMU logged errors: {p.stderr[-3000:]}"
    assert r["messages"] >= cycles, f"the logger (loggingOn) received only {r['messages']} messages"
    assert r["mapped_after_dlclose"] == 0, (
        f"darts.so stayed mapped after dlclose in {r['mapped_after_dlclose']} of {cycles} cycles "
        f"(first after cycle {r['first_mapped_after_dlclose']}): the library does not unload"
    )
    for what, key in (("resident memory", "rss"), ("the heap in use", "heap")):
        before, after = r[f"{key}_after_warmup_kb"], r[f"{key}_end_kb"]
        assert after - before < MAX_GROWTH_KB, (
            f"{what} grew by {after - before} kB over {cycles - WARMUP} cycles ({before} kB after "
            f"{WARMUP}, {after} kB after {cycles}); {p.stderr.strip()[-2000:]}"
        )
