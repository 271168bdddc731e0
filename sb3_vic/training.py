"""Training as a library: resolve a run's config, build the learner, train into a run folder.

:func:`run_config` turns an algorithm, an id and overrides into the config a run records;
:func:`train` runs it in a run folder (:mod:`sb3_vic.runs`), with periodic evaluation,
TensorBoard logging, periodic atomic checkpoints and a clean stop on SIGINT or SIGTERM.
``python -m sb3_vic.train`` (:mod:`sb3_vic.train`) is the command line over these functions;
``evaluate``, ``sweep`` and the benchmarks import them from here.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from contextlib import ExitStack, closing
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback, CallbackList, EvalCallback
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.logger import CSVOutputFormat, Logger, TensorBoardOutputFormat
from stable_baselines3.common.noise import NormalActionNoise, OrnsteinUhlenbeckActionNoise
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

import sb3_vic
from sb3_vic import runs
from sb3_vic.algos import algo_class
from sb3_vic.callbacks import ImpedanceFigureCallback, ImpedanceLoggerCallback
from sb3_vic.config import ConfigError, entry_for, load_config, packaged_config, parse_value
from sb3_vic.policies import MlpPolicy
from sb3_vic.registration import id_defaults, resolve_env_id, robot_class, split_module
from sb3_vic.signals import stopping_on_signals

NOISE_TYPES = {"normal": NormalActionNoise, "ornstein-uhlenbeck": OrnsteinUhlenbeckActionNoise}
#: rl_zoo3 keys that name Python objects to import (wrappers, callbacks) or stack frames
ZOO_KEYS_NOT_SUPPORTED = ("env_wrapper", "vec_env_wrapper", "callback", "frame_stack")
#: zoo keys that sb3_vic.train reads itself; the rest go to the algorithm's constructor
ZOO_KEYS = ("n_timesteps", "noise_type", "noise_std", "normalize", "n_envs")


@dataclass(frozen=True)
class TrainOptions:
    """How :func:`train` runs, apart from the config it records.

    Args:
        eval_freq: evaluate every N env steps (-1: never).
        eval_episodes: deterministic episodes per evaluation, >= 1.
        checkpoint_freq: save a checkpoint every N env steps (-1: only on a signal).
        progress_bar: show SB3's progress bar.
        device: torch device of the learner ("auto", "cpu", "cuda", ...).
        on_evaluation: called after each evaluation with the env steps so far and the mean
            evaluation return (:mod:`sb3_vic.tune` reports it to Ray Tune's scheduler).
    """

    eval_freq: int = 10000
    eval_episodes: int = 5
    checkpoint_freq: int = 10000
    progress_bar: bool = True
    device: str = "auto"
    on_evaluation: Callable[[int, float], None] | None = None


def run_config(algo: str, env: str, seed: int, conf_file: str | Path | None = None,
               overrides: dict[str, Any] | None = None, env_kwargs: dict[str, Any] | None = None,
               backend: str = "sb3") -> dict[str, Any]:
    """The config :func:`train` runs: the id's entry of ``conf_file`` (default: the packaged
    zoo config) with ``overrides``; raises ConfigError on an unknown algo, backend or id.

    It records ``env_kwargs`` (those given) and ``env_defaults`` (every default of the id at this
    time, :func:`~sb3_vic.registration.id_defaults`), so that a run says what it ran with even
    after a default changes."""
    algo_class(algo, backend)  # known, and SBX installed?
    env_id = resolve_env_id(env)
    entry, path, source = zoo_entry(algo, env_id, conf_file)
    hyperparams = {**entry, **(overrides or {})}
    n_timesteps = hyperparams["n_timesteps"]
    if isinstance(n_timesteps, bool) or not isinstance(n_timesteps, (int, float)) or n_timesteps < 1:
        raise ConfigError(f"n_timesteps must be a positive number, got {n_timesteps!r}")
    return {"algo": algo, "backend": backend, "env_id": env_id, "seed": seed, "conf_file": str(path),
            "hyperparams_source": source,
            "env_kwargs": dict(env_kwargs or {}), "env_defaults": id_defaults(env_id),
            "hyperparams": hyperparams, "sb3_vic_version": sb3_vic.__version__}


def budget_warnings(config: dict[str, Any], eval_freq: int) -> list[str]:
    """One line for each way the budget silently wastes a run: at or below ``learning_starts`` (the learner makes no
    gradient update), or below ``eval_freq`` (one evaluation, at the end)."""
    hyperparams = config["hyperparams"]
    steps = int(hyperparams["n_timesteps"])
    starts = hyperparams.get("learning_starts")
    if starts is None:
        signature = inspect.signature(algo_class(config["algo"], config.get("backend", "sb3")))
        starts = signature.parameters["learning_starts"].default
    warnings = []
    if steps <= int(starts):
        warnings.append(f"warning: the budget ({steps} env steps) is at or below learning_starts ({int(starts)}): "
                        f"this run makes no gradient update; raise -n above {int(starts)} or set --hyperparams "
                        "learning_starts:N")
    if eval_freq > steps:
        warnings.append(f"note: --eval-freq {eval_freq} is above the budget ({steps} env steps): the run is "
                        "evaluated once, at its end")
    return warnings


def zoo_entry(algo: str, env_id: str, conf_file: str | Path | None = None) -> tuple[dict[str, Any], Path, str]:
    """The hyperparameters of ``env_id`` for ``algo``, the config file they come from and a line saying where.

    ``conf_file`` must have an entry for the id. Without one, the packaged ``zoo_configs/<algo>.yml`` gives the
    id's entry; for an id it lacks (a robot of the user's), the robot class's ``zoo_entries[algo]`` where it
    declares one, else the file's entry for the robot's kind (``zoo_default_entry``, e.g. ``default-arm``), else its
    ``default`` entry."""
    plain = split_module(env_id)[1]
    path = Path(conf_file) if conf_file else packaged_config(algo)
    entries = load_config(path)
    if conf_file and plain not in entries:
        try:
            entry_for(entries, plain, path)
        except ConfigError as error:
            raise ConfigError(f"{error}. Add one (rl_zoo3's format, with n_timesteps), or leave --conf-file out to "
                              "take the packaged config's entry, the robot's zoo_entries or the packaged default "
                              "entry") from None
    if plain in entries:
        return entry_for(entries, plain, path), path, f"{path.name}'s entry for {plain}"
    robot = robot_class(env_id)
    if algo in robot.zoo_entries:
        return dict(robot.zoo_entries[algo]), path, f"{robot.__name__}.zoo_entries[{algo!r}] ({path.name} has no entry)"
    fallback = robot.zoo_default_entry if robot.zoo_default_entry in entries else "default"
    return (entry_for(entries, fallback, path), path,
            f"{path.name}'s {fallback} entry: it has no entry for {plain}, nor does {robot.__name__}.zoo_entries")


def algo_kwargs(hyperparams: dict[str, Any], n_actions: int) -> dict[str, Any]:
    """Turn an rl_zoo3 entry into the algorithm's constructor kwargs (no code is executed)."""
    unsupported = [key for key in ZOO_KEYS_NOT_SUPPORTED if key in hyperparams]
    if unsupported:
        raise ConfigError(f"sb3_vic.train does not support rl_zoo3's {', '.join(unsupported)}: it builds the env "
                          "from its id and imports nothing a config names; drop the key, or train with rl_zoo3")
    kwargs = {k: v for k, v in hyperparams.items() if k not in ZOO_KEYS}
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


