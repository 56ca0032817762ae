"""Seeds held out: training (and record-demos) never plays a table's or a selection's seed, whatever
the run's seed, number of envs and length; ship-policy evaluates on the selection seeds."""

from __future__ import annotations

import inspect
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "rl"))
from test_trainer import tiny  # noqa: E402

from firescape.cli.main import build_parser  # noqa: E402
from firescape.env.vector import SEED_STRIDE  # noqa: E402
from firescape.evaluation.shipping import ship_policy  # noqa: E402
from firescape.rl.demos import record_demos  # noqa: E402
from firescape.rl.trainer import Trainer, epoch_seed  # noqa: E402
from firescape.seeds import (  # noqa: E402
    EPOCH_SEED_MODULUS,
    MAX_TRAINING_ENVS,
    SELECTION_SEEDS,
    TABLE_SEEDS,
    TRAINING_SEEDS,
    SeedRangeError,
    check_training_envs,
    training_seed,
)
from firescape.sim.config import ConfigError  # noqa: E402


def _held_out(seed: int) -> bool:
    return seed not in TABLE_SEEDS and seed not in SELECTION_SEEDS and seed in TRAINING_SEEDS


def test_the_three_ranges_do_not_overlap() -> None:
    assert TABLE_SEEDS.stop <= SELECTION_SEEDS.start and SELECTION_SEEDS.stop <= TRAINING_SEEDS.start
    assert (TABLE_SEEDS.start, TABLE_SEEDS.stop) == (0, 200)
    assert (SELECTION_SEEDS.start, SELECTION_SEEDS.stop) == (1_000_000, 2_000_000)
    assert TRAINING_SEEDS.start == 10**9


@pytest.mark.parametrize("run_seed", [0, 1, 199, 1_000_000, 10**9, EPOCH_SEED_MODULUS - 1, 2**40])
@pytest.mark.parametrize("env_epoch", [0, 1, 7, 20_505, 10**7])
def test_every_seed_a_run_can_play_is_a_training_seed(run_seed: int, env_epoch: int) -> None:
    base = epoch_seed(run_seed, env_epoch)
    # the first and the last seed of the first env and of the most envs a run may have
    for env in (0, 1, MAX_TRAINING_ENVS - 1):
        for episode in (0, 1, SEED_STRIDE - 1):
            assert _held_out(base + env * SEED_STRIDE + episode)


@pytest.mark.parametrize(
    ("run_seed", "num_envs"), [(0, 1), (0, 4), (3, 3), (199, 2), (1_000_000, 5), (2**31, 2)]
)
def test_a_trainers_envs_play_training_seeds_in_every_env_epoch(
    run_seed: int, num_envs: int, tmp_path
) -> None:
    trainer = Trainer(tiny(seed=run_seed, num_envs=num_envs), tmp_path / "run", progress=False)
    try:
        for env_epoch in (0, 1, 2, 12_345):
            trainer.env_epoch = env_epoch
            trainer._reset_envs()
            seeds = [int(s) for s in trainer.infos["episode_seed"]]
            assert len(set(seeds)) == num_envs and all(_held_out(s) for s in seeds)
            assert seeds[0] == epoch_seed(run_seed, env_epoch)
    finally:
        trainer.venv.close()


def test_a_short_training_run_plays_only_training_seeds(tmp_path) -> None:
    seen: set[int] = set()

    def watch(trainer: Trainer) -> None:
        seen.update(int(s) for s in trainer.infos["episode_seed"])

    trainer = Trainer(tiny(seed=0, max_steps=256), tmp_path / "run", progress=False, on_update=watch)
    try:
        trainer.run()
    finally:
        trainer.venv.close()
    assert seen and all(_held_out(s) for s in seen)


def test_more_envs_than_keep_their_seeds_in_range_is_an_error_and_so_is_an_env_running_into_the_next() -> (
    None
):
    check_training_envs(MAX_TRAINING_ENVS)
    with pytest.raises(SeedRangeError, match=f"num_envs {MAX_TRAINING_ENVS + 1}"):
        check_training_envs(MAX_TRAINING_ENVS + 1)
    with pytest.raises(ConfigError, match="num_envs: at most"):
        tiny(num_envs=MAX_TRAINING_ENVS + 1, workers=0)
    with pytest.raises(SeedRangeError, match="training seed offset"):
        training_seed(len(TRAINING_SEEDS))
    with pytest.raises(SeedRangeError, match="training seed offset"):
        training_seed(-1)
    from firescape.env.vector import _Batch

    envs = _Batch.__new__(_Batch)  # only its seed bookkeeping
    envs.indices, envs.base_seed, envs.episodes = [0, 1], TRAINING_SEEDS.start, [SEED_STRIDE - 1, SEED_STRIDE]
    assert envs._seed_of(0) == TRAINING_SEEDS.start + SEED_STRIDE - 1
    with pytest.raises(SeedRangeError, match="the next env's first seed"):
        envs._seed_of(1)


def test_record_demos_plays_training_seeds_and_refuses_to_leave_them(tmp_path) -> None:
    env = {"fire": "random", "population": 6, "sim": {"max_duration_s": 20.0}}
    demos, _ = record_demos(2, tmp_path / "d.npz", env=env, seed=5)
    assert demos.meta["seeds"] == [TRAINING_SEEDS.start + 5, TRAINING_SEEDS.start + 6]
    with pytest.raises(SeedRangeError, match="training seed offset"):
        record_demos(2, tmp_path / "x.npz", env=env, seed=len(TRAINING_SEEDS) - 1)


def test_ship_policy_evaluates_on_the_selection_seeds_by_default() -> None:
    default = inspect.signature(ship_policy).parameters["seed"].default
    args = build_parser().parse_args(["ship-policy", "results/x", "--name", "rlr-b"])
    episodes = inspect.signature(ship_policy).parameters["episodes"].default
    assert default == args.seed == SELECTION_SEEDS.start and episodes == args.eval_episodes
    assert all(s in SELECTION_SEEDS for s in range(args.seed, args.seed + args.eval_episodes))
