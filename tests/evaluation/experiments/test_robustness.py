"""The robustness experiment on a small building: strict config errors, cross-play rows paired by
seed, resume after an interruption, the greedy worst case against a learned strategy, the paired-drop
statistics on a hand-made table, and the report and figures."""

from __future__ import annotations

import hashlib
import math
from pathlib import Path

import pytest
import torch
import yaml

from firescape.building import load_building
from firescape.cli.main import main
from firescape.env.config import EnvConfig
from firescape.env.firescape_env import FirescapeEnv
from firescape.env.rewards import resolved_weights
from firescape.evaluation.experiments import robustness
from firescape.evaluation.experiments.efficiency import EfficiencyConstants, save_constants
from firescape.evaluation.experiments.files import ExperimentConfigError
from firescape.evaluation.experiments.robustness import (
    NOT_PLAYABLE,
    RobustnessConfig,
    by_source,
    compare_table,
    crossplay_table,
    drop_table,
    episode_plan,
    load_robustness_config,
    needs_fire_future,
    robustness_config_from_dict,
    run_robustness,
    verdict,
)
from firescape.evaluation.runner import read_results
from firescape.evaluation.worst_case import GwcEpisodes, greedy_worst_case
from firescape.policies.shipped import POLICY_DIR_ENV
from firescape.rl.fire_agent import fire_agent_dict, fire_env_settings, save_fire_agent
from firescape.rl.models import FireActorCritic, NetworkSettings, ObsSpec, RobotActor
from firescape.rl.policy_io import policy_dict, save_torch
from firescape.sim.fire import FireMode, FireScenario
from firescape.sim.simulation import Simulation

SEEDS = 2  # seeds per strategy and source (0, 1); gwc plays seed 0 only


def _tiny_fire_agent(building_path: Path, path: Path, seed: int = 0) -> Path:
    cfg = EnvConfig.from_kwargs(building=str(building_path), fire="adversary")
    space = FirescapeEnv(cfg).observation_space("fire")
    torch.manual_seed(seed)
    model = FireActorCritic(
        ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0])),
        NetworkSettings(hidden_units=16, num_layers=1, normalize=False, memory_size=0),
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    return save_fire_agent(fire_agent_dict(model, fire_env_settings(cfg), 5, trained_against="greedy"), path)


