"""Study files: loading, validation against the FMUs' modelDescription, expansion to cases.

Everything that can be wrong with a study file is found here, before anything runs, and reported
all at once with the place in the file it concerns (`StudyError`).
"""

from __future__ import annotations

import difflib
import hashlib
import itertools
import json
import math
import os
import pkgutil
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from . import metrics as M
from .fmu import ModelDescription, read_model_description, repo_root, sha256_file

# The names the Rust side defines (the algorithms, the couplings, the bearing's step
# predictions), from the one file tests/sweep_names.rs keeps equal to the Rust lists.
# Read as package data, not as a path: a Dask worker imports the package from a zip archive.
_RUST_NAMES = json.loads(pkgutil.get_data(__package__, "rust_names.json").decode("utf-8"))
ALGORITHMS = tuple(_RUST_NAMES["algorithms"])
GRID_KINDS = ("grid", "linspace", "logspace")
RANDOM_KINDS = ("uniform", "loguniform", "choice", "integers")
SPEC_KEYS = set(GRID_KINDS) | set(RANDOM_KINDS) | {"targets"}
WIRINGS = ("rotor-drop", "rotor-only", "custom")
# How rotor-drop connects rotor and bearings; the first is the default (`aab demo --coupling`).
COUPLINGS = tuple(_RUST_NAMES["couplings"])
PREDICTIONS = tuple(_RUST_NAMES["step_predictions"])
DEFAULT_METRICS = ["peak_contact_force_N", "contact_time_fraction", "peak_bearing_displacement_m",
                   "sustained_rub", "backward_whirl"]
KEY_VERSION = 1


class StudyError(Exception):
    """A study file that cannot be run; the message names every problem found."""

    def __init__(self, path, problems: list[str]):
        self.path = str(path)
        self.problems = list(problems)
        if len(self.problems) == 1:
            msg = f"{self.path}: {self.problems[0]}"
        else:
            msg = f"{self.path}: {len(self.problems)} problems:\n" + "\n".join(f"  - {p}" for p in self.problems)
        super().__init__(msg)


@dataclass
class Parameter:
    name: str  # the table column
    targets: list[str]  # NAME.VAR set to the value
    kind: str  # one of GRID_KINDS or RANDOM_KINDS
    values: list | None = None  # the grid (grid kinds) or the choices (choice)
    low: float | None = None
    high: float | None = None
    value_kind: str = "float"  # float, int, bool, str

    @property
    def is_grid(self) -> bool:
        return self.kind in GRID_KINDS


@dataclass
class MapSpec:
    metric: str
    x: str
    y: str
    reduce: str = "max"
    file: str = ""


@dataclass
class Case:
    index: int
    sample: int | None
    params: dict  # column -> value
    sets: list  # [[NAME.VAR, "value"], ...], sorted
    key: dict  # everything that determines the result
    case_id: str

    def inputs(self) -> dict:
        """What the table's `inputs` column holds: the key plus where the files were."""
        return self.key


@dataclass
class Study:
    path: Path
    name: str
    description: str
    wiring: str
    components: dict  # name -> FMU path (str, absolute)
    fmu_sha256: dict  # name -> sha256
    models: dict  # name -> ModelDescription
    connections: list  # [(from, to)]
    start_time: float
    stop_time: float
    step: float
    algorithm: str
    tolerance: float | None
    output_interval: float | None
    timeout: float
    fixed: dict  # NAME.VAR -> value
    parameters: list[Parameter]
    seed: int | None
    samples: int
    metrics: list[str]
    record: list[str]
    maps: list[MapSpec] = field(default_factory=list)

    def cases(self) -> list[Case]:
        return expand(self)

    @property
    def n_cases(self) -> int:
        n = 1
        for p in self.parameters:
            if p.is_grid:
                n *= len(p.values)
        return n * self.samples


