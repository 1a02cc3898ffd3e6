"""Section 1b: aab against fmpy on a third-party FMU: PyRotor, exported by pythonfmu3 from the
master tests' `tests/master_support/pyrotor.py` (a rigid rotor on a fixed bearing, 10 Python
substeps per 10 µs step); per step = the difference of a long and a short run, so start-up drops
out."""

from __future__ import annotations

import shutil
import subprocess

from .doc import Doc
from .fmt import s_, tri, us
from .results import Results
from .single import TOOLS


def measure(b) -> None:
    d = b.W / "py"
    if not b.dry_run:
        d.mkdir(parents=True, exist_ok=True)
        shutil.copy(b.root / "tests/master_support/pyrotor.py", d)
    b.run([b.py, "-m", "pythonfmu3", "build", "-f", "pyrotor.py", "-d", d], cwd=d, stdout=subprocess.DEVNULL)
    fmu = str(d / "PyRotor.fmu")
    for stop in ("0.2", "0.02"):
        b.hf(f"aab_pyrotor_{stop}", b.fmpy_runs, [b.aab, "simulate", "--fmu", f"R={fmu}", "--stop-time", stop,
                                                   "--step", "1e-5", "--quiet"])
        b.hf(f"fmpy_pyrotor_{stop}", b.fmpy_runs, [b.py, TOOLS / "fmpy_run.py", fmu, "1e-5", stop])


def report(r: Results, d: Doc) -> None:
    if not r.has("aab_pyrotor_0.2.json"):
        return
    P, hf = d.P, r.hf
    P("## aab against fmpy on a third-party FMU")
    P("")
    P("PyRotor.fmu, exported by pythonfmu3 from `tests/master_support/pyrotor.py` (FMI 3.0")
    P("Co-Simulation: a rigid rotor on a fixed bearing, penalty contact, 10 Python substeps per")
    P("step), 10 µs step, every output recorded in memory. Per step = (fastest run to 0.2 s −")
    P("fastest run to 0.02 s) / 18000 steps, so both tools' start-up (each embeds a Python interpreter")
    P("for the FMU) drops out.")
    P("")
    P("| tool | whole process, 0.2 s | whole process, 0.02 s | per step |")
    P("| --- | ---: | ---: | ---: |")
    py_per = {}
    for tool in ["aab", "fmpy"]:
        lo, sh = hf(f"{tool}_pyrotor_0.2"), hf(f"{tool}_pyrotor_0.02")
        py_per[tool] = (lo[1] - sh[1]) / 18000
        P(f"| {tool} | {tri(*lo, f=s_)} | {tri(*sh, f=s_)} | {us(py_per[tool] * 1e6)} |")
    P("")
    P(f"fmpy / aab per step: {py_per['fmpy'] / py_per['aab']:.2f}× (the FMU's own Python dominates both).")
    P("")
