"""``vehiclemag demo``: the main job on built-in defaults (simulate, calibrate, evaluate, report)."""

from __future__ import annotations

import time

from vehiclemag.drive import defaults
from vehiclemag.apps.commands import _args
from vehiclemag.apps.commands._output import add_json_flag, check_output_dir, print_json


def register(sub) -> None:
    from vehiclemag.apps.demo import DEMO_DURATION_S

    p = sub.add_parser(
        "demo", help="simulate a drive on the defaults, run and evaluate every calibrator, write tables and plots",
        description="The main job: the default vehicle and mount, the calibration_town scenario (calibration "
                    "loops, then town driving), a smartphone magnetometer; simulates the drive, runs every "
                    "calibrator on the first part, scores headings on the rest, prints the table and writes "
                    "the log, the table (CSV, JSON) and figures to --out.")
    p.add_argument("--out", metavar="DIR", default="vehiclemag-demo", help="output directory (default vehiclemag-demo)")
    p.add_argument("--vehicle", metavar="V", default=defaults.DEFAULT_VEHICLE,
                   help=f"preset or TOML (default {defaults.DEFAULT_VEHICLE})")
    p.add_argument("--mount", metavar="M", default=defaults.DEFAULT_MOUNT, help=f"default {defaults.DEFAULT_MOUNT}")
    p.add_argument("--scenario", metavar="NAME", default=defaults.DEFAULT_SCENARIO,
                   help=f"default {defaults.DEFAULT_SCENARIO}")
    p.add_argument("--sensor", metavar="NAME", default=defaults.DEFAULT_SENSOR, help=f"default {defaults.DEFAULT_SENSOR}")
    p.add_argument("--duration", metavar="S", type=_args.positive, default=DEMO_DURATION_S,
                   help=f"drive length [s] (default {DEMO_DURATION_S:g})")
    p.add_argument("--rate", metavar="HZ", type=_args.positive, default=defaults.DEFAULT_RATE_HZ,
                   help=f"sensor rate [Hz] (default {defaults.DEFAULT_RATE_HZ:g})")
    p.add_argument("--seed", metavar="K", type=_args.seed, default=1, help="seed (default 1)")
    p.add_argument("--train-fraction", metavar="F", type=_args.fraction, default=0.3, help="calibration share (default 0.3)")
    p.add_argument("--no-traffic", action="store_true", help="leave out the neighbours' fields")
    add_json_flag(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from vehiclemag.apps.demo import run_demo

    check_output_dir(args.out, "--out")
    t0 = time.perf_counter()
    res = run_demo(args.out, vehicle=args.vehicle, mount=args.mount, scenario=args.scenario, sensor=args.sensor,
                   duration_s=args.duration, rate_hz=args.rate, seed=args.seed, train_fraction=args.train_fraction,
                   traffic=not args.no_traffic, quiet=args.json)
    total = time.perf_counter() - t0
    if args.json:
        print_json(dict(res.evaluation.as_dict(), out=str(res.out), seconds=dict(res.seconds, total=total),
                        files={k: str(v) for k, v in res.files.items()}))
        return 0
    print(res.evaluation.table())
    print(f"\nbest method: {res.evaluation.best()}; wrote {res.out}/ (log.parquet, evaluation.csv/.json, "
          f"figures/{{{','.join(k for k in res.files if k not in ('log', 'table_csv', 'table_json'))}}}.png) "
          f"in {total:.1f} s")
    return 0
