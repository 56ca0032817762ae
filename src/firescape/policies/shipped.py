"""The trained robot policies shipped in the package, by name.

``rlr-b``, ``rlr-o``, ``arlr-b`` and ``arlr-o`` are the paper's four learned strategies, trained
from scratch: MA-POCA on exactly the paper's observation (its grid sensors and vector,
``route_features: none``), no demonstrations, from ``configs/train/{rlr,arlr}_{basic,optimized}.yaml``.
RLR's robots are trained against random fire, ARLR's against the adversarial fire agent, each with
the basic (``-b``) or the optimized (``-o``) reward. The paper's RLR and ARLR use the optimized
reward, so the aliases ``rlr`` and ``arlr`` name ``rlr-o`` and ``arlr-o``.

``rlr-b-clone``, ``rlr-o-clone``, ``arlr-b-clone`` and ``arlr-o-clone`` are clones of the planner,
from ``configs/train/shipped/*.yaml``: cloned from its robots' demonstrations (pure cloning first,
then MA-POCA with a cloning loss that fades over 100k env steps), with route features in their
observation (the door deadlines; the ``-o`` ones also the planner's own plan, ``route_features:
greedy_plan``). Up to release 0.2.0 they shipped as ``rlr-b``, ``rlr-o``, ``arlr-b`` and ``arlr-o``
(so ``rlr`` and ``arlr`` were clones).

Each name is a folder ``<shipped_policy_dir()>/<name>/`` holding ``policy.pt`` (a policy file,
:mod:`firescape.rl.policy_io`), ``card.yaml`` (how it was made and how it plays, written by
``firescape ship-policy``; keys in :mod:`firescape.evaluation.shipping`) and ``card.md`` (the card
for people to read). A name may be given with ``:deterministic`` like a path (``rlr-b:deterministic``).

``shipped_policy_dir()`` is the package's ``data/policies/`` unless the environment variable
``FIRESCAPE_POLICY_DIR`` names another folder (tests, or a user's own set of shipped policies).
A name whose policy is not in that folder is refused in one line saying how to train and ship one.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml

POLICY_DIR_ENV = "FIRESCAPE_POLICY_DIR"
FROM_SCRATCH_NAMES: tuple[str, ...] = ("rlr-b", "rlr-o", "arlr-b", "arlr-o")  # the paper's learners
CLONE_NAMES: tuple[str, ...] = ("rlr-b-clone", "rlr-o-clone", "arlr-b-clone", "arlr-o-clone")  # the planner's
SHIPPED_NAMES: tuple[str, ...] = FROM_SCRATCH_NAMES + CLONE_NAMES
ALIASES: dict[str, str] = {"rlr": "rlr-o", "arlr": "arlr-o"}  # the paper's RLR/ARLR: optimized reward
# the training config of each name, relative to configs/train/ (a clone's header says how to record
# the demonstrations it is cloned from)
TRAIN_CONFIGS: dict[str, str] = {
    "rlr-b": "rlr_basic",
    "rlr-o": "rlr_optimized",
    "arlr-b": "arlr_basic",
    "arlr-o": "arlr_optimized",
    "rlr-b-clone": "shipped/rlr_basic",
    "rlr-o-clone": "shipped/rlr_optimized",
    "arlr-b-clone": "shipped/arlr_basic",
    "arlr-o-clone": "shipped/arlr_optimized",
}
POLICY_FILE = "policy.pt"
CARD_FILE = "card.yaml"
CARD_MD_FILE = "card.md"
_DETERMINISTIC = ":deterministic"

__all__ = [
    "ALIASES",
    "CLONE_NAMES",
    "FROM_SCRATCH_NAMES",
    "POLICY_DIR_ENV",
    "SHIPPED_NAMES",
    "ShippedPolicyMissing",
    "TRAIN_CONFIGS",
    "canonical_name",
    "is_shipped_name",
    "load_card",
    "shipped_policy_dir",
    "shipped_policy_path",
    "shipped_now",
]


class ShippedPolicyMissing(ValueError):
    """A shipped policy's name whose policy file is not in this release (or this policy folder)."""


def shipped_policy_dir() -> Path:
    """Where the shipped policies are: ``$FIRESCAPE_POLICY_DIR`` if set, else the package's
    ``data/policies/``."""
    override = os.environ.get(POLICY_DIR_ENV)
    if override:
        return Path(override)
    return Path(__file__).resolve().parents[1] / "data" / "policies"


def canonical_name(name: str) -> str | None:
    """The shipped policy's name (``rlr-o`` for ``rlr``; a ``:deterministic`` suffix ignored), or None
    if ``name`` names no shipped policy."""
    if not isinstance(name, str):
        return None
    base = name[: -len(_DETERMINISTIC)] if name.endswith(_DETERMINISTIC) else name
    base = ALIASES.get(base, base)
    return base if base in SHIPPED_NAMES else None


def is_shipped_name(name: str) -> bool:
    """Whether ``name`` is one of the shipped policies' names or aliases (shipped now or not)."""
    return canonical_name(name) is not None


def _missing(name: str, canonical: str) -> ShippedPolicyMissing:
    called = f"'{name}'" if name == canonical else f"'{name}' ({canonical})"
    config = f"configs/train/{TRAIN_CONFIGS[canonical]}.yaml"
    how = f"train one with 'firescape train {config} --run-id ID'"
    if canonical in CLONE_NAMES:
        how = f"record the planner's demonstrations as {config}'s header says, then {how}"
    return ShippedPolicyMissing(
        f"strategy {called}: no trained policy ships for it in this release (no {POLICY_FILE} in "
        f"{shipped_policy_dir() / canonical}); {how}, then 'firescape ship-policy "
        f"results/ID --name {canonical}'"
    )


def shipped_policy_path(name: str) -> Path:
    """The policy file of the shipped policy ``name`` (an alias and ``:deterministic`` allowed);
    :class:`ShippedPolicyMissing` if it is not shipped, ValueError if ``name`` is no such name."""
    canonical = canonical_name(name)
    if canonical is None:
        raise ValueError(
            f"'{name}' is not a shipped policy's name: expected one of {', '.join(SHIPPED_NAMES)} "
            f"or {', '.join(ALIASES)}"
        )
    path = shipped_policy_dir() / canonical / POLICY_FILE
    if not path.is_file():
        base = name[: -len(_DETERMINISTIC)] if name.endswith(_DETERMINISTIC) else name
        raise _missing(base, canonical)
    return path


def shipped_now() -> list[str]:
    """The names whose policy file is in :func:`shipped_policy_dir` now."""
    folder = shipped_policy_dir()
    return [n for n in SHIPPED_NAMES if (folder / n / POLICY_FILE).is_file()]


def load_card(name: str) -> dict[str, Any]:
    """The card of the shipped policy ``name`` (``card.yaml``, read with ``yaml.safe_load``)."""
    path = shipped_policy_path(name).with_name(CARD_FILE)
    try:
        card = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the policy card ({exc})") from None
    if not isinstance(card, dict):
        raise ValueError(f"{path}: expected a mapping of card keys")
    return card
