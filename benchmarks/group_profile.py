"""Where a grouped seed-step's CPU time goes, part by part: ``python benchmarks/group_profile.py``.

    python benchmarks/group_profile.py --seeds 5 --steps 15000   # the hopper's variable gain, SBX TD3

Trains ``--seeds`` seeds of ``--env`` in one group (``train --seeds``, its packaged entry, ``--steps`` env steps,
one evaluation at the end) with a timer around each part of the lockstep loop: the env's step (SB3's
``DummyVecEnv.step_wait``, its copy of the infos included), the group's batched action and update, the replay
sampling, SB3's ``collect_rollouts`` around them (action sampling, transition storing, callbacks), and the
per-seed swap of NumPy's random state. The timers read the process's CPU time, so the shares hold on a loaded
machine, where wall time would count the other processes' turns; nested parts are counted in their parents
too. Prints ms per seed-step and each part's share of the loop.
"""

from __future__ import annotations

import argparse
import collections
import functools
import tempfile
import time
from collections.abc import Callable
from typing import Any

import numpy as np

SECONDS: collections.Counter = collections.Counter()


def timed(owner: Any, name: str, label: str) -> None:
    """Wrap ``owner.name`` so that its process CPU time adds up under ``label``."""
    function: Callable = getattr(owner, name)

    @functools.wraps(function)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        start = time.process_time()
        try:
            return function(*args, **kwargs)
        finally:
            SECONDS[label] += time.process_time() - start

    setattr(owner, name, wrapper)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--env", default="sb3_vic/Hopper-VariableGain-v0")
    parser.add_argument("--algo", default="td3")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--steps", type=int, default=15000)
    args = parser.parse_args()
    from stable_baselines3.common.callbacks import CallbackList, EvalCallback
    from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
    from stable_baselines3.common.vec_env import dummy_vec_env

    import sb3_vic.groups as groups
    from sb3_vic import train

    parts = [(groups, "learn_in_lockstep", "the lockstep loop (all below)"),
             (OffPolicyAlgorithm, "collect_rollouts", "SB3's collect_rollouts (the indented rows)"),
             (dummy_vec_env.DummyVecEnv, "step_wait", "  env step (DummyVecEnv, evaluations' too)"),
             (dummy_vec_env, "deepcopy", "    DummyVecEnv's copy of the infos"),
             (CallbackList, "on_step", "  callbacks (the evaluation's episodes included)"),
             (EvalCallback, "_on_step", "    the evaluation callback"),
             (OffPolicyAlgorithm, "_sample_action", "  action sampling (noise, scaling)"),
             (OffPolicyAlgorithm, "_store_transition", "  storing the transition"),
             (groups.Group, "update", "the group's update (its JIT compilation included)"),
             (groups.Group, "actions", "the group's action"),
             (groups, "sample_batch", "replay sampling"),
             (np.random, "set_state", "NumPy random state: set"), (np.random, "get_state", "NumPy random state: get")]
    for owner, name, label in parts:
        timed(owner, name, label)
    logs = tempfile.mkdtemp(prefix="sb3_vic_group_profile_")
    start = time.process_time()
    train.main(["--env", args.env, "--algo", args.algo, "--backend", "sbx", "--seeds", f"0-{args.seeds - 1}",
                "-n", str(args.steps), "--eval-freq", str(args.steps), "--checkpoint-freq", "-1", "--no-progress",
                "-f", logs])
    total = time.process_time() - start
    seed_steps = args.seeds * args.steps
    loop = SECONDS["the lockstep loop (all below)"]
    print(f"\n{args.seeds} seeds of {args.env} ({args.algo}, sbx), {args.steps} env steps each: {total:.1f} s CPU in "
          f"all, {loop:.1f} s in the loop\n")
    print("| part | ms per seed-step | share of the loop |\n|---|---|---|")
    for _, _, label in parts:
        print(f"| {label} | {SECONDS[label] / seed_steps * 1e3:.3f} | {SECONDS[label] / loop:.0%} |")


if __name__ == "__main__":
    main()
