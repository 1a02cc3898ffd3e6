"""Section 4: sizes and memory: each .fmu's size, its serialized FMU state and the memory of an
extra instance (the C-ABI probe), and the peak RSS per extra instance of `aab simulate` (from
the scaling section)."""

from __future__ import annotations

import os

from .doc import Doc
from .results import Results, kv


def measure(b) -> None:
    for f in (b.bearing, b.rotor):
        name = os.path.basename(f)[:-len(".fmu")]
        if not b.dry_run:
            (b.R / f"size_{name}.txt").write_text(f"{os.path.getsize(f)}\n")
        b.probe_to(f"snapshot_{name}.txt", "snapshot", f)
        b.probe_to(f"memory_{name}.txt", "memory", f, "20")


def report(res: Results, d: Doc) -> None:
    P, R = d.P, res.R
    rss = d.facts["rss"]
    P("## Sizes and memory")
    P("")
    P("| FMU | .fmu size | serialized FMU state | memory per extra instance (in-process RSS) |")
    P("| --- | ---: | ---: | ---: |")
    sizes_ok = True; mem_ok = True; per_inst = []
    for name in ["ActiveAuxiliaryBearing", "RotorAMB"]:
        size = int(open(f"{R}/size_{name}.txt").read())
        snap = kv(f"{R}/snapshot_{name}.txt")["snapshot_bytes"]
        m = float(kv(f"{R}/memory_{name}.txt")["kib_per_instance"])
        sizes_ok &= size < 2 * 1024 * 1024; mem_ok &= m < 1024
        per_inst.append(f"{name} {m:.0f} KiB")
        P(f"| {name} | {size/1024:.0f} KiB | {snap} B | {m:.0f} KiB |")
    P("")
    P(f"Peak RSS of `aab simulate` with 8 bearing instances against 1: {(rss[8]-rss[1])/7:.0f} KiB per extra instance.")
    P("")
    d.targets.append(("each .fmu under 2 MB", sizes_ok, ""))
    d.targets.append(("an extra instance under 1 MB of memory", mem_ok, ", ".join(per_inst)))
