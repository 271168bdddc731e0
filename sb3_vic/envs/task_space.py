"""The task-space family of the impedance command: a target, a stiffness and a damping per task axis.

A robot with a task space (``task_axes``: the tool's position and orientation on the arm, the foot
relative to the hip on the hopper) takes the command ``{x_des, kx, dx}`` (one entry per task axis:
m or rad, N/m or Nm/rad, N s/m or Nm s/rad) beside the joint command, and evaluates at every physics
step

    F = kx * (x_des - x) - dx * xdot
    tau = J^T Lambda F + N (kn (q_nominal - q) - dn dq) + tau_comp(q)      (form "operational")
    tau = J^T F + N (kn (q_nominal - q) - dn dq) + tau_comp(q)             (form "plain")

with ``J`` PyBullet's Jacobian of the task point (task axes x joints), ``x_des - x`` the robot's
task error (the rotation vector of ``R_des R^T`` on orientation axes), ``Lambda = (J M^-1 J^T +
singular_damping I)^-1`` the task-space inertia (robosuite's OSC, regularised so that it stays bounded
at a singularity), and ``N`` the nullspace projector of the posture term, dynamically consistent
(``I - J^T Lambda J M^-1``) in the operational form and ``I - J^T (J J^T + singular_damping^2 I)^-1 J``
(damped least squares) in the plain one. In the operational form ``kx`` is an acceleration gain
(1/s^2), in the plain form a stiffness (N/m, Isaac Lab's OSC without inertial decoupling). The torque
then passes the joint law's limits (torque limit and torque-speed envelope), so no joint exceeds its
limit whatever the Jacobian does.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

FORMS = ("plain", "operational")


@dataclass(frozen=True)
class TaskSpaceLaw:
    """The fixed parts of a task-space law: its form and the nullspace posture term.

    Args:
        form: ``"plain"`` (``tau = J^T F``, ``kx`` in N/m) or ``"operational"`` (``tau = J^T Lambda F``,
            ``kx`` in 1/s^2).
        nullspace_kp: stiffness of the posture term toward the nominal posture, Nm/rad, shape ``(n_joints,)``.
        nullspace_kd: its damping, Nm s/rad, shape ``(n_joints,)``.
        singular_damping: the regularisation of the inverses (1/kg for ``Lambda``, m for the plain
            form's damped least squares), > 0.
    """

    form: str
    nullspace_kp: np.ndarray
    nullspace_kd: np.ndarray
    singular_damping: float
    #: whether the posture term has a nonzero gain (set from the gains)
    has_posture: bool = field(init=False)
    #: ``singular_damping * I`` (operational) or ``singular_damping^2 * I`` (plain) by size, made once each
    _regularisers: dict[int, np.ndarray] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "has_posture", bool(np.any(self.nullspace_kp) or np.any(self.nullspace_kd)))
        object.__setattr__(self, "_regularisers", {})

    def regulariser(self, n_axes: int) -> np.ndarray:
        """The term added to ``J M^-1 J^T`` (operational) or ``J J^T`` (plain), shape ``(n_axes, n_axes)``."""
        matrix = self._regularisers.get(n_axes)
        if matrix is None:
            scale = self.singular_damping if self.form == "operational" else self.singular_damping ** 2
            matrix = self._regularisers[n_axes] = scale * np.eye(n_axes)
        return matrix


class HeldTaskCommand(NamedTuple):
    """A validated task-space command, held by the env (arrays of shape ``(n_axes,)``)."""

    x_des: np.ndarray
    kx: np.ndarray
    dx: np.ndarray


def task_torque(law: TaskSpaceLaw, command: HeldTaskCommand, error: np.ndarray, jacobian: np.ndarray,
                q: np.ndarray, dq: np.ndarray, q_nominal: np.ndarray, inertia: np.ndarray | None) -> np.ndarray:
    """The module docstring's torque before ``tau_comp`` and the limits, Nm, shape ``(n_joints,)``.

    Args:
        law: the form and the posture term.
        command: ``x_des``, ``kx`` and ``dx`` per task axis.
        error: the task error ``x_des - x``, shape ``(n_axes,)`` (m or rad).
        jacobian: ``J``, shape ``(n_axes, n_joints)``.
        q: joint positions (rad); dq: joint velocities (rad/s); q_nominal: the posture (rad).
        inertia: the joint-space mass matrix ``M`` (kg m^2), needed by the operational form only.

    It runs at every physics step, so it solves rather than inverts and skips a posture term of zero gains.
    """
    force = command.kx * error - command.dx * (jacobian @ dq)
    posture = law.nullspace_kp * (q_nominal - q) - law.nullspace_kd * dq if law.has_posture else None
    jt = jacobian.T
    if law.form == "operational":
        m_inv_jt = np.linalg.solve(inertia, jt)  # M^-1 J^T, (n_joints, n_axes)
        inverse_task_inertia = jacobian @ m_inv_jt + law.regulariser(len(force))
        if posture is None:
            return jt @ np.linalg.solve(inverse_task_inertia, force)
        # Lambda F, and N^T posture = posture - J^T Lambda J M^-1 posture (robosuite's dynamically consistent N)
        both = np.linalg.solve(inverse_task_inertia, np.stack([force, m_inv_jt.T @ posture], axis=1))
        return jt @ (both[:, 0] - both[:, 1]) + posture
    if posture is None:
        return jt @ force
    # the damped least-squares projector: posture - J^T (J J^T + l^2 I)^-1 J posture
    damped = jacobian @ jt + law.regulariser(len(force))
    return jt @ (force - np.linalg.solve(damped, jacobian @ posture)) + posture


# --- orientations as rotation vectors (quaternions are pybullet's (x, y, z, w)) --------------
def quaternion_multiply(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, float, float, float]:
    """The Hamilton product ``a b`` of two ``(x, y, z, w)`` quaternions."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def quaternion_conjugate(a: tuple[float, ...]) -> tuple[float, float, float, float]:
    """The inverse rotation of a unit ``(x, y, z, w)`` quaternion."""
    return (-a[0], -a[1], -a[2], a[3])


def rotation_vector(quaternion: tuple[float, ...]) -> list[float]:
    """The rotation vector (axis times angle, rad, angle in ``[0, pi]``) of a unit ``(x, y, z, w)`` quaternion."""
    x, y, z, w = quaternion
    if w < 0.0:  # the same rotation, the short way round
        x, y, z, w = -x, -y, -z, -w
    norm = math.sqrt(x * x + y * y + z * z)
    if norm < 1e-12:
        return [2.0 * x, 2.0 * y, 2.0 * z]
    scale = 2.0 * math.atan2(norm, w) / norm
    return [scale * x, scale * y, scale * z]


def quaternion_of(rotation: np.ndarray | list[float]) -> tuple[float, float, float, float]:
    """The unit ``(x, y, z, w)`` quaternion of a rotation vector (rad)."""
    x, y, z = rotation
    angle = math.sqrt(x * x + y * y + z * z)
    if angle < 1e-12:
        return (0.5 * x, 0.5 * y, 0.5 * z, 1.0)
    s = math.sin(0.5 * angle) / angle
    return (s * x, s * y, s * z, math.cos(0.5 * angle))
