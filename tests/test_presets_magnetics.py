"""The default preset, solved at the default discretization, is a plausible car.

docs/architecture.md ("What a plausible vehicle looks like"): a passenger car's magnetic
moment is of order 1e2-1e3 A m^2; at a dashboard mount phones see hard-iron offsets of
several to tens of uT and soft-iron distortions of a few to ~20 %. This test pins the hatchback inside generous versions of those ranges, and
checks the CLI's JSON contract on it. One solve (~20 s) shared through the session cache.
"""

import json

import numpy as np
import pytest

from vehiclemag.apps import cli
from vehiclemag.sensing.earth_field import default_earth_field
from vehiclemag.field.discretize import Discretization
from vehiclemag.field.response import mount_response, vehicle_solution
from vehiclemag.frames import attitude
from vehiclemag.vehicle.description import resolve_vehicle


@pytest.fixture(scope="module")
def hatchback():
    veh = resolve_vehicle("hatchback")
    return veh, vehicle_solution(veh, Discretization())


def test_moment_in_design_range(hatchback):
    """A passenger car's moment is of order 10^2-10^3 A m^2 (docs/architecture.md); an order
    of magnitude, so the bounds are its half-decades, 30-3,000 A m^2. Measured on the
    hatchback's car 0 heading north in the local Earth field: 97.6 A m^2 (flux sheet element;
    110 with the uniform one, whose sheets over-polarize: +5.7 % on a flat plate at the
    presets' triangle size against -1.8 %, docs/validation.md)."""
    veh, sol = hatchback
    b_body = attitude(0.0).inv().apply(np.array(default_earth_field().b_world_T))
    m = np.linalg.norm(sol.moment_Am2(b_body))
    assert 10**1.5 <= m <= 10**3.5, m


def test_mounts_see_plausible_soft_and_hard_iron(hatchback):
    veh, _ = hatchback
    pts = np.array([mp.position_body_m for mp in veh.mounts.values()])
    resp = mount_response(veh, pts)
    b_uT = np.linalg.norm(resp.hard_iron_T, axis=1) * 1e6
    assert np.all(b_uT < 100), b_uT
    assert b_uT.max() > 2.0, b_uT  # some mount sees several uT
    dev = np.abs(resp.soft_iron - np.eye(3)).max(axis=(1, 2))
    assert np.all(dev < 0.5) and dev.max() > 0.02, dev  # a few to tens of per cent


def test_field_command_json(hatchback, capsys):
    assert cli.main(["field", "--vehicle", "hatchback", "--mount", "dashboard", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("vehicle", "point_m", "soft_iron", "hard_iron_uT", "circuits_uT_per_A", "cells"):
        assert key in out
    assert out["vehicle"] == "hatchback" and len(out["point_m"]) == 3
    assert np.array(out["soft_iron"]).shape == (3, 3)
    assert set(out["circuits_uT_per_A"]) == {c.name for c in hatchback[0].circuits}
    assert out["cells"] == hatchback[1].model.n_elements
    parts = out["remanent_parts_uT"]
    assert {"speaker_front_left", "speaker_front_right", "engine_block"} <= set(parts)
    gross = sum(np.linalg.norm(v) for v in parts.values())
    assert out["hard_iron_cancellation"] == pytest.approx(gross / np.linalg.norm(out["hard_iron_uT"]), rel=1e-9)


def test_field_command_shows_where_hard_iron_cancels(hatchback, capsys):
    """Between the front door woofers (polarized towards the cabin, fields opposed across
    the car) the type's console b is a small difference: its parts' fields sum to ~20x |b|
    (measured 23.5 with the flux sheet element, 22.3 with the uniform one), against ~4x at the
    dashboard (3.7), where one side's woofer and the engine dominate."""
    c = {}
    for mount in ("console", "dashboard"):
        assert cli.main(["field", "--vehicle", "hatchback", "--vehicle-seed", "type", "--mount", mount, "--json"]) == 0
        c[mount] = json.loads(capsys.readouterr().out)["hard_iron_cancellation"]
    assert c["console"] > 15.0 and c["dashboard"] < 5.0, c
    assert cli.main(["field", "--vehicle", "hatchback", "--vehicle-seed", "type", "--mount", "console"]) == 0
    assert "cancellation x23" in capsys.readouterr().out
