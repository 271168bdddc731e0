"""Per-arm hyperparameter tuning with an equal budget: ``python -m sb3_vic.tune sweeps/paper/tune_hopper.yml``.

A tune config is YAML::

    out: sweeps/tuning/hopper          # the tuning folder
    algo: td3
    n_timesteps: 30000                 # per trial, the same for every arm
    trials: 8                          # per arm, the same for every arm
    eval_freq: 5000                    # the scheduler's rungs: one report per evaluation
    eval_episodes: 3
    grace_period: 10000                # optional: env steps before early stopping may cut a trial
    seed: 0                            # of the search (and of every trial's training, without seeds)
    seeds: [0, 1]                      # optional: each trial trains these seeds in one process and
                                       # scores their mean (SBX's td3, ddpg, sac: backend: sbx)
    backend: sbx                       # optional: sb3 (default) or sbx
    startup_trials: 10                 # optional: TPE's random start-up trials (Optuna's default 10)
    conf_file: sweeps/paper/hopper_study_zoo.yml   # optional: the entries the search starts from and
                                       # the tuned ones complete (default: the packaged zoo config)
    arms:
      - env: sb3_vic/Hopper-Torque-v0
      - env: sb3_vic/Hopper-VariableGain-v0
        env_kwargs: {target_smoothness_weight: 0.1}   # optional
    search:                            # hyperparameter: distribution
      learning_rate: {loguniform: [1.0e-4, 3.0e-3]}
      noise_std: {uniform: [0.05, 0.5]}
      net_arch: {choice: [[64, 64], [256, 256]]}
      learning_starts: {choice: [1000, 5000]}
      train_freq: {choice: [1, 4]}

Each arm is searched by Ray Tune with Optuna's TPE sampler (``OptunaSearch``; its first
``startup_trials`` trials are random) and cut early by ASHA (``ASHAScheduler`` on the env steps,
reduction factor 3), maximising the mean evaluation return; with ``seeds``, the mean over the seeds,
which train in lockstep (:mod:`sb3_vic.groups`) so that ASHA compares every trial on all of them.
Its first trial runs the id's entry's values (``conf_file``'s, else the packaged one's; "packaged" in
``tuning.md``) where they lie inside the search (else ``tuning.md`` names those it cannot draw), so that
the tuned entry is compared with the one it would replace at the same seeds and budget.
Every arm gets the same ``trials`` and ``n_timesteps``: the equal effort a fair comparison of
parametrisations needs. Each trial is an ordinary :func:`sb3_vic.training.train`
run folder under ``<out>/<arm>/<trial>/`` (with ``seeds``, one per seed in ``<trial>/seed=<s>/``);
Ray Tune's own records are in ``<out>/<arm>/tune/``.

Written to ``<out>/``, atomically, after each arm:

- ``tuned.yml``: one rl_zoo3-format entry per arm's env id, the id's entry (as above) with the
  best trial's values (``n_timesteps`` stays the entry's), for ``sb3_vic.train --conf-file``
  and a sweep's ``conf_file``;
- ``tuning.md``: each arm's trials, their values, the env steps they reached and their last
  evaluation score.

Running the command again skips the arms already in ``tuned.yml`` when their search was the
same, and refuses a changed one. An arm stopped part way (Ctrl-C, or a kill after Ray Tune's last
save of its state) resumes at the trial: ``Tuner.restore`` keeps its finished trials and its
sampler's state, and starts its unfinished trials again from their first step (with the trials at
once, ``--workers``, of its first run).
Everything is checked before Ray starts: an unknown
hyperparameter, an empty range or choice, a budget below one evaluation, two arms on one id.
On a multi-node cluster (``--address``) the trials write into ``out``, so ``out`` must be on a
filesystem every node mounts (Ray Tune's own requirement since Ray 2.7).
"""

from __future__ import annotations

import argparse
import math
import shutil
import sys
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from sb3_vic.algos import BACKENDS
from sb3_vic.config import ConfigError, is_int, load_yaml, parse_value
from sb3_vic.runs import atomic_write_text
from sb3_vic.sweep import start_ray
from sb3_vic.training import zoo_entry

#: what a search may tune: the learner's main hyperparameters (rl_zoo3 names; ``net_arch`` is
#: ``policy_kwargs``' network, the same for actor and critic)
SEARCHABLE = ("learning_rate", "noise_std", "net_arch", "learning_starts", "train_freq", "gradient_steps",
              "batch_size", "gamma", "tau")
