"""Package layout (everything else is in pyproject.toml).

The top-level ``meshes/`` and ``routes/`` folders are the canonical copies of
the vehicle presets and SUMO scenarios; they ship inside the wheel as the data
packages ``vehiclemag._meshes`` and ``vehiclemag._routes`` so that presets work
from a non-editable install (see :mod:`vehiclemag.resources`).
"""

from setuptools import find_packages, setup

setup(
    packages=find_packages("src") + ["vehiclemag._meshes", "vehiclemag._routes", "vehiclemag._suites"],
    package_dir={"": "src", "vehiclemag._meshes": "meshes", "vehiclemag._routes": "routes",
                 "vehiclemag._suites": "suites"},
)
