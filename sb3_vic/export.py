"""Export a trained policy with its impedance map: ``python -m sb3_vic.export RUN_DIR``.

Writes to ``RUN_DIR/export/`` (or ``--out``):

- ``policy.pt`` (TorchScript) and ``policy.onnx``: ``(obs, q) -> (q_des, kp, kd, tau_ff)``.
  Each holds the observation normalisation (if the run used ``normalize``), the deterministic
  actor and the parametrisation's map onto the joint-impedance command, in SI units (rad,
  Nm/rad, Nm s/rad, Nm). ``obs`` is the env's raw observation, shape ``(batch, obs_dim)``
  float32; ``q`` the base of the target map, shape ``(batch, n_joints)`` float64: the measured
  joint positions for ``"relative"``, the previous step's ``q_des`` (the measured positions at
  the first step) for ``"incremental"``; the other maps ignore it. The outputs are float64,
  shape ``(batch, n_joints)``. A run with an ``action_filter`` (the hopper's default) exports
  ``(obs, q, action_prev) -> (q_des, kp, kd, tau_ff, action)``: the filter's state is the caller's,
  ``action`` fed back as the next step's ``action_prev`` (NaN at an episode's first step). Where the
  run observed the filter's state (``observe_filter``), ``obs`` is still the robot's observation: the
  files append ``action_prev`` (zeros at the first step) to it, as the env does.
- ``policy.json``: the env id, joint order, units, decimation, physics and policy rates, the
  parametrisation with its gains or gain ranges, the target map, the action filter's alpha (1: none),
  and the files' inputs and outputs.

The robot runs ``tau = kp (q_des - q) - kd dq + tau_ff`` at its physics rate, holding the
command for ``decimation`` physics steps. A Cartesian parametrisation's files output the task-space
command instead, ``(obs, x) -> (x_des, kx, dx)`` (one entry per task axis, held axes included), with ``x``
the measured task coordinates (``"relative"``) or the previous ``x_des`` (``"incremental"``); its
``policy.json`` states the task frame, the law and its form (:mod:`sb3_vic.envs.task_space`).

Every file is written atomically. A model trained on SBX (JAX) exports through :class:`JaxActor`, its actor rebuilt in
PyTorch from its parameters.
"""

from __future__ import annotations

import argparse
import json
import pickle
import sys
import warnings
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3 import TD3
from stable_baselines3.common.env_util import unwrap_wrapper
from torch import nn

from sb3_vic import runs
from sb3_vic.algos import algo_class
from sb3_vic.config import ConfigError
from sb3_vic.registration import resolve_env_id, variant_of
from sb3_vic.wrappers import CartesianTargets
from sb3_vic.wrappers.control import ImpedanceAction

OUTPUTS = ("q_des", "kp", "kd", "tau_ff")
CARTESIAN_OUTPUTS = ("x_des", "kx", "dx")
FILES = ("policy.pt", "policy.onnx", "policy.json")
#: what the files' ``q`` input is, per target map (the others ignore it)
BASE_OF_MAP = {"relative": "measured joint positions, rad",
               "incremental": "the previous step's q_des output (the measured joint positions at the first step), rad"}


