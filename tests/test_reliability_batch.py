"""Faults around the work rather than in the input: batch folders (resume, move, two batches at
once, a killed batch), the cache folder, JSON output and a closed pipe. Rows of
docs/reliability.md, as in tests/test_reliability.py: a setup, the command, the exit code and
a fragment of the message."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from contextlib import ExitStack
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from vehiclemag.apps.batch import runs, spec, store
from vehiclemag.apps.batch.driver import plan
from vehiclemag.apps.cli import main

DATA = Path(__file__).parent / "data" / "batch"
ROOT = Path(__file__).parent.parent


def _copy_batch(folder: Path, spec_text: str | None = None) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for f in ("tiny_vehicle.toml", "tiny_plate.stl", "tiny_block.stl"):
        shutil.copy(DATA / f, folder / f)
    text = (DATA / "tiny_batch.toml").read_text()
    (folder / "spec.toml").write_text(spec_text(text) if spec_text else text)
    return folder / "spec.toml"


def _started_folder(ws: Path, name: str) -> Path:
    """A batch folder as ``batch run`` leaves it once started (its manifest), from ws/a/spec.toml."""
    s = spec.load(ws / "a" / "spec.toml")
    configs = runs.expand(s)
    out = ws / name
    store.write_manifest(out, {"name": s.name, "run_ids": [c.run_id for c in configs], "plan": plan(s, configs),
                               "methods": list(s.evaluation.methods), "metrics": list(s.evaluation.metrics)})
    return out


def _hold_lock(ws: Path, stack: ExitStack, monkeypatch) -> None:
    stack.enter_context(store.folder_lock(ws / "locked"))


def _unwritable_cache(ws: Path, stack: ExitStack, monkeypatch) -> None:
    (ws / "plain_file").write_text("")
    monkeypatch.setenv("VEHICLEMAG_CACHE", str(ws / "plain_file" / "cache"))


def _full_disk(ws: Path, stack: ExitStack, monkeypatch) -> None:
    import errno

    def no_space(*args, **kwargs):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setenv("VEHICLEMAG_CACHE", str(ws / "full_cache"))
    monkeypatch.setattr(np, "savez", no_space)


@dataclass(frozen=True)
class Case:
    name: str
    setup: object  # (ws, ExitStack, monkeypatch) -> None, or None
    argv: tuple
    code: int
    fragment: str
    stream: str = "err"


FIELD = ("field", "--vehicle", "{ws}/a/tiny_vehicle.toml", "--mount", "dashboard", "--json")
CASES = [
    Case("--resume with another spec", lambda ws, *_: _started_folder(ws, "started"),
         ("batch", "run", "{ws}/b/spec.toml", "--out", "{ws}/started", "--resume", "--dry-run"), 2,
         "this spec is not the one the folder was started with: evaluation.train_fraction 0.7 -> 0.5"),
    Case("--resume after moving the folder", lambda ws, *_: _started_folder(ws, "moved_out"),
         ("batch", "run", "{ws}/moved/spec.toml", "--out", "{ws}/moved_out", "--resume", "--dry-run"), 0,
         "6 runs", stream="out"),
    Case("second batch into one --out", _hold_lock,
         ("batch", "run", "{ws}/a/spec.toml", "--out", "{ws}/locked", "--workers", "1", "--no-progress"), 2,
         "another batch is writing this folder (pid"),
    Case("cache folder not writable", _unwritable_cache, FIELD, 0,
         "vehiclemag: warning: cache folder {ws}/plain_file/cache not writable (Not a directory)"),
    Case("cache disk full", _full_disk, FIELD, 0, "not writable (No space left on device); the result is not cached"),
]


@pytest.fixture(scope="module")
def ws(tmp_path_factory) -> Path:
    ws = tmp_path_factory.mktemp("reliability_batch")
    _copy_batch(ws / "a")
    _copy_batch(ws / "b", lambda t: t.replace("train_fraction = 0.7", "train_fraction = 0.5"))
    _copy_batch(ws / "moved")  # the same files in another folder: the same run ids
    return ws


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_case(case: Case, ws: Path, capsys, monkeypatch):
    argv = [a.replace("{ws}", str(ws)) for a in case.argv]
    with ExitStack() as stack:
        if case.setup is not None:
            case.setup(ws, stack, monkeypatch)
        try:
            code = main(argv)
        except SystemExit as exc:
            code = exc.code
    out, err = capsys.readouterr()
    assert code == case.code, (out, err)
    assert "Traceback" not in err
    assert case.fragment.replace("{ws}", str(ws)) in (out if case.stream == "out" else err)


def test_cache_failure_still_returns_the_answer(ws, monkeypatch, capsys):
    """The unwritable-cache run prints the same field as a run with a working cache."""
    argv = [a.replace("{ws}", str(ws)) for a in FIELD]
    monkeypatch.setenv("VEHICLEMAG_CACHE", str(ws / "good_cache"))
    assert main(argv) == 0
    good = json.loads(capsys.readouterr().out)
    _unwritable_cache(ws, None, monkeypatch)
    assert main(argv) == 0
    assert json.loads(capsys.readouterr().out) == good


def test_run_ids_do_not_depend_on_the_folder(ws):
    a = [c.run_id for c in runs.expand(spec.load(ws / "a" / "spec.toml"))]
    moved = [c.run_id for c in runs.expand(spec.load(ws / "moved" / "spec.toml"))]
    assert a == moved and len(set(a)) == 6


def test_json_writes_null_for_nan_and_inf(capsys):
    from vehiclemag.apps.commands._output import print_json

    print_json({"rmse_deg": float("nan"), "v": np.array([1.0, np.inf]), "k": np.float64("-inf")})
    assert json.loads(capsys.readouterr().out) == {"rmse_deg": None, "v": [1.0, None], "k": None}


def _env():
    return dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")]))


def test_closed_pipe_is_no_traceback(tmp_path):
    """``vehiclemag ... --json | head``: the reader is gone before the output; exit 1, nothing on stderr."""
    spec_path = _copy_batch(tmp_path)
    cmd = [sys.executable, "-m", "vehiclemag.apps.cli", "batch", "run", str(spec_path), "--out",
           str(tmp_path / "o"), "--dry-run", "--json"]
    proc = subprocess.Popen(cmd, env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()  # no reader left: the first write fails (EPIPE)
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 1
    assert "Traceback" not in err and "BrokenPipe" not in err, err


def test_orphan_workers_stop_when_the_batch_is_killed(tmp_path):
    """SIGKILL of the main process: its pool workers exit within a few seconds."""
    script = tmp_path / "pool.py"
    script.write_text(textwrap.dedent("""
        import os, sys, time
        from vehiclemag.apps.batch.executors import LocalExecutor

        def work(x):
            # One write() of the whole line: the two workers share the pipe, and print's
            # separate writes of the number and the newline can interleave between them.
            os.write(1, f"{os.getpid()}\\n".encode())
            time.sleep(600)

        if __name__ == "__main__":
            with LocalExecutor(2) as ex:
                for _ in ex.map_unordered(work, range(2)):
                    pass
    """))
    proc = subprocess.Popen([sys.executable, str(script)], env=_env(), stdout=subprocess.PIPE, text=True,
                            cwd=tmp_path)
    workers: list[int] = []
    try:
        workers += [int(proc.stdout.readline()) for _ in range(2)]
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
        deadline = time.monotonic() + 20
        alive = workers
        while alive and time.monotonic() < deadline:
            time.sleep(0.2)
            alive = [p for p in workers if _alive(p)]
        assert not alive, f"workers {alive} still running after their batch was killed"
    finally:
        for p in workers:
            if _alive(p):
                os.kill(p, signal.SIGKILL)


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False
