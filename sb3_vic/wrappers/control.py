"""The paper's three action parametrisations, each mapping a ``[-1, 1]`` action onto a command.

Every wrapper exposes ``Box(-1, 1, (d,), float32)`` and turns the policy's action into the
joint-impedance command ``{q_des, kp, kd, tau_ff}`` of the env it wraps (an
:class:`~sb3_vic.envs.ImpedanceEnv`, or anything whose action space is that ``Dict``), which
evaluates the law at every physics step. Dimensions and bounds come from the wrapped env's
command space, so a wrapper in between that narrows it is respected.

Desired positions follow one of three target maps (``target_map``), as Isaac Lab's
joint-position actions do:

- ``"range"``: ``-1`` is the lower joint limit, ``+1`` the upper one;
- ``"nominal"``: ``q_nominal + a * target_span``, around the robot's ``nominal_posture``;
- ``"relative"``: ``q + a * target_span``, around the joint positions measured after the last
  step (clipped to the joint limits), like robosuite's delta actions and Isaac Lab's relative
  joint action. The target then follows the arm: the stiffness acts only within one env step,
  and a pushed arm is not pulled back;
- ``"incremental"``: ``q_des_prev + a * target_span``, around the previous step's target (the
  measured positions at reset; clipped to the joint limits): the action moves the target, so
  ``a = 0`` holds it and the stiffness pulls the arm back to a trajectory, as the paper's
  impedance means. The map keeps that target as state.

Every parametrisation takes ``action_filter`` (alpha in ``(0, 1]``, default 1: off): a first-order
low-pass on the action before it is mapped, ``a_f = a_f_prev + alpha * (a - a_f_prev)`` per env step
(the first action of an episode passes as is), as real-robot impedance controllers filter their
commands. On the log-scaled stiffness it filters the exponent. With ``observe_filter=True`` the
filter's state (the last filtered action, zeros at an episode's start) is appended to the
observation, so that the policy sees the command it is moving from; without it the state is hidden.
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from sb3_vic.commands import COMMAND_KEY_SET
from sb3_vic.wrappers.maps import TARGET_MAPS, GainMap, JointCommandMap, TargetMap, checked_scale, gain_range, per_joint


class ImpedanceAction(gym.ActionWrapper, gym.utils.RecordConstructorArgs):
    """Base class: a flat ``[-1, 1]`` action of ``action_dim`` entries mapped onto a command.

    Subclasses set :attr:`has_position_targets` and implement :meth:`command`; the action has
    ``values_per_axis`` entries per controlled axis (``n_axes``: the joints, unless given).
    """

    has_position_targets: ClassVar[bool]
    #: the parametrisation's whole map from an action to the command, which :mod:`sb3_vic.export` runs on tensors
    #: (:mod:`sb3_vic.wrappers.maps`); each subclass sets it
    command_map: JointCommandMap

    def __init__(self, env: gym.Env, values_per_axis: int, action_filter: float = 1.0,
                 observe_filter: bool = False, n_axes: int | None = None) -> None:
        space = env.action_space
        if not (isinstance(space, spaces.Dict) and set(space.spaces) == COMMAND_KEY_SET):
            raise TypeError(f"{type(self).__name__} wraps an env whose action space is the impedance command "
                            f"Dict(q_des, kp, kd, tau_ff) of an sb3_vic ImpedanceEnv, got "
                            f"{type(env.unwrapped).__name__} with action space {space}")
        gym.ActionWrapper.__init__(self, env)
        self.q_low = np.asarray(space["q_des"].low, dtype=np.float64)
        self.q_high = np.asarray(space["q_des"].high, dtype=np.float64)
        self.tau_max = np.asarray(space["tau_ff"].high, dtype=np.float64)
        self.n_joints = self.q_low.shape[0]
        self._zeros = np.zeros(self.n_joints)  # the env copies the command: safe to share
        self.n_axes = self.n_joints if n_axes is None else n_axes
        self.action_space = spaces.Box(-1.0, 1.0, (values_per_axis * self.n_axes,), dtype=np.float32)
        if not (isinstance(action_filter, (int, float)) and not isinstance(action_filter, bool)
                and 0.0 < action_filter <= 1.0):
            raise ValueError(f"action_filter is the low-pass's alpha, in (0, 1] (1: no filter), got {action_filter!r}")
        self.action_filter = float(action_filter)
        self.filtered_action: np.ndarray | None = None  # the filter's state, None at an episode's start
        if not isinstance(observe_filter, bool):
            raise ValueError(f"observe_filter must be True or False, got {observe_filter!r}")
        if observe_filter and self.action_filter == 1.0:
            raise ValueError("observe_filter=True observes the action filter's state, but action_filter is 1 "
                             "(no filter); give action_filter in (0, 1) or leave observe_filter False")
        self.observe_filter = observe_filter
        if observe_filter:
            base = env.observation_space
            if not (isinstance(base, spaces.Box) and len(base.shape) == 1):
                raise TypeError(f"observe_filter appends to a flat Box observation, got {base}")
            n = self.action_space.shape[0]
            self.observation_space = spaces.Box(np.concatenate([base.low, -np.ones(n)]).astype(base.dtype),
                                                np.concatenate([base.high, np.ones(n)]).astype(base.dtype),
                                                dtype=base.dtype)

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        self.filtered_action = None
        obs, info = super().reset(**kwargs)
        return self._observed(obs), info

    def step(self, action: np.ndarray) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = super().step(action)
        return self._observed(obs), reward, terminated, truncated, info

    def _observed(self, obs: np.ndarray) -> np.ndarray:
        """``obs``, with the filter's state appended under ``observe_filter``: shape ``(obs_dim + action_dim,)``."""
        if not self.observe_filter:
            return obs
        state = np.zeros(self.action_space.shape) if self.filtered_action is None else self.filtered_action
        return np.concatenate([obs, state]).astype(obs.dtype)

    def action(self, action: np.ndarray) -> dict[str, np.ndarray]:
        try:
            a = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"{type(self).__name__} expects a numeric action of shape {self.action_space.shape} "
                             f"in [-1, 1], got {action!r}") from None
        if a.shape != self.action_space.shape:
            raise ValueError(f"{type(self).__name__} expects an action of shape {self.action_space.shape}, "
                             f"got shape {a.shape}")
        if not np.isfinite(a).all():
            raise ValueError(f"{type(self).__name__} got a non-finite action {a}; actions must be finite in [-1, 1]")
        a = np.clip(a, -1.0, 1.0)
        if self.action_filter < 1.0 and self.filtered_action is not None:
            a = self.filtered_action + self.action_filter * (a - self.filtered_action)
        self.filtered_action = a
        return self.command(a)

    def command(self, a: np.ndarray) -> dict[str, np.ndarray]:
        """The command for a finite action ``a`` in ``[-1, 1]``, shape ``(action_dim,)``: each entry of shape
        ``(n_joints,)``, from :attr:`command_map` (the map export runs too)."""
        q_des, kp, kd, tau_ff = self.command_map.command(a, self.target_base())
        return {"q_des": q_des, "kp": kp, "kd": kd, "tau_ff": tau_ff}

    def target_base(self) -> np.ndarray:
        """The base the map's targets move with this step (zeros where they do not), shape ``(n_joints,)``."""
        return self._zeros


