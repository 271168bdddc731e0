"""Multi-seed studies on Ray: ``python -m sb3_vic.sweep sweeps/pilots/hopper_reduced.yml``.

A sweep config is YAML::

    out: sweeps/results/hopper_reduced   # the sweep folder (relative to the current directory)
    algo: td3                           # or a list: every arm runs with each
    backend: sbx                        # optional: sb3 (PyTorch, default) or sbx (JAX), for every trial
    n_timesteps: 60000
    seeds: [0, 1, 2, 3, 4]
    eval_freq: 5000                     # optional: evaluation every N steps (default 10000)
    eval_episodes: 5                    # optional
    solved_threshold: 100               # optional: the report's "solved" score
    seeds_per_process: 5                # optional (SBX's td3, ddpg, sac): an arm's trials train K seeds a
                                        # process, in lockstep (sb3_vic.groups); default 1
    arms:
      - env: sb3_vic/Hopper-Torque-v0
      - env: sb3_vic/Hopper-FixedGain-v0
        env_kwargs: {kp: [1.0, 3.0, 5.0, 10.0]}   # a list is a grid axis; a per-joint value is
                                                  # one point of it: kp: [[300, 300, 150, ...]]
                                                  # {per_seed: [0, 1, 2]}: seed s takes value s mod 3
        seeds: [0, 1, 2]                          # optional, per arm
        hyperparams: {noise_std: 0.2}             # optional, per arm
        algo: ddpg                                # optional, per arm (or a list): replaces the sweep's

The grid is algo x arms x env kwargs x seeds (an arm with its own algo runs with that one only);
each trial is one :func:`sb3_vic.training.train` run. Trials start in the order listed (arm by arm,
each arm's seeds in turn: list an arm once per seed, as ``sweeps/paper/arm_study_height.yml`` does, to
run the arms seed by seed), in parallel as Ray tasks, one CPU (and one torch thread) each by default;
``--address`` joins an existing cluster (a ``host:port`` where nothing answers is an error
within 5 s). Each trial trains in a temporary folder of the node that runs it and sends its run
folder back, which the driver unpacks into ``<out>/trials/<trial>/attempt_<n>/``: results reach
the out folder from every node without a shared filesystem. A trial that raises, or whose worker
or node dies, is recorded with its error and retried once; the others go on. A finished trial has
a ``result.json`` (with the node it ran on, its final metrics and its robustness) and a
``final_episode.npz`` (:func:`run_trial`): running the sweep again skips
it (resume) and never overwrites it, and refuses to go on if it finished with another config than
the one now asked for (a kwarg the package added since counts as unchanged at its constructor
default). Ctrl-C cancels the running trials and keeps every finished one; ``kill -USR1 <pid>`` lets
the running trials finish and starts no more (for a session or an allocation about to end). Trials
are handed to Ray as the cluster's CPUs free up, in the order listed.
"""

from __future__ import annotations

import argparse
import io
import itertools
import json
import os
import signal
import socket
import sys
import tarfile
import tempfile
import threading
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
from rich.console import Console
from rich.live import Live
from rich.table import Table

from sb3_vic.algos import BACKENDS
from sb3_vic.config import ConfigError, is_int, load_yaml
from sb3_vic.registration import constructor_defaults
from sb3_vic.runs import CONFIG, atomic_write_text, config_yaml, env_kwargs_of, read_run_config
from sb3_vic.signals import stopping_on_signals

RESULT = "result.json"
FINAL_EPISODE = "final_episode.npz"  # in a trial's run folder: its first final episode, step by step
FINAL_SEED = 10_000  # env seeds of a finished trial's final measurement, apart from training's and evaluation's


@dataclass(frozen=True)
class Trial:
    """One training of the grid."""

    algo: str
    env_id: str
    env_kwargs: dict[str, Any]
    seed: int
    hyperparams: dict[str, Any]
    per_seed: tuple[str, ...] = ()  # env kwargs whose value follows the seed: one arm across their values

    @property
    def arm(self) -> str:
        """The arm's label: algo, env and kwargs, e.g. ``td3 Hopper-FixedGain-v0 kp=5.0``
        (``circle=per_seed`` for a kwarg that follows the seed)."""
        kwargs = " ".join(f"{k}={'per_seed' if k in self.per_seed else _label_value(v)}"
                          for k, v in sorted(self.env_kwargs.items()))
        return " ".join(filter(None, [self.algo, self.env_id.split("/")[-1], kwargs]))

    @property
    def name(self) -> str:
        """A folder name unique in the sweep."""
        return f"{self.arm.replace(' ', '__')}__seed={self.seed}".replace("/", "-")


