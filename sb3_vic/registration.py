"""The env-id table: task x parametrisation x tracking reward, all in the ``sb3_vic`` namespace.

``sb3_vic/Hopper-VariableGain-Tracking-v0`` is :class:`~sb3_vic.envs.HopperEnv` wrapped in
:class:`~sb3_vic.wrappers.VariableGainPD` and then :class:`~sb3_vic.wrappers.TrajectoryTrackingReward`.
An id's kwargs go to whichever of the three takes them; unknown kwargs raise ``ValueError``.
A robot is one :class:`~sb3_vic.envs.ImpedanceEnv` subclass; :func:`register_robot` gives it
every id. Each id's entry point is a string (``"sb3_vic.registration:make_<task>_<control>"``),
so ``gym.make(id).spec.to_json()`` round-trips.
"""

from __future__ import annotations

import difflib
import importlib
import inspect
import sys
from dataclasses import dataclass, field
from functools import partial
from typing import Any

import gymnasium as gym
import numpy as np

from sb3_vic.config import ConfigError
from sb3_vic.envs import HopperEnv, ImpedanceEnv, KukaCircleEnv, PandaCircleEnv
from sb3_vic.envs.base import ROBOT_PIECES
from sb3_vic.wrappers import (
    CartesianFixedGain,
    CartesianVariableGain,
    FixedGainPD,
    TorqueControl,
    TrajectoryTrackingReward,
    VariableGainPD,
)
from sb3_vic.wrappers.control import ImpedanceAction

NAMESPACE = "sb3_vic"


@dataclass(frozen=True)
class Task:
    """One row of the id table: a robot class, its task's env kwargs, and whether it gets tracking ids."""

    env_class: type[ImpedanceEnv]
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    tracking: bool = True


TASKS: dict[str, Task] = {}

CONTROLS: dict[str, type[ImpedanceAction]] = {
    "Torque": TorqueControl,
    "FixedGain": FixedGainPD,
    "VariableGain": VariableGainPD,
    "CartesianFixedGain": CartesianFixedGain,
    "CartesianVariableGain": CartesianVariableGain,
}
#: the task-space family: ids only for robots with a task space (``task_axes``)
TASK_SPACE_CONTROLS = ("CartesianFixedGain", "CartesianVariableGain")


def controls_of(env_class: type[ImpedanceEnv]) -> list[str]:
    """The parametrisations ``env_class`` gets ids for: the joint-space ones, and the Cartesian ones where the
    robot has a task space."""
    return [control for control in CONTROLS
            if control not in TASK_SPACE_CONTROLS or getattr(env_class, "task_axes", ())]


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
    name = env_id(task, control, tracking)
    for key, value in kwargs.items():
        owner = next((group for group, params in groups.items() if key in params), None)
        if owner is None:
            allowed = sorted(set().union(*groups.values()))
            hint = (f" ({control_class.__name__} has no position targets, so no target map)"
                    if key.startswith("target_") else "")
            raise ValueError(f"unknown kwarg {key!r} for {name}{hint}; allowed: {allowed}")
        _check_type(key, value, groups[owner][key], name)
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


def _variants(task: str) -> list[tuple[str, str, bool]]:
    """Every (task, control, tracking) that ``task`` gets an id for."""
    return [(task, control, tracking)
            for control in controls_of(TASKS[task].env_class)
            for tracking in ((False, True) if TASKS[task].tracking and CONTROLS[control].has_position_targets
                             else (False,))]


def registered_ids() -> list[str]:
    """Every id registered through :func:`register_robot`."""
    return [env_id(*variant) for task in TASKS for variant in _variants(task)]


def split_module(id_: str) -> tuple[str | None, str]:
    """``("my_robot", "sb3_vic/Press-VariableGain-v0")`` for gymnasium's ``"my_robot:sb3_vic/Press-VariableGain-v0"``
    (the module that registers an outside robot's ids), ``(None, id_)`` for an id without one."""
    module, sep, rest = id_.partition(":")
    return (module, rest) if sep else (None, id_)


def variant_of(id_: str) -> tuple[str, str, bool]:
    """``(task, control, tracking)`` of a registered id (with or without its ``MODULE:``); KeyError for any other."""
    return {env_id(*variant): variant for task in TASKS for variant in _variants(task)}[split_module(id_)[1]]


def resolve_env_id(name: str) -> str:
    """The registered id for ``name`` (the ``sb3_vic/`` prefix may be left out). ``MODULE:ID`` (gymnasium's
    form) imports ``MODULE`` first, which registers an outside robot, and keeps the prefix, so that every
    process that makes the env (a resumed run, a Ray worker) imports it too."""
    module, name_in_module = split_module(name)
    if module is not None:
        try:
            importlib.import_module(module)
        except Exception as error:  # noqa: BLE001 (any import error is the user's module's, told in one line)
            raise ConfigError(f"--env {name}: cannot import {module!r}: {type(error).__name__}: {error}") from None
    known = registered_ids()
    candidate = name_in_module if "/" in name_in_module else f"{NAMESPACE}/{name_in_module}"
    if candidate in known:
        return candidate if module is None else f"{module}:{candidate}"
    close = difflib.get_close_matches(candidate, known, n=3, cutoff=0.5)
    hint = f"; close matches: {', '.join(close)}" if close else f"; known ids: {', '.join(known)}"
    outside = ("" if module is not None else
               ". A robot of your own registers its ids when its module is imported: give --env MODULE:ID "
               f"(e.g. my_robot:{candidate}, with my_robot.py in the current folder or on PYTHONPATH)")
    where = f" (after importing {module!r}, which registered no such id)" if module is not None else ""
    raise ConfigError(f"unknown env id {name!r}{where}{hint}{outside}")


