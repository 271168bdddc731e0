"""Train a policy on an sb3_vic env: ``python -m sb3_vic.train --algo td3 --env sb3_vic/Hopper-VariableGain-v0``.

Hyperparameters come from the id's entry in the packaged rl_zoo3-style config
(``zoo_configs/<algo>.yml``) or from ``--conf-file``. Flags follow rl_zoo3's names. A run
folder ``<log-folder>/<algo>/<env>_<n>/`` receives the TensorBoard events, ``config.yml``
(the resolved config), ``evaluations.npz`` and ``best_model.zip`` from periodic
evaluation, and ``final_model.zip`` (plus ``vecnormalize.pkl`` when ``normalize`` is set).
SIGINT or SIGTERM stops the run cleanly and saves model, replay buffer and normalisation
statistics atomically in ``checkpoint/``; ``--resume RUN_DIR`` continues from there.
"""

from __future__ import annotations

import argparse
import difflib
import os
import signal
import sys
import threading
from contextlib import closing
from pathlib import Path
from typing import Any, Callable

import gymnasium as gym
import numpy as np
import torch
import yaml
from stable_baselines3 import DDPG, TD3
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback, CallbackList, EvalCallback
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.logger import CSVOutputFormat, Logger, TensorBoardOutputFormat
from stable_baselines3.common.noise import NormalActionNoise, OrnsteinUhlenbeckActionNoise
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

import sb3_vic
from sb3_vic.callbacks import ImpedanceFigureCallback, ImpedanceLoggerCallback
from sb3_vic.config import ALGOS, ConfigError, entry_for, load_config, packaged_config, parse_key_values, parse_value
from sb3_vic.policies import MlpPolicy

BACKENDS = ("sb3", "sbx")
CHECKPOINT = "checkpoint"  # a run's sub-folder for an interrupted training
NOISE_TYPES = {"normal": NormalActionNoise, "ornstein-uhlenbeck": OrnsteinUhlenbeckActionNoise}


class RunFolderTaken(FileExistsError):
    """The run folder already holds a run (its ``config.yml``): runs are never overwritten."""


