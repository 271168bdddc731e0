"""The impedance command's two families, and how a command or a step's ``info`` says which it belongs to.

- the joint command ``{q_des, kp, kd, tau_ff}`` (rad, Nm/rad, Nm s/rad, Nm; each ``(n_joints,)``), which every
  robot takes and its law evaluates at every physics step (:mod:`sb3_vic.envs.base`);
- the task-space command ``{x_des, kx, dx}`` (m or rad, N/m or Nm/rad, per task axis), which a robot with a task
  space also takes (:mod:`sb3_vic.envs.task_space`).

A step's ``info`` carries its family's target, stiffness and damping, and the measured position. This module
imports nothing of the package, so that the envs, the wrappers, the callbacks and the figures all read the family
from one place without importing one another.
"""

from __future__ import annotations

from typing import Any

COMMAND_KEYS = ("q_des", "kp", "kd", "tau_ff")
COMMAND_KEY_SET = frozenset(COMMAND_KEYS)
TASK_COMMAND_KEYS = ("x_des", "kx", "dx")
TASK_COMMAND_KEY_SET = frozenset(TASK_COMMAND_KEYS)


def is_task_space(command: dict[str, Any]) -> bool:
    """Whether a command, or a step's ``info``, belongs to the task-space family (it carries ``kx``)."""
    return "kx" in command


def command_keys(info: dict[str, Any]) -> tuple[str, str, str, str]:
    """The keys of a step's ``info`` (or a command) that hold its family's target, stiffness, damping and
    measured position: ``("x_des", "kx", "dx", "x")`` for a task-space command, ``("q_des", "kp", "kd", "q")``
    for a joint one."""
    return ("x_des", "kx", "dx", "x") if is_task_space(info) else ("q_des", "kp", "kd", "q")
