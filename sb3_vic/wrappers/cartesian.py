"""The task-space family: fixed- and variable-gain Cartesian impedance, as the joint-space wrappers.

Each maps a ``[-1, 1]`` action onto the task-space command ``{x_des, kx, dx}`` of a robot with a task
space (``task_axes``; :mod:`sb3_vic.envs.task_space` holds the law, evaluated at every physics step).
The policy commands the axes of ``axes`` (one of the robot's ``task_axis_sets``: the tool's position
on the arm, the foot relative to the hip on the hopper); the robot's other task axes are held at the
nominal pose with fixed gains (``held_kx``), as robosuite's OSC_POSITION holds the orientation.

Targets follow one of four maps, in metres (radians on orientation axes), as the joint ones:

- ``"range"``: the robot's ``task_workspace``, ``centre + a * half-width`` (``target_span`` is ignored), as
  the joint ``"range"`` spans the joint limits;
- ``"nominal"``: ``x_nominal + a * target_span``, a box around the task point at the robot's
  ``nominal_posture``, which must lie inside the robot's ``task_workspace``;
- ``"relative"``: ``x + a * target_span`` around the measured task coordinates;
- ``"incremental"``: ``x_des_prev + a * target_span`` around the previous target (the measured
  coordinates at reset). The last two are clipped to the ``task_workspace``.

Damping is tied to stiffness, ``dx = damping * sqrt(kx)`` per axis. Gains are in the law's form's units:
N/m and Nm/rad in the plain form, 1/s^2 in the operational one; left at None they are the robot's
``cartesian_gains`` for the form.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from sb3_vic.envs.task_space import FORMS, TaskSpaceLaw
from sb3_vic.wrappers.control import ImpedanceAction
from sb3_vic.wrappers.maps import (
    BASED_MAPS,
    TARGET_MAPS,
    GainMap,
    TargetMap,
    TaskCommandMap,
    checked_scale,
    gain_range,
    per_joint,
)


class CartesianTargets(ImpedanceAction):
    """Base class of the Cartesian parametrisations: the first ``n_axes`` action entries are task-space targets.

    Args:
        axes: which of the robot's ``task_axis_sets`` the policy commands (default: its first).
        form: the law's form, ``"plain"`` or ``"operational"`` (default: the robot's ``default_task_form``).
        target_map: ``"range"``, ``"nominal"``, ``"relative"`` or ``"incremental"`` (module docstring).
        target_span: half-width of the map, m (rad on orientation axes), > 0, scalar or per commanded axis;
            ``"range"`` ignores it.
        held_kx: the stiffness of the axes the policy does not command, scalar or per held axis (default:
            the robot's ``cartesian_gains``).
        damping: ``dx / sqrt(kx)``, >= 0, scalar or per task axis (default: the robot's).
    """

    has_position_targets = True
    #: the map from an action to the task-space command (:mod:`sb3_vic.wrappers.maps`), which export runs too
    command_map: TaskCommandMap

    def __init__(self, env: gym.Env, values_per_axis: int, axes: str | None, form: str | None, target_map: str,
                 target_span: Any, held_kx: Any, damping: Any, action_filter: float, observe_filter: bool) -> None:
        robot = env.unwrapped
        name = type(self).__name__
        task_axes = getattr(robot, "task_axes", ())
        if not task_axes:
            raise TypeError(f"{name} needs a robot with a task space (task_axes and _task_kinematics), and "
                            f"{type(robot).__name__} defines none")
        sets = robot.task_axis_sets
        axes = next(iter(sets)) if axes is None else axes
        if axes not in sets:
            raise ValueError(f"axes must be one of {', '.join(map(repr, sets))} for {type(robot).__name__}, "
                             f"got {axes!r}")
        self.axes = np.array(sets[axes])
        if len(self.axes) > robot.n_joints:
            raise ValueError(f"axes={axes!r} commands {len(self.axes)} task axes, more than {type(robot).__name__}'s "
                             f"{robot.n_joints} joints can move independently")
        form = robot.default_task_form if form is None else form
        if form not in FORMS:
            raise ValueError(f"form must be one of {', '.join(map(repr, FORMS))}, got {form!r}")
        self.form = form
        super().__init__(env, values_per_axis, action_filter, observe_filter, n_axes=len(self.axes))
        n_task = len(task_axes)
        self.gains = robot.cartesian_gains[form]
        self.held = np.setdiff1d(np.arange(n_task), self.axes)
        self.x_low, self.x_high = (np.asarray(bound, dtype=np.float64) for bound in robot.task_workspace)
        if target_map not in TARGET_MAPS:
            raise ValueError(f"target_map must be one of {', '.join(map(repr, TARGET_MAPS))} in task "
                             f"space, got {target_map!r}")
        self.target_map = target_map
        self.x_nominal = robot.task_coordinates(robot.nominal_posture)
        low, high = self.x_low[self.axes], self.x_high[self.axes]
        if target_map == "range":  # target_span is the other maps' (an id's default may carry one)
            if not np.all(np.isfinite(low) & np.isfinite(high)):
                raise ValueError(f"target_map='range' spans the task_workspace, and {type(robot).__name__}'s is not "
                                 f"finite on the commanded axes ([{low.tolist()}, {high.tolist()}]): use 'nominal', "
                                 "'relative' or 'incremental' with a target_span")
            self.target_center, self.target_span = (low + high) / 2, (high - low) / 2
        elif target_span is None:
            raise ValueError(f"target_map={target_map!r} needs target_span (m, or rad on orientation axes; > 0, scalar "
                             f"or {len(self.axes)} numbers)")
        else:
            self.target_span = per_joint("target_span", target_span, len(self.axes), positive=True)
        if target_map == "nominal":
            self.target_center = centre = self.x_nominal[self.axes]
            box_low, box_high = centre - self.target_span, centre + self.target_span
            outside = np.flatnonzero((box_low < low - 1e-9) | (box_high > high + 1e-9))
            if outside.size:
                names = [task_axes[self.axes[i]] for i in outside]
                raise ValueError(f"the target box {np.round(self.x_nominal[self.axes], 4).tolist()} +- "
                                 f"{target_span!r} leaves {type(robot).__name__}'s task_workspace "
                                 f"[{low.tolist()}, {high.tolist()}] on axes {names}")
        if target_map in BASED_MAPS:
            self.target_center = np.zeros(len(self.axes))  # the based maps have no centre
        self.action_targets = TargetMap(target_map, self.target_center, self.target_span, low, high)
        held_default = self.robot_gain("kx")[self.held]
        self.held_kx = per_joint("held_kx", held_default if held_kx is None else held_kx, len(self.held), positive=True)
        self.damping = per_joint("damping", self.gains["damping"] if damping is None else damping, n_task,
                                 positive=False)
        self.last_target: np.ndarray | None = None
        n = robot.n_joints
        robot.use_task_law(TaskSpaceLaw(form, per_joint("nullspace_kp", self.gains["nullspace_kp"], n, False),
                                        per_joint("nullspace_kd", self.gains["nullspace_kd"], n, False),
                                        float(self.gains["singular_damping"])))

    def robot_gain(self, key: str, index: int | None = None) -> np.ndarray:
        """The robot's default ``cartesian_gains[form][key]`` (``[key][index]`` for a range's end) on every task
        axis, shape ``(n_task_axes,)``."""
        value = self.gains[key] if index is None else self.gains[key][index]
        return np.broadcast_to(np.asarray(value, dtype=np.float64), (len(self.unwrapped.task_axes),))

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        self.last_target = None
        obs, info = super().reset(**kwargs)
        info["commanded_axes"] = self.axes.copy()
        return obs, info

    def step(self, action: np.ndarray) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = super().step(action)
        info["commanded_axes"] = self.axes.copy()  # what metrics, figures and the tracking reward read of x_des and x
        return obs, reward, terminated, truncated, info

    def target_base(self) -> np.ndarray:
        """The commanded axes' base this step: the measured task coordinates (``"relative"``), the previous targets
        (``"incremental"``, the measured coordinates at an episode's start), or zeros for the box maps."""
        if not self.action_targets.based:
            return np.zeros(len(self.axes))
        if self.target_map == "incremental" and self.last_target is not None:
            return self.last_target
        return self.get_wrapper_attr("measured_x")[self.axes]

    def task_targets(self, a: np.ndarray) -> np.ndarray:
        """Targets on the commanded axes (m or rad, shape ``(n_axes,)``) for actions ``a`` in ``[-1, 1]``."""
        return self.action_targets.targets(a, self.target_base())

    def target_action(self, x_des: np.ndarray) -> np.ndarray:
        """The inverse of :meth:`task_targets` (in the current state), clipped to ``[-1, 1]``."""
        return self.action_targets.action(x_des, self.target_base())

    def task_map(self, kx: np.ndarray | None = None, gains: GainMap | None = None) -> TaskCommandMap:
        """The whole map, the commanded axes' targets and stiffness (``kx`` fixed, or ``gains``) put in place and
        the held axes at the nominal pose with ``held_kx``."""
        n, n_task = len(self.axes), len(self.x_nominal)
        select = np.zeros((n, n_task))  # commanded values @ select puts them on their task axes
        select[np.arange(n), self.axes] = 1.0
        held_x, held_kx = self.x_nominal.copy(), np.zeros(n_task)
        held_x[self.axes] = 0.0
        held_kx[self.held] = self.held_kx
        return TaskCommandMap(n, self.action_targets, select, held_x, held_kx, self.damping, kx=kx, gains=gains)

    def command(self, a: np.ndarray) -> dict[str, np.ndarray]:
        x_des, kx, dx = self.command_map.command(a, self.target_base())
        self.last_target = x_des[self.axes]  # the incremental map's next base
        return {"x_des": x_des, "kx": kx, "dx": dx}


class CartesianFixedGain(CartesianTargets):
    """Fixed-gain Cartesian impedance: the action is the task-space targets; ``kx`` is constant.

    ``axes``, ``form``, ``target_map``, ``target_span``, ``held_kx`` and ``damping`` are as in
    :class:`CartesianTargets`; ``action_filter`` and ``observe_filter`` as in the joint parametrisations
    (:mod:`sb3_vic.wrappers.control`).

    Args:
        kx: stiffness of the commanded axes (N/m, Nm/rad; 1/s^2 in the operational form), > 0, scalar or per
            commanded axis; default the robot's.

    Example:
        >>> from sb3_vic.envs import HopperEnv
        >>> env = CartesianFixedGain(HopperEnv(), target_map="nominal", target_span=0.05)
        >>> env.action_space.shape, env.kx.tolist()
        ((2,), [150.0, 750.0])
    """

    def __init__(self, env: gym.Env, kx: float | np.ndarray | None = None, axes: str | None = None,
                 form: str | None = None, target_map: str = "relative", target_span: float | np.ndarray | None = None,
                 held_kx: float | np.ndarray | None = None, damping: float | np.ndarray | None = None,
                 action_filter: float = 1.0, observe_filter: bool = False) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, kx=kx, axes=axes, form=form, target_map=target_map,
                                                 target_span=target_span, held_kx=held_kx, damping=damping,
                                                 action_filter=action_filter, observe_filter=observe_filter)
        super().__init__(env, 1, axes, form, target_map, target_span, held_kx, damping, action_filter, observe_filter)
        self.kx = per_joint("kx", self.robot_gain("kx")[self.axes] if kx is None else kx, len(self.axes), positive=True)
        self.command_map = self.task_map(kx=self.kx)


class CartesianVariableGain(CartesianTargets):
    """Variable-gain Cartesian impedance: the action is task-space targets and one stiffness per commanded axis.

    The first ``n_axes`` entries are the targets, the last ``n_axes`` the stiffness, mapped onto ``kx_range``
    on a log scale (``kx = low * (high / low) ** u``, ``u = (a + 1) / 2``) or linearly; ``dx = damping *
    sqrt(kx)``.

    ``axes``, ``form``, ``target_map``, ``target_span``, ``held_kx`` and ``damping`` are as in
    :class:`CartesianTargets`; ``action_filter`` and ``observe_filter`` as in the joint parametrisations
    (:mod:`sb3_vic.wrappers.control`).

    Args:
        kx_range: ``(low, high)``, scalars or per commanded axis, ``0 < low < high`` (N/m, Nm/rad; 1/s^2 in the
            operational form); default the robot's.
        scale: ``"log"`` (default) or ``"linear"``.

    Example:
        >>> from sb3_vic.envs import HopperEnv
        >>> env = CartesianVariableGain(HopperEnv(), target_map="nominal", target_span=0.05)
        >>> env.action_space.shape
        (4,)
    """

    def __init__(self, env: gym.Env, kx_range: tuple[Any, Any] | None = None, scale: str = "log",
                 axes: str | None = None, form: str | None = None, target_map: str = "relative",
                 target_span: float | np.ndarray | None = None, held_kx: float | np.ndarray | None = None,
                 damping: float | np.ndarray | None = None, action_filter: float = 1.0,
                 observe_filter: bool = False) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, kx_range=kx_range, scale=scale, axes=axes, form=form,
                                                 target_map=target_map, target_span=target_span, held_kx=held_kx,
                                                 damping=damping, action_filter=action_filter,
                                                 observe_filter=observe_filter)
        super().__init__(env, 2, axes, form, target_map, target_span, held_kx, damping, action_filter, observe_filter)
        if kx_range is None:
            kx_range = (self.robot_gain("kx_range", 0)[self.axes], self.robot_gain("kx_range", 1)[self.axes])
        self.kx_low, self.kx_high = gain_range("kx_range", kx_range, len(self.axes))
        self.scale = checked_scale(scale)
        self.gain_map = GainMap(self.kx_low, self.kx_high, self.scale)
        self.command_map = self.task_map(gains=self.gain_map)

    def stiffness(self, a: np.ndarray) -> np.ndarray:
        """Stiffness of the commanded axes for gain actions ``a`` in ``[-1, 1]^n_axes``."""
        return self.gain_map.gains(a)

    def stiffness_action(self, kx: np.ndarray) -> np.ndarray:
        """The inverse of :meth:`stiffness`, clipped to ``[-1, 1]``."""
        return self.gain_map.action(kx)

