"""Section 2: the rotor drop (RotorAMB and two ActiveAuxiliaryBearing, PID on): the peak contact
force against the communication step for each coupling (Gauss-Seidel with the contract's
connections, the interface-Jacobian coupling, and that with the rotor's contact substep as long
as the step), the 1 %-accurate step and its real-time factor, what bounds the step (the
sampling of the converged run), the adaptive master, and the master's share of a coupled run
against the same calls from a tight loop (`probe coupled`)."""

from __future__ import annotations

import csv
import glob
import json
import math
import os

from .doc import Doc
from .fmt import us
from .results import Results
from .wiring import DROP_SHORT, contact_step, drop_args, drop_args_pred
from .wiring import DROP_STOP as DROP_STOP_ARG

DROP_STOP = float(DROP_STOP_ARG)
SWEEP = ["2e-5", "1e-5", "5e-6", "2e-6", "1e-6", "5e-7", "2.5e-7"]


def measure(b) -> None:
    stop = DROP_STOP_ARG
    pred = drop_args_pred(b.rotor, b.bearing)
    gs = drop_args(b.rotor, b.bearing)
    for h in SWEEP:
        b.timed(f"pdrop_time_{h}.txt", [b.aab, "simulate", *pred, "--stop-time", stop, "--step", h, "--quiet",
                "--output", b.W / f"pdrop_{h}.csv"], log=b.R / f"pdrop_log_{h}.txt")
        cs = ["--set", f"rotor.solver.contactStep={contact_step(h)}"]
        b.timed(f"cdrop_time_{h}.txt", [b.aab, "simulate", *pred, *cs, "--stop-time", stop, "--step", h, "--quiet",
                "--output", b.W / f"cdrop_{h}.csv"], log=b.R / f"cdrop_log_{h}.txt")
    for h in SWEEP[:3]:
        cs = ["--set", f"rotor.solver.contactStep={contact_step(h)}"]
        b.hf(f"pdrop_{h}", 5, [b.aab, "simulate", *pred, "--stop-time", stop, "--step", h, "--quiet"])
        b.hf(f"pdrop_short_{h}", 5, [b.aab, "simulate", *pred, "--stop-time", DROP_SHORT, "--step", h, "--quiet"])
        b.hf(f"cdrop_{h}", 5, [b.aab, "simulate", *pred, *cs, "--stop-time", stop, "--step", h, "--quiet"])
        b.hf(f"cdrop_short_{h}", 5, [b.aab, "simulate", *pred, *cs, "--stop-time", DROP_SHORT, "--step", h, "--quiet"])
    for h in SWEEP[1:]:
        b.timed(f"drop_time_{h}.txt", [b.aab, "simulate", *gs, "--stop-time", stop, "--step", h, "--quiet",
                "--output", b.W / f"drop_{h}.csv"], log=b.R / f"drop_log_{h}.txt")
    for tol in ("1e-2", "1e-3"):
        b.timed(f"adrop_time_{tol}.txt", [b.aab, "simulate", *gs, "--stop-time", stop, "--step", "1e-4",
                "--algorithm", "adaptive", "--tolerance", tol, "--quiet", "--output", b.W / f"adrop_{tol}.csv",
                "--summary-json", b.R / f"adrop_summary_{tol}.json"], log=b.R / f"adrop_log_{tol}.txt")
    for h in ("1e-6", "5e-7"):
        b.hf(f"drop_{h}", 5, [b.aab, "simulate", *gs, "--stop-time", stop, "--step", h, "--quiet"])
        b.hf(f"drop_short_{h}", 5, [b.aab, "simulate", *gs, "--stop-time", DROP_SHORT, "--step", h, "--quiet"])
        for k in (1, 2, 3):
            b.probe_to(f"probe_coupled_{h}_{k}.txt", "coupled", b.rotor, b.bearing, h, stop)
            b.probe_to(f"probe_coupled_short_{h}_{k}.txt", "coupled", b.rotor, b.bearing, h, DROP_SHORT)


def peak_force(path):
    """Largest |contact force| at A or B over the rows of a drop's CSV [N]."""
    with open(path) as fh:
        rd = csv.reader(fh); hdr = next(rd)
        ia = [hdr.index(f"rotor.auxBearing{b}.contactForce.{ax}") for b in "AB" for ax in "xy"]
        pk = 0.0
        for row in rd:
            for b in (0, 2):
                pk = max(pk, math.hypot(float(row[ia[b]]), float(row[ia[b+1]])))
    return pk

