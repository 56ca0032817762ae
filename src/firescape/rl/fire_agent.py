"""A trained fire agent (the paper's adversary, eq. 7-10) as a file, and playing it.

A *fire-agent file* (``fire_agent.pt``) is a plain dict of tensors and built-in values, loaded with
``torch.load(..., weights_only=True)`` so that a file from elsewhere cannot run code:

``format``          ``"firescape-fire-agent v1"``
``model_config``    the observation shapes and network settings that rebuild the
                    :class:`~firescape.rl.models.FireActorCritic`
``model``           its ``state_dict`` (actor and value network; playing uses the actor)
``env``             the env settings it was trained with that decide what it sees and when it acts
                    (``building``, ``population``, ``grid_size``, ``fire_sources``, ``first_fire_s``,
                    ``fire_interval_s``, ``training``)
``trained_against`` what the robots were while it learned: a scripted strategy's name, a robot
                    policy's name or path, or ``co-trained`` (ARLR: the robots learning beside it)
``step``            env steps of its training run when it was taken; ``decisions``: its decisions
                    (fire sources placed) in that run, where known

``firescape train`` with ``env.fire: adversary`` writes one beside ``policy.pt`` at the end of the run;
``firescape train-fire`` (:mod:`firescape.rl.fire_trainer`) too, and keeps one in each checkpoint.
:func:`load_fire_agent` accepts a fire-agent file, a checkpoint of either trainer (an ARLR checkpoint is
rebuilt with its run's ``config.yaml``) or a run folder (its ``fire_agent.pt``, else its newest checkpoint).

:class:`FireAgentPlayer` plays a loaded agent through an episode: when a source is due it runs the actor
on the env's ``fire`` observation and *samples* the action (the position from the Gaussian,
``clamp(mean + std * noise, -s, s) / s``, the floor from its categorical) with a NumPy generator seeded
from the episode's seed, as the learned robot strategies do, so the same seed gives the same episode bit
for bit; ``deterministic`` plays the mean and the most likely floor instead.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np
import torch

from firescape.rl.models import FireActorCritic, NetworkSettings, ObsSpec
from firescape.rl.policy_io import CHECKPOINT_FORMAT, POLICY_FORMAT, PolicyFileError, save_torch
from firescape.rl.policy_runtime import _sample, actor_step_module

FIRE_AGENT_FORMAT = "firescape-fire-agent v1"
FIRE_AGENT_FILE = "fire_agent.pt"
CO_TRAINED = "co-trained"  # trained_against of an ARLR run's adversary: the robots learning beside it
_FIRE_SAMPLE_SEED = 0xF12E  # mixed with the episode's seed for the fire agent's action noise

__all__ = [
    "CO_TRAINED",
    "FIRE_AGENT_FILE",
    "FIRE_AGENT_FORMAT",
    "FireAgentFileError",
    "FireAgentPlayer",
    "LoadedFireAgent",
    "fire_agent_dict",
    "fire_env_settings",
    "load_fire_agent",
    "save_fire_agent",
]


class FireAgentFileError(PolicyFileError):
    """A fire-agent file, checkpoint or run folder that cannot be used; the message names it."""


def fire_env_settings(env: Any) -> dict[str, Any]:
    """What of an :class:`~firescape.env.config.EnvConfig` decides what the fire agent sees and when
    it acts (kept in its file and card)."""
    building = env.building
    return {
        "building": building if isinstance(building, str) or building is None else building.name,
        "population": env.population,
        "grid_size": env.grid_size,
        "fire_sources": env.sim.fire_sources,
        "first_fire_s": env.sim.first_fire_s,
        "fire_interval_s": env.sim.fire_interval_s,
        "training": env.training,
    }


def fire_agent_dict(
    model: FireActorCritic,
    env: dict[str, Any],
    step: int,
    *,
    trained_against: str,
    decisions: int | None = None,
) -> dict[str, Any]:
    """The fire-agent-file dict for ``model`` (tensors copied to CPU)."""
    return {
        "format": FIRE_AGENT_FORMAT,
        "model_config": {"obs": model.spec.as_dict(), "network": model.settings.as_dict()},
        "model": {k: v.detach().cpu().clone() for k, v in model.state_dict().items()},
        "env": dict(env),
        "trained_against": str(trained_against),
        "step": int(step),
        "decisions": -1 if decisions is None else int(decisions),
    }


def save_fire_agent(data: dict[str, Any], path: str | os.PathLike[str]) -> Path:
    """Write a :func:`fire_agent_dict` atomically; returns the path."""
    save_torch(data, path)
    return Path(path)


class LoadedFireAgent:
    """A rebuilt :class:`FireActorCritic` (eval mode) with what its file says of it."""

    def __init__(self, model: FireActorCritic, data: dict[str, Any], path: Path) -> None:
        self.model = model
        self.env = dict(data["env"])
        self.trained_against = str(data.get("trained_against", ""))
        self.step = int(data.get("step", 0))
        self.decisions = int(data.get("decisions", -1))
        self.path = path
        self.grid_shape = tuple(model.spec.grid_shape)
        self.vector_dim = int(model.spec.vector_dim)
        self.n_floors = int(model.spec.n_floors)


def _read(file: Path) -> Any:
    try:
        return torch.load(file, map_location="cpu", weights_only=True)
    except Exception as exc:  # noqa: BLE001 - any unpickling failure is a bad file
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise FireAgentFileError(f"{file}: not a firescape fire agent or checkpoint ({first})") from None


def _step_of(path: Path) -> int:
    try:
        return int(path.stem.split("-", 1)[1])
    except (IndexError, ValueError):
        return -1


def _from_arlr_checkpoint(data: dict[str, Any], file: Path) -> dict[str, Any]:
    """The fire-agent dict of a robot trainer's checkpoint with an adversary (``fire_model``),
    rebuilt with the run's ``config.yaml`` (next to ``checkpoints/``)."""
    config = file.parent.parent / "config.yaml"
    if not config.is_file():
        raise FireAgentFileError(
            f"{file}: an ARLR checkpoint's fire agent is rebuilt with its run's config.yaml, "
            f"not found at {config}"
        )
    from firescape.env.firescape_env import FirescapeEnv  # the fire agent's observation shapes
    from firescape.rl.config import load_train_config

    cfg = load_train_config(config)
    env = FirescapeEnv(cfg.env)
    space = env.observation_space("fire")
    model = FireActorCritic(
        ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0])), cfg.fire.network
    )
    try:
        model.load_state_dict(data["fire_model"])
    except (KeyError, RuntimeError) as exc:
        raise FireAgentFileError(f"{file}: its fire agent does not match {config} ({exc})") from None
    return fire_agent_dict(
        model, fire_env_settings(cfg.env), int(data.get("step", 0)), trained_against=CO_TRAINED
    )


