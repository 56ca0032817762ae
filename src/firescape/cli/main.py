"""The ``firescape`` command line: one entry point with subcommands.

``firescape run`` plays strategies on levels for a range of seeds, appends one CSV row per finished
episode (``--out``) and prints the mean ± standard error of the metrics per strategy and level.
``firescape replay`` records one episode as a self-contained HTML replay (and optionally its trace),
``firescape view`` serves a replay or a trace on 127.0.0.1, and ``firescape render`` writes one
episode (recorded now or read from ``--trace``) as a GIF or an MP4.
``firescape train`` trains the robots from a YAML config; ``firescape ship-policy`` puts a run's
final policy in the package as ``rlr-b``, ``rlr-o``, ``arlr-b`` or ``arlr-o`` (from scratch) or as a
clone of the planner (``rlr-o-clone`` ...), then a strategy name.
``firescape calibrate`` fits the constants of the evaluation function E (eq. 12) and
``firescape experiment exp1|exp2|rewards|robustness`` runs the paper's experiments and the robustness test.
Usage errors and bad inputs (a building file, a level, a strategy name, a population) print one line
``firescape: error: ...`` to stderr and exit with status 2.
"""

from __future__ import annotations

import argparse
import signal
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NoReturn

from firescape._version import __version__
from firescape.seeds import SELECTION_SEEDS

# Each command imports what it runs inside its own function: importing every command's modules costs
# about 3 s at start-up (torch, PettingZoo, Matplotlib), against about 0.5 s for this module alone, and
# 'firescape --help' or 'firescape run --strategy greedy' needs none of torch.

PROG = "firescape"
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130


