"""The main job on built-in defaults: simulate a drive, run every calibrator, evaluate, report.

``run_demo(out)``: the default vehicle and mount (:mod:`vehiclemag.drive.defaults`), the
``calibration_town`` scenario (calibration loops, then town driving), the AK09916
smartphone magnetometer suite, traffic and switching 12 V loads. It writes to ``out``:

* ``log.parquet`` -- the phone's sensor log with every truth column;
* ``evaluation.csv`` / ``evaluation.json`` -- one row per method: status, heading RMSE /
  p95 / max [deg], hard/soft-iron errors [µT], CRLB and ratio (the JSON is
  :meth:`vehiclemag.evaluation.evaluate.Evaluation.as_dict` plus details and the configuration);
* ``figures/heading_error.png`` -- heading error over time per method: the per-sample
  headings the evaluation scored (:attr:`vehiclemag.evaluation.MethodEvaluation.headings`,
  the online estimator's causal ones included), the training part in-sample left of the
  dashed cut; each panel's test RMS is the table's ``heading_rmse_deg`` and its y range
  that of the test part;
* ``figures/field_clouds.png`` -- raw vs corrected field in each method's plane;
* ``figures/route_error.png`` -- the route coloured by the |heading error| of the table's
  best method, from the same headings.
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


def heading_panels(evaluation) -> dict[str, dict]:
    """What ``heading_error.png`` draws, per method with scored headings: ``t_s``, ``error_deg``
    and ``test`` (per sample, from :attr:`~vehiclemag.evaluation.MethodEvaluation.headings`),
    ``rms_deg`` (over the test part: the table's ``heading_rmse_deg``, or for a causal
    estimator whose final result was refused its causal RMS, ``causal_heading_rmse_deg`` of
    the details) and the panel's ``label``."""
    out = {}
    for name, m in evaluation.methods.items():
        h = m.headings
        if h is None:
            continue
        rms = h.rms_deg("test")
        note = "" if m.heading_rmse_rad is not None else f"; {m.status}, causal estimates" if h.causal else ""
        label = f"{name}  (test RMS {rms:.2f}°{note})" if rms is not None else f"{name}  (no test sample scored)"
        out[name] = {"t_s": h.t_s, "error_deg": np.degrees(h.error_rad), "test": h.test, "rms_deg": rms,
                     "label": label}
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
        ax = res.plane_axes or (axes if res.output_frame == "sensor" else (0, 1))
        out[name] = res.apply(b)[:, list(ax)] / 1e-6
    return b[:, list(axes)] / 1e-6, out, axes


def evaluation_rows(evaluation) -> list[dict]:
    d = evaluation.as_dict()
    return [{"method": n, **m} for n, m in d["methods"].items()]


def format_table(evaluation) -> str:
    return evaluation.table()


def write_figures(figures_dir, log, evaluation, route_x_m, route_y_m, *, title: str) -> dict:
    """The demo's three figures from one evaluation -> {name: path}. ``route_x_m``,
    ``route_y_m``: the route at every magnetometer sample of ``log`` (the trajectory)."""
    from vehiclemag.apps import plotting

    figures_dir = Path(figures_dir)
    panels = heading_panels(evaluation)
    figs = {"heading_error": plotting.heading_error_over_time(
        figures_dir / "heading_error.png", {n: (p["t_s"], p["error_deg"]) for n, p in panels.items()},
        labels={n: p["label"] for n, p in panels.items()}, scale_rows={n: p["test"] for n, p in panels.items()},
        test_start_s=evaluation.t_split_s,
        title=f"{title} (calibrated left of the dashed line)")}
    raw, corr, _ = corrected_planes(log, evaluation)
    ef = log.metadata["earth_field"]
    bh = ef["total_T"] * np.cos(ef["inclination_rad"])
    figs["field_clouds"] = plotting.field_clouds(figures_dir / "field_clouds.png", raw, corr,
                                                 radius_uT=float(bh) / 1e-6,
                                                 title="raw and corrected field (dashed: horizontal IGRF field)")
    best = evaluation.best()
    if best is not None:
        h = evaluation.methods[best].headings
        figs["route_error"] = plotting.route_coloured(
            figures_dir / "route_error.png", np.asarray(route_x_m)[h.sample], np.asarray(route_y_m)[h.sample],
            np.degrees(np.abs(h.error_rad)),
            title=f"route coloured by |heading error| of the best method ({best}, both parts)")
    return figs


def run_demo(out="vehiclemag-demo", *, vehicle=defaults.DEFAULT_VEHICLE, mount=defaults.DEFAULT_MOUNT,
             scenario=defaults.DEFAULT_SCENARIO, sensor=defaults.DEFAULT_SENSOR,
             duration_s: float = DEMO_DURATION_S, rate_hz: float = defaults.DEFAULT_RATE_HZ, seed: int = 1,
             train_fraction: float = 0.3, traffic: bool = True, quiet: bool = False) -> DemoResult:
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
        figs = write_figures(out / "figures", log, ev, traj.x_m, traj.y_m,
                             title=f"heading error, {veh.name} / {m.name} / {suite.name}")
    secs["report"] = s.seconds
    files = {"log": log_path, "table_csv": csv_path, "table_json": json_path, **figs}
    return DemoResult(out, ev, rows, files, secs)
