"""Many ``FirescapeEnv``s as one batch: ``firescape.vector_env(num_envs, workers=0, seed=0, **config)``.

======================  ==================================================================
Agents                  ``possible_agents`` of the single env, in that fixed order (index k)
Observations            ``{agent: {"grid": float32 (N, F, 3, G, G), "vector": float32 (N, D_agent)}}``
Robot actions           ``{agent: {"target": (N, 2) in [-1, 1], "command": int (N,) in 0..2}}``
Fire actions            ``{"fire": {"floor": int (N,), "position": (N, 2) in [-1, 1]}}``
Rewards, dones          ``float32 / bool (N, n_agents)``, columns in ``possible_agents`` order
State                   ``state()``: float32 (N, D_state)
======================  ==================================================================

N = ``num_envs``. The grids are read-only; agents observed in every env share one grid array (they
all see the same world). Each row is one ``FirescapeEnv`` with the single env's semantics (see
``firescape.env.firescape_env``): event-driven decisions, rewards summed between an agent's
decisions, robots destroyed by fire leaving the episode. The batch adds three things:

Live agents
    Each env is given only the actions of the agents in its own ``agents``; the rows of the
    others are ignored (and may hold anything of the right shape). An agent that is not in an
    env's ``agents`` there gets a zero observation, zero reward, ``alive`` False and
    ``needs_action`` False. ``terminations``/``truncations`` are True only at the step where the
    agent leaves; the observation of that step is its last one.

Auto-reset
    An env whose agents are all done is reset at once. Its row of the returned observation is the
    new episode's first observation; ``infos["final_obs"][i]`` holds the last observation of the
    finished episode (a dict over all ``possible_agents``, zeros for the absent) and
    ``infos["episode"][i]`` the finished episode's metrics (a dict: the single env's
    ``episode_metrics(info)``, the episode's metrics plus ``group_return``); both are None for envs
    that did not end. Rewards,
    terminations, truncations and the two reward parts of that row are the final step's;
    ``needs_action`` and ``alive`` are the new episode's.

Seeds
    Env i's k-th episode (k = 0, 1, ...) uses seed ``seed + i * 1_000_003 + k``; ``reset(seed=s)``
    makes s the base seed and restarts every counter at k = 0. An env that would start its
    1,000,003rd episode since a reset (its seeds running into the next env's) is an error. Same
    seed, same config and same actions give identical arrays, however many worker processes share
    the envs. Training resets with seeds of ``firescape.seeds.TRAINING_SEEDS`` (10^9 and above).

Infos (a dict of arrays)
    ``needs_action``, ``alive`` bool (N, n_agents); ``group_reward``, ``individual_reward``
    float32 (N, n_agents); ``t_s`` float64 (N,) simulated time; ``episode_seed`` int64 (N,) the
    seed of each env's current episode; from ``step()`` also ``episode`` and ``final_obs`` (lists
    of length N, see above).

Workers
    ``workers=0`` steps every env in this process. ``workers=K`` starts K processes ('spawn'
    start method, ``NUMBA_NUM_THREADS=1`` in each, talking over pipes); worker w owns a
    contiguous slice of the envs and steps them when the batch steps. Actions are checked in this
    process before any env moves, so a bad action changes nothing. ``worker_info()`` lists each
    slice's process id, env indices and Numba thread count. Call ``close()`` (or use the batch as a
    context manager) to stop the workers. :mod:`firescape.env.ray_vector` puts the slices on Ray
    actors instead (a local Ray or a cluster; a dead actor is replaced).
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import pickle
import signal
import traceback
from typing import Any

import gymnasium
import numba
import numpy as np

from firescape.env.config import EnvConfig
from firescape.env.firescape_env import FirescapeEnv, episode_metrics
from firescape.seeds import ENV_SEED_STRIDE, SeedRangeError

SEED_STRIDE = ENV_SEED_STRIDE  # seeds of env i start at seed + i * SEED_STRIDE
_RANGE_TOLERANCE = 1e-6  # as the single env: |a| <= 1 + 1e-6 is in range


def episode_seed(base_seed: int, env_index: int, episode: int) -> int:
    """The seed of env ``env_index``'s ``episode``-th episode (counting from 0)."""
    return int(base_seed) + int(env_index) * SEED_STRIDE + int(episode)


