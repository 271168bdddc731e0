"""Env throughput, measured side by side in one run: ``python benchmarks/throughput.py``.

(a) each env and parametrisation against a bare PyBullet loop that steps the same URDF with
    the same law, command sequence and decimation (the limit); the table also times two
    supersets of that loop, to show what the task itself costs: "bare + sensing" adds the env's
    per-physics-step hook (the hopper's contact query, which its reward needs), and "bare +
    task" also reads the state and computes the observation, reward and info once per env step;
(b) the wrapped env (``gym.make``: parametrisation, checker, order enforcing) against the
    unwrapped env fed the same commands;
(c) peers, as simulated seconds per wall second: pybullet_envs_gymnasium's HopperBulletEnv-v0
    and gymnasium's MuJoCo Hopper-v5 (``pip install ".[bench]"``), each with its physics rate;
(d) ``sb3_vic.train`` against ``rl_zoo3.train`` (TD3, the same id and config, one torch thread
    each), in ``--pairs`` pairs of runs side by side (``--training-steps 0`` skips it).

Each env measurement is the best of ``--repeats`` interleaved rounds of ``--steps`` env steps.
"""

from __future__ import annotations

import argparse
import math
import time
from typing import Callable

import gymnasium as gym
import numpy as np
import pybullet as p

import sb3_vic  # noqa: F401
from sb3_vic.commands import COMMAND_KEYS
from sb3_vic.envs import HopperEnv, KukaCircleEnv
from sb3_vic.envs.base import impedance_law

LEVELS = ("bare", "sensing", "task")


def bare_loop(robot: HopperEnv | KukaCircleEnv, commands: list[dict[str, np.ndarray]],
              level: str = "bare") -> Callable[[], None]:
    """The limit: the robot's own world stepped with only the law (gravity compensation on the
    arm), the commands converted to the law's per-joint tuples beforehand, and a reset at the
    same steps as the env's (every ``max_episode_steps``), so both loops do the same resets.

    ``level`` ``"sensing"`` also runs the env's per-physics-step hook (the hopper's contact query
    for its peak-force penalty; nothing on the arm). ``"task"`` also does, once per env step, the
    work that the task defines: the hook before the physics (the hopper's moving ground), and
    after it the state read, the observation, the reward terms and the info. The held command
    stays the reset's (nothing is validated), so that info reports zero gains."""
    sensing, task = level in ("sensing", "task"), level == "task"
    cid, body, joints = robot._client, robot.robot, robot.joint_ids
    decimation, episode = robot.decimation, robot.max_episode_steps
    v_max = math.inf if robot.max_joint_velocity is None else robot.max_joint_velocity
    zeros = [0.0] * len(joints)
    tau_max = robot.tau_max.tolist()
    held = [list(zip(*(np.asarray(c[key], dtype=float).tolist() for key in COMMAND_KEYS), tau_max)) for c in commands]

    if isinstance(robot, KukaCircleEnv):
        def feedforward(q: list[float]) -> list[float]:
            return p.calculateInverseDynamics(body, q, zeros, zeros, physicsClientId=cid)
    else:
        def feedforward(q: list[float]) -> list[float]:
            return zeros

    def run() -> None:
        robot.reset(seed=0)
        for step, command in enumerate(held, start=1):
            if task:
                robot._before_env_step()
            for _ in range(decimation):
                states = p.getJointStates(body, joints, physicsClientId=cid)
                q = [s[0] for s in states]
                tau = impedance_law(command, q, [s[1] for s in states], feedforward(q), v_max)
                p.setJointMotorControlArray(body, joints, p.TORQUE_CONTROL, forces=tau, physicsClientId=cid)
                p.stepSimulation(physicsClientId=cid)
                if sensing:
                    robot._after_physics_step(tau)
            if task:
                robot._tau = tau
                robot._step_count += 1
                robot._read_state()
                robot._observe(), robot._reward_terms(), robot._info()
            if step % episode == 0:
                robot.reset()
    return run


def env_loop(env: gym.Env, actions: list) -> Callable[[], None]:
    def run() -> None:
        env.reset(seed=0)
        for a in actions:
            if env.step(a)[3]:
                env.reset()
    return run


