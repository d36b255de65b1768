"""Named calibrator configurations: the names ``vehiclemag evaluate`` / ``calibrate`` know.

A name maps to a factory of a fresh, configured calibrator. Users add their own with
:func:`register` (or pass instances straight to
:func:`vehiclemag.evaluation.evaluate_log`); :func:`resolve_calibrators` turns a
``methods`` argument (``"all"``, ``"a,b"``, names, instances, ``(name, instance)`` pairs
or a ``{name: instance}`` mapping) into named, unfitted calibrators.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from vehiclemag.errors import InputError

from .aligned import GnssAlignedCalibrator
from .as_logged import AsLoggedCalibrator
from .base import Calibrator
from .ellipse2d import EllipseCalibrator
from .ellipsoid3d import EllipsoidCalibrator
from .gnss_aided import GnssAidedCalibrator
from .magnitude import MagnitudeCalibrator
from .online import OnlineCalibrator
from .paper import PaperCalibrator

_REGISTRY: dict[str, Callable[[], Calibrator]] = {
    "paper": lambda: PaperCalibrator(),
    "ellipse": lambda: EllipseCalibrator(method="ml"),
    "ellipse_algebraic": lambda: EllipseCalibrator(method="algebraic"),
    "ellipsoid": lambda: EllipsoidCalibrator(model="auto"),
    "ellipsoid_eye": lambda: EllipsoidCalibrator(model="eye"),
    "ellipsoid_diag": lambda: EllipsoidCalibrator(model="diag"),
    "ellipsoid_sym": lambda: EllipsoidCalibrator(model="sym"),
    "magnitude": lambda: MagnitudeCalibrator(),
    "gnss_aided": lambda: GnssAidedCalibrator(),
    # two-stage: a magnetometer-only shape, then the constant rotation from the GNSS course
    "gnss_aligned": lambda: GnssAlignedCalibrator(shape=MagnitudeCalibrator(form="planar")),
    "gnss_aligned_ellipse": lambda: GnssAlignedCalibrator(shape=EllipseCalibrator(method="ml")),
    # the gyroscope links the sample headings (a linear fit with known angles), the GNSS course
    # fixes their offset
    "gyro_aligned": lambda: GnssAlignedCalibrator(shape="gyro"),
    # an OS-calibrated field (Sensor Logger's Magnetometer) taken as it is, its heading offset
    # (the phone's yaw on its mount) from the GNSS course: consistent across the OS's recalibrations
    "os_aligned": lambda: GnssAlignedCalibrator(shape=AsLoggedCalibrator()),
    # λ = 0.9999: a memory of 10,000 samples (100 s at 100 Hz). The calibrator's default 0.998
    # (5 s) forgets the calibration loop on the first straight and scores 19° on the fixed drive.
    "online": lambda: OnlineCalibrator(forgetting=0.9999),
}

#: What ``methods="all"`` runs (the ellipsoid model variants are available by name).
DEFAULT_METHODS = ("paper", "ellipse", "ellipse_algebraic", "ellipsoid", "magnitude", "gnss_aided", "gnss_aligned",
                   "gyro_aligned", "online", "os_aligned")


def registered() -> tuple[str, ...]:
    """Every registered name, in registration order."""
    return tuple(_REGISTRY)


def register(name: str, factory: Callable[[], Calibrator], *, replace: bool = False) -> None:
    """Make ``factory`` (no arguments -> an unfitted :class:`.base.Calibrator`) known as ``name``."""
    if not isinstance(name, str) or not name.strip() or "," in name or name == "all":
        raise InputError(f"register: {name!r} is not a usable method name (non-empty, no comma, not 'all')")
    if name in _REGISTRY and not replace:
        raise InputError(f"register: {name!r} is already registered (replace=True to replace it)")
    if not callable(factory):
        raise InputError(f"register: the factory of {name!r} is not callable")
    _REGISTRY[name] = factory


def make_calibrator(name: str) -> Calibrator:
    """A fresh calibrator for a registered name."""
    if name not in _REGISTRY:
        raise InputError(f"unknown method {name!r}; known: {', '.join(_REGISTRY)}")
    return _REGISTRY[name]()


def resolve_methods(methods) -> tuple[str, ...]:
    """``"all"`` (or None), a comma-separated string or a sequence of names -> tuple of registered names."""
    return tuple(name for name, _ in resolve_calibrators(methods))


def resolve_calibrators(methods) -> list[tuple[str, Calibrator]]:
    """``methods`` -> ``[(name, unfitted calibrator)]``, names unique, in the order given.

    Entries: a registered name, a :class:`.base.Calibrator` instance (named by its class'
    ``name``, cloned: the caller's instance is not fitted), or a ``(name, instance)`` pair;
    a ``{name: instance}`` mapping works too. ``"all"`` or None: :data:`DEFAULT_METHODS`.
    """
    if methods is None or (isinstance(methods, str) and methods.strip() == "all"):
        methods = DEFAULT_METHODS
    if isinstance(methods, str):
        entries = [m.strip() for m in methods.split(",")]
    elif isinstance(methods, Mapping):
        entries = list(methods.items())
    elif isinstance(methods, Calibrator):
        entries = [methods]
    else:
        entries = list(methods)
    entries = [e for e in entries if not (isinstance(e, str) and not e)]
    if not entries:
        raise InputError("evaluate: no methods given")
    unknown = [e for e in entries if isinstance(e, str) and e not in _REGISTRY]
    if unknown:
        raise InputError(f"evaluate: unknown method(s) {', '.join(unknown)}; known: all, {', '.join(_REGISTRY)}")
    out: dict[str, Calibrator] = {}
    for e in entries:
        if isinstance(e, str):
            if e not in out:  # a name given twice runs once
                out[e] = make_calibrator(e)
            continue
        name, cal = e if isinstance(e, tuple) and len(e) == 2 else (getattr(e, "name", ""), e)
        if not isinstance(cal, Calibrator):
            raise InputError(f"evaluate: {cal!r} is neither a method name nor a Calibrator")
        name = str(name or type(cal).__name__)
        base, k = name, 2
        while name in out:
            name, k = f"{base}-{k}", k + 1
        out[name] = cal.clone()
    return list(out.items())
