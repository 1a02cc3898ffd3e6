"""The report's head: how it was written and on what machine."""

from __future__ import annotations

import os
import platform
import subprocess

from .doc import Doc


def machine(python: str) -> dict:
    """The machine and tool versions as the head states them (`python`: the venv's, for fmpy)."""
    cpu = "unknown"
    with open("/proc/cpuinfo") as fh:
        for line in fh:
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    with open("/proc/meminfo") as fh:
        mem = int(fh.readline().split()[1]) // 1024 // 1024
    with open("/proc/loadavg") as fh:
        load = fh.read().split()[:3]
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    fmpyv = subprocess.run([python, "-c", "import fmpy;print(fmpy.__version__)"], capture_output=True,
                           text=True).stdout.strip()
    return dict(cpu=cpu, ncpu=os.cpu_count(), mem_gib=mem, kernel=platform.release(), load=" ".join(load),
                rustc=rustc, fmpy=fmpyv, python=platform.python_version())


def report(d: Doc, m: dict, quick: bool) -> None:
    P = d.P
    P("# Benchmarks")
    P("")
    P("Written by `bash scripts/bench.sh` (all figures from one run on one machine). Figures are the")
    P("median with (min – max) over the repetitions; whole-process times are `hyperfine` runs.")
    P("The machine is shared with other work, so absolute times are noisy; side-by-side figures")
    P("were taken in the same run.")
    P("")
    P(f"- machine: {m['cpu']}, {m['ncpu']} cores, {m['mem_gib']} GiB, Linux {m['kernel']}; load average at the end {m['load']}")
    P(f"- {m['rustc']}; release profile of Cargo.toml; fmpy {m['fmpy']}, Python {m['python']}")
    reps = ("BENCH_QUICK=1 (smoke run: 2 aab / 1 fmpy runs, 1 s criterion samples)" if quick
            else "10 aab / 3 fmpy hyperfine runs, 3 probe runs, 5 s criterion measurement")
    P(f"- repetitions: {reps}")
    P("")
