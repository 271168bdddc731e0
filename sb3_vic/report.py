"""Aggregate a sweep into the paper's figures and a table: ``python -m sb3_vic.report SWEEP_DIR``.

For each arm (algo, env id, env kwargs) it reads every finished trial's ``evaluations.npz``
and writes to ``SWEEP_DIR/report/``:

- ``final_scores.png``: each trial's final evaluation score, per arm (the paper's Fig. 3a);
- ``learning_curves.png``: mean evaluation score over training with a 95 % bootstrap CI
  across trials (Fig. 3b);
- ``best_runs.png``: the final scores of the trials that solved the task (Fig. 3c);
- ``report.md``: per arm, the number of trials, mean and IQM of the final scores with 95 %
  bootstrap CIs, the fraction that solved the task (final score >= ``solved_threshold``
  of the sweep config, or ``--solved``), and the fraction of the trials' final measurement
  episodes (``result.json``'s ``final_metrics``, recorded by the sweep) that meet the robot's
  ``solved_criteria`` ("–" for trials finished before the sweep recorded them).

Statistics use SciPy: ``scipy.stats.bootstrap`` (percentile method, 10,000 resamples, fixed
seed) and ``scipy.stats.trim_mean(x, 0.25)`` for the IQM.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
import yaml
from scipy import stats

from sb3_vic.plots import plt  # pyplot, imported after plots selects the offscreen backend

RESAMPLES = 10_000


def iqm(values: np.ndarray) -> float:
    """Interquartile mean: the mean of the middle 50 % (``trim_mean(values, 0.25)``)."""
    return float(stats.trim_mean(values, 0.25))


def bootstrap_ci(values: np.ndarray, statistic, seed: int = 0) -> tuple[float, float]:
    """95 % percentile-bootstrap interval of ``statistic(values)``; the point itself for < 2 distinct values."""
    values = np.asarray(values, dtype=float)
    if len(np.unique(values)) < 2:
        point = float(statistic(values))
        return point, point
    result = stats.bootstrap((values,), statistic, n_resamples=RESAMPLES, method="percentile",
                             confidence_level=0.95, random_state=np.random.default_rng(seed), vectorized=False)
    return float(result.confidence_interval.low), float(result.confidence_interval.high)


def load_trials(sweep_dir: Path) -> dict[str, list[dict]]:
    """Finished trials by arm, each with its evaluation ``timesteps``, ``curve`` (mean score) and ``final``."""
    arms: dict[str, list[dict]] = defaultdict(list)
    for result_file in sorted((sweep_dir / "trials").glob("*/result.json")):
        record = json.loads(result_file.read_text())
        evaluations = result_file.parent / record["run_dir"] / "evaluations.npz"
        if not evaluations.exists():
            continue
        data = np.load(evaluations)
        curve = data["results"].mean(axis=1)
        arms[record["arm"]].append({**record, "timesteps": data["timesteps"], "curve": curve,
                                    "final": float(curve[-1])})
    return dict(arms)


def arm_rows(arms: dict[str, list[dict]], solved: float) -> list[dict]:
    """One row of statistics per arm."""
    rows = []
    for arm, trials in arms.items():
        finals = np.array([t["final"] for t in trials])
        measured = [t["final_metrics"]["solved"] for t in trials if "final_metrics" in t]
        rows.append({"arm": arm, "n": len(finals), "mean": float(finals.mean()),
                     "mean_ci": bootstrap_ci(finals, np.mean), "iqm": iqm(finals), "iqm_ci": bootstrap_ci(finals, iqm),
                     "solved": float(np.mean(finals >= solved)),
                     "criteria_solved": float(np.mean(measured)) if len(measured) == len(trials) else None})
    return rows


def markdown(rows: list[dict], solved: float) -> str:
    lines = [f"| arm | trials | mean final score [95% CI] | IQM [95% CI] | solved (score >= {solved:g}) "
             "| final episodes meeting the robot's solved criteria |", "|---|---|---|---|---|---|"]
    for r in rows:
        criteria = "–" if r["criteria_solved"] is None else f"{r['criteria_solved']:.0%}"
        lines.append(f"| {r['arm']} | {r['n']} | {r['mean']:.1f} [{r['mean_ci'][0]:.1f}, {r['mean_ci'][1]:.1f}] | "
                     f"{r['iqm']:.1f} [{r['iqm_ci'][0]:.1f}, {r['iqm_ci'][1]:.1f}] | {r['solved']:.0%} | {criteria} |")
    return "\n".join(lines)


def short_labels(names: list[str]) -> list[str]:
    """Tick labels: ``"td3 Hopper-FixedGain-v0 kp=5.0"`` -> ``"FixedGain\nkp=5.0"`` (the algo kept if they differ)."""
    algos = {name.split(" ")[0] for name in names}
    labels = []
    for name in names:
        algo, *rest = name.split(" ")
        if not rest:  # not an arm label of sb3_vic.sweep: keep it
            labels.append(name)
            continue
        env, *kwargs = rest
        control = env.removesuffix("-v0").split("-", 1)[-1]
        labels.append("\n".join(([algo] if len(algos) > 1 else []) + [control, *kwargs]))
    return labels


def figures(arms: dict[str, list[dict]], solved: float, out: Path) -> list[str]:
    names = list(arms)
    ticks = short_labels(names)
    fig, ax = plt.subplots(figsize=(max(6.0, 1.2 * len(names)), 4.0))
    for i, arm in enumerate(names):
        finals = [t["final"] for t in arms[arm]]
        ax.scatter(np.full(len(finals), i) + np.linspace(-0.15, 0.15, len(finals)), finals, s=18)
        ax.hlines(np.mean(finals), i - 0.3, i + 0.3, color="k")
    ax.set_xticks(range(len(names)), ticks, fontsize=8)
    ax.set_ylabel("final evaluation score")
    ax.set_title("final scores (line: mean)")
    fig.tight_layout()
    fig.savefig(out / "final_scores.png", dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7.0, 4.0))
    for arm, label in zip(names, ticks):
        length = min(len(t["curve"]) for t in arms[arm])
        curves = np.array([t["curve"][:length] for t in arms[arm]])
        steps = arms[arm][0]["timesteps"][:length]
        bands = np.array([bootstrap_ci(curves[:, k], np.mean) for k in range(length)])
        ax.plot(steps, curves.mean(axis=0), label=label.replace("\n", " "))
        ax.fill_between(steps, bands[:, 0], bands[:, 1], alpha=0.2)
    ax.set_xlabel("env steps")
    ax.set_ylabel("evaluation score")
    ax.set_title("learning curves: mean and 95% bootstrap CI across trials")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "learning_curves.png", dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(max(6.0, 1.2 * len(names)), 4.0))
    for i, arm in enumerate(names):
        best = [t["final"] for t in arms[arm] if t["final"] >= solved]
        ax.scatter(np.full(len(best), i), best, s=18)
    ax.set_xticks(range(len(names)), ticks, fontsize=8)
    ax.set_ylabel("final evaluation score")
    ax.set_title(f"best runs: trials scoring >= {solved:g}")
    fig.tight_layout()
    fig.savefig(out / "best_runs.png", dpi=100)
    plt.close(fig)
    return ["final_scores.png", "learning_curves.png", "best_runs.png"]


def report(sweep_dir: Path, solved: float | None = None) -> Path:
    """Write the figures and ``report.md`` under ``sweep_dir/report/``; return that folder."""
    arms = load_trials(sweep_dir)
    if not arms:
        raise ValueError(f"{sweep_dir} has no finished trials with evaluations")
    for arm, trials in arms.items():  # the learning curves average the trials step by step
        length = min(len(t["timesteps"]) for t in trials)
        steps = {tuple(np.asarray(t["timesteps"][:length]).tolist()) for t in trials}
        if len(steps) > 1:
            starts = " vs ".join(f"{list(s[:3])}..." for s in sorted(steps))
            raise ValueError(f"the trials of arm {arm!r} were evaluated at different steps ({starts}): "
                             "were they run with different eval_freq?")
    if solved is None:
        sweep = yaml.safe_load((sweep_dir / "sweep.yml").read_text()) if (sweep_dir / "sweep.yml").exists() else {}
        solved = float(sweep.get("solved_threshold", 0.0))
    out = sweep_dir / "report"
    out.mkdir(exist_ok=True)
    rows = arm_rows(arms, solved)
    images = figures(arms, solved, out)
    text = "\n\n".join([f"# Sweep report: {sweep_dir}", markdown(rows, solved), *(f"![{i}]({i})" for i in images)])
    (out / "report.md").write_text(text + "\n")
    (out / "stats.json").write_text(json.dumps(rows, indent=2) + "\n")
    return out


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m sb3_vic.report", description=__doc__.split("\n")[0])
    parser.add_argument("sweep_dir", type=Path)
    parser.add_argument("--solved", type=float, help="score that counts as solved (default: the sweep's)")
    args = parser.parse_args(argv)
    try:
        out = report(args.sweep_dir, args.solved)
    except (ValueError, OSError) as error:
        sys.exit(f"sb3_vic.report: error: {error}")
    print((out / "report.md").read_text().split("\n\n")[1])
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