def vector_env(
    num_envs: int, *, workers: int = 0, seed: int = 0, config: EnvConfig | None = None, **kwargs: Any
) -> VectorEnv:
    """``num_envs`` envs built from ``config`` (an EnvConfig) or from ``kwargs`` (the keyword arguments
    of ``firescape.parallel_env``), stepped in this process (``workers=0``) or spread over ``workers``
    subprocesses (on Ray actors: :func:`firescape.env.ray_vector.ray_vector_env`)."""
    return VectorEnv(num_envs, workers=workers, seed=seed, config=config, **kwargs)


def batched_random_actions(venv: VectorEnv, rng: np.random.Generator) -> dict[str, dict[str, np.ndarray]]:
    """Uniform random actions for every agent of ``venv``, one row per env: each discrete part an
    integer in its range, each box part (float32) between its bounds, drawn from ``rng`` agent by
    agent and part by part in the spaces' order."""
    actions = {}
    for agent in venv.possible_agents:
        parts = {}
        for key, space in venv.action_space(agent).spaces.items():
            if isinstance(space, gymnasium.spaces.Discrete):
                parts[key] = rng.integers(space.start, space.start + space.n, size=venv.num_envs)
            else:
                shape = (venv.num_envs, *space.shape)
                parts[key] = rng.uniform(space.low, space.high, size=shape).astype(np.float32)
        actions[agent] = parts
    return actions


