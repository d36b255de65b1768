"""Calibration quality against the heading coverage and length of the calibration drive.

For each scenario in ``scenarios`` one drive of ``max(calibration_s) + test_s`` seconds is
simulated (``vehicle``, ``mount``, ``sensor``; traffic and switching loads on). For each
calibration length L in ``calibration_s`` the log is cut to [0, L + test_s): every method
is calibrated on [0, L) and scored on the next ``test_s`` seconds
(:func:`vehiclemag.evaluation.evaluate.evaluate_log` with ``train_fraction = L / (L + test_s)``).
Reported per (scenario, L, method): the heading coverage of the calibration part (share of
36 ten-degree bins holding a true heading), its distance, the status and the heading and
parameter errors. "Long enough" is the shortest L from which the best method stays within
``target_rmse_deg``.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from vehiclemag.chain import DriveChain
from vehiclemag.evaluation.evaluate import DEFAULT_METHODS, METHODS
from vehiclemag.frames import heading_coverage
from vehiclemag.apps.experiments._progress import parallel_map
from vehiclemag.apps.experiments.config import Param, all_of, non_empty, one_of, positive
from vehiclemag.apps.experiments.runner import Output, markdown_table

PARAMETERS = (
    Param("scenarios", "list[str]", ["calibration_town", "grid_town", "spider_town", "rural_road"],
          "shipped scenarios", non_empty),
    Param("calibration_s", "list[float]", [30.0, 60.0, 90.0, 120.0, 180.0, 240.0, 360.0],
          "calibration lengths [s]", all_of(non_empty, positive)),
    Param("test_s", "float", 120.0, "scored part after each calibration [s]", positive),
    Param("vehicle", "str", "hatchback", "preset or TOML"),
    Param("mount", "str", "dashboard", "mount preset"),
    Param("sensor", "str", "AK09916", "sensor suite"),
    Param("rate_hz", "float", 20.0, "sensor rate [Hz]", positive),
    Param("methods", "list[str]", list(DEFAULT_METHODS), "calibrators", all_of(non_empty, one_of(*METHODS))),
    Param("target_rmse_deg", "float", 3.0, "heading RMSE that counts as good enough [deg]", positive),
    Param("traffic", "bool", True, "neighbours' fields on"),
)

_SHARED: dict = {}


def _slice_log(log, t_start_s: float, t_end_s: float):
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


def _evaluate(task):
    from vehiclemag.evaluation.evaluate import evaluate_log

    sc, length = task
    log = _SHARED["logs"][sc]
    test_s = _SHARED["test_s"]
    t0 = float(log.mag.t_s[0])
    part = _slice_log(log, t0, t0 + length + test_s)
    ev = evaluate_log(part, methods=_SHARED["methods"], train_fraction=length / (length + test_s))
    tr = part.truth["t_true_s"] < ev.t_split_s
    psi = np.asarray(part.truth["heading_rad"])[tr]
    spd = np.asarray(part.truth["speed_mps"])[tr]
    dt = np.diff(np.asarray(part.truth["t_true_s"])[tr], prepend=t0)
    base = {"scenario": sc, "calibration_s": length, "coverage": heading_coverage(psi),
            "distance_m": float(np.sum(spd * dt)), "samples_scored": ev.samples}
    rows = []
    for name, m in ev.as_dict()["methods"].items():
        rows.append(dict(base, method=name, **{k: (np.nan if v is None else v) for k, v in m.items()}))
    return rows


def run(p: dict, ctx) -> Output:
    from vehiclemag.apps import plotting

    chain = DriveChain(vehicle=p["vehicle"], mount=p["mount"], scenario=p["scenarios"][0], sensor=p["sensor"],
                       duration_s=max(p["calibration_s"]) + p["test_s"], rate_hz=p["rate_hz"], seed=ctx.seed,
                       traffic=p["traffic"])
    veh, mount = chain.vehicle, chain.mount
    chain = replace(chain, traffic=chain.traffic_model() or False)  # one traffic model for every scenario
    response = chain.response()
    logs = {sc: replace(chain, scenario=sc).run(response=response).log for sc in p["scenarios"]}
    _SHARED.update(logs=logs, test_s=p["test_s"], methods=p["methods"])
    tasks = [(sc, float(L)) for sc in p["scenarios"] for L in sorted(p["calibration_s"])]
    rows = [r for rs in parallel_map(_evaluate, tasks, workers=ctx.workers, label="route_coverage fits",
                                     quiet=ctx.quiet) for r in rs]

    best_rows = []
    for sc, L in tasks:
        rs = [r for r in rows if r["scenario"] == sc and r["calibration_s"] == L and np.isfinite(r["heading_rmse_deg"])]
        b = min(rs, key=lambda r: r["heading_rmse_deg"]) if rs else None
        any_row = next(r for r in rows if r["scenario"] == sc and r["calibration_s"] == L)
        best_rows.append({"scenario": sc, "calibration_s": L, "coverage": any_row["coverage"],
                          "distance_m": any_row["distance_m"], "best_method": b["method"] if b else "none",
                          "heading_rmse_deg": b["heading_rmse_deg"] if b else np.nan,
                          "usable_methods": len(rs)})
    enough = []
    for sc in p["scenarios"]:
        br = [r for r in best_rows if r["scenario"] == sc]
        ok = [np.isfinite(r["heading_rmse_deg"]) and r["heading_rmse_deg"] <= p["target_rmse_deg"] for r in br]
        first = next((i for i in range(len(br)) if all(ok[i:])), None)
        enough.append({"scenario": sc, "target_rmse_deg": p["target_rmse_deg"],
                       "calibration_s_needed": br[first]["calibration_s"] if first is not None else np.nan,
                       "coverage_there": br[first]["coverage"] if first is not None else np.nan,
                       "distance_m_there": br[first]["distance_m"] if first is not None else np.nan,
                       "best_rmse_deg": float(np.nanmin([r["heading_rmse_deg"] for r in br]))
                       if any(np.isfinite(r["heading_rmse_deg"]) for r in br) else np.nan})

    lengths = sorted(p["calibration_s"])
    figures = [
        plotting.lines(ctx.figure("rmse_vs_length"), lengths,
                       {sc: [r["heading_rmse_deg"] for r in best_rows if r["scenario"] == sc] for sc in p["scenarios"]},
                       xlabel="calibration drive [s]", ylabel="heading RMSE, best method [deg]",
                       title=f"{veh.name} / {mount.name}: heading error vs calibration length",
                       hlines={f"target {p['target_rmse_deg']:g}°": p["target_rmse_deg"]}),
        plotting.lines(ctx.figure("coverage_vs_length"), lengths,
                       {sc: [r["coverage"] for r in best_rows if r["scenario"] == sc] for sc in p["scenarios"]},
                       xlabel="calibration drive [s]", ylabel="heading coverage (share of 10° bins)",
                       title="heading coverage of the calibration part"),
    ]
    sc0 = p["scenarios"][0]
    figures.append(plotting.lines(
        ctx.figure(f"methods_{sc0}"), lengths,
        {m: [next(r["heading_rmse_deg"] for r in rows if r["scenario"] == sc0 and r["calibration_s"] == L
                  and r["method"] == m) for L in lengths] for m in p["methods"]},
        xlabel="calibration drive [s]", ylabel="heading RMSE [deg] (gaps: refused)",
        title=f"{sc0}: every method vs calibration length", logy=True))
    text = [f"{veh.name} / {mount.name} / {p['sensor']} at {p['rate_hz']:g} Hz, traffic "
            f"{'on' if p['traffic'] else 'off'}; each calibration scored on the next {p['test_s']:g} s.", "",
            "How long one must drive (best method within the target from that length on):", "",
            markdown_table(enough), "", "Best method per scenario and length:", "", markdown_table(best_rows), ""]
    head = {r["scenario"]: {"calibration_s_needed": r["calibration_s_needed"], "best_rmse_deg": r["best_rmse_deg"]}
            for r in enough}
    return Output(tables={"fits": rows, "best": best_rows, "enough": enough}, figures=figures,
                  summary="\n".join(text), headline=head)
