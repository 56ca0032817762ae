"""Shipped policies by name (rlr, arlr, rlr-b, ..., rlr-o-clone, ...) and ``ship_policy``, on a policy
trained here."""

from __future__ import annotations

import hashlib
import shutil
import sys
from pathlib import Path

import pytest
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from policytools import train_tiny_run  # noqa: E402

from firescape.building import default_building  # noqa: E402
from firescape.evaluation import run_episodes  # noqa: E402
from firescape.evaluation.experiments.exp2 import strategy_label  # noqa: E402
from firescape.evaluation.fingerprint import _digest, strategy_digest  # noqa: E402
from firescape.evaluation.shipping import (  # noqa: E402
    CARD_FORMAT,
    DESCRIPTIONS,
    ShipError,
    check_run_fits_name,
    reevaluate_policy,
    ship_policy,
)
from firescape.policies import is_learned, make_strategy  # noqa: E402
from firescape.policies.shipped import (  # noqa: E402
    ALIASES,
    CLONE_NAMES,
    FROM_SCRATCH_NAMES,
    POLICY_DIR_ENV,
    SHIPPED_NAMES,
    TRAIN_CONFIGS,
    ShippedPolicyMissing,
    canonical_name,
    load_card,
    shipped_now,
    shipped_policy_dir,
    shipped_policy_path,
)
from firescape.seeds import SELECTION_SEEDS  # noqa: E402
from firescape.viz.record import record_episode  # noqa: E402

TRAINED_AT = "0123456789abcdef0123456789abcdef01234567"


@pytest.fixture(scope="module")
def shipped(tmp_path_factory: pytest.TempPathFactory):
    """A tiny trained run shipped as rlr-b into a policy folder of the test's own."""
    root = tmp_path_factory.mktemp("shipped")
    run = train_tiny_run(root / "results")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(POLICY_DIR_ENV, str(root / "policies"))
        folder = ship_policy(run, "rlr-b", episodes=1, levels=["L1"], progress=False, commit=TRAINED_AT)
        yield run, folder


def test_the_aliases_name_the_optimized_reward_policies_and_keep_the_deterministic_suffix():
    assert canonical_name("rlr") == "rlr-o" and canonical_name("arlr") == "arlr-o"
    assert canonical_name("rlr-b:deterministic") == "rlr-b"
    assert canonical_name("arlr:deterministic") == "arlr-o"
    assert canonical_name("greedy") is None and canonical_name("rlr-x") is None
    assert canonical_name("planner") is None


def test_the_eight_names_are_four_from_scratch_learners_and_four_clones_with_two_aliases():
    assert FROM_SCRATCH_NAMES == ("rlr-b", "rlr-o", "arlr-b", "arlr-o")
    assert CLONE_NAMES == ("rlr-b-clone", "rlr-o-clone", "arlr-b-clone", "arlr-o-clone")
    assert SHIPPED_NAMES == FROM_SCRATCH_NAMES + CLONE_NAMES
    assert ALIASES == {"rlr": "rlr-o", "arlr": "arlr-o"}  # the paper's RLR and ARLR, from scratch
    for name in SHIPPED_NAMES:
        assert canonical_name(name) == name and canonical_name(f"{name}:deterministic") == name
        assert is_learned(name)
    assert canonical_name("rlr-o-clone") == "rlr-o-clone" and canonical_name("arlr-b-clone") == "arlr-b-clone"
    assert canonical_name("rlr-clone") is None and canonical_name("arlr-clone") is None  # no clone alias
    # the from-scratch names train from the paper's configs, the clones from configs/train/shipped/
    root = Path(__file__).resolve().parents[2] / "configs" / "train"
    for name in FROM_SCRATCH_NAMES:
        assert "/" not in TRAIN_CONFIGS[name] and (root / f"{TRAIN_CONFIGS[name]}.yaml").is_file()
        assert TRAIN_CONFIGS[f"{name}-clone"] == f"shipped/{TRAIN_CONFIGS[name]}"
        scratch = yaml.safe_load((root / f"{TRAIN_CONFIGS[name]}.yaml").read_text())
        clone = yaml.safe_load((root / f"{TRAIN_CONFIGS[name + '-clone']}.yaml").read_text())
        assert scratch["robots"].get("behavioral_cloning") is None
        assert scratch["env"].get("route_features", "none") == "none"  # the paper's observation
        assert clone["robots"]["behavioral_cloning"]["demo_path"]
    assert set(DESCRIPTIONS) == set(SHIPPED_NAMES)
    assert all("from scratch" in DESCRIPTIONS[n] for n in FROM_SCRATCH_NAMES)
    assert all("cloned from the planner" in DESCRIPTIONS[n] for n in CLONE_NAMES)


