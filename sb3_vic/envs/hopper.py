"""The single-leg hopper of Bogdanovic et al. (2020), section IV, on a ground that moves."""

from __future__ import annotations

import functools
import itertools
import math
from importlib import resources
from typing import Any

import numpy as np
import pybullet as p
from gymnasium import spaces

from sb3_vic.commands import command_keys
from sb3_vic.envs.base import ImpedanceEnv
from sb3_vic.envs.checks import nonnegative, ordered_pair

SEGMENT_LENGTH = 0.16  # m, hip to knee and knee to foot centre
FOOT_RADIUS = 0.025  # m
STRETCHED_HEIGHT = 2 * SEGMENT_LENGTH + FOOT_RADIUS  # m, hip over the ground with the leg straight
TOTAL_MASS = 0.485 + 0.15 + 0.025 + 0.007  # kg, as in assets/hopper.urdf
BODY_WEIGHT = TOTAL_MASS * 9.81  # N
FOOT_STIFFNESS, FOOT_DAMPING = 2.0e4, 150.0  # N/m and N s/m of the foot's rubber contact
#: a flight phase shorter than this (s) is a bounce, not a hop
MIN_FLIGHT_TIME = 0.1
#: s, the window before a hop's touchdown and before the lift-off that starts it, over which the knee's
#: stiffness is read (the paper's Fig. 4: low before touchdown, a spike at push-off)
KNEE_WINDOW = 0.05
#: m, the least mean jump height of a hopping episode (a fresh policy can bounce)
MIN_JUMP_HEIGHT = 0.1
#: the passive leg of the landing reference: held bent (hip, knee; rad) with the ODRI gains (Nm/rad, Nm s/rad)
PASSIVE_POSTURE, PASSIVE_KP, PASSIVE_KD = (0.6, -1.2), 5.0, 0.1
#: its drop heights, m (above 0.5 m the bent leg folds onto its limit and the peak stops rising)
DROP_HEIGHTS = (0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5)
#: ``height_reward="new_max"``: the kernel's top, m of base height over the ground (a 0.5 m jump), its value
#: below and above the stretched height, and its curvature (after the authors' environment code)
KERNEL_TOP, KERNEL_GROUND, KERNEL_AIR, KERNEL_CURVE = STRETCHED_HEIGHT + 0.5, (0.0, 0.2), (0.75, 4.0), 5.0
HEIGHT_REWARDS = ("per_step", "new_max")
#: every hopper parametrisation's default ``action_filter`` alpha (a time constant of about 6 env steps, 100 ms)
ACTION_FILTER = 0.15
IMPACT_SHAPES = ("excess", "above_limit", "over_passive")
#: the Cartesian ids' targets: the task workspace (``"range"``), as the joint ids span the joint limits: from the
#: straight knee (z -0.32 m) up to a deep crouch (z -0.08 m), +-25 cm fore and aft; the action filter as the joint
#: ids'. The first default, a box of +-(0.12, 0.055) m around the nominal foot point, crouched to z -0.21 m only:
#: a scripted crouch and push did not leave the ground with it, at any stiffness, where the workspace jumps 6 cm
#: at the default stiffness and the joint ids' map 40 cm (benchmarks/hopper_push.py), and its first two trials
#: never hopped (docs/TASK_SPACE.md, "the hopper's target map")
CARTESIAN_MAP = {"target_map": "range", "action_filter": ACTION_FILTER}


def height_kernel(h: float) -> float:
    """The ``new_max`` height reward's kernel of the base height ``h`` over the ground (m): linear from
    0 to 0.2 up to the stretched height, then 0.75 rising steeply and flattening to 4.0 at ``KERNEL_TOP``
    (``exp(5 u)`` normalised, mirrored), as in the authors' environment code (third-party copy)."""
    if h < STRETCHED_HEIGHT:
        return KERNEL_GROUND[0] + (KERNEL_GROUND[1] - KERNEL_GROUND[0]) * max(h, 0.0) / STRETCHED_HEIGHT
    u = (KERNEL_TOP - min(h, KERNEL_TOP)) / (KERNEL_TOP - STRETCHED_HEIGHT)  # 1 at the stretched height, 0 at the top
    rise = (math.exp(KERNEL_CURVE * u) - 1.0) / (math.exp(KERNEL_CURVE) - 1.0)  # libm: the same bits on every CPU
    return float(KERNEL_AIR[1] - rise * (KERNEL_AIR[1] - KERNEL_AIR[0]))


