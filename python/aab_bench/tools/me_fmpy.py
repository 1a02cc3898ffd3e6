"""Model Exchange of our FMUs in fmpy's CVode (issue 25): wall time, CVode's own counters, the
states that limit the step, and the deviation of every output from a Co-Simulation reference.

    .venv/bin/python python/aab_bench/tools/me_fmpy.py bearing FMU [--runs N] [--json OUT]
    .venv/bin/python python/aab_bench/tools/me_fmpy.py rotor FMU [--runs N] [--json OUT]
    ... [--start NAME=VALUE ...] [--cs-default] [--exact-jacobian]

--start sets a start value of both runs (e.g. line.modeCutoff=5000 line.cavitation=false);
with --cs-default the Co-Simulation reference keeps the FMU's defaults (the deviation is then
that of the ME run with its start values from the default model's CS run).

--rtol sets CVode's relative tolerance (1e-6 by default; absolute: rtol × nominal, fmpy's).
--max-order N sets CVode's largest BDF order (CVodeSetMaxOrd, 5 by default); --stab-lim-det turns
on its stability limit detection (CVodeSetStabLimDet), which lowers the order when BDF of order
3-5 goes unstable on lightly damped modes near the imaginary axis. The counters then add the
order of every internal step ("orders_per_step", read from the right-hand side callback as the
step count advances), not only at the output points.

--exact-jacobian gives fmpy's CVode the FMU's own Jacobian (CVodeSetJacFn, one
fmi3GetDirectionalDerivative per column) instead of its dense difference one: what an importer
that uses providesDirectionalDerivatives gets (fmpy 0.3.32 itself never calls it).

(`scripts/bench.sh --section me-fmpy` runs it for both FMUs, FMI 3.0 and 2.0, and writes the
report's section from the JSONs: `python/aab_bench/me_fmpy.py`.)

bearing: contactForce.y = -100 N from t = 0, 0.05 s, output every 0.1 ms, rtol 1e-6, against
Co-Simulation at 10 us. rotor: amb.failureTime = 0.01 onto fixed bearings, 0.03 s, output every
10 us, rtol 1e-6, against Co-Simulation at 1 us. Prints one JSON object. Not a test: it measures.
"""
import argparse, ctypes, json, sys, time

import numpy as np
import fmpy
from fmpy import simulate_fmu, read_model_description
import fmpy.sundials as sun
from fmpy.sundials.libraries import sundials_cvode

CASES = {
    "bearing": dict(stop=0.05, dt=1e-4, cs_step=1e-5, start={},
                    input_name="contactForce.y", input_value=-100.0),
    "rotor": dict(stop=0.03, dt=1e-5, cs_step=1e-6, start={"amb.failureTime": 0.01},
                  # The AMBs' failure, where the AMB forces jump: ME and CS sample the jump
                  # on either side.
                  jumps=(0.01,),
                  input_name=None, input_value=None),
}

COUNTERS = ["NumSteps", "NumRhsEvals", "NumLinSolvSetups", "NumErrTestFails",
            "NumNonlinSolvIters", "NumNonlinSolvConvFails", "NumJacEvals", "NumLinRhsEvals",
            "NumGEvals"]


def _counter(mem, name):
    f = getattr(sundials_cvode, "CVodeGet" + name)
    f.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_long)]
    v = ctypes.c_long(0)
    f(mem, ctypes.byref(v))
    return v.value


