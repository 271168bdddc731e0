"""The reality gap of every finished trial of a sweep: its final model under ``evaluate --reality-gap``'s conditions
and under a sweep of perturbation sizes, on the same evaluation seeds for every trial.

    python benchmarks/robustness.py sweeps/results/hopper_randomized    # evaluates the trials not yet measured
    python benchmarks/robustness.py sweeps/results/arm_randomized_height --margin 0.2

Each trial's measurement is kept in ``<trial>/reality_gap.json`` (in git, while the models are not), so run it
as trials finish, on the machine that trained them. The conditions: the robot's ``reality_gaps`` and the
ideal actuator, then one perturbation at a time at growing size: motor strength 0.7-1.0, joint friction 0-2x
the top of the robot's ``actuator_randomization`` preset (Coulomb and viscous together) and a command delay of
0-20 ms. Writes ``<sweep>/report/reality_gap.md`` (per arm: the mean over its trials of each condition's solved
fraction and task return), ``reality_gap.png`` (solved fraction against each perturbation's size, one line an arm)
and, where a parametrisation was trained both with ``actuator=randomized`` and without, or with randomisation both
with the tracking reward and without, the verdicts by the rules of ``sweeps/paper/{hopper,arm}_randomized*.yml``
(``--margin``: the solved fraction "closing the gap" may lose, one seed of the arm's: 0.1 on the hopper's 10 seeds,
0.2 on the arm's 5). The task return is the return less the tracking term's own penalty (``term/tracking``), so
that arms with and without the term compare on the task.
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
RANDOMIZED = "actuator=randomized"  # the arm-label word of a trial trained under the randomisation preset
TRACKING = "-Tracking-"  # the part of an env id, and so of an arm label, that adds the tracking reward
SOLVED_EPISODES = 0.8  # a trial is solved under a condition when 4 of its 5 episodes are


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


def task_return(mean: dict[str, float]) -> float:
    """An episode summary's return less the tracking term's own penalty, where the arm has the term."""
    return mean["return"] - mean.get("term/tracking", 0.0)


def write_report(sweep: Path, measured: list[dict[str, Any]], verdict: list[str]) -> None:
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
                              float(np.mean([task_return(t["conditions"][label]["mean"]) for t in trials])))
                      for label in labels}
        rows.append(f"| {arm} | {len(trials)} | " + " | ".join(f"{s:.0%} · {r:.0f}" for s, r in table[arm].values())
                    + " |")
    out = sweep / "report"
    out.mkdir(exist_ok=True)
    (out / "reality_gap.md").write_text("\n".join([
        f"# The reality gap of {sweep}'s final models", "",
        f"`python benchmarks/robustness.py {sweep}`: each trial's final model on evaluation seeds "
        f"{SEEDS[0]}-{SEEDS[-1]} under each condition; per arm, the mean over its trials of the fraction of "
        "episodes solved (the robot's solved criteria) · the mean task return (the return less the tracking term's "
        "penalty).", "", *rows, "", *verdict]))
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


def parametrisation(arm: str) -> str:
    """``arm``'s label without the randomisation word: the arm it is compared with."""
    return " ".join(word for word in arm.split() if word != RANDOMIZED)


