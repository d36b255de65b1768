"""A batch spec: which drives to simulate and what to keep, read from TOML and validated once.

A spec file holds a grid of factors (every combination is one run), explicit runs, or
both, and the evaluation of each run::

    name = "mounts_vs_sensors"            # optional, for reports

    [grid]                                # the Cartesian product of these lists
    vehicle = ["hatchback", "my_car.toml"]          # presets or vehicle TOML files
    mount = ["dashboard", "console:0,10,0"]         # presets or POINT:ORIENTATION
    route = ["calibration_town",                    # shipped scenarios, or a SUMO net
             {name = "mine", net = "my.net.xml", routes = ["my.rou.xml"], ego = "ego",
              anchor = [11.57, 48.14]}]
    sensor = ["AK09916", "BMM150"]
    seed = {first = 1, count = 10}                  # or a list of integers
    duration_s = [600]
    rate_hz = [50]
    traffic = [true]                                # the neighbours' dipole fields

    [[runs]]                              # more runs, one factor value each (others: defaults)
    vehicle = "sedan"
    seed = 7

    [evaluation]
    methods = "all"                       # or a list: paper, ellipse, ellipsoid, magnitude, ...
    metrics = ["heading_rmse_deg", "heading_p95_deg"]
    train_fraction = 0.3

A factor left out takes the drive defaults (:mod:`vehiclemag.drive.defaults`; duration 600 s,
seed 1, traffic on). Relative file paths are relative to the spec file. Unknown keys,
unknown vehicles, mounts a vehicle lacks, missing files, negative durations and the like
are errors naming the spec entry (``grid.vehicle[1]``, ``runs[2].duration_s``), raised
before any run starts.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

from vehiclemag.drive import defaults
from vehiclemag import config_check as cc
from vehiclemag.errors import InputError

#: Factors of a run, in the order of the result columns.
FACTORS = ("vehicle", "mount", "route", "sensor", "seed", "duration_s", "rate_hz", "traffic")
#: What a factor left out of the spec is.
FACTOR_DEFAULTS = {
    "vehicle": defaults.DEFAULT_VEHICLE, "mount": defaults.DEFAULT_MOUNT, "route": defaults.DEFAULT_SCENARIO,
    "sensor": defaults.DEFAULT_SENSOR, "seed": 1, "duration_s": 600.0, "rate_hz": 50.0, "traffic": True,
}
_TOP_KEYS = {"name", "description", "grid", "runs", "evaluation"}
_EVAL_KEYS = {"methods", "metrics", "train_fraction"}
_ROUTE_KEYS = {"name", "net", "routes", "ego", "anchor", "anchor_alt_m"}
MAX_RATE_HZ = 1000.0
#: More runs than this in one spec is refused before any is built (a grid is a product: one
#: typo in a seed count can ask for 10^8 runs, gigabytes before the first one starts).
MAX_RUNS = 100_000


@dataclass(frozen=True)
class VehicleRef:
    """A vehicle preset or file, with the hash of its TOML and meshes (part of every run id)."""

    label: str          # as written in the spec (the result column)
    source: str         # preset name or absolute path to the TOML
    content_hash: str
    preset: bool = True

    def identity(self) -> dict:
        """What a run id knows of the vehicle: a preset by name, a file by its content only, so
        the same files in another folder (or on another machine) give the same ids."""
        return {"source": self.source if self.preset else "file", "content_hash": self.content_hash}


@dataclass(frozen=True)
class RouteRef:
    """A shipped scenario (``net`` None) or a user's SUMO network with route files."""

    label: str
    scenario: str | None = None
    net: str | None = None
    routes: tuple[str, ...] = ()
    ego: str | None = None
    anchor: tuple[float, float] | None = None
    anchor_alt_m: float = 0.0
    content_hash: str = ""

    def as_dict(self) -> dict:
        """What a run id knows of the route: files by name and content, not by where they are."""
        return {"label": self.label, "scenario": self.scenario,
                "net": None if self.net is None else Path(self.net).name,
                "routes": [Path(r).name for r in self.routes],
                "ego": self.ego, "anchor": None if self.anchor is None else list(self.anchor),
                "anchor_alt_m": self.anchor_alt_m, "content_hash": self.content_hash}


@dataclass(frozen=True)
class EvaluationSpec:
    """What to score per run: the calibrators, the metrics kept and the calibration share."""

    methods: tuple[str, ...]
    metrics: tuple[str, ...]
    train_fraction: float


@dataclass(frozen=True)
class RunSpec:
    """One drive: a value of every factor (already validated)."""

    vehicle: VehicleRef
    mount: str
    route: RouteRef
    sensor: str
    seed: int
    duration_s: float
    rate_hz: float
    traffic: bool


