"""The ``firescape`` command line (see ``firescape.cli.main``)."""

from firescape.cli.main import main

__all__ = ["main"]
