"""Fire and what it does to people: the spread of the flames (a stochastic cellular automaton) and
the harm to the people inside (death on a burning cell, smoke damage each tick, radiant heat near
flames).

Radiant heat (docs/design.md §1.4): a person on a cell within ``heat_radius_m`` of a burning cell (centre to
centre) loses ``heat_damage_per_s`` on top of smoke: one rate over the zone, which on a 1 m grid is
the flame's neighbours. 1.5 m is about where a burning 1 m² cell (some 250 kW, 30 % radiated, point
source) falls to the 2.5 kW/m² tenability limit of ISO 13571; beside a fire front the flux is well
above 10 kW/m², where tolerance is seconds (Purser, SFPE Handbook): 20 per second kills in about
5 s. ``flame_dist[f, r, c]`` is the distance in metres between the centre of cell (r, c) and the
centre of the nearest burning cell of floor f, kept only within the heat radius (elsewhere ``INF``).
Fire only grows, so the field is lowered once round each cell as it ignites (``mark_heat``), never
recomputed.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numba.cpython.unsafe.numbers import trailing_zeros

from firescape.sim.kernels.constants import (
    ACTIVE,
    DEAD_FIRE,
    DEAD_SMOKE,
    DOOR,
    E_DIED_FIRE,
    E_DIED_SMOKE,
    FLOOR,
    IN_STAIRS,
    P_FIRE,
)
from firescape.sim.rng import uniform


@njit(cache=True, error_model="numpy")
def spread_fire(cells, burning, floor_on_fire, seed, tick, p_ignite, new_burning, spread_count, exposure):
    """Stochastic CA: each burning cell ignites each 4-neighbour FLOOR/DOOR cell with prob p_ignite.

    A cell with n burning neighbours ignites with 1 - (1 - p_ignite)^n, drawn from the counter RNG
    keyed by (tick, cell), so the result does not depend on the order cells are visited. Work is
    proportional to the burning cells: ``exposure`` (int8, same shape, all zero) counts burning
    neighbours of candidate cells and is left all zero again. Floors without fire are skipped.
    Reads ``burning`` only; writes ``new_burning`` (a copy with the new cells set) and adds the
    number of spread fires per floor to ``spread_count``. Returns the number of new cells.
    """
    n_cells = burning.size
    cand = np.empty(n_cells, dtype=np.int32)
    new = np.empty(n_cells, dtype=np.int32)
    new_burning[:] = burning
    none = np.empty(0, np.uint64)
    dead = np.zeros(n_cells, dtype=np.bool_)
    made = spread_fire_cells(
        cells,
        burning,
        floor_on_fire,
        seed,
        tick,
        p_ignite,
        spread_count,
        exposure,
        cand,
        new,
        none,
        dead,
        none,
    )
    flat = new_burning.reshape(-1)
    for q in range(made):
        flat[new[q]] = True
    return made


@njit(cache=True, error_model="numpy")
def spread_fire_cells(
    cells,
    burning,
    floor_on_fire,
    seed,
    tick,
    p_ignite,
    spread_count,
    exposure,
    cand,
    new,
    burn_words,
    dead,
    dead_words,
):
    """``spread_fire`` without the copy: the flat indices of the cells that catch fire go to ``new``
    (int32, ``burning.size``; ``cand`` is scratch of the same size); ``burning`` is not changed.

    ``burn_words``: ``burning``'s bytes as uint64 words (zero-padded at the end), to skip eight
    cells that do not burn at a time and to find the live ones among the eight by their set bits
    (``trailing_zeros``); an empty array scans cell by cell instead. ``dead`` (bool, flat,
    at least ``burning.size``; ``dead_words`` its bytes as words, like ``burn_words``) marks burning
    cells found with no neighbour left to ignite: fire never goes out and cell kinds never change, so
    they are skipped from then on. Keep it for the episode (all False at its start).
    """
    n_floors, rows, cols = cells.shape
    plane = rows * cols
    n_cells = n_floors * plane
    burn = burning.reshape(-1)
    kind = cells.reshape(-1)
    expo = exposure.reshape(-1)
    n_cand = 0
    use_words = burn_words.size * 8 >= n_cells
    n_blocks = burn_words.size if use_words else (n_cells + 7) // 8
    for w in range(n_blocks):
        # the block's live cells (burning, not dead) as the low bit of each of its eight bytes
        if use_words:
            live = burn_words[w] & ~dead_words[w]
            if live == 0:
                continue
        else:
            live = np.uint64(0)
            for b in range(8):
                k = w * 8 + b
                if k < n_cells and burn[k] and not dead[k]:
                    live |= np.uint64(1) << np.uint64(8 * b)
        while live != 0:  # in increasing cell order
            k = w * 8 + (int(trailing_zeros(live)) >> 3)
            live &= live - np.uint64(1)
            f = k // plane
            if not floor_on_fire[f]:
                continue
            rem = k - f * plane
            r = rem // cols
            c = rem - r * cols
            n_open = 0
            for m in range(4):
                if m == 0:
                    if r + 1 >= rows:
                        continue
                    kk = k + cols
                elif m == 1:
                    if r == 0:
                        continue
                    kk = k - cols
                elif m == 2:
                    if c + 1 >= cols:
                        continue
                    kk = k + 1
                else:
                    if c == 0:
                        continue
                    kk = k - 1
                if burn[kk]:
                    continue
                t = kind[kk]
                if t != FLOOR and t != DOOR:
                    continue
                n_open += 1
                if expo[kk] == 0:
                    cand[n_cand] = kk
                    n_cand += 1
                expo[kk] += 1
            if n_open == 0:
                dead[k] = True
    made = 0
    q_keep = 1.0 - p_ignite
    # (1 - p)^n for n = 0..4 burning neighbours, with the power taken exactly as for an int8 count
    keep_pow = np.empty(5)
    for e in range(5):
        keep_pow[e] = q_keep ** np.int8(e)
    for q in range(n_cand):
        kk = cand[q]
        e = expo[kk]
        p = 1.0 - keep_pow[e]
        expo[kk] = 0
        if uniform(seed, tick, kk, P_FIRE) < p:
            new[made] = kk
            made += 1
            spread_count[kk // plane] += 1
    return made


@njit(cache=True, error_model="numpy")
def burn_people(t_s, cs, burning, pos, floor, status, health, event_time, person_event):
    """Walking people on a burning cell die of fire at ``t_s`` (health 0, ``E_DIED_FIRE``)."""
    _, rows, cols = burning.shape
    for i in range(pos.shape[0]):
        if status[i] != ACTIVE:
            continue
        f = floor[i]
        pc = min(cols - 1, max(0, int(pos[i, 0] / cs)))
        pr = min(rows - 1, max(0, int(pos[i, 1] / cs)))
        if burning[f, pr, pc]:
            status[i] = DEAD_FIRE
            health[i] = 0.0
            event_time[i] = t_s
            person_event[i] = E_DIED_FIRE


@njit(cache=True, error_model="numpy")
def mark_heat(flame_dist, f, r, c, cs, heat_radius_m):
    """Lower ``flame_dist[f]`` round cell (r, c), which has just caught fire, within the heat radius."""
    rows = flame_dist.shape[1]
    cols = flame_dist.shape[2]
    k = int(heat_radius_m / cs)
    for rr in range(max(0, r - k), min(rows, r + k + 1)):
        for cc in range(max(0, c - k), min(cols, c + k + 1)):
            d = math.hypot(rr - r, cc - c) * cs
            if d <= heat_radius_m and d < flame_dist[f, rr, cc]:
                flame_dist[f, rr, cc] = d


@njit(cache=True, error_model="numpy")
def choke_people(
    t_s,
    smoke_damage,
    heat_damage,
    heat_radius_m,
    flame_dist,
    cs,
    pos,
    floor,
    status,
    health,
    event_time,
    person_event,
):
    """Everyone still inside (walking or on the stairs) loses ``smoke_damage`` health, and a walking
    person in the heat zone (``flame_dist`` as it stood at the tick's start) ``heat_damage`` more.
    Who reaches 0 dies at ``t_s``: of fire (``E_DIED_FIRE``) in a tick with heat damage, else of
    smoke (``E_DIED_SMOKE``)."""
    _, rows, cols = flame_dist.shape
    for i in range(status.shape[0]):
        st = status[i]
        if st != ACTIVE and st != IN_STAIRS:
            continue
        heat = 0.0
        if st == ACTIVE:
            pc = min(cols - 1, max(0, int(pos[i, 0] / cs)))
            pr = min(rows - 1, max(0, int(pos[i, 1] / cs)))
            if flame_dist[floor[i], pr, pc] <= heat_radius_m:
                heat = heat_damage
        health[i] -= smoke_damage
        if heat > 0.0:
            health[i] -= heat
        if health[i] <= 0.0:
            health[i] = 0.0
            event_time[i] = t_s
            if heat > 0.0:
                status[i] = DEAD_FIRE
                person_event[i] = E_DIED_FIRE
            else:
                status[i] = DEAD_SMOKE
                person_event[i] = E_DIED_SMOKE
