"""The sweep's metrics are those of `aab demo`'s summary: same definitions, same numbers."""

import csv
import subprocess

from aab_sweep import metrics as M
from aab_sweep.fmu import read_model_description


def test_metrics_equal_aab_demo_summary(tmp_path, aab, fmu_dir):
    out = tmp_path / "demo"
    r = subprocess.run([str(aab), "demo", "--out", str(out), "--fmu-dir", str(fmu_dir), "--stop-time", "0.012",
                        "--step", "1e-5", "--failure-time", "0.002", "--quiet",
                        "--set", "rotor.shock.acceleration=-98.1", "--set", "rotor.shock.duration=0.012"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    spin = float(read_model_description(fmu_dir / "RotorAMB.fmu").variables["speed"].start)
    names = ["peak_contact_force_N", "contact_time_fraction", "peak_bearing_displacement_m", "sustained_rub",
             "backward_whirl", "whirl_rate_rad_s"]
    with open(out / "summary.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["case"] for r in rows] == ["rigid", "passive", "pid"]
    touched = 0
    for row in rows:
        got = M.compute(names, str(out / f"{row['case']}.csv"), 0.002, spin)
        for n in names:
            want = row[n]
            if n in ("sustained_rub", "backward_whirl"):
                assert got[n] == (want == "true"), (row["case"], n, got[n], want)
            elif n == "whirl_rate_rad_s":  # a sum of angle steps: the order of additions may differ
                assert abs(got[n] - float(want)) <= 1e-9 * max(1.0, abs(float(want))), (row["case"], n, got[n], want)
            else:
                assert got[n] == float(want), (row["case"], n, got[n], want)
        touched += got["peak_contact_force_N"] > 0
    assert touched == 3  # the rotor lands in every case, so the comparison is not of zeros


def test_reductions_of_any_signal(tmp_path):
    p = tmp_path / "r.csv"
    p.write_text("time,c.x,c.y\n0.0,1.0,0.0\n0.5,-3.0,4.0\n1.0,2.0,0.0\n")
    got = M.compute(["max(c.x)", "min(c.x)", "max_abs(c.x)", "mean(c.x)", "final(c.x)", "rms(c.y)",
                     "max_hypot(c.x,c.y)"], str(p), 1e9, 1.0)
    assert got == {"max(c.x)": 2.0, "min(c.x)": -3.0, "max_abs(c.x)": 3.0, "mean(c.x)": 0.0,
                   "final(c.x)": 2.0, "rms(c.y)": (16 / 3) ** 0.5, "max_hypot(c.x,c.y)": 5.0}
    assert M.parse_metric("max(rotor.midspan.y)") == ("max", ["rotor.midspan.y"])
    assert M.parse_metric("loudness") is None