class ImpedancePolicy(nn.Module):
    """Observation normalisation, a deterministic actor and the parametrisation's map, as one module:
    ``(obs, base) -> command``. The map is the wrapper's own (``control.command_map``, :mod:`sb3_vic.wrappers.maps`),
    run on float64 tensors: the joint command ``(q_des, kp, kd, tau_ff)`` of the measured joint positions (or the
    previous ``q_des``), or the task-space command ``(x_des, kx, dx)`` of the measured task coordinates.

    Args:
        actor: maps a normalised float32 observation batch to actions in ``[-1, 1]``.
        control: the env's parametrisation wrapper.
        obs_mean: VecNormalize's running mean, or None for no normalisation.
        obs_var: VecNormalize's running variance, or None.
        clip_obs: VecNormalize's clip.
        epsilon: VecNormalize's epsilon.
    """

    def __init__(self, actor: nn.Module, control: ImpedanceAction, obs_mean: np.ndarray | None = None,
                 obs_var: np.ndarray | None = None, clip_obs: float = 10.0, epsilon: float = 1e-8) -> None:
        super().__init__()
        self.actor = actor
        self.normalize = obs_mean is not None
        dims = control.observation_space.shape[0]
        mean, std = (obs_mean, np.sqrt(obs_var + epsilon)) if self.normalize else (np.zeros(dims), np.ones(dims))
        self.register_buffer("obs_mean", torch.as_tensor(mean, dtype=torch.float64))
        self.register_buffer("obs_std", torch.as_tensor(std, dtype=torch.float64))
        self.clip_obs = float(clip_obs)
        self.map = control.command_map.to_torch()

    def forward(self, obs: torch.Tensor, base: torch.Tensor) -> tuple[torch.Tensor, ...]:
        return self.command(self.act(obs), base)

    def act(self, obs: torch.Tensor) -> torch.Tensor:
        """The deterministic action in ``[-1, 1]``, float64 ``(batch, action_dim)``, of a raw observation batch."""
        x = obs.to(torch.float64)
        if self.normalize:
            x = torch.clamp((x - self.obs_mean) / self.obs_std, -self.clip_obs, self.clip_obs)
        a = self.actor(x.to(torch.float32))
        a = -1.0 + 0.5 * (a + 1.0) * 2.0  # SB3's unscale_action onto the [-1, 1] box, in float32 as SB3 does it
        return torch.clamp(a.to(torch.float64), -1.0, 1.0)

    def command(self, a: torch.Tensor, base: torch.Tensor) -> tuple[torch.Tensor, ...]:
        """The command of an action batch ``a`` in ``[-1, 1]`` and the map's base (``q``, or every task axis' ``x``)."""
        return self.map.command(a, self.map.base_of(base))


class FilteredImpedancePolicy(nn.Module):
    """An :class:`ImpedancePolicy` behind the run's action filter, whose state the caller keeps.

    ``(obs, q, action_prev) -> (q_des, kp, kd, tau_ff, action)``: ``action = action_prev + alpha
    (a - action_prev)`` of the policy's action ``a``, or ``a`` itself where ``action_prev`` is NaN
    (an episode's first step); feed ``action`` back as the next step's ``action_prev``. With
    ``observed``, the policy sees ``obs`` with ``action_prev`` appended (zeros where NaN), float32.
    """

    def __init__(self, policy: ImpedancePolicy, alpha: float, observed: bool = False) -> None:
        super().__init__()
        self.policy = policy
        self.alpha = float(alpha)
        self.observed = observed

    def forward(self, obs: torch.Tensor, q: torch.Tensor, action_prev: torch.Tensor) -> tuple[torch.Tensor, ...]:
        if self.observed:
            obs = torch.cat([obs.to(torch.float32), torch.nan_to_num(action_prev, nan=0.0).to(torch.float32)], dim=1)
        a = self.policy.act(obs)
        a = torch.where(torch.isnan(action_prev), a, action_prev + self.alpha * (a - action_prev))
        return (*self.policy.command(a, q), a)


class DeterministicActor(nn.Module):
    """SB3's actor in eval mode, returning its deterministic action (TD3, DDPG: the actor's output;
    SAC, TQC, CrossQ: the squashed mean)."""

    def __init__(self, model: Any) -> None:
        super().__init__()
        model.policy.set_training_mode(False)
        self.net = model.actor
        self.stochastic = not isinstance(model, TD3)  # DDPG is a TD3

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(obs, deterministic=True) if self.stochastic else self.net(obs)


