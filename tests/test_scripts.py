"""The diagnosis scripts under ``scripts/`` run and account for everybody."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_deaths_by_stairwell_accounts_for_every_person_of_every_episode() -> None:
    env = {**os.environ, "NUMBA_NUM_THREADS": "1"}
    out = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "deaths_by_stairwell.py"), "--strategy", "greedy"]
        + ["--level", "L3", "--episodes", "2"],
        capture_output=True,
        text=True,
        env=env,
        check=True,
        timeout=600,
    ).stdout
    rows = [line.split() for line in out.splitlines()[2:]]
    assert sum(float(r[-1]) for r in rows) == 60.0  # the default building's people, per episode
    assert {r[0] for r in rows} <= {"north", "south", "none"} and {r[3] for r in rows} & {"evacuated"}
    assert all(r[2] in ("team", "alone") for r in rows)
    assert any(r[0] != "none" and r[1] in ("2", "3") for r in rows)  # people came down the stairs
