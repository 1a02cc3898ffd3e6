"""Running a study: local Dask cluster (all cores) or an existing one, or serially; resume; the table."""

from __future__ import annotations

import hashlib
import io
import json
import os
import shutil
import sys
import tempfile
import time
import uuid
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

from . import case as C
from .files import write_atomic
from .fmu import default_aab, sha256_file
from .maps import plot_maps
from .study import Case, Study, fmt_value, key_id

STATUSES = ("ok", "failed", "timeout")


class FileChangedError(Exception):
    pass


class SweepInterrupted(Exception):
    def __init__(self, done: int, total: int, out_dir: Path):
        self.done, self.total, self.out_dir = done, total, out_dir
        super().__init__(f"interrupted with {done} of {total} cases finished (kept in {out_dir}/cases); "
                         f"run the same command again to resume")


@dataclass
class SweepResult:
    out_dir: Path
    rows: list[dict]
    computed: list[str] = field(default_factory=list)  # case ids run by this call
    reused: list[str] = field(default_factory=list)  # case ids found finished
    tables: list[Path] = field(default_factory=list)
    maps: list[Path] = field(default_factory=list)

    @property
    def failed(self) -> int:
        return sum(1 for r in self.rows if r["status"] != "ok")


# ---------------------------------------------------------------------------------------------
# cases -> payloads, results -> rows


def payload(study: Study, case: Case, aab: str, aab_sha: str, fmu_paths: dict | None = None) -> dict:
    return {"case_id": case.case_id, "index": case.index, "key": case.key,
            "fmu_paths": dict(fmu_paths or study.components),
            "aab": aab, "aab_sha256": aab_sha, "timeout": study.timeout}


def inputs_of(study: Study, case: Case, aab_sha: str) -> dict:
    """Everything a row needs to be run again alone (`python -m aab_sweep rerun`)."""
    return {"key": case.key, "seed": study.seed, "sample": case.sample, "fmu_paths": dict(study.components),
            "aab_sha256": aab_sha, "timeout": study.timeout}


def row_of(study: Study, case: Case, res: dict, aab_sha: str) -> dict:
    row = {"case": case.index, "case_id": case.case_id, "status": res["status"]}
    if study.samples > 1 or any(not p.is_grid for p in study.parameters):
        row["sample"] = case.sample
    row.update(case.params)
    for m in study.metrics:
        row[m] = res.get("metrics", {}).get(m)
    row["wall_time_s"] = res.get("wall_time_s")
    row["error"] = res.get("error", "")
    row["inputs"] = json.dumps(inputs_of(study, case, aab_sha), sort_keys=True, separators=(",", ":"))
    return row


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def table_csv(rows: list[dict]) -> str:
    import csv

    if not rows:
        return ""
    cols = list(rows[0])
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for r in rows:
        w.writerow([_cell(r.get(c)) for c in cols])
    return buf.getvalue()


def table_parquet(rows: list[dict]) -> bytes:
    import pyarrow as pa
    import pyarrow.parquet as pq

    cols = list(rows[0]) if rows else []
    arrays = {}
    for c in cols:
        vals = [r.get(c) for r in rows]
        try:
            arrays[c] = pa.array(vals)
        except (pa.ArrowInvalid, pa.ArrowTypeError):
            arrays[c] = pa.array([None if v is None else _cell(v) for v in vals], type=pa.string())
    buf = io.BytesIO()
    pq.write_table(pa.table(arrays), buf)
    return buf.getvalue()


def write_tables(out_dir: Path, rows: list[dict], name: str = "results") -> list[Path]:
    rows = sorted(rows, key=lambda r: r["case"])
    p_csv, p_pq = out_dir / f"{name}.csv", out_dir / f"{name}.parquet"
    write_atomic(p_csv, table_csv(rows))
    paths = [p_csv]
    try:
        write_atomic(p_pq, table_parquet(rows))
        paths.append(p_pq)
    except ImportError:
        pass
    return paths


def read_table(path) -> list[dict]:
    """Rows of a results.csv, values as strings (the `inputs` column as written)."""
    import csv

    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# ---------------------------------------------------------------------------------------------
# progress


class Progress:
    def __init__(self, total: int, reused: int, enabled: bool, stream=None):
        self.total, self.done, self.failed = total, reused, 0
        self.enabled = enabled
        self.stream = stream or sys.stderr
        self.t0 = time.monotonic()
        self.first = reused
        self.tty = self.enabled and hasattr(self.stream, "isatty") and self.stream.isatty()

    @staticmethod
    def _hms(s: float) -> str:
        s = int(round(s))
        return f"{s // 3600:d}:{s // 60 % 60:02d}:{s % 60:02d}"

    def update(self, case: Case | None, res: dict):
        self.done += 1
        if res["status"] != "ok":
            self.failed += 1
        if not self.enabled:
            return
        el = time.monotonic() - self.t0
        ran = self.done - self.first
        left = el / ran * (self.total - self.done) if ran else 0.0
        what = f"case {case.index} {res['status']} {res.get('wall_time_s', 0.0):.2f} s" if case else ""
        line = (f"aab-sweep: [{self.done:>{len(str(self.total))}}/{self.total}] {what}"
                f" | {self.failed} not ok | {self._hms(el)} elapsed, ~{self._hms(left)} left")
        if res["status"] != "ok" and not self.tty:
            line += f" | {res.get('error', '')[:200]}"
        if self.tty:
            self.stream.write("\r\x1b[K" + line)
            if self.done == self.total:
                self.stream.write("\n")
        else:
            self.stream.write(line + "\n")
        self.stream.flush()

    def note(self, msg: str):
        if self.enabled:
            if self.tty:
                self.stream.write("\r\x1b[K")
            self.stream.write(f"aab-sweep: {msg}\n")
            self.stream.flush()


