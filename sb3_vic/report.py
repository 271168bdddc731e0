"""Aggregate a sweep into the paper's figures and tables: ``python -m sb3_vic.report SWEEP_DIR``.

For each arm (algo, env id, env kwargs) it reads every finished trial's ``evaluations.npz``
and writes to ``SWEEP_DIR/report/``:

- ``final_scores.png``: each trial's final evaluation score, per arm (the paper's Fig. 3a);
- ``learning_curves.png``: mean evaluation score over training with a 95 % CI across trials (Fig. 3b);
- ``best_runs.png``: the final scores of the trials that solved the task (Fig. 3c);
- ``performance_profiles.png``: the fraction of an arm's trials scoring above each score, with
  95 % CIs (the paper's "more reliably", as Agarwal et al. 2021 define it);
- ``report.md`` and ``stats.json``: per arm, the number of trials, the mean and IQM of the final
  scores with 95 % CIs, the fraction that solved the task (final score >= ``solved_threshold`` of
  the sweep config, or ``--solved``; "–" where neither sets one: a score of 0 means nothing on a new robot, whose
  solved criteria the next column reads), the fraction of final measurement episodes meeting the
  robot's ``solved_criteria``, how much the mean learning curve still rises at its end
  (:func:`late_rise`: has the budget reached the plateau?), how many trials ever had a periodic
  evaluation meeting those criteria and the median step of the first (how fast an arm learns); the
  median across trials of each robot metric of those episodes (``result.json``'s ``final_metrics``,
  recorded by the sweep; "–" where no trial has a value, e.g. a landing ratio when no trial landed,
  never NaN); for each pair
  of arms the probability that a trial of one scores higher than a trial of the other, with its
  95 % CI; and, where trials recorded it, each arm under the robot's robustness conditions
  (``result.json``'s ``robustness``: the fraction of final episodes solved and the median return);
- ``best_episodes/``: the robot's episode figures of each arm's best trial (highest final score), from
  the final episode the sweep saved (``final_episode.npz``), all arms in one figure (the arm's
  ``table_force.png``: the paper's Fig. 7) and each arm in its own folder (the hopper's
  ``impedance_profile.png``: Fig. 4, and q_des against q: Fig. 5).

Statistics follow rliable (Agarwal et al., NeurIPS 2021): stratified bootstrap CIs (percentile method, fixed seed),
its IQM, performance profiles and probability of improvement (the Mann-Whitney U statistic). Each arm is one "task"
with its trials as runs, so the bootstrap resamples trials within each arm. The printed intervals come from
:mod:`sb3_vic.statistics` (exact, or 200,000 resamples with their Monte-Carlo error, printed to digits that do not
move with the bootstrap's seed; the report says how each was drawn); the figures' bands from rliable itself
(``CURVE_RESAMPLES`` and ``PROFILE_RESAMPLES``).
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
import warnings
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from sb3_vic import statistics
from sb3_vic.plots import plt  # pyplot, imported after plots selects the offscreen backend
from sb3_vic.runs import first_solved_step
from sb3_vic.statistics import Interval

#: resamples of the learning curves' bands (a figure's, not a printed interval)
CURVE_RESAMPLES = 2000
#: resamples of the performance profiles' bands, which rliable recomputes in Python per resample
PROFILE_RESAMPLES = 500
#: the finest step a score and a probability are printed to (:meth:`sb3_vic.statistics.Interval.format`)
SCORE_STEP, PROBABILITY_STEP = 0.1, 0.01
#: keys of a trial's ``final_metrics`` left out of the metric table (so are the ``term/`` sums): the
#: return is the score's, and ``solved`` has its own column
NOT_ROBOT_METRICS = ("return", "solved")
#: evaluations in each of the two windows that :func:`late_rise` compares
PLATEAU_WINDOW = 3
#: :func:`late_rise` gives no fraction where the earlier window's mean is under this share of the mean
#: curve's largest magnitude
FRACTION_FLOOR = 0.1


def _rliable():
    """rliable's ``library``, ``metrics`` and ``plot_utils``, or ImportError naming the extra to install."""
    try:
        from rliable import library, metrics, plot_utils
    except (ImportError, TypeError) as error:  # rliable 1.2's arch (< 8) fails to import under pandas 3
        raise ImportError(f"sb3_vic.report needs rliable with pandas < 3 ({error}): "
                          "pip install 'sb3_vic[sweep]'") from error
    # rliable hands arch a RandomState, which arch 7 deprecates in a FutureWarning per call
    warnings.filterwarnings("ignore", message="random_state is deprecated", category=FutureWarning)
    return library, metrics, plot_utils


