"""What the plain-float impedance law saves over the same law in NumPy: ``python benchmarks/law_cost.py``.

``sb3_vic.envs.base.impedance_law`` runs at every physics step (16 per hopper env step, 10 per
arm env step) on plain floats. This times it against a NumPy version of the same law (the one a
reader would write first) for the hopper's 2 joints and the arm's 7, and prints the difference
per env step and as a share of a TD3 training step at ``--train-fps`` env steps per second.
The Standards' rule: keep a micro-optimisation only where it saves at least 1 % of a training run.
"""

from __future__ import annotations

import argparse
import timeit

import numpy as np

from sb3_vic.envs.base import impedance_law


def numpy_law(q_des, kp, kd, tau_ff, tau_max, q, dq, tau_comp, max_joint_velocity):
    """The same law in NumPy."""
    q, dq = np.asarray(q), np.asarray(dq)
    tau = kp * (q_des - q) - kd * dq + tau_ff + np.asarray(tau_comp)
    limit = np.where(tau * dq > 0.0, tau_max * np.maximum(0.0, 1.0 - np.abs(dq) / max_joint_velocity), tau_max)
    return np.clip(tau, -limit, limit).tolist()


def per_call(n: int) -> tuple[float, float]:
    """Seconds per call of the plain-float law and of the NumPy law, for ``n`` joints."""
    rng = np.random.default_rng(0)
    q_des, kp, kd, ff = rng.uniform(-1, 1, n), rng.uniform(1, 10, n), rng.uniform(0, 1, n), np.zeros(n)
    tau_max = np.full(n, 2.5)
    q, dq, comp = rng.uniform(-1, 1, n).tolist(), rng.uniform(-5, 5, n).tolist(), [0.0] * n
    held = list(zip(q_des.tolist(), kp.tolist(), kd.tolist(), ff.tolist(), tau_max.tolist()))
    floats = min(timeit.repeat(lambda: impedance_law(held, q, dq, comp, 80.0), number=20000, repeat=7))
    numpy = min(timeit.repeat(lambda: numpy_law(q_des, kp, kd, ff, tau_max, q, dq, comp, 80.0), number=20000,
                              repeat=7))
    return floats / 20000, numpy / 20000


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--train-fps", type=float, default=320.0, help="TD3 env steps/s of a training run here")
    args = parser.parse_args()
    print("| robot | joints | physics steps per env step | plain floats (us/call) | NumPy (us/call) "
          "| saved per env step (us) | share of a training step |")
    print("|---|---|---|---|---|---|---|")
    for robot, n, decimation in (("hopper", 2, 16), ("arm", 7, 10)):
        floats, numpy = per_call(n)
        saved = (numpy - floats) * decimation
        print(f"| {robot} | {n} | {decimation} | {floats * 1e6:.1f} | {numpy * 1e6:.1f} | {saved * 1e6:.0f} | "
              f"{saved * args.train_fps:.1%} |")


if __name__ == "__main__":
    main()
