"""What each hopper command can do in one push: ``python benchmarks/hopper_push.py`` (a few seconds).

A scripted crouch (40 env steps of one action) and push (60 steps of another), on the flat ground, with
each id's default action filter; prints the base height at the end of the crouch and its apex after the
push, over the stretched leg's height (m). The joint ids crouch to their limits (hip 1.2, knee -2.4 rad)
and push to the opposite limits or to the straight leg; the Cartesian ids crouch to the top of their
target map (the foot up) and push to its bottom (the straight knee), with the old default box of
docs/TASK_SPACE.md and with the task workspace (``"range"``, the ids' default), at several stiffnesses.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

import sb3_vic  # noqa: F401 (registers the ids)
from sb3_vic.envs.hopper import STRETCHED_HEIGHT

OLD_BOX = {"target_map": "nominal", "target_span": [0.12, 0.055]}
WORKSPACE = {"target_map": "range"}


def push(env_id: str, crouch: list[float], push_off: list[float], **env_kwargs: Any) -> tuple[float, float]:
    """The base height after the crouch and its apex after the push over ``STRETCHED_HEIGHT`` (m)."""
    env = gym.make(env_id, randomize_ground=False, **env_kwargs)
    env.reset(seed=0)
    crouched = [env.step(np.array(crouch))[4]["base_height"] for _ in range(40)][-1]
    apex = max(env.step(np.array(push_off))[4]["base_height"] for _ in range(60))
    env.close()
    return crouched, apex - STRETCHED_HEIGHT


def main() -> None:
    cases = [("joint fixed gain Kp 5, limits to opposite limits", "sb3_vic/Hopper-FixedGain-v0",
              [1.0, -1.0], [-1.0, 1.0], {}),
             ("joint fixed gain Kp 5, limits to the straight leg", "sb3_vic/Hopper-FixedGain-v0",
              [1.0, -1.0], [0.0, 0.0], {})]
    for name, box in (("old box", OLD_BOX), ("workspace", WORKSPACE)):
        for kx in ([150.0, 750.0], [300.0, 1500.0], [600.0, 3000.0]):
            cases.append((f"Cartesian fixed gain, {name}, kx {kx} N/m", "sb3_vic/Hopper-CartesianFixedGain-v0",
                          [0.0, 1.0], [0.0, -1.0], {**box, "kx": kx}))
        cases.append((f"Cartesian variable gain, {name}, at its stiffest", "sb3_vic/Hopper-CartesianVariableGain-v0",
                       [0.0, 1.0, 1.0, 1.0], [0.0, -1.0, 1.0, 1.0], box))
    print("| command | crouched base height (m) | apex after the push (m over the stretched leg) |\n|---|---|---|")
    for name, env_id, crouch, push_off, env_kwargs in cases:
        crouched, apex = push(env_id, crouch, push_off, **env_kwargs)
        print(f"| {name} | {crouched:.2f} | {apex:+.2f} |")


if __name__ == "__main__":
    main()
