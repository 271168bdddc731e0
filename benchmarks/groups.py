"""Trials per hour: today's studies (one seed a process, two side by side) against seeds grouped in one process
(``train --seeds``, sb3_vic.groups), on the same cores, in one run; then where a grouped seed's step goes.

    python benchmarks/groups.py --task hopper --steps 30000     # SB3 TD3 alone vs SBX TD3 in 2 groups of 5
    python benchmarks/groups.py --task arm --steps 30000        # SBX SAC alone vs SBX SAC in 2 groups of 5

Each side trains ``--trials`` seeds of the task's variable-gain id at its packaged entry (``-n`` steps, one
evaluation of 5 episodes at the end, no checkpoints) in ``--lanes`` processes side by side; the wall time
from the first start to the last end gives trials per hour. The breakdown times the parts of one grouped
step separately, in the same process: the env's ``step`` (random actions, 2000 steps), the group's action
and update calls (100 each, K seeds, after warm-up), and the rest of a seed-step (SB3's
``collect_rollouts`` with callbacks and buffer, replay sampling, Python) as the measured per-seed-step time
of the grouped side minus those. Memory is each group process's peak resident set. Writes
``benchmarks/results/groups_<task>.md``.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

OUT = Path(__file__).parent / "results"
TASKS = {"hopper": ("sb3_vic/Hopper-VariableGain-v0", "td3", "sb3"),  # the hopper study's learner and backend
         "arm": ("sb3_vic/KukaCircleHeight-VariableGain-v0", "sac", "sbx")}  # the arm panels'


def run_lanes(commands: list[list[str]], lanes: int) -> tuple[float, list[int]]:
    """Run ``commands`` in ``lanes`` parallel queues; the wall seconds and each process's peak RSS (KiB)."""
    queues = [commands[i::lanes] for i in range(lanes)]
    running: dict[int, list[list[str]]] = {}
    peaks: list[int] = []
    start = time.perf_counter()
    for queue in queues:
        if queue:
            running[subprocess.Popen(queue.pop(0), stdout=subprocess.DEVNULL).pid] = queue
    while running:
        pid, status, usage = os.wait4(-1, 0)
        if status != 0:
            sys.exit(f"a training failed (status {status}): rerun it by hand to see why")
        peaks.append(usage.ru_maxrss)
        queue = running.pop(pid)
        if queue:
            running[subprocess.Popen(queue.pop(0), stdout=subprocess.DEVNULL).pid] = queue
    return time.perf_counter() - start, peaks