def test_the_policy_folder_is_the_package_data_unless_the_environment_names_another(monkeypatch, tmp_path):
    monkeypatch.delenv(POLICY_DIR_ENV, raising=False)
    assert shipped_policy_dir().parts[-3:] == ("firescape", "data", "policies")
    monkeypatch.setenv(POLICY_DIR_ENV, str(tmp_path))
    assert shipped_policy_dir() == tmp_path and shipped_now() == []


def test_a_name_that_ships_no_policy_is_refused_naming_it_and_how_to_train_one(monkeypatch, tmp_path):
    monkeypatch.setenv(POLICY_DIR_ENV, str(tmp_path))
    assert is_learned("arlr")
    with pytest.raises(ShippedPolicyMissing) as err:
        make_strategy("arlr:deterministic")
    text = str(err.value)
    assert "\n" not in text and "'arlr' (arlr-o)" in text and "no trained policy ships" in text
    assert "firescape train configs/train/arlr_optimized.yaml" in text
    assert "firescape ship-policy results/ID --name arlr-o" in text
    with pytest.raises(ShippedPolicyMissing) as err:  # a from-scratch name, not an alias
        make_strategy("rlr-b")
    assert "'rlr-b'" in str(err.value) and "firescape train configs/train/rlr_basic.yaml" in str(err.value)
    with pytest.raises(ShippedPolicyMissing) as err:  # a clone: recorded demonstrations, then its config
        make_strategy("rlr-o-clone")
    text = str(err.value)
    assert "\n" not in text and "'rlr-o-clone'" in text and "demonstrations" in text
    assert "firescape train configs/train/shipped/rlr_optimized.yaml" in text
    assert "firescape ship-policy results/ID --name rlr-o-clone" in text


def test_shipping_copies_the_runs_final_policy_byte_for_byte_with_its_card(shipped):
    run, folder = shipped
    data = (folder / "policy.pt").read_bytes()
    assert data == (run / "policy.pt").read_bytes()
    assert shipped_now() == ["rlr-b"]
    card = load_card("rlr-b")
    assert card == yaml.safe_load((folder / "card.yaml").read_text())
    assert card["format"] == CARD_FORMAT and card["name"] == "rlr-b"
    assert card["policy"]["sha256"] == hashlib.sha256(data).hexdigest() and card["policy"]["step"] == 128
    training = card["training"]
    assert training["config"] == yaml.safe_load((run / "config.yaml").read_text())
    assert (training["seed"], training["env_steps"], training["updates"]) == (0, 128, 1)
    assert training["sessions"] == 1 and training["wall_time_s"] > 0
    assert training["wall_time_from"] == "checkpoint"  # the trainer's own clock, saved in checkpoints
    assert card["commit"] == TRAINED_AT  # the run's commit, given with --commit
    assert card["evaluated_at_commit"] == "unknown" or len(card["evaluated_at_commit"]) == 40
    assert card["machine"]["cpu_cores"] >= 1
    rows = card["evaluation"]["rows"]
    assert [(r["strategy"], r["level"], r["n"]) for r in rows] == [
        ("none", "L1", 1),
        ("greedy", "L1", 1),
        ("planner", "L1", 1),
        ("rlr-b", "L1", 1),
    ]
    assert all(0 <= r["survival_pct"] <= 100 and r["survival_pct_sem"] is None for r in rows)
    md = (folder / "card.md").read_text()
    assert md.startswith("# rlr-b") and "| rlr-b | L1 | 1 |" in md


