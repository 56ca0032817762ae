"""The Ray backend plays the same episodes as the local process pool."""

from __future__ import annotations

import pytest

from firescape.building import generate_building
from firescape.evaluation.runner import run_episodes

ray = pytest.importorskip("ray")


def test_ray_backend_gives_the_same_rows_as_the_local_backend(tmp_path) -> None:
    b = generate_building(4, rows=20, cols=24, population_per_floor=5)
    seeds = range(3)
    local = run_episodes(b, ["none", "greedy"], ["random"], seeds, progress=False, workers=2)
    on_ray = run_episodes(
        b,
        ["none", "greedy"],
        ["random"],
        seeds,
        progress=False,
        workers=2,
        backend="ray",
        csv_path=tmp_path / "rows.csv",
    )
    assert on_ray == local
    assert not ray.is_initialized()  # the runner shut down the local Ray it started


def test_unknown_backend_and_misplaced_address_are_refused() -> None:
    b = generate_building(4, rows=20, cols=24, population_per_floor=5)
    with pytest.raises(ValueError, match="backend"):
        run_episodes(b, "none", "random", [0], progress=False, backend="spark")
    with pytest.raises(ValueError, match="address"):
        run_episodes(b, "none", "random", [0], progress=False, address="auto")
