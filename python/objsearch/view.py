"""A 3D view of a scene and a plan in MeshCat (docs/viewer.md says why MeshCat).

The static world grey, containers' regions as blue box outlines, movable objects
coloured by the order the plan picks them (legend in the page; the unpicked
ones beige), the hidden cells as points coloured by prior weight (one colour
for a uniform prior), key-places as spheres (the start red, container
key-places green, viewpoints blue), the plan's base paths as red lines, and
the robot (its links' meshes from its URDF, or a disc for Dogar's simple
manipulator) animated step by step: along the planned base paths, and the
arm through each pick's planned joint waypoints, carrying the object out.

Two outputs of one list of MeshCat commands: a self-contained HTML file
(MeshCat's viewer script embedded, nothing fetched from a network) and a
live MeshCat server. Needs ``pip install objsearch[view]``.
"""
from __future__ import annotations

import html as html_text
import os
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

if TYPE_CHECKING:
    from .picture import Meshes

FPS = 30
# Plan seconds per second of animation: a plan of minutes plays in under one.
SPEEDUP = 4.0
# Pick-order colours: the first pick red, then along the ramp to blue.
PICK_RAMP = [(0.843, 0.098, 0.110), (0.992, 0.682, 0.380), (0.651, 0.851, 0.416), (0.169, 0.514, 0.729)]
UNPICKED = (0.85, 0.79, 0.70)
STATIC = 0x9a9a9a
REGION = 0x1f5fbf
DRIVE = 0xd62728
HIDDEN_UNIFORM = (0.416, 0.239, 0.604)
KEYPLACE = {"start": 0xd62728, "container": 0x2ca02c, "viewpoint": 0x1f77b4}
# A removed object is put away under the floor, out of view.
PUT_AWAY = np.array([0.0, 0.0, -50.0])
LEG_SAMPLES = 4  # poses per arm leg (the viewer interpolates link poses linearly between them)


def need_meshcat() -> None:
    try:
        import meshcat  # noqa: F401
        import umsgpack  # noqa: F401
    except ImportError:
        from . import _core
        from ._extras import EXTRAS

        raise _core.Error(f"objsearch view needs MeshCat: {EXTRAS['view']}") from None


def pick_colours(n: int) -> List[Tuple[float, float, float]]:
    """n colours along PICK_RAMP, the first pick's first."""
    if n <= 0:
        return []
    ramp = np.asarray(PICK_RAMP)
    out: List[Tuple[float, float, float]] = []
    for i in range(n):
        t = 0.0 if n == 1 else i / (n - 1) * (len(ramp) - 1)
        k = min(int(t), len(ramp) - 2)
        r, g, b = (float(c) for c in ramp[k] + (t - k) * (ramp[k + 1] - ramp[k]))
        out.append((r, g, b))
    return out


def hex_colour(rgb: Sequence[float]) -> int:
    r, g, b = (int(round(255 * max(0.0, min(1.0, c)))) for c in rgb)
    return (r << 16) | (g << 8) | b


def _yaw_pose(x: float, y: float, yaw: float, z: float = 0.0) -> np.ndarray:
    t = np.eye(4)
    c, s = np.cos(yaw), np.sin(yaw)
    t[:2, :2] = [[c, -s], [s, c]]
    t[:3, 3] = [x, y, z]
    return t


def chosen_grasps(problem: Any, plan: Any) -> Dict[int, int]:
    """{problem object index: the grasp its pick uses}: the fastest grasp
    whose blockers are gone by then (the rule evaluate times picks by)."""
    objects = problem.to_dict()["objects"]
    index = {o["id"]: i for i, o in enumerate(objects)}
    removed = set()
    out: Dict[int, int] = {}
    for s in plan.steps:
        if s.action != "pick":
            continue
        i = index[s.target]
        o = objects[i]
        grasps = o.get("grasps") or [{"time": o.get("pick_time", 0.0), "blocked_by": o.get("blocked_by", [])}]
        best = None
        for g, grasp in enumerate(grasps):
            blockers = [index[b] if isinstance(b, str) else b for b in grasp.get("blocked_by", [])]
            if all(b in removed for b in blockers) and (best is None or grasp["time"] < grasps[best]["time"]):
                best = g
        if best is not None:
            out[i] = best
        removed.add(i)
    return out


