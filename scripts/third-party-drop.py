"""The default drop in a third-party master: fmpy's SSP simulator against aab.

Writes the gentle drop's drop.ssp with `aab demo` for both couplings (the interface-Jacobian
wiring, docs/coupling.md, and the contract's), repacks each around the FMI 2.0 twins
(target/fmu/fmi2/, same variables; fmpy's SSP simulator imports FMI 1.0/2.0 only), runs it in
`fmpy.ssp.simulation.simulate_ssp` (every component steps, then the connections are applied: a
Jacobi master; its clock is `time += step_size`) and in `aab simulate` (Gauss-Seidel in the
SSD's order, rotor first, and Jacobi), and prints a markdown table of the peak contact force and
the time each took, against a converged reference (aab, Gauss-Seidel, the interface-Jacobian
wiring at 1 us; the contract wiring at 0.25 us beside it). One more row runs fmpy's own helpers
in a Gauss-Seidel loop (rotor first): what any master gets when it steps in that order.

The peak is the largest of |rotor.auxBearing{A,B}.contactForce| at the communication points and
of rotor.auxBearing{A,B}.peakContactForce (the largest within each step).

Usage (from the repository root, after scripts/build-fmus.sh and cargo build --release --bin aab):
    .venv/bin/python scripts/third-party-drop.py [--stop-time 0.05] [--step 1e-5]
        [--work DIR] [--no-reference]
"""
import argparse
import csv
import json
import math
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile

PEAK_VARS = [f"rotor.auxBearing{b}.{v}" for b in "AB"
             for v in ("contactForce.x", "contactForce.y", "peakContactForce")]


def peak(get):
    """The peak contact force of one run; get(name) -> the column of that variable."""
    best = 0.0
    for b in "AB":
        fx = get(f"rotor.auxBearing{b}.contactForce.x")
        fy = get(f"rotor.auxBearing{b}.contactForce.y")
        best = max(best, max(math.hypot(x, y) for x, y in zip(fx, fy)))
        pk = get(f"rotor.auxBearing{b}.peakContactForce")
        if pk is not None:
            best = max(best, max(pk))
    return best


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(cmd):
    """Run a command; its wall and CPU time (the whole process)."""
    cpu0, t0 = children_cpu(), time.perf_counter()
    o = subprocess.run(cmd, capture_output=True, text=True)
    wall, cpu = time.perf_counter() - t0, children_cpu() - cpu0
    if o.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{o.stderr}")
    return wall, cpu


def fmi2_archive(ssp, fmi2_dir, out):
    """A copy of `ssp` whose resources/*.fmu are the FMI 2.0 twins of the same name."""
    with zipfile.ZipFile(ssp) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            name = item.filename
            if name.startswith("resources/") and name.endswith(".fmu"):
                twin = os.path.join(fmi2_dir, os.path.basename(name))
                with zipfile.ZipFile(twin) as z:
                    md = z.read("modelDescription.xml").decode()
                if 'fmiVersion="2.0"' not in md:
                    sys.exit(f"{twin} is not an FMI 2.0 FMU")
                dst.write(twin, name)
            else:
                dst.writestr(item, src.read(name))
    return out


def fmpy_parameters(ssp):
    """The SSD's SSV bindings as the ParameterSet fmpy's simulate_ssp takes (it does not apply
    the SSD's own bindings), Boolean literals converted (fmpy compares them with 0.0)."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
    ssd = read_ssd(ssp, validate=True)
    params = ParameterSet()
    params.parameters = []
    for c in ssd.system.elements:
        for b in c.parameterBindings:
            for ps in b.parameterValues:
                for p in ps.parameters:
                    v = p.value
                    if p.type == "Boolean":
                        v = v in ("true", "1")
                    params.parameters.append(
                        Parameter(name=c.name + "." + p.name, type=p.type, value=v))
    return params


def run_fmpy(ssp, stop, step):
    from fmpy.ssp.simulation import simulate_ssp
    params = fmpy_parameters(ssp)
    cpu0, t0 = time.process_time(), time.perf_counter()
    res = simulate_ssp(ssp, stop_time=stop, step_size=step, parameter_set=params)
    wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
    names = res.dtype.names
    pk = peak(lambda n: [float(v) for v in res[n]] if n in names else None)
    return pk, len(res), wall, cpu


def run_fmpy_gauss_seidel(ssp, stop, step):
    """fmpy's SSP simulator with one change: each component's outputs go through the
    connections as soon as it has stepped (Gauss-Seidel in the SSD's order: the rotor, then A
    and B), from fmpy's own helpers; the same clock `time += step_size`."""
    from fmpy import extract
    from fmpy.ssp import simulation as sim
    from fmpy.ssp.ssd import find_components, find_connectors, get_connections, read_ssd
    params = fmpy_parameters(ssp)
    cpu0, t0 = time.process_time(), time.perf_counter()
    ssd = read_ssd(ssp)
    sim.add_path(ssd.system)
    components = find_components(ssd.system)
    connectors = find_connectors(ssd.system)
    connections = get_connections(ssd.system)
    unzipdir = extract(ssp)
    for c in connectors:
        c.value = 0.0
    for c in components:
        sim.instantiate_fmu(c, unzipdir, 0.0, stop, params)
    rows = []
    t = 0.0
    while t < stop:
        for c in components:
            sim.do_step(c, t, step)
            for a, b in connections:
                if a.parent is c:
                    b.value = a.value
        rows.append({c.path: c.value for c in connectors})
        t += step
    for c in components:
        sim.free_fmu(c)
    shutil.rmtree(unzipdir)
    wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
    pk = peak(lambda n: [float(r[n]) for r in rows] if n in rows[0] else None)
    return pk, len(rows), wall, cpu


