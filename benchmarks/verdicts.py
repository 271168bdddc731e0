"""The verdicts page: every claim against the paper, read from the committed reports.

    python benchmarks/verdicts.py            # writes docs/verdicts.md
    python benchmarks/verdicts.py --check    # exits 1 if docs/verdicts.md differs from what the reports give

Each row names a sweep's report (``sweeps/results/<sweep>/report/stats.json``), the two arms a claim compares and the
paper's side. The numbers are the report's: P(paper's side > other side) on the final scores, with its 95 % interval
(:mod:`sb3_vic.statistics`), each arm's trials, mean final score and fraction of final episodes meeting the robot's
solved criteria. The status follows the studies' one rule: a side wins where the interval excludes 0.5; otherwise no
difference is shown. A claim the paper makes is "reproduced" where its side wins, "opposite" where the other side
wins; a question beyond the paper is "answered" either way.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "docs" / "verdicts.md"


@dataclass(frozen=True)
class Claim:
    """One comparison: ``side`` against ``other`` in ``sweep``'s report, as the paper (or a question beyond it) poses
    it."""

    task: str
    claim: str
    sweep: str
    side: str
    other: str
    paper: bool = True  # a claim of the paper's; False: a question beyond it


HOPPER_2X2 = "hopper_2x2"
CLAIMS = (
    Claim("hopper", "variable gain beats the best fixed gain (TD3, action filter 0.15, the study's entries)",
          "hopper_study_30", "td3 Hopper-VariableGain-v0", "td3 Hopper-FixedGain-v0 kp=10.0"),
    Claim("hopper", "... under TD3 without the filter (tuned entries; best fixed gain Kp 5)", HOPPER_2X2,
          "td3 Hopper-VariableGain-v0 action_filter=1.0", "td3 Hopper-FixedGain-v0 action_filter=1.0 kp=5.0"),
    Claim("hopper", "... under TD3 with the filter (tuned entries; best fixed gain Kp 10)", HOPPER_2X2,
          "td3 Hopper-VariableGain-v0 action_filter=0.15", "td3 Hopper-FixedGain-v0 action_filter=0.15 kp=10.0"),
    Claim("hopper", "... under DDPG without the filter, the paper's setup, at 300k steps (best fixed gain Kp 5)",
          "hopper_2x2_300k", "ddpg Hopper-VariableGain-v0 action_filter=1.0",
          "ddpg Hopper-FixedGain-v0 action_filter=1.0 kp=5.0"),
    Claim("hopper", "... under DDPG with the filter, at 300k steps (best fixed gain Kp 10)", "hopper_2x2_300k",
          "ddpg Hopper-VariableGain-v0 action_filter=0.15", "ddpg Hopper-FixedGain-v0 action_filter=0.15 kp=10.0"),
    Claim("hopper", "torque control fails: variable gain beats it", "hopper_study", "td3 Hopper-VariableGain-v0",
          "td3 Hopper-Torque-v0"),
    Claim("KUKA arm", "variable gain beats the best fixed gain under table-height uncertainty", "arm_study_height",
          "sac KukaCircleHeight-VariableGain-v0 circle=per_seed",
          "sac KukaCircleHeight-FixedGain-v0 circle=per_seed kp=[90.0,90.0,45.0,45.0,15.0,9.0,3.0]"),
    Claim("KUKA arm", "... under table-friction uncertainty", "arm_study_friction",
          "sac KukaCircleFriction-VariableGain-v0 circle=per_seed",
          "sac KukaCircleFriction-FixedGain-v0 circle=per_seed kp=[90.0,90.0,45.0,45.0,15.0,9.0,3.0]"),
    Claim("KUKA arm", "... under table-stiffness uncertainty", "arm_study_stiffness",
          "sac KukaCircleStiffness-VariableGain-v0 circle=per_seed",
          "sac KukaCircleStiffness-FixedGain-v0 circle=per_seed kp=[90.0,90.0,45.0,45.0,15.0,9.0,3.0]"),
    Claim("KUKA arm", "torque control fails under table-height uncertainty: variable gain beats it",
          "arm_study_height", "sac KukaCircleHeight-VariableGain-v0 circle=per_seed",
          "sac KukaCircleHeight-Torque-v0 circle=per_seed"),
    Claim("KUKA arm", "task space: Cartesian variable gain beats joint variable gain (height)", "arm_study_height",
          "sac KukaCircleHeight-CartesianVariableGain-v0 circle=per_seed",
          "sac KukaCircleHeight-VariableGain-v0 circle=per_seed", paper=False),
    Claim("hopper", "task space: Cartesian variable gain beats joint variable gain", "hopper_task_space",
          "td3 Hopper-CartesianVariableGain-v0", "td3 Hopper-VariableGain-v0", paper=False),
    Claim("Panda arm", "a second arm: variable gain beats the best fixed gain under table-height uncertainty",
          "panda_study_height", "sac PandaCircleHeight-VariableGain-v0 circle=per_seed",
          "sac PandaCircleHeight-FixedGain-v0 circle=per_seed kp=[60.0,60.0,60.0,60.0,25.0,15.0,5.0]", paper=False),
)


def probability(stats: dict, x: str, y: str) -> tuple[float, float, float]:
    """P(x > y) and its interval from a report's ``improvement_probabilities`` (stored for one order of the pair)."""
    for pair in stats["improvement_probabilities"]:
        if (pair["x"], pair["y"]) == (x, y):
            return pair["probability"], *pair["ci"]
        if (pair["x"], pair["y"]) == (y, x):
            return 1 - pair["probability"], 1 - pair["ci"][1], 1 - pair["ci"][0]
    raise KeyError(f"no pair {x!r} / {y!r} in the report")


