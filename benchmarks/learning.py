"""TD3 on one task under the three parametrisations: train, then measure what the policies do.

    python benchmarks/learning.py --task Hopper --seeds 0 1 2 --n-timesteps 60000
    python benchmarks/learning.py --task KukaCircleHeight --seeds 0 1 --n-timesteps 100000

Each training is one ``python -m sb3_vic.train`` run (one torch thread each, ``--workers``
side by side); on the arm, seed ``s`` draws circle ``s % 6`` (the paper trained each
controller on different circles). Each final model is then rolled out deterministically on
``--eval-seeds``: hop metrics on the hopper, circle and force metrics on the arm. Prints a
Markdown table and writes it, with the raw numbers, under ``--out``.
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

from sb3_vic.evaluation import episode_metrics, rollout

CONTROLS = ("VariableGain", "FixedGain", "Torque")
COLUMNS = {  # metric key -> (column title, format)
    "Hopper": {"hops": ("hops / episode", ".1f"), "jump_height_mean": ("jump height (m)", ".3f"),
               "peak_force_bw": ("peak force (body weights)", ".1f")},
    "Kuka": {"circle_error": ("circle error (m)", ".3f"), "force_error": ("mean abs force error (N)", ".2f"),
             "in_contact": ("in contact", ".2f"), "solved": ("solved", ".2f")},
}


def env_kwargs(task: str, seed: int) -> dict[str, int]:
    return {"circle": seed % 6} if task.startswith("Kuka") else {}


def train(task: str, control: str, seed: int, n_timesteps: int, log_folder: Path) -> tuple[Path, float]:
    env_id = f"sb3_vic/{task}-{control}-v0"
    command = [sys.executable, "-m", "sb3_vic.train", "--algo", "td3", "--env", env_id, "--seed", str(seed),
               "-n", str(n_timesteps), "-f", str(log_folder / f"seed{seed}"), "--no-progress"]
    if env_kwargs(task, seed):
        command += ["--env-kwargs", *(f"{k}:{v}" for k, v in env_kwargs(task, seed).items())]
    start = time.perf_counter()
    out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    run_dir = Path(out.strip().splitlines()[-1].removeprefix("run saved in "))
    return run_dir, time.perf_counter() - start


def evaluate(run_dir: Path, task: str, control: str, seed: int, eval_seeds: list[int]) -> dict[str, float]:
    model = TD3.load(run_dir / "final_model.zip", device="cpu")
    rows = []
    for eval_seed in eval_seeds:
        env_id = f"sb3_vic/{task}-{control}-v0"
        rows.append(episode_metrics(rollout(model, env_id, eval_seed, env_kwargs(task, seed))))
    return {key: float(np.mean([row[key] for row in rows])) for key in rows[0]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--task", default="Hopper", help="Hopper, KukaCircle, KukaCircleHeight, ...")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--n-timesteps", type=int, default=60000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--eval-seeds", type=int, nargs="+", default=[100, 101, 102, 103, 104])
    parser.add_argument("--out", type=Path, help="default: benchmarks/results/<task>_learning")
    args = parser.parse_args()
    out = args.out or Path(f"benchmarks/results/{args.task.lower()}_learning")
    columns = COLUMNS["Hopper" if args.task == "Hopper" else "Kuka"]
    jobs = [(control, seed) for control in CONTROLS for seed in args.seeds]
    with ThreadPoolExecutor(args.workers) as pool:
        runs = list(pool.map(lambda job: train(args.task, *job, args.n_timesteps, out / "runs"), jobs))
    results = [{"control": control, "seed": seed, "run_dir": str(run_dir), "train_seconds": seconds,
                **evaluate(run_dir, args.task, control, seed, args.eval_seeds)}
               for (control, seed), (run_dir, seconds) in zip(jobs, runs)]
    lines = [f"TD3, {args.n_timesteps} env steps per run; each row is one training, evaluated on env seeds "
             f"{args.eval_seeds} (means over those episodes).", "",
             "| env id | seed | return | " + " | ".join(title for title, _ in columns.values()) + " | train time (s) |",
             "|---" * (len(columns) + 4) + "|"]
    for r in results:
        cells = " | ".join(f"{r[key]:{fmt}}" for key, (_, fmt) in columns.items())
        lines.append(f"| sb3_vic/{args.task}-{r['control']}-v0 | {r['seed']} | {r['return']:.0f} | {cells} | "
                     f"{r['train_seconds']:.0f} |")
    table = "\n".join(lines)
    print(table)
    out.mkdir(parents=True, exist_ok=True)
    (out / "table.md").write_text(table + "\n")
    (out / "results.json").write_text(json.dumps(results, indent=2) + "\n")


if __name__ == "__main__":
    main()