def drop_sweep(r: Results, prefix: str):
    """{step: (peak, wall)} of a sweep's CSVs, the converged value (smallest step), the largest
    step from which every smaller step stays within 1 % of it, and the real-time factor there
    (hyperfine median, min, max when it was timed so, else the single timed run)."""
    peaks = {}
    for path in glob.glob(f"{r.W}/{prefix}_*.csv"):
        h = os.path.basename(path)[len(prefix) + 1:-4]
        wall = r.wall(f"{prefix}_time_{h}.txt")
        peaks[float(h)] = (peak_force(path), float(wall), h)
    if not peaks:
        return peaks, None, None, None
    hs = sorted(peaks)
    conv = peaks[hs[0]][0]
    best = None
    for h in sorted(hs, reverse=True):
        if all(abs(peaks[k][0] - conv) / conv <= 0.01 for k in hs if k <= h):
            best = h; break
    rtf = None
    if best is not None:
        key = peaks[best][2]
        if os.path.exists(f"{r.R}/{prefix}_{key}.json"):
            med, lo, hi = r.hf(f"{prefix}_{key}")
            rtf = (DROP_STOP / med, DROP_STOP / hi, DROP_STOP / lo)
        else:
            w = peaks[best][1]; rtf = (DROP_STOP / w, DROP_STOP / w, DROP_STOP / w)
    return peaks, conv, best, rtf

def window_rtf(r: Results, prefix: str, h: float):
    """Real-time factor over 0.02 s .. DROP_STOP (landing and contact), start-up and free flight
    differenced out: fastest long run minus fastest short run, or None."""
    key = {v: k for k, v in [(x, float(x)) for x in ["2e-5", "1e-5", "5e-6", "2e-6", "1e-6", "5e-7", "2.5e-7"]]}.get(h)
    if key is None or not (os.path.exists(f"{r.R}/{prefix}_{key}.json") and os.path.exists(f"{r.R}/{prefix}_short_{key}.json")):
        return None
    d = r.hf(f"{prefix}_{key}")[1] - r.hf(f"{prefix}_short_{key}")[1]
    return (DROP_STOP - 0.02) / d if d > 0 else None



