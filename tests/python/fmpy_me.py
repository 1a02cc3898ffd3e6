"""Simulate an FMU as Model Exchange with fmpy (CVode, its default solver) and write the results
as CSV: one row per output point and two per event (before and after).

usage: fmpy_me.py FMU RTOL INTERVAL STOP OUTPUT.csv NAME [NAME ...]
Start values: AAB_FMPY_START_VALUES="name=value,name=value". Values are written with repr.
"""
import os
import sys

import fmpy

fmu, rtol, interval, stop, out = sys.argv[1:6]
names = sys.argv[6:]
start_values = {}
for item in filter(None, os.environ.get("AAB_FMPY_START_VALUES", "").split(",")):
    name, value = item.split("=")
    start_values[name] = float(value)
result = fmpy.simulate_fmu(
    fmu,
    fmi_type="ModelExchange",
    solver="CVode",
    relative_tolerance=float(rtol),
    output_interval=float(interval),
    stop_time=float(stop),
    output=names,
    start_values=start_values,
    validate=True,
)
with open(out, "w") as f:
    f.write(",".join(["time"] + names) + "\n")
    for row in result:
        f.write(",".join(repr(float(row[n])) for n in ["time"] + names) + "\n")