# ---------------------------------------------------------------------------------------------
# the cluster


def default_workers() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def local_cluster(workers: int | None = None):
    """A local Dask cluster: one single-threaded worker process per core (each case is one
    subprocess, so one at a time per core); no dashboard."""
    from distributed import LocalCluster

    return LocalCluster(n_workers=workers or default_workers(), threads_per_worker=1, processes=True,
                        dashboard_address=None)


def _package_zip() -> str:
    """This package as a zip, for Client.upload_file to a remote cluster."""
    pkg = Path(__file__).resolve().parent
    d = tempfile.mkdtemp(prefix="aab-sweep-pkg-")
    p = os.path.join(d, "aab_sweep.zip")
    with zipfile.ZipFile(p, "w") as z:
        # The modules and the package data they read (rust_names.json).
        for f in sorted([*pkg.glob("*.py"), *pkg.glob("*.json")]):
            z.write(f, f"aab_sweep/{f.name}")
    return p


# ---------------------------------------------------------------------------------------------
# the sweep


def load_finished(out_dir: Path, case_id: str) -> dict | None:
    p = out_dir / "cases" / f"{case_id}.json"
    try:
        with open(p) as f:
            doc = json.load(f)
        res = doc["result"]
        if res.get("status") in STATUSES and res.get("case_id") == case_id:
            return res
    except (OSError, ValueError, KeyError, TypeError):
        pass
    return None


