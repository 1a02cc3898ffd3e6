"""Section 2b: the rotor drop as Model Exchange (issue 18): all three FMUs integrated together by
aab's BDF, the rotor as ME with Co-Simulation bearings, and one ME FMU (RotorAMB onto fixed
bearings) against fmpy's CVode, whole process."""

from __future__ import annotations

import json
import os

from .doc import Doc
from .drop import DROP_STOP, peak_force
from .results import Results
from .single import TOOLS
from .wiring import DROP_STOP as STOP
from .wiring import drop_args

ME_STOP = "0.03"


def measure(b) -> None:
    gs = drop_args(b.rotor, b.bearing)
    for tol in ("1e-5", "1e-6"):
        b.timed(f"medrop_time_{tol}.txt", [b.aab, "simulate", *gs, "--interface", "*=me", "--tolerance", tol,
                "--stop-time", STOP, "--step", "1e-6", "--quiet", "--output", b.W / f"medrop_{tol}.csv",
                "--summary-json", b.R / f"medrop_summary_{tol}.json"], log=b.R / f"medrop_log_{tol}.txt")
    for h in ("1e-6", "5e-7"):
        b.timed(f"mxdrop_time_{h}.txt", [b.aab, "simulate", *gs, "--interface", "rotor=me", "--tolerance", "1e-6",
                "--stop-time", STOP, "--step", h, "--quiet", "--output", b.W / f"mxdrop_{h}.csv",
                "--summary-json", b.R / f"mxdrop_summary_{h}.json"], log=b.R / f"mxdrop_log_{h}.txt")
    b.hf("aab_rotor_me", b.fmpy_runs, [b.aab, "simulate", "--fmu", f"rotor={b.rotor}", "--interface", "rotor=me",
         "--set", "rotor.amb.failureTime=0.01", "--tolerance", "1e-6", "--stop-time", ME_STOP, "--step", "1e-5",
         "--quiet"])
    b.hf("fmpy_rotor_me", b.fmpy_runs, [b.py, TOOLS / "fmpy_me.py", b.rotor, ME_STOP, "1e-5", "1e-6"])


def report(res: Results, d: Doc) -> None:
    """The drop as ME against the Co-Simulation drop's converged peak; one ME FMU against fmpy."""
    P, hf, R, W = d.P, res.hf, res.R, res.W
    conv = d.facts["drop"][1]
    P("The same drop as Model Exchange (`--interface '*=me'`: RotorAMB and both bearings integrated")
    P("together by aab's BDF, 1 µs output grid; `--interface rotor=me`: the rotor as ME, the bearings")
    P("as Co-Simulation at the step), against the same converged value:")
    P("")
    P("| run | steps | peak contact force | deviation | wall (whole process) | real-time factor |")
    P("| --- | ---: | ---: | ---: | ---: | ---: |")
    for label, path, tpath, spath in (
            [(f"all ME, rtol {t}", f"{W}/medrop_{t}.csv", f"{R}/medrop_time_{t}.txt", f"{R}/medrop_summary_{t}.json") for t in ("1e-5", "1e-6")]
            + [(f"ME rotor + CS bearings, step {float(h)*1e6:g} µs", f"{W}/mxdrop_{h}.csv", f"{R}/mxdrop_time_{h}.txt", f"{R}/mxdrop_summary_{h}.json") for h in ("1e-6", "5e-7")]):
        if not os.path.exists(path) or os.path.getsize(path) == 0:
            P(f"| {label} | – | failed | | | |"); continue
        pk = peak_force(path)
        wall = float(open(tpath).read().split()[0])
        steps = json.load(open(spath))["steps"] if os.path.exists(spath) else "?"
        P(f"| {label} | {steps} | {pk:.1f} N | {abs(pk-conv)/conv*100:.2f} % | {wall:.2f} s | {DROP_STOP/wall:.3g} |")
    if os.path.exists(f"{R}/aab_rotor_me.json") and os.path.exists(f"{R}/fmpy_rotor_me.json"):
        a = hf("aab_rotor_me"); f = hf("fmpy_rotor_me")
        P("")
        P("One ME FMU, RotorAMB dropping onto fixed bearings (0.03 s, rtol 1e-6, 10 µs output), whole")
        P(f"process: aab {a[0]:.2f} s ({a[1]:.2f} – {a[2]:.2f}), fmpy's CVode {f[0]:.2f} s ({f[1]:.2f} – {f[2]:.2f}),")
        P(f"fmpy / aab {f[0]/a[0]:.2f}.")
    P("")
