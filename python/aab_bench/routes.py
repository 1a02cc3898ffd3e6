"""Section 2c: the routes of issue 15 side by side, in one run: the FMUs of the baseline commit
(`BENCH_BASELINE`, default d8dae56: the bearing's dense update, the rotor's earlier update, the
export layer's binary search) built here in their own target dir, and today's with the bearings'
dense update (`solver.modalUpdate = false`) and as they are, for the demo's paper-PID case and
its passive case. Peak from one recorded run; whole-process time to the drop's end and of a
one-step run (the start-up: unpacking, loading, instantiating, initialising three FMUs) by
hyperfine. Then the same routes in instructions (callgrind: they do not move with the host's
load as the wall times do), and where the time goes (perf on the last route)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import zipfile

from .doc import Doc
from .drop import DROP_STOP, peak_force
from .fmt import s_
from .results import Results
from .wiring import DROP_STOP as STOP
from .wiring import drop_args, drop_args_pred

# (cargo package stem, library stem, model identifier) of our two FMUs
FMUS = [("active-auxiliary-bearing", "active_auxiliary_bearing", "ActiveAuxiliaryBearing"),
        ("rotor-amb", "rotor_amb", "RotorAMB")]
RUNS_OF_ROUTES = [("gs", "1e-6"), ("ij", "1e-5"), ("ijr", "1e-5"), ("ijrm", "1e-5"), ("ijrm", "5e-6")]
CALLGRIND = [("true", "ij", "1e-5"), ("true", "ijr", "1e-5"), ("true", "ijrm", "1e-5"),
             ("false", "ij", "1e-5"), ("false", "ijrm", "1e-5")]
ROUTES = [("gs_1e-6", "Gauss-Seidel, the contract's connections; the baseline's FMUs"),
          ("ij_1e-5", "interface-Jacobian coupling, contact substep = step; the baseline's FMUs"),
          ("ijr_1e-5", "the same with today's FMUs, the bearings' dense update (`solver.modalUpdate = false`)"),
          ("ijrm_1e-5", "the same with today's FMUs as they are (the bearings' modal update)"),
          ("ijrm_5e-6", "the same at 5 µs (1 % whatever the impact's phase on the grid)")]


def baseline(b) -> None:
    """The baseline's FMUs in the work dir (W/base_<id>.fmu), built once per work dir."""
    if all((b.W / f"base_{i}.fmu").exists() for _, _, i in FMUS) and (b.R / "baseline_rev.txt").exists():
        return
    rev = os.environ.get("BENCH_BASELINE", "d8dae56")
    base_t = b.target / "bench-baseline"
    tree = b.W / "base"
    if not b.dry_run:
        shutil.rmtree(tree, ignore_errors=True)
    b.run(["git", "worktree", "add", "--detach", tree, rev], cwd=b.root, stdout=subprocess.DEVNULL,
          stderr=subprocess.DEVNULL)
    pack = ["-p", "aab-fmu-pack"] if b.dry_run or (tree / "crates/fmu-pack").is_dir() else []
    b.run(["cargo", "build", "--release", "--quiet", "-p", "active-auxiliary-bearing-fmu", "-p", "rotor-amb-fmu", *pack],
          cwd=tree, env={**os.environ, "CARGO_TARGET_DIR": str(base_t)})
    for crate, lib, ident in FMUS:
        b.run(["strip", "--strip-unneeded", "-o", b.W / f"base_lib{lib}.so", base_t / f"release/lib{lib}.so"])
        b.run([base_t / f"release/{crate}-pack", "--pack", b.W / f"base_lib{lib}.so", b.W / f"base_{ident}.fmu"])
    b.run(["git", "worktree", "remove", "--force", tree], cwd=b.root)
    b.run_to(["git", "rev-parse", "--short", rev], b.R / "baseline_rev.txt")


