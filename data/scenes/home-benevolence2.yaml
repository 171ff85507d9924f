format: "objsearch.scene/1"
name: "home-benevolence2-1"
statics:
  - name: "wall_x0_0"
    shape: {box: [0.1, 4.55, 2.5]}
    pose: {xyz: [0, 2.225, 1.25]}
  - name: "wall_x0_1"
    shape: {box: [0.1, 4.05, 2.5]}
    pose: {xyz: [0, 6.525, 1.25]}
  - name: "wall_x1_0a"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [4, 0.8625, 1.25]}
  - name: "wall_x1_0b"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [4, 3.5875, 1.25]}
  - name: "wall_x1_1a"
    shape: {box: [0.1, 1.575, 2.5]}
    pose: {xyz: [4, 5.2875, 1.25]}
  - name: "wall_x1_1b"
    shape: {box: [0.1, 1.575, 2.5]}
    pose: {xyz: [4, 7.7625, 1.25]}
  - name: "wall_x2_0a"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [8.5, 0.8625, 1.25]}
  - name: "wall_x2_0b"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [8.5, 3.5875, 1.25]}
  - name: "wall_x2_1a"
    shape: {box: [0.1, 1.575, 2.5]}
    pose: {xyz: [8.5, 5.2875, 1.25]}
  - name: "wall_x2_1b"
    shape: {box: [0.1, 1.575, 2.5]}
    pose: {xyz: [8.5, 7.7625, 1.25]}
  - name: "wall_x3_0"
    shape: {box: [0.1, 4.55, 2.5]}
    pose: {xyz: [12.5, 2.225, 1.25]}
  - name: "wall_x3_1"
    shape: {box: [0.1, 4.05, 2.5]}
    pose: {xyz: [12.5, 6.525, 1.25]}
  - name: "wall_y0_0"
    shape: {box: [3.9, 0.1, 2.5]}
    pose: {xyz: [2, 0, 1.25]}
  - name: "wall_y0_1"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [6.25, 0, 1.25]}
  - name: "wall_y0_2"
    shape: {box: [3.9, 0.1, 2.5]}
    pose: {xyz: [10.5, 0, 1.25]}
  - name: "wall_y1_0a"
    shape: {box: [1.5, 0.1, 2.5]}
    pose: {xyz: [0.8, 4.5, 1.25]}
  - name: "wall_y1_0b"
    shape: {box: [1.5, 0.1, 2.5]}
    pose: {xyz: [3.2, 4.5, 1.25]}
  - name: "wall_y1_1a"
    shape: {box: [1.75, 0.1, 2.5]}
    pose: {xyz: [4.925, 4.5, 1.25]}
  - name: "wall_y1_1b"
    shape: {box: [1.75, 0.1, 2.5]}
    pose: {xyz: [7.575, 4.5, 1.25]}
  - name: "wall_y1_2a"
    shape: {box: [1.5, 0.1, 2.5]}
    pose: {xyz: [9.3, 4.5, 1.25]}
  - name: "wall_y1_2b"
    shape: {box: [1.5, 0.1, 2.5]}
    pose: {xyz: [11.7, 4.5, 1.25]}
  - name: "wall_y2_0"
    shape: {box: [3.9, 0.1, 2.5]}
    pose: {xyz: [2, 8.5, 1.25]}
  - name: "wall_y2_1"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [6.25, 8.5, 1.25]}
  - name: "wall_y2_2"
    shape: {box: [3.9, 0.1, 2.5]}
    pose: {xyz: [10.5, 8.5, 1.25]}
  - name: "kitchen_cabinet/base"
    shape: {box: [0.8, 0.4, 0.08]}
    pose: {xyz: [3.1, 0.28, 0.04], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/rail0"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [3.1, 0.49, 0.36], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/board0"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [3.1, 0.28, 0.39], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/rail1"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [3.1, 0.49, 0.68], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/top"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [3.1, 0.28, 0.71], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/left"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [3.51, 0.28, 0.36], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/right"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [2.69, 0.28, 0.36], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [3.1, 0.07, 0.36], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/stile_left"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [3.48, 0.49, 0.36], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/stile_right"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [2.72, 0.49, 0.36], quat: [0, 0, 0, 1]}
  - name: "study_shelf/base"
    shape: {box: [0.8, 0.35, 0.08]}
    pose: {xyz: [9.4, 8.245, 0.04]}
  - name: "study_shelf/board0"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [9.4, 8.245, 0.39]}
  - name: "study_shelf/top"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [9.4, 8.245, 0.71]}
  - name: "study_shelf/left"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [8.99, 8.255, 0.36]}
  - name: "study_shelf/right"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [9.81, 8.255, 0.36]}
  - name: "study_shelf/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [9.4, 8.43, 0.36]}
  - name: "bedroom_table/top"
    shape: {box: [1, 0.6, 0.04]}
    pose: {xyz: [8.14, 7.6, 0.73], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bedroom_table/leg0"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [7.89, 8.05, 0.355], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bedroom_table/leg1"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [7.89, 7.15, 0.355], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bedroom_table/leg2"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [8.39, 8.05, 0.355], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bedroom_table/leg3"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [8.39, 7.15, 0.355], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
containers:
  - id: "kitchen_cabinet"
    regions:
      - {pose: {xyz: [3.1, 0.28, 0.23], quat: [0, 0, 0, 1]}, size: [0.8, 0.4, 0.3]}
      - {pose: {xyz: [3.1, 0.28, 0.55], quat: [0, 0, 0, 1]}, size: [0.8, 0.4, 0.3]}
    surfaces:
      - {pose: {xyz: [3.1, 0.28, 0.08], quat: [0, 0, 0, 1]}, size: [0.8, 0.4]}
      - {pose: {xyz: [3.1, 0.28, 0.4], quat: [0, 0, 0, 1]}, size: [0.8, 0.4]}
    prior: 1
    keyplaces: 2
  - id: "study_shelf"
    regions:
      - {pose: {xyz: [9.4, 8.245, 0.23]}, size: [0.8, 0.35, 0.3]}
      - {pose: {xyz: [9.4, 8.245, 0.55]}, size: [0.8, 0.35, 0.3]}
    surfaces:
      - {pose: {xyz: [9.4, 8.245, 0.08]}, size: [0.8, 0.35]}
      - {pose: {xyz: [9.4, 8.245, 0.4]}, size: [0.8, 0.35]}
    prior: 1
    keyplaces: 2
  - id: "bedroom_table"
    regions:
      - {pose: {xyz: [8.14, 7.6, 0.9], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [1, 0.6, 0.3]}
    surfaces:
      - {pose: {xyz: [8.14, 7.6, 0.75], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [1, 0.6]}
    prior: 1
    keyplaces: 2
objects:
  - id: "kitchen_cabinet/cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [2.794400611, 0.38602327, 0.505], quat: [0.6055796565513494, 0, 0, -0.7957846942302609]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [3.040003866, 0.173523891, 0.1675], quat: [0.3211244401805899, -0, -0, -0.9470370076816971]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/sugar_box1"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [3.403348285, 0.32243141, 0.1675], quat: [0.5707496989095614, 0, 0, -0.8211240960991493]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [3.330271765, 0.4073805, 0.12], quat: [0, 0, 0, 1]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [3.130680921, 0.323849366, 0.52], quat: [0, 0, 0, 1]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [2.845092686, 0.297971767, 0.13], quat: [0, 0, 0, 1]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/sugar_box2"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [3.031911152, 0.281478647, 0.1675], quat: [0.5946398017120125, 0, 0, -0.8039922301987118]}
    container: "kitchen_cabinet"
  - id: "study_shelf/mustard0"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [9.151377693, 8.32444328, 0.175]}
    container: "study_shelf"
  - id: "study_shelf/mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [9.108708724, 8.167235137, 0.12]}
    container: "study_shelf"
  - id: "study_shelf/sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [9.237646932, 8.276572349, 0.1675], quat: [0.9270168168957533, 0, 0, 0.3750197610692873]}
    container: "study_shelf"
  - id: "study_shelf/cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [9.526165173, 8.171773051, 0.505], quat: [0.9988392218719322, 0, 0, 0.048168546275271285]}
    container: "study_shelf"
  - id: "study_shelf/pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [9.154743404, 8.21854846, 0.52]}
    container: "study_shelf"
  - id: "study_shelf/coffee_can0"
    shape: {cylinder: {radius: 0.051, length: 0.14}}
    pose: {xyz: [9.333697325, 8.139103231, 0.47]}
    container: "study_shelf"
  - id: "study_shelf/bleach0"
    shape: {cylinder: {radius: 0.045, length: 0.25}}
    pose: {xyz: [9.308304246, 8.216086709, 0.205]}
    container: "study_shelf"
  - id: "bedroom_table/coffee_can0"
    shape: {cylinder: {radius: 0.051, length: 0.14}}
    pose: {xyz: [8.158357048, 8.017314453, 0.82], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "bedroom_table"
  - id: "bedroom_table/pudding_box0"
    shape: {box: [0.11, 0.09, 0.035]}
    pose: {xyz: [8.365416379, 7.860886843, 0.7675], quat: [0.9787358964996219, 0, 0, 0.20512446198121137]}
    container: "bedroom_table"
  - id: "bedroom_table/bleach0"
    shape: {cylinder: {radius: 0.045, length: 0.25}}
    pose: {xyz: [8.021791562, 7.877812884, 0.875], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "bedroom_table"
  - id: "bedroom_table/bowl0"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [8.062268913, 7.591770208, 0.7775], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "bedroom_table"
  - id: "bedroom_table/pudding_box1"
    shape: {box: [0.11, 0.09, 0.035]}
    pose: {xyz: [8.31139556, 7.735943924, 0.7675], quat: [0.821467227516944, 0, 0, 0.5702557269468018]}
    container: "bedroom_table"
  - id: "bedroom_table/sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [8.001889821, 7.296636428, 0.8375], quat: [0.9818338065288428, 0, 0, 0.18974292175752705]}
    container: "bedroom_table"
  - id: "bedroom_table/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [7.990713886, 8.029147507, 0.8], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "bedroom_table"
target: {box: [0.05, 0.05, 0.1]}
camera:
  horizontal_fov: 68.75493541569878
  vertical_fov: 57.29577951308232
  min_range: 0.1
  max_range: 6
  height: 1.2
  tilt: 20.05352282957881
cells:
  model: voxels
  voxel_size: 0.01
  xy_step: 0.02
  yaw_steps: 8
  samples_per_edge: 3
open_space:
  regions:
    - {pose: {xyz: [2, 2.25, 1]}, size: [3.9, 4.4, 2]}
    - {pose: {xyz: [6.25, 2.25, 1]}, size: [4.4, 4.4, 2]}
    - {pose: {xyz: [10.5, 2.25, 1]}, size: [3.9, 4.4, 2]}
    - {pose: {xyz: [2, 6.5, 1]}, size: [3.9, 3.9, 2]}
    - {pose: {xyz: [6.25, 6.5, 1]}, size: [4.4, 3.9, 2]}
    - {pose: {xyz: [10.5, 6.5, 1]}, size: [3.9, 3.9, 2]}
  voxel_size: 0.1
  prior: 0.01
  viewpoint_min_gain: 0.01
prior_bumps: []
floor:
  areas:
    - {pose: {xyz: [2, 2.25, 0.005]}, size: [4, 4.5, 0.01]}
    - {pose: {xyz: [6.25, 2.25, 0.005]}, size: [4.5, 4.5, 0.01]}
    - {pose: {xyz: [10.5, 2.25, 0.005]}, size: [4, 4.5, 0.01]}
    - {pose: {xyz: [2, 6.5, 0.005]}, size: [4, 4, 0.01]}
    - {pose: {xyz: [6.25, 6.5, 0.005]}, size: [4.5, 4, 0.01]}
    - {pose: {xyz: [10.5, 6.5, 0.005]}, size: [4, 4, 0.01]}
  robot_radius: 0.3
  robot_height: 1.5
start: [2, 2.25, 0]
robot: default
