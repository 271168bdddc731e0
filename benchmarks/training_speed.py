"""Training throughput, measured side by side in one run: ``python benchmarks/training_speed.py``.

Levers: network size, ``train_freq``/``gradient_steps``, vectorised envs, fused Adam and torch
threads through ``sb3_vic.train --hyperparams``, and SBX's TD3 (JAX) with the same
hyperparameters (``pip install sbx-rl``); (d) ``sb3_vic.train`` against ``rl_zoo3.train`` on the
same id and config.

Each run trains ``--steps`` env steps of TD3 on ``--env`` after 1000 random steps, with seed 0
(the zoo draws a random seed by default, and the physics' cost depends on the states a run
visits), and reports SB3's own ``time/fps`` (env steps per second of ``learn``, start-up
excluded). Each row runs side by side with its reference, one torch thread each, so that both
see the same load on this shared machine; only the thread-count row runs alone.
"""

from __future__ import annotations

import argparse
import csv
import re
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from functools import partial
from pathlib import Path
from typing import Callable

ROOT = Path(__file__).resolve().parents[1]
TRAINING_ENV = "sb3_vic/Hopper-VariableGain-v0"  # the id every training comparison uses by default


def sb3_vic_fps(env: str, steps: int, hyperparams: list[str], threads: int = 1,
                launcher: tuple[str, ...] = ("-m", "sb3_vic.train"), checkpoint_freq: int = 10000) -> float:
    """SB3's time/fps of an ``sb3_vic.train`` run (checkpoints included); ``launcher`` is how Python starts it."""
    with tempfile.TemporaryDirectory() as folder:
        subprocess.run([sys.executable, *launcher, "--algo", "td3", "--env", env, "-n", str(steps),
                        "--seed", "0", "--eval-freq", "-1", "--no-progress", "-f", folder,
                        "--checkpoint-freq", str(checkpoint_freq), "--num-threads", str(threads),
                        "--hyperparams", "learning_starts:1000", *hyperparams],
                       check=True, capture_output=True)
        with open(next(Path(folder).rglob("progress.csv"))) as file:
            return float(list(csv.DictReader(file))[-1]["time/fps"])


def zoo_fps(env: str, steps: int, threads: int) -> float:
    out = subprocess.run([sys.executable, "-m", "rl_zoo3.train", "--algo", "td3", "--env", env, "--gym-packages",
                          "sb3_vic", "--conf-file", str(ROOT / "zoo_configs" / "td3.yml"), "-n", str(steps),
                          "--eval-freq", "-1", "--num-threads", str(threads), "-f", tempfile.mkdtemp(), "--seed", "0",
                          "--hyperparams", "learning_starts:1000"], check=True, capture_output=True, text=True).stdout
    return float(re.findall(r"\|\s+fps\s+\|\s+(\d+)", out)[-1])


def side_by_side(first: Callable[[], float], second: Callable[[], float]) -> tuple[float, float]:
    """Both measurements at once, each in its own process, so both see the same load on the machine."""
    with ProcessPoolExecutor(2) as pool:
        futures = pool.submit(first), pool.submit(second)
        return futures[0].result(), futures[1].result()


def versus_zoo(env: str, steps: int, pairs: int) -> list[tuple[float, float]]:
    """(d): ``pairs`` times, ``sb3_vic.train`` and ``rl_zoo3.train`` side by side (one torch thread
    each), as (sb3_vic, rl_zoo3) time/fps pairs. Runs one after the other moved by 5-8% here."""
    return [side_by_side(partial(sb3_vic_fps, env, steps, []), partial(zoo_fps, env, steps, 1)) for _ in range(pairs)]


def checkpoint_cost(env: str, steps: int, pairs: int) -> None:
    """``pairs`` times, the default run (a checkpoint every 10k steps) beside one without periodic
    checkpoints; prints their time/fps and the cost."""
    results = [side_by_side(partial(sb3_vic_fps, env, steps, []), partial(sb3_vic_fps, env, steps, [],
                                                                          checkpoint_freq=-1)) for _ in range(pairs)]
    print(f"\nPeriodic checkpoints: TD3 on {env}, {steps} steps, a checkpoint every 10k steps (model, 200k-transition "
          "replay buffer) against none, side by side, one torch thread each (SB3's time/fps)\n")
    print("| with checkpoints | without | cost |")
    print("|---|---|---|")
    for with_, without in results:
        print(f"| {with_:.0f} | {without:.0f} | {1 - with_ / without:.1%} |")
    costs = sorted(1 - w / wo for w, wo in results)
    print(f"\nmedian cost {statistics.median(costs):.1%}")


