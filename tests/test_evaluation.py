"""Hop metrics on hand-made episodes."""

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
    assert m == {"hops": 0.0, "jump_height_mean": 0.0, "jump_height_max": 0.0, "peak_force_bw": pytest.approx(1.0)}
