"""Deterministic rollouts of a trained model and what they measure: returns, hops, circle and force errors."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.vec_env import VecNormalize

from sb3_vic.envs import HopperEnv, KukaCircleEnv
from sb3_vic.envs.hopper import BODY_WEIGHT, STRETCHED_HEIGHT

#: a flight phase shorter than this (s) is a bounce, not a hop
MIN_FLIGHT_TIME = 0.1


@dataclass
class Episode:
    """One rollout: its seed, return, every step's ``info``, the env step (s) and any frames."""

    seed: int
    episode_return: float
    infos: list[dict[str, Any]]
    dt: float
    robot: str  # "hopper" or "arm"
    target_force: float | None = None  # N, the arm's
    frames: list[np.ndarray] = field(default_factory=list)


def rollout(model: BaseAlgorithm, env_id: str, seed: int, env_kwargs: dict[str, Any] | None = None,
            normalizer: VecNormalize | None = None, render: bool = False) -> Episode:
    """One deterministic episode of ``model`` (observations normalised by ``normalizer`` if given)."""
    env = gym.make(env_id, render_mode="rgb_array" if render else None, **(env_kwargs or {}))
    obs, _ = env.reset(seed=seed)
    robot = env.unwrapped
    episode = Episode(seed, 0.0, [], robot.dt, "hopper" if isinstance(robot, HopperEnv) else "arm",
                      robot.target_force if isinstance(robot, KukaCircleEnv) else None)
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
    """The return, each reward term's sum (``term/<name>``) and the robot's own metrics."""
    metrics = {"return": episode.episode_return}
    for name in episode.infos[0]["reward_terms"]:
        metrics[f"term/{name}"] = float(sum(info["reward_terms"][name] for info in episode.infos))
    if episode.robot == "hopper":
        metrics.update(hop_metrics(episode.infos, episode.dt))
    else:
        metrics.update(circle_metrics(episode.infos, episode.target_force))
    return metrics


def hop_metrics(infos: list[dict[str, Any]], dt: float) -> dict[str, float]:
    """Hops of one hopper episode.

    A hop is a flight phase (no robot-ground contact) of at least ``MIN_FLIGHT_TIME``;
    its jump height is the base's apex over the current ground minus the stretched
    standing height 0.345 m (the foot clearance had the leg been straight).

    Returns ``hops`` (count), ``jump_height_mean`` and ``jump_height_max`` (m, 0 without
    hops) and ``peak_force_bw``, the episode's peak ground force in body weights.
    """
    heights, flight = [], []
    for info in infos + [{"in_contact": True}]:
        if not info["in_contact"]:
            flight.append(info["base_height"])
        elif flight:
            if len(flight) * dt >= MIN_FLIGHT_TIME:
                heights.append(max(flight) - STRETCHED_HEIGHT)
            flight = []
    return {
        "hops": float(len(heights)),
        "jump_height_mean": float(np.mean(heights)) if heights else 0.0,
        "jump_height_max": float(np.max(heights)) if heights else 0.0,
        "peak_force_bw": max(info["contact_force"] for info in infos) / BODY_WEIGHT,
    }


def circle_metrics(infos: list[dict[str, Any]], target_force: float) -> dict[str, float]:
    """Mean circle error (m), mean |force error| in contact (N; NaN if never in contact), fraction out of contact."""
    contact = np.array([info["in_contact"] for info in infos])
    forces = np.array([info["ee_force"] for info in infos])
    return {
        "circle_error": float(np.mean([info["circle_error"] for info in infos])),
        "force_error": float(np.mean(np.abs(forces[contact] - target_force))) if contact.any() else float("nan"),
        "out_of_contact": float(1.0 - contact.mean()),
    }
