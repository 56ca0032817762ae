"""Compiled kernels for one simulator tick (Numba, nopython, cached), by concern:

=================  ===========================================================================
``constants``      cell kinds, statuses, modes, target kinds, commands, events, draw purposes,
                   the ``tally_events`` weight indices (mirroring the IntEnums; tested)
``sight``          rays through a floor's grid (``cast_ray``, ``march_ray``), ``line_of_sight``
``decisions``      perception and each person's mode and target (``think``), memory helpers
``walking``        the people's cell index, walking to targets, separating bodies, walls
``stairs``         exits, stair entries, transits and arrivals
``fire``           fire spread; fire deaths and smoke damage
``robots``         distance fields (``bfs_field``), planning round flames, ``move_robots``
``tick``           ``TickState``, ``tick``, ``advance`` and ``tally_events``
=================  ===========================================================================

Positions are in metres; the grid is indexed ``[floor, row, col]`` with x along columns and y along
rows. Each phase reads the state as it was at the start of the tick and writes its result to fresh
arrays (or to fields no other person reads in the same phase), which are applied afterwards.

``tick`` takes the episode's state as one ``TickState`` (a named tuple of arrays and settings);
``advance`` runs ``tick`` in a loop until the caller has something to look at (an event, the end,
a decision due), so that a run of quiet ticks costs one call from Python. The kernels compile with
``error_model="numpy"`` (no zero-division checks; nothing here divides by zero) and never with
fastmath, so every result is the same, bit for bit, as the plain per-tick path. The kernels that
take the whole ``TickState`` and are called only from other kernels (``think``, ``move_people``,
``move_robots``, ``use_stairs``, ``landing_taken``, ``hold_flight``) compile without Python and C
entry points (``no_cpython_wrapper``, ``no_cfunc_wrapper``): each such wrapper unboxes every field of
the state, seconds of compile time apiece that nothing used; they cannot be called from Python
(their ``py_func`` can).

Everything public is re-exported here: ``from firescape.sim import kernels as K; K.tick``.
"""

from firescape.sim.kernels.constants import (
    ACTIVE,
    C_DOWN,
    C_EXIT,
    C_UP,
    DEAD_FIRE,
    DEAD_SMOKE,
    DOOR,
    E_DIED_FIRE,
    E_DIED_SMOKE,
    E_EVACUATED,
    E_NONE,
    EVACUATED,
    EXIT,
    EXPLORER,
    FLOOR,
    FOLLOWER,
    IN_STAIRS,
    INF,
    L_HUMAN,
    L_NONE,
    L_ROBOT,
    P_ARRIVE_X,
    P_ARRIVE_Y,
    P_DIRECTION,
    P_DOOR_OR_DIR,
    P_FIRE,
    P_GAZE,
    P_TRUST,
    P_TURN,
    STAIR_DOWN,
    STAIR_UP,
    T_DOOR,
    T_EXIT,
    T_LEADER,
    T_LEADER_LAST,
    T_NONE,
    T_STAIR_DOWN,
    T_STAIR_UP,
    T_WAYPOINT,
    TW_DEATH_PENALTY,
    TW_DESTROYED,
    TW_ENCOUNTER_FIRE,
    TW_EVACUATED_BONUS,
    TW_FIRE_DEATH,
    TW_FIRE_HIGH_SLOPE,
    TW_FIRE_LOW_SLOPE,
    TW_FIRE_PEAK_HEALTH,
    TW_INITIAL_HEALTH,
    TW_NAVIGATION_GROUP,
    TW_NAVIGATION_INDIVIDUAL,
    TW_NAVIGATION_ONCE_TOWARD_EXIT,
    TW_SIZE,
    WALL,
)
from firescape.sim.kernels.decisions import (
    angle_diff,
    chain_reaches_robot,
    direction_ok,
    in_memory,
    near_memory,
    push_memory,
    think,
)
from firescape.sim.kernels.fire import burn_people, choke_people, mark_heat, spread_fire, spread_fire_cells
from firescape.sim.kernels.robots import bfs_field, close_round_flame, move_robots, plan_robot
from firescape.sim.kernels.sight import cast_ray, cast_ray_flat, line_of_sight, march_ray
from firescape.sim.kernels.stairs import book_arrival, leave_by_exits, stair_transit_s, use_stairs
from firescape.sim.kernels.tick import TickState, advance, tally_events, tick
from firescape.sim.kernels.walking import (
    build_cell_index,
    exit_directions,
    floors_burning,
    has_left,
    move_people,
    nearest_cell,
    push_out_of_walls,
    separate_overlaps,
    spawn_positions,
    walk_people,
    walk_people_on,
)
from firescape.sim.numba_cache import drop_stale_caches

__all__ = [
    "ACTIVE",
    "C_DOWN",
    "C_EXIT",
    "C_UP",
    "DEAD_FIRE",
    "DEAD_SMOKE",
    "DOOR",
    "E_DIED_FIRE",
    "E_DIED_SMOKE",
    "E_EVACUATED",
    "E_NONE",
    "EVACUATED",
    "EXIT",
    "EXPLORER",
    "FLOOR",
    "FOLLOWER",
    "IN_STAIRS",
    "INF",
    "L_HUMAN",
    "L_NONE",
    "L_ROBOT",
    "P_ARRIVE_X",
    "P_ARRIVE_Y",
    "P_GAZE",
    "P_DIRECTION",
    "P_DOOR_OR_DIR",
    "P_FIRE",
    "P_TRUST",
    "P_TURN",
    "STAIR_DOWN",
    "STAIR_UP",
    "T_DOOR",
    "T_EXIT",
    "T_LEADER",
    "T_LEADER_LAST",
    "T_NONE",
    "T_STAIR_DOWN",
    "T_STAIR_UP",
    "T_WAYPOINT",
    "TW_DEATH_PENALTY",
    "TW_DESTROYED",
    "TW_ENCOUNTER_FIRE",
    "TW_EVACUATED_BONUS",
    "TW_FIRE_DEATH",
    "TW_FIRE_HIGH_SLOPE",
    "TW_FIRE_LOW_SLOPE",
    "TW_FIRE_PEAK_HEALTH",
    "TW_INITIAL_HEALTH",
    "TW_NAVIGATION_GROUP",
    "TW_NAVIGATION_INDIVIDUAL",
    "TW_NAVIGATION_ONCE_TOWARD_EXIT",
    "TW_SIZE",
    "WALL",
    "TickState",
    "advance",
    "angle_diff",
    "bfs_field",
    "book_arrival",
    "build_cell_index",
    "burn_people",
    "cast_ray",
    "cast_ray_flat",
    "chain_reaches_robot",
    "choke_people",
    "close_round_flame",
    "direction_ok",
    "exit_directions",
    "floors_burning",
    "has_left",
    "in_memory",
    "leave_by_exits",
    "line_of_sight",
    "march_ray",
    "mark_heat",
    "move_people",
    "move_robots",
    "near_memory",
    "nearest_cell",
    "plan_robot",
    "push_memory",
    "push_out_of_walls",
    "separate_overlaps",
    "spawn_positions",
    "spread_fire",
    "spread_fire_cells",
    "stair_transit_s",
    "tally_events",
    "think",
    "tick",
    "use_stairs",
    "walk_people",
    "walk_people_on",
]

# before any kernel is loaded from its cache (nothing above calls one)
drop_stale_caches()
