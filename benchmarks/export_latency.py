"""Microseconds per call of an exported policy against a 1 kHz loop's 1 ms: ``python benchmarks/export_latency.py``.

For each case (robot x parametrisation, the packaged TD3 networks, untrained: the time does not
depend on the weights), it saves a run folder, exports it with ``sb3_vic.export`` and times
batch-1 calls of the TorchScript file (torch, one thread), the ONNX file (onnxruntime, one
thread; with the action filter's state as a third input where the run filters, as the
hopper's ids do) and, for reference, SB3's ``predict`` plus the wrapper's map. Prints the median and the
99th percentile over ``--calls`` calls, after 200 warm-up calls.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import onnxruntime as ort
import torch
from stable_baselines3.common.env_util import unwrap_wrapper

from sb3_vic import runs
from sb3_vic.export import export
from sb3_vic.training import make_envs, new_model, run_config
from sb3_vic.wrappers.control import ImpedanceAction

CASES = ("Hopper-VariableGain-v0", "KukaCircle-Torque-v0", "KukaCircle-VariableGain-v0")


def timings(call, calls: int) -> tuple[float, float]:
    for _ in range(200):
        call()
    samples = []
    for _ in range(calls):
        start = time.perf_counter()
        call()
        samples.append(time.perf_counter() - start)
    return float(np.median(samples) * 1e6), float(np.percentile(samples, 99) * 1e6)


def measure(case: str, calls: int, options: ort.SessionOptions) -> list[tuple[float, float]]:
    """(median, p99) us per call of the TorchScript file, the ONNX file and SB3's predict plus the map."""
    with tempfile.TemporaryDirectory() as tmp:
        config = run_config("td3", case, seed=0)
        env = make_envs(config, 0, 1)
        model = new_model(config, env, device="cpu")
        run = Path(tmp) / "run"
        runs.claim(run, config)
        model.save(run / "final_model.zip")
        env.close()
        out = export(run)
        plain = gym.make(config["env_id"])
        obs, _ = plain.reset(seed=0)
        control = unwrap_wrapper(plain, ImpedanceAction)
        q = plain.unwrapped.measured_q
        feed = {"obs": obs[None], "q": q[None], "action_prev": np.zeros((1, plain.action_space.shape[0]))}
        feed = {name: feed[name] for name in json.loads((out / "policy.json").read_text())["inputs"]}
        tensors = [torch.from_numpy(value) for value in feed.values()]
        scripted = torch.jit.load(str(out / "policy.pt"))
        session = ort.InferenceSession(str(out / "policy.onnx"), options)
        with torch.no_grad():
            result = [timings(lambda: scripted(*tensors), calls)]
        result.append(timings(lambda: session.run(None, feed), calls))
        result.append(timings(lambda: control.action(model.predict(obs, deterministic=True)[0]), calls))
        plain.close()
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--calls", type=int, default=5000)
    args = parser.parse_args()
    torch.set_num_threads(1)
    options = ort.SessionOptions()
    options.intra_op_num_threads = options.inter_op_num_threads = 1
    print("| env id | TorchScript median / p99 (us) | ONNX Runtime median / p99 (us) | SB3 predict + map (us) |")
    print("|---|---|---|---|")
    for case in CASES:
        cells = " | ".join(f"{median:.0f} / {p99:.0f}" for median, p99 in measure(case, args.calls, options))
        print(f"| sb3_vic/{case} | {cells} |")


if __name__ == "__main__":
    main()
