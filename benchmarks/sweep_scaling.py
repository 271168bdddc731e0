"""Sweep throughput with 1 and 2 Ray workers: ``python benchmarks/sweep_scaling.py``.

Times one trial's training as a plain :func:`sb3_vic.training.train` call, then runs the same
small sweep (``--trials`` hopper TD3 trials of ``--steps`` steps each) on local Ray with
``--max-workers`` 1 and then 2. It reports trials per hour for each, the sweep's overhead per
trial against the plain run (Ray start-up, the trial's process, its final measurement and the
tar of its folder), and a projection for N nodes of C cores from those measured costs.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import torch

from sb3_vic.sweep import run_sweep
from sb3_vic.training import TrainOptions, run_config, train

ENV = "sb3_vic/Hopper-VariableGain-v0"
STUDY_STEPS = 150_000  # a trial of the hopper study


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--trials", type=int, default=4)
    parser.add_argument("--steps", type=int, default=4000)
    args = parser.parse_args()
    torch.set_num_threads(1)
    config = run_config("td3", ENV, 0, overrides={"n_timesteps": args.steps, "learning_starts": 1000})
    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        train(config, Path(folder) / "run", TrainOptions(args.steps, 1, checkpoint_freq=-1, progress_bar=False,
                                                          device="cpu"))
        plain = time.perf_counter() - start
    print(f"plain sb3_vic.training.train: {plain:.1f} s for {args.steps} steps")
    rates, per_trial = {}, {}
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as folder:
            sweep = {"out": folder, "algo": "td3", "n_timesteps": args.steps, "seeds": list(range(args.trials)),
                     "eval_freq": args.steps, "eval_episodes": 1,
                     "arms": [{"env": ENV, "hyperparams": {"learning_starts": 1000}}]}
            start = time.perf_counter()
            counts = run_sweep(sweep, max_workers=workers)
            seconds = time.perf_counter() - start
            assert counts["done"] == args.trials, counts
            rates[workers] = 3600 * args.trials / seconds
            per_trial[workers] = seconds * workers / args.trials  # core-seconds per trial
            print(f"{workers} worker(s): {args.trials} trials in {seconds:.0f} s = {rates[workers]:.0f} trials/hour")
    print(f"| workers | trials/hour ({args.trials} trials of {args.steps} TD3 steps, Ray start-up included) |")
    print("|---|---|")
    for workers, rate in rates.items():
        print(f"| {workers} | {rate:.0f} |")
    print(f"speed-up with 2 workers: {rates[2] / rates[1]:.2f}x")
    overhead = per_trial[1] - plain
    print(f"overhead per trial, 1 worker: {overhead:.1f} s over the plain run's {plain:.1f} s "
          f"({overhead / plain:.0%}); with 2 workers sharing 2 cores, {per_trial[2]:.1f} core-seconds per trial")
    factor = per_trial[2] / plain  # core-seconds of a trial sharing the node, over the plain run alone
    study = plain * STUDY_STEPS / args.steps  # a study trial's plain training, scaled by its steps
    print(f"projection, trials of {STUDY_STEPS} steps ({study / 60:.0f} min of plain training here), one per core, "
          f"{factor:.2f}x the plain run's time each (this machine's 2-worker cost); nodes share nothing but the "
          "driver, which unpacks each trial's folder in well under a second:")
    print("| nodes x cores | trials/hour |")
    print("|---|---|")
    for nodes in (1, 2, 4, 8):
        print(f"| {nodes} x 2 | {nodes * 2 * 3600 / (study * factor):.1f} |")


if __name__ == "__main__":
    main()