def _interval_estimates(columns: dict[str, Any], func: Callable, reps: int, seed: int) -> tuple[dict, dict]:
    """rliable's ``get_interval_estimates``, the same on every call for the same ``seed``, and for each key
    whatever other keys are given: rliable 1.2's bootstraps draw their resamples from NumPy's global RNG
    (``np.random.choice``), not from the ``random_state`` they are given, one key after another, so the
    global RNG is seeded for each key and restored after the call. (Otherwise adding an arm to a sweep
    would move the other arms' CIs.)"""
    library = _rliable()[0]
    state = np.random.get_state()
    points, cis = {}, {}
    try:
        for key, column in columns.items():
            np.random.seed(seed)
            point, ci = library.get_interval_estimates({key: column}, func, reps=reps,
                                                       random_state=np.random.RandomState(seed))
            points[key], cis[key] = point[key], ci[key]
    finally:
        np.random.set_state(state)
    return points, cis


def iqm(values: np.ndarray) -> float:
    """Interquartile mean: the mean of the middle 50 % (rliable's ``aggregate_iqm``)."""
    return float(_rliable()[1].aggregate_iqm(np.asarray(values, dtype=float)))


def interval_estimates(scores: dict[str, np.ndarray], statistic: str, seed: int = 0) -> dict[str, Interval]:
    """``statistic`` ("mean" or "iqm") of each arm's ``scores`` (shape ``(trials,)``) with its 95 % interval
    (:func:`sb3_vic.statistics.interval`; each arm's from its own draws, so adding an arm moves no other's)."""
    return {arm: statistics.interval(values, statistic, seed) for arm, values in scores.items()}


def curve_band(curves: np.ndarray, seed: int = 0) -> np.ndarray:
    """95 % stratified-bootstrap CI of the mean curve, shape ``(2, steps)``, of ``curves`` ``(trials, steps)``:
    each resample of the trials gives a whole mean curve."""
    _, cis = _interval_estimates({"_": np.asarray(curves, dtype=float)[:, None, :]},
                                 lambda x: x.mean(axis=(0, 1)), CURVE_RESAMPLES, seed)
    return cis["_"]


def improvement_probabilities(finals: dict[str, np.ndarray], seed: int = 0) -> list[dict]:
    """For each pair of arms ``(x, y)``: P(a trial of x scores higher than one of y), ties counted half, with its
    95 % interval (:func:`sb3_vic.statistics.improvement`), its Monte-Carlo error and resamples (0: exact)."""
    found = []
    for x, y in itertools.combinations(finals, 2):
        estimate = statistics.improvement(finals[x], finals[y], seed)
        found.append({"x": x, "y": y, "probability": estimate.point, "ci": (estimate.low, estimate.high),
                      "mc_error": estimate.mc_error, "resamples": estimate.resamples})
    return found


def late_rise(curves: np.ndarray, window: int = PLATEAU_WINDOW) -> tuple[float | None, float | None]:
    """How much the mean of ``curves`` ``(trials, evaluations)`` still rises at its end: the mean of the last
    ``window`` evaluations minus that of the ``window`` before, in score points and as a fraction of the
    earlier window's magnitude. The fraction is None where that magnitude is under
    :data:`FRACTION_FLOOR` of the mean curve's largest (a fraction of a near-zero score says nothing). Both
    None with fewer than ``2 * window`` evaluations. A small fraction says the curve has flattened (the
    hopper study's rule: under 5 %)."""
    mean = np.asarray(curves, dtype=float).mean(axis=0)
    if len(mean) < 2 * window:
        return None, None
    before, last = mean[-2 * window:-window].mean(), mean[-window:].mean()
    meaningful = abs(before) > 0 and abs(before) >= FRACTION_FLOOR * np.abs(mean).max()
    return float(last - before), float((last - before) / abs(before)) if meaningful else None


