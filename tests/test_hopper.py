"""The hopper env: ground randomisation, truncation, reward terms."""

import numpy as np
import pybullet as p
import pytest
from conftest import rollout

from sb3_vic.envs import HopperEnv
from sb3_vic.envs.hopper import (
    BODY_WEIGHT,
    FOOT_RADIUS,
    PASSIVE_KD,
    PASSIVE_KP,
    PASSIVE_POSTURE,
    SEGMENT_LENGTH,
    STRETCHED_HEIGHT,
    height_kernel,
    passive_landing_curve,
)
from sb3_vic.wrappers import FixedGainPD


def random_actions(n, dim=2, seed=0):
    return np.random.default_rng(seed).uniform(-1, 1, (n, dim))


def test_ground_height_stays_in_range_and_changes_within_an_episode():
    env = FixedGainPD(HopperEnv(episode_duration=6.0), kp=5.0)
    _, _, infos = rollout(env, random_actions(env.unwrapped.max_episode_steps))
    heights = np.array([info["ground_height"] for info in infos])
    assert np.all((heights >= -0.05) & (heights <= 0.05))
    assert len(np.unique(heights)) >= 3


def test_ground_range_kwarg_and_switch_off():
    env = FixedGainPD(HopperEnv(episode_duration=4.0, ground_range=(0.01, 0.02)), kp=5.0)
    heights = [i["ground_height"] for i in rollout(env, random_actions(250))[2]]
    assert min(heights) >= 0.01 and max(heights) <= 0.02 and len(set(heights)) >= 2
    env = FixedGainPD(HopperEnv(episode_duration=4.0, randomize_ground=False), kp=5.0)
    assert {i["ground_height"] for i in rollout(env, random_actions(250))[2]} == {0.0}


def test_episode_is_truncated_after_its_duration():
    env = FixedGainPD(HopperEnv(episode_duration=1.0, decimation=8), kp=5.0)
    _, rewards, infos = rollout(env, random_actions(1000))
    assert len(rewards) == 125  # 1 s at 1 kHz / 8


def test_reset_reports_the_contact_of_its_own_state():
    """Not the last episode's: pybullet keeps its contacts until collision detection runs again.
    Each reset holds the foot 0-5 cm over the ground, so it is out of contact."""
    env = HopperEnv(randomize_ground=False)
    rng = np.random.default_rng(0)
    ended_in_contact = 0
    for seed in range(20):
        info = env.reset(seed=seed)[1]
        assert env.foot_clearance() > 0 and not info["in_contact"], seed
        for _ in range(30):
            info = env.step({"q_des": np.zeros(2), "kp": np.zeros(2), "kd": np.zeros(2),
                             "tau_ff": rng.uniform(-2.5, 2.5, 2)})[4]
        ended_in_contact += info["in_contact"]
    # the check above means something only after an episode that ended in contact: the reset after it is the one
    # that reported the stale contact
    assert ended_in_contact >= 1
    env.close()


def test_observation_is_base_and_joint_state(hopper):
    env = FixedGainPD(hopper, kp=5.0)
    obs, _, _, _, info = env.step(np.zeros(2))
    z, vz = hopper.base_state()
    q, dq = hopper.joint_state()
    np.testing.assert_allclose(obs, np.array([z, vz, *q, *dq], dtype=np.float32))
    assert obs.dtype == np.float32


def test_reward_terms_sum_to_the_reward_and_flight_bonus_only_in_flight():
    env = FixedGainPD(HopperEnv(), kp=5.0)
    _, rewards, infos = rollout(env, random_actions(125))
    for reward, info in zip(rewards, infos):
        terms = info["reward_terms"]
        assert set(terms) == {"height", "flight_bonus", "impact", "smoothness"}
        assert all(isinstance(v, float) for v in terms.values())
        assert reward == pytest.approx(sum(terms.values()))
        assert terms["impact"] <= 0 and terms["smoothness"] <= 0
        if terms["flight_bonus"] > 0:
            assert not info["in_contact"] and info["base_height"] > STRETCHED_HEIGHT


def test_standing_still_gets_no_impact_penalty_and_no_flight_bonus():
    env = FixedGainPD(HopperEnv(randomize_ground=False), kp=5.0)
    _, _, infos = rollout(env, [np.array([0.2, -0.3])] * 100)
    last = infos[-1]
    assert last["in_contact"]
    assert last["reward_terms"]["flight_bonus"] == 0.0
    assert last["reward_terms"]["impact"] == 0.0
    assert last["contact_force"] == pytest.approx(0.667 * 9.81, rel=0.05)  # it carries its weight


