"""The examples in the docstrings of the public API run and give what they show.

Only modules whose examples finish in a few seconds are listed (free-space drives: no field solve).
"""

from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = ["vehiclemag", "vehiclemag.chain", "vehiclemag.frames"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    res = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE, report=True)
    assert res.attempted > 0, f"{name}: no examples found"
    assert res.failed == 0, f"{name}: {res.failed} of {res.attempted} examples failed (see the output above)"
