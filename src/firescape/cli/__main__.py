"""``python -m firescape.cli``: the same as the ``firescape`` command."""

import sys

from firescape.cli.main import main

sys.exit(main())