DISTRIBUTIONS = ("loguniform", "uniform", "choice")
REDUCTION_FACTOR = 3
STARTUP_TRIALS = 10  # Optuna TPE's n_startup_trials default
#: the keys of a search that make an arm's tuning the same on resume
SEARCH_KEYS = ("algo", "backend", "conf_file", "n_timesteps", "trials", "startup_trials", "eval_freq", "eval_episodes",
               "grace_period", "seed", "seeds", "search")


def load_tune_config(path: Path) -> dict[str, Any]:
    """The tune config, checked; ConfigError says what is missing or wrong and what is allowed."""
    config = load_yaml(path)
    if not isinstance(config, dict):
        raise ConfigError(f"{path} must be a mapping")
    for key in ("out", "n_timesteps", "trials", "arms", "search"):
        if key not in config:
            raise ConfigError(f"{path} lacks {key!r}")
    config.setdefault("algo", "td3")
    config.setdefault("eval_freq", 5000)
    config.setdefault("eval_episodes", 3)
    config.setdefault("seed", 0)
    config.setdefault("seeds", [config["seed"]])
    config.setdefault("backend", "sb3")
    config.setdefault("startup_trials", STARTUP_TRIALS)
    config.setdefault("conf_file", None)
    for key, minimum in (("n_timesteps", 1), ("trials", 1), ("eval_freq", 1), ("eval_episodes", 1),
                         ("startup_trials", 0)):
        if not is_int(config[key]) or config[key] < minimum:
            raise ConfigError(f"{path}: {key} must be an integer >= {minimum}, got {config[key]!r}")
    if config["n_timesteps"] < config["eval_freq"]:
        raise ConfigError(f"{path}: n_timesteps {config['n_timesteps']} is below one evaluation (eval_freq "
                          f"{config['eval_freq']}): no trial would report a score")
    seeds = config["seeds"]
    if not isinstance(seeds, list) or not seeds or not all(is_int(s) and s >= 0 for s in seeds) or len(
            set(seeds)) < len(seeds):
        raise ConfigError(f"{path}: seeds must be a non-empty list of distinct non-negative integers, got {seeds!r}")
    if config["backend"] not in BACKENDS:
        raise ConfigError(f"{path}: backend must be one of {', '.join(BACKENDS)}, got {config['backend']!r}")
    if len(seeds) > 1:
        from sb3_vic.groups import check_groupable

        check_groupable(config["algo"], config["backend"], f"{path}: seeds {seeds}", "give one seed")
    config.setdefault("grace_period", min(2 * config["eval_freq"], config["n_timesteps"]))
    if not is_int(config["grace_period"]) or not config["eval_freq"] <= config["grace_period"] <= config[
            "n_timesteps"]:
        raise ConfigError(f"{path}: grace_period must be an integer from eval_freq ({config['eval_freq']}) to "
                          f"n_timesteps ({config['n_timesteps']}), got {config['grace_period']!r}")
    _check_search(path, config["search"])
    if not isinstance(config["arms"], list) or not config["arms"] or not all(
            isinstance(arm, dict) and "env" in arm for arm in config["arms"]):
        raise ConfigError(f"{path}: arms must be a non-empty list of mappings, each with an env")
    from sb3_vic.registration import resolve_env_id

    seen: dict[str, dict] = {}
    for arm in config["arms"]:
        arm["env"] = resolve_env_id(arm["env"])
        if arm["env"] in seen:
            raise ConfigError(f"{path}: two arms on {arm['env']}: tuned.yml holds one entry per env id, so "
                              "tune arms of one id with other env_kwargs in another config")
        seen[arm["env"]] = arm
        zoo_entry(config["algo"], arm["env"], config["conf_file"])
    return config


def _check_search(path: Path, search: Any) -> None:
    if not isinstance(search, dict) or not search:
        raise ConfigError(f"{path}: search must map hyperparameters to distributions, e.g. "
                          "learning_rate: {loguniform: [1.0e-4, 3.0e-3]}")
    for name, spec in search.items():
        if name not in SEARCHABLE:
            raise ConfigError(f"{path}: search: unknown hyperparameter {name!r}; tunable are {', '.join(SEARCHABLE)}")
        if not isinstance(spec, dict) or len(spec) != 1 or next(iter(spec)) not in DISTRIBUTIONS:
            raise ConfigError(f"{path}: search: {name} must be one of {{loguniform: [low, high]}}, "
                              f"{{uniform: [low, high]}} or {{choice: [values]}}, got {spec!r}")
        kind, values = next(iter(spec.items()))
        if kind == "choice":
            if not isinstance(values, list) or not values:
                raise ConfigError(f"{path}: search: {name}: choice must be a non-empty list, got {values!r}")
            continue
        if (not isinstance(values, list) or len(values) != 2
                or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                           for v in values)):
            raise ConfigError(f"{path}: search: {name}: {kind} takes [low, high], two finite numbers, got {values!r}")
        low, high = values
        if not low < high:
            raise ConfigError(f"{path}: search: {name}: the range [{low}, {high}] is empty; low must be below high")
        if kind == "loguniform" and low <= 0:
            raise ConfigError(f"{path}: search: {name}: loguniform needs low > 0, got {low}")