@dataclass(frozen=True)
class BatchSpec:
    name: str
    source: Path | None
    runs: tuple[RunSpec, ...]
    evaluation: EvaluationSpec
    text_hash: str = ""

    @property
    def vehicles(self) -> tuple[VehicleRef, ...]:
        return tuple(dict.fromkeys(r.vehicle for r in self.runs))


# ---------------------------------------------------------------------------- parsing


class _Where:
    """Names the spec entry at fault in every error."""

    def __init__(self, source):
        self.source = source

    def error(self, entry: str, message: str) -> InputError:
        return InputError(f"batch spec {self.source}: {entry}: {message}")

    def at(self, entry: str) -> str:
        """The prefix of a :mod:`vehiclemag.config_check` message about ``entry``."""
        return f"batch spec {self.source}: {entry}"


def _file_hash(paths) -> str:
    h = hashlib.sha256()
    for p in paths:
        h.update(Path(p).read_bytes())
    return h.hexdigest()


def _check_keys(table: dict, allowed: set, entry: str, w: _Where):
    unknown = sorted(set(table) - allowed)
    if unknown:
        raise w.error(entry, f"unknown key(s) {', '.join(map(repr, unknown))}; allowed: {', '.join(sorted(allowed))}")


class _Resolver:
    """Validates factor values once each (a vehicle is loaded once however many runs use it)."""

    def __init__(self, base: Path, w: _Where):
        self.base = base
        self.w = w
        self._vehicles: dict[str, tuple[VehicleRef, object]] = {}
        self._routes: dict[str, RouteRef] = {}
        self._mount_points: dict[str, str] = {}

    def _path(self, value: str) -> Path:
        p = Path(value).expanduser()
        return p if p.is_absolute() else (self.base / p)

    def vehicle(self, value, entry: str) -> VehicleRef:
        if not isinstance(value, str) or not value:
            raise self.w.error(entry, f"{value!r}: expected a vehicle preset name or a TOML file")
        if value in self._vehicles:
            return self._vehicles[value][0]
        from vehiclemag.vehicle.description import load_vehicle, meshes_dir, preset_names

        if value.endswith(".toml") or "/" in value:
            path = self._path(value)
        elif (meshes_dir() / f"{value}.toml").is_file():
            path = meshes_dir() / f"{value}.toml"
        else:
            raise self.w.error(entry, f"unknown vehicle {value!r}; presets: {', '.join(preset_names())} "
                                      "(or give a vehicle TOML file)")
        try:
            v = load_vehicle(path)
        except InputError as err:
            raise self.w.error(entry, str(err)) from None
        preset = path.parent == meshes_dir()
        ref = VehicleRef(value, value if preset else str(path.resolve()), v.content_hash, preset)
        self._vehicles[value] = (ref, v)
        return ref

    def mount(self, value, entry: str) -> str:
        if not isinstance(value, str) or not value:
            raise self.w.error(entry, f"{value!r}: expected a mount preset or POINT:ORIENTATION")
        from vehiclemag.vehicle.mount import resolve_mount

        try:
            m = resolve_mount(value)
        except InputError as err:
            raise self.w.error(entry, str(err)) from None
        self._mount_points[value] = m.point
        return value

    def check_mount_on(self, mount: str, vehicle: VehicleRef, entry: str):
        v = self._vehicles[vehicle.label][1]
        point = self._mount_points[mount]
        if point not in v.mounts:
            raise self.w.error(entry, f"mount {mount!r} needs the mount point {point!r}, which vehicle "
                                      f"{vehicle.label!r} lacks; its points: {', '.join(v.mounts)}")

    def route(self, value, entry: str) -> RouteRef:
        from vehiclemag.drive import scenarios

        if isinstance(value, str):
            if value in self._routes:
                return self._routes[value]
            try:
                sc = scenarios.get(value)
            except InputError as err:
                raise self.w.error(entry, str(err)) from None
            ref = RouteRef(value, scenario=value,
                           content_hash=_file_hash([sc.net_file, *sc.route_files]))
            self._routes[value] = ref
            return ref
        if not isinstance(value, dict):
            raise self.w.error(entry, f"{value!r}: expected a scenario name or a table {{net = ..., routes = [...]}}")
        _check_keys(value, _ROUTE_KEYS, entry, self.w)
        if "net" not in value or not isinstance(value["net"], str):
            raise self.w.error(entry, "a route table needs net = \"FILE.net.xml\"")
        net = self._path(value["net"])
        routes = value.get("routes", [])
        if isinstance(routes, str):
            routes = [routes]
        if not isinstance(routes, list) or not all(isinstance(r, str) for r in routes):
            raise self.w.error(entry + ".routes", f"{routes!r}: expected a list of route files")
        route_files = [self._path(r) for r in routes]
        for i, f in enumerate([net, *route_files]):
            if not f.is_file():
                key = "net" if i == 0 else f"routes[{i - 1}]"
                raise self.w.error(f"{entry}.{key}", f"file {f} not found")
        anchor = value.get("anchor")
        if anchor is not None:
            if not isinstance(anchor, list) or len(anchor) != 2:
                raise self.w.error(entry + ".anchor", f"{anchor!r}: expected [lon_deg, lat_deg]")
            anchor = tuple(cc.vector(anchor, 2, self.w.at(entry + ".anchor")))
        ego = value.get("ego")
        if ego is not None and not isinstance(ego, str):
            raise self.w.error(entry + ".ego", f"{ego!r}: expected a vehicle id")
        label = value.get("name", net.name.removesuffix(".net.xml"))
        if not isinstance(label, str) or not label:
            raise self.w.error(entry + ".name", f"{label!r}: expected a name")
        alt = cc.number(value.get("anchor_alt_m", 0.0), self.w.at(entry + ".anchor_alt_m"), unit="m")
        return RouteRef(label, net=str(net.resolve()), routes=tuple(str(r.resolve()) for r in route_files),
                        ego=ego, anchor=anchor, anchor_alt_m=float(alt),
                        content_hash=_file_hash([net, *route_files]))

    def sensor(self, value, entry: str) -> str:
        from vehiclemag.sensing.sensors import resolve_suite

        if not isinstance(value, str):
            raise self.w.error(entry, f"{value!r}: expected a sensor preset name")
        try:
            resolve_suite(value)
        except InputError as err:
            raise self.w.error(entry, str(err)) from None
        return value

    def seed(self, value, entry: str) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value < 2**31:
            raise self.w.error(entry, f"{value!r}: expected an integer seed in [0, 2^31)")
        return int(value)

    def duration_s(self, value, entry: str) -> float:
        if not cc.is_number(value) or not 0 < value < float("inf"):
            raise self.w.error(entry, f"{value!r}: expected a drive length > 0 [s], finite")
        return float(value)

    def rate_hz(self, value, entry: str) -> float:
        if not cc.is_number(value) or not 0 < value <= MAX_RATE_HZ:
            raise self.w.error(entry, f"{value!r}: expected a sample rate in (0, {MAX_RATE_HZ:g}] [Hz]")
        return float(value)

    def traffic(self, value, entry: str) -> bool:
        if not isinstance(value, bool):
            raise self.w.error(entry, f"{value!r}: expected true or false")
        return value

    def factor(self, name: str, value, entry: str):
        return getattr(self, name)(value, entry)


