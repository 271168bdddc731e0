"""Per-trial overhead of Ray core tasks and of Ray Tune: ``python benchmarks/tune_overhead.py``.

16 trivial trials (no training) on a 2-CPU local Ray on the loopback, once as Ray core tasks
(how ``sb3_vic.sweep`` schedules trials) and once as a Ray Tune ``Tuner`` grid.
"""

import os
import tempfile
import time

os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"  # Ray on the loopback
import ray  # noqa: E402
from ray import tune  # noqa: E402

TRIALS = 16


def trivial(config: dict) -> dict:
    return {"score": config["x"] * 2}


def trainable(config: dict) -> None:
    tune.report({"score": config["x"] * 2})


def main() -> None:
    ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False)
    remote = ray.remote(num_cpus=1)(trivial)
    start = time.time()
    ray.get([remote.remote({"x": i}) for i in range(TRIALS)])
    core = time.time() - start
    with tempfile.TemporaryDirectory() as storage:
        start = time.time()
        tuner = tune.Tuner(tune.with_resources(trainable, {"cpu": 1}),
                           param_space={"x": tune.grid_search(list(range(TRIALS)))},
                           run_config=tune.RunConfig(storage_path=storage, name="overhead", verbose=0))
        tuner.fit()
        tuned = time.time() - start
    print(f"{TRIALS} trivial trials on 2 CPUs: Ray core tasks {core:.2f} s ({core / TRIALS * 1000:.0f} ms per trial), "
          f"Ray Tune {tuned:.2f} s ({tuned / TRIALS * 1000:.0f} ms per trial)")


if __name__ == "__main__":
    main()
