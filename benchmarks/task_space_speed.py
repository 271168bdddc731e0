"""What the task-space law at physics rate costs a training run: ``python benchmarks/task_space_speed.py``.

For each robot, ``sb3_vic.train`` on the joint-space variable-gain id and on its Cartesian counterpart
(both forms), side by side in two processes with one torch thread each, so that both see the same load;
the measure is SB3's own ``time/fps`` (env steps per second of ``learn``) after 1000 random steps, seed 0,
with the robot's default learner and backend (the hopper's TD3 on SB3, the arm's SAC on SBX). The goal
(issue 41): a Cartesian run at most 1.3x slower than the joint-space one. It also times one env step of
each id alone (random actions), to show what the law itself costs. Writes the table to
``benchmarks/results/task_space_speed.md``.
"""

from __future__ import annotations

import argparse
import csv
import statistics
import subprocess
import sys
import tempfile
import time
from functools import partial
from pathlib import Path

from training_speed import side_by_side

ROOT = Path(__file__).resolve().parents[1]
#: (joint-space id, Cartesian id): the robot's default learner is used for both
PAIRS = {"hopper": ("sb3_vic/Hopper-VariableGain-v0", "sb3_vic/Hopper-CartesianVariableGain-v0"),
         "arm": ("sb3_vic/KukaCircleHeight-VariableGain-v0", "sb3_vic/KukaCircleHeight-CartesianVariableGain-v0")}


def train_fps(env: str, steps: int, env_kwargs: str | None = None) -> float:
    """SB3's last ``time/fps`` of an ``sb3_vic.train`` run with the id's defaults (no evaluation)."""
    with tempfile.TemporaryDirectory() as folder:
        command = [sys.executable, "-m", "sb3_vic.train", "--env", env, "-n", str(steps), "--seed", "0",
                   "--eval-freq", "-1", "--no-progress", "-f", folder, "--hyperparams", "learning_starts:1000"]
        if env_kwargs:
            command += ["--env-kwargs", env_kwargs]
        subprocess.run(command, check=True, capture_output=True, cwd=ROOT)
        with open(next(Path(folder).rglob("progress.csv"))) as file:
            return float(list(csv.DictReader(file))[-1]["time/fps"])


def env_steps_per_second(env_id: str, seconds: float, **kwargs: object) -> float:
    """Env steps/s of ``env_id`` under uniformly random actions, alone in this process."""
    import gymnasium as gym

    import sb3_vic  # noqa: F401

    env = gym.make(env_id, **kwargs)
    env.reset(seed=0)
    env.action_space.seed(0)
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        steps += 1
        if terminated or truncated:
            env.reset()
    rate = steps / (time.perf_counter() - start)
    env.close()
    return rate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=6000, help="training steps per run (after 1000 random ones)")
    parser.add_argument("--pairs", type=int, default=2, help="side-by-side pairs per robot and form")
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "task_space_speed.md")
    args = parser.parse_args()
    lines = ["# The task-space law's cost to a training run", "",
             f"`python benchmarks/task_space_speed.py --steps {args.steps} --pairs {args.pairs}`, on this project's "
             "2-core CPU machine (no GPU), one torch thread per run; each Cartesian run beside its joint-space "
             "run (SB3's time/fps, env steps per second of learn).", "",
             "| robot | form | joint-space fps | Cartesian fps | slowdown (goal <= 1.3) |", "|---|---|---|---|---|"]
    slowdowns: dict[tuple[str, str], list[float]] = {}
    for robot, (joint_id, cartesian_id) in PAIRS.items():
        for form in ("plain", "operational"):
            for _ in range(args.pairs):
                joint, cartesian = side_by_side(partial(train_fps, joint_id, args.steps),
                                                partial(train_fps, cartesian_id, args.steps, f"form:{form}"))
                slowdowns.setdefault((robot, form), []).append(joint / cartesian)
                lines.append(f"| {robot} | {form} | {joint:.0f} | {cartesian:.0f} | {joint / cartesian:.2f} |")
                print(lines[-1], flush=True)
    lines += ["", "Median slowdown: " + ", ".join(f"{robot} {form} {statistics.median(v):.2f}"
                                                  for (robot, form), v in slowdowns.items()) + ".", "",
              "Env steps/s alone (random actions, 5 s each):", "", "| id | form | env steps/s |", "|---|---|---|"]
    for joint_id, cartesian_id in PAIRS.values():
        lines.append(f"| {joint_id} | joint | {env_steps_per_second(joint_id, 5.0):.0f} |")
        for form in ("plain", "operational"):
            lines.append(f"| {cartesian_id} | {form} | {env_steps_per_second(cartesian_id, 5.0, form=form):.0f} |")
    args.out.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
