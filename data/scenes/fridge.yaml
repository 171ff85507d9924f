format: "objsearch.scene/1"
name: "fridge"
statics:
  - name: "fridge/base"
    shape: {box: [0.6, 0.45, 0.1]}
    pose: {xyz: [0, 0.225, 0.05]}
  - name: "fridge/board0"
    shape: {box: [0.6, 0.45, 0.01]}
    pose: {xyz: [0, 0.225, 0.405]}
  - name: "fridge/board1"
    shape: {box: [0.6, 0.45, 0.01]}
    pose: {xyz: [0, 0.225, 0.715]}
  - name: "fridge/top"
    shape: {box: [0.6, 0.45, 0.05]}
    pose: {xyz: [0, 0.225, 1.045]}
  - name: "fridge/freezer"
    shape: {box: [0.6, 0.45, 0.45]}
    pose: {xyz: [0, 0.225, 1.295]}
  - name: "fridge/lid"
    shape: {box: [0.6, 0.45, 0.05]}
    pose: {xyz: [0, 0.225, 1.545]}
  - name: "fridge/left"
    shape: {box: [0.05, 0.5, 1.57]}
    pose: {xyz: [-0.325, 0.25, 0.785]}
  - name: "fridge/right"
    shape: {box: [0.05, 0.5, 1.57]}
    pose: {xyz: [0.325, 0.25, 0.785]}
  - name: "fridge/back"
    shape: {box: [0.6, 0.05, 1.57]}
    pose: {xyz: [0, 0.475, 0.785]}
containers:
  - id: "fridge"
    regions:
      - {pose: {xyz: [0, 0.225, 0.25]}, size: [0.6, 0.45, 0.3]}
      - {pose: {xyz: [0, 0.225, 0.56]}, size: [0.6, 0.45, 0.3]}
      - {pose: {xyz: [0, 0.225, 0.87]}, size: [0.6, 0.45, 0.3]}
    surfaces:
      - {pose: {xyz: [0, 0.225, 0.1]}, size: [0.6, 0.45]}
      - {pose: {xyz: [0, 0.225, 0.41]}, size: [0.6, 0.45]}
      - {pose: {xyz: [0, 0.225, 0.72]}, size: [0.6, 0.45]}
    prior: 1
objects:
  - id: "milk0"
    shape: {box: [0.095, 0.095, 0.25]}
    pose: {xyz: [-0.2, 0.3, 0.225]}
    container: "fridge"
  - id: "juice0"
    shape: {box: [0.09, 0.06, 0.24]}
    pose: {xyz: [0.05, 0.33, 0.22]}
    container: "fridge"
  - id: "jar0"
    shape: {cylinder: {radius: 0.045, length: 0.12}}
    pose: {xyz: [0.2, 0.12, 0.16]}
    container: "fridge"
  - id: "food_box0"
    shape: {box: [0.18, 0.12, 0.1]}
    pose: {xyz: [-0.15, 0.3, 0.46]}
    container: "fridge"
  - id: "food_box1"
    shape: {box: [0.18, 0.12, 0.1]}
    pose: {xyz: [0.15, 0.3, 0.46]}
    container: "fridge"
  - id: "ketchup0"
    shape: {cylinder: {radius: 0.035, length: 0.19}}
    pose: {xyz: [0, 0.1, 0.505]}
    container: "fridge"
  - id: "butter0"
    shape: {box: [0.12, 0.07, 0.05]}
    pose: {xyz: [-0.15, 0.12, 0.745]}
    container: "fridge"
  - id: "yoghurt0"
    shape: {cylinder: {radius: 0.04, length: 0.07}}
    pose: {xyz: [0.12, 0.1, 0.755]}
    container: "fridge"
  - id: "jar1"
    shape: {cylinder: {radius: 0.045, length: 0.12}}
    pose: {xyz: [0.05, 0.32, 0.78]}
    container: "fridge"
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
