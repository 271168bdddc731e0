<?xml version="1.0"?>
<!-- Single-leg hopper modelled on the ODRI teststand (Grimminger et al. 2020; Bogdanovic et al. 2020).
     A base on a vertical slider, a 2-DOF leg (hip HFE and knee KFE about the y axis),
     0.16 m segments and a 0.025 m foot sphere: fully stretched, the hip is 0.345 m above the ground.
     Masses: base 0.485 kg, upper leg 0.15 kg, lower leg 0.025 kg, foot 0.007 kg (0.667 kg in all).
     Written for sb3_vic from the numbers in the paper and the robot's public description. -->
<robot name="sb3_vic_hopper">
  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <material name="blue"><color rgba="0.2 0.4 0.8 1"/></material>
  <material name="orange"><color rgba="0.9 0.5 0.1 1"/></material>

  <link name="rail">
    <inertial><origin xyz="0 0 0"/><mass value="0.0"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>

  <joint name="slider" type="prismatic">
    <parent link="rail"/>
    <child link="base"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="3.0" effort="0" velocity="100"/>
  </joint>

  <link name="base">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.485"/>
      <inertia ixx="0.000808" iyy="0.002021" izz="0.002021" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><geometry><box size="0.2 0.1 0.1"/></geometry><material name="grey"/></visual>
    <collision><geometry><box size="0.2 0.1 0.1"/></geometry></collision>
  </link>

  <joint name="hip" type="revolute">
    <parent link="base"/>
    <child link="upper_leg"/>
    <origin xyz="0 0.07 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="2.5" velocity="80"/>
  </joint>

  <link name="upper_leg">
    <inertial>
      <origin xyz="0 0 -0.079"/>
      <mass value="0.15"/>
      <inertia ixx="0.000328" iyy="0.000328" izz="0.0000169" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0 0 -0.08"/><geometry><cylinder radius="0.015" length="0.16"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0 -0.08"/><geometry><cylinder radius="0.015" length="0.16"/></geometry></collision>
  </link>

  <joint name="knee" type="revolute">
    <parent link="upper_leg"/>
    <child link="lower_leg"/>
    <origin xyz="0 0 -0.16"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="2.4" effort="2.5" velocity="80"/>
  </joint>

  <link name="lower_leg">
    <inertial>
      <origin xyz="0 0 -0.08"/>
      <mass value="0.025"/>
      <inertia ixx="0.0000540" iyy="0.0000540" izz="0.00000125" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><origin xyz="0 0 -0.08"/><geometry><cylinder radius="0.01" length="0.16"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0 -0.08"/><geometry><cylinder radius="0.01" length="0.16"/></geometry></collision>
  </link>

  <joint name="foot_fixed" type="fixed">
    <parent link="lower_leg"/>
    <child link="foot"/>
    <origin xyz="0 0 -0.16"/>
  </joint>

  <link name="foot">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.007"/>
      <inertia ixx="0.00000175" iyy="0.00000175" izz="0.00000175" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><geometry><sphere radius="0.025"/></geometry><material name="orange"/></visual>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
</robot>
