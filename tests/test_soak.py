"""Soak: random actions across every id, no error, bounded memory.

The slow tier (``pytest -m slow``) runs 40k env steps after a warm-up over every id (about 40 s on this
2-core machine) with the same memory bound as the full soak; the full 1e6 steps run with
``pytest -m benchmark -n 0 tests/test_soak.py -s`` (about 10 minutes on 2 cores).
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


def run_every_id(ids: list[str], steps_per_id: int, rng: np.random.Generator) -> None:
    """Make each id, step it ``steps_per_id`` times with uniform random actions (resetting at episode ends),
    and close it."""
    for index, env_id in enumerate(ids):
        env = gym.make(env_id)
        env.reset(seed=index)
        for _ in range(steps_per_id):
            obs, reward, terminated, truncated, info = env.step(rng.uniform(-1, 1, env.action_space.shape))
            assert np.all(np.isfinite(obs)) and np.isfinite(reward)
            if terminated or truncated:
                env.reset()
        env.close()


def soak(total_steps: int) -> float:
    """Step every registered id with random actions, ``total_steps`` in all; returns the RSS growth (MB) from
    the end of a warm-up to the end.

    The warm-up makes and steps every id once first: a robot's first load allocates memory that stays with the
    process (the Panda's about 60 MB, the hopper's about 30 MB), reused by every later env, so it is not a
    leak; whether it falls inside the soak or before it depends on which tests an xdist worker ran earlier.
    """
    ids = sb3_vic.registered_ids()
    rng = np.random.default_rng(0)
    start, rss_start = time.perf_counter(), rss_mb()
    run_every_id(ids, steps_per_id=20, rng=rng)
    rss_after_warmup = rss_mb()
    per_id = total_steps // len(ids)
    run_every_id(ids, per_id, rng)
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
