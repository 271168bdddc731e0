"""Actuator models between the impedance law and the joints: command delay, motor strength, friction.

The ideal simulator applies the law's torque at once, exactly, to frictionless joints. An
:class:`ActuatorModel` (every robot's ``actuator`` kwarg) puts a real actuator in between, as
Isaac Lab's ``DelayedPDActuator`` and motor-strength randomisation do. At each physics step:

    command used  = the command held ``delay`` physics steps ago (the zero command before the first)
    tau_motor     = strength * law(command used, q, dq)             # within the torque-speed envelope
    tau_joint     = tau_motor - coulomb * sign(dq) - viscous * dq    # what the joint receives

The strength scales the whole law's torque, the robot's gravity feedforward (``tau_comp``) included: a
real arm computes its gravity compensation from its model, but the motor delivers it through the same
torque constant, so a motor at 80 % delivers 80 % of the compensation too (the error is the motor's, not
the model's).

``max_joint_velocity`` (rad/s) replaces the robot's own torque-speed envelope (the law's
``tau_lim(dq)``) for the episode. Each quantity is fixed (``delay=2``) or drawn uniformly at every
reset from a range (``delay_range=(0, 2)``, integers inclusive for the delay). All are off by
default.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from sb3_vic.envs.checks import nonnegative, ordered_pair

#: the actuator kwarg's keys (each quantity, fixed or as ``<name>_range``) and their minimum
QUANTITIES = {"delay": 0, "strength": 0.0, "coulomb": 0.0, "viscous": 0.0, "max_joint_velocity": 1e-6}
IDEAL = {"delay": 0, "strength": 1.0, "coulomb": 0.0, "viscous": 0.0, "max_joint_velocity": None}


@dataclass(frozen=True)
class ActuatorDraw:
    """One episode's actuator: ``delay`` (physics steps), ``strength`` (x), ``coulomb`` (Nm), ``viscous``
    (Nm s/rad) and ``max_joint_velocity`` (rad/s; None: the robot's own envelope)."""

    delay: int = 0
    strength: float = 1.0
    coulomb: float = 0.0
    viscous: float = 0.0
    max_joint_velocity: float | None = None

    def joint_torque(self, tau_motor: list[float], dq: list[float]) -> list[float]:
        """The torque each joint receives (Nm) for the motor's ``tau_motor`` (Nm) at velocities ``dq`` (rad/s)."""
        c, v = self.coulomb, self.viscous
        return [t - c * ((w > 0.0) - (w < 0.0)) - v * w for t, w in zip(tau_motor, dq)]


class ActuatorModel:
    """The ``actuator`` kwarg of a robot, validated: fixed values and ranges to draw from.

    Args:
        spec: ``{"delay": 1, "strength_range": (0.8, 1.2), ...}``, keys from ``QUANTITIES``, each as
            itself (a fixed value) or with ``_range`` (a ``(low, high)`` pair); None for the ideal actuator.

    Example:
        >>> model = ActuatorModel({"delay_range": (0, 2), "coulomb": 0.05})
        >>> model.draw(np.random.default_rng(0))
        ActuatorDraw(delay=2, strength=1.0, coulomb=0.05, viscous=0.0, max_joint_velocity=None)
    """

    def __init__(self, spec: dict[str, Any] | None = None) -> None:
        if spec is not None and not isinstance(spec, dict):
            raise ValueError(f"actuator must be a dict such as {{'delay': 1, 'strength_range': (0.8, 1.2)}}, got "
                             f"{spec!r}")
        allowed = [*QUANTITIES, *(f"{name}_range" for name in QUANTITIES)]
        self.fixed: dict[str, float] = {}
        self.ranges: dict[str, tuple[float, float]] = {}
        for key, value in (spec or {}).items():
            name = key.removesuffix("_range")
            if key not in allowed:
                raise ValueError(f"unknown actuator key {key!r}; allowed: {allowed}")
            if name in self.fixed or name in self.ranges:
                raise ValueError(f"actuator {name!r} is given both fixed and as a range")
            if key.endswith("_range"):
                self.ranges[name] = ordered_pair(f"actuator {key}", value, QUANTITIES[name])
            else:
                self.fixed[name] = nonnegative(**{f"actuator {key}": value})[f"actuator {key}"]
                if name == "max_joint_velocity" and self.fixed[name] == 0:
                    raise ValueError("actuator max_joint_velocity must be > 0 rad/s")
        for name in ("delay",):
            for value in (self.fixed.get(name, 0), *self.ranges.get(name, ())):
                if value != int(value):
                    raise ValueError(f"actuator delay is a whole number of physics steps, got {value!r}")

    @property
    def ideal(self) -> bool:
        """Whether this model leaves the actuator ideal (nothing set)."""
        return not self.fixed and not self.ranges

    def draw(self, rng: np.random.Generator) -> ActuatorDraw:
        """An episode's actuator, drawn from the ranges with ``rng``."""
        values: dict[str, Any] = {**IDEAL, **self.fixed}
        for name, (low, high) in self.ranges.items():
            values[name] = rng.integers(int(low), int(high) + 1) if name == "delay" else rng.uniform(low, high)
        values = {name: int(value) if name == "delay" else value if value is None else float(value)
                  for name, value in values.items()}
        return ActuatorDraw(**values)
