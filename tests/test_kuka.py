"""The KUKA circle task: gravity compensation, force sensing, table uncertainty, reward terms."""

import re

import gymnasium as gym
import numpy as np
import pybullet as p
import pytest
from conftest import rollout

from sb3_vic.envs import KukaCircleEnv
from sb3_vic.envs.kuka_circle import HOME, KUKA_DAMPING, LWR_JOINT_LIMITS
from sb3_vic.registration import id_defaults
from sb3_vic.scripted import DOWN, run_episode

DT = 0.02  # s, the arm's env step (500 Hz physics, decimation 10)


def solved(infos):
    """Whether an episode meets the arm's solved criteria."""
    return KukaCircleEnv.solved(KukaCircleEnv.episode_metrics(infos, DT))


def contact_pay(env, infos, per_step):
    """``per_step`` times the env steps of ``infos`` in which the tool touched the table."""
    assert env.dt == DT
    return per_step * sum(info["in_contact"] for info in infos)

KUKA_IDS = [i for i in __import__("sb3_vic").registered_ids() if "Kuka" in i]


def set_joints(env, q):
    for joint, value in zip(env.joint_ids, q):
        p.resetJointState(env.robot, joint, value, 0.0, physicsClientId=env._client)


def configuration_at(env, tip):
    """Joint positions putting the tool tip at ``tip`` (m), pointing down (by IK)."""
    set_joints(env, HOME)
    for _ in range(5):
        q = p.calculateInverseKinematics(env.robot, env.tool_link, (tip + [0, 0, env.tip_below_frame]).tolist(), DOWN,
                                         restPoses=HOME.tolist(), maxNumIterations=200,
                                         physicsClientId=env._client)
        set_joints(env, q)
    return np.array(q)


def press(env, force, seconds=1.0):
    """Hold the tool on the table surface and push it down with ``force`` (N) through J^T F."""
    cx, cy, radius = env.circle
    q_surface = configuration_at(env, np.array([cx + radius, cy, env.table_height + 0.001]))
    kp = np.full(7, 20.0)
    info = None
    for _ in range(int(seconds / env.dt)):
        q = env.joint_state()[0]
        jacobian, _ = p.calculateJacobian(env.robot, env.tool_link, [0, 0, env.tip_below_frame], q.tolist(), [0.0] * 7,
                                          [0.0] * 7, physicsClientId=env._client)
        tau_ff = np.array(jacobian).T @ np.array([0.0, 0.0, -force])
        info = env.step({"q_des": q_surface, "kp": kp, "kd": np.array(KUKA_DAMPING) * np.sqrt(kp), "tau_ff": tau_ff})[4]
    return info


def test_gravity_compensation_holds_a_pose_with_zero_torque():
    env = gym.make("sb3_vic/KukaCircle-Torque-v0")
    env.reset(seed=0)
    robot = env.unwrapped
    set_joints(robot, HOME + np.array([0.3, -0.3, 0.2, 0.2, 0.2, -0.2, 0.2]))  # clear of the table
    q0 = robot.joint_state()[0]
    for _ in range(int(1.0 / robot.dt)):
        info = env.step(np.zeros(7))[4]
        assert not info["in_contact"] and not info["link_contact"]
    assert abs(info["tau"][1]) > 10.0  # the feedforward term carries the arm at the shoulder (Nm)
    assert np.max(np.abs(robot.joint_state()[0] - q0)) < 1e-3  # rad of drift over 1 s


@pytest.mark.parametrize("force", [5.0, 15.0])
def test_measured_normal_force_matches_the_applied_force(force):
    env = KukaCircleEnv()
    env.reset(seed=0)
    info = press(env, force)
    assert info["in_contact"] and not info["link_contact"]
    assert info["ee_force"] == pytest.approx(force, rel=0.10)