class TorqueControl(ImpedanceAction):
    """Direct torque: ``tau = a * tau_max``; no desired positions, zero gains.

    Example:
        >>> from sb3_vic.envs import HopperEnv
        >>> env = TorqueControl(HopperEnv())
        >>> env.action_space
        Box(-1.0, 1.0, (2,), float32)
    """

    has_position_targets = False

    def __init__(self, env: gym.Env, action_filter: float = 1.0, observe_filter: bool = False) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, action_filter=action_filter, observe_filter=observe_filter)
        super().__init__(env, values_per_axis=1, action_filter=action_filter, observe_filter=observe_filter)

        self.command_map = JointCommandMap(self.n_joints, self.tau_max)


class PositionTargets(ImpedanceAction):
    """Base class of the PD parametrisations: the first ``n_joints`` action entries are targets.

    Args:
        target_map: ``"range"``, ``"nominal"``, ``"relative"`` or ``"incremental"`` (module docstring).
        target_span: half-width of the other maps, rad, > 0, scalar or per joint (per env step
            for ``"relative"`` and ``"incremental"``); ``"nominal"`` must stay within the joint
            limits. ``"range"`` spans the joint limits and ignores it, so ``target_map="range"``
            alone asks an id for that map.
    """

    has_position_targets = True

    def __init__(self, env: gym.Env, values_per_axis: int, target_map: str, target_span: Any,
                 action_filter: float = 1.0, observe_filter: bool = False) -> None:
        super().__init__(env, values_per_axis, action_filter, observe_filter)
        if target_map not in TARGET_MAPS:
            raise ValueError(f"target_map must be one of {', '.join(map(repr, TARGET_MAPS))}, got {target_map!r}")
        self.target_map = target_map
        self.last_target: np.ndarray | None = None  # the incremental map's base: the last target sent
        n = self.n_joints
        if target_map == "range":  # target_span is the other maps' (an id's default may carry one)
            self.target_center, self.target_span = (self.q_high + self.q_low) / 2, (self.q_high - self.q_low) / 2
            self.action_targets = TargetMap(target_map, self.target_center, self.target_span, self.q_low, self.q_high)
            return
        if target_span is None:
            raise ValueError(f"target_map={target_map!r} needs target_span (rad, > 0, scalar or {n} numbers)")
        self.target_span = per_joint("target_span", target_span, n, positive=True)
        if target_map == "nominal":
            nominal = np.asarray(self.get_wrapper_attr("nominal_posture"), dtype=np.float64)
            low, high = nominal - self.target_span, nominal + self.target_span
            if np.any(low < self.q_low - 1e-9) or np.any(high > self.q_high + 1e-9):
                outside = np.flatnonzero((low < self.q_low - 1e-9) | (high > self.q_high + 1e-9)).tolist()
                raise ValueError(f"target_span {target_span!r} around the nominal posture {nominal.tolist()} "
                                 f"leaves the joint limits [{self.q_low.tolist()}, {self.q_high.tolist()}] "
                                 f"at joints {outside}")
            self.target_center = nominal
        else:
            self.target_center = np.zeros(n)  # the based maps have no centre
        self.action_targets = TargetMap(target_map, self.target_center, self.target_span, self.q_low, self.q_high)

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        self.last_target = None  # the incremental map starts from the measured positions
        return super().reset(**kwargs)

    def target_base(self) -> np.ndarray:
        """The measured joint positions (``"relative"``), the previous target (``"incremental"``, the measured
        positions at an episode's start), or zeros for the box maps, which ignore it."""
        if not self.action_targets.based:
            return self._zeros
        if self.target_map == "incremental" and self.last_target is not None:
            return self.last_target
        return self.get_wrapper_attr("measured_q")

    def command(self, a: np.ndarray) -> dict[str, np.ndarray]:
        command = super().command(a)
        self.last_target = command["q_des"]  # the incremental map's next base
        return command

    def joint_targets(self, a: np.ndarray) -> np.ndarray:
        """Desired joint positions (rad) for target actions ``a`` in ``[-1, 1]^n`` in the current state."""
        return self.action_targets.targets(a, self.target_base())

    def target_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """The lowest and highest desired positions (rad) an action can command in the current state."""
        return self.joint_targets(-np.ones(self.n_joints)), self.joint_targets(np.ones(self.n_joints))

    def target_action(self, q_des: np.ndarray) -> np.ndarray:
        """The inverse of :meth:`joint_targets` (in the current state), clipped to ``[-1, 1]``."""
        return self.action_targets.action(q_des, self.target_base())


