"""The paper's trajectory-tracking reward (section IV)."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.env_util import unwrap_wrapper

from sb3_vic.commands import is_task_space
from sb3_vic.wrappers.control import ImpedanceAction


class TrajectoryTrackingReward(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """Adds ``r_tt = -k * ||q_des^t - q^{t+1}||^2`` to the reward.

    ``q_des^t`` is the desired position commanded at env step ``t`` and ``q^{t+1}`` the joint
    position reached at the end of that step (rad). The term is zero when the target is
    reached and does not penalise motion. It is reported as ``info["reward_terms"]["tracking"]``.
    Under a Cartesian parametrisation it is ``-k * ||x_des^t - x^{t+1}||^2`` on the commanded task axes
    (m or rad).

    Args:
        env: an env with desired positions (:class:`FixedGainPD`, :class:`VariableGainPD` or a Cartesian one).
        k: weight, per rad^2 (per m^2 in task space), >= 0.

    Example:
        >>> from sb3_vic.envs import HopperEnv
        >>> from sb3_vic.wrappers import VariableGainPD
        >>> env = TrajectoryTrackingReward(VariableGainPD(HopperEnv(), kp_range=(0.5, 10.0)), k=1.0)
    """

    def __init__(self, env: gym.Env, k: float) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, k=k)
        gym.Wrapper.__init__(self, env)
        control = unwrap_wrapper(env, ImpedanceAction)
        if control is None or not control.has_position_targets:
            name = "no parametrisation" if control is None else type(control).__name__
            raise TypeError(f"TrajectoryTrackingReward needs desired positions (FixedGainPD, VariableGainPD or a "
                            f"Cartesian parametrisation), but the env has {name}")
        if not np.isfinite(k) or k < 0:
            raise ValueError(f"k must be a finite number >= 0, got {k!r}")
        self.k = float(k)

    def step(self, action: Any):
        obs, reward, terminated, truncated, info = self.env.step(action)
        if info["diverged"]:
            tracking = 0.0
        elif is_task_space(info):
            axes = info["commanded_axes"]
            tracking = -self.k * float(np.sum((info["x_des"][axes] - info["x"][axes]) ** 2))
        else:
            tracking = -self.k * float(np.sum((info["q_des"] - info["q"]) ** 2))
        info["reward_terms"]["tracking"] = tracking
        return obs, float(reward) + tracking, terminated, truncated, info

