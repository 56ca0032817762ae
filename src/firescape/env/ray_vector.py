"""Env workers as Ray actors: ``RayVectorEnv(num_envs, workers=K, seed=0, config=..., address=None)``.

The same batch as :class:`firescape.env.vector.VectorEnv` (same spaces, arrays, auto-reset and seeds;
see that module), its ``K`` slices of envs stepped by ``K`` Ray actors instead of worker processes.
Each actor holds one slice (the same contiguous slices as ``workers=K`` processes), asks Ray for one
CPU and runs with ``NUMBA_NUM_THREADS=1``; the actions are checked in the caller before any env
moves. Same seed, config and actions give the same arrays as the process workers, bit for bit, as
long as no actor dies.

Ray
    A process that has called ``ray.init`` already uses its Ray as it is (and leaves it up). Else
    ``address=None`` starts a local Ray with ``num_cpus=K`` (no dashboard), shut down by
    ``close()``, and ``address="auto"``, ``"HOST:6379"`` or ``"ray://HOST:10001"`` connects to that
    cluster (Ray's own conventions; every node needs firescape installed). Ray 2.61 cannot bind a
    local Ray to 127.0.0.1 (``ray.init`` turns a loopback node address into the machine's own, and
    its servers listen on every interface): on a shared network keep its ports behind a firewall, as
    for any Ray head. Ray is the optional ``cluster`` extra (``pip install 'firescape[cluster]'``),
    imported only here, when a batch is built.

A worker that dies
    An actor can die (its node lost, killed for memory, ``ray.kill``). The next ``step()`` that
    finds it dead replaces it by a new actor for the same envs; the other slices step as usual. The
    dead actor's envs lose their episodes in flight: their row of that step is the first
    observation of a new episode, with zero rewards, no termination or truncation, ``None`` in
    ``infos["episode"]`` and ``infos["final_obs"]``, and True in ``infos["lost"]`` (bool (N,); all
    False at a step where no actor died). Env i whose lost episode played seed ``s`` goes on with
    seed ``s + 1``, the next seed of its own sequence (``seed + i * SEED_STRIDE + k + 1`` for its
    k-th episode), as if the lost episode had ended: deterministic, never a seed played before, and
    in the training range whenever the batch's seeds are. A ``reset()`` that finds an actor dead
    replaces it and resets its envs on the new one (nothing is lost); ``state()`` and
    ``worker_info()`` raise :class:`~firescape.env.vector.WorkerError` (the next step replaces it).
    ``lost_episodes`` and ``replaced_workers`` count what was lost and replaced since the batch was
    built.
"""

from __future__ import annotations

import contextlib
import logging
import os
from typing import Any

import numpy as np

from firescape.env.config import EnvConfig
from firescape.env.vector import SEED_STRIDE, VectorEnv, WorkerError, _Batch, _join

__all__ = ["RayVectorEnv", "ray_vector_env"]

