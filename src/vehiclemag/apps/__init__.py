"""Applications on top of the library: the CLI and its commands, the demo, experiments, batch runs, plots."""
