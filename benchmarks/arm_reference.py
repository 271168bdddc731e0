"""Record (or check) fixed-seed rollouts of every KukaCircle task and the scripted returns, bit for bit.

    python benchmarks/arm_reference.py --write tests/data/kuka_reference.json   # on the commit to compare with
    python -m pytest tests/test_arms.py -k bit_for_bit                            # checks a later commit against it

The rollouts: each task's variable-gain, Cartesian variable-gain and torque ids under actions drawn from a seeded
generator, 60 env steps from reset(seed=3); the scripted controller's return on KukaCircleHeight, seeds 0 and 1.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import gymnasium as gym
import numpy as np

import sb3_vic  # noqa: F401 (registers the ids)

TASKS = ("KukaCircle", "KukaCircleHeight", "KukaCircleFriction", "KukaCircleStiffness")
CONTROLS = ("VariableGain", "CartesianVariableGain", "Torque")


def rollout(env_id: str, steps: int = 60, seed: int = 3) -> dict[str, list[float]]:
    """Observations (flattened), rewards and the last torque of a seeded random-action rollout, as floats."""
    env = gym.make(env_id)
    rng = np.random.default_rng(seed)
    obs, _ = env.reset(seed=seed)
    observations, rewards = [obs.tolist()], []
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(rng.uniform(-1, 1, env.action_space.shape))
        observations.append(obs.tolist())
        rewards.append(float(reward))
        if terminated or truncated:
            obs, _ = env.reset()
    env.close()
    return {"observations": observations, "rewards": rewards, "tau": info["tau"].tolist()}


def reference() -> dict[str, object]:
    from sb3_vic.scripted import run_episode

    rollouts = {f"sb3_vic/{task}-{control}-v0": rollout(f"sb3_vic/{task}-{control}-v0")
                for task in TASKS for control in CONTROLS}
    scripted = {str(seed): run_episode("sb3_vic/KukaCircleHeight-VariableGain-v0", seed)[0] for seed in (0, 1)}
    return {"rollouts": rollouts, "scripted_returns": scripted}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--write", type=Path, required=True)
    args = parser.parse_args()
    args.write.write_text(json.dumps(reference()) + "\n")
    print(f"wrote {args.write}")


if __name__ == "__main__":
    main()
