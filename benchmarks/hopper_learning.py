"""TD3 on the hopper under the three parametrisations: train, then measure the gaits.

    python benchmarks/hopper_learning.py --seeds 0 1 2 --n-timesteps 60000 --workers 2

Each training is one ``python -m sb3_vic.train`` run (one torch thread each, ``--workers``
side by side); each final model is then rolled out deterministically on ``--eval-seeds``.
Prints a Markdown table and writes it, with the raw numbers, under ``--out``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
from stable_baselines3 import TD3

from sb3_vic.evaluation import hop_metrics, rollout

CONTROLS = ("VariableGain", "FixedGain", "Torque")


def train(control: str, seed: int, n_timesteps: int, log_folder: Path) -> tuple[Path, float]:
    env_id = f"sb3_vic/Hopper-{control}-v0"
    command = [sys.executable, "-m", "sb3_vic.train", "--algo", "td3", "--env", env_id, "--seed", str(seed),
               "-n", str(n_timesteps), "-f", str(log_folder / f"seed{seed}"), "--no-progress"]
    start = time.perf_counter()
    out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    run_dir = Path(out.strip().splitlines()[-1].removeprefix("run saved in "))
    return run_dir, time.perf_counter() - start


def evaluate(run_dir: Path, control: str, eval_seeds: list[int]) -> dict[str, float]:
    model = TD3.load(run_dir / "final_model.zip", device="cpu")
    rows = []
    for seed in eval_seeds:
        episode_return, infos, dt = rollout(model, f"sb3_vic/Hopper-{control}-v0", seed)
        rows.append({"return": episode_return, **hop_metrics(infos, dt)})
    return {key: float(np.mean([row[key] for row in rows])) for key in rows[0]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--n-timesteps", type=int, default=60000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--eval-seeds", type=int, nargs="+", default=[100, 101, 102, 103, 104])
    parser.add_argument("--out", type=Path, default=Path("benchmarks/results/hopper_learning"))
    args = parser.parse_args()
    jobs = [(control, seed) for control in CONTROLS for seed in args.seeds]
    with ThreadPoolExecutor(args.workers) as pool:
        runs = list(pool.map(lambda job: train(*job, args.n_timesteps, args.out / "runs"), jobs))
    results = [{"control": control, "seed": seed, "run_dir": str(run_dir), "train_seconds": seconds,
                **evaluate(run_dir, control, args.eval_seeds)}
               for (control, seed), (run_dir, seconds) in zip(jobs, runs)]
    lines = [f"TD3, {args.n_timesteps} env steps per run; each row is one training, evaluated on env seeds "
             f"{args.eval_seeds} (means over those episodes).", "",
             "| env id | seed | return | hops / episode | jump height (m) | peak force (body weights) | train time (s) |",
             "|---|---|---|---|---|---|---|"]
    for r in results:
        lines.append(f"| sb3_vic/Hopper-{r['control']}-v0 | {r['seed']} | {r['return']:.0f} | {r['hops']:.1f} | "
                     f"{r['jump_height_mean']:.3f} | {r['peak_force_bw']:.1f} | {r['train_seconds']:.0f} |")
    table = "\n".join(lines)
    print(table)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "table.md").write_text(table + "\n")
    (args.out / "results.json").write_text(json.dumps(results, indent=2) + "\n")


if __name__ == "__main__":
    main()
