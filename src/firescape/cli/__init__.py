"""The ``firescape`` command line; the entry point is ``firescape.cli.main.main``."""