def test_table_stiffness_sets_penetration():
    """pybullet applies the table's stiffness k (N/m) at each contact point: F_i = k * depth_i."""
    depth = {}
    for k in (100.0, 400.0):
        env = KukaCircleEnv(stiffness_range=(k, k))
        env.reset(seed=0)
        info = press(env, 10.0, seconds=2.0)
        assert info["table_stiffness"] == k
        points = p.getContactPoints(env.robot, env._table, physicsClientId=env._client)
        for point in points:
            assert point[9] == pytest.approx(-k * point[8], rel=0.1)  # normal force = k * penetration
        assert sum(point[9] for point in points) == pytest.approx(info["ee_force"])
        depth[k] = env.table_height - info["ee_position"][2]
    assert depth[100.0] == pytest.approx(4.0 * depth[400.0], rel=0.3)  # a 4x softer table, ~4x deeper
    rigid = KukaCircleEnv()
    rigid.reset(seed=0)
    assert rigid.table_height - press(rigid, 10.0)["ee_position"][2] < 0.002


def test_sphere_tool_touches_at_one_point_so_the_table_is_as_stiff_as_set():
    """With ``tool="sphere"`` the force is k times the tip's depth, down to the softest table of the
    stiffness range, and the flange stays off the table; the scripted controller still solves."""
    for k in (50.0, 400.0):
        env = KukaCircleEnv(stiffness_range=(k, k), tool="sphere")
        env.reset(seed=0)
        info = press(env, 5.0, seconds=2.0)
        points = p.getContactPoints(env.robot, env._table, physicsClientId=env._client)
        assert len(points) == 1 and points[0][3] == env.tool_link and not info["link_contact"]
        assert info["ee_force"] == pytest.approx(-k * info["tip_height"], rel=0.05)
    _, infos = run_episode("sb3_vic/KukaCircleHeight-VariableGain-v0", seed=0, env_kwargs={"tool": "sphere"})
    assert KukaCircleEnv.solved(KukaCircleEnv.episode_metrics(infos, env.dt))
    with pytest.raises(ValueError, match="tool must be one of 'flange', 'sphere', got 'pen'"):
        KukaCircleEnv(tool="pen")


@pytest.mark.parametrize("kind, key, low, high", [
    ("table_height_range", "table_height", 0.8, 1.0),
    ("friction_range", "table_friction", 0.0, 1.0),
    ("stiffness_range", "table_stiffness", 50.0, 500.0),
])
def test_each_randomisation_stays_in_range_and_varies_across_resets(kind, key, low, high):
    env = KukaCircleEnv(**{kind: (low, high)})
    values = []
    for seed in range(12):
        _, info = env.reset(seed=seed)
        values.append(info[key])
        step_info = env.step({"q_des": np.zeros(7), "kp": np.zeros(7), "kd": np.zeros(7), "tau_ff": np.zeros(7)})[4]
        assert step_info[key] == info[key]
        nominal = {"table_height": 0.9, "table_friction": 0.5, "table_stiffness": np.inf}
        assert all(info[k] == v for k, v in nominal.items() if k != key)  # one kind at a time
    assert all(low <= v <= high for v in values) and len(set(values)) == len(values)
    assert KukaCircleEnv().reset(seed=0)[1][key] == {"table_height": 0.9, "table_friction": 0.5,
                                                     "table_stiffness": np.inf}[key]


def test_initial_configuration_is_random_and_clear_of_the_table():
    env = KukaCircleEnv(table_height_range=(0.8, 1.0))
    starts = []
    for seed in range(10):
        obs, info = env.reset(seed=seed)
        starts.append(obs[:7])
        assert not info["in_contact"] and not info["link_contact"]
        assert info["ee_position"][2] > info["table_height"] + 0.03
        assert np.all(np.abs(obs[:7]) <= LWR_JOINT_LIMITS)
    assert np.min(np.std(starts, axis=0)) > 0.05


def test_reward_zero_points():
    env = KukaCircleEnv()
    env.reset(seed=0)
    cx, cy, radius = env.circle
    configuration_at(env, np.array([cx, cy + radius, env.table_height]))
    env._read_state()
    terms = env._reward_terms()
    assert terms["distance"] == pytest.approx(0.0, abs=0.01)  # on the circle (to IK accuracy)
    assert terms["orientation"] == pytest.approx(0.0, abs=1e-3)  # pointing down
    assert terms["velocity"] == pytest.approx(-env.angular_velocity * radius, rel=1e-3)  # at rest, should move
    assert terms["force"] == -1.0 and terms["contact"] == 0.0  # no contact yet: the whole force error
    env._force = env.target_force
    terms = env._reward_terms()
    assert terms["force"] == 0.0 and terms["contact"] == 1.0
    configuration_at(env, np.array([cx, cy + radius, env.table_height + 0.05]))
    env._read_state()
    assert env._reward_terms()["distance"] == pytest.approx(-10.0 * 0.05, rel=0.05)