def test_the_cards_evaluation_is_the_runners_rows_of_the_shipped_name(shipped):
    first = load_card("rlr-b")["evaluation"]["seed"]
    assert first == SELECTION_SEEDS.start  # ship-policy evaluates on the selection seeds by default
    rows = run_episodes(default_building(), ["greedy", "planner", "rlr-b"], "L1", [first], progress=False)
    card = {r["strategy"]: r for r in load_card("rlr-b")["evaluation"]["rows"]}
    for row in rows:
        assert card[row["strategy"]]["survival_pct"] == pytest.approx(100 * row["survival_rate"], abs=1e-3)
        assert card[row["strategy"]]["global_health"] == pytest.approx(row["global_health"], abs=1e-3)


def test_a_shipped_name_plays_the_shipped_file_and_reports_name_it(shipped):
    _, folder = shipped
    strategy = make_strategy("rlr-b:deterministic")
    assert strategy.deterministic and Path(strategy.policy.path) == folder / "policy.pt"
    assert strategy_digest("rlr-b", strategy) == _digest((folder / "policy.pt").read_bytes())
    assert strategy_label("rlr-b") == "rlr-b"
    assert strategy_label("rlr-b:deterministic") == "rlr-b:deterministic"


def test_recording_a_learned_episode_plays_the_runners_episode(shipped):
    trace = record_episode(default_building(), "rlr-b", "L1", 3)
    row = run_episodes(default_building(), "rlr-b", "L1", [3], progress=False)[0]
    result = trace.to_dict()["result"]
    assert trace.meta["strategy"] == "rlr-b" and trace.n_frames > 10
    assert result["survival_rate"] == pytest.approx(row["survival_rate"])
    assert result["global_health"] == pytest.approx(row["global_health"])
    deaths = sum(e[1] in ("died_smoke", "died_fire") for e in trace.events)
    assert deaths == row["smoke_deaths"] + row["fire_deaths"]


def test_reevaluating_a_card_replays_its_evaluation_and_keeps_the_one_before(shipped, tmp_path, monkeypatch):
    _, folder = shipped
    shutil.copytree(folder, tmp_path / "rlr-b")
    monkeypatch.setenv(POLICY_DIR_ENV, str(tmp_path))
    before = load_card("rlr-b")
    data = (tmp_path / "rlr-b" / "policy.pt").read_bytes()
    first = SELECTION_SEEDS.start + 1  # another seed than the card's, so the rows must change
    reevaluate_policy("rlr-b", episodes=1, seed=first, progress=False)
    after = load_card("rlr-b")
    assert (tmp_path / "rlr-b" / "policy.pt").read_bytes() == data
    assert after["earlier_evaluations"][-1]["evaluation"] == before["evaluation"]
    assert after["earlier_evaluations"][-1]["evaluated_at_commit"] == before["evaluated_at_commit"]
    assert {
        k: v
        for k, v in after.items()
        if k not in ("evaluation", "evaluated_at_commit", "earlier_evaluations")
    } == {k: v for k, v in before.items() if k not in ("evaluation", "evaluated_at_commit")}
    assert (after["evaluation"]["seed"], after["evaluation"]["episodes"]) == (first, 1)
    rows = run_episodes(
        default_building(), ["none", "greedy", "planner", "rlr-b"], "L1", [first], progress=False
    )
    card = {r["strategy"]: r for r in after["evaluation"]["rows"]}
    assert len(card) == 4
    for row in rows:
        assert card[row["strategy"]]["survival_pct"] == pytest.approx(100 * row["survival_rate"], abs=1e-3)
        assert card[row["strategy"]]["global_health"] == pytest.approx(row["global_health"], abs=1e-3)
    assert "### Earlier evaluation" in (tmp_path / "rlr-b" / "card.md").read_text()
    reevaluate_policy("rlr-b", episodes=1, progress=False)  # the earlier evaluations pile up
    assert len(load_card("rlr-b")["earlier_evaluations"]) == 2


