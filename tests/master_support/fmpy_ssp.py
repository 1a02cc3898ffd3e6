"""Run an SSP archive with fmpy's SSP simulator (fmpy.ssp.simulation, FMI 2.0 Co-Simulation
FMUs, Jacobi steps) and write every connector to a CSV.

fmpy's simulate_ssp applies one ParameterSet passed by the caller, with names COMPONENT.VAR,
and not the SSD's own bindings: this script gathers the components' SSV bindings (read by
fmpy's read_ssd, which validates the SSD and every SSV) into that set, converting the SSV's
Boolean literals, which fmpy's set_value would otherwise compare with 0.0.

Usage: fmpy_ssp.py SSP OUT.csv STOP STEP"""
import sys

from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
from fmpy.ssp.simulation import simulate_ssp

ssp, out, stop, step = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
ssd = read_ssd(ssp, validate=True)
params = ParameterSet()
params.parameters = []
for c in ssd.system.elements:
    for b in c.parameterBindings:
        for ps in b.parameterValues:
            for p in ps.parameters:
                v = p.value
                if p.type == 'Boolean':
                    v = v in ('true', '1')
                params.parameters.append(Parameter(name=c.name + '.' + p.name, type=p.type, value=v))
res = simulate_ssp(ssp, stop_time=stop, step_size=step, parameter_set=params)
with open(out, 'w') as f:
    f.write(','.join(res.dtype.names) + '\n')
    for row in res:
        # fmpy's row holds the step's start time and the connectors after the step
        f.write(','.join(repr(float(x)) for x in row) + '\n')