def row(claim: Claim) -> str:
    """The claim's table row, from its sweep's committed report."""
    stats = json.loads((ROOT / "sweeps" / "results" / claim.sweep / "report" / "stats.json").read_text())
    arms = {a["arm"]: a for a in stats["arms"]}
    point, low, high = probability(stats, claim.side, claim.other)
    status = "first side wins" if low > 0.5 else "second side wins" if high < 0.5 else "no difference shown"
    reading = ({"first side wins": "reproduced", "second side wins": "opposite", "no difference shown": "not shown"}
               if claim.paper else {"first side wins": "answered: yes", "second side wins": "answered: no",
                                    "no difference shown": "not shown"})[status]

    def arm(name: str) -> str:
        a = arms[name]
        criteria = "–" if a["criteria_solved"] is None else f"{a['criteria_solved']:.0%}"
        return f"{a['n']} · {a['mean']:.0f} · {criteria}"

    stats_link = f"../sweeps/results/{claim.sweep}/report/stats.json"
    return (f"| {claim.task} | {claim.claim} | `{claim.sweep}` ([stats]({stats_link})) | "
            f"{arm(claim.side)} | {arm(claim.other)} | {point:.2f} [{low:.2f}, {high:.2f}] | {status} | "
            f"**{reading}** |")


def page() -> str:
    """The whole page, from the committed reports."""
    lines = ["# Verdicts", "",
             "Every claim of the paper, and the questions beyond it, as the committed reports read them. Generated "
             "by `python benchmarks/verdicts.py` from `sweeps/results/*/report/stats.json`; the docs tests check "
             "that this page matches them. The first side of each comparison is the paper's (variable gain, or task "
             "space); an arm's cell is its trials · mean final score · final episodes meeting the robot's solved "
             "criteria. A side wins where the 95 % interval of P(first > second) excludes 0.5 (the studies' rule, "
             "written before their trials); [the reproduction](REPRODUCTION.md) has each study's rules and evidence.",
             "",
             "| task | claim | report | first side | second side | P(first > second) [95% CI] | status | reading |",
             "|---|---|---|---|---|---|---|---|",
             *(row(claim) for claim in CLAIMS), ""]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="compare docs/verdicts.md with the reports, write nothing")
    args = parser.parse_args()
    text = page()
    if args.check:
        if PAGE.read_text() != text:
            sys.exit(f"{PAGE} does not match the reports: run python benchmarks/verdicts.py")
        print(f"{PAGE} matches the reports")
        return
    PAGE.write_text(text)
    print(f"wrote {PAGE}")


if __name__ == "__main__":
    main()
