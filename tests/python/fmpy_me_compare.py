"""Simulate a Model Exchange FMU with fmpy (its CVode BDF integrator) and write the results as CSV.

usage: fmpy_me_run.py FMU STOP OUTPUT_INTERVAL RTOL OUTPUT.csv NAME [NAME ...]
Values are written with repr (round-trip exact).
"""
import sys

import fmpy

fmu, stop, interval, rtol, out = sys.argv[1:6]
names = sys.argv[6:]
result = fmpy.simulate_fmu(
    fmu,
    fmi_type="ModelExchange",
    solver="CVode",
    stop_time=float(stop),
    output_interval=float(interval),
    relative_tolerance=float(rtol),
    output=names,
    validate=True,
)
with open(out, "w") as f:
    f.write(",".join(["time"] + names) + "\n")
    for row in result:
        f.write(",".join(repr(float(row[n])) for n in ["time"] + names) + "\n")