def route_args(b, route: str, h: str, pid: str) -> list[str]:
    """The drop's arguments of a route at step h."""
    if route in ("gs", "ij"):
        rf, bf = str(b.W / "base_RotorAMB.fmu"), str(b.W / "base_ActiveAuxiliaryBearing.fmu")
    else:
        rf, bf = b.rotor, b.bearing
    if route == "gs":
        return drop_args(rf, bf, pid)
    args = drop_args_pred(rf, bf, pid) + ["--set", f"rotor.solver.contactStep={h}"]
    if route == "ijr":
        # Today's bearing with its earlier, dense update.
        args += ["--set", "A.solver.modalUpdate=false", "--set", "B.solver.modalUpdate=false"]
    return args


def measure(b) -> None:
    baseline(b)
    for pid in ("true", "false"):
        b.run([b.aab, "simulate", *drop_args_pred(b.rotor, b.bearing, pid), "--stop-time", STOP, "--step", "2.5e-7",
               "--quiet", "--output", b.W / f"route_{pid}_conv.csv"], check=False, stderr=subprocess.DEVNULL)
        for route, h in RUNS_OF_ROUTES:
            key = f"{route}_{h}"
            args = route_args(b, route, h, pid)
            if not b.dry_run:
                (b.R / f"route_{pid}_{key}_step.txt").write_text(h + "\n")
            with open(os.devnull if b.dry_run else b.R / f"route_{pid}_{key}_log.txt", "w") as log:
                b.run([b.aab, "simulate", *args, "--stop-time", STOP, "--step", h, "--quiet", "--output",
                       b.W / f"route_{pid}_{key}.csv"], check=False, stderr=log)
            b.hf(f"route_{pid}_{key}", b.runs, [b.aab, "simulate", *args, "--stop-time", STOP, "--step", h, "--quiet"])
            b.hf(f"route_{pid}_{key}_one", b.runs, [b.aab, "simulate", *args, "--stop-time", h, "--step", h, "--quiet"])
    # The start-up again with every archive unpacked afresh, not read from the kept trees.
    b.hf("route_true_ijrm_1e-5_one_unpacked", b.runs, ["env", "AAB_FMU_CACHE=off", b.aab, "simulate",
         *route_args(b, "ijrm", "1e-5", "true"), "--stop-time", "1e-5", "--step", "1e-5", "--quiet"])


def measure_callgrind(b) -> None:
    """Instructions of each route, a run to the drop's end and a one-step run side by side on
    the two cores (an instruction count does not depend on it)."""
    if not b.ensure_tool("valgrind"):
        b.log("no valgrind: the routes' instruction table is left out")
        return
    baseline(b)
    cg = ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", b.aab, "simulate"]
    for pid, route, h in CALLGRIND:
        key = f"{route}_{h}"
        args = route_args(b, route, h, pid)
        full = [*cg, *args, "--stop-time", STOP, "--step", h, "--quiet"]
        one = [*cg, *args, "--stop-time", h, "--step", h, "--quiet"]
        if b.dry_run:
            b.run(full)
            b.run(one)
            continue
        with open(b.R / f"cg_{pid}_{key}.txt", "w") as e1, open(b.R / f"cg_{pid}_{key}_one.txt", "w") as e2:
            p = subprocess.Popen([str(a) for a in full], stdout=subprocess.DEVNULL, stderr=e1)
            subprocess.run([str(a) for a in one], stdout=subprocess.DEVNULL, stderr=e2)
            p.wait()


