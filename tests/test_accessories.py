"""Parts near the phone: a mount's ring magnet against magpylib, the steel plate, folding them into a response."""

from dataclasses import replace

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from vehiclemag.errors import InputError
from vehiclemag.sensing.simulate import free_space_response
from vehiclemag.vehicle.accessories import (
    PhoneAccessory, accessory_map, dash_speaker, dc_motor, magnetic_mount_ring, steel_plate, with_accessories,
    with_parts)
from vehiclemag.vehicle.description import resolve_vehicle
from vehiclemag.vehicle.materials import Material


def test_ring_magnet_field_against_magpylib():
    """A rigid ring (mu_r = 1) 5 cm from the sensor: the analytic field of magpylib's CylinderSegment
    within 1 %; the NdFeB ring (recoil mu_r 1.05) a few % below it (its own demagnetizing field)."""
    import magpylib

    ring = magnetic_mount_ring()
    comp = ring.components[0]
    rigid = replace(ring, components=(replace(comp, material=Material("rigid", 1.0, (0.0, 0.0, 1.28))),),
                    params={**ring.params, "rigid": True})
    ref = magpylib.magnet.CylinderSegment(polarization=(0, 0, 1.28), dimension=(0.015, 0.02, 0.002, 0, 360),
                                          position=ring.params["offset_m"]).getB((0, 0, 0))
    W, b = accessory_map(rigid, use_cache=False)
    np.testing.assert_allclose(b, ref, rtol=0.01, atol=1e-6 * np.linalg.norm(ref))
    np.testing.assert_allclose(W, np.eye(3), atol=1e-9)
    _, b_ndfeb = accessory_map(ring, use_cache=False)
    assert 0.93 < np.linalg.norm(b_ndfeb) / np.linalg.norm(ref) < 0.99


def test_steel_plate_distorts_and_carries_no_field():
    W, b = accessory_map(steel_plate(), use_cache=False)
    assert np.all(b == 0)
    assert np.abs(W - np.eye(3)).max() > 0.01  # a 0.5 mm plate 9 mm behind the sensor: a few %


def test_folded_into_a_response():
    ring = magnetic_mount_ring()
    R = Rotation.from_euler("z", 90, degrees=True)
    Wa, ba = accessory_map(ring)
    base = free_space_response()
    base = replace(base, hard_iron_T=np.array([[1e-6, 2e-6, 3e-6]]))
    out = with_accessories(base, R, [ring])
    Wb = R.as_matrix() @ Wa @ R.as_matrix().T
    np.testing.assert_allclose(out.hard_iron_T[0], Wb @ base.hard_iron_T[0] + R.apply(ba), rtol=1e-9)
    np.testing.assert_allclose(out.soft_iron[0], Wb, rtol=1e-12)
    np.testing.assert_allclose(with_accessories(base, R, []).hard_iron_T, base.hard_iron_T)


def test_dash_parts_make_a_new_type():
    veh = resolve_vehicle("hatchback", instance=3)
    parts = dc_motor("blower", (-0.95, -0.35, 0.65)) + dash_speaker("dash_centre", (-0.8, 0.0, 0.95))
    new = with_parts(veh, parts)
    assert len(new.components) == len(veh.components) + 5
    assert new.content_hash != veh.content_hash and new.instance.seed == 3
    assert with_parts(veh, parts).content_hash == new.content_hash
    with pytest.raises(InputError, match="already has component"):
        with_parts(new, dc_motor("blower", (0, 0, 0)))
    with pytest.raises(InputError, match="leaves no bore"):
        dc_motor("flap", (0, 0, 0), diameter_m=0.01, magnet_thickness_m=0.006)
    with pytest.raises(InputError, match="inner_d_m"):
        magnetic_mount_ring(inner_d_m=0.05)
    assert isinstance(steel_plate(), PhoneAccessory)
