"""Figures of what an impedance policy does: the hopper's impedance profile, the arm's table force."""

from __future__ import annotations

from typing import Any

import matplotlib

from sb3_vic.commands import command_keys, is_task_space

matplotlib.use("Agg")  # offscreen: figures go to files and TensorBoard
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def series(infos: list[dict[str, Any]], key: str) -> np.ndarray:
    """``info[key]`` of every step, stacked: shape ``(steps,)`` or ``(steps, n_joints)``."""
    return np.array([info[key] for info in infos])


def command_series(infos: list[dict[str, Any]], measured: bool = True) -> tuple[np.ndarray, ...]:
    """The target, stiffness and (with ``measured``) measured position of every step, each shape ``(steps, n)``:
    per joint for a joint command (rad, Nm/rad), per commanded task axis (``info["commanded_axes"]``; m or rad,
    N/m or Nm/rad) for a task-space one."""
    target, stiffness, _, position = command_keys(infos[0])
    columns = infos[0].get("commanded_axes", slice(None))
    keys = (target, stiffness, position) if measured else (target, stiffness)
    return tuple(series(infos, key)[:, columns] for key in keys)


def _shade_contact(ax: plt.Axes, t: np.ndarray, contact: np.ndarray) -> None:
    """Grey bands where ``contact`` is true."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], contact.astype(int), [0]])))
    for start, stop in zip(edges[::2], edges[1::2]):
        ax.axvspan(t[start], t[min(stop, len(t) - 1)], color="0.85", lw=0)


def impedance_profile(infos: list[dict[str, Any]], dt: float, joint_names: list[str] | None = None,
                      task_axes: list[str] | None = None) -> Figure:
    """Position and target, stiffness and torque over time, contact phases shaded. Columns: the joints
    (q, q_des, Kp), or for a task-space command the commanded task axes (x, x_des, Kx: the Cartesian
    stiffness profile) with the torque of the joint of the same index."""
    t = np.arange(len(infos)) * dt
    q_des, kp, q = command_series(infos)
    tau = series(infos, "tau")
    contact = series(infos, "in_contact")
    n = q.shape[1]
    task = is_task_space(infos[0])
    if task:
        all_axes = task_axes or [f"axis {i}" for i in range(len(infos[0]["kx"]))]
        names = [all_axes[i] for i in np.arange(len(all_axes))[infos[0].get("commanded_axes", slice(None))]]
    else:
        names = joint_names or [f"joint {j}" for j in range(n)]
    fig, axes = plt.subplots(3, n, figsize=(4.2 * n, 6.0), sharex=True, squeeze=False)
    for j in range(n):
        for row in range(3):
            _shade_contact(axes[row, j], t, contact)
        axes[0, j].plot(t, q[:, j], label="x" if task else "q")
        if np.any(kp[:, j] > 0):
            axes[0, j].plot(t, q_des[:, j], "--", label="x_des" if task else "q_des")
        axes[1, j].plot(t, kp[:, j], color="tab:green")
        if j < tau.shape[1]:
            axes[2, j].plot(t, tau[:, j], color="tab:red")
            axes[2, j].set_title(f"joint {j}" if task else "", fontsize=8)
        axes[0, j].set_title(names[j])
        axes[2, j].set_xlabel("time (s)")
    axes[0, 0].set_ylabel("task position (m)" if task else "position (rad)")
    axes[1, 0].set_ylabel("Kx (N/m; 1/s$^2$ operational)" if task else "Kp (Nm/rad)")
    axes[2, 0].set_ylabel("torque (Nm)")
    axes[0, 0].legend(loc="upper right", fontsize=8)
    fig.suptitle("impedance profile (grey: ground contact)")
    fig.tight_layout()
    return fig


def table_force(runs: dict[str, list[dict[str, Any]]], dt: float, target_force: float) -> Figure:
    """The arm's measured normal force over time, one line per run label, against the target; the axis
    ends at 6x the target (the label gives a run's peak where it goes beyond), so that impacts of
    hundreds of N do not flatten the pressing of the others."""
    fig, ax = plt.subplots(figsize=(8.0, 3.5))
    top = 6.0 * target_force
    for label, infos in runs.items():
        force = series(infos, "ee_force")
        peak = force.max()
        clipped = f" (peak {peak:.0f} N)" if peak > top else ""
        ax.plot(np.arange(len(infos)) * dt, force, label=label + clipped, lw=1.2)
    ax.axhline(target_force, color="k", ls="--", lw=1, label="target")
    ax.set_ylim(-0.05 * top, top)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("normal force (N)")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    return fig


def hopper_comparison(runs: dict[str, list[dict[str, Any]]], dt: float) -> Figure:
    """The hopper's base height over time, one line per run label."""
    fig, ax = plt.subplots(figsize=(8.0, 3.5))
    for label, infos in runs.items():
        ax.plot(np.arange(len(infos)) * dt, series(infos, "base_height"), label=label, lw=1.2)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("base height over ground (m)")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    return fig
