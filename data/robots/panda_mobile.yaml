# A Franka Emika Panda (example-robot-data's panda_description) with its
# hand, on objsearch's mobile base: the base, mast, torso lift
# (0 .. 0.85 m) and pan/tilt head of objsearch_mm
# (data/robots/objsearch_base.urdf, built in), the Panda's link0 on the
# torso's pedestal (0.32 m above the floor with the torso down: its
# shoulder, joint 2, at 0.65 .. 1.50 m). Its SRDF gives the arm group, the
# tool (the end effector's panda_hand_tcp) and the self pairs among its own
# links.
format: objsearch.robot/1
urdf: package://example-robot-data/robots/panda_description/urdf/panda.urdf
srdf: package://example-robot-data/robots/panda_description/srdf/panda.srdf
group: arm
mount:
  base: objsearch_base
rest:
  state: default
  joints:
    mobile_torso_lift_joint: 0.85
    mobile_head_pan_joint: 0
    mobile_head_tilt_joint: 0.3490658504   # 20 deg down
    panda_finger_joint1: 0.04              # open (the SRDF's default closes them)
    # the arm folded beside the head (the SRDF's "default" reaches 0.40 m
    # out; the search found none within the base's 0.25 m: the Panda's
    # footprint is 0.33 m), under 1.65 m, clear of the robot
    panda_joint1: 2.6245
    panda_joint2: 1.7628
    panda_joint3: -0.2204
    panda_joint4: -2.1213
    panda_joint5: -1.8474
    panda_joint6: 2.8157
    panda_joint7: -0.1693
grasp:
  approach_axis: z
  closing_axis: y
  opening: 0.08                            # both fingers at 0.04
speeds:
  joint: 0.5235987756
  prismatic: 0.15
  torso: 0.15
  head: 1.0
  base: 0.2
meshes: convex