def _resolve(path: Path) -> Path:
    if path.is_dir():
        if (path / FIRE_AGENT_FILE).is_file():
            return path / FIRE_AGENT_FILE
        ckpts = sorted((path / "checkpoints").glob("step-*.pt"), key=_step_of)
        if ckpts:
            return ckpts[-1]
        raise FireAgentFileError(
            f"{path}: no {FIRE_AGENT_FILE} and no checkpoints/step-*.pt in this run folder"
        )
    if not path.is_file():
        raise FireAgentFileError(f"{path}: no such fire-agent file or run folder")
    if path.suffix.lower() != ".pt":
        raise FireAgentFileError(f"{path}: not a fire agent: expected a fire-agent file or checkpoint (.pt)")
    return path


def load_fire_agent(path: str | os.PathLike[str]) -> LoadedFireAgent:
    """Load a fire-agent file, a checkpoint or a run folder (never runs code from the file)."""
    file = _resolve(Path(path))
    data = _read(file)
    if isinstance(data, dict) and data.get("format") == CHECKPOINT_FORMAT:
        if "fire_agent" in data:  # a fire trainer's checkpoint
            data = data["fire_agent"]
        elif "fire_model" in data:  # a robot trainer's checkpoint with an adversary (ARLR)
            data = _from_arlr_checkpoint(data, file)
        else:
            raise FireAgentFileError(
                f"{file}: a checkpoint of a run without a fire agent (env.fire is not adversary)"
            )
    if isinstance(data, dict) and data.get("format") == POLICY_FORMAT:
        raise FireAgentFileError(
            f"{file}: a robot policy, not a fire agent (use it as a --strategy; a fire agent is "
            f"{FIRE_AGENT_FILE} of an ARLR or 'firescape train-fire' run)"
        )
    if not isinstance(data, dict) or data.get("format") != FIRE_AGENT_FORMAT:
        raise FireAgentFileError(f"{file}: expected format '{FIRE_AGENT_FORMAT}' or '{CHECKPOINT_FORMAT}'")
    for key in ("model_config", "model", "env"):
        if key not in data:
            raise FireAgentFileError(f"{file}: missing key '{key}'")
    try:
        config = data["model_config"]
        model = FireActorCritic(ObsSpec.from_dict(config["obs"]), NetworkSettings(**config["network"]))
        model.load_state_dict(data["model"])
    except (KeyError, TypeError, RuntimeError, ValueError) as exc:
        raise FireAgentFileError(f"{file}: the network does not match its settings ({exc})") from None
    model.eval()
    return LoadedFireAgent(model, data, file)


class FireAgentPlayer:
    """A loaded fire agent placing the sources of episodes: :meth:`reset` with each episode's seed,
    then :meth:`act` on the env's ``fire`` observation whenever a source is due."""

    def __init__(self, agent: LoadedFireAgent, *, deterministic: bool = False) -> None:
        self.agent = agent
        self.deterministic = bool(deterministic)
        self.step_module = actor_step_module(agent.model)
        self.rng = np.random.default_rng()

    def reset(self, seed: int) -> None:
        self.rng = np.random.default_rng([_FIRE_SAMPLE_SEED, int(seed)])

    def act(self, obs: dict[str, np.ndarray]) -> dict[str, Any]:
        """The fire action (``floor``, ``position``) for one ``fire`` observation."""
        grid = np.asarray(obs["grid"], dtype=np.float32)[None]
        vector = np.asarray(obs["vector"], dtype=np.float32)[None]
        previous = torch.get_num_threads()
        if previous != 1:
            torch.set_num_threads(1)
        try:
            with torch.inference_mode():
                target, logits, mean, log_std = (
                    o.numpy() for o in self.step_module(torch.from_numpy(grid), torch.from_numpy(vector))
                )
        finally:
            if previous != 1:
                torch.set_num_threads(previous)
        if self.deterministic:
            position, floor = target, np.argmax(logits, axis=-1)
        else:
            position, floor = _sample(self.rng, mean, log_std, logits, float(self.agent.model.action_scale))
        return {"floor": int(floor[0]), "position": np.asarray(position[0], dtype=np.float32)}
