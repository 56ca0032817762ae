"""MA-POCA for the robot group (Cohen et al. 2021, as ML-Agents builds it).

One shared :class:`~firescape.rl.models.RobotActor` for every robot; a :class:`RobotCritic` gives the
centralised value ``V(s)`` of the group (residual self-attention over the present robots'
encoded observations) and each robot's counterfactual baseline from its own observation and the
other robots' observation-action pairs. The TD(lambda) return computed from ``V`` (see
:mod:`firescape.rl.buffer`) is the target of both the value and the baselines; the advantage of a
robot's action is ``return - baseline``. The loss is ML-Agents': ``policy + 0.5 (value + 0.5
baseline) - beta entropy``; value and baseline are clipped around their old estimates by epsilon
only with ``value_clipping`` (ML-Agents' default; off here, see ``docs/learning.md``). Advantages
are normalised over the buffer; gradient norms are clipped per network (ours).

With ``behavioral_cloning`` set, every update is followed by ML-Agents' BC step on recorded
demonstrations (:class:`firescape.rl.demos.BehavioralCloning`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from firescape.rl.buffer import RobotBuffer, SequenceBatch
from firescape.rl.config import TrainerSettings
from firescape.rl.models import RobotActor, RobotCritic, robot_action_vector
from firescape.rl.networks import HybridAction, MemoryState
from firescape.rl.ppo_loss import LinearSchedule, clipped_surrogate, masked_mean, value_loss

__all__ = ["POCAOptimizer", "UpdateStats"]


@dataclass
class UpdateStats:
    policy_loss: float
    value_loss: float
    baseline_loss: float
    entropy: float
    learning_rate: float
    beta: float
    epsilon: float
    value_explained_variance: float = float("nan")
    baseline_explained_variance: float = float("nan")
    mean_value: float = float("nan")
    bc_loss: float = float("nan")
    bc_strength: float = 0.0


def explained_variance(pred: np.ndarray, target: np.ndarray) -> float:
    """``1 - Var(target - pred) / Var(target)`` (NaN when the targets do not vary)."""
    var = float(np.var(target))
    if not np.isfinite(var) or var <= 0.0:
        return float("nan")
    return float(1.0 - np.var(target - pred) / var)


def schedule(kind: str, initial: float, total_steps: int, final: float | None = None) -> LinearSchedule:
    """ML-Agents' schedules: 'linear' decays to ``final`` (1e-10 when not given) at max_steps."""
    if kind == "constant":
        return LinearSchedule(initial, initial, total_steps)
    return LinearSchedule(initial, 1e-10 if final is None else final, total_steps)


def _obs(grid: torch.Tensor, vector: torch.Tensor) -> dict[str, torch.Tensor]:
    return {"grid": grid, "vector": vector}