def test_kernel_reward_is_bounded_and_peaks_at_each_ideal():
    env = KukaCircleEnv(reward="kernel")
    env.reset(seed=0)
    cx, cy, radius = env.circle
    configuration_at(env, np.array([cx, cy + radius, env.table_height]))
    env._read_state()
    terms = env._reward_terms()
    assert terms["distance"] == pytest.approx(1.0, abs=0.01)  # on the circle
    assert terms["velocity"] == pytest.approx(np.exp(-2.0), rel=1e-3)  # at rest: the whole desired speed missing
    assert terms["contact"] == 0.0 and terms["force"] == 0.0  # no contact, no force reward
    for force, expected in ((5.0, 0.5), (2.5, 0.5 * np.exp(-1.0)), (10.0, 0.5 * np.exp(-0.2))):
        env._force = force  # half the target costs more than twice it: 2 below, 0.2 above
        assert env._reward_terms()["force"] == pytest.approx(expected) and env._reward_terms()["contact"] == 0.5
    configuration_at(env, np.array([cx, cy + radius, env.table_height + 0.02]))
    env._read_state()
    assert env._reward_terms()["distance"] == pytest.approx(np.exp(-1.0), rel=0.05)  # 2 cm: the kernel's scale
    with pytest.raises(ValueError, match="reward must be one of 'linear', 'kernel', 'tuned', got 'exp'"):
        KukaCircleEnv(reward="exp")
    with pytest.raises(ValueError, match="needs a nonzero angular_velocity"):
        KukaCircleEnv(reward="kernel", angular_velocity=0.0)
    with pytest.raises(ValueError, match="distance_weight must be a finite number >= 0"):
        KukaCircleEnv(reward="kernel", distance_weight=-1.0)


def test_velocity_in_contact_pays_the_velocity_term_only_on_the_table():
    env = KukaCircleEnv(reward="kernel", velocity_in_contact=True, velocity_weight=3.0)
    env.reset(seed=0)
    cx, cy, radius = env.circle
    configuration_at(env, np.array([cx, cy + radius, env.table_height + 0.02]))
    env._read_state()
    assert env._force == 0.0 and env._reward_terms()["velocity"] == 0.0  # in the air: nothing
    env._force = 5.0
    assert env._reward_terms()["velocity"] == pytest.approx(3.0 * np.exp(-2.0), rel=1e-3)  # on the table, at rest
    with pytest.raises(ValueError, match="velocity_in_contact needs reward='kernel'"):
        KukaCircleEnv(velocity_in_contact=True)


def test_progress_term_pays_the_pace_on_the_table_with_the_same_slope_from_standing_still():
    env = KukaCircleEnv(reward="kernel", progress_weight=2.0)
    env.reset(seed=0)
    cx, cy, radius = env.circle
    configuration_at(env, np.array([cx, cy + radius, env.table_height]))
    env._read_state()
    assert env._force == 0.0 and env._reward_terms()["progress"] == 0.0  # in the air: nothing
    env._force = 5.0
    v_des = np.array(env._circle_velocity)
    for pace, expected in ((0.0, 0.0), (0.5, 1.0), (1.0, 2.0), (3.0, 2.0), (-0.5, -1.0)):
        env._tip_velocity = tuple(pace * v_des)  # linear in the pace up to it, the wrong way round costs
        assert env._reward_terms()["progress"] == pytest.approx(expected)
    env._tip_velocity = (0.0, 0.0, 1.0)  # off the tangent: no progress
    assert env._reward_terms()["progress"] == pytest.approx(0.0, abs=1e-9)
    env = KukaCircleEnv(reward="kernel")
    env.reset(seed=0)
    assert "progress" not in env._reward_terms()  # left out at weight 0
    with pytest.raises(ValueError, match="progress_weight must be a finite number >= 0"):
        KukaCircleEnv(progress_weight=-1.0)
    with pytest.raises(ValueError, match="progress_weight pays the speed as a fraction of the commanded pace"):
        KukaCircleEnv(progress_weight=1.0, angular_velocity=0.0)


