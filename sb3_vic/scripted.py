"""A scripted (not learned) circle-drawing controller for the KUKA task, through a variable-gain command.

    python -m sb3_vic.scripted --env sb3_vic/KukaCircleHeight-VariableGain-v0 --episodes 5
    python -m sb3_vic.scripted --env sb3_vic/KukaCircleHeight-CartesianVariableGain-v0 --episodes 5

Each env step it aims the tool tip a little ahead along the circle, below the table surface
by a depth that an integral loop on the measured force adjusts until the normal force is on
target. Through :class:`~sb3_vic.wrappers.VariableGainPD`, inverse kinematics turns that point
(tool pointing down) into joint targets, sent with fixed stiffness; through a Cartesian
parametrisation (:class:`~sb3_vic.wrappers.CartesianVariableGain` or
:class:`~sb3_vic.wrappers.CartesianFixedGain`) the point itself is the target, the orientation held
down by the law. It shows the task is solvable and sets the reward's scale.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

import gymnasium as gym
import numpy as np
import pybullet as p
from stable_baselines3.common.env_util import unwrap_wrapper

import sb3_vic  # noqa: F401  (registers the ids)
from sb3_vic.config import ConfigError, parse_key_values
from sb3_vic.envs.circle_task import ArmCircleEnv
from sb3_vic.registration import resolve_env_id
from sb3_vic.wrappers import CartesianTargets, VariableGainPD

DOWN = (1.0, 0.0, 0.0, 0.0)  # quaternion (x, y, z, w): the tool's z axis pointing straight down


class CircleController:
    """Maps the env's state to an action that draws the circle with the target force.

    Args:
        env: a ``KukaCircle*-VariableGain-v0`` or ``KukaCircle*-Cartesian*-v0`` env (any wrappers around it).
        hover_height: if set, hover this far (m) above the table instead of pressing.
        lookahead: how far ahead along the circle the target leads, s.
        force_gain: integral gain of the depth loop, m per N s.
        stiffness_scale: stiffness as a fraction of the range, log scale 0-1 (the variable parametrisations);
            default the arm's ``scripted_stiffness``.
    """

    def __init__(self, env: gym.Env, hover_height: float | None = None, lookahead: float = 0.15,
                 force_gain: float = 0.02, stiffness_scale: float | None = None) -> None:
        control = unwrap_wrapper(env, VariableGainPD) or unwrap_wrapper(env, CartesianTargets)
        if control is None or not isinstance(env.unwrapped, ArmCircleEnv):
            raise TypeError("CircleController drives a circle-task env (KukaCircle, PandaCircle) through "
                            "VariableGainPD or a Cartesian parametrisation (an id like "
                            "sb3_vic/KukaCircle-VariableGain-v0 or sb3_vic/PandaCircle-CartesianVariableGain-v0)")
        self.control: VariableGainPD | CartesianTargets = control
        self.robot: ArmCircleEnv = env.unwrapped
        self.hover_height, self.lookahead, self.force_gain = hover_height, lookahead, force_gain
        variable = control.command_map.gains is not None
        if stiffness_scale is None:
            stiffness_scale = self.robot.arm.scripted_stiffness
        self.gain_action = np.full(control.n_axes if variable else 0, 2.0 * stiffness_scale - 1.0)
        self.depth = 0.0

    def reset(self) -> None:
        self.depth = 0.0

    def __call__(self) -> np.ndarray:
        """The action for the env's current state, shape ``(2 * 7,)`` (joint), ``(2 * 3,)`` or ``(3,)`` (Cartesian)."""
        robot = self.robot
        tip, _ = robot.tool_pose()
        cx, cy, radius = robot.circle
        angle = np.arctan2(tip[1] - cy, tip[0] - cx) + robot.angular_velocity * self.lookahead
        if self.hover_height is not None:
            z = robot.table_height + self.hover_height
        else:
            if robot._force > 0.0:
                self.depth += self.force_gain * (robot.target_force - robot._force) * robot.dt
            else:  # not yet in contact: reach down
                self.depth += 0.05 * robot.dt
            self.depth = float(np.clip(self.depth, -0.02, 0.12))
            z = robot.table_height - self.depth
        target = np.array([cx + radius * np.cos(angle), cy + radius * np.sin(angle), z])
        frame = target + np.array([0.0, 0.0, robot.tip_below_frame])  # the tool link's frame sits above the tip
        if self.control.command_map.family == "task":  # the task point is the tool link's frame: no IK
            x_des = self.control.x_nominal.copy()  # the nominal orientation (pointing down) on orientation axes
            x_des[:3] = frame
            targets = self.control.target_action(x_des[self.control.axes])
            return np.concatenate([targets, self.gain_action]).astype(np.float32)
        q_des = p.calculateInverseKinematics(
            robot.robot, robot.tool_link, frame.tolist(), DOWN, lowerLimits=robot.q_low.tolist(),
            upperLimits=robot.q_high.tolist(), jointRanges=(robot.q_high - robot.q_low).tolist(),
            restPoses=list(robot.nominal_posture), maxNumIterations=50, physicsClientId=robot._client)
        return np.concatenate([self.control.target_action(np.array(q_des)), self.gain_action]).astype(np.float32)


def run_episode(env_id: str, seed: int, env_kwargs: dict[str, Any] | None = None,
                hover_height: float | None = None) -> tuple[float, list[dict[str, Any]]]:
    """One episode of the scripted controller: its return and each step's ``info``."""
    env = gym.make(env_id, **(env_kwargs or {}))
    controller = CircleController(env, hover_height=hover_height)
    env.reset(seed=seed)
    controller.reset()
    episode_return, infos, done = 0.0, [], False
    while not done:
        _, reward, terminated, truncated, info = env.step(controller())
        episode_return += float(reward)
        infos.append(info)
        done = terminated or truncated
    env.close()
    return episode_return, infos


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m sb3_vic.scripted", description=__doc__.split("\n")[0])
    parser.add_argument("--env", default="sb3_vic/KukaCircle-VariableGain-v0")
    parser.add_argument("--episodes", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--env-kwargs", nargs="+", metavar="KEY:VALUE")
    parser.add_argument("--hover", type=float, metavar="M", help="hover this far above the table instead")
    args = parser.parse_args(argv)
    try:
        env_kwargs = parse_key_values(args.env_kwargs, "--env-kwargs")
        args.env = resolve_env_id(args.env)  # an unknown id or a module that does not import: one line
        env = gym.make(args.env, **env_kwargs)
        CircleController(env, hover_height=args.hover)
    except (ConfigError, ValueError, TypeError, gym.error.Error) as error:
        sys.exit(f"sb3_vic.scripted: error: {error}")
    print("After the first second (the approach):")
    print("| episode seed | return | circle error (m) | circle progress | mean abs force error (N) | in contact "
          "| other link on table | solved |")
    print("|---|---|---|---|---|---|---|---|")
    for episode in range(args.episodes):
        seed = args.seed + episode
        episode_return, infos = run_episode(args.env, seed, env_kwargs, args.hover)
        robot_class = type(env.unwrapped)
        m = robot_class.episode_metrics(infos, env.unwrapped.dt)
        print(f"| {seed} | {episode_return:.1f} | {m['circle_error']:.4f} | {m['circle_progress']:.2f} | "
              f"{m['force_error']:.2f} | "
              f"{m['in_contact']:.2f} | {m['link_contact']:.2f} | {robot_class.solved(m)} |")


if __name__ == "__main__":
    main()
