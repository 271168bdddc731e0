"""Hop and landing metrics on hand-made episodes, the passive-landing reference, chatter and smoothness terms."""

import numpy as np
import pytest

from sb3_vic.envs.hopper import BODY_WEIGHT, HopperEnv

hop_metrics = HopperEnv.episode_metrics


def steps(pattern, heights, force=0.0):
    return [{"in_contact": c == "g", "base_height": h, "contact_force": force} for c, h in zip(pattern, heights)]


def test_two_hops_and_a_bounce():
    dt = 0.016
    infos = (steps("ggg", [0.30] * 3, force=2 * BODY_WEIGHT)
             + steps("a" * 10, [0.40] * 9 + [0.50])  # 0.16 s of flight, apex 0.5 m
             + steps("gg", [0.30] * 2)
             + steps("aa", [0.36] * 2)  # 32 ms: a bounce, not a hop
             + steps("g", [0.30])
             + steps("a" * 8, [0.45] * 8))  # 0.128 s, still in flight at the end
    m = hop_metrics(infos, dt)
    assert m["hops"] == 2
    assert m["jump_height_max"] == pytest.approx(0.5 - 0.345)
    assert m["jump_height_mean"] == pytest.approx(((0.5 - 0.345) + (0.45 - 0.345)) / 2)
    assert m["peak_force_bw"] == pytest.approx(2.0)


def test_standing_has_no_hops():
    m = hop_metrics(steps("g" * 50, [0.3] * 50, force=BODY_WEIGHT), 0.016)
    undefined = [m.pop(k) for k in ("landing_ratio", "knee_kp_before_touchdown", "knee_kp_at_push_off")]
    assert m == {"hops": 0.0, "jump_height_mean": 0.0, "jump_height_max": 0.0, "peak_force_bw": pytest.approx(1.0)}
    assert np.isnan(undefined).all()  # no landing to compare, no hop to read the knee around


def test_the_knee_stiffness_is_read_before_each_touchdown_and_at_each_push_off():
    """dt 0.025 s: the 50 ms window is 2 steps. Knee kp (the second joint) per step, hip held at 9."""
    from sb3_vic.envs.hopper import knee_stiffness

    dt = 0.025
    pattern = "ggg" + "a" * 5 + "gggg" + "a" * 4 + "gg" + "aa"  # two hops (0.125 s, 0.1 s), then a bounce
    knee = [1, 7, 8] + [4, 4, 4, 2, 3] + [1, 1, 6, 9] + [5, 5, 1, 2] + [1, 20] + [0, 0]
    infos = [{**info, "kp": np.array([9.0, k])} for info, k in zip(steps(pattern, [0.4] * len(pattern)), knee)]
    m = knee_stiffness(infos, dt)
    assert m["knee_kp_before_touchdown"] == pytest.approx(np.median([(2 + 3) / 2, (1 + 2) / 2]))
    assert m["knee_kp_at_push_off"] == pytest.approx(np.median([8, 9]))  # the bounce's push-off (20) is no hop's
    assert hop_metrics(infos, dt)["knee_kp_at_push_off"] == m["knee_kp_at_push_off"]  # in the episode's metrics
    cartesian = [{k: v for k, v in info.items() if k != "kp"} for info in infos]  # a task-space command: no kp
    assert np.isnan(list(knee_stiffness(cartesian, dt).values())).all()


def test_landing_ratio_is_the_stance_peak_over_the_passive_legs_for_the_same_fall():
    from sb3_vic.envs.hopper import landing_ratios

    curve = (np.array([0.0, 0.1, 0.2]), np.array([2.0, 8.0, 10.0]))
    dt = 0.016
    infos = (steps("ggg", [0.30] * 3, force=2 * BODY_WEIGHT)
             + steps("a" * 10, [0.35] * 9 + [0.45])  # apex 0.45 m
             + [{"in_contact": True, "base_height": 0.30, "contact_force": 12 * BODY_WEIGHT},
                {"in_contact": True, "base_height": 0.28, "contact_force": 18 * BODY_WEIGHT}]
             + steps("a" * 10, [0.40] * 10)  # apex 0.40 m, landing on the episode's last step
             + [{"in_contact": True, "base_height": 0.35, "contact_force": 5 * BODY_WEIGHT}])
    # falls 0.45 - 0.30 = 0.15 m (reference 9 body weights) and 0.40 - 0.35 = 0.05 m (reference 5)
    assert landing_ratios(infos, dt, curve) == pytest.approx([18 / 9, 5 / 5])
    assert hop_metrics(infos, dt)["landing_ratio"] > 0


