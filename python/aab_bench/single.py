"""Section 1: aab against fmpy, one FMU, whole process (ActiveAuxiliaryBearing and the C
oscillator of the master tests), and the master's own overhead per communication step against
the same call sequence from a tight loop over the C ABI (`benches/probe.rs`)."""

from __future__ import annotations

import shutil
import zipfile
from pathlib import Path

from .doc import Doc
from .fmt import s_, tri, us
from .results import Results

TOOLS = Path(__file__).resolve().parent / "tools"
# The per-step figures difference a long and a short run: at 10 µs the long one is 1 s (98 000
# steps between), so that fmpy's start-up noise (~0.1 s) does not swamp its per-step time.
STOPS = {"1e-6": ["0.1", "0.02"], "1e-5": ["1.0", "0.1", "0.02"]}


def oscillator(b) -> str:
    """The trivial FMU: the C oscillator of the master tests, built and zipped into the work dir."""
    d = b.W / "osc"
    so = d / "binaries/x86_64-linux/Osc.so"
    fmu = b.W / "Oscillator.fmu"
    if not b.dry_run:
        so.parent.mkdir(parents=True, exist_ok=True)
    b.run(["cc", "-shared", "-fPIC", "-O2", "-o", so, b.root / "tests/master_support/osc.c", "-lm"])
    if not b.dry_run:
        shutil.copy(TOOLS / "oscillator.xml", d / "modelDescription.xml")
        with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
            z.write(d / "modelDescription.xml", "modelDescription.xml")
            z.write(so, "binaries/x86_64-linux/Osc.so")
    return str(fmu)


def measure(b) -> None:
    osc = oscillator(b)
    fmpy_run = str(TOOLS / "fmpy_run.py")
    for h, stops in STOPS.items():
        for stop in stops:
            b.hf(f"aab_bearing_{h}_{stop}", b.runs, [b.aab, "simulate", "--fmu", f"A={b.bearing}", "--set",
                 "A.contactForce.y=-100", "--stop-time", stop, "--step", h, "--quiet"])
            b.hf(f"fmpy_bearing_{h}_{stop}", b.fmpy_runs, [b.py, fmpy_run, b.bearing, h, stop, "contactForce.y=-100"])
            b.hf(f"aab_osc_{h}_{stop}", b.runs, [b.aab, "simulate", "--fmu", f"O={osc}", "--set", "O.F=1",
                 "--stop-time", stop, "--step", h, "--quiet"])
            b.hf(f"fmpy_osc_{h}_{stop}", b.fmpy_runs, [b.py, fmpy_run, osc, h, stop, "F=1"])
        for k in (1, 2, 3):
            b.probe_to(f"probe_bearing_{h}_{k}.txt", "single", b.bearing, h, "0.1", "contactForce.y=-100")
            b.probe_to(f"probe_osc_{h}_{k}.txt", "single", osc, h, "0.1", "F=1")


def report_whole(r: Results, d: Doc) -> None:
    P, hf = d.P, r.hf
    P("## aab against fmpy on ActiveAuxiliaryBearing.fmu")
    P("")
    P("Same FMU, same input (`contactForce.y = -100 N`), same communication step, 0.1 s simulated,")
    P("every output recorded in memory (aab without `--output`, fmpy `simulate_fmu`). aab reads the")
    P("FMU's unpacked tree kept from its earlier runs (`src/fmu/unpack_cache.rs`), fmpy unpacks the")
    P("archive on every run; the per-step figures below difference two runs, which cancels either.")
    P("")
    P("| step | aab whole process | fmpy whole process | fmpy / aab (medians) | fmpy / aab (fastest runs) |")
    P("| --- | ---: | ---: | ---: | ---: |")
    ratios = {}
    for h in ["1e-6", "1e-5"]:
        a = hf(f"aab_bearing_{h}_0.1")
        f = hf(f"fmpy_bearing_{h}_0.1")
        ratios[h] = f[1] / a[1]
        P(f"| {float(h)*1e6:g} µs | {tri(*a, f=s_)} | {tri(*f, f=s_)} | {f[0] / a[0]:.1f}× | {ratios[h]:.1f}× |")
    P("")
    P("The host's load moves single runs by up to 2× (see the ranges), so every derived figure below")
    P("(ratios, per-step times as differences of two runs, overheads) is taken from the fastest run of")
    P("each repetition set, the least disturbed estimate of the same work; the medians are shown too.")
    P("")
    ok = all(x >= 5 for x in ratios.values())
    d.targets.append(("aab ≥ 5× faster than fmpy, whole process", ok,
                      ", ".join(f"{x:.1f}× at {float(h)*1e6:g} µs" for h, x in ratios.items())))


def report_overhead(r: Results, d: Doc) -> None:
    P, hf = d.P, r.hf
    P("## The master's own overhead per communication step")
    P("")
    P("Per-step wall time = (whole-process time at 0.1 s (1 s at 10 µs) − at 0.02 s) / (steps between), so start-up")
    P("drops out; time inside the FMU calls = the same call sequence (fmi3DoStep + fmi3GetFloat64 of")
    P("every output) from a tight loop over the C ABI (`benches/probe.rs`); overhead = the difference.")
    P("The oscillator is the C FMU of the master tests (a few flops per step): there the master is all")
    P("the cost.")
    P("")
    P("| FMU | step | inside FMU calls | aab per step | aab overhead | fmpy per step | fmpy overhead | fmpy / aab overhead |")
    P("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    ovr = []
    for fmu in ["bearing", "osc"]:
        for h in ["1e-6", "1e-5"]:
            long_stop = "1.0" if r.has(f"aab_{fmu}_{h}_1.0.json") else "0.1"
            steps_between = (float(long_stop) - 0.02) / float(h)
            inside = r.probe(f"probe_{fmu}_{h}")[1]

            def per(tool):
                L = hf(f"{tool}_{fmu}_{h}_{long_stop}")
                S = hf(f"{tool}_{fmu}_{h}_0.02")
                return (L[1] - S[1]) / steps_between * 1e6
            a = per("aab")
            f = per("fmpy")
            fo = f - inside
            # The overhead is a difference of two separate measurements; below 5 % of the time
            # inside the FMU it is within their noise: report the bound, and the ratio against it.
            resolution = 0.05 * inside
            if a - inside > resolution:
                ao = a - inside
                aos = us(ao)
                ratio = f"{fo/ao:.0f}×"
            else:
                ao = resolution
                aos = f"< {us(resolution)} (below resolution)"
                ratio = f"≥ {fo/ao:.0f}×"
            ovr.append((fmu, h, fo / ao))
            name = "ActiveAuxiliaryBearing" if fmu == "bearing" else "oscillator (C)"
            P(f"| {name} | {float(h)*1e6:g} µs | {us(inside)} | {us(a)} | {aos} | {us(f)} | {us(fo)} | {ratio} |")
    P("")
    d.targets.append(("aab per-step overhead ≥ 20× smaller than fmpy's", all(x >= 20 for _, _, x in ovr),
                      ", ".join(f"{x:.0f}× ({'bearing' if f == 'bearing' else 'oscillator'}, {float(h)*1e6:g} µs)"
                                for f, h, x in ovr)))


def fmpy_bound(r: Results) -> tuple[float, float]:
    """(µs of a 1 µs step inside the bearing FMU, fmpy's µs per step): what bounds aab against fmpy."""
    inside = r.probe("probe_bearing_1e-6")[1]
    L = r.hf("fmpy_bearing_1e-6_0.1")
    S = r.hf("fmpy_bearing_1e-6_0.02")
    return inside, (L[1] - S[1]) / 80000 * 1e6