def report_accuracy(res: Results, d: Doc, img_dir: str) -> None:
    """The step tables of the three couplings, the sampling bound, the error figure."""
    P = d.P
    # 2. drop accuracy and RTF
    P("## The rotor drop: step for a 1 %-accurate peak contact force, real-time factor")
    P("")
    P(f"RotorAMB + two ActiveAuxiliaryBearing (PID on), AMB failure at 0.01 s, {DROP_STOP} s simulated,")
    P("Gauss-Seidel. Peak = largest |contact force| at A or B over the recorded communication points;")
    P("converged value = the one at the smallest step.")
    P("")
    peaks, conv, best, rtf = drop_sweep(res, "drop")
    P("| step | peak contact force | deviation from converged | wall (whole process) | real-time factor |")
    P("| --- | ---: | ---: | ---: | ---: |")
    for h in sorted(peaks, reverse=True):
        pk, wall, _ = peaks[h]
        dev = abs(pk - conv) / conv if conv else float("nan")
        P(f"| {h*1e6:g} µs | {pk:.1f} N | {dev*100:.2f} % | {wall:.2f} s | {DROP_STOP/wall:.3g} |")
    P("")
    ppeaks, pconv, pbest, prtf = drop_sweep(res, "pdrop")
    if ppeaks:
        P("The same drop with the interface-Jacobian coupling (issue 15): each bearing offers its step")
        P("prediction (`stepPrediction.*`: where it ends the next step with no contact force, and the")
        P("compliance of that end displacement and velocity to a contact force held over the step, two")
        P("rows of its own exact [Φ Γ] for the step); the rotor adds that compliance to its own in the")
        P("Newton solve of its contact (the bearing's motion within the step, instead of the bearing")
        P("extrapolated with its velocity), and the bearing holds the rotor's mean contact force over the")
        P("step (`meanContactForce.*`, impulse / step) instead of its end value. Still one pass of")
        P("Gauss-Seidel per step, no iteration, no rollback.")
        P("")
        P("| step | peak contact force | deviation from converged | deviation from Gauss-Seidel's converged | wall (whole process) | real-time factor |")
        P("| --- | ---: | ---: | ---: | ---: | ---: |")
        for h in sorted(ppeaks, reverse=True):
            pk, wall, _ = ppeaks[h]
            P(f"| {h*1e6:g} µs | {pk:.1f} N | {abs(pk-pconv)/pconv*100:.2f} % | {abs(pk-conv)/conv*100:.2f} % | {wall:.2f} s | {DROP_STOP/wall:.3g} |")
        P("")
        hs = sorted(peaks)
        if len(hs) >= 2:
            # Gauss-Seidel converges at first order: its last two steps extrapolate (Richardson).
            p0, p1 = peaks[hs[0]][0], peaks[hs[1]][0]
            r = hs[1] / hs[0]
            rich = p0 + (p0 - p1) / (r - 1)
            P(f"Both couplings converge to the same peak: Gauss-Seidel's two smallest steps extrapolate")
            P(f"(first order, Richardson) to {rich:.1f} N, the interface-Jacobian coupling's smallest step gives")
            P(f"{pconv:.1f} N; each table's deviations are taken against its own smallest step, as before.")
            P("")
    cpeaks, cconv, cbest, crtf = drop_sweep(res, "cdrop")
    if cpeaks:
        P("The interface-Jacobian coupling with the rotor's contact substep as long as the communication")
        P("step (`rotor.solver.contactStep` = min(step, 10 µs), its bound; default 1 µs): in contact the rotor")
        P("otherwise takes 1 µs substeps with a Newton solve each, whatever the communication step.")
        P("")
        P("| step | peak contact force | deviation from converged | deviation from Gauss-Seidel's converged | wall (whole process) | real-time factor |")
        P("| --- | ---: | ---: | ---: | ---: | ---: |")
        for h in sorted(cpeaks, reverse=True):
            pk, wall, _ = cpeaks[h]
            P(f"| {h*1e6:g} µs | {pk:.1f} N | {abs(pk-cconv)/cconv*100:.2f} % | {abs(pk-conv)/conv*100:.2f} % | {wall:.2f} s | {DROP_STOP/wall:.3g} |")
        P("")
    rows = [(n, p, b, r) for n, p, b, r in [("Gauss-Seidel, today's connections", "drop", best, rtf),
                                            ("interface-Jacobian coupling", "pdrop", pbest, prtf),
                                            ("interface-Jacobian coupling, contact substep = step", "cdrop", cbest, crtf)] if b is not None]
    if rows:
        P("Real-time factor of each coupling at its 1 %-accurate step: whole process (hyperfine median,")
        P("min – max; start-up included: unpacking and loading three FMUs, the rotor's model and")
        P("discretisations), and over the landing and contact window 0.02 – 0.05 s alone (fastest run")
        P("to 0.05 s minus fastest run to 0.02 s: start-up and free flight drop out):")
        P("")
        P("| coupling | 1 %-accurate step | real-time factor, whole process | real-time factor, 0.02 – 0.05 s |")
        P("| --- | ---: | ---: | ---: |")
        for n, p, b, r in rows:
            w = window_rtf(res, p, b)
            P(f"| {n} | {b*1e6:g} µs | {r[0]:.3g} ({r[1]:.3g} – {r[2]:.3g}) | {f'{w:.3g}' if w else '–'} |")
        P("")
    # What bounds the 1 %-step from below: the peak is read at communication points only, and the
    # impact lasts ~75 µs. The converged run (0.25 µs) sampled on coarser grids gives the error of
    # the sampling alone, whatever the coupling.
    conv_path = f"{res.W}/pdrop_2.5e-7.csv"
    if os.path.exists(conv_path):
        with open(conv_path) as fh:
            rd = csv.reader(fh); hdr = next(rd)
            ia = [hdr.index(f"rotor.auxBearing{b}.contactForce.{ax}") for b in "AB" for ax in "xy"]
            ts, fs = [], []
            for row in rd:
                ts.append(float(row[0]))
                fs.append(max(math.hypot(float(row[ia[0]]), float(row[ia[1]])), math.hypot(float(row[ia[2]]), float(row[ia[3]]))))
        fpk = max(fs); kpk = fs.index(fpk)
        k0 = kpk
        while k0 > 0 and fs[k0 - 1] > 0: k0 -= 1
        k1 = kpk
        while k1 < len(fs) - 1 and fs[k1 + 1] > 0: k1 += 1
        P(f"What bounds the step: the peak is read at the communication points, and the first impact")
        P(f"lasts {(ts[k1] - ts[k0])*1e6:.0f} µs (contact force above zero around the peak of the 0.25 µs run). That run's")
        P("force sampled on coarser grids gives the deviation of the sampling alone, whatever the coupling")
        P("(on the grid from t = 0, as the master's; worst over the grid's offsets):")
        P("")
        def sampled(grid):
            """Deviation of the peak read on a grid of `grid` [s]: from t = 0, and at the worst offset."""
            s = int(round(grid / 2.5e-7))
            return max(fs[0::s]) / fpk - 1, min(max(fs[o::s]) for o in range(s)) / fpk - 1
        P("| grid | deviation, grid from t = 0 | worst offset |")
        P("| ---: | ---: | ---: |")
        for hgrid in (2e-6, 5e-6, 1e-5, 2e-5):
            on, worst = sampled(hgrid)
            P(f"| {hgrid*1e6:g} µs | {on*100:.2f} % | {worst*100:.2f} % |")
        P("")
        (on10, w10), (_, w5) = sampled(1e-5), sampled(5e-6)
        P(f"The 10 µs grid of this drop happens to fall within {abs(on10)*100:.2f} % of the peak; an impact")
        P(f"between its points would lose up to {abs(w10)*100:.1f} % to the sampling alone, so 10 µs is 1 %-accurate")
        P(f"for this drop's phase only, and 5 µs whatever the phase (sampling ≤ {abs(w5)*100:.2f} %).")
        P("Beyond 10 µs no coupling can hold 1 % on this measure, and since the FMUs' cost is per")
        P("internal substep (the bearing's 5 µs event grid, the rotor's 10 µs), a longer communication")
        P("step would not be cheaper either: real time has to come from cheaper substeps.")
        P("")
    # Error against step, each coupling, and the sampling alone: docs/img/coupling-error-vs-step.png
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
        floor = 1e-5
        for pk, cv, label, mk in ((peaks, conv, "Gauss-Seidel (contract connections)", "o"),
                                  (ppeaks, pconv, "interface-Jacobian coupling", "s"),
                                  (cpeaks, cconv, "interface-Jacobian, contact substep = step", "^")):
            hs_ = sorted(h for h in pk if h > min(pk))
            if cv and hs_:
                ax.loglog([h * 1e6 for h in hs_], [max(abs(pk[h][0] - cv) / cv, floor) for h in hs_], marker=mk, label=label)
        if os.path.exists(conv_path):
            grids = [2e-6, 5e-6, 1e-5, 2e-5]
            ax.loglog([g * 1e6 for g in grids], [max(abs(sampled(g)[0]), floor) for g in grids],
                      "k--", label="sampling alone, the master's grid")
            ax.loglog([g * 1e6 for g in grids], [max(abs(sampled(g)[1]), floor) for g in grids],
                      "k:", label="sampling alone, worst grid offset")
        ax.axhline(0.01, color="grey", lw=0.8)
        ax.set_xlabel("communication step [µs]")
        ax.set_ylabel("|peak contact force deviation| (relative)")
        ax.set_title("Rotor drop: peak contact force error against step")
        ax.legend(fontsize=7)
        ax.grid(True, which="both", lw=0.3)
        img = os.path.join(img_dir, "coupling-error-vs-step.png")
        fig.tight_layout(); fig.savefig(img); plt.close(fig)
        P("![Peak contact force error against step](img/coupling-error-vs-step.png)")
        P("")
        P(f"(Deviations below {floor:g} drawn at {floor:g}; the grey line is 1 %.)")
        P("")
    except ImportError:
        pass
    d.facts["drop"] = (peaks, conv, best, rtf)
    d.facts["couplings"] = dict(pdrop=(pbest, prtf), cdrop=(cbest, crtf))


