"""Compiled fills of the observation arrays (the env's ``_world_vector`` and ``_flame_grid``).

The arithmetic is that of the NumPy expressions they replace, operation for operation, so the
observations are the same bit for bit (the env's observation digests are tested).
"""

from __future__ import annotations

from numba import njit

# firescape.sim.state.PersonStatus
_ACTIVE = 0
_IN_STAIRS = 1


@njit(cache=True, error_model="numpy")
def fill_world_vector(
    out, pos, floor, status, robot_pos, robot_alive, team, t_s, max_duration_s, sources, burning, width, depth
):
    """The world part of every observation vector (see the env docstring), clipped to [-1, 1].

    ``out`` float32 (D,); ``sources`` float64 (slots, 4), the source block already filled."""
    n = pos.shape[0]
    r = robot_pos.shape[0]
    nf = burning.shape[0]
    norm = max(1, nf - 1)
    at = 0
    for i in range(n):
        st = status[i]
        if st == _ACTIVE or st == _IN_STAIRS:
            _put(out, at, (pos[i, 0] / width) * 2.0 - 1.0)
            _put(out, at + 1, (pos[i, 1] / depth) * 2.0 - 1.0)
            _put(out, at + 2, (float(floor[i]) / norm) * 2.0 - 1.0 if nf > 1 else 0.0)
            out[at + 3] = 1.0
        else:
            for k in range(4):
                out[at + k] = 0.0
        at += 4
    for k in range(r):
        if robot_alive[k]:
            _put(out, at, (robot_pos[k, 0] / width) * 2.0 - 1.0)
            _put(out, at + 1, (robot_pos[k, 1] / depth) * 2.0 - 1.0)
            _put(out, at + 2, (float(k) / norm) * 2.0 - 1.0 if nf > 1 else 0.0)
            out[at + 3] = 1.0
        else:
            for q in range(4):
                out[at + q] = 0.0
        at += 4
    counts = team_counts(status, team, r)
    for k in range(r):
        _put(out, at + k, counts[k] / max(1, n))
    at += r
    _put(out, at, min(1.0, t_s / max_duration_s))
    at += 1
    for k in range(sources.shape[0]):
        for q in range(4):
            _put(out, at, sources[k, q])
            at += 1
    plane = burning.shape[1] * burning.shape[2]
    for f in range(nf):
        burnt = 0
        for rr in range(burning.shape[1]):
            for cc in range(burning.shape[2]):
                if burning[f, rr, cc]:
                    burnt += 1
        _put(out, at + f, burnt / plane)


@njit(cache=True, error_model="numpy")
def _put(out, k, value):
    out[k] = min(1.0, max(-1.0, value))


@njit(cache=True, error_model="numpy")
def team_counts(status, team, n_robots):
    """Followers in each robot's team: walking people with a team (``Simulation.team_sizes``)."""
    counts = [0] * n_robots
    for i in range(status.shape[0]):
        if status[i] == _ACTIVE and team[i] >= 0:
            counts[team[i]] += 1
    return counts


@njit(cache=True, error_model="numpy")
def fill_flame_grid(out, burning, grid_index):
    """``out[f]`` (float32, (F, G, G)): 1 where a burning cell of floor f maps to the grid cell
    (``grid_index``: the flat grid cell of each building cell), else 0."""
    nf, rows, cols = burning.shape
    g = out.shape[1]
    for f in range(nf):
        for a in range(g):
            for b in range(g):
                out[f, a, b] = 0.0
        for rr in range(rows):
            for cc in range(cols):
                if burning[f, rr, cc]:
                    k = grid_index[rr, cc]
                    out[f, k // g, k % g] = 1.0
