"""The ``firescape`` command line: one entry point with subcommands.

``firescape run`` plays strategies on levels for a range of seeds, appends one CSV row per finished
episode (``--out``) and prints the mean ± standard error of the metrics per strategy and level.
Usage errors and bad inputs (a building file, a level, a strategy name, a population) print one line
``firescape: error: ...`` to stderr and exit with status 2.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from importlib import metadata
from typing import NoReturn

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
    try:
        return metadata.version("firescape")
    except metadata.PackageNotFoundError:
        return "unknown"


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def _non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer >= 0, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected an integer >= 0, got {text!r}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog=PROG,
        description="Building-fire evacuation with guidance robots: simulate, evaluate, compare.",
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {_version()}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    run = sub.add_parser(
        "run",
        help="run strategies on levels and print the metrics",
        description=(
            "Run every strategy on every level for seeds S, S+1, ..., S+N-1, optionally append one CSV "
            "row per episode to --out, and print mean ± standard error per strategy and level."
        ),
    )
    run.add_argument("--strategy", nargs="+", default=["greedy"], metavar="NAME",
                     help="one or more strategies: none, greedy (default: greedy)")
    run.add_argument("--level", nargs="+", default=["L3"], metavar="LEVEL",
                     help="one or more of L1..L5, random, none, or a level file (default: L3)")
    run.add_argument("--episodes", type=_positive_int, default=10, metavar="N",
                     help="episodes per strategy and level (default: 10)")
    run.add_argument("--seed", type=_non_negative_int, default=0, metavar="S",
                     help="first seed (default: 0)")
    run.add_argument("--building", metavar="FILE", help="a building file (default: the shipped building)")
    run.add_argument("--population", type=_positive_int, metavar="N",
                     help="total number of people, spread evenly over the floors (default: the building's)")
    run.add_argument("--out", metavar="FILE.csv", help="append one row per finished episode to this CSV")
    again = run.add_mutually_exclusive_group()
    again.add_argument("--resume", action="store_true",
                       help="continue an existing --out file, skipping the episodes it already holds")
    again.add_argument("--force", action="store_true", help="overwrite an existing --out file")
    run.add_argument("--workers", type=_positive_int, default=1, metavar="K",
                     help="run episodes in K processes (default: 1; the results are the same)")
    run.add_argument("--no-progress", action="store_true", help="do not show a progress bar")
    run.set_defaults(handler=_cmd_run)
    return parser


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
        print(f"{PROG}: {args.out}: dropping its last line, cut short by an interrupted write",
              file=sys.stderr)
    skipped = len(plan.episodes) - len(plan.pending)
    if skipped:
        print(f"{PROG}: {args.out}: {skipped} of {len(plan.episodes)} episodes already done", file=sys.stderr)
    try:
        rows = plan.run()
    except KeyboardInterrupt:
        saved = f"; finished episodes are in {args.out}, continue with --resume" if args.out else ""
        print(f"{PROG}: interrupted{saved}", file=sys.stderr)
        return EXIT_INTERRUPTED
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
