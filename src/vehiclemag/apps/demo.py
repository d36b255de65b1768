"""The main job on built-in defaults: simulate a drive, run every calibrator, evaluate, report.

``run_demo(out)``: the default vehicle and mount (:mod:`vehiclemag.drive.defaults`), the
``calibration_town`` scenario (calibration loops, then town driving), the AK09916
smartphone magnetometer suite, traffic and switching 12 V loads. It writes to ``out``:

* ``log.parquet`` -- the phone's sensor log with every truth column;
* ``evaluation.csv`` / ``evaluation.json`` -- one row per method: status, heading RMSE /
  p95 / max [deg], hard/soft-iron errors [µT], CRLB and ratio (the JSON is
  :meth:`vehiclemag.evaluation.evaluate.Evaluation.as_dict` plus details and the configuration);
* ``figures/heading_error.png`` -- heading error over time per method (each method's
  calibration applied to the whole drive; the dashed line is the train/test cut; the
  online estimator is left out: its causal estimate changes sample by sample and
  evaluation does not expose its per-sample headings);
* ``figures/field_clouds.png`` -- raw vs corrected field in each method's plane;
* ``figures/route_error.png`` -- the route coloured by the best batch method's |heading error|.
"""

from __future__ import annotations

import json
import sys
import threading
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from vehiclemag.drive import defaults
from vehiclemag.apps.experiments.runner import write_table

DEMO_DURATION_S = 300.0


class Step:
    """One step of the main job on stderr: a live elapsed-time line on a terminal, start/end lines otherwise."""

    def __init__(self, label: str, *, quiet: bool = False):
        self.label, self.quiet = label, quiet
        self._stop = threading.Event()
        self._tty = sys.stderr.isatty()

    def _tick(self):
        while not self._stop.wait(0.5):
            sys.stderr.write(f"\r  {self.label} ... {time.perf_counter() - self.t0:4.0f} s")
            sys.stderr.flush()

    def __enter__(self):
        self.t0 = time.perf_counter()
        if not self.quiet:
            sys.stderr.write(f"  {self.label} ..." + ("" if self._tty else "\n"))
            sys.stderr.flush()
            if self._tty:
                self._thread = threading.Thread(target=self._tick, daemon=True)
                self._thread.start()
        return self

    def __exit__(self, *exc):
        self.seconds = time.perf_counter() - self.t0
        self._stop.set()
        if not self.quiet:
            if self._tty:
                self._thread.join()
            end = "\r" if self._tty else ""
            sys.stderr.write(f"{end}  {self.label} ... {self.seconds:.1f} s{' ' * 8}\n")
            sys.stderr.flush()
        return False


@dataclass
class DemoResult:
    out: Path
    evaluation: object
    rows: list
    files: dict
    seconds: dict


def heading_series(log, evaluation, *, tau_s: float = 5.0) -> dict:
    """Per usable batch method: heading error [deg] at every magnetometer sample of ``log``.

    Mirrors the heading path of :func:`vehiclemag.evaluation.evaluate.evaluate_log` (accelerometer tilt
    with GNSS/gyro accelerations removed, the 2D results' vertical axis completed) on the whole
    log, for plotting; evaluation.py does not expose per-sample headings.
    """
    from vehiclemag.evaluation.evaluate import complete_vertical, gravity_for
    from vehiclemag.frames import wrap_pi
    from vehiclemag.estimation.heading import heading_from_field

    data = log.to_calibration_data(drop_saturated=False)
    R_bp = np.asarray(log.constants["R_body_from_phone"], float)
    g = gravity_for(data, R_bp, tilt="accelerometer", tau_s=tau_s)
    train_mask = data.t_s < evaluation.t_split_s
    train = data.slice(train_mask)
    decl = float(data.declination_rad or 0.0)
    truth = np.asarray(log.truth["heading_rad"], float)
    out = {}
    for name, m in evaluation.methods.items():
        res = m.result
        if name == "online" or res is None or not res.usable:
            continue
        res = complete_vertical(res, train, None if g is None else g[train_mask])
        b = res.apply(data.b_T)
        if res.output_frame == "body_level":
            u = res.params.get("R_body_from_sensor_est")
            gg = None if g is None or u is None else g @ np.asarray(u).T
            psi = heading_from_field(b, gravity_dir_sensor=gg, declination_rad=decl)
        else:
            psi = heading_from_field(b, R_body_from_sensor=R_bp, gravity_dir_sensor=g, declination_rad=decl)
        out[name] = np.degrees(wrap_pi(psi - truth))
    return out


