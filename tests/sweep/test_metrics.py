"""The sweep's built-in metrics are those of `aab demo`'s summary, read from the run summary of
`aab simulate --summary-json`: same code (crates/drop-study/src/metrics.rs), so the same numbers bit for bit."""

import csv
import json
import subprocess

import pytest

from aab_sweep import metrics as M
from aab_sweep.case import command
from aab_sweep.study import rotor_drop_connections

DROP = ["--stop-time", "0.012", "--step", "1e-5", "--output-interval", "1e-5"]
SETS = {"rotor.amb.failureTime": "0.002", "rotor.shock.acceleration": "-98.1", "rotor.shock.duration": "0.012"}


def wiring(fmu_dir, case):
    """`aab simulate` flags of a demo case (crates/drop-study/src/wiring.rs, `case_spec`): the
    sweeps' rotor-drop wiring, the demo's default coupling."""
    a = ["--fmu", f"rotor={fmu_dir / 'RotorAMB.fmu'}"]
    if case == "rigid":
        return a
    for b in "AB":
        a += ["--fmu", f"{b}={fmu_dir / 'ActiveAuxiliaryBearing.fmu'}", "--set", f"{b}.pid.enabled={str(case == 'pid').lower()}"]
    for src, dst in rotor_drop_connections():
        a += ["--connect", f"{src}={dst}"]
    return a
    for b in "AB":
        a += ["--fmu", f"{b}={fmu_dir / 'ActiveAuxiliaryBearing.fmu'}", "--set", f"{b}.pid.enabled={str(case == 'pid').lower()}"]
        for ax in "xy":
            a += ["--connect", f"rotor.auxBearing{b}.contactForce.{ax}={b}.contactForce.{ax}",
                  "--connect", f"{b}.displacement.{ax}=rotor.auxBearing{b}.displacement.{ax}",
                  "--connect", f"{b}.velocity.{ax}=rotor.auxBearing{b}.velocity.{ax}"]
    return a


def test_summary_metrics_equal_aab_demo_summary(tmp_path, aab, fmu_dir):
    out = tmp_path / "demo"
    sets = [x for k, v in SETS.items() if k != "rotor.amb.failureTime" for x in ("--set", f"{k}={v}")]
    r = subprocess.run([str(aab), "demo", "--out", str(out), "--fmu-dir", str(fmu_dir), "--scenario", "gentle", *DROP,
                        "--failure-time",
                        SETS["rotor.amb.failureTime"], "--quiet", *sets], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    with open(out / "summary.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [(r["scenario"], r["case"]) for r in rows] == [("gentle", "rigid"), ("gentle", "passive"), ("gentle", "pid")]
    touched = 0
    for row in rows:
        summary = tmp_path / f"{row['case']}.json"
        cmd = [str(aab), "simulate", *wiring(fmu_dir, row["case"]), *DROP, "--quiet", "--summary-json", str(summary)]
        for k, v in SETS.items():
            cmd += ["--set", f"{k}={v}"]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        s = M.read_summary(summary)
        assert set(s["drop"]) == set(M.DROP), "the sweep's names are the summary's keys"
        got = M.compute(list(M.BUILTIN), s, None)
        for n in M.BUILTIN:
            want = row[n]
            if n in ("sustained_rub", "backward_whirl"):
                assert got[n] == (want == "true"), (row["case"], n, got[n], want)
            else:
                assert got[n] == type(got[n])(want), (row["case"], n, got[n], want)
        touched += got["peak_contact_force_N"] > 0
    assert touched == 3  # the rotor lands in every case, so the comparison is not of zeros


def test_no_drop_no_drop_metrics(tmp_path, aab, fmu_dir):
    """A bearing alone is no rotor drop: the summary says so, and the drop metrics are absent."""
    summary = tmp_path / "s.json"
    r = subprocess.run([str(aab), "simulate", "--fmu", f"A={fmu_dir / 'ActiveAuxiliaryBearing.fmu'}", "--stop-time",
                        "1e-3", "--step", "1e-5", "--quiet", "--summary-json", str(summary)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    s = M.read_summary(summary)
    assert s["drop"] is None and s["steps"] == 100 and s["components"] == ["A"]
    assert M.compute(["steps", "peak_contact_force_N"], s, None) == {"steps": 100, "peak_contact_force_N": None}


def test_summary_of_another_format_is_refused(tmp_path):
    p = tmp_path / "s.json"
    p.write_text(json.dumps({"format": M.SUMMARY_FORMAT + 1}))
    with pytest.raises(ValueError, match="summary format"):
        M.read_summary(str(p))


def test_a_case_without_reductions_writes_no_csv():
    key = {"connections": [], "set": [], "start_time": 0.0, "stop_time": 1.0, "step": 0.1, "algorithm": "jacobi",
           "record": [], "metrics": ["steps"]}
    cmd = command({"key": key}, "aab", {"rotor": "R.fmu"}, "r.csv", "s.json")
    assert "--output" not in cmd and cmd[cmd.index("--summary-json") + 1] == "s.json"
    key["record"] = ["rotor.midspan.y"]
    cmd = command({"key": key}, "aab", {"rotor": "R.fmu"}, "r.csv", "s.json")
    assert cmd[cmd.index("--output") + 1] == "r.csv"


def test_reductions_of_any_signal(tmp_path):
    p = tmp_path / "r.csv"
    p.write_text("time,c.x,c.y\n0.0,1.0,0.0\n0.5,-3.0,4.0\n1.0,2.0,0.0\n")
    got = M.compute(["max(c.x)", "min(c.x)", "max_abs(c.x)", "mean(c.x)", "final(c.x)", "rms(c.y)",
                     "max_hypot(c.x,c.y)"], {}, str(p))
    assert got == {"max(c.x)": 2.0, "min(c.x)": -3.0, "max_abs(c.x)": 3.0, "mean(c.x)": 0.0,
                   "final(c.x)": 2.0, "rms(c.y)": (16 / 3) ** 0.5, "max_hypot(c.x,c.y)": 5.0}
    assert M.parse_metric("max(rotor.midspan.y)") == ("max", ["rotor.midspan.y"])
    assert M.parse_metric("loudness") is None


def test_a_shock_with_the_ambs_on_is_the_event_of_its_run(tmp_path, aab, fmu_dir):
    """The 20 g shock of docs/control.md (rotor thrown up, AMBs on, 0.4 mm): the metrics count
    from the shock's start (the AMBs never fail: from their failure time nothing would count)."""
    summary = tmp_path / "s.json"
    r = subprocess.run([str(aab), "simulate", "--fmu", f"rotor={fmu_dir / 'RotorAMB.fmu'}", "--set", "rotor.clearance=0.0004",
                        "--set", f"rotor.shock.acceleration={20 * 9.80665!r}", "--set", "rotor.shock.start=0.01",
                        "--set", "rotor.shock.duration=0.01", "--stop-time", "0.05", "--step", "1e-5", "--quiet",
                        "--summary-json", str(summary)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    drop = M.read_summary(summary)["drop"]
    assert drop["peak_contact_force_N"] > 0 and 0 < drop["contact_time_fraction"] < 1, drop
