"""benchmarks/robustness.py's verdicts, on measurement records of the shape it writes (``reality_gap.json``)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))
from robustness import verdicts  # noqa: E402

EVERYTHING = "all of them (delay 2 ms)"


def record(arm: str, seed: int, ideal: float, everything: float, solved: float = 1.0,
           penalty: tuple[float, float] | None = None) -> dict:
    """A trial's measurement: task returns under the ideal actuator and "all of them", and the tracking term's
    penalty under each (added to the return, as the -Tracking ids' episodes report it)."""
    conditions = {}
    for i, (label, task) in enumerate((("ideal", ideal), (EVERYTHING, everything))):
        mean = {"return": task, "solved": solved}
        if penalty:
            mean |= {"return": task + penalty[i], "term/tracking": penalty[i]}
        conditions[label] = {"overrides": {}, "mean": mean}
    return {"arm": arm, "seed": seed, "env_id": arm.split()[1], "seeds": [0], "conditions": conditions}


def test_the_tracking_verdict_compares_task_returns_without_the_terms_own_penalty(tmp_path):
    """With the term the task return drops 5 where it drops 30 without; its penalty grows under the perturbation
    (-40 to -80), so the raw return would drop more with the term. The verdict must read the task return."""
    without = "td3 Hopper-FixedGain-v0 actuator=randomized kp=10.0"
    tracking = "td3 Hopper-FixedGain-Tracking-v0 actuator=randomized kp=10.0"
    measured = [record(without, s, 200 + s, 170 + s) for s in range(5)]
    measured += [record(tracking, s, 190 + s, 185 + s, penalty=(-40.0, -80.0)) for s in range(5)]

    def tracking_line(records: list[dict]) -> str:
        (line,) = [line for line in verdicts(tmp_path, records, 0.1) if "with the term)" in line]
        return line

    line = tracking_line(measured)
    assert "mean drop 5.0" in line and "P(a smaller drop with the term) = 1.00" in line and line.endswith("yes")
    unsolved = [record(tracking, s, 190 + s, 185 + s, solved=0.6, penalty=(-40.0, -80.0)) for s in range(5)]
    line = tracking_line(measured[:5] + unsolved)
    assert "solved under all of them (delay 2 ms): 0% of trials" in line and line.endswith("not shown")


def test_degrades_least_pairs_only_parametrisations_that_share_the_tracking_setting(tmp_path):
    """Variable gain and Kp 10 are compared without the term and with it, never across it."""
    arms = [f"td3 Hopper-{name}-v0 actuator=randomized{gain}" for name, gain in
            (("FixedGain", " kp=10.0"), ("VariableGain", ""), ("FixedGain-Tracking", " kp=10.0"),
             ("VariableGain-Tracking", ""))]
    measured = [record(arm, s, 200 + s, 180 + s) for arm in arms for s in range(3)]
    pairs = [line for line in verdicts(tmp_path, measured, 0.1) if "P(a smaller drop) =" in line]
    assert len(pairs) == 2
    for line in pairs:
        assert line.count("-Tracking-") in (0, 2), line


def test_one_trial_a_side_gives_no_verdict(tmp_path):
    """A bootstrap over one trial has no spread: its "[1.00, 1.00]" must not become a "yes"."""
    with_, without = "sac KukaCircleHeight-VariableGain-v0 actuator=randomized", "sac KukaCircleHeight-VariableGain-v0"
    (row,) = [line for line in verdicts(tmp_path, [record(with_, 0, 300, 290), record(without, 0, 400, 100)], 0.2)
              if line.startswith("| sac")]
    assert row.count("not read") == 4 and "yes" not in row
    (row,) = [line for line in verdicts(tmp_path, [record(with_, s, 300 + s, 290 + s) for s in range(3)]
                                        + [record(without, s, 400 + s, 100 + s) for s in range(3)], 0.2)
              if line.startswith("| sac")]
    assert row.endswith("| 1.00 [1.00, 1.00] | yes | 1.00 [1.00, 1.00] | yes |")
