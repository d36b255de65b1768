"""The ``vehiclemag`` console script: one subcommand per module in :mod:`vehiclemag.apps.commands`.

Each command module defines ``register(subparsers)``, which adds its parser and
sets ``func`` (called with the parsed arguments, returning an exit code).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import warnings

from vehiclemag import __version__
from vehiclemag.errors import VehiclemagError

#: Command modules, in the order ``--help`` lists them.
COMMAND_MODULES = (
    "vehiclemag.apps.commands.vehicles",
    "vehiclemag.apps.commands.mesh",
    "vehiclemag.apps.commands.field",
    "vehiclemag.apps.commands.routes",
    "vehiclemag.apps.commands.trajectory",
    "vehiclemag.apps.commands.mounts",
    "vehiclemag.apps.commands.sensors",
    "vehiclemag.apps.commands.drive",
    "vehiclemag.apps.commands.calibrate",
    "vehiclemag.apps.commands.evaluate",
    "vehiclemag.apps.commands.check",
    "vehiclemag.apps.commands.demo",
    "vehiclemag.apps.commands.experiment",
    "vehiclemag.apps.commands.batch",
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="vehiclemag",
        description=(
            "Physics-based simulator of the magnetic field a phone magnetometer sees "
            "inside a vehicle, and a test bench for heading calibration."
        ),
    )
    parser.add_argument("--version", action="version", version=f"vehiclemag {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def _warning_line(message, category, filename, lineno, file=None, line=None):
    print(f"vehiclemag: warning: {message}", file=sys.stderr)


def _quiet_stdout() -> None:
    """After the reader of stdout went away (``vehiclemag ... | head``): send what is still
    buffered nowhere, so that the interpreter's final flush does not raise again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):  # stdout without a file descriptor (tests)
        pass


def main(argv=None) -> int:
    """Run one command: exit 0 on success, 2 on a user's mistake (one line on stderr, no
    traceback), 1 when stdout was closed by its reader, 130 on Ctrl-C."""
    parser = build_parser()
    args = parser.parse_args(argv)
    warnings.showwarning = _warning_line
    try:
        code = int(args.func(args) or 0)
        sys.stdout.flush()  # a closed pipe shows here, not in the interpreter's exit
        return code
    except VehiclemagError as err:
        print(f"vehiclemag {args.command}: error: {err}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        _quiet_stdout()
        return 1
    except KeyboardInterrupt:
        print(f"vehiclemag {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
