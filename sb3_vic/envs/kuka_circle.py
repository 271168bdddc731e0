"""The paper's arm: a 7-DOF KUKA drawing a circle on a table with a force target (Bogdanovic et al. 2020, section V).

:class:`KukaCircleEnv` pairs the circle task (:class:`~sb3_vic.envs.circle_task.ArmCircleEnv`) with the KUKA
LWR 4+ (:data:`KUKA_LWR`: its limits applied to pybullet's ``kuka_iiwa`` model).
"""

from __future__ import annotations

import numpy as np

from sb3_vic.envs.arms import Arm
from sb3_vic.envs.circle_task import ArmCircleEnv

# KUKA LWR 4+ limits, applied to pybullet's kuka_iiwa model.
LWR_JOINT_LIMITS = np.deg2rad([170.0, 120.0, 170.0, 120.0, 170.0, 120.0, 170.0])  # rad, symmetric
LWR_TORQUE_LIMITS = np.array([176.0, 176.0, 100.0, 100.0, 100.0, 38.0, 38.0])  # Nm
LWR_VELOCITY_LIMITS = np.deg2rad([110.0, 110.0, 128.0, 128.0, 204.0, 184.0, 184.0])  # rad/s
BASE_HEIGHT = 0.5  # m, the arm stands on a pedestal so that 0.8-1.0 m tables are in reach
HOME = np.array([0.0, 0.6, 0.0, -1.4, 0.0, 1.1, 0.0])  # rad: the tool points down over the table
TOOL_OFFSET = 0.045  # m, from the last link's frame to the flange's face (the flat tool's tip), along its z axis
#: m, from the flange's face to the ``"sphere"`` stylus's centre, so that it, not the 5 cm flange rim, touches the
#: table up to about 70 deg of tilt
SPHERE_TOOL_LENGTH = 0.12
#: the six circles (centre x, centre y, radius; m) of the ``circle`` kwarg
CIRCLES = ((0.55, 0.0, 0.10), (0.65, 0.0, 0.10), (0.60, 0.10, 0.08),
           (0.60, -0.10, 0.08), (0.55, 0.08, 0.12), (0.65, -0.08, 0.12))
#: per-joint ``kd / sqrt(kp)`` for critical damping, 2 sqrt(M_jj) at HOME (kg m^2 diagonal of
#: the mass matrix: 1.63, 2.27, 0.53, 0.52, 0.018, 0.011, 0.0006)
KUKA_DAMPING = (2.5, 3.0, 1.5, 1.5, 0.27, 0.2, 0.05)
#: default fixed stiffness per joint, Nm/rad; the variable range is 1/10 to 2x of it
KUKA_KP = (300.0, 300.0, 150.0, 150.0, 50.0, 30.0, 10.0)

