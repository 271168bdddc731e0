"""The shared PyBullet world: one joint-impedance command, evaluated at every physics step.

Every action parametrisation of the paper is a special case of the law

    tau = clip(kp * (q_des - q) - kd * dq + tau_ff + tau_comp(q), -tau_lim(dq), tau_lim(dq))

where ``tau_comp`` is the robot's own feedforward (gravity compensation on the arm, zero
on the hopper) and ``tau_lim`` the motor's torque-speed envelope: ``tau_max`` when braking,
``tau_max * max(0, 1 - |dq| / max_joint_velocity)`` when driving the joint in the direction
it already moves (a DC motor at its voltage limit; no envelope if ``max_joint_velocity`` is
None). An :class:`ImpedanceEnv` takes that command as its action (a ``Dict`` of four per-joint
arrays), holds it for ``decimation`` physics steps and re-evaluates the law at each of them.
The wrappers in :mod:`sb3_vic.wrappers` map a policy's ``[-1, 1]`` action onto the command.
An optional actuator model (:mod:`sb3_vic.envs.actuators`) delays the command, scales the motor
torque and adds joint friction; ``info["tau"]`` is the motor's torque at the last physics step,
``info["tau_joint"]`` what the joint received (the same for the ideal actuator).

A robot with a task space (``task_axes``) also takes the task-space command ``{x_des, kx, dx}``
(:mod:`sb3_vic.envs.task_space`), whose law is re-evaluated at every physics step from PyBullet's
Jacobian and then passes the same limits; its ``info`` then carries ``x_des``, ``kx``, ``dx`` and the
measured task coordinates ``x`` in place of ``q_des``, ``kp`` and ``kd`` (:mod:`sb3_vic.commands`).
"""

from __future__ import annotations

import math
import os
import sys
from collections import deque
from collections.abc import Sequence
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
import pybullet as p
from gymnasium import spaces

from sb3_vic.commands import COMMAND_KEY_SET, COMMAND_KEYS, TASK_COMMAND_KEY_SET, TASK_COMMAND_KEYS, is_task_space
from sb3_vic.envs.actuators import ActuatorDraw, ActuatorModel
from sb3_vic.envs.task_space import FORMS, HeldTaskCommand, TaskSpaceLaw, task_torque

IDEAL_ACTUATOR = ActuatorDraw()


#: pybullet's GUI needs a display: without one, "human" is not offered (gymnasium's checkers then skip it)
HAS_DISPLAY = not sys.platform.startswith("linux") or bool(os.environ.get("DISPLAY")
                                                             or os.environ.get("WAYLAND_DISPLAY"))
#: what a robot class must define to be registered (:func:`sb3_vic.registration.register_robot`)
ROBOT_PIECES = ("joint_names", "damping_ratio", "nominal_posture", "control_defaults", "solved_criteria",
                "episode_metrics", "episode_figures")


