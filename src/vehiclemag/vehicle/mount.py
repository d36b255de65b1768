"""The phone on its mount: a named mount point of the vehicle plus the phone's orientation.

Frames (:mod:`vehiclemag.frames`): body ISO 8855 (x forward, y left, z up); phone
Android (x right of the screen, y up the screen, z out of the screen). The
orientation is ``R_body_from_phone``: its columns are the phone's x, y, z axes
written in the body frame, so ``v_body = R_body_from_phone.apply(v_phone)``.

Named orientations (:data:`ORIENTATIONS`), "facing the driver" meaning the screen
looks rearwards at a driver who looks forward (+x):

=============================  ==============================================================
``flat_screen_up``             lying on its back, top of the phone forward (z_p = +z_b, y_p = +x_b)
``portrait_upright``           standing, screen facing the driver, top up (z_p = -x_b, y_p = +z_b)
``portrait_tilted_back_<deg>`` as upright, top leaning forward (away from the driver) by <deg>,
                               so the screen looks rearwards and up
``landscape_upright``          standing, screen facing the driver, top of the phone to the left
                               (y_p = +y_b, x_p = +z_b)
=============================  ==============================================================

User input: a mount point name plus an orientation name, or intrinsic z-y-x angles
[deg] of ``R_body_from_phone`` away from the identity (phone x along body x, y along
body y, z up), e.g. ``"dashboard:flat_screen_up"`` or ``"console:0,10,0"``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial.transform import Rotation

from vehiclemag.errors import InputError

_FLAT = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # columns: x_p, y_p, z_p in body
_TILT_RE = re.compile(r"^portrait_tilted_back_(\d+(?:\.\d+)?)$")


def _portrait(tilt_deg: float) -> Rotation:
    t = np.radians(tilt_deg)
    x_p = np.array([0.0, -1.0, 0.0])
    y_p = np.array([np.sin(t), 0.0, np.cos(t)])
    z_p = np.cross(x_p, y_p)
    return Rotation.from_matrix(np.column_stack([x_p, y_p, z_p]))


def _landscape() -> Rotation:
    x_p = np.array([0.0, 0.0, 1.0])
    y_p = np.array([0.0, 1.0, 0.0])
    return Rotation.from_matrix(np.column_stack([x_p, y_p, np.cross(x_p, y_p)]))


#: Orientation name -> R_body_from_phone.
ORIENTATIONS: dict[str, Rotation] = {
    "flat_screen_up": Rotation.from_matrix(_FLAT),
    "portrait_upright": _portrait(0.0),
    "portrait_tilted_back_15": _portrait(15.0),
    "portrait_tilted_back_20": _portrait(20.0),
    "portrait_tilted_back_30": _portrait(30.0),
    "landscape_upright": _landscape(),
}


def orientation(name_or_zyx) -> tuple[Rotation, str]:
    """An orientation from a name (see :data:`ORIENTATIONS`, any ``portrait_tilted_back_<deg>``)
    or z-y-x angles [deg] (a sequence of 3 numbers or ``"z,y,x"``). Returns (rotation, label)."""
    if isinstance(name_or_zyx, str):
        if name_or_zyx in ORIENTATIONS:
            return ORIENTATIONS[name_or_zyx], name_or_zyx
        m = _TILT_RE.match(name_or_zyx)
        if m:
            return _portrait(float(m.group(1))), name_or_zyx
        parts = name_or_zyx.split(",")
        if len(parts) != 3:
            raise InputError(
                f"orientation {name_or_zyx!r}: not a name ({', '.join(ORIENTATIONS)}, "
                "portrait_tilted_back_<deg>) nor z,y,x angles in degrees")
        try:
            name_or_zyx = [float(p) for p in parts]
        except ValueError:
            raise InputError(f"orientation {name_or_zyx!r}: z,y,x angles must be numbers [deg]") from None
    zyx = np.asarray(name_or_zyx, dtype=float)
    if zyx.shape != (3,) or not np.all(np.isfinite(zyx)):
        raise InputError(f"orientation {name_or_zyx!r}: expected 3 finite z-y-x angles [deg]")
    return Rotation.from_euler("ZYX", zyx, degrees=True), "zyx_deg=" + ",".join(f"{a:g}" for a in zyx)


@dataclass(frozen=True)
class Mount:
    """The phone's pose: the vehicle mount point ``point`` and ``R_body_from_phone``."""

    name: str
    point: str
    R_body_from_phone: Rotation = field(compare=False)
    orientation_label: str = ""
    description: str = ""

    @property
    def matrix(self) -> np.ndarray:
        """``R_body_from_phone`` as a (3, 3) array."""
        return self.R_body_from_phone.as_matrix()

    def as_dict(self) -> dict:
        return {"name": self.name, "point": self.point, "orientation": self.orientation_label,
                "R_body_from_phone": self.matrix.round(12).tolist(),
                "R_body_from_phone_quat_xyzw": self.R_body_from_phone.as_quat().tolist(),
                "description": self.description}

    def position_body_m(self, vehicle) -> np.ndarray:
        """The mount point's position in ``vehicle`` [m] (body frame); errors list the vehicle's points."""
        return vehicle.mount(self.point).position_body_m


