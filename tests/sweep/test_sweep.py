"""Sweeps on Dask: same table as case by case, a killed worker, resume after an interrupt,
failing and timed-out cases, a row re-run alone."""

import json
import os
import signal
import subprocess
import sys

import pytest
from conftest import ROOT, calls, logging_aab, table, write_study

from aab_sweep import load_study, run_sweep
from aab_sweep.runner import local_cluster

# 2 x 2 grid x 2 random draws = 8 cases; the 2 with clearance 0.6 mm and AMB clearance 0.5 mm are
# refused by the rotor FMU at initialization (the auxiliary clearance must be the smaller one).
STUDY = """
[parameters]
rotor.clearance = [4e-4, 6e-4]
rotor.amb.clearance = [5e-4, 8e-4]
rotor.friction = { uniform = [0.05, 0.3] }

[sampling]
seed = 11
samples = 2

[[maps]]
metric = "peak_contact_force_N"
x = "rotor.clearance"
y = "rotor.amb.clearance"
"""
METRICS = ["peak_contact_force_N", "contact_time_fraction", "peak_bearing_displacement_m", "sustained_rub",
           "backward_whirl", "whirl_rate_rad_s", "steps", "min(rotor.midspan.y)"]


@pytest.fixture(scope="module")
def study_path(tmp_path_factory, fmu_dir):
    return write_study(tmp_path_factory.mktemp("study"), fmu_dir, STUDY, name="grid", metrics=METRICS)


@pytest.fixture(scope="module")
def serial_table(tmp_path_factory, study_path, aab):
    """The reference: every case one by one, in this process, no Dask."""
    out = tmp_path_factory.mktemp("serial")
    res = run_sweep(load_study(study_path), out, serial=True, aab=aab, progress=False)
    assert len(res.computed) == 8 and res.reused == []
    return out / "results.csv"


