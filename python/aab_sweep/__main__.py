"""`python -m aab_sweep`: parameter studies of the rotor drop on Dask. See docs/sweeps.md."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import case as C
from .fmu import default_aab, sha256_file
from .runner import FileChangedError, SweepInterrupted, collect, payload_from_inputs, read_table, run_sweep
from .study import StudyError, load_study


def _out(args, study) -> Path:
    return Path(args.out) if args.out else Path("out") / "sweep" / study.name


def cmd_run(args) -> int:
    study = load_study(args.study, fmu_dir=args.fmu_dir)
    try:
        res = run_sweep(study, _out(args, study), scheduler=args.scheduler, workers=args.workers,
                        serial=args.serial, retry_failed=args.retry_failed, aab=args.aab,
                        ship=True if args.ship else None, progress=not args.quiet)
    except SweepInterrupted as e:
        print(f"aab-sweep: {e}", file=sys.stderr)
        return 130
    if args.quiet:
        print(res.tables[0])
    return 0


def cmd_check(args) -> int:
    study = load_study(args.study, fmu_dir=args.fmu_dir)
    cases = study.cases()
    print(f"{args.study}: study `{study.name}`, {len(cases)} cases "
          f"({', '.join(f'{p.name}: {len(p.values)} values' if p.is_grid else f'{p.name}: {p.kind}' for p in study.parameters)}"
          f"{f'; {study.samples} samples, seed {study.seed}' if study.seed is not None else ''}), "
          f"{len(study.components)} components, metrics {', '.join(study.metrics)}")
    if args.list:
        for c in cases:
            print(c.index, c.case_id, json.dumps(c.params))
    return 0


def cmd_plot(args) -> int:
    from .maps import plot_maps

    study = load_study(args.study, fmu_dir=args.fmu_dir)
    rows = collect(study, _out(args, study), aab=args.aab)
    if not rows:
        print(f"aab-sweep: error: no finished case of `{study.name}` in {_out(args, study)}", file=sys.stderr)
        return 1
    for p in plot_maps(study, rows, _out(args, study)):
        print(p)
    return 0


def cmd_rerun(args) -> int:
    rows = read_table(args.table)
    row = next((r for r in rows if r["case"] == str(args.case) or r["case_id"] == str(args.case)), None)
    if row is None:
        print(f"aab-sweep: error: no case {args.case} in {args.table}", file=sys.stderr)
        return 1
    inputs = json.loads(row["inputs"])
    aab = Path(args.aab) if args.aab else default_aab()
    p = payload_from_inputs(inputs, aab, fmu_dir=args.fmu_dir)
    for n, path in p["fmu_paths"].items():
        if sha256_file(path) != inputs["key"]["fmus"][n]:
            print(f"aab-sweep: warning: {path} is not the FMU the case ran with (sha256 differs)", file=sys.stderr)
    if p["aab_sha256"] != inputs.get("aab_sha256"):
        print(f"aab-sweep: warning: {aab} is not the master the case ran with (sha256 differs)", file=sys.stderr)
    if args.print:
        import shlex

        print(shlex.join(C.command(p, p["aab"], p["fmu_paths"], args.output or "result.csv")))
        return 0
    res = C.run_case(p)
    print(f"case {row['case']} ({p['case_id']}): {res['status']} {res['error']}".rstrip())
    same = True
    for m, v in res["metrics"].items():
        old = row.get(m, "")
        new = "" if v is None else ("true" if v is True else "false" if v is False else repr(v) if isinstance(v, float) else str(v))
        mark = "" if old == new else "   (table: " + old + ")"
        same &= old == new
        print(f"  {m} = {new}{mark}")
    print("same as the table" if same and res["status"] == row["status"] else "DIFFERS from the table")
    return 0 if same and res["status"] == row["status"] else 1


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m aab_sweep", description="Parameter studies of the rotor drop on Dask.")
    sub = ap.add_subparsers(dest="cmd", required=True)

    def common(p):
        p.add_argument("study", help="the study file (TOML)")
        p.add_argument("--out", help="result directory (default out/sweep/NAME)")
        p.add_argument("--fmu-dir", help="where RotorAMB.fmu and ActiveAuxiliaryBearing.fmu are (overrides system.fmu_dir; also $AAB_FMU_DIR)")
        p.add_argument("--aab", help="the master binary (default $AAB_BIN, else target/release/aab)")

    p = sub.add_parser("run", help="run a study (resumes: finished cases are not run again)")
    common(p)
    p.add_argument("--scheduler", help="address of an existing Dask scheduler, e.g. tcp://10.0.0.5:8786 (default: a local cluster)")
    p.add_argument("--workers", type=int, help="local cluster: worker processes (default: all cores)")
    p.add_argument("--serial", action="store_true", help="no Dask: run the cases one by one in this process")
    p.add_argument("--retry-failed", action="store_true", help="run failed and timed-out cases again")
    p.add_argument("--ship", action="store_true", help="send the master and the FMUs to the workers (default only with --scheduler)")
    p.add_argument("--quiet", action="store_true", help="no progress")
    p.set_defaults(fn=cmd_run)

    p = sub.add_parser("check", help="check a study file and count its cases; nothing runs")
    common(p)
    p.add_argument("--list", action="store_true", help="print every case")
    p.set_defaults(fn=cmd_check)

    p = sub.add_parser("plot", help="draw the study's maps from the finished cases")
    common(p)
    p.set_defaults(fn=cmd_plot)

    p = sub.add_parser("rerun", help="run one case again from its row of a results.csv alone, and compare")
    p.add_argument("table", help="results.csv")
    p.add_argument("case", help="the case number or case_id")
    p.add_argument("--aab", help="the master binary")
    p.add_argument("--fmu-dir", help="look for the FMUs here instead of the paths in the row")
    p.add_argument("--print", action="store_true", help="only print the aab simulate command")
    p.add_argument("--output", help="with --print: the CSV file name in the command")
    p.set_defaults(fn=cmd_rerun)

    args = ap.parse_args(argv)
    try:
        return args.fn(args)
    except StudyError as e:
        print(f"aab-sweep: error: {e}", file=sys.stderr)
        return 2
    except (FileNotFoundError, FileChangedError) as e:
        print(f"aab-sweep: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
