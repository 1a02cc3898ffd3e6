"""The table code on recorded results: the readers, the formats, and the branches the sample page
does not take."""

import json

import pytest
from conftest import copy_without

import sample


def render(fn, res, **facts):
    from aab_bench.doc import Doc
    d = Doc()
    d.facts.update(facts)
    fn(res, d)
    return d


def test_time_formats():
    from aab_bench.fmt import fmt_t, s_, tri, us
    assert [fmt_t(x) for x in (345.0, 1234.0, 2.5e6, 3.21e9)] == ["345 ns", "1.23 µs", "2.5 ms", "3.21 s"]
    assert tri(1e3, 999.0, 1.5e3) == "1 µs (999 ns – 1.5 µs)"
    assert us(0.01234) == "0.0123 µs" and s_(12.345) == "12.3 s"


def test_hyperfine_median_min_max(run):
    res, work = run
    sample.hyperfine(work / "results" / "x.json", "x", [0.3, 0.1, 0.2, 0.4])
    assert res.hf("x") == (0.25, 0.1, 0.4)


def test_probe_over_repetitions(run):
    res, work = run
    for k, v in enumerate((3.0, 1.0, 2.0)):
        sample.probe(work / "results" / f"p_{k}.txt", 10, v)
    assert res.probe("p") == (2.0, 1.0, 3.0)


def test_criterion_coupled_step_is_the_slope(run, tmp_path):
    """Set-up drops out of `coupled_step` (time = set-up + slope × iterations); other benches are
    time / iterations."""
    res, _ = run
    d = tmp_path / "target/criterion/coupled_step/exact/new"
    d.mkdir(parents=True)
    (d / "sample.json").write_text(json.dumps({"iters": [1.0, 2.0, 4.0], "times": [105.0, 110.0, 120.0]}))
    assert res.crit("coupled_step", "exact") == pytest.approx((5.0, 5.0, 5.0))
    d = tmp_path / "target/criterion/other/exact/new"
    d.mkdir(parents=True)
    (d / "sample.json").write_text(json.dumps({"iters": [1.0, 2.0, 4.0], "times": [105.0, 110.0, 120.0]}))
    assert res.crit("other", "exact") == (55.0, 30.0, 105.0)


def test_drop_sweep_one_percent_step(run):
    """The 1 %-accurate step is the largest from which every smaller step stays within 1 % of the
    smallest step's peak (the sample: Gauss-Seidel 0.65 % at 1 µs and 1.5 % at 2 µs)."""
    from aab_bench.drop import drop_sweep
    res, _ = run
    peaks, conv, best, rtf = drop_sweep(res, "drop")
    assert conv == pytest.approx(800.0)
    assert best == 1e-6
    # Timed by hyperfine at that step (drop_1e-6.json): from its median, min, max.
    med, lo, hi = res.hf("drop_1e-6")
    assert rtf == pytest.approx((0.05 / med, 0.05 / hi, 0.05 / lo))
    assert drop_sweep(res, "pdrop")[2] == 5e-6
    assert drop_sweep(res, "cdrop")[2] == 1e-5


def test_drop_sweep_without_runs(run):
    from aab_bench.drop import drop_sweep
    res, work = run
    copy_without(work, "cdrop_*.csv")
    assert drop_sweep(res, "cdrop") == ({}, None, None, None)


def test_peak_force_is_the_largest_at_either_bearing(tmp_path):
    from aab_bench.drop import peak_force
    sample.drop_csv(tmp_path / "a.csv", 500.0, "A")
    sample.drop_csv(tmp_path / "b.csv", 700.0, "B")
    assert peak_force(tmp_path / "a.csv") == pytest.approx(500.0)
    assert peak_force(tmp_path / "b.csv") == pytest.approx(700.0)


def test_overhead_below_resolution(run):
    """An aab overhead within 5 % of the time inside the FMU is reported as a bound."""
    from aab_bench.single import report_overhead
    res, work = run
    for k in (1, 2, 3):  # the probe as slow as aab's whole per-step time at 10 µs
        sample.probe(work / "results" / f"probe_bearing_1e-5_{k}.txt", 10000, 2.4)
    d = render(report_overhead, res)
    row = next(ln for ln in d.lines if ln.startswith("| ActiveAuxiliaryBearing | 10 µs |"))
    assert "(below resolution)" in row and "| ≥ " in row


def test_master_share_not_resolved_when_the_probe_is_slower(run):
    from aab_bench.drop import report_overhead
    res, work = run
    for k in (1, 2, 3):
        for h, n in (("1e-6", 50000), ("5e-7", 100000)):
            sample.probe(work / "results" / f"probe_coupled_{h}_{k}.txt", n, 500.0)
    d = render(report_overhead, res)
    assert any("not resolved (the probe ran slower than the run)" in ln for ln in d.lines)
    assert d.targets[-1][0] == "master overhead ≤ 10 % of a coupled run" and d.targets[-1][1] is None

    from aab_bench.changes import report_targets
    t = render(lambda r, dd: (dd.targets.extend(d.targets), report_targets(r, dd)), res)
    assert any(ln.startswith("| master overhead ≤ 10 % of a coupled run | not resolved in this run (host noise) |")
               for ln in t.lines)


def test_failed_runs_get_rows_that_say_so(page):
    text, _ = page
    assert "| all ME, rtol 1e-5 | – | failed | | | |" in text
    assert "| ActiveAuxiliaryBearing (FMI 2.0) | failed | | | | | | | | |" in text
    # A summary that was not written: its steps read "?".
    assert "| ME rotor + CS bearings, step 0.5 µs | ? |" in text


def test_routes_table_and_instructions(page):
    text, _ = page
    assert "baseline's FMUs (commit d8dae56, before" in text
    # callgrind: (whole − one step) / (steps − 1) of the sample's counts
    per = (235_443_901 - 38_120_777) / (round(0.05 / 1e-5) - 1)
    assert f"| 235e6 | 38e6 | {per/1e3:.1f}e3 |" in text
    # perf: one row per shared object, one per function with its object
    assert "| libactive_auxiliary_bearing.so | 48.12% |" in text
    assert "| `aab_rotor::kernel::substep` | librotor_amb.so | 14.71% |" in text
    assert "| `clear_page_erms` | [kernel.kallsyms] | 1.10% |" in text


def test_defaults_section(run):
    from aab_bench.report import defaults_section
    res, _ = run
    text = defaults_section(res)
    assert text.startswith("\n## What a user gets by default (issue 24)\n")
    assert "| this build | 5 µs | 0.1 s | — | 0.30 s | 0.30 s | 0.328 |" in text
    assert "| contract | 4 | 1.75 s | 137 |" in text
    assert "Converged peak (this build, 0.25 µs): 787.9 N." in text