def _label_value(value: Any) -> str:
    """An env kwarg's value in an arm's label: a sequence without spaces (``kp=[30.0,30.0,15.0]``), so that
    it stays one word of the label and of the trial's folder name."""
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(_label_value(v) for v in value) + "]"
    return str(value)


def load_sweep(path: Path) -> dict[str, Any]:
    """The sweep config; ConfigError says what is missing or malformed."""
    sweep = load_yaml(path)
    if not isinstance(sweep, dict):
        raise ConfigError(f"{path} must be a mapping")
    for key in ("out", "n_timesteps", "seeds", "arms"):
        if key not in sweep:
            raise ConfigError(f"{path} lacks {key!r}")
    if not isinstance(sweep["arms"], list) or not all(isinstance(a, dict) and "env" in a for a in sweep["arms"]):
        raise ConfigError(f"{path}: arms must be a list of mappings, each with an env")
    for where, seeds in [("seeds", sweep["seeds"])] + [(f"arm {a['env']}: seeds", a["seeds"])
                                                       for a in sweep["arms"] if "seeds" in a]:
        if not isinstance(seeds, list) or not seeds or not all(is_int(s) for s in seeds):
            raise ConfigError(f"{path}: {where} must be a non-empty list of integers, got {seeds!r}")
    for arm in sweep["arms"]:
        for name, value in (arm.get("env_kwargs") or {}).items():
            if isinstance(value, dict) and "per_seed" in value and not (
                    _is_per_seed(value) and isinstance(value["per_seed"], list) and value["per_seed"]):
                raise ConfigError(f"{path}: arm {arm['env']}: env_kwargs {name}: per_seed takes a non-empty list "
                                  f"of values, one per seed (seed s takes value s mod its length), got {value!r}")
    if sweep.get("backend", "sb3") not in BACKENDS:
        raise ConfigError(f"{path}: backend must be one of {', '.join(BACKENDS)}, got {sweep['backend']!r}")
    for key, minimum in (("eval_freq", -1), ("eval_episodes", 1), ("seeds_per_process", 1)):
        if key in sweep and not (is_int(sweep[key]) and sweep[key] >= minimum):
            raise ConfigError(f"{path}: {key} must be an integer >= {minimum}, got {sweep[key]!r}")
    trials = expand(sweep)
    if int(sweep.get("seeds_per_process", 1)) > 1:
        from sb3_vic.groups import check_groupable

        for algo in sorted({trial.algo for trial in trials}):
            check_groupable(algo, sweep.get("backend", "sb3"),
                            f"{path}: seeds_per_process {sweep['seeds_per_process']}",
                            "drop seeds_per_process")
    hyperparams_of: dict[str, dict[str, Any]] = {}
    for trial in trials:
        first = hyperparams_of.setdefault(trial.arm, trial.hyperparams)
        if first != trial.hyperparams:
            raise ConfigError(f"{path}: arm {trial.arm!r} is listed with hyperparams {first!r} and "
                              f"{trial.hyperparams!r}, and the report would pool them under that one label: tell "
                              "them apart by an env kwarg (e.g. action_filter) or algo, or run them in two sweeps")
    return sweep


def check_arms(sweep: dict[str, Any], path: Path) -> None:
    """Build each arm's env once (every distinct id and env kwargs), so that a kwarg the env refuses stops the
    sweep before any trial starts, with a line naming the arm, instead of failing every trial of it."""
    import gymnasium as gym

    import sb3_vic  # noqa: F401  (registers the ids)

    seen = set()
    for trial in expand(sweep):
        key = (trial.env_id, json.dumps(trial.env_kwargs, sort_keys=True, default=str))
        if key in seen:
            continue
        seen.add(key)
        try:
            gym.make(trial.env_id, **trial.env_kwargs).close()
        except (ValueError, TypeError, gym.error.Error) as error:
            lists = [k for arm in sweep["arms"] if arm["env"] == trial.env_id
                     for k, v in (arm.get("env_kwargs") or {}).items() if isinstance(v, list) and k in str(error)]
            hint = (f" (a list is a grid axis, one arm a value: write {lists[0]}: [[...]] for one value that is a "
                    "list)" if lists else "")
            raise ConfigError(f"{path}: arm {trial.arm!r}: {error}{hint}") from None