def breakdown(env_id: str, algo: str, k: int) -> dict[str, float]:
    """Seconds per seed-step of the env's step, and of the group's action and update calls, for ``k`` seeds."""
    import gymnasium as gym
    from stable_baselines3.common.env_util import make_vec_env

    from sb3_vic.groups import Group, sample_batch
    from sb3_vic.training import new_model, run_config

    env = gym.make(env_id)
    env.reset(seed=0)
    start = time.perf_counter()
    for _ in range(2000):
        if any(env.step(env.action_space.sample())[2:4]):
            env.reset()
    env_step = (time.perf_counter() - start) / 2000
    env.close()
    models = []
    for seed in range(k):
        config = run_config(algo, env_id, seed, None, {"learning_starts": 300}, {}, "sbx")
        model = new_model(config, make_vec_env(env_id, seed=seed))
        model.learn(400)
        models.append(model)
    group = Group(models)
    everyone = np.ones(k, bool)
    batches = [sample_batch(m, 1) for m in models]
    timings = {}
    calls = {"act": lambda: group.actions(everyone), "update": lambda: group.update(everyone, batches, 1)}
    for name, call in calls.items():
        for _ in range(10):
            call()
        start = time.perf_counter()
        for _ in range(100):
            call()
        timings[name] = (time.perf_counter() - start) / 100 / k
    return {"env step": env_step, "group action (a seed's share)": timings["act"],
            "group update (a seed's share)": timings["update"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--task", choices=TASKS, default="hopper")
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--steps", type=int, default=30000)
    parser.add_argument("--lanes", type=int, default=2)
    args = parser.parse_args()
    env_id, algo, backend = TASKS[args.task]
    load = os.getloadavg()[0]  # said in the results: the comparison needs the cores to itself
    per_group = args.trials // args.lanes
    logs = Path(tempfile.mkdtemp(prefix="sb3_vic_groups_"))
    common = [sys.executable, "-m", "sb3_vic.train", "--env", env_id, "--algo", algo, "-n", str(args.steps),
              "--eval-freq", str(args.steps), "--checkpoint-freq", "-1", "--no-progress"]
    alone = [[*common, "--backend", backend, "--seed", str(s), "-f", str(logs / "alone")] for s in range(args.trials)]
    grouped = [[*common, "--backend", "sbx", "--seeds", f"{i * per_group}-{(i + 1) * per_group - 1}",
                "-f", str(logs / "grouped")] for i in range(args.lanes)]
    alone_s, _ = run_lanes(alone, args.lanes)
    grouped_s, peaks = run_lanes(grouped, args.lanes)
    parts = breakdown(env_id, algo, per_group)
    from sb3_vic.training import run_config

    learning_starts = int(run_config(algo, env_id, 0, None, {}, {}, "sbx")["hyperparams"].get("learning_starts", 100))
    learning = max(args.steps - learning_starts, 0) / args.steps  # the share of steps that act and update
    parts = {name: seconds * (learning if "group" in name else 1.0) for name, seconds in parts.items()}
    per_seed_step = grouped_s / (per_group * args.steps)  # each group process has a core of its own
    import psutil

    from sb3_vic.groups import MEMORY_SHARE, replay_bytes_estimate

    per_seed_buffer = replay_bytes_estimate(run_config(algo, env_id, 0, None, {}, {}, "sbx"))
    available = psutil.virtual_memory().available
    max_k = int(available * MEMORY_SHARE // per_seed_buffer)
    rest = per_seed_step - sum(parts.values())
    parts["the rest: SB3's collect_rollouts, callbacks, replay buffer and sampling, Python; start-up (model build, "
          "JIT compilation) and the final evaluation"] = rest
    rows = [f"| {name} | {seconds * 1e3:.3f} | {seconds / per_seed_step:.0%} |" for name, seconds in parts.items()]
    lines = [
        f"# Seeds in groups against one seed a process: {args.task} ({env_id})", "",
        f"`python benchmarks/groups.py --task {args.task} --steps {args.steps} --trials {args.trials} "
        f"--lanes {args.lanes}` on {os.cpu_count()} CPUs ({time.strftime('%Y-%m-%d')}; load average {load:.1f} "
        "at the start).", "",
        f"{args.trials} trials of {args.steps} env steps (the packaged {algo} entry, learning_starts included; one "
        "evaluation of 5 episodes at the end), "
        f"{args.lanes} processes side by side:", "",
        "| setup | wall (s) | trials per hour | ratio |", "|---|---|---|---|",
        f"| one seed a process ({backend}), {args.lanes} side by side | {alone_s:.0f} | "
        f"{args.trials / alone_s * 3600:.0f} | 1.00x |",
        f"| {args.lanes} groups of {per_group} seeds (sbx), side by side | {grouped_s:.0f} | "
        f"{args.trials / grouped_s * 3600:.0f} | {alone_s / grouped_s:.2f}x |", "",
        f"Where a grouped seed-step goes ({per_seed_step * 1e3:.3f} ms, the grouped side's wall time over "
        f"{per_group} seeds x {args.steps} steps per process; the group's calls, timed apart, counted on the "
        f"{learning:.0%} of steps past learning_starts {learning_starts}):", "",
        "| part | ms per seed-step | share |", "|---|---|---|", *rows, "",
        f"Peak memory of a group process of {per_group} seeds: {max(peaks) / 2**20:.2f} GiB "
        "(the replay buffers fill only as far as the run goes). A full replay buffer of this entry takes "
        f"{per_seed_buffer / 2**20:.0f} MiB a seed, so `sb3_vic.groups.check_memory` lets a group grow to "
        f"{max_k} seeds here ({available / 2**30:.1f} GiB available, {MEMORY_SHARE:.0%} of it usable).", ""]
    OUT.mkdir(exist_ok=True)
    (OUT / f"groups_{args.task}.md").write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
