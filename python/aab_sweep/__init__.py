"""Parameter studies of the rotor drop, run on Dask: `python -m aab_sweep`.

A study file (TOML) names the system, fixed settings, the parameters (grids or seeded random
sampling) and the metrics. It expands to cases; each case is one `aab simulate` subprocess; each
finished case is kept as `cases/<case_id>.json` (written atomically), so an interrupted sweep
resumes where it stopped; the table (`results.csv`, `results.parquet`) has one row per case.
See docs/sweeps.md.
"""

from .study import Study, StudyError, load_study  # noqa: F401
from .runner import SweepInterrupted, SweepResult, run_sweep  # noqa: F401

__all__ = ["Study", "StudyError", "load_study", "run_sweep", "SweepResult", "SweepInterrupted"]
