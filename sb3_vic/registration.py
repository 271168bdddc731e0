"""The env-id table: robot x parametrisation x tracking reward, all in the ``sb3_vic`` namespace.

``sb3_vic/Hopper-VariableGain-Tracking-v0`` is :class:`~sb3_vic.envs.HopperEnv` wrapped in
:class:`~sb3_vic.wrappers.VariableGainPD` and then :class:`~sb3_vic.wrappers.TrajectoryTrackingReward`.
An id's kwargs go to whichever of the three takes them; unknown kwargs raise ``ValueError``.
"""

from __future__ import annotations

import inspect
from functools import partial
from typing import Any

import gymnasium as gym
import numpy as np

from sb3_vic.envs import HopperEnv, ImpedanceEnv
from sb3_vic.wrappers import FixedGainPD, TorqueControl, TrajectoryTrackingReward, VariableGainPD
from sb3_vic.wrappers.control import ImpedanceAction

NAMESPACE = "sb3_vic"

#: robot name -> (env class, default kwargs of each parametrisation and of the tracking reward)
ROBOTS: dict[str, tuple[type[ImpedanceEnv], dict[str, dict[str, Any]]]] = {
    "Hopper": (
        HopperEnv,
        {
            "Torque": {},
            "FixedGain": {"kp": 5.0},
            "VariableGain": {"kp_range": (0.5, 10.0)},
            "Tracking": {"k": 1.0},
        },
    ),
}

CONTROLS: dict[str, type[ImpedanceAction]] = {
    "Torque": TorqueControl,
    "FixedGain": FixedGainPD,
    "VariableGain": VariableGainPD,
}


def env_id(robot: str, control: str, tracking: bool = False) -> str:
    """The registered id, e.g. ``env_id("Hopper", "FixedGain", True)`` is ``sb3_vic/Hopper-FixedGain-Tracking-v0``."""
    return f"{NAMESPACE}/{robot}-{control}{'-Tracking' if tracking else ''}-v0"


def make_env(robot: str, control: str, tracking: bool, **kwargs: Any) -> gym.Env:
    """Build ``robot``'s env wrapped in the ``control`` parametrisation (and the tracking reward).

    Each kwarg goes to the env class, the control wrapper or the tracking wrapper, by name.
    """
    env_class, _ = ROBOTS[robot]
    control_class = CONTROLS[control]
    groups = {"env": _parameters(env_class), "control": _parameters(control_class),
              "tracking": _parameters(TrajectoryTrackingReward) if tracking else set()}
    split: dict[str, dict[str, Any]] = {name: {} for name in groups}
    for key, value in kwargs.items():
        owner = next((name for name, params in groups.items() if key in params), None)
        if owner is None:
            allowed = sorted(set().union(*groups.values()))
            raise ValueError(f"unknown kwarg {key!r} for {env_id(robot, control, tracking)}; allowed: {allowed}")
        _check_type(key, value, groups[owner][key], env_id(robot, control, tracking))
        split[owner][key] = value
    env: gym.Env = control_class(env_class(**split["env"]), **split["control"])
    if tracking:
        env = TrajectoryTrackingReward(env, **split["tracking"])
    return env


def _parameters(cls: type) -> dict[str, Any]:
    """Constructor parameters of ``cls`` and their defaults (``inspect.Parameter.empty`` if none)."""
    return {name: param.default for name, param in inspect.signature(cls.__init__).parameters.items()
            if name not in ("self", "env")}


def _check_type(key: str, value: Any, default: Any, name: str) -> None:
    """ValueError unless ``value`` has the kind of the parameter's default (number, flag, pair, text)."""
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


def registered_ids() -> list[str]:
    """Every id this package registers."""
    return [env_id(robot, control, tracking)
            for robot, (_, defaults) in ROBOTS.items()
            for control in CONTROLS
            for tracking in ((False, True) if CONTROLS[control].has_position_targets else (False,))]


def register_envs() -> None:
    """Register every id (idempotent)."""
    for robot, (_, defaults) in ROBOTS.items():
        for control, control_class in CONTROLS.items():
            for tracking in (False, True) if control_class.has_position_targets else (False,):
                name = env_id(robot, control, tracking)
                if name in gym.registry:
                    continue
                kwargs = dict(defaults[control], **(defaults["Tracking"] if tracking else {}))
                gym.register(name, entry_point=partial(make_env, robot, control, tracking), kwargs=kwargs)