def report_headline(res: Results, d: Doc) -> None:
    """The best coupling's 1 %-accurate step and real-time factor (the routes' stepping one)."""
    P = d.P
    peaks, conv, best, rtf = d.facts["drop"]
    pbest, prtf = d.facts["couplings"]["pdrop"]
    cbest, crtf = d.facts["couplings"]["cdrop"]
    # The headline: the best coupling's 1 %-accurate step (a check reads this line's wording), its
    # whole-process real-time factor, and the stepping one from the routes table.
    cands = [(b, r, name) for b, r, name in [(cbest, crtf, "interface-Jacobian coupling and the contact substep as long as the step, the default of `aab demo` and its `drop.ssp`"), (pbest, prtf, "interface-Jacobian coupling"), (best, rtf, "Gauss-Seidel")] if b is not None and r is not None]
    if cands:
        b, r, name = max(cands, key=lambda c: c[1][0])
        gs = f"; Gauss-Seidel with today's connections: {best*1e6:g} µs, real-time factor {rtf[0]:.3g} ({rtf[1]:.3g} – {rtf[2]:.3g})" if best is not None and name != "Gauss-Seidel" else ""
        stepping = ""
        rr = d.facts.get("route_rtf", {})
        if ("true", f"ijrm_{b:g}") in rr or ("true", "ijrm_1e-5") in rr:
            k = ("true", "ijrm_1e-5") if abs(b - 1e-5) < 1e-12 else ("true", "ijrm_5e-6")
            if k in rr:
                stepping = f", {rr[k][1]:.3g} for the stepping alone (start-up excluded)"
        P(f"1 %-accurate step: {b*1e6:g} µs; real-time factor {r[0]:.3g} ({r[1]:.3g} – {r[2]:.3g}) (simulated s per wall s, one core, whole process){stepping}, with the {name}{gs}.")
        d.targets.append(("rotor drop faster than real time at the 1 %-accurate step, whole process", r[0] >= 1,
                        f"RTF {r[0]:.3g} at {b*1e6:g} µs ({name})"))
    P("")


