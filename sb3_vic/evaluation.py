"""Deterministic rollouts of a trained model and what they measure: the return, each term and the robot's metrics."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from sb3_vic import runs
from sb3_vic.algos import algo_class
from sb3_vic.config import ConfigError
from sb3_vic.envs import ImpedanceEnv
from sb3_vic.plots import command_series
from sb3_vic.registration import kwargs_for_another_task, resolve_env_id, robot_class, variant_of


@dataclass
class Episode:
    """One rollout: its seed, return, every step's ``info``, the env step (s), the robot class and any frames."""

    seed: int
    episode_return: float
    infos: list[dict[str, Any]]
    dt: float
    robot: type[ImpedanceEnv]
    frames: list[np.ndarray] = field(default_factory=list)


def rollout(model: BaseAlgorithm, env_id: str, seed: int, env_kwargs: dict[str, Any] | None = None,
            normalizer: VecNormalize | None = None, render: bool = False) -> Episode:
    """One deterministic episode of ``model`` (observations normalised by ``normalizer`` if given)."""
    env = gym.make(env_id, render_mode="rgb_array" if render else None, **(env_kwargs or {}))
    obs, _ = env.reset(seed=seed)
    episode = Episode(seed, 0.0, [], env.unwrapped.dt, type(env.unwrapped))
    done = False
    while not done:
        if render:
            episode.frames.append(env.render())
        policy_obs = normalizer.normalize_obs(obs) if normalizer is not None else obs
        action, _ = model.predict(policy_obs, deterministic=True)
        obs, reward, terminated, truncated, info = env.step(action)
        episode.episode_return += float(reward)
        episode.infos.append(info)
        done = terminated or truncated
    env.close()
    return episode


def episode_metrics(episode: Episode) -> dict[str, float]:
    """The return, each reward term's sum (``term/<name>``), the robot's own metrics, ``solved`` (0 or 1),
    the command's chatter (:func:`command_chatter`) and how well the joints follow the targets
    (:func:`tracking_error`)."""
    metrics = {"return": episode.episode_return}
    for name in episode.infos[0]["reward_terms"]:
        metrics[f"term/{name}"] = float(sum(info["reward_terms"][name] for info in episode.infos))
    robot_metrics = episode.robot.episode_metrics(episode.infos, episode.dt)
    return {**metrics, **robot_metrics, "solved": float(episode.robot.solved(robot_metrics)),
            **command_chatter(episode.infos), "tracking_error": tracking_error(episode.infos)}


def command_chatter(infos: list[dict[str, Any]]) -> dict[str, float]:
    """How much the command jumps between consecutive env steps, averaged over steps and joints:

    - ``gain_chatter``: mean ``|Kp_t - Kp_{t-1}|`` over the episode's mean ``Kp`` (1 is a change as
      large as the gain itself at every step; 0 for constant gains and for torque control);
    - ``target_chatter``: mean ``|q_des_t - q_des_{t-1}|``, rad per env step.

    For a task-space command, the same of ``kx`` and ``x_des`` on the commanded axes (m per env step).
    """
    q_des, kp = command_series(infos, measured=False)
    if len(infos) < 2:
        return {"gain_chatter": 0.0, "target_chatter": 0.0}
    mean_kp = kp.mean()
    return {"gain_chatter": float(np.abs(np.diff(kp, axis=0)).mean() / mean_kp) if mean_kp > 0 else 0.0,
            "target_chatter": float(np.abs(np.diff(q_des, axis=0)).mean())}


def tracking_error(infos: list[dict[str, Any]]) -> float:
    """RMS over env steps and joints of ``q_des^t - q^{t+1}``, rad: the distance the tracking reward
    penalises (``r_tt = -k ||q_des^t - q^{t+1}||^2``; Fig. 5 plots the two). NaN under torque control
    (zero gains everywhere), which sets no targets. For a task-space command, ``x_des^t - x^{t+1}`` on the
    commanded axes (m)."""
    q_des, kp, q = command_series(infos)
    if not np.any(kp > 0):
        return float("nan")
    return float(np.sqrt(np.mean((q_des - q) ** 2)))


def load_policy(model_path: Path, env_id: str | None, env_kwargs: dict[str, Any]
                ) -> tuple[BaseAlgorithm, str, dict[str, Any], VecNormalize | None]:
    """The model, its env id and kwargs (:func:`evaluation_kwargs`), and its VecNormalize."""
    config = run_config_of(model_path)
    env_id = evaluation_env_id(model_path, env_id, config)
    kwargs = evaluation_kwargs(config, env_id, env_kwargs)
    model = algo_class(config.get("algo", "td3"), config.get("backend", "sb3")).load(model_path, device="cpu")
    normalizer = None
    stats = model_path.parent / "vecnormalize.pkl"
    if stats.is_file():
        normalizer = VecNormalize.load(str(stats), DummyVecEnv([lambda: gym.make(env_id, **kwargs)]))
        normalizer.training = False
    return model, env_id, kwargs, normalizer


def run_config_of(model_path: Path) -> dict[str, Any]:
    """The ``config.yml`` of the run that saved ``model_path`` (:func:`sb3_vic.runs.run_folder_of`), or {}."""
    if not model_path.is_file():
        raise ConfigError(f"no model file at {model_path}")
    run_dir = runs.run_folder_of(model_path)
    return runs.read_run_config(run_dir) if run_dir else {}


