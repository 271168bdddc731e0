"""This checkout against an earlier commit, side by side: ``python benchmarks/versus_commit.py 68bb1ab``.

Checks the commit out into a temporary git worktree and alternates processes between the two
trees (``--rounds`` each):

- env: wrapped steps/s of each id, the best of 10 rounds of 500 random-action steps;
- training: SB3's ``time/fps`` of ``sb3_vic.train`` (TD3, the default config, seed 0, one torch
  thread) on ``sb3_vic/Hopper-VariableGain-v0``, ``--training-steps`` steps (0 skips it).

Each process imports ``sb3_vic`` from its own tree: the editable install's import hook is
removed and the tree goes first on ``sys.path``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

from training_speed import TRAINING_ENV, sb3_vic_fps  # this folder's training benchmark

ROOT = Path(__file__).resolve().parents[1]
IDS = [f"sb3_vic/{task}-{control}-v0" for task in ("Hopper", "KukaCircle")
       for control in ("Torque", "FixedGain", "VariableGain")]

#: run first in each process: import sb3_vic from sys.argv[1], not from the editable install
BOOTSTRAP = """
import sys
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in repr(f).lower()]
sys.path.insert(0, sys.argv.pop(1))
"""

MEASURE_ENVS = BOOTSTRAP + """
import json, time
import gymnasium as gym, numpy as np
import sb3_vic
rates = {}
for env_id in sys.argv[1:]:
    env = gym.make(env_id)
    actions = [a.astype(np.float32) for a in np.random.default_rng(0).uniform(-1, 1, (500, *env.action_space.shape))]
    best = 0.0
    for _ in range(10):
        env.reset(seed=0)
        start = time.perf_counter()
        for a in actions:
            if env.step(a)[3]:
                env.reset()
        best = max(best, len(actions) / (time.perf_counter() - start))
    rates[env_id] = best
print(json.dumps(rates))
"""

TRAIN = BOOTSTRAP + """
import runpy
runpy.run_module("sb3_vic.train", run_name="__main__", alter_sys=True)
"""


def env_rates(tree: Path) -> dict[str, float]:
    out = subprocess.run([sys.executable, "-c", MEASURE_ENVS, str(tree), *IDS], check=True, capture_output=True,
                         text=True, cwd=tempfile.gettempdir()).stdout
    return json.loads(out.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("commit", help="the earlier commit, e.g. 68bb1ab")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--training-steps", type=int, default=6000, help="0 skips the training comparison")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        before = Path(folder) / "before"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(before), args.commit], check=True,
                       capture_output=True)
        try:
            trees = {"before": before, "after": ROOT}
            envs = {name: [] for name in trees}
            fps = {name: [] for name in trees}
            for _ in range(args.rounds):
                for name, tree in trees.items():
                    envs[name].append(env_rates(tree))
                    if args.training_steps > 0:
                        fps[name].append(sb3_vic_fps(TRAINING_ENV, args.training_steps, [],
                                                     launcher=("-c", TRAIN, str(tree))))
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(before)], check=True)
    print(f"\nwrapped env steps/s, {args.commit} (before) against this checkout (after), best of {args.rounds} "
          "alternating processes\n")
    print("| env id | before | after | speed-up |")
    print("|---|---|---|---|")
    for env_id in IDS:
        old, new = (max(r[env_id] for r in envs[name]) for name in trees)
        print(f"| {env_id} | {old:.0f} | {new:.0f} | {new / old:.2f}x |")
    if args.training_steps > 0:
        old, new = (sum(fps[name]) / len(fps[name]) for name in trees)
        print(f"\nsb3_vic.train time/fps, mean of {args.rounds}: before {fps['before']} -> {old:.0f}, "
              f"after {fps['after']} -> {new:.0f} ({new / old:.2f}x)")


if __name__ == "__main__":
    main()
