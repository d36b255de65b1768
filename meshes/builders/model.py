"""What a builder produces: parts (meshes with material and pose), circuits, mounts, materials."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import trimesh
from scipy.spatial.transform import Rotation

from .mesh import mirror_y

MU0 = 1.25663706212e-6
STEEL_DENSITY = 7850.0  # kg/m^3



def mm(length_m: float, decimals: int) -> str:
    """A length in millimetres for a note: ``decimals`` places, more if the value needs them (0.75 mm)."""
    v = length_m * 1000.0
    s = f"{v:.{decimals}f}"
    return s if abs(float(s) - v) < 1e-9 else f"{round(v, 6):g}"


AXIS_Y = [0.0, 0.0, -90.0]  # rotation_zyx_deg taking the local +z axis to body +y
AXIS_MINUS_Y = [0.0, 0.0, 90.0]  # local +z -> body -y


@dataclass
class Part:
    """One ``[[components]]`` entry: its mesh in the component frame and how it sits in the body."""

    name: str
    mesh: trimesh.Trimesh
    kind: str  #: "shell" (mid-surface of a sheet) or "solid" (watertight envelope)
    material: str
    group: str
    thickness: float | None = None  #: sheet thickness [m] of a shell
    position: tuple = (0.0, 0.0, 0.0)  #: [m], body frame
    rotation: tuple | None = None  #: rotation_zyx_deg
    remanence: tuple | None = None  #: remanent polarization [T], component frame (overrides the material's)
    note: str = ""  #: written as a comment above the component

    def body_mesh(self) -> trimesh.Trimesh:
        m = self.mesh.copy()
        R = Rotation.from_euler("ZYX", self.rotation or (0, 0, 0), degrees=True).as_matrix()
        m.vertices = m.vertices @ R.T + np.asarray(self.position, dtype=float)
        return m


@dataclass
class Circuit:
    """A current path: polyline [m, body frame] carrying ``current`` [A]."""

    name: str
    points: list
    current: float
    kind: str
    closed: bool = True
    note: str = ""


@dataclass
class Car:
    """What the builders fill in and ``output.write_car`` writes."""

    name: str
    description: str
    overall: dict  #: the [vehicle] table's size keys (length_m, width_m, height_m, wheelbase_m)
    header: str  #: data-sheet source quoted in the TOML header
    parts: list = field(default_factory=list)
    circuits: list = field(default_factory=list)
    mounts: dict = field(default_factory=dict)
    cabin: tuple = ((0, 0, 0), (0, 0, 0))
    materials: dict = field(default_factory=dict)

    def add(self, *args, **kw):
        self.parts.append(Part(*args, **kw))

    def add_pair(self, base, mesh_left, kind, material, group, note="", **kw):
        """Left part (y > 0) and its mirror image on the right.

        Parts given in the body frame are mirrored vertex by vertex. Posed parts must be
        rotation-symmetric about their local z axis with local z along body +y
        (``AXIS_Y``): the right one reuses the mesh with local z along body -y.
        """
        self.parts.append(Part(base + "_left", mesh_left, kind, material, group, note=note, **kw))
        pos = kw.pop("position", (0.0, 0.0, 0.0))
        rot = kw.pop("rotation", None)
        if rot is None:
            right = mirror_y(mesh_left)
            assert not any(pos), "posed parts need rotation=AXIS_Y to be mirrored"
        else:
            assert list(rot) == AXIS_Y, "only AXIS_Y posed parts can be mirrored"
            right, rot = mesh_left, AXIS_MINUS_Y
            pos = (pos[0], -pos[1], pos[2])
        self.parts.append(Part(base + "_right", right, kind, material, group, position=pos, rotation=rot,
                               note="mirror of " + base + "_left", **kw))