def _tiny_policy(building_path: Path, path: Path) -> Path:
    space = FirescapeEnv(building=str(building_path), fire="random").observation_space("robot_0")
    torch.manual_seed(3)
    actor = RobotActor(
        ObsSpec(tuple(space["grid"].shape), int(space["vector"].shape[0])),
        NetworkSettings(32, 1, memory_size=8),
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    env = {"building": str(building_path), "robot_command": "learned"}
    save_torch(policy_dict(actor.eval(), env, 1), path)
    return path


@pytest.fixture(scope="module")
def world(small_level_world) -> dict[str, str]:
    """A small generated building (18 people), a level for it, an untrained policy and fire agent for it."""
    path, level_path = small_level_world
    folder = path.parent
    policy = _tiny_policy(path, folder / "arlr-tiny" / "policy.pt")
    agent = _tiny_fire_agent(path, folder / "fire-tiny" / "fire_agent.pt")
    return {
        "building": str(path),
        "level": f"{level_path}:drawn",
        "policy": str(policy),
        "agent": f"fire-agent:{agent}",
        "folder": str(folder),
    }


def _settings(world: dict[str, str], **extra) -> dict:
    return {
        "strategies": ["none", "greedy", world["policy"]],
        "sources": ["random", world["level"], world["agent"], "gwc:1"],
        "episodes": SEEDS,
        "gwc_episodes": 1,
        "compare": [[world["policy"], "greedy"]],
        "building": world["building"],
        "bootstrap_samples": 200,
        **extra,
    }


@pytest.fixture(scope="module")
def ran(world, tmp_path_factory) -> Path:
    """The experiment run once through the CLI, from an experiment file."""
    folder = tmp_path_factory.mktemp("run")
    config = folder / "robustness.yaml"
    config.write_text(yaml.safe_dump({"experiment": "robustness", **_settings(world)}))
    out = folder / "out"
    assert (
        main(["experiment", "robustness", "--config", str(config), "--out", str(out), "--no-progress"]) == 0
    )
    return out


def test_the_learned_defaults_are_the_from_scratch_policies_beside_the_clones(monkeypatch, tmp_path):
    default = RobustnessConfig()
    assert default.strategies == (
        "none",
        "greedy",
        "planner",
        "rlr",
        "arlr",
        "rlr-b",
        "arlr-b",
        "rlr-o-clone",
        "arlr-o-clone",
        "rlr-b-clone",
        "arlr-b-clone",
        "lookahead-oracle",
    )
    assert default.strategy_episodes == (("lookahead-oracle", 20),)
    assert default.compare == (
        ("arlr", "rlr"),
        ("arlr-b", "rlr-b"),
        ("arlr-o-clone", "rlr-o-clone"),
        ("arlr-b-clone", "rlr-b-clone"),
    )
    clones = robustness_config_from_dict(
        {"strategies": ["none", "rlr-o-clone", "arlr-o-clone"], "sources": ["random"]}
    )
    assert clones.compare == (("arlr-o-clone", "rlr-o-clone"),)  # the default pair whose strategies run
    shipped = Path(__file__).parents[3] / "configs" / "experiments" / "robustness.yaml"
    assert yaml.safe_load(shipped.read_text())["strategies"] == list(default.strategies)
    # every default source plays in this release: its fire agents ship
    assert load_robustness_config(shipped).sources == default.sources
    assert load_robustness_config(shipped).strategy_episodes == (("lookahead-oracle", 20),)
    agents = {
        "fire-agent:vs-greedy",
        "fire-agent:vs-planner",
        "fire-agent:vs-rlr",
        "fire-agent:vs-arlr",
        "fire-agent:vs-rlr-b",
        "fire-agent:vs-rlr-o-clone",
        "fire-agent:vs-arlr-o-clone",
        "fire-agent:vs-rlr-b-clone",
        "fire-agent:vs-arlr-b-clone",
        "fire-agent:arlr-o-adversary",
        "fire-agent:arlr-b-adversary",
    }
    assert agents <= set(default.sources)
    # --strategies without the file's compared pairs: those pairs compare nothing, as a cap caps nothing
    scripted = load_robustness_config(shipped, strategies=["none", "greedy", "arlr", "rlr"])
    assert scripted.compare == (("arlr", "rlr"),)
    assert load_robustness_config(shipped, strategies=["none", "greedy"]).compare == ()
    with pytest.raises(ExperimentConfigError, match="key 'compare'.*'rlr' is not one of the strategies"):
        load_robustness_config(shipped, strategies=["none", "greedy"], compare=[["rlr", "greedy"]])
    # gwc's seed count pairs with the others' only where a gwc source plays
    assert load_robustness_config(shipped, sources=["random"], episodes=2).gwc_episodes == 40
    with pytest.raises(ExperimentConfigError, match="key 'gwc_episodes': 40 is more than 'episodes' \\(2\\)"):
        load_robustness_config(shipped, sources=["random", "gwc"], episodes=2)
    # a release without the from-scratch rlr: the experiment file is refused as it is read
    monkeypatch.setenv(POLICY_DIR_ENV, str(tmp_path))
    refused = r"robustness\.yaml: key 'strategies': strategy 'rlr' \(rlr-o\): no trained policy ships"
    with pytest.raises(ExperimentConfigError, match=refused):
        load_robustness_config(shipped)


def _key(row: dict) -> tuple:
    return (row["seed"], row["strategy"], row["level"])


def _same(a: dict, b: dict) -> bool:
    return all((isinstance(a[k], float) and math.isnan(a[k]) and math.isnan(b[k])) or a[k] == b[k] for k in a)


# --------------------------------------------------------------------------------------------------


def test_an_unknown_key_strategy_source_or_missing_fire_agent_file_is_refused_naming_the_file_and_key(
    world, tmp_path
):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({"experiment": "robustness", **_settings(world), "episdoes": 3}))
    with pytest.raises(ExperimentConfigError, match=r"bad\.yaml: unknown key 'episdoes'"):
        load_robustness_config(path)
    path.write_text(
        yaml.safe_dump({"experiment": "robustness", **_settings(world, strategies=["none", "nope"])})
    )
    with pytest.raises(ExperimentConfigError, match=r"bad\.yaml: key 'strategies': unknown strategy 'nope'"):
        load_robustness_config(path)
    missing = tmp_path / "gone" / "fire_agent.pt"
    sources = ["random", f"fire-agent:{missing}"]
    path.write_text(yaml.safe_dump({"experiment": "robustness", **_settings(world, sources=sources)}))
    with pytest.raises(ExperimentConfigError, match=r"bad\.yaml: key 'sources': .*gone/fire_agent\.pt"):
        load_robustness_config(path)
    with pytest.raises(ExperimentConfigError, match="key 'sources'.*gwc:K"):
        robustness_config_from_dict(_settings(world, sources=["random", "gwc:many"]))
    with pytest.raises(ExperimentConfigError, match="key 'baseline'.*not one of the sources"):
        robustness_config_from_dict(_settings(world, sources=["gwc:1"]))
    with pytest.raises(ExperimentConfigError, match="key 'compare'.*'rlr' is not one of the strategies"):
        robustness_config_from_dict(_settings(world, compare=[["rlr", "greedy"]]))
    # the default pair [arlr, rlr] is left out when they are not run; a pair given is checked
    assert (
        robustness_config_from_dict({"strategies": ["none", "greedy"], "sources": ["random"]}).compare == ()
    )
    with pytest.raises(ExperimentConfigError, match="key 'gwc_episodes'"):
        robustness_config_from_dict(_settings(world, gwc_episodes=SEEDS + 1))
    code = main(
        ["experiment", "robustness", "--sources", "random", "fire-agent:nope", "--out", str(tmp_path)]
    )
    assert code == 2