def run_sweep(study: Study, out_dir, *, client=None, scheduler: str | None = None, workers: int | None = None,
              serial: bool = False, retry_failed: bool = False, aab=None, ship: bool | None = None,
              progress: bool = True, on_result=None, maps: bool = True) -> SweepResult:
    """Run every case of `study` not yet finished in `out_dir`; write the table (and maps).

    Where: `serial` (in this process, one by one), `client` (a distributed.Client), `scheduler`
    (the address of an existing cluster), or else a new local cluster of `workers` processes
    (default: all cores). `ship` sends the master and the FMUs to the workers with the tasks
    (default: only to an existing cluster, which may not share our file system).
    `on_result(case, result, done, total)` is called after each finished case.
    """
    out_dir = Path(out_dir)
    aab = Path(aab) if aab else default_aab()
    if not aab.is_file():
        raise FileNotFoundError(f"the master {aab} does not exist: run `cargo build --release` (or give --aab / $AAB_BIN)")
    aab = aab.resolve()
    # Pin the master and the FMUs: content-addressed copies (keyed by SHA-256) are what the cases
    # run, so a rebuild during the sweep changes nothing, and each row's hashes are what ran.
    aab_bytes = aab.read_bytes()
    aab_sha = hashlib.sha256(aab_bytes).hexdigest()
    pinned_aab = C.materialize(aab_sha, "aab", aab_bytes, executable=True)
    blobs_data = {"aab": aab_bytes}
    pinned = {}
    for n, p in study.components.items():
        data = Path(p).read_bytes()
        sha = hashlib.sha256(data).hexdigest()
        if sha != study.fmu_sha256[n]:
            raise FileChangedError(f"{p} changed since the study was loaded (rebuilt?): load it again")
        pinned[n] = C.materialize(sha, Path(p).name, data)
        blobs_data[n] = data
    cases = study.cases()
    by_id: dict[str, list[Case]] = {}
    for c in cases:
        by_id.setdefault(c.case_id, []).append(c)
    results: dict[str, dict] = {}
    reused = []
    for cid in by_id:
        res = load_finished(out_dir, cid)
        if res is not None and (res["status"] == "ok" or not retry_failed):
            results[cid] = res
            reused.append(cid)
    todo = [cid for cid in by_id if cid not in results]
    (out_dir / "cases").mkdir(parents=True, exist_ok=True)
    write_atomic(out_dir / "study.toml", Path(study.path).read_bytes())
    prog = Progress(len(by_id), len(reused), progress)
    if reused:
        prog.note(f"{len(reused)} of {len(by_id)} cases already finished in {out_dir}; running the other {len(todo)}")
    computed: list[str] = []

    def finish(cid: str, res: dict):
        c = by_id[cid][0]
        doc = {"result": res, "case": {"index": c.index, "sample": c.sample, "params": c.params,
                                       "inputs": inputs_of(study, c, aab_sha)},
               "command": C.command(payload(study, c, str(aab), aab_sha), str(aab), study.components, "result.csv")}
        write_atomic(out_dir / "cases" / f"{cid}.json", json.dumps(doc, indent=1, sort_keys=True))
        results[cid] = res
        computed.append(cid)
        prog.update(c, res)
        if on_result is not None:
            on_result(c, res, prog.done, prog.total)

    own_client = own_cluster = None
    try:
        if todo and serial:
            for cid in todo:
                finish(cid, C.run_case(payload(study, by_id[cid][0], pinned_aab, aab_sha, pinned)))
        elif todo:
            from distributed import as_completed

            if client is None:
                if scheduler:
                    from distributed import Client

                    own_client = client = Client(scheduler)
                    ship = True if ship is None else ship
                else:
                    from distributed import Client

                    own_cluster = local_cluster(workers)
                    own_client = client = Client(own_cluster)
            if scheduler:
                z = _package_zip()
                try:
                    client.upload_file(z)
                except Exception as e:  # noqa: BLE001 - a local cluster has the package anyway
                    prog.note(f"could not upload the package to the workers ({e}); they must have it installed")
                finally:
                    shutil.rmtree(os.path.dirname(z), ignore_errors=True)
            n_workers = len(client.scheduler_info().get("workers", {}))
            prog.note(f"running {len(todo)} cases on Dask ({n_workers} workers, scheduler {client.scheduler.address})")
            blobs = None
            if ship:
                blobs = client.scatter([blobs_data], broadcast=True)[0]
            prog.t0 = time.monotonic()  # the ETA without the cluster's start
            tag = uuid.uuid4().hex[:8]
            futs = {}
            for cid in todo:
                f = client.submit(C.run_case, payload(study, by_id[cid][0], pinned_aab, aab_sha, pinned), blobs,
                                  key=f"aab-case-{cid}-{tag}", pure=False)
                futs[f] = cid
            try:
                for f in as_completed(list(futs)):
                    cid = futs[f]
                    try:
                        res = f.result()
                    except Exception as e:  # noqa: BLE001 - e.g. KilledWorker: recorded, the sweep goes on
                        res = {"case_id": cid, "index": by_id[cid][0].index, "status": "failed",
                               "error": f"dask: {type(e).__name__}: {e}"[:C.ERROR_CHARS],
                               "metrics": {m: None for m in study.metrics}, "wall_time_s": None}
                    f.release()
                    finish(cid, res)
            except BaseException:
                client.cancel([f for f, cid in futs.items() if cid not in results])
                raise
    except KeyboardInterrupt:
        rows = [row_of(study, c, results[c.case_id], aab_sha) for c in cases if c.case_id in results]
        write_tables(out_dir, rows, "results.partial")
        raise SweepInterrupted(len(results), len(by_id), out_dir) from None
    finally:
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()
    rows = [row_of(study, c, results[c.case_id], aab_sha) for c in cases]
    tables = write_tables(out_dir, rows)
    for stale in ("results.partial.csv", "results.partial.parquet"):
        try:
            os.unlink(out_dir / stale)
        except FileNotFoundError:
            pass
    result = SweepResult(out_dir, rows, computed, reused, tables)
    if maps and study.maps:
        result.maps = plot_maps(study, rows, out_dir)
    prog.note(f"{len(rows)} cases ({result.failed} not ok; {len(computed)} run now, {len(reused)} reused); "
              f"table {tables[0]}" + (f", maps {', '.join(str(p) for p in result.maps)}" if result.maps else ""))
    return result


__all__ = ["run_sweep", "SweepResult", "SweepInterrupted", "write_tables", "read_table", "fmt_value", "local_cluster"]


def collect(study: Study, out_dir, aab=None) -> list[dict]:
    """The rows of the cases of `study` finished in `out_dir` (no running)."""
    out_dir = Path(out_dir)
    aab = Path(aab) if aab else default_aab()
    aab_sha = sha256_file(aab) if aab.is_file() else ""
    rows = []
    for c in study.cases():
        res = load_finished(out_dir, c.case_id)
        if res is not None:
            rows.append(row_of(study, c, res, aab_sha))
    return rows


def payload_from_inputs(inputs: dict, aab, fmu_dir=None) -> dict:
    """A case's payload rebuilt from a table row's `inputs` alone (`rerun`)."""
    key = inputs["key"]
    aab = Path(aab).resolve()  # the case runs in a directory of its own
    paths = dict(inputs["fmu_paths"])
    if fmu_dir:
        paths = {n: str(Path(fmu_dir) / Path(p).name) for n, p in paths.items()}
    paths = {n: str(Path(p).resolve()) for n, p in paths.items()}
    return {"case_id": key_id(key), "index": -1, "key": key, "fmu_paths": paths, "aab": str(aab),
            "aab_sha256": sha256_file(aab), "timeout": inputs.get("timeout", 3600.0)}
