"""Simulated drives for the demo and the experiments (the chain of ``vehiclemag drive``).

``trajectory(scenario, duration_s, rate_hz, seed)`` runs SUMO once (routes extended past
their end); ``simulate_log(...)`` puts a phone on a mount of a vehicle (or at any point,
through ``point_body_m``) and returns the :class:`~vehiclemag.sensing.sensor_log.SensorLog`,
with the vehicle's own traffic model and current model unless told otherwise.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from vehiclemag.vehicle.description import MountPoint


def trajectory(scenario, *, duration_s: float, rate_hz: float, seed: int):
    from vehiclemag.drive import scenarios, sumo
    from vehiclemag.drive.resample import drive_trajectory

    sc = scenarios.get(scenario) if isinstance(scenario, str) else scenario
    return drive_trajectory(sc, duration_s=duration_s, rate_hz=rate_hz, seed=seed,
                            options=sumo.SumoOptions(on_route_end=sumo.RouteEnd.EXTEND))


def with_point(vehicle, name: str, point_body_m):
    """``vehicle`` with one more mount point (same content hash: the field solution is shared)."""
    mounts = dict(vehicle.mounts)
    mounts[name] = MountPoint(name, np.asarray(point_body_m, float), "grid point")
    return replace(vehicle, mounts=mounts)


def traffic_model(vehicle):
    from vehiclemag.sensing.disturbances import TrafficModel
    from vehiclemag.field.response import vehicle_solution

    return TrafficModel.from_solution(vehicle_solution(vehicle))


def simulate_log(vehicle, mount, traj, sensor, seed: int, *, response=None, traffic=None, currents=None,
                 earth_field=None):
    """The phone's log. ``traffic``: a TrafficModel, or None for no traffic field; ``currents``: a
    CurrentModel (default :data:`vehiclemag.sensing.disturbances.DEFAULT_CURRENTS`)."""
    from vehiclemag.sensing.disturbances import DEFAULT_CURRENTS
    from vehiclemag.field.response import mount_response
    from vehiclemag.vehicle.mount import resolve_mount
    from vehiclemag.sensing.simulate import SimulationOptions, simulate

    mount = resolve_mount(mount)
    if response is None and vehicle is not None:
        response = mount_response(vehicle, [mount.position_body_m(vehicle)])
    opts = SimulationOptions(currents=currents or DEFAULT_CURRENTS, traffic=traffic)
    return simulate(vehicle, mount, traj, sensor, seed, response=response, options=opts, earth_field=earth_field)


def slice_log(log, t_start_s: float, t_end_s: float):
    """The part of ``log`` with reported times in [t_start_s, t_end_s) on every stream (truth with mag)."""
    from vehiclemag.sensing.sensor_log import SensorLog, Stream

    def cut(s, mask):
        return Stream(s.name, {k: np.asarray(v)[mask] for k, v in s.columns.items()}, s.labels)

    mm = (log.mag.t_s >= t_start_s) & (log.mag.t_s < t_end_s)
    kw = {"mag": cut(log.mag, mm)}
    for name in ("acc", "gyro", "gnss"):
        s = getattr(log, name)
        if s is not None:
            kw[name] = cut(s, (s.t_s >= t_start_s) & (s.t_s < t_end_s))
    if log.truth is not None:
        kw["truth"] = cut(log.truth, mm)
    return SensorLog(constants=dict(log.constants), metadata=log.metadata, **kw)
