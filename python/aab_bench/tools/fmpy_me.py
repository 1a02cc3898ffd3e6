"""fmpy Model Exchange run (CVode) of RotorAMB dropping onto fixed bearings, timed whole-process
by hyperfine against `aab simulate --interface rotor=me`.

    python fmpy_me.py FMU STOP OUTPUT_INTERVAL RTOL
"""
import sys
from fmpy import simulate_fmu
fmu, stop, dt, rtol = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
simulate_fmu(fmu, fmi_type='ModelExchange', solver='CVode', relative_tolerance=rtol,
             start_values={'amb.failureTime': 0.01}, stop_time=stop, output_interval=dt)