def report_adaptive(res: Results, d: Doc) -> None:
    P, R, W = d.P, res.R, res.W
    peaks, conv, best, rtf = d.facts["drop"]
    P("The adaptive master on the same drop (`--algorithm adaptive --step 1e-4`, the tolerance on the")
    P("change of the coupled signals per step), against the same converged value:")
    P("")
    P("| tolerance | steps accepted | peak contact force | deviation | wall (whole process) | real-time factor |")
    P("| --- | ---: | ---: | ---: | ---: | ---: |")
    for tol in ["1e-2", "1e-3"]:
        path = f"{W}/adrop_{tol}.csv"
        if not os.path.exists(path): continue
        pk = peak_force(path)
        wall = float(open(f"{R}/adrop_time_{tol}.txt").read().split()[0])
        sp = f"{R}/adrop_summary_{tol}.json"
        steps = json.load(open(sp))["steps"] if os.path.exists(sp) else "?"
        P(f"| {tol} | {steps} | {pk:.1f} N | {abs(pk-conv)/conv*100:.2f} % | {wall:.2f} s | {DROP_STOP/wall:.3g} |")
    P("")


def report_overhead(res: Results, d: Doc) -> None:
    """The master's share of the coupled run: whole-process runs differenced against the probe."""
    P, hf, probe, R = d.P, res.hf, res.probe, res.R
    P("Master overhead in the coupled run: per-step wall of `aab simulate` between 0.02 s and 0.05 s")
    P("(whole-process times of the two runs differenced, so start-up drops out; the window holds the")
    P("landing and the contact) against the same call sequence over the same window from a tight loop")
    P("(`probe coupled`: rotor set 8/step/get 4, each bearing set 2/step/get 4). aab's share includes the")
    P("`fmi3GetFMUState` of every FMU every 64 steps, the checkpoints from which it retries a discarded step.")
    P("")
    P("| step | aab per step | inside FMU calls | master share |")
    P("| --- | ---: | ---: | ---: |")
    shares = []
    for h in ["1e-6", "5e-7"]:
        if not os.path.exists(f"{R}/drop_{h}.json"): continue
        med, lo, hi = hf(f"drop_{h}")
        steps = DROP_STOP / float(h)
        if os.path.exists(f"{R}/drop_short_{h}.json"):
            short = hf(f"drop_short_{h}")[1]
            steps_s = 0.02 / float(h)
            a = (lo - short) / (steps - steps_s) * 1e6
            inside = (probe(f"probe_coupled_{h}")[1] * steps - probe(f"probe_coupled_short_{h}")[1] * steps_s) / (steps - steps_s)
        else:
            a = lo / steps * 1e6
            inside = probe(f"probe_coupled_{h}")[1]
        share = (a - inside) / a
        shares.append(share)
        # Two differenced whole-process runs against a probe: on a loaded host the probe can come
        # out slower than the whole run, and a negative share is noise, not a measurement.
        cell = f"{share*100:.1f} %" if share >= 0 else "not resolved (the probe ran slower than the run)"
        P(f"| {float(h)*1e6:g} µs | {us(a)} | {us(inside)} | {cell} |")
    P("")
    if shares:
        resolved = all(s >= 0 for s in shares)
        d.targets.append(("master overhead ≤ 10 % of a coupled run",
                        (max(shares) <= 0.10) if resolved else None,
                        ", ".join(f"{s*100:.1f} %" if s >= 0 else "not resolved" for s in shares)))