def test_the_ids_pose_the_tuned_reward_and_the_sphere_and_it_ranks_scripted_over_hovering_and_random():
    """``"tuned"`` is the kernel shape paid in contact (docs/ARM_TASK.md, section 11), the tool the sphere
    (section 10); a constructed env keeps the constructor's linear shape and flange, and one kwarg gives
    an id either back."""
    env = gym.make("sb3_vic/KukaCircleHeight-VariableGain-v0").unwrapped
    assert env.reward == "tuned" and env.velocity_in_contact and env.force_sharpness_above == 2.0
    assert env.tool == "sphere" and KukaCircleEnv().tool == "flange"
    assert gym.make("sb3_vic/KukaCircleHeight-VariableGain-v0", tool="flange").unwrapped.tool == "flange"
    # the weights the task documents ("... the weights distance 3, velocity 3, ...": its docstring, a second source)
    from sb3_vic.envs.circle_task import ArmCircleEnv

    documented = re.search(r"the weights (distance.*?progress \d+)", " ".join(ArmCircleEnv.__doc__.split())).group(1)
    for term, weight in re.findall(r"(\w+) (\d+)", documented):
        assert env.weights[term] == float(weight), term
    assert KukaCircleEnv().reward == "linear"
    linear = gym.make("sb3_vic/KukaCircleHeight-VariableGain-v0", reward="linear").unwrapped
    assert not linear.velocity_in_contact and linear.weights["progress"] == 0.0
    scripted, infos = run_episode("sb3_vic/KukaCircleHeight-VariableGain-v0", seed=0)
    hovering, hovering_infos = run_episode("sb3_vic/KukaCircleHeight-VariableGain-v0", seed=0, hover_height=0.05)
    _, random_rewards, random_infos = rollout(gym.make("sb3_vic/KukaCircleHeight-VariableGain-v0"),
                                              np.random.default_rng(0).uniform(-1, 1, (250, 14)))
    assert solved(infos) and not solved(hovering_infos) and not solved(random_infos)
    # in contact the tuned shape pays at least its contact bonus (w / 2 a step), which hovering never earns
    assert scripted > hovering + contact_pay(env, infos, env.weights["contact"] / 2)
    assert scripted > random_rewards.sum() + contact_pay(env, infos, env.weights["contact"] / 2)


def test_force_sharpness_above_prices_pressing_too_hard():
    env = KukaCircleEnv(reward="kernel", force_sharpness_above=2.0)
    env.reset(seed=0)
    env._read_state()
    env._force = 10.0  # twice the target: as costly as half of it once the sharpness is the same
    assert env._reward_terms()["force"] == pytest.approx(0.5 * np.exp(-2.0))
    with pytest.raises(ValueError, match="force_sharpness_above must be a finite number >= 0"):
        KukaCircleEnv(reward="kernel", force_sharpness_above=-1.0)
    with pytest.raises(ValueError, match="force_sharpness_above shapes the kernel reward's force term"):
        KukaCircleEnv(force_sharpness_above=2.0)  # the linear shape has no sharpness to set


def test_circle_progress_counts_the_commanded_turns_and_is_part_of_solved():
    scripted, infos = run_episode("sb3_vic/KukaCircleHeight-VariableGain-v0", seed=0)
    metrics = KukaCircleEnv.episode_metrics(infos, 0.02)
    assert 0.25 <= metrics["circle_progress"] <= 1.0 and KukaCircleEnv.solved(metrics)
    still = [{**info, "circle_angle": 0.3} for info in infos]  # the tool pressed on one point of the circle
    assert KukaCircleEnv.episode_metrics(still, 0.02)["circle_progress"] == 0.0
    assert not KukaCircleEnv.solved(KukaCircleEnv.episode_metrics(still, 0.02))
    quarter = [{"circle_angle": np.angle(np.exp(1j * (3.0 - np.pi / 2 * 0.02 * k))), "angular_velocity": np.pi / 2}
               for k in range(101)]  # clockwise at the commanded speed, across the +-pi seam
    assert KukaCircleEnv.circle_progress(quarter, 0.02) == pytest.approx(-1.0)