class JaxActor(nn.Module):
    """SBX's actor rebuilt in PyTorch from the model's parameters, the same layers in float32: its dense layers with
    ReLU, then tanh of the action layer (TD3, DDPG) or of the mean head (SAC, whose deterministic action is the
    squashed mean), so that a run trained on SBX exports as one trained on SB3 does. ConfigError for an actor of
    another shape (another activation, layer norm, dropout or learner)."""

    def __init__(self, model: Any) -> None:
        super().__init__()
        actor = model.policy.actor
        heads = {"Actor": 1, "SquashedGaussianActor": 2}.get(type(actor).__name__)
        params = model.policy.actor_state.params["params"]
        hidden = len(actor.net_arch)
        probe = np.array([-2.0, -0.5, 0.0, 0.5, 2.0], dtype=np.float32)  # a loaded model's relu is another object
        relu = np.allclose(np.asarray(actor.activation_fn(probe)), np.maximum(probe, 0.0))
        if heads is None or not relu or set(params) != {f"Dense_{i}" for i in range(hidden + heads)}:
            raise ConfigError(f"export reads SBX actors of dense ReLU layers (TD3, DDPG, SAC), not this "
                              f"{type(actor).__name__} with layers {sorted(params)}: train with --backend sb3")
        layers: list[nn.Module] = []
        for i in range(hidden + 1):  # the hidden layers, then the action layer or the mean head (created first)
            kernel, bias = (np.array(params[f"Dense_{i}"][key], dtype=np.float32) for key in ("kernel", "bias"))
            linear = nn.Linear(*kernel.shape)
            with torch.no_grad():
                linear.weight.copy_(torch.from_numpy(kernel.T.copy()))
                linear.bias.copy_(torch.from_numpy(bias))
            layers += [linear, nn.ReLU() if i < hidden else nn.Tanh()]
        self.net = nn.Sequential(*layers)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(obs)


def load_run(run_dir: Path, model_name: str) -> tuple[dict[str, Any], Any, gym.Env, Any]:
    """The run's config, its model, an env of its id (closed by the caller) and its VecNormalize statistics."""
    model_path = run_dir / model_name
    if not model_path.is_file():
        raise ConfigError(f"no model {model_name} in {run_dir} (a run folder of sb3_vic.train holds "
                          "final_model.zip and best_model.zip)")
    config = runs.read_run_config(run_dir)
    env_id = resolve_env_id(config["env_id"])
    backend = config.get("backend", "sb3")
    model = algo_class(config["algo"], backend).load(model_path, **({"device": "cpu"} if backend == "sb3" else {}))
    env = gym.make(env_id, **runs.env_kwargs_of(config))
    if model.action_space.shape != env.action_space.shape:
        env.close()
        raise ConfigError(f"{model_path} acts with {model.action_space.shape[0]} numbers, but its run's "
                          f"{env_id} takes {env.action_space.shape[0]}: the model is not of that parametrisation")
    stats = None
    if (run_dir / "vecnormalize.pkl").is_file():
        with open(run_dir / "vecnormalize.pkl", "rb") as file:
            stats = pickle.load(file)  # SB3's VecNormalize, saved without its env
    return config, model, env, stats


def build_policy(model: Any, env: gym.Env, stats: Any = None) -> ImpedancePolicy | FilteredImpedancePolicy:
    """The exportable module of ``model`` on ``env`` (its parametrisation's map and action filter) with
    ``stats`` (VecNormalize)."""
    control = unwrap_wrapper(env, ImpedanceAction)
    normalization = () if stats is None else (stats.obs_rms.mean, stats.obs_rms.var, stats.clip_obs, stats.epsilon)
    sbx = type(model).__module__.split(".")[0] == "sbx"
    actor = JaxActor(model) if sbx else DeterministicActor(model)
    policy = ImpedancePolicy(actor, control, *normalization)
    if control.action_filter < 1.0:
        return FilteredImpedancePolicy(policy, control.action_filter, control.observe_filter).eval()
    return policy.eval()


def robot_observation_width(env: gym.Env) -> int:
    """The width of the files' ``obs`` input: the observation under the parametrisation, without the
    filter's state that ``observe_filter`` appends."""
    return unwrap_wrapper(env, ImpedanceAction).env.observation_space.shape[0]


def files_io(env: gym.Env, base: tuple[str, int, str], output_names: tuple[str, ...]
             ) -> tuple[dict[str, str], dict[str, str]]:
    """``policy.json``'s inputs and outputs: ``obs``, the map's base (name, width, what it is), the command's
    entries, and the action filter's state where the run filtered its actions."""
    control = unwrap_wrapper(env, ImpedanceAction)
    name, width, meaning = base
    robot_obs = ("the robot's raw observation, without the filter's state (the files append action_prev)"
                 if control.observe_filter else "the env's raw observation")
    inputs = {"obs": f"float32 (batch, {robot_observation_width(env)}): {robot_obs}",
              name: f"float64 (batch, {width}): {meaning}"}
    outputs = {output: f"float64 (batch, {width})" for output in output_names}
    if control.action_filter < 1.0:
        actions = control.action_space.shape[0]
        inputs["action_prev"] = (f"float64 (batch, {actions}): the previous step's action output, NaN at an "
                                 "episode's first step (whose action passes unfiltered)")
        outputs["action"] = f"float64 (batch, {actions}): the filtered action in [-1, 1], the next action_prev"
    return inputs, outputs


