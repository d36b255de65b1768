"""Batch drive simulations: a TOML spec of factors → many runs → a Parquet dataset → a report.

============  ==============================================================
module        what
============  ==============================================================
spec          the spec file: factors (grid / explicit runs), evaluation; validated once
runs          run ids (hash of the full configuration) and the run function
evaluate      the adapter to the evaluation (per-method heading metrics)
executors     one ``Executor`` interface: local process pool (default) or Dask
store         DIR/results/ and DIR/failures/: Parquet parts written atomically
driver        runs a spec on an executor with resume, progress and failure capture
report        per factor level, quantiles of the heading RMSE per method; a figure
============  ==============================================================
"""
