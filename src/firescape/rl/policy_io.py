"""Saving and loading the robots' policy for use outside the trainer.

A *policy file* (``results/ID/policy.pt``) is a plain dict of tensors and built-in values, loaded with
``torch.load(..., weights_only=True)`` so that a file from elsewhere cannot run code:

``format``          ``"firescape-policy v1"``
``actor_config``    :meth:`RobotActor.config` (observation shapes, network settings)
``actor``           the actor's ``state_dict`` (includes the running normalisation statistics)
``env``             the env settings the policy was trained with that decide what it sees and does
                    (``building``, ``robot_command``, ``grid_size``, ``max_decision_interval_s``,
                    ``population``)
``step``            the training step it was taken at

A training checkpoint (``results/ID/checkpoints/step-N.pt``) holds the same keys under
``policy`` next to the trainer's state, so :func:`load_policy` accepts either, or a run folder (its
``policy.pt``, else its newest checkpoint).
"""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Any

import torch

from firescape._atomic import write_bytes_atomic
from firescape.rl.models import RobotActor

POLICY_FORMAT = "firescape-policy v1"
CHECKPOINT_FORMAT = "firescape-checkpoint v1"

__all__ = ["POLICY_FORMAT", "CHECKPOINT_FORMAT", "LoadedPolicy", "policy_dict", "save_torch", "load_policy"]


class PolicyFileError(ValueError):
    """A policy or checkpoint file that cannot be used; the message names the file."""


def policy_dict(actor: RobotActor, env: dict[str, Any], step: int) -> dict[str, Any]:
    """The policy-file dict for ``actor`` (tensors copied to CPU)."""
    return {
        "format": POLICY_FORMAT,
        "actor_config": actor.config(),
        "actor": {k: v.detach().cpu().clone() for k, v in actor.state_dict().items()},
        "env": dict(env),
        "step": int(step),
    }


def save_torch(obj: Any, path: str | os.PathLike[str]) -> None:
    """``torch.save`` to ``path`` atomically (a reader never sees half a file)."""
    buf = io.BytesIO()
    torch.save(obj, buf)
    write_bytes_atomic(Path(path), buf.getvalue())


class LoadedPolicy:
    """A rebuilt :class:`RobotActor` (eval mode) with the env settings it was trained under."""

    def __init__(self, actor: RobotActor, env: dict[str, Any], step: int, path: Path) -> None:
        self.actor = actor
        self.env = env
        self.step = step
        self.path = path


def _resolve(path: Path) -> Path:
    if path.is_dir():
        if (path / "policy.pt").is_file():
            return path / "policy.pt"
        ckpts = sorted((path / "checkpoints").glob("step-*.pt"), key=_step_of)
        if ckpts:
            return ckpts[-1]
        raise PolicyFileError(f"{path}: no policy.pt and no checkpoints/step-*.pt in this run folder")
    if not path.is_file():
        raise PolicyFileError(f"{path}: no such policy file or run folder")
    return path


def _step_of(path: Path) -> int:
    try:
        return int(path.stem.split("-", 1)[1])
    except (IndexError, ValueError):
        return -1


def load_policy(path: str | os.PathLike[str]) -> LoadedPolicy:
    """Load a policy file, a checkpoint or a run folder (never runs code from the file)."""
    file = _resolve(Path(path))
    try:
        data = torch.load(file, map_location="cpu", weights_only=True)
    except Exception as exc:  # noqa: BLE001 - any unpickling failure is a bad file
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise PolicyFileError(f"{file}: not a firescape policy or checkpoint ({first})") from None
    if isinstance(data, dict) and data.get("format") == CHECKPOINT_FORMAT:
        data = data.get("policy")
    if not isinstance(data, dict) or data.get("format") != POLICY_FORMAT:
        raise PolicyFileError(f"{file}: expected format '{POLICY_FORMAT}' or '{CHECKPOINT_FORMAT}'")
    for key in ("actor_config", "actor", "env"):
        if key not in data:
            raise PolicyFileError(f"{file}: missing key '{key}'")
    try:
        actor = RobotActor.from_config(data["actor_config"])
        actor.load_state_dict(data["actor"])
    except (KeyError, TypeError, RuntimeError, ValueError) as exc:
        raise PolicyFileError(f"{file}: the network does not match its settings ({exc})") from None
    actor.eval()
    return LoadedPolicy(actor, dict(data["env"]), int(data.get("step", 0)), file)
