"""Which episode seeds are for what (the house rule), so that no episode is used twice for two ends:

- ``TABLE_SEEDS`` (0-199): the published tables (Experiment 2, ``docs/measured/``);
- ``SELECTION_SEEDS`` (1,000,000-1,999,999): anything chosen by looking at results (a policy, a
  feature, a setting), ``ship-policy``'s evaluation among them;
- ``TRAINING_SEEDS`` (10^9 and above): every episode a training run or ``record-demos`` plays.

Training seeds are ``TRAINING_SEEDS.start`` plus an offset (:func:`training_seed`): a run's seed
moved by its env epoch, taken modulo ``2**31 - 1`` (``firescape.rl.trainer``), plus the env's
index times ``firescape.env.vector.SEED_STRIDE`` plus the episode's count since the env's last
reset. They stay below ``TRAINING_SEEDS.stop`` (the int64 that holds an episode seed) for any seed
and length of run, with up to ``MAX_TRAINING_ENVS`` envs; more is an error, as is an env playing
``SEED_STRIDE`` episodes between two resets (its seeds would run into the next env's).
"""

from __future__ import annotations

TABLE_SEEDS = range(0, 200)
SELECTION_SEEDS = range(1_000_000, 2_000_000)
TRAINING_SEEDS = range(10**9, 2**63)  # an episode seed is held in int64

EPOCH_SEED_MODULUS = 2**31 - 1  # a run's seed, moved per env epoch, is taken modulo this
ENV_SEED_STRIDE = 1_000_003  # the seeds of env i start at i * ENV_SEED_STRIDE (env.vector.SEED_STRIDE)
# the most envs whose every seed stays in TRAINING_SEEDS (each env playing < ENV_SEED_STRIDE
# episodes between resets)
MAX_TRAINING_ENVS = (TRAINING_SEEDS.stop - TRAINING_SEEDS.start - EPOCH_SEED_MODULUS) // ENV_SEED_STRIDE


class SeedRangeError(ValueError):
    """Seeds that would leave the range their use is given; the message says which and why."""


def training_seed(offset: int) -> int:
    """The training seed at ``offset`` (>= 0) into ``TRAINING_SEEDS``; an error past its end."""
    if offset < 0 or TRAINING_SEEDS.start + offset >= TRAINING_SEEDS.stop:
        raise SeedRangeError(
            f"training seed offset {offset}: expected 0 <= offset < {len(TRAINING_SEEDS)} "
            f"(training plays seeds {TRAINING_SEEDS.start} to {TRAINING_SEEDS.stop - 1})"
        )
    return TRAINING_SEEDS.start + offset


def check_training_envs(num_envs: int) -> None:
    """An error when ``num_envs`` envs' seeds could leave ``TRAINING_SEEDS``."""
    if num_envs > MAX_TRAINING_ENVS:
        raise SeedRangeError(
            f"num_envs {num_envs}: at most {MAX_TRAINING_ENVS} envs keep every training seed below "
            f"{TRAINING_SEEDS.stop} (env i plays from {TRAINING_SEEDS.start} + i x {ENV_SEED_STRIDE})"
        )


__all__ = [
    "ENV_SEED_STRIDE",
    "EPOCH_SEED_MODULUS",
    "MAX_TRAINING_ENVS",
    "SELECTION_SEEDS",
    "SeedRangeError",
    "TABLE_SEEDS",
    "TRAINING_SEEDS",
    "check_training_envs",
    "training_seed",
]
