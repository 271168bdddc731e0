"""The task-space family: the law against its definition, the Cartesian wrappers and their refusals."""

import math

import gymnasium as gym
import numpy as np
import pybullet as p
import pytest

import sb3_vic  # noqa: F401 (registers the ids)
from sb3_vic.envs import HopperEnv, KukaCircleEnv
from sb3_vic.envs.hopper import SEGMENT_LENGTH, STRETCHED_HEIGHT
from sb3_vic.envs.task_space import quaternion_of, rotation_vector
from sb3_vic.wrappers import CartesianFixedGain, CartesianVariableGain, TrajectoryTrackingReward


def set_joint_state(env, q, dq):
    for joint, qi, dqi in zip(env.joint_ids, q, dq):
        p.resetJointState(env.robot, joint, qi, dqi, physicsClientId=env._client)


def hand_leg(q):
    """The foot relative to the hip and its Jacobian, written out for the 2-link leg (both joints about y)."""
    (q1, q2), length = q, SEGMENT_LENGTH
    x = [-length * (math.sin(q1) + math.sin(q1 + q2)), -length * (math.cos(q1) + math.cos(q1 + q2))]
    jacobian = length * np.array([[-math.cos(q1) - math.cos(q1 + q2), -math.cos(q1 + q2)],
                                  [math.sin(q1) + math.sin(q1 + q2), math.sin(q1 + q2)]])
    return np.array(x), jacobian


@pytest.mark.parametrize("q", [(0.6, -1.2), (0.3, -0.5), (-0.4, -2.0), (0.2, 0.0)])
def test_the_legs_task_point_and_jacobian_are_the_hand_written_ones(q):
    env = HopperEnv(randomize_ground=False)
    env.reset(seed=0)
    set_joint_state(env, q, (0.0, 0.0))
    x, jacobian = env._task_kinematics(list(q))
    x_hand, jacobian_hand = hand_leg(q)
    np.testing.assert_allclose(x, x_hand, atol=1e-7)
    np.testing.assert_allclose(jacobian, jacobian_hand, atol=1e-9)
    env.close()


def test_the_legs_plain_law_is_the_transposed_jacobian_times_the_force():
    env = CartesianFixedGain(HopperEnv(decimation=1, randomize_ground=False, max_joint_velocity=None),
                             kx=(40.0, 60.0), damping=(0.3, 0.4), target_map="nominal", target_span=0.05)
    robot = env.unwrapped
    env.reset(seed=0)
    q, dq = (0.5, -1.0), (1.0, -2.0)
    set_joint_state(robot, q, dq)
    robot._read_state()
    action = np.array([0.4, -0.6])
    info = env.step(action)[4]
    x, jacobian = hand_leg(q)
    x_des = env.x_nominal + action * 0.05
    force = np.array([40.0, 60.0]) * (x_des - x) - np.array([0.3, 0.4]) * np.sqrt([40.0, 60.0]) * (jacobian @ dq)
    np.testing.assert_allclose(info["tau"], jacobian.T @ force, rtol=1e-6, atol=1e-9)
    assert np.all(np.abs(info["tau"]) < 2.5)  # within the limit: the law, not the clip, is what was compared
    env.close()