def test_cross_play_rows_pair_by_seed_across_strategies_and_sources(world, ran):
    config = robustness_config_from_dict(_settings(world))
    rows = by_source(read_results(ran / "episodes.csv"), config)  # a level file's rows: its level's name
    assert {r["level"] for r in rows} == set(config.sources)
    assert len(rows) == len(config.strategies) * (3 * SEEDS + 1)
    assert len({_key(r) for r in rows}) == len(rows)  # no episode twice
    for s in config.strategies:
        for src in config.sources:
            seeds = sorted(r["seed"] for r in rows if r["strategy"] == s and r["level"] == src)
            assert seeds == ([0] if src == "gwc:1" else list(range(SEEDS)))
    # a level's fire (drawn spread, pinned sources) is the seed's, whatever the robots: the fire
    # alone gives the same h_120 (random fire is not: a random cell someone stands on is passed over)
    for src in (world["level"],):
        for seed in range(SEEDS):
            h = {r["difficulty_h_120"] for r in rows if r["level"] == src and r["seed"] == seed}
            assert len(h) == 1
    drops = drop_table(rows, config)
    assert {(d["source"], d["n"]) for d in drops} == {(world["level"], 2), (world["agent"], 2), ("gwc:1", 1)}
    people = (ran / "people.csv").read_text().splitlines()
    assert len(people) == 1 + len(rows)
    n = load_building(world["building"]).population
    assert all(len(line.split(",")[-1]) == n for line in people[1:])  # a status digit per person