def test_tip_height_and_tool_tilt_explain_the_circle_error():
    env = KukaCircleEnv()
    env.reset(seed=0)
    cx, cy, radius = env.circle
    configuration_at(env, np.array([cx, cy + radius, env.table_height + 0.03]))
    env._read_state()
    info = env._step_info()
    assert info["tip_height"] == pytest.approx(0.03, abs=0.005)  # on the circle, 3 cm up: all of the error
    assert info["circle_error"] == pytest.approx(info["tip_height"], abs=0.005)
    assert info["tool_tilt"] == pytest.approx(0.0, abs=3.0)  # configuration_at points the tool down
    q = configuration_at(env, np.array([cx, cy + radius, env.table_height + 0.03]))
    q[5] += 0.3  # a6, the wrist's pitch: tilts the tool by about 0.3 rad
    set_joints(env, q)
    env._read_state()
    tilted = env._step_info()
    assert 12.0 < tilted["tool_tilt"] < 22.0  # 0.3 rad is 17 degrees
    cos_tilt = np.cos(np.radians(tilted["tool_tilt"]))
    assert env._reward_terms()["orientation"] == pytest.approx(-(1.0 - cos_tilt))  # the angle the term prices
    metrics = KukaCircleEnv.episode_metrics([info] * 50 + [tilted] * 50, 0.02)  # the first second left out
    assert metrics["tool_tilt"] == pytest.approx(tilted["tool_tilt"])
    assert metrics["tip_height"] == pytest.approx(tilted["tip_height"])


def test_circle_error_counts_the_height_above_a_soft_table_but_not_the_depth_into_it():
    """5 N sinks a 50 N/m table 10 cm: pressed on the circle, the tip is on it; 3 cm beside it, 3 cm off."""
    point = [0.65, 0.0, 0.9]
    assert KukaCircleEnv.circle_error([0.65, 0.0, 0.8], point) == 0.0
    assert KukaCircleEnv.circle_error([0.68, 0.0, 0.8], point) == pytest.approx(0.03)
    assert KukaCircleEnv.circle_error([0.68, 0.0, 0.94], point) == pytest.approx(0.05)
    env = KukaCircleEnv(stiffness_range=(50.0, 50.0), tool="sphere")
    env.reset(seed=0)
    info = press(env, 5.0, seconds=2.0)
    assert info["tip_height"] < -0.05 and info["circle_error"] < 0.01
    assert env._reward_terms()["distance"] == pytest.approx(-env.weights["distance"] * info["circle_error"])


def test_reward_signs_and_scripted_beats_random_and_hovering():
    linear = {"reward": "linear"}
    scripted, infos = run_episode("sb3_vic/KukaCircleHeight-VariableGain-v0", seed=0, env_kwargs=linear)
    hovering, _ = run_episode("sb3_vic/KukaCircleHeight-VariableGain-v0", seed=0, env_kwargs=linear, hover_height=0.05)
    random_env = gym.make("sb3_vic/KukaCircleHeight-VariableGain-v0", **linear)
    _, random_rewards, random_infos = rollout(random_env, np.random.default_rng(0).uniform(-1, 1, (250, 14)))
    for info in infos + random_infos:
        t = info["reward_terms"]
        assert t["contact"] >= 0 and all(t[k] <= 0 for k in t if k != "contact")
    assert solved(infos) and not solved(random_infos)
    # hovering forgoes the linear shape's contact bonus in every step the scripted tool touches the table
    env = random_env.unwrapped
    assert scripted > hovering + contact_pay(env, infos, env.weights["contact"])
    assert scripted > random_rewards.sum() + contact_pay(env, infos, env.weights["contact"])


def test_other_link_contact_penalty_fires():
    env = KukaCircleEnv()
    env.reset(seed=0)
    q = HOME.copy()
    q[1] += 0.3  # lean into the table: the forearm and wrist go through it
    set_joints(env, q)
    info = env.step({"q_des": q, "kp": np.full(7, 100.0), "kd": np.array(KUKA_DAMPING) * 10.0,
                     "tau_ff": np.zeros(7)})[4]
    assert info["link_contact"] and info["reward_terms"]["link_contact"] == -5.0
    env.reset(seed=0)
    info = press(env, 5.0, seconds=0.2)  # the tool alone on the table: no penalty
    assert info["in_contact"] and not info["link_contact"] and info["reward_terms"]["link_contact"] == 0.0