class Timeline:
    """Keyframes (plan seconds) per MeshCat path: poses, later lowered into
    one MeshCat Animation."""

    def __init__(self) -> None:
        self.tracks: Dict[str, List[Tuple[float, np.ndarray]]] = {}

    def key(self, path: str, t: float, pose: np.ndarray) -> None:
        self.tracks.setdefault(path, []).append((t, np.asarray(pose, dtype=float)))

    def animation(self) -> Any:
        from meshcat.animation import Animation, AnimationClip, js_position, js_quaternion
        from meshcat.path import Path

        anim = Animation(default_framerate=FPS)
        for path, keys in self.tracks.items():
            clip = AnimationClip(fps=FPS)
            for t, pose in keys:
                frame = round(t / SPEEDUP * FPS, 3)
                clip.set_property(frame, "position", "vector3", js_position(pose))
                clip.set_property(frame, "quaternion", "quaternion", js_quaternion(pose))
            anim.clips[Path(tuple(p for p in path.split("/") if p))] = clip
        return anim


def _mesh_object(vertices: np.ndarray, faces: np.ndarray, colour: int, opacity: float = 1.0,
                 basic: bool = False) -> Any:
    import meshcat.geometry as g

    kw = dict(color=colour, opacity=opacity, transparent=opacity < 1.0)
    material = g.MeshBasicMaterial(**kw) if basic else g.MeshLambertMaterial(**kw)
    return g.Mesh(g.TriangularMeshGeometry(vertices, faces), material)


def _box_edges(vertices: np.ndarray) -> Any:
    """The 12 edges of a box's bounds (a container region drawn as its
    outline: a translucent fill would tint the objects inside)."""
    import itertools

    import meshcat.geometry as g

    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    corners = {c: np.where(np.array(c, dtype=bool), hi, lo) for c in itertools.product((0, 1), repeat=3)}
    ends = [np.vstack([corners[a], corners[b]]) for a, b in itertools.combinations(corners, 2)
            if sum(x != y for x, y in zip(a, b)) == 1]
    return g.LineSegments(g.PointsGeometry(np.vstack(ends).T.astype(np.float32)),
                          g.LineBasicMaterial(color=REGION, linewidth=2))


