format: "objsearch.scene/1"
name: "home-merom0-1"
statics:
  - name: "wall_x0_0"
    shape: {box: [0.1, 4.05, 2.5]}
    pose: {xyz: [0, 1.975, 1.25]}
  - name: "wall_x0_1"
    shape: {box: [0.1, 4.55, 2.5]}
    pose: {xyz: [0, 6.275, 1.25]}
  - name: "wall_x1_0a"
    shape: {box: [0.1, 1.575, 2.5]}
    pose: {xyz: [4.5, 0.7375, 1.25]}
  - name: "wall_x1_0b"
    shape: {box: [0.1, 1.575, 2.5]}
    pose: {xyz: [4.5, 3.2125, 1.25]}
  - name: "wall_x1_1a"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [4.5, 4.9125, 1.25]}
  - name: "wall_x1_1b"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [4.5, 7.6375, 1.25]}
  - name: "wall_x2_0"
    shape: {box: [0.1, 4.05, 2.5]}
    pose: {xyz: [9, 1.975, 1.25]}
  - name: "wall_x2_1"
    shape: {box: [0.1, 4.55, 2.5]}
    pose: {xyz: [9, 6.275, 1.25]}
  - name: "wall_y0_0"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [2.25, 0, 1.25]}
  - name: "wall_y0_1"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [6.75, 0, 1.25]}
  - name: "wall_y1_0a"
    shape: {box: [1.75, 0.1, 2.5]}
    pose: {xyz: [0.925, 4, 1.25]}
  - name: "wall_y1_0b"
    shape: {box: [1.75, 0.1, 2.5]}
    pose: {xyz: [3.575, 4, 1.25]}
  - name: "wall_y1_1a"
    shape: {box: [1.75, 0.1, 2.5]}
    pose: {xyz: [5.425, 4, 1.25]}
  - name: "wall_y1_1b"
    shape: {box: [1.75, 0.1, 2.5]}
    pose: {xyz: [8.075, 4, 1.25]}
  - name: "wall_y2_0"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [2.25, 8.5, 1.25]}
  - name: "wall_y2_1"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [6.75, 8.5, 1.25]}
  - name: "kitchen_counter/body"
    shape: {box: [1, 0.6, 0.9]}
    pose: {xyz: [0.9, 3.64, 0.45]}
  - name: "fridge/base"
    shape: {box: [0.6, 0.45, 0.1]}
    pose: {xyz: [0.335, 0.9, 0.05], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "fridge/board0"
    shape: {box: [0.6, 0.45, 0.01]}
    pose: {xyz: [0.335, 0.9, 0.405], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "fridge/board1"
    shape: {box: [0.6, 0.45, 0.01]}
    pose: {xyz: [0.335, 0.9, 0.715], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "fridge/top"
    shape: {box: [0.6, 0.45, 0.05]}
    pose: {xyz: [0.335, 0.9, 1.045], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "fridge/freezer"
    shape: {box: [0.6, 0.45, 0.45]}
    pose: {xyz: [0.335, 0.9, 1.295], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "fridge/lid"
    shape: {box: [0.6, 0.45, 0.05]}
    pose: {xyz: [0.335, 0.9, 1.545], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "fridge/left"
    shape: {box: [0.05, 0.5, 1.57]}
    pose: {xyz: [0.31, 0.575, 0.785], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "fridge/right"
    shape: {box: [0.05, 0.5, 1.57]}
    pose: {xyz: [0.31, 1.225, 0.785], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "fridge/back"
    shape: {box: [0.6, 0.05, 1.57]}
    pose: {xyz: [0.085, 0.9, 0.785], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "living_bookshelf/base"
    shape: {box: [0.8, 0.35, 0.08]}
    pose: {xyz: [8.1, 8.245, 0.04]}
  - name: "living_bookshelf/board0"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [8.1, 8.245, 0.39]}
  - name: "living_bookshelf/top"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [8.1, 8.245, 0.71]}
  - name: "living_bookshelf/left"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [7.69, 8.255, 0.36]}
  - name: "living_bookshelf/right"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [8.51, 8.255, 0.36]}
  - name: "living_bookshelf/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [8.1, 8.43, 0.36]}
  - name: "dining_table/top"
    shape: {box: [1, 0.6, 0.04]}
    pose: {xyz: [0.36, 7.6, 0.73], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "dining_table/leg0"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [0.61, 7.15, 0.355], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "dining_table/leg1"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [0.61, 8.05, 0.355], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "dining_table/leg2"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [0.11, 7.15, 0.355], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "dining_table/leg3"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [0.11, 8.05, 0.355], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
containers:
  - id: "kitchen_counter"
    regions:
      - {pose: {xyz: [0.9, 3.64, 1.05]}, size: [1, 0.6, 0.3]}
    surfaces:
      - {pose: {xyz: [0.9, 3.64, 0.9]}, size: [1, 0.6]}
    prior: 1
    keyplaces: 2
  - id: "fridge"
    regions:
      - {pose: {xyz: [0.335, 0.9, 0.25], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [0.6, 0.45, 0.3]}
      - {pose: {xyz: [0.335, 0.9, 0.56], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [0.6, 0.45, 0.3]}
      - {pose: {xyz: [0.335, 0.9, 0.87], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [0.6, 0.45, 0.3]}
    surfaces:
      - {pose: {xyz: [0.335, 0.9, 0.1], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [0.6, 0.45]}
      - {pose: {xyz: [0.335, 0.9, 0.41], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [0.6, 0.45]}
      - {pose: {xyz: [0.335, 0.9, 0.72], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [0.6, 0.45]}
    prior: 1
    keyplaces: 2
  - id: "living_bookshelf"
    regions:
      - {pose: {xyz: [8.1, 8.245, 0.23]}, size: [0.8, 0.35, 0.3]}
      - {pose: {xyz: [8.1, 8.245, 0.55]}, size: [0.8, 0.35, 0.3]}
    surfaces:
      - {pose: {xyz: [8.1, 8.245, 0.08]}, size: [0.8, 0.35]}
      - {pose: {xyz: [8.1, 8.245, 0.4]}, size: [0.8, 0.35]}
    prior: 1
    keyplaces: 2
  - id: "dining_table"
    regions:
      - {pose: {xyz: [0.36, 7.6, 0.9], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [1, 0.6, 0.3]}
    surfaces:
      - {pose: {xyz: [0.36, 7.6, 0.75], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [1, 0.6]}
    prior: 1
    keyplaces: 2
objects:
  - id: "kitchen_counter/cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [1.294240174, 3.437502332, 1.005], quat: [0.7957846942302609, 0, 0, 0.6055796565513494]}
    container: "kitchen_counter"
  - id: "kitchen_counter/sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.977280298, 3.816639586, 0.9875], quat: [0.9470370076816971, 0, 0, 0.3211244401805899]}
    container: "kitchen_counter"
  - id: "kitchen_counter/sugar_box1"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.512521906, 3.568476317, 0.9875], quat: [0.8211240960991494, 0, 0, 0.5707496989095613]}
    container: "kitchen_counter"
  - id: "kitchen_counter/mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [0.604862948, 3.430438527, 0.94]}
    container: "kitchen_counter"
  - id: "kitchen_counter/pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [0.859878795, 3.561071138, 1.02]}
    container: "kitchen_counter"
  - id: "kitchen_counter/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [1.225518761, 3.610865645, 0.95]}
    container: "kitchen_counter"
  - id: "kitchen_counter/sugar_box2"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.986861608, 3.637509387, 0.9875], quat: [0.8039922301987119, 0, 0, 0.5946398017120125]}
    container: "kitchen_counter"
  - id: "kitchen_counter/mustard0"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [0.581343239, 3.795831055, 0.995]}
    container: "kitchen_counter"
  - id: "fridge/mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [0.442674429, 0.690762607, 0.76], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "fridge"
  - id: "fridge/sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.290731382, 0.784199571, 0.1875], quat: [0.39032086136990346, 0, 0, 0.9206788936320071]}
    container: "fridge"
  - id: "fridge/cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [0.435872032, 0.985790311, 0.205], quat: [0.6722256813895954, 0, 0, 0.7403462928118801]}
    container: "fridge"
  - id: "fridge/pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [0.344897213, 0.987687565, 0.53], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "fridge"
  - id: "fridge/pitcher1"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [0.468483324, 0.856633425, 0.53], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "fridge"
  - id: "fridge/bleach0"
    shape: {cylinder: {radius: 0.045, length: 0.25}}
    pose: {xyz: [0.34963524, 0.937670617, 0.225], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "fridge"
  - id: "fridge/pitcher2"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [0.224948057, 0.828490402, 0.84], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "fridge"
  - id: "fridge/sugar_box1"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.429991733, 1.109554112, 0.4975], quat: [0.18268863764072965, 0, 0, 0.9831708201919818]}
    container: "fridge"
  - id: "living_bookshelf/chips_can0"
    shape: {cylinder: {radius: 0.038, length: 0.25}}
    pose: {xyz: [7.814277943, 8.216740271, 0.205]}
    container: "living_bookshelf"
  - id: "living_bookshelf/pudding_box0"
    shape: {box: [0.11, 0.09, 0.035]}
    pose: {xyz: [7.935716725, 8.159791874, 0.0975], quat: [0.9587029526114654, 0, 0, 0.2844092977630274]}
    container: "living_bookshelf"
  - id: "living_bookshelf/bowl0"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [8.134516295, 8.28413042, 0.4275]}
    container: "living_bookshelf"
  - id: "living_bookshelf/bowl1"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [8.087006395, 8.234350615, 0.1075]}
    container: "living_bookshelf"
  - id: "living_bookshelf/cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [8.223803391, 8.167002608, 0.505], quat: [0.988661080965005, 0, 0, 0.15016413348435678]}
    container: "living_bookshelf"
  - id: "living_bookshelf/chips_can1"
    shape: {cylinder: {radius: 0.038, length: 0.25}}
    pose: {xyz: [7.960167172, 8.24006752, 0.525]}
    container: "living_bookshelf"
  - id: "living_bookshelf/cracker_box1"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [8.28993017, 8.329567273, 0.505], quat: [0.804951338779303, 0, 0, 0.5933408313923859]}
    container: "living_bookshelf"
  - id: "living_bookshelf/meat_can0"
    shape: {box: [0.1, 0.05, 0.08]}
    pose: {xyz: [8.224703306, 8.13425336, 0.12], quat: [0.21133829491497252, 0, 0, 0.9774129757182642]}
    container: "living_bookshelf"
  - id: "dining_table/pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [0.37716903, 7.22317091, 0.87], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "dining_table"
  - id: "dining_table/bowl0"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [0.163380542, 7.535184976, 0.7775], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "dining_table"
  - id: "dining_table/chips_can0"
    shape: {cylinder: {radius: 0.038, length: 0.25}}
    pose: {xyz: [0.561070307, 7.167614175, 0.875], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "dining_table"
  - id: "dining_table/bleach0"
    shape: {cylinder: {radius: 0.045, length: 0.25}}
    pose: {xyz: [0.249796311, 7.966919156, 0.875], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "dining_table"
  - id: "dining_table/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [0.219606504, 7.686780181, 0.8], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "dining_table"
  - id: "dining_table/mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [0.60832461, 7.968428031, 0.79], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "dining_table"
  - id: "dining_table/cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [0.244109088, 7.822749562, 0.855], quat: [0.6249158950986499, 0, 0, -0.7806920801782564]}
    container: "dining_table"
  - id: "dining_table/meat_can0"
    shape: {box: [0.1, 0.05, 0.08]}
    pose: {xyz: [0.544796996, 7.407707249, 0.79], quat: [0.42604512113097914, 0, 0, 0.9047019148650506]}
    container: "dining_table"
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
    - {pose: {xyz: [2.25, 2, 1]}, size: [4.4, 3.9, 2]}
    - {pose: {xyz: [6.75, 2, 1]}, size: [4.4, 3.9, 2]}
    - {pose: {xyz: [2.25, 6.25, 1]}, size: [4.4, 4.4, 2]}
    - {pose: {xyz: [6.75, 6.25, 1]}, size: [4.4, 4.4, 2]}
  voxel_size: 0.1
  prior: 0.01
  viewpoint_min_gain: 0.01
prior_bumps: []
floor:
  areas:
    - {pose: {xyz: [2.25, 2, 0.005]}, size: [4.5, 4, 0.01]}
    - {pose: {xyz: [6.75, 2, 0.005]}, size: [4.5, 4, 0.01]}
    - {pose: {xyz: [2.25, 6.25, 0.005]}, size: [4.5, 4.5, 0.01]}
    - {pose: {xyz: [6.75, 6.25, 0.005]}, size: [4.5, 4.5, 0.01]}
  robot_radius: 0.3
  robot_height: 1.5
start: [2.25, 2, 0]
robot: default
