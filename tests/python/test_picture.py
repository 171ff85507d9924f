"""The top-down picture: drives drawn along the planned base paths, labels
that do not overlap, steps numbered as the printed plan numbers them, no
colour bar for a uniform prior, a side view for a container with levels."""
import re
import subprocess
import sys

import numpy as np
import pytest
import yaml

import objsearch
from motion_scenes import WALL, two_rooms_scene

pytest.importorskip("matplotlib")
from matplotlib.text import Text  # noqa: E402
from objsearch.picture import plan_figure  # noqa: E402

CLI = [sys.executable, "-m", "objsearch"]


@pytest.fixture(scope="module")
def two_rooms(tmp_path_factory):
    path = two_rooms_scene(tmp_path_factory.mktemp("two-rooms"))
    problem, report = objsearch.build_problem(path)
    plan = objsearch.plan(problem, "omega2-astar", time_limit=20)
    return path, objsearch.load_scene(str(path)), problem, report, plan


def gid_artists(fig, prefix):
    return {a.get_gid(): a for ax in fig.axes for a in ax.get_children() + [ax] if str(a.get_gid()).startswith(prefix)}


def test_drives_follow_the_planned_paths_through_the_door(two_rooms):
    path, scene, problem, report, plan = two_rooms
    ids = [k for k, _ in problem.keyplaces]
    moves = [(n, s.target) for n, s in enumerate(plan.steps, 1) if s.action == "move"]
    assert moves, "the plan drives between the rooms"
    fig = plan_figure(scene, problem, plan, report)
    lines = gid_artists(fig, "drive-")
    at = ids.index(problem.start)
    speed = objsearch.BaseOptions().speed
    crossed = False
    for n, target in moves:
        b = ids.index(target)
        drawn = np.column_stack(lines[f"drive-{n}"].get_data())
        planned = report.base_path(at, b)
        np.testing.assert_array_equal(drawn, planned)
        # The path is the one the travel time was charged for: from a to b,
        # its length at the base's speed plus the scan on arrival.
        np.testing.assert_allclose(planned[0], report.keyplace_positions[at], atol=1e-12)
        np.testing.assert_allclose(planned[-1], report.keyplace_positions[b], atol=1e-12)
        length = np.linalg.norm(np.diff(planned, axis=0), axis=1).sum()
        assert length / speed + report.scan_seconds[b] == pytest.approx(problem.travel_time[at, b], rel=1e-9)
        # Where it crosses the wall's line it is in the door, a robot radius clear of the wall's end.
        x_wall = WALL["pose"]["xyz"][0]
        wall_end = WALL["pose"]["xyz"][1] - WALL["shape"]["box"][1] / 2
        for p, q in zip(planned, planned[1:]):
            if (p[0] - x_wall) * (q[0] - x_wall) < 0:
                y = p[1] + (q[1] - p[1]) * (x_wall - p[0]) / (q[0] - p[0])
                assert y < wall_end - 0.29
                crossed = True
        at = b
    assert crossed, "some drive goes from one room to the other"


def label_boxes(fig):
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    texts = [t for ax in fig.axes for t in ax.texts if t.get_text()]
    return texts, [Text.get_window_extent(t, r) for t in texts]  # the text, not an annotation's leader


def test_labels_do_not_overlap_and_name_the_printed_steps(two_rooms, tmp_path):
    path, scene, problem, report, plan = two_rooms
    fig = plan_figure(scene, problem, plan, report)
    texts, boxes = label_boxes(fig)
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            a, b = boxes[i], boxes[j]
            overlap = min(a.x1, b.x1) > max(a.x0, b.x0) and min(a.y1, b.y1) > max(a.y0, b.y0)
            assert not overlap, (texts[i].get_text(), texts[j].get_text())
    # Every step the CLI prints is on the picture by its number, and every
    # key-place it drives to by its name.
    plan_file = tmp_path / "plan.json"
    plan_file.write_text(plan.to_json())
    printed = subprocess.run(CLI + ["plan", str(path), "--planner", "omega2-astar", "--time-limit", "20"],
                             capture_output=True, text=True, check=True).stdout
    steps = re.findall(r"^\s+(\d+)\. (move|pick) (\S+)", printed, flags=re.M)
    assert steps and [s[2] for s in steps] == [s.target for s in plan.steps]
    shown = [t.get_text() for t in texts]
    for number, action, target in steps:
        assert number in shown, (number, action, target)
        if action == "move":
            assert target in shown
    for cid in scene.container_ids:
        assert cid in shown


def test_no_colour_bar_for_a_uniform_prior(two_rooms, tmp_path):
    path, scene, problem, report, plan = two_rooms
    assert np.ptp(np.asarray(problem.cell_weights)[np.asarray(report.cell_occluded)]) == 0
    fig = plan_figure(scene, problem, plan, report)
    assert "colorbar" not in gid_artists(fig, "colorbar")
    assert "hidden-cells" in gid_artists(fig, "hidden")
    # Three times the prior on the second shelf: now the weights differ, and the bar is there.
    data = yaml.safe_load(path.read_text())
    data["containers"][1]["prior"] = 3
    skewed = tmp_path / "skewed.yaml"
    skewed.write_text(yaml.safe_dump(data))
    p2, r2 = objsearch.build_problem(skewed)
    fig2 = plan_figure(objsearch.load_scene(str(skewed)), p2, objsearch.plan(p2, "omega2-astar", time_limit=20), r2)
    assert "colorbar" in gid_artists(fig2, "colorbar")


def test_a_shelf_gets_a_side_view_showing_its_levels_and_fills_the_frame(data_dir):
    path = data_dir / "scenes" / "shelf.yaml"
    problem, report = objsearch.build_problem(path)
    scene = objsearch.load_scene(str(path))
    plan = objsearch.plan(problem, time_limit=10)
    fig = plan_figure(scene, problem, plan, report)
    side = gid_artists(fig, "side-").get("side-shelf")
    assert side is not None
    # Its boards (statics thinner than 3 cm) are drawn at their heights: the
    # levels the top-down view hides.
    boards = {round(p["pose"]["xyz"][2] - p["shape"]["box"][2] / 2, 3)
              for p in yaml.safe_load(path.read_text())["statics"] if p["shape"]["box"][2] < 0.03}
    drawn = {round(r.get_y(), 3) for r in side.patches}
    assert len(boards) >= 3 and boards <= drawn
    # The top-down frame is the shelf, its objects and key-places (not the 3 x 3 m floor).
    main = next(ax for ax in fig.axes if ax is not side and ax.get_gid() is None and ax.get_xlabel() == "x (m)")
    width = np.ptp(main.get_xlim())
    assert 0.82 / width > 0.3


def test_the_cli_writes_the_picture_atomically(tmp_path):
    scene = two_rooms_scene(tmp_path)
    out = tmp_path / "plan.png"
    r = subprocess.run(CLI + ["plan", str(scene), "--time-limit", "10", "--picture", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in tmp_path.iterdir() if p.suffix == ".png"] == ["plan.png"]
