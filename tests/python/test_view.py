"""objsearch view: a self-contained MeshCat page opened in a real browser
(Debian's chromium, headless), the animation built from the planned
motions, the live server, and the one-line error without MeshCat."""
import os
import re
import shutil
import subprocess
import sys
import urllib.request

import numpy as np
import pytest

import objsearch
from motion_scenes import two_rooms_scene

pytest.importorskip("meshcat", reason="objsearch[view] (meshcat) is not installed")
from objsearch import view  # noqa: E402

CLI = [sys.executable, "-m", "objsearch"]
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def screenshot(page, png, size=(900, 700)):
    """Headless chromium's picture of a page, WebGL in software (SwiftShader)."""
    subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
                    "--enable-unsafe-swiftshader", "--hide-scrollbars", f"--window-size={size[0]},{size[1]}",
                    "--virtual-time-budget=4000", f"--screenshot={png}", page],
                   capture_output=True, timeout=120, check=True)
    import matplotlib.image

    return (matplotlib.image.imread(str(png))[..., :3] * 255).round().astype(int)


@pytest.fixture(scope="module")
def two_rooms_html(tmp_path_factory):
    d = tmp_path_factory.mktemp("view")
    scene = two_rooms_scene(d)
    out = d / "view.html"
    r = subprocess.run(CLI + ["view", str(scene), "--time-limit", "10", "-o", str(out), "--quiet"],
                       capture_output=True, text=True, env={**os.environ, "OBJSEARCH_CACHE_DIR": str(d / "cache")})
    assert r.returncode == 0, r.stderr
    return scene, out


def test_the_page_embeds_everything_it_needs(two_rooms_html):
    _, out = two_rooms_html
    text = out.read_text()
    assert "MeshCat.Viewer" in text
    # Nothing from a network: no script, stylesheet or fetch of an http(s) URL.
    assert not re.search(r"""<(script|link|img)[^>]+(src|href)\s*=\s*["']?https?:""", text)
    assert not re.search(r"""fetch\(\s*["']https?:""", text)
    assert [p.name for p in out.parent.iterdir() if p.name.startswith("view.html")] == ["view.html"]


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (scripts/setup.sh installs it)")
def test_chromium_shows_the_scene_and_the_pick_colours(two_rooms_html, tmp_path):
    scene_path, _ = two_rooms_html
    # The same page without its legend, whose swatches would show the colours by themselves.
    problem, report = objsearch.build_problem(scene_path)
    plan = objsearch.plan(problem, time_limit=10)
    cmds, legend = view.scene_commands(objsearch.load_scene(str(scene_path)), problem, plan, report)
    page = tmp_path / "page.html"
    page.write_text(view.html_page(cmds, [], "two rooms"))
    img = screenshot(page.as_uri(), tmp_path / "shot.png")
    # The background is white: the scene must cover a fair share of the view.
    drawn = np.any(img < 235, axis=2)
    assert drawn.mean() > 0.05, f"only {drawn.mean():.1%} of the page is not background"
    # The pick-order colours (unlit, so exact up to antialiasing) are there.
    colours = [np.array([int(round(255 * c)) for c in rgb]) for _, _, rgb in legend]

    def pixels(image, rgb):
        return int(np.all(np.abs(image - rgb) <= 10, axis=2).sum())

    shown = [pixels(img, c) for c in colours]
    assert sum(n >= 20 for n in shown) >= len(colours) // 2, shown
    # An empty page of the same viewer is background only (the check can fail).
    empty = tmp_path / "empty.html"
    empty.write_text(view.html_page([], [], "empty"))
    img0 = screenshot(empty.as_uri(), tmp_path / "empty.png")
    assert all(pixels(img0, c) == 0 for c in colours)


def keyframes(cmds):
    """{path: [(frame, 4x4)]} from the page's SetAnimation command."""
    from meshcat import transformations as tf

    anim = next(c for c in cmds if type(c).__name__ == "SetAnimation").lower()["animations"]
    out = {}
    for entry in anim:
        tracks = {t["name"]: t["keys"] for t in entry["clip"]["tracks"]}
        poses = []
        for kp, kq in zip(tracks[".position"], tracks[".quaternion"]):
            x, y, z, w = kq["value"]
            m = tf.quaternion_matrix([w, x, y, z])
            m[:3, 3] = kp["value"]
            poses.append((kp["time"], m))
        out["/" + "/".join(entry["path"].strip("/").split("/"))] = poses
    return out