def param_space(search: dict[str, Any]) -> dict[str, Any]:
    """Ray Tune's search space for a checked ``search`` (``net_arch`` choices as strings: Optuna's
    categorical distribution takes only scalars)."""
    from ray import tune

    space = {}
    for name, spec in search.items():
        kind, values = next(iter(spec.items()))
        if kind == "choice":
            space[name] = tune.choice([str(v) if isinstance(v, list) else v for v in values])
        else:
            space[name] = getattr(tune, kind)(float(values[0]), float(values[1]))
    return space


def entry_point(entry: dict[str, Any], search: dict[str, Any]) -> tuple[dict[str, Any] | None, list[str]]:
    """The entry's values of the searched hyperparameters as a point of ``param_space``, and those the
    search cannot draw (``"learning_starts 5000 (choice [1000, 2000])"``); the point is None when there are
    any, for then the search cannot start from the entry."""
    point, outside = {}, []
    for name, spec in search.items():
        kind, values = next(iter(spec.items()))
        if name == "net_arch":
            policy_kwargs = entry.get("policy_kwargs") or {}
            value = (parse_value(policy_kwargs) if isinstance(policy_kwargs, str) else policy_kwargs).get("net_arch")
        else:
            value = entry.get(name)
        if kind == "choice" and value in values:
            point[name] = str(value) if isinstance(value, list) else value
        elif kind != "choice" and value is not None and values[0] <= value <= values[1]:
            point[name] = float(value)
        else:
            outside.append(f"{name} {value} ({kind} {values})")
    return (None if outside else point), outside


def overrides_of(params: dict[str, Any]) -> dict[str, Any]:
    """A trial's sampled values as zoo-entry overrides: ``net_arch`` becomes ``policy_kwargs``, and
    values of integer hyperparameters become ints."""
    overrides = {}
    for name, value in params.items():
        if name == "net_arch":
            overrides["policy_kwargs"] = f"dict(net_arch={value})"
        elif name in ("learning_starts", "train_freq", "gradient_steps", "batch_size"):
            overrides[name] = int(value)
        else:
            overrides[name] = value
    return overrides


def trainable(params: dict[str, Any], *, arm: dict[str, Any], tuning: dict[str, Any], folder: str) -> None:
    """One trial: a :func:`~sb3_vic.training.train` run (one per seed of ``seeds``, trained in lockstep, in
    ``<trial>/seed=<s>/``) that reports each evaluation's score to Ray Tune, the mean over the seeds."""
    import torch
    from ray import tune

    from sb3_vic.training import TrainOptions, run_config, train

    torch.set_num_threads(1)
    overrides = {**overrides_of(params), "n_timesteps": tuning["n_timesteps"]}
    seeds = tuning["seeds"]
    configs = [run_config(tuning["algo"], arm["env"], seed, tuning["conf_file"], overrides, arm.get("env_kwargs"),
                          tuning["backend"]) for seed in seeds]
    trial_dir = Path(folder) / tune.get_context().get_trial_id()
    if trial_dir.exists():  # a trial that a stopped tuning left unfinished starts again from its first step
        shutil.rmtree(trial_dir)
    run_dirs = [trial_dir] if len(seeds) == 1 else [trial_dir / f"seed={seed}" for seed in seeds]
    for run_dir in run_dirs:
        run_dir.mkdir(parents=True)
    scores: dict[int, list[float]] = {}

    def report(steps: int, score: float) -> None:  # in lockstep, every seed evaluates at the same steps
        scores.setdefault(steps, []).append(score)
        if len(scores[steps]) == len(seeds):
            tune.report({"env_steps": steps, "score": float(np.mean(scores.pop(steps)))})

    options = TrainOptions(tuning["eval_freq"], tuning["eval_episodes"], checkpoint_freq=-1, progress_bar=False,
                           device="cpu", on_evaluation=report)
    if len(seeds) == 1:
        train(configs[0], run_dirs[0], options)
    else:
        from sb3_vic.groups import train_group

        train_group(list(zip(configs, run_dirs)), options)


def arm_name(arm: dict[str, Any]) -> str:
    """The arm's folder name: its id without the namespace, and its env kwargs."""
    kwargs = "".join(f"__{k}={v}" for k, v in sorted((arm.get("env_kwargs") or {}).items()))
    return arm["env"].split("/")[-1] + kwargs.replace(" ", "")


