"""Heading error against traffic, EV traction current and switched 12 V loads; what the online estimator recovers.

This is the experiment named ``disturbances`` in its TOML; the disturbance models it varies are
:mod:`vehiclemag.sensing.disturbances`.

One factor at a time, on one drive per vehicle (``scenario``, ``duration_s``, ``sensor``),
each run with every other source off (no traffic, no current in any circuit) so that
each curve shows one cause:

* ``traffic``: the neighbours' dipole fields (:mod:`vehiclemag.sensing.disturbances`) with their
  moments scaled by each level of ``traffic_levels`` (0 = none, 1 = the vehicle model's
  own moment). The SUMO demand of a scenario is fixed, so the level stands in for denser
  or heavier traffic (a bus is ~8 cars).
* ``traction``: the ``hv_dc`` circuits carry the traction current of
  :class:`~vehiclemag.sensing.disturbances.Traction` times each level of ``traction_levels``
  (vehicles without an ``hv_dc`` circuit are skipped for this factor).
* ``loads_12v``: every ``dc_12v`` circuit but the starter and the alternator switches on and off
  (:class:`~vehiclemag.sensing.disturbances.Switching`, seeded) at each multiple of its nominal
  current in ``load_levels``.

Every method in ``methods`` is calibrated on the first ``train_fraction`` and scored on
the rest (:func:`vehiclemag.evaluation.evaluate.evaluate_log`). "Recovered" compares the online
estimator, which keeps adapting during the scored part, with the best batch method:
``recovered_deg = best batch RMSE − online RMSE`` (positive: the online estimator does better).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from vehiclemag.chain import DriveChain
from vehiclemag.sensing.disturbances import Constant, CurrentModel, Powertrain, Switching, Traction
from vehiclemag.evaluation.evaluate import DEFAULT_METHODS, METHODS
from vehiclemag.apps.experiments._progress import parallel_map
from vehiclemag.apps.experiments.config import Param, all_of, fraction, non_empty, non_negative, one_of, positive
from vehiclemag.apps.experiments.runner import Output, markdown_table

PARAMETERS = (
    Param("vehicles", "list[str]", ["hatchback", "ev"], "presets or TOML paths", non_empty),
    Param("mount", "str", "dashboard", "mount preset"),
    Param("scenario", "str", "calibration_town", "scenario of the drive"),
    Param("duration_s", "float", 360.0, "drive length [s]", positive),
    Param("rate_hz", "float", 20.0, "sensor rate [Hz]", positive),
    Param("sensor", "str", "AK09916", "sensor suite"),
    Param("train_fraction", "float", 0.3, "calibration share", fraction),
    Param("methods", "list[str]", list(DEFAULT_METHODS), "calibrators (include online for the recovery)",
          all_of(non_empty, one_of(*METHODS))),
    Param("traffic_levels", "list[float]", [0.0, 1.0, 3.0, 10.0], "scales of the neighbours' moments",
          all_of(non_empty, non_negative)),
    Param("traction_levels", "list[float]", [0.0, 0.5, 1.0, 2.0], "scales of the EV traction current",
          all_of(non_empty, non_negative)),
    Param("load_levels", "list[float]", [0.0, 1.0, 2.0, 4.0], "multiples of the 12 V loads' nominal currents",
          all_of(non_empty, non_negative)),
)

OFF = Constant(0.0)


@dataclass(frozen=True)
class ScaledTraction:
    """The traction current times ``scale``."""

    scale: float = 1.0
    powertrain: Powertrain = field(default_factory=Powertrain)

    def currents(self, rng, traj, nominal_A: float) -> np.ndarray:
        return self.scale * Traction(self.powertrain).currents(rng, traj, nominal_A)


@dataclass(frozen=True)
class ScaledSwitching:
    """A switching load (on ~60 s, off ~30 s) at ``scale`` times its nominal current."""

    scale: float = 1.0
    mean_on_s: float = 60.0
    mean_off_s: float = 30.0

    def currents(self, rng, traj, nominal_A: float) -> np.ndarray:
        return Switching(self.mean_on_s, self.mean_off_s).currents(rng, traj, self.scale * nominal_A)


def current_model(factor: str, level: float) -> CurrentModel:
    """Every circuit off except the factor's."""
    by_kind = {"dc_12v": OFF, "hv_dc": OFF}
    if factor == "traction":
        by_kind["hv_dc"] = ScaledTraction(level)
    elif factor == "loads_12v":
        by_kind["dc_12v"] = ScaledSwitching(level)
    # the starter is off while driving and the alternator's steady charge is a constant offset the
    # calibration absorbs: both off, so that the 12 V factor is the switching loads alone
    return CurrentModel(by_kind=by_kind, by_name={"starter": OFF, "alternator": OFF}, default=OFF)


_SHARED: dict = {}


