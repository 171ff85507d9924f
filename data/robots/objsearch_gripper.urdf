<?xml version="1.0"?>
<!--
  objsearch_gripper: objsearch_mm's parallel gripper on its own, for an arm
  whose URDF ends at a bare flange (a robot file's `gripper`,
  docs/robot-format.md). Built into the library.

  Frames: gripper_base is the flange face; its z points out of the flange
  (as ROS's tool0), y across the fingers. Flange cylinder radius 0.04,
  z 0 .. 0.02; palm box 0.06 (x) x 0.22 (y) x 0.03 (z), z 0.02 .. 0.05;
  two finger boxes 0.025 x 0.015 x 0.05, z 0.05 .. 0.10, fixed open 0.18 m
  (inner faces at y = +-0.09). gripper_tool: the grasp point between the
  fingers, 2 cm behind their tips (z 0.08), axes as gripper_base: z the
  approach, y the closing direction.
-->
<robot name="objsearch_gripper">
  <link name="gripper_base">
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.06 0.22 0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.0975 0.075" rpy="0 0 0"/>
      <geometry><box size="0.025 0.015 0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.0975 0.075" rpy="0 0 0"/>
      <geometry><box size="0.025 0.015 0.05"/></geometry>
    </collision>
  </link>
  <joint name="gripper_tool_joint" type="fixed">
    <parent link="gripper_base"/>
    <child link="gripper_tool"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
  <link name="gripper_tool"/>
</robot>
