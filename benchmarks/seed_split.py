"""Compare a pooled sweep's trials by seed range, per arm: ``python benchmarks/seed_split.py SWEEP_DIR --below 10``.

A study extended with new seeds (for example ``sweeps/results/hopper_study_30``, whose seeds 0-9 are the
hopper study's SB3 trials and 10-29 SBX groups) pools them when a check allows it; this prints, for each
arm, the final scores' mean with its 95 % CI for seeds under ``--below`` and for the rest, and P(rest >
under) on final scores (rliable's probability of improvement, as ``sb3_vic.report`` computes it), so that
an effect of whatever differs between the two ranges stays visible.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from sb3_vic.report import (
    PROBABILITY_STEP,
    SCORE_STEP,
    improvement_probabilities,
    interval_estimates,
    load_trials,
    pair_interval,
)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep_dir", type=Path)
    parser.add_argument("--below", type=int, required=True, help="seeds under this form the first range")
    args = parser.parse_args()
    for arm, trials in load_trials(args.sweep_dir).items():
        finals = {f"seeds >= {args.below}": np.array([t["final"] for t in trials if int(t["seed"]) >= args.below]),
                  f"seeds < {args.below}": np.array([t["final"] for t in trials if int(t["seed"]) < args.below])}
        if any(len(scores) == 0 for scores in finals.values()):
            print(f"{arm}: no trials on one side of seed {args.below}")
            continue
        means = interval_estimates(finals, "mean")
        probability = pair_interval(improvement_probabilities(finals)[0]).format(PROBABILITY_STEP)
        sides = "; ".join(f"{name}: {len(scores)} trials, mean {means[name].format(SCORE_STEP)}"
                          for name, scores in finals.items())
        print(f"{arm}: {sides}; P(seeds >= {args.below} > seeds < {args.below}) = {probability}")

if __name__ == "__main__":
    main()