def test_local_cluster_gives_the_table_of_the_cases_run_one_by_one(tmp_path, study_path, serial_table, aab):
    ref = table(serial_table)
    assert [r["status"] for r in ref].count("failed") == 2
    assert all(r["status"] == "ok" for r in ref if not (r["rotor.clearance"] == "0.0006" and r["rotor.amb.clearance"] == "0.0005"))
    failed = [r for r in ref if r["status"] == "failed"]
    assert all("auxiliary clearance must be smaller than the AMB clearance" in r["error"] for r in failed)
    assert all(r["peak_contact_force_N"] == "" for r in failed)
    assert all(float(r["peak_contact_force_N"]) > 0 and int(r["steps"]) == 800 for r in ref if r["status"] == "ok")

    cluster = local_cluster(2)
    from distributed import Client

    with Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        res = run_sweep(load_study(study_path), tmp_path, client=client, aab=aab, progress=False)
    cluster.close()
    assert len(res.computed) == 8
    assert table(tmp_path / "results.csv") == ref
    # every row can be run alone: it holds all inputs, the seed-derived values included
    row = ref[3]
    inputs = json.loads(row["inputs"])
    assert ["rotor.friction", row["rotor.friction"]] in inputs["key"]["set"]
    assert inputs["seed"] == 11 and inputs["sample"] == int(row["sample"])
    # the Parquet table holds the same
    import pyarrow.parquet as pq

    pt = pq.read_table(tmp_path / "results.parquet").to_pylist()
    assert [r["case_id"] for r in pt] == [r["case_id"] for r in ref]
    assert [r["peak_contact_force_N"] for r in pt] == [float(r["peak_contact_force_N"]) if r["peak_contact_force_N"] else None for r in ref]
    # and the map
    assert [p.name for p in res.maps] == ["map-peak_contact_force_N-rotor_clearance-rotor_amb_clearance.png"]
    assert res.maps[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # no temporary file left behind
    assert not [p for p in tmp_path.rglob(".*tmp-*")]


def test_a_killed_worker_does_not_lose_a_case(tmp_path, study_path, serial_table, aab):
    """Kill one of 2 workers while it runs a case (the scheduler is reached by its address, and
    the master and FMUs shipped as for a remote cluster): every case still completes."""
    from distributed import Client

    cluster = local_cluster(2)
    control = Client(cluster)
    killed = []

    def kill_one(case, res, done, total):
        if killed:
            return
        busy = [w for w, keys in control.processing().items() if keys]
        assert busy, "no worker busy to kill"
        pid = control.run(os.getpid, workers=[busy[0]])[busy[0]]
        os.kill(pid, signal.SIGKILL)
        killed.append(pid)

    try:
        res = run_sweep(load_study(study_path), tmp_path, scheduler=cluster.scheduler_address, ship=True,
                        aab=aab, progress=False, on_result=kill_one)
    finally:
        control.close()
        cluster.close()
    assert len(killed) == 1
    rows = table(tmp_path / "results.csv")
    assert len(rows) == 8 and not [r for r in rows if "dask" in r["error"]]
    assert rows == table(serial_table)


def test_interrupted_sweep_resumes_without_recomputing_finished_cases(tmp_path, study_path, aab):
    # From the fourth call on, the stand-in blocks on a gate (a FIFO the test holds open for
    # writing) until the test releases it: exactly three cases can finish, however fast or slow
    # the machine, and the interrupt is sent once the third is recorded (its progress line), so
    # the sweep cannot end before the interrupt takes effect. No sleep, no deadline.
    gate = tmp_path / "gate"
    os.mkfifo(gate)
    holder = os.open(gate, os.O_RDWR)  # a writer: the stand-ins' open does not block, their read does
    wrapper, log = logging_aab(tmp_path, aab, extra=(
        f'if [ "$(wc -l < \'{tmp_path / "aab-calls.log"}\')" -gt 3 ] && [ -p \'{gate}\' ]; then '
        f'read _ < \'{gate}\'; fi 2>/dev/null'))

    def release():
        # New callers pass the gate once it is gone; the blocked ones read EOF when the last
        # writer closes (a caller between the test and the open finds no FIFO and goes on).
        if gate.exists():
            gate.unlink()
        os.close(holder)

    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "aab_sweep", "run", str(study_path), "--out", str(out), "--aab", str(wrapper),
           "--workers", "2"]
    p = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        seen = []
        for line in p.stderr:  # one progress line per recorded case (stderr is not a terminal)
            seen.append(line)
            if "[3/8]" in line:
                break
        else:
            pytest.fail("the sweep ended before its third case: " + "".join(seen))
        p.send_signal(signal.SIGINT)  # Ctrl-C
        err = "".join(seen) + p.stderr.read()
        p.wait()
    finally:
        release()
    assert p.returncode == 130, err
    assert "interrupted with 3 of 8 cases finished" in err and "run the same command again to resume" in err
    finished = {f.name: (f.stat().st_mtime_ns, f.read_bytes()) for f in (out / "cases").glob("*.json")}
    assert len(finished) == 3, err
    assert not (out / "results.csv").exists()
    partial = table(out / "results.partial.csv")
    assert len(partial) == len(finished)
    n_first = len(calls(log))

    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert f"{len(finished)} of 8 cases already finished" in r.stderr
    assert len(calls(log)) - n_first == 8 - len(finished)  # nothing finished ran again
    for name, (mtime, data) in finished.items():
        f = out / "cases" / name
        assert (f.stat().st_mtime_ns, f.read_bytes()) == (mtime, data)
    rows = table(out / "results.csv")
    assert len(rows) == 8 and not (out / "results.partial.csv").exists()

    # once more: all finished, nothing runs, no cluster
    n = len(calls(log))
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "8 of 8 cases already finished" in r.stderr
    assert len(calls(log)) == n and table(out / "results.csv") == rows


