"""ONNX export of the robots' policy: same actions as PyTorch, and a self-contained learned strategy."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import onnxruntime as ort
import pytest
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "policies"))
from policytools import save_policy, tiny_actor  # noqa: E402

from firescape.building import default_building  # noqa: E402
from firescape.evaluation import run_episodes  # noqa: E402
from firescape.rl.export import check_onnx, export_onnx  # noqa: E402
from firescape.rl.policy_io import load_policy  # noqa: E402
from firescape.rl.policy_runtime import ONNX_FORMAT, LearnedStrategyError, load_learned  # noqa: E402


@pytest.fixture(scope="module")
def exported(tmp_path_factory: pytest.TempPathFactory):
    folder = tmp_path_factory.mktemp("export")
    policy = save_policy(folder / "policy.pt")
    return policy, export_onnx(policy, folder / "policy.onnx")


def test_the_export_has_the_documented_inputs_outputs_and_a_dynamic_batch(exported):
    _, onnx_path = exported
    session = ort.InferenceSession(str(onnx_path), providers=["CPUExecutionProvider"])
    assert [i.name for i in session.get_inputs()] == ["grid", "vector", "h", "c"]
    outputs = ["target", "command_logits", "h_out", "c_out", "mean", "log_std"]
    assert [o.name for o in session.get_outputs()] == outputs
    assert session.get_inputs()[0].shape[1:] == [3, 3, 40, 40]
    for batch in (1, 5):
        feed = {
            "grid": np.zeros((batch, 3, 3, 40, 40), np.float32),
            "vector": np.zeros((batch, 294), np.float32),
            "h": np.zeros((batch, 16), np.float32),
            "c": np.zeros((batch, 16), np.float32),
        }
        target, logits, h, c, mean, log_std = session.run(None, feed)
        assert target.shape == (batch, 2) and logits.shape == (batch, 3) and h.shape == c.shape == (batch, 16)
        assert np.all(np.abs(target) <= 1.0)
        assert mean.shape == log_std.shape == (batch, 2)
        assert np.allclose(target, np.clip(mean, -3.0, 3.0) / 3.0, atol=1e-6)  # ML-Agents' scaling


def test_the_export_carries_the_env_settings_as_metadata(exported):
    policy, onnx_path = exported
    meta = ort.InferenceSession(str(onnx_path), providers=["CPUExecutionProvider"]).get_modelmeta()
    props = meta.custom_metadata_map
    assert props["firescape_format"] == ONNX_FORMAT
    assert json.loads(props["env"]) == load_policy(policy).env
    assert json.loads(props["obs"]) == {"grid_shape": [3, 3, 40, 40], "vector_dim": 294}
    assert props["memory_size"] == "16" and props["step"] == "100" and props["action_scale"] == "3.0"


def test_onnx_gives_the_same_actions_as_pytorch_over_several_steps_with_memory(exported):
    policy, onnx_path = exported
    check = check_onnx(policy, onnx_path, steps=6, batch=3)
    assert check.actions == 18
    assert check.max_target_diff < 1e-4 and check.max_memory_diff < 1e-4


def test_a_memoryless_policy_exports_without_state_inputs(tmp_path):
    policy = save_policy(tmp_path / "policy.pt", tiny_actor(memory_size=0))
    out = export_onnx(load_policy(policy), tmp_path / "nomem.onnx")
    session = ort.InferenceSession(str(out), providers=["CPUExecutionProvider"])
    assert [i.name for i in session.get_inputs()] == ["grid", "vector"]
    assert [o.name for o in session.get_outputs()] == ["target", "command_logits", "mean", "log_std"]
    check_onnx(policy, out)


def test_a_wrong_export_fails_the_check(exported, tmp_path):
    _, onnx_path = exported
    other = save_policy(tmp_path / "other.pt", tiny_actor(seed=1))
    with pytest.raises(AssertionError, match="differ|commands"):
        check_onnx(other, onnx_path)


def test_the_onnx_strategy_gives_the_same_rows_as_the_pt_strategy(exported):
    policy, onnx_path = exported
    rows = run_episodes(default_building(), [str(policy), str(onnx_path)], "L1", range(2), progress=False)
    assert [r["strategy"] for r in rows] == [str(policy)] * 2 + [str(onnx_path)] * 2
    strip = [{k: v for k, v in r.items() if k not in ("strategy", "inputs")} for r in rows]
    assert strip[:2] == strip[2:]


def test_the_onnx_and_torch_steps_agree_on_env_observations(exported):
    policy, onnx_path = exported
    pt, ox = load_learned(policy), load_learned(onnx_path)
    from firescape.env.firescape_env import FirescapeEnv

    env = FirescapeEnv(fire="level", level="L1", training=False)
    obs, _ = env.reset(seed=0)
    grid = np.stack([obs[a]["grid"] for a in env.agents])
    vector = np.stack([obs[a]["vector"] for a in env.agents])
    h = c = np.zeros((3, 16), np.float32)
    with pt.session():
        a = pt(grid, vector, h, c)
    b = ox(grid, vector, h, c)
    assert np.max(np.abs(a[0] - b[0])) < 1e-5
    assert np.array_equal(a[1].argmax(-1), b[1].argmax(-1))
    assert torch.get_num_threads() >= 1


def test_an_onnx_file_without_firescape_metadata_is_refused(tmp_path, exported):
    import onnx

    _, onnx_path = exported
    model = onnx.load(str(onnx_path))
    del model.metadata_props[:]
    bare = tmp_path / "bare.onnx"
    onnx.save(model, str(bare))
    with pytest.raises(LearnedStrategyError, match=r"bare\.onnx: not a firescape policy export"):
        load_learned(bare)
    junk = tmp_path / "junk.onnx"
    junk.write_bytes(b"nope")
    with pytest.raises(LearnedStrategyError, match=r"junk\.onnx: not a readable ONNX model"):
        load_learned(junk)