def tune_arm(arm: dict[str, Any], tuning: dict[str, Any], workers: int) -> list[dict[str, Any]] | None:
    """Search one arm, or resume its stopped search; its trials (``params``, ``env_steps`` reached, last
    ``score``), best first, or None when the search was stopped before its last trial ended."""
    from optuna.samplers import TPESampler
    from ray import tune
    from ray.tune.schedulers import ASHAScheduler
    from ray.tune.search.optuna import OptunaSearch

    folder = Path(tuning["out"]).resolve() / arm_name(arm)
    if tuning["conf_file"]:  # Ray Tune runs a trial in its own folder: a relative path would not resolve there
        tuning = {**tuning, "conf_file": str(Path(tuning["conf_file"]).resolve())}
    start, _ = entry_point(arm_entry(arm, tuning), tuning["search"])
    function = tune.with_resources(tune.with_parameters(trainable, arm=arm, tuning=tuning, folder=str(folder)),
                                   {"cpu": 1})
    if tune.Tuner.can_restore(folder / "tune"):
        print(f"sb3_vic.tune: resuming {arm_name(arm)}'s search: its finished trials stay, its unfinished ones "
              "start again", flush=True)
        tuner = tune.Tuner.restore(str(folder / "tune"), function, resume_unfinished=True)
    else:
        sampler = TPESampler(seed=tuning["seed"], n_startup_trials=tuning["startup_trials"])
        searcher = OptunaSearch(metric="score", mode="max", sampler=sampler,
                                points_to_evaluate=[start] if start is not None else None)
        scheduler = ASHAScheduler(time_attr="env_steps", metric="score", mode="max", max_t=tuning["n_timesteps"],
                                  grace_period=tuning["grace_period"], reduction_factor=REDUCTION_FACTOR)
        tuner = tune.Tuner(function, param_space=param_space(tuning["search"]),
                           tune_config=tune.TuneConfig(search_alg=searcher, scheduler=scheduler,
                                                       num_samples=tuning["trials"], max_concurrent_trials=workers),
                           run_config=tune.RunConfig(storage_path=str(folder), name="tune", verbose=0))
    results = tuner.fit()
    # a trial ended when it failed or Ray Tune marked its last result done (its budget, or ASHA cut it); after
    # Ctrl-C, Ray Tune also counts the interrupted trials as terminated, so its num_terminated would not tell
    ended = sum(result.error is not None or bool(result.metrics.get("done")) for result in results)
    if ended < tuning["trials"]:  # Ray Tune caught Ctrl-C and saved
        print(f"sb3_vic.tune: stopped: {ended} of {arm_name(arm)}'s "
              f"{tuning['trials']} trials ended; the same command resumes its search", file=sys.stderr)
        return None
    trials = []
    for result in results:
        if result.error is not None or not result.metrics:
            trials.append({"trial": Path(result.path).name, "params": result.config, "env_steps": 0,
                           "score": float("nan"), "error": str(result.error)[:500]})
            continue
        trials.append({"trial": result.metrics["trial_id"], "params": result.config,
                       "env_steps": int(result.metrics["env_steps"]), "score": float(result.metrics["score"]),
                       "packaged": result.config == start})
    # best: the highest last score among the trials that ran the whole budget (ASHA's survivors)
    trials.sort(key=lambda t: (t["env_steps"] >= tuning["n_timesteps"], -math.inf if math.isnan(t["score"])
                               else t["score"]), reverse=True)
    return trials


def arm_entry(arm: dict[str, Any], tuning: dict[str, Any]) -> dict[str, Any]:
    """The arm's id's entry: ``conf_file``'s, else the packaged one."""
    return zoo_entry(tuning["algo"], arm["env"], tuning["conf_file"])[0]


def tuned_entry(arm: dict[str, Any], tuning: dict[str, Any], best: dict[str, Any]) -> dict[str, Any]:
    """The arm's id's entry (:func:`arm_entry`) with the best trial's values."""
    return {**arm_entry(arm, tuning), **overrides_of(best["params"])}


