"""Shared fixtures: a tiny straight-road SUMO network built with netconvert (fast, ~0.1 s)."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from vehiclemag.drive.demand import EGO_VTYPE_XML, sumo_binary


@pytest.fixture(scope="session")
def straight_net(tmp_path_factory) -> Path:
    """Two one-lane edges east along y = 0: e (0..1000 m), f (1000..2000 m), no projection."""
    d = tmp_path_factory.mktemp("straight")
    (d / "n.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="1000" y="0"/><node id="c" x="2000" y="0"/></nodes>')
    (d / "n.edg.xml").write_text(
        '<edges><edge id="e" from="a" to="b" numLanes="1" speed="13.89"/>'
        '<edge id="f" from="b" to="c" numLanes="1" speed="13.89"/></edges>')
    net = d / "straight.net.xml"
    subprocess.run([sumo_binary("netconvert"), "-n", d / "n.nod.xml", "-e", d / "n.edg.xml", "-o", net,
                    "--no-turnarounds", "true"], check=True, capture_output=True)
    return net


def write_routes(path: Path, body: str) -> Path:
    path.write_text(f'<routes>\n{EGO_VTYPE_XML}\n<vType id="blocker" length="4.5"/>\n{body}\n</routes>\n')
    return path


@pytest.fixture(scope="session", autouse=True)
def _session_cache(tmp_path_factory):
    """Every test run uses its own on-disk response cache (never ~/.cache), shared by tests."""
    import os

    path = tmp_path_factory.mktemp("vehiclemag-cache")
    old = os.environ.get("VEHICLEMAG_CACHE")
    os.environ["VEHICLEMAG_CACHE"] = str(path)
    yield path
    if old is None:
        os.environ.pop("VEHICLEMAG_CACHE", None)
    else:
        os.environ["VEHICLEMAG_CACHE"] = old


@pytest.fixture(scope="session")
def reference_drive_log(_session_cache):
    """The fixed simulated drive of the accuracy checks (one per test session; the first
    hatchback solve takes ~30-120 s)."""
    from vehiclemag.drive.reference_drive import reference_drive

    return reference_drive()


@pytest.fixture(scope="session")
def reference_drive_path(reference_drive_log, tmp_path_factory) -> Path:
    return reference_drive_log.save_parquet(tmp_path_factory.mktemp("refdrive") / "drive.parquet")
