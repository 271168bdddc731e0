"""Soak: random actions across every id, no error, bounded memory.

The default suite runs 40k env steps (about 10-20 s) with the same memory bound as the full soak; the full
1e6 steps run with ``pytest -m benchmark -n 0 tests/test_soak.py -s`` (about 10 minutes on 2 cores).
"""

import os
import time

import gymnasium as gym
import numpy as np
import pytest

import sb3_vic

#: MB that the process may grow by after warm-up: a leaked PyBullet server alone is about 30 MB
RSS_GROWTH_LIMIT_MB = 50.0


def rss_mb() -> float:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def soak(total_steps: int) -> float:
    """Step every registered id with random actions, ``total_steps`` in all; returns the RSS growth (MB) after
    the first id's warm-up."""
    ids = sb3_vic.registered_ids()
    per_id = total_steps // len(ids)
    rng = np.random.default_rng(0)
    start, rss_start, rss_after_warmup = time.perf_counter(), rss_mb(), None
    for index, env_id in enumerate(ids):
        env = gym.make(env_id)
        env.reset(seed=index)
        for step in range(per_id):
            obs, reward, terminated, truncated, info = env.step(rng.uniform(-1, 1, env.action_space.shape))
            assert np.all(np.isfinite(obs)) and np.isfinite(reward)
            if terminated or truncated:
                env.reset()
            if index == 0 and step == per_id // 10:
                rss_after_warmup = rss_mb()
        env.close()
    rss_end = rss_mb()
    growth = rss_end - rss_after_warmup
    print(f"\nsoak: {per_id * len(ids)} steps over {len(ids)} ids in {time.perf_counter() - start:.0f} s; "
          f"RSS {rss_start:.0f} MB at start, {rss_after_warmup:.0f} MB after warm-up, {rss_end:.0f} MB at end "
          f"(growth {growth:+.1f} MB)")
    return growth


@pytest.mark.slow
def test_forty_thousand_random_steps_across_all_ids_stay_within_the_memory_bound():
    assert soak(40_000) < RSS_GROWTH_LIMIT_MB


@pytest.mark.benchmark
def test_one_million_random_steps_across_all_ids():
    assert soak(1_000_000) < RSS_GROWTH_LIMIT_MB
