"""One case: one `aab simulate` subprocess, then its metrics. Runs on a Dask worker (or in-process).

The task gets everything it needs in a plain dict (`payload`), so a worker needs nothing but this
package and, unless the master and FMUs are shipped with the task (`blobs`), the same paths.
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
from pathlib import Path

from . import metrics as M

ERROR_CHARS = 2000


def command(payload: dict, aab: str, fmus: dict, csv: str, summary: str = "summary.json") -> list[str]:
    """The `aab simulate` command line of a case: the result file `csv` only when the case records
    signals (for reductions); the built-in metrics come from the run summary `summary`."""
    key = payload["key"]
    cmd = [aab, "simulate"]
    for name in sorted(fmus):
        cmd += ["--fmu", f"{name}={fmus[name]}"]
    for a, b in key["connections"]:
        cmd += ["--connect", f"{a}={b}"]
    for t, v in key["set"]:
        cmd += ["--set", f"{t}={v}"]
    cmd += ["--start-time", repr(key["start_time"]), "--stop-time", repr(key["stop_time"]),
            "--step", repr(key["step"]), "--algorithm", key["algorithm"]]
    if key.get("tolerance") is not None:
        cmd += ["--tolerance", repr(key["tolerance"])]
    if key.get("output_interval") is not None:
        cmd += ["--output-interval", repr(key["output_interval"])]
    for r in key["record"]:
        cmd += ["--record", r]
    if key["record"]:
        cmd += ["--output", csv]
    cmd += ["--summary-json", summary, "--quiet"]
    return cmd


def _cache_dir() -> Path:
    d = os.environ.get("AAB_SWEEP_CACHE")
    if d:
        return Path(d)
    return Path(tempfile.gettempdir()) / f"aab-sweep-cache-{os.getuid()}"


def materialize(sha: str, filename: str, data: bytes, executable: bool = False) -> str:
    """A worker-local copy of a shipped file, keyed by its hash (written once, atomically)."""
    d = _cache_dir() / sha
    p = d / filename
    if p.is_file():
        return str(p)
    d.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".tmp-")
    with os.fdopen(fd, "wb") as f:
        f.write(data)
    if executable:
        os.chmod(tmp, 0o755)
    os.replace(tmp, p)
    return str(p)


def _error_line(stderr: str, rc: int) -> str:
    lines = [ln.strip() for ln in stderr.splitlines() if ln.strip()]
    err = [ln for ln in lines if ln.startswith("aab: error")]
    msg = err[-1] if err else (lines[-1] if lines else f"aab exited with status {rc}")
    if rc < 0:
        msg = f"killed by signal {-rc}: {msg}"
    return msg[:ERROR_CHARS]


def _kill(proc: subprocess.Popen):
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.communicate()


def run_case(payload: dict, blobs: dict | None = None) -> dict:
    """Run one case; never raises for a failing simulation: the status says what happened."""
    started = time.perf_counter()
    res = {"case_id": payload["case_id"], "index": payload["index"], "status": "ok", "error": "",
           "metrics": {m: None for m in payload["key"]["metrics"]}, "host": socket.gethostname(),
           "pid": os.getpid()}
    work = tempfile.mkdtemp(prefix=f"aab-case-{payload['case_id']}-")
    try:
        if blobs is not None:
            aab = materialize(payload["aab_sha256"], "aab", blobs["aab"], executable=True)
            fmus = {n: materialize(payload["key"]["fmus"][n], os.path.basename(payload["fmu_paths"][n]), blobs[n])
                    for n in payload["fmu_paths"]}
        else:
            aab, fmus = payload["aab"], payload["fmu_paths"]
        csv = os.path.join(work, "result.csv")
        summary = os.path.join(work, "summary.json")
        cmd = command(payload, aab, fmus, csv, summary)
        try:
            # A session of its own: on a timeout or an interrupt the whole process group goes.
            proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                    stderr=subprocess.PIPE, text=True, cwd=work, start_new_session=True)
        except OSError as e:
            res["status"] = "failed"
            res["error"] = f"cannot run the master {aab}: {e}"[:ERROR_CHARS]
            return res
        try:
            _, stderr = proc.communicate(timeout=payload["timeout"])
        except subprocess.TimeoutExpired:
            _kill(proc)
            res["status"] = "timeout"
            res["error"] = f"timed out after {payload['timeout']:g} s"
            return res
        except BaseException:
            _kill(proc)
            raise
        if proc.returncode != 0:
            res["status"] = "failed"
            res["error"] = _error_line(stderr, proc.returncode)
            return res
        try:
            res["metrics"] = M.compute(payload["key"]["metrics"], M.read_summary(summary),
                                       csv if payload["key"]["record"] else None)
        except Exception as e:  # noqa: BLE001 - a result file we cannot evaluate is a failed case
            res["status"] = "failed"
            res["error"] = f"metrics: {type(e).__name__}: {e}"[:ERROR_CHARS]
        return res
    finally:
        res["wall_time_s"] = time.perf_counter() - started
        shutil.rmtree(work, ignore_errors=True)
