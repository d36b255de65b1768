"""``vehiclemag drive``: SUMO drive + vehicle + mount + sensors -> a sensor log (Parquet)."""

from __future__ import annotations

import numpy as np

from vehiclemag.drive import defaults
from vehiclemag.apps.commands._output import add_json_flag, print_json
from vehiclemag.errors import InputError
from vehiclemag.vehicle.description import PRESET_DEFAULT, vehicle_seed


def register(sub) -> None:
    p = sub.add_parser("drive", help="simulate a drive and write the phone's sensor log (Parquet)")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--scenario", metavar="NAME", help=f"a shipped scenario (default {defaults.DEFAULT_SCENARIO})")
    src.add_argument("--net", metavar="FILE", help="any SUMO .net.xml")
    p.add_argument("--routes", metavar="FILE", nargs="+", default=[], help="route files for --net")
    p.add_argument("--ego", metavar="ID", help="ego vehicle id in --routes")
    p.add_argument("--anchor", metavar=("LON", "LAT"), nargs=2, type=float,
                   help="lon/lat [deg] of the origin of a --net without projection")
    p.add_argument("--vehicle", metavar="V", default=defaults.DEFAULT_VEHICLE,
                   help=f"preset or TOML file (default {defaults.DEFAULT_VEHICLE}); 'none' for free space")
    p.add_argument("--vehicle-seed", metavar="K", type=vehicle_seed, default=PRESET_DEFAULT,
                   help="car K of the vehicle type: the remanence drawn for its steel (docs/remanence.md), or "
                        "'type' for none; default car 0 of a preset, else the file's [remanence].instance or the type")
    p.add_argument("--mount", metavar="M", default=defaults.DEFAULT_MOUNT,
                   help=f"mount preset or POINT:ORIENTATION (default {defaults.DEFAULT_MOUNT}; see `vehiclemag mounts`)")
    p.add_argument("--sensor", metavar="NAME", default=defaults.DEFAULT_SENSOR,
                   help=f"sensor preset (default {defaults.DEFAULT_SENSOR}; see `vehiclemag sensors`)")
    p.add_argument("--duration", metavar="S", type=float, required=True, help="drive length [s]")
    p.add_argument("--rate", metavar="HZ", type=float, default=defaults.DEFAULT_RATE_HZ,
                   help=f"mag/acc/gyro rate [Hz] (default {defaults.DEFAULT_RATE_HZ:g})")
    p.add_argument("--seed", metavar="K", type=int, required=True, help="seed of SUMO, routing and the sensors")
    p.add_argument("--currents", metavar="MODEL", default="default", choices=("default", "steady", "toggling"),
                   help="12 V load process: default (rare steps of a few A), steady, toggling (full feeds on/off)")
    p.add_argument("--no-traffic", action="store_true", help="leave out the neighbours' dipole fields")
    p.add_argument("--traffic-vehicle", metavar="V",
                   help="vehicle model for the neighbours' moments (default: the ego's vehicle)")
    p.add_argument("--out", metavar="LOG.parquet", required=True)
    p.add_argument("--csv", metavar="LOG.csv", help="also export the log as CSV (+ .json metadata)")
    add_json_flag(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from vehiclemag.drive import scenarios, sumo
    from vehiclemag.sensing.disturbances import TrafficModel, resolve_currents
    from vehiclemag.field.response import mount_response, vehicle_solution
    from vehiclemag.vehicle.mount import resolve_mount
    from vehiclemag.drive.resample import drive_trajectory
    from vehiclemag.sensing.sensors import resolve_suite
    from vehiclemag.sensing.simulate import SimulationOptions, simulate
    from vehiclemag.vehicle.description import resolve_vehicle

    if args.net:
        sc = scenarios.from_files(args.net, args.routes, ego_id=args.ego, anchor=args.anchor)
    else:
        if args.routes or args.anchor or args.ego:
            raise InputError("--routes/--anchor/--ego go with --net, not with --scenario")
        sc = scenarios.get(args.scenario or defaults.DEFAULT_SCENARIO)
    suite = resolve_suite(args.sensor)  # check the cheap inputs before driving
    mount = resolve_mount(args.mount)
    vehicle = None if args.vehicle.lower() == "none" else resolve_vehicle(
        args.vehicle, args.vehicle_seed)
    if vehicle is not None:
        vehicle.mount(mount.point)
    options = sumo.SumoOptions(on_route_end=sumo.RouteEnd.EXTEND)
    traj = drive_trajectory(sc, duration_s=args.duration, rate_hz=args.rate, seed=args.seed, options=options)
    response, traffic = None, None
    if vehicle is not None:
        response = mount_response(vehicle, [mount.position_body_m(vehicle)])
    if not args.no_traffic and (vehicle is not None or args.traffic_vehicle):
        tv = resolve_vehicle(args.traffic_vehicle) if args.traffic_vehicle else vehicle
        traffic = TrafficModel.from_solution(vehicle_solution(tv))
    log = simulate(vehicle, mount, traj, suite, args.seed, response=response,
                   options=SimulationOptions(currents=resolve_currents(args.currents), traffic=traffic))
    path = log.save_parquet(args.out)
    if args.csv:
        log.save_csv(args.csv)
    s = log.summary()
    c = log.constants
    tb = np.linalg.norm(log.truth["b_traffic_phone_T"], axis=1)
    summary = dict(
        s, out=str(path), scenario=sc.name, vehicle=None if vehicle is None else vehicle.name, mount=mount.name,
        sensor=suite.name, rate_hz=args.rate, seed=args.seed, distance_m=traj.summary()["distance_m"],
        hard_iron_body_uT=(c["hard_iron_body_T"] * 1e6).tolist(),
        hard_iron_body_norm_uT=float(np.linalg.norm(c["hard_iron_body_T"]) * 1e6),
        soft_iron_body=c["soft_iron_body"].tolist(), soft_iron_eff=c["soft_iron_eff"].tolist(),
        traffic_max_uT=float(tb.max() * 1e6) if len(tb) else 0.0,
    )
    if args.json:
        print_json(summary)
        return 0
    print(f"wrote {path}: {s['mag_samples']} samples at {args.rate:g} Hz ({s['duration_s']:.0f} s, "
          f"{summary['distance_m'] / 1000:.2f} km), {summary['vehicle'] or 'free space'} / {mount.name} / {suite.name}")
    print(f"  at the mount (body frame): |b| = {summary['hard_iron_body_norm_uT']:.1f} uT, W = "
          + np.array2string(c["soft_iron_body"], precision=3, suppress_small=True).replace("\n", ""))
    print(f"  raw |B| {s['mag_norm_min_uT']:.1f} .. {s['mag_norm_max_uT']:.1f} uT; axis min "
          f"{np.round(s['mag_axis_min_uT'], 1).tolist()} max {np.round(s['mag_axis_max_uT'], 1).tolist()} uT")
    print(f"  saturated samples: mag {s['mag_saturated_samples']}, acc {s.get('acc_saturated_samples', 0)}, "
          f"gyro {s.get('gyro_saturated_samples', 0)}; traffic up to {summary['traffic_max_uT']:.2f} uT")
    print(f"  GNSS: {s.get('gnss_fixes', 0)}/{s.get('gnss_samples', 0)} fixes, {s.get('gnss_outages', 0)} outages "
          f"({s.get('gnss_outage_s', 0.0):.0f} s)")
    return 0
