"""A run folder's files: its ``config.yml``, atomic writes, checkpoints and the next free folder.

A run folder ``<log-folder>/<algo>/<env>_<n>/`` holds ``config.yml`` (the resolved config,
written first and exclusively: it claims the folder), the TensorBoard events, ``progress*.csv``,
``evaluations.npz``, ``best_model.zip``, ``final_model.zip`` and ``checkpoint/step_<N>/``
(model, replay buffer and normalisation statistics after ``N`` env steps).
"""

from __future__ import annotations

import csv
import math
import os
import shutil
from pathlib import Path
from typing import Any, Callable

import numpy as np
import yaml

from sb3_vic.config import ConfigError, load_yaml

CONFIG = "config.yml"
CHECKPOINT = "checkpoint"
CHECKPOINT_MODEL = "model.zip"  # written last: its presence marks a complete checkpoint


class RunFolderTaken(FileExistsError):
    """The run folder already holds a run (its ``config.yml``): runs are never overwritten."""


def atomic_save(path: Path, write: Callable[[Path], None]) -> None:
    """Write ``path`` through a temporary file in its folder, so it is never half-written."""
    tmp = path.with_name(f".{path.stem}.tmp{path.suffix}")
    write(tmp)
    os.replace(tmp, path)


def atomic_write_text(path: Path, text: str) -> None:
    """``path.write_text(text)``, atomically."""
    atomic_save(path, lambda tmp: tmp.write_text(text))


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


def claim(run_dir: Path, config: dict[str, Any]) -> None:
    """Create ``run_dir`` and its ``config.yml`` exclusively; :class:`RunFolderTaken` if it holds a run."""
    run_dir.mkdir(parents=True, exist_ok=True)
    try:
        with open(run_dir / CONFIG, "x") as file:
            file.write(config_yaml(config))
    except FileExistsError:
        raise RunFolderTaken(f"{run_dir} already holds a run (its {CONFIG}); runs are not overwritten") from None


def read_run_config(run_dir: Path) -> dict[str, Any]:
    """The ``config.yml`` of ``run_dir``; ConfigError if it is missing, or malformed (with its file and line)."""
    path = run_dir / CONFIG
    if not path.is_file():
        raise ConfigError(f"{run_dir} is not a run folder (no {CONFIG})")
    config = load_yaml(path)
    if not isinstance(config, dict) or "env_id" not in config:
        raise ConfigError(f"malformed {path}: a run's config is a mapping with env_id, algo and hyperparams")
    return config


def env_kwargs_of(config: dict[str, Any]) -> dict[str, Any]:
    """The env kwargs a run ran with: the id's defaults it recorded (``env_defaults``) and those it was
    given, so that a saved run still means what it meant after a package default changes."""
    return {**config.get("env_defaults", {}), **config.get("env_kwargs", {})}


def folder_name(label: str) -> str:
    """``label`` as a folder name: letters, digits, ``-`` and ``.`` kept, anything else ``_``."""
    return "".join(c if c.isalnum() or c in "-." else "_" for c in label)


def run_folder_of(model_path: Path) -> Path | None:
    """The run folder that saved ``model_path``: the closest of its parents (up to three) with a ``config.yml``."""
    return next((folder for folder in list(model_path.parents)[:3] if (folder / CONFIG).is_file()), None)


def next_run_dir(log_folder: str | Path, algo: str, env_id: str) -> Path:
    """``<log_folder>/<algo>/<env>_<n>`` with the first ``n`` not yet taken (runs are never overwritten)."""
    name = env_id.split("/")[-1]
    parent = Path(log_folder) / algo
    taken = [int(p.name.rsplit("_", 1)[1]) for p in parent.glob(f"{name}_*") if p.name.rsplit("_", 1)[1].isdigit()]
    return parent / f"{name}_{max(taken, default=0) + 1}"


def reserve_run_dirs(log_folder: str | Path, algo: str, env_id: str, n: int) -> list[Path]:
    """``n`` consecutive new run folders (``<env>_<m>`` to ``<env>_<m+n-1>``), created empty and exclusively, so
    that a group started at the same moment into the same log folder takes the next ones."""
    while True:
        first = next_run_dir(log_folder, algo, env_id)
        stem, m = first.name.rsplit("_", 1)
        folders, made = [first.parent / f"{stem}_{int(m) + i}" for i in range(n)], []
        try:
            for folder in folders:
                folder.mkdir(parents=True)
                made.append(folder)
            return folders
        except FileExistsError:
            for folder in made:
                folder.rmdir()


def checkpoints(run_dir: Path) -> list[tuple[int, Path]]:
    """The complete checkpoints of ``run_dir`` as ``(env steps, folder)``, oldest first."""
    found = []
    for folder in (run_dir / CHECKPOINT).glob("step_*"):
        steps = folder.name.removeprefix("step_")
        if steps.isdigit() and (folder / CHECKPOINT_MODEL).is_file():
            found.append((int(steps), folder))
    return sorted(found)


def latest_checkpoint(run_dir: Path) -> Path | None:
    """The folder of the newest complete checkpoint of ``run_dir``, or None."""
    found = checkpoints(run_dir)
    return found[-1][1] if found else None


def new_checkpoint_folder(run_dir: Path, steps: int) -> Path:
    """An empty ``checkpoint/step_<steps>/`` (a half-written one of the same step is cleared)."""
    folder = run_dir / CHECKPOINT / f"step_{steps}"
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    return folder


def drop_older_checkpoints(run_dir: Path, keep: Path) -> None:
    """Remove every checkpoint folder of ``run_dir`` but ``keep`` (complete or not)."""
    for folder in (run_dir / CHECKPOINT).glob("step_*"):
        if folder != keep:
            shutil.rmtree(folder, ignore_errors=True)


def evaluation_metrics(run_dir: Path) -> list[tuple[int, dict[str, float]]]:
    """Each periodic evaluation of a run: its env step (``evaluations.npz``) and the robot's metrics
    of its figure episode (``eval_metrics/<name>`` rows of ``progress.csv``, keyed without the prefix;
    NaN where a metric was undefined). The k-th metrics row belongs to the k-th evaluation."""
    with open(run_dir / "progress.csv", newline="") as f:
        rows = [row for row in csv.DictReader(f) if row.get("eval_metrics/solved")]
    steps = np.load(run_dir / "evaluations.npz")["timesteps"]
    return [(int(step), {key.removeprefix("eval_metrics/"): float(value) if value else float("nan")
                         for key, value in row.items() if key.startswith("eval_metrics/")})
            for step, row in zip(steps, rows)]


def first_solved_step(run_dir: Path) -> float | None:
    """The env step of a run's first periodic evaluation whose episode met the robot's solved criteria
    (``eval_metrics/solved``); ``math.inf`` if none did, None if the run recorded no evaluation metrics."""
    evaluations = evaluation_metrics(run_dir) if (run_dir / "progress.csv").exists() else []
    if not evaluations:
        return None
    return next((float(step) for step, metrics in evaluations if metrics["solved"] >= 1.0), math.inf)
