"""Reading a run's recorded results: the hyperfine JSONs, `key value` files of the probe and of
the limits bench, criterion's samples, the timed runs. A run keeps its raw results in
`WORK/results` (R) and its CSVs in `WORK` (W); the report is computed from these alone, so that
`python -m aab_bench report WORK` rewrites it from an earlier run."""

from __future__ import annotations

import glob
import json
import os
import statistics


class Results:
    """The recorded results of one run: `R` the results dir, `W` the work dir (the CSVs), `crit`
    criterion's output dir (`target/criterion`)."""

    def __init__(self, work: str, crit: str, results: str | None = None):
        self.W = str(work)
        self.R = str(results or os.path.join(self.W, "results"))
        self.crit_dir = str(crit)

    def has(self, name: str) -> bool:
        """Whether the results dir holds `name` (a path relative to it)."""
        return os.path.exists(os.path.join(self.R, name))

    def read(self, name: str) -> str:
        with open(os.path.join(self.R, name)) as fh:
            return fh.read()

    def hf(self, name: str) -> tuple[float, float, float]:
        """(median, min, max) whole-process wall time [s] of a hyperfine run `name`."""
        with open(f"{self.R}/{name}.json") as fh:
            r = json.load(fh)["results"][0]
        t = r["times"]
        return statistics.median(t), min(t), max(t)

    def probe(self, prefix: str) -> tuple[float, float, float]:
        """(median, min, max) of `fmu_us_per_step` over the probe's repetitions `prefix_*.txt`."""
        v = [float(kv(p)["fmu_us_per_step"]) for p in sorted(glob.glob(f"{self.R}/{prefix}_*.txt"))]
        return statistics.median(v), min(v), max(v)

    def crit(self, group: str, name: str) -> tuple[float, float, float]:
        """(estimate, min, max) per iteration [ns] of one criterion bench: the median of sample
        time / iterations, or for `coupled_step` the slope of time against iterations (set-up
        drops out) with the range of pairwise slopes."""
        with open(os.path.join(self.crit_dir, group, name, "new", "sample.json")) as fh:
            s = json.load(fh)
        per = [t / i for t, i in zip(s["times"], s["iters"])]
        if group == "coupled_step":
            xs, ys = s["iters"], s["times"]
            n = len(xs)
            mx = sum(xs) / n
            my = sum(ys) / n
            slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
            pairs = [(ys[j] - ys[i]) / (xs[j] - xs[i]) for i in range(n) for j in range(i + 1, n) if xs[j] != xs[i]]
            return slope, min(pairs), max(pairs)
        return statistics.median(per), min(per), max(per)

    def wall(self, name: str) -> float:
        """Elapsed seconds of a run timed by `/usr/bin/time -f "%e %M"` into `name`."""
        return float(self.read(name).split()[0])


def kv(path: str) -> dict[str, str]:
    """The `key value` lines of a file."""
    d = {}
    with open(path) as fh:
        for line in fh:
            p = line.split(None, 1)
            if len(p) == 2:
                d[p[0]] = p[1].strip()
    return d