def scene_commands(scene: Any, problem: Any, plan: Optional[Any], report: Any, robot: Optional[Any] = None,
                   robot_radius: float = 0.3) -> Tuple[List[Any], List[Tuple[int, str, Tuple[float, float, float]]]]:
    """(MeshCat commands, legend [(step number, object id, colour)])."""
    import meshcat.geometry as g
    from meshcat.commands import SetAnimation, SetObject, SetProperty, SetTransform
    from meshcat.path import Path

    from .picture import is_uniform, plan_steps

    def path(p: str) -> Any:
        return Path(("meshcat",) + tuple(q for q in p.split("/") if q))

    cmds: List[Any] = []

    def put(p: str, obj: Any, pose: Optional[np.ndarray] = None) -> None:
        cmds.append(SetObject(obj, path=path(p)))
        if pose is not None:
            cmds.append(SetTransform(pose, path(p)))

    meshes = scene.meshes()
    for k, (name, v, f, pose) in enumerate(meshes["statics"]):
        put(f"world/static/{k}", _mesh_object(v, f, STATIC), pose)
    for k, (cid, v, f, pose) in enumerate(meshes["regions"]):
        put(f"world/containers/{cid}/{k}", _box_edges(v), pose)

    picks, drives = plan_steps(problem, plan) if plan is not None else ({}, [])
    order = sorted(picks, key=lambda o: picks[o])
    colours = dict(zip(order, pick_colours(len(order))))
    legend = [(picks[o], o, colours[o]) for o in order]
    object_pose = {}
    object_mesh = {}
    for oid, v, f, pose in meshes["objects"]:
        put(f"world/objects/{oid}", _mesh_object(v, f, hex_colour(colours.get(oid, UNPICKED)), basic=oid in colours), pose)
        object_pose[oid] = pose
        object_mesh[oid] = (v, f)

    centres = np.asarray(report.cell_centres)
    hidden = np.asarray(report.cell_occluded, dtype=bool)
    if len(centres) and hidden.any():
        pts = centres[hidden]
        w = np.asarray(problem.cell_weights)
        w = w[hidden] if len(w) == len(centres) else np.zeros(len(pts))
        if is_uniform(w):
            colour = np.tile(HIDDEN_UNIFORM, (len(pts), 1))
        else:  # low weight dark purple, high yellow
            t = ((w - w.min()) / np.ptp(w))[:, None]
            colour = (1 - t) * np.array([0.27, 0.0, 0.33]) + t * np.array([0.99, 0.91, 0.14])
        cmds.append(SetObject(g.Points(g.PointsGeometry(pts.T.astype(np.float32), colour.T.astype(np.float32)),
                                       g.PointsMaterial(size=0.015)), path=path("world/hidden_cells")))

    positions = np.asarray(report.keyplace_positions)
    for i, (kid, kind) in enumerate(problem.keyplaces[:len(positions)]):
        marker = KEYPLACE["start"] if kid == problem.start else KEYPLACE.get(str(kind), KEYPLACE["viewpoint"])
        put(f"world/keyplaces/{kid}", g.Mesh(g.Sphere(0.06), g.MeshLambertMaterial(color=marker)),
            _yaw_pose(positions[i][0], positions[i][1], 0.0, 0.06))
    for n, a, b in drives:
        line = np.asarray(report.base_path(a, b)) if a != b else np.zeros((0, 2))
        if len(line) < 2:
            continue
        xyz = np.column_stack([line, np.full(len(line), 0.02)]).T.astype(np.float32)
        put(f"world/drives/{n}", g.Line(g.PointsGeometry(xyz), g.LineBasicMaterial(color=DRIVE, linewidth=3)))

    # The robot: its links' meshes (URDF), else a disc for the base.
    links: List[str] = []
    if robot is not None:
        for link in robot.link_names:
            for k, shape in enumerate(robot.link_geometry(link)):
                if len(shape["faces"]) == 0:
                    continue
                put(f"robot/{link}/{k}", _mesh_object(shape["vertices"], shape["faces"], 0x4a5a6a), shape["pose"])
                if link not in links:
                    links.append(link)
    else:
        disc = g.Mesh(g.Cylinder(0.3, robot_radius), g.MeshLambertMaterial(color=0x4a5a6a, opacity=0.8, transparent=True))
        put("robot/base/disc", disc, np.array([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0.15], [0, 0, 0, 1.0]]))

    # Before the animation plays: the robot at the start, the arm at rest.
    ids = [k for k, _ in problem.keyplaces]
    start = positions[ids.index(problem.start)] if len(positions) else np.zeros(2)
    yaw0 = float(np.radians(scene.start[2])) if len(scene.start) > 2 else 0.0
    timeline = _animate(problem, plan, report, robot, links, object_pose, drives, yaw0)
    for p, pose in _robot_poses(robot, links, (start[0], start[1], yaw0), robot.rest if robot is not None else None).items():
        cmds.append(SetTransform(pose, path(p)))
    if timeline.tracks:
        cmds.append(SetAnimation(timeline.animation(), play=True, repetitions=1))
    # A plain background and no grid: the scene is what shows.
    cmds.append(SetProperty("visible", False, Path(("Grid",))))
    cmds.append(SetProperty("visible", False, Path(("Axes",))))
    for key in ("top_color", "bottom_color"):
        cmds.append(SetProperty(key, [1.0, 1.0, 1.0], Path(("Background",))))
    cmds += _camera_commands(meshes, positions)
    return cmds, legend


def _camera_commands(meshes: Meshes, positions: np.ndarray) -> List[Any]:
    """Aim the camera at the scene's middle from far enough to see all of it."""
    from meshcat.commands import SetProperty, SetTransform
    from meshcat.path import Path

    pts = [((v @ p[:3, :3].T) + p[:3, 3]) for group in ("regions", "objects") for _, v, _, p in meshes[group]]
    pts += [np.column_stack([positions, np.zeros(len(positions))])] if len(positions) else []
    if not pts:
        return []
    allpts = np.vstack(pts)
    lo, hi = allpts.min(axis=0), allpts.max(axis=0)
    centre = (lo + hi) / 2
    r = max(1.0, float(np.linalg.norm(hi - lo)))
    t = np.eye(4)
    t[:3, 3] = -centre
    # The scene is moved so that its middle is the origin the camera orbits;
    # the camera's own frame is y-up (three.js): high above and in front of
    # it, looking down over a home's walls.
    return [SetTransform(t, Path(("meshcat",))),
            SetProperty("position", [0.0, 0.8 * r, 0.45 * r], Path(("Cameras", "default", "rotated", "<object>")))]


def _robot_poses(robot: Optional[Any], links: List[str], base: Tuple[float, float, float],
                 q: Optional[np.ndarray]) -> Dict[str, np.ndarray]:
    if robot is None:
        return {"meshcat/robot/base": _yaw_pose(*base)}
    poses = robot.link_poses(np.asarray(base, dtype=float), np.asarray(q, dtype=float))
    return {f"meshcat/robot/{link}": poses[link] for link in links}