class Probe:
    """Wraps fmpy's CVodeSolver: adds up CVode's counters over its re-initialisations and notes
    which states carry the largest weighted local error at each step (the step-limiting ones)."""

    def __init__(self):
        self.stats = {c: 0 for c in COUNTERS}
        self.limiting = None
        self.orders = {}
        self.step_orders = {}
        # Counters of the current CVode run (they restart at a re-initialisation).
        self.current = {c: 0 for c in COUNTERS}

    def install(self):
        probe = self
        base = sun.CVodeSolver
        ewt_f = getattr(sundials_cvode, "CVodeGetErrWeights")
        ele_f = getattr(sundials_cvode, "CVodeGetEstLocalErrors")
        ord_f = getattr(sundials_cvode, "CVodeGetLastOrder")
        for f in (ewt_f, ele_f):
            f.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
        ord_f.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_int)]
        steps_f = getattr(sundials_cvode, "CVodeGetNumSteps")
        steps_f.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_long)]

        class Counted(base):
            def __init__(self, *a, **k):
                super().__init__(*a, **k)
                self._ewt = sun.N_VNew_Serial(self.nx, self.sunctx)
                self._ele = sun.N_VNew_Serial(self.nx, self.sunctx)
                if probe.limiting is None:
                    probe.limiting = np.zeros(self.nx)

            def f(self, t, y, ydot, user_data):
                # The step count advances once per accepted step: the order of that step.
                n = ctypes.c_long(0)
                steps_f(self.cvode_mem, ctypes.byref(n))
                if n.value != getattr(self, "_seen", 0):
                    self._seen = n.value
                    o = ctypes.c_int(0)
                    ord_f(self.cvode_mem, ctypes.byref(o))
                    probe.step_orders[o.value] = probe.step_orders.get(o.value, 0) + 1
                return super().f(t, y, ydot, user_data)

            def step(self, t, tNext):
                r = super().step(t, tNext)
                ewt_f(self.cvode_mem, self._ewt)
                ele_f(self.cvode_mem, self._ele)
                w = np.ctypeslib.as_array(sun.NV_DATA_S(self._ewt), (self.nx,))
                e = np.ctypeslib.as_array(sun.NV_DATA_S(self._ele), (self.nx,))
                probe.limiting += (w * e) ** 2
                o = ctypes.c_int(0)
                ord_f(self.cvode_mem, ctypes.byref(o))
                probe.orders[o.value] = probe.orders.get(o.value, 0) + 1
                probe.current = {c: _counter(self.cvode_mem, c) for c in COUNTERS}
                return r

            def reset(self, time):
                probe.restart()
                self._seen = 0
                super().reset(time)

        sun.CVodeSolver = Counted

    def restart(self):
        for c in COUNTERS:
            self.stats[c] += self.current[c]
        self.current = {c: 0 for c in COUNTERS}

    def total(self):
        return {c: self.stats[c] + self.current[c] for c in COUNTERS}


def install_cvode_options(max_order=None, stab_lim_det=False):
    """Makes fmpy's CVodeSolver set CVode's largest order and its stability limit detection
    (kept by fmpy's CVodeReInit at events: optional inputs survive a re-initialisation)."""
    from ctypes import c_int, c_void_p
    set_ord = sundials_cvode.CVodeSetMaxOrd
    set_ord.argtypes = [c_void_p, c_int]
    set_sld = sundials_cvode.CVodeSetStabLimDet
    set_sld.argtypes = [c_void_p, c_int]
    base = sun.CVodeSolver

    class Options(base):
        def __init__(self, *a, **k):
            super().__init__(*a, **k)
            if max_order is not None:
                assert set_ord(self.cvode_mem, int(max_order)) == 0
            if stab_lim_det:
                assert set_sld(self.cvode_mem, 1) == 0

    sun.CVodeSolver = Options


def install_exact_jacobian(md):
    """Makes fmpy's CVodeSolver take its Jacobian from the FMU's directional derivatives
    (FMI 3.0 only): column j is GetDirectionalDerivative of every derivative along state j."""
    from ctypes import CFUNCTYPE, POINTER, c_int, c_void_p
    from fmpy.sundials.libraries import sundials_sunmatrixdense
    data_f = sundials_sunmatrixdense.SUNDenseMatrix_Data
    data_f.argtypes = [c_void_p]
    data_f.restype = POINTER(ctypes.c_double)
    nv = sun.N_Vector
    jac_t = CFUNCTYPE(c_int, ctypes.c_double, nv, nv, c_void_p, c_void_p, nv, nv, nv)
    set_jac = sundials_cvode.CVodeSetJacFn
    set_jac.argtypes = [c_void_p, jac_t]
    set_jac.restype = c_int
    ders = [v for v in md.modelVariables if v.derivative is not None]
    der_vrs = [v.valueReference for v in ders]
    state_vrs = [v.derivative.valueReference for v in ders]
    base = sun.CVodeSolver

    class Exact(base):
        def __init__(self, *a, **k):
            super().__init__(*a, **k)
            fmu = self.get_x.__self__
            nx = self.nx

            def jac(t, y, fy, J, user, t1, t2, t3):
                self.set_time(t)
                self.set_x(sun.NV_DATA_S(y), nx)
                a = np.ctypeslib.as_array(data_f(J), (nx * nx,))
                for j, vr in enumerate(state_vrs):
                    # Column-major: column j holds ∂ẋ/∂x_j.
                    a[j * nx:(j + 1) * nx] = fmu.getDirectionalDerivative(der_vrs, [vr], [1.0])
                return 0

            self.jac_ = jac_t(jac)
            assert set_jac(self.cvode_mem, self.jac_) == 0

    sun.CVodeSolver = Exact


def run_me(fmu, case, extra=None, rtol=1e-6):
    c = CASES[case]
    kw = dict(fmi_type="ModelExchange", solver="CVode", relative_tolerance=rtol,
              stop_time=c["stop"], output_interval=c["dt"],
              start_values={**c["start"], **(extra or {})})
    if c["input_name"]:
        kw["input"] = input_signal(c)
    t0 = time.perf_counter()
    r = simulate_fmu(fmu, **kw)
    return time.perf_counter() - t0, r