class _Batch:
    """A slice of the envs and their episode counters; lives in the main process or in a worker.

    Its methods take and return plain arrays (per agent, rows = its envs), so that the same code
    runs in-process and across a pipe. Grids travel compactly: every live agent of an env sees the
    same grid (the building's static walls/exits channels plus that env's flames), so a slice
    returns each env's flame channel (bool) and, per agent, the rows it was observed in;
    ``expand_grids`` rebuilds the float32 grids (zeros for the absent) in the caller.
    """

    def __init__(self, config: EnvConfig, indices: list[int]) -> None:
        self.indices = list(indices)
        self.envs = [FirescapeEnv(config) for _ in self.indices]
        self.agents = list(self.envs[0].possible_agents)
        self.base_seed = 0
        self.episodes = [0] * len(self.envs)
        template = self.envs[0]
        self.obs_shapes = {
            a: {k: template.observation_space(a)[k].shape for k in ("grid", "vector")} for a in self.agents
        }

    # ------------------------------------------------------------------ commands
    def reset(self, base_seed: int) -> dict[str, Any]:
        return self.restart(base_seed, [0] * len(self.envs))

    def restart(self, base_seed: int, episodes: list[int]) -> dict[str, Any]:
        """Start env j of the slice at its ``episodes[j]``-th episode of ``base_seed`` (``reset`` starts
        them all at 0; a worker that takes over a dead one's slice starts them where it left off)."""
        self.base_seed = int(base_seed)
        self.episodes = [int(k) for k in episodes]
        out = self._empty()
        for j, env in enumerate(self.envs):
            obs, infos = env.reset(seed=self._seed_of(j))
            self._write_obs(out, j, obs)
            self._write_live(out, j, env, infos)
        return out

    def step(self, actions: dict[str, dict[str, np.ndarray]]) -> dict[str, Any]:
        out = self._empty()
        out["episode"] = [None] * len(self.envs)
        out["final_obs"] = [None] * len(self.envs)
        for j, env in enumerate(self.envs):
            live = {a: {key: value[j] for key, value in actions[a].items()} for a in env.agents}
            obs, rewards, terminations, truncations, infos = env.step(live)
            for k, agent in enumerate(self.agents):
                if agent in rewards:
                    out["rewards"][j, k] = rewards[agent]
                    out["terminations"][j, k] = terminations[agent]
                    out["truncations"][j, k] = truncations[agent]
                    out["group_reward"][j, k] = infos[agent]["group_reward"]
                    out["individual_reward"][j, k] = infos[agent]["individual_reward"]
            if env.agents:
                self._write_obs(out, j, obs)
                self._write_live(out, j, env, infos)
                continue
            # the episode is over: keep what it ended with, start the next one
            episode = next(
                (episode_metrics(infos[a]) for a in self.agents if a in infos and infos[a]["episode_over"]),
                None,
            )
            if episode is None:  # not expected: the env reports metrics to every agent at the end
                episode = env.sim.result().as_row() | {"group_return": env._group_return}
            out["episode"][j] = dict(episode)
            out["final_obs"][j] = self._single_obs(obs)
            self.episodes[j] += 1
            obs, infos = env.reset(seed=self._seed_of(j))
            self._write_obs(out, j, obs)
            self._write_live(out, j, env, infos)
        return out

    def state(self) -> np.ndarray:
        return np.stack([env.state() for env in self.envs]).astype(np.float32, copy=False)

    def describe(self) -> list[dict[str, Any]]:
        threads = int(numba.config.NUMBA_NUM_THREADS)
        return [{"pid": os.getpid(), "envs": list(self.indices), "numba_threads": threads}]

    # ------------------------------------------------------------------ helpers
    def _seed_of(self, j: int) -> int:
        if self.episodes[j] >= SEED_STRIDE:
            raise SeedRangeError(
                f"vector env {self.indices[j]}: {SEED_STRIDE} episodes since the last reset; the next "
                "would replay the next env's first seed: reset with a new seed sooner"
            )
        return episode_seed(self.base_seed, self.indices[j], self.episodes[j])

    def _empty(self) -> dict[str, Any]:
        n, a = len(self.envs), len(self.agents)
        f, _, g, _ = self.obs_shapes[self.agents[0]]["grid"]
        return {
            "flames": np.zeros((n, f, g, g), np.bool_),
            "grid_rows": {ag: np.zeros(n, np.bool_) for ag in self.agents},
            "vector": {ag: np.zeros((n, *self.obs_shapes[ag]["vector"]), np.float32) for ag in self.agents},
            "rewards": np.zeros((n, a), np.float32),
            "terminations": np.zeros((n, a), np.bool_),
            "truncations": np.zeros((n, a), np.bool_),
            "needs_action": np.zeros((n, a), np.bool_),
            "alive": np.zeros((n, a), np.bool_),
            "group_reward": np.zeros((n, a), np.float32),
            "individual_reward": np.zeros((n, a), np.float32),
            "t_s": np.zeros(n, np.float64),
            "episode_seed": np.zeros(n, np.int64),
        }

    def _write_obs(self, out: dict[str, Any], j: int, obs: dict[str, dict[str, np.ndarray]]) -> None:
        first = True
        for agent, o in obs.items():
            if first:  # every agent of the env has the same grid: keep its flames (0 or 1)
                out["flames"][j] = o["grid"][:, 1] > 0.5
                first = False
            out["grid_rows"][agent][j] = True
            out["vector"][agent][j] = o["vector"]

    def _write_live(self, out: dict[str, Any], j: int, env: FirescapeEnv, infos: dict[str, dict]) -> None:
        for k, agent in enumerate(self.agents):
            alive = agent in env.agents
            out["alive"][j, k] = alive
            out["needs_action"][j, k] = alive and bool(infos[agent]["needs_action"])
        out["t_s"][j] = env.sim.t_s
        out["episode_seed"][j] = self._seed_of(j)

    def _single_obs(self, obs: dict[str, dict[str, np.ndarray]]) -> dict[str, dict[str, np.ndarray]]:
        full = {}
        for agent in self.agents:
            if agent in obs:
                full[agent] = {key: np.array(obs[agent][key], np.float32) for key in ("grid", "vector")}
            else:
                shapes = self.obs_shapes[agent]
                full[agent] = {key: np.zeros(shape, np.float32) for key, shape in shapes.items()}
        return full