def load_trials(sweep_dir: Path) -> dict[str, list[dict]]:
    """Finished trials by arm, each with its evaluation ``timesteps``, ``curve`` (mean score), ``final`` and
    ``first_solved`` (:func:`sb3_vic.runs.first_solved_step`)."""
    arms: dict[str, list[dict]] = defaultdict(list)
    for result_file in sorted((sweep_dir / "trials").glob("*/result.json")):
        record = json.loads(result_file.read_text())
        evaluations = result_file.parent / record["run_dir"] / "evaluations.npz"
        if not evaluations.exists():
            continue
        data = np.load(evaluations)
        curve = data["results"].mean(axis=1)
        arms[record["arm"]].append({**record, "timesteps": data["timesteps"], "curve": curve,
                                    "final": float(curve[-1]), "first_solved": first_solved_step(evaluations.parent)})
    return dict(arms)


def arm_curves(trials: list[dict]) -> tuple[np.ndarray, np.ndarray]:
    """An arm's evaluation steps ``(evaluations,)`` and its trials' curves ``(trials, evaluations)``, cut to
    the shortest trial's."""
    length = min(len(t["curve"]) for t in trials)
    return trials[0]["timesteps"][:length], np.array([t["curve"][:length] for t in trials])


def final_scores(arms: dict[str, list[dict]]) -> dict[str, np.ndarray]:
    """Each arm's final scores, shape ``(trials,)``."""
    return {arm: np.array([t["final"] for t in trials]) for arm, trials in arms.items()}


def arm_rows(arms: dict[str, list[dict]], solved: float | None) -> list[dict]:
    """One row of statistics per arm: final-score mean and IQM with CIs, the solved fractions and the
    median of each robot metric over the trials' final measurements (None where no trial has one)."""
    finals = final_scores(arms)
    means, iqms = interval_estimates(finals, "mean"), interval_estimates(finals, "iqm")
    names = [name for name in dict.fromkeys(k for trials in arms.values() for t in trials
                                            for k in t.get("final_metrics", {}))
             if name not in NOT_ROBOT_METRICS and not name.startswith("term/")]
    rows = []
    for arm, trials in arms.items():
        rise, rise_fraction = late_rise(arm_curves(trials)[1])
        measured = [t["final_metrics"]["solved"] for t in trials if "final_metrics" in t]
        medians = {}
        for name in names:
            values = [t["final_metrics"].get(name, np.nan) for t in trials if "final_metrics" in t]
            finite = [v for v in values if v is not None and np.isfinite(v)]
            medians[name] = float(np.median(finite)) if finite else None
        by_score = None if solved is None else float(np.mean(finals[arm] >= solved))
        rows.append({"arm": arm, "n": len(trials), **interval_fields("mean", means[arm]),
                     **interval_fields("iqm", iqms[arm]), "solved": by_score,
                     "criteria_solved": float(np.mean(measured)) if len(measured) == len(trials) else None,
                     "late_rise": rise, "late_rise_fraction": rise_fraction,
                     **first_solved_summary(trials), "metrics": medians})
    return rows


def interval_fields(name: str, estimate: Interval) -> dict[str, Any]:
    """A row's ``name``, ``name_ci``, ``name_mc_error`` and ``name_resamples`` (0: exact) from ``estimate``."""
    return {name: estimate.point, f"{name}_ci": (estimate.low, estimate.high), f"{name}_mc_error": estimate.mc_error,
            f"{name}_resamples": estimate.resamples}


def row_interval(row: dict, name: str) -> Interval:
    """The interval a row holds under ``name`` (:func:`interval_fields`)."""
    return Interval(row[name], *row[f"{name}_ci"], row[f"{name}_mc_error"], row[f"{name}_resamples"])


