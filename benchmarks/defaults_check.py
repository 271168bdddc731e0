"""Does each robot's command solve at its defaults? ``python -m sb3_vic.train --env ID --seed S`` with no other
flag, then ``python -m sb3_vic.evaluate`` on its ``best_model.zip`` and ``final_model.zip`` (5 episodes, seeds
0-4) and the robot's solved criteria. Seeds 40-44 by default, which no study used (20-24 checked the defaults
before the hopper's became SBX; the hopper studies used seeds 0-29).

    python benchmarks/defaults_check.py                              # two trainings side by side, resumes
    python benchmarks/defaults_check.py --env sb3_vic/Hopper-VariableGain-v0 --workers 1
    python benchmarks/defaults_check.py --table                      # only rewrite the table from what finished

Each finished seed's evaluation is kept in ``benchmarks/results/defaults_check/<env>/seed_<s>.json`` (with the
training's wall time and the printed first lines); the run folders go to ``/tmp`` (their checkpoints are large).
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

OUT = Path(__file__).parent / "results" / "defaults_check"
RUNS = Path("/tmp/sb3_vic_defaults_check")
SEEDS = (40, 41, 42, 43, 44)
#: the README's quick start and the arm's command; the arm's seeds interleave with the hopper's so that
#: both robots progress when the session ends early
ENV_IDS = ("sb3_vic/KukaCircleHeight-VariableGain-v0", "sb3_vic/Hopper-VariableGain-v0")


def result_path(env_id: str, seed: int) -> Path:
    return OUT / env_id.split("/")[-1] / f"seed_{seed}.json"


def run_one(env_id: str, seed: int) -> None:
    """Train with the defaults, evaluate both saved models, write the seed's JSON."""
    log_folder = RUNS / env_id.split("/")[-1] / f"seed_{seed}"
    if log_folder.exists():  # an earlier attempt that did not finish: start it again
        subprocess.run(["rm", "-rf", str(log_folder)], check=True)
    start = time.perf_counter()
    train = subprocess.run([sys.executable, "-m", "sb3_vic.train", "--env", env_id, "--seed", str(seed),
                            "--no-progress", "-f", str(log_folder)], capture_output=True, text=True)
    wall = time.perf_counter() - start
    if train.returncode != 0:
        raise RuntimeError(f"{env_id} seed {seed}: {train.stderr[-2000:]}")
    (run,) = log_folder.glob("*/*")
    config = (run / "config.yml").read_text()
    result = {"env_id": env_id, "seed": seed, "train_wall_s": round(wall, 1), "backend": backend_of(config),
              "first_lines": train.stdout.splitlines()[:4], "config": config}
    for model in ("best_model", "final_model"):
        out = run / f"evaluation_{model}"
        evaluate = subprocess.run([sys.executable, "-m", "sb3_vic.evaluate", "--model", str(run / f"{model}.zip"),
                                   "--episodes", "5", "--out", str(out)], capture_output=True, text=True)
        if evaluate.returncode != 0:
            raise RuntimeError(f"{env_id} seed {seed} {model}: {evaluate.stderr[-2000:]}")
        (metrics,) = json.loads((out / "metrics.json").read_text()).values()
        result[model] = metrics["mean"]
    path = result_path(env_id, seed)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(result, indent=2) + "\n")
    print(f"{env_id} seed {seed}: {wall:.0f} s, solved {result['best_model']['solved']:.1f} (best), "
          f"{result['final_model']['solved']:.1f} (final)", flush=True)


def backend_of(config_text: str) -> str:
    """The backend a run trained on, from its config.yml's text (runs before backends were recorded: SB3)."""
    for line in config_text.splitlines():
        if line.startswith("backend:"):
            return line.split(":", 1)[1].strip()
    return "sb3"


def write_table() -> None:
    """Every finished seed on disk, grouped by env id and backend (the defaults change; the record stays)."""
    lines = ["| env id | backend | seed | training (min) | solved, best_model (of 5 episodes) | solved, final_model "
             "| return (best) |",
             "|---|---|---|---|---|---|---|"]
    groups: dict[tuple[str, str], list[dict]] = {}
    for env_id in ENV_IDS:
        for path in sorted(result_path(env_id, 0).parent.glob("seed_*.json"), key=lambda p: int(p.stem[5:])):
            r = json.loads(path.read_text())
            groups.setdefault((env_id, backend_of(r["config"])), []).append(r)
    summary = []
    for (env_id, backend), done in groups.items():
        for r in done:
            lines.append(f"| {env_id} | {backend} | {r['seed']} | {r['train_wall_s'] / 60:.1f} | "
                         f"{r['best_model']['solved']:.1f} | {r['final_model']['solved']:.1f} | "
                         f"{r['best_model']['return']:.1f} |")
        solved_seeds = sum(r["best_model"]["solved"] >= 0.8 for r in done)
        minutes = np.median([r["train_wall_s"] / 60 for r in done])
        seeds = f"{done[0]['seed']}-{done[-1]['seed']}"
        summary.append(f"- {env_id} on {backend} (seeds {seeds}): {solved_seeds} of {len(done)} seeds solve (at "
                       f"least 4 of 5 evaluation episodes meet the solved criteria, best_model.zip); median training "
                       f"{minutes:.1f} min")
    (OUT / "table.md").write_text("\n".join(["# Defaults check (benchmarks/defaults_check.py)", "",
                                             *summary, "", *lines]) + "\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--table", action="store_true", help="only rewrite table.md")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--env", nargs="+", default=list(ENV_IDS), choices=ENV_IDS, help="the commands to check")
    parser.add_argument("--seeds", nargs="+", type=int, default=list(SEEDS))
    args = parser.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    if not args.table:
        todo = [(env_id, seed) for seed in args.seeds for env_id in args.env if not result_path(env_id, seed).exists()]
        with ThreadPoolExecutor(args.workers) as pool:
            for future in [pool.submit(run_one, *job) for job in todo]:
                future.result()
    write_table()


if __name__ == "__main__":
    main()