# ---------------------------------------------------------------------- worker processes
def _worker_main(conn, config: EnvConfig, indices: list[int]) -> None:
    """A worker's loop: build the slice, then answer (command, args) messages until "close"."""
    os.environ["NUMBA_NUM_THREADS"] = "1"  # set by the parent as well, before this module was imported

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    try:
        batch = _Batch(config, indices)
    except BaseException as e:  # noqa: BLE001 - reported to the parent, which raises it
        conn.send(("error", _portable_error(e)))
        conn.close()
        return
    conn.send(("ok", None))
    while True:
        try:
            command, args = conn.recv()
        except (EOFError, OSError):
            break
        if command == "close":
            conn.send(("ok", None))
            break
        try:
            conn.send(("ok", getattr(batch, command)(*args)))
        except BaseException as e:  # noqa: BLE001
            conn.send(("error", _portable_error(e)))
    conn.close()


def _portable_error(e: BaseException) -> tuple[BaseException | None, str, str]:
    """The exception (if it pickles), its repr and the worker's traceback."""
    try:
        pickle.loads(pickle.dumps(e))
        exc: BaseException | None = e
    except Exception:  # noqa: BLE001
        exc = None
    return exc, repr(e), traceback.format_exc()


class WorkerError(RuntimeError):
    """A worker process failed in a way that does not carry its own exception."""


def _raise_remote(worker: int, payload: tuple[BaseException | None, str, str]) -> None:
    exc, text, tb = payload
    cause = WorkerError(f"in vector_env worker {worker}:\n{tb}")
    if exc is not None:
        raise exc from cause
    raise cause


class _Remote:
    """The main process's handle on one worker."""

    def __init__(self, context, config: EnvConfig, indices: list[int]) -> None:
        self.indices = indices
        self.conn, child = context.Pipe(duplex=True)
        self.process = context.Process(
            target=_worker_main,
            args=(child, config, indices),
            daemon=True,
            name=f"firescape-vector-{indices[0]}-{indices[-1]}",
        )
        self.process.start()
        child.close()

    def send(self, command: str, *args: Any) -> None:
        self.conn.send((command, args))

    def receive(self, worker: int) -> Any:
        try:
            status, payload = self.conn.recv()
        except (EOFError, OSError) as e:
            self.process.join(timeout=2.0)
            raise WorkerError(
                f"vector_env worker {worker} (pid {self.process.pid}) died, exit code "
                f"{self.process.exitcode}; its stderr says why. A script that starts workers must keep "
                "its top level under `if __name__ == '__main__':` (the 'spawn' start method imports "
                "the script in each worker)"
            ) from e
        if status == "error":
            _raise_remote(worker, payload)
        return payload


class _ChildEnvironment:
    """Set environment variables while child processes start (they inherit them), then restore."""

    def __init__(self, **values: str) -> None:
        self.values = values
        self.saved: dict[str, str | None] = {}

    def __enter__(self) -> None:
        for key, value in self.values.items():
            self.saved[key] = os.environ.get(key)
            os.environ[key] = value

    def __exit__(self, *exc: Any) -> None:
        for key, value in self.saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


