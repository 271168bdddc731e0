"""The whole test suite, several times, with CPU-bound trainings beside it: timing flakes show up here.

    python benchmarks/suite_under_load.py                 # 3 runs beside 2 trainings it starts itself
    python benchmarks/suite_under_load.py --trainings 0   # beside whatever already runs (e.g. a sweep)

Each training is ``python -m sb3_vic.train`` on the hopper with a budget it never reaches (one torch thread,
as the CLI uses); they are stopped when the runs end. Writes ``benchmarks/results/suite_under_load.md``.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "suite_under_load.md"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--trainings", type=int, default=2, help="CPU-bound trainings to start beside the suite")
    args = parser.parse_args()
    logs = Path(tempfile.mkdtemp(prefix="sb3_vic_load_"))
    trainings = [subprocess.Popen([sys.executable, "-m", "sb3_vic.train", "--env", "sb3_vic/Hopper-VariableGain-v0",
                                   "-n", "100000000", "--seed", str(i), "--no-progress", "-f", str(logs / str(i))],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                 for i in range(args.trainings)]
    rows = []
    try:
        for run in range(1, args.runs + 1):
            start = time.perf_counter()
            both_tiers = ["-m", "not benchmark"]  # the default suite and the slow tier, as CI runs them
            result = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *both_tiers],
                                    cwd=ROOT, capture_output=True, text=True, env=os.environ)
            summary = (result.stdout.strip().splitlines() or ["(no output)"])[-1]
            failed = re.findall(r"^FAILED (\S+)", result.stdout, re.MULTILINE)
            rows.append(f"| {run} | {result.returncode} | {(time.perf_counter() - start) / 60:.1f} | {summary} | "
                        f"{', '.join(failed) or '-'} |")
            print(rows[-1], flush=True)
    finally:
        for training in trainings:
            training.terminate()
            training.wait()
    load = (f"{args.trainings} trainings it started" if args.trainings else "the machine's other work")
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text("\n".join([f"# The suite under load ({load}; {os.cpu_count()} CPUs)", "",
                              "`python benchmarks/suite_under_load.py`", "",
                              "| run | exit code | minutes | pytest's summary | failed |", "|---|---|---|---|---|",
                              *rows]) + "\n")


if __name__ == "__main__":
    main()