def _levels(grid: dict, name: str, w: _Where) -> list:
    """The list of values of one grid factor (``seed`` may be ``{first, count}``)."""
    value = grid[name]
    entry = f"grid.{name}"
    if name == "seed" and isinstance(value, dict):
        _check_keys(value, {"first", "count"}, entry, w)
        first, count = value.get("first", 1), value.get("count")
        if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= MAX_RUNS:
            raise w.error(entry + ".count", f"{count!r}: expected an integer in [1, {MAX_RUNS:,}] "
                                            "(the most runs one spec may hold)")
        if isinstance(first, bool) or not isinstance(first, int):
            raise w.error(entry + ".first", f"{first!r}: expected an integer")
        return range(first, first + count)  # checked one by one as a factor; never a list of 10^5 ints
    if not isinstance(value, list):
        value = [value]
    if not value:
        raise w.error(entry, "an empty list (a grid factor needs at least one value)")
    return value


def _check_run_count(grid: dict, n_explicit: int, w: _Where) -> None:
    """Refuse a spec of more than :data:`MAX_RUNS` runs from the level counts, before building any."""
    sizes = {n: len(_levels(grid, n, w)) for n in FACTORS if n in grid}
    total = n_explicit
    product = 1
    for n in sizes.values():
        product *= n
    total += product if grid else 0
    if total > MAX_RUNS:
        factors = " x ".join(f"{k} {v:,}" for k, v in sizes.items() if v > 1) or "1"
        raise w.error("the top level", f"{total:,} runs ({factors} in [grid]"
                                       + (f", plus {n_explicit:,} [[runs]]" if n_explicit else "")
                                       + f"); at most {MAX_RUNS:,} runs per spec: split it into several")


