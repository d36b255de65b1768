"""seed_monte_carlo on a small configuration: tables and figures exist and agree with each other."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from vehiclemag.errors import InputError
from vehiclemag.apps.experiments.config import load_config
from vehiclemag.apps.experiments.runner import run_experiment
from vehiclemag.apps.experiments.seed_monte_carlo import COLUMNS, load_paper_table

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "experiments" / "paper_table1.csv"

SMALL = f'''
[experiment]
name = "seed_monte_carlo"
seed = 3
[parameters]
n_readings = 720
noise_uT = [0.4, 6.0]
smartphone_noise_uT = 0.4
table1_runs = 3
fig3_cases = 2
methods = ["paper", "ellipse", "gnss_aided", "ellipsoid"]
paper_table = "{PAPER}"
'''


def _rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def test_paper_table_transcription_matches_the_papers_stated_means():
    rows = load_paper_table(PAPER)
    assert [r["run"] for r in rows][:3] == ["I", "II", "III"] and len(rows) == 15
    means = {k: np.mean([r[k] for r in rows]) for k in COLUMNS}
    # the text of the paper: 1.375 / 1.157 µT (bias), 2.072 / 2.002 µT (scale/soft iron), max 1.785 / 2.563
    assert means["bias_x_uT"] == pytest.approx(1.375, abs=5e-4)
    assert means["bias_y_uT"] == pytest.approx(1.157, abs=5e-4)
    assert means["soft_x_uT"] == pytest.approx(2.072, abs=5e-4)
    assert means["soft_y_uT"] == pytest.approx(2.002, abs=5e-4)
    assert max(max(r["bias_x_uT"], r["bias_y_uT"]) for r in rows) == 1.785
    assert max(max(r["soft_x_uT"], r["soft_y_uT"]) for r in rows) == 2.563


def test_small_run_tables_figures_consistent(tmp_path):
    cfg = tmp_path / "smc.toml"
    cfg.write_text(SMALL)
    res = run_experiment(cfg, tmp_path / "out", quiet=True)
    out = tmp_path / "out"
    for name in ("runs", "summary", "crlb", "table1_side_by_side", "fig3_cases"):
        assert (out / "tables" / f"{name}.csv").is_file() and (out / "tables" / f"{name}.parquet").is_file()
    for name in ("fig3_paper_steps", "noise_sweep_bias", "noise_sweep_soft", "noise_sweep_heading", "table1_bias_x"):
        p = out / "figures" / f"{name}.png"
        assert p.is_file() and p.read_bytes()[:4] == b"\x89PNG"
    text = (out / "summary.md").read_text()
    assert "seed_monte_carlo" in text and "## Versions" in text and "matplotlib" in text
    assert json.loads((out / "result.json").read_text())["experiment"] == "seed_monte_carlo"

    runs = _rows(out / "tables" / "runs.csv")
    assert len(runs) == 2 * 3 * 4  # noise levels x runs x methods
    summary = _rows(out / "tables" / "summary.csv")
    # the summary's means are the means of the runs table
    for s in (0.4, 6.0):
        rs = [r for r in runs if r["method"] == "ellipse" and float(r["noise_uT"]) == s]
        row = next(r for r in summary if r["method"] == "ellipse" and r["noise_uT"] and float(r["noise_uT"]) == s)
        assert float(row["bias_x_mean_uT"]) == pytest.approx(np.mean([float(r["bias_x_uT"]) for r in rs]))
    # a planar turn: the 3D ellipsoid refuses, every time
    assert all(r["status"] == "refused" for r in runs if r["method"] == "ellipsoid" and float(r["noise_uT"] or "nan") == 0.4)
    # the ML ellipse is near the bound at a phone's noise, the paper's min/max method far above it
    ml = next(r for r in summary if r["method"] == "ellipse" and float(r["noise_uT"] or "nan") == 0.4)
    pm = next(r for r in summary if r["method"] == "paper" and float(r["noise_uT"] or "nan") == 0.4)
    assert 0.3 < float(ml["bias_crlb_ratio"]) < 3.0
    assert float(pm["bias_crlb_ratio"]) > 3.0
    assert float(pm["bias_rms_uT"]) > float(ml["bias_rms_uT"])
    # errors grow with the noise
    pm6 = next(r for r in summary if r["method"] == "paper" and float(r["noise_uT"] or "nan") == 6.0)
    assert float(pm6["bias_rms_uT"]) > float(pm["bias_rms_uT"])
    # the paper's rows are there, with the paper's means
    paper_row = next(r for r in summary if r["method"] == "source paper (Table 1)")
    assert float(paper_row["bias_x_mean_uT"]) == pytest.approx(1.375, abs=1e-3)
    side = _rows(out / "tables" / "table1_side_by_side.csv")
    assert sum(r["source"] == "paper Table 1" for r in side) == 15
    assert res.headline["best_method"] in ("paper", "ellipse", "gnss_aided")


def test_config_errors_name_the_key(tmp_path):
    cfg = tmp_path / "bad.toml"
    cfg.write_text(SMALL.replace("table1_runs = 3", "table1_runs = -1"))
    with pytest.raises(InputError, match=r"bad.toml: \[parameters\].table1_runs: must be > 0"):
        load_config(cfg)
    cfg.write_text(SMALL.replace("table1_runs = 3", "table_runs = 3"))
    with pytest.raises(InputError, match=r"\[parameters\]: unknown key\(s\) 'table_runs'"):
        load_config(cfg)
    cfg.write_text(SMALL.replace('"gnss_aided"', '"gnss"'))
    with pytest.raises(InputError, match=r"\[parameters\].methods: 'gnss' is not one of"):
        load_config(cfg)
    cfg.write_text(SMALL.replace('noise_uT = [0.4, 6.0]', 'noise_uT = "loud"'))
    with pytest.raises(InputError, match=r"\[parameters\].noise_uT: expected a list of float"):
        load_config(cfg)
    cfg.write_text(SMALL.replace('name = "seed_monte_carlo"', 'name = "nope"'))
    with pytest.raises(InputError, match=r"\[experiment\].name: 'nope' is not one of"):
        load_config(cfg)
