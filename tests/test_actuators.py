"""Actuator models against their definitions: delay, motor strength, Coulomb and viscous friction."""

import json

import gymnasium as gym
import numpy as np
import pybullet as p
import pytest

from sb3_vic.envs import HopperEnv, KukaCircleEnv
from sb3_vic.envs.actuators import ActuatorDraw, ActuatorModel


class RecordingHopper(HopperEnv):
    """Records the motor torque of every physics step."""

    def _after_physics_step(self, tau):
        super()._after_physics_step(tau)
        self.torques.append(list(tau))


def torque_series(actuator, steps=12):
    env = RecordingHopper(randomize_ground=False, decimation=4, max_joint_velocity=None, actuator=actuator)
    env.reset(seed=0)
    env.torques = []
    commands = np.random.default_rng(1).uniform(-2.0, 2.0, (steps, 2))
    for tau_ff in commands:  # pure feedforward and no envelope: the torque does not depend on the state
        env.step({"q_des": np.zeros(2), "kp": np.zeros(2), "kd": np.zeros(2), "tau_ff": tau_ff})
    env.close()
    return np.array(env.torques)


@pytest.mark.parametrize("delay", [1, 3, 6])
def test_a_delay_of_d_physics_steps_shifts_the_applied_torque_by_exactly_d_steps(delay):
    ideal, delayed = torque_series(None), torque_series({"delay": delay})
    np.testing.assert_array_equal(delayed[delay:], ideal[:-delay])
    np.testing.assert_array_equal(delayed[:delay], 0.0)  # the zero command held before the first


def test_motor_strength_scales_the_motor_torque():
    np.testing.assert_allclose(torque_series({"strength": 0.8}), 0.8 * torque_series(None))


def test_friction_is_coulomb_plus_viscous_against_the_velocity():
    draw = ActuatorDraw(coulomb=0.1, viscous=0.02)
    np.testing.assert_allclose(draw.joint_torque([1.0, -1.0, 0.5], [2.0, -3.0, 0.0]),
                               [1.0 - 0.1 - 0.04, -1.0 + 0.1 + 0.06, 0.5])


def test_the_env_applies_the_friction_torque_to_the_joints():
    """A joint spinning freely under Coulomb friction alone decelerates at c / inertia."""
    env = KukaCircleEnv(actuator={"coulomb": 2.0})
    env.reset(seed=0)
    zero = {key: np.zeros(7) for key in ("q_des", "kp", "kd", "tau_ff")}
    p.resetJointState(env.robot, 0, 0.0, 1.0, physicsClientId=env._client)  # the base joint: gravity-free axis
    info = env.step(zero)[4]
    assert info["tau_joint"][0] == pytest.approx(info["tau"][0] - 2.0)
    slowed = env.joint_state()[1][0]
    free = KukaCircleEnv()
    free.reset(seed=0)
    p.resetJointState(free.robot, 0, 0.0, 1.0, physicsClientId=free._client)
    free.step(zero)
    assert slowed < free.joint_state()[1][0] - 0.01
    env.close()
    free.close()


def test_ranges_are_drawn_at_each_reset_within_bounds():
    env = gym.make("sb3_vic/Hopper-FixedGain-v0", actuator={"delay_range": (0, 2), "strength_range": (0.8, 1.2)})
    draws = []
    for seed in range(30):
        env.reset(seed=seed)
        draws.append(env.unwrapped.actuator)
    assert {d.delay for d in draws} == {0, 1, 2} and all(0.8 <= d.strength <= 1.2 for d in draws)
    assert len({d.strength for d in draws}) == 30


def test_the_default_is_the_ideal_actuator(hopper):
    assert hopper.actuator == ActuatorDraw() and ActuatorModel().ideal
    info = hopper.step({"q_des": np.zeros(2), "kp": np.full(2, 5.0), "kd": np.full(2, 0.1), "tau_ff": np.zeros(2)})[4]
    np.testing.assert_array_equal(info["tau_joint"], info["tau"])


