"""Memory and time of ``vehiclemag batch run --dry-run --json`` against the number of runs in the
spec, up to the limit a spec may hold (vehiclemag.apps.batch.spec.MAX_RUNS); prints JSON.

Each size runs in a fresh process (peak RSS from getrusage of that child), on the tiny test
vehicle, two mounts x N/2 seeds.

    PYTHONPATH=src python benchmarks/bench_batch_dry_run.py
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

DATA = Path(__file__).resolve().parent.parent / "tests" / "data" / "batch"
CHILD = """
import resource, subprocess, sys, time
t0 = time.perf_counter()
p = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
print(p.returncode, time.perf_counter() - t0, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
"""


def measure(folder: Path, runs: int) -> dict:
    text = (DATA / "tiny_batch.toml").read_text().replace("count = 3", f"count = {runs // 2}")
    spec = folder / f"spec_{runs}.toml"
    spec.write_text(text)
    cmd = [sys.executable, "-m", "vehiclemag.apps.cli", "batch", "run", str(spec), "--out",
           str(folder / f"out_{runs}"), "--dry-run", "--json"]
    out = subprocess.run([sys.executable, "-c", CHILD, *cmd], capture_output=True, text=True, check=True).stdout
    code, seconds, rss_kib = out.split()
    return {"runs": runs, "exit": int(code), "seconds": round(float(seconds), 2),
            "peak_rss_MiB": round(int(rss_kib) / 1024, 1)}


def main() -> None:
    from vehiclemag.apps.batch.spec import MAX_RUNS

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        for f in ("tiny_vehicle.toml", "tiny_plate.stl", "tiny_block.stl"):
            shutil.copy(DATA / f, folder / f)
        rows = [measure(folder, n) for n in (6, 1_000, 10_000, MAX_RUNS, 2 * MAX_RUNS)]
    print(json.dumps({"max_runs": MAX_RUNS, "sizes": rows, "measured_at": time.strftime("%Y-%m-%d")}, indent=1))


if __name__ == "__main__":
    main()
