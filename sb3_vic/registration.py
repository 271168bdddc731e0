"""The env-id table: task x parametrisation x tracking reward, all in the ``sb3_vic`` namespace.

``sb3_vic/Hopper-VariableGain-Tracking-v0`` is :class:`~sb3_vic.envs.HopperEnv` wrapped in
:class:`~sb3_vic.wrappers.VariableGainPD` and then :class:`~sb3_vic.wrappers.TrajectoryTrackingReward`.
An id's kwargs go to whichever of the three takes them; unknown kwargs raise ``ValueError``.
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass, field
from functools import partial
from typing import Any

import gymnasium as gym
import numpy as np

from sb3_vic.envs import HopperEnv, ImpedanceEnv, KukaCircleEnv
from sb3_vic.envs.kuka_circle import KUKA_DAMPING, KUKA_KP
from sb3_vic.wrappers import FixedGainPD, TorqueControl, TrajectoryTrackingReward, VariableGainPD
from sb3_vic.wrappers.control import ImpedanceAction

NAMESPACE = "sb3_vic"


@dataclass(frozen=True)
class Task:
    """One row of the id table: an env class, its default kwargs, and the ids it gets."""

    env_class: type[ImpedanceEnv]
    #: default kwargs of each parametrisation ("Torque", "FixedGain", "VariableGain") and "Tracking"
    control_defaults: dict[str, dict[str, Any]]
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    #: whether the -Tracking variants are registered
    tracking: bool = True


HOPPER_DEFAULTS = {"Torque": {}, "FixedGain": {"kp": 5.0}, "VariableGain": {"kp_range": (0.5, 10.0)},
                   "Tracking": {"k": 1.0}}
_KUKA_KP = np.array(KUKA_KP)
KUKA_DEFAULTS = {
    "Torque": {},
    "FixedGain": {"kp": KUKA_KP, "kd": tuple(float(x) for x in np.array(KUKA_DAMPING) * np.sqrt(_KUKA_KP))},
    "VariableGain": {"kp_range": (tuple(_KUKA_KP / 10), tuple(2 * _KUKA_KP)), "damping": KUKA_DAMPING},
    "Tracking": {"k": 1.0},
}

TASKS: dict[str, Task] = {
    "Hopper": Task(HopperEnv, HOPPER_DEFAULTS),
    "KukaCircle": Task(KukaCircleEnv, KUKA_DEFAULTS),
    "KukaCircleHeight": Task(KukaCircleEnv, KUKA_DEFAULTS, {"table_height_range": (0.8, 1.0)}, tracking=False),
    "KukaCircleFriction": Task(KukaCircleEnv, KUKA_DEFAULTS, {"friction_range": (0.0, 1.0)}, tracking=False),
    "KukaCircleStiffness": Task(KukaCircleEnv, KUKA_DEFAULTS, {"stiffness_range": (50.0, 500.0)}, tracking=False),
}

CONTROLS: dict[str, type[ImpedanceAction]] = {
    "Torque": TorqueControl,
    "FixedGain": FixedGainPD,
    "VariableGain": VariableGainPD,
}


def env_id(task: str, control: str, tracking: bool = False) -> str:
    """The registered id, e.g. ``env_id("Hopper", "FixedGain", True)`` is ``sb3_vic/Hopper-FixedGain-Tracking-v0``."""
    return f"{NAMESPACE}/{task}-{control}{'-Tracking' if tracking else ''}-v0"


def make_env(task: str, control: str, tracking: bool, **kwargs: Any) -> gym.Env:
    """Build ``task``'s env wrapped in the ``control`` parametrisation (and the tracking reward).

    Each kwarg goes to the env class, the control wrapper or the tracking wrapper, by name.
    """
    env_class = TASKS[task].env_class
    control_class = CONTROLS[control]
    groups = {"env": _parameters(env_class), "control": _parameters(control_class),
              "tracking": _parameters(TrajectoryTrackingReward) if tracking else set()}
    split: dict[str, dict[str, Any]] = {name: {} for name in groups}
    for key, value in kwargs.items():
        owner = next((name for name, params in groups.items() if key in params), None)
        if owner is None:
            allowed = sorted(set().union(*groups.values()))
            raise ValueError(f"unknown kwarg {key!r} for {env_id(task, control, tracking)}; allowed: {allowed}")
        _check_type(key, value, groups[owner][key], env_id(task, control, tracking))
        split[owner][key] = value
    env: gym.Env = control_class(env_class(**split["env"]), **split["control"])
    if tracking:
        env = TrajectoryTrackingReward(env, **split["tracking"])
    return env


def _parameters(cls: type) -> dict[str, inspect.Parameter]:
    """Constructor parameters of ``cls`` by name."""
    return {name: param for name, param in inspect.signature(cls.__init__).parameters.items()
            if name not in ("self", "env")}


def _check_type(key: str, value: Any, param: inspect.Parameter, name: str) -> None:
    """ValueError unless ``value`` has the kind of the parameter's default (number, flag, pair, text)."""
    default = param.default
    per_joint = "ndarray" in str(param.annotation) and isinstance(value, (tuple, list, np.ndarray))
    if per_joint:
        return
    if isinstance(default, bool):
        ok, kind = isinstance(value, (bool, np.bool_)), "True or False"
    elif isinstance(default, (int, float)):
        ok, kind = isinstance(value, (int, float, np.number)) and not isinstance(value, bool), "a number"
    elif isinstance(default, tuple):
        ok, kind = isinstance(value, (tuple, list, np.ndarray)), "a sequence of numbers"
    elif isinstance(default, str):
        ok, kind = isinstance(value, str), "a string"
    else:
        return
    if not ok:
        raise ValueError(f"kwarg {key!r} of {name} must be {kind}, got {value!r}")


def _variants() -> list[tuple[str, str, bool]]:
    """Every (task, control, tracking) that gets an id."""
    return [(name, control, tracking)
            for name, task in TASKS.items()
            for control, control_class in CONTROLS.items()
            for tracking in ((False, True) if task.tracking and control_class.has_position_targets else (False,))]


def registered_ids() -> list[str]:
    """Every id this package registers."""
    return [env_id(*variant) for variant in _variants()]


def variant_of(id_: str) -> tuple[str, str, bool]:
    """``(task, control, tracking)`` of a registered id; KeyError for any other id."""
    return {env_id(*variant): variant for variant in _variants()}[id_]


def register_envs() -> None:
    """Register every id (idempotent)."""
    for name, control, tracking in _variants():
        task = TASKS[name]
        id_ = env_id(name, control, tracking)
        if id_ not in gym.registry:
            kwargs = {**task.env_kwargs, **task.control_defaults[control],
                      **(task.control_defaults["Tracking"] if tracking else {})}
            gym.register(id_, entry_point=partial(make_env, name, control, tracking), kwargs=kwargs)
