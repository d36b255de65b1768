"""``vehiclemag batch run SPEC.toml --out DIR`` and ``vehiclemag batch report DIR``."""

from __future__ import annotations

from pathlib import Path

from vehiclemag.apps.commands import _args
from vehiclemag.apps.commands._output import (add_json_flag, check_output_dir, check_output_file,
                                                print_json)


def register(sub) -> None:
    p = sub.add_parser("batch", help="batch drive simulations from a TOML spec; reports of their results")
    bsub = p.add_subparsers(dest="batch_command", metavar="ACTION")
    bsub.required = True

    r = bsub.add_parser("run", help="run every drive of a spec (local process pool by default, or Dask)")
    r.add_argument("spec", metavar="SPEC.toml")
    r.add_argument("--out", metavar="DIR", required=True, help="output folder (results/, failures/, batch.json)")
    ex = r.add_mutually_exclusive_group()
    ex.add_argument("--workers", metavar="N", type=_args.count, help="local worker processes (default: the CPU count)")
    ex.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler, e.g. tcp://host:8786")
    ex.add_argument("--dask-local", metavar="N", type=_args.count, help="a local Dask cluster of N workers (testing)")
    r.add_argument("--resume", action="store_true", help="continue DIR: skip the runs already in its results")
    r.add_argument("--dry-run", action="store_true", help="validate the spec and list the runs; run nothing")
    r.add_argument("--no-progress", action="store_true", help="no progress line on stderr")
    r.add_argument("--flush-s", metavar="S", type=_args.non_negative, default=10.0,
                   help="write buffered results at least every S seconds (default 10)")
    add_json_flag(r)
    r.set_defaults(func=run)

    q = bsub.add_parser("report", help="summarise a batch output folder (quantiles per factor level and method)")
    q.add_argument("dir", metavar="DIR")
    q.add_argument("--metric", default="heading_rmse_deg", help="metric to summarise (default heading_rmse_deg)")
    q.add_argument("--figure", metavar="PNG", help="figure path (default DIR/report.png)")
    q.add_argument("--no-figure", action="store_true", help="do not draw the figure")
    add_json_flag(q)
    q.set_defaults(func=report)


def run(args) -> int:
    from vehiclemag.apps.batch import runs, spec
    from vehiclemag.apps.batch.driver import check_resume, run_batch
    from vehiclemag.apps.batch.executors import make_executor
    from vehiclemag.apps.batch.store import completed_ids

    s = spec.load(args.spec)  # every entry validated before anything runs
    check_output_dir(args.out, "--out")
    if args.dry_run:
        configs = runs.expand(s)
        resuming = args.resume and Path(args.out).is_dir()
        if resuming:
            check_resume(s, args.out, configs)
        done = completed_ids(args.out) if resuming else set()
        listing = [dict(c.config_columns(), done=c.run_id in done) for c in configs]
        if args.json:
            print_json({"runs": len(configs), "done": len(done & {c.run_id for c in configs}), "list": listing})
        else:
            for row in listing:
                print(f"{row['run_id']}  {row['vehicle']} {row['mount']} {row['route']} {row['sensor']} "
                      f"seed={row['seed']} {row['duration_s']:g}s {row['rate_hz']:g}Hz"
                      + ("  (done)" if row["done"] else ""))
            print(f"{len(configs)} runs")
        return 0
    with make_executor(workers=args.workers, scheduler=args.scheduler, dask_local=args.dask_local) as ex:
        summary = run_batch(s, args.out, ex, resume=args.resume, progress=not args.no_progress,
                            flush_s=args.flush_s)
    d = summary.as_dict()
    if args.json:
        print_json(d)
    else:
        print(f"batch {s.name}: {d['done']} done, {d['failed']} failed, {d['skipped']} already done, of "
              f"{d['runs']} runs in {d['seconds']:.1f} s on {d['executor']} ({d['workers']} workers); "
              f"results in {d['out']}")
    return 0


def report(args) -> int:
    from vehiclemag.apps.batch.report import format_text, summarize

    if not args.no_figure and args.figure:
        check_output_file(args.figure, "--figure")
    rep = summarize(args.dir, args.metric)
    if not args.no_figure and rep["runs"]:
        from vehiclemag.apps.plotting import batch_figure

        rep["figure"] = str(batch_figure(rep, args.figure or Path(args.dir) / "report.png"))
    if args.json:
        print_json(rep)
    else:
        print(format_text(rep))
        if rep.get("figure"):
            print(f"\nfigure: {rep['figure']}")
    return 0
