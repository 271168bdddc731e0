"""Serial arms from their URDF, with what the circle task (:mod:`sb3_vic.envs.circle_task`) needs of each.

An :class:`Arm` names its URDF (a path, or a file inside ``pybullet_data``), the link its tool is fixed to, its
base pose, nominal posture, joint gains and damping, and where on the table its circles lie. Joint, torque and
velocity limits come from the URDF unless given. :meth:`Arm.model_path` writes the URDF the task loads: mesh
paths made absolute, the ``fixed_joints`` (a gripper's fingers) made fixed, and the ``"sphere"`` stylus fixed to
the end effector.
"""

from __future__ import annotations

import functools
import hashlib
import os
import re
import tempfile
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pybullet_data

TOOLS = ("flange", "sphere")
#: the ``tool="sphere"`` stylus: a sphere of this radius (m) at the end of a rod (m, visual only), light (kg);
#: gravity compensation includes it
SPHERE_TOOL_RADIUS = 0.015
SPHERE_TOOL_ROD = 0.12
SPHERE_TOOL_MASS = 0.05
MOVABLE = ("revolute", "prismatic", "continuous")


@dataclass(frozen=True)
class Arm:
    """A serial arm for the circle task.

    Args:
        name: what the docs and errors call it.
        urdf: the URDF's path, or its path inside ``pybullet_data`` (``"kuka_iiwa/model.urdf"``).
        end_effector: the link the tool is fixed to.
        nominal_posture: joint positions (rad) the resets start around (the tool pointing down over the table),
            and the posture term's and the ``"nominal"`` target map's centre.
        joint_gains: the fixed-gain PD's stiffness per joint, Nm/rad (the variable range is 1/10 to 2x of it).
        damping_ratio: ``kd / sqrt(kp)`` per joint.
        circles: the circles of the ``circle`` kwarg, ``(centre x, centre y, radius)`` in m, world frame.
        table_center: the table's centre (x, y), m.
        base_position: where the URDF's base sits, m (a pedestal lifts it so that 0.8-1.0 m tables are in reach).
        joint_limits: ``(low, high)`` per joint, rad; None: the URDF's.
        torque_limits: per joint, Nm; None: the URDF's efforts.
        velocity_limits: per joint, rad/s; None: the URDF's velocities.
        fixed_joints: movable joints of the URDF made fixed at their zero position (a gripper's fingers).
        joint_labels: what figures and exports call the joints (the maker's names); None: the URDF's.
        flange_offset: m from the end effector's frame to its flat face along its z axis; None: no ``"flange"`` tool.
        sphere_length: m from the end effector's frame to the stylus sphere's centre along its z axis.
        max_table_height: per tool, the highest table (m) over which the arm's random starts hold the tool.
        task_workspace: the box (``(low, high)`` per task axis: m, then rad) that task-space targets stay in;
            None: the reach around the base, above it, and within 1 rad of the nominal orientation.
        scripted_stiffness: the scripted controller's stiffness, as a fraction of the variable range (log scale 0-1).
        control_defaults: the robot attribute of :class:`~sb3_vic.envs.ImpedanceEnv`; empty: from the joint
            gains (:meth:`controls`).
        cartesian_gains: the robot attribute of :class:`~sb3_vic.envs.ImpedanceEnv`; empty: from the joint
            gains (:meth:`cartesian`).
        reality_gaps: the robot attribute of :class:`~sb3_vic.envs.ImpedanceEnv`; empty: none.
        actuator_randomization: the robot attribute of :class:`~sb3_vic.envs.ImpedanceEnv`; empty: none.
    """

    name: str
    urdf: str
    end_effector: str
    nominal_posture: tuple[float, ...]
    joint_gains: tuple[float, ...]
    damping_ratio: tuple[float, ...]
    circles: tuple[tuple[float, float, float], ...]
    table_center: tuple[float, float]
    base_position: tuple[float, float, float] = (0.0, 0.0, 0.5)
    joint_limits: tuple[tuple[float, ...], tuple[float, ...]] | None = None
    torque_limits: tuple[float, ...] | None = None
    velocity_limits: tuple[float, ...] | None = None
    fixed_joints: tuple[str, ...] = ()
    joint_labels: tuple[str, ...] | None = None
    flange_offset: float | None = None
    sphere_length: float = 0.12
    max_table_height: dict[str, float] = field(default_factory=lambda: {"flange": 1.0, "sphere": 1.0})
    task_workspace: tuple[tuple[float, ...], tuple[float, ...]] | None = None
    scripted_stiffness: float = 0.6
    control_defaults: dict[str, dict[str, Any]] = field(default_factory=dict)
    cartesian_gains: dict[str, dict[str, Any]] = field(default_factory=dict)
    reality_gaps: dict[str, dict[str, Any]] = field(default_factory=dict)
    actuator_randomization: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        """One-line ValueErrors, at definition, for what would break the task later: the URDF, the end effector,
        the joint count against the gains and posture, the fixed joints and a table out of reach (beyond an upper
        bound of the reach: the sum of the joints' offsets plus the tool, so a table barely inside it is let
        through, and ``python -m sb3_vic.scripted`` is the exact check)."""
        urdf = _read_urdf(str(self.urdf_path))
        if self.end_effector not in urdf["links"]:
            raise ValueError(f"the end effector {self.end_effector!r} is not a link of {self.urdf_path}; its links are "
                             f"{urdf['links']}")
        movable = [joint["name"] for joint in urdf["joints"]]
        unknown = [name for name in self.fixed_joints if name not in movable]
        if unknown:
            raise ValueError(f"fixed_joints {unknown} are not movable joints of {self.urdf_path}; those are {movable}")
        n = len(self.joints)
        for name in ("nominal_posture", "joint_gains", "damping_ratio"):
            if len(getattr(self, name)) != n:
                raise ValueError(f"{self.name}: {name} has {len(getattr(self, name))} entries, but {self.urdf_path} "
                                 f"has {n} actuated joints ({', '.join(self.urdf_joint_names)})")
        reach = urdf["chain_length"] + self.sphere_length
        for cx, cy, radius in self.circles:
            far = float(np.hypot(np.hypot(cx - self.base_position[0], cy - self.base_position[1]) + radius,
                                 max(self.max_table_height.values()) - self.base_position[2]))
            if far > reach:
                raise ValueError(f"{self.name}: the circle at ({cx}, {cy}) m, radius {radius} m, lies {far:.2f} m from "
                                 f"the base at {self.base_position}, beyond the arm's {reach:.2f} m reach (an upper "
                                 "bound: the sum of its joints' offsets plus the tool; a circle inside it may still "
                                 "be out of reach with the tool pointing down, which the scripted reference shows)")

    def controls(self) -> dict[str, dict[str, Any]]:
        """``control_defaults``, or the recipe every packaged arm takes, on this arm's gains: targets ``q + a * 0.1``
        rad and ``x + a * 5`` cm, the variable range 1/10 to 2x of the joint gains, the tracking weight 1.

        The relative map at 0.1 rad: on KukaCircleHeight with variable gains (TD3, 60k steps, 3 seeds) the final
        evaluation returns were -48 (-85 to -2) against -750 for the joint-range map; HOME +- 0.5 rad scored -9 but
        leaves circle points 1.5-3.1 cm out of reach (docs/TARGET_MAPS.md). The Cartesian targets ``x + a * 5`` cm are
        robosuite's OSC delta cap, as the joint ids' relative map."""
        gains = tuple(float(k) for k in self.joint_gains)
        return self.control_defaults or {
            "Torque": {}, "FixedGain": {"kp": gains, "target_map": "relative", "target_span": 0.1},
            "VariableGain": {"kp_range": (tuple(k / 10 for k in gains), tuple(2.0 * k for k in gains)),
                             "target_map": "relative", "target_span": 0.1},
            "CartesianFixedGain": {"target_map": "relative", "target_span": 0.05},
            "CartesianVariableGain": {"target_map": "relative", "target_span": 0.05}, "Tracking": {"k": 1.0}}

    def cartesian(self) -> dict[str, dict[str, Any]]:
        """``cartesian_gains``, or generic ones: plain 300 N/m and 30 Nm/rad (the range 1/10 to 2x), damping ratio 2,
        a 10 Nm/rad posture term with the joints' damping ratio; operational, robosuite's OSC defaults."""
        if self.cartesian_gains:
            return self.cartesian_gains
        posture_kd = tuple(float(ratio) * np.sqrt(10.0) for ratio in self.damping_ratio)
        kx = (300.0, 300.0, 300.0, 30.0, 30.0, 30.0)
        return {"plain": {"kx": kx, "kx_range": (tuple(k / 10 for k in kx), tuple(2 * k for k in kx)), "damping": 2.0,
                          "nullspace_kp": 10.0, "nullspace_kd": posture_kd, "singular_damping": 0.01},
                "operational": {"kx": 150.0, "kx_range": (15.0, 300.0), "damping": 2.0, "nullspace_kp": 10.0,
                                "nullspace_kd": posture_kd, "singular_damping": 1e-3}}

    def workspace(self) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """``task_workspace``, or the box of the arm's reach around its base, above the base, within 1 rad."""
        if self.task_workspace is not None:
            return self.task_workspace
        reach = _read_urdf(str(self.urdf_path))["chain_length"] + self.sphere_length
        (x, y, z), rotation = self.base_position, 1.0
        return ((x - reach, y - reach, z, -rotation, -rotation, -rotation),
                (x + reach, y + reach, z + reach, rotation, rotation, rotation))

    @property
    def urdf_path(self) -> Path:
        """The URDF file: ``urdf`` itself, or inside ``pybullet_data``."""
        path = Path(self.urdf)
        return path if path.is_absolute() or path.is_file() else Path(pybullet_data.getDataPath()) / self.urdf

    @functools.cached_property
    def joints(self) -> list[dict[str, Any]]:
        """The actuated joints in the URDF's order (name, lower, upper, effort, velocity), fixed joints left out."""
        return [joint for joint in _read_urdf(str(self.urdf_path))["joints"] if joint["name"] not in self.fixed_joints]

    @property
    def urdf_joint_names(self) -> tuple[str, ...]:
        """The actuated joints' names in the URDF, in command order."""
        return tuple(joint["name"] for joint in self.joints)

    @property
    def joint_names(self) -> tuple[str, ...]:
        """What the robot calls its joints: ``joint_labels``, or the URDF's names."""
        return self.joint_labels or self.urdf_joint_names

    def limits(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Lower and upper joint limits (rad), torque limits (Nm) and velocity limits (rad/s), each ``(n_joints,)``."""
        urdf = {key: np.array([joint[key] for joint in self.joints])
                for key in ("lower", "upper", "effort", "velocity")}
        low, high = (np.asarray(bound, dtype=np.float64) for bound in self.joint_limits) if self.joint_limits else (
            urdf["lower"], urdf["upper"])
        torque = urdf["effort"] if self.torque_limits is None else np.asarray(self.torque_limits, dtype=np.float64)
        velocity = urdf["velocity"] if self.velocity_limits is None else np.asarray(self.velocity_limits,
                                                                                   dtype=np.float64)
        return low, high, torque, velocity

    def model_path(self, tool: str) -> str:
        """The URDF the task loads with ``tool``: the original file where nothing needs changing, else one written
        once to the temp directory, named by its content's hash."""
        if tool == "flange" and not self.fixed_joints:
            return str(self.urdf_path)
        text = self.urdf_path.read_text()
        model = self.urdf_path.parent
        for prefix in ('filename="package://', 'filename="meshes/'):  # absolute mesh paths, from the temp directory
            text = text.replace(prefix, f'filename="{model}/' + ("meshes/" if prefix.endswith("meshes/") else ""))
        for joint in self.fixed_joints:
            text = re.sub(rf'(<joint\s+name="{re.escape(joint)}"\s+type=")(\w+)(")', r"\1fixed\3", text)
        if tool == "sphere":
            text = text.replace("</robot>", _sphere_tool(self.end_effector, self.sphere_length), 1)
        digest = hashlib.sha1(text.encode()).hexdigest()[:12]
        stem = re.sub(r"\W+", "_", self.name)
        path = Path(tempfile.gettempdir()) / f"sb3_vic_{stem}_{tool}_{digest}.urdf"
        if not path.exists():  # written to a unique name, then renamed: processes starting together never read half
            with tempfile.NamedTemporaryFile("w", dir=path.parent, suffix=".urdf", delete=False) as file:
                file.write(text)
            os.replace(file.name, path)
        return str(path)


def _sphere_tool(parent: str, length: float) -> str:
    """URDF text of the stylus fixed to ``parent``: a sphere whose centre sits ``length`` m along its z axis, on a
    ``SPHERE_TOOL_ROD`` rod."""
    inertia = 0.4 * SPHERE_TOOL_MASS * SPHERE_TOOL_RADIUS ** 2
    return f"""
  <joint name="sphere_tool_joint" type="fixed">
    <parent link="{parent}"/>
    <child link="sphere_tool"/>
    <origin rpy="0 0 0" xyz="0 0 {length}"/>
  </joint>
  <link name="sphere_tool">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="{SPHERE_TOOL_MASS}"/>
      <inertia ixx="{inertia}" ixy="0" ixz="0" iyy="{inertia}" iyz="0" izz="{inertia}"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 {-SPHERE_TOOL_ROD / 2}"/>
      <geometry><cylinder length="{SPHERE_TOOL_ROD}" radius="0.006"/></geometry>
      <material name="Grey"/>
    </visual>
    <visual>
      <geometry><sphere radius="{SPHERE_TOOL_RADIUS}"/></geometry>
      <material name="Grey"/>
    </visual>
    <collision>
      <geometry><sphere radius="{SPHERE_TOOL_RADIUS}"/></geometry>
    </collision>
  </link>
</robot>"""


@functools.lru_cache(maxsize=None)
def _read_urdf(path: str) -> dict[str, Any]:
    """The URDF at ``path``: its links, its movable joints in file order with their limits, and the summed
    lengths of its joints' offsets (an upper bound of its reach, m); ValueError naming the file."""
    try:
        root = ElementTree.parse(path).getroot()
    except (OSError, ElementTree.ParseError) as error:
        raise ValueError(f"cannot read the URDF {path}: {error}") from None
    joints, chain_length = [], 0.0
    for joint in root.iter("joint"):
        origin = joint.find("origin")
        if origin is not None:
            chain_length += float(np.linalg.norm([float(v) for v in origin.get("xyz", "0 0 0").split()]))
        if joint.get("type") in MOVABLE:
            limit = joint.find("limit")
            given = {} if limit is None else limit.attrib
            joints.append({"name": joint.get("name"), "lower": float(given.get("lower", -np.pi)),
                           "upper": float(given.get("upper", np.pi)), "effort": float(given.get("effort", np.inf)),
                           "velocity": float(given.get("velocity", np.inf))})
    return {"links": [link.get("name") for link in root.iter("link")], "joints": joints, "chain_length": chain_length}
