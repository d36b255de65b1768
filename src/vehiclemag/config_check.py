"""Reading and type-checking the TOML configuration files (vehicles, scenarios, batch specs,
experiments, CSV mappings), one way for all of them.

Every check raises :class:`~vehiclemag.errors.InputError` with ``where`` (the file and the
key, as the caller names them) and what was expected. TOML has booleans, so the number
checks refuse ``true``/``false`` explicitly: Python counts ``True`` as the integer 1, which
would make ``thickness_m = true`` a 1 m sheet.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

from vehiclemag.errors import InputError


def read_toml(path, label: str) -> dict:
    """The parsed TOML document of ``path``; ``label`` starts every message (e.g. ``"batch spec x.toml"``).

    A missing file, a folder, an unreadable file, bytes that are not UTF-8 (TOML is UTF-8 by
    definition) and malformed TOML are each an error naming the file.
    """
    path = Path(path)
    if path.is_dir():
        raise InputError(f"{label}: is a folder, expected a TOML file")
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputError(f"{label}: not found") from None
    except OSError as err:
        raise InputError(f"{label}: cannot read ({err.strerror or err})") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as err:
        line = data[: err.start].count(b"\n") + 1
        raise InputError(f"{label}: not UTF-8 text (byte 0x{data[err.start]:02x} on line {line}); "
                         "TOML files must be saved as UTF-8") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise InputError(f"{label}: not valid TOML ({err})") from None


def is_number(value) -> bool:
    """An int or float, and not a bool."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _got(value) -> str:
    if isinstance(value, bool):
        return f"got {str(value).lower()} (a boolean is not a number)"
    return f"got {value!r}"


def number(value, where: str, *, positive: bool = False, non_negative: bool = False,
           finite: bool = True, unit: str = "") -> float:
    """``value`` as a float: a number (not a bool), finite unless ``finite=False``, > 0 or >= 0 if asked."""
    u = f" [{unit}]" if unit else ""
    if positive:
        want = f"> 0{u}"
    elif non_negative:
        want = f">= 0{u}"
    else:
        want = f"a {'finite ' if finite else ''}number{u}"
    if not is_number(value):
        raise InputError(f"{where} must be {want}, {_got(value)}")
    v = float(value)
    if (finite and not math.isfinite(v)) or (positive and not v > 0) or (non_negative and not v >= 0):
        raise InputError(f"{where} must be {want}, got {value!r}")
    return v


def integer(value, where: str, *, lo: int | None = None, hi: int | None = None) -> int:
    """``value`` as an int (not a bool, not a float) in ``[lo, hi)`` when given."""
    rng = ("" if lo is None and hi is None else
           f" in [{'-inf' if lo is None else lo}, {'inf' if hi is None else hi})")
    if isinstance(value, bool) or not isinstance(value, int):
        raise InputError(f"{where} must be an integer{rng}, {_got(value)}")
    if (lo is not None and value < lo) or (hi is not None and value >= hi):
        raise InputError(f"{where} must be an integer{rng}, got {value!r}")
    return int(value)


def boolean(value, where: str) -> bool:
    if not isinstance(value, bool):
        raise InputError(f"{where} must be true or false, got {value!r}")
    return value


def string(value, where: str, *, what: str = "a string") -> str:
    if not isinstance(value, str) or not value:
        raise InputError(f"{where} must be {what}, got {value!r}")
    return value


def vector(value, n: int, where: str) -> list[float]:
    """A list of ``n`` finite numbers (booleans refused)."""
    if not isinstance(value, list) or len(value) != n or not all(is_number(v) for v in value):
        raise InputError(f"{where} must be a list of {n} numbers, got {value!r}")
    out = [float(v) for v in value]
    if not all(math.isfinite(v) for v in out):
        raise InputError(f"{where} must be a list of {n} finite numbers, got {value!r}")
    return out


def points(value, where: str, *, min_count: int = 1, unit: str = "m") -> list[list[float]]:
    """A list of at least ``min_count`` ``[x, y, z]`` points; a ragged or non-numeric entry is named."""
    if not isinstance(value, list) or len(value) < min_count:
        raise InputError(f"{where} must be a list of at least {min_count} [x, y, z] points [{unit}], "
                         f"got {value!r}")
    return [vector(p, 3, f"{where}[{i}]") for i, p in enumerate(value)]


def table(value, where: str) -> dict:
    """A TOML table (``[name]`` or an inline ``{...}``)."""
    if not isinstance(value, dict):
        raise InputError(f"{where} must be a table, got {value!r}")
    return value


def table_array(value, where: str, header: str) -> list[dict]:
    """An array of tables (``[[header]]`` entries). A single ``[header]`` table, the usual slip,
    is named as such instead of being read as a list of its keys."""
    if isinstance(value, dict):
        raise InputError(f"{where}: [{header}] is a single table; write one [[{header}]] entry "
                         f"(double brackets) per item")
    if not isinstance(value, list):
        raise InputError(f"{where} must be [[{header}]] entries (an array of tables), got {value!r}")
    for i, item in enumerate(value):
        if not isinstance(item, dict):
            raise InputError(f"{where}[{i}] must be a table, got {item!r}")
    return value


def check_keys(tbl: dict, allowed, where: str) -> None:
    """Refuse keys outside ``allowed``, naming them and the allowed ones."""
    unknown = sorted(set(tbl) - set(allowed))
    if unknown:
        raise InputError(f"{where}: unknown key(s) {', '.join(map(repr, unknown))}; "
                         f"allowed: {', '.join(sorted(allowed))}")