def id_defaults(id_: str) -> dict[str, Any]:
    """Every kwarg of a registered id that has a default, with its value now: the constructor
    defaults of its env class, parametrisation and tracking reward (``render_mode`` aside),
    overridden by the id's registered kwargs. Runs record them, so that a saved run rebuilds the
    env it ran with after any package default changes."""
    return {**constructor_defaults(id_), **gym.spec(split_module(id_)[1]).kwargs}


def constructor_defaults(id_: str) -> dict[str, Any]:
    """The constructor defaults of a registered id's env class, parametrisation and tracking reward
    (``render_mode`` aside), before the id's registered kwargs."""
    return {name: param.default for cls in _classes(id_) for name, param in _parameters(cls).items()
            if param.default is not inspect.Parameter.empty and name != "render_mode"}


def kwargs_for_another_task(kwargs: dict[str, Any], from_id: str, to_id: str) -> dict[str, Any]:
    """The env kwargs of a run on ``from_id`` (its recorded defaults and given kwargs) for ``to_id``,
    another task of the same robot and control: ``from_id``'s task kwargs (its uncertainty) go back to
    the constructor's defaults and ``to_id``'s take their place, and kwargs that ``to_id`` does not take
    (the tracking reward's) are dropped; the rest (gains, target map, reward) keep the policy's meaning.

    >>> height, friction = (env_id(task, "VariableGain") for task in ("KukaCircleHeight", "KukaCircleFriction"))
    >>> kwargs_for_another_task({"table_height_range": (0.8, 1.0), "circle": 2, "reward": "tuned"}, height, friction)
    {'table_height_range': None, 'circle': 2, 'reward': 'tuned', 'friction_range': (0.0, 1.0)}
    """
    (task, _, _), (other_task, _, _) = variant_of(from_id), variant_of(to_id)
    defaults = constructor_defaults(to_id)
    moved = {**kwargs, **{name: defaults[name] for name in TASKS[task].env_kwargs}, **TASKS[other_task].env_kwargs}
    accepted = {name for cls in _classes(to_id) for name in _parameters(cls)}
    return {name: value for name, value in moved.items() if name in accepted}


def _classes(id_: str) -> list[type]:
    """The env class, parametrisation and (for a tracking id) tracking reward that build ``id_``."""
    task, control, tracking = variant_of(id_)
    return [TASKS[task].env_class, CONTROLS[control], *([TrajectoryTrackingReward] if tracking else [])]


def robot_class(id_: str) -> type[ImpedanceEnv]:
    """The robot class behind a registered id."""
    return TASKS[variant_of(id_)[0]].env_class


def missing_pieces(env_class: type) -> list[str]:
    """What ``env_class`` lacks of a robot (``ROBOT_PIECES``); empty for a complete one.

    Examples:
        >>> missing_pieces(HopperEnv)
        []
        >>> missing_pieces(ImpedanceEnv)[:2]
        ['joint_names', 'damping_ratio']
    """
    if not (isinstance(env_class, type) and issubclass(env_class, ImpedanceEnv)):
        return ["a subclass of sb3_vic.envs.ImpedanceEnv"]
    unset = [f"{name} ({how})" for name, how in env_class.settings.items() if not hasattr(env_class, name)]
    if unset:  # the pieces come from these: name them, not what they would give
        return unset

    def owner(piece: str) -> type | None:  # the class of the MRO that defines ``piece``
        return next((cls for cls in env_class.__mro__ if piece in vars(cls)), None)

    missing = [piece for piece in ROBOT_PIECES if owner(piece) in (None, ImpedanceEnv)]
    defaults = getattr(env_class, "control_defaults", {})
    missing += [f"control_defaults[{control!r}]" for control in (*controls_of(env_class), "Tracking")
                if "control_defaults" not in missing and control not in defaults]
    return missing