def rotor_drop_connections(bearings=("A", "B"), coupling="interface-jacobian") -> list[tuple[str, str]]:
    """RotorAMB `rotor` and ActiveAuxiliaryBearing `A`, `B` wired as `aab demo` wires them: the
    contract's connections, and for the interface-Jacobian coupling (docs/coupling.md) the
    bearings' step predictions into the rotor and the rotor's mean contact force over the step
    (instead of its end value) into the bearings."""
    ij = coupling == "interface-jacobian"
    c = []
    for b in bearings:
        if ij:
            c.append((f"{b}.stepPrediction.horizon", f"rotor.auxBearing{b}.stepPrediction.horizon"))
        for ax in ("x", "y"):
            force = "meanContactForce" if ij else "contactForce"
            c.append((f"rotor.auxBearing{b}.{force}.{ax}", f"{b}.contactForce.{ax}"))
            if ij:
                for q in PREDICTIONS:
                    c.append((f"{b}.stepPrediction.{q}.{ax}", f"rotor.auxBearing{b}.stepPrediction.{q}.{ax}"))
            c.append((f"{b}.displacement.{ax}", f"rotor.auxBearing{b}.displacement.{ax}"))
            c.append((f"{b}.velocity.{ax}", f"rotor.auxBearing{b}.velocity.{ax}"))
    return c


def fmt_value(v) -> str:
    """A value as `--set` wants it: floats in full precision (repr round-trips), booleans lower case."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def unit_draw(seed: int, sample: int, name: str) -> float:
    """A uniform number in [0, 1) from (seed, sample, parameter): SHA-256, no RNG state or library."""
    h = hashlib.sha256(f"aab-sweep/{seed}/{sample}/{name}".encode()).digest()
    return (int.from_bytes(h[:8], "big") >> 11) / float(1 << 53)


def draw(p: Parameter, seed: int, sample: int):
    u = unit_draw(seed, sample, p.name)
    if p.kind == "uniform":
        return p.low + u * (p.high - p.low)
    if p.kind == "loguniform":
        return math.exp(math.log(p.low) + u * (math.log(p.high) - math.log(p.low)))
    if p.kind == "integers":
        lo, hi = int(p.low), int(p.high)
        return lo + min(int(u * (hi - lo + 1)), hi - lo)
    if p.kind == "choice":
        return p.values[min(int(u * len(p.values)), len(p.values) - 1)]
    raise ValueError(p.kind)


def case_key(study: Study, sets: list) -> dict:
    key = {
        "version": KEY_VERSION,
        "fmus": {n: study.fmu_sha256[n] for n in sorted(study.components)},
        "connections": sorted([list(c) for c in study.connections]),
        "set": sets,
        "start_time": study.start_time,
        "stop_time": study.stop_time,
        "step": study.step,
        "algorithm": study.algorithm,
        "tolerance": study.tolerance,
        "output_interval": study.output_interval,
        "record": study.record,
        "metrics": study.metrics,
    }
    return key


def key_id(key: dict) -> str:
    return hashlib.sha256(json.dumps(key, sort_keys=True, separators=(",", ":")).encode()).hexdigest()[:16]


def expand(study: Study) -> list[Case]:
    """All cases: the Cartesian product of the grids (first parameter slowest), each with
    `samples` random draws of the random parameters (draw s is the same for every grid point:
    common random numbers)."""
    grid = [p for p in study.parameters if p.is_grid]
    rand = [p for p in study.parameters if not p.is_grid]
    cases = []
    index = 0
    for point in itertools.product(*[p.values for p in grid]):
        for s in range(study.samples):
            params = {}
            for p, v in zip(grid, point):
                params[p.name] = v
            for p in rand:
                params[p.name] = draw(p, study.seed, s)
            for p in study.parameters:  # declaration order for the columns
                params[p.name] = params.pop(p.name)
            values = dict(study.fixed)
            for p in study.parameters:
                for t in p.targets:
                    values[t] = params[p.name]
            sets = sorted([t, fmt_value(v)] for t, v in values.items())
            key = case_key(study, sets)
            cases.append(Case(index, s if rand else None, params, sets, key, key_id(key)))
            index += 1
    return cases


# ---------------------------------------------------------------------------------------------
# loading and validation


def _flatten(d: dict, prefix: str, leaf) -> list[tuple[str, object]]:
    """Nested TOML tables (`rotor.clearance = ...` unquoted) back to dotted names."""
    out = []
    for k, v in d.items():
        name = f"{prefix}.{k}" if prefix else k
        if isinstance(v, dict) and not leaf(v):
            out += _flatten(v, name, leaf)
        else:
            out.append((name, v))
    return out


def _typename(v) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string",
            list: "an array", dict: "a table"}.get(type(v), type(v).__name__)


class _Checker:
    def __init__(self, path):
        self.path = path
        self.problems: list[str] = []

    def err(self, msg: str):
        self.problems.append(msg)

    def unknown(self, section: str, k: str, expected: str):
        hint = ""
        if k in TOP_KEYS:
            hint = f"; a top-level `{k}` must come before the first [table] of the file"
        self.err(f"{section}: unknown key `{k}` (expected {expected}){hint}")

    def num(self, where, v, positive=False, allow_none=False):
        if v is None and allow_none:
            return None
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            self.err(f"{where}: expected a number, got {_typename(v)} {v!r}")
            return None
        v = float(v)
        if not math.isfinite(v) or (positive and v <= 0):
            self.err(f"{where}: expected a {'positive ' if positive else ''}finite number, got {v!r}")
            return None
        return v


def _resolve_target(ck: _Checker, where: str, target: str, models: dict) -> object:
    """The modelDescription variable of NAME.VAR, or None after recording a problem."""
    if not isinstance(target, str) or "." not in target:
        ck.err(f"{where}: `{target}` is not NAME.VAR (a component and one of its variables)")
        return None
    comp, var = target.split(".", 1)
    if comp not in models:
        ck.err(f"{where}: unknown component `{comp}` in `{target}` (the system has {', '.join(sorted(models)) or 'none'})")
        return None
    md: ModelDescription = models[comp]
    v = md.variables.get(var)
    if v is None:
        near = difflib.get_close_matches(var, [n for n, x in md.variables.items() if x.settable], n=1)
        hint = f"; did you mean `{comp}.{near[0]}`?" if near else ""
        ck.err(f"{where}: unknown parameter `{target}`: {md.model_name} (component `{comp}`) has no variable `{var}`{hint}")
        return None
    if not v.settable:
        ck.err(f"{where}: `{target}` is not a parameter of {md.model_name} (causality {v.causality}, variability {v.variability})")
        return None
    return v


def _check_value(ck: _Checker, where: str, target: str, var, value):
    """`value` converted to the variable's kind, or None after recording a problem."""
    kind = var.kind
    if kind == "float":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            ck.err(f"{where}: wrong type for `{target}` ({var.type}): expected a number, got {_typename(value)} {value!r}")
            return None
        value = float(value)
        if not math.isfinite(value):
            ck.err(f"{where}: `{target}` = {value!r} is not finite")
            return None
    elif kind == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            ck.err(f"{where}: wrong type for `{target}` ({var.type}): expected an integer, got {_typename(value)} {value!r}")
            return None
    elif kind == "bool":
        if not isinstance(value, bool):
            ck.err(f"{where}: wrong type for `{target}` (Boolean): expected true or false, got {_typename(value)} {value!r}")
            return None
    elif kind == "str":
        if not isinstance(value, str):
            ck.err(f"{where}: wrong type for `{target}` (String): expected a string, got {_typename(value)} {value!r}")
            return None
    else:
        ck.err(f"{where}: `{target}` has type {var.type}, which a study cannot set")
        return None
    if kind in ("float", "int"):
        unit = f" {var.unit}" if var.unit else ""
        if var.min is not None and value < var.min:
            ck.err(f"{where}: `{target}` = {value!r} is below its minimum {var.min!r}{unit}")
            return None
        if var.max is not None and value > var.max:
            ck.err(f"{where}: `{target}` = {value!r} is above its maximum {var.max!r}{unit}")
            return None
    return value


