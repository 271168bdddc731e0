"""How far each trial's joints stay from its targets: ``python benchmarks/tracking_error.py SWEEP_DIR``.

For every finished trial that saved its final episode (``final_episode.npz``, one deterministic
episode of the final model on the first final-measurement seed), the episode's ``tracking_error``:
the RMS over env steps and joints of ``q_des^t - q^{t+1}`` (rad), the distance the tracking reward
penalises and the paper's Fig. 5 plots. Prints one line per trial and, per arm, the median and
range over its trials. Trials recorded before the sweep saved final episodes are skipped and
counted.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from sb3_vic.evaluation import load_episode, tracking_error
from sb3_vic.registration import robot_class
from sb3_vic.report import load_trials
from sb3_vic.runs import read_run_config
from sb3_vic.sweep import FINAL_EPISODE


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sweep_dir", type=Path)
    args = parser.parse_args()
    print("| arm | trials with a final episode | median tracking error (rad) | range |\n|---|---|---|---|")
    for arm, trials in load_trials(args.sweep_dir).items():
        errors = []
        for trial in trials:
            run_dir = args.sweep_dir / "trials" / trial["trial"] / trial["run_dir"]
            if (run_dir / FINAL_EPISODE).exists():
                robot = robot_class(read_run_config(run_dir)["env_id"])
                errors.append(tracking_error(load_episode(run_dir / FINAL_EPISODE, robot).infos))
        finite = [e for e in errors if np.isfinite(e)]
        cells = (f"{np.median(finite):.2f} | {min(finite):.2f}-{max(finite):.2f}" if finite
                 else "– (no targets) | –" if errors else "– | –")
        print(f"| {arm} | {len(errors)} of {len(trials)} | {cells} |")


if __name__ == "__main__":
    main()