def description(config: dict[str, Any], env: gym.Env, normalized: bool) -> dict[str, Any]:
    """``policy.json``: what a robot-side loop needs to run the exported files."""
    robot, control = env.unwrapped, unwrap_wrapper(env, ImpedanceAction)
    task, parametrisation, tracking = variant_of(config["env_id"])
    command_map = control.command_map
    if command_map.family == "task":
        return cartesian_description(config, env, normalized)
    targets = command_map.targets
    target_map = None if targets is None else targets.name
    inputs, outputs = files_io(env, ("q", robot.n_joints, BASE_OF_MAP.get(target_map, "ignored (any values)")),
                               OUTPUTS)
    return {
        "env_id": config["env_id"], "env_kwargs": config.get("env_kwargs", {}), "algo": config["algo"],
        "task": task, "parametrisation": parametrisation, "tracking_reward": tracking,
        "joint_names": list(robot.joint_names),
        "units": {"q_des": "rad", "kp": "Nm/rad", "kd": "Nm s/rad", "tau_ff": "Nm", "q": "rad"},
        "physics_dt_s": robot.physics_dt, "physics_rate_hz": 1.0 / robot.physics_dt, "decimation": robot.decimation,
        "policy_rate_hz": 1.0 / robot.dt, "tau_max_nm": robot.tau_max.tolist(),
        "joint_limits_rad": [robot.q_low.tolist(), robot.q_high.tolist()],
        "target_map": target_map, "target_span_rad": None if targets is None else targets.span.tolist(),
        "gains": command_map.gains_description(), "observation_normalization_included": normalized,
        "action_filter_alpha": control.action_filter, "observe_filter": control.observe_filter,
        "inputs": inputs, "outputs": outputs,
        "law": "tau = clip(kp (q_des - q) - kd dq + tau_ff, -tau_max, tau_max), at physics_rate_hz, the command "
               "held for decimation physics steps",
    }


def cartesian_description(config: dict[str, Any], env: gym.Env, normalized: bool) -> dict[str, Any]:
    """``policy.json`` of a Cartesian parametrisation: the task frame, the law and its form, the gains."""
    robot, control = env.unwrapped, unwrap_wrapper(env, CartesianTargets)
    task, parametrisation, tracking = variant_of(config["env_id"])
    axes = [robot.task_axes[i] for i in control.axes]
    n_task = len(robot.task_axes)
    base = {"relative": "the measured task coordinates", "incremental": "the previous step's x_des output (the "
            "measured task coordinates at the first step)"}.get(control.target_map, "ignored (any values)")
    inputs, outputs = files_io(env, ("x", n_task, base), CARTESIAN_OUTPUTS)
    law = robot.task_law
    plain = law.form == "plain"
    return {
        "env_id": config["env_id"], "env_kwargs": config.get("env_kwargs", {}), "algo": config["algo"],
        "task": task, "parametrisation": parametrisation, "tracking_reward": tracking,
        "joint_names": list(robot.joint_names), "task_axes": list(robot.task_axes), "commanded_axes": axes,
        "task_frame": robot.task_frame,
        "units": {"x_des": "m (rad on orientation axes)", "kx": "N/m, Nm/rad" if plain else "1/s^2",
                  "dx": "N s/m, Nm s/rad" if plain else "1/s", "x": "m (rad on orientation axes)"},
        "form": law.form,
        "law": ("F = kx (x_des - x) - dx J dq; tau = clip(J^T " + ("F" if plain else "Lambda F")
                + " + N (nullspace_kp (q_nominal - q) - nullspace_kd dq) + gravity(q), -tau_max, tau_max) at "
                "physics_rate_hz with J PyBullet's Jacobian of the task point; " + (
                    "N = I - J^T (J J^T + singular_damping^2 I)^-1 J" if plain else
                    "Lambda = (J M^-1 J^T + singular_damping I)^-1, N = I - J^T Lambda J M^-1")
                + "; orientation errors are the rotation vector of R_des R^T; where max_joint_velocity_rad_s is set, "
                "a joint driven the way it moves gets at most tau_max (1 - |dq| / max_joint_velocity_rad_s)"),
        "max_joint_velocity_rad_s": robot.max_joint_velocity,
        "nullspace_kp": law.nullspace_kp.tolist(), "nullspace_kd": law.nullspace_kd.tolist(),
        "singular_damping": law.singular_damping, "q_nominal_rad": list(robot.nominal_posture),
        "physics_dt_s": robot.physics_dt, "physics_rate_hz": 1.0 / robot.physics_dt, "decimation": robot.decimation,
        "policy_rate_hz": 1.0 / robot.dt, "tau_max_nm": robot.tau_max.tolist(),
        "target_map": control.target_map, "target_span": control.target_span.tolist(),
        "task_workspace": [control.x_low.tolist(), control.x_high.tolist()],
        "held_axes": [robot.task_axes[i] for i in control.held], "held_kx": control.held_kx.tolist(),
        "x_nominal": control.x_nominal.tolist(), "gains": control.command_map.gains_description(),
        "damping_ratio": control.damping.tolist(),
        "dx": "damping_ratio * sqrt(kx)", "observation_normalization_included": normalized,
        "action_filter_alpha": control.action_filter, "observe_filter": control.observe_filter,
        "inputs": inputs, "outputs": outputs,
    }


