"""The planner's robots with decision-time rollouts (:mod:`firescape.sim.lookahead`) as strategies:
``lookahead`` scores each alternative on sampled futures (it knows the present, not the future);
``lookahead-oracle`` on the episode's true future (an upper bound on what robot decisions can add
over the planner, not a strategy a robot could follow). Both are slow: every window each robot plays
its alternatives out to the end of the episode."""

from firescape.sim.lookahead import LookaheadSettings, LookaheadStrategy


class Lookahead(LookaheadStrategy):
    name = "lookahead"

    def __init__(self) -> None:
        super().__init__(LookaheadSettings(futures=3))


class LookaheadOracle(LookaheadStrategy):
    name = "lookahead-oracle"

    def __init__(self) -> None:
        super().__init__(LookaheadSettings(futures=0))


__all__ = ["Lookahead", "LookaheadOracle", "LookaheadSettings", "LookaheadStrategy"]
