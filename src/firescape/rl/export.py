"""Export the robots' policy to ONNX, and check the export against PyTorch.

:func:`export_onnx` writes the actor's *deterministic step* (what a learned strategy runs at evaluation
time, :func:`firescape.rl.policy_runtime.actor_step_module`):

==========================  =========================================================================
inputs                      ``grid`` (B, F, 3, G, G), ``vector`` (B, D) float32; with memory also
                            ``h`` (B, M), ``c`` (B, M): each robot's LSTM state (zeros at the start)
outputs                     ``target`` (B, 2): the Gaussian mean in env space (``clamp(mean, -s, s) / s``);
                            ``command_logits`` (B, 3) (the command is their argmax); with memory
                            ``h_out``, ``c_out``; then ``mean``, ``log_std`` (B, 2): the unscaled
                            Gaussian, from which a learned strategy samples its target
==========================  =========================================================================

The batch axis is dynamic. The env settings the policy was trained with, its observation shapes and
its memory size are stored as ONNX ``metadata_props`` (``firescape_format``, ``env``, ``obs``,
``memory_size``, ``action_scale``, ``step``, JSON where structured), so an ``.onnx`` file is a
self-contained learned strategy (``firescape run --strategy policy.onnx``). :func:`check_onnx` runs
onnxruntime and PyTorch on the same random observations for several steps, carrying the memory, and
asserts the same actions.
"""

from __future__ import annotations

import json
import os
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from firescape.rl.policy_io import LoadedPolicy
from firescape.rl.policy_runtime import ONNX_FORMAT, actor_step_module, load_torch_policy

__all__ = ["ExportCheck", "check_onnx", "export_onnx"]

OPSET = 17


def _loaded(policy: str | os.PathLike[str] | LoadedPolicy) -> LoadedPolicy:
    return policy if isinstance(policy, LoadedPolicy) else load_torch_policy(policy)


def _names(memory: bool) -> tuple[list[str], list[str]]:
    if memory:
        return ["grid", "vector", "h", "c"], ["target", "command_logits", "h_out", "c_out", "mean", "log_std"]
    return ["grid", "vector"], ["target", "command_logits", "mean", "log_std"]


def _example(loaded: LoadedPolicy, batch: int, rng: np.random.Generator) -> list[np.ndarray]:
    spec = loaded.actor.spec
    grid = (rng.random((batch, *spec.grid_shape)) < 0.2).astype(np.float32)
    vector = rng.uniform(-1.0, 1.0, (batch, spec.vector_dim)).astype(np.float32)
    out = [grid, vector]
    m = loaded.actor.memory_size
    if m:
        out += [np.zeros((batch, m), np.float32), np.zeros((batch, m), np.float32)]
    return out


def export_onnx(policy: str | os.PathLike[str] | LoadedPolicy, out_path: str | os.PathLike[str]) -> Path:
    """Write the deterministic actor step of ``policy`` (a path for
    :func:`~firescape.rl.policy_io.load_policy` or a :class:`LoadedPolicy`) to ``out_path`` as one
    self-contained ONNX file; returns its path."""
    import onnx  # the optional export extra, needed only here

    loaded = _loaded(policy)
    module = actor_step_module(loaded.actor)
    memory = loaded.actor.memory_size > 0
    inputs, outputs = _names(memory)
    example = tuple(torch.from_numpy(a) for a in _example(loaded, 2, np.random.default_rng(0)))
    out = Path(out_path)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.tmp")
    with warnings.catch_warnings():
        warnings.simplefilter(
            "ignore"
        )  # tracer warnings: the shape checks and the norm's count are constants
        torch.onnx.export(
            module,
            example,
            str(tmp),
            input_names=inputs,
            output_names=outputs,
            dynamic_axes={name: {0: "batch"} for name in inputs + outputs},
            opset_version=OPSET,
            dynamo=False,
        )
    model = onnx.load(str(tmp))
    meta = {
        "firescape_format": ONNX_FORMAT,
        "env": json.dumps(loaded.env, sort_keys=True),
        "obs": json.dumps(loaded.actor.spec.as_dict()),
        "actor_config": json.dumps(loaded.actor.config(), sort_keys=True),
        "memory_size": str(loaded.actor.memory_size),
        "action_scale": str(loaded.actor.action_scale),
        "step": str(loaded.step),
        "source": str(loaded.path),
    }
    del model.metadata_props[:]
    for key, value in meta.items():
        model.metadata_props.add(key=key, value=value)
    onnx.checker.check_model(model)
    onnx.save(model, str(tmp))
    os.replace(tmp, out)
    return out


@dataclass(frozen=True)
class ExportCheck:
    """What :func:`check_onnx` compared: the largest target difference, and how many actions."""

    max_target_diff: float
    max_memory_diff: float
    actions: int


def check_onnx(
    policy: str | os.PathLike[str] | LoadedPolicy,
    onnx_path: str | os.PathLike[str],
    *,
    steps: int = 8,
    batch: int = 3,
    seed: int = 0,
    atol: float = 1e-4,
) -> ExportCheck:
    """Run onnxruntime and PyTorch (the actor's own ``forward`` and ``mode()``) on the same random
    observations for ``steps`` steps, carrying the memory, and assert the same actions: targets within
    ``atol`` and the same command. Raises AssertionError otherwise."""
    import onnxruntime as ort

    loaded = _loaded(policy)
    actor = loaded.actor
    options = ort.SessionOptions()
    options.intra_op_num_threads = 1
    session = ort.InferenceSession(str(onnx_path), options, providers=["CPUExecutionProvider"])
    rng = np.random.default_rng(seed)
    m = actor.memory_size
    state_ort = [np.zeros((batch, m), np.float32)] * 2 if m else []
    state_pt = actor.initial_state(batch)
    max_target = max_memory = 0.0
    for step in range(steps):
        grid, vector = _example(loaded, batch, rng)[:2]
        feed = {"grid": grid, "vector": vector}
        if m:
            feed.update(h=state_ort[0], c=state_ort[1])
        out = session.run(None, feed)
        with torch.inference_mode():
            dist, state_pt = actor(
                {"grid": torch.from_numpy(grid), "vector": torch.from_numpy(vector)}, state_pt
            )
            mode = dist.mode()
        s = actor.action_scale
        target_pt = (mode.continuous.clamp(-s, s) / s).numpy()
        command_pt = mode.discrete[:, 0].numpy()
        diff = float(np.max(np.abs(out[0] - target_pt)))
        max_target = max(max_target, diff)
        if diff > atol:
            raise AssertionError(f"step {step}: ONNX and PyTorch targets differ by {diff:.3g} > {atol}")
        command_ort = np.argmax(out[1], axis=-1)
        if not np.array_equal(command_ort, command_pt):
            raise AssertionError(f"step {step}: ONNX commands {command_ort} != PyTorch {command_pt}")
        if m:
            state_ort = [out[2], out[3]]
            max_memory = max(
                max_memory,
                float(np.max(np.abs(out[2] - state_pt.h.numpy()))),
                float(np.max(np.abs(out[3] - state_pt.c.numpy()))),
            )
    return ExportCheck(max_target, max_memory, steps * batch)


def export_and_check(
    policy: str | os.PathLike[str] | LoadedPolicy, out_path: str | os.PathLike[str], **check: Any
) -> tuple[Path, ExportCheck]:
    """:func:`export_onnx` then :func:`check_onnx`."""
    loaded = _loaded(policy)
    out = export_onnx(loaded, out_path)
    return out, check_onnx(loaded, out, **check)
