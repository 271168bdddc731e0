"""Each parametrisation's mapping at -1, 0 and +1, and the tracking reward."""

import numpy as np
import pytest

from sb3_vic.envs import HopperEnv
from sb3_vic.envs.hopper import HopperEnv as Hopper
from sb3_vic.wrappers import FixedGainPD, TorqueControl, TrajectoryTrackingReward, VariableGainPD

Q_LOW, Q_HIGH = np.array([-1.2, -2.4]), np.array([1.2, 2.4])


def test_torque_control_mapping(hopper):
    env = TorqueControl(hopper)
    assert env.action_space.shape == (2,) and env.action_space.dtype == np.float32
    for a, tau in ((-1.0, -2.5), (0.0, 0.0), (1.0, 2.5)):
        c = env.action(np.full(2, a, dtype=np.float32))
        np.testing.assert_allclose(c["tau_ff"], [tau, tau])
        np.testing.assert_array_equal(c["kp"], 0.0)
        np.testing.assert_array_equal(c["kd"], 0.0)


def test_fixed_gain_mapping(hopper):
    env = FixedGainPD(hopper, kp=5.0)
    for a, q in ((-1.0, Q_LOW), (0.0, np.zeros(2)), (1.0, Q_HIGH)):
        c = env.action(np.full(2, a))
        np.testing.assert_allclose(c["q_des"], q)
        np.testing.assert_allclose(c["kp"], 5.0)
        np.testing.assert_allclose(c["kd"], 0.1)
        np.testing.assert_array_equal(c["tau_ff"], 0.0)
    np.testing.assert_allclose(FixedGainPD(hopper, kp=3.0, kd=0.2).action(np.zeros(2))["kd"], 0.2)


@pytest.mark.parametrize("scale, middle", [("log", np.sqrt(0.5 * 10.0)), ("linear", 5.25)])
def test_variable_gain_mapping(hopper, scale, middle):
    env = VariableGainPD(hopper, kp_range=(0.5, 10.0), scale=scale)
    assert env.action_space.shape == (4,)
    for a, q, kp in ((-1.0, Q_LOW, 0.5), (0.0, np.zeros(2), middle), (1.0, Q_HIGH, 10.0)):
        c = env.action(np.full(4, a))
        np.testing.assert_allclose(c["q_des"], q)
        np.testing.assert_allclose(c["kp"], kp)
        np.testing.assert_allclose(c["kd"], Hopper.damping_ratio * np.sqrt(kp))
    # targets and gains are independent per joint
    c = env.action(np.array([1.0, -1.0, -1.0, 1.0]))
    np.testing.assert_allclose(c["q_des"], [1.2, -2.4])
    np.testing.assert_allclose(c["kp"], [0.5, 10.0])


def test_tracking_term_matches_hand_computation():
    k = 2.0
    plain = VariableGainPD(HopperEnv(), kp_range=(0.5, 10.0))
    tracked = TrajectoryTrackingReward(VariableGainPD(HopperEnv(), kp_range=(0.5, 10.0)), k=k)
    plain.reset(seed=3)
    tracked.reset(seed=3)
    for action in np.random.default_rng(0).uniform(-1, 1, (20, 4)):
        _, r_plain, _, _, _ = plain.step(action)
        _, r_tracked, _, _, info = tracked.step(action)
        q_des = Q_LOW + 0.5 * (action[:2] + 1.0) * (Q_HIGH - Q_LOW)  # the desired position, by hand
        q_next = np.array(tracked.unwrapped.joint_state()[0])  # where the joints are after the step
        expected = -k * float(np.sum((q_des - q_next) ** 2))
        assert info["reward_terms"]["tracking"] == pytest.approx(expected, rel=1e-9)
        assert r_tracked == pytest.approx(r_plain + expected, rel=1e-9)
        assert expected < 0


def test_tracking_refuses_torque_control(hopper):
    with pytest.raises(TypeError, match="needs desired positions.*TorqueControl"):
        TrajectoryTrackingReward(TorqueControl(hopper), k=1.0)
    with pytest.raises(TypeError, match="needs desired positions"):
        TrajectoryTrackingReward(hopper, k=1.0)


def test_info_carries_the_command_in_force(hopper):
    env = FixedGainPD(hopper, kp=5.0)
    info = env.step(np.array([0.5, -0.5]))[4]
    np.testing.assert_allclose(info["q_des"], [0.6, -1.2])
    np.testing.assert_allclose(info["kp"], [5.0, 5.0])
    np.testing.assert_allclose(info["kd"], [0.1, 0.1])
    np.testing.assert_allclose(info["q"], hopper.joint_state()[0])
    assert info["tau"].shape == (2,)
    info = TorqueControl(hopper).step(np.array([0.2, 0.2]))[4]
    np.testing.assert_array_equal(info["q_des"], 0.0)
    np.testing.assert_array_equal(info["kp"], 0.0)