class HopperEnv(ImpedanceEnv):
    """ODRI single-leg hopper: a base on a vertical slider and a 2-DOF leg (hip, knee).

    Physics runs at 1 kHz; the joint-impedance command is held for ``decimation`` steps.

    Observation (6,): base height (m, world frame), base vertical velocity (m/s),
    hip and knee positions (rad), hip and knee velocities (rad/s). No contact information.

    Reward terms, per env step (``info["reward_terms"]``):

    - ``height``: with ``height_reward="per_step"`` (default), ``height_weight * h``, with ``h``
      the base height over the current ground (m); with ``"new_max"`` (the authors' environment
      code), ``height_weight`` times the rise of the episode's highest :func:`height_kernel`
      value, so only a new maximum pays (0 at the first step);
    - ``flight_bonus``: ``flight_weight * max(0, h - 0.345)``; only reachable in flight,
      since 0.345 m is the hip height with the leg fully stretched (0 under ``"new_max"``,
      whose kernel already jumps at that height);
    - ``impact``, ``F`` the peak robot-ground normal force over the env step (N): with
      ``impact_shape="above_limit"`` (default, the authors' code), ``-impact_weight * F / (m g)``
      when above ``impact_threshold`` body weights, the threshold not subtracted; with
      ``"excess"``, ``-impact_weight * max(0, F / (m g) - impact_threshold)``; with
      ``"over_passive"``, ``-impact_weight * max(0, F / (m g) - F_passive(fall))``: only what a
      landing exceeds over a passive leg falling as far (:func:`passive_landing_curve`, the
      ``landing_ratio`` metric's reference; ``fall`` the base's drop from the last flight's apex
      to touchdown, m; ``impact_threshold`` unused);
    - ``smoothness``: ``-smoothness_weight * ||tau_t - tau_{t-1}||^2`` on the mean torque
      of consecutive env steps (Nm);
    - optional, where their weight is > 0 (off by default), as in the authors' environment code:
      ``target_smoothness``: ``-target_smoothness_weight * ||q_des_t - q_des_{t-1}||^2`` (rad) and
      ``gain_smoothness``: ``-gain_smoothness_weight * ||Kp_t - Kp_{t-1}||^2`` (Nm/rad), on the
      commands of consecutive env steps.

    Ground: the ground's height is drawn from ``ground_range`` (m) at reset and again every
    ``ground_change_interval`` seconds (drawn uniformly from that range) while the foot is
    clear of the new surface, so the ground never jumps into the leg.

    Args:
        decimation: physics steps per env step (8: 125 Hz policy, 16: 62.5 Hz).
        episode_duration: episode length before truncation, s.
        tau_max: joint torque limit, Nm.
        max_joint_velocity: the motors' no-load speed, rad/s (torque falls linearly to zero
            there when driving); None for an ideal motor.
        randomize_ground: whether the ground moves; if False it stays at height 0.
        ground_range: ``(low, high)`` ground heights, m.
        ground_change_interval: ``(low, high)`` seconds between ground changes.
        height_reward: ``"per_step"`` or ``"new_max"`` (above).
        impact_shape: ``"above_limit"``, ``"excess"`` or ``"over_passive"`` (above; the default
            chosen by the lowest landing ratio of three, docs/REPRODUCTION.md).
        divergence_velocity: joint speed (rad/s) taken as a diverged simulation (truncates).
        actuator: delay, strength and friction of the actuators (:mod:`sb3_vic.envs.actuators`);
            ``"randomized"``: ``actuator_randomization``; None: ideal.
        render_mode: ``None``, ``"human"`` or ``"rgb_array"``.

    Example:
        >>> from sb3_vic.envs import HopperEnv
        >>> env = HopperEnv()
        >>> obs, info = env.reset(seed=0)
        >>> obs.shape
        (6,)
    """

    camera = {"target": (0.0, 0.0, 0.35), "distance": 1.3, "yaw": 0.0, "pitch": -5.0}
    joint_names = ("hip", "knee")
    damping_ratio = 0.1 / np.sqrt(5.0)  # the ODRI leg's default gains, kp 5 Nm/rad and kd 0.1 Nm s/rad
    nominal_posture = (0.6, -1.2)  # rad: the bent stance the resets start around
    #: tracking weight k 0.1: at k = 1 none of 3 seeds learned to hop in 60k steps, at 0.1 all did
    #: (docs/REPRODUCTION.md, "reality gap")
    #: action filter alpha 0.15 (a 100 ms low-pass) on every parametrisation: it cut the variable-gain
    #: hopper's gain chatter from 0.49 to 0.15-0.16 with every seed hopping (docs/REPRODUCTION.md,
    #: "choosing the hopper's defaults"); the other parametrisations get it too, so that the arms of a
    #: comparison differ only in what the action means
    control_defaults = {"Torque": {"action_filter": ACTION_FILTER},
                        "FixedGain": {"kp": 5.0, "action_filter": ACTION_FILTER},
                        "VariableGain": {"kp_range": (0.5, 10.0), "action_filter": ACTION_FILTER},
                        "CartesianFixedGain": CARTESIAN_MAP, "CartesianVariableGain": CARTESIAN_MAP,
                        "Tracking": {"k": 0.1}}
    #: 1 ms physics steps; friction of about 2 % of the 2.5 Nm motors (no measured figures exist for the leg)
    reality_gaps = {
        "delay 1 ms": {"actuator": {"delay": 1}}, "delay 4 ms": {"actuator": {"delay": 4}},
        "motor 80 %": {"actuator": {"strength": 0.8}},
        "friction": {"actuator": {"coulomb": 0.05, "viscous": 0.005}},
        "all of them (delay 2 ms)": {"actuator": {"delay": 2, "strength": 0.9, "coulomb": 0.05, "viscous": 0.005}},
    }
    #: ``actuator="randomized"``, per episode: a command delay of 0-3 ms (the ODRI master board's 1 kHz loop plus
    #: up to two cycles of communication), motor strength +-10 % (the spread of torque constants that sim-to-real
    #: practice randomises, as Isaac Lab's motor-strength randomisation does) and joint friction up to the reality
    #: gap's (about 2 % of the 2.5 Nm motors); the reality gap's 4 ms delay and 80 % motor lie outside these
    actuator_randomization = {"delay_range": (0, 3), "strength_range": (0.9, 1.1), "coulomb_range": (0.0, 0.05),
                              "viscous_range": (0.0, 0.005)}
    #: SBX's TD3 trains the hopper about 1.6x faster than SB3's, and its seeds scored at least as well in the 30-seed
    #: study (P(SBX > SB3) = 0.66 [0.42, 0.87] for variable gain); without SBX the hopper trains on SB3 and says so
    default_backend = "sbx"
    #: the default command's median beside another training, on this project's 2-core CPU machine: SBX over seeds
    #: 40-46 (8.4-13.9 min; 8.4-9.6 with nothing else beside it), SB3 over seeds 20-24 (18-27 min)
    #: (benchmarks/results/defaults_check/)
    default_run_minutes = {"sbx": 10.4, "sb3": 20.2}
    #: the foot's centre relative to the hip in the leg's plane (world x forward, z up; m)
    task_axes = ("x", "z")
    task_frame = ("the foot's centre minus the hip axis's point, in the world's x (forward) and z (up), m; the leg "
                  "swings about the world's y axis")
    task_axis_sets = {"foot": (0, 1)}
    #: within the leg's reach (0.32 m stretched) and clear of the body: the straight knee (z = -0.32) is reachable
    task_workspace = ((-0.25, -0.32), (0.25, -0.08))
    #: the plain form: the leg's Jacobian is singular with the knee straight, which every hop passes, and the
    #: plain law stays bounded there (docs/TASK_SPACE.md, "choosing each robot's form")
    default_task_form = "plain"
    #: plain: 150 and 750 N/m are what joint Kp 5 Nm/rad gives at the foot in the nominal stance (hip 0.6, knee
    #: -1.2 rad: J^-T Kp J^-1 has diagonal 72 and 766 N/m); the variable range is 1/10 to 2x of it, as the joint
    #: one; damping dx / sqrt(kx) 0.12 and 0.56, the joint default's kd 0.1 Nm s/rad seen at the foot. The
    #: operational form's gains (1/s^2) give the same stiffness and damping in the nominal stance (divided by
    #: Lambda's diagonal there, 0.041 and 0.066 kg); its singular_damping (1/kg) bounds Lambda by 1 kg, against
    #: Lambda^-1's eigenvalues of 11 and 64 1/kg in that stance
    cartesian_gains = {
        "plain": {"kx": (150.0, 750.0), "kx_range": ((15.0, 75.0), (300.0, 1500.0)), "damping": (0.12, 0.56),
                  "nullspace_kp": 0.0, "nullspace_kd": 0.0, "singular_damping": 0.01},
        "operational": {"kx": (3600.0, 11000.0), "kx_range": ((360.0, 1100.0), (7200.0, 22000.0)),
                        "damping": (0.6, 2.2),
                        "nullspace_kp": 0.0, "nullspace_kd": 0.0, "singular_damping": 1.0},
    }
    #: hopping: at least two hops per episode, of 0.1 m on average
    solved_criteria = {"hops": (">=", 2.0), "jump_height_mean": (">=", MIN_JUMP_HEIGHT)}

    def __init__(
        self,
        decimation: int = 16,
        episode_duration: float = 2.0,
        tau_max: float = 2.5,
        max_joint_velocity: float | None = 80.0,
        randomize_ground: bool = True,
        ground_range: tuple[float, float] = (-0.05, 0.05),
        ground_change_interval: tuple[float, float] = (0.5, 1.0),
        height_weight: float = 1.0,
        flight_weight: float = 10.0,
        impact_weight: float = 1.0,
        impact_threshold: float = 10.0,
        smoothness_weight: float = 0.01,
        target_smoothness_weight: float = 0.0,
        gain_smoothness_weight: float = 0.0,
        height_reward: str = "per_step",
        impact_shape: str = "above_limit",
        divergence_velocity: float = 1000.0,
        actuator: dict[str, Any] | str | None = None,
        render_mode: str | None = None,
    ) -> None:
        self.ground_range = ordered_pair("ground_range", ground_range, minimum=-np.inf)
        self.ground_change_interval = ordered_pair("ground_change_interval", ground_change_interval, minimum=1e-3)
        self.randomize_ground = bool(randomize_ground)
        w = nonnegative(height_weight=height_weight, flight_weight=flight_weight, impact_weight=impact_weight,
                        smoothness_weight=smoothness_weight, impact_threshold=impact_threshold,
                        target_smoothness_weight=target_smoothness_weight,
                        gain_smoothness_weight=gain_smoothness_weight)
        self.weights = {"height": w["height_weight"], "flight": w["flight_weight"], "impact": w["impact_weight"],
                        "smoothness": w["smoothness_weight"], "target_smoothness": w["target_smoothness_weight"],
                        "gain_smoothness": w["gain_smoothness_weight"]}
        self.impact_threshold = w["impact_threshold"]
        for name, value, allowed in (("height_reward", height_reward, HEIGHT_REWARDS),
                                     ("impact_shape", impact_shape, IMPACT_SHAPES)):
            if value not in allowed:
                raise ValueError(f"{name} must be one of {', '.join(map(repr, allowed))}, got {value!r}")
        self.height_reward, self.impact_shape = height_reward, impact_shape
        self._passive_curve = passive_landing_curve() if impact_shape == "over_passive" else None
        super().__init__(
            q_low=np.array([-1.2, -2.4]),
            q_high=np.array([1.2, 2.4]),
            tau_max=tau_max,
            max_joint_velocity=max_joint_velocity,
            physics_dt=0.001,
            decimation=decimation,
            episode_duration=episode_duration,
            divergence_velocity=divergence_velocity,
            actuator=actuator,
            render_mode=render_mode,
        )
        self.observation_space = spaces.Box(-np.inf, np.inf, (6,), dtype=np.float32)

    # --- world --------------------------------------------------------------------------
    def _build_world(self) -> tuple[int, list[int]]:
        cid = self._client
        urdf = resources.files("sb3_vic.envs") / "assets" / "hopper.urdf"
        with resources.as_file(urdf) as path:
            robot = p.loadURDF(str(path), useFixedBase=True, physicsClientId=cid)
        names = {p.getJointInfo(robot, j, physicsClientId=cid)[1].decode(): j
                 for j in range(p.getNumJoints(robot, physicsClientId=cid))}
        self._slider, self._foot = names["slider"], names["foot_fixed"]
        joint_ids = [names["hip"], names["knee"]]
        self._upper_leg = names["hip"]  # the hip joint's child link: its frame sits on the hip axis
        half = (1.0, 1.0, 0.5)
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=cid)
        visual = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=(0.35, 0.55, 0.35, 1.0),
                                     physicsClientId=cid)
        self._ground = p.createMultiBody(0.0, shape, visual, basePosition=(0.0, 0.0, -half[2]), physicsClientId=cid)
        p.changeDynamics(self._ground, -1, lateralFriction=0.8, restitution=0.0, physicsClientId=cid)
        # A rubber foot: a compliant contact (N/m, N s/m) instead of a rigid one, so landing
        # forces are physical and not one-step impulses.
        p.changeDynamics(robot, self._foot, lateralFriction=0.8, restitution=0.0, contactStiffness=FOOT_STIFFNESS,
                         contactDamping=FOOT_DAMPING, physicsClientId=cid)
        self.ground_height = 0.0
        self._peak_force = 0.0
        self._tau_sum = [0.0, 0.0]
        self._tau_mean_prev = [0.0, 0.0]
        self._next_ground_change = np.inf
        return robot, joint_ids

    def _set_ground(self, height: float) -> None:
        self.ground_height = float(height)
        p.resetBasePositionAndOrientation(self._ground, (0.0, 0.0, height - 0.5), (0.0, 0.0, 0.0, 1.0),
                                          physicsClientId=self._client)

    def _draw_ground_change_time(self) -> float:
        if not self.randomize_ground:
            return np.inf
        return self._step_count * self.dt + self.np_random.uniform(*self.ground_change_interval)

    def _reset_world(self) -> None:
        rng, cid = self.np_random, self._client
        self._set_ground(rng.uniform(*self.ground_range) if self.randomize_ground else 0.0)
        self._next_ground_change = self._draw_ground_change_time()
        hip = rng.uniform(-0.3, 0.3)
        knee = rng.uniform(-1.2, -0.4)
        leg_height = SEGMENT_LENGTH * (np.cos(hip) + np.cos(hip + knee)) + FOOT_RADIUS
        base_z = self.ground_height + leg_height + rng.uniform(0.0, 0.05)
        for joint, value in ((self._slider, base_z), (self.joint_ids[0], hip), (self.joint_ids[1], knee)):
            p.resetJointState(self.robot, joint, value, 0.0, physicsClientId=cid)
        p.performCollisionDetection(physicsClientId=cid)  # else the contacts are the last episode's
        self._peak_force = 0.0
        self._tau_mean_prev = [0.0, 0.0]
        self._previous_command: dict[str, np.ndarray] | None = None
        self._highest_kernel: float | None = None
        self._flight_apex: float | None = None  # m over the ground, while in flight
        # body weights, the passive leg's peak for this stance's fall (before any flight: a fall of 0)
        self._passive_peak = 0.0 if self._passive_curve is None else float(self._passive_curve[1][0])

    # --- per step -----------------------------------------------------------------------
    def foot_clearance(self) -> float:
        """Height of the foot's lowest point over the ground, m (negative: penetration)."""
        foot_z = p.getLinkState(self.robot, self._foot, physicsClientId=self._client)[0][2]
        return foot_z - FOOT_RADIUS - self.ground_height

    def _before_env_step(self) -> None:
        self._peak_force = 0.0
        self._tau_sum = [0.0, 0.0]
        if self._step_count * self.dt >= self._next_ground_change:
            candidate = self.np_random.uniform(*self.ground_range)
            # _in_contact was read in this very state (after the last physics step or the reset)
            if not self._in_contact and self.foot_clearance() + self.ground_height - candidate > 0.005:
                self._set_ground(candidate)
                self._next_ground_change = self._draw_ground_change_time()

    def _contacts(self) -> tuple:
        return p.getContactPoints(self.robot, self._ground, physicsClientId=self._client)

    def _after_physics_step(self, tau: list[float]) -> None:
        contacts = self._contacts()
        if contacts:
            force = sum(c[9] for c in contacts)
            if force > self._peak_force:
                self._peak_force = force
        hip, knee = self._tau_sum
        self._tau_sum = [hip + tau[0], knee + tau[1]]

    def _task_kinematics(self, q: list[float]) -> tuple[list[float], np.ndarray]:
        """The foot's centre relative to the hip (x, z; m) and its Jacobian on hip and knee (2 x 2; the slider
        moves both points alike)."""
        cid = self._client
        hip, foot = (state[4] for state in p.getLinkStates(self.robot, [self._upper_leg, self._foot],
                                                            computeForwardKinematics=True, physicsClientId=cid))
        linear, _ = p.calculateJacobian(self.robot, self._foot, (0.0, 0.0, 0.0), [0.0, *q], [0.0] * 3, [0.0] * 3,
                                        physicsClientId=cid)
        return [foot[0] - hip[0], foot[2] - hip[2]], np.array([linear[0][1:], linear[2][1:]])

    def _joint_space_inertia(self, q: list[float]) -> np.ndarray:
        """The leg's block of the mass matrix (hip, knee; kg m^2): the leg's inertia with the base held."""
        return np.asarray(p.calculateMassMatrix(self.robot, [0.0, *q], physicsClientId=self._client))[1:, 1:]

    def base_state(self) -> tuple[float, float]:
        """Base height (m, world frame) and vertical velocity (m/s)."""
        z, vz = p.getJointState(self.robot, self._slider, physicsClientId=self._client)[:2]
        return z, vz

    def _read_state(self) -> None:
        super()._read_state()
        self._base = self.base_state()
        self._in_contact = bool(self._contacts())

    def _observe(self) -> np.ndarray:
        (z, vz), q, dq = self._base, self._q, self._dq
        return np.array([z, vz, q[0], q[1], dq[0], dq[1]], dtype=np.float32)

    def _reward_terms(self) -> dict[str, float]:
        w = self.weights
        h = self._base[0] - self.ground_height
        tau_mean = [t / self.decimation for t in self._tau_sum]
        change = sum((now - before) ** 2 for now, before in zip(tau_mean, self._tau_mean_prev))
        self._tau_mean_prev = tau_mean
        force_bw = self._peak_force / BODY_WEIGHT
        if self.impact_shape == "excess":
            impact = max(0.0, force_bw - self.impact_threshold)
        elif self.impact_shape == "above_limit":
            impact = force_bw if force_bw > self.impact_threshold else 0.0
        else:
            impact = max(0.0, force_bw - self._passive_reference(h))
        if self.height_reward == "per_step":
            height, flight_bonus = h, max(0.0, h - STRETCHED_HEIGHT)
        else:
            kernel = height_kernel(h)
            height = 0.0 if self._highest_kernel is None else max(0.0, kernel - self._highest_kernel)
            self._highest_kernel = kernel if self._highest_kernel is None else max(kernel, self._highest_kernel)
            flight_bonus = 0.0
        terms = {
            "height": w["height"] * height,
            "flight_bonus": w["flight"] * flight_bonus,
            "impact": -w["impact"] * impact,
            "smoothness": -w["smoothness"] * change,
        }
        previous, command = self._previous_command, self._command
        target, stiffness, _, _ = command_keys(command)
        for term, key in (("target_smoothness", target), ("gain_smoothness", stiffness)):
            if w[term] > 0:
                delta = 0.0 if previous is None else float(np.sum((command[key] - previous[key]) ** 2))
                terms[term] = -w[term] * delta
        self._previous_command = command
        return terms

    def _passive_reference(self, h: float) -> float:
        """The passive leg's peak (body weights) for the fall that ended in this step's stance, from
        the last flight's apex to the base height ``h`` at touchdown (m); tracks the flight."""
        if not self._in_contact and self._peak_force == 0.0:
            self._flight_apex = h if self._flight_apex is None else max(self._flight_apex, h)
        elif self._flight_apex is not None:  # touchdown
            falls, peaks = self._passive_curve
            self._passive_peak = float(np.interp(self._flight_apex - h, falls, peaks))
            self._flight_apex = None
        return self._passive_peak

    def _step_info(self) -> dict[str, Any]:
        return {"ground_height": self.ground_height, "base_height": self._base[0] - self.ground_height,
                "contact_force": self._peak_force, "in_contact": self._in_contact}

    # --- what generic code asks of the robot --------------------------------------------
    @classmethod
    def robustness(cls, env_kwargs: dict[str, Any]) -> dict[str, dict[str, Any]]:
        """The paper's hardware test, whatever the task: fixed grounds 5 cm below, at and 5 cm above the floor."""
        return {f"ground {h:+.0f} cm": {"ground_range": (h / 100, h / 100), "randomize_ground": True}
                for h in (-5, 0, 5)}

    @classmethod
    def episode_metrics(cls, infos: list[dict[str, Any]], dt: float) -> dict[str, float]:
        """Hops of one episode.

        A hop is a flight phase (no robot-ground contact) of at least ``MIN_FLIGHT_TIME``;
        its jump height is the base's apex over the current ground minus the stretched
        standing height 0.345 m (the foot clearance had the leg been straight).

        Returns ``hops`` (count), ``jump_height_mean`` and ``jump_height_max`` (m, 0 without
        hops), ``peak_force_bw``, the episode's peak ground force in body weights, and
        ``landing_ratio``, the median over the hops' landings of :func:`landing_ratios` (NaN
        without a landing): 1 or less lands no harder than a passive leg falling as far, and
        ``knee_kp_before_touchdown`` and ``knee_kp_at_push_off`` (Nm/rad, :func:`knee_stiffness`).
        """
        base = np.array([info["base_height"] for info in infos])
        heights = [base[flight].max() - STRETCHED_HEIGHT for _, flight, _ in hops(infos, dt)]
        ratios = landing_ratios(infos, dt, passive_landing_curve())
        return {
            "hops": float(len(heights)),
            "jump_height_mean": float(np.mean(heights)) if heights else 0.0,
            "jump_height_max": float(np.max(heights)) if heights else 0.0,
            "peak_force_bw": max(info["contact_force"] for info in infos) / BODY_WEIGHT,
            "landing_ratio": float(np.median(ratios)) if ratios else float("nan"),
            **knee_stiffness(infos, dt),
        }

    @classmethod
    def episode_figures(cls, episodes: dict[str, list[dict[str, Any]]], dt: float) -> dict[str, Any]:
        """``impedance_profile.png`` of the first policy and, for several, ``comparison.png``."""
        from sb3_vic import plots

        figures = {"impedance_profile.png": plots.impedance_profile(next(iter(episodes.values())), dt,
                                                                    list(cls.joint_names), list(cls.task_axes))}
        if len(episodes) > 1:
            figures["comparison.png"] = plots.hopper_comparison(episodes, dt)
        return figures


