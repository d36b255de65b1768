"""Where the shipped data lives: vehicle presets (``meshes/``), SUMO scenarios (``routes/``), check suites (``suites/``).

In a checkout they are the top-level ``meshes/``, ``routes/`` and ``suites/`` folders; in an
installed wheel they are the data packages ``vehiclemag._meshes``, ``vehiclemag._routes``
and ``vehiclemag._suites`` (mapped in setup.py). Both resolve to a real directory.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

_CHECKOUT_ROOT = Path(__file__).resolve().parents[2]


def _data_dir(package: str, folder: str) -> Path:
    checkout = _CHECKOUT_ROOT / folder
    if (_CHECKOUT_ROOT / "pyproject.toml").is_file() and checkout.is_dir():
        return checkout
    spec = importlib.util.find_spec(package)
    if spec is not None and spec.submodule_search_locations:
        return Path(next(iter(spec.submodule_search_locations)))
    raise FileNotFoundError(
        f"vehiclemag data folder {folder!r} not found: neither {checkout} (checkout) "
        f"nor the installed package {package!r}"
    )


def meshes_dir() -> Path:
    """The folder holding the vehicle preset TOML files and their meshes."""
    return _data_dir("vehiclemag._meshes", "meshes")


def routes_dir() -> Path:
    """The folder holding the shipped SUMO scenarios."""
    return _data_dir("vehiclemag._routes", "routes")


def suites_dir() -> Path:
    """The folder holding the shipped check suites (``vehiclemag check smoke``)."""
    return _data_dir("vehiclemag._suites", "suites")
