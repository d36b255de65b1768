"""``vehiclemag experiment``: run a research experiment from its TOML configuration."""

from __future__ import annotations

from pathlib import Path

from vehiclemag.apps.commands import _args
from vehiclemag.apps.commands._output import add_json_flag, check_output_dir, print_json


def register(sub) -> None:
    p = sub.add_parser("experiment", help="run a research experiment (experiments/NAME.toml)",
                       description="Run an experiment configuration; writes DIR/tables (CSV + Parquet), "
                                   "DIR/figures (PNG), DIR/summary.md and DIR/result.json.")
    esub = p.add_subparsers(dest="experiment_command", metavar="ACTION")
    esub.required = True
    r = esub.add_parser("run", help="run one configuration")
    r.add_argument("config", metavar="CONFIG.toml")
    r.add_argument("--out", metavar="DIR", help="output directory (default results/NAME)")
    r.add_argument("--workers", metavar="N", type=_args.count, default=1, help="worker processes (default 1)")
    r.add_argument("--quiet", action="store_true", help="no progress display")
    r.add_argument("--set", metavar="KEY=VALUE", action="append", default=[],
                   help="override a [parameters] key (a TOML value, or a string; repeatable)")
    add_json_flag(r)
    r.set_defaults(func=run)
    ls = esub.add_parser("list", help="list the experiments")
    add_json_flag(ls)
    ls.set_defaults(func=list_experiments)


def list_experiments(args) -> int:
    from vehiclemag.apps.experiments import EXPERIMENTS, experiment_module

    rows = [{"name": n, "about": (experiment_module(n).__doc__ or "").strip().splitlines()[0]} for n in EXPERIMENTS]
    if args.json:
        print_json({"experiments": rows})
    else:
        for r in rows:
            print(f"{r['name']:<18} {r['about']}")
    return 0


def run(args) -> int:
    from vehiclemag.apps.experiments.config import load_config, parse_overrides
    from vehiclemag.apps.experiments.runner import run_experiment

    cfg = load_config(args.config, parse_overrides(args.set))
    out = check_output_dir(Path(args.out) if args.out else Path("results") / cfg.name, "--out")
    res = run_experiment(cfg, out, workers=args.workers, quiet=args.quiet or args.json)
    if args.json:
        print_json({"experiment": cfg.name, "out": str(out), "seconds": res.seconds,
                    "tables": {k: [str(p) for p in v] for k, v in res.tables.items()},
                    "figures": [str(p) for p in res.figures], "summary": str(res.summary_path),
                    "headline": res.headline})
        return 0
    print(f"experiment {cfg.name}: {res.seconds:.1f} s -> {out}")
    print(f"  tables:  {', '.join(res.tables)}")
    print(f"  figures: {', '.join(Path(p).name for p in res.figures)}")
    print(f"  summary: {res.summary_path}")
    return 0
