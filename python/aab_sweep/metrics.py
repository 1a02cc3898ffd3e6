"""Metrics of one case: the master's own, read from the summary that `aab simulate --summary-json`
wrote, and reductions of recorded signals, computed from its result CSV.

From the summary (computed once, in Rust: `crates/drop-study/src/metrics.rs` for the drop, `crates/master/src/master.rs` for the
steps; their definitions are documented there and in docs/sweeps.md):

- the rotor-drop metrics, the columns of `aab demo`'s summary.csv: `peak_contact_force_N`,
  `contact_time_fraction`, `peak_bearing_displacement_m`, `sustained_rub`, `backward_whirl`,
  `whirl_rate_rad_s` (the summary's `drop` object; it is null when the system is no rotor drop);
- `steps`, `rejected_steps`: accepted and rejected communication steps.

Others, on any recorded output `NAME.VAR`: `max(S)`, `min(S)`, `max_abs(S)`, `mean(S)`, `rms(S)`,
`final(S)`, and `max_hypot(SX,SY)`.
"""

from __future__ import annotations

import json
import re

import numpy as np

# The summary's layout this reader knows (`FORMAT` in crates/master/src/summary.rs).
SUMMARY_FORMAT = 1
# Metrics of the rotor drop: keys of the summary's `drop` object.
DROP = ("peak_contact_force_N", "contact_time_fraction", "peak_bearing_displacement_m", "sustained_rub",
        "backward_whirl", "whirl_rate_rad_s")
# Metrics of the run: keys at the summary's top level.
RUN = ("steps", "rejected_steps")
BUILTIN = DROP + RUN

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


def read_csv(path: str) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """(time, {column: values}) of an `aab simulate` result file."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2, dtype=np.float64)
    if data.shape[0] == 0:
        data = np.zeros((0, len(header)))
    cols = {h: data[:, i] for i, h in enumerate(header)}
    return cols.get("time", np.zeros(0)), cols


def read_summary(path: str) -> dict:
    """The run summary `aab simulate --summary-json` wrote, checked for its layout."""
    with open(path) as f:
        summary = json.load(f)
    if summary.get("format") != SUMMARY_FORMAT:
        raise ValueError(f"{path}: summary format {summary.get('format')!r}, this reader knows {SUMMARY_FORMAT}")
    return summary


def compute(metrics: list[str], summary: dict, csv_path: str | None) -> dict:
    """The value of each metric of `metrics`: built-in ones from the run `summary`, reductions from
    the result file `csv_path` (None when the case recorded no signal)."""
    out: dict = {}
    cols = None
    for name in metrics:
        kind, sig = parse_metric(name)
        if kind in RUN:
            out[name] = summary[kind]
        elif kind in DROP:
            drop = summary.get("drop")
            out[name] = None if drop is None else drop[kind]
        else:
            if cols is None:
                if csv_path is None:
                    raise ValueError(f"metric `{name}`: no result file")
                cols = read_csv(csv_path)[1]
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
