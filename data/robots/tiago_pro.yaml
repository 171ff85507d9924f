# PAL Robotics' TIAGo Pro (example-robot-data 6.0.0), as objsearch uses it:
# the right arm with the torso lift (8 joints), the head camera on its
# pan/tilt head, the parallel gripper open. Its package:// URIs resolve
# through --search-path, ROS_PACKAGE_PATH or AMENT_PREFIX_PATH; the Python
# package adds example-robot-data's install prefix itself.
format: objsearch.robot/1
urdf: package://example-robot-data/robots/tiago_pro_description/robots/tiago_pro.urdf
# No SRDF ships with it, so self-collision pairs are guessed (docs/robot-format.md).
base_link: base_footprint          # the chain starts at the floor: the torso lift is the arm's first joint
tool_frame: arm_right_tool_link    # the flange; the grasp point is between the finger pads:
tool_offset: {xyz: [0, 0, 0.13]}
camera_link: head_front_camera_link
camera_axis: x                     # the link's x is the optical axis (the optical frames are not links)
head: {pan: head_1_joint, tilt: head_2_joint}
torso: torso_lift_joint
rest:
  joints:
    torso_lift_joint: 0.15
    head_1_joint: 0
    head_2_joint: -0.35            # 20 deg down
    # the right arm raised in front of the torso (tool 0.36 m ahead, 1.27 m
    # up, inside the base's footprint), 5 cm clear of every other link: a
    # random search maximising that clearance with the hulls below. Folded
    # beside the torso instead (the pose given first), RRTConnect started
    # in a narrow passage and most picks found no motion; the left arm
    # stays tucked.
    arm_right_1_joint: -2.6267
    arm_right_2_joint: -2.3108
    arm_right_3_joint: 1.7248
    arm_right_4_joint: -2.2773
    arm_right_5_joint: 0.3842
    arm_right_6_joint: 1.8915
    arm_right_7_joint: 1.4066
    arm_left_1_joint: 3.6137
    arm_left_2_joint: 1.1344
    arm_left_3_joint: 0.2671
    arm_left_4_joint: -2.4434
    arm_left_5_joint: -2.3679
    arm_left_6_joint: 0.2529
    arm_left_7_joint: -0.4291
    gripper_right_finger_joint: 0  # open
    gripper_left_finger_joint: 0
grasp:
  approach_axis: z                 # the tool frame's z, into the gripper
  closing_axis: y
  opening: 0.079                   # between the pads, open (measured on the finger meshes)
speeds:
  joint: 0.5236                    # rad/s, 30 deg/s like objsearch_mm
  prismatic: 0.035                 # m/s: the torso's URDF limit
  torso: 0.035
  head: 1.0
  base: 0.2
meshes: convex                     # 114k mesh triangles: collide as each mesh's convex hull,
hull_vertices: 48                  # cut down to 48 vertices (still containing it: docs/robot-format.md)
