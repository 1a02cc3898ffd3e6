"""What a study needs to know about an FMU: its variables (from modelDescription.xml) and its hash."""

from __future__ import annotations

import hashlib
import os
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

FLOAT_TYPES = {"Float32", "Float64"}
INT_TYPES = {"Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64", "Enumeration"}


@dataclass(frozen=True)
class Variable:
    name: str
    type: str  # the FMI 3.0 element name: Float64, Int32, Boolean, String, ...
    causality: str
    variability: str
    start: str | None = None
    min: float | None = None
    max: float | None = None
    unit: str | None = None

    @property
    def kind(self) -> str:
        """The Python kind a value must have: float, int, bool, str (or the FMI type name)."""
        if self.type in FLOAT_TYPES:
            return "float"
        if self.type in INT_TYPES:
            return "int"
        if self.type == "Boolean":
            return "bool"
        if self.type == "String":
            return "str"
        return self.type

    @property
    def settable(self) -> bool:
        return self.causality in ("parameter", "structuralParameter") and self.variability != "constant"


@dataclass(frozen=True)
class ModelDescription:
    path: str
    model_name: str
    model_identifier: str
    variables: dict[str, Variable] = field(default_factory=dict)

    def outputs(self) -> list[str]:
        return [v.name for v in self.variables.values() if v.causality == "output"]


def _num(s: str | None) -> float | None:
    if s is None:
        return None
    try:
        return float(s)
    except ValueError:
        return None


def parse_model_description(xml: bytes, path: str = "") -> ModelDescription:
    root = ET.fromstring(xml)
    ident = ""
    for tag in ("CoSimulation", "ModelExchange", "ScheduledExecution"):
        el = root.find(tag)
        if el is not None:
            ident = el.get("modelIdentifier", "")
            break
    variables: dict[str, Variable] = {}
    mv = root.find("ModelVariables")
    for el in list(mv) if mv is not None else []:
        name = el.get("name")
        if not name:
            continue
        variables[name] = Variable(
            name=name,
            type=el.tag,
            causality=el.get("causality", "local"),
            variability=el.get("variability", "continuous" if el.tag in FLOAT_TYPES else "discrete"),
            start=el.get("start"),
            min=_num(el.get("min")),
            max=_num(el.get("max")),
            unit=el.get("unit"),
        )
    return ModelDescription(path, root.get("modelName", ident), ident, variables)


@lru_cache(maxsize=64)
def _read_md(path: str, mtime_ns: int, size: int) -> ModelDescription:
    with zipfile.ZipFile(path) as z:
        return parse_model_description(z.read("modelDescription.xml"), path)


def read_model_description(path: str | os.PathLike) -> ModelDescription:
    """The modelDescription.xml of the FMU archive at `path` (cached while the file is unchanged)."""
    p = os.fspath(path)
    st = os.stat(p)
    return _read_md(p, st.st_mtime_ns, st.st_size)


@lru_cache(maxsize=64)
def _sha256(path: str, mtime_ns: int, size: int) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def sha256_file(path: str | os.PathLike) -> str:
    p = os.fspath(path)
    st = os.stat(p)
    return _sha256(p, st.st_mtime_ns, st.st_size)


def repo_root() -> Path:
    """The checkout this package lives in (python/aab_sweep/ -> ../..)."""
    return Path(__file__).resolve().parents[2]


def default_aab() -> Path:
    """The master: $AAB_BIN, else target/release/aab of this checkout."""
    env = os.environ.get("AAB_BIN")
    if env:
        return Path(env)
    return repo_root() / "target" / "release" / "aab"