def best_rate(loops: dict[str, Callable[[], None]], steps: int, repeats: int) -> dict[str, float]:
    """Steps per second of each loop: the best of ``repeats`` interleaved rounds."""
    best = {name: 0.0 for name in loops}
    for _ in range(repeats):
        for name, loop in loops.items():
            start = time.perf_counter()
            loop()
            best[name] = max(best[name], steps / (time.perf_counter() - start))
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--training-steps", type=int, default=6000, help="TD3 steps per (d) run; 0 skips (d)")
    parser.add_argument("--pairs", type=int, default=3, help="(d) pairs of runs side by side")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    loops, info = {}, {}
    for task in ("Hopper", "KukaCircle"):
        for control in ("Torque", "FixedGain", "VariableGain"):
            env_id = f"sb3_vic/{task}-{control}-v0"
            wrapped = gym.make(env_id)
            wrapped.reset(seed=0)
            actions = [rng.uniform(-1, 1, wrapped.action_space.shape).astype(np.float32) for _ in range(args.steps)]
            parametrisation = wrapped.env.env  # inside gym.make's OrderEnforcing and PassiveEnvChecker
            commands = [parametrisation.action(a) for a in actions]
            unwrapped = gym.make(env_id).unwrapped
            loops[f"{env_id} wrapped"] = env_loop(wrapped, actions)
            loops[f"{env_id} unwrapped"] = env_loop(unwrapped, commands)
            for level in LEVELS:
                loops[f"{env_id} {level}"] = bare_loop(gym.make(env_id).unwrapped, commands, level)
            info[env_id] = unwrapped
    peers = {}
    try:
        import pybullet_envs_gymnasium  # noqa: F401

        bullet = gym.make("HopperBulletEnv-v0")
        bullet.reset(seed=0)
        scene = bullet.unwrapped.scene
        peers["pybullet_envs_gymnasium HopperBulletEnv-v0"] = (bullet, scene.dt, 1.0 / scene.timestep)
    except ImportError:
        print("pybullet_envs_gymnasium not installed: skipping that peer")
    try:
        mujoco_hopper = gym.make("Hopper-v5")
        model = mujoco_hopper.unwrapped
        peers["gymnasium MuJoCo Hopper-v5"] = (mujoco_hopper, model.dt, 1.0 / model.model.opt.timestep)
    except (ImportError, gym.error.DependencyNotInstalled):
        print("mujoco not installed: skipping that peer")
    for name, (env, _, _) in peers.items():
        loops[name] = env_loop(env, [env.action_space.sample() for _ in range(args.steps)])

    rate = best_rate(loops, args.steps, args.repeats)
    print(f"\n(a, b) env steps/s, best of {args.repeats} rounds of {args.steps} random-action steps\n")
    print("| env id | bare loop | bare + sensing | bare + task | unwrapped | wrapped "
          "| wrapped / bare (goal >= 0.85) | (bare + task) / bare | wrapped / (bare + task) "
          "| wrapper overhead (goal <= 5%) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for env_id in info:
        bare, sensing, task, raw, wrapped = (rate[f"{env_id} {kind}"] for kind in (*LEVELS, "unwrapped", "wrapped"))
        print(f"| {env_id} | {bare:.0f} | {sensing:.0f} | {task:.0f} | {raw:.0f} | {wrapped:.0f} | "
              f"{wrapped / bare:.2f} | {task / bare:.2f} | {wrapped / task:.2f} | {100 * (1 - wrapped / raw):.1f}% |")
    print("\n(c) simulated seconds per wall second (random actions)\n")
    print("| env | physics rate (Hz) | env step (s) | env steps/s | simulated s / wall s |")
    print("|---|---|---|---|---|")
    for env_id in ("sb3_vic/Hopper-VariableGain-v0", "sb3_vic/KukaCircle-VariableGain-v0"):
        robot = info[env_id]
        wrapped = rate[f"{env_id} wrapped"]
        print(f"| {env_id} | {1 / robot.physics_dt:.0f} | {robot.dt:.4f} | {wrapped:.0f} | {wrapped * robot.dt:.1f} |")
    for name, (_, dt, physics) in peers.items():
        print(f"| {name} | {physics:.0f} | {dt:.4f} | {rate[name]:.0f} | {rate[name] * dt:.1f} |")
    if args.training_steps > 0:
        from training_speed import TRAINING_ENV, print_versus_zoo, versus_zoo  # this folder's training benchmark

        print_versus_zoo(TRAINING_ENV, args.training_steps, versus_zoo(TRAINING_ENV, args.training_steps, args.pairs))


if __name__ == "__main__":
    main()
