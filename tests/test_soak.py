"""Soak: 1e6 env steps across every id with random actions, no error, bounded memory.

Run with ``pytest -m benchmark tests/test_soak.py -s`` (about 10 minutes on 2 cores).
"""

import os
import time

import gymnasium as gym
import numpy as np
import pytest

import sb3_vic

TOTAL_STEPS = 1_000_000
RSS_GROWTH_LIMIT_MB = 50.0


def rss_mb() -> float:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


@pytest.mark.benchmark
def test_one_million_random_steps_across_all_ids():
    ids = sb3_vic.registered_ids()
    per_id = TOTAL_STEPS // len(ids)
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
    assert growth < RSS_GROWTH_LIMIT_MB