class FixedGainPD(PositionTargets):
    """Fixed-gain PD: the action is the desired joint positions; ``kp`` and ``kd`` are constant.

    Args:
        kp: stiffness, Nm/rad, scalar or per joint; must be > 0.
        kd: damping, Nm s/rad, scalar or per joint, >= 0; default ``damping_ratio * sqrt(kp)``
            with the robot's ``damping_ratio``.
        target_map: see :class:`PositionTargets`.
        target_span: see :class:`PositionTargets`.
        action_filter: the action low-pass's alpha (module docstring).
        observe_filter: append the filter's state to the observation (module docstring).

    Example:
        >>> from sb3_vic.envs import HopperEnv
        >>> env = FixedGainPD(HopperEnv(), kp=5.0)
        >>> env.kd.round(3)
        array([0.1, 0.1])
    """

    def __init__(self, env: gym.Env, kp: float | np.ndarray, kd: float | np.ndarray | None = None,
                 target_map: str = "range", target_span: float | np.ndarray | None = None,
                 action_filter: float = 1.0, observe_filter: bool = False) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, kp=kp, kd=kd, target_map=target_map, target_span=target_span,
                                                 action_filter=action_filter, observe_filter=observe_filter)
        super().__init__(env, 1, target_map, target_span, action_filter, observe_filter)
        n = self.n_joints
        self.kp = per_joint("kp", kp, n, positive=True)
        if kd is None:
            ratio = per_joint("damping_ratio", self.get_wrapper_attr("damping_ratio"), n, positive=False)
            kd = ratio * np.sqrt(self.kp)
        self.kd = per_joint("kd", kd, n, positive=False)
        self.command_map = JointCommandMap(n, self.tau_max, self.action_targets, kp=self.kp, kd=self.kd)


