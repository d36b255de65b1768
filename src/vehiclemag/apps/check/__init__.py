"""``vehiclemag check``: calibration accuracy as a CI check, for the built-in and the users' calibrators.

:mod:`.suite` reads a suite (cases and thresholds), :mod:`.run` scores calibrators on it
exactly as ``vehiclemag evaluate`` does, :mod:`.report` prints the table and writes JSON and
JUnit XML. :mod:`vehiclemag.testing` wraps it for a calibration library's own pytest suite.
"""

from vehiclemag.apps.check.run import Outcome, run_suite  # noqa: F401
from vehiclemag.apps.check.suite import Case, Suite, Thresholds, load_suite, resolve_suite_path  # noqa: F401