def test_reevaluating_refuses_a_policy_file_that_is_not_the_cards(shipped, tmp_path, monkeypatch):
    _, folder = shipped
    shutil.copytree(folder, tmp_path / "rlr-b")
    monkeypatch.setenv(POLICY_DIR_ENV, str(tmp_path))
    card_before = (tmp_path / "rlr-b" / "card.yaml").read_text()
    (tmp_path / "rlr-b" / "policy.pt").write_bytes(b"not the card's policy")
    with pytest.raises(ShipError, match="sha256"):
        reevaluate_policy("rlr-b", episodes=1, progress=False)
    assert (tmp_path / "rlr-b" / "card.yaml").read_text() == card_before
    with pytest.raises(ShipError, match="'greedy': expected one of"):
        reevaluate_policy("greedy", episodes=1, progress=False)


def test_shipping_refuses_an_unknown_name_and_a_folder_that_is_no_run(shipped, tmp_path):
    run, _ = shipped
    with pytest.raises(ShipError, match="--name 'rlr'"):
        ship_policy(run, "rlr", episodes=1, levels=["L1"], progress=False)
    with pytest.raises(ShipError, match="no saved config"):
        ship_policy(tmp_path, "rlr-o", episodes=1, levels=["L1"], progress=False)
    with pytest.raises(ShipError, match="--commit 'abc': expected a full git commit id"):
        ship_policy(run, "rlr-o", episodes=1, levels=["L1"], progress=False, commit="abc")


def test_a_run_ships_only_under_a_name_that_says_what_it_is(shipped, tmp_path, monkeypatch):
    run, _ = shipped  # configs/train/rlr_basic.yaml: random fire, basic reward, from scratch
    monkeypatch.setenv(POLICY_DIR_ENV, str(tmp_path))
    refusals = {
        "arlr-b": "env.fire is 'random', not 'adversary'",
        "rlr-o": "env.reward is 'basic', not 'optimized'",
        "rlr-b-clone": "robots.behavioral_cloning is not set",
    }
    for name, why in refusals.items():
        with pytest.raises(ShipError) as err:
            ship_policy(run, name, episodes=1, levels=["L1"], progress=False)
        assert f"cannot ship as '{name}'" in str(err.value) and why in str(err.value)
    assert list(tmp_path.iterdir()) == []  # refused before anything is written
    config = yaml.safe_load((run / "config.yaml").read_text())
    check_run_fits_name("rlr-b", config, "run")
    cloned = {**config, "robots": {**config["robots"], "behavioral_cloning": {"demo_path": "d.npz"}}}
    check_run_fits_name("rlr-b-clone", cloned, "run")
    with pytest.raises(ShipError, match="behavioral_cloning is set"):
        check_run_fits_name("rlr-b", cloned, "run")
    planned = {**config, "env": {**config["env"], "route_features": "greedy_plan"}}
    with pytest.raises(ShipError, match="route_features is 'greedy_plan', not 'none'"):
        check_run_fits_name("rlr-b", planned, "run")


def test_the_policies_shipped_in_the_package_match_their_cards_and_load(monkeypatch):
    monkeypatch.delenv(POLICY_DIR_ENV, raising=False)
    from firescape.policies.learned import load_torch_policy

    names = shipped_now()
    # the four clones always ship; the from-scratch learners once they are trained and shipped
    assert set(CLONE_NAMES) <= set(names) and set(names) <= set(SHIPPED_NAMES)
    for name in names:
        card = load_card(name)
        data = shipped_policy_path(name).read_bytes()
        assert card["name"] == name and card["policy"]["sha256"] == hashlib.sha256(data).hexdigest()
        assert card["description"] == DESCRIPTIONS[name]
        check_run_fits_name(name, card["training"]["config"], name)  # a clone cloned, a learner not
        policy = load_torch_policy(shipped_policy_path(name))
        assert policy.step == card["policy"]["step"] == card["training"]["env_steps"]
        # cards shipped before the planner had its name list it as planner; newer ones greedy too
        assert {"none", "planner", name} <= {r["strategy"] for r in card["evaluation"]["rows"]}