class VariableGainPD(PositionTargets):
    """Variable-gain PD: the action is desired positions and one stiffness per joint.

    The first ``n`` entries are the targets, the last ``n`` the stiffness, mapped onto
    ``kp_range`` on a log scale (``kp = low * (high / low) ** u``, ``u = (a + 1) / 2``) or
    linearly; damping follows the stiffness, ``kd = damping * sqrt(kp)``.

    Args:
        kp_range: ``(low, high)`` stiffness, Nm/rad, scalars or per joint, ``0 < low < high``.
        damping: the ratio ``kd / sqrt(kp)``, >= 0, scalar or per joint; default the robot's
            ``damping_ratio``.
        scale: ``"log"`` (default) or ``"linear"``.
        target_map: see :class:`PositionTargets`.
        target_span: see :class:`PositionTargets`.
        action_filter: the action low-pass's alpha (module docstring).
        observe_filter: append the filter's state to the observation (module docstring).

    Example:
        >>> from sb3_vic.envs import HopperEnv
        >>> env = VariableGainPD(HopperEnv(), kp_range=(0.5, 10.0))
        >>> env.action_space.shape
        (4,)
    """

    def __init__(
        self,
        env: gym.Env,
        kp_range: tuple[float, float],
        damping: float | np.ndarray | None = None,
        scale: str = "log",
        target_map: str = "range",
        target_span: float | np.ndarray | None = None,
        action_filter: float = 1.0,
        observe_filter: bool = False,
    ) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, kp_range=kp_range, damping=damping, scale=scale,
                                                 target_map=target_map, target_span=target_span,
                                                 action_filter=action_filter, observe_filter=observe_filter)
        super().__init__(env, 2, target_map, target_span, action_filter, observe_filter)
        n = self.n_joints
        self.kp_low, self.kp_high = gain_range("kp_range", kp_range, n)
        if damping is None:
            damping = self.get_wrapper_attr("damping_ratio")
        self.damping = per_joint("damping", damping, n, positive=False)
        self.scale = checked_scale(scale)
        self.gain_map = GainMap(self.kp_low, self.kp_high, self.scale)
        self.command_map = JointCommandMap(n, self.tau_max, self.action_targets, gains=self.gain_map,
                                         damping=self.damping)

    def stiffness(self, a: np.ndarray) -> np.ndarray:
        """Stiffness (Nm/rad) for gain actions ``a`` in ``[-1, 1]^n``."""
        return self.gain_map.gains(a)

    def stiffness_action(self, kp: np.ndarray) -> np.ndarray:
        """The inverse of :meth:`stiffness`, clipped to ``[-1, 1]``."""
        return self.gain_map.action(kp)


