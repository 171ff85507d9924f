<?xml version="1.0"?>
<!--
  objsearch_base: objsearch_mm without its arm, to carry another arm (a
  robot file's `mount`, docs/robot-format.md). Built into the library like
  objsearch_mm; every name starts with mobile_ so that it does not clash
  with the arm's.

  Frames (metres, radians), as objsearch_mm's:
  - mobile_base_footprint: the root, on the floor at the base centre, x
    forward; the base is virtual (RobotModel moves the root by (x, y, yaw)).
  - mobile_base_link: cylinder radius 0.25, z 0.02 .. 0.22.
  - mobile_mast_link: a box at the back, x -0.245 .. -0.175, y +-0.05,
    z 0.22 .. 1.40, fixed.
  - mobile_torso_lift_joint: prismatic along z, 0 .. 0.85 m (0.15 m/s),
    lifting mobile_torso_link with the head and the arm mount.
  - the head: mobile_head_pan_joint (z, +-2.5 rad) at (-0.10, -0.12, 0.07)
    above the carriage, mobile_head_tilt_joint (y, -0.6 .. 1.2 rad,
    positive looks down), mobile_head_camera 0.05 ahead of the tilt axis
    (x forward is the optical axis, not the ROS optical frame); the head
    box 0.08 x 0.12 x 0.08 on the tilt link.
  - mobile_pedestal_link at (0.05, 0, 0) on the carriage: a cylinder radius
    0.065, z +0.01 .. +0.10 (1 cm above the base top with the torso down),
    and mobile_arm_mount on its top (z +0.10): where an arm's root goes.
-->
<robot name="objsearch_base">
  <link name="mobile_base_footprint"/>
  <joint name="mobile_base_joint" type="fixed">
    <parent link="mobile_base_footprint"/>
    <child link="mobile_base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="mobile_base_link">
    <collision>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.25" length="0.20"/></geometry>
    </collision>
  </link>

  <joint name="mobile_mast_joint" type="fixed">
    <parent link="mobile_base_link"/>
    <child link="mobile_mast_link"/>
    <origin xyz="-0.21 0 0.22" rpy="0 0 0"/>
  </joint>
  <link name="mobile_mast_link">
    <collision>
      <origin xyz="0 0 0.59" rpy="0 0 0"/>
      <geometry><box size="0.07 0.10 1.18"/></geometry>
    </collision>
  </link>

  <joint name="mobile_torso_lift_joint" type="prismatic">
    <parent link="mobile_base_link"/>
    <child link="mobile_torso_link"/>
    <origin xyz="0 0 0.22" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.85" effort="500" velocity="0.15"/>
  </joint>
  <link name="mobile_torso_link"/>

  <joint name="mobile_head_pan_joint" type="revolute">
    <parent link="mobile_torso_link"/>
    <child link="mobile_head_pan_link"/>
    <origin xyz="-0.10 -0.12 0.07" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="2.0"/>
  </joint>
  <link name="mobile_head_pan_link"/>
  <joint name="mobile_head_tilt_joint" type="revolute">
    <parent link="mobile_head_pan_link"/>
    <child link="mobile_head_tilt_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.2" effort="10" velocity="2.0"/>
  </joint>
  <link name="mobile_head_tilt_link">
    <collision>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.12 0.08"/></geometry>
    </collision>
  </link>
  <joint name="mobile_head_camera_joint" type="fixed">
    <parent link="mobile_head_tilt_link"/>
    <child link="mobile_head_camera"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
  <link name="mobile_head_camera"/>

  <joint name="mobile_pedestal_joint" type="fixed">
    <parent link="mobile_torso_link"/>
    <child link="mobile_pedestal_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
  <link name="mobile_pedestal_link">
    <collision>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="mobile_arm_mount_joint" type="fixed">
    <parent link="mobile_pedestal_link"/>
    <child link="mobile_arm_mount"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
  </joint>
  <link name="mobile_arm_mount"/>
</robot>
