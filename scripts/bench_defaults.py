"""What a user gets by default (issue 24): the demo's CPU time, the default drop.ssp at its
1 %-accurate step, the drop followed to 0.5 s fixed against adaptive, and a sweep's throughput,
each side by side in one run. Prints a Markdown section; `scripts/bench.sh` appends it to
docs/benchmarks.md.

    .venv/bin/python scripts/bench_defaults.py [--aab target/release/aab] [--fmu-dir target/fmu]
        [--before-aab PATH --before-fmu-dir DIR] [--runs 3] [--work DIR]

`--before-*`: an earlier build (its master and FMUs), run the same way beside this one.
CPU time is the children's user + system time (resource.getrusage), which the host's load
moves far less than wall time; wall times are the median of the runs.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))


def timed(cmd: list[str], env=None) -> tuple[float, float, subprocess.CompletedProcess]:
    """(wall s, CPU s of the child, the finished process)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"bench_defaults: {' '.join(cmd)} failed: {p.stderr.strip()}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, p


def repeat(cmd: list[str], runs: int) -> tuple[float, float, float, float]:
    """(median wall, min wall, median CPU, min CPU) over `runs` runs."""
    walls, cpus = [], []
    for _ in range(runs):
        w, c, _ = timed(cmd)
        walls.append(w)
        cpus.append(c)
    return statistics.median(walls), min(walls), statistics.median(cpus), min(cpus)


def peak(summary: Path) -> float:
    return json.loads(summary.read_text())["drop"]["peak_contact_force_N"]