KUKA_LWR = Arm(
    name="KUKA LWR 4+",
    urdf="kuka_iiwa/model.urdf",
    end_effector="lbr_iiwa_link_7",
    nominal_posture=tuple(HOME.tolist()),
    joint_gains=KUKA_KP,
    damping_ratio=KUKA_DAMPING,
    circles=CIRCLES,
    table_center=(0.6, 0.0),
    base_position=(0, 0, BASE_HEIGHT),
    joint_limits=(tuple(-LWR_JOINT_LIMITS), tuple(LWR_JOINT_LIMITS)),
    torque_limits=tuple(LWR_TORQUE_LIMITS),
    velocity_limits=tuple(LWR_VELOCITY_LIMITS),
    joint_labels=("a1", "a2", "a3", "a4", "a5", "a6", "a7"),  # KUKA's axis names
    flange_offset=TOOL_OFFSET,
    sphere_length=TOOL_OFFSET + SPHERE_TOOL_LENGTH,
    #: m, per tool; above it the arm's random starts rarely hold the tool tip 3-25 cm over the table (flange: 4.8 %
    #: of the draws at 1.1 m, 58 % at 0.8 m, 7 % at 0.5 m, and at 1.2 m 19 of 20 resets found none in 100 draws;
    #: the sphere's tip hangs 13.5 cm lower: 3.3 % at 1.0 m, 0.75 % at 1.05 m, 38 % at 0.5 m)
    max_table_height={"flange": 1.1, "sphere": 1.0},
    #: over the table's reach, below the shoulder, and within 1 rad of the tool pointing down
    task_workspace=((0.2, -0.6, 0.5, -1.0, -1.0, -1.0), (1.0, 0.6, 1.4, 1.0, 1.0, 1.0)),
    #: plain: 500 N/m, 50 Nm/rad about the horizontal axes and 10 about the tool's (whose inertia is 0.001 kg m^2,
    #: as joint a7's Kp 10), the variable range 1/10 to 2x of it (as the joint one); damping ``dx / sqrt(kx)`` 2
    #: (0.5 and 0.05 on the rotations): critical damping of the task-space inertia at HOME (2 sqrt(Lambda_ii): 5.6,
    #: 3.7, 4.1, 0.93, 1.4, 0.063) chattered at the physics rate through the light wrist (a6 flipping between
    #: +-38 Nm every 2 ms step), these did not, and pressed with K d to 0.3 % (docs/TASK_SPACE.md); the posture
    #: term 10 Nm/rad with the joints' damping ratio. Operational: robosuite's OSC defaults (kp 150 1/s^2, limits
    #: to 300, critical damping 2 sqrt(kp)) and posture term (10 Nm/rad); singular_damping 1e-3 1/kg, 1 % of
    #: Lambda^-1's smallest eigenvalue at HOME (0.1 1/kg)
    cartesian_gains={
        "plain": {"kx": (500.0, 500.0, 500.0, 50.0, 50.0, 10.0),
                  "kx_range": ((50.0, 50.0, 50.0, 5.0, 5.0, 1.0), (1000.0, 1000.0, 1000.0, 100.0, 100.0, 20.0)),
                  "damping": (2.0, 2.0, 2.0, 0.5, 0.5, 0.05), "nullspace_kp": 10.0,
                  "nullspace_kd": tuple(np.sqrt(10.0) * np.asarray(KUKA_DAMPING)), "singular_damping": 0.01},
        "operational": {"kx": 150.0, "kx_range": (15.0, 300.0), "damping": 2.0, "nullspace_kp": 10.0,
                        "nullspace_kd": tuple(np.sqrt(10.0) * np.asarray(KUKA_DAMPING)), "singular_damping": 1e-3},
    },
    #: 2 ms physics steps; friction of about 1 % of the 100-176 Nm motors
    reality_gaps={
        "delay 2 ms": {"actuator": {"delay": 1}}, "delay 10 ms": {"actuator": {"delay": 5}},
        "motor 80 %": {"actuator": {"strength": 0.8}},
        "friction": {"actuator": {"coulomb": 1.0, "viscous": 0.5}},
        "all of them (delay 4 ms)": {"actuator": {"delay": 2, "strength": 0.9, "coulomb": 1.0, "viscous": 0.5}},
    },
    #: ``actuator="randomized"``, per episode: a command delay of 0-4 ms (0-2 physics steps: the FRI interface's
    #: 1-5 ms cycle), motor strength +-10 % (common sim-to-real practice, as Isaac Lab's motor-strength
    #: randomisation) and joint friction up to the reality gap's (about 1 % of the 100-176 Nm motors); the reality
    #: gap's 10 ms delay and 80 % motor lie outside these
    actuator_randomization={"delay_range": (0, 2), "strength_range": (0.9, 1.1), "coulomb_range": (0.0, 1.0),
                            "viscous_range": (0.0, 0.5)},
)


class KukaCircleEnv(ArmCircleEnv):
    """The circle task (:class:`~sb3_vic.envs.circle_task.ArmCircleEnv`, whose docstring gives the observation,
    reward, uncertainties, tools and kwargs) on the KUKA LWR 4+ (:data:`KUKA_LWR`): pybullet's ``kuka_iiwa`` model
    with the LWR's joint, torque and velocity limits, on a 0.5 m pedestal.

    Example:
        >>> env = KukaCircleEnv()
        >>> env.observation_space.shape, env.joint_names[:2]
        ((15,), ('a1', 'a2'))
    """

    arm = KUKA_LWR
    #: the default command's median over seeds 20-22 on SBX (29-37 min) beside another training and the test
    #: suite, on this project's 2-core CPU machine (benchmarks/results/defaults_check/); SB3 takes about 2x
    default_run_minutes = {"sbx": 34.0, "sb3": 68.0}
    camera = {"target": (0.55, 0.0, 0.85), "distance": 1.6, "yaw": 50.0, "pitch": -30.0}
