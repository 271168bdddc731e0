"""The reality gap of every finished trial of a sweep: its final model under ``evaluate --reality-gap``'s conditions
and under a sweep of perturbation sizes, on the same evaluation seeds for every trial.

    python benchmarks/robustness.py sweeps/results/hopper_randomized    # evaluates the trials not yet measured

Each trial's measurement is kept in ``<trial>/reality_gap.json`` (in git, while the models are not), so run it
as trials finish, on the machine that trained them. The conditions: the robot's ``reality_gaps`` and the
ideal actuator, then one perturbation at a time at growing size: motor strength 0.7-1.0, joint friction 0-2x
the top of the robot's ``actuator_randomization`` preset (Coulomb and viscous together) and a command delay of
0-20 ms. Writes ``<sweep>/report/reality_gap.md`` (per arm: the mean over its trials of each condition's solved
fraction and return) and ``reality_gap.png`` (solved fraction against each perturbation's size, one line an arm).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np

SEEDS = [0, 1, 2, 3, 4]
STRENGTHS = (0.7, 0.8, 0.9, 1.0)
FRICTION_SCALES = (0.0, 0.5, 1.0, 2.0)
DELAYS_MS = (0, 5, 10, 20)


#: the labels of each perturbation's sizes, in order
SIZES = {"strength": [f"strength {s:.1f}" for s in STRENGTHS],
         "friction": [f"friction {f:.1f}x" for f in FRICTION_SCALES],
         "delay": [f"delay {d} ms" for d in DELAYS_MS]}


def conditions(env_id: str) -> dict[str, dict[str, Any]]:
    """Label -> env kwargs of each condition, for ``env_id``'s robot."""
    import gymnasium as gym

    from sb3_vic.registration import robot_class

    robot = robot_class(env_id)
    env = gym.make(env_id)
    physics_dt = env.unwrapped.physics_dt
    env.close()
    preset = robot.actuator_randomization
    found = {"ideal": {"actuator": None}, **robot.reality_gaps}
    found |= {label: {"actuator": {"strength": s}} for label, s in zip(SIZES["strength"], STRENGTHS)}
    coulomb, viscous = preset["coulomb_range"][1], preset["viscous_range"][1]
    found |= {label: {"actuator": {"coulomb": f * coulomb, "viscous": f * viscous}}
              for label, f in zip(SIZES["friction"], FRICTION_SCALES)}
    found |= {label: {"actuator": {"delay": int(round(d / 1000 / physics_dt))}}
              for label, d in zip(SIZES["delay"], DELAYS_MS)}
    return found


def measure(trial: Path) -> dict[str, Any] | None:
    """``trial``'s final model under every condition (written to its ``reality_gap.json``), or None without a model."""
    from sb3_vic.evaluation import episode_metrics, episodes_by_condition, run_config_of, summary

    out = trial / "reality_gap.json"
    if out.exists():
        return json.loads(out.read_text())
    result = json.loads((trial / "result.json").read_text())
    model = trial / result["run_dir"] / "final_model.zip"
    if not model.exists():
        return None
    env_id = run_config_of(model)["env_id"]
    chosen = conditions(env_id)
    episodes = episodes_by_condition(model, None, {}, chosen, SEEDS)
    measured = {"arm": result["arm"], "seed": result["seed"], "env_id": env_id, "seeds": SEEDS,
                "conditions": {label: {"overrides": chosen[label],
                                       "mean": summary([episode_metrics(e) for e in episodes[label]])}
                               for label in chosen}}
    out.write_text(json.dumps(measured, indent=2, default=str) + "\n")
    return measured


def write_report(sweep: Path, measured: list[dict[str, Any]]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    arms = sorted({m["arm"] for m in measured})
    labels = list(measured[0]["conditions"])
    rows = ["| arm | trials | " + " | ".join(labels) + " |", "|---|---|" + "---|" * len(labels)]
    table: dict[str, dict[str, tuple[float, float]]] = {}
    for arm in arms:
        trials = [m for m in measured if m["arm"] == arm]
        table[arm] = {label: (float(np.mean([t["conditions"][label]["mean"]["solved"] for t in trials])),
                              float(np.mean([t["conditions"][label]["mean"]["return"] for t in trials])))
                      for label in labels}
        rows.append(f"| {arm} | {len(trials)} | " + " | ".join(f"{s:.0%} · {r:.0f}" for s, r in table[arm].values())
                    + " |")
    out = sweep / "report"
    out.mkdir(exist_ok=True)
    (out / "reality_gap.md").write_text("\n".join([
        f"# The reality gap of {sweep}'s final models", "",
        f"`python benchmarks/robustness.py {sweep}`: each trial's final model on evaluation seeds "
        f"{SEEDS[0]}-{SEEDS[-1]} under each condition; per arm, the mean over its trials of the fraction of "
        "episodes solved (the robot's solved criteria) · the mean return.", "", *rows, ""]))
    axes_of = (("strength", STRENGTHS, "motor strength"),
               ("friction", FRICTION_SCALES, "friction (x the preset's top)"),
               ("delay", DELAYS_MS, "command delay (ms)"))
    figure, axes = plt.subplots(1, 3, figsize=(13, 3.8), sharey=True)
    for axis, (prefix, sizes, title) in zip(axes, axes_of):
        chosen = SIZES[prefix]
        for arm in arms:
            axis.plot(sizes, [table[arm][label][0] for label in chosen], marker="o", label=arm)
        axis.set_xlabel(title)
        axis.set_ylim(-0.05, 1.05)
    axes[0].set_ylabel("fraction of episodes solved")
    axes[0].legend(fontsize=6, loc="lower left")
    figure.tight_layout()
    figure.savefig(out / "reality_gap.png", dpi=120)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sweep", type=Path, help="a sweep's out folder")
    args = parser.parse_args()
    measured = []
    for trial in sorted((args.sweep / "trials").glob("*/result.json")):
        result = measure(trial.parent)
        if result is None:
            print(f"{trial.parent.name}: no final model here (trained elsewhere?), skipped")
        else:
            measured.append(result)
    if measured:
        write_report(args.sweep, measured)
        print(f"{len(measured)} trials; wrote {args.sweep / 'report' / 'reality_gap.md'}")


if __name__ == "__main__":
    main()