def print_versus_zoo(env: str, steps: int, pairs: list[tuple[float, float]]) -> None:
    ratios = sorted(ours / zoo for ours, zoo in pairs)
    print(f"\n(d) TD3 on {env}, {steps} steps after 1000 random ones, {len(pairs)} pairs of runs side by side, "
          "one torch thread each (SB3's time/fps)\n")
    print("| sb3_vic.train | rl_zoo3.train | sb3_vic / rl_zoo3 (goal >= 1.0) |")
    print("|---|---|---|")
    for ours, zoo in pairs:
        print(f"| {ours:.0f} | {zoo:.0f} | {ours / zoo:.2f} |")
    print(f"\nmedian ratio {statistics.median(ratios):.2f}, range {ratios[0]:.2f}-{ratios[-1]:.2f}")


def direct_fps(env: str, steps: int, backend: str) -> float:
    """TD3 built in this process from ``sbx`` or ``stable_baselines3`` (with the implementations
    ``sb3_vic.train`` picks), timed after 1200 warm-up steps."""
    import gymnasium as gym
    import numpy as np
    import torch
    from stable_baselines3.common.noise import NormalActionNoise

    import sb3_vic  # noqa: F401
    from sb3_vic.training import with_fast_implementations

    policy = {"policy": "MlpPolicy", "policy_kwargs": {"net_arch": [64, 64]}}
    if backend == "sbx":
        from sbx import TD3
    else:
        from stable_baselines3 import TD3
        policy = with_fast_implementations(policy)
    torch.set_num_threads(1)
    train_env = gym.make(env)
    n = train_env.action_space.shape[0]
    noise = NormalActionNoise(np.zeros(n), 0.3 * np.ones(n))
    model = TD3(env=train_env, learning_rate=1e-3, buffer_size=200000, learning_starts=1000, batch_size=256,
                gamma=0.98, train_freq=1, gradient_steps=1, action_noise=noise, seed=0, **policy)
    model.learn(1200)  # SBX compiles here, outside the timing
    start = time.perf_counter()
    model.learn(steps, reset_num_timesteps=False)
    return steps / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--env", default=TRAINING_ENV)
    parser.add_argument("--steps", type=int, default=6000)
    parser.add_argument("--skip-sbx", action="store_true")
    parser.add_argument("--pairs", type=int, default=3, help="(d): sb3_vic.train / rl_zoo3.train pairs side by side")
    parser.add_argument("--only", choices=["zoo", "checkpoints"], help="run only (d), or only the checkpoint cost")
    parser.add_argument("--checkpoint-steps", type=int, default=20000)
    args = parser.parse_args()
    if args.only == "zoo":
        print_versus_zoo(args.env, args.steps, versus_zoo(args.env, args.steps, args.pairs))
        return
    if args.only == "checkpoints":
        checkpoint_cost(args.env, args.checkpoint_steps, args.pairs)
        return
    env, steps = args.env, args.steps
    default = partial(sb3_vic_fps, env, steps, [])
    levers = {
        "[256, 256] networks": ["policy_kwargs:dict(net_arch=[256,256])"],
        "[400, 300] networks (rl_zoo3's PyBullet default)": ["policy_kwargs:dict(net_arch=[400,300])"],
        "train_freq 4, gradient_steps 4": ["train_freq:4", "gradient_steps:4"],
        "2 envs (DummyVecEnv), gradient_steps 2": ["n_envs:2", "gradient_steps:2"],
        "fused Adam (not bit for bit the same)":
            ["policy_kwargs:dict(net_arch=[64, 64], optimizer_kwargs=dict(fused=True))"],
    }
    rows = {name: side_by_side(partial(sb3_vic_fps, env, steps, hyperparams), default)
            for name, hyperparams in levers.items()}
    alone = default(), sb3_vic_fps(env, steps, [], threads=2)
    rows["2 torch threads (this pair ran alone, one after the other)"] = alone[1], alone[0]
    if not args.skip_sbx:
        rows["SBX TD3 (JAX), in-process after warm-up, against SB3 TD3 the same way"] = side_by_side(
            partial(direct_fps, env, steps, "sbx"), partial(direct_fps, env, steps, "sb3"))
    print(f"\nTD3 on {env}, {steps} steps after 1000 random ones; env steps/s of learn (SB3's time/fps). Each row ran "
          "side by side with the reference, one torch thread each: sb3_vic.train's default config ([64, 64]).\n")
    print("| setup | env steps/s | reference, at the same time | ratio |")
    print("|---|---|---|---|")
    for name, (fps, reference) in rows.items():
        print(f"| {name} | {fps:.0f} | {reference:.0f} | {fps / reference:.2f} |")
    if args.pairs > 0:
        print_versus_zoo(env, steps, versus_zoo(env, steps, args.pairs))


if __name__ == "__main__":
    main()
