"""Section 3: scaling: the bearing's cost per step against its line segments (inside the FMU
calls, the C-ABI probe), and `aab simulate` with N unconnected bearing instances (wall time and
peak RSS)."""

from __future__ import annotations

from .doc import Doc
from .fmt import s_, tri, us
from .results import Results

SEGMENTS = [2, 4, 8, 16]
INSTANCES = [1, 2, 4, 8]


def measure(b) -> None:
    for s in SEGMENTS:
        for k in (1, 2, 3):
            b.probe_to(f"probe_segments_{s}_{k}.txt", "single", b.bearing, "1e-6", "0.02", f"line.segments={s}")
    for n in INSTANCES:
        args = []
        for i in range(1, n + 1):
            args += ["--fmu", f"B{i}={b.bearing}", "--set", f"B{i}.contactForce.y=-100"]
        b.hf(f"instances_{n}", b.runs, [b.aab, "simulate", *args, "--stop-time", "0.02", "--step", "1e-6", "--quiet"])
        b.timed(f"instances_rss_{n}.txt", [b.aab, "simulate", *args, "--stop-time", "0.001", "--step", "1e-6", "--quiet"],
                fmt="%M")


def report(res: Results, d: Doc) -> None:
    P, hf, probe, R = d.P, res.hf, res.probe, res.R
    P("## Scaling")
    P("")
    P("ActiveAuxiliaryBearing per step at 1 µs (inside the FMU calls) against `line.segments`:")
    P("")
    P("| line.segments | per step |")
    P("| ---: | ---: |")
    for s in [2, 4, 8, 16]:
        P(f"| {s} | {tri(*probe(f'probe_segments_{s}'), f=us)} |")
    P("")
    P("`aab simulate` with N unconnected bearing instances, 1 µs, 0.02 s, whole process:")
    P("")
    P("| instances | wall | per instance-step | peak RSS |")
    P("| ---: | ---: | ---: | ---: |")
    rss = {}
    for n in [1, 2, 4, 8]:
        med, lo, hi = hf(f"instances_{n}")
        rss[n] = int(open(f"{R}/instances_rss_{n}.txt").read().split()[0])
        P(f"| {n} | {tri(med, lo, hi, f=s_)} | {us(med / (n * 0.02 / 1e-6) * 1e6)} | {rss[n]/1024:.1f} MiB |")
    P("")
    d.facts["rss"] = rss