def expand(sweep: dict[str, Any]) -> list[Trial]:
    """Every trial of the grid: algo x arm x env-kwarg grid x seeds. An env kwarg given as
    ``{per_seed: [v0, v1, ...]}`` is no axis: the trial of seed ``s`` takes ``v[s % len(v)]``
    (the paper's arm trainings: "each with a different circle")."""
    algos = _as_list(sweep.get("algo", "td3"))
    pairs = []  # (algo, arm), arm by arm for each of the sweep's algos; an arm's own algos with the first
    for algo in algos:
        for arm in sweep["arms"]:
            if "algo" not in arm:
                pairs.append((algo, arm))
            elif algo == algos[0]:
                pairs += [(own, arm) for own in _as_list(arm["algo"])]
    trials = []
    for algo, arm in pairs:
        kwargs = arm.get("env_kwargs") or {}
        per_seed = {k: v["per_seed"] for k, v in kwargs.items() if _is_per_seed(v)}
        grid = {k: v if isinstance(v, list) else [v] for k, v in kwargs.items() if k not in per_seed}
        for values in itertools.product(*grid.values()):
            for seed in arm.get("seeds", sweep["seeds"]):
                chosen = {k: v[int(seed) % len(v)] for k, v in per_seed.items()}
                trials.append(Trial(algo, arm["env"], {**dict(zip(grid, values)), **chosen}, int(seed),
                                    dict(arm.get("hyperparams") or {}), tuple(per_seed)))
    return trials


def _as_list(value: Any) -> list:
    return value if isinstance(value, list) else [value]


def _is_per_seed(value: Any) -> bool:
    return isinstance(value, dict) and set(value) == {"per_seed"}


def trial_config(trial: Trial, sweep: dict[str, Any]) -> dict[str, Any]:
    """The :func:`sb3_vic.training.train` config of a trial: its id's packaged zoo entry, overridden."""
    from sb3_vic.training import run_config

    return run_config(trial.algo, trial.env_id, trial.seed, sweep.get("conf_file"),
                      {**trial.hyperparams, "n_timesteps": sweep["n_timesteps"]}, trial.env_kwargs,
                      sweep.get("backend", "sb3"))


def robustness(model: Path, seeds: list[int]) -> dict[str, dict[str, float]]:
    """The mean metrics of ``model`` on ``seeds`` under each of its robot's ``robustness`` conditions, by label."""
    from sb3_vic.evaluation import episode_metrics, episodes_by_condition, robustness_conditions, summary

    conditions = robustness_conditions(model, None, {})
    return {label: summary([episode_metrics(e) for e in episodes])
            for label, episodes in episodes_by_condition(model, None, {}, conditions, seeds).items()}


def run_trial(trial: Trial, config: dict[str, Any], attempt: int, eval_freq: int, eval_episodes: int,
              threads: int) -> dict[str, Any]:
    """Train one trial, then measure its final model on ``eval_episodes`` deterministic episodes
    (seeds from ``FINAL_SEED``): the record's ``final_metrics`` are their means, ``solved`` being
    the fraction of episodes that meet the robot's ``solved_criteria``; its ``robustness``, the same
    means on the same seeds under each of the robot's ``robustness`` conditions (the arm on 5 table
    heights, the hopper on 3 grounds). The first final episode is saved as ``FINAL_EPISODE`` in the run
    folder (:func:`sb3_vic.evaluation.save_episode`), so that the report draws the robot's figures of a
    trial without its model, which the sweep folder does not keep in git.

    It runs wherever Ray puts it, in a temporary folder of that node, and returns its record
    (status ``done`` or ``failed``, the node it ran on) with ``files``, the run folder as a
    gzipped tar, which the driver unpacks into the sweep's out folder: no filesystem needs to be
    shared between the nodes."""
    return run_group([trial], [config], [attempt], eval_freq, eval_episodes, threads)[0]


