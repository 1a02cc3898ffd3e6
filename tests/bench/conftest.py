"""Fixtures of the bench program's tests: the package on sys.path, a recorded run in miniature."""

import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import sample  # noqa: E402

RECORDED = Path(__file__).resolve().parent / "recorded"


@pytest.fixture
def run(tmp_path):
    """A sample run: (Results over it, its work dir)."""
    from aab_bench.results import Results
    work, crit = tmp_path / "work", tmp_path / "target" / "criterion"
    sample.make(work, crit)
    return Results(work, crit), work


@pytest.fixture
def page(run, tmp_path):
    """The page written from the sample run, and where."""
    from aab_bench.report import write
    res, _ = run
    out = tmp_path / "docs" / "benchmarks.md"
    out.parent.mkdir()
    return write(res, str(out), sample.MACHINE, quick=False), out


def copy_without(work: Path, *patterns: str) -> None:
    """Drop the results matching `patterns` (globs under the work dir) from a sample run."""
    for pat in patterns:
        for p in work.glob(pat):
            shutil.rmtree(p) if p.is_dir() else p.unlink()
