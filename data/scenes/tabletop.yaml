format: "objsearch.scene/1"
name: "tabletop-6-1"
statics:
  - name: "table/top"
    shape: {box: [1.4, 0.8, 0.04]}
    pose: {xyz: [0.7, 0.4, 0.73]}
  - name: "table/leg0"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [0.05, 0.05, 0.355]}
  - name: "table/leg1"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [1.35, 0.05, 0.355]}
  - name: "table/leg2"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [0.05, 0.75, 0.355]}
  - name: "table/leg3"
    shape: {box: [0.05, 0.05, 0.71]}
    pose: {xyz: [1.35, 0.75, 0.355]}
containers:
  - id: "table"
    regions:
      - {pose: {xyz: [0.7, 0.4, 0.9]}, size: [1.4, 0.8, 0.3]}
    surfaces:
      - {pose: {xyz: [0.7, 0.4, 0.75]}, size: [1.4, 0.8]}
    prior: 1
objects:
  - id: "bottle0"
    shape: {cylinder: {radius: 0.035, length: 0.2}}
    pose: {xyz: [0.586634956, 0.544938398, 0.85]}
    container: "table"
  - id: "box0"
    shape: {box: [0.16, 0.1, 0.25]}
    pose: {xyz: [0.451754179, 0.216361175, 0.875], quat: [0.08909677068070376, 0, 0, 0.9960229743606671]}
    container: "table"
  - id: "bottle1"
    shape: {cylinder: {radius: 0.035, length: 0.2}}
    pose: {xyz: [0.814075482, 0.652588512, 0.85]}
    container: "table"
  - id: "box1"
    shape: {box: [0.16, 0.1, 0.25]}
    pose: {xyz: [0.524683499, 0.327405047, 0.875], quat: [0.1762229105361017, 0, 0, 0.98435028612897]}
    container: "table"
  - id: "bottle2"
    shape: {cylinder: {radius: 0.035, length: 0.2}}
    pose: {xyz: [1.080457714, 0.166484971, 0.85]}
    container: "table"
  - id: "box2"
    shape: {box: [0.16, 0.1, 0.25]}
    pose: {xyz: [0.166526923, 0.371616571, 0.875], quat: [0.8728009125651094, 0, 0, 0.4880763946612378]}
    container: "table"
target: {box: [0.05, 0.05, 0.1]}
camera:
  horizontal_fov: 80.21409131831524
  vertical_fov: 45.00010522957486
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
    - {pose: {xyz: [0.7, -1.1, 0.005]}, size: [3, 2.2, 0.01]}
  robot_radius: 0.3
  robot_height: 1.5
start: [0.7, -1, 90]
robot: simple