class ImpedanceEnv(gym.Env[np.ndarray, dict[str, np.ndarray]]):
    """Base class of the robots: a DIRECT PyBullet client and the impedance law.

    Subclasses load their world in :meth:`_build_world`, set the state in
    :meth:`_reset_world` and define the observation and reward terms. Each robot also owns
    what generic code (registration, evaluation, callbacks) asks of it: the class attributes
    below and :meth:`episode_metrics` and :meth:`episode_figures`.

    Args:
        q_low: lower joint position limits, rad, shape ``(n_joints,)``.
        q_high: upper joint position limits, rad, shape ``(n_joints,)``.
        tau_max: torque limit per joint, Nm, scalar or shape ``(n_joints,)``.
        max_joint_velocity: no-load joint speed of the motors, rad/s, or None for no envelope.
        physics_dt: physics time step, s.
        decimation: physics steps per env step (the command is held that long).
        episode_duration: simulated seconds after which an episode is truncated.
        divergence_velocity: joint speed (rad/s) beyond which the simulation counts as diverged:
            the episode is then truncated with ``info["diverged"] = True``.
        actuator: an actuator model between the law and the joints (:mod:`sb3_vic.envs.actuators`:
            command delay, motor strength, Coulomb and viscous friction, fixed or drawn at each
            reset), e.g. ``{"delay": 1, "strength_range": (0.8, 1.2)}``; ``"randomized"``: the robot's
            :attr:`actuator_randomization` preset, for training; None: ideal.
        render_mode: ``None`` (DIRECT), ``"human"`` (GUI) or ``"rgb_array"`` (offscreen).
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["human", "rgb_array"] if HAS_DISPLAY else ["rgb_array"],
                                          "render_fps": 30}
    #: the actuated joints' names, in command order
    joint_names: ClassVar[tuple[str, ...]]
    #: ``kd / sqrt(kp)`` the PD parametrisations use unless given damping: scalar or per joint
    damping_ratio: ClassVar[float | tuple[float, ...]]
    #: joint positions (rad) the ``"nominal"`` target map centres on
    nominal_posture: ClassVar[tuple[float, ...]]
    #: class attributes a subclass must set because others come from them (the arm task's ``arm``), each with the
    #: line that says how: registration names them in place of the pieces they give
    settings: ClassVar[dict[str, str]] = {}
    #: default kwargs of each parametrisation ("Torque", "FixedGain", "VariableGain") and of "Tracking"
    control_defaults: ClassVar[dict[str, dict[str, Any]]]
    #: robot kwargs that every registered id of the robot takes as its defaults, over the constructor's (the
    #: task as the package poses it; a constructed env keeps the constructor's)
    task_defaults: ClassVar[dict[str, Any]] = {}
    #: ``evaluate --reality-gap``: actuator perturbations (:mod:`~sb3_vic.envs.actuators`) by label
    reality_gaps: ClassVar[dict[str, dict[str, Any]]] = {
        "delay 1 step": {"actuator": {"delay": 1}}, "delay 4 steps": {"actuator": {"delay": 4}},
        "motor 80 %": {"actuator": {"strength": 0.8}}}
    #: ``actuator="randomized"`` (training under randomised actuators): ranges drawn at each reset
    #: (:mod:`~sb3_vic.envs.actuators`); kept apart from :attr:`reality_gaps`, which test outside them
    actuator_randomization: ClassVar[dict[str, Any]] = {}
    #: the learner ``python -m sb3_vic.train`` uses when ``--algo`` is left out (docs/training.md)
    default_algo: ClassVar[str] = "td3"
    #: the backend it uses when ``--backend`` is left out: ``"sb3"``, or ``"sbx"`` where SBX is installed
    #: (without SBX it falls back to SB3 and says so)
    default_backend: ClassVar[str] = "sb3"
    #: hyperparameters by learner (an rl_zoo3 entry each) for ids that the packaged zoo configs do not list (a
    #: robot of the user's); where a learner has none here, its packaged config's :attr:`zoo_default_entry`
    zoo_entries: ClassVar[dict[str, dict[str, Any]]] = {}
    #: the packaged zoo config's entry that an id of this robot kind takes where the file lists no entry for it
    #: (``"default"``, the hopper's; ``"default-arm"`` for every arm on the circle task)
    zoo_default_entry: ClassVar[str] = "default"
    #: minutes the default command (default learner and budget) took here, by backend, on one core of a
    #: 2-core CPU with another training beside it; printed when a run starts with the defaults
    default_run_minutes: ClassVar[dict[str, float]] = {}
    #: "solved", as ``{metric: (op, threshold)}`` with op ``"<"``, ``"<="``, ``">"`` or ``">="``: all must hold
    solved_criteria: ClassVar[dict[str, tuple[str, float]]]
    #: the task-space axes' names (the task-space command has one entry per axis); empty: no task space
    task_axes: ClassVar[tuple[str, ...]] = ()
    #: what the task coordinates are, in words (policy.json of an exported Cartesian policy states it)
    task_frame: ClassVar[str] = ""
    #: the task axes a Cartesian parametrisation can command (its ``axes`` kwarg), by name, the first the default;
    #: the other axes are held at the nominal pose with fixed gains
    task_axis_sets: ClassVar[dict[str, tuple[int, ...]]] = {}
    #: the box (m or rad, ``(low, high)`` per task axis) that task-space targets stay in
    task_workspace: ClassVar[tuple[tuple[float, ...], tuple[float, ...]]] = ((), ())
    #: the task-space law's form (``"plain"`` or ``"operational"``) a Cartesian parametrisation uses unless given one
    default_task_form: ClassVar[str] = "plain"
    #: per form, the Cartesian parametrisations' default gains: ``kx`` and ``kx_range`` (per task axis), ``damping``
    #: (``dx / sqrt(kx)`` per task axis), ``nullspace_kp`` and ``nullspace_kd`` (per joint) and ``singular_damping``
    cartesian_gains: ClassVar[dict[str, dict[str, Any]]] = {}
    #: camera for ``rgb_array``: target (m), distance (m), yaw and pitch (deg)
    camera: ClassVar[dict[str, Any]] = {"target": (0.0, 0.0, 0.3), "distance": 1.2, "yaw": 0.0, "pitch": -10.0}

    def __init__(
        self,
        *,
        q_low: np.ndarray,
        q_high: np.ndarray,
        tau_max: float | np.ndarray,
        max_joint_velocity: float | None,
        physics_dt: float,
        decimation: int,
        episode_duration: float,
        divergence_velocity: float = 1000.0,
        actuator: dict[str, Any] | str | None = None,
        render_mode: str | None = None,
    ) -> None:
        if render_mode == "human" and not HAS_DISPLAY:
            # pybullet's GUI would print "cannot connect to X server" and end the whole process
            raise ValueError("render_mode='human' opens pybullet's GUI, which needs a display, and none is set "
                             "($DISPLAY); use render_mode='rgb_array' for offscreen frames")
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode={render_mode!r} is not supported; use None, 'human' or 'rgb_array'")
        if isinstance(decimation, bool) or not isinstance(decimation, (int, np.integer)) or decimation < 1:
            raise ValueError(f"decimation must be an integer >= 1, got {decimation!r}")
        if not np.isfinite(episode_duration) or episode_duration <= 0:
            raise ValueError(f"episode_duration must be a positive number of seconds, got {episode_duration!r}")
        if not divergence_velocity > 0:
            raise ValueError(f"divergence_velocity must be > 0 rad/s, got {divergence_velocity!r}")
        self.divergence_velocity = float(divergence_velocity)
        if isinstance(actuator, str):
            if actuator != "randomized":
                raise ValueError(f"actuator must be a dict such as {{'delay': 1, 'strength_range': (0.8, 1.2)}}, "
                                 f"'randomized' (the robot's actuator_randomization preset) or None, got {actuator!r}")
            if not self.actuator_randomization:
                raise ValueError(f"actuator='randomized' draws from the robot's actuator_randomization preset, and "
                                 f"{type(self).__name__} declares none")
            actuator = self.actuator_randomization
        self.actuator_model = ActuatorModel(actuator)
        self.actuator = IDEAL_ACTUATOR  # this episode's, drawn at each reset
        self.q_low = np.asarray(q_low, dtype=np.float64)
        self.q_high = np.asarray(q_high, dtype=np.float64)
        self.n_joints = self.q_low.shape[0]
        if len(self.joint_names) != self.n_joints or len(self.nominal_posture) != self.n_joints:
            raise ValueError(f"{type(self).__name__} has {self.n_joints} joints but {len(self.joint_names)} "
                             f"joint_names and a nominal_posture of {len(self.nominal_posture)}")
        self.tau_max = np.broadcast_to(np.asarray(tau_max, dtype=np.float64), (self.n_joints,)).copy()
        if not np.all(np.isfinite(self.tau_max) & (self.tau_max > 0)):
            raise ValueError(f"tau_max must be finite and > 0, got {tau_max!r}")
        if max_joint_velocity is not None and not (np.isfinite(max_joint_velocity) and max_joint_velocity > 0):
            raise ValueError(f"max_joint_velocity must be None or finite and > 0, got {max_joint_velocity!r}")
        self.max_joint_velocity = None if max_joint_velocity is None else float(max_joint_velocity)
        self.physics_dt = float(physics_dt)
        self.decimation = int(decimation)
        self.dt = self.physics_dt * self.decimation
        self.episode_duration = float(episode_duration)
        self.max_episode_steps = int(round(self.episode_duration / self.dt))
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": int(round(1.0 / self.dt))}

        n = self.n_joints
        self.action_space = spaces.Dict(
            {
                "q_des": spaces.Box(self.q_low, self.q_high, dtype=np.float64),
                "kp": spaces.Box(0.0, np.inf, (n,), dtype=np.float64),
                "kd": spaces.Box(0.0, np.inf, (n,), dtype=np.float64),
                "tau_ff": spaces.Box(-self.tau_max, self.tau_max, dtype=np.float64),
            }
        )
        self._client = p.connect(p.GUI if render_mode == "human" else p.DIRECT)
        p.setTimeStep(self.physics_dt, physicsClientId=self._client)
        p.setGravity(0.0, 0.0, -9.81, physicsClientId=self._client)
        self.robot, self.joint_ids = self._build_world()
        self._free_default_motors()
        for link in range(-1, p.getNumJoints(self.robot, physicsClientId=self._client)):
            p.changeDynamics(self.robot, link, linearDamping=0.0, angularDamping=0.0, jointDamping=0.0,
                             physicsClientId=self._client)
        self._speed_limit = math.inf if self.max_joint_velocity is None else self.max_joint_velocity
        self._tau_max_list = self.tau_max.tolist()
        self._q_nominal = np.asarray(self.nominal_posture, dtype=np.float64)
        self._no_feedforward = [0.0] * n
        self._step_count = 0
        self._has_reset = False  # the world is only set up by reset(), as gymnasium's API requires
        self.task_law: TaskSpaceLaw | None = None  # set by a Cartesian parametrisation (use_task_law)
        self._law_diverged = False
        self._hold_zero_command()

    def _free_default_motors(self) -> None:
        """Switch off pybullet's default velocity motor of every revolute and prismatic joint of the robot (the
        actuated ones and passive ones such as the hopper's slider): left on, it holds a joint still against the
        law's torques, silently."""
        cid = self._client
        movable = [j for j in range(p.getNumJoints(self.robot, physicsClientId=cid))
                   if p.getJointInfo(self.robot, j, physicsClientId=cid)[2] in (p.JOINT_REVOLUTE, p.JOINT_PRISMATIC)]
        p.setJointMotorControlArray(self.robot, movable, p.VELOCITY_CONTROL, forces=[0.0] * len(movable),
                                    physicsClientId=cid)

    # --- subclass interface -------------------------------------------------------------
    def _build_world(self) -> tuple[int, list[int]]:
        """Load the robot and scene; return the robot's body id and its actuated joint ids, in ``joint_names``
        order. (The base class then switches pybullet's default joint motors off.)"""
        raise NotImplementedError

    def _reset_world(self) -> None:
        """Put the robot and scene in a new initial state, drawing from ``self.np_random``."""
        raise NotImplementedError

    def _observe(self) -> np.ndarray:
        raise NotImplementedError

    def _reward_terms(self) -> dict[str, float]:
        """The reward of the env step just taken, term by term; the reward is their sum."""
        raise NotImplementedError

    def _feedforward_torque(self, q: list[float]) -> Sequence[float]:
        """The robot's own feedforward torque at joint positions ``q`` (rad): Nm, one per joint,
        added under every parametrisation (none by default)."""
        return self._no_feedforward

    def _task_kinematics(self, q: list[float]) -> tuple[list[float], np.ndarray]:
        """The task coordinates at joint positions ``q`` (rad) (one per task axis, m or rad) and their
        Jacobian (PyBullet's, shape ``(n_axes, n_joints)``), for a robot with ``task_axes``. The joints must be
        at ``q`` in the simulation (as at every physics step)."""
        raise NotImplementedError(f"{type(self).__name__} defines no task space (task_axes)")

    def _task_error(self, x_des: np.ndarray, x: list[float]) -> np.ndarray:
        """``x_des - x`` per task axis (robots with orientation axes override it)."""
        return x_des - np.asarray(x)

    def _joint_space_inertia(self, q: list[float]) -> np.ndarray:
        """The actuated joints' mass matrix at ``q`` (kg m^2, ``(n_joints, n_joints)``), for the operational form."""
        return np.asarray(p.calculateMassMatrix(self.robot, list(q), physicsClientId=self._client))

    def _read_state(self) -> None:
        """Read the world once after an env step's physics (and after reset), for observation,
        reward and info; subclasses extend it with what they need. ``_q`` and ``_dq`` are lists."""
        self._q, self._dq = self._joint_lists()

    def _before_env_step(self) -> None:
        """Called once per env step, before the physics steps (e.g. to move the ground)."""

    def _after_physics_step(self, tau: list[float]) -> None:
        """Called after each physics step with the torque it applied (Nm; e.g. to record contact forces)."""

    def _step_info(self) -> dict[str, Any]:
        """Robot-specific entries of the step's ``info``."""
        return {}

    @classmethod
    def episode_metrics(cls, infos: list[dict[str, Any]], dt: float) -> dict[str, float]:
        """The robot's metrics of one episode from its steps' ``info`` (``dt``: the env step, s)."""
        raise NotImplementedError

    @classmethod
    def episode_figures(cls, episodes: dict[str, list[dict[str, Any]]], dt: float) -> dict[str, Any]:
        """Figures (``{file name: matplotlib Figure}``) of one episode per policy, keyed by the policy's
        name; the first figure is the one TensorBoard shows at each evaluation."""
        raise NotImplementedError

    @classmethod
    def robustness(cls, env_kwargs: dict[str, Any]) -> dict[str, dict[str, Any]]:
        """``evaluate --robustness``: env kwargs by label, across the uncertainty of the task that
        ``env_kwargs`` pose (the evaluated env's kwargs, the id's defaults included); none by default."""
        return {}

    @classmethod
    def solved(cls, metrics: dict[str, float]) -> bool:
        """Whether an episode's ``metrics`` meet every one of :attr:`solved_criteria` (NaN never does)."""
        compare = {"<": np.less, "<=": np.less_equal, ">": np.greater, ">=": np.greater_equal}
        return all(bool(compare[op](metrics[name], threshold)) for name, (op, threshold) in cls.solved_criteria.items())

    # --- the impedance law --------------------------------------------------------------
    def _joint_lists(self) -> tuple[list[float], list[float]]:
        states = p.getJointStates(self.robot, self.joint_ids, physicsClientId=self._client)
        return [s[0] for s in states], [s[1] for s in states]

    @property
    def measured_q(self) -> np.ndarray:
        """Joint positions (rad, shape ``(n_joints,)``) read after the last step or reset."""
        return np.array(self._q)

    @property
    def measured_x(self) -> np.ndarray:
        """Task coordinates (m or rad, shape ``(n_axes,)``) after the last step or reset."""
        return np.array(self._task_kinematics(self._q)[0])

    def task_coordinates(self, q: Sequence[float]) -> np.ndarray:
        """Task coordinates (shape ``(n_axes,)``) at joint positions ``q`` (rad); the joints are put back."""
        cid, body = self._client, self.robot
        saved = p.getJointStates(body, self.joint_ids, physicsClientId=cid)
        for joint, value in zip(self.joint_ids, q):
            p.resetJointState(body, joint, float(value), 0.0, physicsClientId=cid)
        x = np.array(self._task_kinematics(list(q))[0])
        for joint, state in zip(self.joint_ids, saved):
            p.resetJointState(body, joint, state[0], state[1], physicsClientId=cid)
        return x

    def use_task_law(self, law: TaskSpaceLaw) -> None:
        """Evaluate task-space commands with ``law`` (set by a Cartesian parametrisation when it wraps the env)."""
        if not self.task_axes:
            raise TypeError(f"{type(self).__name__} defines no task space (task_axes), so it takes no task-space "
                            "command")
        if law.form not in FORMS:
            raise ValueError(f"form must be one of {', '.join(map(repr, FORMS))}, got {law.form!r}")
        self.task_law = law
        self._command = self._zero_task_command()

    def joint_state(self) -> tuple[np.ndarray, np.ndarray]:
        """Actuated joint positions (rad) and velocities (rad/s), each shape ``(n_joints,)``."""
        q, dq = self._joint_lists()
        return np.array(q), np.array(dq)

    def _hold_command(self, action: dict[str, np.ndarray]) -> None:
        """Validate ``action`` and hold it: ``_command`` for info, ``_held`` for the physics steps' law."""
        if isinstance(action, dict) and action.keys() == TASK_COMMAND_KEY_SET and self.task_law is not None:
            self._hold_task_command(action)
            return
        if not isinstance(action, dict) or action.keys() != COMMAND_KEY_SET:
            got = sorted(action) if isinstance(action, dict) else type(action).__name__
            task = (f" or, for the task-space law, {list(TASK_COMMAND_KEYS)}" if self.task_law is not None else "")
            raise ValueError(f"the command must be a dict with keys {list(COMMAND_KEYS)}{task}, got {got}")
        stacked = _stacked_command(action, COMMAND_KEYS, self.n_joints, "command", f"shape ({self.n_joints},)")
        if np.any(stacked[1:3] < 0):
            raise ValueError(f"gains must be >= 0, got kp={stacked[1]}, kd={stacked[2]}")
        self._command = dict(zip(COMMAND_KEYS, stacked))  # rows of a fresh array: safe to hand out in info
        self._held = list(zip(*stacked.tolist(), self._tau_max_list))

    def _hold_task_command(self, action: dict[str, np.ndarray]) -> None:
        stacked = _stacked_command(action, TASK_COMMAND_KEYS, len(self.task_axes), "task-space command",
                                   f"one per axis of {self.task_axes}")
        if np.any(stacked[1:] < 0):
            raise ValueError(f"task-space gains must be >= 0, got kx={stacked[1]}, dx={stacked[2]}")
        self._command = dict(zip(TASK_COMMAND_KEYS, stacked))
        self._held = HeldTaskCommand(*stacked)

    def _zero_task_command(self) -> dict[str, np.ndarray]:
        """What ``info`` reports of a task-space env before its first command: targets at the measured
        coordinates, zero gains (the held command is the zero joint command: gravity compensation only)."""
        zeros = np.zeros(len(self.task_axes))
        x = self.measured_x if self._has_reset else zeros
        return {"x_des": x, "kx": zeros, "dx": zeros.copy()}

    def _hold_zero_command(self) -> None:
        self._hold_command(dict(zip(COMMAND_KEYS, np.zeros((len(COMMAND_KEYS), self.n_joints)))))
        self._tau = self._tau_joint = [0.0] * self.n_joints

    # --- gymnasium API ------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        self._step_count = 0
        self._hold_zero_command()
        self.actuator = self.actuator_model.draw(self.np_random)
        # the commands of the last ``delay + 1`` physics steps; the law uses the oldest
        self._recent_commands = deque([self._held] * (self.actuator.delay + 1), maxlen=self.actuator.delay + 1)
        self._reset_world()
        self._read_state()
        self._has_reset = True
        if self.task_law is not None:
            self._command = self._zero_task_command()
        return self._observe(), self._info()

    def step(self, action: dict[str, np.ndarray]):
        if not self._has_reset:
            raise RuntimeError(f"call reset() before step(): {type(self).__name__} sets up its world in reset")
        self._hold_command(action)
        self._before_env_step()
        actuator, recent = self.actuator, self._recent_commands
        v_max = self._speed_limit if actuator.max_joint_velocity is None else actuator.max_joint_velocity
        cid, body, joints = self._client, self.robot, self.joint_ids
        self._law_diverged = False
        for _ in range(self.decimation):
            q, dq = self._joint_lists()
            recent.append(self._held)
            held = recent[0]
            if held.__class__ is HeldTaskCommand:
                law = self._task_space_law(held, q, dq, v_max)
            else:
                law = impedance_law(held, q, dq, self._feedforward_torque(q), v_max)
            tau = [actuator.strength * t for t in law]
            tau_joint = actuator.joint_torque(tau, dq)
            p.setJointMotorControlArray(body, joints, p.TORQUE_CONTROL, forces=tau_joint, physicsClientId=cid)
            p.stepSimulation(physicsClientId=cid)
            self._after_physics_step(tau)
        self._tau, self._tau_joint = tau, tau_joint
        self._step_count += 1
        self._read_state()
        obs = self._observe()
        v = self.divergence_velocity
        diverged = self._law_diverged or not (np.isfinite(obs).all() and all(abs(x) < v for x in self._dq))
        if diverged:
            terms = {name: 0.0 for name in self._reward_terms()}
            obs = np.nan_to_num(obs, nan=0.0, posinf=0.0, neginf=0.0)
        else:
            terms = self._reward_terms()
        truncated = diverged or self._step_count >= self.max_episode_steps
        info = self._info()
        info["reward_terms"] = terms
        info["diverged"] = diverged
        return obs, float(sum(terms.values())), False, truncated, info

    def _task_space_law(self, held: HeldTaskCommand, q: list[float], dq: list[float],
                        max_joint_velocity: float) -> list[float]:
        """The task-space law's torque at one physics step (Nm per joint), limited as the joint law's; zero
        torques, and the episode marked diverged, where it is not finite (a degenerate Jacobian)."""
        law = self.task_law
        x, jacobian = self._task_kinematics(q)
        inertia = self._joint_space_inertia(q) if law.form == "operational" else None
        torque = task_torque(law, held, self._task_error(held.x_des, x), jacobian, np.array(q), np.array(dq),
                             self._q_nominal, inertia).tolist()
        if not all(map(math.isfinite, torque)):
            self._law_diverged = True
            torque = self._no_feedforward
        feedforward = [(0.0, 0.0, 0.0, t, limit) for t, limit in zip(torque, self._tau_max_list)]
        return impedance_law(feedforward, q, dq, self._feedforward_torque(q), max_joint_velocity)

    def _info(self) -> dict[str, Any]:
        c = self._command
        if is_task_space(c):
            command = {"x_des": c["x_des"], "kx": c["kx"], "dx": c["dx"], "x": self.measured_x}
        else:
            command = {"q_des": c["q_des"], "kp": c["kp"], "kd": c["kd"]}
        return {**command, "q": np.array(self._q), "tau": np.array(self._tau),
                "tau_joint": np.array(self._tau_joint), **self._step_info()}

    def render(self) -> np.ndarray | None:
        """An RGB frame, shape ``(240, 320, 3)`` uint8, in ``rgb_array`` mode; ``None`` otherwise."""
        if self.render_mode != "rgb_array":
            return None
        cam = self.camera
        view = p.computeViewMatrixFromYawPitchRoll(cam["target"], cam["distance"], cam["yaw"], cam["pitch"], 0.0, 2,
                                                   physicsClientId=self._client)
        proj = p.computeProjectionMatrixFOV(60.0, 320 / 240, 0.01, 10.0, physicsClientId=self._client)
        _, _, rgba, _, _ = p.getCameraImage(320, 240, view, proj, renderer=p.ER_TINY_RENDERER,
                                            physicsClientId=self._client)
        return np.asarray(rgba, dtype=np.uint8).reshape(240, 320, 4)[:, :, :3]

    def close(self) -> None:
        if getattr(self, "_client", None) is not None and p.isConnected(self._client):
            p.disconnect(self._client)
        self._client = None

    def __getstate__(self) -> dict[str, Any]:
        # A copy would share this env's PyBullet server (and disconnect it when collected).
        raise TypeError(f"a {type(self).__name__} owns a PyBullet server and cannot be copied or pickled; "
                        "make another with gym.make (or pickle a function that makes one)")

    def __del__(self) -> None:
        # An env dropped without close() would keep its PyBullet server (about 30 MB) until the
        # process ends: a loop of ``gym.make(id).action_space`` ran out of memory. At interpreter
        # exit the module may already be torn down; the server then goes with the process.
        try:
            self.close()
        except Exception:  # noqa: BLE001 (at exit ``p`` may be None, so even ``p.error`` cannot be named)
            pass