def hops(infos: list[dict[str, Any]], dt: float) -> list[tuple[slice | None, slice, slice | None]]:
    """The episode's hops, as step slices ``(stance before, flight, stance after)``.

    A hop is a flight (a run of steps without robot-ground contact) of at least ``MIN_FLIGHT_TIME``;
    its stance before is None where the episode starts in it, its stance after None where the episode
    ends in it. A stance runs from touchdown to the next lift-off, a bounce's included."""
    runs, start = [], 0
    for contact, run in itertools.groupby(info["in_contact"] for info in infos):
        runs.append((contact, slice(start, start := start + len(list(run)))))
    return [(runs[i - 1][1] if i > 0 else None, steps, runs[i + 1][1] if i + 1 < len(runs) else None)
            for i, (contact, steps) in enumerate(runs)
            if not contact and (steps.stop - steps.start) * dt >= MIN_FLIGHT_TIME]


def knee_stiffness(infos: list[dict[str, Any]], dt: float) -> dict[str, float]:
    """The knee's commanded stiffness around the hops (Nm/rad; the paper's Fig. 4, measured).

    ``knee_kp_before_touchdown``: the median over the landed hops (flights of at least ``MIN_FLIGHT_TIME``
    that end in a touchdown) of the knee's mean ``kp`` over the ``KNEE_WINDOW`` before touchdown.
    ``knee_kp_at_push_off``: the median over the hops of the knee's peak ``kp`` over the ``KNEE_WINDOW``
    of stance before the lift-off that starts them. NaN without such a hop, or where the steps carry no
    joint stiffness (a task-space command's ``kx``).
    """
    window = max(1, round(KNEE_WINDOW / dt))
    knee = HopperEnv.joint_names.index("knee")
    if not infos or any("kp" not in info for info in infos):
        return {"knee_kp_before_touchdown": float("nan"), "knee_kp_at_push_off": float("nan")}
    kp = np.array([info["kp"][knee] for info in infos], dtype=float)
    landed = hops(infos, dt)
    before_touchdown = [kp[max(flight.stop - window, flight.start):flight.stop].mean()
                        for _, flight, after in landed if after is not None]
    push_off = [kp[max(flight.start - window, before.start):flight.start].max()
                for before, flight, _ in landed if before is not None]
    return {"knee_kp_before_touchdown": float(np.median(before_touchdown)) if before_touchdown else float("nan"),
            "knee_kp_at_push_off": float(np.median(push_off)) if push_off else float("nan")}