def pair_interval(pair: dict) -> Interval:
    """The interval of one of :func:`improvement_probabilities`' pairs."""
    return Interval(pair["probability"], *pair["ci"], pair["mc_error"], pair["resamples"])


def method_note(rows: list[dict], improvements: list[dict]) -> str:
    """How the printed intervals were drawn: the resamples and the largest Monte-Carlo error of their ends."""
    score_error = max((r[f"{n}_mc_error"] for r in rows for n in ("mean", "iqm")), default=0.0)
    sampled = [p for p in improvements if p["resamples"]]
    pair_error = max((p["mc_error"] for p in sampled), default=0.0)
    pairs = (f"the probabilities' intervals are exact bootstrap distributions where the smaller arm has at most "
             f"{statistics.EXACT_MAX_TRIALS} trials ({len(improvements) - len(sampled)} of {len(improvements)})"
             + (f", the others from {statistics.RESAMPLES:,} resamples (largest Monte-Carlo error of an end "
                f"{pair_error:.2g})" if sampled else "") if improvements else "")
    return (f"Intervals: 95 % stratified bootstrap, percentile method (rliable's scheme; sb3_vic.statistics). The "
            f"means and IQMs from {statistics.RESAMPLES:,} resamples (largest Monte-Carlo error of an end "
            f"{score_error:.2g})" + (f"; {pairs}" if pairs else "") + ". Each interval is printed to the power of ten "
            f"at or above {statistics.PRINT_SAFETY:g} times its Monte-Carlo error, so its printed digits do not move "
            "with the bootstrap's seed.")


def first_solved_summary(trials: list[dict]) -> dict[str, Any]:
    """How many of an arm's trials ever had an evaluation that met the robot's solved criteria, and the median
    step of the first (a trial that never did counts as never: the median is None unless most did); both None
    where a trial recorded no evaluation metrics."""
    steps = [t["first_solved"] for t in trials]
    if any(step is None for step in steps):
        return {"first_solved_trials": None, "first_solved_median": None}
    median = float(np.median(steps))
    return {"first_solved_trials": int(np.isfinite(steps).sum()),
            "first_solved_median": median if np.isfinite(median) else None}


def first_solved_cell(row: dict) -> str:
    """``3/5 · 120k``; ``1/5 · never`` where most trials never solved; ``–`` where a trial recorded no metrics."""
    if row["first_solved_trials"] is None:
        return "–"
    median = row["first_solved_median"]
    return f"{row['first_solved_trials']}/{row['n']} · " + ("never" if median is None else f"{median / 1000:g}k")