def run_group(trials: list[Trial], configs: list[dict[str, Any]], attempts: list[int], eval_freq: int,
              eval_episodes: int, threads: int) -> list[dict[str, Any]]:
    """:func:`run_trial` of each of ``trials``; two or more train in one process, in lockstep
    (:func:`sb3_vic.groups.train_group`), and record the group in their config (``group: {seeds, trials}``)
    and record. A group that raises fails every one of its trials, with the error."""
    import ray
    import torch

    from sb3_vic.training import TrainOptions, train

    torch.set_num_threads(threads)
    node, host = ray.get_runtime_context().get_node_id(), socket.gethostname()
    records = [{"trial": t.name, "arm": t.arm, "seed": t.seed, "attempt": a, "run_dir": f"attempt_{a}",
                "node": node, "host": host} for t, a in zip(trials, attempts)]
    if len(trials) > 1:
        group = {"seeds": [t.seed for t in trials], "trials": [t.name for t in trials]}
        configs = [{**config, "group": group} for config in configs]
        for record in records:
            record["group"] = group["trials"]
    start = time.time()
    options = TrainOptions(eval_freq, eval_episodes, checkpoint_freq=-1, progress_bar=False, device="cpu")
    with tempfile.TemporaryDirectory() as tmp:
        run_dirs = [Path(tmp) / t.name / r["run_dir"] for t, r in zip(trials, records)]
        for run_dir in run_dirs:
            run_dir.mkdir(parents=True)
        try:
            if len(trials) > 1:
                from sb3_vic.groups import train_group

                train_group(list(zip(configs, run_dirs)), options)
            else:
                train(configs[0], run_dirs[0], options)
            for record, run_dir in zip(records, run_dirs):
                record.update(status="done", **_final_measurement(run_dir, eval_episodes))
        except Exception as error:  # a crashing trial is recorded, never fatal to the sweep
            for record, run_dir in zip(records, run_dirs):
                (run_dir / "error.txt").write_text(traceback.format_exc())
                record.update(status="failed", error=f"{type(error).__name__}: {error}")
        seconds = time.time() - start
        for record, run_dir in zip(records, run_dirs):
            record["seconds"] = seconds
            buffer = io.BytesIO()
            with tarfile.open(fileobj=buffer, mode="w:gz") as tar:
                tar.add(run_dir, arcname=record["run_dir"])
            record["files"] = buffer.getvalue()
    return records


def _final_measurement(run_dir: Path, eval_episodes: int) -> dict[str, Any]:
    """The final model's metrics and robustness on the final seeds, with its first episode saved."""
    from sb3_vic.evaluation import episode_metrics, evaluate_model, save_episode, summary

    seeds = list(range(FINAL_SEED, FINAL_SEED + eval_episodes))
    model = run_dir / "final_model.zip"
    _, episodes = evaluate_model(model, None, {}, seeds)
    save_episode(run_dir / FINAL_EPISODE, episodes[0])
    return {"final_metrics": summary([episode_metrics(episode) for episode in episodes]),
            "robustness": robustness(model, seeds)}


def store_trial(record: dict[str, Any], folder: Path) -> dict[str, Any]:
    """Unpack a :func:`run_trial` record's files into the trial's ``folder``; a finished trial also gets
    its ``result.json`` (written last and atomically: it marks the trial as finished). Returns the record
    without its files."""
    record = dict(record)
    files = record.pop("files")
    folder.mkdir(parents=True, exist_ok=True)
    with tarfile.open(fileobj=io.BytesIO(files), mode="r:gz") as tar:
        tar.extractall(folder, filter="data")
    if record["status"] == "done":
        atomic_write_text(folder / RESULT, json.dumps(record, indent=2) + "\n")
    return record


