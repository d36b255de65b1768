"""Calibrate the steel remanence distribution to the dashboard hard iron of real cars (JSON on stdout).

The horizontal hard iron |c_h| a navigation IMU taped to the middle of the dashboard sees
is linear in the parts' remanence: ``b = b_type + S J`` with ``S`` the field at the
dashboard mount per tesla of each part's polarization (the part columns of the one solve
per preset, :meth:`vehiclemag.field.solver.VehicleSolution.part_columns`). For each
``car_log_sigma`` of a grid, ``n_cars`` cars per preset are drawn and ``sigma_T`` is the
weighted least-squares fit (in log) of the simulated quartiles and median of |b_h| to the real
ones, the median weighted twice (the distribution family cannot follow the real one's short
lower and long upper quartile at once, and the median is the headline figure); the pair with
the smallest misfit wins; ``default_model`` is the same statistic for the
:class:`~vehiclemag.vehicle.remanence.RemanenceModel` defaults the presets' cars are drawn from,
which need not be the fit's last digits. The real values are read at run time from the
circle survey (``centre_uT`` of every car in ``--survey``; never stored in the project).

    PYTHONPATH=src python benchmarks/calibrate_remanence.py \
        --survey ../shared/realdata/car-dashboard-imu/circle-survey.csv [--n-cars 1000]
"""

from __future__ import annotations

import argparse
import csv
import json
import time
from pathlib import Path

import numpy as np


def survey_centres_uT(path: Path) -> np.ndarray:
    with open(path, newline="") as fh:
        return np.array([float(r["centre_uT"]) for r in csv.DictReader(fh) if r.get("centre_uT")])


def dashboard_sensitivity(name: str, mount: str):
    """(parts, S (3, P, 3) [T per T], b_type (3,) [T]) at the preset's mount."""
    from vehiclemag.field.response import response_from_solution, vehicle_solution
    from vehiclemag.field.operator import field_of
    from vehiclemag.vehicle.description import resolve_vehicle

    veh = resolve_vehicle(name, instance=None)
    sol = vehicle_solution(veh)
    pt = veh.mount(mount).position_body_m[None]
    S = field_of(pt, sol.model, sol.discretization.near_ratio, sol.x[:, sol.n_base_columns:])[0]
    b0 = response_from_solution(veh, sol, pt).hard_iron_T[0]
    return sol.remanence_parts, S.reshape(3, -1, 3), b0


def default_cars(names) -> dict:
    """|b| [uT] at every mount of each preset: the type and car 0 (the preset's default)."""
    from vehiclemag.field.response import response_from_solution, vehicle_solution
    from vehiclemag.vehicle.description import PRESET_DEFAULT_INSTANCE, resolve_vehicle

    out = {}
    for name in names:
        veh = resolve_vehicle(name, instance=None)
        sol = vehicle_solution(veh)
        pts = [m.position_body_m for m in veh.mounts.values()]
        row = {}
        for label, seed in (("type", None), (f"car_{PRESET_DEFAULT_INSTANCE}", PRESET_DEFAULT_INSTANCE)):
            b = response_from_solution(veh.with_instance(seed), sol, pts).hard_iron_T
            row[label] = {m: round(float(np.linalg.norm(b[i])) * 1e6, 1) for i, m in enumerate(veh.mounts)}
            if "dashboard" in veh.mounts:
                i = list(veh.mounts).index("dashboard")
                row[label]["dashboard_horizontal"] = round(float(np.hypot(b[i, 0], b[i, 1])) * 1e6, 1)
        out[name] = row
    return out


def hard_iron_h_uT(S, b0, parts, model, seeds) -> np.ndarray:
    from vehiclemag.vehicle.remanence import draw

    out = []
    for seed in seeds:
        J = draw(parts, model, int(seed))
        b = b0 + np.einsum("ipa,pa->i", S, J)
        out.append(np.hypot(b[0], b[1]) * 1e6)
    return np.array(out)


#: weights of the lower quartile, the median and the upper quartile in the fit
WEIGHTS = (1.0, 2.0, 1.0)


def quartiles(v) -> np.ndarray:
    return np.percentile(v, [25, 50, 75])


def main(argv=None) -> int:
    from vehiclemag.vehicle.remanence import RemanenceModel

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--survey", required=True, help="circle-survey.csv (car-dashboard-imu layout)")
    ap.add_argument("--presets", default="hatchback,sedan,ev")
    ap.add_argument("--mount", default="dashboard")
    ap.add_argument("--n-cars", type=int, default=1000, help="cars drawn per preset and grid point")
    args = ap.parse_args(argv)
    survey = Path(args.survey)
    if not survey.is_file():
        print(json.dumps({"skipped": f"{survey} not found"}))
        return 0
    real = survey_centres_uT(survey)
    q_real = quartiles(real)
    t0 = time.perf_counter()
    presets = [dashboard_sensitivity(n, args.mount) for n in args.presets.split(",")]
    t_solve = time.perf_counter() - t0
    seeds = np.arange(args.n_cars)
    best = None
    grid = []
    for tau in np.round(np.arange(0.0, 1.01, 0.1), 2):
        # the shape of the distribution is set by tau; sigma scales it (up to the type's own b):
        # two passes, the second from the first's scale
        sigma = 0.05
        for _ in range(3):
            model = RemanenceModel(sigma_T=sigma, car_log_sigma=float(tau))
            sim = np.concatenate([hard_iron_h_uT(S, b0, parts, model, seeds) for parts, S, b0 in presets])
            sigma *= float(np.exp(np.average(np.log(q_real) - np.log(quartiles(sim)), weights=WEIGHTS)))
        model = RemanenceModel(sigma_T=sigma, car_log_sigma=float(tau))
        sim = np.concatenate([hard_iron_h_uT(S, b0, parts, model, seeds) for parts, S, b0 in presets])
        q = quartiles(sim)
        misfit = float(np.sqrt(np.average((np.log(q) - np.log(q_real)) ** 2, weights=WEIGHTS)))
        row = {"car_log_sigma": float(tau), "sigma_T": round(sigma, 5), "q1_uT": round(q[0], 2),
               "median_uT": round(q[1], 2), "q3_uT": round(q[2], 2), "log_misfit": round(misfit, 4)}
        grid.append(row)
        if best is None or misfit < best["log_misfit"]:
            best = row
    default = RemanenceModel()  # what the presets' cars are drawn from, beside the fit
    q = quartiles(np.concatenate([hard_iron_h_uT(S, b0, parts, default, seeds) for parts, S, b0 in presets]))
    default_row = {"car_log_sigma": default.car_log_sigma, "sigma_T": default.sigma_T, "q1_uT": round(q[0], 2),
                   "median_uT": round(q[1], 2), "q3_uT": round(q[2], 2)}
    out = {"survey": {"n": int(len(real)), "q1_uT": round(q_real[0], 2), "median_uT": round(q_real[1], 2),
                      "q3_uT": round(q_real[2], 2)},
           "presets": args.presets.split(","), "mount": args.mount, "n_cars_per_preset": args.n_cars,
           "type_hard_iron_h_uT": {n: round(float(np.hypot(*p[2][:2]) * 1e6), 2)
                                   for n, p in zip(args.presets.split(","), presets)},
           "solutions_s": round(t_solve, 1), "grid": grid, "best": best, "default_model": default_row,
           "default_cars_uT": default_cars(args.presets.split(","))}
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
