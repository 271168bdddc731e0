"""The joint-impedance law, evaluated at every physics step."""

import math

import numpy as np
import pybullet as p

from sb3_vic.envs import HopperEnv
from sb3_vic.envs.base import impedance_law


def set_joint_state(env, q, dq):
    for joint, qi, dqi in zip(env.joint_ids, q, dq):
        p.resetJointState(env.robot, joint, qi, dqi, physicsClientId=env._client)


def command(q_des=(0.0, 0.0), kp=(0.0, 0.0), kd=(0.0, 0.0), tau_ff=(0.0, 0.0)):
    return {"q_des": np.array(q_des), "kp": np.array(kp), "kd": np.array(kd), "tau_ff": np.array(tau_ff)}


class RecordingHopper(HopperEnv):
    """The real hopper, recording the state before and the torque of every physics step."""

    def _before_env_step(self):
        super()._before_env_step()
        self.log = []

    def _after_physics_step(self, tau):
        super()._after_physics_step(tau)
        self.log.append(np.array(tau))


def test_applied_torque_equals_the_formula():
    env = HopperEnv(decimation=1, randomize_ground=False, max_joint_velocity=None)
    env.reset(seed=0)
    q, dq = np.array([0.3, -0.9]), np.array([1.5, -2.0])
    set_joint_state(env, q, dq)
    c = command(q_des=(0.1, -0.5), kp=(4.0, 4.0), kd=(0.1, 0.2), tau_ff=(0.05, -0.1))
    info = env.step(c)[4]
    expected = c["kp"] * (c["q_des"] - q) - c["kd"] * dq + c["tau_ff"]
    np.testing.assert_allclose(info["tau"], expected, rtol=1e-9)
    assert np.all(np.abs(expected) < 2.5)


def test_torque_is_clipped_to_the_limit():
    env = HopperEnv(decimation=1, randomize_ground=False, tau_max=1.5, max_joint_velocity=None)
    env.reset(seed=0)
    set_joint_state(env, [0.0, -1.0], [0.0, 0.0])
    info = env.step(command(q_des=(1.0, 1.0), kp=(10.0, 10.0)))[4]
    np.testing.assert_allclose(info["tau"], [1.5, 1.5])
    set_joint_state(env, [0.0, -1.0], [0.0, 0.0])
    info = env.step(command(tau_ff=(-2.5, 0.7)))[4]
    np.testing.assert_allclose(info["tau"], [-1.5, 0.7])


def test_torque_speed_envelope_limits_driving_torque_only():
    env = HopperEnv(decimation=1, randomize_ground=False, tau_max=2.0, max_joint_velocity=80.0)
    env.reset(seed=0)
    set_joint_state(env, [0.0, -1.0], [40.0, 40.0])  # half the no-load speed
    info = env.step(command(tau_ff=(2.0, -2.0)))[4]  # joint 0 drives, joint 1 brakes
    np.testing.assert_allclose(info["tau"], [1.0, -2.0])


def test_law_runs_at_every_physics_step_within_one_held_command():
    env = RecordingHopper(decimation=16, randomize_ground=False, max_joint_velocity=None)
    env.reset(seed=0)
    set_joint_state(env, [0.0, -1.0], [0.0, 0.0])
    c = command(q_des=(0.3, -0.6), kp=(5.0, 5.0), kd=(0.1, 0.1))
    q0, dq0 = env.joint_state()
    states = []
    original = env._after_physics_step

    def record_state(tau):
        original(tau)
        states.append(env.joint_state())

    env._after_physics_step = record_state
    info = env.step(c)[4]
    torques = np.array(env.log)
    assert torques.shape == (16, 2)
    # each physics step's torque is the law at the state the previous step reached
    np.testing.assert_allclose(torques[0], np.clip(5.0 * (c["q_des"] - q0) - 0.1 * dq0, -2.5, 2.5))
    for k in range(1, 16):
        q, dq = states[k - 1]
        np.testing.assert_allclose(torques[k], np.clip(5.0 * (c["q_des"] - q) - 0.1 * dq, -2.5, 2.5))
    assert np.all(np.abs(torques) < 2.5)  # unclipped: the law alone shapes the torque
    assert np.all(np.ptp(torques, axis=0) > 0.05)  # it changed while the command was held
    np.testing.assert_allclose(info["tau"], torques[-1])


def test_plain_float_law_equals_the_numpy_formula():
    """impedance_law (plain floats, for speed) against the module docstring's formula in NumPy."""
    rng = np.random.default_rng(0)
    for v_max in (80.0, math.inf):
        for _ in range(200):
            q_des, q, tau_ff, comp = rng.uniform(-2, 2, (4, 7))
            kp, kd = rng.uniform(0, 50, (2, 7))
            dq = rng.uniform(-100, 100, 7)
            tau_max = rng.uniform(0.5, 10, 7)
            tau = kp * (q_des - q) - kd * dq + tau_ff + comp
            envelope = tau_max * np.maximum(1.0 - np.abs(dq) / v_max, 0.0)
            limit = np.where(tau * dq > 0.0, envelope, tau_max)
            expected = np.clip(tau, -limit, limit)
            held = list(zip(q_des, kp, kd, tau_ff, tau_max))
            np.testing.assert_allclose(impedance_law(held, q, dq, comp, v_max), expected, rtol=1e-12, atol=1e-12)