def test_timed_out_and_failing_cases_are_recorded_and_the_sweep_goes_on(tmp_path, fmu_dir, aab):
    # The master hangs for one clearance (a stand-in that never ends on its own), fails for
    # another. The case timeout is 20 times what a real case of this study takes (~0.5 s), so a
    # busy machine cannot make a real case time out; the hung one is killed at it. Its sleep
    # carries this process's id, so that the check for it finds no other test's.
    hang = f"sleep 600.{os.getpid()}"
    wrapper, log = logging_aab(tmp_path, aab, extra=(
        f'case "$*" in *rotor.clearance=0.0005*) exec {hang};; esac\n'
        'case "$*" in *rotor.clearance=0.0006*) echo "aab: error: something broke" >&2; exit 3;; esac'))
    p = write_study(tmp_path, fmu_dir, "[parameters]\nrotor.clearance = [4e-4, 5e-4, 6e-4, 7e-4]\n",
                    stop_time=0.002, timeout=10)
    res = run_sweep(load_study(p), tmp_path / "out", serial=True, aab=wrapper, progress=False)
    st = {r["rotor.clearance"]: (r["status"], r["error"]) for r in res.rows}
    assert st[4e-4] == ("ok", "") and st[7e-4] == ("ok", "")
    assert st[5e-4] == ("timeout", "timed out after 10 s")
    assert st[6e-4] == ("failed", "aab: error: something broke")
    # the hung stand-in was killed with its process group
    assert subprocess.run(["pgrep", "-f", hang], capture_output=True).stdout == b""
    # failed cases count as finished; --retry-failed runs them again
    n = len(calls(log))
    run_sweep(load_study(p), tmp_path / "out", serial=True, aab=wrapper, progress=False)
    assert len(calls(log)) == n
    res = run_sweep(load_study(p), tmp_path / "out", serial=True, aab=wrapper, progress=False, retry_failed=True)
    assert len(calls(log)) == n + 2 and sorted(res.computed) == sorted(r["case_id"] for r in res.rows if r["status"] != "ok")


def test_a_row_reruns_alone(serial_table, aab):
    rows = table(serial_table)
    case = next(r["case"] for r in rows if r["status"] == "ok")
    r = subprocess.run([sys.executable, "-m", "aab_sweep", "rerun", str(serial_table), case, "--aab", str(aab)], cwd=ROOT,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "same as the table" in r.stdout and "warning" not in r.stderr
    r = subprocess.run([sys.executable, "-m", "aab_sweep", "rerun", str(serial_table), case, "--print"], cwd=ROOT,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and " simulate " in r.stdout and "--set rotor.friction=" in r.stdout


def test_the_sweep_runs_pinned_copies_of_the_fmus_and_the_master(tmp_path, fmu_dir, aab):
    """A rebuild during a sweep must not change what its cases run: they run content-addressed
    copies; an FMU that changed between loading the study and running it is refused."""
    import shutil

    fd = tmp_path / "fmu"
    fd.mkdir()
    for n in ("RotorAMB.fmu", "ActiveAuxiliaryBearing.fmu"):
        shutil.copy(fmu_dir / n, fd / n)
    p = write_study(tmp_path, fd, "[parameters]\nrotor.clearance = [4e-4]\n", stop_time=0.001)
    study = load_study(p)
    res = run_sweep(study, tmp_path / "out", serial=True, aab=aab, progress=False)
    doc = json.loads(next((tmp_path / "out" / "cases").glob("*.json")).read_text())
    assert res.rows[0]["status"] == "ok" and doc["result"]["status"] == "ok"
    with open(fd / "RotorAMB.fmu", "ab") as f:
        f.write(b"\0")  # "rebuilt"
    from aab_sweep.runner import FileChangedError

    with pytest.raises(FileChangedError, match="RotorAMB.fmu changed"):
        run_sweep(study, tmp_path / "out2", serial=True, aab=aab, progress=False)