def check_reachable(address: str) -> None:
    """ConfigError, within 5 s, if nothing listens at ``address`` (``host:port`` or ``ray://host:port``):
    ray.init would otherwise retry for minutes."""
    host, _, port = address.removeprefix("ray://").rpartition(":")
    if not host or not port.isdigit():
        raise ConfigError(f"--address must be host:port (or ray://host:port, or auto), got {address!r}")
    try:
        socket.create_connection((host, int(port)), timeout=5).close()
    except OSError as error:
        raise ConfigError(f"cannot reach a Ray cluster at {address}: {error.strerror or error}; start one with "
                          "`ray start --head` and pass the address it prints") from None


def start_ray(address: str | None, local_cpus: int) -> None:
    """Join the cluster at ``address`` (checked with :func:`check_reachable` unless ``"auto"``), or, with
    None, start a local Ray of ``local_cpus`` CPUs of its own, even where another cluster runs on this
    machine (``ray.init`` would join it)."""
    import ray

    # the workers import what the driver can (an outside robot's MODULE of --env MODULE:ID, in the current folder)
    path = os.pathsep.join(filter(None, [os.getcwd(), os.environ.get("PYTHONPATH")]))
    runtime_env = {"env_vars": {"PYTHONPATH": path}}
    # a local Ray's trials run at the priority of a plain training, not Ray's default lower one, under which two
    # trainings beside a sweep starved its trials (a 300-step trial then took minutes); set it to override
    os.environ.setdefault("RAY_worker_niceness", "0")
    if address:
        if address != "auto":
            check_reachable(address)
        ray.init(address=address, log_to_driver=False, runtime_env=runtime_env)
    else:
        ray.init(address="local", num_cpus=local_cpus, include_dashboard=False, log_to_driver=False,
                 runtime_env=runtime_env)


#: what must match for a finished trial to count in a resumed sweep; ``env`` is the env the trial ran with
TRIAL_KEYS = ("algo", "backend", "env_id", "seed", "env", "hyperparams")


def check_unchanged(folder: Path, config: dict[str, Any]) -> None:
    """ConfigError if the finished trial in ``folder`` ran with another config than ``config``.

    A trial's folder name holds only its arm and seed, so without this check a resumed sweep
    with, say, another ``n_timesteps`` would skip the old trials and mix them into the new one.
    The env is compared as it ran, the id's defaults with the given kwargs on top: a package default
    that changed since, where the sweep sets that kwarg, changes nothing, and so does a kwarg the
    package added since, at its constructor default."""
    record = json.loads((folder / RESULT).read_text())
    run_dir = folder / record["run_dir"]
    if not (run_dir / CONFIG).is_file():  # not written by sb3_vic.train: nothing to compare with
        return
    saved, wanted = read_run_config(run_dir), yaml.safe_load(config_yaml(config))
    saved.setdefault("backend", "sb3")  # the only backend before runs recorded theirs
    if "env_defaults" in saved:  # recorded since the arm's default target map changed
        added = yaml.safe_load(config_yaml(constructor_defaults(wanted["env_id"])))
        saved["env"], wanted["env"] = {**added, **env_kwargs_of(saved)}, env_kwargs_of(wanted)
    else:
        saved["env"], wanted["env"] = saved.get("env_kwargs") or {}, wanted["env_kwargs"]
    changes = []
    for key in TRIAL_KEYS:
        then, now = saved.get(key), wanted[key]
        if isinstance(then, dict) and isinstance(now, dict):
            changes += [f"{key}.{k}: {then.get(k)!r} then, {now.get(k)!r} now"
                        for k in sorted(then.keys() | now.keys(), key=str) if then.get(k) != now.get(k)]
        elif then != now:
            changes.append(f"{key}: {then!r} then, {now!r} now")
    if changes:
        raise ConfigError(f"trial {folder.name} finished with another config ({'; '.join(changes)}): "
                          "give the sweep another out folder, or restore the config it ran with")


class SweepStop:
    """A sweep's signals: Ctrl-C stops now (the finished trials are kept), SIGUSR1 lets the running trials finish
    and starts no more."""

    def __init__(self) -> None:
        self.interrupted, self.draining = threading.Event(), threading.Event()

    def handle(self, signum: int, frame: Any) -> None:
        (self.interrupted if signum == signal.SIGINT else self.draining).set()


