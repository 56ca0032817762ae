"""Counter-based random numbers for kernels: the same (seed, counters) always give the same draw.

Every random choice inside a compiled kernel is a pure function of the episode seed and of where it
is made (tick, person, cell, purpose), so results do not depend on the order of loops or threads.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_S30 = np.uint64(30)
_S27 = np.uint64(27)
_S31 = np.uint64(31)
_S11 = np.uint64(11)
_INV53 = 1.0 / 9007199254740992.0


@njit(cache=True, inline="always")
def splitmix64(x: np.uint64) -> np.uint64:
    z = x + _GOLDEN
    z = (z ^ (z >> _S30)) * _M1
    z = (z ^ (z >> _S27)) * _M2
    return z ^ (z >> _S31)


@njit(cache=True, inline="always")
def uniform(seed: int, a: int, b: int, c: int) -> float:
    """A uniform draw in [0, 1) determined by ``seed`` and three non-negative counters."""
    h = splitmix64(
        np.uint64(seed) ^ splitmix64(np.uint64(a) ^ splitmix64(np.uint64(b) ^ splitmix64(np.uint64(c))))
    )
    return float(h >> _S11) * _INV53
