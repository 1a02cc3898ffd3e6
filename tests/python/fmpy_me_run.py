"""Simulate an FMU with fmpy as Model Exchange (CVode, fmpy's default solver) and write the
results as CSV.

usage: fmpy_me_run.py FMU INTERVAL STOP RTOL INPUT.csv OUTPUT.csv NAME [NAME ...]
INPUT.csv: a header row `time,<input>,...` and the input's breakpoints; fmpy interpolates
linearly between them, and a time given twice is a step in the input (an input event).
OUTPUT.csv: the rows fmpy records every INTERVAL and at every event (record_events), values
written with repr (round-trip exact).
"""
import os
import sys

import numpy as np
import fmpy

fmu, interval, stop, rtol, inp, out = sys.argv[1:7]
names = sys.argv[7:]
interval, stop, rtol = float(interval), float(stop), float(rtol)
with open(inp) as f:
    header = f.readline().strip().split(",")
data = np.loadtxt(inp, delimiter=",", skiprows=1, ndmin=2)
signal = np.zeros(len(data), dtype=[(h, np.float64) for h in header])
for k, h in enumerate(header):
    signal[h] = data[:, k]
# Optional start values: AAB_FMPY_START_VALUES="name=value,name=value" (true/false for a
# Boolean).
start_values = {}
for item in filter(None, os.environ.get("AAB_FMPY_START_VALUES", "").split(",")):
    name, value = item.split("=")
    start_values[name] = {"true": True, "false": False}.get(value) if value in ("true", "false") else float(value)
result = fmpy.simulate_fmu(
    fmu,
    fmi_type="ModelExchange",
    solver="CVode",
    relative_tolerance=rtol,
    stop_time=stop,
    output_interval=interval,
    input=signal,
    output=names,
    start_values=start_values,
    record_events=True,
    validate=True,
)
with open(out, "w") as f:
    f.write(",".join(["time"] + names) + "\n")
    for row in result:
        f.write(",".join(repr(float(row[n])) for n in ["time"] + names) + "\n")