def algo_class(algo: str, backend: str = "sb3") -> type[BaseAlgorithm]:
    """SB3's (PyTorch) or SBX's (JAX, ``pip install "sb3_vic[sbx]"``) class for ``algo``."""
    if backend == "sbx":
        try:
            import sbx
        except ImportError:
            raise ConfigError('--backend sbx needs SBX and JAX: pip install "sb3_vic[sbx]"') from None
        return {"ddpg": sbx.DDPG, "td3": sbx.TD3}[algo]
    return {"ddpg": DDPG, "td3": TD3}[algo]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m sb3_vic.train", description=__doc__.split("\n")[0])
    parser.add_argument("--algo", help=f"one of {', '.join(ALGOS)}")
    parser.add_argument("--env", help="an sb3_vic id, e.g. sb3_vic/Hopper-VariableGain-v0")
    parser.add_argument("--resume", metavar="RUN_DIR", help="continue an interrupted run from its checkpoint")
    parser.add_argument("--conf-file", help="rl_zoo3-style YAML (default: the packaged zoo_configs/<algo>.yml)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("-n", "--n-timesteps", type=int, help="overrides the config's n_timesteps")
    parser.add_argument("--env-kwargs", nargs="+", metavar="KEY:VALUE", help="env kwargs, e.g. kp:3.0")
    parser.add_argument("--hyperparams", nargs="+", metavar="KEY:VALUE", help="override hyperparameters")
    parser.add_argument("-f", "--log-folder", default="logs", help="runs go to <log-folder>/<algo>/<env>_<n>/")
    parser.add_argument("--eval-freq", type=int, default=10000, help="evaluate every N steps (-1: never)")
    parser.add_argument("--eval-episodes", type=int, default=5)
    parser.add_argument("--num-threads", type=int, default=1, help="torch threads (-1: torch's default)")
    parser.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    parser.add_argument("--device", default="auto")
    parser.add_argument("--backend", default="sb3", help="sb3 (PyTorch, default) or sbx (JAX: about 1.6x faster here)")
    return parser


def resolve_env_id(name: str) -> str:
    """The registered id for ``name`` (the ``sb3_vic/`` prefix may be left out)."""
    known = sb3_vic.registered_ids()
    candidate = name if "/" in name else f"{sb3_vic.registration.NAMESPACE}/{name}"
    if candidate in known:
        return candidate
    close = difflib.get_close_matches(candidate, known, n=3, cutoff=0.5)
    hint = f"; close matches: {', '.join(close)}" if close else f"; known ids: {', '.join(known)}"
    raise ConfigError(f"unknown env id {name!r}{hint}")


def resolve_config(args: argparse.Namespace) -> dict[str, Any]:
    """Everything a run needs, from the flags and the config file; raises ConfigError."""
    if args.algo is None or args.env is None:
        raise ConfigError("--algo and --env are required (or --resume RUN_DIR)")
    overrides = parse_key_values(args.hyperparams, "--hyperparams")
    if args.n_timesteps is not None:
        overrides["n_timesteps"] = args.n_timesteps
    return run_config(args.algo, args.env, args.seed, args.conf_file, overrides,
                      parse_key_values(args.env_kwargs, "--env-kwargs"), args.backend)


def run_config(algo: str, env: str, seed: int, conf_file: str | Path | None = None,
               overrides: dict[str, Any] | None = None, env_kwargs: dict[str, Any] | None = None,
               backend: str = "sb3") -> dict[str, Any]:
    """The config :func:`train` runs: the id's entry of ``conf_file`` (default: the packaged
    zoo config) with ``overrides``; raises ConfigError on an unknown algo, backend or id."""
    if algo not in ALGOS:
        raise ConfigError(f"unknown algorithm {algo!r}; choose one of {', '.join(ALGOS)}")
    if backend not in BACKENDS:
        raise ConfigError(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")
    algo_class(algo, backend)  # SBX installed?
    env_id = resolve_env_id(env)
    path = Path(conf_file) if conf_file else packaged_config(algo)
    hyperparams = {**entry_for(load_config(path), env_id, path), **(overrides or {})}
    n_timesteps = hyperparams["n_timesteps"]
    if isinstance(n_timesteps, bool) or not isinstance(n_timesteps, (int, float)) or n_timesteps < 1:
        raise ConfigError(f"n_timesteps must be a positive number, got {n_timesteps!r}")
    return {"algo": algo, "backend": backend, "env_id": env_id, "seed": seed, "conf_file": str(path),
            "env_kwargs": dict(env_kwargs or {}), "hyperparams": hyperparams, "sb3_vic_version": sb3_vic.__version__}


#: rl_zoo3 keys that name Python objects to import (wrappers, callbacks) or stack frames
ZOO_KEYS_NOT_SUPPORTED = ("env_wrapper", "vec_env_wrapper", "callback", "frame_stack")


def algo_kwargs(hyperparams: dict[str, Any], n_actions: int) -> dict[str, Any]:
    """Turn an rl_zoo3 entry into the algorithm's constructor kwargs (no code is executed)."""
    unsupported = [key for key in ZOO_KEYS_NOT_SUPPORTED if key in hyperparams]
    if unsupported:
        raise ConfigError(f"sb3_vic.train does not support rl_zoo3's {', '.join(unsupported)}: it builds the env "
                          "from its id and imports nothing a config names; drop the key, or train with rl_zoo3")
    kwargs = {k: v for k, v in hyperparams.items() if k not in ("n_timesteps", "noise_type", "noise_std",
                                                               "normalize", "n_envs")}
    kwargs.setdefault("policy", "MlpPolicy")
    if isinstance(kwargs.get("policy_kwargs"), str):
        kwargs["policy_kwargs"] = parse_value(kwargs["policy_kwargs"])
    if isinstance(kwargs.get("train_freq"), list):
        kwargs["train_freq"] = tuple(kwargs["train_freq"])
    noise_type = hyperparams.get("noise_type")
    if noise_type is not None:
        if noise_type not in NOISE_TYPES:
            raise ConfigError(f"unknown noise_type {noise_type!r}; choose one of {', '.join(NOISE_TYPES)}")
        std = float(hyperparams.get("noise_std", 0.1))
        kwargs["action_noise"] = NOISE_TYPES[noise_type](np.zeros(n_actions), std * np.ones(n_actions))
    return kwargs


def with_fast_implementations(kwargs: dict[str, Any]) -> dict[str, Any]:
    """SB3 constructor ``kwargs`` with two implementations that give the same updates bit for
    bit and are faster on CPU (each about 1.03-1.09x per TD3 training step with [64, 64]
    networks here; BENCHMARKS.md):

    - :class:`sb3_vic.policies.MlpPolicy` for SB3's ``"MlpPolicy"``: a cheaper train/eval switch;
    - PyTorch's multi-tensor ("foreach") Adam, which on CPU otherwise updates one tensor at a
      time, unless ``policy_kwargs`` choose their own optimizer or set ``foreach`` or ``fused``.
    """
    kwargs = dict(kwargs)
    if kwargs.get("policy") == "MlpPolicy":
        kwargs["policy"] = MlpPolicy
    policy_kwargs = dict(kwargs.get("policy_kwargs") or {})
    optimizer_kwargs = policy_kwargs.get("optimizer_kwargs") or {}
    if "optimizer_class" not in policy_kwargs and not {"foreach", "fused"} & set(optimizer_kwargs):
        policy_kwargs["optimizer_kwargs"] = {"foreach": True, **optimizer_kwargs}
    kwargs["policy_kwargs"] = policy_kwargs
    return kwargs


def new_model(config: dict[str, Any], env: VecEnv, device: str = "auto") -> BaseAlgorithm:
    """The untrained algorithm ``config`` describes, on ``env`` (with the fast implementations on SB3).

    Hyperparameters the algorithm or torch refuses (an unknown key, ``fused`` with ``foreach``)
    raise ConfigError with their message, not a traceback from deep inside SB3."""
    backend = config.get("backend", "sb3")
    kwargs = algo_kwargs(config["hyperparams"], env.action_space.shape[0])
    if backend == "sb3":
        kwargs = with_fast_implementations(kwargs)
    try:
        return algo_class(config["algo"], backend)(env=env, seed=config["seed"], device=device, verbose=0, **kwargs)
    except (TypeError, ValueError, RuntimeError, AssertionError) as error:
        raise ConfigError(f"the hyperparameters do not build a {config['algo']} model: {error}") from error


def next_run_dir(log_folder: str | Path, algo: str, env_id: str) -> Path:
    """``<log_folder>/<algo>/<env>_<n>`` with the first ``n`` not yet taken (runs are never overwritten)."""
    name = env_id.split("/")[-1]
    parent = Path(log_folder) / algo
    taken = [int(p.name.rsplit("_", 1)[1]) for p in parent.glob(f"{name}_*") if p.name.rsplit("_", 1)[1].isdigit()]
    return parent / f"{name}_{max(taken, default=0) + 1}"


def make_envs(config: dict[str, Any], seed: int, n_envs: int) -> VecEnv:
    return make_vec_env(config["env_id"], n_envs=n_envs, seed=seed, env_kwargs=config["env_kwargs"])


class StopOnSignal(BaseCallback):
    """Ends ``learn`` cleanly at the next env step after SIGINT or SIGTERM."""

    def __init__(self) -> None:
        super().__init__()
        self.signal: int | None = None

    def handle(self, signum: int, frame: Any) -> None:
        self.signal = signum

    def _on_step(self) -> bool:
        return self.signal is None


def atomic_save(path: Path, write: Callable[[Path], None]) -> None:
    """Write ``path`` through a temporary file in its folder, so it is never half-written."""
    tmp = path.with_name(f".{path.stem}.tmp{path.suffix}")
    write(tmp)
    os.replace(tmp, path)


def save_checkpoint(model: OffPolicyAlgorithm, run_dir: Path) -> None:
    """Model, replay buffer and normalisation statistics in ``run_dir/checkpoint/``."""
    folder = run_dir / CHECKPOINT
    folder.mkdir(exist_ok=True)
    atomic_save(folder / "replay_buffer.pkl", model.save_replay_buffer)
    vec_normalize = model.get_vec_normalize_env()
    if vec_normalize is not None:
        atomic_save(folder / "vecnormalize.pkl", lambda p: vec_normalize.save(str(p)))
    atomic_save(folder / "model.zip", model.save)  # last: its presence marks a complete checkpoint


def train(config: dict[str, Any], run_dir: Path, eval_freq: int = 10000, eval_episodes: int = 5,
          progress_bar: bool = True, device: str = "auto", resume: bool = False) -> bool:
    """Run (or, with ``resume``, continue) the training ``config`` describes in ``run_dir``.

    Returns True when it ran to ``n_timesteps``; False when a signal stopped it, after it
    saved a checkpoint that ``resume=True`` continues from. A new run raises
    :class:`RunFolderTaken`, before writing anything, if ``run_dir`` already holds a run.
    """
    n_envs = int(config["hyperparams"].get("n_envs", 1))
    with closing(make_envs(config, config["seed"], n_envs)) as env, \
            closing(make_envs(config, config["seed"] + 1000, 1)) as eval_env:  # closed on errors too
        return _learn(config, run_dir, env, eval_env, eval_freq, eval_episodes, progress_bar, device, resume)


def _learn(config: dict[str, Any], run_dir: Path, env: VecEnv, eval_env: VecEnv, eval_freq: int, eval_episodes: int,
           progress_bar: bool, device: str, resume: bool) -> bool:
    """:func:`train`'s work, on its envs."""
    hyperparams = config["hyperparams"]
    n_envs = env.num_envs
    checkpoint = run_dir / CHECKPOINT
    if hyperparams.get("normalize"):
        if resume:
            env = VecNormalize.load(str(checkpoint / "vecnormalize.pkl"), env)
        else:
            normalize_kwargs = hyperparams["normalize"] if isinstance(hyperparams["normalize"], dict) else {}
            env = VecNormalize(env, **normalize_kwargs)
        eval_env = VecNormalize(eval_env, training=False, norm_reward=False)
    if resume:
        algo = algo_class(config["algo"], config.get("backend", "sb3"))
        model = algo.load(checkpoint / "model.zip", env=env, device=device)
        model.load_replay_buffer(checkpoint / "replay_buffer.pkl")
    else:
        model = new_model(config, env, device)
        run_dir.mkdir(parents=True, exist_ok=True)  # only once the model builds: no empty run folders
        try:  # created exclusively: it claims the folder before anything else is written there
            with open(run_dir / "config.yml", "x") as file:
                file.write(config_yaml(config))
        except FileExistsError:
            raise RunFolderTaken(f"{run_dir} already holds a run (its config.yml); runs are not overwritten") from None
    segment = len(list(run_dir.glob("progress*.csv")))
    csv_name = "progress.csv" if segment == 0 else f"progress_{segment + 1}.csv"  # earlier segments are kept
    model.set_logger(Logger(str(run_dir), [CSVOutputFormat(str(run_dir / csv_name)),
                                           TensorBoardOutputFormat(str(run_dir))]))

    stop = StopOnSignal()
    callbacks: list[BaseCallback] = [ImpedanceLoggerCallback(), stop]
    if eval_freq > 0:
        figures = ImpedanceFigureCallback(config["env_id"], config["env_kwargs"], seed=config["seed"] + 2000)
        evaluation = EvalCallback(eval_env, n_eval_episodes=eval_episodes, eval_freq=max(eval_freq // n_envs, 1),
                                  log_path=str(run_dir), best_model_save_path=str(run_dir), verbose=0,
                                  callback_after_eval=figures)
        if resume and (run_dir / "evaluations.npz").exists():
            _restore_evaluations(evaluation, run_dir / "evaluations.npz")
        callbacks.append(evaluation)
    previous = {}
    if threading.current_thread() is threading.main_thread():  # only the main thread may set signal handlers
        previous = {sig: signal.signal(sig, stop.handle) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        model.learn(int(hyperparams["n_timesteps"]) - model.num_timesteps, callback=CallbackList(callbacks),
                    progress_bar=progress_bar, reset_num_timesteps=not resume)
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    finished = stop.signal is None
    if finished:
        atomic_save(run_dir / "final_model.zip", model.save)
        if isinstance(env, VecNormalize):
            atomic_save(run_dir / "vecnormalize.pkl", lambda p: env.save(str(p)))
    else:
        save_checkpoint(model, run_dir)
    return finished


def _restore_evaluations(callback: EvalCallback, path: Path) -> None:
    """Give a resumed run's EvalCallback the evaluations already saved, so none are lost."""
    saved = np.load(path)
    callback.evaluations_timesteps = saved["timesteps"].tolist()
    callback.evaluations_results = saved["results"].tolist()
    callback.evaluations_length = saved["ep_lengths"].tolist()
    callback.best_mean_reward = float(np.max(np.mean(saved["results"], axis=1)))


def config_yaml(config: dict[str, Any]) -> str:
    """``config`` as the YAML of a run's ``config.yml``."""
    return yaml.safe_dump(_plain(config), sort_keys=False)


def _plain(value: Any) -> Any:
    """``value`` with tuples as lists and classes as their names, for YAML."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, type):
        return value.__name__
    return value


def main(argv: list[str] | None = None) -> None:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.eval_episodes < 1:
        parser.error(f"--eval-episodes must be >= 1, got {args.eval_episodes} (--eval-freq -1 turns evaluation off)")
    try:
        if args.resume:
            run_dir = Path(args.resume)
            config = load_run_config(run_dir)
        else:
            config = resolve_config(args)
        gym.make(config["env_id"], **config["env_kwargs"]).close()  # fail early on bad env kwargs
        algo_kwargs(config["hyperparams"], n_actions=1)  # ... and on bad hyperparameter strings
    except (ConfigError, ValueError, TypeError) as error:
        sys.exit(f"sb3_vic.train: error: {error}")
    if args.device != "auto":
        try:
            torch.device(args.device)  # ... and on a device torch does not know
        except RuntimeError as error:
            sys.exit(f"sb3_vic.train: error: --device {args.device}: {error}")
    if args.num_threads > 0:
        torch.set_num_threads(args.num_threads)
    while True:
        if not args.resume:
            run_dir = next_run_dir(args.log_folder, config["algo"], config["env_id"])
        try:
            finished = train(config, run_dir, args.eval_freq, args.eval_episodes, not args.no_progress, args.device,
                             resume=bool(args.resume))
            break
        except RunFolderTaken:  # a run started at the same moment claimed this folder first: take the next
            continue
        except ConfigError as error:  # hyperparameters the algorithm refuses, raised before anything is written
            sys.exit(f"sb3_vic.train: error: {error}")
    if not finished:
        sys.exit(f"interrupted; checkpoint saved in {run_dir / CHECKPOINT}; continue with: "
                 f"python -m sb3_vic.train --resume {run_dir}")
    print(f"run saved in {run_dir}")


def load_run_config(run_dir: Path) -> dict[str, Any]:
    """The config of an interrupted run, checking it has a complete checkpoint."""
    if not (run_dir / "config.yml").is_file():
        raise ConfigError(f"{run_dir} is not a run folder (no config.yml)")
    if not (run_dir / CHECKPOINT / "model.zip").is_file():
        done = " (it finished)" if (run_dir / "final_model.zip").exists() else ""
        raise ConfigError(f"{run_dir} has no checkpoint to resume from{done}")
    config = yaml.safe_load((run_dir / "config.yml").read_text())
    resolve_env_id(config["env_id"])
    return config


if __name__ == "__main__":
    main()
