"""The integer constants of the kernels.

They mirror the IntEnums of ``firescape.sim.state`` and ``firescape.building`` (checked by a test),
so that compiled code can compare with them; the ``P_*`` purposes keep the random draws of different
decisions apart (the third counter of ``rng.uniform``) and ``TW_*`` index the weights of
``tally_events``.
"""

# CellType
WALL = 0
FLOOR = 1
DOOR = 2
STAIR_UP = 3
STAIR_DOWN = 4
EXIT = 5
# PersonStatus
ACTIVE = 0
IN_STAIRS = 1
EVACUATED = 2
DEAD_SMOKE = 3
DEAD_FIRE = 4
# PersonMode
EXPLORER = 0
FOLLOWER = 1
# LeaderKind
L_NONE = 0
L_ROBOT = 1
L_HUMAN = 2
# TargetKind
T_NONE = 0
T_WAYPOINT = 1
T_DOOR = 2
T_EXIT = 3
T_STAIR_DOWN = 4
T_STAIR_UP = 5
T_LEADER = 6
T_LEADER_LAST = 7
# Command
C_EXIT = 0
C_DOWN = 1
C_UP = 2
# PersonEvent
E_NONE = 0
E_EVACUATED = 1
E_DIED_SMOKE = 2
E_DIED_FIRE = 3
# random-draw purposes (third counter of rng.uniform)
P_FIRE = 1
P_DOOR_OR_DIR = 2
P_DIRECTION = 3
P_TURN = 4
P_TRUST = 5
P_ARRIVE_X = 6
P_ARRIVE_Y = 7
P_SPAWN_CELL = 8
P_SPAWN_X = 9
P_SPAWN_Y = 10
P_GAZE = 12

INF = 1e18

# the weights vector of ``tally_events`` (filled by the env from its RewardWeights)
TW_EVACUATED_BONUS = 0
TW_DEATH_PENALTY = 1
TW_NAVIGATION_GROUP = 2
TW_NAVIGATION_INDIVIDUAL = 3
TW_ENCOUNTER_FIRE = 4
TW_DESTROYED = 5
TW_FIRE_DEATH = 6
TW_FIRE_PEAK_HEALTH = 7
TW_FIRE_LOW_SLOPE = 8
TW_FIRE_HIGH_SLOPE = 9
TW_INITIAL_HEALTH = 10
TW_NAVIGATION_ONCE_TOWARD_EXIT = 11  # 1: pay a navigation once per (person, robot), only toward the exit
TW_SIZE = 12
