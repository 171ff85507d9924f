format: "objsearch.scene/1"
name: "home-pomaria2-1"
statics:
  - name: "wall_x0_0"
    shape: {box: [0.1, 4.6, 2.5]}
    pose: {xyz: [0, 2.25, 1.25]}
  - name: "wall_x1_0a"
    shape: {box: [0.1, 1.85, 2.5]}
    pose: {xyz: [4.5, 0.875, 1.25]}
  - name: "wall_x1_0b"
    shape: {box: [0.1, 1.85, 2.5]}
    pose: {xyz: [4.5, 3.625, 1.25]}
  - name: "wall_x2_0a"
    shape: {box: [0.1, 1.85, 2.5]}
    pose: {xyz: [8.5, 0.875, 1.25]}
  - name: "wall_x2_0b"
    shape: {box: [0.1, 1.85, 2.5]}
    pose: {xyz: [8.5, 3.625, 1.25]}
  - name: "wall_x3_0"
    shape: {box: [0.1, 4.6, 2.5]}
    pose: {xyz: [12.5, 2.25, 1.25]}
  - name: "wall_y0_0"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [2.25, 0, 1.25]}
  - name: "wall_y0_1"
    shape: {box: [3.9, 0.1, 2.5]}
    pose: {xyz: [6.5, 0, 1.25]}
  - name: "wall_y0_2"
    shape: {box: [3.9, 0.1, 2.5]}
    pose: {xyz: [10.5, 0, 1.25]}
  - name: "wall_y1_0"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [2.25, 4.5, 1.25]}
  - name: "wall_y1_1"
    shape: {box: [3.9, 0.1, 2.5]}
    pose: {xyz: [6.5, 4.5, 1.25]}
  - name: "wall_y1_2"
    shape: {box: [3.9, 0.1, 2.5]}
    pose: {xyz: [10.5, 4.5, 1.25]}
  - name: "kitchen_cabinet/base"
    shape: {box: [0.8, 0.4, 0.08]}
    pose: {xyz: [0.9, 4.22, 0.04]}
  - name: "kitchen_cabinet/rail0"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [0.9, 4.01, 0.36]}
  - name: "kitchen_cabinet/board0"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [0.9, 4.22, 0.39]}
  - name: "kitchen_cabinet/rail1"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [0.9, 4.01, 0.68]}
  - name: "kitchen_cabinet/top"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [0.9, 4.22, 0.71]}
  - name: "kitchen_cabinet/left"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [0.49, 4.22, 0.36]}
  - name: "kitchen_cabinet/right"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [1.31, 4.22, 0.36]}
  - name: "kitchen_cabinet/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [0.9, 4.43, 0.36]}
  - name: "kitchen_cabinet/stile_left"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [0.52, 4.01, 0.36]}
  - name: "kitchen_cabinet/stile_right"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [1.28, 4.01, 0.36]}
  - name: "pantry_shelf/base"
    shape: {box: [0.8, 0.35, 0.08]}
    pose: {xyz: [4.245, 0.9, 0.04], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "pantry_shelf/board0"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [4.245, 0.9, 0.39], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "pantry_shelf/top"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [4.245, 0.9, 0.71], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "pantry_shelf/left"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [4.255, 1.31, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "pantry_shelf/right"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [4.255, 0.49, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "pantry_shelf/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [4.43, 0.9, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "living_bookshelf/base"
    shape: {box: [0.8, 0.35, 0.08]}
    pose: {xyz: [11.6, 4.245, 0.04]}
  - name: "living_bookshelf/board0"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [11.6, 4.245, 0.39]}
  - name: "living_bookshelf/board1"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [11.6, 4.245, 0.71]}
  - name: "living_bookshelf/top"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [11.6, 4.245, 1.03]}
  - name: "living_bookshelf/left"
    shape: {box: [0.02, 0.37, 1.04]}
    pose: {xyz: [11.19, 4.255, 0.52]}
  - name: "living_bookshelf/right"
    shape: {box: [0.02, 0.37, 1.04]}
    pose: {xyz: [12.01, 4.255, 0.52]}
  - name: "living_bookshelf/back"
    shape: {box: [0.8, 0.02, 1.04]}
    pose: {xyz: [11.6, 4.43, 0.52]}
containers:
  - id: "kitchen_cabinet"
    regions:
      - {pose: {xyz: [0.9, 4.22, 0.23]}, size: [0.8, 0.4, 0.3]}
      - {pose: {xyz: [0.9, 4.22, 0.55]}, size: [0.8, 0.4, 0.3]}
    surfaces:
      - {pose: {xyz: [0.9, 4.22, 0.08]}, size: [0.8, 0.4]}
      - {pose: {xyz: [0.9, 4.22, 0.4]}, size: [0.8, 0.4]}
    prior: 14.8
    keyplaces: 2
  - id: "pantry_shelf"
    regions:
      - {pose: {xyz: [4.245, 0.9, 0.23], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.35, 0.3]}
      - {pose: {xyz: [4.245, 0.9, 0.55], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.35, 0.3]}
    surfaces:
      - {pose: {xyz: [4.245, 0.9, 0.08], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.35]}
      - {pose: {xyz: [4.245, 0.9, 0.4], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.35]}
    prior: 9.6
    keyplaces: 2
  - id: "living_bookshelf"
    regions:
      - {pose: {xyz: [11.6, 4.245, 0.23]}, size: [0.8, 0.35, 0.3]}
      - {pose: {xyz: [11.6, 4.245, 0.55]}, size: [0.8, 0.35, 0.3]}
      - {pose: {xyz: [11.6, 4.245, 0.87]}, size: [0.8, 0.35, 0.3]}
    surfaces:
      - {pose: {xyz: [11.6, 4.245, 0.08]}, size: [0.8, 0.35]}
      - {pose: {xyz: [11.6, 4.245, 0.4]}, size: [0.8, 0.35]}
      - {pose: {xyz: [11.6, 4.245, 0.72]}, size: [0.8, 0.35]}
    prior: 1
    keyplaces: 2