def with_fast_implementations(kwargs: dict[str, Any], algo: str = "td3") -> dict[str, Any]:
    """SB3 constructor ``kwargs`` with two implementations that give the same updates bit for
    bit and are faster on CPU (each about 1.03-1.09x per TD3 training step with [64, 64]
    networks here; docs/BENCHMARKS.md):

    - :class:`sb3_vic.policies.MlpPolicy` for SB3's ``"MlpPolicy"``: a cheaper train/eval switch;
    - PyTorch's multi-tensor ("foreach") Adam, which on CPU otherwise updates one tensor at a
      time, unless ``policy_kwargs`` choose their own optimizer or set ``foreach`` or ``fused``.

    Only TD3 and DDPG, where both were measured, get them; the other learners' kwargs are
    returned unchanged (CrossQ's policy, for one, sets its own Adam ``betas`` when given no
    ``optimizer_kwargs``).
    """
    if algo not in ("td3", "ddpg"):
        return kwargs
    kwargs = dict(kwargs)
    if kwargs.get("policy") == "MlpPolicy":
        kwargs["policy"] = MlpPolicy
    policy_kwargs = dict(kwargs.get("policy_kwargs") or {})
    optimizer_kwargs = policy_kwargs.get("optimizer_kwargs") or {}
    if "optimizer_class" not in policy_kwargs and not {"foreach", "fused"} & set(optimizer_kwargs):
        policy_kwargs["optimizer_kwargs"] = {"foreach": True, **optimizer_kwargs}
    kwargs["policy_kwargs"] = policy_kwargs
    return kwargs


