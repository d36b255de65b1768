"""SHA-256 of what the drive chain's entry points produce with fixed seeds, to compare two source trees.

Same inputs and seed must give the same outputs; a refactoring of the layers above the numerical
core must leave every hash unchanged. Run it on both trees (the same ``VEHICLEMAG_CACHE`` saves the
hatchback's solve the second time) and diff the JSON:

    PYTHONPATH=OLD/src python benchmarks/log_hashes.py OLD  /tmp/old > old.json
    PYTHONPATH=NEW/src python benchmarks/log_hashes.py NEW  /tmp/new > new.json
    diff old.json new.json

What is hashed (arrays by dtype, shape and bytes; tables as written):

* ``drive/*``: three ``vehiclemag drive`` runs (hatchback with traffic; the tiny test vehicle on
  another mount, scenario, sensor and the toggling loads; free space without traffic): the
  magnetometer stream (``t_s``, ``b_T``, ``saturated``) and every column of every stream;
* ``batch/rows``: the rows of tests/data/batch/tiny_batch.toml without the timing columns, the
  version and the run id (which hashes the vehicle's path, different in two trees);
* ``demo/*``: the demo's log (90 s at 20 Hz) and its evaluation table;
* ``reference_drive``: the accuracy checks' fixed drive;
* ``experiment/*``: small route_coverage, disturbances and mount_placement runs, every table.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import json
import math
import sys
from pathlib import Path

import numpy as np


def _h_arrays(*arrays) -> str:
    m = hashlib.sha256()
    for a in arrays:
        a = np.ascontiguousarray(np.asarray(a))
        m.update(f"{a.dtype}{a.shape}".encode())
        m.update(a.tobytes())
    return m.hexdigest()


def _h_log(log) -> dict:
    cols = [s.columns[k] for s in (log.mag, log.acc, log.gyro, log.gnss, log.truth) if s is not None
            for k in sorted(s.columns)]
    return {"mag": _h_arrays(log.mag["t_s"], log.mag["b_T"], log.mag["saturated"]), "all_streams": _h_arrays(*cols)}


def _drives(tree: Path, out: Path, tiny: Path) -> dict:
    from vehiclemag.apps.cli import main
    from vehiclemag.sensing.sensor_log import load_parquet

    cases = {
        "default_hatchback": ["--duration", "120", "--rate", "50", "--seed", "7"],
        "tiny_console_toggling": ["--vehicle", str(tiny), "--mount", "console", "--scenario", "grid_town",
                                  "--sensor", "MMC5603", "--currents", "toggling", "--duration", "90", "--rate",
                                  "20", "--seed", "11"],
        "free_space_no_traffic": ["--vehicle", "none", "--scenario", "rural_road", "--no-traffic", "--duration",
                                  "60", "--rate", "25", "--seed", "5"],
    }
    res = {}
    for name, argv in cases.items():
        p = out / f"{name}.parquet"
        with contextlib.redirect_stdout(io.StringIO()):
            if main(["drive", *argv, "--out", str(p), "--json"]) != 0:
                raise SystemExit(f"drive {name} failed")
        res[f"drive/{name}"] = _h_log(load_parquet(p))
    return res


def _batch(tree: Path, out: Path) -> dict:
    from vehiclemag.apps.batch import runs, spec, store
    from vehiclemag.apps.batch.driver import run_batch
    from vehiclemag.apps.batch.executors import LocalExecutor

    with LocalExecutor(1) as ex:
        run_batch(spec.load(tree / "tests" / "data" / "batch" / "tiny_batch.toml"), out / "batch", ex, progress=False)
    drop = set(runs.NONDETERMINISTIC_COLUMNS) | {"vehiclemag_version", "run_id"}
    rows = sorted(({k: v for k, v in r.items() if k not in drop} for r in store.read_results(out / "batch").to_pylist()),
                  key=lambda r: (r["mount"], r["seed"]))

    def norm(v):
        return "nan" if isinstance(v, float) and math.isnan(v) else (repr(v) if isinstance(v, float) else v)

    text = json.dumps([{k: norm(v) for k, v in r.items()} for r in rows], sort_keys=True)
    return {"batch/rows": hashlib.sha256(text.encode()).hexdigest(), "batch/n_rows": len(rows)}


def _demo(out: Path) -> dict:
    from vehiclemag.apps.demo import run_demo
    from vehiclemag.drive.reference_drive import reference_drive
    from vehiclemag.sensing.sensor_log import load_parquet

    d = run_demo(out / "demo", duration_s=90.0, rate_hz=20.0, seed=2, quiet=True)
    return {"demo/log": _h_log(load_parquet(d.files["log"])),
            "demo/table_csv": hashlib.sha256(Path(d.files["table_csv"]).read_bytes()).hexdigest(),
            "reference_drive": _h_log(reference_drive())}


def _experiments(out: Path, tiny: Path) -> dict:
    from vehiclemag.apps.experiments.runner import run_experiment

    confs = {
        "route_coverage": {"scenarios": ["calibration_town"], "calibration_s": [30.0, 60.0], "test_s": 30.0,
                           "vehicle": str(tiny), "rate_hz": 10.0, "methods": ["ellipse", "magnitude", "online"]},
        "disturbances": {"vehicles": [str(tiny)], "duration_s": 90.0, "rate_hz": 10.0, "methods": ["ellipse", "online"],
                         "traffic_levels": [0.0, 2.0], "traction_levels": [1.0], "load_levels": [0.0, 1.0]},
        "mount_placement": {"vehicles": ["hatchback"], "grid_shape": [3, 2, 2], "duration_s": 90.0, "rate_hz": 10.0,
                            "methods": ["ellipse"]},
    }
    res = {}
    for name, params in confs.items():
        toml = out / f"{name}.toml"
        toml.write_text("\n".join(["[experiment]", f'name = "{name}"', "seed = 3", "", "[parameters]",
                                   *(f"{k} = {json.dumps(v)}" for k, v in params.items())]) + "\n")
        r = run_experiment(toml, out / f"exp_{name}", quiet=True)
        for t, (csv, _) in sorted(r.tables.items()):
            res[f"experiment/{name}/{t}"] = hashlib.sha256(Path(csv).read_bytes()).hexdigest()
    return res


def main() -> None:
    tree, out = Path(sys.argv[1]).resolve(), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    tiny = tree / "tests" / "data" / "batch" / "tiny_vehicle.toml"
    res = {**_drives(tree, out, tiny), **_batch(tree, out), **_demo(out), **_experiments(out, tiny)}
    print(json.dumps(res, indent=1, sort_keys=True))


if __name__ == "__main__":  # the batch's process pool re-imports this file
    main()