def summary_stats(summary: Path) -> dict:
    return json.loads(summary.read_text())


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--aab", default=str(ROOT / "target/release/aab"))
    ap.add_argument("--fmu-dir", default=str(ROOT / "target/fmu"))
    ap.add_argument("--before-aab")
    ap.add_argument("--before-fmu-dir")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--work")
    a = ap.parse_args()
    work = Path(a.work or tempfile.mkdtemp(prefix="aab-bench-defaults."))
    work.mkdir(parents=True, exist_ok=True)
    builds = [("this build", a.aab, a.fmu_dir)]
    if a.before_aab and a.before_fmu_dir:
        builds.insert(0, ("before", a.before_aab, a.before_fmu_dir))
    out = []
    P = out.append

    # --- 1. the default demo, every case
    P("## What a user gets by default (issue 24)")
    P("")
    P(f"From `scripts/bench_defaults.py` ({a.runs} runs each, side by side in one run). CPU time is")
    P("the process's user + system time; wall time, the median, moves with the host's load.")
    P("")
    P("### The default demo, every case")
    P("")
    P("| build | command | CPU time (median, min) | wall time (median) |")
    P("| --- | --- | ---: | ---: |")
    for name, aab, fdir in builds:
        cmds = [("`aab demo`", [aab, "demo", "--fmu-dir", fdir, "--out", str(work / f"demo-{name}"), "--quiet"])]
        if name == "this build":
            cmds.append(("`aab demo --no-step-check`",
                         [aab, "demo", "--fmu-dir", fdir, "--out", str(work / "demo-nocheck"), "--quiet",
                          "--no-step-check"]))
        for label, cmd in cmds:
            w, _, c, cmin = repeat(cmd, a.runs)
            P(f"| {name} | {label} | {c:.2f} s ({cmin:.2f} s) | {w:.2f} s |")
    P("")

    # --- 2. the default drop.ssp at its step, and the rerun at other steps
    ssp = work / "demo-this build" / "drop.ssp"
    P("### The default `drop.ssp` (the gentle drop, paper's PID), whole process")
    P("")
    P("`aab simulate drop.ssp --stop-time T --step H --summary-json S`; peak from the run summary")
    P("(the rotor's in-step peaks), real-time factor = simulated time / wall time.")
    P("")
    P("| build | step | simulated | peak contact force | CPU time (median) | wall time (median) | real-time factor (median wall) |")
    P("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    rows = [("this build", a.aab, ssp)]
    if len(builds) == 2:
        rows.insert(0, ("before", builds[0][1], work / "demo-before" / "drop.ssp"))
    for name, aab, s in rows:
        for h, stop in ([1e-5, 0.1], [5e-6, 0.1], [2e-5, 0.1]) if name == "this build" else ([1e-5, 0.1],):
            sj = work / f"ssp-{name}-{h}.json"
            cmd = [aab, "simulate", str(s), "--stop-time", repr(stop), "--step", repr(h), "--quiet",
                   "--summary-json", str(sj)]
            w, _, c, _ = repeat(cmd, a.runs)
            try:
                pk = f"{peak(sj):.1f} N"
            except (KeyError, TypeError):
                pk = "—"
            P(f"| {name} | {h*1e6:g} µs | {stop:g} s | {pk} | {c:.2f} s | {w:.2f} s | {stop / w:.3g} |")
    # The converged peak of the same drop, to state the deviation.
    sj = work / "ssp-ref.json"
    timed([a.aab, "simulate", str(ssp), "--stop-time", "0.05", "--step", "2.5e-7", "--output-interval", "1e-5",
           "--quiet", "--summary-json", str(sj)])
    ref = peak(sj)
    P("")
    P(f"Converged peak (this build, 0.25 µs): {ref:.1f} N.")
    P("")

    # --- 3. the drop followed to 0.5 s: fixed 10 µs against adaptive
    P("### The drop followed to 0.5 s: fixed step against the adaptive master")
    P("")
    P("| run | steps | peak contact force | CPU time | wall time | real-time factor |")
    P("| --- | ---: | ---: | ---: | ---: | ---: |")
    contract = work / "demo-contract"
    timed([a.aab, "demo", "--fmu-dir", a.fmu_dir, "--out", str(contract), "--scenario", "gentle",
           "--coupling", "contract", "--stop-time", "0.001", "--no-step-check", "--quiet"])
    for label, s, extra in [
        ("drop.ssp, Gauss-Seidel, 10 µs (the default)", ssp, ["--step", "1e-5"]),
        ("drop.ssp of the contract wiring, adaptive, steps up to 1 ms", contract / "drop.ssp",
         ["--step", "1e-3", "--algorithm", "adaptive"]),
    ]:
        sj = work / f"long-{len(out)}.json"
        w, c, _ = timed([a.aab, "simulate", str(s), "--stop-time", "0.5", "--quiet", "--summary-json", str(sj),
                         *extra])
        st = summary_stats(sj)
        P(f"| {label} | {st.get('steps', '?')} | {peak(sj):.1f} N | {c:.2f} s | {w:.2f} s | {0.5 / w:.3g} |")
    P("")

    # --- 4. a sweep's throughput
    from aab_sweep.study import load_study  # noqa: F401  (the study file must load)
    study = ROOT / "studies" / "smoke.toml"
    P("### A sweep's throughput (`studies/smoke.toml`, 4 cases of 10 ms at 10 µs, run one by one: `--serial`)")
    P("")
    P("| coupling | cases | CPU time | cases per core-minute |")
    P("| --- | ---: | ---: | ---: |")
    for coupling in ("contract", "interface-jacobian"):
        text = study.read_text().replace('wiring = "rotor-drop"', f'wiring = "rotor-drop"\ncoupling = "{coupling}"')
        text = text.replace('fmu_dir = "../target/fmu"', f'fmu_dir = "{a.fmu_dir}"')
        sp = work / f"smoke-{coupling}.toml"
        sp.write_text(text)
        outdir = work / f"sweep-{coupling}"
        _, c, _ = timed([sys.executable, "-m", "aab_sweep", "run", str(sp), "--out", str(outdir), "--aab", a.aab,
                         "--serial", "--quiet"], env={**os.environ, "PYTHONPATH": str(ROOT / "python")})
        n = sum(1 for _ in (outdir / "cases").glob("*.json"))
        P(f"| {coupling} | {n} | {c:.2f} s | {n / (c / 60):.0f} |")
    P("")
    print("\n".join(out))


if __name__ == "__main__":
    main()
