"""The inputs every calibrator takes: :class:`CalibrationData`.

Plain arrays in SI units, validated once at construction. A later step builds
this from a ``SensorLog``; here it is the boundary of the calibration package.

Frames (see :mod:`vehiclemag.frames`): ``b_T``, ``gravity_dir``, ``f_mps2`` and
``gyro_radps`` are in the **sensor (phone) frame**; ``course_rad`` is a true
course over ground, clockwise from true north.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from vehiclemag.errors import InputError

#: Per-sample fields (first axis has length N) and their trailing shape.
_PER_SAMPLE = {
    "t_s": (),
    "b_T": (3,),
    "gravity_dir": (3,),
    "f_mps2": (3,),
    "gyro_radps": (3,),
    "course_rad": (),
    "course_sigma_rad": (),
    "speed_mps": (),
}
_SCALARS = ("b_earth_total_T", "inclination_rad", "declination_rad")


def _first_bad(mask: np.ndarray) -> int:
    return int(np.flatnonzero(mask.reshape(mask.shape[0], -1).any(axis=1))[0])


@dataclass(frozen=True, eq=False)
class CalibrationData:
    """Samples for a calibration fit.

    Parameters
    ----------
    t_s : (N,) array [s]
        Sample times, strictly increasing.
    b_T : (N, 3) array [T]
        Raw magnetometer readings in the sensor (phone) frame.
    gravity_dir : (N, 3) array [-], optional
        Unit vectors along gravity (pointing *down*) in the sensor frame.
    f_mps2 : (N, 3) array [m/s^2], optional
        Accelerometer specific force in the sensor frame (points *up* at rest).
        Used for the gravity direction when ``gravity_dir`` is not given, see
        :meth:`gravity_dir_sensor`.
    gyro_radps : (N, 3) array [rad/s], optional
        Gyroscope rates in the sensor frame.
    course_rad : (N,) array [rad], optional
        GNSS true course over ground, clockwise from true north; NaN where
        there is no fix (NaN is allowed in this field and its sigma/speed only).
    course_sigma_rad : (N,) array [rad], optional
        1-sigma of ``course_rad`` (e.g. Android ``bearingAccuracy``).
    speed_mps : (N,) array [m/s], optional
        GNSS ground speed.
    b_earth_total_T : float [T], optional
        Total intensity of the Earth-field model (IGRF) at the drive.
    inclination_rad : float [rad], optional
        Inclination (dip), positive when the field points below the horizon.
    declination_rad : float [rad], optional
        Declination, positive east.
    """

    t_s: np.ndarray
    b_T: np.ndarray
    gravity_dir: np.ndarray | None = None
    f_mps2: np.ndarray | None = None
    gyro_radps: np.ndarray | None = None
    course_rad: np.ndarray | None = None
    course_sigma_rad: np.ndarray | None = None
    speed_mps: np.ndarray | None = None
    b_earth_total_T: float | None = None
    inclination_rad: float | None = None
    declination_rad: float | None = None

    def __post_init__(self):
        t = np.asarray(self.t_s, dtype=float)
        if t.ndim != 1 or t.shape[0] < 1:
            raise InputError(f"CalibrationData.t_s: expected shape (N,), got {t.shape}")
        n = t.shape[0]
        nan_ok = {"course_rad", "course_sigma_rad", "speed_mps"}
        for name, tail in _PER_SAMPLE.items():
            value = getattr(self, name)
            if value is None:
                continue
            arr = np.array(value, dtype=float)  # a private copy
            if name == "course_sigma_rad" and arr.ndim == 0:
                arr = np.full(n, float(arr))
            if arr.shape != (n, *tail):
                raise InputError(
                    f"CalibrationData.{name}: expected shape {(n, *tail)}, got {arr.shape}"
                )
            bad = ~np.isfinite(arr) if name not in nan_ok else np.isinf(arr)
            if bad.any():
                i = _first_bad(bad)
                raise InputError(f"CalibrationData.{name}: non-finite value at sample {i}")
            if name == "gravity_dir":
                norm = np.linalg.norm(arr, axis=1)
                off = np.abs(norm - 1.0) > 1e-3
                if off.any():
                    i = int(np.flatnonzero(off)[0])
                    raise InputError(
                        f"CalibrationData.gravity_dir: not a unit vector at sample {i} "
                        f"(norm {norm[i]:.4g})"
                    )
            if name in ("course_sigma_rad", "speed_mps"):
                neg = arr < 0
                if neg.any():
                    i = int(np.flatnonzero(neg)[0])
                    raise InputError(f"CalibrationData.{name}: negative value at sample {i}")
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)
        dt = np.diff(self.t_s)
        if (dt <= 0).any():
            i = int(np.flatnonzero(dt <= 0)[0]) + 1
            raise InputError(f"CalibrationData.t_s: not strictly increasing at sample {i}")
        for name in _SCALARS:
            value = getattr(self, name)
            if value is None:
                continue
            v = float(value)
            if not np.isfinite(v):
                raise InputError(f"CalibrationData.{name}: must be finite, got {value!r}")
            object.__setattr__(self, name, v)
        if self.b_earth_total_T is not None and not 1e-6 < self.b_earth_total_T < 1e-3:
            raise InputError(
                f"CalibrationData.b_earth_total_T: {self.b_earth_total_T!r} T is not an Earth "
                "field (expected tesla, about 2e-5 to 7e-5)"
            )
        if self.inclination_rad is not None and abs(self.inclination_rad) > np.pi / 2:
            raise InputError("CalibrationData.inclination_rad: must be within [-pi/2, pi/2]")
        if self.course_rad is not None and (self.course_sigma_rad is None or self.speed_mps is None):
            raise InputError(
                "CalibrationData.course_rad: needs course_sigma_rad and speed_mps to gate it"
            )

    # ------------------------------------------------------------------ access
    @property
    def n(self) -> int:
        """Number of samples N."""
        return int(self.t_s.shape[0])

    def __len__(self) -> int:
        return self.n

    @property
    def b_horizontal_model_T(self) -> float | None:
        """Horizontal intensity of the model ``B cos(I)`` [T], if known."""
        if self.b_earth_total_T is None or self.inclination_rad is None:
            return None
        return self.b_earth_total_T * float(np.cos(self.inclination_rad))

    def gravity_dir_sensor(self, *, tau_s: float = 2.0) -> np.ndarray | None:
        """Unit gravity direction (down) in the sensor frame, (N, 3), or None.

        ``gravity_dir`` if given; otherwise from ``f_mps2`` by
        :func:`vehiclemag.estimation.heading.gravity_dir_from_specific_force` (a zero-phase
        low-pass with time constant ``tau_s`` keeps vehicle accelerations, which
        average out over a drive, out of it).
        """
        if self.gravity_dir is not None:
            return self.gravity_dir
        if self.f_mps2 is None:
            return None
        from vehiclemag.estimation.heading import gravity_dir_from_specific_force

        return gravity_dir_from_specific_force(self.t_s, self.f_mps2, tau_s=tau_s)

    def slice(self, index) -> "CalibrationData":
        """A subset of samples (a ``slice``, boolean mask or integer indices), e.g. train/test."""
        if isinstance(index, slice):
            sel = index
        else:
            idx = np.asarray(index)
            if idx.dtype == bool:
                if idx.shape != (self.n,):
                    raise InputError(
                        f"CalibrationData.slice: boolean mask of shape {idx.shape}, expected ({self.n},)"
                    )
                sel = idx
            elif np.issubdtype(idx.dtype, np.integer):
                sel = np.sort(idx)
            else:
                raise InputError("CalibrationData.slice: expected a slice, boolean mask or integers")
        changes = {}
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name in _PER_SAMPLE and value is not None:
                changes[f.name] = value[sel]
        if changes["t_s"].shape[0] == 0:
            raise InputError("CalibrationData.slice: selects no samples")
        return replace(self, **changes)
