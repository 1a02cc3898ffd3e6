"""Simulate an FMU as Model Exchange with fmpy (CVode, its default solver: BDF, relative
tolerance RTOL, absolute tolerance RTOL times each state's nominal) and write the results as CSV,
rows every INTERVAL and at every event (before and after: fmpy's record_events), values written
with repr (round-trip exact).

usage: fmpy_me.py FMU STOP INTERVAL RTOL OUTPUT.csv NAME [NAME ...]
Options, from the environment:
  AAB_FMPY_START_VALUES="name=value,..."  start values (true/false for a Boolean);
  AAB_FMPY_INPUT=INPUT.csv  a header row `time,<input>,...` and the input's breakpoints; fmpy
    interpolates linearly between them, and a time given twice is a step (an input event);
"""
import os
import sys

import numpy as np
import fmpy

fmu, stop, interval, rtol, out = sys.argv[1:6]
names = sys.argv[6:]
start_values = {}
for item in filter(None, os.environ.get("AAB_FMPY_START_VALUES", "").split(",")):
    name, value = item.split("=")
    start_values[name] = {"true": True, "false": False}[value] if value in ("true", "false") else float(value)
signal = None
if os.environ.get("AAB_FMPY_INPUT"):
    inp = os.environ["AAB_FMPY_INPUT"]
    with open(inp) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(inp, delimiter=",", skiprows=1, ndmin=2)
    signal = np.zeros(len(data), dtype=[(h, np.float64) for h in header])
    for k, h in enumerate(header):
        signal[h] = data[:, k]
result = fmpy.simulate_fmu(
    fmu,
    fmi_type="ModelExchange",
    solver="CVode",
    relative_tolerance=float(rtol),
    stop_time=float(stop),
    output_interval=float(interval),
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
