# Dogar et al. Fig. 13 from a 3D scene: six objects on a table, two of them
# (h1, h2) hidden behind the others at the start and revealed as the robot
# removes what is in front of them (docs/execution.md, "Hidden objects").
# Hand-made; the simple manipulator of Sec. 6.
format: "objsearch.scene/1"
name: "hidden-fig13"
statics:
  - name: "table/top"
    shape: {box: [1.0, 0.6, 0.04]}
    pose: {xyz: [0.5, 0.3, 0.73]}
containers:
  - id: "table"
    regions:
      - {pose: {xyz: [0.5, 0.3, 0.93]}, size: [1.0, 0.6, 0.36]}
    surfaces:
      - {pose: {xyz: [0.5, 0.3, 0.75]}, size: [1.0, 0.6]}
objects:
  - id: "a"
    shape: {box: [0.26, 0.06, 0.3]}
    pose: {xyz: [0.15, 0.1, 0.9]}
    container: "table"
  - id: "b"
    shape: {box: [0.2, 0.06, 0.3]}
    pose: {xyz: [0.45, 0.1, 0.9]}
    container: "table"
  - id: "c"
    shape: {box: [0.16, 0.06, 0.3]}
    pose: {xyz: [0.72, 0.1, 0.9]}
    container: "table"
  - id: "d"
    shape: {box: [0.06, 0.06, 0.09]}
    pose: {xyz: [0.93, 0.3, 0.795]}
    container: "table"
  - id: "h1"
    shape: {box: [0.05, 0.05, 0.1]}
    pose: {xyz: [0.72, 0.45, 0.8]}
    container: "table"
    hidden: true
  - id: "h2"
    shape: {box: [0.05, 0.05, 0.1]}
    pose: {xyz: [0.15, 0.22, 0.8]}
    container: "table"
    hidden: true
target: {box: [0.06, 0.06, 0.12]}
camera: {horizontal_fov: 80, vertical_fov: 45, height: 1.2, tilt: 20}
cells: {model: poses, xy_step: 0.025, yaw_steps: 2, samples_per_edge: 2}
floor:
  areas:
    - {pose: {xyz: [0.5, -1.1, 0.005]}, size: [3, 2.2, 0.01]}
start: [0.5, -1, 90]
robot: simple
