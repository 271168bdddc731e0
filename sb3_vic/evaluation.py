"""Deterministic rollouts of a trained model and what they measure: the return, each reward term and the robot's metrics."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.vec_env import VecNormalize

from sb3_vic.envs import ImpedanceEnv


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
    """The return, each reward term's sum (``term/<name>``), the robot's own metrics and ``solved`` (0 or 1)."""
    metrics = {"return": episode.episode_return}
    for name in episode.infos[0]["reward_terms"]:
        metrics[f"term/{name}"] = float(sum(info["reward_terms"][name] for info in episode.infos))
    robot_metrics = episode.robot.episode_metrics(episode.infos, episode.dt)
    return {**metrics, **robot_metrics, "solved": float(episode.robot.solved(robot_metrics))}