def test_new_max_height_reward_pays_only_new_maxima_and_sums_to_the_kernel_of_the_highest():
    env = FixedGainPD(HopperEnv(height_reward="new_max"), kp=5.0)
    _, _, infos = rollout(env, random_actions(125, seed=3))
    paid = [info["reward_terms"]["height"] for info in infos]
    heights = [info["base_height"] for info in infos]
    assert paid[0] == 0.0 and all(v >= 0 for v in paid) and all(i["reward_terms"]["flight_bonus"] == 0 for i in infos)
    assert sum(paid) == pytest.approx(max(height_kernel(h) for h in heights) - height_kernel(heights[0]))
    for k in range(1, len(heights)):  # a step pays only if it beats every earlier step
        if paid[k] > 0:
            assert height_kernel(heights[k]) > max(height_kernel(h) for h in heights[:k])
    assert height_kernel(0.0) == 0.0 and height_kernel(STRETCHED_HEIGHT - 1e-9) == pytest.approx(0.2)
    assert height_kernel(STRETCHED_HEIGHT) == pytest.approx(0.75) and height_kernel(5.0) == pytest.approx(4.0)
    # steep just above the stretched height, then flat
    assert height_kernel(STRETCHED_HEIGHT + 0.05) - 0.75 > 4.0 - height_kernel(STRETCHED_HEIGHT + 0.45)


def test_impact_above_limit_charges_the_whole_force_once_past_the_threshold():
    assert HopperEnv().impact_shape == "above_limit"  # the default
    env = HopperEnv(impact_shape="above_limit", impact_threshold=10.0)
    env.reset(seed=0)
    env._read_state()
    for force_bw, expected in ((9.0, 0.0), (12.0, -12.0)):
        env._peak_force = force_bw * BODY_WEIGHT
        assert env._reward_terms()["impact"] == pytest.approx(expected)
    excess = HopperEnv(impact_shape="excess", impact_threshold=10.0)
    excess.reset(seed=0)
    excess._read_state()
    excess._peak_force = 12.0 * BODY_WEIGHT
    assert excess._reward_terms()["impact"] == pytest.approx(-2.0)
    with pytest.raises(ValueError, match="impact_shape must be one of 'excess', 'above_limit', 'over_passive', got"):
        HopperEnv(impact_shape="kF")
    with pytest.raises(ValueError, match="height_reward must be one of 'per_step', 'new_max', got 'max'"):
        HopperEnv(height_reward="max")


def test_impact_over_passive_charges_only_the_force_above_a_passive_leg_falling_as_far():
    env = FixedGainPD(HopperEnv(impact_shape="over_passive", randomize_ground=False), kp=5.0)
    _, _, infos = rollout(env, random_actions(125, seed=4))
    falls, peaks = passive_landing_curve()
    apex, reference, charged = None, peaks[0], 0
    for info in infos:  # the definition, replayed from the infos
        h, force_bw = info["base_height"], info["contact_force"] / BODY_WEIGHT
        if not info["in_contact"] and info["contact_force"] == 0.0:
            apex = h if apex is None else max(apex, h)
        elif apex is not None:
            reference, apex = float(np.interp(apex - h, falls, peaks)), None
        assert info["reward_terms"]["impact"] == pytest.approx(-max(0.0, force_bw - reference))
        charged += info["reward_terms"]["impact"] < 0
    assert charged > 0  # random commands land harder than a passive leg
    # the passive leg itself, dropped 20 cm, lands (almost) free of charge
    passive = HopperEnv(impact_shape="over_passive", randomize_ground=False, decimation=1)
    passive.reset(seed=0)
    hip, knee = PASSIVE_POSTURE
    leg = SEGMENT_LENGTH * (np.cos(hip) + np.cos(hip + knee)) + FOOT_RADIUS
    for joint, value in ((passive._slider, leg + 0.2), (passive.joint_ids[0], hip), (passive.joint_ids[1], knee)):
        p.resetJointState(passive.robot, joint, value, 0.0, physicsClientId=passive._client)
    hold = {"q_des": np.array(PASSIVE_POSTURE), "kp": np.full(2, PASSIVE_KP), "kd": np.full(2, PASSIVE_KD),
            "tau_ff": np.zeros(2)}
    worst = min(passive.step(hold)[4]["reward_terms"]["impact"] for _ in range(600))
    assert -0.05 * np.interp(0.2, falls, peaks) < worst <= 0.0


@pytest.mark.parametrize("kwargs", [{"decimation": 0}, {"decimation": 2.5}, {"tau_max": -1.0},
                                    {"ground_range": (0.05, -0.05)}, {"episode_duration": 0.0}])
def test_bad_env_kwargs_raise_value_error(kwargs):
    with pytest.raises(ValueError):
        HopperEnv(**kwargs)


def test_rgb_array_render():
    env = HopperEnv(render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (240, 320, 3) and frame.dtype == np.uint8 and frame.std() > 0
