"""See what a trained policy does: ``python -m sb3_vic.evaluate --model RUN_DIR/best_model.zip``.

Runs deterministic episodes on seeds ``seed, seed+1, ...`` and prints a table of the return,
each reward term's return and the robot's metrics (hopper: hops, jump height, peak impact
force; arm: circle error, mean |force error|, fraction of time out of contact). Writes
``metrics.json`` and PNG figures (hopper: ``impedance_profile.png``, q/q_des/Kp/tau per joint
with contact phases shaded; arm: ``table_force.png``) to ``--out``, and with ``--video`` a GIF
of the first episode from PyBullet's offscreen renderer. ``--compare`` runs more models on the
same seeds into one table and one figure. The env id and kwargs come from the run's
``config.yml`` unless given; ``vecnormalize.pkl`` beside the model is applied if present.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from PIL import Image
from rich.console import Console
from rich.table import Table

from sb3_vic.config import ConfigError, parse_key_values
from sb3_vic.evaluation import (
    episode_metrics,
    episodes_by_condition,
    evaluate_model,
    evaluation_env_id,
    robustness_conditions,
    run_config_of,
    summary,
)
from sb3_vic.plots import plt
from sb3_vic.registration import robot_class
from sb3_vic.runs import folder_name


def write_gif(frames: list[np.ndarray], path: Path, dt: float) -> None:
    """An animated GIF, one frame per env step, played at the env's real time."""
    images = [Image.fromarray(frame) for frame in frames]
    images[0].save(path, save_all=True, append_images=images[1:], duration=max(int(round(1000 * dt)), 20), loop=0)


def labels(paths: list[Path]) -> list[str]:
    """Short, unique names for the models: their run folders' names, with as many of the folders above as tell
    them apart (``td3/Hopper-VariableGain-v0_1`` beside ``sac/Hopper-VariableGain-v0_1``), numbered only when
    the paths themselves repeat."""
    folders = [path.resolve().parent.parts for path in paths]
    for depth in range(1, max(len(parts) for parts in folders) + 1):
        names = ["/".join(parts[-depth:]) for parts in folders]
        if len(set(names)) == len(names):
            return [name if depth > 1 or path.parent.name else path.stem for name, path in zip(names, paths)]
    names = [path.parent.name or path.stem for path in paths]
    return [f"{name} #{i + 1}" for i, name in enumerate(names)]


def solved_by_episode(episode_rows: list[dict[str, float]], seeds: list[int]) -> str:
    """``"4 of 5 (seed 2 not)"``: which episodes met the robot's solved criteria."""
    missed = [str(seed) for seed, row in zip(seeds, episode_rows) if not row.get("solved")]
    solved = len(episode_rows) - len(missed)
    return f"{solved} of {len(episode_rows)}" + (f" (seed{'s' if len(missed) > 1 else ''} {', '.join(missed)} not)"
                                                 if missed else "")


