"""A second arm on the circle task: the Franka Emika Panda, from ``pybullet_data``'s ``franka_panda/panda.urdf``.

:class:`PandaCircleEnv` pairs the circle task (:class:`~sb3_vic.envs.circle_task.ArmCircleEnv`) with
:data:`PANDA`: the 7 arm joints with Franka's published limits ("Limits for Panda", franka_description's
``joint_limits.yaml``: the URDF's ``<limit>`` tags hold older, wider ones), the fingers fixed, the ``"sphere"``
stylus on the hand, and gains from Franka's own controllers' defaults. Every link's inertia in that URDF is a
placeholder (0.1 kg m^2), so the wrist is much heavier than the real robot's.
"""

from __future__ import annotations

import numpy as np

from sb3_vic.envs.arms import Arm
from sb3_vic.envs.circle_task import ArmCircleEnv

#: rad, Franka's published joint limits
PANDA_JOINT_LIMITS = ((-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973),
                      (2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973))
PANDA_TORQUE_LIMITS = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)  # Nm
PANDA_VELOCITY_LIMITS = (2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61)  # rad/s
#: rad: the stylus pointing down over the table's centre, 0.85 m up (inverse kinematics from franka_ros's ready
#: posture [0, -pi/4, 0, -3 pi/4, 0, pi/2, pi/4], rounded). Of the random starts around it (+-0.3 rad), 25 %, 49 %,
#: 20 % and 4.3 % hold the tool 3-25 cm over a 0.5, 0.8, 0.9 and 1.0 m table (300 draws each)
PANDA_HOME = (0.0, -0.33, 0.0, -2.27, 0.0, 1.94, 0.785)
#: Nm/rad and Nm s/rad: franka_ros's joint impedance example (it too draws a 0.1 m circle)
PANDA_KP = (600.0, 600.0, 600.0, 600.0, 250.0, 150.0, 50.0)
PANDA_KD = (50.0, 50.0, 50.0, 20.0, 20.0, 20.0, 10.0)
#: the KUKA's six circles moved 15 cm toward the base, within the Panda's shorter reach
PANDA_CIRCLES = ((0.40, 0.0, 0.10), (0.50, 0.0, 0.10), (0.45, 0.10, 0.08),
                 (0.45, -0.10, 0.08), (0.40, 0.08, 0.12), (0.50, -0.08, 0.12))
#: the posture term's stiffness, Nm/rad (Isaac Lab's OSC default; franka_ros's Cartesian example uses 0.5-20)
NULLSPACE_KP = 10.0
NULLSPACE_KD = tuple(d / np.sqrt(k) * np.sqrt(NULLSPACE_KP) for k, d in zip(PANDA_KP, PANDA_KD))  # the joints' ratio

PANDA = Arm(
    name="Franka Panda",
    urdf="franka_panda/panda.urdf",
    end_effector="panda_hand",
    nominal_posture=PANDA_HOME,
    joint_gains=PANDA_KP,
    damping_ratio=tuple(d / np.sqrt(k) for k, d in zip(PANDA_KP, PANDA_KD)),
    circles=PANDA_CIRCLES,
    table_center=(0.45, 0.0),
    base_position=(0.0, 0.0, 0.5),
    joint_limits=PANDA_JOINT_LIMITS,
    torque_limits=PANDA_TORQUE_LIMITS,
    velocity_limits=PANDA_VELOCITY_LIMITS,
    fixed_joints=("panda_finger_joint1", "panda_finger_joint2"),
    #: the stylus's centre 14 cm past the hand's frame: its sphere 4 cm beyond the closed fingertips
    sphere_length=0.14,
    max_table_height={"sphere": 1.0},
    #: through the Cartesian command the scripted controller solved KukaCircleHeight-like episodes 3 of 3 at 0.95 of
    #: the log range (pace 0.64-0.85), 2 of 3 at 0.6 (docs/robots.md)
    scripted_stiffness=0.95,
    task_workspace=((0.1, -0.5, 0.5, -1.0, -1.0, -1.0), (0.8, 0.5, 1.3, 1.0, 1.0, 1.0)),
    #: plain: franka_ros's Cartesian impedance example (200 N/m, 10 Nm/rad, damping 2 sqrt(k)); operational:
    #: robosuite's OSC defaults, as the KUKA's
    cartesian_gains={
        "plain": {"kx": (200.0, 200.0, 200.0, 10.0, 10.0, 10.0),
                  "kx_range": ((20.0, 20.0, 20.0, 1.0, 1.0, 1.0), (400.0, 400.0, 400.0, 20.0, 20.0, 20.0)),
                  "damping": 2.0, "nullspace_kp": NULLSPACE_KP,
                  "nullspace_kd": NULLSPACE_KD, "singular_damping": 0.01},
        "operational": {"kx": 150.0, "kx_range": (15.0, 300.0), "damping": 2.0, "nullspace_kp": NULLSPACE_KP,
                        "nullspace_kd": NULLSPACE_KD, "singular_damping": 1e-3},
    },
    #: 2 ms physics steps; friction of about 1 % of the 87 Nm motors (no published figure); libfranka's 1 kHz loop
    reality_gaps={
        "delay 2 ms": {"actuator": {"delay": 1}}, "delay 10 ms": {"actuator": {"delay": 5}},
        "motor 80 %": {"actuator": {"strength": 0.8}},
        "friction": {"actuator": {"coulomb": 0.5, "viscous": 0.2}},
        "all of them (delay 4 ms)": {"actuator": {"delay": 2, "strength": 0.9, "coulomb": 0.5, "viscous": 0.2}},
    },
    actuator_randomization={"delay_range": (0, 2), "strength_range": (0.9, 1.1), "coulomb_range": (0.0, 0.5),
                            "viscous_range": (0.0, 0.2)},
)


class PandaCircleEnv(ArmCircleEnv):
    """The circle task (:class:`~sb3_vic.envs.circle_task.ArmCircleEnv`) on the Franka Panda (:data:`PANDA`), on a
    0.5 m pedestal; only the ``"sphere"`` tool (its flange carries the hand).

    Example:
        >>> env = PandaCircleEnv(tool="sphere")
        >>> env.observation_space.shape, env.tau_max.tolist()[-1]
        ((15,), 12.0)
    """

    arm = PANDA
    camera = {"target": (0.45, 0.0, 0.85), "distance": 1.4, "yaw": 50.0, "pitch": -30.0}