class UsageError(Exception):
    """A bad command line or input; its message is printed as ``firescape: error: <message>``."""


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are a single line, raised instead of printed and exited."""

    def error(self, message: str) -> NoReturn:
        raise UsageError(f"{message} (see '{self.prog} --help')")


def _version() -> str:
    return __version__


def _argument(text: str, convert: Callable[[str], Any], ok: Callable[[Any], bool], expected: str) -> Any:
    """``convert(text)`` if that works and passes ``ok``, else an argparse error: "expected ..., got ..."."""
    try:
        value = convert(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {expected}, got {text!r}") from None
    if not ok(value):
        raise argparse.ArgumentTypeError(f"expected {expected}, got {text!r}")
    return value


def _positive_int(text: str) -> int:
    return _argument(text, int, lambda v: v >= 1, "a positive integer")


def _non_negative_int(text: str) -> int:
    return _argument(text, int, lambda v: v >= 0, "an integer >= 0")


def _strategy_cap(text: str) -> tuple[str, int]:
    """``NAME=N`` (a strategy and its seed count) as ``(NAME, N)``, N >= 1."""
    name, sep, count = text.rpartition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"expected NAME=N (a strategy and its seed count), got {text!r}")
    return name, _positive_int(count)


def _positive_float(text: str) -> float:
    return _argument(text, float, lambda v: 0 < v < float("inf"), "a positive number")


def _port(text: str) -> int:
    return _argument(text, int, lambda v: 0 <= v <= 65535, "a port number 0..65535")


def _add_episode_args(parser: argparse.ArgumentParser) -> None:
    """The arguments naming the one episode to record (``replay`` and ``render``)."""
    parser.add_argument(
        "--strategy",
        default="greedy",
        metavar="NAME",
        help=(
            "the strategy: none, greedy (the paper's), planner (ours: greedy with a forecast of the fire), "
            "lookahead, lookahead-oracle, a shipped policy (from scratch: rlr, arlr, rlr-b, rlr-o, arlr-b, "
            "arlr-o; clones of the planner: rlr-b-clone, rlr-o-clone, arlr-b-clone, arlr-o-clone) or a "
            "policy path (default: greedy)"
        ),
    )
    parser.add_argument(
        "--level",
        default="L3",
        metavar="LEVEL",
        help="L1..L5, random, none, a level file, or fire-agent:NAME (a trained fire agent) (default: L3)",
    )
    parser.add_argument(
        "--seed", type=_non_negative_int, default=0, metavar="N", help="the seed (default: 0)"
    )
    parser.add_argument("--building", metavar="FILE", help="a building file (default: the shipped building)")
    parser.add_argument(
        "--population",
        type=_positive_int,
        metavar="N",
        help="total number of people, spread evenly over the floors (default: the building's)",
    )
    parser.add_argument(
        "--sample-every",
        type=_positive_int,
        default=5,
        metavar="K",
        help="record every K-th simulation tick (default: 5, i.e. every 0.5 s)",
    )


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog=PROG,
        description="Building-fire evacuation with guidance robots: simulate, evaluate, compare.",
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {_version()}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    _add_run_parser(sub)
    _add_train_parser(sub)
    _add_train_fire_parser(sub)
    _add_record_demos_parser(sub)
    _add_ship_policy_parser(sub)
    _add_reevaluate_policy_parser(sub)
    _add_ship_fire_agent_parser(sub)
    _add_curves_parser(sub)
    _add_export_parser(sub)
    _add_experiment_parser(sub)
    _add_calibrate_parser(sub)
    _add_replay_parser(sub)
    _add_view_parser(sub)
    _add_render_parser(sub)
    _add_validate_parser(sub)
    _add_generate_building_parser(sub)
    return parser


def _add_run_parser(sub) -> None:
    """The ``run`` command."""
    run = sub.add_parser(
        "run",
        help="run strategies on levels and print the metrics",
        description=(
            "Run every strategy on every level for seeds S, S+1, ..., S+N-1, optionally append one CSV "
            "row per episode to --out, and print mean ± standard error per strategy and level."
        ),
    )
    run.add_argument(
        "--strategy",
        nargs="+",
        default=["greedy"],
        metavar="NAME",
        help=(
            "one or more strategies: none, greedy (the paper's: nearest people, nearest way out, no "
            "forecast of the fire), planner (ours: greedy with routes timed against a forecast fire), "
            "lookahead (the planner with rollouts on sampled futures; slow), lookahead-oracle "
            "(rollouts on the true future: a bound), a shipped policy (from scratch: rlr = rlr-o, "
            "arlr = arlr-o, rlr-b, arlr-b; clones of the planner: rlr-o-clone, arlr-o-clone, rlr-b-clone, "
            "arlr-b-clone), or a learned policy (results/ID/policy.pt, a "
            "checkpoint, a run folder, or an .onnx export); a learned policy's actions are sampled, "
            "seeded by the episode's seed; NAME:deterministic plays the mean action (default: greedy)"
        ),
    )
    run.add_argument(
        "--level",
        nargs="+",
        default=["L3"],
        metavar="LEVEL",
        help=(
            "one or more of L1..L5, random, none, a level file, or fire-agent:NAME (a shipped fire agent or "
            "the path of a fire_agent.pt or run folder) (default: L3)"
        ),
    )
    run.add_argument(
        "--episodes",
        type=_positive_int,
        default=10,
        metavar="N",
        help="episodes per strategy and level (default: 10)",
    )
    run.add_argument("--seed", type=_non_negative_int, default=0, metavar="S", help="first seed (default: 0)")
    run.add_argument("--building", metavar="FILE", help="a building file (default: the shipped building)")
    run.add_argument(
        "--population",
        type=_positive_int,
        metavar="N",
        help="total number of people, spread evenly over the floors (default: the building's)",
    )
    run.add_argument("--out", metavar="FILE.csv", help="append one row per finished episode to this CSV")
    again = run.add_mutually_exclusive_group()
    again.add_argument(
        "--resume",
        action="store_true",
        help="continue an existing --out file, skipping the episodes it already holds",
    )
    again.add_argument("--force", action="store_true", help="overwrite an existing --out file")
    run.add_argument(
        "--workers",
        type=_positive_int,
        default=1,
        metavar="K",
        help="run episodes in K processes (default: 1; the results are the same)",
    )
    run.add_argument("--no-progress", action="store_true", help="do not show a progress bar")
    run.set_defaults(handler=_cmd_run)


def _add_train_parser(sub) -> None:
    """The ``train`` command."""
    tr = sub.add_parser(
        "train",
        help="train the robots (MA-POCA), optionally against the fire adversary (PPO), from a YAML config",
        description=(
            "Train from a config in configs/train/ (rlr_basic, rlr_optimized, arlr_basic, arlr_optimized). "
            "Results go to results/ID/: config.yaml, checkpoints/, tensorboard/ and the final policy.pt "
            "(and policy.onnx). --resume continues exactly from the newest checkpoint."
        ),
    )
    tr.add_argument("config", metavar="CONFIG", help="a training config YAML")
    tr.add_argument("--run-id", required=True, metavar="ID", help="the run's name: results go to RESULTS/ID/")
    tr.add_argument(
        "--results", default="results", metavar="DIR", help="where run folders go (default: results)"
    )
    tr.add_argument("--seed", type=_non_negative_int, metavar="S", help="override the config's seed")
    tr.add_argument("--num-envs", type=_positive_int, metavar="N", help="override the number of envs")
    tr.add_argument(
        "--workers", type=_non_negative_int, metavar="K", help="override the env worker processes"
    )
    tr.add_argument(
        "--backend",
        choices=["process", "ray"],
        help="where the env workers run: worker processes (the configs' default) or Ray actors (pip "
        "install 'firescape[cluster]'); the same results as long as no worker dies",
    )
    tr.add_argument(
        "--ray-address",
        metavar="ADDR",
        help="with --backend ray: a Ray cluster's address ('auto', HOST:6379, ray://HOST:10001); "
        "without it, a local Ray of --workers CPUs is started and stopped",
    )
    tr.add_argument("--max-steps", type=_positive_int, metavar="N", help="override the number of steps")
    tr.add_argument(
        "--summary-freq", type=_positive_int, metavar="N", help="override the steps between summaries"
    )
    tr.add_argument(
        "--collection",
        choices=("sync", "overlapped"),
        help="override how collection and update take turns: sync (bit-exact, the default) or "
        "overlapped (the envs collect while the learner updates; a policy lag of one update)",
    )
    group = tr.add_mutually_exclusive_group()
    group.add_argument(
        "--resume", action="store_true", help="continue an existing run from its newest checkpoint"
    )
    group.add_argument("--force", action="store_true", help="delete an existing run folder and start again")
    tr.add_argument("--no-progress", action="store_true", help="do not show a progress bar")
    tr.set_defaults(handler=_cmd_train)


def _add_train_fire_parser(sub) -> None:
    """The ``train-fire`` command."""
    tf = sub.add_parser(
        "train-fire",
        help="train a fire agent (the paper's adversary, PPO on eq. 10) against a fixed robot strategy",
        description=(
            "Train a fire agent from a config (configs/train/fire_greedy.yaml) against fixed robots: a "
            "scripted strategy (none, greedy, planner, ...) or a robot policy (a shipped policy's name or a "
            "path). Results go to RESULTS/ID/: config.yaml, checkpoints/, tensorboard/ and fire_agent.pt, "
            "which plays as the fire mode --level fire-agent:RESULTS/ID. --resume continues exactly from the "
            "newest checkpoint."
        ),
    )
    tf.add_argument("config", metavar="CONFIG", help="a fire-agent training config YAML")
    tf.add_argument(
        "--against", metavar="NAME", help="the robots: a scripted strategy or a policy (overrides the config)"
    )
    tf.add_argument("--run-id", required=True, metavar="ID", help="the run's name: results go to RESULTS/ID/")
    tf.add_argument(
        "--results", default="results", metavar="DIR", help="where run folders go (default: results)"
    )
    tf.add_argument("--seed", type=_non_negative_int, metavar="S", help="override the config's seed")
    tf.add_argument("--num-envs", type=_positive_int, metavar="N", help="override the number of envs")
    tf.add_argument(
        "--max-steps",
        type=_positive_int,
        metavar="N",
        help="override the number of env steps: fire decisions against a scripted strategy, the robots' "
        "steps (several per fire decision) against a policy",
    )
    tf.add_argument(
        "--until-flat",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="stop at the first summary where the fire reward curve is flat over the last fifth of the run "
        "(the plateau test of the agent's card; --max-steps stays the cap), also when resuming; "
        "--no-until-flat runs to --max-steps (default: the config's stop, or the resumed run's)",
    )
    group = tf.add_mutually_exclusive_group()
    group.add_argument(
        "--resume", action="store_true", help="continue an existing run from its newest checkpoint"
    )
    group.add_argument("--force", action="store_true", help="delete an existing run folder and start again")
    tf.add_argument("--no-progress", action="store_true", help="do not show a progress bar")
    tf.set_defaults(handler=_cmd_train_fire)


def _cmd_train_fire(args: argparse.Namespace) -> int:
    from firescape.policies.shipped import is_shipped_name, shipped_policy_path
    from firescape.rl.fire_trainer import train_fire
    from firescape.rl.trainer import RunFolderError
    from firescape.sim.config import ConfigError

    def resolve(name: str) -> str:
        return str(shipped_policy_path(name)) if is_shipped_name(name) else name

    run_dir = Path(args.results) / args.run_id
    try:
        train_fire(
            args.config,
            run_dir,
            against=args.against,
            seed=args.seed,
            max_steps=args.max_steps,
            num_envs=args.num_envs,
            stop={None: None, True: "flat", False: "max_steps"}[args.until_flat],
            resume=args.resume,
            force=args.force,
            progress=not args.no_progress,
            resolve_policy=resolve,
        )
    except (ConfigError, RunFolderError, ValueError) as exc:  # ShippedPolicyMissing, a bad policy
        raise UsageError(str(exc)) from None
    except OSError as exc:
        raise UsageError(f"--results {args.results}: cannot write the run folder {run_dir} ({exc})") from None
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted; continue with --resume ({run_dir})", file=sys.stderr)
        return EXIT_INTERRUPTED
    print(f"trained fire agent: {run_dir / 'fire_agent.pt'} (play it with --level fire-agent:{run_dir})")
    print(f"TensorBoard: tensorboard --logdir {run_dir / 'tensorboard'}")
    return 0


def _add_record_demos_parser(sub) -> None:
    """The ``record-demos`` command."""
    demos = sub.add_parser(
        "record-demos",
        help="record scripted robots' decisions (the planner's by default) as demonstrations for cloning",
        description=(
            "Play N episodes of the training env with the teacher's robots deciding at its decision points "
            "and write them to --out (.npz), for robots.behavioral_cloning.demo_path in a training config."
        ),
    )
    demos.add_argument(
        "--episodes", type=_positive_int, default=300, metavar="N", help="episodes (default: 300)"
    )
    demos.add_argument("--out", required=True, metavar="FILE.npz", help="the demonstrations file to write")
    demos.add_argument("--config", metavar="CONFIG", help="take the env from this training config")
    demos.add_argument("--fire", metavar="MODE", help="random (default) or level")
    demos.add_argument("--level", metavar="LEVEL", help="with --fire level: L1..L5 or a level file")
    demos.add_argument(
        "--building", metavar="FILE", help="a building file (default: the config's or shipped)"
    )
    demos.add_argument(
        "--seed",
        type=_non_negative_int,
        default=0,
        metavar="S",
        help="plays the training seeds 10^9 + S, 10^9 + S + 1, ... (default: 0)",
    )
    demos.add_argument(
        "--driver",
        metavar="POLICY",
        help=(
            "a learned policy (policy.pt, checkpoint or run folder) that moves the robots while the "
            "teacher labels every step (DAgger; default: the teacher moves them)"
        ),
    )
    demos.add_argument(
        "--merge", metavar="FILE.npz", help="start from the steps of this demonstrations file (same env)"
    )
    demos.add_argument(
        "--teacher",
        choices=("planner", "greedy", "lookahead"),  # firescape.rl.demos.TEACHERS (no torch import here)
        default="planner",
        help=(
            "who labels the steps (and moves the robots without --driver): planner (default), greedy "
            "(the paper's), or lookahead (the planner with rollouts on sampled futures; about 100x slower)"
        ),
    )
    demos.set_defaults(handler=_cmd_record_demos)


def _add_ship_policy_parser(sub) -> None:
    """The ``ship-policy`` command."""
    ship = sub.add_parser(
        "ship-policy",
        help=(
            "ship a training run's final robot policy in the package as rlr-b, rlr-o, arlr-b or arlr-o "
            "(from scratch) or as rlr-b-clone, rlr-o-clone, arlr-b-clone or arlr-o-clone"
        ),
        description=(
            "Evaluate the run's final policy beside none, greedy and planner (survival and global health per "
            "level) and copy it with its card (config, seed, steps, updates, wall time, commit, machine, "
            "evaluation) into the package's shipped policies (FIRESCAPE_POLICY_DIR overrides where). The "
            "run must fit the name: rlr* against random fire, arlr* against the fire adversary, -b/-o the "
            "basic/optimized reward, a *-clone from demonstrations, the others from none on the paper's "
            "observation."
        ),
    )
    ship.add_argument("run", metavar="RUN_FOLDER", help="the training run's folder (results/ID)")
    ship.add_argument(
        "--name",
        required=True,
        metavar="NAME",
        help=(
            "rlr-b, rlr-o, arlr-b, arlr-o (from scratch), rlr-b-clone, rlr-o-clone, arlr-b-clone or "
            "arlr-o-clone (the planner's clones)"
        ),
    )
    ship.add_argument(
        "--eval-episodes",
        type=_positive_int,
        default=20,
        metavar="N",
        help="episodes per strategy and level of the card's evaluation (default: 20)",
    )
    ship.add_argument(
        "--levels", nargs="+", default=["L1", "L2", "L3", "L4", "L5"], metavar="L", help="(default: L1..L5)"
    )
    ship.add_argument(
        "--seed",
        type=_non_negative_int,
        default=SELECTION_SEEDS.start,
        metavar="S",
        help=(
            f"first seed of the evaluation (default: {SELECTION_SEEDS.start}, the selection seeds "
            f"{SELECTION_SEEDS.start}-{SELECTION_SEEDS.stop - 1}: a policy is chosen off the table seeds)"
        ),
    )
    ship.add_argument("--workers", type=_positive_int, default=1, metavar="K", help="processes (default: 1)")
    ship.add_argument(
        "--commit", metavar="SHA", help="the commit the run was trained at (default: this checkout's HEAD)"
    )
    ship.add_argument("--no-progress", action="store_true", help="do not show a progress bar")
    ship.set_defaults(handler=_cmd_ship_policy)


def _add_reevaluate_policy_parser(sub) -> None:
    """The ``reevaluate-policy`` command."""
    reeval = sub.add_parser(
        "reevaluate-policy",
        help="play a shipped policy's card evaluation again on this checkout's world and update its card",
        description=(
            "A shipped policy's card holds its evaluation beside none, greedy and planner at the commit it "
            "was evaluated at. After a change of the world, this plays the evaluation again on the card's "
            "levels (on the selection seeds, as ship-policy does), replaces the card's rows and "
            "evaluated_at_commit, and keeps the evaluation before under earlier_evaluations. The policy "
            "file is not touched."
        ),
    )
    reeval.add_argument("names", nargs="+", metavar="NAME", help="shipped policies (e.g. rlr-o-clone arlr-b)")
    reeval.add_argument(
        "--eval-episodes", type=_positive_int, default=20, metavar="N", help="episodes per cell (default: 20)"
    )
    reeval.add_argument(
        "--seed",
        type=_non_negative_int,
        default=SELECTION_SEEDS.start,
        metavar="S",
        help=f"first seed (default: {SELECTION_SEEDS.start}, the selection seeds)",
    )
    reeval.add_argument(
        "--workers", type=_positive_int, default=1, metavar="K", help="processes (default: 1)"
    )
    reeval.add_argument("--no-progress", action="store_true", help="do not show a progress bar")
    reeval.set_defaults(handler=_cmd_reevaluate_policy)


def _add_ship_fire_agent_parser(sub) -> None:
    """The ``ship-fire-agent`` command."""
    ship = sub.add_parser(
        "ship-fire-agent",
        help="ship a trained fire agent in the package, usable as --level fire-agent:NAME",
        description=(
            "Evaluate the run's fire agent as the fire mode beside random fire (survival, global health, "
            "deaths, h per strategy) and copy it with its card (what it was trained against, env settings, "
            "steps, reward curve, commit, evaluation) into the package's fire agents "
            "(FIRESCAPE_FIRE_AGENT_DIR overrides where)."
        ),
    )
    ship.add_argument("run", metavar="RUN_FOLDER", help="a train-fire (or ARLR train) run folder")
    ship.add_argument("--name", required=True, metavar="NAME", help="the fire agent's name")
    ship.add_argument("--note", default="", metavar="TEXT", help="what to know before using it (in its card)")
    ship.add_argument(
        "--eval-episodes", type=_positive_int, default=20, metavar="N", help="episodes per cell (default: 20)"
    )
    ship.add_argument(
        "--strategies",
        nargs="+",
        default=["none", "greedy", "planner"],
        metavar="S",
        help="(default: none greedy planner)",
    )
    ship.add_argument(
        "--seed",
        type=_non_negative_int,
        default=SELECTION_SEEDS.start,
        metavar="S",
        help=f"first seed of the evaluation (default: {SELECTION_SEEDS.start}, the selection seeds)",
    )
    ship.add_argument("--workers", type=_positive_int, default=1, metavar="K", help="processes (default: 1)")
    ship.add_argument(
        "--commit", metavar="SHA", help="the commit the run was trained at (default: this checkout's HEAD)"
    )
    ship.add_argument("--no-progress", action="store_true", help="do not show a progress bar")
    ship.set_defaults(handler=_cmd_ship_fire_agent)


def _cmd_ship_fire_agent(args: argparse.Namespace) -> int:
    from firescape.evaluation.fire_shipping import ship_fire_agent

    try:
        folder = ship_fire_agent(
            args.run,
            args.name,
            note=args.note,
            episodes=args.eval_episodes,
            strategies=args.strategies,
            seed=args.seed,
            workers=args.workers,
            progress=not args.no_progress,
            commit=args.commit,
        )
    except (ValueError, OSError) as exc:
        raise UsageError(str(exc)) from None
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted; nothing shipped", file=sys.stderr)
        return EXIT_INTERRUPTED
    print((folder / "card.md").read_text(encoding="utf-8"))
    print(f"shipped fire agent {args.name}: {folder / 'fire_agent.pt'} (--level fire-agent:{args.name})")
    return 0


def _add_curves_parser(sub) -> None:
    """The ``curves`` command."""
    curves = sub.add_parser(
        "curves",
        help="plot training curves of runs from their TensorBoard scalars (PNG and SVG)",
        description="Plot each run's logged scalars (group reward, survival, global health, ...) vs step.",
    )
    curves.add_argument("runs", nargs="+", metavar="RUN", help="run folders (results/ID)")
    curves.add_argument(
        "--out", required=True, metavar="STEM", help="output file stem: STEM.png and STEM.svg"
    )
    curves.set_defaults(handler=_cmd_curves)


def _add_export_parser(sub) -> None:
    """The ``export`` command."""
    export = sub.add_parser(
        "export",
        help="export a learned policy to ONNX and check it against PyTorch",
        description=(
            "Export the deterministic step of a learned policy (a policy.pt, a checkpoint or a run "
            "folder) as a self-contained ONNX file, then check that onnxruntime gives the same actions "
            "as PyTorch on random observations and print the largest difference."
        ),
    )
    export.add_argument("policy", metavar="POLICY", help="results/ID/policy.pt, a checkpoint or a run folder")
    export.add_argument("--out", required=True, metavar="FILE.onnx", help="the ONNX file to write")
    export.set_defaults(handler=_cmd_export)


def _add_experiment_parser(sub) -> None:
    """The ``experiment`` command."""
    exp = sub.add_parser(
        "experiment",
        help="run one of the paper's experiments from a YAML file",
        description=(
            "Run an experiment into --out; a rerun continues from the rows (rewards: the training runs) "
            "already saved there. 'firescape experiment NAME --help' lists that experiment's options."
        ),
    )
    exp_sub = exp.add_subparsers(dest="name", required=True, metavar="{exp1,exp2,rewards,robustness}")
    exp_help = {
        "exp1": "the paper's Experiment 1: E against survival and global health by difficulty band",
        "exp2": "the paper's Experiment 2: strategies x levels, mean ± SEM, ANOVA, bar charts, report.md",
        "rewards": "the reward-function comparison of Fig. 4: N training runs per method, mean curves ± SEM",
        "robustness": (
            "the robustness test: strategies x fire sources (random, levels, fire agents, each strategy's "
            "own greedy worst case), drops paired by seed, ARLR's drop against RLR's"
        ),
    }
    every_key = ("episodes", "workers", "building", *(k for keys in _EXP_ONLY.values() for k in keys))
    for name, text in exp_help.items():
        e = exp_sub.add_parser(name, help=text, description=text[0].upper() + text[1:] + ".")
        e.add_argument(
            "--config",
            metavar="FILE",
            help=f"experiment file (default: the values of configs/experiments/{name}.yaml)",
        )
        e.add_argument("--out", required=True, metavar="DIR", help="output folder")
        e.add_argument("--seed", type=_non_negative_int, metavar="S", help="first seed")
        if name in ("exp1", "exp2", "robustness"):
            e.add_argument(
                "--episodes", type=_positive_int, metavar="N", help="episodes per strategy and level"
            )
            e.add_argument("--workers", type=_positive_int, metavar="N", help="processes or Ray actors")
            e.add_argument(
                "--building", metavar="FILE", help="a building file (default: the shipped building)"
            )
        if name == "exp1":
            e.add_argument("--strategies", nargs="+", metavar="S", help="strategies (all scored with one E)")
            e.add_argument("--levels", nargs="+", metavar="L", help="levels (default: L1:drawn .. L5:drawn)")
            e.add_argument("--constants", metavar="FILE", help="constants from 'firescape calibrate'")
            e.add_argument(
                "--candidates", type=_positive_int, metavar="K", help="GWC candidates when calibrating"
            )
        if name == "exp2":
            e.add_argument("--strategies", nargs="+", metavar="S", help="strategies to compare")
            e.add_argument(
                "--levels",
                nargs="+",
                metavar="L",
                help="levels (a level with ':drawn': its spread drawn per seed)",
            )
            e.add_argument("--backend", choices=["local", "ray"], help="local process pool (default) or Ray")
            e.add_argument("--address", metavar="ADDR", help="Ray cluster address (with --backend ray)")
        if name == "robustness":
            e.add_argument("--strategies", nargs="+", metavar="S", help="strategies (default: the config's)")
            e.add_argument(
                "--sources",
                nargs="+",
                metavar="F",
                help="fire sources: random, L1..L5[:drawn], a level file, fire-agent:NAME[:deterministic], "
                "gwc[:K]",
            )
            e.add_argument(
                "--gwc-episodes",
                type=_positive_int,
                metavar="N",
                help="seeds of the gwc sources (from --seed)",
            )
            e.add_argument(
                "--strategy-episodes",
                nargs="+",
                type=_strategy_cap,
                metavar="NAME=N",
                help="at most N seeds (from --seed) for strategy NAME, e.g. lookahead-oracle=20 (replaces "
                "the config's caps)",
            )
            e.add_argument(
                "--constants",
                metavar="FILE",
                help="eq. 12 constants (firescape calibrate, Experiment 1's constants.yaml): E per cell",
            )
            e.add_argument(
                "--replay",
                nargs="+",
                metavar="F",
                help="sources whose episodes saved in --out are dropped and played again (a fire agent "
                "shipped anew under its old name)",
            )
        if name == "rewards":
            e.add_argument("--runs", type=_positive_int, metavar="N", help="training runs per method")
            e.add_argument("--max-steps", type=_positive_int, metavar="N", help="training steps per run")
            e.add_argument(
                "--summary-freq", type=_positive_int, metavar="N", help="steps between logged curve points"
            )
            e.add_argument("--methods", nargs="+", metavar="M", help="some of the configured methods")
            e.add_argument("--num-envs", type=_positive_int, metavar="N", help="environments per run")
        e.add_argument("--no-progress", action="store_true", help="do not show a progress bar")
        # the options of the other experiments are absent (None), as _cmd_experiment reads them
        own = set(_EXP_ONLY[name]) | ({"episodes", "workers", "building"} if name != "rewards" else set())
        e.set_defaults(handler=_cmd_experiment, **{k: None for k in every_key if k not in own})


def _add_calibrate_parser(sub) -> None:
    """The ``calibrate`` command."""
    cal = sub.add_parser(
        "calibrate",
        help="fit the constants of the evaluation function E (eq. 12)",
        description=(
            "Estimate R_b (eq. 14), R_w (greedy worst case), b and c (the two key points), k (pairs of "
            "episodes judged equal) and beta for one strategy on a building; print them with how each "
            "was obtained and save them as YAML."
        ),
    )
    cal.add_argument(
        "--strategy", default="greedy", metavar="NAME", help="none, greedy, planner (default: greedy)"
    )
    cal.add_argument(
        "--level", default="random", metavar="LEVEL", help="fire of the k/beta episodes (default: random)"
    )
    cal.add_argument(
        "--episodes",
        type=_positive_int,
        default=100,
        metavar="N",
        help="episodes for k and beta (default: 100)",
    )
    cal.add_argument(
        "--candidates",
        type=_positive_int,
        default=6,
        metavar="K",
        help="GWC candidate cells per fire slot (default: 6)",
    )
    cal.add_argument("--seed", type=_non_negative_int, default=0, metavar="S", help="first seed (default: 0)")
    cal.add_argument("--building", metavar="FILE", help="a building file (default: the shipped building)")
    cal.add_argument("--population", type=_positive_int, metavar="N", help="total number of people")
    cal.add_argument(
        "--reward",
        choices=["optimized", "basic"],
        default="optimized",
        help="weights of R (default: optimized)",
    )
    cal.add_argument("--workers", type=_positive_int, default=1, metavar="K", help="processes (default: 1)")
    cal.add_argument("--out", required=True, metavar="FILE.yaml", help="where to save the constants")
    cal.add_argument("--no-progress", action="store_true", help="do not show a progress bar")
    cal.set_defaults(handler=_cmd_calibrate)


def _add_replay_parser(sub) -> None:
    """The ``replay`` command."""
    replay = sub.add_parser(
        "replay",
        help="record one episode as a self-contained HTML replay",
        description=(
            "Play one episode and write it as one self-contained HTML page (open it in a browser, no "
            "network needed); optionally also save the recorded trace."
        ),
    )
    _add_episode_args(replay)
    replay.add_argument("--out", required=True, metavar="FILE.html", help="the replay page to write")
    replay.add_argument("--trace", metavar="FILE.json[.gz]", help="also save the trace to this file")
    replay.set_defaults(handler=_cmd_replay)


def _add_view_parser(sub) -> None:
    """The ``view`` command."""
    view = sub.add_parser(
        "view",
        help="serve a replay page or a trace on 127.0.0.1",
        description="Serve a replay page (.html) or a trace (.json, .json.gz) on 127.0.0.1 until Ctrl-C.",
    )
    view.add_argument("source", metavar="TRACE_OR_HTML", help="a replay page or a trace file")
    view.add_argument("--port", type=_port, default=0, metavar="P", help="the port (default: any free port)")
    view.set_defaults(handler=_cmd_view)


def _add_render_parser(sub) -> None:
    """The ``render`` command."""
    render = sub.add_parser(
        "render",
        help="write one episode as a GIF or an MP4",
        description=(
            "Record one episode (or read --trace) and write it as an animated GIF or an MP4 video, "
            "chosen by the suffix of --out."
        ),
    )
    _add_episode_args(render)
    render.add_argument("--trace", metavar="FILE", help="render this trace file instead of recording")
    render.add_argument("--out", required=True, metavar="FILE.gif|FILE.mp4", help="the animation to write")
    render.add_argument(
        "--fps", type=_positive_float, default=10.0, metavar="F", help="frames per second (default: 10)"
    )
    size = render.add_mutually_exclusive_group()
    size.add_argument(
        "--px", type=_positive_int, metavar="N", help="pixels per cell (default: about 900 pixels wide)"
    )
    size.add_argument(
        "--width", type=_positive_int, metavar="W", help="target width in pixels (whole pixels per cell)"
    )
    render.set_defaults(handler=_cmd_render)


def _add_generate_building_parser(sub) -> None:
    gen = sub.add_parser(
        "generate-building",
        help="write a seeded, procedurally generated building file",
        description=(
            "Lay out a random building (corridors, rooms, doors, two stairwells, exits on floor 1) from "
            "a seed and write it as a building file for --building. The same arguments give the same file."
        ),
    )
    gen.add_argument("--out", required=True, metavar="FILE.yaml", help="the building file to write")
    gen.add_argument("--seed", type=int, default=0, help="layout seed (default: 0)")
    gen.add_argument("--floors", type=_positive_int, default=3, metavar="N", help="floors (default: 3)")
    gen.add_argument(
        "--rows",
        type=_positive_int,
        default=40,
        metavar="R",
        help="main structure rows, walls included (default: 40)",
    )
    gen.add_argument(
        "--cols", type=_positive_int, default=60, metavar="C", help="main structure columns (default: 60)"
    )
    gen.add_argument(
        "--population-per-floor", type=int, default=20, metavar="P", help="people per floor (default: 20)"
    )
    gen.add_argument("--name", help="the building's name (default: one naming the seed and size)")
    gen.add_argument("--force", action="store_true", help="overwrite an existing file")
    gen.set_defaults(handler=_cmd_generate_building)


def _cmd_generate_building(args: argparse.Namespace) -> int:
    from firescape.building import generate_building
    from firescape.building.loader import save_building

    _check_suffix(args.out, (".yaml", ".yml"), "--out")
    if Path(args.out).exists() and not args.force:
        raise UsageError(f"--out {args.out}: the file exists; pass --force to overwrite it")
    try:
        building = generate_building(
            args.seed,
            n_floors=args.floors,
            rows=args.rows,
            cols=args.cols,
            population_per_floor=args.population_per_floor,
            name=args.name,
        )
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    try:
        save_building(building, args.out)
    except OSError as exc:
        raise UsageError(f"--out {args.out}: {exc}") from None
    print(
        f"{args.out}: {building.n_floors} floors, {building.rows} x {building.cols} cells, "
        f"{sum(building.population_per_floor)} people"
    )
    return 0


def _add_validate_parser(sub) -> None:
    val = sub.add_parser(
        "validate",
        help="run the movement validation suite (RiMEA, IMO; optionally beside JuPedSim)",
        description=(
            "Build the standard movement test cases (RiMEA 1, 2, 3, 6, IMO 4, door widths, IMO 9 style, "
            "doors into passages) "
            "as building files, run them and print each measured figure, its criterion and a verdict. "
            "Exits 0 whatever the verdicts unless --strict."
        ),
    )
    val.add_argument("--seeds", type=_positive_int, default=3, metavar="N", help="repetitions (default: 3)")
    val.add_argument(
        "--jupedsim",
        action="store_true",
        help="also run the room egress in JuPedSim beside firescape (pip install 'firescape[validation]')",
    )
    val.add_argument("--out", metavar="FILE.csv|FILE.md", help="also save the results (CSV or markdown)")
    val.add_argument("--strict", action="store_true", help="exit with status 1 if any criterion fails")
    val.add_argument("--no-progress", action="store_true", help="no progress bar")
    val.set_defaults(handler=_cmd_validate)


def _cmd_validate(args: argparse.Namespace) -> int:
    from firescape.evaluation.validation import (
        JuPedSimMissing,
        Verdict,
        format_table,
        import_jupedsim,
        run_validation,
        save_results,
    )

    if args.out:
        _check_suffix(args.out, (".csv", ".md"), "--out")
    if args.jupedsim:
        try:
            import_jupedsim()
        except JuPedSimMissing as exc:
            raise UsageError(f"--jupedsim: {exc}") from None
    try:
        results = run_validation(args.seeds, jupedsim=args.jupedsim, progress=not args.no_progress)
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted; nothing saved", file=sys.stderr)
        return EXIT_INTERRUPTED
    print(format_table(results))
    failed = sum(r.verdict == Verdict.FAIL for r in results)
    print(f"{len(results) - failed} of {len(results)} criteria pass ({args.seeds} seeds)")
    if args.out:
        try:
            save_results(results, args.out)
        except OSError as exc:
            raise UsageError(f"--out {args.out}: {exc}") from None
        print(f"results: {args.out}")
    return 1 if args.strict and failed else 0


def _cmd_calibrate(args: argparse.Namespace) -> int:
    from firescape.building import default_building, load_building
    from firescape.evaluation.experiments.efficiency import calibrate, save_constants

    try:
        building = load_building(args.building) if args.building else default_building()
        constants = calibrate(
            building,
            args.strategy,
            episodes=args.episodes,
            seed=args.seed,
            level=args.level,
            candidates=args.candidates,
            population=args.population,
            reward=args.reward,
            workers=args.workers,
            progress=not args.no_progress,
        )
        save_constants(constants, args.out)
    except (ValueError, OSError) as exc:  # BuildingError, LevelError, ConstantsError, bad names
        raise UsageError(str(exc)) from None
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted; nothing saved", file=sys.stderr)
        return EXIT_INTERRUPTED
    print(f"{building.name}, {args.strategy}:")
    print(constants.describe())
    print(f"constants: {args.out}")
    return 0


_EXP_ONLY = {
    "exp1": ("strategies", "levels", "constants", "candidates"),
    "exp2": ("strategies", "levels", "backend", "address"),
    "rewards": ("runs", "max_steps", "methods", "num_envs", "summary_freq"),
    "robustness": ("strategies", "sources", "gwc_episodes", "strategy_episodes", "constants"),
}


def _cmd_experiment(args: argparse.Namespace) -> int:
    from firescape.evaluation.experiments.exp2 import (
        ExperimentConfigError,
        exp2_config_from_dict,
        load_exp2_config,
        run_exp2,
    )

    if args.name == "rewards":
        return _cmd_experiment_rewards(args)
    own = _EXP_ONLY[args.name]
    others = [key for name, keys in _EXP_ONLY.items() if name != args.name for key in keys if key not in own]
    wrong = [key for key in others if getattr(args, key) is not None]
    if wrong:
        raise UsageError(f"--{wrong[0].replace('_', '-')} is not an option of {args.name}")
    keys = ("episodes", "seed", "workers", "building", *_EXP_ONLY[args.name])
    overrides = {key: getattr(args, key) for key in keys if getattr(args, key) is not None}
    if "strategy_episodes" in overrides:  # NAME=N pairs, as the experiment file's mapping
        overrides["strategy_episodes"] = dict(overrides["strategy_episodes"])
    try:
        if args.name == "exp1":
            from firescape.evaluation.experiments.exp1 import (
                exp1_config_from_dict,
                load_exp1_config,
                run_exp1,
            )

            load, from_dict, run = load_exp1_config, exp1_config_from_dict, run_exp1
        elif args.name == "robustness":
            from firescape.evaluation.experiments.robustness import (
                load_robustness_config,
                robustness_config_from_dict,
                run_robustness,
            )

            load, from_dict, run = load_robustness_config, robustness_config_from_dict, run_robustness
        else:
            load, from_dict, run = load_exp2_config, exp2_config_from_dict, run_exp2
        # without --config: the defaults of configs/experiments/<name>.yaml (the config class defaults)
        config = load(args.config, **overrides) if args.config else from_dict(overrides)
        replay = {"replay": tuple(args.replay)} if args.name == "robustness" and args.replay else {}
        result = run(config, args.out, progress=not args.no_progress, **replay)
    except (ExperimentConfigError, ValueError, OSError) as exc:
        raise UsageError(str(exc)) from None
    except KeyboardInterrupt:
        print(
            f"{PROG}: interrupted; finished episodes are in {args.out}/episodes.csv, rerun to continue",
            file=sys.stderr,
        )
        return EXIT_INTERRUPTED
    print((Path(args.out) / "report.md").read_text())
    print(f"outputs in {args.out} ({result['wall_s']:.0f} s)")
    return 0


def _cmd_experiment_rewards(args: argparse.Namespace) -> int:
    from firescape.evaluation.experiments.exp2 import ExperimentConfigError
    from firescape.evaluation.experiments.rewards import (
        load_rewards_config,
        rewards_config_from_dict,
        run_rewards,
    )

    others = (
        "episodes",
        "workers",
        "building",
        *_EXP_ONLY["exp1"],
        *_EXP_ONLY["exp2"],
        *_EXP_ONLY["robustness"],
    )
    wrong = [key for key in others if getattr(args, key) is not None]
    if wrong:
        raise UsageError(f"--{wrong[0]} is not an option of rewards")
    keys = ("runs", "max_steps", "seed", "num_envs", "summary_freq")
    overrides = {key: getattr(args, key) for key in keys if getattr(args, key) is not None}
    try:
        config = (
            load_rewards_config(args.config, **overrides)
            if args.config
            else rewards_config_from_dict(overrides)
        )
        if args.methods:
            config = config.select(args.methods)
        result = run_rewards(config, args.out, progress=not args.no_progress)
    except (ExperimentConfigError, ValueError, OSError) as exc:
        raise UsageError(str(exc)) from None
    except KeyboardInterrupt:
        print(
            f"{PROG}: interrupted; finished training runs are kept in {args.out}/runs, rerun to continue "
            "(an unfinished run resumes)",
            file=sys.stderr,
        )
        return EXIT_INTERRUPTED
    print((Path(args.out) / "report.md").read_text())
    print(f"outputs in {args.out} ({result['wall_s']:.0f} s of training)")
    return 0


def _record(args: argparse.Namespace):
    """Record the episode the ``replay``/``render`` arguments name; bad inputs are usage errors."""
    from firescape.building import default_building, load_building
    from firescape.viz.record import record_episode

    try:
        building = load_building(args.building) if args.building else default_building()
        return record_episode(
            building,
            args.strategy,
            args.level,
            args.seed,
            sample_every_ticks=args.sample_every,
            population=args.population,
        )
    except (ValueError, OSError, KeyError) as exc:  # BuildingError, LevelError, bad names
        raise UsageError(str(exc).strip("'\"")) from None


def _check_suffix(path: str, suffixes: tuple[str, ...], option: str) -> None:
    if not path.lower().endswith(suffixes):
        raise UsageError(f"{option} {path!r}: expected a name ending in {' or '.join(suffixes)}")


def _cmd_replay(args: argparse.Namespace) -> int:
    from firescape.viz.replay import write_replay_html

    _check_suffix(args.out, (".html", ".htm"), "--out")
    if args.trace:
        _check_suffix(args.trace, (".json", ".json.gz"), "--trace")
    trace = _record(args)
    try:
        out = write_replay_html(trace, args.out)
        if args.trace:
            from firescape.sim.recorder import save_trace

            save_trace(trace, args.trace)
    except (ValueError, OSError) as exc:
        raise UsageError(str(exc)) from None
    result = trace.to_dict()["result"]
    survival = 100 * result["survival_rate"]
    print(
        f"{args.strategy} on {args.level}, seed {args.seed}: survival {survival:.1f}%, "
        f"{trace.n_frames} frames"
    )
    print(f"replay: {out}")
    if args.trace:
        print(f"trace: {args.trace}")
    return 0


def _cmd_view(args: argparse.Namespace) -> int:
    from firescape.viz.replay import serve

    try:
        server = serve(args.source, host="127.0.0.1", port=args.port)
    except (ValueError, OSError) as exc:  # ReplayError, a port in use
        raise UsageError(str(exc)) from None
    # Ctrl-C (SIGINT) stops the server even when started from a shell that ignores SIGINT in
    # background jobs (nohup ... &), which Python would otherwise inherit
    signal.signal(signal.SIGINT, signal.default_int_handler)
    print(f"serving {args.source} at {server.url} (Ctrl-C to stop)", flush=True)
    try:
        server.wait()
    except KeyboardInterrupt:
        print(f"{PROG}: stopped", file=sys.stderr)
    finally:
        server.close()
    return 0


def _cmd_render(args: argparse.Namespace) -> int:
    from firescape.viz.frames import write_gif, write_mp4

    suffix = args.out.lower().rsplit(".", 1)[-1] if "." in args.out else ""
    if suffix not in ("gif", "mp4"):
        raise UsageError(f"--out {args.out!r}: expected a name ending in .gif or .mp4")
    if args.trace:
        from firescape.sim.recorder import load_trace

        try:
            trace = load_trace(args.trace)
        except (ValueError, OSError) as exc:  # TraceError
            raise UsageError(str(exc)) from None
    else:
        trace = _record(args)
    try:
        out = (write_gif if suffix == "gif" else write_mp4)(
            trace, args.out, fps=args.fps, px=args.px, width=args.width
        )
    except (ValueError, OSError, ImportError) as exc:
        raise UsageError(str(exc)) from None
    print(f"{suffix.upper()}: {out} ({trace.n_frames} frames at {args.fps:g} fps)")
    return 0


def _cmd_train(args: argparse.Namespace) -> int:
    from firescape.rl.demos import DemoError
    from firescape.rl.trainer import RunFolderError, run_report, train
    from firescape.sim.config import ConfigError

    run_dir = Path(args.results) / args.run_id
    for parent in (Path(args.results), *Path(args.results).parents):
        if parent.exists() and not parent.is_dir():
            raise UsageError(
                f"--results {args.results}: {parent} is a file, not a folder; choose another --results"
            )
    try:
        train(
            args.config,
            run_dir,
            seed=args.seed,
            max_steps=args.max_steps,
            num_envs=args.num_envs,
            workers=args.workers,
            summary_freq=args.summary_freq,
            backend=args.backend,
            ray_address=args.ray_address,
            collection=args.collection,
            resume=args.resume,
            force=args.force,
            progress=not args.no_progress,
        )
    except (ConfigError, RunFolderError, DemoError) as exc:
        raise UsageError(str(exc)) from None
    except OSError as exc:  # the run folder cannot be made or written
        raise UsageError(
            f"--results {args.results}: cannot write the run folder {run_dir} ({exc.strerror or exc}); "
            "checkpoints written so far are kept, continue with --resume once it is writable"
        ) from None
    except KeyboardInterrupt:
        print(f"{PROG}: {run_report(run_dir, interrupted=True)}", file=sys.stderr)
        return EXIT_INTERRUPTED
    if (run_dir / "policy.pt").exists() and not (run_dir / "policy.onnx").exists():
        missing = _missing_export_packages()
        why = f"{', '.join(missing)} not installed" if missing else "the export failed"
        print(
            f"{PROG}: note: no {run_dir / 'policy.onnx'} ({why}): pip install 'firescape[export]', then "
            f"firescape export {run_dir / 'policy.pt'} --out {run_dir / 'policy.onnx'}",
            file=sys.stderr,
        )
    print(run_report(run_dir))
    return 0


def _cmd_record_demos(args: argparse.Namespace) -> int:
    from firescape.rl.demos import record_demos
    from firescape.sim.config import ConfigError

    _check_suffix(args.out, (".npz",), "--out")
    env: dict = {}
    try:
        if args.config:
            from firescape.rl.config import load_train_config

            env = load_train_config(args.config).env.to_dict()
            env.pop("render_mode", None)
        for key in ("fire", "level", "building"):
            if getattr(args, key) is not None:
                env[key] = getattr(args, key)
        demos, wall_s = record_demos(
            args.episodes,
            args.out,
            env=env,
            seed=args.seed,
            driver=args.driver,
            merge=args.merge,
            teacher=args.teacher,
        )
    except (ConfigError, ValueError, OSError) as exc:
        raise UsageError(str(exc)) from None
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted; nothing written to {args.out}", file=sys.stderr)
        return EXIT_INTERRUPTED
    part = demos.meta["parts"][-1]
    who = args.teacher if args.driver is None else f"{args.driver} (labelled by {args.teacher})"
    merged = f", {demos.meta['episodes']} episodes in all with {args.merge}" if args.merge else ""
    print(
        f"demonstrations: {args.out} ({args.episodes} episodes driven by {who}, survival "
        f"{100 * part['survival']:.1f}%{merged}, {demos.steps:,} decision steps, {wall_s:.0f} s)"
    )
    return 0


def _cmd_ship_policy(args: argparse.Namespace) -> int:
    from firescape.evaluation.shipping import ship_policy

    try:
        folder = ship_policy(
            args.run,
            args.name,
            episodes=args.eval_episodes,
            levels=args.levels,
            seed=args.seed,
            workers=args.workers,
            progress=not args.no_progress,
            commit=args.commit,
        )
    except (ValueError, OSError) as exc:  # ShipError, LevelError, a bad policy, an unwritable folder
        raise UsageError(str(exc)) from None
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted; nothing shipped", file=sys.stderr)
        return EXIT_INTERRUPTED
    print((folder / "card.md").read_text(encoding="utf-8"))
    print(f"shipped {args.name}: {folder / 'policy.pt'} (card: {folder / 'card.yaml'})")
    return 0


def _cmd_reevaluate_policy(args: argparse.Namespace) -> int:
    from firescape.evaluation.shipping import reevaluate_policy

    for name in args.names:
        try:
            folder = reevaluate_policy(
                name,
                episodes=args.eval_episodes,
                seed=args.seed,
                workers=args.workers,
                progress=not args.no_progress,
            )
        except (ValueError, OSError) as exc:  # ShipError, a missing policy, an unwritable folder
            raise UsageError(str(exc)) from None
        except KeyboardInterrupt:
            print(f"{PROG}: interrupted; the card of {name} is as it was", file=sys.stderr)
            return EXIT_INTERRUPTED
        print((folder / "card.md").read_text(encoding="utf-8"))
        print(f"re-evaluated {name}: {folder / 'card.yaml'}")
    return 0


def _cmd_curves(args: argparse.Namespace) -> int:
    from firescape.evaluation.experiments.rewards import plot_runs

    for run in args.runs:
        if not Path(run).is_dir():
            raise UsageError(f"{run}: no such run folder")
    try:
        paths = plot_runs(args.runs, Path(args.out).with_suffix(""))
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    print("wrote " + ", ".join(str(p) for p in paths))
    return 0


_EXPORT_PACKAGES = ("onnx", "onnxruntime", "onnxscript")


def _missing_export_packages() -> list[str]:
    """The packages of the ``export`` extra that cannot be imported here."""
    import importlib.util

    missing = []
    for name in _EXPORT_PACKAGES:
        try:
            found = importlib.util.find_spec(name) is not None
        except (ImportError, ValueError):  # a stand-in module without a spec
            found = False
        if not found:
            missing.append(name)
    return missing


def _cmd_export(args: argparse.Namespace) -> int:
    _check_suffix(args.out, (".onnx",), "--out")
    missing = _missing_export_packages()
    if missing:
        raise UsageError(
            f"export needs {', '.join(missing)}, not installed here: pip install 'firescape[export]' "
            "(or pip install -e '.[export]' in a checkout)"
        )
    try:
        from firescape.rl.export import export_and_check
    except ImportError as exc:
        raise UsageError(
            f"export needs onnx and onnxruntime (pip install 'firescape[export]'): {exc}"
        ) from None
    try:
        out, check = export_and_check(args.policy, args.out)
    except ImportError as exc:  # a broken install of the export packages
        raise UsageError(f"export: {exc}; reinstall with pip install 'firescape[export]'") from None
    except (ValueError, OSError) as exc:  # PolicyFileError names the file
        raise UsageError(str(exc)) from None
    except AssertionError as exc:
        raise UsageError(f"{args.out}: the export does not match PyTorch: {exc}") from None
    print(f"ONNX: {out}")
    print(
        f"check: {check.actions} actions, max target difference {check.max_target_diff:.3g}, "
        f"max memory difference {check.max_memory_diff:.3g}, same commands"
    )
    return 0


def _cmd_run(args: argparse.Namespace) -> int:
    from firescape.building import default_building, load_building
    from firescape.evaluation import EpisodeRun, format_summary, summarise

    if (args.resume or args.force) and not args.out:
        raise UsageError("--resume and --force need --out FILE.csv")
    try:
        building = load_building(args.building) if args.building else default_building()
        plan = EpisodeRun(
            building,
            args.strategy,
            args.level,
            range(args.seed, args.seed + args.episodes),
            population=args.population,
            csv_path=args.out,
            resume=args.resume,
            force=args.force,
            progress=not args.no_progress,
            workers=args.workers,
        )
    except (ValueError, OSError) as exc:  # BuildingError, LevelError, ResultsFileError, bad names
        raise UsageError(str(exc)) from None
    if plan.truncated_line:
        print(
            f"{PROG}: {args.out}: dropping its last line, cut short by an interrupted write", file=sys.stderr
        )
    skipped = len(plan.episodes) - len(plan.pending)
    if skipped:
        print(f"{PROG}: {args.out}: {skipped} of {len(plan.episodes)} episodes already done", file=sys.stderr)
    try:
        rows = plan.run()
    except KeyboardInterrupt:
        saved = f"; finished episodes are in {args.out}, continue with --resume" if args.out else ""
        print(f"{PROG}: interrupted{saved}", file=sys.stderr)
        return EXIT_INTERRUPTED
    except OSError as exc:  # the results file became unwritable (disk full, removed folder, ...)
        raise UsageError(
            f"--out {args.out}: cannot write ({exc.strerror or exc}); the episodes finished before are "
            "in it, free the space or fix the path and continue with --resume"
        ) from None
    print(f"{building.name}: {len(rows)} episodes")
    print(format_summary(summarise(rows)))
    if args.out:
        print(f"per-episode results: {args.out}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = build_parser()
    try:
        try:
            args = parser.parse_args(argv)
        except SystemExit as exc:  # --help and --version exit through argparse
            return int(exc.code or 0)
        if args.command is None:
            parser.print_help(sys.stderr)
            return EXIT_USAGE
        return args.handler(args)
    except UsageError as exc:
        print(f"{PROG}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
