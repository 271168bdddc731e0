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


def test_variable_gain_rollouts_have_the_same_bits_with_and_without_numpys_simd_kernels():
    """NumPy's AVX-512 kernels round ``**``, ``exp`` and ``log`` differently from the C library, which once made
    one seed train differently on two machines of one kind; the envs use the C library's, so turning off every
    NumPy kernel beyond its baseline changes no bit of a variable-gain rollout, on the arm or the hopper."""
    import os
    import subprocess
    import sys

    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__  # the kernels NumPy picks by CPU

    if not any(__cpu_features__.get(feature) for feature in __cpu_dispatch__):
        pytest.skip("this CPU runs only NumPy's baseline kernels: nothing to turn off")
    script = ("import json, sys; sys.path.insert(0, 'benchmarks'); from arm_reference import rollout; print(json.dumps("
              "[rollout(i) for i in ('sb3_vic/KukaCircleHeight-VariableGain-v0', 'sb3_vic/Hopper-VariableGain-v0')]))")
    runs = [subprocess.run([sys.executable, "-c", script], cwd=Path(__file__).parents[1], env={**os.environ, **extra},
                           capture_output=True, text=True, check=True).stdout
            for extra in ({}, {"NPY_DISABLE_CPU_FEATURES": " ".join(__cpu_dispatch__)})]
    assert runs[0] == runs[1]


def test_the_scripted_returns_are_bit_for_bit_those_recorded_before_the_generic_arm_task():
    from sb3_vic.scripted import run_episode

    for seed, recorded in REFERENCE["scripted_returns"].items():
        assert run_episode("sb3_vic/KukaCircleHeight-VariableGain-v0", int(seed))[0] == recorded


def test_the_panda_has_frankas_limits_fixed_fingers_and_every_id():
    import gymnasium as gym
    import pybullet as p

    import sb3_vic
    from sb3_vic.envs import PandaCircleEnv
    from sb3_vic.envs.panda_circle import PANDA_JOINT_LIMITS, PANDA_TORQUE_LIMITS

    env = PandaCircleEnv(tool="sphere")
    np.testing.assert_array_equal(env.q_low, PANDA_JOINT_LIMITS[0])
    np.testing.assert_array_equal(env.tau_max, PANDA_TORQUE_LIMITS)
    types = {p.getJointInfo(env.robot, j, physicsClientId=env._client)[1].decode():
             p.getJointInfo(env.robot, j, physicsClientId=env._client)[2]
             for j in range(p.getNumJoints(env.robot, physicsClientId=env._client))}
    assert types["panda_finger_joint1"] == types["panda_finger_joint2"] == p.JOINT_FIXED
    assert len(env.joint_ids) == 7 and env.observation_space.shape == (15,)
    env.close()
    ids = [i for i in sb3_vic.registered_ids() if "Panda" in i]
    for task in ("PandaCircle", "PandaCircleHeight", "PandaCircleFriction", "PandaCircleStiffness"):
        for control in ("Torque", "FixedGain", "VariableGain", "CartesianFixedGain", "CartesianVariableGain"):
            assert f"sb3_vic/{task}-{control}-v0" in ids
    with pytest.raises(ValueError, match="the Franka Panda has no flat flange tool"):
        gym.make("sb3_vic/PandaCircle-FixedGain-v0", tool="flange")


def test_the_scripted_reference_solves_the_panda_through_the_cartesian_command():
    from sb3_vic.envs import PandaCircleEnv
    from sb3_vic.scripted import run_episode

    _, infos = run_episode("sb3_vic/PandaCircleHeight-CartesianVariableGain-v0", seed=0)
    assert PandaCircleEnv.solved(PandaCircleEnv.episode_metrics(infos, 0.02))


def test_an_arm_with_a_bad_urdf_link_joint_count_or_reach_is_refused_in_one_line(tmp_path):
    from sb3_vic.envs.kuka_circle import KUKA_LWR

    def refused(message, **changes):
        from dataclasses import replace

        with pytest.raises(ValueError, match=message) as error:
            replace(KUKA_LWR, **changes)
        assert "\n" not in str(error.value)

    refused("cannot read the URDF .*nowhere.urdf", urdf=str(tmp_path / "nowhere.urdf"))
    (tmp_path / "broken.urdf").write_text("<robot><link name='a'>")
    refused("cannot read the URDF .*broken.urdf", urdf=str(tmp_path / "broken.urdf"))
    refused(r"the end effector 'hand' is not a link of .*; its links are \['lbr_iiwa_link_0'", end_effector="hand")
    refused("joint_gains has 3 entries, but .* has 7 actuated joints", joint_gains=(1.0, 2.0, 3.0))
    refused(r"fixed_joints \['finger'\] are not movable joints", fixed_joints=("finger",))
    refused(r"the circle at \(2.5, 0.0\) m, radius 0.1 m, lies .* beyond the arm's .* reach",
            circles=((2.5, 0.0, 0.1),))


def test_an_arm_task_without_its_arm_is_refused_with_set_arm():
    """The old message listed joint_names, damping_ratio, ... and never said which attribute gives them."""
    from sb3_vic.envs.circle_task import ArmCircleEnv
    from sb3_vic.registration import register_robot

    class NoArm(ArmCircleEnv):
        pass

    with pytest.raises(ValueError, match=r"^NoArm cannot be registered as a robot: it lacks arm \(set arm = "
                                         r"Arm\(urdf=\.\.\., end_effector=\.\.\., \.\.\.\) on the class"):
        register_robot("NoArm", NoArm)


def test_a_new_arm_trains_with_the_arms_learner_backend_and_entry():
    """A new arm on the circle task takes SAC on SBX and the KUKA's entry, as docs/training.md says, not the
    hopper's TD3 on SB3 and its 100k-step default entry."""
    from dataclasses import replace

    from sb3_vic.algos import default_algo, default_backend
    from sb3_vic.envs.circle_task import ArmCircleEnv
    from sb3_vic.envs.kuka_circle import KUKA_LWR
    from sb3_vic.registration import register_robot, unregister_robot
    from sb3_vic.training import run_config

    class OtherKuka(ArmCircleEnv):
        arm = replace(KUKA_LWR, name="other kuka")

    ids = register_robot("OtherKukaCircle", OtherKuka, check=False)
    try:
        assert default_algo(ids[2])[0] == "sac"
        assert default_backend(ids[2])[0] == "sbx"
        config = run_config("sac", ids[2], seed=0, backend="sbx")
        assert config["hyperparams"]["n_timesteps"] == 300000
        assert config["hyperparams_source"].startswith("sac.yml's default-arm entry")
    finally:
        unregister_robot("OtherKukaCircle")
