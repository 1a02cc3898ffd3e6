"""What a user gets by default (issue 24): the demo's CPU time, the default drop.ssp at its
1 %-accurate step, the drop followed to 0.5 s fixed against adaptive, and a sweep's throughput,
each side by side in one run; optionally an earlier build (its master and FMUs) run the same
way beside this one. CPU time is the children's user + system time (resource.getrusage), which
the host's load moves far less than wall time; wall times are the median of the runs. The
figures go to `results/defaults.json`, the section is written from it."""

from __future__ import annotations

import json
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

from .doc import Doc
from .results import Results


def timed(cmd: list[str], env=None) -> tuple[float, float, subprocess.CompletedProcess]:
    """(wall s, CPU s of the child, the finished process)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"bench defaults: {' '.join(str(c) for c in cmd)} failed: {p.stderr.strip()}")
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


def measure(b, runs: int, before_aab: str | None = None, before_fmu_dir: str | None = None) -> None:
    work = b.W / "defaults"
    fmu_dir = str(b.root / "target/fmu")
    builds = [("this build", b.aab, fmu_dir)]
    if before_aab and before_fmu_dir:
        builds.insert(0, ("before", before_aab, before_fmu_dir))
    if b.dry_run:
        b.log("defaults: the demo, drop.ssp, the long drop and a sweep (not printed in a dry run)")
        return
    work.mkdir(parents=True, exist_ok=True)
    rec: dict = dict(runs=runs, demo=[], ssp=[], long=[], sweep=[])

    # 1. the default demo, every case
    for name, aab, fdir in builds:
        cmds = [("`aab demo`", [aab, "demo", "--fmu-dir", fdir, "--out", str(work / f"demo-{name}"), "--quiet"])]
        if name == "this build":
            cmds.append(("`aab demo --no-step-check`",
                         [aab, "demo", "--fmu-dir", fdir, "--out", str(work / "demo-nocheck"), "--quiet",
                          "--no-step-check"]))
        for label, cmd in cmds:
            w, _, c, cmin = repeat(cmd, runs)
            rec["demo"].append(dict(build=name, command=label, cpu=c, cpu_min=cmin, wall=w))

    # 2. the default drop.ssp at its step, and the rerun at other steps
    ssp = work / "demo-this build" / "drop.ssp"
    rows = [("this build", b.aab, ssp)]
    if len(builds) == 2:
        rows.insert(0, ("before", builds[0][1], work / "demo-before" / "drop.ssp"))
    for name, aab, s in rows:
        for h, stop in ([1e-5, 0.1], [5e-6, 0.1], [2e-5, 0.1]) if name == "this build" else ([1e-5, 0.1],):
            sj = work / f"ssp-{name}-{h}.json"
            cmd = [aab, "simulate", str(s), "--stop-time", repr(stop), "--step", repr(h), "--quiet",
                   "--summary-json", str(sj)]
            w, _, c, _ = repeat(cmd, runs)
            try:
                pk = peak(sj)
            except (KeyError, TypeError):
                pk = None
            rec["ssp"].append(dict(build=name, step=h, stop=stop, peak=pk, cpu=c, wall=w))
    # The converged peak of the same drop, to state the deviation.
    sj = work / "ssp-ref.json"
    timed([b.aab, "simulate", str(ssp), "--stop-time", "0.05", "--step", "2.5e-7", "--output-interval", "1e-5",
           "--quiet", "--summary-json", str(sj)])
    rec["converged_peak"] = peak(sj)

    # 3. the drop followed to 0.5 s: fixed 10 µs against adaptive
    contract = work / "demo-contract"
    timed([b.aab, "demo", "--fmu-dir", fmu_dir, "--out", str(contract), "--scenario", "gentle",
           "--coupling", "contract", "--stop-time", "0.001", "--no-step-check", "--quiet"])
    for k, (label, s, extra) in enumerate([
        ("drop.ssp, Gauss-Seidel, 10 µs (the default)", ssp, ["--step", "1e-5"]),
        ("drop.ssp of the contract wiring, adaptive, steps up to 1 ms", contract / "drop.ssp",
         ["--step", "1e-3", "--algorithm", "adaptive"]),
        # the SSD's step and its ladder (maxStep, activeMaxStep): what a user gets
        ("drop.ssp, adaptive (its ladder: 10 µs to 1.28 ms)", ssp, ["--algorithm", "adaptive"]),
    ]):
        sj = work / f"long-{k}.json"
        w, c, _ = timed([b.aab, "simulate", str(s), "--stop-time", "0.5", "--quiet", "--summary-json", str(sj),
                         *extra])
        st = json.loads(sj.read_text())
        rec["long"].append(dict(run=label, steps=st.get("steps", "?"), peak=peak(sj), cpu=c, wall=w, stop=0.5))

    # 4. a sweep's throughput (the study file must load)
    sys.path.insert(0, str(b.root / "python"))
    from aab_sweep.study import load_study  # noqa: F401
    py_path = str(b.root / "python")
    study = b.root / "studies" / "smoke.toml"
    for coupling in ("contract", "interface-jacobian"):
        text = study.read_text().replace('wiring = "rotor-drop"', f'wiring = "rotor-drop"\ncoupling = "{coupling}"')
        text = text.replace('fmu_dir = "../target/fmu"', f'fmu_dir = "{fmu_dir}"')
        sp = work / f"smoke-{coupling}.toml"
        sp.write_text(text)
        outdir = work / f"sweep-{coupling}"
        _, c, _ = timed([sys.executable, "-m", "aab_sweep", "run", str(sp), "--out", str(outdir), "--aab", b.aab,
                         "--serial", "--quiet"], env={**os.environ, "PYTHONPATH": py_path})
        n = sum(1 for _ in (outdir / "cases").glob("*.json"))
        rec["sweep"].append(dict(coupling=coupling, cases=n, cpu=c))
    (b.R / "defaults.json").write_text(json.dumps(rec, indent=1) + "\n")


def report(res: Results, d: Doc) -> None:
    """The section "What a user gets by default (issue 24)" from `results/defaults.json`."""
    with open(os.path.join(res.R, "defaults.json")) as fh:
        rec = json.load(fh)
    P = d.P
    P("## What a user gets by default (issue 24)")
    P("")
    P(f"From `scripts/bench.sh --section defaults` ({rec['runs']} runs each, side by side in one run). CPU time is")
    P("the process's user + system time; wall time, the median, moves with the host's load.")
    P("")
    P("### The default demo, every case")
    P("")
    P("| build | command | CPU time (median, min) | wall time (median) |")
    P("| --- | --- | ---: | ---: |")
    for x in rec["demo"]:
        P(f"| {x['build']} | {x['command']} | {x['cpu']:.2f} s ({x['cpu_min']:.2f} s) | {x['wall']:.2f} s |")
    P("")
    P("### The default `drop.ssp` (the gentle drop, paper's PID), whole process")
    P("")
    P("`aab simulate drop.ssp --stop-time T --step H --summary-json S`; peak from the run summary")
    P("(the rotor's in-step peaks), real-time factor = simulated time / wall time.")
    P("")
    P("| build | step | simulated | peak contact force | CPU time (median) | wall time (median) | real-time factor (median wall) |")
    P("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for x in rec["ssp"]:
        pk = "—" if x["peak"] is None else f"{x['peak']:.1f} N"
        P(f"| {x['build']} | {x['step']*1e6:g} µs | {x['stop']:g} s | {pk} | {x['cpu']:.2f} s | {x['wall']:.2f} s | "
          f"{x['stop'] / x['wall']:.3g} |")
    P("")
    P(f"Converged peak (this build, 0.25 µs): {rec['converged_peak']:.1f} N.")
    P("")
    P("### The drop followed to 0.5 s: fixed step against the adaptive master")
    P("")
    P("| run | steps | peak contact force | CPU time | wall time | real-time factor |")
    P("| --- | ---: | ---: | ---: | ---: | ---: |")
    for x in rec["long"]:
        P(f"| {x['run']} | {x['steps']} | {x['peak']:.1f} N | {x['cpu']:.2f} s | {x['wall']:.2f} s | {x['stop'] / x['wall']:.3g} |")
    P("")
    P("### A sweep's throughput (`studies/smoke.toml`, 4 cases of 10 ms at 10 µs, run one by one: `--serial`)")
    P("")
    P("| coupling | cases | CPU time | cases per core-minute |")
    P("| --- | ---: | ---: | ---: |")
    for x in rec["sweep"]:
        P(f"| {x['coupling']} | {x['cases']} | {x['cpu']:.2f} s | {x['cases'] / (x['cpu'] / 60):.0f} |")
    P("")