def run_conditions(args: argparse.Namespace, seeds: list[int], kind: str) -> None:
    """``--reality-gap`` or ``--robustness``: one model under each of the robot's conditions of ``kind``."""
    try:
        env_kwargs = parse_key_values(args.env_kwargs, "--env-kwargs")
        env_id = evaluation_env_id(args.model, args.env, run_config_of(args.model))
        conditions = ({"ideal": {"actuator": None}, **robot_class(env_id).reality_gaps} if kind == "reality_gap"
                      else robustness_conditions(args.model, env_id, env_kwargs))
        results = episodes_by_condition(args.model, env_id, env_kwargs, conditions, seeds)
    except (ConfigError, ValueError) as error:
        sys.exit(f"sb3_vic.evaluate: error: {error}")
    out = args.out or args.model.parent / "evaluation"
    out.mkdir(parents=True, exist_ok=True)
    summaries = {label: summary([episode_metrics(e) for e in episodes]) for label, episodes in results.items()}
    keys = [k for k in next(iter(summaries.values())) if not k.startswith("term/")]
    title = (f"{kind.replace('_', ' ')}: {args.episodes} deterministic episodes, seeds {seeds[0]}-{seeds[-1]} "
             "(means" + ("; in brackets the change against the ideal simulator)" if kind == "reality_gap" else ")"))
    table = Table(title=title)
    for column in ["condition", *keys]:
        table.add_column(column, justify="left" if column == "condition" else "right")
    baseline = summaries.get("ideal")
    for label, values in summaries.items():
        cells = [f"{values[k]:.3f}" + (f" ({values[k] - baseline[k]:+.3f})" if baseline and label != "ideal" else "")
                 for k in keys]
        table.add_row(label, *cells)
    Console(width=250).print(table)
    report = {label: {"overrides": conditions[label], "mean": summaries[label]} for label in conditions}
    (out / f"{kind}.json").write_text(json.dumps({"env_id": env_id, "seeds": seeds, "conditions": report},
                                                 indent=2, default=str) + "\n")
    written = [f"{kind}.json"]
    for label, episodes in results.items():
        folder = out / kind / folder_name(label)
        folder.mkdir(parents=True, exist_ok=True)
        for name, figure in episodes[0].robot.episode_figures({label: episodes[0].infos}, episodes[0].dt).items():
            figure.savefig(folder / name, dpi=100)
            plt.close(figure)
    print(f"wrote {', '.join(written)} and a figure per condition under {out / kind} to {out}")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m sb3_vic.evaluate", description=__doc__.split("\n")[0])
    parser.add_argument("--model", required=True, type=Path, help="a model .zip saved by sb3_vic.train")
    parser.add_argument("--env", help="env id (default: the run's config.yml)")
    parser.add_argument("--episodes", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--env-kwargs", nargs="+", metavar="KEY:VALUE")
    parser.add_argument("--out", type=Path, help="output folder (default: <model folder>/evaluation)")
    parser.add_argument("--video", action="store_true", help="write video.gif of the first episode")
    parser.add_argument("--compare", nargs="+", type=Path, default=[], metavar="MODEL",
                        help="more models to run on the same seeds")
    conditions = parser.add_mutually_exclusive_group()
    conditions.add_argument("--reality-gap", action="store_true",
                            help="run under the robot's actuator perturbations (delay, strength, friction) and print "
                                 "how each metric changes against the ideal simulator")
    conditions.add_argument("--robustness", action="store_true",
                            help="run across the task's uncertainty range (arm: 5 heights, frictions or stiffnesses; "
                                 "hopper: 3 grounds)")
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error("--episodes must be >= 1")
    seeds = list(range(args.seed, args.seed + args.episodes))
    if args.reality_gap or args.robustness:
        if args.compare or args.video:
            parser.error("--reality-gap and --robustness evaluate one model, without --compare or --video")
        run_conditions(args, seeds, "reality_gap" if args.reality_gap else "robustness")
        return
    try:
        env_kwargs = parse_key_values(args.env_kwargs, "--env-kwargs")
        paths = [args.model, *args.compare]
        env_ids = [evaluation_env_id(path, args.env, run_config_of(path)) for path in paths]
        robots = {robot_class(env_id).__name__ for env_id in env_ids}
        if len(robots) > 1:
            raise ConfigError(f"--compare needs models of one robot, got {', '.join(sorted(robots))}")
        results = {name: evaluate_model(path, env_id, env_kwargs, seeds, video=args.video and i == 0)
                   for i, (name, path, env_id) in enumerate(zip(labels(paths), paths, env_ids))}
    except (ConfigError, ValueError) as error:
        sys.exit(f"sb3_vic.evaluate: error: {error}")
    out = args.out or args.model.parent / "evaluation"
    out.mkdir(parents=True, exist_ok=True)

    rows = {name: [episode_metrics(e) for e in episodes] for name, (_, episodes) in results.items()}
    summaries = {name: summary(episode_rows) for name, episode_rows in rows.items()}
    table = Table(title=f"{args.episodes} deterministic episodes, seeds {seeds[0]}-{seeds[-1]} (means)")
    table.add_column("metric")
    for name in summaries:  # one column per model, so that a dozen metrics fit a terminal
        table.add_column(name, justify="right")
    table.add_row("env", *(results[name][0].split("/")[-1] for name in summaries))
    for key in dict.fromkeys(k for values in summaries.values() for k in values):  # e.g. term/tracking in some
        table.add_row(key, *(f"{values[key]:.3f}" if np.isfinite(values.get(key, np.nan)) else "–"  # "–": not
                             for values in summaries.values()))  # measured, e.g. no landing, no targets
    table.add_row("solved, episode by episode (the robot's solved criteria)",
                  *(solved_by_episode(rows[name], seeds) for name in summaries))
    Console(width=250).print(table)

    metrics = {name: {"env_id": env_id, "seeds": seeds, "mean": summaries[name], "episodes": rows[name],
                      "episode_seconds": [len(episode.infos) * episode.dt for episode in episodes]}
               for name, (env_id, episodes) in results.items()}
    (out / "metrics.json").write_text(json.dumps(metrics, indent=2) + "\n")
    first = {name: episodes[0] for name, (_, episodes) in results.items()}
    main_episode = next(iter(first.values()))
    figures = main_episode.robot.episode_figures({n: e.infos for n, e in first.items()}, main_episode.dt)
    for name, figure in figures.items():
        figure.savefig(out / name, dpi=100)
        plt.close(figure)
    if args.video:
        write_gif(main_episode.frames, out / "video.gif", main_episode.dt)
    print(f"wrote {', '.join(['metrics.json', *figures, *(['video.gif'] if args.video else [])])} to {out}")


if __name__ == "__main__":
    main()