def corrected_planes(log, evaluation) -> tuple[np.ndarray, dict, tuple]:
    """Raw readings in the default plane and each usable method's corrected field in its plane [µT]."""
    from vehiclemag.estimation.calibration.diagnostics import plane_axes_from_spread

    b = np.asarray(log.mag["b_T"], float)
    axes = plane_axes_from_spread(b)
    out = {}
    for name, m in evaluation.methods.items():
        res = m.result
        if res is None or not res.usable:
            continue
        ax = tuple(res.params.get("plane_axes", axes if res.output_frame == "sensor" else (0, 1)))
        out[name] = res.apply(b)[:, list(ax)] / 1e-6
    return b[:, list(axes)] / 1e-6, out, axes


def evaluation_rows(evaluation) -> list[dict]:
    d = evaluation.as_dict()
    return [{"method": n, **m} for n, m in d["methods"].items()]


def format_table(evaluation) -> str:
    return evaluation.table()


def run_demo(out="vehiclemag-demo", *, vehicle=defaults.DEFAULT_VEHICLE, mount=defaults.DEFAULT_MOUNT,
             scenario=defaults.DEFAULT_SCENARIO, sensor=defaults.DEFAULT_SENSOR,
             duration_s: float = DEMO_DURATION_S, rate_hz: float = defaults.DEFAULT_RATE_HZ, seed: int = 1,
             train_fraction: float = 0.3, traffic: bool = True, quiet: bool = False) -> DemoResult:
    from vehiclemag.apps import plotting
    from vehiclemag.chain import DriveChain
    from vehiclemag.evaluation.evaluate import evaluate_log

    out = Path(out)
    (out / "figures").mkdir(parents=True, exist_ok=True)
    secs = {}
    chain = DriveChain(vehicle=vehicle, mount=mount, scenario=scenario, sensor=sensor, duration_s=duration_s,
                       rate_hz=rate_hz, seed=seed, traffic=traffic)
    veh, m, suite = chain.vehicle, chain.mount, chain.sensor
    with Step(f"vehicle field at the {m.name} mount of {veh.name} (solved once, then cached)", quiet=quiet) as s:
        response = chain.response()
        chain = replace(chain, traffic=chain.traffic_model() or False)
    secs["field"] = s.seconds
    with Step(f"SUMO drive: {scenario}, {duration_s:g} s at {rate_hz:g} Hz", quiet=quiet) as s:
        traj = chain.trajectory()
    secs["drive"] = s.seconds
    with Step(f"sensors: {suite.name} suite, traffic {'on' if traffic else 'off'}", quiet=quiet) as s:
        log = chain.run(trajectory=traj, response=response).log
        log_path = log.save_parquet(out / "log.parquet")
    secs["simulate"] = s.seconds
    with Step("calibrate every method on the first "
              f"{train_fraction:.0%}, score on the rest", quiet=quiet) as s:
        ev = evaluate_log(log, methods="all", train_fraction=train_fraction)
    secs["evaluate"] = s.seconds
    with Step("tables and figures", quiet=quiet) as s:
        rows = evaluation_rows(ev)
        csv_path, _ = write_table(rows, out, "evaluation")
        (out / "evaluation.parquet").unlink(missing_ok=True)
        config = {"vehicle": veh.name, "mount": m.as_dict(), "scenario": scenario, "sensor": suite.name,
                  "duration_s": duration_s, "rate_hz": rate_hz, "seed": seed, "train_fraction": train_fraction,
                  "traffic": traffic, "log": str(log_path)}
        doc = dict(ev.as_dict(details=True), config=config, versions=log.metadata.get("versions", {}))
        json_path = out / "evaluation.json"
        json_path.write_text(json.dumps(doc, indent=2) + "\n")
        t = np.asarray(log.truth["t_true_s"], float)
        errs = heading_series(log, ev)
        figs = {"heading_error": plotting.heading_error_over_time(
            out / "figures" / "heading_error.png", t, errs, test_start_s=ev.t_split_s,
            title=f"heading error, {veh.name} / {m.name} / {suite.name} (calibrated left of the dashed line)")}
        raw, corr, _ = corrected_planes(log, ev)
        bh = ev.methods and log.metadata["earth_field"]["total_T"] * np.cos(log.metadata["earth_field"]["inclination_rad"])
        figs["field_clouds"] = plotting.field_clouds(out / "figures" / "field_clouds.png", raw, corr,
                                                     radius_uT=float(bh) / 1e-6,
                                                     title="raw and corrected field (dashed: horizontal IGRF field)")
        scored = [(ev.methods[n].heading_rmse_rad, n) for n in errs if ev.methods[n].heading_rmse_rad is not None]
        best = min(scored)[1] if scored else None  # the best batch method (the plot needs per-sample headings)
        if best is not None:
            figs["route_error"] = plotting.route_coloured(
                out / "figures" / "route_error.png", traj.x_m, traj.y_m, np.abs(errs[best]),
                title=f"route coloured by |heading error| of the best method ({best})")
    secs["report"] = s.seconds
    files = {"log": log_path, "table_csv": csv_path, "table_json": json_path, **figs}
    return DemoResult(out, ev, rows, files, secs)
