"""The bench program behind `scripts/bench.sh` (which builds what it measures, then runs this).

    python -m aab_bench run [--quick] [--section NAME ...] [--work DIR] [--out FILE] [--dry-run]
    python -m aab_bench report WORK [--out FILE]

`run` measures every section in one run (or only the named ones), keeps the raw results in
WORK/results and writes docs/benchmarks.md from them; with `--section` the page goes to
WORK/benchmarks.md instead (a partial run must not replace the whole page), leaving out what was
not measured. `--quick`: fewer repetitions and shorter criterion runs (a smoke run). `--dry-run`:
print the commands instead of running them. `report` rewrites the page from an earlier run's
WORK. Sections, in the order they run:
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import traceback
from pathlib import Path

from . import criterion, defaults, drop, me_drop, me_fmpy, pyrotor, routes, scaling, single, sizes
from .header import machine
from .report import write
from .results import Results
from .runner import ROOT, Bench

SECTIONS = {
    "single": (single.measure, "aab against fmpy on one FMU (the bearing, the C oscillator); the C-ABI probe"),
    "pyrotor": (pyrotor.measure, "aab against fmpy on a third-party (pythonfmu3) FMU"),
    "drop": (drop.measure, "the rotor drop: peak against step for each coupling, adaptive, the coupled probe"),
    "routes": (routes.measure, "issue 15's routes side by side (builds the baseline's FMUs)"),
    "callgrind": (routes.measure_callgrind, "the routes in instructions (valgrind)"),
    "perf": (routes.measure_perf, "where the time goes (perf on the last route)"),
    "me-drop": (me_drop.measure, "the drop as Model Exchange; one ME FMU against fmpy's CVode"),
    "scaling": (scaling.measure, "line segments, bearing instances"),
    "sizes": (sizes.measure, "archive sizes, FMU state, memory per instance"),
    "criterion": (criterion.measure, "the criterion benches (cargo bench)"),
    "me-fmpy": (me_fmpy.measure, "Model Exchange of our FMUs in fmpy's CVode (issue 25)"),
    "defaults": (None, "what a user gets by default (issue 24): demo, drop.ssp, long drop, a sweep"),
}
# Sections whose failure does not stop the run (each was a program of its own, run with `|| echo`).
TOLERANT = {"me-fmpy", "defaults"}

__doc__ += "".join(f"    {k:10} {v[1]}\n" for k, v in SECTIONS.items())


def quick_of(work: Path) -> bool:
    meta = work / "results" / "run.json"
    if meta.exists():
        return bool(json.loads(meta.read_text()).get("quick"))
    return os.environ.get("BENCH_QUICK") == "1"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m aab_bench", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="measure and write the report", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    r.add_argument("--quick", action="store_true", default=os.environ.get("BENCH_QUICK") == "1",
                   help="fewer repetitions, shorter criterion runs (a smoke run)")
    r.add_argument("--section", action="append", choices=list(SECTIONS), help="only this section (repeatable)")
    r.add_argument("--work", type=Path, help="work dir (default: a new /tmp/aab-bench.XXXXXX)")
    r.add_argument("--out", help="the page (default docs/benchmarks.md; WORK/benchmarks.md with --section)")
    r.add_argument("--dry-run", action="store_true", help="print the commands, run nothing, write nothing")
    r.add_argument("--before-aab", help="defaults: an earlier build's aab, run beside this one")
    r.add_argument("--before-fmu-dir", help="defaults: that build's FMUs")
    p = sub.add_parser("report", help="rewrite the report from an earlier run's work dir")
    p.add_argument("work", type=Path)
    p.add_argument("--out", default=str(ROOT / "docs/benchmarks.md"))
    a = ap.parse_args(argv)

    if a.cmd == "report":
        res = Results(a.work, os.path.join(os.environ.get("CARGO_TARGET_DIR") or ROOT / "target", "criterion"))
        write(res, a.out, machine(str(ROOT / ".venv/bin/python")), quick_of(a.work))
        return 0

    work = a.work or Path(tempfile.mkdtemp(prefix="aab-bench."))
    b = Bench(work, quick=a.quick, dry_run=a.dry_run)
    b.log(f"work dir {work}")
    chosen = a.section or list(SECTIONS)
    if not a.dry_run:
        (b.R / "run.json").write_text(json.dumps(dict(quick=a.quick, sections=chosen)) + "\n")
    for name in SECTIONS:
        if name not in chosen:
            continue
        b.log(f"section {name}")
        fn = SECTIONS[name][0]
        try:
            if name == "defaults":
                defaults.measure(b, 1 if a.quick else 3, a.before_aab, a.before_fmu_dir)
            else:
                fn(b)
        except (Exception, SystemExit):
            if name not in TOLERANT:
                raise
            traceback.print_exc()
            b.log(f"{name} failed")
    if a.dry_run:
        return 0
    out = a.out or (str(work / "benchmarks.md") if a.section else str(ROOT / "docs/benchmarks.md"))
    res = Results(work, b.target / "criterion")
    write(res, out, machine(b.py), a.quick, partial=bool(a.section))
    return 0


if __name__ == "__main__":
    sys.exit(main())
