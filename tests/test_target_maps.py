"""The four target maps of the PD parametrisations, and the command-space check of every wrapper."""

import gymnasium as gym
import numpy as np
import pytest

from sb3_vic.envs import HopperEnv, KukaCircleEnv
from sb3_vic.wrappers import FixedGainPD, TorqueControl, VariableGainPD


@pytest.mark.parametrize("control", [FixedGainPD, VariableGainPD])
def test_nominal_map_is_the_posture_plus_a_scaled_span(control):
    env = KukaCircleEnv()
    kwargs = {"kp": 100.0} if control is FixedGainPD else {"kp_range": (10.0, 100.0)}
    wrapped = control(env, target_map="nominal", target_span=0.5, **kwargs)
    n = env.n_joints
    for a in (-1.0, 0.0, 0.4, 1.0):
        action = np.full(wrapped.action_space.shape, a)
        np.testing.assert_allclose(wrapped.action(action)["q_des"], np.array(env.nominal_posture) + 0.5 * a)
    per_joint = control(env, target_map="nominal", target_span=np.linspace(0.1, 0.7, n), **kwargs)
    np.testing.assert_allclose(per_joint.action(np.ones(per_joint.action_space.shape))["q_des"],
                               np.array(env.nominal_posture) + np.linspace(0.1, 0.7, n))
    env.close()


def test_relative_map_moves_from_the_measured_position_and_stays_within_the_limits(hopper):
    env = FixedGainPD(hopper, kp=5.0, target_map="relative", target_span=0.2)
    hopper.step({"q_des": np.zeros(2), "kp": np.full(2, 5.0), "kd": np.full(2, 0.1), "tau_ff": np.zeros(2)})
    q = hopper.joint_state()[0]
    np.testing.assert_allclose(env.action(np.array([0.5, -1.0]))["q_des"], q + [0.1, -0.2])
    np.testing.assert_allclose(env.action(np.zeros(2))["q_des"], q)  # a = 0 holds the posture
    wide = FixedGainPD(hopper, kp=5.0, target_map="relative", target_span=5.0)
    np.testing.assert_allclose(wide.action(np.array([1.0, -1.0]))["q_des"], [1.2, -2.4])  # clipped to the limits
    np.testing.assert_allclose(env.target_action(q + [0.1, -0.2]), [0.5, -1.0])


def test_incremental_map_moves_the_previous_target_so_stiffness_pulls_a_pushed_arm_back():
    env = gym.make("sb3_vic/KukaCircle-FixedGain-v0", target_map="incremental", target_span=0.05)
    env.reset(seed=0)
    control = env.unwrapped
    start = control.measured_q
    step = np.zeros(7)
    step[1] = -1.0  # lean back, away from the table
    _, _, _, _, info = env.step(step)
    np.testing.assert_allclose(info["q_des"], start + 0.05 * step)  # the first step moves from the measured q
    for _ in range(3):  # the target accumulates, wherever the arm lags
        _, _, _, _, info = env.step(step)
    np.testing.assert_allclose(info["q_des"], start + 4 * 0.05 * step)
    held = info["q_des"]
    for _ in range(25):  # a = 0 holds the target: the arm settles onto it (a relative map would stop where it is)
        _, _, _, _, info = env.step(np.zeros(7))
        np.testing.assert_allclose(info["q_des"], held)
    assert np.abs(control.measured_q - held).max() < 0.02
    wrapper = env.get_wrapper_attr("target_action")  # its inverse is relative to the held target
    np.testing.assert_allclose(wrapper(held + 0.025), np.full(7, 0.5))
    env.reset(seed=1)  # a new episode starts again from its measured positions
    start = control.measured_q
    _, _, _, _, info = env.step(np.zeros(7))
    np.testing.assert_allclose(info["q_des"], start)
    assert np.abs(start - held).max() > 0.05


def test_range_map_is_the_wrappers_default_and_spans_the_joint_limits(hopper):
    env = VariableGainPD(hopper, kp_range=(0.5, 10.0))
    assert env.target_map == "range"
    np.testing.assert_allclose(env.action(np.array([-1.0, 1.0, 0.0, 0.0]))["q_des"], [-1.2, 2.4])


def test_the_arm_ids_default_to_the_relative_map_and_still_give_the_range_map_on_request():
    from sb3_vic.envs.kuka_circle import LWR_JOINT_LIMITS

    for control, n in (("FixedGain", 7), ("VariableGain", 14)):
        relative = gym.make(f"sb3_vic/KukaCircleHeight-{control}-v0")
        relative.reset(seed=0)
        q = relative.unwrapped.measured_q
        np.testing.assert_allclose(relative.step(np.ones(n))[4]["q_des"], q + 0.1)
        full = gym.make(f"sb3_vic/KukaCircleHeight-{control}-v0", target_map="range")
        full.reset(seed=0)
        np.testing.assert_allclose(full.step(np.ones(n))[4]["q_des"], LWR_JOINT_LIMITS)
    hopper = gym.make("sb3_vic/Hopper-FixedGain-v0")
    hopper.reset(seed=0)
    np.testing.assert_allclose(hopper.step(np.ones(2))[4]["q_des"], [1.2, 2.4])  # the hopper keeps the range map


