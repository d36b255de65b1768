"""Experiment configuration files: read a TOML file and validate it once, naming the key.

Layout of a configuration (``experiments/NAME.toml``)::

    [experiment]
    name = "seed_monte_carlo"       # which experiment (vehiclemag.apps.experiments.EXPERIMENTS)
    description = "..."             # optional, copied into summary.md
    seed = 2020                     # optional, default 0

    [parameters]                    # the experiment's own keys (its PARAMETERS schema)
    ...

Every experiment module declares ``PARAMETERS``: a tuple of :class:`Param` (name,
type, default, check, help). :func:`load_config` rejects unknown keys, wrong types
and values out of range with ``InputError("FILE: [parameters].KEY: why")``, fills the
defaults and resolves paths relative to the configuration file.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from vehiclemag import config_check as cc
from vehiclemag.errors import InputError

_MISSING = object()


@dataclass(frozen=True)
class Param:
    """One configuration key: ``kind`` is one of ``int``, ``float``, ``str``, ``bool``, ``path``,
    ``list[float]``, ``list[int]``, ``list[str]``, ``table``; ``check(value)`` returns an error
    message or None; no default means required."""

    name: str
    kind: str
    default: Any = _MISSING
    help: str = ""
    check: Callable[[Any], str | None] | None = None


def positive(v):
    vals = v if isinstance(v, list) else [v]
    return None if all(x > 0 for x in vals) else "must be > 0"


def non_negative(v):
    vals = v if isinstance(v, list) else [v]
    return None if all(x >= 0 for x in vals) else "must be >= 0"


def fraction(v):
    vals = v if isinstance(v, list) else [v]
    return None if all(0 < x <= 1 for x in vals) else "must be in (0, 1]"


def non_empty(v):
    return None if len(v) else "must not be empty"


def one_of(*choices):
    def check(v):
        vals = v if isinstance(v, list) else [v]
        bad = [x for x in vals if x not in choices]
        return None if not bad else f"{bad[0]!r} is not one of {', '.join(map(str, choices))}"
    return check


def all_of(*checks):
    def check(v):
        for c in checks:
            msg = c(v)
            if msg:
                return msg
        return None
    return check


def _coerce(kind: str, value, where: str, base: Path):
    def fail(expected):
        raise InputError(f"{where}: expected {expected}, got {type(value).__name__} {value!r}")

    if kind == "int":
        if not cc.is_number(value) or not isinstance(value, int):
            fail("an integer")
        return int(value)
    if kind == "float":
        if not cc.is_number(value):
            fail("a number")
        return float(value)
    if kind == "str":
        if not isinstance(value, str):
            fail("a string")
        return value
    if kind == "bool":
        if not isinstance(value, bool):
            fail("true or false")
        return value
    if kind == "path":
        if not isinstance(value, str):
            fail("a path (string)")
        p = Path(value)
        return p if p.is_absolute() else (base / p)
    if kind.startswith("list["):
        inner = kind[5:-1]
        if not isinstance(value, list):
            fail(f"a list of {inner}")
        return [_coerce(inner, v, f"{where}[{i}]", base) for i, v in enumerate(value)]
    if kind == "table":
        if not isinstance(value, dict):
            fail("a table")
        return dict(value)
    raise ValueError(f"unknown parameter kind {kind!r}")  # a programming error


def parse_parameters(table: dict, schema, where: str, base: Path) -> dict:
    """Validate ``table`` against ``schema`` (Params); returns a dict with every key set."""
    known = {p.name for p in schema}
    unknown = sorted(set(table) - known)
    if unknown:
        raise InputError(f"{where}: unknown key(s) {', '.join(map(repr, unknown))}; "
                         f"known: {', '.join(sorted(known))}")
    out = {}
    for p in schema:
        key = f"{where}.{p.name}"
        if p.name in table:
            value = _coerce(p.kind, table[p.name], key, base)
        elif p.default is _MISSING:
            raise InputError(f"{key}: required ({p.help})" if p.help else f"{key}: required")
        else:
            value = p.default
            if p.kind == "path" and isinstance(value, str):
                value = base / value
        if p.check is not None and value is not None:
            msg = p.check(value)
            if msg:
                raise InputError(f"{key}: {msg} (got {value!r})")
        out[p.name] = value
    return out


@dataclass(frozen=True)
class ExperimentConfig:
    """A validated configuration: which experiment, its seed and its parameters."""

    name: str
    path: Path | None
    seed: int
    description: str
    parameters: dict = field(default_factory=dict)
    raw: dict = field(default_factory=dict)  # the file's tables, for summary.md

    def as_dict(self) -> dict:
        return {"name": self.name, "path": None if self.path is None else str(self.path), "seed": self.seed,
                "description": self.description,
                "parameters": {k: (str(v) if isinstance(v, Path) else v) for k, v in self.parameters.items()}}


_HEAD_KEYS = {"name", "description", "seed"}


def parse_overrides(items) -> dict:
    """``["KEY=VALUE", ...]`` (``--set``) -> {KEY: value}: VALUE read as a TOML value
    (``3``, ``true``, ``["a", "b"]``) or, if it is none, as the string itself."""
    out = {}
    for item in items or ():
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise InputError(f"--set {item!r}: expected KEY=VALUE")
        try:
            out[key] = tomllib.loads(f"v = {value}")["v"]
        except tomllib.TOMLDecodeError:
            out[key] = value
    return out


def config_from_dict(doc: dict, *, path: Path | None = None, base: Path | None = None,
                     overrides: dict | None = None) -> ExperimentConfig:
    """Validate a parsed TOML document (see the module docstring); ``overrides`` replace
    [parameters] keys (relative paths among them are from the working directory)."""
    from vehiclemag.apps.experiments import EXPERIMENTS, experiment_module

    src = str(path) if path is not None else "<config>"
    base = base if base is not None else (path.parent if path is not None else Path.cwd())
    unknown = sorted(set(doc) - {"experiment", "parameters"})
    if unknown:
        raise InputError(f"{src}: unknown table(s) {', '.join(map(repr, unknown))}; expected [experiment] "
                         "and [parameters]")
    head = doc.get("experiment")
    if not isinstance(head, dict):
        raise InputError(f"{src}: an [experiment] table with a name is required")
    bad = sorted(set(head) - _HEAD_KEYS)
    if bad:
        raise InputError(f"{src}: [experiment]: unknown key(s) {', '.join(map(repr, bad))}; "
                         f"known: {', '.join(sorted(_HEAD_KEYS))}")
    name = head.get("name")
    if name not in EXPERIMENTS:
        raise InputError(f"{src}: [experiment].name: {name!r} is not one of {', '.join(EXPERIMENTS)}")
    seed = _coerce("int", head.get("seed", 0), f"{src}: [experiment].seed", base)
    desc = _coerce("str", head.get("description", ""), f"{src}: [experiment].description", base)
    params_table = doc.get("parameters", {})
    if not isinstance(params_table, dict):
        raise InputError(f"{src}: [parameters] must be a table")
    module = experiment_module(name)
    if overrides:
        kinds = {p.name: p.kind for p in module.PARAMETERS}
        params_table = dict(params_table)
        for key, value in overrides.items():
            if kinds.get(key) == "path" and isinstance(value, str):
                value = str(Path.cwd() / value)
            params_table[key] = value
    params = parse_parameters(params_table, module.PARAMETERS, f"{src}: [parameters]", base)
    return ExperimentConfig(name, path, seed, desc, params, doc)


def load_config(path, overrides: dict | None = None) -> ExperimentConfig:
    """Read and validate ``path`` (TOML), with ``overrides`` of its [parameters] (``--set``)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"experiment configuration {path}: not found")
    doc = cc.read_toml(path, f"experiment configuration {path}")
    return config_from_dict(doc, path=path, overrides=overrides)
