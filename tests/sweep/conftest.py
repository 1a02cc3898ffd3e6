"""Fixtures of the sweep tests: the package on sys.path, the master, the FMUs, study files."""

import csv
import os
import shutil
import stat
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
# Dask's worker processes and the CLI subprocesses import the package too.
os.environ["PYTHONPATH"] = os.pathsep.join([str(ROOT / "python")] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])

AAB = Path(os.environ.get("AAB_BIN") or ROOT / "target" / "release" / "aab")
FMU_DIR = Path(os.environ.get("AAB_FMU_DIR") or ROOT / "target" / "fmu")


# Snapshots of the master and the FMUs: others may rebuild target/ while the tests run.
@pytest.fixture(scope="session")
def aab(tmp_path_factory) -> Path:
    if not AAB.is_file():
        pytest.fail(f"{AAB} is missing: run `cargo build --release` (or set AAB_BIN)")
    p = tmp_path_factory.mktemp("bin") / "aab"
    shutil.copy2(AAB, p)
    return p


@pytest.fixture(scope="session")
def fmu_dir(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("fmu")
    for n in ("RotorAMB.fmu", "ActiveAuxiliaryBearing.fmu"):
        if not (FMU_DIR / n).is_file():
            pytest.fail(f"{FMU_DIR / n} is missing: run `bash scripts/build-fmus.sh` (or set AAB_FMU_DIR)")
        shutil.copy2(FMU_DIR / n, d / n)
    return d


# A short rotor drop: AMBs off at t = 0 and a 10 g shock that adds to gravity, so the rotor
# lands on both auxiliary bearings after ~3 ms; 8 ms at 10 us steps (~0.5 s a case).
SHORT_DROP = """
[system]
wiring = "rotor-drop"
fmu_dir = "{fmu_dir}"

[simulation]
stop_time = {stop_time}
step = 1e-5
timeout = {timeout}

[fixed]
rotor.amb.failureTime = 0.0
rotor.shock.acceleration = -98.1
rotor.shock.duration = 0.01
"""


def write_study(tmp_path: Path, fmu_dir: Path, body: str, *, name="t", stop_time=0.008, timeout=120,
                metrics=None, head=True) -> Path:
    """A study file: `name`, `metrics`, the short drop (unless head=False) and `body`."""
    top = f'name = "{name}"\n'
    if metrics is not None:
        top += "metrics = [" + ", ".join(f'"{m}"' for m in metrics) + "]\n"
    text = top + (SHORT_DROP.format(fmu_dir=fmu_dir, stop_time=stop_time, timeout=timeout) if head else "")
    text += textwrap.dedent(body)
    p = tmp_path / f"{name}.toml"
    p.write_text(text)
    return p


def logging_aab(tmp_path: Path, real: Path, extra: str = "") -> tuple[Path, Path]:
    """A stand-in for the master that logs each call to a file and then runs the real one."""
    log = tmp_path / "aab-calls.log"
    w = tmp_path / "aab-logging"
    w.write_text(f"#!/bin/sh\necho \"$*\" >> '{log}'\n{extra}\nexec '{real}' \"$@\"\n")
    w.chmod(w.stat().st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
    return w, log


def calls(log: Path) -> list[str]:
    return log.read_text().splitlines() if log.exists() else []


def table(path: Path, drop=("wall_time_s",)) -> list[dict]:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for d in drop:
            r.pop(d, None)
    return rows
