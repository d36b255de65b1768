"""The autopilot's own magnetometer calibration beside vehiclemag's fits on the same log.

The ULog and DataFlash importers put the calibration the autopilot was using into
``metadata['autopilot_calibration']`` in vehiclemag's terms (``b_raw = W b + hard_iron``,
``soft_iron_inv = W⁻¹``, in the magnetometer stream's frame). :func:`side_by_side` lines it
up with each usable method's fit of an :class:`~vehiclemag.evaluation.evaluate.Evaluation`:
both hard irons [µT], their difference, and the largest entry difference of the
soft-iron inverses after scaling both to unit mean diagonal (the autopilots do not fix
the overall gain the way a magnitude-constrained fit does).
"""

from __future__ import annotations

import numpy as np


def side_by_side(log, evaluation) -> dict | None:
    """A JSON-able comparison, or None when the log carries no autopilot calibration."""
    info = log.metadata.get("autopilot_calibration") if isinstance(log.metadata, dict) else None
    if not info or not info.get("calibrations"):
        return None
    key = str(info.get("instance_of_this_magnetometer", next(iter(info["calibrations"]))))
    cal = info["calibrations"].get(key)
    if cal is None:
        return None
    c_ap = np.asarray(cal["hard_iron_uT"], float)
    s_ap = np.asarray(cal["soft_iron_inv"], float)
    out = {"autopilot": info.get("autopilot"), "source": cal.get("source"), "frame": cal.get("frame"),
           "mag_source": log.metadata.get("mag_source"), "hard_iron_uT": c_ap.tolist(),
           "soft_iron_inv": s_ap.tolist(), "methods": {}}
    for name, m in evaluation.methods.items():
        r = m.result
        if r is None or not r.usable:
            continue
        c = np.asarray(r.hard_iron_T, float) * 1e6
        s = np.asarray(r.soft_iron_inv, float)
        out["methods"][name] = {
            "hard_iron_uT": c.tolist(), "hard_iron_difference_uT": float(np.linalg.norm(c - c_ap)),
            "soft_iron_inv": s.tolist(), "output_frame": r.output_frame,
            "soft_iron_inv_max_difference": float(np.max(np.abs(_unit_gain(s) - _unit_gain(s_ap)))),
        }
    return out


def _unit_gain(m):
    return m / np.mean(np.diag(m))


def side_by_side_text(d: dict) -> str:
    """Lines for the terminal under the evaluation table."""
    def vec(v):
        return "[" + ", ".join(f"{x:7.2f}" for x in v) + "]"

    lines = [f"{d['autopilot']} calibration ({d['source']}, {d['frame']}) beside vehiclemag's fits; "
             f"magnetometer stream: {d['mag_source']}",
             f"{'':<18} {'hard iron µT':<27} {'|Δ| µT':>7} {'max Δ soft (unit gain)':>23}",
             f"{d['autopilot']:<18} {vec(d['hard_iron_uT'])}"]
    for name, m in d["methods"].items():
        lines.append(f"{name:<18} {vec(m['hard_iron_uT'])} {m['hard_iron_difference_uT']:7.2f} "
                     f"{m['soft_iron_inv_max_difference']:23.3f}")
    return "\n".join(lines)
