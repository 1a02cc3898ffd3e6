"""A recorded run in miniature: every file a full `scripts/bench.sh` run leaves in its work dir
(WORK/results and the drop CSVs in WORK) and in target/criterion, in the formats the tools write
them (hyperfine's --export-json, the probe's and the limits bench's `key value` lines,
`/usr/bin/time -f "%e %M"`, callgrind's summary on stderr, `perf report --stdio` lines,
criterion's sample.json, `aab simulate --summary-json`), with figures of the size of a real
run's (docs/benchmarks.md) but made up, and the drop CSVs shortened to the rows that matter.

`recorded/benchmarks.md` is the page that `scripts/bench.sh` of commit 3241e3e (the shell script
with the report in an inline Python program, bench-me.sh and bench_defaults.py beside it) wrote
from this sample with `BENCH_REPORT_ONLY` (bench_defaults.py with its runs replaced by these
figures), its machine lines then set to MACHINE, and the three places where its text names
bench-me.sh, bench_me_fmpy.py and bench_defaults.py renamed to what replaced them. The report
code of `python/aab_bench` must write it byte for byte, so that a rerun replaces like with like."""

from __future__ import annotations

import json
import math
from pathlib import Path

MACHINE = dict(cpu="AMD EPYC", ncpu=2, mem_gib=23, kernel="6.18.44", load="1.01 1.10 2.00",
               rustc="rustc 1.95.0 (59807616e 2026-04-14)", fmpy="0.3.32", python="3.11.7")

FORCES = ["rotor.auxBearingA.contactForce.x", "rotor.auxBearingA.contactForce.y",
          "rotor.auxBearingB.contactForce.x", "rotor.auxBearingB.contactForce.y"]


