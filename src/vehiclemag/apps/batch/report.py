"""Summary of a batch results dataset: per factor level, quantiles of a metric per method.

For every factor (vehicle, mount, route, sensor, seed, duration, rate, traffic) and every
level of it that occurs in the results, and every method: the number of runs, how many
the method scored (not refused), and the 5/25/50/75/95 % quantiles and mean of the
metric (default the heading RMSE [deg]) over those runs. Factors with one level are
reported too (that is the whole batch). A figure (:func:`vehiclemag.apps.plotting.batch_figure`)
shows the medians and interquartile ranges.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from vehiclemag.apps.batch import store
from vehiclemag.apps.batch.scores import STATUS
from vehiclemag.apps.batch.spec import FACTORS
from vehiclemag.errors import InputError

QUANTILES = (0.05, 0.25, 0.5, 0.75, 0.95)


def _methods(columns, metric: str) -> list[str]:
    suffix = f".{metric}"
    return [c[: -len(suffix)] for c in columns if c.endswith(suffix)]


def _stats(values: np.ndarray) -> dict:
    v = values[np.isfinite(values)]
    out = {"scored": int(v.size)}
    for q in QUANTILES:
        out[f"q{int(round(q * 100)):02d}"] = float(np.quantile(v, q)) if v.size else None
    out["mean"] = float(v.mean()) if v.size else None
    return out


def _level(value):
    if isinstance(value, (np.generic,)):
        value = value.item()
    if isinstance(value, float) and value.is_integer():
        return f"{value:g}"
    return str(value)


def _column(table, name) -> np.ndarray:
    return np.asarray(table.column(name).to_numpy(zero_copy_only=False))


def summarize(out_dir, metric: str = "heading_rmse_deg") -> dict:
    """The report as a JSON-able dict."""
    out_dir = Path(out_dir)
    if not (out_dir / store.RESULTS).is_dir():
        raise InputError(f"batch report {out_dir}: not a batch output folder (no {store.RESULTS}/)")
    table = store.read_results(out_dir)
    fails = store.read_failures(out_dir)
    manifest = store.read_manifest(out_dir)
    n = 0 if table is None else table.num_rows
    done_ids = set() if table is None else set(table.column("run_id").to_pylist())
    report = {"out": str(out_dir), "name": manifest.get("name"), "metric": metric, "runs": n,
              "failed": 0, "planned": manifest.get("runs"), "methods": [], "overall": {},
              "factors": {}, "failures": []}
    if fails is not None:
        last = {}
        for r in fails.select(["run_id", "error_type", "error"]).to_pylist():
            if r["run_id"] not in done_ids:
                last[r["run_id"]] = r  # the latest attempt
        report["failures"] = list(last.values())
        report["failed"] = len(last)
    if not n:
        return report
    methods = _methods(table.column_names, metric)
    if not methods:
        raise InputError(f"batch report {out_dir}: the results have no metric {metric!r}")
    report["methods"] = methods
    values = {m: _column(table, f"{m}.{metric}").astype(float) for m in methods}
    for m in methods:
        s = dict(_stats(values[m]), n=n)
        if f"{m}.{STATUS}" in table.column_names:
            st, counts = np.unique(_column(table, f"{m}.{STATUS}").astype(str), return_counts=True)
            s["status"] = {str(k): int(c) for k, c in zip(st, counts)}
        report["overall"][m] = s
    for f in FACTORS:
        if f not in table.column_names:
            continue
        col = _column(table, f)
        levels = {}
        for value in sorted(set(col.tolist()), key=lambda v: (str(type(v)), v)):
            sel = col == value
            levels[_level(value)] = {m: dict(_stats(values[m][sel]), n=int(sel.sum())) for m in methods}
        report["factors"][f] = levels
    return report


def _fmt(x) -> str:
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.2f}"


def format_text(report: dict) -> str:
    """The report as plain-text tables (one per factor with more than one level)."""
    lines = [f"batch {report.get('name') or ''} in {report['out']}: {report['runs']} runs with results, "
             f"{report['failed']} failed" + (f", {report['planned']} planned" if report.get("planned") else "")]
    if not report["runs"]:
        return "\n".join(lines)
    metric = report["metric"]
    head = f"  {'method':<18} {'scored':>7} " + " ".join(f"{q:>7}" for q in ("p5", "p25", "median", "p75", "p95"))
    lines += ["", f"{metric} over all runs:", head]
    for m, s in report["overall"].items():
        lines.append(f"  {m:<18} {s['scored']:>3}/{s['n']:<3} "
                     + " ".join(f"{_fmt(s[k]):>7}" for k in ("q05", "q25", "q50", "q75", "q95")))
    for f, levels in report["factors"].items():
        if len(levels) < 2 or f == "seed":  # seeds are replicates (per-seed figures are in --json)
            continue
        lines += ["", f"{metric} by {f}:", f"  {'level':<20}" + head[1:]]
        for lv, per in levels.items():
            for m, s in per.items():
                lines.append(f"  {lv[:20]:<20} {m:<18} {s['scored']:>3}/{s['n']:<3} "
                             + " ".join(f"{_fmt(s[k]):>7}" for k in ("q05", "q25", "q50", "q75", "q95")))
    if report["failures"]:
        lines += ["", "failed runs:"] + [f"  {f['run_id']}: {f['error_type']}: {f['error'][:100]}"
                                          for f in report["failures"][:20]]
    return "\n".join(lines)