def test_a_rerun_after_an_interruption_gives_the_same_rows(world, ran, tmp_path):
    out = tmp_path / "again"
    out.mkdir()
    lines = (ran / "episodes.csv").read_text().splitlines(keepends=True)
    cut = 1 + len(lines) // 2
    # an interrupted run: half the rows, the last one cut short while being written
    (out / "episodes.csv").write_text("".join(lines[:cut]) + lines[cut][:25])
    people = (ran / "people.csv").read_text().splitlines(keepends=True)
    (out / "people.csv").write_text("".join(people[: cut + 1]) + people[cut + 1][:30])
    config = robustness_config_from_dict(_settings(world))
    from firescape.evaluation.experiments.robustness import run_robustness

    result = run_robustness(config, out, progress=False)
    first = {_key(r): r for r in read_results(ran / "episodes.csv")}
    again = {_key(r): r for r in read_results(out / "episodes.csv")}
    assert first.keys() == again.keys()
    assert all(_same(first[k], again[k]) for k in first)
    assert len(result["rows"]) == len(first)
    assert (out / "health.csv").read_text() == (ran / "health.csv").read_text()
    assert (out / "crossplay.csv").read_text() == (ran / "crossplay.csv").read_text()


def test_replay_plays_a_reshipped_fire_agents_episodes_again_and_keeps_the_others(world, tmp_path, capsys):
    agent = _tiny_fire_agent(Path(world["building"]), tmp_path / "agent" / "fire_agent.pt")
    source = f"fire-agent:{agent}"
    args = ["experiment", "robustness", "--out", str(tmp_path / "out"), "--no-progress", "--building"]
    args += [world["building"], "--strategies", "none", "greedy", "--sources", "random", source]
    args += ["--episodes", "2"]
    assert main(args) == 0
    before = (tmp_path / "out" / "episodes.csv").read_text().splitlines()
    _tiny_fire_agent(Path(world["building"]), agent, seed=1)  # shipped anew under the same name
    capsys.readouterr()
    assert main(args) == 2  # resuming alone refuses rows made from the old file
    assert "other inputs" in capsys.readouterr().err
    assert main([*args, "--replay", "L5"]) == 2
    assert "--replay: 'L5' is not one of the sources" in capsys.readouterr().err
    assert main([*args, "--replay", source]) == 0
    after = (tmp_path / "out" / "episodes.csv").read_text().splitlines()
    assert len(after) == len(before) == 1 + 2 * 2 * 2
    old_agent_rows = {line for line in before if str(agent) in line}
    assert len(old_agent_rows) == 4 and not old_agent_rows & set(after)  # played again, new inputs
    assert {line for line in before if str(agent) not in line} <= set(after)  # random's rows kept
    people = (tmp_path / "out" / "people.csv").read_text().splitlines()
    assert len(people) == len(after)  # one line per episode: the old agent's lines dropped


def test_with_constants_every_cell_has_the_mean_e_of_its_episodes_by_one_calibration(world, ran, tmp_path):
    numbers = {"alpha": 500.0, "b": 1.3, "c": 8.0, "k": 10.0, "beta": 0.9, "r_best": 5e3, "r_worst": -2e3}
    constants = EfficiencyConstants(**numbers)
    path = save_constants(constants, tmp_path / "constants.yaml")
    out = tmp_path / "out"
    out.mkdir()
    for name in ("episodes.csv", "people.csv"):  # every episode played: only the tables are written
        (out / name).write_bytes((ran / name).read_bytes())
    config = robustness_config_from_dict(_settings(world, constants=str(path)))
    result = run_robustness(config, out, progress=False)
    assert len(result["rows"]) == len(read_results(ran / "episodes.csv"))
    rows = by_source(read_results(ran / "episodes.csv"), config)
    for cell in result["crossplay"]:
        mine = [r for r in rows if r["strategy"] == cell["strategy"] and r["level"] == cell["source"]]
        E = [constants.evaluate(float(r["group_return"]), float(r["difficulty"])) for r in mine]
        assert cell["efficiency_mean"] == pytest.approx(sum(E) / len(E))
    assert "efficiency_mean" in (out / "crossplay.csv").read_text().splitlines()[0]
    assert "efficiency_mean" not in (ran / "crossplay.csv").read_text().splitlines()[0]  # no constants
    assert "constants.yaml" in (out / "report.md").read_text()
    (tmp_path / "bad.yaml").write_text("format: firescape-efficiency-constants\nalpha: 1\n")
    with pytest.raises(ExperimentConfigError, match="key 'constants': .*bad.yaml: missing key"):
        robustness_config_from_dict(_settings(world, constants=str(tmp_path / "bad.yaml")))