@pytest.mark.parametrize("kwargs, message", [
    ({"target_map": "absolute"},
     "target_map must be one of 'range', 'nominal', 'relative', 'incremental', got 'absolute'"),
    ({"target_map": "nominal", "target_span": 1.0}, r"target_span 1.0 around the nominal posture .* leaves the "
                                                    r"joint limits .* at joints \[0\]"),
    ({"target_map": "relative", "target_span": 0.0}, "target_span must be finite and > 0"),
    ({"target_map": "relative", "target_span": -0.1}, "target_span must be finite and > 0"),
    ({"target_map": "nominal"}, "target_map='nominal' needs target_span"),
])
def test_bad_target_maps_are_one_line_value_errors(hopper, kwargs, message):
    with pytest.raises(ValueError, match=message):
        FixedGainPD(hopper, kp=5.0, **kwargs)


def test_every_id_takes_the_target_map_and_torque_refuses_it():
    env = gym.make("sb3_vic/Hopper-VariableGain-Tracking-v0", target_map="relative", target_span=0.3)
    env.reset(seed=0)
    q = env.unwrapped.measured_q
    info = env.step(np.zeros(4))[4]
    np.testing.assert_allclose(info["q_des"], q)
    with pytest.raises(ValueError, match="unknown kwarg 'target_map' .*TorqueControl has no position targets"):
        gym.make("sb3_vic/Hopper-Torque-v0", target_map="relative", target_span=0.1)


def test_wrappers_refuse_an_env_without_the_impedance_command_naming_what_they_got():
    for make in (TorqueControl, lambda env: FixedGainPD(env, kp=1.0), lambda env: VariableGainPD(env, (1, 2))):
        with pytest.raises(TypeError, match=r"impedance command Dict\(q_des, kp, kd, tau_ff\).*got PendulumEnv "
                                            r"with action space Box\(-2.0, 2.0, \(1,\), float32\)"):
            make(gym.make("Pendulum-v1"))


class NarrowerTargets(gym.ActionWrapper):
    """A wrapper in between that halves the target range and the torque limit of the command space."""

    def __init__(self, env):
        super().__init__(env)
        space = env.action_space
        self.action_space = gym.spaces.Dict({**space.spaces,
                                             "q_des": gym.spaces.Box(space["q_des"].low / 2, space["q_des"].high / 2,
                                                                     dtype=np.float64),
                                             "tau_ff": gym.spaces.Box(-space["tau_ff"].high / 2,
                                                                      space["tau_ff"].high / 2, dtype=np.float64)})

    def action(self, action):
        return action


def test_wrappers_take_bounds_from_the_command_space_so_a_wrapper_in_between_counts():
    hopper = HopperEnv()
    np.testing.assert_allclose(FixedGainPD(NarrowerTargets(hopper), kp=5.0).action(np.ones(2))["q_des"], [0.6, 1.2])
    np.testing.assert_allclose(TorqueControl(NarrowerTargets(hopper)).action(np.ones(2))["tau_ff"], [1.25, 1.25])
    hopper.close()


def test_a_saved_run_keeps_the_defaults_it_recorded_when_a_package_default_changes(tmp_path):
    """A run of the arm's variable gains, recorded with the full-range map as its id's default, is
    still evaluated with that map though the id now defaults to the relative one."""
    import yaml

    from sb3_vic.evaluation import load_policy
    from sb3_vic.training import TrainOptions, run_config, train

    config = run_config("td3", "KukaCircleHeight-VariableGain-v0", seed=0,
                        overrides={"n_timesteps": 200, "learning_starts": 100, "batch_size": 32})
    assert config["env_defaults"]["target_map"] == "relative"
    run = tmp_path / "run"
    train(config, run, TrainOptions(eval_freq=-1, checkpoint_freq=-1, progress_bar=False))
    saved = yaml.safe_load((run / "config.yml").read_text())
    saved["env_defaults"] = {**saved["env_defaults"], "target_map": "range"}  # as recorded under an older default
    (run / "config.yml").write_text(yaml.safe_dump(saved))
    _, _, kwargs, _ = load_policy(run / "final_model.zip", None, {})
    assert kwargs["target_map"] == "range"


def test_runs_record_every_constructor_default_of_their_id():
    """Not only an id's registered kwargs: the env class's, the parametrisation's and the tracking
    reward's own defaults are recorded, so that a changed default of any of them is seen."""
    import gymnasium as gym

    from sb3_vic.registration import id_defaults
    from sb3_vic.runs import env_kwargs_of
    from sb3_vic.training import run_config

    defaults = run_config("td3", "Hopper-VariableGain-Tracking-v0", seed=0)["env_defaults"]
    assert defaults == id_defaults("sb3_vic/Hopper-VariableGain-Tracking-v0")
    assert {"impact_shape", "height_reward", "action_filter", "target_map", "k", "kp_range"} <= defaults.keys()
    assert "render_mode" not in defaults
    older = {"env_defaults": {**defaults, "impact_shape": "excess"}, "env_kwargs": {}}  # recorded under another default
    env = gym.make("sb3_vic/Hopper-VariableGain-Tracking-v0", **env_kwargs_of(older))
    assert env.unwrapped.impact_shape == "excess"
    env.close()
