"""A new robot: a one-joint lever pressing on a scale, defined in ``tests/lever.py`` and nowhere in the package.

Registering it with one call gives its ids; it trains through ``sb3_vic.training`` and is
evaluated by ``sb3_vic.evaluate``, with its own metrics and figure.
"""

import json

import gymnasium as gym
import numpy as np
import pytest
from lever import LeverEnv
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from sb3_vic.envs import ImpedanceEnv
from sb3_vic.evaluate import main as evaluate
from sb3_vic.registration import register_robot, unregister_robot
from sb3_vic.training import TrainOptions, run_config, train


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