def run_sweep(sweep: dict[str, Any], address: str | None = None, cpus_per_trial: float = 1.0,
              max_workers: int | None = None, retries: int = 1) -> dict[str, int]:
    """Run every unfinished trial on Ray; returns the counts of done, skipped and failed trials."""
    import ray

    local_cpus = max_workers or os.cpu_count() or 1
    if not cpus_per_trial > 0 or (address is None and cpus_per_trial > local_cpus):
        raise ConfigError(f"cpus per trial must be > 0 and at most the local Ray's {local_cpus} CPUs, got "
                          f"{cpus_per_trial} (a trial that needs more would wait forever)")
    out = Path(sweep["out"])
    trials = expand(sweep)
    configs = {t.name: trial_config(t, sweep) for t in trials}  # fail before starting anything
    finished = [t for t in trials if (out / "trials" / t.name / RESULT).exists()]
    for trial in finished:
        check_unchanged(out / "trials" / trial.name, configs[trial.name])
    pending = [t for t in trials if t not in finished]
    (out / "trials").mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "sweep.yml", yaml.safe_dump(sweep, sort_keys=False))
    counts = {"total": len(trials), "skipped": len(trials) - len(pending), "done": 0, "failed": 0,
              "not_started": 0}
    if not pending:
        return counts
    # a process whose worker or node dies is re-run by Ray itself (max_retries), one that raises by the loop below
    remote = ray.remote(num_cpus=cpus_per_trial, max_retries=retries)(run_group)
    threads = max(int(cpus_per_trial), 1)
    eval_freq, eval_episodes = int(sweep.get("eval_freq", 10000)), int(sweep.get("eval_episodes", 5))
    failures: list[dict[str, Any]] = []

    def submit(unit: list[Trial], attempts: list[int]) -> Any:
        return remote.remote(unit, [configs[t.name] for t in unit], attempts, eval_freq, eval_episodes, threads)

    def first_attempt(trial: Trial) -> int:
        folder = out / "trials" / trial.name
        return 1 + sum(1 for _ in folder.glob("attempt_*")) if folder.exists() else 1

    running: dict[Any, tuple[list[Trial], list[int], int]] = {}  # a process: its trials, their attempts, its tries
    queue = processes(pending, int(sweep.get("seeds_per_process", 1)))  # the processes not yet started
    console = Console()
    # Ctrl-C sets a flag that the loop reads: as a KeyboardInterrupt it was swallowed when it came during ray.init
    stop = SweepStop()
    draining = stop.draining
    drain = getattr(signal, "SIGUSR1", None)  # POSIX only
    with stopping_on_signals([stop], [signal.SIGINT, *([drain] if drain else [])]) as own_signals:
        if threading.current_thread() is threading.main_thread():
            print("sb3_vic.sweep: Ctrl-C stops now, keeping the finished trials" + (
                f"; kill -USR1 {os.getpid()} lets the running trials finish and starts no more" if drain else ""),
                file=sys.stderr)

        def stop_if_interrupted() -> None:
            if stop.interrupted.is_set():
                raise KeyboardInterrupt

        def slots() -> int:
            """How many processes the cluster's CPUs run at once now (nodes may join or leave): at least one."""
            return max(int(ray.cluster_resources().get("CPU", 0) // cpus_per_trial), 1)

        try:  # from Ray's start on, Ctrl-C says what was kept
            start_ray(address, local_cpus)
            own_signals()  # in case Ray's start set a handler of its own
            stop_if_interrupted()
            with Live(_progress(counts, running, draining.is_set()), refresh_per_second=2, transient=False,
                      console=console) as live:
                while running or (queue and not draining.is_set()):
                    stop_if_interrupted()
                    while queue and not draining.is_set() and len(running) < slots():  # started in the order listed
                        unit = queue.pop(0)
                        attempts = [first_attempt(trial) for trial in unit]
                        running[submit(unit, attempts)] = (unit, attempts, 0)
                    if not running:  # SIGUSR1 came before anything started
                        continue
                    ready, _ = ray.wait(list(running), num_returns=1, timeout=1.0)
                    for ref in ready:
                        unit, attempts, tries = running.pop(ref)
                        try:
                            records = [store_trial(record, out / "trials" / record["trial"])
                                       for record in ray.get(ref)]
                        except ray.exceptions.RayError as error:  # the worker or its node died: nothing came back
                            records = [{"trial": t.name, "arm": t.arm, "seed": t.seed, "attempt": a,
                                        "status": "failed", "error": f"{type(error).__name__}: {error}"[:2000]}
                                       for t, a in zip(unit, attempts)]
                        counts["done"] += sum(record["status"] == "done" for record in records)
                        failed = [(t, a, r) for t, a, r in zip(unit, attempts, records) if r["status"] != "done"]
                        failures += [record for _, _, record in failed]
                        if failed and tries < retries and not draining.is_set():  # a group's failed trials, as one
                            again, next_attempts = [t for t, _, _ in failed], [a + 1 for _, a, _ in failed]
                            running[submit(again, next_attempts)] = (again, next_attempts, tries + 1)
                        else:
                            counts["failed"] += len(failed)
                    live.update(_progress(counts, running, draining.is_set()))
            if not console.is_terminal:  # rich leaves the table's last line open when it does not refresh in place
                console.line()
            counts["not_started"] = sum(len(unit) for unit in queue)
        except KeyboardInterrupt:
            for ref in running:
                ray.cancel(ref, force=True)
            print(f"interrupted: {counts['done'] + counts['skipped']} finished trials kept in {out}; "
                  "run the same command again to resume", file=sys.stderr)
            raise
        finally:
            if failures:
                with open(out / "failures.jsonl", "a") as log:
                    for record in failures:
                        log.write(json.dumps(record) + "\n")
            ray.shutdown()
    return counts


def processes(trials: list[Trial], per_process: int) -> list[list[Trial]]:
    """``trials`` as the processes that train them: each alone, or, with ``per_process`` K > 1, the trials of
    an arm (the same label and hyperparameters) K at a time, in the order their first trial is listed."""
    by_arm: dict[str, list[Trial]] = {}
    for trial in trials:
        by_arm.setdefault(trial.arm + json.dumps(trial.hyperparams, sort_keys=True, default=str), []).append(trial)
    units = [arm[i:i + per_process] for arm in by_arm.values() for i in range(0, len(arm), per_process)]
    return sorted(units, key=lambda unit: trials.index(unit[0]))


def _progress(counts: dict[str, int], running: dict[Any, tuple[list[Trial], list[int], int]], draining: bool) -> Table:
    table = Table(title="sweep: finishing the running trials, starting no more" if draining else "sweep")
    for column in ("total", "skipped (finished before)", "done", "running", "failed"):
        table.add_column(column, justify="right")
    table.add_row(str(counts["total"]), str(counts["skipped"]), str(counts["done"]),
                  str(sum(len(unit) for unit, _, _ in running.values())),
                  str(counts["failed"]))
    return table


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m sb3_vic.sweep", description=__doc__.split("\n")[0])
    parser.add_argument("config", type=Path, help="the sweep's YAML")
    parser.add_argument("--address", help="join this Ray cluster (default: start a local one)")
    parser.add_argument("--cpus-per-trial", type=float, default=1.0)
    parser.add_argument("--max-workers", type=int, help="CPUs of the local Ray (default: all)")
    parser.add_argument("--out", help="override the config's out folder")
    args = parser.parse_args(argv)
    try:
        sweep = load_sweep(args.config)
        check_arms(sweep, args.config)
        if args.out:
            sweep["out"] = args.out
        counts = run_sweep(sweep, args.address, args.cpus_per_trial, args.max_workers)
    except ConfigError as error:
        sys.exit(f"sb3_vic.sweep: error: {error}")
    except KeyboardInterrupt:
        sys.exit(130)
    if counts["not_started"]:  # SIGUSR1: the running trials finished, the rest never started
        print(f"stopped on request: {counts['done']} trials done, {counts['failed']} failed, {counts['not_started']} "
              "not started; run the same command again to run them", file=sys.stderr)
        sys.exit(130)
    print(f"{counts['done']} trials done, {counts['skipped']} skipped (finished before), {counts['failed']} failed "
          f"(see {Path(sweep['out']) / 'failures.jsonl'})" if counts["failed"] else
          f"{counts['done']} trials done, {counts['skipped']} skipped (finished before)")
    if counts["failed"]:
        sys.exit(1)


if __name__ == "__main__":
    main()
