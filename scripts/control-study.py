#!/usr/bin/env python3
"""Controller study through the master (docs/control.md, section 5).

Runs `aab simulate` on RotorAMB.fmu with two ActiveAuxiliaryBearing.fmu instances (A, B) wired
per the contract, for a rigid bearing (bearing FMUs absent: displacement inputs held at 0), the
passive bearing (pid.enabled=false) and each controller of the `controller` enumeration, and
writes docs/img/control-*.csv, control-*.md tables and control-*.png plots.

Metrics: those of `aab demo`, read from the run summary of `aab simulate --summary-json`
(crates/drop-study/src/metrics.rs: peak contact force |f_c| over A and B; contact time fraction after the event, the
AMB failure or the shock; sustained rub; backward whirl; peak bearing travel |x_b|, here against
the 100 um stroke), and the voltage saturation (share of samples after the event with a voltage
at 0 or v_max), from the recorded voltages.

usage: control-study.py AAB ROTOR_FMU BEARING_FMU OUT_DIR [--quick]
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

AAB, ROTOR, BEARING, OUT = sys.argv[1:5]
QUICK = "--quick" in sys.argv
CASES = ["rigid", "passive", "paperPid", "retunedPid", "admittance", "whirlBreaking"]
ENUM = {"paperPid": 1, "retunedPid": 2, "admittance": 3, "whirlBreaking": 4}
VMAX = 1000.0
T_FAIL = 0.01
STEP = 1e-5
UNBALANCE_DEFAULT = 3.25e-5  # RotorAMB's default m·e [kg m]


LAST_STEP = STEP  # the step the last successful run() used


def run(case, stop, sets, step=STEP):
    """One co-simulation; returns the columns of its CSV as numpy arrays, and its run summary
    under the key "summary"."""
    args = [AAB, "simulate", "--fmu", f"rotor={ROTOR}"]
    if case != "rigid":
        args += ["--fmu", f"A={BEARING}", "--fmu", f"B={BEARING}"]
        for b in "AB":
            for ax in "xy":
                args += ["--connect", f"rotor.auxBearing{b}.contactForce.{ax}={b}.contactForce.{ax}"]
                args += ["--connect", f"{b}.displacement.{ax}=rotor.auxBearing{b}.displacement.{ax}"]
                args += ["--connect", f"{b}.velocity.{ax}=rotor.auxBearing{b}.velocity.{ax}"]
            on = case != "passive"
            args += ["--set", f"{b}.pid.enabled={'true' if on else 'false'}"]
            if on:
                args += ["--set", f"{b}.controller={ENUM[case]}"]
    for k, v in sets.items():
        args += ["--set", f"rotor.{k}={v!r}"]
    # The plots' traces and the voltages; the summary's metrics record their own signals.
    rec = []
    for b in "AB":
        rec += [f"rotor.rotor{b}.x", f"rotor.rotor{b}.y"]
        rec += [f"rotor.auxBearing{b}.contactForce.x", f"rotor.auxBearing{b}.contactForce.y"]
        if case != "rigid":
            rec += [f"{b}.displacement.x", f"{b}.displacement.y"]
            rec += [f"{b}.actuator.{a}.voltage" for a in ("xNeg", "xPos", "yNeg", "yPos")]
    for r in rec:
        args += ["--record", r]
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "o.csv")
        summary_path = os.path.join(d, "s.json")
        args += ["--stop-time", str(stop), "--step", str(step), "--output", out, "--summary-json", summary_path]
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode != 0:
            # A run that fails (e.g. the rotor's contact solve after the bearing's line has
            # cavitated, outside the model's validity) is a result of the study, not its end.
            msg = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else f"exit {p.returncode}"
            print(f"FAILED {case} {sets} at h = {step:g} s: {msg}", flush=True)
            if step > STEP / 4:
                # The explicit coupling of a stiff contact (Hertz plus the housing stop, ω up
                # to ~1.2e5 rad/s against the 0.18 kg bearing) is at ωh ≈ 1 at 10 µs: in a
                # violent whirl it can diverge. Such a run is repeated at half the step.
                return run(case, stop, sets, step / 2)
            return None
        with open(out) as f:
            rows = list(csv.reader(f))
        with open(summary_path) as f:
            summary = json.load(f)
    global LAST_STEP
    LAST_STEP = step
    head = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    cols = {h: data[:, i] for i, h in enumerate(head)}
    cols["summary"] = summary
    return cols


def failed(msg="aab failed"):
    return dict(peak_contact_force_N=float("nan"), contact_time_fraction=float("nan"),
                sustained_rub=False, backward_whirl=False, whirl_rate_rad_s=float("nan"),
                peak_travel_um=float("nan"), travel_within_100um=False,
                voltage_saturation_fraction=float("nan"), status=msg)


def measure(c, t_event):
    if c is None:
        return failed()
    status = "ok" if LAST_STEP == STEP else f"ok at h = {LAST_STEP * 1e6:g} us"
    return dict(metrics(c, t_event), status=status)


def metrics(c, t_event):
    drop = c["summary"]["drop"]
    t = c["time"]
    after = t >= t_event
    sat = 0.0
    for b in "AB":
        if f"{b}.actuator.xNeg.voltage" in c:
            v = np.stack([c[f"{b}.actuator.{a}.voltage"] for a in ("xNeg", "xPos", "yNeg", "yPos")])
            s = np.any((v <= 0.0) | (v >= VMAX), axis=0)
            sat = max(sat, np.mean(s[after]))
    travel = drop["peak_bearing_displacement_m"]
    return dict(
        peak_contact_force_N=drop["peak_contact_force_N"],
        contact_time_fraction=drop["contact_time_fraction"],
        sustained_rub=drop["sustained_rub"],
        backward_whirl=drop["backward_whirl"],
        whirl_rate_rad_s=drop["whirl_rate_rad_s"],
        peak_travel_um=travel * 1e6,
        travel_within_100um=bool(travel <= 100e-6),
        voltage_saturation_fraction=sat,
    )


def write_table(name, rows, keys):
    with open(os.path.join(OUT, f"control-{name}.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: r[k] for k in keys})
    with open(os.path.join(OUT, f"control-{name}.md"), "w") as f:
        f.write("| " + " | ".join(keys) + " |\n|" + "---|" * len(keys) + "\n")
        for r in rows:
            cells = []
            for k in keys:
                v = r[k]
                cells.append(f"{v:.4g}" if isinstance(v, float) else str(v))
            f.write("| " + " | ".join(cells) + " |\n")


os.makedirs(OUT, exist_ok=True)
KEYS = ["scenario", "case", "clearance_mm", "speed_rad_s", "friction", "unbalance_kg_m", "peak_contact_force_N",
        "contact_time_fraction", "sustained_rub", "backward_whirl", "whirl_rate_rad_s",
        "peak_travel_um", "travel_within_100um", "voltage_saturation_fraction", "status"]
STOP = 0.08 if QUICK else 0.15

# 1. Rotor drop, clearance sweep at 500 rad/s, friction 0.1 (with traces for the plots).
drop_rows, traces = [], {}
for cl in ([0.5] if QUICK else [0.4, 0.5, 0.75]):
    for case in CASES:
        sets = {"amb.failureTime": T_FAIL, "clearance": cl * 1e-3, "speed": 500.0, "friction": 0.1}
        c = run(case, STOP, sets)
        m = measure(c, T_FAIL)
        m.update(scenario="drop", case=case, clearance_mm=cl, speed_rad_s=500.0, friction=0.1,
                 unbalance_kg_m=UNBALANCE_DEFAULT)
        drop_rows.append(m)
        if cl == 0.5 and c is not None:
            traces[case] = c
        print("drop", cl, case, {k: m[k] for k in ("peak_contact_force_N", "peak_travel_um", "backward_whirl")}, flush=True)
write_table("drop", drop_rows, KEYS)

# 2. 20 g shock (base motion along -y throws the rotor up), AMBs on, 10 ms pulse.
shock_rows = []
for cl in ([0.5] if QUICK else [0.4, 0.5, 0.75]):
    for case in CASES:
        sets = {"clearance": cl * 1e-3, "speed": 500.0, "friction": 0.1,
                "shock.acceleration": 20 * 9.80665, "shock.start": 0.01, "shock.duration": 0.01}
        c = run(case, 0.05 if QUICK else 0.06, sets)
        m = measure(c, 0.01)
        m.update(scenario="shock20g", case=case, clearance_mm=cl, speed_rad_s=500.0, friction=0.1,
                 unbalance_kg_m=UNBALANCE_DEFAULT)
        shock_rows.append(m)
        print("shock", cl, case, {k: m[k] for k in ("peak_contact_force_N", "peak_travel_um")}, flush=True)
write_table("shock", shock_rows, KEYS)

# 3. Whirl map: drop at 0.5 mm, speeds x friction x unbalance. Without unbalance no drop
# whirls (docs/control.md); the larger unbalances are where backward whirl establishes.
speeds = [0.0, 500.0, 1500.0] if QUICK else [0.0, 250.0, 500.0, 1000.0, 1500.0, 2000.0]
frictions = [0.1, 0.3] if QUICK else [0.1, 0.2, 0.3]
unbalances = [UNBALANCE_DEFAULT, 3e-4] if QUICK else [UNBALANCE_DEFAULT, 1e-4, 3e-4]
map_rows = []
for case in CASES:
    for sp in speeds:
        for mu in frictions:
            for ub in unbalances:
                sets = {"amb.failureTime": T_FAIL, "clearance": 0.5e-3, "speed": sp, "friction": mu,
                        "unbalance": ub}
                c = run(case, STOP, sets)
                m = measure(c, T_FAIL)
                m.update(scenario="whirl-map", case=case, clearance_mm=0.5, speed_rad_s=sp,
                         friction=mu, unbalance_kg_m=ub)
                map_rows.append(m)
    print("map", case, "backward whirl in", sum(r["backward_whirl"] for r in map_rows if r["case"] == case), "cases", flush=True)
write_table("whirl-map", map_rows, KEYS)

# Summary per controller over every case.
summary = []
for case in CASES:
    rs = [r for r in drop_rows + shock_rows + map_rows if r["case"] == case]
    summary.append(dict(
        case=case,
        runs=len(rs),
        failed_runs=sum(not r["status"].startswith("ok") for r in rs),
        runs_at_half_step=sum(r["status"].startswith("ok at") for r in rs),
        max_peak_contact_force_N=float(np.nanmax([r["peak_contact_force_N"] for r in rs])),
        mean_peak_contact_force_N=float(np.nanmean([r["peak_contact_force_N"] for r in rs])),
        mean_contact_time_fraction=float(np.nanmean([r["contact_time_fraction"] for r in rs])),
        backward_whirl_cases=sum(r["backward_whirl"] for r in rs),
        max_peak_travel_um=float(np.nanmax([r["peak_travel_um"] for r in rs])),
        cases_over_100um=sum((not r["travel_within_100um"]) and r["status"].startswith("ok") for r in rs),
        max_voltage_saturation_fraction=float(np.nanmax([r["voltage_saturation_fraction"] for r in rs])),
    ))
write_table("summary", summary, list(summary[0].keys()))

# Plots: contact force against time, orbits (drop at 0.5 mm, 500 rad/s, mu 0.1), whirl map.
fig, ax = plt.subplots(figsize=(9, 5))
for case, c in traces.items():
    f = np.hypot(c["rotor.auxBearingA.contactForce.x"], c["rotor.auxBearingA.contactForce.y"])
    ax.plot(c["time"] * 1e3, f, label=case, lw=0.8)
ax.set_xlabel("time [ms]")
ax.set_ylabel("|contact force| at A [N]")
ax.set_title("Rotor drop at 10 ms, clearance 0.5 mm, 500 rad/s, friction 0.1")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(OUT, "control-contact-force.png"), dpi=110)

fig, axs = plt.subplots(2, 3, figsize=(12, 8))
for ax, (case, c) in zip(axs.flat, traces.items()):
    bx = c.get("A.displacement.x", np.zeros_like(c["time"]))
    by = c.get("A.displacement.y", np.zeros_like(c["time"]))
    ax.plot((c["rotor.rotorA.x"] - bx) * 1e3, (c["rotor.rotorA.y"] - by) * 1e3, lw=0.5)
    th = np.linspace(0, 2 * math.pi, 200)
    ax.plot(0.5 * np.cos(th), 0.5 * np.sin(th), "k--", lw=0.8)
    ax.set_aspect("equal")
    ax.set_title(case)
    ax.set_xlabel("x rel. bearing A [mm]")
    ax.set_ylabel("y [mm]")
fig.tight_layout()
fig.savefig(os.path.join(OUT, "control-orbits.png"), dpi=110)

fig, axs = plt.subplots(1, len(CASES), figsize=(3 * len(CASES), 4.2), sharey=True)
for ax, case in zip(axs, CASES):
    rows_yx = [(ub, mu) for ub in unbalances for mu in frictions]
    grid = np.zeros((len(rows_yx), len(speeds)))
    for r in map_rows:
        if r["case"] == case:
            grid[rows_yx.index((r["unbalance_kg_m"], r["friction"])), speeds.index(r["speed_rad_s"])] = (
                float("nan") if not r["status"].startswith("ok")
                else 2 if r["backward_whirl"] else (1 if r["sustained_rub"] else 0))
    ax.imshow(grid, origin="lower", vmin=0, vmax=2, cmap="RdYlGn_r", aspect="auto")
    ax.set_xticks(range(len(speeds)), [f"{s:.0f}" for s in speeds], rotation=60)
    ax.set_yticks(range(len(rows_yx)), [f"e {ub:.2g}, μ {mu}" for ub, mu in rows_yx])
    ax.set_title(case)
    ax.set_xlabel("speed [rad/s]")
axs[0].set_ylabel("unbalance m·e [kg m], friction")
fig.suptitle("drop at 0.5 mm: green no sustained rub, yellow sustained rub, red backward whirl, white failed run")
fig.tight_layout()
fig.savefig(os.path.join(OUT, "control-whirl-map.png"), dpi=110)
print("wrote", OUT)
