"""A robot defined outside the package: a one-joint lever pressing on a scale (tests only).

Its hinge sits 0.3 m up and its 0.3 m, 0.5 kg lever comes to rest on a scale whose top is 0.15 m up.
Resting under its own weight it presses with about 2.4 N (measured by :func:`resting_force`); a target
force above that needs the motor to push.
"""

from __future__ import annotations

from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pybullet as p
from gymnasium import spaces

from sb3_vic.envs import ImpedanceEnv

LEVER = 0.3  # m
TARGET_FORCE = 2.0  # N, the default target


class LeverEnv(ImpedanceEnv):
    """A 0.3 m lever on a hinge 0.3 m up; its tip should press on a scale with ``target_force`` N.

    Observation (3,): hinge angle (rad), angular velocity (rad/s), scale force (N). Reward per env step:
    ``-min(|F - F*| / F*, 2)``; a 1 s episode has 50 steps.

    Args:
        target_force: N, > 0.
        start_range: the hinge angle at reset, drawn uniformly from this range (rad; 0 is horizontal,
            positive angles point the lever down onto the scale).
    """

    joint_names = ("hinge",)
    damping_ratio = 0.2
    nominal_posture = (0.35,)
    control_defaults = {"Torque": {}, "FixedGain": {"kp": 5.0}, "VariableGain": {"kp_range": (1.0, 20.0)},
                        "Tracking": {"k": 1.0}}
    solved_criteria = {"force_error": ("<", 0.5)}

    def __init__(self, target_force: float = TARGET_FORCE, start_range: tuple[float, float] = (-0.5, 0.0),
                 render_mode: str | None = None) -> None:
        self.target_force = float(target_force)
        self.start_range = tuple(start_range)
        super().__init__(q_low=np.array([-1.0]), q_high=np.array([1.0]), tau_max=5.0, max_joint_velocity=None,
                         physics_dt=0.002, decimation=10, episode_duration=1.0, render_mode=render_mode)
        self.observation_space = spaces.Box(-np.inf, np.inf, (3,), dtype=np.float32)

    def _build_world(self):
        cid = self._client
        lever = p.createCollisionShape(p.GEOM_BOX, halfExtents=(LEVER / 2, 0.02, 0.02),
                                       collisionFramePosition=(LEVER / 2, 0, 0), physicsClientId=cid)
        robot = p.createMultiBody(0.0, -1, basePosition=(0, 0, 0.3), linkMasses=[0.5],
                                  linkCollisionShapeIndices=[lever], linkVisualShapeIndices=[-1],
                                  linkPositions=[(0, 0, 0)], linkOrientations=[(0, 0, 0, 1)],
                                  linkInertialFramePositions=[(LEVER / 2, 0, 0)],
                                  linkInertialFrameOrientations=[(0, 0, 0, 1)], linkParentIndices=[0],
                                  linkJointTypes=[p.JOINT_REVOLUTE], linkJointAxis=[(0, 1, 0)], physicsClientId=cid)
        scale = p.createCollisionShape(p.GEOM_BOX, halfExtents=(0.1, 0.1, 0.05), physicsClientId=cid)
        self._scale = p.createMultiBody(0.0, scale, basePosition=(0.25, 0, 0.1), physicsClientId=cid)
        self._force = 0.0
        return robot, [0]

    def _reset_world(self):
        p.resetJointState(self.robot, 0, self.np_random.uniform(*self.start_range), 0.0, physicsClientId=self._client)

    def _read_state(self):
        super()._read_state()
        self._force = sum(c[9] for c in p.getContactPoints(self.robot, self._scale, physicsClientId=self._client))

    def _observe(self):
        return np.array([*self._q, *self._dq, self._force], dtype=np.float32)

    def _reward_terms(self):
        return {"force": -min(abs(self._force - self.target_force) / self.target_force, 2.0)}

    def _step_info(self):
        return {"scale_force": self._force, "target_force": self.target_force}

    @classmethod
    def episode_metrics(cls, infos, dt):
        return {"force_error": float(np.mean([abs(i["scale_force"] - i["target_force"]) for i in infos]))}

    @classmethod
    def episode_figures(cls, episodes: dict[str, list[dict[str, Any]]], dt):
        fig, ax = plt.subplots()
        for name, infos in episodes.items():
            ax.plot(np.arange(len(infos)) * dt, [i["scale_force"] for i in infos], label=name)
        return {"scale_force.png": fig}


def resting_force(seconds: float = 1.0) -> float:
    """The scale's force (N) under the lever resting on it with no motor torque, after ``seconds``."""
    env = LeverEnv(start_range=(0.4, 0.4))
    env.reset(seed=0)
    zero = {"q_des": np.zeros(1), "kp": np.zeros(1), "kd": np.zeros(1), "tau_ff": np.zeros(1)}
    for _ in range(int(round(seconds / env.dt))):
        info = env.step(zero)[4]
    env.close()
    return float(info["scale_force"])