def impedance_law(
    held: Sequence[tuple[float, float, float, float, float]],
    q: Sequence[float],
    dq: Sequence[float],
    tau_comp: Sequence[float],
    max_joint_velocity: float,
) -> list[float]:
    """The module docstring's law: one torque per joint, Nm.

    Args:
        held: the command per joint, ``(q_des, kp, kd, tau_ff, tau_max)`` (rad, Nm/rad, Nm s/rad, Nm, Nm).
        q: joint positions, rad.
        dq: joint velocities, rad/s.
        tau_comp: the robot's own feedforward torque, Nm.
        max_joint_velocity: the motors' no-load speed, rad/s; ``math.inf`` for no envelope.

    It runs at every physics step on plain floats: the same law in NumPy cost 25 us a call
    against 1.3-2.9, 12 % of a TD3 training step on the hopper (``benchmarks/law_cost.py``).
    """
    tau = []
    for (q_des, kp, kd, tau_ff, tau_max), qi, dqi, ci in zip(held, q, dq, tau_comp):
        t = kp * (q_des - qi) - kd * dqi + tau_ff + ci
        if t * dqi > 0.0:  # driving the joint the way it moves: the torque-speed envelope
            limit = tau_max * (1.0 - (dqi if dqi > 0.0 else -dqi) / max_joint_velocity)
            if limit < 0.0:
                limit = 0.0
        else:
            limit = tau_max
        tau.append(limit if t > limit else -limit if t < -limit else t)
    return tau


def _stacked_command(action: dict[str, Any], keys: tuple[str, ...], n: int, name: str, shape: str) -> np.ndarray:
    """``action``'s entries as the rows of one float array, shape ``(len(keys), n)``; ValueError unless each is ``n``
    finite numbers."""
    try:
        stacked = np.array([action[key] for key in keys], dtype=np.float64)
    except (TypeError, ValueError):
        stacked = None
    if stacked is None or stacked.shape != (len(keys), n):
        shapes = {key: _shape_of(action[key]) for key in keys}
        raise ValueError(f"each {name} entry must be {n} numbers ({shape}), got shapes {shapes} in {action!r}")
    if not np.isfinite(stacked).all():
        bad = [key for key, row in zip(keys, stacked) if not np.isfinite(row).all()]
        raise ValueError(f"{name} entries must be finite, got {({key: action[key] for key in bad})}")
    return stacked


def _shape_of(value: Any) -> tuple[int, ...] | str:
    """``np.shape(value)``, or ``"ragged"`` for nested sequences of unequal lengths."""
    try:
        return np.shape(value)
    except ValueError:
        return "ragged"
