"""Running the measurements: the paths of the build under test, the repetitions, and the few
ways a section runs a command (hyperfine, `/usr/bin/time`, the C-ABI probe, plain). With
`dry_run` every command is printed instead of run, so that a section's command lines can be
read without the hours they take."""

from __future__ import annotations

import glob
import os
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


class Bench:
    def __init__(self, work: Path, quick: bool = False, dry_run: bool = False, root: Path = ROOT):
        self.root = Path(root)
        self.target = Path(os.environ.get("CARGO_TARGET_DIR") or self.root / "target")
        self.quick = quick
        self.dry_run = dry_run
        self.runs, self.fmpy_runs = (2, 1) if quick else (10, 3)
        self.crit = ["--warm-up-time", "1", "--measurement-time", "1"] if quick else \
            ["--warm-up-time", "2", "--measurement-time", "5"]
        self.py = str(self.root / ".venv/bin/python")
        self.aab = str(self.target / "release/aab")
        # The FMUs of scripts/build-fmus.sh (always under the repository's target/).
        self.bearing = str(self.root / "target/fmu/ActiveAuxiliaryBearing.fmu")
        self.rotor = str(self.root / "target/fmu/RotorAMB.fmu")
        self.W = Path(work)
        self.R = self.W / "results"
        self.R.mkdir(parents=True, exist_ok=True)
        self._probe: str | None = None

    @property
    def probe(self) -> str:
        """The C-ABI timing driver built by `cargo bench --no-run` (benches/probe.rs), newest first."""
        if self._probe is None:
            found = [p for p in glob.glob(str(self.target / "release/deps/probe-*")) if not p.endswith(".d")]
            if not found:
                if self.dry_run:
                    return str(self.target / "release/deps/probe-HASH")
                raise SystemExit("bench: no probe binary: run `cargo bench --no-run`")
            self._probe = max(found, key=os.path.getmtime)
        return self._probe

    def log(self, msg: str) -> None:
        print(f"bench: {msg}", file=sys.stderr, flush=True)

    def run(self, argv: list[str], check: bool = True, stdout=None, stderr=None, **kw) -> int:
        """Run a command; in a dry run print it. Returns the exit status."""
        argv = [str(a) for a in argv]
        if self.dry_run:
            print(shlex.join(argv))
            return 0
        p = subprocess.run(argv, stdout=stdout, stderr=stderr, **kw)
        if check and p.returncode != 0:
            raise SystemExit(f"bench: {shlex.join(argv)} failed ({p.returncode})")
        return p.returncode

    def run_to(self, argv: list[str], out: Path, err: Path | None = None, check: bool = True) -> int:
        """Run a command with its stdout into `out` (and stderr into `err`)."""
        if self.dry_run:
            return self.run(argv)
        with open(out, "w") as fo, (open(err, "w") if err else open(os.devnull, "w")) as fe:
            return self.run(argv, check=check, stdout=fo, stderr=fe if err else None)

    def hf(self, name: str, runs: int, *commands: list[str]) -> None:
        """hyperfine of whole-process commands -> results/NAME.json (its warm-up run keeps the
        unpacked FMUs; retried without it if that run fails)."""
        cmds = [shlex.join(str(a) for a in c) for c in commands]
        base = ["hyperfine", "--style", "none", "--runs", str(runs), "--export-json", str(self.R / f"{name}.json")]
        if self.dry_run:
            print(shlex.join(base[:3] + ["--warmup", "1"] + base[3:] + cmds))
            return
        quiet = dict(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if subprocess.run(base[:3] + ["--warmup", "1"] + base[3:] + cmds, **quiet).returncode != 0:
            self.run(base + cmds, stdout=subprocess.DEVNULL)

    def timed(self, name: str, argv: list[str], log: Path | None = None, fmt: str = "%e %M") -> None:
        """One run under `/usr/bin/time -f FMT` into results/NAME (a failed run is recorded too:
        its table row says so)."""
        cmd = ["/usr/bin/time", "-f", fmt, "-o", str(self.R / name), *argv]
        if self.dry_run:
            self.run(cmd)
            return
        with open(log if log else os.devnull, "w") as fe:
            self.run(cmd, check=False, stdout=subprocess.DEVNULL, stderr=fe)

    def probe_to(self, name: str, *args) -> None:
        """One run of the C-ABI probe -> results/NAME."""
        self.run_to([self.probe, *args], self.R / name)

    def ensure_tool(self, tool: str) -> bool:
        """A Debian package's tool (valgrind), installed if missing; whether it is there."""
        if shutil.which(tool) or self.dry_run:
            return True
        quiet = dict(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if subprocess.run(["apt-get", "install", "-y", "-qq", tool], **quiet).returncode != 0:
            subprocess.run(["apt-get", "update", "-qq"], **quiet)
            subprocess.run(["apt-get", "install", "-y", "-qq", tool], **quiet)
        return shutil.which(tool) is not None
