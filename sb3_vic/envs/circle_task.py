"""The circle-and-force task on any serial arm (Bogdanovic et al. 2020, section V).

:class:`ArmCircleEnv` is the task: the table and its uncertainties, the reward, the metrics, the figures and what
"solved" means. The arm is an :class:`~sb3_vic.envs.arms.Arm` (its URDF, end effector, limits, gains and
posture); a robot is the pairing of the two, one small subclass (:class:`~sb3_vic.envs.KukaCircleEnv`,
:class:`~sb3_vic.envs.PandaCircleEnv`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, ClassVar

import numpy as np
import pybullet as p
from gymnasium import spaces

from sb3_vic.commands import is_task_space
from sb3_vic.envs.arms import SPHERE_TOOL_RADIUS, TOOLS, Arm
from sb3_vic.envs.base import ImpedanceEnv
from sb3_vic.envs.checks import nonnegative, ordered_pair
from sb3_vic.envs.task_space import quaternion_conjugate, quaternion_multiply, quaternion_of, rotation_vector

TABLE_HALF_EXTENTS = (0.3, 0.4, 0.15)  # m: 30 cm thick, deeper than a 5 N press sinks a 50 N/m table
DEFAULT_TARGET_FORCE = 5.0  # N
APPROACH_TIME = 1.0  # s: the metrics leave out an episode's first second, in which the tool reaches the table
#: the uncertainty kwargs (at most one per task), with the label of one fixed value for ``robustness``
UNCERTAINTY_LABELS = {"table_height_range": "table {:.2f} m", "friction_range": "friction {:.2f}",
                      "stiffness_range": "stiffness {:.0f} N/m"}
START_DRAWS = 1000  # at most, per reset: all fail with probability < 1e-14 at 0.5 m and at each tool's maximum

#: each reward shape's default weight per term (KukaCircleEnv's docstring); the kwarg naming each term
REWARD_WEIGHTS = {
    "linear": {"distance": 10.0, "velocity": 1.0, "orientation": 1.0, "contact": 1.0, "force": 1.0,
               "link_contact": 5.0, "progress": 0.0},
    "kernel": {"distance": 1.0, "velocity": 1.0, "orientation": 1.0, "contact": 1.0, "force": 1.0,
               "link_contact": 5.0, "progress": 0.0},
    "tuned": {"distance": 3.0, "velocity": 3.0, "orientation": 5.0, "contact": 1.0, "force": 4.0,
              "link_contact": 5.0, "progress": 2.0},
}
KWARG_OF_TERM = {"distance": "distance_weight", "velocity": "velocity_weight", "orientation": "orientation_weight",
                 "contact": "contact_bonus", "force": "force_weight", "link_contact": "link_contact_penalty",
                 "progress": "progress_weight"}
DISTANCE_SCALE = 0.02  # m, of the kernel reward's distance term
AUTHORS_FORCE_SHARPNESS_ABOVE = 0.2  # of the kernel reward's force term above the target (below it: 2)
#: the kernel shapes' defaults of ``velocity_in_contact`` and ``force_sharpness_above``
KERNEL_FLAGS = {"kernel": {"velocity_in_contact": False, "force_sharpness_above": AUTHORS_FORCE_SHARPNESS_ABOVE},
                "tuned": {"velocity_in_contact": True, "force_sharpness_above": 2.0}}


class ArmCircleEnv(ImpedanceEnv):
    """A fixed-base serial arm (:attr:`arm`) whose tool must circle on a table while pressing down.

    Physics runs at 500 Hz with gravity compensated (``calculateInverseDynamics`` at zero
    velocity and acceleration) inside the law under every parametrisation; the command is
    held for ``decimation`` steps (10: a 50 Hz policy). Joint, torque and velocity limits are
    the arm's (:class:`~sb3_vic.envs.arms.Arm`).

    Observation (2 n + 1,) for n joints: the joint positions (rad), the joint velocities (rad/s), and the
    normal force the tool measures from the table (N).

    Reward terms per env step (``info["reward_terms"]``), in one of three shapes (``reward``).
    ``"linear"``, each zero at its ideal:

    - ``distance``: ``-distance_weight * d``, ``d`` the tool tip's distance to the closest
      point of the circle, not counting its depth below the table surface (m, :meth:`circle_error`);
    - ``velocity``: ``-velocity_weight * ||v - v_des||``, ``v_des`` the tangential velocity of
      constant angular velocity ``angular_velocity`` at that point (m/s);
    - ``orientation``: ``-orientation_weight * (1 - cos a)``, ``a`` the tool axis's angle to
      straight down;
    - ``contact``: ``contact_bonus`` while the tool touches the table;
    - ``force``: ``-force_weight * min(|F - F*| / F*, 2)`` on the measured normal force ``F``
      against ``target_force`` ``F*`` (so ``-force_weight`` when out of contact);
    - ``link_contact``: ``-link_contact_penalty`` while any other link touches the table.

    ``"kernel"``, bounded kernels after the authors' environment code (third-party copy), each
    at its weight at the ideal: ``distance`` ``w exp(-d / DISTANCE_SCALE)`` (2 cm, the solved
    criterion's); ``velocity`` ``w exp(-2 ||v - v_des|| / ||v_des||)``, so standing still costs
    the same share of it on any circle; in contact only, ``contact`` ``w / 2`` and ``force``
    ``w / 2 exp(-s |F - F*| / F*)`` with ``s`` 2 below the target and ``force_sharpness_above``
    (the authors' 0.2) above; ``orientation``
    and ``link_contact`` as in ``"linear"``. ``"tuned"``, the registered ids' default: the kernel shape
    with the velocity paid only in contact, ``force_sharpness_above`` 2 and the weights distance 3,
    velocity 3, orientation 5, force 4 and progress 2, with which SAC solves ``KukaCircleHeight`` with
    variable gains at 300k steps in 4 of 4 seeds (docs/ARM_TASK.md, section 11). In any shape,
    ``progress_weight`` > 0 adds ``progress``:
    ``progress_weight * clip(v . v_des / ||v_des||^2, -1, 1)`` while the tool touches the table, the
    tangential speed as a fraction of the commanded pace, so that the reward's slope towards moving is the
    same at standing still as on pace (the kernel's velocity term has 0.14 of it there, docs/ARM_TASK.md,
    section 9); the term is left out of ``info["reward_terms"]`` at weight 0. A weight left at None takes
    its shape's default (``REWARD_WEIGHTS``), and so do ``velocity_in_contact`` and ``force_sharpness_above``
    (``KERNEL_FLAGS``). ``velocity_in_contact`` (kernel shapes only) pays the velocity term only while the tool
    touches the table, so that circling in the air earns nothing (docs/ARM_TASK.md, section 6).

    Uncertainty, one kind at a time, drawn uniformly at each reset: ``table_height_range``
    (m, within 0.5 and the arm's ``max_table_height[tool]``, where its random starts reach over the table),
    ``friction_range`` (Coulomb coefficient) and ``stiffness_range`` (N/m; the contact damping is set to
    ``2 sqrt(k * 1 kg)``). pybullet applies the stiffness at each contact point.
    Left at None, the table is 0.9 m high, friction 0.5 and rigid (``info["table_stiffness"]``
    is then ``inf``).

    The tool (``tool``): ``"flange"``, the end effector's flat face (the KUKA's is 10 cm wide), whose tip is the
    face's centre (tilted onto its rim, the tip lifts off the table; each of up to four contact points carries k times
    its depth, so a flat press stiffens a soft table up to 4x, and at 50-100 N/m the wrist sinks onto the
    table); or ``"sphere"``, a 1.5 cm sphere on a 12 cm stylus, whose tip is its lowest point, touching
    the table at one point whatever the tilt, so that the table is as stiff as set.

    Args:
        circle: which of the arm's ``circles`` to draw (0-5 on the packaged arms).
        target_force: desired normal force, N.
        angular_velocity: of the tool around the circle, rad/s (counter-clockwise > 0).
        reward: the reward's shape, ``"linear"``, ``"kernel"`` or ``"tuned"`` (above).
        tool: ``"flange"`` or ``"sphere"`` (above).
        decimation: physics steps per env step.
        episode_duration: s.
        max_joint_velocity: the motors' no-load speed, rad/s, for a torque-speed envelope (None: none).
        actuator: delay, strength and friction of the actuators (:mod:`sb3_vic.envs.actuators`);
            ``"randomized"``: ``actuator_randomization``; None: ideal.
        render_mode: ``None``, ``"human"`` or ``"rgb_array"``.
    """

    #: the arm: a subclass sets it, and with it the robot attributes the arm owns (joint names, damping ratio,
    #: nominal posture, control and Cartesian defaults, reality gaps, actuator randomisation, task workspace)
    arm: ClassVar[Arm]
    settings = {"arm": "set arm = Arm(urdf=..., end_effector=..., ...) on the class (sb3_vic.envs.arms.Arm, which "
                        "gives joint_names, damping_ratio, nominal_posture and control_defaults; "
                        "docs/adding_a_robot.md)"}
    #: the reward and tool the ids pose: with them SAC solves KukaCircleHeight with variable gains at 300k steps
    #: (docs/ARM_TASK.md, sections 10-12)
    task_defaults = {"reward": "tuned", "tool": "sphere"}
    #: under the ids' defaults SAC and TD3 both first solve the KUKA's task at a median 120k steps (3 seeds each);
    #: SAC by the rule of sweeps/pilots/kuka_td3.yml (the lower median wall clock) and for its more robust finals
    #: (docs/ARM_TASK.md, sec. 13). Every arm on the circle task takes it, a new one included.
    default_algo = "sac"
    #: SBX's SAC solved the task in 0.50x SB3's time (docs/ARM_TASK.md, section 12); the arm studies ran on it
    default_backend = "sbx"
    #: an arm the packaged configs do not list trains from the KUKA's entries (``default-arm``: 300k steps for SAC)
    zoo_default_entry = "default-arm"
    #: the tool point (the sphere's centre; on the flange, its face's centre; m, world frame) and the tool's
    #: orientation relative to the nominal posture's (the rotation vector of R R_nominal^T, rad, world frame)
    task_axes = ("x", "y", "z", "rx", "ry", "rz")
    task_frame = ("x, y, z: the tool point in the world frame, m; rx, ry, rz: the rotation vector of R R_nominal^T "
                  "(world frame, rad), R_nominal the tool's orientation at nominal_posture (pointing down)")
    #: ``"position"`` (default): the policy commands the tool point and the orientation is held at the nominal
    #: one by its own stiffness (robosuite's OSC_POSITION); ``"pose"``: the policy commands both
    task_axis_sets = {"position": (0, 1, 2), "pose": (0, 1, 2, 3, 4, 5)}
    default_task_form = "plain"
    #: drawing the circle with the target force, over the episode after the approach. ``circle_progress``
    #: asks for motion: without it a tool pressed still on one point of the circle counts as solved (2 of 5
    #: episodes of a nominal-map policy at 60k steps did, at 0.001-0.01 m/s); the scripted controller, whose
    #: PD lags its targets, makes 0.5-0.65 of the commanded pace (docs/ARM_TASK.md)
    solved_criteria = {"circle_error": ("<", 0.02), "circle_progress": (">=", 0.25), "force_error": ("<", 1.5),
                       "in_contact": (">=", 0.9), "link_contact": ("<=", 0.0)}

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        arm = vars(cls).get("arm")
        if arm is not None:
            cls.joint_names = arm.joint_names
            cls.damping_ratio = arm.damping_ratio
            cls.nominal_posture = arm.nominal_posture
            cls.control_defaults = arm.controls()
            cls.cartesian_gains = arm.cartesian()
            cls.reality_gaps = arm.reality_gaps
            cls.actuator_randomization = arm.actuator_randomization
            cls.task_workspace = arm.workspace()

    def __init__(
        self,
        circle: int = 0,
        target_force: float = DEFAULT_TARGET_FORCE,
        angular_velocity: float = np.pi / 2,
        table_height_range: tuple[float, float] | None = None,
        friction_range: tuple[float, float] | None = None,
        stiffness_range: tuple[float, float] | None = None,
        decimation: int = 10,
        episode_duration: float = 5.0,
        reward: str = "linear",
        distance_weight: float | None = None,
        velocity_weight: float | None = None,
        orientation_weight: float | None = None,
        contact_bonus: float | None = None,
        force_weight: float | None = None,
        link_contact_penalty: float | None = None,
        progress_weight: float | None = None,
        velocity_in_contact: bool | None = None,
        force_sharpness_above: float | None = None,
        max_joint_velocity: float | None = None,
        divergence_velocity: float = 1000.0,
        actuator: dict[str, Any] | str | None = None,
        tool: str = "flange",
        render_mode: str | None = None,
    ) -> None:
        arm = self.arm
        if tool not in TOOLS:
            raise ValueError(f"tool must be one of {', '.join(map(repr, TOOLS))}, got {tool!r}")
        if tool == "flange" and arm.flange_offset is None:
            raise ValueError(f"the {arm.name} has no flat flange tool (its flange carries a hand); use tool='sphere'")
        self.tool = tool
        #: m: how far the tool link's frame sits above the tip when the tool points straight down
        self.tip_below_frame = SPHERE_TOOL_RADIUS if tool == "sphere" else arm.flange_offset
        if isinstance(circle, bool) or circle not in range(len(arm.circles)):
            raise ValueError(f"circle must be one of 0-{len(arm.circles) - 1}, got {circle!r}")
        if not (np.isfinite(target_force) and target_force > 0):
            raise ValueError(f"target_force must be a positive number of newtons, got {target_force!r}")
        if not np.isfinite(angular_velocity):
            raise ValueError(f"angular_velocity must be finite, got {angular_velocity!r}")
        ranges = {"table_height_range": (table_height_range, 0.5, arm.max_table_height[tool]),
                  "friction_range": (friction_range, 0.0, np.inf), "stiffness_range": (stiffness_range, 1e-6, np.inf)}
        self.ranges = {name: None if value is None else ordered_pair(name, value, minimum, maximum)
                       for name, (value, minimum, maximum) in ranges.items()}
        if sum(r is not None for r in self.ranges.values()) > 1:
            raise ValueError("set at most one of table_height_range, friction_range and stiffness_range")
        if reward not in REWARD_WEIGHTS:
            raise ValueError(f"reward must be one of {', '.join(map(repr, REWARD_WEIGHTS))}, got {reward!r}")
        given = {"distance": distance_weight, "velocity": velocity_weight, "orientation": orientation_weight,
                 "contact": contact_bonus, "force": force_weight, "link_contact": link_contact_penalty,
                 "progress": progress_weight}
        flags = KERNEL_FLAGS.get(reward, KERNEL_FLAGS["kernel"])  # the linear shape accepts the kernel's defaults
        velocity_in_contact = flags["velocity_in_contact"] if velocity_in_contact is None else velocity_in_contact
        if force_sharpness_above is None:
            force_sharpness_above = flags["force_sharpness_above"]
        self.force_sharpness_above = nonnegative(force_sharpness_above=force_sharpness_above)["force_sharpness_above"]
        w = nonnegative(**{KWARG_OF_TERM[term]: REWARD_WEIGHTS[reward][term] if value is None else value
                           for term, value in given.items()})
        if reward in KERNEL_FLAGS and angular_velocity == 0:
            raise ValueError(f"reward={reward!r} scales the velocity error by the desired speed, so it needs a "
                             "nonzero angular_velocity; use reward='linear' to hold the tool still")
        if w["progress_weight"] > 0 and angular_velocity == 0:
            raise ValueError("progress_weight pays the speed as a fraction of the commanded pace, so it needs a "
                             "nonzero angular_velocity")
        if self.force_sharpness_above != AUTHORS_FORCE_SHARPNESS_ABOVE and reward not in KERNEL_FLAGS:
            raise ValueError("force_sharpness_above shapes the kernel reward's force term; reward='linear' "
                             "prices the force error linearly, the same on both sides")
        if velocity_in_contact and reward not in KERNEL_FLAGS:
            raise ValueError("velocity_in_contact needs reward='kernel' or 'tuned': the linear shape's velocity term "
                             "is a penalty, and paying it only in contact would reward leaving the table")
        self.reward = reward
        self.velocity_in_contact = bool(velocity_in_contact)
        self.weights = dict(zip(given, w.values()))
        self.circle = arm.circles[circle]
        self.target_force = float(target_force)
        self.angular_velocity = float(angular_velocity)
        q_low, q_high, tau_max, self._velocity_limits = arm.limits()
        super().__init__(q_low=q_low, q_high=q_high, tau_max=tau_max,
                         max_joint_velocity=max_joint_velocity, physics_dt=0.002, decimation=decimation,
                         episode_duration=episode_duration, divergence_velocity=divergence_velocity,
                         actuator=actuator, render_mode=render_mode)
        self.observation_space = spaces.Box(-np.inf, np.inf, (2 * self.n_joints + 1,), dtype=np.float32)

    # --- world --------------------------------------------------------------------------
    def _build_world(self) -> tuple[int, list[int]]:
        cid = self._client
        arm = self.arm
        robot = p.loadURDF(arm.model_path(self.tool), basePosition=arm.base_position, useFixedBase=True,
                           physicsClientId=cid)
        joints = {p.getJointInfo(robot, j, physicsClientId=cid)[1].decode(): j
                  for j in range(p.getNumJoints(robot, physicsClientId=cid))}
        links = {p.getJointInfo(robot, j, physicsClientId=cid)[12].decode(): j for j in joints.values()}
        joint_ids = [joints[name] for name in arm.urdf_joint_names]
        for k, j in enumerate(joint_ids):
            p.changeDynamics(robot, j, jointLowerLimit=self.q_low[k], jointUpperLimit=self.q_high[k],
                             maxJointVelocity=self._velocity_limits[k], physicsClientId=cid)
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=TABLE_HALF_EXTENTS, physicsClientId=cid)
        visual = p.createVisualShape(p.GEOM_BOX, halfExtents=TABLE_HALF_EXTENTS, rgbaColor=(0.6, 0.45, 0.3, 1.0),
                                     physicsClientId=cid)
        self._table = p.createMultiBody(0.0, shape, visual, physicsClientId=cid)
        self.tool_link = links["sphere_tool" if self.tool == "sphere" else arm.end_effector]
        # the task point in the tool link's frame (calculateJacobian's localPosition too, as FD checks confirm)
        self._task_point = (0.0, 0.0, 0.0 if self.tool == "sphere" else arm.flange_offset)
        for joint, value in zip(joint_ids, self.nominal_posture):
            p.resetJointState(robot, joint, value, 0.0, physicsClientId=cid)
        self._nominal_orientation = p.getLinkState(robot, self.tool_link, computeForwardKinematics=True,
                                                   physicsClientId=cid)[5]
        self._target_of: np.ndarray | None = None  # the x_des whose position and orientation _target holds
        self._zeros = [0.0] * len(joint_ids)
        self._force = 0.0
        self._other_contact = False
        self.table_height, self.table_friction, self.table_stiffness = 0.9, 0.5, np.inf
        return robot, joint_ids

    def _reset_world(self) -> None:
        rng, cid = self.np_random, self._client
        draw = {name: None if r is None else float(rng.uniform(*r)) for name, r in self.ranges.items()}
        self.table_height = draw["table_height_range"] or 0.9
        self.table_friction = 0.5 if draw["friction_range"] is None else draw["friction_range"]
        self.table_stiffness = np.inf if draw["stiffness_range"] is None else draw["stiffness_range"]
        table_z = self.table_height - TABLE_HALF_EXTENTS[2]
        p.resetBasePositionAndOrientation(self._table, (*self.arm.table_center, table_z), (0, 0, 0, 1),
                                          physicsClientId=cid)
        dynamics: dict[str, float] = {"lateralFriction": self.table_friction}
        if np.isfinite(self.table_stiffness):
            dynamics.update(contactStiffness=self.table_stiffness, contactDamping=2.0 * np.sqrt(self.table_stiffness))
        p.changeDynamics(self._table, -1, physicsClientId=cid, **dynamics)
        for _ in range(START_DRAWS):  # a random configuration with the tool above the table and no contact
            q = np.clip(self._q_nominal + rng.uniform(-0.3, 0.3, self.n_joints), self.q_low, self.q_high)
            for joint, value in zip(self.joint_ids, q):
                p.resetJointState(self.robot, joint, value, 0.0, physicsClientId=cid)
            p.performCollisionDetection(physicsClientId=cid)
            clearance = self.tool_pose()[0][2] - self.table_height
            if 0.03 < clearance < 0.25 and not p.getContactPoints(self.robot, self._table, physicsClientId=cid):
                break
        else:
            raise RuntimeError(f"no start with the tool 3-25 cm over the {self.table_height:.3f} m table and no "
                               f"contact in {START_DRAWS} draws")

    # --- kinematics and contact ---------------------------------------------------------
    def _tool_lists(self) -> tuple[list[float], tuple[float, ...], tuple[float, ...]]:
        """Tool tip position (m, world frame), tool axis (unit vector) and the tool link's
        velocity (m/s), each of 3 floats."""
        state = p.getLinkState(self.robot, self.tool_link, computeLinkVelocity=True, computeForwardKinematics=True,
                               physicsClientId=self._client)
        axis = p.getMatrixFromQuaternion(state[5])[2::3]  # the rotation matrix's third column
        if self.tool == "sphere":  # the sphere's lowest point
            x, y, z = state[4]
            return [x, y, z - SPHERE_TOOL_RADIUS], axis, state[6]
        return [x + self.tip_below_frame * a for x, a in zip(state[4], axis)], axis, state[6]

    def _task_kinematics(self, q: list[float]) -> tuple[list[float], np.ndarray]:
        """The tool point and orientation (``task_axes``) and their Jacobian (6 x n_joints, world frame)."""
        cid = self._client
        state = p.getLinkState(self.robot, self.tool_link, computeForwardKinematics=True, physicsClientId=cid)
        point = p.multiplyTransforms(state[4], state[5], self._task_point, (0.0, 0.0, 0.0, 1.0))[0]
        rotation = rotation_vector(quaternion_multiply(state[5], quaternion_conjugate(self._nominal_orientation)))
        linear, angular = p.calculateJacobian(self.robot, self.tool_link, self._task_point, list(q), self._zeros,
                                              self._zeros, physicsClientId=cid)
        return [*point, *rotation], np.array([*linear, *angular])

    def _task_error(self, x_des: np.ndarray, x: list[float]) -> np.ndarray:
        """Position error (m) and the rotation vector of ``R_des R^T`` (rad, world frame)."""
        if x_des is not self._target_of:  # a new command: its orientation once, not at each physics step
            self._target_of, self._target = x_des, (x_des[:3].tolist(), quaternion_of(x_des[3:].tolist()))
        (px, py, pz), orientation = self._target
        turn = quaternion_multiply(orientation, quaternion_conjugate(quaternion_of(x[3:])))
        return np.array([px - x[0], py - x[1], pz - x[2], *rotation_vector(turn)])

    def tool_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Tool tip position (m, world frame, shape ``(3,)``) and tool axis (unit vector)."""
        tip, axis, _ = self._tool_lists()
        return np.array(tip), np.array(axis)

    def closest_circle_point(self, position: Sequence[float]) -> tuple[list[float], list[float]]:
        """The circle's point closest to ``position`` (m) and the desired velocity there (m/s), 3 floats each."""
        cx, cy, radius = self.circle
        dx, dy = position[0] - cx, position[1] - cy
        norm = math.hypot(dx, dy)
        ux, uy = (dx / norm, dy / norm) if norm > 1e-9 else (1.0, 0.0)
        speed = self.angular_velocity * radius
        return [cx + radius * ux, cy + radius * uy, self.table_height], [-uy * speed, ux * speed, 0.0]

    @staticmethod
    def circle_error(tip: Sequence[float], point: Sequence[float]) -> float:
        """The tip's distance (m) to the circle's closest ``point`` on the table surface, counting the tip's
        height above the surface but not its depth below it: a soft table gives way under the force
        target (5 N sinks a 50 N/m table 10 cm), and that is the force term's business."""
        return math.hypot(tip[0] - point[0], tip[1] - point[1], max(tip[2] - point[2], 0.0))

    def _measure_contacts(self) -> None:
        self._force, self._other_contact = 0.0, False
        for contact in p.getContactPoints(self.robot, self._table, physicsClientId=self._client):
            if contact[3] == self.tool_link:
                self._force += contact[9]
            else:
                self._other_contact = True

    def _feedforward_torque(self, q: list[float]) -> list[float]:
        return p.calculateInverseDynamics(self.robot, q, self._zeros, self._zeros, physicsClientId=self._client)

    def _read_state(self) -> None:
        super()._read_state()
        self._measure_contacts()
        self._tip, self._axis, self._tip_velocity = self._tool_lists()
        self._circle_point, self._circle_velocity = self.closest_circle_point(self._tip)
        self._circle_error = self.circle_error(self._tip, self._circle_point)

    # --- observation and reward ---------------------------------------------------------
    def _observe(self) -> np.ndarray:
        return np.array([*self._q, *self._dq, self._force], dtype=np.float32)

    def _reward_terms(self) -> dict[str, float]:
        w = self.weights
        axis, v_des, distance = self._axis, self._circle_velocity, self._circle_error
        in_contact = self._force > 0.0
        velocity_error = math.dist(self._tip_velocity, v_des)
        relative_force_error = (self._force - self.target_force) / self.target_force
        shared = {"orientation": -w["orientation"] * (1.0 + axis[2]),  # 1 - cos(angle to straight down)
                  "link_contact": -w["link_contact"] * float(self._other_contact)}
        if w["progress"] > 0:
            pace = sum(v * d for v, d in zip(self._tip_velocity, v_des)) / sum(d * d for d in v_des)
            shared["progress"] = w["progress"] * min(max(pace, -1.0), 1.0) * float(in_contact)
        if self.reward in KERNEL_FLAGS:
            sharpness = 2.0 if relative_force_error < 0 else self.force_sharpness_above
            return {"distance": w["distance"] * math.exp(-distance / DISTANCE_SCALE),
                    "velocity": w["velocity"] * math.exp(-2.0 * velocity_error / math.hypot(*v_des))
                    * float(in_contact or not self.velocity_in_contact),
                    "contact": 0.5 * w["contact"] * float(in_contact),
                    "force": 0.5 * w["force"] * math.exp(-sharpness * abs(relative_force_error)) * float(in_contact),
                    **shared}
        return {"distance": -w["distance"] * distance, "velocity": -w["velocity"] * velocity_error,
                "contact": w["contact"] * float(in_contact), "force": -w["force"] * min(abs(relative_force_error), 2.0),
                **shared}

    def _step_info(self) -> dict[str, Any]:
        tip = self._tip
        tilt = math.degrees(math.acos(min(1.0, max(-1.0, -self._axis[2]))))  # the tool axis against straight down
        return {"table_height": self.table_height, "table_friction": self.table_friction,
                "table_stiffness": self.table_stiffness, "ee_force": self._force, "target_force": self.target_force,
                "ee_position": np.array(tip), "circle_error": self._circle_error,
                "tip_height": tip[2] - self.table_height, "tool_tilt": tilt,
                "circle_angle": math.atan2(tip[1] - self.circle[1], tip[0] - self.circle[0]),
                "angular_velocity": self.angular_velocity,
                "in_contact": self._force > 0.0, "link_contact": self._other_contact}

    # --- what generic code asks of the robot --------------------------------------------
    @classmethod
    def robustness(cls, env_kwargs: dict[str, Any]) -> dict[str, dict[str, Any]]:
        """Five values evenly across the task's uncertainty, one at a time: the range that ``env_kwargs``
        set (table height in m, friction coefficient or table stiffness in N/m), or KukaCircleHeight's
        0.8-1.0 m tables for a task without one."""
        name, (low, high) = next(((name, env_kwargs[name]) for name in UNCERTAINTY_LABELS
                                  if env_kwargs.get(name) is not None), ("table_height_range", (0.8, 1.0)))
        return {UNCERTAINTY_LABELS[name].format(value): {name: (value, value)}
                for value in np.linspace(float(low), float(high), 5).tolist()}

    @classmethod
    def episode_metrics(cls, infos: list[dict[str, Any]], dt: float) -> dict[str, float]:
        """Over the episode after its first ``APPROACH_TIME`` seconds: the mean circle error (m), the
        :meth:`circle_progress`, the mean |force error| in contact (N; NaN if never in contact), and the fractions of
        time the tool touches the table (``in_contact``) and another link does (``link_contact``). Two means that
        explain the circle error, not part of "solved": ``tip_height``, the tool tip over the table (m; a flat tool
        tilted onto its rim lifts it), and ``tool_tilt``, the tool axis's angle to straight down (degrees)."""
        after = infos[int(round(APPROACH_TIME / dt)):] or infos
        contact = np.array([info["in_contact"] for info in after])
        force_error = np.abs(np.array([info["ee_force"] - info["target_force"] for info in after]))
        return {
            "circle_error": float(np.mean([info["circle_error"] for info in after])),
            "circle_progress": cls.circle_progress(after, dt),
            "force_error": float(np.mean(force_error[contact])) if contact.any() else float("nan"),
            "in_contact": float(contact.mean()),
            "link_contact": float(np.mean([info["link_contact"] for info in after])),
            "tip_height": float(np.mean([info["tip_height"] for info in after])),
            "tool_tilt": float(np.mean([info["tool_tilt"] for info in after])),
        }

    @staticmethod
    def circle_progress(infos: list[dict[str, Any]], dt: float) -> float:
        """The angle the tool travelled around the circle's centre in the commanded direction, over the
        angle the commanded angular velocity covers in the same time: 1 on schedule, 0 standing still,
        negative the wrong way round (``infos``: consecutive steps with ``circle_angle`` and
        ``angular_velocity``, rad and rad/s)."""
        if len(infos) < 2 or infos[0]["angular_velocity"] == 0:
            return 0.0
        travelled = np.diff(np.unwrap([info["circle_angle"] for info in infos])).sum()
        return float(travelled / (infos[0]["angular_velocity"] * dt * (len(infos) - 1)))

    @classmethod
    def episode_figures(cls, episodes: dict[str, list[dict[str, Any]]], dt: float) -> dict[str, Any]:
        """``table_force.png``: the normal force against the target, one line per policy; under a Cartesian
        parametrisation also ``impedance_profile.png``, the first policy's Cartesian stiffness profile (the tool
        point against its targets and the stiffness of each commanded axis)."""
        from sb3_vic import plots

        first = next(iter(episodes.values()))
        figures = {"table_force.png": plots.table_force(episodes, dt, first[0]["target_force"])}
        if is_task_space(first[0]):
            figures["impedance_profile.png"] = plots.impedance_profile(first, dt, list(cls.joint_names),
                                                                       list(cls.task_axes))
        return figures