#: Preset mounts: name -> (mount point, orientation, description). Points are those every
#: shipped vehicle defines (``[mounts.*]`` in ``meshes/*.toml``).
PRESETS = {
    "windshield": ("windshield", "portrait_tilted_back_20",
                   "suction holder on the windshield, portrait, screen to the driver, tilted back 20 deg"),
    "dashboard": ("dashboard", "flat_screen_up", "lying flat on the dashboard top, screen up, top forward"),
    "vent_left": ("vent_left", "landscape_upright", "vent clip, landscape, upright, screen to the driver"),
    "vent_right": ("vent_right", "landscape_upright", "vent clip, landscape, upright, screen to the driver"),
    "cup_holder": ("cup_holder", "portrait_tilted_back_15",
                   "standing in the cup holder, portrait, screen rearwards, leaning 15 deg"),
    "console": ("console", "flat_screen_up", "in the console tray, flat, screen up, top forward"),
    "steering_column": ("steering_column", "portrait_tilted_back_30",
                        "holder on the steering column, portrait, screen to the driver, tilted back 30 deg"),
}

def preset_mount(name: str) -> Mount:
    if name not in PRESETS:
        raise InputError(f"unknown mount preset {name!r}; presets: {', '.join(PRESETS)}")
    point, orient, desc = PRESETS[name]
    rot, label = orientation(orient)
    return Mount(name, point, rot, label, desc)


def resolve_mount(spec: str | Mount) -> Mount:
    """A preset name (``dashboard``), or ``POINT:ORIENTATION`` with an orientation name or
    ``z,y,x`` angles [deg] (``console:0,10,0``)."""
    if isinstance(spec, Mount):
        return spec
    if ":" not in spec:
        return preset_mount(spec)
    point, _, orient = spec.partition(":")
    if not point:
        raise InputError(f"mount {spec!r}: expected POINT:ORIENTATION")
    rot, label = orientation(orient)
    return Mount(spec, point, rot, label, f"user mount at {point}, {label}")


def mounts_for(vehicle) -> list[dict]:
    """Every preset whose point the vehicle has, plus the vehicle's other points (flat), as dicts."""
    out = []
    for name in PRESETS:
        m = preset_mount(name)
        if m.point in vehicle.mounts:
            out.append(dict(m.as_dict(), position_body_m=vehicle.mounts[m.point].position_body_m.tolist(),
                            point_description=vehicle.mounts[m.point].description))
    for pname, mp in vehicle.mounts.items():
        if pname not in PRESETS:
            m = resolve_mount(f"{pname}:flat_screen_up")
            out.append(dict(m.as_dict(), position_body_m=mp.position_body_m.tolist(),
                            point_description=mp.description))
    return out
