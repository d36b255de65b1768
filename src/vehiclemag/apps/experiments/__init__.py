"""Research experiments: one module per experiment, a TOML configuration each, one runner.

=====================  ===========================================================
experiment             what it measures
=====================  ===========================================================
``seed_monte_carlo``   the source paper's Monte Carlo (its Fig. 3 and Table 1) for
                       every calibrator, at several noise levels, with the CRLB
``mount_placement``    |b|, soft-iron anisotropy, current sensitivity and heading
                       RMSE over a grid of phone positions in each vehicle's cabin
``route_coverage``     calibration quality against the heading coverage and length
                       of the calibration drive
``disturbances``       heading error against traffic, EV traction current and
                       switched 12 V loads, and what the online estimator recovers
=====================  ===========================================================

The ``disturbances`` experiment lives in :mod:`~vehiclemag.apps.experiments.disturbance_study`
(the disturbance models it varies are :mod:`vehiclemag.sensing.disturbances`). Each module
declares ``PARAMETERS`` (its configuration schema, see :mod:`vehiclemag.apps.experiments.config`)
and ``run(params, ctx) -> Output``; the runner (:func:`vehiclemag.apps.experiments.runner.run_experiment`)
validates the file once and writes ``DIR/tables`` (CSV and Parquet), ``DIR/figures`` (PNG) and
``DIR/summary.md``. Every simulated drive goes through :class:`vehiclemag.chain.DriveChain`.
"""

from __future__ import annotations

import importlib

#: Experiment name -> module.
EXPERIMENTS = {
    "seed_monte_carlo": "vehiclemag.apps.experiments.seed_monte_carlo",
    "mount_placement": "vehiclemag.apps.experiments.mount_placement",
    "route_coverage": "vehiclemag.apps.experiments.route_coverage",
    "disturbances": "vehiclemag.apps.experiments.disturbance_study",
    "sim_to_real": "vehiclemag.apps.experiments.sim_to_real",
}


def experiment_module(name: str):
    return importlib.import_module(EXPERIMENTS[name])


__all__ = ["EXPERIMENTS", "experiment_module"]
