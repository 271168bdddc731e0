"""Deterministic rollouts of a trained model, the hopper's gait metrics and the arm's circle metrics."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.base_class import BaseAlgorithm

from sb3_vic.envs.hopper import BODY_WEIGHT, STRETCHED_HEIGHT

#: a flight phase shorter than this (s) is a bounce, not a hop
MIN_FLIGHT_TIME = 0.1


def rollout(model: BaseAlgorithm, env_id: str, seed: int, env_kwargs: dict[str, Any] | None = None
            ) -> tuple[float, list[dict[str, Any]], float]:
    """One deterministic episode: its return, each step's ``info`` and the env step ``dt`` (s)."""
    env = gym.make(env_id, **(env_kwargs or {}))
    obs, _ = env.reset(seed=seed)
    episode_return, infos, done = 0.0, [], False
    while not done:
        action, _ = model.predict(obs, deterministic=True)
        obs, reward, terminated, truncated, info = env.step(action)
        episode_return += float(reward)
        infos.append(info)
        done = terminated or truncated
    dt = env.unwrapped.dt
    env.close()
    return episode_return, infos, dt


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
    """Mean circle error (m), mean |force error| in contact (N) and the fraction of steps out of contact."""
    contact = np.array([info["in_contact"] for info in infos])
    forces = np.array([info["ee_force"] for info in infos])
    return {
        "circle_error": float(np.mean([info["circle_error"] for info in infos])),
        "force_error": float(np.mean(np.abs(forces[contact] - target_force))) if contact.any() else float("nan"),
        "out_of_contact": float(1.0 - contact.mean()),
    }
