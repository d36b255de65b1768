"""Small vehicles built in code for the physics tests (no files)."""

from __future__ import annotations

import numpy as np
import trimesh
from scipy.spatial.transform import Rotation

from vehiclemag.vehicle.materials import Material
from vehiclemag.vehicle.parts import Circuit, Component, MountPoint, Vehicle


def component(name, mesh, kind="solid", mu_r=1.0, remanence_T=(0, 0, 0), position=(0, 0, 0),
              rotation=None, thickness_m=None):
    return Component(
        name=name, kind=kind, mesh_component=mesh,
        material=Material(name, mu_r, remanence_T, ferromagnetic=mu_r >= 1.0),
        R_body_from_component=rotation or Rotation.identity(),
        position_body_m=np.asarray(position, dtype=float), thickness_m=thickness_m,
    )


def vehicle(components, circuits=(), mounts=None, name="test"):
    return Vehicle(
        name=name, description="", components=tuple(components), circuits=tuple(circuits),
        mounts=mounts or {}, cabin_min_m=None, cabin_max_m=None,
        content_hash=name + str(np.random.default_rng().integers(1 << 60)),
    )


def sphere(radius, subdivisions=4):
    return trimesh.creation.icosphere(subdivisions=subdivisions, radius=radius)


def circuit(name, points, current_A=1.0, closed=False):
    return Circuit(name, np.asarray(points, dtype=float), current_A, closed)


def mount(name, p):
    return MountPoint(name, np.asarray(p, dtype=float))


def flat_plate(side_m=0.8):
    """A flat square mesh ``side_m`` across in the plane z = 0, centred (two triangles)."""
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    top = box.faces[np.isclose(box.vertices[box.faces].mean(axis=1)[:, 2], 0.5)]
    mesh = trimesh.Trimesh(box.vertices, top, process=True)
    mesh.vertices[:, 2] = 0.0
    mesh.vertices[:, :2] *= side_m
    return mesh


def open_tub(extent_m=(0.8, 0.6, 0.3)):
    """A box without its top face (z = +h/2), centred at the origin: five panels meeting at 90°
    creases, the four top edges free (a car-like sheet: a footwell, a boot tub)."""
    box = trimesh.creation.box(extents=extent_m)
    keep = ~np.isclose(box.vertices[box.faces].mean(axis=1)[:, 2], extent_m[2] / 2)
    return trimesh.Trimesh(box.vertices, box.faces[keep], process=True)