def landing_ratios(infos: list[dict[str, Any]], dt: float, curve: tuple[np.ndarray, np.ndarray]) -> list[float]:
    """Each hop's landing: its peak ground force over the passive leg's for the same fall.

    A landing follows a flight of at least ``MIN_FLIGHT_TIME``; its fall is the base's apex in
    that flight minus its height at touchdown (m), its peak the largest ground force of the
    stance that follows (body weights). ``curve`` is ``(falls, peaks)``, as
    :func:`passive_landing_curve` gives: falls strictly increasing, peaks positive and
    non-decreasing; falls outside it take its end values.
    """
    falls, peaks = (np.asarray(values, dtype=float) for values in curve)
    if (falls.ndim != 1 or falls.shape != peaks.shape or len(falls) < 2 or not np.all(np.isfinite(falls))
            or not np.all(np.isfinite(peaks)) or np.any(np.diff(falls) <= 0) or np.any(peaks <= 0)
            or np.any(np.diff(peaks) < 0)):
        raise ValueError("a landing reference curve is two equal-length sequences of at least 2 finite numbers: "
                         f"falls strictly increasing (m) and peaks positive and non-decreasing (body weights); got "
                         f"falls {falls.tolist()} and peaks {peaks.tolist()}")
    base = np.array([info["base_height"] for info in infos])
    force = np.array([info["contact_force"] for info in infos]) / BODY_WEIGHT
    return [force[stance].max() / float(np.interp(base[flight].max() - base[stance.start], falls, peaks))
            for _, flight, stance in hops(infos, dt) if stance is not None]


