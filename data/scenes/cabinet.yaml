format: "objsearch.scene/1"
name: "cabinet"
statics:
  - name: "cabinet/base"
    shape: {box: [0.8, 0.4, 0.08]}
    pose: {xyz: [0, 0.22, 0.04]}
  - name: "cabinet/rail0"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [0, 0.01, 0.36]}
  - name: "cabinet/board0"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [0, 0.22, 0.39]}
  - name: "cabinet/rail1"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [0, 0.01, 0.68]}
  - name: "cabinet/top"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [0, 0.22, 0.71]}
  - name: "cabinet/left"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [-0.41, 0.22, 0.36]}
  - name: "cabinet/right"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [0.41, 0.22, 0.36]}
  - name: "cabinet/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [0, 0.43, 0.36]}
  - name: "cabinet/stile_left"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [-0.38, 0.01, 0.36]}
  - name: "cabinet/stile_right"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [0.38, 0.01, 0.36]}
containers:
  - id: "cabinet"
    regions:
      - {pose: {xyz: [0, 0.22, 0.23]}, size: [0.8, 0.4, 0.3]}
      - {pose: {xyz: [0, 0.22, 0.55]}, size: [0.8, 0.4, 0.3]}
    surfaces:
      - {pose: {xyz: [0, 0.22, 0.08]}, size: [0.8, 0.4]}
      - {pose: {xyz: [0, 0.22, 0.4]}, size: [0.8, 0.4]}
    prior: 1
objects:
  - id: "cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [0.15, 0.34, 0.185]}
    container: "cabinet"
  - id: "coffee_can0"
    shape: {cylinder: {radius: 0.051, length: 0.14}}
    pose: {xyz: [-0.2, 0.32, 0.15]}
    container: "cabinet"
  - id: "soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [-0.12, 0.12, 0.13]}
    container: "cabinet"
  - id: "mustard0"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [0.18, 0.14, 0.175]}
    container: "cabinet"
  - id: "pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [-0.22, 0.27, 0.52]}
    container: "cabinet"
  - id: "sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.12, 0.32, 0.4875], quat: [0.9961946980917455, 0, 0, 0.08715574274765817]}
    container: "cabinet"
  - id: "meat_can0"
    shape: {box: [0.1, 0.05, 0.08]}
    pose: {xyz: [0.05, 0.12, 0.44], quat: [0.984807753012208, 0, 0, -0.17364817766693036]}
    container: "cabinet"
target: {box: [0.05, 0.05, 0.1]}
camera:
  horizontal_fov: 60.0001403060998
  vertical_fov: 57.29577951308232
  min_range: 0.1
  max_range: 4
  height: 1.2
  tilt: 20.05352282957881
cells:
  model: poses
  voxel_size: 0.02
  xy_step: 0.02
  yaw_steps: 4
  samples_per_edge: 3
open_space:
  regions: []
  voxel_size: 0.1
  prior: 0.01
prior_bumps: []
floor:
  areas:
    - {pose: {xyz: [0, -1.5, 0.005]}, size: [3, 3, 0.01]}
  robot_radius: 0.3
  robot_height: 1.5
start: [0, -1, 90]
robot: simple
