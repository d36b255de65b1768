"""Bad input and faults, as a careless or hostile user makes them: one row per case of
docs/reliability.md (case, command, expected exit code, a fragment of the expected message).

Every case runs the CLI in this process (``vehiclemag.apps.cli.main``) on files made in a
temporary folder, and checks the exit code and that the message names what is wrong. A
user's mistake is exit 2 with one line on stderr and never a traceback; a valid run is exit 0.
"""

from __future__ import annotations

import gzip
import hashlib
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from vehiclemag.apps.cli import main
from vehiclemag.drive.demand import sumo_binary

DATA = Path(__file__).parent / "data" / "batch"


@dataclass(frozen=True)
class Case:
    name: str
    argv: tuple  # "{ws}" stands for the workspace folder
    code: int
    fragment: str  # in stderr (or stdout for code 0 when ``stream="out"``)
    stream: str = "err"
    unchanged: tuple = field(default=())  # workspace files that must keep their bytes


def _vehicle_variant(ws: Path, name: str, text: str) -> None:
    (ws / name).write_text(text)


@pytest.fixture(scope="module")
def ws(tmp_path_factory) -> Path:
    """The workspace: vehicles, specs, configs, logs and SUMO networks, good and bad."""
    ws = tmp_path_factory.mktemp("reliability")
    for f in ("tiny_vehicle.toml", "tiny_plate.stl", "tiny_block.stl"):
        shutil.copy(DATA / f, ws / f)
    car = (DATA / "tiny_vehicle.toml").read_text()
    _vehicle_variant(ws, "bool_thickness.toml", car.replace("thickness_m = 0.0008", "thickness_m = true"))
    _vehicle_variant(ws, "bool_mu.toml", car.replace('material = "body_steel"', "material = {mu_r = true}"))
    _vehicle_variant(ws, "components_table.toml",
                     '[vehicle]\nname = "t"\n\n[components]\nname = "roof"\nmesh = "tiny_plate.stl"\n'
                     'kind = "shell"\nthickness_m = 0.001\nmaterial = "body_steel"\n')
    _vehicle_variant(ws, "ragged.toml", car + '\n[[circuits]]\nname = "w"\npoints_m = [[0, 0, 0], [1, 0]]\n')
    (ws / "latin1.toml").write_bytes(car.replace("test vehicle", "v\u00e9hicule").encode("latin-1"))
    bad = ws / "bad_stl"
    bad.mkdir()
    shutil.copy(DATA / "tiny_vehicle.toml", bad / "tiny_vehicle.toml")
    shutil.copy(DATA / "tiny_plate.stl", bad / "tiny_plate.stl")
    (bad / "tiny_block.stl").write_bytes(bytes(range(256)) * 12)  # arbitrary bytes, 3072 of them

    spec = (DATA / "tiny_batch.toml").read_text()
    (ws / "spec.toml").write_text(spec)
    (ws / "spec_tf.toml").write_text(spec.replace("train_fraction = 0.7", "train_fraction = 0.5"))
    (ws / "spec_1e8.toml").write_text(spec.replace("count = 3", "count = 100000000"))
    (ws / "spec_float_count.toml").write_text(spec.replace("count = 3", "count = 1e8"))
    (ws / "spec_inf.toml").write_text(spec.replace("duration_s = [120]", "duration_s = [inf]"))
    (ws / "spec_runs_table.toml").write_text('[runs]\nvehicle = "tiny_vehicle.toml"\n')
    (ws / "spec_latin1.toml").write_bytes(("# r\u00e9sum\u00e9\n" + spec).encode("latin-1"))
    (ws / "experiment_latin1.toml").write_bytes('[experiment]\nname = "x"  # \u00e9\n'.encode("latin-1"))
    (ws / "mapping_latin1.toml").write_bytes('[time]\ncolumn = "t\u00e9"\n'.encode("latin-1"))
    (ws / "log.csv").write_text("t,x,y,z\n0,1,2,3\n")

    (ws / "empty.csv").write_bytes(b"")
    import pyarrow as pa
    import pyarrow.parquet as pq

    pq.write_table(pa.table({"a": list(range(1000))}), ws / "foreign.parquet")
    whole = (ws / "foreign.parquet").read_bytes()
    (ws / "truncated.parquet").write_bytes(whole[: len(whole) // 2])
    (ws / "a_folder").mkdir()
    _nets(ws)
    return ws


def _nets(ws: Path) -> None:
    gen = sumo_binary("netgenerate")
    grid = ws / "grid.net.xml"
    subprocess.run([gen, "--grid", "--grid.number", "4", "--grid.length", "150", "-o", grid],
                   check=True, capture_output=True)
    with open(grid, "rb") as src, gzip.open(ws / "grid.net.xml.gz", "wb") as dst:
        shutil.copyfileobj(src, dst)
    data = grid.read_bytes()
    (ws / "truncated.net.xml").write_bytes(data[: len(data) // 2])
    subprocess.run([gen, "--grid", "--grid.number", "4", "--grid.length", "150", "--default.allow", "vip",
                    "-o", ws / "vip.net.xml"], check=True, capture_output=True)
    # a two-way square (the ego's component) with a one-way dead-end spur out of each corner:
    # a target on a spur is reachable, but from there nothing is
    corners = {"a": (0, 0), "b": (300, 0), "c": (300, 300), "d": (0, 300)}
    nodes = dict(corners)
    edges = []
    for (u, v) in ("ab", "bc", "cd", "da"):
        edges += [(u + v, u, v), (v + u, v, u)]
    for k, (x, y) in corners.items():
        dx, dy = (1 if x else -1), (1 if y else -1)
        nodes[f"s{k}1"] = (x + 200 * dx, y + 100 * dy)
        nodes[f"s{k}2"] = (x + 400 * dx, y + 200 * dy)
        edges += [(f"s{k}1", k, f"s{k}1"), (f"s{k}2", f"s{k}1", f"s{k}2")]
    _netconvert(ws / "spurs.net.xml", nodes, edges)
    # two one-way edges in a row: the only route ends after 2 km
    _netconvert(ws / "chain.net.xml", {"a": (0, 0), "b": (1000, 0), "c": (2000, 0)},
                [("e", "a", "b"), ("f", "b", "c")])


def _netconvert(out: Path, nodes: dict, edges: list) -> None:
    d = out.parent
    (d / "n.nod.xml").write_text("<nodes>" + "".join(
        f'<node id="{n}" x="{x}" y="{y}"/>' for n, (x, y) in nodes.items()) + "</nodes>")
    (d / "n.edg.xml").write_text("<edges>" + "".join(
        f'<edge id="{e}" from="{u}" to="{v}" numLanes="1" speed="13.9"/>' for e, u, v in edges) + "</edges>")
    subprocess.run([sumo_binary("netconvert"), "-n", d / "n.nod.xml", "-e", d / "n.edg.xml", "-o", out],
                   check=True, capture_output=True)


DRIVE = ("drive", "--duration", "60", "--seed", "1", "--vehicle", "{ws}/tiny_vehicle.toml")
TRAJ = ("trajectory", "--anchor", "11.5", "48.1", "--duration", "60", "--seed", "1")
CASES = [
    # 2. configuration files: one validation helper
    Case("vehicle thickness_m = true", ("mounts", "--vehicle", "{ws}/bool_thickness.toml"), 2,
         "thickness_m must be > 0 [m], got true (a boolean is not a number)"),
    Case("vehicle mu_r = true", ("mounts", "--vehicle", "{ws}/bool_mu.toml"), 2,
         "mu_r must be a finite number, got true (a boolean is not a number)"),
    Case("vehicle [components] as a table", ("mounts", "--vehicle", "{ws}/components_table.toml"), 2,
         "[components] is a single table; write one [[components]] entry"),
    Case("vehicle TOML not UTF-8", ("mounts", "--vehicle", "{ws}/latin1.toml"), 2,
         "latin1.toml: not UTF-8 text (byte 0xe9 on line"),
    Case("vehicle ragged points_m", ("mounts", "--vehicle", "{ws}/ragged.toml"), 2,
         "circuit 'w': points_m[1] must be a list of 3 numbers, got [1, 0]"),
    Case("batch spec not UTF-8", ("batch", "run", "{ws}/spec_latin1.toml", "--out", "{ws}/o1", "--dry-run"), 2,
         "spec_latin1.toml: not UTF-8 text (byte 0xe9 on line 1)"),
    Case("batch spec [runs] as a table", ("batch", "run", "{ws}/spec_runs_table.toml", "--out", "{ws}/o1",
                                          "--dry-run"), 2, "[runs] is a single table"),
    Case("batch seed.count = 10^8", ("batch", "run", "{ws}/spec_1e8.toml", "--out", "{ws}/o1", "--dry-run"), 2,
         "grid.seed.count: 100000000: expected an integer in [1, 100,000]"),
    Case("batch seed.count = 1e8 (a float)", ("batch", "run", "{ws}/spec_float_count.toml", "--out", "{ws}/o1",
                                              "--dry-run"), 2, "grid.seed.count: 100000000.0: expected an integer"),
    Case("batch duration_s = inf", ("batch", "run", "{ws}/spec_inf.toml", "--out", "{ws}/o1", "--dry-run"), 2,
         "grid.duration_s[0]: inf: expected a drive length > 0 [s], finite"),
    Case("experiment config not UTF-8", ("experiment", "run", "{ws}/experiment_latin1.toml"), 2,
         "experiment_latin1.toml: not UTF-8 text"),
    Case("CSV mapping not UTF-8", ("evaluate", "{ws}/log.csv", "--format", "{ws}/mapping_latin1.toml"), 2,
         "mapping_latin1.toml: not UTF-8 text"),
    # 3. arguments and output paths, checked before the work
    Case("--duration inf", (*DRIVE, "--out", "{ws}/x.parquet", "--duration", "inf"), 2,
         "argument --duration: 'inf': expected a finite number > 0"),
    Case("--seed -1", (*DRIVE, "--out", "{ws}/x.parquet", "--seed", "-1"), 2,
         "argument --seed: '-1': expected an integer seed in [0, 2^31 - 1"),
    Case("--seed 2^40", (*DRIVE, "--out", "{ws}/x.parquet", "--seed", str(2**40)), 2,
         "argument --seed: '1099511627776': expected an integer seed"),
    Case("--heading-deg nan --json", ("field", "--heading-deg", "nan", "--json"), 2,
         "argument --heading-deg: 'nan': expected a finite number"),
    Case("--train-fraction 1.5", ("evaluate", "{ws}/log.csv", "--train-fraction", "1.5"), 2,
         "expected a fraction in (0, 1)"),
    Case("--point with nan", ("field", "--point", "0", "nan", "1"), 2, "argument --point"),
    Case("drive --out in a missing folder", (*DRIVE, "--out", "{ws}/nowhere/x.parquet"), 2,
         "the folder {ws}/nowhere does not exist"),
    Case("drive --out at a folder", (*DRIVE, "--out", "{ws}/a_folder"), 2, "a_folder: is a folder"),
    Case("drive --out = the vehicle TOML", (*DRIVE, "--out", "{ws}/tiny_vehicle.toml"), 2,
         "is an input of this command", unchanged=("tiny_vehicle.toml",)),
    Case("drive --csv at a folder", (*DRIVE, "--out", "{ws}/x.parquet", "--csv", "{ws}/a_folder"), 2,
         "--csv {ws}/a_folder: is a folder"),
    Case("trajectory --out = the net", (*TRAJ, "--net", "{ws}/grid.net.xml", "--out", "{ws}/grid.net.xml"), 2,
         "is an input of this command", unchanged=("grid.net.xml",)),
    Case("calibrate --out at a folder", ("calibrate", "{ws}/log.csv", "--method", "paper", "--out",
                                         "{ws}/a_folder"), 2, "--out {ws}/a_folder: is a folder"),
    Case("demo --out at a file", ("demo", "--out", "{ws}/log.csv"), 2, "is a file; expected a folder"),
    Case("batch --out at a file", ("batch", "run", "{ws}/spec.toml", "--out", "{ws}/log.csv"), 2,
         "is a file; expected a folder"),
    # 4. real road networks
    Case("gzipped net", (*TRAJ, "--net", "{ws}/grid.net.xml.gz", "--out", "{ws}/gz.parquet", "--json"), 0,
         '"end_reason": "duration"', stream="out"),
    Case("net open to vip only", (*TRAJ, "--net", "{ws}/vip.net.xml", "--out", "{ws}/v.parquet"), 2,
         "no edge open to vehicle class 'passenger'; its lanes allow: vip (choose one with --vclass)"),
    Case("net open to vip, --vclass vip", (*TRAJ, "--net", "{ws}/vip.net.xml", "--vclass", "vip", "--out",
                                           "{ws}/v.parquet", "--json"), 0, '"end_reason": "duration"', stream="out"),
    Case("truncated net", (*TRAJ, "--net", "{ws}/truncated.net.xml", "--out", "{ws}/t.parquet"), 2,
         "truncated.net.xml: malformed XML"),
    Case("dead-end spurs, seed 3", (*TRAJ, "--net", "{ws}/spurs.net.xml", "--duration", "200", "--seed", "3",
                                    "--out", "{ws}/s.parquet", "--json"), 0, '"end_reason": "duration"', stream="out"),
    Case("dead-end spurs, seed 4", (*TRAJ, "--net", "{ws}/spurs.net.xml", "--duration", "200", "--seed", "4",
                                    "--out", "{ws}/s.parquet", "--json"), 0, '"end_reason": "duration"', stream="out"),
    Case("drive shorter than asked", (*TRAJ, "--net", "{ws}/chain.net.xml", "--duration", "600", "--out",
                                      "{ws}/c.parquet", "--json"), 0, "s of the 600 s asked for (end: route_end)"),
    # 5. messages that name the file and what was expected
    Case("truncated Parquet log", ("evaluate", "{ws}/truncated.parquet"), 2,
         "truncated.parquet: a Parquet file cut short"),
    Case("Parquet of another program", ("evaluate", "{ws}/foreign.parquet"), 2,
         "a Parquet file without 'vehiclemag' metadata"),
    Case("empty log file", ("evaluate", "{ws}/empty.csv"), 2, "empty.csv: an empty file (0 bytes)"),
    Case("random bytes as STL", ("mounts", "--vehicle", "{ws}/bad_stl/tiny_vehicle.toml"), 2,
         "tiny_block.stl: not an STL file: neither binary STL"),
]


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_case(case: Case, ws: Path, capsys):
    before = {f: hashlib.sha256((ws / f).read_bytes()).hexdigest() for f in case.unchanged}
    argv = [a.replace("{ws}", str(ws)) for a in case.argv]
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse
        code = exc.code
    out, err = capsys.readouterr()
    assert code == case.code, (out, err)
    assert "Traceback" not in err
    text = out if case.stream == "out" else err
    assert case.fragment.replace("{ws}", str(ws)) in text, text
    for f, h in before.items():
        assert hashlib.sha256((ws / f).read_bytes()).hexdigest() == h, f"{f} was overwritten"
