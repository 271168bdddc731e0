"""Train a policy on an sb3_vic env: ``python -m sb3_vic.train --env sb3_vic/Hopper-VariableGain-v0``.

Hyperparameters come from the id's entry in the packaged rl_zoo3-style config
(``zoo_configs/<algo>.yml``) or from ``--conf-file``. Flags follow rl_zoo3's names; ``--algo``
defaults to the learner and backend the task declares (docs/training.md). A run folder
``<log-folder>/<algo>/<env>_<n>/`` receives the TensorBoard events, ``config.yml`` (the
resolved config), ``evaluations.npz`` and ``best_model.zip`` from periodic evaluation, and
``final_model.zip`` (plus ``vecnormalize.pkl`` when ``normalize`` is set). Every
``--checkpoint-freq`` env steps, and on SIGINT or SIGTERM, the model, replay buffer and
normalisation statistics are saved atomically in ``checkpoint/``; ``--resume RUN_DIR``
continues from the latest, whether the run was signalled or killed.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import gymnasium as gym
import torch

from sb3_vic import groups, runs
from sb3_vic.algos import BACKENDS, default_algo, default_backend
from sb3_vic.config import ALGOS, ConfigError, parse_key_values
from sb3_vic.registration import resolve_env_id, robot_class, split_module
from sb3_vic.training import TrainOptions, algo_kwargs, budget_warnings, load_resumable, run_config, train


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m sb3_vic.train", description=__doc__.split("\n")[0])
    parser.add_argument("--algo", help=f"one of {', '.join(ALGOS)} (default: the task's, see docs/training.md)")
    parser.add_argument("--env", help="an sb3_vic id, e.g. sb3_vic/Hopper-VariableGain-v0, or MODULE:ID for a robot "
                                      "that MODULE registers (docs/adding_a_robot.md)")
    parser.add_argument("--resume", metavar="RUN_DIR", help="continue a stopped or killed run from its checkpoint")
    parser.add_argument("--conf-file", help="rl_zoo3-style YAML (default: the packaged zoo_configs/<algo>.yml)")
    seeds = parser.add_mutually_exclusive_group()
    seeds.add_argument("--seed", type=int, default=0)
    seeds.add_argument("--seeds", nargs="+", metavar="SEED",
                       help="train these seeds in one process, in lockstep (SBX's TD3, DDPG or SAC), each into its own "
                            "run folder: e.g. --seeds 0 1 2 or --seeds 0-9 (docs/training.md)")
    parser.add_argument("-n", "--n-timesteps", type=int, help="overrides the config's n_timesteps")
    parser.add_argument("--env-kwargs", nargs="+", metavar="KEY:VALUE", help="env kwargs, e.g. kp:3.0")
    parser.add_argument("--hyperparams", nargs="+", metavar="KEY:VALUE", help="override hyperparameters")
    parser.add_argument("-f", "--log-folder", default="logs", help="runs go to <log-folder>/<algo>/<env>_<n>/")
    parser.add_argument("--eval-freq", type=int, default=10000,
                        help="evaluate every N steps, and at the end of a shorter run (-1: never)")
    parser.add_argument("--eval-episodes", type=int, default=5)
    parser.add_argument("--checkpoint-freq", type=int, default=10000,
                        help="save a checkpoint every N steps (-1: only on Ctrl-C or SIGTERM)")
    parser.add_argument("--num-threads", type=int, default=1, help="torch threads (-1: torch's default)")
    parser.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    parser.add_argument("--device", default="auto")
    parser.add_argument("--backend", help=f"one of {', '.join(BACKENDS)}: sb3 (PyTorch) or sbx (JAX: about 1.6-2x "
                                          "faster here); default: the task's (sbx for the arm where installed)")
    return parser


def resolve_config(args: argparse.Namespace) -> tuple[dict, list[str]]:
    """The run's config from the flags, and the lines that say what was picked for the flags left out
    (learner, backend, and the budget with how long it takes here)."""
    if args.env is None:
        raise ConfigError("--env is required (or --resume RUN_DIR)")
    env_id = resolve_env_id(args.env)
    notes = []
    algo, backend = args.algo, args.backend
    if algo is None:
        algo, reason = default_algo(env_id)
        notes.append(f"algo: {algo}, {reason}")
    if backend is None and args.seeds:
        backend = "sbx"
        notes.append("backend: sbx, which --seeds trains on")
    if backend is None:
        backend, reason = default_backend(env_id)
        notes.append(f"backend: {backend}, {reason}")
    overrides = parse_key_values(args.hyperparams, "--hyperparams")
    if args.n_timesteps is not None:
        overrides["n_timesteps"] = args.n_timesteps
    config = run_config(algo, env_id, args.seed, args.conf_file, overrides,
                        parse_key_values(args.env_kwargs, "--env-kwargs"), backend)
    source = config["hyperparams_source"]
    if not source.endswith(f"entry for {split_module(env_id)[1]}"):  # an id the zoo config does not list
        notes.append(f"hyperparams: {source}")
    if args.n_timesteps is None:
        steps = int(config["hyperparams"]["n_timesteps"])
        minutes = robot_class(env_id).default_run_minutes.get(backend) if args.algo is None and not (
            args.conf_file or args.hyperparams) else None
        expected = f"; about {minutes:.0f} minutes on a 2-core CPU" if minutes else ""
        notes.append(f"budget: {steps} env steps, from {Path(config['conf_file']).name}{expected} (-n to change it)")
    return config, notes


def main(argv: list[str] | None = None) -> None:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.eval_episodes < 1:
        parser.error(f"--eval-episodes must be >= 1, got {args.eval_episodes} (--eval-freq -1 turns evaluation off)")
    if args.checkpoint_freq == 0 or args.checkpoint_freq < -1:
        parser.error(f"--checkpoint-freq must be >= 1 env steps, or -1, got {args.checkpoint_freq}")
    try:
        seeds = groups.parse_seeds(args.seeds) if args.seeds is not None else None
        if args.resume:
            run_dir = Path(args.resume)
            config = load_resumable(run_dir)
            notes = [f"algo: {config['algo']}, recorded in the run's config.yml"]
        else:
            config, notes = resolve_config(args)
            notes += budget_warnings(config, args.eval_freq)
            if seeds is not None:
                groups.check_groupable(config["algo"], config.get("backend", "sb3"))
        gym.make(config["env_id"], **runs.env_kwargs_of(config)).close()  # fail early on bad env kwargs
        algo_kwargs(config["hyperparams"], n_actions=1)  # ... and on bad hyperparameter strings
    except (ConfigError, ValueError) as error:
        sys.exit(f"sb3_vic.train: error: {error}")
    if args.device != "auto":
        try:
            torch.device(args.device)  # ... and on a device torch does not know
        except RuntimeError as error:
            sys.exit(f"sb3_vic.train: error: --device {args.device}: {error}")
    for note in notes:
        print(note, flush=True)
    if args.num_threads > 0:
        torch.set_num_threads(args.num_threads)
    options = TrainOptions(args.eval_freq, args.eval_episodes, args.checkpoint_freq, not args.no_progress, args.device)
    if seeds is not None or "group" in config:
        train_seeds(config, seeds, args, options)
        return
    while True:
        if not args.resume:
            run_dir = runs.next_run_dir(args.log_folder, config["algo"], config["env_id"])
        try:
            finished = train(config, run_dir, options, resume=bool(args.resume))
            break
        except runs.RunFolderTaken:  # a run started at the same moment claimed this folder first: take the next
            continue
        except ConfigError as error:  # hyperparameters the algorithm refuses, raised before anything is written
            sys.exit(f"sb3_vic.train: error: {error}")
    if not finished:
        sys.exit(f"interrupted; checkpoint saved in {runs.latest_checkpoint(run_dir)}; continue with: "
                 f"python -m sb3_vic.train --resume {run_dir}")
    print(f"run saved in {run_dir}")


def train_seeds(config: dict, seeds: list[int] | None, args: argparse.Namespace, options: TrainOptions) -> None:
    """``--seeds``: a new group, one run folder a seed (``<env>_<n>``, ``<env>_<n+1>``, ...); or ``--resume`` of
    a group's run folder, which continues every seed of its group that has a checkpoint."""
    reserved: list[Path] = []
    try:
        if args.resume:
            members, skipped = groups.resumable_members(Path(args.resume))
            for line in skipped:
                print(line, flush=True)
            if not members:
                sys.exit(f"sb3_vic.train: error: no seed of {args.resume}'s group is left to resume")
        else:
            groups.check_group_fits(config, len(seeds))
            reserved = runs.reserve_run_dirs(args.log_folder, config["algo"], config["env_id"], len(seeds))
            members = groups.group_runs(config, seeds, reserved)
        print(f"training {len(members)} seeds in one process: " +
              ", ".join(f"seed {c['seed']} in {d}" for c, d in members), flush=True)
        finished = groups.train_group(members, options, resume=bool(args.resume))
    except ConfigError as error:
        for folder in reserved:  # a model that did not build leaves no empty run folders
            if folder.is_dir() and not any(folder.iterdir()):
                folder.rmdir()
        sys.exit(f"sb3_vic.train: error: {error}")
    if not finished:
        sys.exit(f"interrupted; each seed saved a checkpoint; continue the group with: "
                 f"python -m sb3_vic.train --resume {members[0][1]}")
    print("runs saved in " + ", ".join(str(run_dir) for _, run_dir in members))


if __name__ == "__main__":
    main()