# ---------------------------------------------------------------------- the batch
class VectorEnv:
    """``num_envs`` firescape envs stepped together; see the module docstring."""

    def __init__(
        self,
        num_envs: int,
        *,
        workers: int = 0,
        seed: int = 0,
        config: EnvConfig | None = None,
        **kwargs: Any,
    ) -> None:
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"vector_env: num_envs must be a positive integer, got {num_envs!r}")
        if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 0:
            raise ValueError(f"vector_env: workers must be an integer >= 0, got {workers!r}")
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
            raise ValueError(f"vector_env: seed must be an integer, got {seed!r}")
        if config is not None and kwargs:
            raise ValueError("vector_env: pass either an EnvConfig or keyword arguments, not both")
        # strict: a bad key fails here, before any worker
        self.config = config if config is not None else EnvConfig.from_kwargs(**kwargs)
        self.num_envs = int(num_envs)
        self.workers = min(int(workers), self.num_envs)
        self.seed = int(seed)
        self._template = FirescapeEnv(self.config)  # spaces and agents, never stepped
        self.possible_agents: list[str] = list(self._template.possible_agents)
        self.n_agents = len(self.possible_agents)
        self.agent_index = {a: k for k, a in enumerate(self.possible_agents)}
        self.state_space = self._template.state_space
        self.metadata = dict(self._template.metadata)
        self._alive = np.zeros((self.num_envs, self.n_agents), np.bool_)
        self._closed = False
        self._local: _Batch | None = None
        self._remotes: list[_Remote] = []
        if self.workers == 0:
            self._local = _Batch(self.config, list(range(self.num_envs)))
        else:
            self._start_workers(self.slices())

    def slices(self) -> list[list[int]]:
        """The env indices of each worker: ``workers`` contiguous slices, as even as can be."""
        return [s.tolist() for s in np.array_split(np.arange(self.num_envs), max(1, self.workers))]

    def _start_workers(self, slices: list[list[int]]) -> None:
        """One worker process per slice ('spawn', one Numba thread each); a backend overrides this."""
        context = multiprocessing.get_context("spawn")
        try:
            with _ChildEnvironment(NUMBA_NUM_THREADS="1"):  # before the child imports numba
                for indices in slices:
                    self._remotes.append(_Remote(context, self.config, indices))
            for w, remote in enumerate(self._remotes):
                remote.receive(w)
        except BaseException:
            self.close()
            raise

    # ------------------------------------------------------------------ spaces
    def observation_space(self, agent: str) -> gymnasium.Space:
        """The single env's observation space of ``agent`` (one row of the batch)."""
        return self._template.observation_space(agent)

    def action_space(self, agent: str) -> gymnasium.Space:
        """The single env's action space of ``agent`` (one row of the batch)."""
        return self._template.action_space(agent)

    # ------------------------------------------------------------------ episodes
    def reset(self, seed: int | None = None, options: dict | None = None):
        """Reset every env (episode counters back to 0); returns ``(obs, infos)``."""
        self._check_open()
        if seed is not None:
            if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
                raise ValueError(f"vector_env.reset: seed must be an integer, got {seed!r}")
            self.seed = int(seed)
        out = self._call("reset", self.seed)
        expand_grids(out, self._template._static_grid, self.possible_agents)
        self._alive = out["alive"]
        return self._observations(out), self._infos(out)

    def step(self, actions: dict[str, dict[str, Any]]):
        """Step every env once; returns ``(obs, rewards, terminations, truncations, infos)``."""
        self._check_open()
        checked = self._check_actions(actions)
        out = self._call_split("step", checked)
        expand_grids(out, self._template._static_grid, self.possible_agents)
        self._alive = out["alive"]
        infos = self._infos(out)
        infos["episode"] = out["episode"]
        infos["final_obs"] = out["final_obs"]
        return self._observations(out), out["rewards"], out["terminations"], out["truncations"], infos

    def state(self) -> np.ndarray:
        """Every env's global state, float32 (num_envs, D_state)."""
        self._check_open()
        return self._call("state")

    def worker_info(self) -> list[dict[str, Any]]:
        """One dict per slice of envs (one per worker; one for workers=0): its process id, the indices of
        its envs and the number of Numba threads in that process."""
        self._check_open()
        return self._call("describe")

    def close(self) -> None:
        """Stop the worker processes (if any); the batch cannot be used afterwards."""
        if self._closed:
            return
        self._closed = True
        for remote in self._remotes:
            with contextlib.suppress(OSError, ValueError):
                remote.send("close")
        for remote in self._remotes:
            try:
                if remote.conn.poll(5.0):
                    remote.conn.recv()
            except (EOFError, OSError):
                pass
            remote.process.join(timeout=5.0)
            if remote.process.is_alive():
                remote.process.terminate()
                remote.process.join(timeout=5.0)
            remote.conn.close()
        self._remotes = []
        if self._local is not None:
            for env in self._local.envs:
                env.close()
            self._local = None

    def __enter__(self) -> VectorEnv:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __del__(self) -> None:
        with contextlib.suppress(Exception):  # at interpreter shutdown
            self.close()

    def __repr__(self) -> str:
        return (
            f"VectorEnv(num_envs={self.num_envs}, workers={self.workers}, seed={self.seed}, "
            f"agents={self.possible_agents})"
        )

    # ------------------------------------------------------------------ internals
    def _check_open(self) -> None:
        if self._closed:
            raise RuntimeError("vector_env: the batch is closed")

    def _call(self, command: str, *args: Any) -> Any:
        """The same command on every slice; results joined along the env axis."""
        if self._local is not None:
            return getattr(self._local, command)(*args)
        for remote in self._remotes:
            remote.send(command, *args)
        return _join([remote.receive(w) for w, remote in enumerate(self._remotes)])

    def _call_split(self, command: str, actions: dict[str, dict[str, np.ndarray]]) -> Any:
        """A command whose argument (per-env action rows) is split between the slices."""
        if self._local is not None:
            return getattr(self._local, command)(actions)
        for remote in self._remotes:
            lo, hi = remote.indices[0], remote.indices[-1] + 1
            part = {a: {key: value[lo:hi] for key, value in keys.items()} for a, keys in actions.items()}
            remote.send(command, part)
        return _join([remote.receive(w) for w, remote in enumerate(self._remotes)])

    def _check_actions(self, actions: Any) -> dict[str, dict[str, np.ndarray]]:
        """Validate the batched actions of every agent live in some env; returns clean arrays.

        Every agent must send an action for all rows if it is alive in any env (rows where it is not
        alive are only shape-checked). Shape, finiteness, range and integer type are checked.
        """
        if not isinstance(actions, dict):
            raise ValueError(
                f"vector_env.step: actions must be a dict of agent -> action dict, got "
                f"{type(actions).__name__}"
            )
        for agent in actions:
            if agent not in self.agent_index:
                known = ", ".join(self.possible_agents)
                raise ValueError(f"{agent}: not an agent of this env (agents: {known})")
        n = self.num_envs
        checked: dict[str, dict[str, np.ndarray]] = {}
        for k, agent in enumerate(self.possible_agents):
            live = self._alive[:, k]
            if agent not in actions:
                if live.any():
                    rows = np.nonzero(live)[0].tolist()
                    raise ValueError(f"{agent}: no action given (it is alive in envs {rows[:10]})")
                continue
            action = actions[agent]
            space = self.action_space(agent)
            if not isinstance(action, dict):
                raise ValueError(
                    f"{agent}: action must be a dict with keys {sorted(space.spaces)}, got "
                    f"{type(action).__name__}"
                )
            for key in action:
                if key not in space.spaces:
                    raise ValueError(f"{agent}: unknown action key '{key}' (expected {sorted(space.spaces)})")
            checked[agent] = {}
            for key, sub in space.spaces.items():
                if key not in action:
                    raise ValueError(f"{agent}: action has no key '{key}'")
                checked[agent][key] = _check_part(agent, key, sub, action[key], n, live)
        return checked

    def _observations(self, out: dict[str, Any]) -> dict[str, dict[str, np.ndarray]]:
        return {a: {"grid": out["grid"][a], "vector": out["vector"][a]} for a in self.possible_agents}

    @staticmethod
    def _infos(out: dict[str, Any]) -> dict[str, Any]:
        keys = ("needs_action", "alive", "group_reward", "individual_reward", "t_s", "episode_seed")
        return {key: out[key] for key in keys}