def evaluation_kwargs(config: dict[str, Any], env_id: str, env_kwargs: dict[str, Any]) -> dict[str, Any]:
    """The env kwargs to evaluate a run (its ``config``) on ``env_id``: the run's, moved onto ``env_id``'s
    task where that is another task than the run's (another uncertainty: its own, not the run's), with
    ``env_kwargs`` on top."""
    recorded, env_id = runs.env_kwargs_of(config), resolve_env_id(env_id)
    if "env_id" in config and resolve_env_id(config["env_id"]) != env_id:
        recorded = kwargs_for_another_task(recorded, resolve_env_id(config["env_id"]), env_id)
    return {**recorded, **env_kwargs}


def robustness_conditions(model_path: Path, env_id: str | None,
                          env_kwargs: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """The robot's ``robustness`` conditions (env kwargs by label) for ``model_path`` on ``env_id`` (None: its
    run's) with ``env_kwargs``: across the uncertainty of the task it is evaluated on."""
    config = run_config_of(model_path)
    env_id = evaluation_env_id(model_path, env_id, config)
    return robot_class(env_id).robustness(evaluation_kwargs(config, env_id, env_kwargs))


def evaluation_env_id(model_path: Path, env_id: str | None, config: dict[str, Any]) -> str:
    """The id to evaluate ``model_path`` on: ``env_id``, checked against its run's ``config``, or the run's."""
    if env_id is None and "env_id" not in config:
        raise ConfigError(f"no config.yml beside {model_path}: pass --env")
    env_id = resolve_env_id(env_id or config["env_id"])
    if "env_id" in config:
        _check_same_robot_and_control(model_path, resolve_env_id(config["env_id"]), env_id)
    return env_id


def _check_same_robot_and_control(model_path: Path, trained_on: str, env_id: str) -> None:
    """ConfigError unless ``env_id`` has the robot and parametrisation of ``trained_on``.

    Other tasks of the same robot (another uncertainty, the tracking reward) are fine: testing a
    policy under conditions it was not trained on is the point of the paper's robustness tests.
    A policy of another parametrisation has matching shapes but means something else (torques
    read as targets), so SB3 would run it without complaint."""
    (_, control, _), (_, other_control, _) = variant_of(trained_on), variant_of(env_id)
    robot, other_robot = robot_class(trained_on), robot_class(env_id)
    if robot is not other_robot or control != other_control:
        raise ConfigError(f"{model_path} was trained on {trained_on} ({control} control of the "
                          f"{robot.__name__}); {env_id} is {other_control} control of the "
                          f"{other_robot.__name__}: pick an id with the same robot and control")


def evaluate_model(model_path: Path, env_id: str | None, env_kwargs: dict[str, Any], seeds: list[int],
                   video: bool = False) -> tuple[str, list[Episode]]:
    """The env id and the episodes of one model on ``seeds`` (frames recorded for the first if ``video``)."""
    model, env_id, kwargs, normalizer = load_policy(model_path, env_id, env_kwargs)
    episodes = [rollout(model, env_id, seed, kwargs, normalizer, render=video and i == 0)
                for i, seed in enumerate(seeds)]
    return env_id, episodes


def episodes_by_condition(model_path: Path, env_id: str | None, env_kwargs: dict[str, Any],
                          conditions: dict[str, dict[str, Any]], seeds: list[int]) -> dict[str, list[Episode]]:
    """The model's episodes on ``seeds`` under each condition (env kwargs over ``env_kwargs``), by label."""
    return {label: evaluate_model(model_path, env_id, {**env_kwargs, **overrides}, seeds)[1]
            for label, overrides in conditions.items()}


def save_episode(path: Path, episode: Episode) -> None:
    """``episode`` without its model or frames, as compressed arrays: each info key of shape (steps, ...)
    (``info/<key>``, ``reward_terms/<term>``), and its ``seed``, ``episode_return`` and ``dt`` (s): what
    the robot's metrics and figures need, a few tens of kB for an episode."""
    arrays = {"seed": episode.seed, "episode_return": episode.episode_return, "dt": episode.dt}
    for key, value in episode.infos[0].items():
        names = [f"{key}/{name}" for name in value] if isinstance(value, dict) else [f"info/{key}"]
        for name in names:
            group, _, field_name = name.partition("/")
            arrays[name] = np.array([info[field_name] if group == "info" else info[group][field_name]
                                     for info in episode.infos])
    np.savez_compressed(path, **arrays)


def load_episode(path: Path, robot: type[ImpedanceEnv]) -> Episode:
    """The :class:`Episode` :func:`save_episode` wrote, its infos rebuilt step by step (scalars as Python numbers)."""
    with np.load(path) as data:
        arrays = {name: data[name] for name in data.files}
    steps = len(next(values for name, values in arrays.items() if name.startswith("info/")))
    infos: list[dict[str, Any]] = [{} for _ in range(steps)]
    for name, values in arrays.items():
        group, _, key = name.partition("/")
        if not key:  # seed, episode_return, dt
            continue
        for info, value in zip(infos, values):
            value = value.item() if value.ndim == 0 else value
            if group == "info":
                info[key] = value
            else:
                info.setdefault(group, {})[key] = value
    return Episode(int(arrays["seed"]), float(arrays["episode_return"]), infos, float(arrays["dt"]), robot)


def summary(rows: list[dict[str, float]]) -> dict[str, float]:
    """Mean of each metric over the episodes' metrics, NaNs ignored (NaN where every episode's is NaN)."""
    means = {}
    for key in rows[0]:
        values = np.array([row[key] for row in rows], dtype=float)
        finite = values[np.isfinite(values)]
        means[key] = float(finite.mean()) if finite.size else float("nan")
    return means
