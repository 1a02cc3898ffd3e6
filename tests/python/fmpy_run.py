"""Simulate an FMU with fmpy (Co-Simulation) and write the results as CSV.

usage: fmpy_run.py FMU STEP STOP INPUT.csv OUTPUT.csv NAME [NAME ...]
INPUT.csv: a header row `time,<input>,...` and one row per communication point (fmpy holds
each value over the step that starts there). Values are written with repr (round-trip exact).
"""
import os
import sys

import numpy as np
import fmpy

fmu, step, stop, inp, out = sys.argv[1:6]
names = sys.argv[6:]
step, stop = float(step), float(stop)
with open(inp) as f:
    header = f.readline().strip().split(",")
data = np.loadtxt(inp, delimiter=",", skiprows=1, ndmin=2)
signal = np.zeros(len(data), dtype=[(h, np.float64) for h in header])
for k, h in enumerate(header):
    signal[h] = data[:, k]
# Optional start values: AAB_FMPY_START_VALUES="name=value,name=value".
start_values = {}
for item in filter(None, os.environ.get("AAB_FMPY_START_VALUES", "").split(",")):
    name, value = item.split("=")
    start_values[name] = float(value)
result = fmpy.simulate_fmu(
    fmu,
    fmi_type="CoSimulation",
    stop_time=stop,
    step_size=step,
    output_interval=step,
    input=signal,
    output=names,
    start_values=start_values,
    validate=True,
)
with open(out, "w") as f:
    f.write(",".join(["time"] + names) + "\n")
    for row in result:
        f.write(",".join(repr(float(row[n])) for n in ["time"] + names) + "\n")