@pytest.mark.parametrize("make", [
    lambda env: FixedGainPD(env, kp=-1.0),
    lambda env: FixedGainPD(env, kp=0.0),
    lambda env: VariableGainPD(env, kp_range=(10.0, 0.5)),
    lambda env: VariableGainPD(env, kp_range=(0.0, 10.0)),
    lambda env: VariableGainPD(env, kp_range=(0.5, 10.0), scale="cubic"),
])
def test_bad_gains_raise_value_error(hopper, make):
    with pytest.raises(ValueError):
        make(hopper)


@pytest.mark.parametrize("action, match", [
    (np.array([np.nan, 0.0]), "non-finite"),
    (np.array([np.inf, 0.0]), "non-finite"),
    (np.zeros(3), "shape"),
    ("abc", "numeric action of shape"),
    (["a", "b"], "numeric action of shape"),
])
def test_bad_actions_raise_value_error(hopper, action, match):
    env = FixedGainPD(hopper, kp=5.0)
    with pytest.raises(ValueError, match=match):
        env.step(action)


@pytest.mark.parametrize("make", [lambda env, f: TorqueControl(env, action_filter=f),
                                  lambda env, f: FixedGainPD(env, kp=5.0, action_filter=f),
                                  lambda env, f: VariableGainPD(env, kp_range=(0.5, 10.0), action_filter=f)])
def test_action_filter_is_a_first_order_low_pass_restarted_each_episode(make):
    filtered, plain = make(HopperEnv(), 0.25), make(HopperEnv(), 1.0)
    actions = np.random.default_rng(0).uniform(-1, 1, (20, filtered.action_space.shape[0]))
    for env in (filtered, plain):
        env.reset(seed=0)
    state = None
    for a in actions:  # the definition: a_f = a_f_prev + alpha (a - a_f_prev), the first action as is
        state = a if state is None else state + 0.25 * (a - state)
        filtered.step(a)
        expected = plain.action(state)
        sent = filtered.unwrapped._command  # the command held, as the law sees it
        for key, value in expected.items():
            np.testing.assert_allclose(sent[key], value, rtol=1e-12, atol=1e-12)
    filtered.reset(seed=1)  # a new episode starts the filter afresh
    filtered.step(actions[0])
    np.testing.assert_allclose(filtered.filtered_action, actions[0])
    for bad in (0.0, 1.5, -0.1, True, "half"):
        with pytest.raises(ValueError, match=r"action_filter is the low-pass's alpha, in \(0, 1\]"):
            make(HopperEnv(), bad)


@pytest.mark.parametrize("make", [lambda env, **kw: TorqueControl(env, **kw),
                                  lambda env, **kw: FixedGainPD(env, kp=5.0, **kw),
                                  lambda env, **kw: VariableGainPD(env, kp_range=(0.5, 10.0), **kw)])
def test_observe_filter_appends_the_filter_state_zeros_at_reset(make):
    env, plain = make(HopperEnv(), action_filter=0.25, observe_filter=True), make(HopperEnv(), action_filter=0.25)
    n = env.action_space.shape[0]
    assert env.observation_space.shape == (plain.observation_space.shape[0] + n,)
    np.testing.assert_array_equal(env.observation_space.low[-n:], -1.0)
    np.testing.assert_array_equal(env.observation_space.high[-n:], 1.0)
    obs, _ = env.reset(seed=0)
    plain_obs, _ = plain.reset(seed=0)
    np.testing.assert_array_equal(obs, np.concatenate([plain_obs, np.zeros(n)]).astype(np.float32))
    for a in np.random.default_rng(0).uniform(-1, 1, (5, n)):
        obs, *_ = env.step(a)
        plain_obs, *_ = plain.step(a)
        assert obs.dtype == plain_obs.dtype and env.observation_space.contains(obs)
        np.testing.assert_array_equal(obs[:-n], plain_obs)  # the same physics; only the observation grows
        np.testing.assert_allclose(obs[-n:], env.filtered_action, rtol=1e-6)
    obs, _ = env.reset(seed=1)
    np.testing.assert_array_equal(obs[-n:], 0.0)
    with pytest.raises(ValueError, match=r"observe_filter=True observes the action filter's state, but action_filter "
                                         r"is 1 \(no filter\)"):
        make(HopperEnv(), observe_filter=True)
    with pytest.raises(ValueError, match=r"observe_filter must be True or False, got 'yes'"):
        make(HopperEnv(), action_filter=0.25, observe_filter="yes")