def test_gwc_against_a_learned_strategy_runs_and_is_no_better_than_its_random_start(world):
    building = load_building(world["building"])
    start = GwcEpisodes(world["policy"], building, "gwc:0")  # no candidates: the random filling
    searched = GwcEpisodes(world["policy"], building, "gwc:1")
    assert searched.episodes_per_search == 8 * 1 + 2
    result, worst = searched.play(0)
    _, random_start = start.play(0)
    assert worst <= random_start
    assert len(searched.placements) == 8
    assert result.population == building.population
    again, worst_again = searched.play(0)
    assert worst_again == worst and again == result  # the same seed gives the same worst case
    health, status = searched.people_at_end()
    assert len(health) == len(status) == building.population


def test_the_scripted_gwc_episode_is_the_calibrations_worst_case(world):
    building = load_building(world["building"])
    sim = Simulation(building, fire=FireScenario(FireMode.EXTERNAL))
    calibration, fires = greedy_worst_case(sim, "greedy", 1, resolved_weights("optimized"), candidates=1)
    gwc = GwcEpisodes("greedy", building, "gwc:1")
    _, worst = gwc.play(1)
    assert worst == calibration
    assert gwc.placements == fires


def _hand_rows() -> list[dict]:
    """Strategies a and b on 'random' and 'adv' for seeds 0-5, b alone also on seed 6: a's survival
    drops by 10 points per seed, b's by 10 + seed + 1 points; global health by 2 and 2 + 2 (seed + 1)."""
    rows = []
    for seed in range(7):
        for s in ("a", "b"):
            if s == "a" and seed == 6:
                continue
            extra = 0.0 if s == "a" else (seed + 1)
            for level, survival, health in (
                ("random", 0.8, 50.0),
                ("adv", 0.7 - extra / 100, 48.0 - 2 * extra),
            ):
                rows.append(
                    {
                        "seed": seed,
                        "strategy": s,
                        "level": level,
                        "survival_rate": survival,
                        "global_health": health,
                    }
                )
    return rows


def test_the_paired_drop_statistics_on_a_hand_made_table_give_known_values():
    # a hand-made table: the config is built directly (its loader would refuse strategies 'a', 'b')
    config = RobustnessConfig(
        strategies=("a", "b"), sources=("random", "adv"), compare=(("a", "b"),), bootstrap_samples=2000
    )
    rows = _hand_rows()
    drops = {d["strategy"]: d for d in drop_table(rows, config)}
    assert drops["a"]["n"] == 6 and drops["b"]["n"] == 7
    assert drops["a"]["survival_rate_drop"] == pytest.approx(10.0)
    assert drops["a"]["survival_rate_drop_ci95"] == pytest.approx(0.0, abs=1e-9)
    assert drops["b"]["survival_rate_drop"] == pytest.approx(10.0 + 4.0)  # 10 + mean of 1..7
    assert drops["b"]["global_health_drop"] == pytest.approx(2.0 + 8.0)
    table = {e["metric"]: e for e in compare_table(rows, config)}
    survival = table["survival_rate"]
    assert survival["n"] == 6  # seed 6 has no pair
    assert survival["mean_difference"] == pytest.approx(-3.5)  # -(1..6) points, mean -3.5
    assert -6.0 <= survival["bootstrap_lo"] < -3.5 < survival["bootstrap_hi"] <= -1.0
    assert survival["wilcoxon_p"] == pytest.approx(2 / 2**6)  # exact: all six differences negative
    assert survival["verdict"] == "a loses less (more robust)"
    assert survival["a_drop"] == pytest.approx(10.0) and survival["b_drop"] == pytest.approx(13.5)
    # on a source easier than the baseline for both, a smaller drop is a larger gain, not robustness
    assert verdict(-1.0, -2.0, -0.5, 0.01, "a", "b", easier=True).startswith("a gains more")
    assert verdict(-1.0, -2.0, 0.5, 0.01, "a", "b") == "no difference shown"
    assert table["global_health"]["mean_difference"] == pytest.approx(-7.0)