@pytest.mark.parametrize("form", ["plain", "operational"])
def test_the_arms_torque_is_the_laws_definition_on_a_known_configuration(form):
    env = CartesianVariableGain(KukaCircleEnv(decimation=1, tool="sphere"), form=form, target_map="relative",
                                target_span=0.05)
    robot = env.unwrapped
    env.reset(seed=0)
    q = np.array([0.1, 0.7, -0.2, -1.3, 0.1, 1.0, 0.2])
    dq = np.array([0.2, -0.1, 0.3, 0.1, -0.2, 0.4, 0.1])
    set_joint_state(robot, q, dq)
    robot._read_state()
    action = np.array([0.5, -0.3, -0.8, 0.2, -0.4, 0.9])
    x_before = robot.measured_x
    info = env.step(action)[4]
    cid, zeros = robot._client, [0.0] * 7
    linear, angular = p.calculateJacobian(robot.robot, robot.tool_link, robot._task_point, q.tolist(), zeros, zeros,
                                          physicsClientId=cid)
    jacobian = np.array([*linear, *angular])
    kx, dx, x_des = info["kx"], info["dx"], info["x_des"]
    np.testing.assert_allclose(x_des[:3], np.clip(x_before[:3] + action[:3] * 0.05, env.x_low[:3], env.x_high[:3]))
    np.testing.assert_allclose(x_des[3:], 0.0, atol=1e-12)  # the orientation held at the nominal one
    turn = rotation_vector(quaternion_of(-np.asarray(x_before[3:])))  # R_nominal R^T as a rotation vector
    error = np.array([*(x_des[:3] - x_before[:3]), *turn])
    force = kx * error - dx * (jacobian @ dq)
    law = robot.task_law
    posture = law.nullspace_kp * (np.asarray(robot.nominal_posture) - q) - law.nullspace_kd * dq
    if form == "plain":
        pseudo = jacobian.T @ np.linalg.inv(jacobian @ jacobian.T + law.singular_damping ** 2 * np.eye(6))
        expected = jacobian.T @ force + (np.eye(7) - jacobian.T @ pseudo.T) @ posture
    else:
        mass = np.asarray(p.calculateMassMatrix(robot.robot, q.tolist(), physicsClientId=cid))
        task_inertia = np.linalg.inv(jacobian @ np.linalg.inv(mass) @ jacobian.T + law.singular_damping * np.eye(6))
        projector = np.eye(7) - jacobian.T @ task_inertia @ jacobian @ np.linalg.inv(mass)
        expected = jacobian.T @ task_inertia @ force + projector @ posture
    expected += np.asarray(p.calculateInverseDynamics(robot.robot, q.tolist(), zeros, zeros, physicsClientId=cid))
    limited = np.clip(expected, -robot.tau_max, robot.tau_max)
    np.testing.assert_allclose(info["tau"], limited, rtol=1e-6, atol=1e-8)
    env.close()


def test_a_still_target_is_held_under_gravity():
    env = CartesianFixedGain(KukaCircleEnv(tool="sphere", table_height_range=(0.5, 0.5)), target_map="incremental",
                             target_span=0.05)
    robot = env.unwrapped
    env.reset(seed=1)
    set_joint_state(robot, robot.nominal_posture, [0.0] * 7)  # at rest in the nominal posture, 29 cm over the table
    robot._read_state()
    start = robot.measured_x[:3]
    worst = 0.0
    for _ in range(int(round(1.0 / env.unwrapped.dt))):  # 1 s, the target left where it was (a = 0)
        info = env.step(np.zeros(3))[4]
        worst = max(worst, float(np.linalg.norm(info["x"][:3] - start)))
    assert worst < 0.01
    env.close()


def test_a_displaced_target_presses_with_k_times_the_displacement():
    """The plain form's stiffness is N/m: pressing the tool onto the rigid table from 2 cm above it, the
    table pushes back with kz times the target's depth below the tool point."""
    kz = 250.0
    env = CartesianFixedGain(KukaCircleEnv(tool="sphere"), kx=(500.0, 500.0, kz), target_map="nominal",
                             target_span=(0.1, 0.1, 0.15))
    robot = env.unwrapped
    env.reset(seed=0)
    depth = 0.02
    point = np.array([0.6, 0.0, robot.table_height + 0.015 - depth])  # the sphere's centre 2 cm into the table
    action = env.target_action(point)
    for _ in range(75):  # 1.5 s to settle
        info = env.step(action)[4]
    displacement = info["x_des"][2] - info["x"][2]
    assert info["in_contact"] and displacement < 0
    assert info["ee_force"] == pytest.approx(-kz * displacement, rel=0.05)
    env.close()


def test_the_range_map_spans_the_task_workspace_and_ignores_target_span():
    env = CartesianFixedGain(HopperEnv(randomize_ground=False), target_map="range", target_span=0.01)
    low, high = (np.asarray(bound) for bound in HopperEnv.task_workspace)
    np.testing.assert_allclose(env.task_targets(np.array([-1.0, -1.0])), low)
    np.testing.assert_allclose(env.task_targets(np.array([1.0, 1.0])), high)
    np.testing.assert_allclose(env.target_action(env.task_targets(np.array([0.3, -0.7]))), [0.3, -0.7])
    env.close()


def test_the_range_map_needs_a_finite_workspace():
    class UnboundedHopper(HopperEnv):
        task_workspace = ((-0.25, -np.inf), (0.25, -0.08))

    with pytest.raises(ValueError, match="target_map='range' spans the task_workspace.*not finite") as error:
        CartesianFixedGain(UnboundedHopper(randomize_ground=False), target_map="range")
    assert "\n" not in str(error.value)