def _check_part(
    agent: str, key: str, space: gymnasium.Space, value: Any, n: int, live: np.ndarray
) -> np.ndarray:
    """One key of one agent's batched action, checked against the single env's subspace."""
    if isinstance(space, gymnasium.spaces.Discrete):
        arr = np.asarray(value)
        if arr.shape != (n,) or not np.issubdtype(arr.dtype, np.integer):
            raise ValueError(
                f"{agent}: action '{key}' must be an integer array of shape ({n},), got "
                f"dtype {arr.dtype} shape {arr.shape}"
            )
        lo, hi = int(space.start), int(space.start) + int(space.n) - 1
        bad = live & ((arr < lo) | (arr > hi))
        if bad.any():
            i = int(np.nonzero(bad)[0][0])
            raise ValueError(f"{agent}: action '{key}' must be in {lo}..{hi}, got {int(arr[i])} (env {i})")
        return arr.astype(np.int64)
    if isinstance(space, gymnasium.spaces.Box):
        try:
            arr = np.asarray(value, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(
                f"{agent}: action '{key}' must be a number array of shape ({n}, "
                f"{', '.join(map(str, space.shape))})"
            ) from None
        if arr.shape != (n, *space.shape):
            raise ValueError(f"{agent}: action '{key}' must have shape {(n, *space.shape)}, got {arr.shape}")
        rows = arr[live].reshape(int(live.sum()), int(np.prod(space.shape)))  # (live envs, size), maybe 0
        finite = np.isfinite(rows).all(axis=1)
        if not finite.all():
            i = int(np.nonzero(live)[0][np.nonzero(~finite)[0][0]])
            raise ValueError(f"{agent}: action '{key}' is not finite: {arr[i].tolist()} (env {i})")
        low, high = space.low.astype(np.float64).ravel(), space.high.astype(np.float64).ravel()
        inside = ((rows >= low - _RANGE_TOLERANCE) & (rows <= high + _RANGE_TOLERANCE)).all(axis=1)
        if not inside.all():
            i = int(np.nonzero(live)[0][np.nonzero(~inside)[0][0]])
            raise ValueError(
                f"{agent}: action '{key}' must lie in [{low.min()}, {high.max()}], got "
                f"{arr[i].tolist()} (env {i})"
            )
        return arr
    raise TypeError(f"{agent}: action key '{key}' has an unsupported space {space}")


def _join(parts: list[dict[str, Any]] | list[np.ndarray]) -> Any:
    """Concatenate the slices' results along the env axis (arrays, dicts of arrays, lists)."""
    first = parts[0]
    if isinstance(first, np.ndarray):
        return np.concatenate(parts, axis=0)
    if isinstance(first, list):
        return [item for part in parts for item in part]
    if isinstance(first, dict):
        return {key: _join([part[key] for part in parts]) for key in first}
    raise TypeError(f"cannot join {type(first).__name__}")


def expand_grids(out: dict[str, Any], static_grid: np.ndarray, agents: list[str]) -> None:
    """Replace a slice result's compact ``flames``/``grid_rows`` by ``out["grid"][agent]``: float32
    (N, F, 3, G, G), the static channels of ``static_grid`` and the env's flames where the agent was
    observed, zeros elsewhere (as the single env's observations would have been written).

    Every agent sees the same world, so the agents observed in every env share one read-only
    array; an agent absent from some envs gets its own (read-only too)."""
    flames = out.pop("flames")
    rows = out.pop("grid_rows")
    n = flames.shape[0]
    full = np.empty((n, *static_grid.shape), np.float32)
    full[:] = static_grid
    full[:, :, 1] = flames
    full.flags.writeable = False
    grids = {}
    for agent in agents:
        live = rows[agent]
        if live.all():
            grids[agent] = full
        else:
            grid = np.zeros_like(full)
            grid[live] = full[live]
            grid.flags.writeable = False
            grids[agent] = grid
    out["grid"] = grids
