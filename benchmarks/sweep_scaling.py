"""Sweep throughput with 1 and 2 Ray workers: ``python benchmarks/sweep_scaling.py``.

Runs the same small sweep (``--trials`` hopper TD3 trials of ``--steps`` steps each) on local
Ray with ``--max-workers`` 1 and then 2, and reports trials per hour for each.
"""

from __future__ import annotations

import argparse
import tempfile
import time

from sb3_vic.sweep import run_sweep


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--trials", type=int, default=4)
    parser.add_argument("--steps", type=int, default=4000)
    args = parser.parse_args()
    rates = {}
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as folder:
            sweep = {"out": folder, "algo": "td3", "n_timesteps": args.steps, "seeds": list(range(args.trials)),
                     "eval_freq": args.steps, "eval_episodes": 1,
                     "arms": [{"env": "sb3_vic/Hopper-VariableGain-v0", "hyperparams": {"learning_starts": 1000}}]}
            start = time.perf_counter()
            counts = run_sweep(sweep, max_workers=workers)
            seconds = time.perf_counter() - start
            assert counts["done"] == args.trials, counts
            rates[workers] = 3600 * args.trials / seconds
            print(f"{workers} worker(s): {args.trials} trials in {seconds:.0f} s = {rates[workers]:.0f} trials/hour")
    print(f"| workers | trials/hour ({args.trials} trials of {args.steps} TD3 steps, Ray start-up included) |")
    print("|---|---|")
    for workers, rate in rates.items():
        print(f"| {workers} | {rate:.0f} |")
    print(f"speed-up with 2 workers: {rates[2] / rates[1]:.2f}x")


if __name__ == "__main__":
    main()