def run_cs(fmu, case, extra=None):
    c = CASES[case]
    kw = dict(fmi_type="CoSimulation", stop_time=c["stop"], step_size=c["cs_step"],
              output_interval=c["cs_step"], start_values={**c["start"], **(extra or {})})
    if c["input_name"]:
        kw["input"] = input_signal(c)
    t0 = time.perf_counter()
    r = simulate_fmu(fmu, **kw)
    return time.perf_counter() - t0, r


def input_signal(c):
    return np.array([(0.0, c["input_value"]), (c["stop"], c["input_value"])],
                    dtype=[("time", np.float64), (c["input_name"], np.float64)])


def deviation(me, cs, jumps=(), dt=0.0):
    """Largest deviation of each output of the ME run from the CS run on the ME output grid,
    relative to the output's range in the CS run."""
    worst = {}
    keep = np.ones(len(me["time"]), dtype=bool)
    for t in jumps:
        # A jump (a time event) falls between the grids' samples differently: one sample on
        # either side of it is no measure of accuracy.
        keep &= np.abs(me["time"] - t) > 1.5 * dt
    for name in me.dtype.names[1:]:
        if name.startswith(("stepPrediction.", "auxBearingA.meanContactForce", "auxBearingB.meanContactForce")):
            # The prediction over the next communication step and the mean force over the last
            # one: no step under Model Exchange (docs/coupling.md).
            continue
        ref = np.interp(me["time"], cs["time"], cs[name])
        span = cs[name].max() - cs[name].min()
        span = span if span > 0 else max(abs(cs[name]).max(), 1e-300)
        worst[name] = float(np.max(np.abs(me[name] - ref)[keep]) / span)
    return worst


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("fmu")
    ap.add_argument("--runs", type=int, default=1)
    ap.add_argument("--json")
    ap.add_argument("--start", nargs="*", default=[])
    ap.add_argument("--cs-default", action="store_true")
    ap.add_argument("--exact-jacobian", action="store_true")
    ap.add_argument("--max-order", type=int)
    ap.add_argument("--rtol", type=float, default=1e-6)
    ap.add_argument("--stab-lim-det", action="store_true")
    a = ap.parse_args()

    def value(v):
        if v in ("true", "false"):
            return v == "true"
        return float(v)
    extra = {k: value(v) for k, v in (kv.split("=", 1) for kv in a.start)}
    md = read_model_description(a.fmu)
    # The state each derivative names, in the order of the derivatives (CVode's vector).
    states = [next(v.name for v in md.modelVariables if v is d.derivative)
              for d in md.modelVariables if d.derivative is not None]
    if a.exact_jacobian:
        install_exact_jacobian(md)
    if a.max_order is not None or a.stab_lim_det:
        install_cvode_options(a.max_order, a.stab_lim_det)
    # The counters from one run with the probe, the wall times from runs without it (its
    # per-output-point queries would count in them).
    base = sun.CVodeSolver
    probe = Probe()
    probe.install()
    _, me = run_me(a.fmu, a.case, extra, a.rtol)
    stats = probe.total()
    lim = probe.limiting.copy()
    orders = dict(probe.orders)
    step_orders = dict(sorted(probe.step_orders.items()))
    sun.CVodeSolver = base
    walls = [run_me(a.fmu, a.case, extra, a.rtol)[0] for _ in range(max(1, a.runs))]
    cs_wall, cs = run_cs(a.fmu, a.case, None if a.cs_default else extra)
    c = CASES[a.case]
    dev = deviation(me, cs, c.get("jumps", ()), c["dt"])
    top = np.argsort(-lim)[:8]
    tot = lim.sum()
    out = dict(case=a.case, fmu=a.fmu, fmpy=fmpy.__version__, start=extra,
               jacobian="FMU directional derivatives" if a.exact_jacobian else "fmpy's differences",
               cs_reference="defaults" if a.cs_default else "start values", me_wall=sorted(walls),
               rtol=a.rtol, max_order=a.max_order or 5, stab_lim_det=a.stab_lim_det,
               cs_wall=cs_wall, cvode=stats, orders_at_output_points=orders,
               orders_per_step=step_orders,
               limiting=[(states[i] if i < len(states) else str(i), float(lim[i] / tot))
                         for i in top],
               max_rel_deviation=max(dev.values()),
               worst_outputs=sorted(dev.items(), key=lambda kv: -kv[1])[:4])
    if a.case == "bearing":
        out["displacement.y_end"] = dict(me=float(me["displacement.y"][-1]),
                                         cs=float(cs["displacement.y"][-1]))
    s = json.dumps(out, indent=1)
    print(s)
    if a.json:
        open(a.json, "w").write(s + "\n")


if __name__ == "__main__":
    main()
