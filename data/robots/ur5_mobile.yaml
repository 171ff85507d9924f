# A UR5 (example-robot-data's ur_description) on objsearch's mobile base:
# the base, mast, torso lift (0 .. 0.85 m) and pan/tilt head of objsearch_mm
# (data/robots/objsearch_base.urdf, built in), the UR5's base plate on the
# torso's pedestal (0.32 m above the floor with the torso down, so its
# shoulder lift axis is at 0.41 .. 1.26 m), and objsearch's parallel
# gripper (open 0.18 m) on the UR5's tool0 flange: the UR5 ships no gripper.
# Its package:// URIs resolve through --search-path, ROS_PACKAGE_PATH or
# AMENT_PREFIX_PATH; the Python package adds example-robot-data's prefix.
format: objsearch.robot/1
urdf: package://example-robot-data/robots/ur_description/urdf/ur5_robot.urdf
srdf: package://example-robot-data/robots/ur_description/srdf/ur5.srdf
mount:
  base: objsearch_base        # at its mobile_arm_mount, on the pedestal
  rpy: [0, 0, 180]            # the UR5's base_link x points back: turned, its arm at q = 0 reaches forward
gripper:
  urdf: objsearch_gripper
  at: tool0
rest:
  joints:
    mobile_torso_lift_joint: 0.85
    mobile_head_pan_joint: 0
    mobile_head_tilt_joint: 0.3490658504   # 20 deg down
    # the arm raised in front (tool 0.26 m ahead of the base, 1.21 m up),
    # every checked pair 5 cm apart but the wrist's own (wrist_2 - ee_link,
    # 2 cm at any q): bench/cpp/rest_pose_search, 150 restarts, --height
    # 1.72. Folded over the base instead (the pose given first: forearm
    # 3.9 mm from the gripper), RRTConnect started in a narrow passage and
    # 59 of Pomaria2's 146 approaches found no motion (now 0 of 121).
    shoulder_pan_joint: 1.4998
    shoulder_lift_joint: -1.5747
    elbow_joint: -2.5750
    wrist_1_joint: -1.7046
    wrist_2_joint: 0.9842
    wrist_3_joint: 2.7115
speeds:
  joint: 0.5235987756          # rad/s (30 deg/s), as objsearch_mm
  prismatic: 0.15
  torso: 0.15
  head: 1.0
  base: 0.2
meshes: convex