def test_observation_and_circle_presets():
    env = KukaCircleEnv(circle=3)
    obs, _ = env.reset(seed=0)
    info = env.step({"q_des": np.zeros(7), "kp": np.zeros(7), "kd": np.zeros(7), "tau_ff": np.zeros(7)})[4]
    obs = env._observe()
    q, dq = env.joint_state()
    np.testing.assert_allclose(obs, np.concatenate([q, dq, [info["ee_force"]]]).astype(np.float32))
    assert len({KukaCircleEnv(circle=c).circle for c in range(6)}) == 6
    with pytest.raises(ValueError, match="circle must be one of 0-5"):
        KukaCircleEnv(circle=6)
    with pytest.raises(ValueError, match="at most one"):
        KukaCircleEnv(table_height_range=(0.8, 1.0), friction_range=(0.0, 1.0))


@pytest.mark.parametrize("env_id", KUKA_IDS)
def test_kuka_ids_pass_check_env(env_id):
    from stable_baselines3.common.env_checker import check_env
    env = gym.make(env_id)
    assert env.observation_space.shape == (15,)
    check_env(env, warn=True)


def test_table_heights_out_of_reach_are_refused_and_the_edges_start_over_the_table():
    """Above 1.1 m most random starts missed the table band; the last draw was kept, silently."""
    with pytest.raises(ValueError, match=r"table_height_range must be a finite pair with 0.5 <= low <= high <= 1.1"):
        KukaCircleEnv(table_height_range=(0.8, 1.2))
    with pytest.raises(ValueError, match=r"table_height_range must be a finite pair with 0.5 <= low <= high <= 1.0"):
        KukaCircleEnv(table_height_range=(0.8, 1.05), tool="sphere")
    for tool, height in (("flange", 0.5), ("flange", 1.1), ("sphere", 1.0)):  # where the fewest draws are accepted
        env = KukaCircleEnv(table_height_range=(height, height), tool=tool)
        for seed in range(40):
            env.reset(seed=seed)
            assert 0.03 < env.tool_pose()[0][2] - height < 0.25, (tool, height, seed)
        env.close()


@pytest.mark.parametrize("task, labels, attribute", [
    ("KukaCircleHeight", ["table 0.80 m", "table 0.85 m", "table 0.90 m", "table 0.95 m", "table 1.00 m"],
     "table_height"),
    ("KukaCircleFriction", ["friction 0.00", "friction 0.25", "friction 0.50", "friction 0.75", "friction 1.00"],
     "table_friction"),
    ("KukaCircleStiffness", ["stiffness 50 N/m", "stiffness 162 N/m", "stiffness 275 N/m", "stiffness 388 N/m",
                             "stiffness 500 N/m"], "table_stiffness"),
    ("KukaCircle", ["table 0.80 m", "table 0.85 m", "table 0.90 m", "table 0.95 m", "table 1.00 m"],
     "table_height"),
])
def test_robustness_spans_each_tasks_own_uncertainty_and_builds_with_the_ids_kwargs(task, labels, attribute):
    """A friction policy is tested across frictions, not table heights (which its id's friction range refuses)."""
    id_ = f"sb3_vic/{task}-VariableGain-v0"
    conditions = KukaCircleEnv.robustness(id_defaults(id_))
    assert list(conditions) == labels
    for overrides in conditions.values():
        env = gym.make(id_, **{**id_defaults(id_), **overrides})  # as a saved run's kwargs rebuild it
        env.reset(seed=0)
        (value, _), = overrides.values()
        assert getattr(env.unwrapped, attribute) == pytest.approx(value)
        env.close()


@pytest.mark.parametrize("env, message", [
    ("mymodle:sb3_vic/MyArm-VariableGain-v0", "cannot import 'mymodle': ModuleNotFoundError"),
    ("sb3_vic/KukaCircle-VariableGai-v0", "unknown env id 'sb3_vic/KukaCircle-VariableGai-v0'; close matches"),
])
def test_scripted_refuses_a_bad_env_in_one_line(env, message, capsys):
    """A misspelled module printed gymnasium's 27-line traceback; every other CLI gives one line."""
    from sb3_vic.scripted import main as scripted

    with pytest.raises(SystemExit) as stop:
        scripted(["--env", env, "--episodes", "1"])
    assert str(stop.value).startswith("sb3_vic.scripted: error: ") and message in str(stop.value)
    assert "\n" not in str(stop.value) and "Traceback" not in capsys.readouterr().err