def _names(table, key, noun, known, *, default, all_names, w):
    """``[evaluation].<key>``: "all" (``all_names``), one name or a non-empty list of names,
    each in ``known``; an error names the key (and index) otherwise."""
    names = table.get(key, default)
    if names == "all":
        names = list(all_names)
    if isinstance(names, str):
        names = [names]
    if not isinstance(names, list) or not names:
        raise w.error(f"evaluation.{key}", f"{names!r}: expected \"all\" or a list of {noun} names")
    for i, m in enumerate(names):
        if m not in known:
            raise w.error(f"evaluation.{key}[{i}]", f"unknown {noun} {m!r}; {key}: {', '.join(known)}")
    return names


def _evaluation(table: dict, w: _Where) -> EvaluationSpec:
    from vehiclemag.apps.batch.scores import DEFAULT_METHODS, METHODS, METRICS

    _check_keys(table, _EVAL_KEYS, "[evaluation]", w)
    methods = _names(table, "methods", "method", METHODS, default="all", all_names=list(DEFAULT_METHODS), w=w)
    metrics = _names(table, "metrics", "metric", METRICS,
                     default=["heading_rmse_deg", "heading_p95_deg", "heading_max_deg"],
                     all_names=[m for m in METRICS if m != "reason"], w=w)
    tf = table.get("train_fraction", 0.3)
    if isinstance(tf, bool) or not isinstance(tf, (int, float)) or not 0 < tf < 1:
        raise w.error("evaluation.train_fraction", f"{tf!r}: expected a fraction in (0, 1)")
    return EvaluationSpec(tuple(dict.fromkeys(methods)), tuple(dict.fromkeys(metrics)), float(tf))


def parse(doc: dict, *, source=None, base: Path | None = None, text_hash: str = "") -> BatchSpec:
    """A :class:`BatchSpec` from a parsed TOML document (``base``: folder for relative paths)."""
    import itertools

    w = _Where(source if source is not None else "<dict>")
    _check_keys(doc, _TOP_KEYS, "the top level", w)
    res = _Resolver(Path(base) if base is not None else Path.cwd(), w)
    grid = doc.get("grid")
    explicit = cc.table_array(doc.get("runs", []), w.at("runs"), "runs")
    if grid is None and not explicit:
        raise w.error("the top level", "no runs: give a [grid] table, [[runs]] entries, or both")
    combos: list[tuple[dict, dict]] = []  # (values, entry name per factor)
    if grid is not None:
        if not isinstance(grid, dict):
            raise w.error("grid", "expected a table of factor lists")
        _check_keys(grid, set(FACTORS), "[grid]", w)
        _check_run_count(grid, len(explicit), w)
        levels = {}
        for name in FACTORS:
            if name in grid:
                vals = _levels(grid, name, w)
                entries = [f"grid.{name}[{i}]" for i in range(len(vals))]
                levels[name] = [(res.factor(name, v, e), e) for v, e in zip(vals, entries)]
            else:
                levels[name] = [(res.factor(name, FACTOR_DEFAULTS[name], f"default {name}"), f"default {name}")]
        for combo in itertools.product(*(levels[n] for n in FACTORS)):
            combos.append(({n: c[0] for n, c in zip(FACTORS, combo)}, {n: c[1] for n, c in zip(FACTORS, combo)}))
    if len(explicit) > MAX_RUNS:
        raise w.error("runs", f"{len(explicit):,} [[runs]]; at most {MAX_RUNS:,} runs per spec: split it")
    for i, table in enumerate(explicit):
        _check_keys(table, set(FACTORS), f"runs[{i}]", w)
        values, entries = {}, {}
        for name in FACTORS:
            entry = f"runs[{i}].{name}"
            values[name] = res.factor(name, table.get(name, FACTOR_DEFAULTS[name]), entry)
            entries[name] = entry if name in table else f"default {name}"
        combos.append((values, entries))
    runs = []
    for values, entries in combos:
        res.check_mount_on(values["mount"], values["vehicle"], entries["mount"])
        runs.append(RunSpec(**values))
    ev = _evaluation(doc.get("evaluation", {}), w)
    name = doc.get("name", Path(str(source)).stem if source is not None else "batch")
    if not isinstance(name, str):
        raise w.error("name", f"{name!r}: expected a string")
    return BatchSpec(name=name, source=Path(source) if source is not None else None,
                     runs=tuple(dict.fromkeys(runs)), evaluation=ev, text_hash=text_hash)


def load(path) -> BatchSpec:
    """Read and validate a batch spec TOML file."""
    path = Path(path)
    doc = cc.read_toml(path, f"batch spec {path}")
    return parse(doc, source=path, base=path.parent, text_hash=hashlib.sha256(path.read_bytes()).hexdigest())