def perf_works() -> bool:
    return shutil.which("perf") is not None and subprocess.run(
        ["perf", "record", "-o", "/dev/null", "true"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0


def measure_perf(b) -> None:
    """perf on the final route (PID case, 10 µs), the FMUs packed from the unstripped release
    libraries and run unpacked so that perf names their functions."""
    if not b.dry_run and not perf_works():
        b.log("perf does not record here: 'Where the time goes' is left out")
        return
    for crate, lib, ident in FMUS:
        fmu = b.W / f"sym_{ident}.fmu"
        b.run([b.target / f"release/{crate}-pack", "--pack", b.target / f"release/lib{lib}.so", fmu])
        if not b.dry_run:
            with zipfile.ZipFile(fmu) as z:
                z.extractall(b.W / "sym" / ident)
    args = drop_args_pred(str(b.W / "sym/RotorAMB"), str(b.W / "sym/ActiveAuxiliaryBearing")) + \
        ["--set", "rotor.solver.contactStep=1e-5"]
    data = b.W / "perf.data"
    b.run(["perf", "record", "-F", "20000", "-o", data, b.aab, "simulate", *args, "--stop-time", "0.3", "--step", "1e-5",
           "--quiet"], check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for sort, name, keep in (("dso", "perf_dso.txt", None), ("dso,symbol", "perf_symbols.txt", 25)):
        cmd = ["perf", "report", "-i", data, "--no-children", "--sort", sort, "-g", "none", "--stdio"]
        if b.dry_run:
            b.run(cmd)
            continue
        out = subprocess.run([str(a) for a in cmd], capture_output=True, text=True).stdout
        lines = [ln for ln in out.splitlines() if "%" in ln][:keep]
        (b.R / name).write_text("".join(ln + "\n" for ln in lines))


def report(res: Results, d: Doc) -> None:
    """The routes' table, their instructions, and the stepping target."""
    P, hf, R, W = d.P, res.hf, res.R, res.W
    if os.path.exists(f"{R}/route_true_gs_1e-6.json"):
        base_rev = open(f"{R}/baseline_rev.txt").read().strip() if os.path.exists(f"{R}/baseline_rev.txt") else "?"
        P("### The routes side by side")
        P("")
        P(f"Each route in the same run and with the same master: the baseline's FMUs (commit {base_rev}, before")
        P("this round: the bearing's dense [Φ Γ] update, the rotor's earlier substep update, the export")
        P("layer's lookups, deflated libraries) built by this run from the repository's history, and today's")
        P("with and without the bearings' modal update, for the demo's paper-PID case and its passive case")
        P("(`pid.enabled = false`). Deviation: of the peak")
        P("contact force from that case's converged value (interface-Jacobian coupling at 0.25 µs).")
        P("Real-time factor = simulated / wall time, one core: whole process (hyperfine median, min – max),")
        P("and of the stepping alone, start-up excluded (fastest run to 0.05 s minus fastest one-step run:")
        P("unpacking, loading, instantiating and initialising three FMUs drop out).")
        P("")
        P("| case | route | step | peak contact force | deviation | start-up | real-time factor, whole process | real-time factor, stepping |")
        P("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
        route_rtf = {}
        d.facts["route_rtf"] = route_rtf
        for pid, case in (("true", "paper PID"), ("false", "passive")):
            cpath = f"{W}/route_{pid}_conv.csv"
            rconv = peak_force(cpath) if os.path.exists(cpath) else None
            for key, name in ROUTES:
                path = f"{W}/route_{pid}_{key}.csv"
                if not os.path.exists(f"{R}/route_{pid}_{key}.json") or not os.path.exists(path):
                    continue
                h = float(open(f"{R}/route_{pid}_{key}_step.txt").read())
                pk = peak_force(path)
                full = hf(f"route_{pid}_{key}"); one = hf(f"route_{pid}_{key}_one")
                step_rtf = DROP_STOP / (full[1] - one[1]) if full[1] > one[1] else float("nan")
                route_rtf[(pid, key)] = (full, step_rtf, abs(pk - rconv) / rconv if rconv else float("nan"), h)
                P(f"| {case} | {name} | {h*1e6:g} µs | {pk:.1f} N | {abs(pk-rconv)/rconv*100:.2f} % | {s_(one[1])} | "
                  f"{DROP_STOP/full[0]:.3g} ({DROP_STOP/full[2]:.3g} – {DROP_STOP/full[1]:.3g}) | {step_rtf:.3g} |")
        if os.path.exists(f"{R}/route_true_ijrm_1e-5_one_unpacked.json") and os.path.exists(f"{R}/route_true_ijrm_1e-5_one.json"):
            kept, fresh = hf("route_true_ijrm_1e-5_one"), hf("route_true_ijrm_1e-5_one_unpacked")
            P("")
            P(f"The start-ups read each FMU's unpacked tree kept from an earlier run (`src/fmu/unpack_cache.rs`;")
            P(f"hyperfine's warm-up run makes it); unpacking every archive afresh (`AAB_FMU_CACHE=off`) takes the")
            P(f"paper-PID case's one-step run from {s_(kept[1])} to {s_(fresh[1])} (fastest runs; medians {s_(kept[0])} and {s_(fresh[0])}).")
        P("")
        def refs(path):
            m_ = re.search(r"I\s+refs:\s+([0-9,]+)", open(path).read()) if os.path.exists(path) else None
            return int(m_.group(1).replace(",", "")) if m_ else None
        cg_rows = []
        for pid, case in (("true", "paper PID"), ("false", "passive")):
            for key, name in ROUTES:
                full, one = refs(f"{R}/cg_{pid}_{key}.txt"), refs(f"{R}/cg_{pid}_{key}_one.txt")
                if full and one:
                    h = float(open(f"{R}/route_{pid}_{key}_step.txt").read())
                    cg_rows.append((case, name, h, full, one, (full - one) / (round(DROP_STOP / h) - 1)))
        if cg_rows:
            P("The same routes in instructions (callgrind, `I refs` of the whole `aab simulate` process, in")
            P("the same run): unlike the wall times they do not move with the host's load. Start-up = the")
            P("one-step run; per step = the difference of the two over the steps between.")
            P("")
            P("| case | route | step | instructions, whole process | start-up | per step |")
            P("| --- | --- | ---: | ---: | ---: | ---: |")
            for case, name, h, full, one, per in cg_rows:
                P(f"| {case} | {name} | {h*1e6:g} µs | {full/1e6:.0f}e6 | {one/1e6:.0f}e6 | {per/1e3:.1f}e3 |")
            P("")
        best_route = [(k, v) for k, v in route_rtf.items() if v[2] <= 0.01]
        if best_route:
            (pid, key), (full, srtf, dev, h) = max(best_route, key=lambda kv: kv[1][1])
            ok = all(route_rtf.get((p, key), (None, 0, 1))[1] >= 1 and route_rtf.get((p, key), (None, 0, 1))[2] <= 0.01 for p in ("true", "false"))
            d.targets.append(("rotor drop faster than real time at a 1 %-accurate step (stepping, both cases)", ok,
                            ", ".join(f"{'PID' if p == 'true' else 'passive'}: stepping RTF {route_rtf[(p, key)][1]:.3g}, "
                                      f"whole process {DROP_STOP/route_rtf[(p, key)][0][0]:.3g}, deviation {route_rtf[(p, key)][2]*100:.2f} %"
                                      for p in ("true", "false") if (p, key) in route_rtf) + f" ({dict(ROUTES)[key]}, {h*1e6:g} µs)"))
    P("")


def report_perf(res: Results, d: Doc) -> None:
    """Where the time goes: perf's shares by shared object and by function."""
    P, R = d.P, res.R
    if os.path.exists(f"{R}/perf_dso.txt") and os.path.getsize(f"{R}/perf_dso.txt") > 0:
        P("### Where the time goes")
        P("")
        P("`perf record` of the last route (paper PID, 10 µs) over 0.3 s simulated (the landing, then")
        P("rolling contact; start-up included but small), by shared object and by function (the FMUs")
        P("packed from the unstripped libraries so that perf names their functions; inlined functions")
        P("count in their caller):")
        P("")
        P("| shared object | share |")
        P("| --- | ---: |")
        for line in open(f"{R}/perf_dso.txt"):
            p_ = line.split()
            if len(p_) >= 2 and p_[0].endswith("%"):
                P(f"| {' '.join(p_[1:])} | {p_[0]} |")
        P("")
        P("| function | shared object | share |")
        P("| --- | --- | ---: |")
        for line in open(f"{R}/perf_symbols.txt"):
            m_ = re.match(r"\s*([0-9.]+%)\s+(\S+)\s+\[[.k]\]\s+(.*?)\s*(-\s+-\s*)?$", line)
            if m_:
                P(f"| `{m_.group(3)[:90]}` | {m_.group(2)} | {m_.group(1)} |")
        P("")
