"""PNG maps of a metric over two parameters (matplotlib, headless)."""

from __future__ import annotations

import io
import math
import re
from pathlib import Path

from .files import write_atomic


def _num(v):
    if v is None:
        return math.nan
    if isinstance(v, bool):
        return 1.0 if v else 0.0
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def _slug(s: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "_", s).strip("_")


def map_file(ms) -> str:
    return ms.file or f"map-{_slug(ms.metric)}-{_slug(ms.x)}-{_slug(ms.y)}.png"


def _fmt(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def _cellfmt(v: float) -> str:
    return f"{v:.0f}" if 100 <= abs(v) < 1e6 else f"{v:.3g}"


def plot_map(study, ms, rows: list[dict]) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    px = next(p for p in study.parameters if p.name == ms.x)
    py = next(p for p in study.parameters if p.name == ms.y)
    is_bool = all(isinstance(r.get(ms.metric), bool) or r.get(ms.metric) is None for r in rows)
    red = {"max": np.nanmax, "min": np.nanmin, "mean": np.nanmean}[ms.reduce]
    others = [p.name for p in study.parameters if p.name not in (ms.x, ms.y)]
    fig, ax = plt.subplots(figsize=(7.2, 5.6), dpi=110)
    cmap = plt.get_cmap("RdYlGn_r" if is_bool else "viridis").with_extremes(bad="#bbbbbb")
    title = f"{ms.metric}"
    if px.is_grid and py.is_grid:
        if others:
            title += f"\n({ms.reduce} over {', '.join(others)})"
        xs, ys = px.values, py.values
        grid = np.full((len(ys), len(xs)), np.nan)
        for j, yv in enumerate(ys):
            for i, xv in enumerate(xs):
                vals = [_num(r[ms.metric]) for r in rows
                        if r[ms.x] == xv and r[ms.y] == yv and r["status"] == "ok"]
                vals = [v for v in vals if not math.isnan(v)]
                if vals:
                    grid[j, i] = red(np.array(vals))
        m = ax.pcolormesh(np.arange(len(xs) + 1) - 0.5, np.arange(len(ys) + 1) - 0.5,
                          np.ma.masked_invalid(grid), cmap=cmap, shading="flat",
                          vmin=0 if is_bool else None, vmax=1 if is_bool else None)
        ax.set_xticks(range(len(xs)), [_fmt(v) for v in xs], rotation=30 if len(xs) > 6 else 0)
        ax.set_yticks(range(len(ys)), [_fmt(v) for v in ys])
        if len(xs) * len(ys) <= 150:
            finite = grid[np.isfinite(grid)]
            mid = (finite.min() + finite.max()) / 2 if finite.size else 0
            for j in range(len(ys)):
                for i in range(len(xs)):
                    v = grid[j, i]
                    txt = "n/a" if math.isnan(v) else (("yes" if v >= 0.5 else "no") if is_bool and not others else _cellfmt(v))
                    ax.text(i, j, txt, ha="center", va="center", fontsize=8,
                            color="black" if (math.isnan(v) or is_bool or v > mid) else "white")
    else:
        if others:
            title += f"\n(one point per case; also varied: {', '.join(others)})"
        xs = np.array([_num(r[ms.x]) for r in rows])
        ys = np.array([_num(r[ms.y]) for r in rows])
        zs = np.array([_num(r[ms.metric]) if r["status"] == "ok" else math.nan for r in rows])
        ok = np.isfinite(zs)
        m = ax.scatter(xs[ok], ys[ok], c=zs[ok], cmap=cmap, s=40, edgecolors="k", linewidths=0.3,
                       vmin=0 if is_bool else None, vmax=1 if is_bool else None)
        if (~ok).any():
            ax.scatter(xs[~ok], ys[~ok], marker="x", c="#d62728", s=40, label="failed / timed out")
            ax.legend(loc="best", fontsize=8)
        for p, setter in ((px, ax.set_xscale), (py, ax.set_yscale)):
            if p.kind == "loguniform" or p.kind == "logspace":
                setter("log")
    cb = fig.colorbar(m, ax=ax)
    cb.set_label(ms.metric + (" (1 = yes)" if is_bool else ""))
    ax.set_xlabel(ms.x)
    ax.set_ylabel(ms.y)
    n_bad = sum(1 for r in rows if r["status"] != "ok")
    ax.set_title(f"{study.name}: {title}" + (f"\n{n_bad} case(s) not ok (grey)" if n_bad else ""), fontsize=10)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return buf.getvalue()


def plot_maps(study, rows: list[dict], out_dir) -> list[Path]:
    paths = []
    for ms in study.maps:
        p = Path(out_dir) / map_file(ms)
        write_atomic(p, plot_map(study, ms, rows))
        paths.append(p)
    return paths