def check_hyperparameters(algo: type[BaseAlgorithm], kwargs: dict[str, Any]) -> None:
    """ConfigError for a hyperparameter ``algo`` does not take, or optimizer options torch refuses."""
    accepted = {name for name in inspect.signature(algo.__init__).parameters if not name.startswith("_")} - {
        "self", "env", "seed", "device", "verbose"}
    unknown = sorted(set(kwargs) - accepted)
    if unknown:
        raise ConfigError(f"the hyperparameters do not build a {algo.__name__} model: unknown "
                          f"{', '.join(map(repr, unknown))}; it takes {', '.join(sorted(accepted))}")
    policy_kwargs = kwargs.get("policy_kwargs") or {}
    optimizer_kwargs = policy_kwargs.get("optimizer_kwargs") or {}
    optimizer = policy_kwargs.get("optimizer_class", torch.optim.Adam)
    if optimizer_kwargs and isinstance(optimizer, type) and issubclass(optimizer, torch.optim.Optimizer):
        try:
            optimizer([torch.zeros(1, requires_grad=True)], **optimizer_kwargs)
        except (TypeError, ValueError, RuntimeError) as error:
            raise ConfigError(f"the hyperparameters do not build a {algo.__name__} model: "
                              f"optimizer_kwargs {optimizer_kwargs}: {error}") from None


def new_model(config: dict[str, Any], env: VecEnv, device: str = "auto") -> BaseAlgorithm:
    """The untrained algorithm ``config`` describes, on ``env`` (with the fast implementations on SB3).

    A hyperparameter the algorithm does not take, optimizer options torch refuses, or a value
    SB3 rejects with ValueError raise ConfigError; any other error is a bug and stays a traceback."""
    backend = config.get("backend", "sb3")
    algo = algo_class(config["algo"], backend)
    kwargs = algo_kwargs(config["hyperparams"], env.action_space.shape[0])
    if backend == "sb3":
        kwargs = with_fast_implementations(kwargs, config["algo"])
    check_hyperparameters(algo, kwargs)
    try:
        return algo(env=env, seed=config["seed"], device=device, verbose=0, **kwargs)
    except ValueError as error:
        raise ConfigError(f"the hyperparameters do not build a {config['algo']} model: {error}") from error


def make_envs(config: dict[str, Any], seed: int, n_envs: int) -> VecEnv:
    return make_vec_env(config["env_id"], n_envs=n_envs, seed=seed, env_kwargs=runs.env_kwargs_of(config))


class StopOnSignal(BaseCallback):
    """Ends ``learn`` cleanly at the next env step after SIGINT or SIGTERM."""

    def __init__(self) -> None:
        super().__init__()
        self.signal: int | None = None

    def handle(self, signum: int, frame: Any) -> None:
        self.signal = signum

    def _on_step(self) -> bool:
        return self.signal is None


class ReportEvaluation(BaseCallback):
    """After each evaluation of an ``EvalCallback``: ``report(env steps, mean evaluation return)``."""

    def __init__(self, report: Callable[[int, float], None]) -> None:
        super().__init__()
        self.report = report

    def _on_step(self) -> bool:
        self.report(self.num_timesteps, float(self.parent.last_mean_reward))
        return True


