<?xml version="1.0"?>
<!--
  objsearch_mm: the default mobile manipulator of objsearch. Primitive
  collision geometry only (no meshes), so it is built into the library
  (RobotModel::default_robot()) and needs no files at run time.

  Frames (metres, radians; "world" below = base_footprint at base (0, 0, 0)):
  - base_footprint: the root, on the floor at the base centre, x forward.
    No planar joint: the base is virtual (RobotModel moves the root by
    (x, y, yaw)).
  - base_link: cylinder radius 0.25, z 0.02 .. 0.35 (2 cm floor clearance).
  - mast_link: a thin box at the back edge, x -0.245 .. -0.175, y +-0.05,
    z 0.35 .. 1.15, and the head box x -0.22 .. -0.06, y +-0.10,
    z 1.15 .. 1.25 (one rigid link). The mast stays 0.175 m behind the
    base centre so that the shoulder and a vertical upper arm clear it at
    any pan angle.
  - head_camera: at (-0.055, 0, 1.20), just in front of the head. Its frame
    is x forward (the optical axis, along the base's +x), y left, z up: the
    columns (forward, left, up) of perception::CameraPlacement::frame. It is
    NOT the ROS optical frame (z forward, x right, y down).
  - arm_base_link: the arm's pedestal on the base top at (0.05, 0, 0.35),
    axes as base_footprint; a cylinder radius 0.065, z 0.35 .. 0.53.
  - A UR-like 6R arm, mounted low so that side grasps (tool z horizontal)
    reach from the bottom shelf of a cabinet (z 0.08) to the top shelves
    (z 1.15). At q = 0 it is stretched horizontally along +x:
      shoulder_pan  (z) at arm base + (0, 0, 0.25)  (z = 0.60 m)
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
    Why these lengths: for an object on a low shelf 0.1 m behind a shelf
    front 0.5 m out, the hand goes in horizontally and the forearm hangs
    nearly vertical just in front of the shelf board; that needs the upper
    arm about as long as the elbow's distance ahead of the shoulder
    (0.40, nearly horizontal at 0.60 m).
    Positive shoulder_lift turns the arm down (rotation about +y).
    Reach: 0.40 + 0.48 + 0.20 = 1.08 from the shoulder_pan axis (0.05 m
    ahead of the base centre), shoulder_lift axis at 0.60 m height.
  - tool: the grasp point between the fingertips' inner faces, 2 cm behind
    the tips. z = the approach direction (like ROS tool0), y = across the
    fingers (the closing direction), x = y cross z.
  - wrist_3_link carries the gripper: flange, palm box, two finger boxes
    fixed open 0.12 m (inner faces at y = +-0.06), 0.05 long.
  Joint limits: +-170 deg (elbow too); velocity 2.0 rad/s (shoulder),
  2.5 (elbow), 3.0 (wrist).
  The rest (tucked) configuration is set by RobotModel::default_robot(), not
  here: (0, -95 deg, 165 deg, 20 deg, -90 deg, 0): upper arm up (leaning
  back 5 deg), forearm folded down in front of it, the hand turned
  sideways to the right (-y) at z ~0.48; inside the footprint radius
  (0.243 m), at least 1 cm from every other link, above the base top.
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
      <origin xyz="0 0 0.185" rpy="0 0 0"/>
      <geometry><cylinder radius="0.25" length="0.33"/></geometry>
    </collision>
  </link>

  <joint name="mast_joint" type="fixed">
    <parent link="base_link"/>
    <child link="mast_link"/>
    <origin xyz="-0.21 0 0.35" rpy="0 0 0"/>
  </joint>
  <link name="mast_link">
    <collision>
      <origin xyz="0 0 0.40" rpy="0 0 0"/>
      <geometry><box size="0.07 0.10 0.80"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.07 0 0.85" rpy="0 0 0"/>
      <geometry><box size="0.16 0.20 0.10"/></geometry>
    </collision>
  </link>

  <joint name="head_camera_joint" type="fixed">
    <parent link="mast_link"/>
    <child link="head_camera"/>
    <origin xyz="0.155 0 0.85" rpy="0 0 0"/>
  </joint>
  <link name="head_camera"/>

  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/>
    <child link="arm_base_link"/>
    <origin xyz="0.05 0 0.35" rpy="0 0 0"/>
  </joint>
  <link name="arm_base_link">
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.18"/></geometry>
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
      <geometry><box size="0.03 0.16 0.06"/></geometry>
    </collision>
    <!-- fingers, fixed open: inner faces at y = +-0.06 -->
    <collision>
      <origin xyz="0.075 0.0675 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.015 0.025"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.075 -0.0675 0" rpy="0 0 0"/>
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
