"""PPO for the adversarial fire agent (the paper's eq. 7), semi-MDP: one sample per fire decision.

The fire agent acts only when a source is due (``needs_action``); the rewards the env delivers
until its next decision are that decision's reward (:class:`~firescape.rl.buffer.DecisionLog`).
GAE(lambda) over each env's decisions; loss ``clipped surrogate + 0.5 clipped value loss - beta
entropy`` with advantages normalised per update, as ML-Agents' PPO (the value loss clipped only with
``value_clipping``).
"""

from __future__ import annotations

import torch

from firescape.rl.buffer import FireBatch
from firescape.rl.config import TrainerSettings
from firescape.rl.models import FireActorCritic
from firescape.rl.networks import HybridAction
from firescape.rl.poca import UpdateStats, schedule
from firescape.rl.ppo_loss import clipped_surrogate, value_loss

__all__ = ["PPOOptimizer"]


class PPOOptimizer:
    """Holds the adversary's network and optimiser; :meth:`update` runs the epochs on its decisions."""

    def __init__(self, model: FireActorCritic, settings: TrainerSettings, max_steps: int) -> None:
        self.model = model
        self.settings = settings
        self.optimizer = torch.optim.Adam(model.parameters(), lr=settings.learning_rate)
        floor = settings.learning_rate * settings.learning_rate_floor
        self.lr = schedule(settings.learning_rate_schedule, settings.learning_rate, max_steps, final=floor)
        self.beta = schedule(settings.beta_schedule, settings.beta, max_steps, final=1e-5)
        self.epsilon = schedule(settings.epsilon_schedule, settings.epsilon, max_steps, final=0.1)

    def update(
        self, batch: FireBatch, step: int, generator: torch.Generator, decoupled: bool = False
    ) -> UpdateStats:
        """The epochs on the decisions; ``decoupled`` as :meth:`POCAOptimizer.update`."""
        s = self.settings
        lr, beta, eps = self.lr(step), self.beta(step), self.epsilon(step)
        for group in self.optimizer.param_groups:
            group["lr"] = lr
        for encoder in (self.model.policy.encoder, self.model.value_encoder):
            if encoder.normalizer is not None:
                encoder.normalizer.update(batch.vector)
        adv = batch.advantages
        adv = (adv - adv.mean()) / (adv.std(unbiased=False) + 1e-8)
        n = adv.shape[0]
        size = min(s.batch_size, n)
        prox = None
        if decoupled:  # the learner's log-probs before any step, in minibatch-sized chunks
            with torch.no_grad():
                chunks = []
                for start in range(0, n, size):
                    sl = slice(start, start + size)
                    dist, _ = self.model({"grid": batch.grid[sl], "vector": batch.vector[sl]})
                    chunks.append(dist.log_prob(HybridAction(batch.cont[sl], batch.disc[sl])))
                prox = torch.cat(chunks)
        totals = torch.zeros(3)
        count = 0
        for _ in range(s.num_epoch):
            order = torch.randperm(n, generator=generator)
            for start in range(0, n, size):
                idx = order[start : start + size]
                obs = {"grid": batch.grid[idx], "vector": batch.vector[idx]}
                dist, _ = self.model(obs)
                logp = dist.log_prob(HybridAction(batch.cont[idx], batch.disc[idx]))
                entropy = dist.entropy().mean()
                if prox is None:
                    policy = clipped_surrogate(logp, batch.logp[idx], adv[idx], eps)
                else:  # clipped around the proximal policy, weighed by pi_prox / pi_behaviour
                    weight = torch.exp(prox[idx] - batch.logp[idx])
                    policy = clipped_surrogate(logp, prox[idx], adv[idx] * weight, eps)
                old = batch.value[idx] if s.value_clipping else None
                v = value_loss(
                    self.model.value(obs), batch.returns[idx], old, eps if s.value_clipping else None
                )
                loss = policy + 0.5 * v - beta * entropy
                self.optimizer.zero_grad(set_to_none=True)
                loss.backward()
                torch.nn.utils.clip_grad_norm_(self.model.parameters(), s.max_grad_norm)
                self.optimizer.step()
                totals += torch.stack([policy.detach(), v.detach(), entropy.detach()])
                count += 1
        p, v, e = (totals / max(1, count)).tolist()
        return UpdateStats(p, v, 0.0, e, lr, beta, eps)

    def state_dict(self) -> dict:
        return {"optimizer": self.optimizer.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        self.optimizer.load_state_dict(state["optimizer"])
