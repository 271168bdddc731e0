"""Env steps and wall-clock until each trial of a sweep first solves: ``python benchmarks/time_to_solve.py SWEEP_DIR``.

"Solves" means the evaluation callback's episode (one deterministic episode of the current
policy, the same env seed every time, logged as ``eval_metrics/solved`` in ``progress.csv``)
meets the robot's ``solved_criteria``: for the hopper, two hops of 0.1 m on average (its first
hop); for the arm, the circle drawn while pressing. Steps are those of that evaluation
(``evaluations.npz``, so at ``eval_freq`` resolution); seconds are the training's
``time/time_elapsed`` at the first logged row at or after those steps, so they include the
evaluations. Prints one line per trial and, per arm, the median over its trials (a trial that
never solved counts as its whole budget, and the median is given as "more than" where that
decides it).
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

import numpy as np

from sb3_vic.report import load_trials
from sb3_vic.runs import first_solved_step


def first_solved(run_dir: Path) -> tuple[int | None, float | None, int]:
    """(env steps, seconds) of a run's first solved evaluation, (None, None) if none; and its last step."""
    rows = list(csv.DictReader(open(run_dir / "progress.csv")))
    trained = [(int(float(r["time/total_timesteps"])), float(r["time/time_elapsed"])) for r in rows
               if r.get("time/total_timesteps") and r.get("time/time_elapsed")]
    last = trained[-1][0] if trained else 0
    step = first_solved_step(run_dir)
    if step is None or math.isinf(step):
        return None, None, last
    seconds = next((s for n, s in trained if n >= step), trained[-1][1] if trained else None)
    return int(step), seconds, last


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sweep_dir", type=Path)
    args = parser.parse_args()
    arms: dict[str, list[tuple[int | None, float | None, int]]] = {}
    for arm, trials in load_trials(args.sweep_dir).items():
        for trial in trials:
            if trial.get("status") != "done":
                continue
            run_dir = args.sweep_dir / "trials" / trial["trial"] / trial["run_dir"]
            found = first_solved(run_dir)
            arms.setdefault(arm, []).append(found)
            steps, seconds, last = found
            print(f"{arm} seed {trial['seed']}: " + (f"solved after {steps} steps, {seconds:.0f} s" if steps
                                                     else f"not solved in {last} steps"))
    print("\n| arm | trials | solved | median steps to solve | median seconds to solve |\n|---|---|---|---|---|")
    for arm, runs in arms.items():
        solved = [r for r in runs if r[0] is not None]
        if len(solved) * 2 > len(runs):  # a majority solved: the median is a number of steps
            budget = [(r[0], r[1]) if r[0] is not None else (np.inf, np.inf) for r in runs]
            median_steps = f"{np.median([b[0] for b in budget]):.0f}"
            median_seconds = f"{np.median([b[1] for b in budget]):.0f}"
        else:
            median_steps = f"> {max(r[2] for r in runs)}"
            median_seconds = "–"
        print(f"| {arm} | {len(runs)} | {len(solved)} | {median_steps} | {median_seconds} |")


if __name__ == "__main__":
    main()
