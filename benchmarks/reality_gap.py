"""Each arm of a sweep under the robot's reality-gap conditions: ``python benchmarks/reality_gap.py SWEEP_DIR``.

Every finished trial's final model runs ``--episodes`` deterministic episodes (env seeds from
20,000) under the ideal simulator and under each of its robot's ``reality_gaps`` (the
conditions of ``python -m sb3_vic.evaluate --reality-gap``). Prints, per arm and condition, the
mean over trials of each trial's mean return and of the robot's headline metrics, with the
change against the ideal simulator, as Markdown; writes it with the raw numbers to
``SWEEP_DIR/reality_gap.md`` and ``reality_gap.json``.
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

import numpy as np

from sb3_vic.evaluation import episode_metrics, evaluate_model, run_config_of, summary
from sb3_vic.registration import robot_class

SEED = 20_000


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sweep_dir", type=Path)
    parser.add_argument("--episodes", type=int, default=5)
    parser.add_argument("--metrics", nargs="+", default=["return", "hops", "jump_height_mean", "peak_force_bw",
                                                         "solved"])
    args = parser.parse_args()
    seeds = list(range(SEED, SEED + args.episodes))
    per_arm: dict[str, dict[str, list[dict[str, float]]]] = defaultdict(lambda: defaultdict(list))
    for result_file in sorted((args.sweep_dir / "trials").glob("*/result.json")):
        record = json.loads(result_file.read_text())
        model = result_file.parent / record["run_dir"] / "final_model.zip"
        env_id = run_config_of(model)["env_id"]
        conditions = {"ideal": {"actuator": None}, **robot_class(env_id).reality_gaps}
        for label, overrides in conditions.items():
            _, episodes = evaluate_model(model, None, overrides, seeds)
            per_arm[record["arm"]][label].append(summary([episode_metrics(e) for e in episodes]))
    lines = [f"Final models, {args.episodes} episodes each (env seeds {seeds[0]}-{seeds[-1]}); mean over trials "
             "[change against the ideal simulator].", "",
             "| arm | trials | condition | " + " | ".join(args.metrics) + " |",
             "|---" * (len(args.metrics) + 3) + "|"]
    raw = {}
    for arm, conditions in per_arm.items():
        means = {label: {k: float(np.mean([t[k] for t in trials])) for k in args.metrics}
                 for label, trials in conditions.items()}
        raw[arm] = {label: {"mean": means[label], "trials": trials} for label, trials in conditions.items()}
        for label, values in means.items():
            cells = [f"{values[k]:.2f}" + ("" if label == "ideal" else f" [{values[k] - means['ideal'][k]:+.2f}]")
                     for k in args.metrics]
            lines.append(f"| {arm} | {len(conditions[label])} | {label} | " + " | ".join(cells) + " |")
    table = "\n".join(lines)
    print(table)
    (args.sweep_dir / "reality_gap.md").write_text(table + "\n")
    (args.sweep_dir / "reality_gap.json").write_text(json.dumps(raw, indent=2) + "\n")


if __name__ == "__main__":
    main()