def joint_speeds(robot: Any) -> np.ndarray:
    """Each arm joint's speed as the build timed it: the robot file's
    speeds when it names them, else the build's defaults (PickOptions)."""
    from . import _core

    given = robot.speeds if robot.speeds["given"] else None
    options = _core.PickOptions()
    revolute = given["joint"] if given else options.joint_speed
    prismatic = given["prismatic"] if given else options.prismatic_speed
    types = robot.joint_types()
    return np.array([prismatic if types[j] == "prismatic" else revolute for j in robot.joint_names])


def leg_seconds(path: np.ndarray, speeds: np.ndarray) -> np.ndarray:
    """Each leg of a joint path lasts its slowest joint's move (the build's
    path_time)."""
    if len(path) < 2:
        return np.zeros(0)
    seconds: np.ndarray = (np.abs(np.diff(path, axis=0)) / speeds).max(axis=1)
    return seconds


def _animate(problem: Any, plan: Optional[Any], report: Any, robot: Optional[Any], links: List[str],
             object_pose: Dict[str, np.ndarray], drives: List[Tuple[int, int, int]], yaw0: float) -> Timeline:
    """The plan as keyframes: each drive along its base path, each pick
    through its arm motion (the object carried from the grasp on, then put
    away), each step lasting its time in the plan."""
    tl = Timeline()
    if plan is None or not plan.steps:
        return tl
    steps = plan.steps
    positions = np.asarray(report.keyplace_positions)
    motions = {(m["object"], m["grasp"]): m for m in report.pick_motions}
    grasps = chosen_grasps(problem, plan)
    index = {oid: i for i, oid in enumerate(problem.object_ids)}
    rest = np.asarray(robot.rest) if robot is not None else None
    speeds = joint_speeds(robot) if robot is not None else None
    drive_of = {n: (a, b) for n, a, b in drives}
    at = [k for k, _ in problem.keyplaces].index(problem.start)
    x, y = positions[at] if len(positions) else (0.0, 0.0)
    base = (float(x), float(y), yaw0)
    t = 0.0

    def robot_key(t_: float, base_: Tuple[float, float, float], q: Optional[np.ndarray]) -> None:
        for p, pose in _robot_poses(robot, links, base_, q).items():
            tl.key(p, t_, pose)

    robot_key(t, base, rest)
    for n, s in enumerate(steps, 1):
        if s.action == "move":
            if n in drive_of and drive_of[n][0] != drive_of[n][1]:
                line = np.asarray(report.base_path(*drive_of[n]))
                seg = np.linalg.norm(np.diff(line, axis=0), axis=1)
                total = seg.sum()
                for k in range(1, len(line)):
                    yaw = float(np.arctan2(*(line[k] - line[k - 1])[::-1]))
                    if k == 1:  # turn on the spot, then drive
                        robot_key(t, (base[0], base[1], yaw), rest)
                    tk = t + s.duration * (seg[:k].sum() / total if total > 0 else 1.0)
                    base = (float(line[k][0]), float(line[k][1]), yaw)
                    robot_key(tk, base, rest)
            t += s.duration
            continue
        oid = s.target
        i = index.get(oid)
        m = motions.get((i, grasps.get(i, -1) if i is not None else -1))
        pose0 = object_pose.get(oid)
        if pose0 is None:
            t += s.duration
            continue
        tl.key(f"meshcat/world/objects/{oid}", 0.0, pose0)
        if m is None or robot is None:  # Dogar's gripper: the object slides out, toward the robot
            tl.key(f"meshcat/world/objects/{oid}", t, pose0)
            out = pose0.copy()
            towards = np.array([base[0], base[1]]) - pose0[:2, 3]
            out[:2, 3] += 0.3 * towards / max(1e-9, np.linalg.norm(towards))
            tl.key(f"meshcat/world/objects/{oid}", t + s.duration, out)
        else:
            bx, by, byaw = (float(c) for c in m["base"])  # (x, y, yaw)
            mb = (bx, by, byaw)
            robot_key(t, mb, rest)
            legs_in, legs_out = m["approach"], m["retreat"]
            assert speeds is not None  # set with the robot
            t_in, t_out = leg_seconds(legs_in, speeds), leg_seconds(legs_out, speeds)
            moving = t_in.sum() + t_out.sum()
            if moving > s.duration > 0:  # never past the step (the times agree: tested)
                t_in, t_out = t_in * s.duration / moving, t_out * s.duration / moving
            # What the legs leave of the pick is grasping and placing: half
            # at the grasp, half at the end.
            pause = max(0.0, s.duration - t_in.sum() - t_out.sum()) / 2
            _arm_keys(robot_key, mb, legs_in, t, t_in)
            t_grasp = t + t_in.sum() + pause
            tl.key(f"meshcat/world/objects/{oid}", t + t_in.sum(), pose0)
            robot_key(t_grasp, mb, legs_in[-1])
            carried: List[Tuple[float, np.ndarray]] = []
            _arm_keys(robot_key, mb, legs_out, t_grasp, t_out, carried)
            for tk, q in carried:
                tool = robot.tool_pose(np.asarray(mb), q)
                tl.key(f"meshcat/world/objects/{oid}", tk, tool @ m["object_in_tool"])
            robot_key(t_grasp + t_out.sum() + pause, mb, legs_out[-1])
            base = mb
        away = pose0.copy()
        away[:3, 3] = PUT_AWAY
        tl.key(f"meshcat/world/objects/{oid}", t + s.duration + 1e-3, away)
        t += s.duration
    return tl


