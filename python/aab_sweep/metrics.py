"""Metrics of one case, computed from the CSV that `aab simulate` wrote.

The built-in rotor-drop metrics are the ones of `aab demo`'s summary (src/demo.rs, `summarize`),
with the same names as the columns of its summary.csv and the same definitions:

- `peak_contact_force_N`: the largest |F| = hypot(Fx, Fy) of `rotor.auxBearing{A,B}.contactForce`
  over the whole run.
- `contact_time_fraction`: share of the samples at t >= amb.failureTime with |F| > 0 at either
  bearing (0 when the AMBs never fail within the run).
- `peak_bearing_displacement_m`: the largest hypot of `{A,B}.displacement.{x,y}` (0 without bearing
  components).
- `sustained_rub`: contact at one bearing during at least 90 % of the samples of the last quarter
  of the time after the failure (the bearing with the larger share, B on a tie, is "the rubbing
  bearing").
- `whirl_rate_rad_s`: mean rate of the angle of the rotor about the rubbing bearing
  (`rotor.rotor{b}` minus `{b}.displacement`) over that last quarter, positive with the spin.
- `backward_whirl`: a sustained rub with a whirl rate below -10 rad/s.
- `steps`, `rejected_steps`: accepted and rejected communication steps, from the master's summary.

Others, on any recorded output `NAME.VAR`: `max(S)`, `min(S)`, `max_abs(S)`, `mean(S)`, `rms(S)`,
`final(S)`, and `max_hypot(SX,SY)`.
"""

from __future__ import annotations

import math
import re

import numpy as np

BEARINGS = ("A", "B")

BUILTIN = {
    "peak_contact_force_N": float,
    "contact_time_fraction": float,
    "peak_bearing_displacement_m": float,
    "sustained_rub": bool,
    "backward_whirl": bool,
    "whirl_rate_rad_s": float,
    "steps": int,
    "rejected_steps": int,
}

_REDUCE = re.compile(r"^(max|min|max_abs|mean|rms|final)\(\s*([A-Za-z_][\w]*\.[^\s(),]+)\s*\)$")
_HYPOT = re.compile(r"^max_hypot\(\s*([A-Za-z_][\w]*\.[^\s(),]+)\s*,\s*([A-Za-z_][\w]*\.[^\s(),]+)\s*\)$")


def parse_metric(name: str) -> tuple[str, list[str]] | None:
    """(kind, signals) of a metric name, or None when it is not a metric."""
    if name in BUILTIN:
        return name, []
    m = _REDUCE.match(name)
    if m:
        return m.group(1), [m.group(2)]
    m = _HYPOT.match(name)
    if m:
        return "max_hypot", [m.group(1), m.group(2)]
    return None


def builtin_signals(components: list[str]) -> list[str]:
    """The signals the built-in metrics read (the same as `aab demo` records)."""
    v = []
    for b in BEARINGS:
        v += [f"rotor.rotor{b}.x", f"rotor.rotor{b}.y"]
        v += [f"rotor.auxBearing{b}.contactForce.x", f"rotor.auxBearing{b}.contactForce.y"]
    for b in BEARINGS:
        if b in components:
            v += [f"{b}.displacement.x", f"{b}.displacement.y"]
    return v


