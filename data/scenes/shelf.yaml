format: "objsearch.scene/1"
name: "shelf"
statics:
  - name: "shelf/base"
    shape: {box: [0.8, 0.35, 0.08]}
    pose: {xyz: [0, 0.175, 0.04]}
  - name: "shelf/board0"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [0, 0.175, 0.39]}
  - name: "shelf/board1"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [0, 0.175, 0.71]}
  - name: "shelf/top"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [0, 0.175, 1.03]}
  - name: "shelf/left"
    shape: {box: [0.02, 0.37, 1.04]}
    pose: {xyz: [-0.41, 0.185, 0.52]}
  - name: "shelf/right"
    shape: {box: [0.02, 0.37, 1.04]}
    pose: {xyz: [0.41, 0.185, 0.52]}
  - name: "shelf/back"
    shape: {box: [0.8, 0.02, 1.04]}
    pose: {xyz: [0, 0.36, 0.52]}
containers:
  - id: "shelf"
    regions:
      - {pose: {xyz: [0, 0.175, 0.23]}, size: [0.8, 0.35, 0.3]}
      - {pose: {xyz: [0, 0.175, 0.55]}, size: [0.8, 0.35, 0.3]}
      - {pose: {xyz: [0, 0.175, 0.87]}, size: [0.8, 0.35, 0.3]}
    surfaces:
      - {pose: {xyz: [0, 0.175, 0.08]}, size: [0.8, 0.35]}
      - {pose: {xyz: [0, 0.175, 0.4]}, size: [0.8, 0.35]}
      - {pose: {xyz: [0, 0.175, 0.72]}, size: [0.8, 0.35]}
    prior: 1
objects:
  - id: "cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [-0.22, 0.25, 0.185]}
    container: "shelf"
  - id: "sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.05, 0.28, 0.1675]}
    container: "shelf"
  - id: "mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [-0.2, 0.08, 0.12]}
    container: "shelf"
  - id: "soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [0.25, 0.1, 0.13]}
    container: "shelf"
  - id: "chips_can0"
    shape: {cylinder: {radius: 0.038, length: 0.25}}
    pose: {xyz: [-0.25, 0.2, 0.525]}
    container: "shelf"
  - id: "meat_can0"
    shape: {box: [0.1, 0.05, 0.08]}
    pose: {xyz: [0.1, 0.12, 0.44], quat: [0.9914448613738104, 0, 0, 0.1305261922200516]}
    container: "shelf"
  - id: "coffee_can0"
    shape: {cylinder: {radius: 0.051, length: 0.14}}
    pose: {xyz: [0, 0.2, 0.79]}
    container: "shelf"
  - id: "bowl0"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [-0.26, 0.12, 0.7475]}
    container: "shelf"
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