def test_a_passive_drop_lands_at_a_ratio_of_one():
    from sb3_vic.envs.hopper import DROP_HEIGHTS, passive_landing_curve

    falls, peaks = passive_landing_curve()
    assert len(falls) == len(DROP_HEIGHTS) and np.all(np.diff(falls) > 0) and np.all(np.diff(peaks) >= 0)
    np.testing.assert_allclose(falls, DROP_HEIGHTS, atol=0.005)  # the base falls as far as the foot
    assert 2.0 < peaks[0] < peaks[-1] < 40.0


@pytest.mark.parametrize("curve", [([0.1, 0.0], [1.0, 2.0]), ([0.0, 0.1], [2.0, 1.0]), ([0.0, 0.1], [0.0, 1.0]),
                                   ([0.0], [1.0]), ([0.0, np.nan], [1.0, 2.0])])
def test_a_malformed_reference_curve_is_a_one_line_error(curve):
    from sb3_vic.envs.hopper import landing_ratios

    with pytest.raises(ValueError, match="a landing reference curve is two equal-length sequences"):
        landing_ratios(steps("g", [0.3]), 0.016, curve)


def test_command_chatter_against_a_hand_computation():
    from sb3_vic.evaluation import command_chatter

    infos = [{"kp": np.array([1.0, 10.0]), "q_des": np.array([0.0, 0.0])},
             {"kp": np.array([3.0, 10.0]), "q_des": np.array([0.2, -0.4])},
             {"kp": np.array([1.0, 10.0]), "q_des": np.array([0.2, -0.4])}]
    chatter = command_chatter(infos)
    # |dKp|: (2, 0), (2, 0) -> mean 1; mean Kp (1 + 10 + 3 + 10 + 1 + 10) / 6 = 35 / 6
    assert chatter["gain_chatter"] == pytest.approx(1.0 / (35 / 6))
    assert chatter["target_chatter"] == pytest.approx((0.2 + 0.4 + 0 + 0) / 4)
    torque = [{"kp": np.zeros(2), "q_des": np.zeros(2)}] * 3
    assert command_chatter(torque) == {"gain_chatter": 0.0, "target_chatter": 0.0}


def test_tracking_error_against_a_hand_computation_and_nan_under_torque_control():
    from sb3_vic.evaluation import tracking_error

    infos = [{"kp": np.array([2.0, 2.0]), "q_des": np.array([0.3, 0.0]), "q": np.array([0.0, 0.0])},
             {"kp": np.array([2.0, 2.0]), "q_des": np.array([0.0, 0.4]), "q": np.array([0.0, 0.0])}]
    assert tracking_error(infos) == pytest.approx(np.sqrt((0.09 + 0.16) / 4))  # errors 0.3, 0, 0, 0.4 rad
    torque = [{**info, "kp": np.zeros(2)} for info in infos]
    assert np.isnan(tracking_error(torque))


def test_summary_ignores_nans_and_keeps_nan_where_every_episode_has_one(recwarn):
    from sb3_vic.evaluation import summary

    means = summary([{"hops": 2.0, "landing_ratio": np.nan}, {"hops": 4.0, "landing_ratio": np.nan},
                     {"hops": np.nan, "landing_ratio": np.nan}])
    assert means["hops"] == 3.0 and np.isnan(means["landing_ratio"]) and not recwarn.list


def test_optional_smoothness_terms_penalise_command_changes_and_refuse_negative_weights():
    import gymnasium as gym

    env = gym.make("sb3_vic/Hopper-VariableGain-v0", target_smoothness_weight=2.0, gain_smoothness_weight=0.5)
    env.reset(seed=0)
    first = env.step(np.array([0.0, 0.0, -1.0, -1.0]))[4]
    assert first["reward_terms"]["target_smoothness"] == 0.0  # no command before the first
    second = env.step(np.array([0.5, 0.0, 1.0, -1.0]))[4]
    dq = second["q_des"] - first["q_des"]
    dk = second["kp"] - first["kp"]
    assert second["reward_terms"]["target_smoothness"] == pytest.approx(-2.0 * np.sum(dq ** 2))
    assert second["reward_terms"]["gain_smoothness"] == pytest.approx(-0.5 * np.sum(dk ** 2))
    assert "target_smoothness" not in gym.make("sb3_vic/Hopper-VariableGain-v0").reset(seed=0)[1].get(
        "reward_terms", {})
    with pytest.raises(ValueError, match="gain_smoothness_weight must be a finite number >= 0, got -1.0"):
        gym.make("sb3_vic/Hopper-VariableGain-v0", gain_smoothness_weight=-1.0)
