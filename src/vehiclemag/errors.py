"""Exceptions with messages that name the file, field or sample at fault."""

from __future__ import annotations


class VehiclemagError(Exception):
    """Base class: the CLI prints these as one clear line and exits 2."""


class InputError(VehiclemagError, ValueError):
    """Bad user input: a file, a field in it, or a sample, and what was expected."""


class GeometryError(InputError):
    """A mesh that cannot be used as declared (not watertight, NaN, degenerate, ...)."""


class CacheWarning(UserWarning):
    """The on-disk cache could not be used (read-only, full, ...): the answer is still returned."""


class CacheError(VehiclemagError):
    """A cache entry that is corrupt or stale (callers recompute)."""


class ThinSolidWarning(UserWarning):
    """A solid part the voxel grid does not resolve (its cells miss part of its volume)."""