objects:
  - id: "kitchen_cabinet/cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [1.205599389, 4.11397673, 0.505], quat: [0.7957846942302609, 0, 0, 0.6055796565513494]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.959996134, 4.326476109, 0.1675], quat: [0.9470370076816971, 0, 0, 0.3211244401805899]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/sugar_box1"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.596651715, 4.17756859, 0.1675], quat: [0.8211240960991494, 0, 0, 0.5707496989095613]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [0.669728235, 4.0926195, 0.12]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [0.869319079, 4.176150634, 0.52]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [1.154907314, 4.202028233, 0.13]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/sugar_box2"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.968088848, 4.218521353, 0.1675], quat: [0.8039922301987119, 0, 0, 0.5946398017120125]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/mustard0"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [0.651377693, 4.314720835, 0.175]}
    container: "kitchen_cabinet"
  - id: "pantry_shelf/mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [4.167235137, 1.191291276, 0.12], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "pantry_shelf"
  - id: "pantry_shelf/sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [4.276572349, 1.062353068, 0.1675], quat: [0.9206788936320071, 0, 0, -0.39032086136990346]}
    container: "pantry_shelf"
  - id: "pantry_shelf/cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [4.171773051, 0.773834827, 0.505], quat: [0.7403462928118801, 0, 0, -0.6722256813895954]}
    container: "pantry_shelf"
  - id: "pantry_shelf/pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [4.21854846, 1.145256596, 0.52], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "pantry_shelf"
  - id: "pantry_shelf/coffee_can0"
    shape: {cylinder: {radius: 0.051, length: 0.14}}
    pose: {xyz: [4.139103231, 0.966302675, 0.47], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "pantry_shelf"
  - id: "pantry_shelf/bleach0"
    shape: {cylinder: {radius: 0.045, length: 0.25}}
    pose: {xyz: [4.216086709, 0.991695754, 0.205], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "pantry_shelf"
  - id: "pantry_shelf/coffee_can1"
    shape: {cylinder: {radius: 0.051, length: 0.14}}
    pose: {xyz: [4.262931213, 0.809514357, 0.47], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "pantry_shelf"
  - id: "pantry_shelf/sugar_box1"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [4.337441673, 1.063517836, 0.4875], quat: [0.8526720321211275, 0, 0, 0.5224465576864555]}
    container: "pantry_shelf"
  - id: "living_bookshelf/sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [11.607168141, 4.201274156, 0.4875], quat: [0.8139096557446531, 0, 0, 0.5809914562931371]}
    container: "living_bookshelf"
  - id: "living_bookshelf/pudding_box0"
    shape: {box: [0.11, 0.09, 0.035]}
    pose: {xyz: [11.495838121, 4.324685602, 0.4175], quat: [0.1776333555651958, 0, 0, 0.9840967386342913]}
    container: "living_bookshelf"
  - id: "living_bookshelf/sugar_box1"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [11.837368119, 4.177128184, 0.1675], quat: [0.5600928359378495, 0, 0, 0.8284298492516413]}
    container: "living_bookshelf"
  - id: "living_bookshelf/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [11.635246158, 4.173258509, 0.13]}
    container: "living_bookshelf"
  - id: "living_bookshelf/pudding_box1"
    shape: {box: [0.11, 0.09, 0.035]}
    pose: {xyz: [11.849248058, 4.286464533, 0.4175], quat: [0.9985279317630138, 0, 0, 0.05423992523112574]}
    container: "living_bookshelf"
  - id: "living_bookshelf/coffee_can0"
    shape: {cylinder: {radius: 0.051, length: 0.14}}
    pose: {xyz: [11.682712023, 4.340848729, 0.15]}
    container: "living_bookshelf"
  - id: "living_bookshelf/chips_can0"
    shape: {cylinder: {radius: 0.038, length: 0.25}}
    pose: {xyz: [11.70110172, 4.139354875, 0.525]}
    container: "living_bookshelf"
  - id: "living_bookshelf/soup_can1"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [11.417158002, 4.131707863, 0.45]}
    container: "living_bookshelf"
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
    - {pose: {xyz: [2.25, 2.25, 1]}, size: [4.4, 4.4, 2]}
    - {pose: {xyz: [6.5, 2.25, 1]}, size: [3.9, 4.4, 2]}
    - {pose: {xyz: [10.5, 2.25, 1]}, size: [3.9, 4.4, 2]}
  voxel_size: 0.1
  prior: 0.01
  viewpoint_min_gain: 0.01
prior_bumps: []
floor:
  areas:
    - {pose: {xyz: [2.25, 2.25, 0.005]}, size: [4.5, 4.5, 0.01]}
    - {pose: {xyz: [6.5, 2.25, 0.005]}, size: [4, 4.5, 0.01]}
    - {pose: {xyz: [10.5, 2.25, 0.005]}, size: [4, 4.5, 0.01]}
  robot_radius: 0.3
  robot_height: 1.5
start: [2.25, 2.25, 0]
robot: default
