"""The whole page from a recorded run: the reference page `recorded/benchmarks.md` (first the
bytes the shell script wrote from the same results; each change of the report's text since is a
reviewed change of it), and what a partial run (`--section`) leaves out."""

import re

import pytest
from conftest import RECORDED, copy_without

import sample


def test_page_is_the_reference_page_of_the_same_results(page):
    text, out = page
    assert text == (RECORDED / "benchmarks.md").read_text()
    assert out.read_text() == text
    # The error-against-step figure beside the page, as docs/img/ holds it.
    png = out.parent / "img" / "coupling-error-vs-step.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_headline_line_that_checks_read(page):
    text, _ = page
    lines = [ln for ln in text.splitlines() if ln.startswith("1 %-accurate step: ")]
    assert len(lines) == 1
    # The best coupling of the sample: the contact substep = step holds 1 % up to 10 µs.
    assert re.match(r"1 %-accurate step: 10 µs; real-time factor [0-9.]+ \([0-9.]+ – [0-9.]+\) \(simulated s per wall s,", lines[0])
    assert "with the interface-Jacobian coupling and the contact substep as long as the step" in lines[0]


def test_sections_in_page_order(page):
    text, _ = page
    heads = [ln for ln in text.splitlines() if ln.startswith("## ")]
    assert heads == [
        "## aab against fmpy on ActiveAuxiliaryBearing.fmu",
        "## aab against fmpy on a third-party FMU",
        "## The master's own overhead per communication step",
        "## The rotor drop: step for a 1 %-accurate peak contact force, real-time factor",
        "## Scaling",
        "## Sizes and memory",
        "## Criterion benches (`cargo bench --bench fmu`, `--bench limits`)",
        "## What was changed, and what bounds each miss",
        "## Targets of issue 9",
        "## Model Exchange in fmpy's CVode (issue 25)",
        "## What a user gets by default (issue 24)",
    ]


def test_partial_run_leaves_out_what_it_did_not_measure(run, tmp_path):
    from aab_bench.report import write
    res, work = run
    # Only the scaling and sizes sections ran.
    copy_without(work, "*.csv", "results/aab_*", "results/fmpy_*", "results/probe_bearing_*", "results/probe_osc_*",
                 "results/route_*", "results/cg_*", "results/perf_*", "results/limits.txt", "results/me",
                 "results/defaults.json", "results/drop_*", "results/pdrop_*", "results/cdrop_*")
    copy_without(tmp_path / "target", "criterion")
    text = write(res, str(tmp_path / "partial.md"), sample.MACHINE, quick=True, partial=True)
    heads = [ln for ln in text.splitlines() if ln.startswith("## ")]
    assert heads == ["## Scaling", "## Sizes and memory", "## What was changed, and what bounds each miss",
                     "## Targets of issue 9"]
    assert "- repetitions: BENCH_QUICK=1 (smoke run" in text
    # The targets of the sections that ran, none of the others.
    targets = text.split("## Targets of issue 9")[1]
    assert "| each .fmu under 2 MB | met |" in targets
    assert "fmpy" not in targets
    assert "(bound not computed:" in text


def test_full_report_fails_on_missing_results(run, tmp_path):
    from aab_bench.report import write
    res, work = run
    copy_without(work, "results/probe_segments_*")
    with pytest.raises(Exception):
        write(res, str(tmp_path / "full.md"), sample.MACHINE, quick=False)