def read_csv(path: str) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """(time, {column: values}) of an `aab simulate` result file."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2, dtype=np.float64)
    if data.shape[0] == 0:
        data = np.zeros((0, len(header)))
    cols = {h: data[:, i] for i, h in enumerate(header)}
    return cols.get("time", np.zeros(0)), cols


def _summary(t: np.ndarray, cols: dict[str, np.ndarray], failure_time: float, spin: float) -> dict:
    """The built-in metrics; a line-by-line transcription of `summarize` in src/demo.rs."""
    empty = np.zeros(0)

    def col(n):
        return cols.get(n, empty)

    n = len(t)
    after = np.nonzero(t >= failure_time)[0]
    tail_start = t[-1] - 0.25 * (t[-1] - failure_time) if n else 0.0
    tail = after[t[after] >= tail_start] if len(after) else after
    s = {"peak_contact_force_N": 0.0, "contact_time_fraction": 0.0, "peak_bearing_displacement_m": 0.0,
         "sustained_rub": False, "backward_whirl": False, "whirl_rate_rad_s": 0.0}
    in_contact = np.zeros(n, dtype=bool)
    best = (0.0, None)
    for b in BEARINGS:
        f = np.hypot(col(f"rotor.auxBearing{b}.contactForce.x"), col(f"rotor.auxBearing{b}.contactForce.y"))
        if len(f):
            s["peak_contact_force_N"] = max(s["peak_contact_force_N"], float(f.max()))
            in_contact |= f > 0.0
        if len(tail) == 0 or len(f) == 0:
            tail_frac = 0.0
        else:
            tail_frac = int(np.count_nonzero(f[tail] > 0.0)) / len(tail)
        if tail_frac >= best[0]:
            best = (tail_frac, b)
        d = np.hypot(col(f"{b}.displacement.x"), col(f"{b}.displacement.y"))
        if len(d):
            s["peak_bearing_displacement_m"] = max(s["peak_bearing_displacement_m"], float(d.max()))
    if len(after):
        s["contact_time_fraction"] = int(np.count_nonzero(in_contact[after])) / len(after)
    s["sustained_rub"] = best[0] >= 0.9
    b = best[1]
    if b is not None:
        x, y = col(f"rotor.rotor{b}.x"), col(f"rotor.rotor{b}.y")
        bx, by = col(f"{b}.displacement.x"), col(f"{b}.displacement.y")
        if len(tail) > 2 and len(x):
            rx = x[tail] - (bx[tail] if len(bx) else 0.0)
            ry = y[tail] - (by[tail] if len(by) else 0.0)
            a = np.arctan2(ry, rx)
            da = a[1:] - a[:-1]
            two_pi = 2.0 * math.pi
            da = np.where(da > math.pi, da - two_pi, da)
            da = np.where(da < -math.pi, da + two_pi, da)
            turned = float(np.cumsum(da)[-1])  # sequential, like the Rust loop
            dt = t[tail[-1]] - t[tail[0]]
            if dt > 0.0:
                sign = -1.0 if spin < 0.0 else 1.0
                s["whirl_rate_rad_s"] = float(turned / dt * sign)
    s["backward_whirl"] = bool(s["sustained_rub"] and s["whirl_rate_rad_s"] < -10.0)
    s["sustained_rub"] = bool(s["sustained_rub"])
    return s


_STEPS = re.compile(r"(\d+) steps accepted, (\d+) rejected")


def master_stats(stderr: str) -> dict:
    m = None
    for m in _STEPS.finditer(stderr):
        pass
    if m is None:
        return {"steps": None, "rejected_steps": None}
    return {"steps": int(m.group(1)), "rejected_steps": int(m.group(2))}


def compute(metrics: list[str], csv_path: str, failure_time: float, spin: float, stderr: str = "") -> dict:
    """The value of each metric of `metrics` for the result file `csv_path`."""
    t, cols = read_csv(csv_path)
    out: dict = {}
    summary = None
    stats = None
    for name in metrics:
        kind, sig = parse_metric(name)
        if kind in ("steps", "rejected_steps"):
            stats = stats or master_stats(stderr)
            out[name] = stats[kind]
        elif kind in BUILTIN:
            summary = summary or _summary(t, cols, failure_time, spin)
            out[name] = summary[kind]
        else:
            for s in sig:
                if s not in cols:
                    raise ValueError(f"metric `{name}`: `{s}` is not in the result file")
            v = cols[sig[0]]
            if len(v) == 0:
                out[name] = None
            elif kind == "max":
                out[name] = float(v.max())
            elif kind == "min":
                out[name] = float(v.min())
            elif kind == "max_abs":
                out[name] = float(np.abs(v).max())
            elif kind == "mean":
                out[name] = float(v.mean())
            elif kind == "rms":
                out[name] = float(np.sqrt(np.mean(v * v)))
            elif kind == "final":
                out[name] = float(v[-1])
            elif kind == "max_hypot":
                out[name] = float(np.hypot(v, cols[sig[1]]).max())
    return out
