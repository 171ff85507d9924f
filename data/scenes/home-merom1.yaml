format: "objsearch.scene/1"
name: "home-merom1-1"
statics:
  - name: "wall_x0_0"
    shape: {box: [0.1, 4.55, 2.5]}
    pose: {xyz: [0, 2.225, 1.25]}
  - name: "wall_x0_1"
    shape: {box: [0.1, 4.55, 2.5]}
    pose: {xyz: [0, 6.775, 1.25]}
  - name: "wall_x1_0a"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [4.5, 0.8625, 1.25]}
  - name: "wall_x1_0b"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [4.5, 3.5875, 1.25]}
  - name: "wall_x1_1a"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [4.5, 5.4125, 1.25]}
  - name: "wall_x1_1b"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [4.5, 8.1375, 1.25]}
  - name: "wall_x2_0a"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [9, 0.8625, 1.25]}
  - name: "wall_x2_0b"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [9, 3.5875, 1.25]}
  - name: "wall_x2_1a"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [9, 5.4125, 1.25]}
  - name: "wall_x2_1b"
    shape: {box: [0.1, 1.825, 2.5]}
    pose: {xyz: [9, 8.1375, 1.25]}
  - name: "wall_x3_0"
    shape: {box: [0.1, 4.55, 2.5]}
    pose: {xyz: [13, 2.225, 1.25]}
  - name: "wall_x3_1"
    shape: {box: [0.1, 4.55, 2.5]}
    pose: {xyz: [13, 6.775, 1.25]}
  - name: "wall_y0_0"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [2.25, 0, 1.25]}
  - name: "wall_y0_1"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [6.75, 0, 1.25]}
  - name: "wall_y0_2"
    shape: {box: [3.9, 0.1, 2.5]}
    pose: {xyz: [11, 0, 1.25]}
  - name: "wall_y1_0a"
    shape: {box: [1.75, 0.1, 2.5]}
    pose: {xyz: [0.925, 4.5, 1.25]}
  - name: "wall_y1_0b"
    shape: {box: [1.75, 0.1, 2.5]}
    pose: {xyz: [3.575, 4.5, 1.25]}
  - name: "wall_y1_1a"
    shape: {box: [1.75, 0.1, 2.5]}
    pose: {xyz: [5.425, 4.5, 1.25]}
  - name: "wall_y1_1b"
    shape: {box: [1.75, 0.1, 2.5]}
    pose: {xyz: [8.075, 4.5, 1.25]}
  - name: "wall_y1_2a"
    shape: {box: [1.5, 0.1, 2.5]}
    pose: {xyz: [9.8, 4.5, 1.25]}
  - name: "wall_y1_2b"
    shape: {box: [1.5, 0.1, 2.5]}
    pose: {xyz: [12.2, 4.5, 1.25]}
  - name: "wall_y2_0"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [2.25, 9, 1.25]}
  - name: "wall_y2_1"
    shape: {box: [4.4, 0.1, 2.5]}
    pose: {xyz: [6.75, 9, 1.25]}
  - name: "wall_y2_2"
    shape: {box: [3.9, 0.1, 2.5]}
    pose: {xyz: [11, 9, 1.25]}
  - name: "kitchen_counter/body"
    shape: {box: [1, 0.6, 0.9]}
    pose: {xyz: [0.9, 4.14, 0.45]}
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
  - name: "kitchen_cabinet/base"
    shape: {box: [0.8, 0.4, 0.08]}
    pose: {xyz: [3.6, 0.28, 0.04], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/rail0"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [3.6, 0.49, 0.36], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/board0"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [3.6, 0.28, 0.39], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/rail1"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [3.6, 0.49, 0.68], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/top"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [3.6, 0.28, 0.71], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/left"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [4.01, 0.28, 0.36], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/right"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [3.19, 0.28, 0.36], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [3.6, 0.07, 0.36], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/stile_left"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [3.98, 0.49, 0.36], quat: [0, 0, 0, 1]}
  - name: "kitchen_cabinet/stile_right"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [3.22, 0.49, 0.36], quat: [0, 0, 0, 1]}
  - name: "dining_table/top"
    shape: {box: [1, 0.6, 0.04]}
    pose: {xyz: [5.4, 4.14, 0.73]}
  - name: "dining_table/leg0"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [4.95, 3.89, 0.355]}
  - name: "dining_table/leg1"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [5.85, 3.89, 0.355]}
  - name: "dining_table/leg2"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [4.95, 4.39, 0.355]}
  - name: "dining_table/leg3"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [5.85, 4.39, 0.355]}
  - name: "dining_cabinet/base"
    shape: {box: [0.8, 0.4, 0.08]}
    pose: {xyz: [8.72, 0.9, 0.04], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "dining_cabinet/rail0"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [8.51, 0.9, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "dining_cabinet/board0"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [8.72, 0.9, 0.39], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "dining_cabinet/rail1"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [8.51, 0.9, 0.68], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "dining_cabinet/top"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [8.72, 0.9, 0.71], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "dining_cabinet/left"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [8.72, 1.31, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "dining_cabinet/right"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [8.72, 0.49, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "dining_cabinet/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [8.93, 0.9, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "dining_cabinet/stile_left"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [8.51, 1.28, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "dining_cabinet/stile_right"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [8.51, 0.52, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "living_bookshelf/base"
    shape: {box: [0.8, 0.35, 0.08]}
    pose: {xyz: [12.1, 4.245, 0.04]}
  - name: "living_bookshelf/board0"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [12.1, 4.245, 0.39]}
  - name: "living_bookshelf/top"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [12.1, 4.245, 0.71]}
  - name: "living_bookshelf/left"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [11.69, 4.255, 0.36]}
  - name: "living_bookshelf/right"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [12.51, 4.255, 0.36]}
  - name: "living_bookshelf/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [12.1, 4.43, 0.36]}
  - name: "living_table/top"
    shape: {box: [1, 0.6, 0.04]}
    pose: {xyz: [9.9, 0.36, 0.73], quat: [0, 0, 0, 1]}
  - name: "living_table/leg0"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [10.35, 0.61, 0.355], quat: [0, 0, 0, 1]}
  - name: "living_table/leg1"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [9.45, 0.61, 0.355], quat: [0, 0, 0, 1]}
  - name: "living_table/leg2"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [10.35, 0.11, 0.355], quat: [0, 0, 0, 1]}
  - name: "living_table/leg3"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [9.45, 0.11, 0.355], quat: [0, 0, 0, 1]}
  - name: "study_shelf/base"
    shape: {box: [0.8, 0.35, 0.08]}
    pose: {xyz: [0.9, 8.745, 0.04]}
  - name: "study_shelf/board0"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [0.9, 8.745, 0.39]}
  - name: "study_shelf/top"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [0.9, 8.745, 0.71]}
  - name: "study_shelf/left"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [0.49, 8.755, 0.36]}
  - name: "study_shelf/right"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [1.31, 8.755, 0.36]}
  - name: "study_shelf/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [0.9, 8.93, 0.36]}
  - name: "bedroom_shelf/base"
    shape: {box: [0.8, 0.35, 0.08]}
    pose: {xyz: [4.755, 8.1, 0.04], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "bedroom_shelf/board0"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [4.755, 8.1, 0.39], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "bedroom_shelf/top"
    shape: {box: [0.8, 0.35, 0.02]}
    pose: {xyz: [4.755, 8.1, 0.71], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "bedroom_shelf/left"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [4.745, 7.69, 0.36], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "bedroom_shelf/right"
    shape: {box: [0.02, 0.37, 0.72]}
    pose: {xyz: [4.745, 8.51, 0.36], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "bedroom_shelf/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [4.57, 8.1, 0.36], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
  - name: "bath_cabinet/base"
    shape: {box: [0.8, 0.4, 0.08]}
    pose: {xyz: [12.72, 5.4, 0.04], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bath_cabinet/rail0"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [12.51, 5.4, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bath_cabinet/board0"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [12.72, 5.4, 0.39], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bath_cabinet/rail1"
    shape: {box: [0.72, 0.02, 0.04]}
    pose: {xyz: [12.51, 5.4, 0.68], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bath_cabinet/top"
    shape: {box: [0.8, 0.4, 0.02]}
    pose: {xyz: [12.72, 5.4, 0.71], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bath_cabinet/left"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [12.72, 5.81, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bath_cabinet/right"
    shape: {box: [0.02, 0.44, 0.72]}
    pose: {xyz: [12.72, 4.99, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bath_cabinet/back"
    shape: {box: [0.8, 0.02, 0.72]}
    pose: {xyz: [12.93, 5.4, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bath_cabinet/stile_left"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [12.51, 5.78, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
  - name: "bath_cabinet/stile_right"
    shape: {box: [0.04, 0.02, 0.72]}
    pose: {xyz: [12.51, 5.02, 0.36], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
containers:
  - id: "kitchen_counter"
    regions:
      - {pose: {xyz: [0.9, 4.14, 1.05]}, size: [1, 0.6, 0.3]}
    surfaces:
      - {pose: {xyz: [0.9, 4.14, 0.9]}, size: [1, 0.6]}
    prior: 28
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
    prior: 10
    keyplaces: 2
  - id: "kitchen_cabinet"
    regions:
      - {pose: {xyz: [3.6, 0.28, 0.23], quat: [0, 0, 0, 1]}, size: [0.8, 0.4, 0.3]}
      - {pose: {xyz: [3.6, 0.28, 0.55], quat: [0, 0, 0, 1]}, size: [0.8, 0.4, 0.3]}
    surfaces:
      - {pose: {xyz: [3.6, 0.28, 0.08], quat: [0, 0, 0, 1]}, size: [0.8, 0.4]}
      - {pose: {xyz: [3.6, 0.28, 0.4], quat: [0, 0, 0, 1]}, size: [0.8, 0.4]}
    prior: 2.35
    keyplaces: 2
  - id: "dining_table"
    regions:
      - {pose: {xyz: [5.4, 4.14, 0.9]}, size: [1, 0.6, 0.3]}
    surfaces:
      - {pose: {xyz: [5.4, 4.14, 0.75]}, size: [1, 0.6]}
    prior: 1
    keyplaces: 2
  - id: "dining_cabinet"
    regions:
      - {pose: {xyz: [8.72, 0.9, 0.23], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.4, 0.3]}
      - {pose: {xyz: [8.72, 0.9, 0.55], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.4, 0.3]}
    surfaces:
      - {pose: {xyz: [8.72, 0.9, 0.08], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.4]}
      - {pose: {xyz: [8.72, 0.9, 0.4], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.4]}
    prior: 1
    keyplaces: 2
  - id: "living_bookshelf"
    regions:
      - {pose: {xyz: [12.1, 4.245, 0.23]}, size: [0.8, 0.35, 0.3]}
      - {pose: {xyz: [12.1, 4.245, 0.55]}, size: [0.8, 0.35, 0.3]}
    surfaces:
      - {pose: {xyz: [12.1, 4.245, 0.08]}, size: [0.8, 0.35]}
      - {pose: {xyz: [12.1, 4.245, 0.4]}, size: [0.8, 0.35]}
    prior: 1
    keyplaces: 2
  - id: "living_table"
    regions:
      - {pose: {xyz: [9.9, 0.36, 0.9], quat: [0, 0, 0, 1]}, size: [1, 0.6, 0.3]}
    surfaces:
      - {pose: {xyz: [9.9, 0.36, 0.75], quat: [0, 0, 0, 1]}, size: [1, 0.6]}
    prior: 1
    keyplaces: 2
  - id: "study_shelf"
    regions:
      - {pose: {xyz: [0.9, 8.745, 0.23]}, size: [0.8, 0.35, 0.3]}
      - {pose: {xyz: [0.9, 8.745, 0.55]}, size: [0.8, 0.35, 0.3]}
    surfaces:
      - {pose: {xyz: [0.9, 8.745, 0.08]}, size: [0.8, 0.35]}
      - {pose: {xyz: [0.9, 8.745, 0.4]}, size: [0.8, 0.35]}
    prior: 1
    keyplaces: 2
  - id: "bedroom_shelf"
    regions:
      - {pose: {xyz: [4.755, 8.1, 0.23], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [0.8, 0.35, 0.3]}
      - {pose: {xyz: [4.755, 8.1, 0.55], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [0.8, 0.35, 0.3]}
    surfaces:
      - {pose: {xyz: [4.755, 8.1, 0.08], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [0.8, 0.35]}
      - {pose: {xyz: [4.755, 8.1, 0.4], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}, size: [0.8, 0.35]}
    prior: 1
    keyplaces: 2
  - id: "bath_cabinet"
    regions:
      - {pose: {xyz: [12.72, 5.4, 0.23], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.4, 0.3]}
      - {pose: {xyz: [12.72, 5.4, 0.55], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.4, 0.3]}
    surfaces:
      - {pose: {xyz: [12.72, 5.4, 0.08], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.4]}
      - {pose: {xyz: [12.72, 5.4, 0.4], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}, size: [0.8, 0.4]}
    prior: 1
    keyplaces: 2
objects:
  - id: "kitchen_counter/cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [1.294240174, 3.937502332, 1.005], quat: [0.7957846942302609, 0, 0, 0.6055796565513494]}
    container: "kitchen_counter"
  - id: "kitchen_counter/sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.977280298, 4.316639586, 0.9875], quat: [0.9470370076816971, 0, 0, 0.3211244401805899]}
    container: "kitchen_counter"
  - id: "kitchen_counter/sugar_box1"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.512521906, 4.068476317, 0.9875], quat: [0.8211240960991494, 0, 0, 0.5707496989095613]}
    container: "kitchen_counter"
  - id: "kitchen_counter/mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [0.604862948, 3.930438527, 0.94]}
    container: "kitchen_counter"
  - id: "kitchen_counter/pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [0.859878795, 4.061071138, 1.02]}
    container: "kitchen_counter"
  - id: "kitchen_counter/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [1.225518761, 4.110865645, 0.95]}
    container: "kitchen_counter"
  - id: "kitchen_counter/sugar_box2"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [0.986861608, 4.137509387, 0.9875], quat: [0.8039922301987119, 0, 0, 0.5946398017120125]}
    container: "kitchen_counter"
  - id: "kitchen_counter/mustard0"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [0.581343239, 4.295831055, 0.995]}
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
  - id: "kitchen_cabinet/chips_can0"
    shape: {cylinder: {radius: 0.038, length: 0.25}}
    pose: {xyz: [3.885722057, 0.313611951, 0.205], quat: [0, 0, 0, 1]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/pudding_box0"
    shape: {box: [0.11, 0.09, 0.035]}
    pose: {xyz: [3.764283275, 0.386033888, 0.0975], quat: [0.2844092977630274, -0, -0, -0.9587029526114654]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/bowl0"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [3.565483705, 0.230000017, 0.4275], quat: [0, 0, 0, 1]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/bowl1"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [3.612993605, 0.293607548, 0.1075], quat: [0, 0, 0, 1]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [3.476196609, 0.374578595, 0.505], quat: [0.15016413348435678, -0, -0, -0.988661080965005]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/chips_can1"
    shape: {cylinder: {radius: 0.038, length: 0.25}}
    pose: {xyz: [3.95298932, 0.361358556, 0.205], quat: [0, 0, 0, 1]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/mustard0"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [3.439888974, 0.35701781, 0.175], quat: [0, 0, 0, 1]}
    container: "kitchen_cabinet"
  - id: "kitchen_cabinet/mustard1"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [3.40323683, 0.125252968, 0.495], quat: [0, 0, 0, 1]}
    container: "kitchen_cabinet"
  - id: "dining_table/meat_can0"
    shape: {box: [0.1, 0.05, 0.08]}
    pose: {xyz: [5.388635449, 4.026158155, 0.79], quat: [0.8782848570600398, 0, 0, 0.4781377519701049]}
    container: "dining_table"
  - id: "dining_table/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [5.569512705, 3.911641457, 0.8]}
    container: "dining_table"
  - id: "dining_table/pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [5.02317091, 4.12283097, 0.87]}
    container: "dining_table"
  - id: "dining_table/bowl0"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [5.335184976, 4.336619458, 0.7775]}
    container: "dining_table"
  - id: "dining_table/chips_can0"
    shape: {cylinder: {radius: 0.038, length: 0.25}}
    pose: {xyz: [4.967614175, 3.938929693, 0.875]}
    container: "dining_table"
  - id: "dining_table/bleach0"
    shape: {cylinder: {radius: 0.045, length: 0.25}}
    pose: {xyz: [5.766919156, 4.250203689, 0.875]}
    container: "dining_table"
  - id: "dining_table/soup_can1"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [5.486780181, 4.280393496, 0.8]}
    container: "dining_table"
  - id: "dining_table/mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [5.768428031, 3.89167539, 0.79]}
    container: "dining_table"
  - id: "dining_cabinet/cracker_box0"
    shape: {box: [0.16, 0.06, 0.21]}
    pose: {xyz: [8.789200459, 0.731530287, 0.185], quat: [0.7806920801782565, 0, 0, 0.6249158950986499]}
    container: "dining_cabinet"
  - id: "dining_cabinet/meat_can0"
    shape: {box: [0.1, 0.05, 0.08]}
    pose: {xyz: [8.610976979, 1.048642563, 0.12], quat: [0.9047019148650506, 0, 0, -0.42604512113097914]}
    container: "dining_cabinet"
  - id: "dining_cabinet/pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [8.685714009, 1.189479009, 0.52], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "dining_cabinet"
  - id: "dining_cabinet/pitcher1"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [8.702359668, 0.825997728, 0.2], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "dining_cabinet"
  - id: "dining_cabinet/pitcher2"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [8.747872684, 1.109816312, 0.2], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "dining_cabinet"
  - id: "dining_cabinet/pitcher3"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [8.661228633, 0.693072779, 0.52], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "dining_cabinet"
  - id: "dining_cabinet/coffee_can0"
    shape: {cylinder: {radius: 0.051, length: 0.14}}
    pose: {xyz: [8.807540666, 0.775220552, 0.47], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "dining_cabinet"
  - id: "dining_cabinet/pitcher4"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [8.661103066, 0.937028281, 0.52], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "dining_cabinet"
  - id: "living_bookshelf/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [12.000829275, 4.260262153, 0.45]}
    container: "living_bookshelf"
  - id: "living_bookshelf/chips_can0"
    shape: {cylinder: {radius: 0.038, length: 0.25}}
    pose: {xyz: [12.253966725, 4.343912991, 0.205]}
    container: "living_bookshelf"
  - id: "living_bookshelf/pitcher0"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [12.394463187, 4.31679824, 0.2]}
    container: "living_bookshelf"
  - id: "living_bookshelf/meat_can0"
    shape: {box: [0.1, 0.05, 0.08]}
    pose: {xyz: [12.167453772, 4.156881113, 0.12], quat: [0.016567891061235792, 0, 0, 0.9998627430731595]}
    container: "living_bookshelf"
  - id: "living_bookshelf/pitcher1"
    shape: {cylinder: {radius: 0.07, length: 0.24}}
    pose: {xyz: [12.135209655, 4.290091576, 0.2]}
    container: "living_bookshelf"
  - id: "living_bookshelf/bleach0"
    shape: {cylinder: {radius: 0.045, length: 0.25}}
    pose: {xyz: [12.208310404, 4.261005554, 0.525]}
    container: "living_bookshelf"
  - id: "living_bookshelf/bowl0"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [11.889265285, 4.209137185, 0.4275]}
    container: "living_bookshelf"
  - id: "living_table/sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [9.976031512, 0.518588416, 0.8375], quat: [0.9469913429700118, 0, 0, -0.3212590797780721]}
    container: "living_table"
  - id: "living_table/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [10.108460089, 0.406617137, 0.8], quat: [0, 0, 0, 1]}
    container: "living_table"
  - id: "living_table/bleach0"
    shape: {cylinder: {radius: 0.045, length: 0.25}}
    pose: {xyz: [10.193593949, 0.425974317, 0.875], quat: [0, 0, 0, 1]}
    container: "living_table"
  - id: "living_table/chips_can0"
    shape: {cylinder: {radius: 0.038, length: 0.25}}
    pose: {xyz: [9.677270364, 0.477930414, 0.875], quat: [0, 0, 0, 1]}
    container: "living_table"
  - id: "living_table/mustard0"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [10.078177193, 0.525860275, 0.845], quat: [0, 0, 0, 1]}
    container: "living_table"
  - id: "living_table/pudding_box0"
    shape: {box: [0.11, 0.09, 0.035]}
    pose: {xyz: [9.778692603, 0.380926524, 0.7675], quat: [0.3711756903325017, -0, -0, -0.928562656424536]}
    container: "living_table"
  - id: "living_table/sugar_box1"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [9.886821933, 0.115869407, 0.8375], quat: [0.7079776328429352, 0, 0, -0.7062348556918682]}
    container: "living_table"
  - id: "study_shelf/mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [0.610558534, 8.784679803, 0.12]}
    container: "study_shelf"
  - id: "study_shelf/bleach0"
    shape: {cylinder: {radius: 0.045, length: 0.25}}
    pose: {xyz: [0.752025473, 8.839314849, 0.205]}
    container: "study_shelf"
  - id: "study_shelf/meat_can0"
    shape: {box: [0.1, 0.05, 0.08]}
    pose: {xyz: [1.039304613, 8.682721589, 0.44], quat: [0.9997209098757824, 0, 0, 0.023624190084270812]}
    container: "study_shelf"
  - id: "study_shelf/coffee_can0"
    shape: {cylinder: {radius: 0.051, length: 0.14}}
    pose: {xyz: [0.644940043, 8.688265653, 0.47]}
    container: "study_shelf"
  - id: "study_shelf/sugar_box0"
    shape: {box: [0.09, 0.04, 0.175]}
    pose: {xyz: [1.140648212, 8.683788695, 0.1675], quat: [0.7749580000700788, 0, 0, 0.6320127357319502]}
    container: "study_shelf"
  - id: "study_shelf/bowl0"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [0.886487085, 8.67665009, 0.4275]}
    container: "study_shelf"
  - id: "study_shelf/bowl1"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [1.154808287, 8.822115989, 0.1075]}
    container: "study_shelf"
  - id: "bedroom_shelf/mustard0"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [4.830255943, 7.910856191, 0.495], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "bedroom_shelf"
  - id: "bedroom_shelf/pudding_box0"
    shape: {box: [0.11, 0.09, 0.035]}
    pose: {xyz: [4.69825244, 8.03362696, 0.0975], quat: [0.35310908316785405, -0, -0, -0.9355821585432021]}
    container: "bedroom_shelf"
  - id: "bedroom_shelf/mustard1"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [4.7674259, 8.238557155, 0.175], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "bedroom_shelf"
  - id: "bedroom_shelf/mustard2"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [4.625071918, 8.180070201, 0.175], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "bedroom_shelf"
  - id: "bedroom_shelf/pudding_box1"
    shape: {box: [0.11, 0.09, 0.035]}
    pose: {xyz: [4.727818498, 8.409144996, 0.0975], quat: [0.4581646673375304, 0, 0, 0.8888673340850647]}
    container: "bedroom_shelf"
  - id: "bedroom_shelf/meat_can0"
    shape: {box: [0.1, 0.05, 0.08]}
    pose: {xyz: [4.729448457, 7.925043088, 0.44], quat: [0.6359784665999244, 0, 0, 0.7717068031456045]}
    container: "bedroom_shelf"
  - id: "bedroom_shelf/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [4.87946012, 8.213096574, 0.45], quat: [0.7071067811865476, 0, 0, 0.7071067811865475]}
    container: "bedroom_shelf"
  - id: "bath_cabinet/chips_can0"
    shape: {cylinder: {radius: 0.038, length: 0.25}}
    pose: {xyz: [12.641254103, 5.224755491, 0.525], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "bath_cabinet"
  - id: "bath_cabinet/mug0"
    shape: {cylinder: {radius: 0.04, length: 0.08}}
    pose: {xyz: [12.693437518, 5.510633221, 0.44], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "bath_cabinet"
  - id: "bath_cabinet/bowl0"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [12.631137579, 5.465921695, 0.1075], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "bath_cabinet"
  - id: "bath_cabinet/soup_can0"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [12.875177582, 5.569459172, 0.13], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "bath_cabinet"
  - id: "bath_cabinet/mustard0"
    shape: {cylinder: {radius: 0.04, length: 0.19}}
    pose: {xyz: [12.782798124, 5.21697391, 0.175], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "bath_cabinet"
  - id: "bath_cabinet/soup_can1"
    shape: {cylinder: {radius: 0.034, length: 0.1}}
    pose: {xyz: [12.771956461, 5.492491449, 0.13], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "bath_cabinet"
  - id: "bath_cabinet/bowl1"
    shape: {cylinder: {radius: 0.08, length: 0.055}}
    pose: {xyz: [12.779869157, 5.711482782, 0.1075], quat: [0.7071067811865476, 0, 0, -0.7071067811865475]}
    container: "bath_cabinet"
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
    - {pose: {xyz: [6.75, 2.25, 1]}, size: [4.4, 4.4, 2]}
    - {pose: {xyz: [11, 2.25, 1]}, size: [3.9, 4.4, 2]}
    - {pose: {xyz: [2.25, 6.75, 1]}, size: [4.4, 4.4, 2]}
    - {pose: {xyz: [6.75, 6.75, 1]}, size: [4.4, 4.4, 2]}
    - {pose: {xyz: [11, 6.75, 1]}, size: [3.9, 4.4, 2]}
  voxel_size: 0.1
  prior: 0.01
  viewpoint_min_gain: 0.01
prior_bumps: []
floor:
  areas:
    - {pose: {xyz: [2.25, 2.25, 0.005]}, size: [4.5, 4.5, 0.01]}
    - {pose: {xyz: [6.75, 2.25, 0.005]}, size: [4.5, 4.5, 0.01]}
    - {pose: {xyz: [11, 2.25, 0.005]}, size: [4, 4.5, 0.01]}
    - {pose: {xyz: [2.25, 6.75, 0.005]}, size: [4.5, 4.5, 0.01]}
    - {pose: {xyz: [6.75, 6.75, 0.005]}, size: [4.5, 4.5, 0.01]}
    - {pose: {xyz: [11, 6.75, 0.005]}, size: [4, 4.5, 0.01]}
  robot_radius: 0.3
  robot_height: 1.5
start: [2.25, 2.25, 0]
robot: default