def _arm_keys(robot_key: Callable[[float, Tuple[float, float, float], Optional[np.ndarray]], None],
              base: Tuple[float, float, float], path: np.ndarray, t0: float, legs: np.ndarray,
              out: Optional[List[Tuple[float, np.ndarray]]] = None) -> None:
    """Keyframes along a joint path from t0, LEG_SAMPLES per leg, each leg lasting its seconds in `legs`."""
    t = t0
    for k in range(len(path) - 1):
        for j in range(1, LEG_SAMPLES + 1):
            f = j / LEG_SAMPLES
            q = path[k] + f * (path[k + 1] - path[k])
            robot_key(t + f * legs[k], base, q)
            if out is not None:
                out.append((t + f * legs[k], q))
        t += legs[k]


def html_page(cmds: Sequence[Any], legend: Sequence[Tuple[int, str, Tuple[float, float, float]]], title: str) -> str:
    """A self-contained page: MeshCat's viewer script inline and the
    commands as data: URLs (the form MeshCat's own static export uses)."""
    import umsgpack
    from meshcat.servers.zmqserver import VIEWER_ROOT, create_command

    with open(os.path.join(VIEWER_ROOT, "main.min.js"), encoding="utf-8") as f:
        script = f.read().replace("</script>", "<\\/script>")
    commands = "".join(create_command(umsgpack.packb(c.lower())) for c in cmds)
    rows = "".join(
        f'<div><span style="display:inline-block;width:12px;height:12px;background:#{hex_colour(c):06x};'
        f'margin-right:4px"></span>{n}. pick {html_text.escape(o)}</div>' for n, o, c in legend)
    legend_html = (f'<div id="legend" style="position:absolute;left:8px;top:8px;font:12px sans-serif;'
                   f'background:rgba(255,255,255,0.85);padding:6px;max-height:90vh;overflow:auto">'
                   f'<b>{html_text.escape(title)}</b>{rows}</div>')
    return f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>{html_text.escape(title)}</title>
<style>body {{margin: 0;}} #meshcat-pane {{width: 100vw; height: 100vh; overflow: hidden;}}</style></head>
<body><div id="meshcat-pane"></div>{legend_html}
<script>{script}</script>
<script>var viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));
{commands}</script>
</body></html>
"""


def write_html(path: str, cmds: Sequence[Any], legend: Sequence[Any], title: str) -> None:
    """Write the page atomically (nothing half-written on a failure)."""
    from ._files import atomic_write

    atomic_write(path, html_page(cmds, legend, title).encode("utf-8"))


def serve(cmds: Sequence[Any], zmq_url: Optional[str] = None) -> Any:
    """Send the commands to a MeshCat server (a new one unless zmq_url) and
    return its Visualizer (vis.url() is the page to open)."""
    import meshcat

    vis = meshcat.Visualizer(zmq_url=zmq_url)
    for c in cmds:
        vis.window.send(c)
    return vis


def stop(vis: Any) -> None:
    """Close the connection to the server serve() started, and end it."""
    vis.window.zmq_socket.close(linger=0)
    proc = vis.window.server_proc
    if proc is not None:
        proc.kill()
        proc.wait()
