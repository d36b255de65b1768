"""Run an experiment from its configuration and write its outputs.

``run_experiment(config, out)`` writes::

    out/tables/NAME.csv and NAME.parquet   one per table the experiment returns
    out/figures/NAME.png                   the figures it draws (vehiclemag.apps.plotting)
    out/summary.md                         configuration, versions, results in brief
    out/result.json                        the experiment's headline numbers (or its own result
                                           document, ``Output.result_json``; the run's metadata
                                           then goes to out/run.json)
"""

from __future__ import annotations

import json
import platform
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from vehiclemag import __version__
from vehiclemag.errors import InputError
from vehiclemag.apps.experiments import experiment_module
from vehiclemag.apps.experiments.config import ExperimentConfig, load_config


@dataclass
class Context:
    """What an experiment may use besides its parameters."""

    out: Path
    seed: int
    workers: int = 1
    quiet: bool = False
    config: ExperimentConfig | None = None

    @property
    def figures_dir(self) -> Path:
        return self.out / "figures"

    @property
    def tables_dir(self) -> Path:
        return self.out / "tables"

    def figure(self, name: str) -> Path:
        return self.figures_dir / f"{name}.png"


@dataclass
class Output:
    """What an experiment returns: tables (name -> list of row dicts of scalars), the figure
    files it wrote, a markdown summary body and headline numbers (JSON-able); ``result_json``:
    a document of a fixed shape for result.json instead of the run's metadata."""

    tables: dict = field(default_factory=dict)
    figures: list = field(default_factory=list)
    summary: str = ""
    headline: dict = field(default_factory=dict)
    result_json: dict | None = None


@dataclass
class RunResult:
    config: ExperimentConfig
    out: Path
    tables: dict  # name -> (csv path, parquet path)
    figures: list
    summary_path: Path
    headline: dict
    seconds: float


def versions() -> dict:
    import matplotlib
    import pyarrow
    import scipy

    return {"vehiclemag": __version__, "python": platform.python_version(), "numpy": np.__version__,
            "scipy": scipy.__version__, "pyarrow": pyarrow.__version__, "matplotlib": matplotlib.__version__}


def _clean(v):
    if isinstance(v, (np.floating, np.integer, np.bool_)):
        return v.item()
    if isinstance(v, Path):
        return str(v)
    return v


def write_table(rows: list, directory: Path, name: str) -> tuple[Path, Path]:
    """Write rows (list of dicts of scalars) as ``name.csv`` and ``name.parquet``."""
    import pyarrow as pa
    import pyarrow.csv as pcsv
    import pyarrow.parquet as pq

    if not rows:
        raise ValueError(f"table {name!r} has no rows")
    keys = list(dict.fromkeys(k for r in rows for k in r))
    table = pa.Table.from_pylist([{k: _clean(r.get(k)) for k in keys} for r in rows])
    directory.mkdir(parents=True, exist_ok=True)
    csv, parquet = directory / f"{name}.csv", directory / f"{name}.parquet"
    pcsv.write_csv(table, csv)
    pq.write_table(table, parquet)
    return csv, parquet


def markdown_table(rows, keys=None, *, digits=4, max_rows=40) -> str:
    """Rows (dicts of scalars) as a Markdown table: floats to ``digits`` significant digits, NaN as a dash."""
    keys = keys or list(dict.fromkeys(k for r in rows for k in r))

    def fmt(v):
        v = _clean(v)
        if isinstance(v, float):
            return "—" if not np.isfinite(v) else f"{v:.{digits}g}"
        return "" if v is None else str(v)

    lines = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    for r in rows[:max_rows]:
        lines.append("| " + " | ".join(fmt(r.get(k)) for k in keys) + " |")
    if len(rows) > max_rows:
        lines.append(f"\n({len(rows) - max_rows} more rows in the CSV)")
    return "\n".join(lines)


def run_experiment(config, out, *, workers: int = 1, quiet: bool = False) -> RunResult:
    """Run ``config`` (an :class:`ExperimentConfig` or a TOML path) into directory ``out``."""
    cfg = config if isinstance(config, ExperimentConfig) else load_config(config)
    if workers < 1:
        raise InputError(f"--workers: must be >= 1, got {workers}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    ctx = Context(out=out, seed=cfg.seed, workers=workers, quiet=quiet, config=cfg)
    ctx.figures_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    result: Output = experiment_module(cfg.name).run(cfg.parameters, ctx)
    seconds = time.perf_counter() - t0
    tables = {name: write_table(rows, ctx.tables_dir, name) for name, rows in result.tables.items()}
    head = {"experiment": cfg.name, "seconds": seconds, "workers": workers, "versions": versions(),
            "config": cfg.as_dict(), "headline": result.headline}
    dump = json.dumps(head, indent=2, default=_clean, allow_nan=True) + "\n"
    if result.result_json is None:
        (out / "result.json").write_text(dump)
    else:
        (out / "run.json").write_text(dump)
        (out / "result.json").write_text(json.dumps(result.result_json, indent=2, default=_clean) + "\n")
    md = [f"# Experiment `{cfg.name}`", ""]
    if cfg.description:
        md += [cfg.description, ""]
    md += [f"Run {time.strftime('%Y-%m-%d %H:%M:%S')} in {seconds:.1f} s with {workers} worker(s).", "",
           "## Results", "", result.summary.strip(), "",
           "## Tables", ""]
    md += [f"- `tables/{name}.csv` ({len(result.tables[name])} rows; also `.parquet`)" for name in tables]
    md += ["", "## Figures", ""]
    md += [f"- `figures/{Path(p).name}`" for p in result.figures]
    md += ["", "## Configuration", "", f"File: `{cfg.path}`" if cfg.path else "", "", "```json",
           json.dumps(cfg.as_dict(), indent=2, default=_clean), "```", "", "## Versions", ""]
    md += [f"- {k} {v}" for k, v in versions().items()]
    summary_path = out / "summary.md"
    summary_path.write_text("\n".join(md) + "\n")
    return RunResult(cfg, out, tables, list(result.figures), summary_path, result.headline, seconds)
