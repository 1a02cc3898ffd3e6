"""Model Exchange of our FMUs in fmpy's CVode (issue 25): wall time, CVode's counters, the
step-limiting states and the deviation from Co-Simulation, for ActiveAuxiliaryBearing (the
issue's case) and RotorAMB, FMI 3.0 and 2.0. Each FMU is measured by `tools/me_fmpy.py` in a
process of its own (it wraps fmpy's CVode solver) into `results/me/me_<tag>.json`.
`BENCH_ME_RUNS=N`: wall-time repetitions of each ME run (default 3)."""

from __future__ import annotations

import json
import os
import statistics
import subprocess

from .doc import Doc
from .results import Results
from .single import TOOLS

# bearing_cut: the case with the line's modes above 5 kHz at their static value
# (line.modeCutoff, which needs line.cavitation = false; docs/physics.md section 12), against the
# CS run with the same parameters.
CUT = ["line.modeCutoff=5000", "line.cavitation=false"]

# (case of tools/me_fmpy.py, model identifier, FMI version folder under target/fmu, tag, start values)
CASES = [("bearing", "ActiveAuxiliaryBearing", "", "bearing", []),
         ("bearing", "ActiveAuxiliaryBearing", "fmi2/", "bearing_fmi2", []),
         ("bearing", "ActiveAuxiliaryBearing", "", "bearing_cut", CUT),
         ("bearing", "ActiveAuxiliaryBearing", "fmi2/", "bearing_cut_fmi2", CUT),
         ("rotor", "RotorAMB", "", "rotor", []), ("rotor", "RotorAMB", "fmi2/", "rotor_fmi2", []),
         ("rotor", "RotorAMB", "", "rotor_exact", None)]


