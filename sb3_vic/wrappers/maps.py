"""The action maps, written once: how an action in ``[-1, 1]`` becomes a target and a gain, and so a command.

The parametrisation wrappers (:mod:`sb3_vic.wrappers.control`, :mod:`sb3_vic.wrappers.cartesian`) step with these
maps on NumPy vectors, and :mod:`sb3_vic.export` runs the same maps on PyTorch batches inside the exported files:
each wrapper hands export its :class:`JointCommandMap` or :class:`TaskCommandMap` (``command_map``), converted to
tensors by ``to_torch()``. Every operation here works on either array type; the two that must differ (a clip to
bounds per axis, and a power the same on every CPU) dispatch on it in :func:`clip` and :func:`power`.

Target maps (``target_map``), as Isaac Lab's position actions:

- ``"range"``: ``-1`` is the lower bound, ``+1`` the upper one (``center + a * span``);
- ``"nominal"``: ``nominal + a * span``;
- ``"relative"``: ``clip(base + a * span)``, the base the measured position;
- ``"incremental"``: the same, the base the previous step's target (the measured position at an episode's start).

Gain maps: ``low * (high / low) ** u`` (``"log"``) or ``low + u * (high - low)`` (``"linear"``), ``u = (a + 1) / 2``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, fields, replace
from typing import Any, ClassVar

import numpy as np

TARGET_MAPS = ("range", "nominal", "relative", "incremental")
#: the maps whose targets move with a base (the measured position, or the previous target)
BASED_MAPS = ("relative", "incremental")


def clip(x: Any, low: Any, high: Any) -> Any:
    """``x`` clipped to ``[low, high]`` element by element: NumPy's ``clip``, or ``minimum(maximum())`` on tensors
    (what ONNX exports for bounds per axis)."""
    if isinstance(x, np.ndarray):
        return np.clip(x, low, high)
    import torch

    return torch.minimum(torch.maximum(x, low), high)


def power(base: Any, exponent: Any) -> Any:
    """``base ** exponent``: the C library's, element by element, on NumPy (its AVX-512 kernels round ``**``
    differently, so a seed would step differently on CPUs with and without them); ``torch.pow`` on tensors."""
    if isinstance(exponent, np.ndarray) or isinstance(base, np.ndarray):
        return libm(math.pow, base, exponent)
    import torch

    return torch.pow(base, exponent)


def sqrt(x: Any) -> Any:
    """``np.sqrt`` or ``torch.sqrt``."""
    if isinstance(x, np.ndarray):
        return np.sqrt(x)
    import torch

    return torch.sqrt(x)


def libm(function: Callable[..., float], *arrays: np.ndarray) -> np.ndarray:
    """``function`` (one of :mod:`math`'s) applied element by element to the broadcast ``arrays``,
    as a float64 array of their shape: the same bits on every CPU."""
    broadcast = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in arrays))
    flat = [function(*values) for values in zip(*(x.ravel().tolist() for x in broadcast))]
    return np.array(flat, dtype=np.float64).reshape(broadcast[0].shape)


def per_joint(name: str, value: float | np.ndarray, n: int, positive: bool) -> np.ndarray:
    """``value`` broadcast to shape ``(n,)``; ValueError unless finite and > 0 (or >= 0)."""
    try:
        array = np.broadcast_to(np.asarray(value, dtype=np.float64), (n,)).copy()
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number or {n} numbers, got {value!r}") from None
    bound_ok = array > 0 if positive else array >= 0
    if not np.all(np.isfinite(array) & bound_ok):
        raise ValueError(f"{name} must be finite and {'> 0' if positive else '>= 0'}, got {value!r}")
    return array


def checked_scale(scale: str) -> str:
    """``scale`` if it is ``"log"`` or ``"linear"``; ValueError otherwise."""
    if scale not in ("log", "linear"):
        raise ValueError(f"scale must be 'log' or 'linear', got {scale!r}")
    return scale


def gain_range(name: str, value: Any, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The gain range ``name`` = ``(low, high)`` as two arrays of shape ``(n,)``; ValueError unless
    ``0 < low < high``."""
    try:
        low, high = value
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a pair (low, high), got {value!r}") from None
    low, high = per_joint(f"{name} low", low, n, positive=True), per_joint(f"{name} high", high, n, positive=True)
    if np.any(low >= high):
        raise ValueError(f"{name} must have low < high, got {value!r}")
    return low, high


class Tensorable:
    """A frozen dataclass of arrays that :meth:`to_torch` copies as float64 tensors (other fields as they are)."""

    def to_torch(self) -> Any:
        import torch

        def convert(value: Any) -> Any:
            if isinstance(value, np.ndarray):
                return torch.as_tensor(value, dtype=torch.float64)
            return value.to_torch() if isinstance(value, Tensorable) else value

        return replace(self, **{f.name: convert(getattr(self, f.name)) for f in fields(self)})


@dataclass(frozen=True)
class TargetMap(Tensorable):
    """Where target actions put the targets (module docstring), per axis: ``center`` and ``span`` of the box maps,
    ``span`` and the clip bounds ``low``/``high`` of the based ones."""

    name: str
    center: np.ndarray
    span: np.ndarray
    low: np.ndarray
    high: np.ndarray

    @property
    def based(self) -> bool:
        """Whether the targets move with a base (``"relative"``, ``"incremental"``)."""
        return self.name in BASED_MAPS

    def targets(self, a: Any, base: Any) -> Any:
        """The targets of target actions ``a`` in ``[-1, 1]`` around ``base`` (ignored by the box maps)."""
        if self.based:
            return clip(base + a * self.span, self.low, self.high)
        return self.center + a * self.span

    def action(self, target: np.ndarray, base: np.ndarray) -> np.ndarray:
        """The inverse of :meth:`targets` around ``base``, clipped to ``[-1, 1]``."""
        return np.clip((np.asarray(target) - self.targets(np.zeros_like(self.span), base)) / self.span, -1.0, 1.0)


@dataclass(frozen=True)
class GainMap(Tensorable):
    """Gains for gain actions (module docstring): ``(low, high)`` per axis on a ``"log"`` or ``"linear"`` scale."""

    low: np.ndarray
    high: np.ndarray
    scale: str

    def gains(self, a: Any) -> Any:
        """The gains of gain actions ``a`` in ``[-1, 1]``."""
        u = 0.5 * (a + 1.0)
        if self.scale == "log":
            return self.low * power(self.high / self.low, u)
        return self.low + u * (self.high - self.low)

    def action(self, gain: np.ndarray) -> np.ndarray:
        """The inverse of :meth:`gains`, clipped to ``[-1, 1]``."""
        gain = np.clip(gain, self.low, self.high)
        if self.scale == "log":
            u = libm(math.log, gain / self.low) / libm(math.log, self.high / self.low)
        else:
            u = (gain - self.low) / (self.high - self.low)
        return 2.0 * u - 1.0


@dataclass(frozen=True)
class JointCommandMap(Tensorable):
    """A joint parametrisation's whole map, action ``(..., action_dim)`` and base ``(..., n)`` to the command
    ``(q_des, kp, kd, tau_ff)``, each ``(..., n)``: torque (``targets`` None: ``tau_ff = a * tau_max``), fixed gains
    (``kp``, ``kd``) or variable gains (``gains``, ``kd = damping * sqrt(kp)``)."""

    #: the command family (:mod:`sb3_vic.commands`): what export writes and describes
    family: ClassVar[str] = "joint"

    n: int
    tau_max: np.ndarray
    targets: TargetMap | None = None
    kp: np.ndarray | None = None
    kd: np.ndarray | None = None
    gains: GainMap | None = None
    damping: np.ndarray | None = None

    def base_of(self, q: Any) -> Any:
        """The map's base from the exported files' input: the joint positions themselves."""
        return q

    def gains_description(self) -> dict[str, Any]:
        """``policy.json``'s gains: fixed ``kp`` and ``kd``, the variable range and scale, or torque's zeros."""
        if self.targets is None:
            return {"kp": 0.0, "kd": 0.0, "tau_ff": "a * tau_max"}
        if self.gains is None:
            return {"kp": self.kp.tolist(), "kd": self.kd.tolist()}
        return {"kp_range": [self.gains.low.tolist(), self.gains.high.tolist()], "kp_scale": self.gains.scale,
                "damping_ratio": self.damping.tolist(), "kd": "damping_ratio * sqrt(kp)"}

    def command(self, a: Any, base: Any) -> tuple[Any, Any, Any, Any]:
        zeros = 0.0 * base  # read the base whatever the map, so that every exported file has both inputs
        if self.targets is None:
            return zeros, zeros, zeros, a * self.tau_max
        q_des = self.targets.targets(a[..., :self.n], base)
        if self.gains is None:
            return q_des, zeros + self.kp, zeros + self.kd, zeros
        kp = self.gains.gains(a[..., self.n:])
        return q_des, kp, self.damping * sqrt(kp), zeros


@dataclass(frozen=True)
class TaskCommandMap(Tensorable):
    """A Cartesian parametrisation's whole map, action ``(..., action_dim)`` and the commanded axes' base
    ``(..., n)`` to the task-space command ``(x_des, kx, dx)`` on every task axis ``(..., n_task)``: the commanded
    axes' targets and stiffness (``kx`` fixed, or ``gains``) put in place by ``select`` ``(n, n_task)``, the held
    axes at ``held_x`` with ``held_kx`` (zeros on the commanded axes)."""

    family: ClassVar[str] = "task"

    n: int
    targets: TargetMap
    select: np.ndarray
    held_x: np.ndarray
    held_kx: np.ndarray
    damping: np.ndarray
    kx: np.ndarray | None = None
    gains: GainMap | None = None

    def base_of(self, x: Any) -> Any:
        """The map's base from the exported files' input, every task axis ``(..., n_task)``: the commanded axes'."""
        return x @ self.select.T

    def gains_description(self) -> dict[str, Any]:
        """``policy.json``'s gains: the fixed ``kx``, or the variable range and scale."""
        if self.gains is None:
            return {"kx": self.kx.tolist()}
        return {"kx_range": [self.gains.low.tolist(), self.gains.high.tolist()], "kx_scale": self.gains.scale}

    def command(self, a: Any, base: Any) -> tuple[Any, Any, Any]:
        targets = self.targets.targets(a[..., :self.n], base)
        if not self.targets.based:
            targets = targets + 0.0 * base  # read the base whatever the map
        kx = 0.0 * targets + self.kx if self.gains is None else self.gains.gains(a[..., self.n:])
        stiffness = self.held_kx + kx @ self.select
        return self.held_x + targets @ self.select, stiffness, self.damping * sqrt(stiffness)