class PeriodicCheckpoint(BaseCallback):
    """Saves a checkpoint (:func:`save_checkpoint`) each time training passes a multiple of ``every`` env steps."""

    def __init__(self, run_dir: Path, every: int) -> None:
        super().__init__()
        self.run_dir, self.every = run_dir, every

    def due(self) -> bool:
        """Whether this env step passes a multiple of ``every`` (the model's step count already includes it)."""
        return self.model.num_timesteps // self.every > (self.model.num_timesteps - self.model.n_envs) // self.every

    def _on_step(self) -> bool:
        if self.due():
            save_checkpoint(self.model, self.run_dir)
        return True


def save_checkpoint(model: OffPolicyAlgorithm, run_dir: Path) -> Path:
    """Model, replay buffer and normalisation statistics in ``run_dir/checkpoint/step_<N>/``.

    Each file is written atomically and the model last, so a folder with a model is complete;
    older checkpoints are removed only once the new one is. Returns the new folder."""
    folder = runs.new_checkpoint_folder(run_dir, model.num_timesteps)
    runs.atomic_save(folder / "replay_buffer.pkl", model.save_replay_buffer)
    vec_normalize = model.get_vec_normalize_env()
    if vec_normalize is not None:
        runs.atomic_save(folder / "vecnormalize.pkl", lambda p: vec_normalize.save(str(p)))
    runs.atomic_save(folder / runs.CHECKPOINT_MODEL, model.save)
    runs.drop_older_checkpoints(run_dir, keep=folder)
    return folder


def train(config: dict[str, Any], run_dir: Path, options: TrainOptions = TrainOptions(), resume: bool = False) -> bool:
    """Run (or, with ``resume``, continue from its latest checkpoint) the training ``config`` describes in ``run_dir``.

    Returns True when it ran to ``n_timesteps``; False when a signal stopped it, after it
    saved a checkpoint that ``resume=True`` continues from. A new run raises
    :class:`~sb3_vic.runs.RunFolderTaken`, before writing anything, if ``run_dir`` already holds a run.
    """
    with ExitStack() as stack:  # the envs are closed on errors too
        run = open_run(config, run_dir, options, resume, stack)
        with stopping_on_signals([run.stop]):
            run.model.learn(run.steps_left, callback=run.callback, progress_bar=options.progress_bar,
                            reset_num_timesteps=not run.resumed)
        return run.finish()


@dataclass
class OpenRun:
    """A run folder's model and callbacks, ready for ``learn``: what :func:`train` and a seed of
    :func:`sb3_vic.groups.train_group` share."""

    config: dict[str, Any]
    run_dir: Path
    model: BaseAlgorithm
    callback: CallbackList
    stop: StopOnSignal
    resumed: bool

    @property
    def steps_left(self) -> int:
        return int(self.config["hyperparams"]["n_timesteps"]) - self.model.num_timesteps

    def finish(self) -> bool:
        """Save the final model (and normalisation statistics) if the run reached its budget, else a
        checkpoint; True when it reached its budget."""
        finished = self.stop.signal is None
        env = self.model.get_env()
        if finished:
            runs.atomic_save(self.run_dir / "final_model.zip", self.model.save)
            if isinstance(env, VecNormalize):
                runs.atomic_save(self.run_dir / "vecnormalize.pkl", lambda p: env.save(str(p)))
        else:
            save_checkpoint(self.model, self.run_dir)
        return finished