@pytest.mark.parametrize("control", ["CartesianFixedGain", "CartesianVariableGain"])
def test_the_hoppers_cartesian_ids_crouch_deep_and_push_off_into_the_air(control):
    """The ids' default map reaches the joint ids' deep crouch: a crouch (the foot up at z -0.08 m) and a push to
    the straight knee lifts the base clear of the ground. The first default, a box of +-5.5 cm around the nominal
    foot point, crouched to a base height of 0.23 m only and did not leave the ground (benchmarks/hopper_push.py)."""
    env = gym.make(f"sb3_vic/Hopper-{control}-v0", randomize_ground=False)
    env.reset(seed=0)
    crouch, push = np.zeros(env.action_space.shape), np.zeros(env.action_space.shape)
    crouch[1], push[1] = 1.0, -1.0  # z up to the top of the workspace, then down to the straight knee
    crouch[2:] = push[2:] = 1.0  # the variable gain at its stiffest
    heights = [env.step(crouch)[4]["base_height"] for _ in range(40)]
    assert heights[-1] < 0.15  # a deep crouch: the base under 15 cm over the ground (the old box: 23 cm)
    apex = max(env.step(push)[4]["base_height"] for _ in range(60))
    assert apex > STRETCHED_HEIGHT + 0.04  # in the air: the base 4 cm above the stretched leg's (the old box: -1 cm)
    env.close()


@pytest.mark.parametrize("form", ["plain", "operational"])
def test_the_leg_through_the_straight_knee_stays_finite_and_within_its_limits(form):
    env = gym.make("sb3_vic/Hopper-CartesianVariableGain-v0", form=form)
    robot = env.unwrapped
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    knees, taus = [], []
    for t in range(250):  # push the foot to the bottom of the box (the straight knee) and pull it back, over and over
        down = 1.0 if (t // 15) % 2 == 0 else -1.0
        action = np.array([rng.uniform(-0.2, 0.2), -down, 1.0, 1.0])
        obs, reward, terminated, truncated, info = env.step(action)
        knees.append(info["q"][1])
        taus.append(info["tau"])
        assert np.isfinite(obs).all() and np.isfinite(reward) and not info["diverged"]
        if terminated or truncated:
            env.reset()
    assert min(abs(k) for k in knees) < 0.05  # it passed the singularity
    assert np.all(np.abs(taus) <= robot.tau_max + 1e-9)
    env.close()


def test_info_and_the_tracking_term_follow_the_commanded_axes():
    env = TrajectoryTrackingReward(CartesianFixedGain(KukaCircleEnv(tool="sphere"), target_map="relative",
                                                      target_span=0.05), k=2.0)
    env.reset(seed=0)
    obs, reward, _, _, info = env.step(np.array([0.5, 0.0, -0.5]))
    assert {"x_des", "kx", "dx", "x", "tau"} <= set(info) and "q_des" not in info
    np.testing.assert_array_equal(info["commanded_axes"], [0, 1, 2])
    expected = -2.0 * np.sum((info["x_des"][:3] - info["x"][:3]) ** 2)
    assert info["reward_terms"]["tracking"] == pytest.approx(expected)
    env.close()


def test_pose_axes_command_the_orientation_too():
    env = CartesianFixedGain(KukaCircleEnv(tool="sphere"), axes="pose", target_map="relative",
                             target_span=(0.05, 0.05, 0.05, 0.2, 0.2, 0.2))
    assert env.action_space.shape == (6,)
    env.reset(seed=0)
    for _ in range(25):
        info = env.step(np.array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0]))[4]
    assert info["x"][5] > 0.2  # turned about the vertical, where the position axes alone hold it at 0
    env.close()


class FlatHopper(HopperEnv):
    """A test robot: the hopper with a third task axis, more than its two joints can follow."""

    task_axes = ("x", "y", "z")
    task_axis_sets = {"all": (0, 1, 2)}
    task_workspace = ((-0.3, -0.3, -0.3), (0.3, 0.3, 0.0))


class BrokenJacobianHopper(HopperEnv):
    """A test robot whose Jacobian degenerates (NaN) once the foot is 25 cm below the hip."""

    def _task_kinematics(self, q):
        x, jacobian = super()._task_kinematics(q)
        return x, jacobian * (math.nan if x[1] < -0.25 else 1.0)