class POCAOptimizer:
    """Holds the robots' networks and their optimiser; :meth:`update` runs the epochs on a buffer."""

    def __init__(
        self, actor: RobotActor, critic: RobotCritic, settings: TrainerSettings, max_steps: int
    ) -> None:
        self.actor = actor
        self.critic = critic
        self.settings = settings
        params = list(actor.parameters()) + list(critic.parameters())
        self.optimizer = torch.optim.Adam(params, lr=settings.learning_rate)
        floor = settings.learning_rate * settings.learning_rate_floor
        self.lr = schedule(settings.learning_rate_schedule, settings.learning_rate, max_steps, final=floor)
        self.beta = schedule(settings.beta_schedule, settings.beta, max_steps, final=1e-5)
        self.epsilon = schedule(settings.epsilon_schedule, settings.epsilon, max_steps, final=0.1)

    def update_normalizers(self, buffer: RobotBuffer) -> None:
        """Merge the buffer's live robot vectors into the running normalisation (ML-Agents does this
        as trajectories arrive, before the update)."""
        vecs = [s.vector[s.alive] for s in buffer.segments]
        if not vecs:
            return
        data = torch.from_numpy(np.concatenate(vecs))
        for encoder in (self.actor.policy.encoder, self.critic.encoder):
            if encoder.normalizer is not None:
                encoder.normalizer.update(data)

    def update(
        self, buffer: RobotBuffer, step: int, generator: torch.Generator, decoupled: bool = False
    ) -> UpdateStats:
        """The epochs on ``buffer``. ``decoupled`` (for a buffer an older policy collected): the
        clip is taken around the learner's policy at the update's start (the proximal policy), and
        each experience weighs ``pi_prox / pi_behaviour`` (Hilton et al. 2021, decoupled PPO)."""
        s = self.settings
        lr, beta, eps = self.lr(step), self.beta(step), self.epsilon(step)
        for group in self.optimizer.param_groups:
            group["lr"] = lr
        self.update_normalizers(buffer)
        columns = buffer.columns()
        alive = columns["alive"]
        adv = columns["advantages"]
        mean, std = adv[alive].mean(), adv[alive].std()
        columns["advantages"] = np.where(alive, (adv - mean) / (std + 1e-8), 0.0).astype(np.float32)
        seq_len, n_agents = alive.shape[0], alive.shape[2]
        per_batch = max(1, s.batch_size // (seq_len * n_agents))
        totals = np.zeros(4)
        count = 0
        ev = self._explained_variance(columns)
        if decoupled:
            columns["prox_logp"] = self._proximal_logp(columns, per_batch)
        for _ in range(s.num_epoch):
            for batch in RobotBuffer.minibatches(columns, per_batch, generator):
                losses = self._losses(batch, eps)
                policy, value, baseline, entropy = losses
                loss = policy + 0.5 * (value + 0.5 * baseline) - beta * entropy
                self.optimizer.zero_grad(set_to_none=True)
                loss.backward()
                torch.nn.utils.clip_grad_norm_(self.actor.parameters(), s.max_grad_norm)
                torch.nn.utils.clip_grad_norm_(self.critic.parameters(), s.max_grad_norm)
                self.optimizer.step()
                totals += [float(x.detach()) for x in losses]
                count += 1
        p, v, b, e = totals / max(1, count)
        return UpdateStats(p, v, b, e, lr, beta, eps, *ev)

    @torch.no_grad()
    def _proximal_logp(self, columns: dict[str, np.ndarray], per_batch: int) -> np.ndarray:
        """The learner's log-probability of every buffered action, ``(L, C, A)``, before any step."""
        total = columns["alive"].shape[1]
        parts = []
        for start in range(0, total, per_batch):
            idx = np.arange(start, min(total, start + per_batch))
            batch = RobotBuffer.batch(columns, idx)
            seq, b, a = batch.alive.shape
            starts = batch.starts.unsqueeze(-1).expand(seq, b, a).reshape(seq, b * a)
            state = None
            if self.actor.policy.memory is not None:
                state = MemoryState(batch.h0.reshape(b * a, -1), batch.c0.reshape(b * a, -1))
            dist, _ = self.actor.forward_group(batch.grid, batch.vector, state, starts)
            action = HybridAction(batch.cont.reshape(seq, b * a, 2), batch.disc.reshape(seq, b * a, 1))
            parts.append(dist.log_prob(action).reshape(seq, b, a).numpy())
        return np.concatenate(parts, axis=1).astype(np.float32)

    @staticmethod
    def _explained_variance(columns: dict[str, np.ndarray]) -> tuple[float, float, float]:
        """How much of the returns' variance the rollout's value and baselines explained (ML-Agents'
        ``Policy/... Explained Variance``), and the mean value, over the live robot steps."""
        alive = columns["alive"]
        returns = columns["returns"][alive]
        value = np.broadcast_to(columns["value"][..., None], alive.shape)[alive]
        baseline = columns["baseline"][alive]
        return (
            explained_variance(value, returns),
            explained_variance(baseline, returns),
            float(value.mean()) if value.size else float("nan"),
        )

    def _losses(self, batch: SequenceBatch, epsilon: float) -> tuple[torch.Tensor, ...]:
        seq, b, a = batch.alive.shape
        flat = seq * b
        # actor: sequences of every robot, memory started from the state it had when it acted
        starts = batch.starts.unsqueeze(-1).expand(seq, b, a).reshape(seq, b * a)
        state = None
        if self.actor.policy.memory is not None:
            state = MemoryState(batch.h0.reshape(b * a, -1), batch.c0.reshape(b * a, -1))
        dist, _ = self.actor.forward_group(batch.grid, batch.vector, state, starts)
        action = HybridAction(batch.cont.reshape(seq, b * a, 2), batch.disc.reshape(seq, b * a, 1))
        logp = dist.log_prob(action).reshape(seq, b, a)
        entropy = dist.entropy().reshape(seq, b, a)
        mask = batch.alive
        if batch.prox_logp is None:
            policy = clipped_surrogate(logp, batch.logp, batch.advantages, epsilon, mask)
        else:  # decoupled: clipped around the proximal policy, weighed by pi_prox / pi_behaviour
            weight = torch.exp(batch.prox_logp - batch.logp)
            policy = clipped_surrogate(logp, batch.prox_logp, batch.advantages * weight, epsilon, mask)
        # critic: the group at each step
        obs_group = _obs(batch.grid.reshape(flat, *batch.grid.shape[2:]), batch.vector.reshape(flat, a, -1))
        present = mask.reshape(flat, a)
        act_vec = robot_action_vector(
            HybridAction(batch.cont.reshape(flat, a, 2), batch.disc.reshape(flat, a, 1)),
            self.actor.action_scale,
        )
        value, baseline = self.critic.value_and_baseline(obs_group, act_vec, present)
        value = value.reshape(seq, b, 1).expand(seq, b, a)
        baseline = baseline.reshape(seq, b, a)
        clip = epsilon if self.settings.value_clipping else None
        old_value = batch.value.unsqueeze(-1).expand(seq, b, a) if clip is not None else None
        old_baseline = batch.baseline if clip is not None else None
        v_loss = value_loss(value, batch.returns, old_value, clip, mask)
        b_loss = value_loss(baseline, batch.returns, old_baseline, clip, mask)
        return policy, v_loss, b_loss, masked_mean(entropy, mask)

    def state_dict(self) -> dict:
        return {"optimizer": self.optimizer.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        self.optimizer.load_state_dict(state["optimizer"])