def test_the_arm_moves_through_the_planned_pick_motions(data_dir):
    path = data_dir / "scenes" / "tabletop.yaml"
    problem, report = objsearch.build_problem(path, robot="default")
    plan = objsearch.plan(problem, time_limit=10)
    robot = objsearch.RobotModel.default_robot()
    scene = objsearch.load_scene(str(path))
    cmds, legend = view.scene_commands(scene, problem, plan, report, robot)
    assert [n for n, _, _ in legend] == [n for n, s in enumerate(plan.steps, 1) if s.action == "pick"]
    frames = keyframes(cmds)
    motions = {(m["object"], m["grasp"]): m for m in report.pick_motions}
    grasps = view.chosen_grasps(problem, plan)
    ids = problem.object_ids
    # The arm's last link with a shape (the tool frame itself has none).
    tool = [link for link in robot.arm_links if any(len(g["faces"]) for g in robot.link_geometry(link))][-1]
    for n, s in enumerate(plan.steps, 1):
        if s.action != "pick":
            continue
        m = motions[(ids.index(s.target), grasps[ids.index(s.target)])]
        base = np.asarray(m["base"])
        # The link passes, in order, through the poses FK gives at every
        # planned waypoint and halfway along each leg (the arm moves linearly
        # in joint space between waypoints): the approach, then the retreat.
        track = [pose for _, pose in sorted(frames[f"/meshcat/robot/{tool}"], key=lambda k: k[0])]
        at = 0
        for path in (m["approach"], m["retreat"]):
            for k in range(len(path)):
                for q in [path[k]] + ([(path[k] + path[k + 1]) / 2] if k + 1 < len(path) else []):
                    want = robot.link_poses(base, q)[tool]
                    hits = [i for i in range(at, len(track)) if np.abs(track[i] - want).max() < 1e-6]
                    assert hits, f"step {n}: the arm never reaches q = {q} after keyframe {at}"
                    at = hits[0]
        # It reaches the grasp when the approach's time is up, each leg
        # lasting its slowest joint's move at the robot's speeds.
        speeds = robot.speeds
        speed = np.array([speeds["prismatic"] if robot.joint_types()[j] == "prismatic" else speeds["joint"]
                          for j in robot.joint_names])
        approach_s = (np.abs(np.diff(m["approach"], axis=0)) / speed).max(axis=1).sum()
        start = sum(x.duration for x in plan.steps[:n - 1])
        grasp_pose = robot.link_poses(base, m["approach"][-1])[tool]
        times = [t for t, p in frames[f"/meshcat/robot/{tool}"] if np.abs(p - grasp_pose).max() < 1e-6]
        assert min(times) == pytest.approx((start + approach_s) / view.SPEEDUP * view.FPS, abs=2e-3)
        # The object leaves in the gripper: at the end of the retreat it is
        # where the tool holds it.
        held = robot.tool_pose(base, m["retreat"][-1]) @ m["object_in_tool"]
        obj = [pose for _, pose in frames[f"/meshcat/world/objects/{s.target}"]]
        assert min(np.abs(p - held).max() for p in obj) < 1e-6


def test_serve_sends_the_scene_to_a_live_meshcat_server(data_dir):
    path = data_dir / "scenes" / "shelf.yaml"
    problem, report = objsearch.build_problem(path)
    cmds, _ = view.scene_commands(objsearch.load_scene(str(path)), problem, objsearch.plan(problem, time_limit=5),
                                  report)
    vis = view.serve(cmds)
    try:
        page = urllib.request.urlopen(vis.url(), timeout=10).read().decode()
        assert "MeshCat" in page or "meshcat" in page
        # The server holds what was sent: its own export has our first object.
        import base64

        import umsgpack

        first = base64.b64encode(umsgpack.packb(cmds[0].lower())).decode()
        assert first in vis.static_html()
    finally:
        view.stop(vis)


def test_without_meshcat_one_line_names_the_extra(data_dir, tmp_path):
    code = ("import sys; sys.modules['meshcat'] = None; from objsearch.cli import main; "
            f"sys.exit(main(['view', {str(data_dir / 'scenes' / 'shelf.yaml')!r}, '-o', {str(tmp_path / 'v.html')!r}]))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and "objsearch[view]" in r.stderr
    assert not (tmp_path / "v.html").exists()


def test_view_serve_from_the_cli_serves_until_stopped(data_dir, tmp_path):
    import signal
    import time

    proc = subprocess.Popen(CLI + ["view", str(data_dir / "scenes" / "shelf.yaml"), "--serve", "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        url = None
        deadline = time.monotonic() + 60
        while url is None and time.monotonic() < deadline:
            line = proc.stdout.readline()
            found = re.search(r"^serving .* at (http://\S+)", line)
            url = found.group(1) if found else None
        assert url, "no 'serving ... at URL' line"
        assert urllib.request.urlopen(url, timeout=10).status == 200
    finally:
        proc.send_signal(signal.SIGTERM)  # as `kill` would: the server it started goes too
        out, err = proc.communicate(timeout=30)
    assert proc.returncode == 130 and "interrupted" in err
    with pytest.raises(OSError):
        urllib.request.urlopen(url, timeout=5)