def run_aab(aab, ssp, stop, step, algorithm, work, tag, sets=()):
    out = os.path.join(work, f"{tag}.csv")
    summary = os.path.join(work, f"{tag}.json")
    # recorded every step, as fmpy records
    cmd = [aab, "simulate", ssp, "--stop-time", str(stop), "--step", str(step),
           "--output-interval", str(step), "--algorithm", algorithm, "--quiet",
           "--output", out, "--summary-json", summary]
    for v in PEAK_VARS:
        cmd += ["--record", v]
    for s in sets:
        cmd += ["--set", s]
    wall, cpu = run(cmd)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    pk = peak(lambda n: [float(r[n]) for r in rows] if n in rows[0] else None)
    with open(summary) as f:
        steps = json.load(f)["steps"]
    return pk, steps, wall, cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--aab", default="target/release/aab")
    ap.add_argument("--fmi2-dir", default="target/fmu/fmi2")
    ap.add_argument("--stop-time", type=float, default=0.05)
    ap.add_argument("--step", type=float, default=1e-5)
    ap.add_argument("--work", help="keep the archives and CSVs here (default: a temporary dir)")
    ap.add_argument("--no-reference", action="store_true",
                    help="skip the converged reference runs (about 10 s of CPU)")
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="third-party-drop-")
    os.makedirs(work, exist_ok=True)
    stop, h = a.stop_time, a.step
    rows = []
    ssps = {}
    for coupling in ("interface-jacobian", "contract"):
        d = os.path.join(work, coupling)
        run([a.aab, "demo", "--scenario", "gentle", "--coupling", coupling, "--step", str(h),
             "--stop-time", str(stop), "--out", d, "--quiet"])
        ssp = os.path.join(d, "drop.ssp")
        ssp2 = fmi2_archive(ssp, a.fmi2_dir, os.path.join(d, "drop-fmi2.ssp"))
        ssps[coupling] = ssp
        rows.append(("fmpy simulate_ssp", "Jacobi", coupling, "2.0", h,
                     *run_fmpy(ssp2, stop, h)))
        rows.append(("fmpy's helpers, Gauss-Seidel loop", "Gauss-Seidel", coupling, "2.0", h,
                     *run_fmpy_gauss_seidel(ssp2, stop, h)))
        for alg, label in (("jacobi", "Jacobi"), ("gauss-seidel", "Gauss-Seidel")):
            rows.append(("aab simulate", label, coupling, "3.0", h,
                         *run_aab(a.aab, ssp, stop, h, alg, work, f"aab-{coupling}-{alg}")))
        rows.append(("aab simulate", "Jacobi", coupling, "2.0", h,
                     *run_aab(a.aab, ssp2, stop, h, "jacobi", work, f"aab2-{coupling}-jacobi")))
    refs = []
    if not a.no_reference:
        for coupling, href in (("interface-jacobian", 1e-6), ("contract", 2.5e-7)):
            # solver.contactStep 0: the rotor's automatic contact substep (at most the step)
            r = ("aab simulate (reference)", "Gauss-Seidel", coupling, "3.0", href,
                 *run_aab(a.aab, ssps[coupling], stop, href, "gauss-seidel", work,
                          f"ref-{coupling}", ["rotor.solver.contactStep=0"]))
            rows.append(r)
            refs.append(r[5])
    ref = refs[0] if refs else None
    print(f"Gentle drop (the demo's PID case), 0 to {stop:g} s. Peak: the largest "
          "|contact force| at a communication point or within a step (peakContactForce). "
          "Times: the whole run (fmpy: its simulate_ssp call; aab: the process).\n")
    print("| master | algorithm | wiring | FMI | step [s] | steps | peak [N] | vs reference |"
          " wall [s] | CPU [s] |")
    print("| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    for master, alg, coupling, fmi, step, pk, steps, wall, cpu in rows:
        dev = f"{100 * (pk / ref - 1):+.2f} %" if ref else "—"
        print(f"| {master} | {alg} | {coupling} | {fmi} | {step:g} | {steps} | {pk:.1f} | "
              f"{dev} | {wall:.2f} | {cpu:.2f} |")
    if ref:
        print(f"\nReference: {refs[0]:.1f} N (interface-Jacobian wiring, Gauss-Seidel, 1 us); the "
              f"contract wiring at 0.25 us gives {refs[1]:.1f} N (it converges at first order).")
    if not a.work:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