def export(run_dir: Path, out: Path | None = None, model_name: str = "final_model.zip") -> Path:
    """Write ``policy.pt``, ``policy.onnx`` and ``policy.json`` of ``run_dir``'s model to ``out``; return ``out``."""
    config, model, env, stats = load_run(run_dir, model_name)
    try:
        policy = build_policy(model, env, stats)
        out = out or run_dir / "export"
        out.mkdir(parents=True, exist_ok=True)
        about = {"model": model_name, **description(config, env, stats is not None)}
        inputs = {"obs": torch.zeros(1, robot_observation_width(env), dtype=torch.float32),
                  "q": torch.zeros(1, env.unwrapped.n_joints, dtype=torch.float64),
                  "x": torch.zeros(1, len(env.unwrapped.task_axes), dtype=torch.float64),
                  "action_prev": torch.zeros(1, env.action_space.shape[0], dtype=torch.float64)}
        inputs = {name: inputs[name] for name in about["inputs"]}
        example = tuple(inputs.values())
        with warnings.catch_warnings():  # torch 2.13 deprecates TorchScript, and ONNX export through it
            warnings.simplefilter("ignore", DeprecationWarning)
            with torch.no_grad():
                scripted = torch.jit.freeze(torch.jit.trace(policy, example, check_trace=False))
            runs.atomic_save(out / "policy.pt", lambda path: torch.jit.save(scripted, str(path)))
            runs.atomic_save(out / "policy.onnx", lambda path: torch.onnx.export(
                policy, example, str(path), opset_version=17, dynamo=False, input_names=list(inputs),
                output_names=list(about["outputs"]),
                dynamic_axes={name: {0: "batch"} for name in (*inputs, *about["outputs"])}))
        runs.atomic_write_text(out / "policy.json", json.dumps(about, indent=2) + "\n")
    finally:
        env.close()
    return out


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m sb3_vic.export", description=__doc__.split("\n")[0])
    parser.add_argument("run_dir", type=Path, help="a run folder of sb3_vic.train")
    parser.add_argument("--model", default="final_model.zip", help="the model file in it (default final_model.zip)")
    parser.add_argument("--out", type=Path, help="output folder (default RUN_DIR/export)")
    args = parser.parse_args(argv)
    try:
        out = export(args.run_dir, args.out, args.model)
    except (ConfigError, ValueError) as error:
        sys.exit(f"sb3_vic.export: error: {error}")
    print(f"wrote {', '.join(FILES)} to {out}")


if __name__ == "__main__":
    main()
