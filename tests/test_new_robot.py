"""A new robot in one file: a one-joint lever pressing on a scale, defined here and nowhere in the package.

Registering it with one call gives its ids; it trains through ``sb3_vic.training`` and is
evaluated by ``sb3_vic.evaluate``, with its own metrics and figure.
"""

import json
from typing import Any

import gymnasium as gym
import matplotlib.pyplot as plt
import numpy as np
import pybullet as p
import pytest
from gymnasium import spaces
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from sb3_vic.envs import ImpedanceEnv
from sb3_vic.evaluate import main as evaluate
from sb3_vic.registration import register_robot, unregister_robot
from sb3_vic.training import TrainOptions, run_config, train

TARGET_FORCE = 2.0  # N
LEVER = 0.3  # m


class LeverEnv(ImpedanceEnv):
    """A 0.3 m lever on a hinge 0.3 m up; its tip should press on a scale with 2 N.

    Observation (3,): hinge angle (rad), angular velocity (rad/s), scale force (N).
    """

    joint_names = ("hinge",)
    damping_ratio = 0.2
    nominal_posture = (0.35,)
    control_defaults = {"Torque": {}, "FixedGain": {"kp": 5.0}, "VariableGain": {"kp_range": (1.0, 20.0)},
                        "Tracking": {"k": 1.0}}
    solved_criteria = {"force_error": ("<", 0.5)}

    def __init__(self, render_mode=None):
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
        p.resetJointState(self.robot, 0, self.np_random.uniform(-0.5, 0.0), 0.0, physicsClientId=self._client)

    def _read_state(self):
        super()._read_state()
        self._force = sum(c[9] for c in p.getContactPoints(self.robot, self._scale, physicsClientId=self._client))

    def _observe(self):
        return np.array([*self._q, *self._dq, self._force], dtype=np.float32)

    def _reward_terms(self):
        return {"force": -min(abs(self._force - TARGET_FORCE) / TARGET_FORCE, 2.0)}

    def _step_info(self):
        return {"scale_force": self._force}

    @classmethod
    def episode_metrics(cls, infos, dt):
        return {"force_error": float(np.mean([abs(i["scale_force"] - TARGET_FORCE) for i in infos]))}

    @classmethod
    def episode_figures(cls, episodes: dict[str, list[dict[str, Any]]], dt):
        fig, ax = plt.subplots()
        for name, infos in episodes.items():
            ax.plot(np.arange(len(infos)) * dt, [i["scale_force"] for i in infos], label=name)
        return {"scale_force.png": fig}


@pytest.fixture
def lever_ids():
    ids = register_robot("Lever", LeverEnv)
    yield ids
    unregister_robot("Lever")


def test_one_call_registers_the_three_parametrisations_and_the_tracking_ids(lever_ids):
    assert lever_ids == ["sb3_vic/Lever-Torque-v0", "sb3_vic/Lever-FixedGain-v0", "sb3_vic/Lever-FixedGain-Tracking-v0",
                         "sb3_vic/Lever-VariableGain-v0", "sb3_vic/Lever-VariableGain-Tracking-v0"]
    env = gym.make("sb3_vic/Lever-VariableGain-Tracking-v0")
    env.reset(seed=0)
    info = env.step(np.zeros(2))[4]
    assert env.action_space.shape == (2,) and set(info["reward_terms"]) == {"force", "tracking"}
    np.testing.assert_allclose(info["kd"], 0.2 * np.sqrt(info["kp"]))  # the robot's damping ratio
    nominal = gym.make("sb3_vic/Lever-FixedGain-v0", target_map="nominal", target_span=0.3)
    nominal.reset(seed=0)
    np.testing.assert_allclose(nominal.step(np.zeros(1))[4]["q_des"], [0.35])  # the robot's nominal posture


def test_it_trains_and_is_evaluated_with_its_own_metrics_and_figures(lever_ids, tmp_path):
    conf = tmp_path / "lever.yml"
    conf.write_text("".join(f"{i}:\n  n_timesteps: 300\n  learning_starts: 100\n  batch_size: 32\n"
                            f"  policy_kwargs: 'dict(net_arch=[16, 16])'\n" for i in lever_ids))
    run = tmp_path / "run"
    config = run_config("td3", "Lever-VariableGain-v0", seed=0, conf_file=conf)
    assert train(config, run, TrainOptions(eval_freq=150, eval_episodes=1, progress_bar=False))
    events = EventAccumulator(str(next(run.glob("events.out.tfevents.*"))))
    events.Reload()
    assert "eval/scale_force" in events.Tags()["images"] and "reward_terms/force" in events.Tags()["scalars"]

    evaluate(["--model", str(run / "final_model.zip"), "--episodes", "2", "--out", str(tmp_path / "eval")])
    metrics = json.loads((tmp_path / "eval" / "metrics.json").read_text())["run"]["mean"]
    assert {"return", "term/force", "force_error", "solved"} <= set(metrics)
    assert (tmp_path / "eval" / "scale_force.png").stat().st_size > 0


class Incomplete(ImpedanceEnv):
    """Everything but its metrics."""

    joint_names, damping_ratio, nominal_posture = LeverEnv.joint_names, 0.2, (0.0,)
    control_defaults, solved_criteria = LeverEnv.control_defaults, LeverEnv.solved_criteria
    episode_figures = LeverEnv.episode_figures


def test_a_robot_missing_a_piece_is_refused_at_registration_naming_it():
    with pytest.raises(ValueError, match="^Incomplete cannot be registered as a robot: it lacks episode_metrics$"):
        register_robot("Incomplete", Incomplete)
    with pytest.raises(ValueError, match="lacks a subclass of sb3_vic.envs.ImpedanceEnv"):
        register_robot("Pendulum", type(gym.make("Pendulum-v1").unwrapped))
