#!/usr/bin/env bash
# RLlib's tests in a virtual environment of their own: RLlib 2.61 pins gymnasium 1.2.2, which would
# downgrade the test extra's gymnasium in .venv. In .venv those tests skip; here they train.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
python3 -m venv .venv-rllib
.venv-rllib/bin/pip install -q -c constraints.txt -e . 'ray[rllib]==2.61.0' pytest
.venv-rllib/bin/python -m pytest tests/env/test_rllib_training.py tests/env/test_clients.py -k rllib
