<?xml version="1.0"?>
<!--
  objsearch_mm: the default mobile manipulator of objsearch. Primitive
  collision geometry only (no meshes), so it is built into the library
  (RobotModel::default_robot()) and needs no files at run time.
  data/robots/objsearch_mm.yaml describes it as a robot file
  (objsearch.robot/1): chain, camera, head, torso, gripper, rest, speeds.

  Frames (metres, radians; "world" below = base_footprint at base (0, 0, 0)):
  - base_footprint: the root, on the floor at the base centre, x forward.
    No planar joint: the base is virtual (RobotModel moves the root by
    (x, y, yaw)).
  - base_link: cylinder radius 0.25, z 0.02 .. 0.22 (2 cm floor clearance),
    low so that the arm's shoulder comes down to 0.47 m.
  - mast_link: a thin box at the back edge, x -0.245 .. -0.175, y +-0.05,
    z 0.22 .. 1.40, fixed; the torso carriage rides up and down in front of it.
  - torso_lift_joint: prismatic along z, 0 .. 0.85 m (0.15 m/s): it lifts
    torso_link, which carries the arm's pedestal and the head. The arm at
    torso 0 has its shoulder_lift axis at 0.47 m (objects on a cabinet's
    bottom board at 0.08 m are reached with the forearm horizontal under
    the board above), at 0.85 at 1.32 m (the top shelves).
  - the head: head_pan_joint (z, +-2.5 rad) on the carriage at
    (-0.10, -0.12, 0.07) above the carriage's origin (low on the right, out
    of the folded arm's way; high enough that the head box clears the base
    top at any tilt with the torso down), then head_tilt_joint (y,
    -0.6 .. 1.2 rad: positive looks down), then head_camera at (0.05, 0, 0):
    the lens 0.29 m above the floor with the torso down and the head level
    (it looks straight into a cabinet's bottom level, under the board
    above), 1.14 m with the torso up. Its frame is x forward (the optical
    axis), y left, z up, NOT the ROS optical frame. The head box
    (0.08 x 0.12 x 0.08) is on the tilt link.
  - arm_base_link: the arm's pedestal on the carriage at (0.05, 0, 0)
    (z = 0.22 + torso), axes as base_footprint; a cylinder radius 0.065,
    z +0.01 .. +0.18 (1 cm above the base top with the torso down).
  - A UR-like 6R arm (unchanged from the first objsearch_mm, relative to
    arm_base_link). At q = 0 it is stretched horizontally along +x:
      shoulder_pan  (z) at arm base + (0, 0, 0.25)
      shoulder_lift (y) + (0, 0.14, 0)     upper arm 0.40 along x
      elbow         (y) + (0.40, -0.14, 0) forearm 0.48 along x
      wrist_1       (y) + (0.48, 0, 0)
      wrist_2       (z) + (0.07, 0, 0)
      wrist_3       (x) + (0.05, 0, 0)     roll about the approach axis
      tool (fixed)      + (0.08, 0, 0), rpy (0, pi/2, 0)
    The lateral offsets (+0.14 then -0.14) put the upper arm beside the
    forearm, so the elbow folds to +-170 deg without the two meeting; the
    tool's line at q = 0 passes through the shoulder_pan axis. The shoulder
    housing covers y 0.06 .. 0.21 only (the upper arm's side) and the
    forearm cylinder stops 6 cm short of wrist_1, so that the folded
    forearm passes the shoulder and the wrist can pitch +-90 deg without
    its housing meeting the forearm.
    Positive shoulder_lift turns the arm down (rotation about +y).
    Reach: 0.40 + 0.48 + 0.20 = 1.08 from the shoulder_pan axis (0.05 m
    ahead of the base centre).
  - tool: the grasp point between the fingertips' inner faces, 2 cm behind
    the tips. z = the approach direction (like ROS tool0), y = across the
    fingers (the closing direction), x = y cross z.
  - wrist_3_link carries the gripper: flange, palm box, two finger boxes
    fixed open 0.18 m (inner faces at y = +-0.09), 0.05 long.
  Joint limits: +-170 deg (elbow too); velocity 2.0 rad/s (shoulder),
  2.5 (elbow), 3.0 (wrist).
  The rest configuration is set by the robot's description
  (RobotModel::default_robot(), objsearch_mm.yaml), not here: torso up
  (0.85), head tilted 20 deg down, and the arm tucked (0, -95 deg, 165 deg,
  20 deg, -90 deg, 0): upper arm up (leaning back 5 deg), forearm folded
  down in front of it, the hand turned sideways to the right (-y); inside
  the footprint radius, clear of every other link.
-->
<robot name="objsearch_mm">
  <link name="base_footprint"/>

  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.25" length="0.20"/></geometry>
    </collision>
  </link>

  <joint name="mast_joint" type="fixed">
    <parent link="base_link"/>
    <child link="mast_link"/>
    <origin xyz="-0.21 0 0.22" rpy="0 0 0"/>
  </joint>
  <link name="mast_link">
    <collision>
      <origin xyz="0 0 0.59" rpy="0 0 0"/>
      <geometry><box size="0.07 0.10 1.18"/></geometry>
    </collision>
  </link>

  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_link"/>
    <origin xyz="0 0 0.22" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.85" effort="500" velocity="0.15"/>
  </joint>
  <link name="torso_link"/>

  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_link"/>
    <child link="head_pan_link"/>
    <origin xyz="-0.10 -0.12 0.07" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="2.0"/>
  </joint>
  <link name="head_pan_link"/>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0 0 0.0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.2" effort="10" velocity="2.0"/>
  </joint>
  <link name="head_tilt_link">
    <collision>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.12 0.08"/></geometry>
    </collision>
  </link>
  <joint name="head_camera_joint" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="head_camera"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
  <link name="head_camera"/>

  <joint name="arm_mount_joint" type="fixed">
    <parent link="torso_link"/>
    <child link="arm_base_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
  <link name="arm_base_link">
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.17"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="arm_base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="150" velocity="2.0"/>
  </joint>
  <link name="shoulder_link">
    <!-- the turntable on the pedestal, and the shoulder_lift housing on the
         upper arm's side only (y 0.06 .. 0.21), so that the folded forearm
         (in the plane y = 0) passes it -->
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.135 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.07" length="0.15"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.14 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="150" velocity="2.0"/>
  </joint>
  <link name="upper_arm_link">
    <collision>
      <origin xyz="0.2 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.06" length="0.4"/></geometry>
    </collision>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0.4 -0.14 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="100" velocity="2.5"/>
  </joint>
  <link name="forearm_link">
    <!-- the elbow housing, along y from the forearm to the upper arm -->
    <collision>
      <origin xyz="0 0.075 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.06" length="0.25"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.21 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.05" length="0.42"/></geometry>
    </collision>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0.48 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="30" velocity="3.0"/>
  </joint>
  <link name="wrist_1_link">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
    </collision>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0.07 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="30" velocity="3.0"/>
  </joint>
  <link name="wrist_2_link">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
    </collision>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.9670597" upper="2.9670597" effort="30" velocity="3.0"/>
  </joint>
  <link name="wrist_3_link">
    <!-- flange -->
    <collision>
      <origin xyz="0.01 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
    </collision>
    <!-- palm -->
    <collision>
      <origin xyz="0.035 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.22 0.06"/></geometry>
    </collision>
    <!-- fingers, fixed open: inner faces at y = +-0.09 -->
    <collision>
      <origin xyz="0.075 0.0975 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.015 0.025"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.075 -0.0975 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.015 0.025"/></geometry>
    </collision>
  </link>

  <joint name="tool_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool"/>
    <origin xyz="0.08 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="tool"/>
</robot>