def markdown(rows: list[dict], solved: float | None, improvements: list[dict]) -> str:
    """The report's tables: scores, robot metrics (if any trial recorded them) and improvement probabilities."""
    by_score = "solved by score (no solved_threshold set)" if solved is None else f"solved (score >= {solved:g})"
    lines = [f"| arm | trials | mean final score [95% CI] | IQM [95% CI] | {by_score} "
             "| final episodes meeting the robot's solved criteria "
             f"| late rise of the mean curve (last {PLATEAU_WINDOW} evaluations against the {PLATEAU_WINDOW} before) "
             "| trials whose evaluations ever met the criteria · median step of the first |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        criteria = "–" if r["criteria_solved"] is None else f"{r['criteria_solved']:.0%}"
        by_score = "–" if r["solved"] is None else f"{r['solved']:.0%}"
        rise = "–" if r["late_rise"] is None else f"{r['late_rise']:+.1f}" + (
            "" if r["late_rise_fraction"] is None else f" ({r['late_rise_fraction']:+.1%})")
        lines.append(f"| {r['arm']} | {r['n']} | {row_interval(r, 'mean').format(SCORE_STEP)} | "
                     f"{row_interval(r, 'iqm').format(SCORE_STEP)} | {by_score} | {criteria} "
                     f"| {rise} | {first_solved_cell(r)} |")
    tables = ["\n".join(lines)]
    names = list(rows[0]["metrics"]) if rows else []
    if names:
        metric_lines = ["Median across trials of each metric of their final measurement episodes "
                        "(–: no trial of the arm has a value: e.g. no landing to take a landing ratio of, or trials "
                        "finished before the sweep recorded the metric):", "",
                        "| arm | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
        for r in rows:
            cells = ["–" if r["metrics"][n] is None else f"{r['metrics'][n]:.3g}" for n in names]
            metric_lines.append(f"| {r['arm']} | " + " | ".join(cells) + " |")
        tables.append("\n".join(metric_lines))
    if improvements:
        pair_lines = ["Probability that a trial of arm X ends with a higher final score than a trial of arm Y "
                      "(ties count half; 0.5: no difference), 95 % CI:", "",
                      "| arm X | arm Y | P(X > Y) [95% CI] |", "|---|---|---|"]
        pair_lines += [f"| {p['x']} | {p['y']} | {pair_interval(p).format(PROBABILITY_STEP)} |"
                       for p in improvements]
        tables.append("\n".join(pair_lines))
    tables.append(method_note(rows, improvements))
    return "\n\n".join(tables)


def robustness_markdown(arms: dict[str, list[dict]]) -> str | None:
    """Each arm under each robustness condition its trials recorded: the mean fraction of final episodes
    solved and the median return across trials; None if no trial recorded any."""
    conditions = list(dict.fromkeys(c for trials in arms.values() for t in trials for c in t.get("robustness", {})))
    if not conditions:
        return None
    lines = ["The final models under each of the robot's robustness conditions (the final measurement's seeds): "
             "fraction of episodes solved, median return across the trials that recorded it:", "",
             "| arm | trials | " + " | ".join(conditions) + " |", "|---|---|" + "---|" * len(conditions)]
    for arm, trials in arms.items():
        recorded = [t["robustness"] for t in trials if "robustness" in t]
        cells = []
        for condition in conditions:
            values = [r[condition] for r in recorded if condition in r]
            cells.append(f"{np.mean([v['solved'] for v in values]):.0%} · "
                         f"{np.median([v['return'] for v in values]):.0f}" if values else "–")
        lines.append(f"| {arm} | {len(recorded)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def best_episode_figures(arms: dict[str, list[dict]], sweep_dir: Path, out: Path) -> list[str]:
    """The robot's episode figures of each arm's best trial (highest final score among those that saved
    their final episode): all arms in one under ``out``, each arm alone in ``out/<arm>/``; the files written."""
    from sb3_vic.evaluation import load_episode
    from sb3_vic.registration import resolve_env_id, robot_class
    from sb3_vic.runs import folder_name, read_run_config
    from sb3_vic.sweep import FINAL_EPISODE

    best = {}  # the arm's label -> the legend (label and seed), the episode
    for arm, label in zip(arms, short_labels(list(arms))):
        saved = [t for t in arms[arm] if (sweep_dir / "trials" / t["trial"] / t["run_dir"] / FINAL_EPISODE).exists()]
        if saved:
            trial = max(saved, key=lambda t: t["final"])
            run_dir = sweep_dir / "trials" / trial["trial"] / trial["run_dir"]
            robot = robot_class(resolve_env_id(read_run_config(run_dir)["env_id"]))  # imports an outside robot's
            label = label.replace("\n", " ")
            best[label] = f"{label} (seed {trial['seed']})", load_episode(run_dir / FINAL_EPISODE, robot)
    if not best:
        return []
    groups = {out / folder_name(label): {legend: episode} for label, (legend, episode) in best.items()}
    if len({episode.robot for _, episode in best.values()}) == 1:  # one robot: every arm in one figure too
        groups = {out: dict(best.values()), **groups}
    written = []
    for folder, episodes in groups.items():
        folder.mkdir(parents=True, exist_ok=True)
        first = next(iter(episodes.values()))
        for name, figure in first.robot.episode_figures({k: e.infos for k, e in episodes.items()}, first.dt).items():
            figure.savefig(folder / name, dpi=100)
            plt.close(figure)
            written.append(str((folder / name).relative_to(out.parent)))
    return written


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


def figures(arms: dict[str, list[dict]], solved: float | None, out: Path) -> list[str]:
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
        steps, curves = arm_curves(arms[arm])
        bands = curve_band(curves)
        ax.plot(steps, curves.mean(axis=0), label=label.replace("\n", " "))
        ax.fill_between(steps, bands[0], bands[1], alpha=0.2)
    ax.set_xlabel("env steps")
    ax.set_ylabel("evaluation score")
    ax.set_title("learning curves: mean and 95% bootstrap CI across trials")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "learning_curves.png", dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(max(6.0, 1.2 * len(names)), 4.0))
    for i, arm in enumerate(names):
        best = [t["final"] for t in arms[arm] if (t.get("final_metrics", {}).get("solved", 0) >= 0.5
                                                   if solved is None else t["final"] >= solved)]
        ax.scatter(np.full(len(best), i), best, s=18)
    ax.set_xticks(range(len(names)), ticks, fontsize=8)
    ax.set_ylabel("final evaluation score")
    ax.set_title("best runs: trials whose final episodes mostly met the robot's solved criteria" if solved is None
                 else f"best runs: trials scoring >= {solved:g}")
    fig.tight_layout()
    fig.savefig(out / "best_runs.png", dpi=100)
    plt.close(fig)
    performance_profiles(arms, ticks, out / "performance_profiles.png")
    return ["final_scores.png", "learning_curves.png", "best_runs.png", "performance_profiles.png"]


def performance_profiles(arms: dict[str, list[dict]], labels: list[str], path: Path) -> None:
    """rliable's score distributions: the fraction of each arm's trials scoring above tau, with 95 % CIs."""
    library, _, plot_utils = _rliable()
    finals = {label.replace("\n", " "): scores[:, None] for label, scores in zip(labels, final_scores(arms).values())}
    every = np.concatenate(list(finals.values()))
    taus = np.linspace(every.min(), every.max(), 51) if every.max() > every.min() else every[0]
    profiles, cis = library.create_performance_profile(finals, taus, reps=PROFILE_RESAMPLES)
    fig, ax = plt.subplots(figsize=(7.0, 4.0))
    plot_utils.plot_performance_profiles(profiles, taus, performance_profile_cis=cis, ax=ax,
                                         colors=dict(zip(finals, plt.rcParams["axes.prop_cycle"].by_key()["color"]
                                                         * len(finals))),
                                         xlabel=r"final evaluation score $\tau$",
                                         ylabel=r"fraction of trials scoring $> \tau$")
    ax.legend(fontsize=7)
    ax.set_title("performance profiles (95% CIs)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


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
        solved = sweep.get("solved_threshold")
        solved = None if solved is None else float(solved)
    out = sweep_dir / "report"
    out.mkdir(exist_ok=True)
    rows = arm_rows(arms, solved)
    improvements = improvement_probabilities(final_scores(arms))
    images = figures(arms, solved, out)
    best = best_episode_figures(arms, sweep_dir, out / "best_episodes")
    robustness = robustness_markdown(arms)
    text = "\n\n".join([f"# Sweep report: {sweep_dir}", markdown(rows, solved, improvements),
                         *([robustness] if robustness else []), *(f"![{i}]({i})" for i in images + best)])
    (out / "report.md").write_text(text + "\n")
    (out / "stats.json").write_text(json.dumps({"arms": rows, "improvement_probabilities": improvements},
                                               indent=2) + "\n")
    return out


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m sb3_vic.report", description=__doc__.split("\n")[0])
    parser.add_argument("sweep_dir", type=Path)
    parser.add_argument("--solved", type=float, help="score that counts as solved (default: the sweep's)")
    args = parser.parse_args(argv)
    try:
        out = report(args.sweep_dir, args.solved)
    except (ValueError, OSError, ImportError) as error:
        sys.exit(f"sb3_vic.report: error: {error}")
    print((out / "report.md").read_text().split("\n\n")[1])
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