def test_the_report_and_figures_are_written_naming_files_by_relative_path(world, ran):
    report = (ran / "report.md").read_text()
    assert "Commit " in report
    assert "| arlr-tiny |" in report  # the learned strategy by its run id
    assert hashlib.sha256(Path(world["policy"]).read_bytes()).hexdigest() in report
    assert "fire-tiny/fire_agent.pt" in report
    assert world["folder"] not in report  # no absolute path of the machine that ran it
    assert "## The claim" in report
    for name in ("robustness_crossplay.png", "robustness_health.png"):
        assert (ran / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for name in ("crossplay.csv", "drops.csv", "compare.csv", "health.csv", "config.yaml"):
        assert (ran / name).stat().st_size > 0
    health = (ran / "health.csv").read_text().splitlines()
    assert len(health) == 1 + 3 * 4 * 2  # strategies x sources x (evacuated, everyone)


# --------------------------------------------------------------------------------------------------
# a slow strategy's seeds capped; the oracle against external fire


def test_a_strategy_episodes_cap_naming_an_unknown_strategy_or_a_bad_count_is_refused_naming_the_key(world):
    with pytest.raises(ExperimentConfigError, match=r"key 'strategy_episodes': unknown strategy 'nope'"):
        robustness_config_from_dict(_settings(world, strategy_episodes={"nope": 3}))
    with pytest.raises(ExperimentConfigError, match=r"key 'strategy_episodes\.greedy': expected an integer"):
        robustness_config_from_dict(_settings(world, strategy_episodes={"greedy": 0}))
    with pytest.raises(ExperimentConfigError, match=r"key 'strategy_episodes': expected a mapping"):
        robustness_config_from_dict(_settings(world, strategy_episodes=["greedy"]))
    # a known strategy that this run does not play caps nothing (the default oracle cap, too)
    unplayed = robustness_config_from_dict(_settings(world, strategy_episodes={"planner": 1}))
    assert unplayed.strategy_episodes == ()
    assert robustness_config_from_dict(_settings(world)).strategy_episodes == ()
    capped = robustness_config_from_dict(_settings(world, strategy_episodes={"greedy": 1, "none": 9}))
    assert capped.seeds_of("random", "greedy") == range(0, 1)
    assert capped.seeds_of("random", "none") == range(0, SEEDS)  # a cap above the seed count caps nothing
    assert capped.seeds_of("gwc:1", "greedy") == range(0, 1)
    assert capped.to_dict()["strategy_episodes"] == {"greedy": 1, "none": 9}


def test_a_capped_strategy_plays_a_prefix_of_the_seeds_and_its_drops_pair_on_those_only(world, tmp_path):
    config = robustness_config_from_dict(
        _settings(
            world,
            strategies=["none", "greedy"],
            sources=["random", world["level"]],
            episodes=3,
            strategy_episodes={"greedy": 2},
            compare=[["greedy", "none"]],
        )
    )
    result = run_robustness(config, tmp_path, progress=False)
    rows = by_source(result["rows"], config)
    for src in config.sources:
        assert sorted(r["seed"] for r in rows if r["strategy"] == "none" and r["level"] == src) == [0, 1, 2]
        assert sorted(r["seed"] for r in rows if r["strategy"] == "greedy" and r["level"] == src) == [0, 1]
    assert {d["strategy"]: d["n"] for d in result["drops"]} == {"none": 3, "greedy": 2}
    assert {e["n"] for e in result["compare"]} == {2}  # a - b pairs on the capped strategy's seeds
    assert "greedy seeds 0..1 only" in (tmp_path / "report.md").read_text()


def test_only_the_oracle_needs_the_fires_future():
    assert needs_fire_future("lookahead-oracle")
    assert not any(needs_fire_future(s) for s in ("none", "greedy", "planner", "lookahead"))


def _external_skipped(world) -> dict:
    return _settings(
        world,
        strategies=["none", "greedy"],
        sources=["random", world["agent"], "gwc:1"],
        episodes=1,
        compare=None,
    )


def test_a_strategy_that_needs_the_fires_future_is_not_played_on_external_fire_and_the_report_says_why(
    world, tmp_path, monkeypatch
):
    # greedy stands in for the oracle (which is slow): a strategy that needs the fire's future
    monkeypatch.setattr(robustness, "needs_fire_future", lambda name: name == "greedy")
    settings = _external_skipped(world)
    config = robustness_config_from_dict(settings)
    # it plays random fire only: a fire agent's and gwc's sources are chosen as the episode goes
    assert episode_plan(config) == [
        (["none"], ["random", world["agent"]], range(0, 1)),
        (["greedy"], ["random"], range(0, 1)),
        (["none"], ["gwc:1"], range(0, 1)),
    ]
    path = tmp_path / "skip.yaml"
    path.write_text(yaml.safe_dump({"experiment": "robustness", **settings}))
    out = tmp_path / "out"
    assert main(["experiment", "robustness", "--config", str(path), "--out", str(out), "--no-progress"]) == 0
    rows = by_source(read_results(out / "episodes.csv"), config)
    assert [(r["strategy"], r["level"]) for r in rows if r["strategy"] == "greedy"] == [("greedy", "random")]
    cells = {(e["strategy"], e["source"]): e for e in crossplay_table(rows, config)}
    for src in (world["agent"], "gwc:1"):
        assert cells[("greedy", src)]["n"] == 0
        assert cells[("greedy", src)]["note"].startswith(NOT_PLAYABLE)
        assert cells[("none", src)]["n"] == 1 and cells[("none", src)]["note"] == ""
    drops = {(d["strategy"], d["source"]): d for d in drop_table(rows, config)}
    assert drops[("greedy", "gwc:1")]["note"].startswith(NOT_PLAYABLE) and drops[("none", "gwc:1")]["n"] == 1
    report = (out / "report.md").read_text()
    # two cells in each of the cross-play, drop and health tables
    assert report.count("not playable: the oracle needs the fire's future") == 2 * 3


@pytest.mark.slow
def test_one_lookahead_oracle_episode_plays_random_fire_and_its_external_cells_are_not_played(
    world, tmp_path
):
    settings = {**_external_skipped(world), "strategies": ["none", "lookahead-oracle"]}
    path = tmp_path / "oracle.yaml"
    path.write_text(yaml.safe_dump({"experiment": "robustness", **settings}))
    out = tmp_path / "out"
    args = ["experiment", "robustness", "--config", str(path), "--out", str(out), "--no-progress"]
    assert main([*args, "--strategy-episodes", "lookahead-oracle=1"]) == 0
    rows = read_results(out / "episodes.csv")
    assert [r["level"] for r in rows if r["strategy"] == "lookahead-oracle"] == ["random"]
    assert "not playable: the oracle needs the fire's future" in (out / "report.md").read_text()
