"""docs/benchmarks.md from a run's recorded results: the main report (its sections in the order
of the page, each from `results/` and the drop CSVs), then the Model Exchange section and the
defaults section, appended as the separate programs they were appended before."""

from __future__ import annotations

import glob
import os
import statistics
import sys
from . import changes, criterion, defaults, drop, header, me_drop, me_fmpy, pyrotor, routes, scaling, single, sizes
from .doc import Doc
from .results import Results


def _drop_ran(r: Results) -> bool:
    return any(glob.glob(f"{r.W}/{p}_*.csv") for p in ("drop", "pdrop", "cdrop"))


def _always(r: Results) -> bool:
    return True


def main_steps(img_dir: str):
    """The main report's steps in page order: (the measurement section they read, the step, whether
    a partial run measured what it reads). A full run runs every step, as the page needs them all."""
    return [
        ("single", single.report_whole, lambda r: r.has("aab_bearing_1e-6_0.1.json")),
        ("pyrotor", pyrotor.report, _always),
        ("single", single.report_overhead, lambda r: r.has("probe_bearing_1e-6_1.txt")),
        ("drop", lambda r, d: drop.report_accuracy(r, d, img_dir), _drop_ran),
        ("routes", routes.report, _always),
        ("drop", drop.report_headline, _drop_ran),
        ("perf", routes.report_perf, _always),
        ("drop", drop.report_adaptive, lambda r: _drop_ran(r) and r.has("adrop_time_1e-2.txt")),
        ("me-drop", me_drop.report, lambda r: _drop_ran(r) and bool(glob.glob(f"{r.R}/m?drop_time_*.txt"))),
        ("drop", drop.report_overhead, lambda r: _drop_ran(r) and r.has("drop_1e-6.json")),
        ("scaling", scaling.report, lambda r: r.has("probe_segments_2_1.txt")),
        ("sizes", sizes.report, lambda r: r.has("size_RotorAMB.txt") and r.has("instances_rss_8.txt")),
        ("criterion", criterion.report, lambda r: r.has("limits.txt")),
        ("changes", changes.report, _always),
        ("targets", changes.report_targets, _always),
    ]


# What a section missing from a partial run raises when its report reads its results.
MISSING = (FileNotFoundError, KeyError, IndexError, ValueError, statistics.StatisticsError, ZeroDivisionError)


def _step(name: str, fn, res: Results, d: Doc, partial: bool) -> None:
    """One report step; in a partial run (`--section`), a step whose results were not measured
    is left out (its lines and targets dropped) instead of failing the report."""
    n_lines, n_targets = len(d.lines), len(d.targets)
    try:
        fn(res, d)
    except MISSING as e:
        if not partial:
            raise
        del d.lines[n_lines:]
        del d.targets[n_targets:]
        print(f"bench: report: {name} left out ({type(e).__name__}: {e})", file=sys.stderr)


def main_report(res: Results, machine: dict, quick: bool, img_dir: str, partial: bool = False) -> str:
    d = Doc()
    header.report(d, machine, quick)
    for name, fn, measured in main_steps(img_dir):
        if partial and not measured(res):
            continue
        _step(name, fn, res, d, partial)
    return d.text()


def me_section(res: Results) -> str:
    d = Doc()
    me_fmpy.report(res, d)
    # Appended as its own program printed it before.
    return d.text()


def defaults_section(res: Results) -> str:
    d = Doc()
    defaults.report(res, d)
    # Appended after a blank line, as its own program printed it before.
    return "\n" + d.text()


def write(res: Results, out: str, machine: dict, quick: bool, partial: bool = False) -> str:
    """The whole page into `out`; returns its text."""
    img_dir = os.path.join(os.path.dirname(os.path.abspath(out)), "img")
    os.makedirs(img_dir, exist_ok=True)
    text = main_report(res, machine, quick, img_dir, partial)
    if os.path.isdir(os.path.join(res.R, "me")):
        text += me_section(res)
    if res.has("defaults.json"):
        text += defaults_section(res)
    elif res.has("defaults.md"):  # a run of the shell script before: the section as it printed it
        text += "\n" + res.read("defaults.md")
    with open(out, "w") as fh:
        fh.write(text)
    print(f"wrote {out}")
    return text
