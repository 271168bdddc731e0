"""Wall-clock time and env steps until a Hopper-VariableGain run first hops: ``python benchmarks/time_to_hop.py``.

"First hops" means: a deterministic evaluation episode (env seed 1000, ground moving) has at
least two hops (flights of 0.1 s or more) whose mean jump height is at least 0.1 m: the
hopper's ``solved_criteria`` (a freshly initialised policy can bounce, not hop). The check runs
every ``--check-every`` env steps; its own time counts. Each seed trains in its own process
with one torch thread, ``--workers`` side by side, with the ``--algo``'s packaged zoo config
(default TD3; plus any ``--hyperparams`` and ``--env-kwargs``, or another ``--conf-file``), and
stops at the first hop or at ``--max-steps``.
"""

from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

ENV_ID = "sb3_vic/Hopper-VariableGain-v0"


def time_to_hop(seed: int, hyperparams: list[str], env_kwargs: list[str], max_steps: int, check_every: int,
                backend: str, algo: str = "td3", conf_file: str | None = None) -> dict[str, Any]:
    import torch
    from stable_baselines3.common.callbacks import BaseCallback

    from sb3_vic.config import parse_key_values
    from sb3_vic.evaluation import episode_metrics, rollout
    from sb3_vic.training import make_envs, new_model, run_config

    torch.set_num_threads(1)
    config = run_config(algo, ENV_ID, seed, conf_file, overrides=parse_key_values(hyperparams, "--hyperparams"),
                        env_kwargs=parse_key_values(env_kwargs, "--env-kwargs"), backend=backend)
    env = make_envs(config, seed, int(config["hyperparams"].get("n_envs", 1)))
    model = new_model(config, env, device="cpu")

    class StopAtFirstHop(BaseCallback):
        hopped_at: int | None = None

        def _on_step(self) -> bool:
            if self.num_timesteps % check_every:
                return True
            metrics = episode_metrics(rollout(self.model, ENV_ID, seed=1000, env_kwargs=config["env_kwargs"]))
            if metrics["solved"]:  # HopperEnv.solved_criteria: two hops, 0.1 m on average
                self.hopped_at = self.num_timesteps
                return False
            return True

    stop = StopAtFirstHop()
    start = time.perf_counter()
    model.learn(max_steps, callback=stop)
    return {"seed": seed, "steps": stop.hopped_at, "seconds": time.perf_counter() - start}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--hyperparams", nargs="+", default=[], metavar="KEY:VALUE")
    parser.add_argument("--env-kwargs", nargs="+", default=[], metavar="KEY:VALUE", help="e.g. decimation:8")
    parser.add_argument("--max-steps", type=int, default=60000)
    parser.add_argument("--check-every", type=int, default=2000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--backend", default="sb3", help="sb3 or sbx")
    parser.add_argument("--algo", default="td3", help="ddpg, td3, sac, tqc or crossq")
    parser.add_argument("--conf-file", help="zoo YAML to read the entry from (default: the packaged one)")
    args = parser.parse_args()
    with ProcessPoolExecutor(args.workers) as pool:
        runs = list(pool.map(time_to_hop, args.seeds, [args.hyperparams] * len(args.seeds),
                             [args.env_kwargs] * len(args.seeds),
                             [args.max_steps] * len(args.seeds), [args.check_every] * len(args.seeds),
                             [args.backend] * len(args.seeds), [args.algo] * len(args.seeds),
                             [args.conf_file] * len(args.seeds)))
    hopped = [r for r in runs if r["steps"] is not None]
    for r in runs:
        print(f"seed {r['seed']}: " + (f"first hopped after {r['steps']} steps, {r['seconds']:.0f} s" if r["steps"]
                                       else f"no hop within {args.max_steps} steps ({r['seconds']:.0f} s)"))
    if len(hopped) == len(runs):
        print(f"median: {np.median([r['steps'] for r in runs]):.0f} steps, "
              f"{np.median([r['seconds'] for r in runs]):.0f} s ({len(runs)} seeds, {args.workers} side by side)")
    print(json.dumps(runs))


if __name__ == "__main__":
    main()