def _parse_parameter(ck: _Checker, name: str, spec, models: dict) -> Parameter | None:
    where = f"parameters.{name}"
    if isinstance(spec, list):
        spec = {"grid": spec}
    if not isinstance(spec, dict):
        ck.err(f"{where}: expected an array of values (a grid) or a table such as "
               f"{{ grid = [...] }} or {{ uniform = [low, high] }}, got {_typename(spec)} {spec!r}")
        return None
    unknown = set(spec) - SPEC_KEYS
    if unknown:
        ck.err(f"{where}: unknown key(s) {', '.join(sorted(unknown))} (expected one of {', '.join(GRID_KINDS + RANDOM_KINDS)}, and targets)")
        return None
    kinds = [k for k in spec if k in GRID_KINDS or k in RANDOM_KINDS]
    if len(kinds) != 1:
        ck.err(f"{where}: give exactly one of {', '.join(GRID_KINDS + RANDOM_KINDS)} (got {', '.join(kinds) or 'none'})")
        return None
    kind = kinds[0]
    targets = spec.get("targets", [name])
    if isinstance(targets, str):
        targets = [targets]
    if not isinstance(targets, list) or not targets:
        ck.err(f"{where}.targets: expected a non-empty array of NAME.VAR")
        return None
    vars_ = []
    for t in targets:
        v = _resolve_target(ck, where, t, models)
        if v is None:
            return None
        vars_.append((t, v))
    vkinds = {v.kind for _, v in vars_}
    if len(vkinds) != 1:
        ck.err(f"{where}: targets of different types ({', '.join(f'{t}: {v.type}' for t, v in vars_)})")
        return None
    vkind = vkinds.pop()
    arg = spec[kind]
    p = Parameter(name=name, targets=list(targets), kind=kind, value_kind=vkind)

    def check_all(values, label):
        out = []
        for i, x in enumerate(values):
            ok = True
            for t, v in vars_:
                c = _check_value(ck, f"{where}.{label}[{i}]", t, v, x)
                if c is None:
                    ok = False
                    break
                x2 = c
            if not ok:
                return None
            out.append(x2)
        return out

    if kind in ("grid", "choice"):
        if not isinstance(arg, list):
            ck.err(f"{where}.{kind}: expected an array of values, got {_typename(arg)} {arg!r}")
            return None
        if not arg:
            ck.err(f"{where}.{kind}: empty {'grid' if kind == 'grid' else 'choice'} (give at least one value)")
            return None
        vals = check_all(arg, kind)
        if vals is None:
            return None
        if len(set(map(repr, vals))) != len(vals):
            ck.err(f"{where}.{kind}: repeated value(s) in {arg!r}")
            return None
        p.values = vals
        return p
    if kind in ("linspace", "logspace"):
        if vkind != "float":
            ck.err(f"{where}.{kind}: `{targets[0]}` is not a real-valued parameter; use grid = [...]")
            return None
        if (not isinstance(arg, list) or len(arg) != 3 or isinstance(arg[2], bool) or not isinstance(arg[2], int)):
            ck.err(f"{where}.{kind}: expected [start, stop, count] with an integer count, got {arg!r}")
            return None
        lo = ck.num(f"{where}.{kind}[0]", arg[0])
        hi = ck.num(f"{where}.{kind}[1]", arg[1])
        n = arg[2]
        if lo is None or hi is None:
            return None
        if n < 1:
            ck.err(f"{where}.{kind}: empty grid (count {n}; give at least 1)")
            return None
        if kind == "logspace" and (lo <= 0 or hi <= 0):
            ck.err(f"{where}.logspace: start and stop must be positive")
            return None
        if n == 1:
            raw = [lo]
        elif kind == "linspace":
            raw = [lo + (hi - lo) * i / (n - 1) for i in range(n)]
            raw[-1] = hi
        else:
            a, b = math.log(lo), math.log(hi)
            raw = [math.exp(a + (b - a) * i / (n - 1)) for i in range(n)]
            raw[0], raw[-1] = lo, hi
        vals = check_all(raw, kind)
        if vals is None:
            return None
        if len(set(vals)) != len(vals):
            ck.err(f"{where}.{kind}: repeated values (start equals stop)")
            return None
        p.values = vals
        return p
    # uniform, loguniform, integers: [low, high]
    if not isinstance(arg, list) or len(arg) != 2:
        ck.err(f"{where}.{kind}: expected [low, high], got {arg!r}")
        return None
    if kind == "integers":
        if vkind != "int" or any(isinstance(a, bool) or not isinstance(a, int) for a in arg):
            ck.err(f"{where}.integers: needs an integer parameter and integer bounds, got {arg!r} for {targets[0]} ({vars_[0][1].type})")
            return None
    elif vkind != "float":
        ck.err(f"{where}.{kind}: `{targets[0]}` ({vars_[0][1].type}) is not real-valued; use choice = [...]")
        return None
    b = check_all(arg, kind)
    if b is None:
        return None
    if not b[0] < b[1]:
        ck.err(f"{where}.{kind}: empty range: low {b[0]!r} must be below high {b[1]!r}")
        return None
    if kind == "loguniform" and b[0] <= 0:
        ck.err(f"{where}.loguniform: low must be positive")
        return None
    p.low, p.high = b
    return p


