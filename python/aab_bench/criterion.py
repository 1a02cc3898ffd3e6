"""Section 5: the criterion benches (`cargo bench --bench fmu`, `--bench limits`, and the rotor's
`drop_step`), and each model step against its bare arithmetic (the limits bench's report)."""

from __future__ import annotations

import glob
import os

from .doc import Doc
from .fmt import fmt_t, tri
from .results import Results, kv


def measure(b) -> None:
    env = {**os.environ, "CARGO_TARGET_DIR": str(b.target)}
    for name, argv, extra in (
            ("criterion_limits.txt", ["--bench", "limits"], {"AAB_LIMITS_REPORT": str(b.R / "limits.txt")}),
            ("criterion_fmu.txt", ["--bench", "fmu"], {}),
            # The rotor's substep update on the coupled drop's recorded inputs (free, drop, contact windows)
            ("criterion_rotor.txt", ["-p", "aab-rotor", "--bench", "drop_step"], {})):
        cmd = ["cargo", "bench", "--quiet", *argv, "--", *b.crit]
        if b.dry_run:
            b.run(cmd)
            continue
        with open(b.R / name, "w") as out:
            b.run(cmd, cwd=b.root, env={**env, **extra}, stdout=out, stderr=out)


def report(res: Results, d: Doc) -> None:
    P, R = d.P, res.R
    P("## Criterion benches (`cargo bench --bench fmu`, `--bench limits`)")
    P("")
    P("Per iteration (sample time / iterations), median (min – max) over criterion's samples; `coupled_step` is the slope of")
    P("run time against step count (set-up and initialisation drop out), with the range of pairwise slopes.")
    P("")
    P("| bench | time |")
    P("| --- | ---: |")
    vals = {}
    for path in sorted(glob.glob(f"{res.crit_dir}/*/*/new/sample.json")):
        parts = path.split(os.sep)
        group, name = parts[-4], parts[-3]
        if group == "report": continue
        v = res.crit(group, name); vals[f"{group}/{name}"] = v
        P(f"| {group}/{name} | {tri(*v)} |")
    for path in sorted(glob.glob(f"{res.crit_dir}/*/*/*/new/sample.json")):
        parts = path.split(os.sep)
        group, sub, name = parts[-5], parts[-4], parts[-3]
        v = res.crit(group, os.path.join(sub, name)); vals[f"{group}/{sub}/{name}"] = v
        P(f"| {group}/{sub}/{name} | {tri(*v)} |")
    P("")
    lim = kv(f"{R}/limits.txt")
    P("### Against the bare arithmetic")
    P("")
    P(f"The bearing axis has {lim.get('bearing.states_per_axis')} states (default 4 segments), A has {lim.get('bearing.nnz_A')} nonzeros;")
    P("the exact discretisation Φ = e^{Ah} is dense. Limit = the bare mat-vecs of one communication step")
    P("(one per internal substep of at most 5 µs, both axes), with the engine's own kernel (`dense`: the")
    P("column-major axpy form of `zoh.rs`) and with nalgebra's matrix-vector product (`dense_simd`); the")
    P("faster of the two is the limit quoted. The rotor's limit is its mat-vecs (free) plus, in contact, the")
    P(f"arithmetic of the implicit contact solve at the engine's measured {lim.get('rotor.contact.newton_per_substep', '?')} Newton iterations per")
    P("contact substep (law at both bearings, 4×4 Jacobian and inverse, the n×4 end correction).")
    P("")
    P("| model step | step | bare dense (engine kernel) | bare dense (nalgebra) | step / limit |")
    P("| --- | ---: | ---: | ---: | ---: |")
    lim_ok = []
    for h in ["1us", "10us", "100us"]:
        st = vals.get(f"bearing_step/{h}"); dn = vals.get(f"bearing_limit/dense_{h}"); sd = vals.get(f"bearing_limit/dense_simd_{h}")
        if st and dn and sd:
            r = st[0] / min(dn[0], sd[0]); lim_ok.append(("bearing " + h, r))
            P(f"| ActiveAuxiliaryBearing::step | {h} | {fmt_t(dn[0])} | {fmt_t(sd[0])} | {r:.2f}× |")
    st = vals.get("rotor_step/free"); rl = vals.get("rotor_limit/dense")
    if st and rl:
        r = st[0] / rl[0]; lim_ok.append(("rotor free 1us", r))
        P(f"| RotorAmb::step, free | 1us | {fmt_t(rl[0])} | – | {r:.2f}× |")
    st = vals.get("rotor_step/contact"); rc = vals.get("rotor_limit/contact")
    if st and rc:
        r = st[0] / rc[0]; lim_ok.append(("rotor contact 1us", r))
        P(f"| RotorAmb::step, contact | 1us | {fmt_t(rc[0])} (mat-vecs + contact solve) | – | {r:.2f}× |")
    P("")
    d.targets.append(("each model step within 2× of its bare-arithmetic limit", all(r <= 2 for _, r in lim_ok),
                    ", ".join(f"{n} {r:.2f}×" for n, r in lim_ok)))
    P("Cheaper forms of the same bearing update (arithmetic only, same substeps):")
    P("")
    P("| form | 1 µs | 10 µs | 100 µs | accuracy |")
    P("| --- | ---: | ---: | ---: | --- |")
    def row(form, acc):
        cells = [fmt_t(vals[f"bearing_limit/{form}_{h}"][0]) if f"bearing_limit/{form}_{h}" in vals else "–" for h in ["1us", "10us", "100us"]]
        P(f"| {form} | {' | '.join(cells)} | {acc} |")
    row("dense", "exact ZOH (round-off ~1e-12)")
    row("dense_simd", "exact ZOH")
    row("sparse_phi", f"Φ with entries below 1e-12 of the largest dropped: {lim.get('bearing.phi_1us.nnz_1e-12')} of {int(lim.get('bearing.states_per_axis','0'))**2} kept at 1 µs, {lim.get('bearing.phi_10us.nnz_1e-12')} at 5 µs; dropped part ‖ΔΦ‖∞/‖Φ‖∞ = {lim.get('bearing.phi_1us.dropped_norm')} per substep")
    row("modal", "block-diagonal modal update + input + 4 output rows: exact if A is diagonalisable (error = cond(V) × round-off); a basis change (n×n) at every mode switch; truncating fast modes adds their quasi-static error")
    P(f"| trapezoidal (banded solve) | – | – | – | 2nd order, not exact: relative error after 1 ms of a force step {lim.get('bearing.trapezoidal_1us.rel_error_1ms')} at 1 µs, {lim.get('bearing.trapezoidal_5us.rel_error_1ms')} at 5 µs |")
    P("")