def hyperfine(path: Path, command: str, times: list[float]) -> None:
    """hyperfine's --export-json of one command."""
    n = len(times)
    mean = sum(times) / n
    s = sorted(times)
    med = s[n // 2] if n % 2 else (s[n // 2 - 1] + s[n // 2]) / 2
    path.write_text(json.dumps({"results": [{
        "command": command, "mean": mean, "stddev": None if n < 2 else math.sqrt(sum((t - mean) ** 2 for t in times) / (n - 1)),
        "median": med, "user": 0.8 * mean, "system": 0.05 * mean, "min": min(times), "max": max(times),
        "times": times, "exit_codes": [0] * n}]}, indent=2))


def spread(fastest: float, n: int) -> list[float]:
    """n repetition times from the fastest up, as a loaded host spreads them."""
    return [round(fastest * (1 + 0.07 * ((k * 5) % 7)), 6) for k in range(n)]


def probe(path: Path, steps: int, us_per_step: float) -> None:
    path.write_text(f"steps {steps}\nfmu_seconds {steps * us_per_step * 1e-6:.6f}\nfmu_us_per_step {us_per_step:.4f}\n")


def drop_csv(path: Path, peak: float, bearing: str = "A") -> None:
    """A drop's recorded contact forces: free flight, one impact whose largest force (at bearing
    A or B, split over x and y) is `peak`, rolling contact."""
    rows = [(0.0, 0, 0), (0.01, 0, 0), (0.0301, 0.3, 0.4), (0.03015, 0.6, 0.8), (0.0302, 0.3, 0.4), (0.05, 0.1, 0.05)]
    with open(path, "w") as fh:
        fh.write("time," + ",".join(FORCES) + "\n")
        for t, fx, fy in rows:
            a = (fx * peak, -fy * peak) if bearing == "A" else (0.1 * fx * peak, 0.1 * fy * peak)
            b = (0.2 * fx * peak, 0.2 * fy * peak) if bearing == "A" else (fx * peak, fy * peak)
            fh.write(f"{t!r},{a[0]!r},{a[1]!r},{b[0]!r},{b[1]!r}\n")


def converged_csv(path: Path, peak: float) -> None:
    """The converged run at 0.25 µs: the impact as a half sine of 75 µs on a 0.25 µs grid (the
    sampling table reads it on coarser grids)."""
    dt = 2.5e-7
    with open(path, "w") as fh:
        fh.write("time," + ",".join(FORCES) + "\n")
        for k in range(800):
            t = k * dt
            phase = (t - 5.03e-5) / 7.5e-5
            f = peak * math.sin(math.pi * phase) if 0 < phase < 1 else 0.0
            fh.write(f"{t!r},{0.6 * f!r},{-0.8 * f!r},{0.0!r},{0.1 * f!r}\n")


def timefile(path: Path, wall: float, rss: int = 40000) -> None:
    path.write_text(f"{wall:.2f} {rss}\n")


def criterion(crit: Path, bench: str, per_iter_ns: float, slope: bool = False) -> None:
    d = crit / bench / "new"
    d.mkdir(parents=True, exist_ok=True)
    iters = [float(10 * (k + 1)) for k in range(10)]
    if slope:  # set-up 2000 ns + per step
        times = [2000 + per_iter_ns * i * (1 + 0.01 * (k % 3)) for k, i in enumerate(iters)]
    else:
        times = [per_iter_ns * i * (1 + 0.02 * ((k * 3) % 5)) for k, i in enumerate(iters)]
    (d / "sample.json").write_text(json.dumps({"sampling_mode": "Linear", "iters": iters, "times": times}))


def make(work: Path, crit: Path) -> None:
    """The sample run into `work` (results in work/results) and criterion's dir `crit`."""
    R = work / "results"
    R.mkdir(parents=True, exist_ok=True)
    (R / "run.json").write_text(json.dumps(dict(quick=False, sections=None)) + "\n")

    # 1. single FMU, aab and fmpy, whole process; the probe
    for h, stops in (("1e-6", {"0.1": (0.151, 3.40), "0.02": (0.052, 0.78)}),
                     ("1e-5", {"1.0": (0.290, 3.60), "0.1": (0.071, 0.52), "0.02": (0.050, 0.21)})):
        for stop, (a, f) in stops.items():
            hyperfine(R / f"aab_bearing_{h}_{stop}.json", "aab simulate bearing", spread(a, 10))
            hyperfine(R / f"fmpy_bearing_{h}_{stop}.json", "fmpy bearing", spread(f, 3))
            hyperfine(R / f"aab_osc_{h}_{stop}.json", "aab simulate osc", spread(0.3 * a, 10))
            hyperfine(R / f"fmpy_osc_{h}_{stop}.json", "fmpy osc", spread(0.8 * f, 3))
        for k in (1, 2, 3):
            n = int(round(0.1 / float(h)))
            probe(R / f"probe_bearing_{h}_{k}.txt", n, (0.95 if h == "1e-6" else 2.1) * (1 + 0.05 * k))
            probe(R / f"probe_osc_{h}_{k}.txt", n, 0.012 * (1 + 0.1 * k))
    # 1b. the third-party FMU
    for tool, (lo, sh) in (("aab", (1.95, 0.31)), ("fmpy", (2.10, 0.45))):
        hyperfine(R / f"{tool}_pyrotor_0.2.json", f"{tool} pyrotor", spread(lo, 3))
        hyperfine(R / f"{tool}_pyrotor_0.02.json", f"{tool} pyrotor", spread(sh, 3))

    # 2. the drop sweeps: Gauss-Seidel (drop), interface-Jacobian (pdrop), with the contact
    # substep = step (cdrop); relative deviations from the smallest step's peak
    sweeps = {
        "drop": (800.0, {"1e-5": 0.09, "5e-6": 0.04, "2e-6": 0.015, "1e-6": 0.0065, "5e-7": -0.003, "2.5e-7": 0.0}),
        "pdrop": (805.0, {"2e-5": 0.10, "1e-5": -0.039, "5e-6": 0.008, "2e-6": 0.004, "1e-6": 0.002, "5e-7": 0.001}),
        "cdrop": (803.0, {"2e-5": 0.02, "1e-5": 0.0065, "5e-6": 0.003, "2e-6": 0.002, "1e-6": 0.001, "5e-7": 0.0005,
                          "2.5e-7": 0.0}),
    }
    for prefix, (conv, devs) in sweeps.items():
        for h, dev in devs.items():
            drop_csv(work / f"{prefix}_{h}.csv", conv * (1 + dev), "A" if dev >= 0 else "B")
            timefile(R / f"{prefix}_time_{h}.txt", 0.4 * 1e-5 / float(h) + 0.1)
    converged_csv(work / "pdrop_2.5e-7.csv", 805.0)
    timefile(R / "pdrop_time_2.5e-7.txt", 16.1)
    for h in ("2e-5", "1e-5", "5e-6"):
        for prefix in ("pdrop", "cdrop"):
            hyperfine(R / f"{prefix}_{h}.json", prefix, spread(0.02 + 0.28 * 1e-5 / float(h), 5))
            hyperfine(R / f"{prefix}_short_{h}.json", prefix, spread(0.015 + 0.08 * 1e-5 / float(h), 5))
    for h, (full, short) in (("1e-6", (2.10, 0.82)), ("5e-7", (4.15, 1.62))):
        hyperfine(R / f"drop_{h}.json", "drop", spread(full, 5))
        hyperfine(R / f"drop_short_{h}.json", "drop", spread(short, 5))
        n, ns = int(round(0.05 / float(h))), int(round(0.02 / float(h)))
        for k in (1, 2, 3):
            probe(R / f"probe_coupled_{h}_{k}.txt", n, 36.0 * (1 + 0.03 * k))
            probe(R / f"probe_coupled_short_{h}_{k}.txt", ns, 34.0 * (1 + 0.03 * k))
    for tol, (pk, wall, steps) in (("1e-2", (812.0, 1.52, 3121)), ("1e-3", (801.5, 4.08, 11873))):
        drop_csv(work / f"adrop_{tol}.csv", pk)
        timefile(R / f"adrop_time_{tol}.txt", wall)
        (R / f"adrop_summary_{tol}.json").write_text(json.dumps({"steps": steps, "rejected": 3}))

    # 2b. the drop as ME: the all-ME run at rtol 1e-5 failed (an empty CSV), the others ran
    (work / "medrop_1e-5.csv").write_text("")
    timefile(R / "medrop_time_1e-5.txt", 0.31)
    drop_csv(work / "medrop_1e-6.csv", 798.2)
    timefile(R / "medrop_time_1e-6.txt", 24.08)
    (R / "medrop_summary_1e-6.json").write_text(json.dumps({"steps": 50199}))
    for h, pk, wall in (("1e-6", 799.0, 3.9), ("5e-7", 799.6, 7.7)):
        drop_csv(work / f"mxdrop_{h}.csv", pk)
        timefile(R / f"mxdrop_time_{h}.txt", wall)
        if h == "1e-6":  # the other summary missing: its steps read "?"
            (R / f"mxdrop_summary_{h}.json").write_text(json.dumps({"steps": 61234}))
    hyperfine(R / "aab_rotor_me.json", "aab rotor me", spread(1.21, 3))
    hyperfine(R / "fmpy_rotor_me.json", "fmpy rotor me", spread(2.95, 3))

    # 2c. the routes, their instructions, perf
    (R / "baseline_rev.txt").write_text("d8dae56\n")
    for pid, conv in (("true", 805.0), ("false", 811.0)):
        drop_csv(work / f"route_{pid}_conv.csv", conv)
        for key, dev, full, one in (("gs_1e-6", 0.0065, 2.6, 0.11), ("ij_1e-5", -0.0039, 0.61, 0.13),
                                    ("ijr_1e-5", 0.0065, 0.48, 0.07), ("ijrm_1e-5", 0.0065, 0.0277, 0.0069),
                                    ("ijrm_5e-6", 0.002, 0.051, 0.007)):
            h = key.split("_")[1]
            drop_csv(work / f"route_{pid}_{key}.csv", conv * (1 + dev), "A" if dev >= 0 else "B")
            (R / f"route_{pid}_{key}_step.txt").write_text(h + "\n")
            hyperfine(R / f"route_{pid}_{key}.json", key, spread(full, 10))
            hyperfine(R / f"route_{pid}_{key}_one.json", key, spread(one, 10))
    hyperfine(R / "route_true_ijrm_1e-5_one_unpacked.json", "unpacked", spread(0.019, 10))
    for pid, key, full, one in (("true", "ij_1e-5", 955_812_331, 128_004_112), ("true", "ijr_1e-5", 740_118_020, 69_001_554),
                                ("true", "ijrm_1e-5", 235_443_901, 38_120_777), ("false", "ij_1e-5", 948_100_400, 127_700_000),
                                ("false", "ijrm_1e-5", 229_000_123, 38_000_321)):
        for name, n in ((f"cg_{pid}_{key}.txt", full), (f"cg_{pid}_{key}_one.txt", one)):
            (R / name).write_text(f"==4242== Callgrind, a call-graph generating cache profiler\n==4242== Events    : Ir\n"
                                  f"==4242== Collected : {n}\n==4242== \n==4242== I   refs:      {n:,}\n")
    (R / "perf_dso.txt").write_text("    48.12%  libactive_auxiliary_bearing.so\n    31.40%  librotor_amb.so\n"
                                    "    12.02%  aab\n     5.11%  libc.so.6\n")
    (R / "perf_symbols.txt").write_text(
        "    21.30%  libactive_auxiliary_bearing.so  [.] aab_bearing::modal::ModalStep::advance\n"
        "    14.71%  librotor_amb.so                 [.] aab_rotor::kernel::substep\n"
        "     6.02%  aab                             [.] aab_master::coupler::Coupler::exchange\n"
        "     1.10%  [kernel.kallsyms]               [k] clear_page_erms\n"
        "     0.93%  libc.so.6                       [.] __memmove_avx_unaligned_erms\n")

    # 3. scaling, 4. sizes
    for s, per in ((2, 0.31), (4, 0.35), (8, 0.52), (16, 1.04)):
        for k in (1, 2, 3):
            probe(R / f"probe_segments_{s}_{k}.txt", 20000, per * (1 + 0.04 * k))
    for n, wall, rss in ((1, 0.051, 11_520), (2, 0.078, 11_650), (4, 0.131, 11_910), (8, 0.240, 12_380)):
        hyperfine(R / f"instances_{n}.json", "instances", spread(wall, 10))
        (R / f"instances_rss_{n}.txt").write_text(f"{rss}\n")
    for name, size, snap, kib in (("ActiveAuxiliaryBearing", 900_513, 5_112, 122.4), ("RotorAMB", 1_034_771, 24_880, 261.0)):
        (R / f"size_{name}.txt").write_text(f"{size}\n")
        (R / f"snapshot_{name}.txt").write_text(f"snapshot_bytes {snap}\n")
        (R / f"memory_{name}.txt").write_text(f"rss_before_kib 10240\nrss_after_kib 12688\npeak_rss_kib 13000\n"
                                              f"kib_per_instance {kib:.1f}\n")

    # 5. criterion and the limits bench's report
    for h, st in (("1us", 345), ("10us", 575), ("100us", 4960)):
        criterion(crit, f"bearing_step/{h}", st)
        for form, f in (("dense", 4.0), ("dense_simd", 3.9), ("sparse_phi", 4.1), ("modal", 1.5)):
            criterion(crit, f"bearing_limit/{form}_{h}", st * f)
    criterion(crit, "rotor_step/free", 861)
    criterion(crit, "rotor_step/contact", 2970)
    criterion(crit, "rotor_limit/dense", 1150)
    criterion(crit, "rotor_limit/contact", 2410)
    criterion(crit, "coupled_step/pid", 4930, slope=True)
    criterion(crit, "bearing_do_step/pid/1us", 600)
    (R / "limits.txt").write_text(
        "bearing.states_per_axis 27\nbearing.nnz_A 108\nbearing.mode_changes_per_1e5_steps 12\n"
        "bearing.phi_1us.substeps 1\nbearing.phi_1us.nnz_1e-12 402\nbearing.phi_1us.dropped_norm 3.100e-13\n"
        "bearing.phi_10us.substeps 2\nbearing.phi_10us.nnz_1e-12 611\nbearing.phi_10us.dropped_norm 2.200e-13\n"
        "bearing.trapezoidal_1us.rel_error_1ms 1.200e-05\nbearing.trapezoidal_5us.rel_error_1ms 3.010e-04\n"
        "rotor.states 48\nrotor.modal_forces 20\nrotor.contact.newton_per_substep 2.15\n"
        "rotor.contact.substeps_per_step 1.00\n")

    # Model Exchange in fmpy's CVode: the bearing's FMI 2.0 run failed (no JSON)
    (R / "me").mkdir(exist_ok=True)
    for tag, steps, wall in (("bearing", 59433, 28.1), ("rotor", 12011, 6.2), ("rotor_fmi2", 12011, 6.4)):
        (R / "me" / f"me_{tag}.json").write_text(json.dumps(dict(
            case=tag.split("_")[0], me_wall=[wall * 0.97, wall, wall * 1.2], cs_wall=wall / 9,
            cvode=dict(NumSteps=steps, NumRhsEvals=2 * steps + 17, NumLinSolvSetups=steps // 9, NumErrTestFails=412,
                       NumNonlinSolvIters=2 * steps, NumNonlinSolvConvFails=3, NumJacEvals=1015,
                       NumLinRhsEvals=1015 * 108, NumGEvals=steps + 9),
            limiting=[["state.yNeg.line.q[9]", 0.4811], ["state.yPos.line.q[9]", 0.4702], ["state.x", 0.01]],
            max_rel_deviation=3.2e-4)))
    # The rotor with CVode given the FMU's exact Jacobian (no f call inside its Jacobians)
    (R / "me" / "me_rotor_exact.json").write_text(json.dumps(dict(
        case="rotor", exact_jacobian=True, me_wall=[1.5, 1.6, 1.7], cs_wall=0.7,
        cvode=dict(NumSteps=2387, NumRhsEvals=2962, NumLinSolvSetups=2387 // 9, NumErrTestFails=41,
                   NumNonlinSolvIters=2 * 2387, NumNonlinSolvConvFails=0, NumJacEvals=67,
                   NumLinRhsEvals=0, NumGEvals=2387 + 9),
        limiting=[["state.rotor.q[3]", 0.31]],
        max_rel_deviation=8.9e-2)))
    # The reduced line's run (FMI 3.0 only: its FMI 2.0 run failed, no JSON)
    (R / "me" / "me_bearing_cut.json").write_text(json.dumps(dict(
        case="bearing", start={"line.modeCutoff": 5000.0, "line.cavitation": False},
        me_wall=[8.4, 8.7, 9.9], cs_wall=1.1,
        cvode=dict(NumSteps=14678, NumRhsEvals=2 * 14678 + 17, NumLinSolvSetups=14678 // 9, NumErrTestFails=97,
                   NumNonlinSolvIters=2 * 14678, NumNonlinSolvConvFails=1, NumJacEvals=252,
                   NumLinRhsEvals=252 * 108, NumGEvals=14678 + 9),
        limiting=[["state.yNeg.plug.v", 0.4811], ["state.yPos.plug.v", 0.4702]],
        max_rel_deviation=4.7e-5)))

    # What a user gets by default
    (R / "defaults.json").write_text(json.dumps(dict(
        runs=3,
        demo=[dict(build="this build", command="`aab demo`", cpu=3.712, cpu_min=3.705, wall=3.714),
              dict(build="this build", command="`aab demo --no-step-check`", cpu=2.431, cpu_min=2.39, wall=2.433)],
        ssp=[dict(build="this build", step=1e-5, stop=0.1, peak=790.42, cpu=0.191, wall=0.193),
             dict(build="this build", step=5e-6, stop=0.1, peak=None, cpu=0.301, wall=0.305),
             dict(build="this build", step=2e-5, stop=0.1, peak=802.3, cpu=0.133, wall=0.135)],
        converged_peak=787.94,
        long=[dict(run="drop.ssp, Gauss-Seidel, 10 µs (the default)", steps=50000, peak=790.4, cpu=1.12, wall=1.13, stop=0.5),
              dict(run="drop.ssp of the contract wiring, adaptive, steps up to 1 ms", steps="?", peak=805.0, cpu=9.8,
                   wall=9.9, stop=0.5)],
        sweep=[dict(coupling="contract", cases=4, cpu=1.75), dict(coupling="interface-jacobian", cases=4, cpu=1.69)])))