def verdicts(sweep: Path, measured: list[dict[str, Any]], margin: float) -> list[str]:
    """The sweep files' rules, per parametrisation trained with and without randomisation (markdown lines).

    "Closes the gap": the fraction of trials solved under "all of them" trained with randomisation is at least
    the ideal one trained without, minus ``margin``, and P(with > without) on the mean return over the robot's
    reality-gap conditions (every condition but the ideal one and the size sweeps) has a 95 % CI above 0.5.
    "Cost": P(without > with) on the ideal return, claimed where its CI lies above 0.5. "Degrades least":
    P(a smaller drop from ideal to "all of them") between parametrisations that share the tracking setting, trained
    with randomisation. "The tracking term helps" a parametrisation trained with randomisation: with the term,
    P(a smaller drop) has a 95 % CI above 0.5 and the fraction of trials solved under "all of them" is at least the
    one without the term, minus ``margin``.
    Every return here is the task return. A probability needs 2 trials a side: over one, rliable's bootstrap has no
    spread, so its "[1.00, 1.00]" is no interval, and the line says "not read" instead of a verdict."""
    from sb3_vic.report import PROBABILITY_STEP, improvement_probabilities, pair_interval
    from sb3_vic.statistics import Interval

    labels = list(measured[0]["conditions"])
    swept = {label for sizes in SIZES.values() for label in sizes}
    gaps = [label for label in labels if label != "ideal" and label not in swept]
    everything = next(label for label in gaps if label.startswith("all of them"))
    by_parametrisation: dict[str, dict[str, list[dict[str, Any]]]] = {}
    for m in measured:
        side = "with" if RANDOMIZED in m["arm"].split() else "without"
        by_parametrisation.setdefault(parametrisation(m["arm"]), {"with": [], "without": []})[side].append(m)

    def solved(trials: list[dict[str, Any]], label: str) -> float:
        return float(np.mean([t["conditions"][label]["mean"]["solved"] >= SOLVED_EPISODES for t in trials]))

    def returns(trials: list[dict[str, Any]], chosen: list[str]) -> np.ndarray:
        return np.array([np.mean([task_return(t["conditions"][label]["mean"]) for label in chosen]) for t in trials])

    def probability(x: np.ndarray, y: np.ndarray) -> Interval | None:
        """P(x > y) and its 95 % interval; None with fewer than 2 trials a side."""
        if min(len(x), len(y)) < 2:
            return None
        return pair_interval(improvement_probabilities({"x": x, "y": y})[0])

    def shown(found: Interval | None) -> str:
        return "not read (1 trial)" if found is None else found.format(PROBABILITY_STEP)

    def verdict(found: Interval | None, also: bool = True) -> str:
        """"yes" where the CI lies above 0.5 and ``also`` holds, "not read" without a probability."""
        return "not read" if found is None else "yes" if found.low > 0.5 and also else "not shown"

    lines = ["## Verdicts by the sweep file's rules", "",
             f"`python benchmarks/robustness.py {sweep} --margin {margin}`; a trial is solved under a condition when "
             f"{SOLVED_EPISODES:.0%} of its episodes are; the reality-gap conditions: {', '.join(gaps)}.", "",
             "| parametrisation | trials with · without | solved, all of them, with | solved, ideal, without | "
             "P(with > without), reality-gap return | closes the gap | P(without > with), ideal return | cost |",
             "|---|---|---|---|---|---|---|---|"]
    drops = {}
    for name, sides in sorted(by_parametrisation.items()):
        with_, without = sides["with"], sides["without"]
        if with_:
            drops[name] = returns(with_, ["ideal"]) - returns(with_, [everything])
        if not (with_ and without):
            continue
        gap = probability(returns(with_, gaps), returns(without, gaps))
        cost = probability(returns(without, ["ideal"]), returns(with_, ["ideal"]))
        solved_enough = solved(with_, everything) >= solved(without, "ideal") - margin
        lines.append(f"| {name} | {len(with_)} · {len(without)} | {solved(with_, everything):.0%} | "
                     f"{solved(without, 'ideal'):.0%} | {shown(gap)} | {verdict(gap, solved_enough)} | "
                     f"{shown(cost)} | {verdict(cost)} |")
    lines += ["", "Degrades least, trained with randomisation, between parametrisations that share the tracking "
              f"setting: the drop in mean task return from ideal to \"{everything}\"", ""]
    pairs = [(x, y) for i, x in enumerate(drops) for y in list(drops)[i + 1:]
             if (TRACKING in x) == (TRACKING in y)]
    for x, y in pairs:
        lines.append(f"- {x} (mean drop {drops[x].mean():.1f}) against {y} ({drops[y].mean():.1f}): "
                     f"P(a smaller drop) = {shown(probability(-drops[x], -drops[y]))}")
    tracked = [(name, name.replace(TRACKING, "-")) for name in drops if TRACKING in name]
    tracked = [(name, base) for name, base in tracked if base in drops]
    if tracked:
        lines += ["", f"The tracking term, trained with randomisation: the drop in task return from ideal to "
                  f"\"{everything}\" with the term against without it", ""]
    for name, base in tracked:
        with_term = by_parametrisation[name]["with"]
        without_term = by_parametrisation[base]["with"]
        smaller = probability(-drops[name], -drops[base])
        solved_enough = solved(with_term, everything) >= solved(without_term, everything) - margin
        lines.append(f"- {name} ({len(with_term)} trials, mean drop {drops[name].mean():.1f}, solved under "
                     f"{everything}: {solved(with_term, everything):.0%} of trials) against {base} "
                     f"({len(without_term)}, {drops[base].mean():.1f}, {solved(without_term, everything):.0%}): "
                     f"P(a smaller drop with the term) = {shown(smaller)}; "
                     f"helps: {verdict(smaller, solved_enough)}")
    return lines + [""]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sweep", type=Path, help="a sweep's out folder")
    parser.add_argument("--margin", type=float, default=0.1,
                        help="the solved fraction a parametrisation closing the gap may lose (one seed of its arm's)")
    args = parser.parse_args()
    measured = []
    for trial in sorted((args.sweep / "trials").glob("*/result.json")):
        result = measure(trial.parent)
        if result is None:
            print(f"{trial.parent.name}: no final model here (trained elsewhere?), skipped")
        else:
            measured.append(result)
    if measured:
        write_report(args.sweep, measured, verdicts(args.sweep, measured, args.margin))
        print(f"{len(measured)} trials; wrote {args.sweep / 'report' / 'reality_gap.md'}")


if __name__ == "__main__":
    main()