@functools.lru_cache(maxsize=1)
def passive_landing_curve() -> tuple[np.ndarray, np.ndarray]:
    """The reference for soft landings, from the package's own hopper: ``(falls, peaks)``.

    The leg is held bent (``PASSIVE_POSTURE``) by the hardware's default gains, dropped from
    rest with its foot ``DROP_HEIGHTS`` above the flat ground, and each drop gives the base's
    fall to touchdown (m) and the peak ground force until 0.3 s after it (body weights), at
    1 ms resolution. About a second to compute; cached for the process.
    """
    env = HopperEnv(randomize_ground=False, decimation=1, episode_duration=2.0)
    hip, knee = PASSIVE_POSTURE
    leg = SEGMENT_LENGTH * (np.cos(hip) + np.cos(hip + knee)) + FOOT_RADIUS
    hold = {"q_des": np.array(PASSIVE_POSTURE), "kp": np.full(2, PASSIVE_KP), "kd": np.full(2, PASSIVE_KD),
            "tau_ff": np.zeros(2)}
    falls, peaks = [], []
    for drop in DROP_HEIGHTS:
        env.reset(seed=0)
        for joint, value in ((env._slider, leg + drop), (env.joint_ids[0], hip), (env.joint_ids[1], knee)):
            p.resetJointState(env.robot, joint, value, 0.0, physicsClientId=env._client)
        touchdown, peak = None, 0.0
        for step in range(env.max_episode_steps):
            info = env.step(hold)[4]
            if info["in_contact"] and touchdown is None:
                touchdown = step
                falls.append(leg + drop - info["base_height"])
            if touchdown is not None:
                peak = max(peak, info["contact_force"] / BODY_WEIGHT)
                if step > touchdown + 300:
                    break
        peaks.append(peak)
    env.close()
    return np.array(falls), np.array(peaks)
