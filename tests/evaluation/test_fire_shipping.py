"""The plateau test on a fire agent's reward curve (what "trained until flat" means on its card)."""

from __future__ import annotations

from firescape.evaluation.fire_shipping import plateau


def _curve(values: list[float], every: int = 1000) -> list[dict]:
    return [{"step": every * (i + 1), "fire_reward": v} for i, v in enumerate(values)]


def test_a_curve_that_rose_and_then_stayed_level_is_flat_over_its_last_fifth():
    values = [0, 400, 800, 1200, 1500] + [1600, 1610, 1590, 1605, 1595, 1600, 1602, 1598, 1601, 1600]
    result = plateau(_curve(values))
    assert result["flat"] is True
    assert result["summaries"] == 4  # steps 12k-15k of a 15k run
    assert result["window_start_step"] == 12000
    lo, hi = result["change_ci95"]
    assert lo <= result["change"] <= hi


def test_a_curve_still_rising_in_its_last_fifth_is_not_flat():
    values = [100.0 * i for i in range(20)]
    result = plateau(_curve(values))
    assert result["flat"] is False
    assert result["change"] > 0


def test_a_noisy_window_is_not_called_flat_for_want_of_evidence():
    values = [0, 500, 1000, 1500] + [1500, 1500, 1500, 1500] + [1500, 2100, 900, 2000, 1000, 1900, 1100, 1500]
    result = plateau(_curve(values))
    assert result["flat"] is False
    lo, hi = result["change_ci95"]
    assert hi - lo > 0.2 * result["rise"]


def test_too_few_summaries_in_the_window_give_no_verdict():
    assert plateau(_curve([0, 10, 20]))["flat"] is None
    assert plateau([])["flat"] is None


def test_an_arlr_runs_fire_reward_is_read_from_its_adversarys_logs_not_the_robots(tmp_path):
    from torch.utils.tensorboard import SummaryWriter

    from firescape.evaluation.fire_shipping import reward_curve

    logs = tmp_path / "run" / "tensorboard"
    robots, fire = SummaryWriter(str(logs)), SummaryWriter(str(logs / "fire"))
    for step in (100, 200):
        robots.add_scalar("Environment/Cumulative Reward", 9000.0 + step, step)
        robots.add_scalar("Evacuation/Survival Rate", 0.5, step)
        fire.add_scalar("Environment/Cumulative Reward", -float(step), step)
    robots.close()
    fire.close()
    rows = reward_curve(tmp_path / "run")
    assert [r["fire_reward"] for r in rows] == [-100.0, -200.0]
    assert [r["survival_pct"] for r in rows] == [50.0, 50.0]


def test_a_last_summary_of_a_few_episodes_at_the_runs_end_is_left_out():
    values = [0, 400, 800, 1200, 1500] + [1600, 1610, 1590, 1605, 1595, 1600, 1602, 1598, 1601, 1600]
    rows = _curve(values) + [{"step": 15064, "fire_reward": 900.0}]  # 64 steps past the last summary
    assert plateau(rows) == plateau(_curve(values))
