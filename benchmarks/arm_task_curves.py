"""Physical learning curves of arm sweeps: ``python benchmarks/arm_task_curves.py SWEEP_DIR [SWEEP_DIR ...] OUT.png``.

Returns of different reward shapes are on different scales, so arms of the arm task are compared
on what the policy does. For each trial it plots the robot's metrics that the evaluation callback
logs at every evaluation (``eval_metrics/<name>`` in ``progress.csv``: one deterministic episode
of the current policy, the same seed each time): circle error (cm), circle progress and mean
|force error| (N), one line per trial, coloured by arm.
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

from sb3_vic.plots import plt
from sb3_vic.runs import evaluation_metrics

PANELS = (("circle_error", "circle error (cm)", 100.0),
          ("circle_progress", "circle progress (1: commanded pace)", 1.0),
          ("force_error", "mean |force error| in contact (N)", 1.0))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sweep_dirs", type=Path, nargs="+")
    parser.add_argument("out", type=Path)
    parser.add_argument("--arm-contains", default="", help="only the arms whose label contains this, e.g. VariableGain")
    parser.add_argument("--seeds", type=int, nargs="+", help="only these seeds (default: all)")
    args = parser.parse_args()
    trials = [json.loads(f.read_text()) | {"folder": f.parent}
              for sweep_dir in args.sweep_dirs for f in sorted((sweep_dir / "trials").glob("*/result.json"))]
    trials = [t for t in trials if args.arm_contains in t["arm"] and (args.seeds is None or t["seed"] in args.seeds)]
    if not trials:
        parser.error(f"no finished trial in {', '.join(map(str, args.sweep_dirs))} matches the filters")
    arms = list(dict.fromkeys(t["arm"] for t in trials))
    colours = dict(zip(arms, plt.rcParams["axes.prop_cycle"].by_key()["color"]))
    words = [set(arm.split(" ")) for arm in arms]
    shared = set.intersection(*words)  # the legend names each arm by what sets it apart
    extra = set.union(*words) - shared
    seeds = Counter(t["arm"] for t in trials)
    legend = {arm: (" ".join(w for w in arm.split(" ") if w not in shared) or "without " + " ".join(sorted(extra)))
              + f" ({seeds[arm]} seeds)" for arm in arms}
    labelled: set[str] = set()
    fig, axes = plt.subplots(1, len(PANELS), figsize=(5.0 * len(PANELS), 3.8))
    for trial in trials:
        evaluations = evaluation_metrics(trial["folder"] / trial["run_dir"])
        steps = [step for step, _ in evaluations]
        label_once = None if trial["arm"] in labelled else legend[trial["arm"]]
        labelled.add(trial["arm"])
        for ax, (key, label, scale) in zip(axes, PANELS):
            values = [metrics.get(key, float("nan")) * scale for _, metrics in evaluations]
            ax.plot(steps, values, color=colours[trial["arm"]], alpha=0.8, label=label_once)
            ax.set_xlabel("env steps")
            ax.set_ylabel(label)
    axes[0].set_ylim(0, 10)
    axes[2].set_ylim(0, 10)
    fig.legend(*axes[0].get_legend_handles_labels(), loc="lower center", ncol=len(arms), fontsize=8)
    names = ", ".join(d.name for d in args.sweep_dirs)
    fig.suptitle(f"{names}: one evaluation episode of the current policy per point")
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    fig.savefig(args.out, dpi=90)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
