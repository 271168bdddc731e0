"""The exported TorchScript and ONNX policies against the Python rollout, and export's bad input."""

import json
import shutil

import gymnasium as gym
import numpy as np
import onnxruntime as ort
import pytest
import torch
import yaml
from stable_baselines3.common.env_util import unwrap_wrapper
from stable_baselines3.common.vec_env import VecNormalize

from sb3_vic.evaluation import load_policy
from sb3_vic.export import FILES, export
from sb3_vic.export import main as export_main
from sb3_vic.training import TrainOptions, run_config, train
from sb3_vic.wrappers.control import ImpedanceAction

CASES = {  # name: (id, env kwargs, hyperparameters)
    "hopper-torque": ("Hopper-Torque-v0", {}, {}),
    "hopper-fixed-unfiltered": ("Hopper-FixedGain-v0", {"action_filter": 1.0}, {}),
    "hopper-variable-normalized": ("Hopper-VariableGain-v0", {}, {"normalize": True}),
    "hopper-variable-observed-normalized": ("Hopper-VariableGain-v0", {"observe_filter": True}, {"normalize": True}),
    "arm-torque": ("KukaCircle-Torque-v0", {}, {}),
    "arm-fixed-nominal": ("KukaCircle-FixedGain-v0", {"target_map": "nominal", "target_span": 0.5}, {}),
    "arm-variable-relative": ("KukaCircle-VariableGain-v0", {"target_map": "relative", "target_span": 0.1},
                              {"algo": "sac"}),
    "arm-variable-incremental": ("KukaCircle-VariableGain-v0", {"target_map": "incremental", "target_span": 0.05},
                                 {}),
    # the defaults' backend (SBX): the actor rebuilt in PyTorch from the JAX parameters
    "hopper-variable-sbx": ("Hopper-VariableGain-v0", {}, {"backend": "sbx"}),
    "arm-variable-sbx-sac": ("KukaCircleHeight-VariableGain-v0", {}, {"algo": "sac", "backend": "sbx"}),
}


def trained_run(tmp_path, name):
    env_id, env_kwargs, hyperparams = CASES[name]
    hyperparams = dict(hyperparams)
    algo, backend = hyperparams.pop("algo", "td3"), hyperparams.pop("backend", "sb3")
    config = run_config(algo, env_id, seed=0, env_kwargs=env_kwargs, backend=backend,
                        overrides={"n_timesteps": 300, "learning_starts": 100, "batch_size": 32, **hyperparams})
    run = tmp_path / name
    train(config, run, TrainOptions(eval_freq=-1, checkpoint_freq=-1, progress_bar=False))
    return run


@pytest.mark.parametrize("name", sorted(CASES))
def test_exported_policies_give_the_python_command_to_1e_5_over_1000_steps(tmp_path, name):
    run = trained_run(tmp_path, name)
    out = export(run)
    assert sorted(p.name for p in out.iterdir()) == sorted(FILES)  # and no temporaries
    model, env_id, kwargs, normalizer = load_policy(run / "final_model.zip", None, {})
    env = gym.make(env_id, **kwargs)
    observations, positions, commands = [], [], []
    obs, _ = env.reset(seed=0)
    control = env.unwrapped
    incremental, base = kwargs.get("target_map") == "incremental", None  # the map's base: see export's docstring
    control_wrapper = unwrap_wrapper(env, ImpedanceAction)
    filtered = control_wrapper.action_filter < 1.0  # the files then take the filter's state
    robot_obs_dim = control_wrapper.env.observation_space.shape[0]  # the files append an observed filter state
    first_steps = []
    while len(observations) < 1000:
        policy_obs = normalizer.normalize_obs(obs) if isinstance(normalizer, VecNormalize) else obs
        action, _ = model.predict(policy_obs, deterministic=True)
        q = base if incremental and base is not None else control.measured_q
        first_steps.append(base is None)
        observations.append(obs[:robot_obs_dim])
        positions.append(q)
        obs, _, terminated, truncated, info = env.step(action)
        base = info["q_des"]
        commands.append(np.concatenate([info[key] for key in ("q_des", "kp", "kd")] + [info["tau_ff"]
                                       if "tau_ff" in info else np.asarray(env.unwrapped._command["tau_ff"])]))
        if terminated or truncated:
            obs, _ = env.reset()
            base = None
    env.close()
    expected = np.array(commands)
    obs_batch, q_batch = np.array(observations, dtype=np.float32), np.array(positions, dtype=np.float64)
    description = json.loads((out / "policy.json").read_text())
    assert ("action_prev" in description["inputs"]) == filtered == (description["action_filter_alpha"] < 1.0)
    scripted = torch.jit.load(str(out / "policy.pt"))
    session = ort.InferenceSession(str(out / "policy.onnx"))
    torchscript, onnx = [], []
    state = {"torchscript": None, "onnx": None}  # each file's filter state, fed back as on a robot
    reset_state = np.full((1, model.action_space.shape[0]), np.nan)
    for obs_row, q_row, first in zip(obs_batch[:, None], q_batch[:, None], first_steps):  # one call per step
        feeds = {}
        for file in state:
            feeds[file] = {"obs": obs_row, "q": q_row}
            if filtered:
                feeds[file]["action_prev"] = reset_state if first else state[file]
        with torch.no_grad():
            outputs = [t.numpy() for t in scripted(*map(torch.from_numpy, feeds["torchscript"].values()))]
        onnx_outputs = session.run(None, feeds["onnx"])
        if filtered:
            state["torchscript"], state["onnx"] = outputs.pop(), onnx_outputs.pop()
        torchscript.append(np.concatenate(outputs, axis=1))
        onnx.append(np.concatenate(onnx_outputs, axis=1))
    # 1e-5 of each output's range (at least 1 rad, Nm/rad, Nm s/rad or Nm): the float32 actor's last bit
    # (1.2e-7 of an action) moves the arm's 176 Nm torque command by 2e-5 Nm when kernels sum in another order
    scale = np.maximum(1.0, np.abs(expected).max(axis=0))
    for exported in (np.concatenate(torchscript), np.concatenate(onnx)):
        assert np.max(np.abs(exported - expected) / scale) <= 1e-5
    assert description["env_id"] == f"sb3_vic/{CASES[name][0]}" and description["decimation"] >= 1
    assert len(description["joint_names"]) == q_batch.shape[1]
    assert description["observation_normalization_included"] == name.endswith("normalized")
    assert description["observe_filter"] == (robot_obs_dim < env.observation_space.shape[0])


def test_export_bad_input_is_one_line_and_writes_nothing(tmp_path, capsys):
    run = trained_run(tmp_path, "hopper-torque")
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(SystemExit, match=r"^sb3_vic.export: error: no model final_model.zip in .*empty"):
        export_main([str(empty)])
    config = yaml.safe_load((run / "config.yml").read_text())
    mismatched = tmp_path / "mismatched"
    shutil.copytree(run, mismatched)
    (mismatched / "config.yml").write_text(yaml.safe_dump({**config, "env_id": "sb3_vic/Hopper-VariableGain-v0"}))
    with pytest.raises(SystemExit, match="acts with 2 numbers, but its run's sb3_vic/Hopper-VariableGain-v0 takes 4"):
        export_main([str(mismatched)])
    (mismatched / "config.yml").write_text(yaml.safe_dump({**config, "env_id": "sb3_vic/Walker-Torque-v0"}))
    with pytest.raises(SystemExit, match="unknown env id 'sb3_vic/Walker-Torque-v0'"):
        export_main([str(mismatched)])
    assert not (mismatched / "export").exists() and not (empty / "export").exists()
