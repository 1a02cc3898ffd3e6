"""The measurements' command lines, read without running them (`run --dry-run`), and the drop's
wiring against the one the shell script passed."""

import subprocess
import sys

from conftest import RECORDED, ROOT


def test_drop_wiring_is_the_shell_scripts():
    from aab_bench.wiring import drop_args, drop_args_pred
    lines = (RECORDED / "drop_args.txt").read_text().splitlines()
    rotor, bearing = "/fmu/RotorAMB.fmu", "/fmu/ActiveAuxiliaryBearing.fmu"
    assert lines[1].split() == drop_args(rotor, bearing)
    assert lines[2].split() == drop_args_pred(rotor, bearing, "false")


def test_contact_step_is_bounded_by_10_us():
    from aab_bench.wiring import contact_step
    assert [contact_step(h) for h in ("2e-5", "1e-5", "5e-6", "2.5e-7")] == ["1e-05", "1e-05", "5e-06", "2.5e-07"]


def dry_run(tmp_path, *args):
    p = subprocess.run([sys.executable, "-m", "aab_bench", "run", "--dry-run", "--work", str(tmp_path / "w"), *args],
                       cwd=ROOT, env={"PYTHONPATH": str(ROOT / "python"), "PATH": "/usr/bin:/bin", "PYTHONDONTWRITEBYTECODE": "1"},
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p.stdout.splitlines()


def test_dry_run_of_every_section_writes_nothing(tmp_path):
    page = ROOT / "docs" / "benchmarks.md"
    before = page.stat().st_mtime_ns
    cmds = dry_run(tmp_path)
    assert not (tmp_path / "w" / "benchmarks.md").exists()
    assert page.stat().st_mtime_ns == before
    joined = "\n".join(cmds)
    for piece in ("aab_bearing_1e-6_0.1.json", "pythonfmu3 build", "pdrop_2.5e-7.csv", "route_false_ijrm_5e-6_one.json",
                  "valgrind --tool=callgrind", "perf record -F 20000", "--interface '*=me'", "instances_8.json",
                  "cargo bench --quiet --bench limits -- --warm-up-time 2 --measurement-time 5", "me_fmpy.py rotor"):
        assert piece in joined, piece


def test_dry_run_of_one_section(tmp_path):
    cmds = dry_run(tmp_path, "--section", "single", "--quick")
    hf = [c for c in cmds if c.startswith("hyperfine")]
    # 2 stops at 1 µs, 3 at 10 µs; aab and fmpy on the bearing and on the oscillator
    assert len(hf) == 20
    first = hf[0]
    assert "--runs 2 --export-json" in first and first.endswith(
        "--set A.contactForce.y=-100 --stop-time 0.1 --step 1e-6 --quiet'")
    assert sum(c.startswith(str(ROOT / "target/release/deps/probe")) for c in cmds) == 12
