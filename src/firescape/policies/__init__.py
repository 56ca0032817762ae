"""Robot strategies by name: the scripted ones (:mod:`firescape.strategies`: ``none`` (no robots in
the building), ``greedy`` (the paper's: scripted, map knowledge, no forecast of the fire),
``planner`` (ours: greedy's robots with routes timed against a forecast fire), ``lookahead`` /
``lookahead-oracle`` (the planner with decision-time rollouts on sampled / true futures)) and learned
policies (a path: ``results/ID/policy.pt``, a checkpoint, a run folder or an ``.onnx`` export, or a
shipped policy's name). A scripted strategy drives a ``Simulation`` through ``act(sim)`` before each
tick; a learned one plays its episodes through ``FirescapeEnv`` (:mod:`firescape.policies.learned`)."""

from __future__ import annotations

from firescape.strategies import SCRIPTED, NoRobots, PaperGreedyStrategy, PlannerStrategy, Strategy

# firescape.policies.learned is imported only when a name is not a scripted strategy's: it brings
# torch and the env (about 1 s of start-up that a scripted run, e.g. 'firescape run --strategy
# planner', does not need).


def is_learned(name: str) -> bool:
    """Whether the strategy name ``name`` names a learned policy (an existing path, not a scripted name)."""
    from firescape.policies.learned import is_learned_name

    return is_learned_name(name)


def make_strategy(name: str) -> Strategy:
    """A fresh strategy by name: 'none', 'greedy', 'planner', 'lookahead', 'lookahead-oracle', or the
    path of a policy file, checkpoint, run folder or .onnx export
    (a :class:`~firescape.policies.learned.LearnedStrategy`)."""
    if name in SCRIPTED:
        return SCRIPTED[name]()
    if is_learned(name):
        from firescape.policies.learned import LearnedStrategy

        return LearnedStrategy(name)
    raise ValueError(
        f"unknown strategy '{name}': expected one of {', '.join(SCRIPTED)}, "
        "or the path of a policy (.pt, .onnx) or run folder"
    )


__all__ = [
    "PaperGreedyStrategy",
    "PlannerStrategy",
    "NoRobots",
    "Strategy",
    "is_learned",
    "make_strategy",
    "SCRIPTED",
]