def markdown(results: dict[str, list[dict[str, Any]]], tuning: dict[str, Any]) -> str:
    names = list(tuning["search"])
    seeds = tuning["seeds"]
    lines = [f"# Tuning: {tuning['algo']} ({tuning['backend']}), {tuning['trials']} trials per arm (the first "
             f"{tuning['startup_trials']} random), {tuning['n_timesteps']} env steps each at most (ASHA, grace period "
             f"{tuning['grace_period']}, reduction factor {REDUCTION_FACTOR}), scored on seed"
             + (f" {seeds[0]}" if len(seeds) == 1 else f"s {', '.join(map(str, seeds))} (their mean)"), ""]
    arms = {arm_name(arm): arm for arm in tuning["arms"]}
    for arm, trials in results.items():
        lines += [f"## {arm}", ""]
        if arm in arms:
            _, outside = entry_point(arm_entry(arms[arm], tuning), tuning["search"])
            if outside:
                lines += [f"No trial ran the entry's values, for the search cannot draw them: "
                          f"{'; '.join(outside)}.", ""]
        lines += ["| trial | " + " | ".join(names) + " | env steps | last score |", "|---|" + "---|" * (len(names) + 2)]
        for t in trials:
            values = " | ".join(_short(t["params"].get(n)) for n in names)
            score = "failed" if math.isnan(t["score"]) else f"{t['score']:.1f}"
            name = f"{t['trial']} (packaged)" if t.get("packaged") else t["trial"]
            lines.append(f"| {name} | {values} | {t['env_steps']} | {score} |")
        lines.append("")
    return "\n".join(lines)


def _short(value: Any) -> str:
    return f"{value:.3g}" if isinstance(value, float) else str(value)


def run_tuning(tuning: dict[str, Any], address: str | None = None, workers: int = 2) -> Path:
    """Tune every arm not yet in ``tuned.yml``; returns the path of ``tuned.yml``."""
    import ray

    out = Path(tuning["out"])
    out.mkdir(parents=True, exist_ok=True)
    tuned_path, record_path = out / "tuned.yml", out / "tuning.yml"
    tuned = yaml.safe_load(tuned_path.read_text()) if tuned_path.exists() else {}
    recorded = yaml.safe_load(record_path.read_text()) if record_path.exists() else {}
    search = {key: tuning[key] for key in SEARCH_KEYS}
    before = recorded.get("search") or {}
    # a tuning recorded before seeds, backend, conf_file and startup_trials existed ran their defaults
    before = {"backend": "sb3", "conf_file": None, "startup_trials": STARTUP_TRIALS,
              "seeds": [before.get("seed", 0)], **before}
    if recorded and before != search:  # an arm tuned, or one stopped part way, under another search
        raise ConfigError(f"{out} holds a tuning with another search ({recorded.get('search')!r}); give this one "
                          "another out folder, or restore the search it ran with")
    pending = [arm for arm in tuning["arms"] if arm["env"] not in tuned]
    results: dict[str, list[dict[str, Any]]] = recorded.get("results", {})
    if not pending:
        return tuned_path
    atomic_write_text(record_path, yaml.safe_dump({"search": search, "results": results}, sort_keys=False))
    start_ray(address, workers)
    try:
        for arm in pending:
            trials = tune_arm(arm, tuning, workers)
            if trials is None:
                raise KeyboardInterrupt
            results[arm_name(arm)] = trials
            best = next((t for t in trials if not math.isnan(t["score"])), None)
            if best is None:
                raise ConfigError(f"every trial of {arm_name(arm)} failed: see {out / arm_name(arm) / 'tune'}")
            tuned[arm["env"]] = tuned_entry(arm, tuning, best)
            atomic_write_text(record_path, yaml.safe_dump({"search": search, "results": results}, sort_keys=False))
            atomic_write_text(out / "tuning.md", markdown(results, tuning) + "\n")
            atomic_write_text(tuned_path, "# written by python -m sb3_vic.tune; the evidence is tuning.md\n"
                              + yaml.safe_dump(tuned, sort_keys=False))
    finally:
        ray.shutdown()
    return tuned_path


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m sb3_vic.tune", description=__doc__.split("\n")[0])
    parser.add_argument("config", type=Path, help="the tune config's YAML")
    parser.add_argument("--address", help="join this Ray cluster (default: start a local one)")
    parser.add_argument("--workers", type=int, default=2, help="trials at once (default 2)")
    args = parser.parse_args(argv)
    try:
        if args.workers < 1:
            raise ConfigError(f"--workers must be >= 1, got {args.workers}")
        path = run_tuning(load_tune_config(args.config), args.address, args.workers)
    except ConfigError as error:
        sys.exit(f"sb3_vic.tune: error: {error}")
    except ImportError as error:  # ray without its tune extra, or no optuna
        sys.exit(f"sb3_vic.tune: error: {error}; install them with pip install 'sb3_vic[sweep]'")
    except KeyboardInterrupt:
        sys.exit(130)
    print(f"wrote {path}; the evidence is {path.parent / 'tuning.md'}")


if __name__ == "__main__":
    main()