def measure(b) -> None:
    runs = os.environ.get("BENCH_ME_RUNS", "3")
    out = b.R / "me"
    if not b.dry_run:
        out.mkdir(parents=True, exist_ok=True)
    for case, ident, v, tag, start in CASES:
        # None: CVode given the FMU's own Jacobian (its directional derivatives).
        extra = ["--exact-jacobian"] if start is None else ["--start", *start] if start else []
        rc = b.run([b.py, TOOLS / "me_fmpy.py", case, b.root / f"target/fmu/{v}{ident}.fmu", "--runs", runs,
                    *extra, "--json", out / f"me_{tag}.json"], check=False, cwd=b.root,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if rc != 0:
            b.log(f"me-fmpy: {tag} failed")


def report(res: Results, d: Doc) -> None:
    """The section "Model Exchange in fmpy's CVode (issue 25)"; an FMU whose run failed gets a
    row that says so."""
    P = d.P

    def load(tag):
        p = os.path.join(res.R, "me", f"me_{tag}.json")
        if not os.path.exists(p):
            return None
        with open(p) as fh:
            return json.load(fh)
    P("## Model Exchange in fmpy's CVode (issue 25)")
    P("")
    P("fmpy 0.3.32, `simulate_fmu(..., fmi_type='ModelExchange', solver='CVode', relative_tolerance=1e-6)`,")
    P("whole `simulate_fmu` call (median of the runs; `scripts/bench.sh --section me-fmpy`, `python/aab_bench/me_fmpy.py`).")
    P("Bearing: `contactForce.y = -100 N` from t = 0, 0.05 s, output every 0.1 ms, against Co-Simulation")
    P("at 10 µs. Rotor: `amb.failureTime = 0.01` onto fixed bearings, 0.03 s, output every 10 µs, against")
    P("Co-Simulation at 1 µs. Deviation: the largest over the outputs (the step prediction left out: it")
    P("predicts a communication step, which Model Exchange has not; for the rotor also the samples")
    P("the two next to the AMBs' failure, see `python/aab_bench/tools/me_fmpy.py`) of |ME − CS| over the output's")
    P("range. The wall times move several-fold with the shared host's load (this run: a load average of")
    P("~10 on 2 cores); CVode's counts do not.")
    P("")
    P("| FMU | ME wall | CS wall | CVode steps | f calls | Jacobians (f calls in them) | error-test failures | root-function calls | largest deviation | step-limiting states (share of the weighted local error) |")
    P("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |")
    for tag, name in [("bearing", "ActiveAuxiliaryBearing (FMI 3.0)"), ("bearing_fmi2", "ActiveAuxiliaryBearing (FMI 2.0)"),
                      ("bearing_cut", "ActiveAuxiliaryBearing, `line.modeCutoff` = 5 kHz (FMI 3.0)"),
                      ("bearing_cut_fmi2", "ActiveAuxiliaryBearing, `line.modeCutoff` = 5 kHz (FMI 2.0)"),
                      ("rotor", "RotorAMB (FMI 3.0)"), ("rotor_fmi2", "RotorAMB (FMI 2.0)"),
                      ("rotor_exact", "RotorAMB, CVode given the FMU's Jacobian (`--exact-jacobian`, FMI 3.0)")]:
        m = load(tag)
        if m is None:
            P(f"| {name} | failed | | | | | | | | |"); continue
        c = m["cvode"]
        lim = ", ".join(f"`{n}` {s:.2f}" for n, s in m["limiting"][:2])
        P(f"| {name} | {statistics.median(m['me_wall']):.2f} s | {m['cs_wall']:.2f} s | {c['NumSteps']} | {c['NumRhsEvals']} | "
          f"{c['NumJacEvals']} ({c['NumLinRhsEvals']}) | {c['NumErrTestFails']} | {c['NumGEvals']} | {m['max_rel_deviation']:.1e} | {lim} |")
    P("")
    P("Where CVode's time goes (the bearing). Every step costs at least one right-hand side and one")
    P("root-function call through fmpy's Python callbacks (some 0.1 ms each here, whatever the FMU does")
    P("inside), and every Jacobian one call per state: fmpy 0.3.32 builds CVode's dense difference")
    P("Jacobian (`SUNDenseMatrix`, no `CVodeSetJacFn`, `fmpy/sundials/__init__.py`) and never calls")
    P("`fmi3GetDirectionalDerivative`, whatever `providesDirectionalDerivatives` says; it reads the")
    P("nominals (absolute tolerance = rtol × nominal) and nothing of the declared sparsity. So in fmpy")
    P("only the number of steps pays, and the steps are set by the line: the two branches next to the")
    P("plugs (`state.yNeg.line.q[9]`, `state.yPos.line.q[9]`) carry nearly all of the weighted local")
    P("error at every step, at about one step per 0.8 µs over the 0.05 s. They are the lumped line's")
    P("highest modes: the rest regime's eigenvalues above 10 kHz (10.4, 17.3, 22.2, 47.3, 92.4 kHz, one pair")
    P("per line) have damping ratios of 1e-4 down to 3e-6 (47.3 kHz: a decay time of ~1 s), so what the")
    P("step input excites rings through the whole run, and BDF at rtol 1e-6 resolves it at some 25 steps a")
    P("period of the 47 kHz mode. They are discretisation (the line's resolution), far above the")
    P("specification's 1 kHz band, and the first lever for any stiff solver.")
    P("")
    P("What each route did, measured once on this case (issue 25; before: the FMU of d498d34, the same")
    P("counts as today's, 26–31 s on this shared host, 27 s in the issue):")
    P("")
    P("- Exact directional derivatives (FMI 3.0 and 2.0, ME and CS, `providesDirectionalDerivatives=\"true\"`,")
    P("  `tests/fmu_directional.rs`): no change in fmpy, which does not call them (the same 59433 steps,")
    P("  1015 Jacobians); they are for importers that do (OpenModelica's and Dymola's ME import can, aab")
    P("  can once its integrator asks for them).")
    P("- Declared sparsity (`dependencies`/`dependenciesKind` on every state derivative and output, FMI 3.0")
    P("  and 2.0): no change in fmpy, which does not read it. With the full ladder alone it was 2.7 entries")
    P("  per derivative instead of 114 knowns, and a Jacobian coloured by it took 8 right-hand sides (greedy")
    P("  colouring) instead of 108; since the lists also cover `line.modeCutoff`'s reduced line (a fixed")
    P("  parameter: the description holds for every value), whose line rows are dense within the line,")
    P("  it is 20.2 entries per derivative (at most 29) and 28 right-hand sides.")
    cut = load("bearing_cut")
    if cut is not None:
        c = cut["cvode"]
        lim = ", ".join(f"`{n}` {v:.2f}" for n, v in cut["limiting"][:2])
        P("- The line's modes above a cut-off at their static value (route 2, `line.modeCutoff`, VR 85,")
        P("  docs/physics.md section 12; off by default, since it needs `line.cavitation = false`): at")
        P(f"  5 kHz (`tools/me_fmpy.py bearing FMU --start {' '.join(f'{k}={str(v).lower()}' for k, v in cut['start'].items())}`),")
        P(f"  {c['NumSteps']} steps, {c['NumJacEvals']} Jacobians (the `line.modeCutoff` rows above), every output within")
        P(f"  {cut['max_rel_deviation']:.1e} of its range of the CS run with the same parameters; against the full line's")
        P("  CS run 2.8e-3 (the reduction's own change of the transient, at the 3.3 and 3.8 kHz modes next")
        P(f"  to the cut-off, docs/physics.md). The step-limiting states are now {lim}: the")
        P("  32/36 kHz plug-contact modes (k_c = 1 GN/m on m_p = 25 g, damping 0.049 and 0.035), physics")
        P("  that no line cut-off reaches (measured once at cut-offs of 2, 3, 4 kHz: 15872, 16140, 15772")
        P("  steps).")
    P("- Nominals: today's are consistent with the 100 N response (displacements and velocities peak at")
    P("  10–20 nominals, pressures at 0.5). Loosening displacements ×10 and velocities and flows ×20 (tried,")
    P("  not kept: it only loosens the absolute tolerance) took the run from 59433 to 48650 steps, still")
    P("  limited by `line.q[9]`: the nominals are not the lever.")
    P("")
    P("Before and after issue 25 (before: d498d34; the counts are the solver's, independent of the host):")
    P("")
    P("| case | before | after | why |")
    P("| --- | --- | --- | --- |")
    P("| bearing, fmpy CVode ME (the issue's case) | 59433 steps, 1015 Jacobians, 27 s (issue), 26–31 s here | the same counts (table above; its wall times are a loaded host's) | fmpy uses neither the directional derivatives nor the sparsity |")
    rotor, exact = load("rotor"), load("rotor_exact")
    if rotor is not None and exact is not None:
        c, e = rotor["cvode"], exact["cvode"]
        P(f"| rotor, fmpy CVode ME (onto fixed bearings) | 3442 steps, 82 Jacobians (4100 f calls in them; the FMU of 69c9695) | {c['NumSteps']} steps, {c['NumJacEvals']} Jacobians; with the FMU's exact Jacobian given to CVode (`--exact-jacobian`) {e['NumSteps']} steps, {e['NumJacEvals']} Jacobians ({e['NumLinRhsEvals']} f calls in them) | fmpy does not call the directional derivatives (below) |")
    else:
        P("| rotor, fmpy CVode ME (onto fixed bearings) | 3442 steps, 82 Jacobians | failed | |")
    P("| aab all-ME drop, rtol 1e-6 (`--interface '*=me'`) | 50199 steps, 24.08 s (the drop table above; the integrator of 69c9695) | the drop table above | aab's integrator assembles the Jacobian from the FMUs' directional derivatives and the declared sparsity and factorises it sparse (`--me-jacobian`, `--me-lu`) |")
    if cut is not None:
        c = cut["cvode"]
        P(f"| bearing, fmpy CVode ME, `line.modeCutoff` = 5 kHz, `line.cavitation` = false | (no such parameter) | {c['NumSteps']} steps, {c['NumJacEvals']} Jacobians, {statistics.median(cut['me_wall']):.2f} s (table above) | the line's 10–92 kHz modes at their static value; the plugs' 32/36 kHz contact modes now set the step |")
    P("")
    P("- RotorAMB provides exact directional derivatives too (FMI 3.0 and 2.0, ME and CS: the contact law")
    P("  of eq. 2-4 and its regularised friction differentiated at the point, `crates/rotor/src/ode_jacobian.rs`)")
    P("  and its ME sparsity (25.6 knowns per derivative of 58; the 20 modal accelerations dense, the contact")
    P("  coupling both planes). fmpy ignores them, as it did the bearing's: the same counts as before. Given")
    P("  to CVode as its Jacobian function (`tools/me_fmpy.py rotor FMU --exact-jacobian`: one")
    P("  `fmi3GetDirectionalDerivative` per column) they save steps (the RotorAMB rows above; the difference")
    P("  Jacobian is poor in contact, where the law's stiffness changes within a difference step) and every")
    P("  right-hand side of the Jacobians; in fmpy the wall time does not follow, a column through its Python")
    P("  wrapper costing about what a right-hand side does. An importer that calls from C gets the steps.")
    P("  The rotor's largest deviation is `auxBearing*.contactArc` before and after: a √ of the peak normal")
    P("  force, sampled at the ME run's output points, over each 1 µs step in the CS run.")
    P("- Left: the issue's ≤ 1.3 s. Route 2 (the line's modes above a cut-off) removes the line's share")
    P("  of the steps; the plugs' contact modes set the rest. It is off by default: the reduction and")
    P("  the default cavity model do not combine (docs/physics.md section 12).")
    P("")
