"""Scene + robot -> problem from Python and the CLI: robot choice, the build
cache, the top-down picture, errors."""
import os
import subprocess
import sys

import objsearch

CLI = [sys.executable, "-m", "objsearch"]


def run(*args):
    return subprocess.run(CLI + [str(a) for a in args], capture_output=True, text=True)


def test_plan_from_a_scene_is_cached_and_drawn(tmp_path, data_dir):
    scene = data_dir / "scenes" / "tabletop.yaml"
    png = tmp_path / "plan.png"
    first = run("plan", scene, "--planner", "astar", "--picture", png)
    assert first.returncode == 0, first.stderr
    assert "built in" in first.stderr and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # Another planner: the problem comes from the cache, and is the same one
    # (A* and exact agree on it).
    second = run("plan", scene, "--planner", "exact")
    assert second.returncode == 0, second.stderr
    assert "from the cache" in second.stderr
    cost = [l for l in first.stdout.splitlines() if l.startswith("expected time")]
    assert cost == [l for l in second.stdout.splitlines() if l.startswith("expected time")]
    cache = os.environ["OBJSEARCH_CACHE_DIR"]
    entries = [f for f in os.listdir(os.path.join(cache, "problems")) if f.endswith(".json")]
    assert len(entries) == 1 and not [f for f in os.listdir(os.path.join(cache, "problems")) if f.endswith(".tmp")]
    # --rebuild ignores it; another seed is another entry.
    assert "built in" in run("plan", scene, "--planner", "astar", "--rebuild").stderr
    assert "built in" in run("plan", scene, "--planner", "astar", "--seed", "2").stderr


def test_the_scene_names_its_robot_and_the_caller_may_override(data_dir):
    path = data_dir / "scenes" / "tabletop.yaml"
    simple, r1 = objsearch.build_problem(path)
    assert simple.to_dict()["meta"]["robot"] == "simple-manipulator"
    robot, r2 = objsearch.build_problem(path, robot="default")
    meta = robot.to_dict()["meta"]
    assert meta["robot"] == "objsearch_mm"
    assert r2.grasps >= 1 and r2.seconds["picks"] > 0
    # A robot pick is there and back at 30 deg/s plus 2 s to grasp and place.
    times = [g["time"] for o in robot.to_dict()["objects"] for g in o.get("grasps", [{"time": o.get("pick_time")}])]
    assert min(times) > 2.0
    # Deterministic for a seed, whatever the threads.
    again, _ = objsearch.build_problem(path, robot="default", threads=1)
    assert again.to_json() == robot.to_json()
    # A RobotModel object works too.
    model = objsearch.RobotModel.default_robot()
    assert objsearch.build_problem(path, robot=model)[0].to_json() == robot.to_json()


def test_footprints_outline_every_part(data_dir):
    scene = objsearch.load_scene(str(data_dir / "scenes" / "shelf.yaml"))
    fp = scene.footprints()
    assert len(fp["objects"]) == scene.num_objects
    for _, corners, lo, hi in fp["objects"] + fp["statics"]:
        assert corners.shape == (4, 2) and lo <= hi


def test_a_missing_robot_is_a_one_line_error(tmp_path, data_dir):
    r = run("build", data_dir / "scenes" / "tabletop.yaml", "--robot", tmp_path / "nope.urdf", "-o", tmp_path / "p.json")
    assert r.returncode == 2
    assert "nope.urdf" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "p.json").exists()


def test_picture_needs_a_scene(tmp_path, problems_dir):
    r = run("plan", problems_dir / "default.json", "--picture", tmp_path / "x.png")
    assert r.returncode == 2 and "--picture needs a scene" in r.stderr
    assert not (tmp_path / "x.png").exists()


def test_a_busy_machine_builds_the_same_bytes(data_dir):
    # OMPL queries are bounded by work, not by the clock: two busy processes
    # beside the build (both cores) change nothing. (With the former 0.5 s
    # clock limit, loaded builds of the homes lost grasps and differed.)
    path = data_dir / "scenes" / "home-pomaria2.yaml"
    quiet, _ = objsearch.build_problem(path, threads=1, seed=3)
    busy = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    try:
        loaded, _ = objsearch.build_problem(path, threads=1, seed=3)
    finally:
        for p in busy:
            p.kill()
            p.wait()
    assert loaded.to_json() == quiet.to_json()


def test_a_urdf_urdfdom_cannot_read_is_one_line_with_its_reason(tmp_path, data_dir):
    bad = tmp_path / "bad.urdf"
    bad.write_text('<robot name="r"><link name="a"/><joint name="j" type="revolute">'
                   '<parent link="a"/><child link="b"/></joint></robot>')
    r = run("build", data_dir / "scenes" / "tabletop.yaml", "--robot", bad, "-o", tmp_path / "p.json")
    assert r.returncode == 2
    # urdfdom's own line used to be printed ahead of ours ("its reason is printed above").
    assert r.stderr.strip().splitlines() == [
        f"objsearch: error: {bad}: urdfdom could not parse the URDF: Joint [j] is of type REVOLUTE but it does "
        "not specify limits; joint xml is not initialized correctly"]