def test_a_diverging_law_truncates_with_diverged_and_never_applies_nan():
    env = CartesianFixedGain(BrokenJacobianHopper(randomize_ground=False), target_map="nominal", target_span=0.05)
    env.reset(seed=0)
    info = env.step(np.zeros(2))[4]  # the nominal foot point is 26 cm below the hip
    assert info["diverged"] and np.isfinite(info["tau"]).all()
    env.close()


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"kx": -5.0}, "kx must be finite and > 0"),
    ({"kx": 0.0}, "kx must be finite and > 0"),
    ({"form": "osc"}, "form must be one of 'plain', 'operational'"),
    ({"target_map": "polar"}, "target_map must be one of 'range', 'nominal', 'relative', 'incremental'"),
    ({"target_map": "nominal", "target_span": 0.2}, "leaves HopperEnv's task_workspace"),
    ({"target_map": "relative", "target_span": None}, "needs target_span"),
    ({"axes": "hand"}, "axes must be one of 'foot'"),
    ({"held_kx": -1.0, "target_span": 0.05}, None),  # the hopper holds no axis: held_kx has nothing to set
])
def test_bad_cartesian_kwargs_are_refused_in_one_line(kwargs, message):
    kwargs = {"target_map": "nominal", "target_span": 0.05, **kwargs}
    if message is None:
        CartesianFixedGain(HopperEnv(), **kwargs).close()
        return
    with pytest.raises(ValueError, match=message) as error:
        CartesianFixedGain(HopperEnv(), **kwargs)
    assert "\n" not in str(error.value)


def test_an_inverted_or_bad_stiffness_range_is_refused():
    for kx_range, message in (((500.0, 50.0), "kx_range must have low < high"),
                              ((0.0, 50.0), "kx_range low must be finite and > 0"), (5.0, "kx_range must be a pair")):
        with pytest.raises(ValueError, match=message):
            CartesianVariableGain(HopperEnv(), kx_range=kx_range, target_map="nominal", target_span=0.05)


def test_robots_without_a_task_space_or_with_too_few_joints_are_refused():
    from lever import LeverEnv  # noqa: PLC0415 (a joint-space robot of the tests)

    with pytest.raises(TypeError, match="needs a robot with a task space"):
        CartesianFixedGain(LeverEnv(), target_span=0.05)
    with pytest.raises(ValueError, match="commands 3 task axes, more than FlatHopper's 2 joints"):
        CartesianFixedGain(FlatHopper(), target_span=0.05)


def test_non_finite_task_commands_raise():
    env = CartesianFixedGain(HopperEnv(), target_map="nominal", target_span=0.05)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="non-finite action"):
        env.step(np.array([np.nan, 0.0]))
    with pytest.raises(ValueError, match="task-space command entries must be finite"):
        env.unwrapped.step({"x_des": np.array([0.0, np.inf]), "kx": np.ones(2), "dx": np.ones(2)})
    env.close()


