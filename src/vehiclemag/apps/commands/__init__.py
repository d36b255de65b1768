"""CLI subcommands, one module each (see :mod:`vehiclemag.apps.cli`)."""
