"""fmpy Co-Simulation run of one FMU, timed whole-process by hyperfine against `aab simulate`.

    python fmpy_run.py FMU STEP STOP [NAME=VALUE ...]
"""
import sys
from fmpy import simulate_fmu
fmu, h, stop = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
start = dict(a.split('=', 1) for a in sys.argv[4:])
start = {k: float(v) for k, v in start.items()}
simulate_fmu(fmu, fmi_type='CoSimulation', start_values=start, stop_time=stop,
             step_size=h, output_interval=h)