@pytest.mark.parametrize(("env_id", "env_kwargs"), [
    ("KukaCircle-CartesianVariableGain-v0", {"decimation": 1, "target_map": "relative"}),
    ("Hopper-CartesianFixedGain-v0", {"decimation": 1, "form": "operational"}),  # range map, action filter
])
def test_the_exported_command_through_the_stated_law_gives_the_envs_torques(tmp_path, env_id, env_kwargs):
    """The files output the task-space command the env ran (to 1e-5), and that command through the law as
    policy.json states it, with PyBullet's Jacobian, gives the torque the env applied (decimation 1: the
    torque of the one physics step, at the state before it)."""
    import json

    import onnxruntime as ort

    from sb3_vic.evaluation import load_policy
    from sb3_vic.export import export
    from sb3_vic.training import TrainOptions, run_config, train

    config = run_config("td3", env_id, seed=0, env_kwargs=env_kwargs,
                        overrides={"n_timesteps": 300, "learning_starts": 100, "batch_size": 32})
    train(config, tmp_path / "run", TrainOptions(eval_freq=-1, checkpoint_freq=-1, progress_bar=False))
    out = export(tmp_path / "run")
    about = json.loads((out / "policy.json").read_text())
    assert list(about["outputs"])[:3] == ["x_des", "kx", "dx"] and about["form"] == env_kwargs.get("form", "plain")
    session = ort.InferenceSession(str(out / "policy.onnx"))
    model, loaded_id, kwargs, _ = load_policy(tmp_path / "run" / "final_model.zip", None, {})
    env = gym.make(loaded_id, **kwargs)
    robot = env.unwrapped
    obs, _ = env.reset(seed=0)
    action_prev = np.full((1, env.action_space.shape[0]), np.nan)
    cid, body = robot._client, robot.robot
    for _ in range(100):
        q, dq = (np.array(v) for v in robot._joint_lists())
        x = robot.measured_x
        feeds = {"obs": obs[None].astype(np.float32), "x": x[None]}
        if "action_prev" in about["inputs"]:
            feeds["action_prev"] = action_prev
        outputs = session.run(None, feeds)
        x_des, kx, dx = (o[0] for o in outputs[:3])
        if "action_prev" in about["inputs"]:
            action_prev = outputs[3]
        # the stated law, from PyBullet's own Jacobian and mass matrix at this state
        n = robot.n_joints
        zeros = [0.0] * (7 if n == 7 else 3)  # one per degree of freedom: the hopper's slider too
        if n == 7:
            linear, angular = p.calculateJacobian(body, robot.tool_link, robot._task_point, q.tolist(), zeros, zeros,
                                                  physicsClientId=cid)
            jacobian = np.array([*linear, *angular])
            mass = np.asarray(p.calculateMassMatrix(body, q.tolist(), physicsClientId=cid))
            gravity = np.asarray(p.calculateInverseDynamics(body, q.tolist(), zeros, zeros, physicsClientId=cid))
        else:
            linear, _ = p.calculateJacobian(body, robot._foot, (0.0, 0.0, 0.0), [0.0, *q], zeros, zeros,
                                            physicsClientId=cid)
            jacobian = np.array([linear[0][1:], linear[2][1:]])
            mass = np.asarray(p.calculateMassMatrix(body, [0.0, *q], physicsClientId=cid))[1:, 1:]
            gravity = np.zeros(2)
        error = robot._task_error(x_des, x.tolist())
        force = kx * error - dx * (jacobian @ dq)
        posture = (np.asarray(about["nullspace_kp"]) * (np.asarray(about["q_nominal_rad"]) - q)
                   - np.asarray(about["nullspace_kd"]) * dq)
        damping, eye = about["singular_damping"], np.eye(len(force))
        if about["form"] == "plain":
            inverse = jacobian.T @ np.linalg.inv(jacobian @ jacobian.T + damping ** 2 * eye)
            tau = jacobian.T @ force + (np.eye(n) - jacobian.T @ inverse.T) @ posture
        else:
            task_inertia = np.linalg.inv(jacobian @ np.linalg.inv(mass) @ jacobian.T + damping * eye)
            tau = (jacobian.T @ task_inertia @ force
                   + (np.eye(n) - jacobian.T @ task_inertia @ jacobian @ np.linalg.inv(mass)) @ posture)
        tau, limit = tau + gravity, np.asarray(about["tau_max_nm"])
        if about["max_joint_velocity_rad_s"] is not None:  # the torque-speed envelope, when driving
            driving = tau * dq > 0
            speed_share = np.abs(dq) / about["max_joint_velocity_rad_s"]
            limit = np.where(driving, limit * np.maximum(0.0, 1 - speed_share), limit)
        tau = np.clip(tau, -limit, limit)
        action, _ = model.predict(obs, deterministic=True)
        obs, _, terminated, truncated, info = env.step(action)
        for exported, ran in ((x_des, info["x_des"]), (kx, info["kx"]), (dx, info["dx"])):
            np.testing.assert_allclose(exported, ran, rtol=1e-5, atol=1e-7)
        np.testing.assert_allclose(info["tau"], tau, rtol=1e-4, atol=1e-5)
        if terminated or truncated:
            obs, _ = env.reset()
            action_prev = np.full_like(action_prev, np.nan)
    env.close()


@pytest.mark.parametrize("control", ["CartesianVariableGain", "CartesianFixedGain"])
def test_the_scripted_controller_solves_the_arm_task_through_the_cartesian_command(control):
    from sb3_vic.scripted import run_episode

    _, infos = run_episode(f"sb3_vic/KukaCircleHeight-{control}-v0", seed=0)
    assert "kx" in infos[-1]
    assert KukaCircleEnv.solved(KukaCircleEnv.episode_metrics(infos, 0.02))