def open_run(config: dict[str, Any], run_dir: Path, options: TrainOptions, resume: bool,
             stack: ExitStack) -> OpenRun:
    """The model of ``run_dir`` (new, or loaded from its latest checkpoint with ``resume``) on its envs,
    which ``stack`` closes, with its logger and callbacks: evaluation, impedance logging and figures,
    periodic checkpoints and the stop on a signal."""
    hyperparams = config["hyperparams"]
    n_envs = int(hyperparams.get("n_envs", 1))
    env = stack.enter_context(closing(make_envs(config, config["seed"], n_envs)))
    eval_env = stack.enter_context(closing(make_envs(config, config["seed"] + 1000, 1)))
    checkpoint = runs.latest_checkpoint(run_dir) if resume else None
    if resume and checkpoint is None:
        raise ConfigError(f"{run_dir} has no checkpoint to resume from")
    if hyperparams.get("normalize"):
        if checkpoint is not None:
            env = VecNormalize.load(str(checkpoint / "vecnormalize.pkl"), env)
        else:
            normalize_kwargs = hyperparams["normalize"] if isinstance(hyperparams["normalize"], dict) else {}
            env = VecNormalize(env, **normalize_kwargs)
        eval_env = VecNormalize(eval_env, training=False, norm_reward=False)
    if checkpoint is not None:
        algo = algo_class(config["algo"], config.get("backend", "sb3"))
        model = algo.load(checkpoint / runs.CHECKPOINT_MODEL, env=env, device=options.device)
        model.load_replay_buffer(checkpoint / "replay_buffer.pkl")
    else:
        model = new_model(config, env, options.device)
        runs.claim(run_dir, config)  # only once the model builds: no empty run folders
    segment = len(list(run_dir.glob("progress*.csv")))
    csv_name = "progress.csv" if segment == 0 else f"progress_{segment + 1}.csv"  # earlier segments are kept
    logger = Logger(str(run_dir), [CSVOutputFormat(str(run_dir / csv_name)), TensorBoardOutputFormat(str(run_dir))])
    stack.callback(logger.close)  # its files, which a sweep's long-lived Ray worker would otherwise keep open
    model.set_logger(logger)

    stop = StopOnSignal()
    callbacks: list[BaseCallback] = [ImpedanceLoggerCallback(), stop]
    if options.eval_freq > 0:
        # a run shorter than eval_freq is evaluated once, at its end: it too gets best_model.zip and a figure
        eval_freq = min(options.eval_freq, int(hyperparams["n_timesteps"]))
        after_evaluation: list[BaseCallback] = [
            ImpedanceFigureCallback(config["env_id"], runs.env_kwargs_of(config), seed=config["seed"] + 2000)]
        if options.on_evaluation is not None:
            after_evaluation.append(ReportEvaluation(options.on_evaluation))
        evaluation = EvalCallback(eval_env, n_eval_episodes=options.eval_episodes,
                                  eval_freq=max(eval_freq // env.num_envs, 1), log_path=str(run_dir),
                                  best_model_save_path=str(run_dir), verbose=0,
                                  callback_after_eval=CallbackList(after_evaluation))
        for callback in after_evaluation:  # a CallbackList's members do not learn their EvalCallback otherwise
            callback.parent = evaluation
        if checkpoint is not None:
            # evaluations stay at multiples of eval_freq env steps: the callback counts its calls from the
            # checkpoint, which need not be a multiple of eval_freq
            evaluation.n_calls = model.num_timesteps // env.num_envs
            if (run_dir / "evaluations.npz").exists():
                _restore_evaluations(evaluation, run_dir / "evaluations.npz", model.num_timesteps)
        callbacks.append(evaluation)
    if options.checkpoint_freq > 0:  # after the evaluation: a checkpoint holds the evaluations up to its step
        callbacks.append(PeriodicCheckpoint(run_dir, options.checkpoint_freq))
    return OpenRun(config, run_dir, model, CallbackList(callbacks), stop, checkpoint is not None)


def _restore_evaluations(callback: EvalCallback, path: Path, up_to: int) -> None:
    """Give a resumed run's EvalCallback the evaluations saved up to its checkpoint's ``up_to`` env steps
    (a run killed after its checkpoint may have saved later ones, which it now makes again)."""
    saved = np.load(path)
    keep = saved["timesteps"] <= up_to
    callback.evaluations_timesteps = saved["timesteps"][keep].tolist()
    callback.evaluations_results = saved["results"][keep].tolist()
    callback.evaluations_length = saved["ep_lengths"][keep].tolist()
    if keep.any():
        callback.best_mean_reward = float(np.max(np.mean(saved["results"][keep], axis=1)))


def load_resumable(run_dir: Path) -> dict[str, Any]:
    """The config of an interrupted run, checking it has a complete checkpoint."""
    config = runs.read_run_config(run_dir)
    if runs.latest_checkpoint(run_dir) is None:
        done = " (it finished)" if (run_dir / "final_model.zip").exists() else ""
        raise ConfigError(f"{run_dir} has no checkpoint to resume from{done}")
    resolve_env_id(config["env_id"])
    return config