TOP_KEYS = {"name", "description", "system", "simulation", "fixed", "parameters", "sampling", "metrics", "maps"}


def load_study(path, fmu_dir=None) -> Study:
    """Read and check a study file. `fmu_dir` (or $AAB_FMU_DIR) replaces `system.fmu_dir`."""
    path = Path(path)
    ck = _Checker(path)
    try:
        with open(path, "rb") as f:
            doc = tomllib.load(f)
    except FileNotFoundError:
        raise StudyError(path, ["no such file"]) from None
    except tomllib.TOMLDecodeError as e:
        raise StudyError(path, [f"not valid TOML: {e}"]) from None
    base = path.resolve().parent
    for k in doc:
        if k not in TOP_KEYS:
            ck.err(f"unknown key `{k}` (expected {', '.join(sorted(TOP_KEYS))})")
    name = doc.get("name", path.stem)
    if not isinstance(name, str) or not name:
        ck.err("name: expected a non-empty string")
        name = path.stem

    # ---- system
    sysd = doc.get("system", {})
    if not isinstance(sysd, dict):
        ck.err("system: expected a table")
        sysd = {}
    for k in sysd:
        if k not in ("wiring", "coupling", "fmu_dir", "fmus", "connections"):
            ck.unknown("system", k, "wiring, coupling, fmu_dir, fmus, connections")
    wiring = sysd.get("wiring", "custom" if "connections" in sysd else "rotor-drop")
    if wiring not in WIRINGS:
        ck.err(f"system.wiring: `{wiring}` is not one of {', '.join(WIRINGS)}")
        wiring = "custom"
    coupling = sysd.get("coupling", COUPLINGS[0])
    if coupling not in COUPLINGS:
        ck.err(f"system.coupling: `{coupling}` is not one of {', '.join(COUPLINGS)}")
        coupling = COUPLINGS[0]
    elif "coupling" in sysd and wiring != "rotor-drop":
        ck.err("system.coupling: only the rotor-drop wiring has a coupling to choose")
    # Where the FMUs of the wiring are: --fmu-dir or $AAB_FMU_DIR (relative to the working
    # directory), else system.fmu_dir (relative to the study file), else target/fmu of this checkout.
    override = fmu_dir or os.environ.get("AAB_FMU_DIR")
    if override:
        fdir = Path(override).resolve()
    elif isinstance(sysd.get("fmu_dir"), str):
        fdir = base / sysd["fmu_dir"]
    else:
        fdir = repo_root() / "target" / "fmu"
    comps: dict[str, str] = {}
    if wiring == "rotor-drop":
        comps = {"rotor": "RotorAMB.fmu", "A": "ActiveAuxiliaryBearing.fmu", "B": "ActiveAuxiliaryBearing.fmu"}
    elif wiring == "rotor-only":
        comps = {"rotor": "RotorAMB.fmu"}
    fm = sysd.get("fmus", {})
    if not isinstance(fm, dict) or any(not isinstance(v, str) for v in fm.values()):
        ck.err("system.fmus: expected a table NAME = \"PATH.fmu\"")
        fm = {}
    comps.update(fm)
    if not comps:
        ck.err("system: no components (give wiring = \"rotor-drop\" or system.fmus)")
    components, shas, models = {}, {}, {}
    for cname, p in comps.items():
        if not cname.replace("_", "").isalnum():
            ck.err(f"system.fmus: component name `{cname}` must be letters, digits and _")
            continue
        q = Path(p)
        if not q.is_absolute():
            q = (base / q) if cname in fm else (fdir / q)
        q = q.resolve()
        if not q.is_file():
            ck.err(f"system: FMU of component `{cname}` not found: {q} (run scripts/build-fmus.sh, or give --fmu-dir)")
            continue
        try:
            models[cname] = read_model_description(q)
        except Exception as e:  # noqa: BLE001 - any unreadable archive
            ck.err(f"system: {q} is not an FMU: {e}")
            continue
        components[cname] = str(q)
        shas[cname] = sha256_file(q)
    connections: list[tuple[str, str]] = []
    if wiring == "rotor-drop":
        connections = rotor_drop_connections(coupling=coupling)
    extra = sysd.get("connections", [])
    if not isinstance(extra, list):
        ck.err("system.connections: expected an array of \"FROM=TO\"")
        extra = []
    for i, c in enumerate(extra):
        if not isinstance(c, str) or c.count("=") != 1:
            ck.err(f"system.connections[{i}]: expected \"NAME.VAR=NAME.VAR\", got {c!r}")
            continue
        a, b = c.split("=")
        connections.append((a.strip(), b.strip()))
    if len(models) == len(comps):
        for a, b in connections:
            for end, want in ((a, "output"), (b, "input")):
                comp, _, var = end.partition(".")
                md = models.get(comp)
                if md is None:
                    ck.err(f"system.connections: unknown component `{comp}` in `{end}`")
                elif var not in md.variables or md.variables[var].causality != want:
                    ck.err(f"system.connections: `{end}` is not an {want} of {md.model_name}")

    # ---- simulation
    sim = doc.get("simulation", {})
    if not isinstance(sim, dict):
        ck.err("simulation: expected a table")
        sim = {}
    for k in sim:
        if k not in ("start_time", "stop_time", "step", "algorithm", "tolerance", "output_interval", "timeout"):
            ck.unknown("simulation", k, "start_time, stop_time, step, algorithm, tolerance, output_interval, timeout")
    if "stop_time" not in sim:
        ck.err("simulation.stop_time: missing")
    if "step" not in sim:
        ck.err("simulation.step: missing")
    start_time = ck.num("simulation.start_time", sim.get("start_time", 0.0))
    stop_time = ck.num("simulation.stop_time", sim.get("stop_time", 1.0), positive=True)
    step = ck.num("simulation.step", sim.get("step", 1.0), positive=True)
    algorithm = sim.get("algorithm", "gauss-seidel")
    if algorithm not in ALGORITHMS:
        ck.err(f"simulation.algorithm: `{algorithm}` is not one of {', '.join(ALGORITHMS)}")
    tolerance = ck.num("simulation.tolerance", sim.get("tolerance"), positive=True, allow_none=True)
    if wiring == "rotor-drop" and coupling == "interface-jacobian" and algorithm != "gauss-seidel":
        # The bearing predicts for the last step when it repeated, and the rotor must step
        # before the bearings within a step (docs/coupling.md).
        ck.err(f"simulation.algorithm: `{algorithm}` with the rotor-drop wiring needs "
               "system.coupling = \"contract\" (the interface-Jacobian coupling, the default, "
               "runs Gauss-Seidel at a fixed step)")
    output_interval = ck.num("simulation.output_interval", sim.get("output_interval"), positive=True, allow_none=True)
    timeout = ck.num("simulation.timeout", sim.get("timeout", 3600.0), positive=True)
    if start_time is not None and stop_time is not None and stop_time <= start_time:
        ck.err("simulation.stop_time: must be after start_time")
    if step is not None and output_interval is not None:
        r = output_interval / step
        if abs(r - round(r)) > 1e-9 * max(1.0, r) or round(r) < 1:
            ck.err(f"simulation.output_interval: {output_interval!r} is not a multiple of the step {step!r}")

    # ---- fixed settings
    fixed: dict = {}
    fx = doc.get("fixed", {})
    if not isinstance(fx, dict):
        ck.err("fixed: expected a table NAME.VAR = value")
        fx = {}
    for t, v in _flatten(fx, "", lambda d: False):
        var = _resolve_target(ck, "fixed", t, models) if models else None
        if var is not None:
            c = _check_value(ck, f"fixed.{t}", t, var, v)
            if c is not None:
                fixed[t] = c

    # ---- parameters
    params: list[Parameter] = []
    pd = doc.get("parameters", {})
    if not isinstance(pd, dict):
        ck.err("parameters: expected a table")
        pd = {}
    flat = _flatten(pd, "", lambda d: bool(set(d) & SPEC_KEYS))
    if not flat:
        ck.err("parameters: none given (a study varies at least one parameter)")
    seen_targets: dict[str, str] = {}
    for pname, spec in flat:
        if not models:
            break
        p = _parse_parameter(ck, pname, spec, models)
        if p is None:
            continue
        for t in p.targets:
            if t in fixed:
                ck.err(f"parameters.{pname}: `{t}` is also in [fixed]")
            if t in seen_targets:
                ck.err(f"parameters.{pname}: `{t}` is already set by parameters.{seen_targets[t]}")
            seen_targets[t] = pname
        params.append(p)

    # ---- sampling
    sd = doc.get("sampling", {})
    if not isinstance(sd, dict):
        ck.err("sampling: expected a table { seed = N, samples = N }")
        sd = {}
    for k in sd:
        if k not in ("seed", "samples"):
            ck.unknown("sampling", k, "seed, samples")
    random_params = [p for p in params if not p.is_grid]
    seed = sd.get("seed")
    samples = sd.get("samples", 1)
    if random_params:
        if seed is None:
            ck.err(f"sampling.seed: missing (parameters.{random_params[0].name} is random; a seed makes the study reproducible)")
        elif isinstance(seed, bool) or not isinstance(seed, int):
            ck.err(f"sampling.seed: expected an integer, got {_typename(seed)} {seed!r}")
        if "samples" not in sd:
            ck.err("sampling.samples: missing (how many random draws)")
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 1:
        ck.err(f"sampling.samples: expected a positive integer, got {samples!r}")
        samples = 1
    if not random_params:
        if sd:
            ck.err("sampling: given, but no parameter is random (uniform, loguniform, choice, integers)")
        samples, seed = 1, None

    # ---- metrics
    mets = doc.get("metrics", DEFAULT_METRICS)
    if not isinstance(mets, list) or any(not isinstance(m, str) for m in mets) or not mets:
        ck.err("metrics: expected a non-empty array of metric names")
        mets = []
    record: list[str] = []
    for m in mets:
        pm = M.parse_metric(m)
        if pm is None:
            ck.err(f"metrics: unknown metric `{m}` (built-in: {', '.join(M.BUILTIN)}; or max(S), min(S), "
                   f"max_abs(S), mean(S), rms(S), final(S), max_hypot(SX,SY) of an output S = NAME.VAR)")
            continue
        kind, sigs = pm
        if kind in M.DROP:
            if "rotor" not in models or "auxBearingA.contactForce.x" not in models["rotor"].variables:
                ck.err(f"metrics: `{m}` needs a RotorAMB component named `rotor`")
                continue
        for s in sigs:
            comp, _, var = s.partition(".")
            md = models.get(comp)
            if md is None:
                ck.err(f"metrics: `{m}`: unknown component `{comp}`")
            elif var not in md.variables:
                ck.err(f"metrics: `{m}`: {md.model_name} (component `{comp}`) has no variable `{var}`")
            elif s not in record:
                record.append(s)
    if len(set(mets)) != len(mets):
        ck.err("metrics: repeated metric")

    # ---- maps
    maps: list[MapSpec] = []
    md_ = doc.get("maps", [])
    if not isinstance(md_, list):
        ck.err("maps: expected an array of tables [[maps]]")
        md_ = []
    pnames = [n for n, _ in flat]
    for i, mp in enumerate(md_):
        if not isinstance(mp, dict):
            ck.err(f"maps[{i}]: expected a table")
            continue
        for k in mp:
            if k not in ("metric", "x", "y", "reduce", "file"):
                ck.unknown(f"maps[{i}]", k, "metric, x, y, reduce, file")
        ms = MapSpec(metric=mp.get("metric", ""), x=mp.get("x", ""), y=mp.get("y", ""),
                     reduce=mp.get("reduce", "max"), file=mp.get("file", ""))
        if ms.metric not in mets:
            ck.err(f"maps[{i}].metric: `{ms.metric}` is not one of the study's metrics")
        for ax in ("x", "y"):
            v = getattr(ms, ax)
            if v not in pnames:
                ck.err(f"maps[{i}].{ax}: `{v}` is not one of the study's parameters ({', '.join(pnames)})")
        if ms.x == ms.y and ms.x:
            ck.err(f"maps[{i}]: x and y are the same parameter")
        if ms.reduce not in ("max", "min", "mean"):
            ck.err(f"maps[{i}].reduce: `{ms.reduce}` is not max, min or mean")
        maps.append(ms)

    if ck.problems:
        raise StudyError(path, ck.problems)
    return Study(path=path, name=name, description=doc.get("description", ""), wiring=wiring,
                 components=components, fmu_sha256=shas, models=models, connections=connections,
                 start_time=start_time, stop_time=stop_time, step=step, algorithm=algorithm,
                 tolerance=tolerance, output_interval=output_interval, timeout=timeout, fixed=fixed,
                 parameters=params, seed=seed, samples=samples, metrics=list(mets), record=record, maps=maps)
