"""The paper's three action parametrisations, each mapping a ``[-1, 1]`` action onto a command.

Every wrapper exposes ``Box(-1, 1, (d,), float32)`` and turns the policy's action into the
joint-impedance command ``{q_des, kp, kd, tau_ff}`` of an :class:`~sb3_vic.envs.ImpedanceEnv`,
which evaluates the law at every physics step. Desired positions span the joint ranges:
``-1`` is the lower limit, ``+1`` the upper one.

The maps run once per env step on 2-14 numbers, so they use plain floats: between PyBullet
calls, NumPy's per-call cost made the same maps cost about 22 us per env step instead of 7-10 us
(measured in the env loop on the 2-core CI machine; BENCHMARKS.md).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from sb3_vic.envs.base import ImpedanceEnv, all_finite

#: Kd / sqrt(Kp) of the ODRI hopper's default gains (kp 5 Nm/rad, kd 0.1 Nm s/rad)
DEFAULT_DAMPING = 0.1 / np.sqrt(5.0)


class ImpedanceAction(gym.ActionWrapper, gym.utils.RecordConstructorArgs):
    """Base class: a flat ``[-1, 1]`` action of ``action_dim`` entries mapped onto a command.

    Subclasses set :attr:`has_position_targets` and implement :meth:`command`.
    """

    has_position_targets: ClassVar[bool]

    def __init__(self, env: gym.Env, action_dim: int) -> None:
        if not isinstance(env.unwrapped, ImpedanceEnv):
            raise TypeError(f"{type(self).__name__} wraps an sb3_vic ImpedanceEnv, got {type(env.unwrapped).__name__}")
        gym.ActionWrapper.__init__(self, env)
        self.robot: ImpedanceEnv = env.unwrapped
        self._targets = list(zip(self.robot.q_low.tolist(), (self.robot.q_high - self.robot.q_low).tolist()))
        self._zeros = [0.0] * self.robot.n_joints  # the env copies the command: safe to share
        self.action_space = spaces.Box(-1.0, 1.0, (action_dim,), dtype=np.float32)

    def action(self, action: np.ndarray) -> dict[str, Sequence[float]]:
        try:
            a = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"{type(self).__name__} expects a numeric action of shape {self.action_space.shape} "
                             f"in [-1, 1], got {action!r}") from None
        if a.shape != self.action_space.shape:
            raise ValueError(f"{type(self).__name__} expects an action of shape {self.action_space.shape}, "
                             f"got shape {a.shape}")
        if not all_finite(a):
            raise ValueError(f"{type(self).__name__} got a non-finite action {a}; actions must be finite in [-1, 1]")
        # clipped with comparisons: 7x faster than min(max()) on plain floats
        return self.command([1.0 if v > 1.0 else -1.0 if v < -1.0 else v for v in a.tolist()])

    def command(self, a: list[float]) -> dict[str, Sequence[float]]:
        """The command for a finite action ``a`` in ``[-1, 1]`` (``action_dim`` floats): each
        entry ``n_joints`` floats, a list or an array."""
        raise NotImplementedError

    def joint_targets(self, a: Sequence[float]) -> list[float]:
        """Desired joint positions (rad) spanning the joint ranges for ``a`` in ``[-1, 1]^n``."""
        return _spanning(self._targets, a)

    def target_action(self, q_des: np.ndarray) -> np.ndarray:
        """The inverse of :meth:`joint_targets`, clipped to ``[-1, 1]``."""
        robot = self.robot
        return np.clip(2.0 * (np.asarray(q_des) - robot.q_low) / (robot.q_high - robot.q_low) - 1.0, -1.0, 1.0)


class TorqueControl(ImpedanceAction):
    """Direct torque: ``tau = a * tau_max``; no desired positions, zero gains.

    Example:
        >>> from sb3_vic.envs import HopperEnv
        >>> env = TorqueControl(HopperEnv())
        >>> env.action_space
        Box(-1.0, 1.0, (2,), float32)
    """

    has_position_targets = False

    def __init__(self, env: gym.Env) -> None:
        gym.utils.RecordConstructorArgs.__init__(self)
        super().__init__(env, env.unwrapped.n_joints)
        self._tau_max = self.robot.tau_max.tolist()

    def command(self, a: list[float]) -> dict[str, Sequence[float]]:
        zeros = self._zeros
        return {"q_des": zeros, "kp": zeros, "kd": zeros, "tau_ff": [v * t for v, t in zip(a, self._tau_max)]}


class FixedGainPD(ImpedanceAction):
    """Fixed-gain PD: the action is the desired joint positions; ``kp`` and ``kd`` are constant.

    Args:
        kp: stiffness, Nm/rad, scalar or per joint; must be > 0.
        kd: damping, Nm s/rad, scalar or per joint, >= 0; default ``DEFAULT_DAMPING * sqrt(kp)``.

    Example:
        >>> from sb3_vic.envs import HopperEnv
        >>> env = FixedGainPD(HopperEnv(), kp=5.0)
        >>> env.kd.round(3)
        array([0.1, 0.1])
    """

    has_position_targets = True

    def __init__(self, env: gym.Env, kp: float | np.ndarray, kd: float | np.ndarray | None = None) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, kp=kp, kd=kd)
        super().__init__(env, env.unwrapped.n_joints)
        n = self.robot.n_joints
        self.kp = _per_joint("kp", kp, n, positive=True)
        self.kd = DEFAULT_DAMPING * np.sqrt(self.kp) if kd is None else _per_joint("kd", kd, n, positive=False)

    def command(self, a: list[float]) -> dict[str, Sequence[float]]:
        return {"q_des": self.joint_targets(a), "kp": self.kp, "kd": self.kd, "tau_ff": self._zeros}


class VariableGainPD(ImpedanceAction):
    """Variable-gain PD: the action is desired positions and one stiffness per joint.

    The first ``n`` entries are the targets, the last ``n`` the stiffness, mapped onto
    ``kp_range`` on a log scale (``kp = low * (high / low) ** u``, ``u = (a + 1) / 2``) or
    linearly; damping follows the stiffness, ``kd = damping * sqrt(kp)``.

    Args:
        kp_range: ``(low, high)`` stiffness, Nm/rad, scalars or per joint, ``0 < low < high``.
        damping: the ratio ``kd / sqrt(kp)``, >= 0, scalar or per joint.
        scale: ``"log"`` (default) or ``"linear"``.

    Example:
        >>> from sb3_vic.envs import HopperEnv
        >>> env = VariableGainPD(HopperEnv(), kp_range=(0.5, 10.0))
        >>> env.action_space.shape
        (4,)
    """

    has_position_targets = True

    def __init__(
        self,
        env: gym.Env,
        kp_range: tuple[float, float],
        damping: float | np.ndarray = DEFAULT_DAMPING,
        scale: str = "log",
    ) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, kp_range=kp_range, damping=damping, scale=scale)
        n = env.unwrapped.n_joints
        super().__init__(env, 2 * n)
        try:
            low, high = kp_range
        except (TypeError, ValueError):
            raise ValueError(f"kp_range must be a pair (low, high), got {kp_range!r}") from None
        self.kp_low = _per_joint("kp_range low", low, n, positive=True)
        self.kp_high = _per_joint("kp_range high", high, n, positive=True)
        if np.any(self.kp_low >= self.kp_high):
            raise ValueError(f"kp_range must have low < high, got {kp_range!r}")
        self.damping = _per_joint("damping", damping, n, positive=False)
        if scale not in ("log", "linear"):
            raise ValueError(f"scale must be 'log' or 'linear', got {scale!r}")
        self.scale = scale
        # per joint: low and high / low (log) or high - low (linear)
        spread = self.kp_high / self.kp_low if scale == "log" else self.kp_high - self.kp_low
        self._gains = list(zip(self.kp_low.tolist(), spread.tolist()))
        self._damping = self.damping.tolist()

    def stiffness(self, a: Sequence[float]) -> list[float]:
        """Stiffness (Nm/rad) for gain actions ``a`` in ``[-1, 1]^n``."""
        if self.scale == "log":
            return [low * ratio ** (0.5 * (v + 1.0)) for (low, ratio), v in zip(self._gains, a)]
        return _spanning(self._gains, a)

    def stiffness_action(self, kp: np.ndarray) -> np.ndarray:
        """The inverse of :meth:`stiffness`, clipped to ``[-1, 1]``."""
        kp = np.clip(kp, self.kp_low, self.kp_high)
        if self.scale == "log":
            u = np.log(kp / self.kp_low) / np.log(self.kp_high / self.kp_low)
        else:
            u = (kp - self.kp_low) / (self.kp_high - self.kp_low)
        return 2.0 * u - 1.0

    def command(self, a: list[float]) -> dict[str, Sequence[float]]:
        n = self.robot.n_joints
        kp = self.stiffness(a[n:])
        kd = [d * math.sqrt(k) for d, k in zip(self._damping, kp)]
        return {"q_des": self.joint_targets(a[:n]), "kp": kp, "kd": kd, "tau_ff": self._zeros}


def _spanning(ranges: Sequence[tuple[float, float]], a: Sequence[float]) -> list[float]:
    """``low + (v + 1) / 2 * span`` for each ``(low, span)`` of ``ranges`` and ``v`` of ``a`` in ``[-1, 1]``."""
    return [low + 0.5 * (v + 1.0) * span for (low, span), v in zip(ranges, a)]


def _per_joint(name: str, value: float | np.ndarray, n: int, positive: bool) -> np.ndarray:
    """``value`` broadcast to shape ``(n,)``; ValueError unless finite and > 0 (or >= 0)."""
    try:
        array = np.broadcast_to(np.asarray(value, dtype=np.float64), (n,)).copy()
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number or {n} numbers, got {value!r}") from None
    bound_ok = array > 0 if positive else array >= 0
    if not np.all(np.isfinite(array) & bound_ok):
        raise ValueError(f"{name} must be finite and {'> 0' if positive else '>= 0'}, got {value!r}")
    return array