_ACTOR_ENV = {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
_REPLACE_TRIES = 3  # a replacement that dies at once is replaced again, this many times at most


def ray_vector_env(
    num_envs: int,
    *,
    workers: int = 1,
    seed: int = 0,
    address: str | None = None,
    config: EnvConfig | None = None,
    **kwargs: Any,
) -> RayVectorEnv:
    """``num_envs`` envs built from ``config`` or ``kwargs`` (as :func:`firescape.vector_env`), stepped
    by ``workers`` Ray actors on the local Ray (``address=None``) or the cluster at ``address``."""
    return RayVectorEnv(num_envs, workers=workers, seed=seed, address=address, config=config, **kwargs)


class _BatchActor:
    """One slice of the envs inside a Ray actor (wrapped with ``ray.remote`` by :class:`RayVectorEnv`)."""

    def __init__(self, config: EnvConfig, indices: list[int]) -> None:
        for name, value in _ACTOR_ENV.items():  # set by the actor's runtime_env as well
            os.environ.setdefault(name, value)
        self.batch = _Batch(config, indices)

    def ready(self) -> bool:
        return True

    def call(self, command: str, *args: Any) -> Any:
        out = getattr(self.batch, command)(*args)
        if command == "describe":
            import ray

            for row in out:
                row["node"] = ray.get_runtime_context().get_node_id()
        return out


class RayVectorEnv(VectorEnv):
    """``num_envs`` firescape envs stepped by Ray actors; see the module docstring."""

    def __init__(
        self,
        num_envs: int,
        *,
        workers: int = 1,
        seed: int = 0,
        address: str | None = None,
        config: EnvConfig | None = None,
        **kwargs: Any,
    ) -> None:
        if isinstance(workers, (int, np.integer)) and not isinstance(workers, bool) and workers < 1:
            raise ValueError(f"ray vector_env: workers (Ray actors) must be at least 1, got {workers!r}")
        if address is not None and (not isinstance(address, str) or not address):
            raise ValueError(f"ray vector_env: address must be a Ray address string, got {address!r}")
        self.address = address
        self.lost_episodes = 0
        self.replaced_workers = 0
        self._actors: list[Any] = []
        self._slices: list[list[int]] = []
        self._ray_started = False
        self._episode_seed: np.ndarray | None = None
        self._lost = np.zeros(0, np.bool_)
        super().__init__(num_envs, workers=workers, seed=seed, config=config, **kwargs)

    # ------------------------------------------------------------------ actors
    def _start_workers(self, slices: list[list[int]]) -> None:
        try:
            import ray  # the optional cluster extra
        except ImportError:
            raise ImportError(
                "the Ray backend needs Ray: pip install 'firescape[cluster]' (or pip install ray)"
            ) from None
        self._ray = ray
        self._slices = slices
        self._lost = np.zeros(self.num_envs, np.bool_)
        try:
            if not ray.is_initialized():
                options: dict[str, Any] = {
                    "include_dashboard": False,
                    "log_to_driver": False,
                    "logging_level": logging.WARNING,
                }
                if self.address is None:
                    options["num_cpus"] = len(slices)
                else:
                    options["address"] = self.address
                ray.init(**options)
                self._ray_started = True
            self._actor_class = ray.remote(
                num_cpus=1, max_restarts=0, runtime_env={"env_vars": dict(_ACTOR_ENV)}
            )(_BatchActor)
            self._config_ref = ray.put(self.config)
            self._actors = [self._actor_class.remote(self._config_ref, ix) for ix in slices]
            ray.get([actor.ready.remote() for actor in self._actors])
        except BaseException:
            self.close()
            raise

    @property
    def actors(self) -> list[Any]:
        """The actor handle of each slice (``worker_info()`` says which envs each holds)."""
        return list(self._actors)

    def _replace(self, w: int) -> None:
        """A new actor for slice ``w`` in place of the dead one."""
        with contextlib.suppress(Exception):
            self._ray.kill(self._actors[w], no_restart=True)
        self._actors[w] = self._actor_class.remote(self._config_ref, self._slices[w])
        self.replaced_workers += 1

    def _take_over(self, w: int) -> dict[str, Any]:
        """Replace dead slice ``w`` and start its envs on their next seeds: the slice's step result,
        every row a lost episode's replacement (see the module docstring)."""
        indices = self._slices[w]
        if self._episode_seed is None:  # died before the first reset: start where a reset would
            episodes = [0] * len(indices)
        else:
            episodes = [int(self._episode_seed[i]) - (self.seed + i * SEED_STRIDE) + 1 for i in indices]
        out = self._on_new_actor(w, "restart", self.seed, episodes)
        m = len(indices)
        out["episode"] = [None] * m
        out["final_obs"] = [None] * m
        out["lost"] = np.ones(m, np.bool_)
        self.lost_episodes += m
        return out

    def _on_new_actor(self, w: int, command: str, *args: Any) -> Any:
        for attempt in range(_REPLACE_TRIES):
            self._replace(w)
            try:
                return self._ray.get(self._actors[w].call.remote(command, *args))
            except self._ray.exceptions.RayActorError:
                if attempt == _REPLACE_TRIES - 1:
                    raise WorkerError(
                        f"ray vector_env worker {w} (envs {self._slices[w][0]}-{self._slices[w][-1]}): "
                        f"{_REPLACE_TRIES} replacements in a row died"
                    ) from None
        raise AssertionError("unreachable")

    def _dead(self, w: int, error: Exception) -> WorkerError:
        ix = self._slices[w]
        return WorkerError(
            f"ray vector_env worker {w} (envs {ix[0]}-{ix[-1]}) died ({type(error).__name__}); "
            "the next step() replaces it"
        )

    # ------------------------------------------------------------------ calls
    def _call(self, command: str, *args: Any) -> Any:
        refs = [actor.call.remote(command, *args) for actor in self._actors]
        parts = []
        for w, ref in enumerate(refs):
            try:
                parts.append(self._ray.get(ref))
            except self._ray.exceptions.RayActorError as error:
                if command != "reset":
                    raise self._dead(w, error) from None
                parts.append(self._on_new_actor(w, "reset", *args))
        out = _join(parts)
        if command == "reset":
            self._episode_seed = out["episode_seed"].copy()
            self._lost = np.zeros(self.num_envs, np.bool_)
        return out

    def _call_split(self, command: str, actions: dict[str, dict[str, np.ndarray]]) -> Any:
        refs = []
        for w, actor in enumerate(self._actors):
            lo, hi = self._slices[w][0], self._slices[w][-1] + 1
            part = {a: {key: value[lo:hi] for key, value in keys.items()} for a, keys in actions.items()}
            refs.append(actor.call.remote(command, part))
        parts = []
        for w, ref in enumerate(refs):
            try:
                part = self._ray.get(ref)
                part["lost"] = np.zeros(len(self._slices[w]), np.bool_)
            except self._ray.exceptions.RayActorError:
                part = self._take_over(w)
            parts.append(part)
        out = _join(parts)
        self._episode_seed = out["episode_seed"].copy()
        self._lost = out.pop("lost")
        return out

    def step(self, actions: dict[str, dict[str, Any]]):
        """Step every env once (replacing dead actors); returns ``(obs, rewards, terminations,
        truncations, infos)``, ``infos["lost"]`` marking the envs whose episode was lost."""
        obs, rewards, terminations, truncations, infos = super().step(actions)
        infos["lost"] = self._lost
        return obs, rewards, terminations, truncations, infos

    def close(self) -> None:
        """Stop the actors and, if this batch started Ray, Ray itself."""
        if self._closed:
            return
        ray = getattr(self, "_ray", None)
        if ray is not None:
            for actor in self._actors:
                with contextlib.suppress(Exception):
                    ray.kill(actor, no_restart=True)
            self._actors = []
            if self._ray_started:
                with contextlib.suppress(Exception):
                    ray.shutdown()
                self._ray_started = False
        super().close()

    def __repr__(self) -> str:
        where = self.address or "local Ray"
        return (
            f"RayVectorEnv(num_envs={self.num_envs}, workers={self.workers}, seed={self.seed}, "
            f"address={where!r}, agents={self.possible_agents})"
        )
