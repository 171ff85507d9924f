<?xml version="1.0"?>
<!-- A small shelf for the scene loader tests (tests/cpp/test_scene_io.cpp
     checks its world poses by hand). Primitives, one mesh through
     package:// (resolved as data/meshes/tray.stl: no ROS, the package is
     guessed from the folders above this file) and one through a path
     relative to this file. Lengths in metres, angles in radians. -->
<robot name="shelf">
  <link name="base">
    <!-- the top board -->
    <collision>
      <origin xyz="0 0 0.8" rpy="0 0 0"/>
      <geometry><box size="0.8 0.4 0.02"/></geometry>
    </collision>
    <!-- one leg -->
    <collision>
      <origin xyz="0.38 0.18 0.4" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.8"/></geometry>
    </collision>
    <!-- ignored: the link has collision geometry -->
    <visual>
      <origin xyz="0 0 0.8" rpy="0 0 0"/>
      <geometry><box size="0.8 0.4 0.02"/></geometry>
    </visual>
  </link>

  <!-- loaded at zero: only the origin counts -->
  <joint name="drawer_slide" type="prismatic">
    <parent link="base"/>
    <child link="drawer"/>
    <origin xyz="0.1 0 0.3" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.3" effort="10" velocity="0.5"/>
  </joint>
  <link name="drawer">
    <collision>
      <geometry><mesh filename="package://objsearch_data/meshes/tray.stl"/></geometry>
    </collision>
  </link>

  <joint name="knob_mount" type="fixed">
    <parent link="drawer"/>
    <child link="knob"/>
    <origin xyz="0.2 0 0.05"/>
  </joint>
  <!-- visual only: its visual geometry stands in -->
  <link name="knob">
    <visual>
      <origin xyz="0 0 0.01"/>
      <geometry><sphere radius="0.03"/></geometry>
    </visual>
  </link>

  <joint name="lamp_mount" type="fixed">
    <parent link="base"/>
    <child link="lamp"/>
    <origin xyz="0 0 0.81" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="lamp">
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><mesh filename="../meshes/cube.obj" scale="0.1 0.2 0.3"/></geometry>
    </collision>
  </link>
</robot>