def check_robot(env_class: type[ImpedanceEnv], env_kwargs: dict[str, Any]) -> None:
    """Build one env of ``env_class`` and check what generic code needs of it; ValueError in one line naming the
    missing piece: an ``observation_space`` (a flat Box) that its observations fit, metrics and figures that
    the info of a step gives them, and ``solved_criteria`` naming metrics the robot computes."""
    name = env_class.__name__
    kwargs = {**env_class.task_defaults, **env_kwargs}
    try:
        env = env_class(**kwargs)
    except AttributeError as error:
        raise ValueError(f"{name} cannot be registered as a robot: building it failed ({error})") from None
    try:
        space = getattr(env, "observation_space", None)
        if not (isinstance(space, gym.spaces.Box) and len(space.shape) == 1):
            raise ValueError(f"{name} cannot be registered as a robot: its __init__ must set observation_space to a "
                             f"flat gymnasium Box after super().__init__, got {space!r}")
        obs, _ = env.reset(seed=0)
        if np.shape(obs) != space.shape:
            raise ValueError(f"{name} cannot be registered as a robot: _observe gives shape {np.shape(obs)}, "
                             f"its observation_space {space.shape}")
        zero = np.zeros(env.n_joints)
        info = env.step({"q_des": np.asarray(env.nominal_posture, dtype=np.float64), "kp": zero, "kd": zero,
                         "tau_ff": zero})[4]
        for piece, call in (("episode_metrics", lambda: env_class.episode_metrics([info, info], env.dt)),
                            ("episode_figures", lambda: env_class.episode_figures({"check": [info, info]}, env.dt))):
            try:
                result = call()
            except KeyError as error:
                raise ValueError(f"{name} cannot be registered as a robot: {piece} reads info[{error}], which a step's "
                                 f"info lacks (give it in _step_info); the info has {sorted(info)}") from None
            if piece == "episode_metrics":
                unknown = sorted(set(env_class.solved_criteria) - set(result))
                if unknown:
                    raise ValueError(f"{name} cannot be registered as a robot: solved_criteria name {unknown}, which "
                                     f"episode_metrics does not give (it gives {sorted(result)})")
            else:
                import matplotlib.pyplot as plt

                for figure in result.values():
                    plt.close(figure)
    finally:
        env.close()


def register_robot(task: str, env_class: type[ImpedanceEnv], env_kwargs: dict[str, Any] | None = None,
                   tracking: bool = True, check: bool = True) -> list[str]:
    """Register ``task``'s ids: ``env_class`` under each parametrisation (and with the tracking reward).

    The ids get the robot's ``task_defaults``, ``env_kwargs`` and ``control_defaults`` as their default kwargs.
    Returns the ids. ValueError, naming the missing piece, if ``env_class`` is not a complete
    robot (``sb3_vic.envs.base.ROBOT_PIECES``; with ``check``, also :func:`check_robot` on one env built
    with ``env_kwargs``), or if ``task`` is taken by another robot.
    """
    missing = missing_pieces(env_class)
    if missing:
        name = getattr(env_class, "__name__", repr(env_class))
        raise ValueError(f"{name} cannot be registered as a robot: it lacks {', '.join(missing)}")
    if not task.isidentifier():
        raise ValueError(f"task names are identifiers (letters, digits, _), got {task!r}")
    if check and task not in TASKS:
        check_robot(env_class, dict(env_kwargs or {}))
    new = Task(env_class, dict(env_kwargs or {}), tracking)
    if TASKS.get(task, new) != new:
        raise ValueError(f"task {task!r} is already registered with {TASKS[task]}")
    TASKS[task] = new
    module = sys.modules[__name__]
    for _, control, with_tracking in _variants(task):
        id_ = env_id(task, control, with_tracking)
        creator = f"make_{task}_{control}{'_Tracking' if with_tracking else ''}"
        setattr(module, creator, partial(make_env, task, control, with_tracking))
        if id_ not in gym.registry:
            defaults = env_class.control_defaults
            kwargs = {**env_class.task_defaults, **new.env_kwargs, **defaults[control],
                      **(defaults["Tracking"] if with_tracking else {})}
            gym.register(id_, entry_point=f"{__name__}:{creator}", kwargs=kwargs)
    return [env_id(*variant) for variant in _variants(task)]


def unregister_robot(task: str) -> None:
    """Remove ``task`` and its ids (e.g. a robot registered for a test)."""
    for variant in _variants(task):
        gym.registry.pop(env_id(*variant), None)
    del TASKS[task]


def register_envs() -> None:
    """Register the package's own robots' ids (idempotent)."""
    # their tests check them (check_robot would build five envs at every import)
    register_robot("Hopper", HopperEnv, check=False)
    register_robot("KukaCircle", KukaCircleEnv, check=False)
    register_robot("KukaCircleHeight", KukaCircleEnv, {"table_height_range": (0.8, 1.0)}, tracking=False, check=False)
    register_robot("KukaCircleFriction", KukaCircleEnv, {"friction_range": (0.0, 1.0)}, tracking=False, check=False)
    register_robot("KukaCircleStiffness", KukaCircleEnv, {"stiffness_range": (50.0, 500.0)}, tracking=False,
                   check=False)
    register_robot("PandaCircle", PandaCircleEnv, check=False)
    register_robot("PandaCircleHeight", PandaCircleEnv, {"table_height_range": (0.8, 1.0)}, tracking=False, check=False)
    register_robot("PandaCircleFriction", PandaCircleEnv, {"friction_range": (0.0, 1.0)}, tracking=False, check=False)
    register_robot("PandaCircleStiffness", PandaCircleEnv, {"stiffness_range": (50.0, 500.0)}, tracking=False,
                   check=False)