@pytest.mark.parametrize("spec, message", [
    ({"delay": -1}, "actuator delay must be a finite number >= 0, got -1"),
    ({"delay": 1.5}, "whole number of physics steps"),
    ({"coulomb": -0.1}, "actuator coulomb must be a finite number >= 0"),
    ({"strength": -1.0}, "actuator strength must be a finite number >= 0"),
    ({"viscous_range": (0.2, 0.1)}, r"actuator viscous_range must be a finite pair with 0.0 <= low <= high"),
    ({"lag": 1}, "unknown actuator key 'lag'; allowed: \\['delay', 'strength'"),
    ({"delay": 1, "delay_range": (0, 2)}, "given both fixed and as a range"),
    ([1, 2], "actuator must be a dict"),
])
def test_bad_actuators_are_one_line_value_errors(spec, message):
    with pytest.raises(ValueError, match=message):
        gym.make("sb3_vic/Hopper-Torque-v0", actuator=spec)


def test_the_torque_speed_envelope_can_be_set_or_randomised_for_any_robot():
    """Driving a joint the way it moves at half the no-load speed leaves half the torque."""
    env = KukaCircleEnv(decimation=1, actuator={"max_joint_velocity_range": (2.0, 2.0)})
    env.reset(seed=0)
    assert env.actuator.max_joint_velocity == 2.0
    p.resetJointState(env.robot, 0, 0.0, 1.0, physicsClientId=env._client)  # a1 at 1 rad/s
    command = {"q_des": np.zeros(7), "kp": np.zeros(7), "kd": np.zeros(7), "tau_ff": np.full(7, 1000.0)}
    info = env.step(command)[4]
    assert info["tau"][0] == pytest.approx(176.0 * (1.0 - 1.0 / 2.0), rel=1e-6)
    env.close()


# --- training under randomised actuators ---------------------------------------------------------------
@pytest.mark.parametrize("robot", [HopperEnv, KukaCircleEnv])
def test_randomized_draws_each_episode_within_the_robots_preset(robot):
    env = robot(actuator="randomized")
    draws = []
    for seed in range(8):
        env.reset(seed=seed)
        draws.append(env.actuator)
    env.close()
    for name, (low, high) in ((key.removesuffix("_range"), value)
                              for key, value in robot.actuator_randomization.items()):
        values = [getattr(draw, name) for draw in draws]
        assert all(low <= v <= high for v in values) and len(set(values)) > 1, name


@pytest.mark.parametrize("robot", [HopperEnv, KukaCircleEnv])
def test_the_reality_gap_tests_outside_the_training_ranges(robot):
    """At least one condition of ``evaluate --reality-gap`` lies outside what training under randomisation saw."""
    ranges = {key.removesuffix("_range"): value for key, value in robot.actuator_randomization.items()}
    outside = [label for label, condition in robot.reality_gaps.items()
               if any(not ranges[name][0] <= value <= ranges[name][1]
                      for name, value in condition["actuator"].items())]
    assert outside, robot.__name__


def test_randomized_is_one_kwarg_for_gym_make_the_cli_and_sweeps_and_bad_values_are_one_line_errors(tmp_path):
    from sb3_vic.config import parse_key_values
    from sb3_vic.training import TrainOptions, run_config, train

    assert parse_key_values(["actuator:randomized"], "--env-kwargs") == {"actuator": "randomized"}
    env = gym.make("sb3_vic/Hopper-VariableGain-v0", actuator="randomized")
    env.reset(seed=0)
    assert env.unwrapped.actuator.strength != 1.0
    env.close()
    config = run_config("td3", "Hopper-VariableGain-v0", 0, overrides={"n_timesteps": 200, "learning_starts": 100},
                        env_kwargs={"actuator": "randomized", "episode_duration": 0.3})
    assert train(config, tmp_path / "run", TrainOptions(eval_freq=-1, checkpoint_freq=-1, progress_bar=False))
    from sb3_vic.evaluate import main as evaluate

    # the reality gap's "ideal" is the ideal actuator, not the training's randomised one
    evaluate(["--model", str(tmp_path / "run" / "final_model.zip"), "--episodes", "1", "--reality-gap",
              "--out", str(tmp_path / "gap")])
    report = json.loads((tmp_path / "gap" / "reality_gap.json").read_text())
    assert report["conditions"]["ideal"]["overrides"] == {"actuator": None}
    with pytest.raises(ValueError, match="^actuator must be a dict such as .*'randomized' .* or None, got 'random'$"):
        HopperEnv(actuator="random")
    with pytest.raises(ValueError, match="declares none$"):
        type("Bare", (HopperEnv,), {"actuator_randomization": {}})(actuator="randomized")