def _run_one(task):
    vi, factor, level = task
    sh = _SHARED
    chain, resp = sh["chains"][vi], sh["responses"][vi]
    traffic = False
    if factor == "traffic" and level > 0:
        tm = sh["traffic"][vi]
        traffic = replace(tm, remanent_Am2=tm.remanent_Am2 * level, induced_Am2_per_T=tm.induced_Am2_per_T * level)
    drive = replace(chain, traffic=traffic, currents=current_model(factor, level)).run(
        trajectory=sh["traj"], response=resp,
        evaluate={"methods": sh["methods"], "train_fraction": sh["train_fraction"]})
    log, ev = drive.log, drive.evaluation
    tr = log.truth
    dist = np.linalg.norm(np.asarray(tr["b_traffic_phone_T"]), axis=1)
    cur = np.asarray(tr["currents_A"]) @ np.asarray(log.constants["circuits_eff_T_per_A"]) \
        if "currents_A" in tr else np.zeros((len(dist), 3))
    disturbance = np.linalg.norm(cur, axis=1) + dist  # |field of the factor| at the phone (upper bound) [T]
    rows = []
    base = {"vehicle": chain.vehicle.name, "factor": factor, "level": level,
            "disturbance_rms_uT": float(np.sqrt(np.mean(disturbance**2)) / 1e-6),
            "disturbance_max_uT": float(disturbance.max() / 1e-6)}
    for name, m in ev.as_dict()["methods"].items():
        rows.append(dict(base, method=name, **{k: (np.nan if v is None else v) for k, v in m.items()}))
    return rows


def run(p: dict, ctx) -> Output:
    from vehiclemag.apps import plotting

    chains = [DriveChain(vehicle=v, mount=p["mount"], scenario=p["scenario"], sensor=p["sensor"],
                         duration_s=p["duration_s"], rate_hz=p["rate_hz"], seed=ctx.seed) for v in p["vehicles"]]
    vehicles = [c.vehicle for c in chains]
    mount = chains[0].mount
    traj = chains[0].trajectory()  # one SUMO drive shared by every vehicle (same scenario and seed)
    _SHARED.update(chains=chains, responses=[c.response() for c in chains], traj=traj, methods=p["methods"],
                   train_fraction=p["train_fraction"], traffic=[c.traffic_model() for c in chains])
    factors = {"traffic": p["traffic_levels"], "traction": p["traction_levels"], "loads_12v": p["load_levels"]}
    tasks, skipped = [], []
    for vi, v in enumerate(vehicles):
        kinds = {c.kind for c in v.circuits}
        for f, levels in factors.items():
            if f == "traction" and "hv_dc" not in kinds:
                skipped.append(f"{v.name}: no hv_dc circuit, traction skipped")
                continue
            if f == "loads_12v" and "dc_12v" not in kinds:
                skipped.append(f"{v.name}: no dc_12v circuit, 12 V loads skipped")
                continue
            tasks += [(vi, f, float(lv)) for lv in levels]
    rows = [r for rs in parallel_map(_run_one, tasks, workers=ctx.workers, label="disturbances drives",
                                     quiet=ctx.quiet) for r in rs]

    batch = [m for m in p["methods"] if m != "online"]
    summary = []
    for vi, f, lv in tasks:
        v = vehicles[vi].name
        rs = {r["method"]: r for r in rows if r["vehicle"] == v and r["factor"] == f and r["level"] == lv}
        ok = [rs[m] for m in batch if np.isfinite(rs[m]["heading_rmse_deg"])]
        b = min(ok, key=lambda r: r["heading_rmse_deg"]) if ok else None
        on = rs.get("online")
        on_rmse = on["heading_rmse_deg"] if on is not None else np.nan
        any_r = next(iter(rs.values()))
        summary.append({"vehicle": v, "factor": f, "level": lv, "disturbance_rms_uT": any_r["disturbance_rms_uT"],
                        "best_batch": b["method"] if b else "none",
                        "best_batch_rmse_deg": b["heading_rmse_deg"] if b else np.nan,
                        "online_rmse_deg": on_rmse,
                        "recovered_deg": (b["heading_rmse_deg"] - on_rmse) if b else np.nan})
    figures = []
    for v in vehicles:
        for f, levels in factors.items():
            sr = [r for r in summary if r["vehicle"] == v.name and r["factor"] == f]
            if not sr:
                continue
            series = {m: [next(r["heading_rmse_deg"] for r in rows if r["vehicle"] == v.name and r["factor"] == f
                               and r["level"] == s["level"] and r["method"] == m) for s in sr] for m in p["methods"]}
            figures.append(plotting.lines(
                ctx.figure(f"{v.name}_{f}"), [s["level"] for s in sr], series,
                xlabel={"traffic": "traffic level (neighbour moment scale)", "traction": "traction current scale",
                        "loads_12v": "12 V load current (x nominal)"}[f],
                ylabel="heading RMSE on the scored part [deg]", title=f"{v.name} / {mount.name}: {f}"))
    text = [f"{p['scenario']}, {p['duration_s']:g} s at {p['rate_hz']:g} Hz, {p['sensor']}, {mount.name}; one factor "
            f"at a time (all other sources off); trained on the first {p['train_fraction']:.0%}.", ""]
    text += [f"- {s}" for s in skipped]
    text += ["", markdown_table(summary), ""]
    head = {f"{s['vehicle']}/{s['factor']}/{s['level']:g}": {"best_batch_rmse_deg": s["best_batch_rmse_deg"],
                                                             "online_rmse_deg": s["online_rmse_deg"]} for s in summary}
    return Output(tables={"runs": rows, "summary": summary}, figures=figures, summary="\n".join(text), headline=head)
