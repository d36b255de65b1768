"""Calibration accuracy checks inside a calibration library's own test suite.

Three lines in a test file::

    from vehiclemag.testing import assert_calibrator_passes

    def test_my_calibrator_on_the_smoke_suite():
        assert_calibrator_passes(MyCalibrator(), suite="smoke")

``calibrator`` is anything ``vehiclemag check --calibrator`` takes, or a Calibrator object
or plain ``fit(b_T, data)`` function. The cases run in the test's process (objects defined
in a test module need no pickling); field solves are cached on disk as for every run.
"""

from __future__ import annotations

from vehiclemag.apps.check.run import Outcome, run_suite
from vehiclemag.apps.check.suite import load_suite, resolve_suite_path


class CalibrationCheckFailed(AssertionError):
    """Raised with a readable table of the failing cases."""


def check_calibrator(calibrator, suite: str = "smoke") -> list[Outcome]:
    """The outcomes of ``calibrator`` on ``suite`` (a shipped suite name or a TOML path)."""
    return run_suite(load_suite(resolve_suite_path(str(suite))), [calibrator], workers=1)


def assert_calibrator_passes(calibrator, suite: str = "smoke") -> list[Outcome]:
    """Fail the calling test, naming each case, figure and threshold, unless every case passes."""
    outcomes = check_calibrator(calibrator, suite)
    failed = [o for o in outcomes if not o.passed]
    if failed:
        lines = [f"{len(failed)} of {len(outcomes)} checks of suite {suite!r} failed:"]
        lines += [f"  {o.test_name}: {o.error or '; '.join(o.failures)}" for o in failed]
        raise CalibrationCheckFailed("\n".join(lines))
    return outcomes
