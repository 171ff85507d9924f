# objsearch's default mobile manipulator as a robot file: the same robot as
# RobotModel::default_robot() (a test checks that they agree), and a
# starting point for describing your own (docs/robot-format.md).
format: objsearch.robot/1
urdf: objsearch_mm.urdf
# No SRDF: self-collision pairs are guessed (pairs joined by a joint, arm
# links one link apart, pairs touching at rest or at zero).
tool_frame: tool                 # between the finger pads; base_link: the root (base_footprint)
camera_link: head_camera
camera_axis: x                   # the link's x is the optical axis
head: {pan: head_pan_joint, tilt: head_tilt_joint}
torso: torso_lift_joint
rest:
  joints:
    torso_lift_joint: 0.85       # up
    head_pan_joint: 0
    head_tilt_joint: 0.3490658504   # 20 deg down
    # the arm tucked: upper arm up, forearm folded down in front of it,
    # the hand turned sideways to the right
    shoulder_pan_joint: 0
    shoulder_lift_joint: -1.6580627894   # -95 deg
    elbow_joint: 2.8797932658            # 165 deg
    wrist_1_joint: 0.3490658504          # 20 deg
    wrist_2_joint: -1.5707963268         # -90 deg
    wrist_3_joint: 0
grasp:
  approach_axis: z
  closing_axis: y
  opening: 0.18
speeds:
  joint: 0.5235987756            # rad/s (30 deg/s)
  prismatic: 0.15                # m/s, the torso lift in the arm chain
  torso: 0.15
  head: 1.0
  base: 0.2
meshes: load                     # primitives only
