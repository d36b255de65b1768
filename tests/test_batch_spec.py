"""Batch specs: validated once, before any run, with errors that name the spec entry; stable run ids."""

from __future__ import annotations

import shutil
import tomllib
from pathlib import Path

import pytest

from vehiclemag.apps.batch import runs, spec
from vehiclemag.apps.cli import main
from vehiclemag.errors import InputError

DATA = Path(__file__).parent / "data" / "batch"


def _doc(**grid):
    base = {"vehicle": ["tiny_vehicle.toml"], "route": ["calibration_town"], "seed": [1],
            "duration_s": [60], "rate_hz": [10]}
    base.update(grid)
    return {"grid": base, "evaluation": {"methods": ["magnitude"]}}


def _parse(doc):
    return spec.parse(doc, source="test.toml", base=DATA)


def test_tiny_spec_expands_to_the_grid_with_stable_distinct_ids():
    s = spec.load(DATA / "tiny_batch.toml")
    configs = runs.expand(s)
    assert len(configs) == 2 * 3
    assert {c.run.mount for c in configs} == {"dashboard", "console"}
    assert {c.run.seed for c in configs} == {1, 2, 3}
    ids = [c.run_id for c in configs]
    assert len(set(ids)) == len(ids)
    assert ids == [c.run_id for c in runs.expand(spec.load(DATA / "tiny_batch.toml"))]  # stable


def test_run_id_changes_with_the_vehicle_files_and_the_evaluation(tmp_path):
    for f in ("tiny_vehicle.toml", "tiny_plate.stl", "tiny_block.stl"):
        shutil.copy(DATA / f, tmp_path / f)
    a = runs.expand(spec.parse(_doc(), source="a", base=tmp_path))[0]
    text = (tmp_path / "tiny_vehicle.toml").read_text().replace("thickness_m = 0.0008", "thickness_m = 0.0009")
    (tmp_path / "tiny_vehicle.toml").write_text(text)
    b = runs.expand(spec.parse(_doc(), source="a", base=tmp_path))[0]
    assert a.run_id != b.run_id
    doc = _doc()
    doc["evaluation"]["train_fraction"] = 0.5
    c = runs.expand(spec.parse(doc, source="a", base=tmp_path))[0]
    assert c.run_id != b.run_id


def test_explicit_runs_and_defaults():
    doc = {"runs": [{"vehicle": "tiny_vehicle.toml", "seed": 4, "duration_s": 30, "rate_hz": 10}],
           "evaluation": {"methods": "all"}}
    s = _parse(doc)
    (r,) = s.runs
    assert (r.seed, r.mount, r.route.label, r.sensor, r.traffic) == (4, "dashboard", "calibration_town",
                                                                     "AK09916", True)
    assert "ellipse" in s.evaluation.methods


@pytest.mark.parametrize("grid, entry", [
    ({"vehicle": ["tiny_vehicle.toml", "hatchbak"]}, r"grid\.vehicle\[1\]: unknown vehicle 'hatchbak'"),
    ({"duration_s": [60, -5]}, r"grid\.duration_s\[1\]: -5: expected a drive length > 0"),
    ({"rate_hz": [0]}, r"grid\.rate_hz\[0\]"),
    ({"seed": [1, 2.5]}, r"grid\.seed\[1\]"),
    ({"seed": {"first": 1, "count": 0}}, r"grid\.seed\.count"),
    ({"mount": ["dashboard", "windshield"]}, r"grid\.mount\[1\]: mount 'windshield' needs the mount point"),
    ({"mount": ["nowhere"]}, r"grid\.mount\[0\]: unknown mount preset 'nowhere'"),
    ({"sensor": ["AK09916", "XYZ"]}, r"grid\.sensor\[1\]: unknown sensor 'XYZ'"),
    ({"route": ["nowhere_town"]}, r"grid\.route\[0\]: scenario 'nowhere_town'"),
    ({"route": [{"net": "missing.net.xml"}]}, r"grid\.route\[0\]\.net: file .*missing\.net\.xml not found"),
    ({"traffic": ["yes"]}, r"grid\.traffic\[0\]"),
    ({"colour": ["red"]}, r"\[grid\]: unknown key\(s\) 'colour'"),
])
def test_bad_grid_values_name_the_entry(grid, entry):
    with pytest.raises(InputError, match=r"batch spec test\.toml: " + entry):
        _parse(_doc(**grid))


def test_bad_runs_and_evaluation_name_the_entry():
    with pytest.raises(InputError, match=r"runs\[1\]\.duration_s: -1"):
        _parse({"runs": [{"vehicle": "tiny_vehicle.toml"}, {"vehicle": "tiny_vehicle.toml", "duration_s": -1}]})
    doc = _doc()
    doc["evaluation"] = {"methods": ["magnitude", "ouija"]}
    with pytest.raises(InputError, match=r"evaluation\.methods\[1\]: unknown method 'ouija'"):
        _parse(doc)
    doc["evaluation"] = {"metrics": ["heading_rmse_deg", "vibes"]}
    with pytest.raises(InputError, match=r"evaluation\.metrics\[1\]: unknown metric 'vibes'"):
        _parse(doc)
    doc["evaluation"] = {"train_fraction": 1.5}
    with pytest.raises(InputError, match=r"evaluation\.train_fraction"):
        _parse(doc)
    with pytest.raises(InputError, match="no runs"):
        _parse({"evaluation": {}})


def test_cli_bad_spec_fails_before_any_run(tmp_path, capsys):
    doc = tomllib.loads((DATA / "tiny_batch.toml").read_text())
    doc["grid"]["duration_s"] = [120, -10]
    doc["grid"]["vehicle"] = [str(DATA / "tiny_vehicle.toml")]
    lines = [f"[grid]"] + [f"{k} = {_toml(v)}" for k, v in doc["grid"].items()]
    (tmp_path / "bad.toml").write_text("\n".join(lines) + "\n")
    out = tmp_path / "out"
    assert main(["batch", "run", str(tmp_path / "bad.toml"), "--out", str(out), "--workers", "1"]) == 2
    err = capsys.readouterr().err
    assert "grid.duration_s[1]: -10" in err
    assert not out.exists()  # nothing started, nothing written


def _toml(v):
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {_toml(x)}" for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v + '"'
    return repr(v)
