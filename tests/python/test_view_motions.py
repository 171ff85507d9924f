"""The motions a build keeps in its report (what the viewer and the picture
draw): each pick's arm waypoints are the motion its grasp time was charged
for, and both kinds of motion survive the build cache."""
import numpy as np
import pytest

import objsearch
from objsearch import _build
from motion_scenes import detour_scene, two_rooms_scene


@pytest.fixture(scope="module")
def tabletop_robot(data_dir_module):
    path = data_dir_module / "scenes" / "tabletop.yaml"
    problem, report = objsearch.build_problem(path, robot="default")
    return path, problem, report


@pytest.fixture(scope="module")
def data_dir_module():
    import pathlib

    return pathlib.Path(__file__).resolve().parents[2] / "data"


def grasp_times(problem):
    out = []
    for o in problem.to_dict()["objects"]:
        out.append([g["time"] for g in o["grasps"]] if "grasps" in o else [o["pick_time"]])
    return out


def test_every_grasp_has_its_motion_and_its_time_is_the_motions(tabletop_robot):
    path, problem, report = tabletop_robot
    robot = objsearch.RobotModel.default_robot()
    times = grasp_times(problem)
    keys = [(m["object"], m["grasp"]) for m in report.pick_motions]
    assert sorted(keys) == [(o, g) for o, ts in enumerate(times) for g in range(len(ts))]
    # The time by hand: each leg lasts its slowest joint's move (at the
    # robot file's speeds, revolute or prismatic), both ways, plus 2 s to
    # grasp and place.
    options = objsearch.PickOptions()
    speeds = robot.speeds
    assert speeds["given"]
    types = robot.joint_types()
    speed = np.array([speeds["prismatic"] if types[j] == "prismatic" else speeds["joint"] for j in robot.joint_names])
    scene_pose = {oid: pose for oid, _, _, pose in objsearch.load_scene(str(path)).meshes()["objects"]}
    for m in report.pick_motions:
        a, r = m["approach"], m["retreat"]
        assert a.shape[1] == robot.dof and r.shape[1] == robot.dof
        np.testing.assert_allclose(a[0], robot.rest, atol=1e-12)
        np.testing.assert_allclose(r[-1], robot.rest, atol=1e-9)
        np.testing.assert_allclose(a[-1], r[0], atol=1e-9)
        legs = sum(np.max(np.abs(np.diff(p, axis=0)) / speed, axis=1).sum() for p in (a, r))
        assert legs + options.grasp_and_place_time == pytest.approx(times[m["object"]][m["grasp"]], rel=1e-9)
        # At the grasp the tool holds the object where it stands in the scene.
        held = robot.tool_pose(np.asarray(m["base"]), a[-1]) @ m["object_in_tool"]
        np.testing.assert_allclose(held, scene_pose[problem.object_ids[m["object"]]], atol=1e-6)


def test_the_simple_manipulator_keeps_no_arm_motions(data_dir_module):
    _, report = objsearch.build_problem(data_dir_module / "scenes" / "shelf.yaml")
    assert report.pick_motions == []


def same_motions(a, b, k):
    for i in range(k):
        for j in range(k):
            np.testing.assert_array_equal(a.base_path(i, j), b.base_path(i, j))
    assert len(a.pick_motions) == len(b.pick_motions)
    for m, n in zip(a.pick_motions, b.pick_motions):
        for key in m:
            np.testing.assert_array_equal(np.asarray(m[key]), np.asarray(n[key]))


def test_the_motions_survive_the_build_cache(tmp_path, tabletop_robot):
    scene = two_rooms_scene(tmp_path)
    problem, built, cached = _build.build_cached(str(scene), threads=1)
    assert not cached
    k = len(problem.keyplaces)
    assert k >= 3 and any(len(built.base_path(0, b)) > 2 for b in range(1, k))
    _, again, cached = _build.build_cached(str(scene), threads=1)
    assert cached
    same_motions(built, again, k)
    # With a robot, the arm's waypoints too, through the cache's own entry
    # files (the build above was the simple manipulator's: no arm).
    _, problem, report = tabletop_robot
    assert report.pick_motions
    entry = tmp_path / "entry"
    _build._save_entry(entry.with_suffix(".json"), entry.with_suffix(".report.npz"), problem, report)
    _, loaded = _build._load_entry(entry.with_suffix(".json"), entry.with_suffix(".report.npz"))
    same_motions(report, loaded, len(problem.keyplaces))


def test_a_base_path_reversed_is_the_way_back(tmp_path):
    problem, report = objsearch.build_problem(two_rooms_scene(tmp_path))
    k = len(problem.keyplaces)
    for a in range(k):
        assert len(report.base_path(a, a)) == 0
        for b in range(a + 1, k):
            np.testing.assert_array_equal(report.base_path(b, a), report.base_path(a, b)[::-1])
    with pytest.raises(ValueError, match="not one of the problem's"):
        report.base_path(0, k)


def test_a_drive_the_closure_shortened_goes_through_the_other_key_place(tmp_path):
    # One RRTConnect iteration finds no path around the low wall, so the
    # closure joins the start to the second shelf through the first's
    # key-place (straight drives both): the kept path must be that detour.
    options = objsearch.BuildOptions()
    options.base.plan_iterations = 1
    problem, report = objsearch.build_problem(detour_scene(tmp_path), options=options)
    assert report.base_closures >= 1
    ids = [k for k, _ in problem.keyplaces]
    s, a, b = ids.index("start"), ids.index("shelf"), ids.index("shelf2")
    pos = report.keyplace_positions
    path = report.base_path(s, b)
    np.testing.assert_array_equal(path, np.vstack([pos[s], pos[a], pos[b]]))
    speed = objsearch.BaseOptions().speed
    for i in range(len(ids)):
        for j in range(len(ids)):
            if i != j:
                length = np.linalg.norm(np.diff(report.base_path(i, j), axis=0), axis=1).sum()
                assert length / speed + report.scan_seconds[j] == pytest.approx(problem.travel_time[i, j], rel=1e-9)
