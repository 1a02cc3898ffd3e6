"""Checks archives on the system it runs on, as an importer there sees them: fmpy's validation
of each, its binary for this platform present, and an fmpy simulation of each in
Co-Simulation (and, where the archive declares it, Model Exchange) over a few steps of its
default step size, every output finite.

usage: check-fmus.py FMU [FMU ...]

The release pipeline (.github/workflows/ci.yml) runs it on Linux, Windows and macOS on the
merged archives; here it runs on the Linux ones.
"""
import math
import sys

import fmpy
from fmpy.validation import validate_fmu

failed = False
for path in sys.argv[1:]:
    md = fmpy.read_model_description(path)
    here = fmpy.platform_tuple if md.fmiVersion.startswith("3") else fmpy.platform
    # fmpy names an FMI 3.0 archive's platforms by FMI 2.0 name too (x86_64-linux: linux64).
    platforms = fmpy.supported_platforms(path)
    problems = validate_fmu(path)
    if problems:
        print(f"{path}: fmpy finds problems: {problems}")
        failed = True
        continue
    if here not in platforms and fmpy.platform not in platforms:
        print(f"{path}: no binary for {here} (it has {', '.join(platforms)})")
        failed = True
        continue
    step = md.defaultExperiment.stepSize if md.defaultExperiment else None
    step = float(step) if step else 1e-4
    interfaces = ["CoSimulation"] + (["ModelExchange"] if md.modelExchange else [])
    for fmi_type in interfaces:
        result = fmpy.simulate_fmu(
            path, fmi_type=fmi_type, stop_time=10 * step, output_interval=step
        )
        values = [v for row in result.tolist() for v in row]
        if not values or not all(math.isfinite(v) for v in values):
            print(f"{path} ({fmi_type}): no result, or a non-finite one")
            failed = True
        else:
            print(f"{path} on {here} ({fmi_type}): {len(result)} rows, all finite")
sys.exit(1 if failed else 0)
