"""The circle task on any serial arm: KUKA's ids unchanged bit for bit since the task left the arm."""

import json
from pathlib import Path

import numpy as np
import pytest

REFERENCE = json.loads((Path(__file__).parent / "data" / "kuka_reference.json").read_text())


@pytest.mark.parametrize("env_id", sorted(REFERENCE["rollouts"]))
def test_kuka_rollouts_are_bit_for_bit_those_recorded_before_the_generic_arm_task(env_id):
    """Recorded by ``python benchmarks/arm_reference.py`` at commit a2c9c51, before the circle task was split from the
    KUKA arm. The joint-space and torque ids must match exactly; the Cartesian ones to 1e-9 (their law runs through
    LAPACK, whose kernels may differ between CPUs)."""
    import sys

    sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))
    from arm_reference import rollout

    now, then = rollout(env_id), REFERENCE["rollouts"][env_id]
    if "Cartesian" in env_id:
        for key in then:
            np.testing.assert_allclose(now[key], then[key], rtol=1e-9, atol=1e-12)
    else:
        assert now == then


def test_the_scripted_returns_are_bit_for_bit_those_recorded_before_the_generic_arm_task():
    from sb3_vic.scripted import run_episode

    for seed, recorded in REFERENCE["scripted_returns"].items():
        assert run_episode("sb3_vic/KukaCircleHeight-VariableGain-v0", int(seed))[0] == recorded
