"""Scenes to problems from Python and the CLI; the ray caster from numpy."""
import json
import subprocess
import sys

import numpy as np
import pytest

import objsearch

CLI = [sys.executable, "-m", "objsearch"]


def box(lo, hi):
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    v = np.array([[hi[i] if (k >> i) & 1 else lo[i] for i in range(3)] for k in range(8)])
    f = np.array([[0, 2, 3], [0, 3, 1], [4, 5, 7], [4, 7, 6], [0, 1, 5], [0, 5, 4],
                  [2, 6, 7], [2, 7, 3], [0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, 5]], np.int32)
    return v, f


def test_all_hits_counts_every_object_along_a_segment():
    # Three boxes in a row along x and a wall beyond them; hand-computed answers.
    scene = objsearch.RayScene([box([1, -1, -1], [2, 1, 1]), box([3, -1, -1], [4, 1, 1]), box([5, 5, 5], [6, 6, 6])],
                               box([7, -1, -1], [8, 1, 1]))
    origins = np.zeros((1, 3))
    ends = np.array([[4.5, 0.1, 0.2], [2.5, 0.1, 0.2], [6.5, 0.1, 0.2], [7.5, 0.1, 0.2], [0.5, 0, 0]])
    for method in ("coherent", "plain"):
        off, ids, blocked = scene.all_hits(origins, ends, method=method)
        sets = [sorted(ids[off[i]:off[i + 1]].tolist()) for i in range(len(ends))]
        assert sets[:3] == [[0, 1], [0], [0, 1]]
        assert blocked.tolist() == [False, False, False, True, False]
        assert sets[4] == []
    with pytest.raises(objsearch.Error, match="method 'nope'"):
        scene.all_hits(origins, ends, method="nope")


def test_tabletop_scene_builds_and_plans(data_dir):
    problem, report = objsearch.build_problem(data_dir / "scenes" / "tabletop.yaml")
    assert problem.single_keyplace
    assert len(problem.object_ids) == 6 and report.cells == problem.num_cells > 100
    exact = objsearch.plan(problem, "exact")
    astar = objsearch.plan(problem, "astar")
    assert exact.status == "optimal"
    assert astar.cost == pytest.approx(exact.cost, rel=1e-9)
    assert objsearch.evaluate(problem, astar)["cost"] == pytest.approx(astar.cost, rel=1e-9)
    # Same seed, same problem.
    again, _ = objsearch.build_problem(data_dir / "scenes" / "tabletop.yaml", threads=1)
    assert again.to_json() == problem.to_json()


def test_progress_reaches_done():
    seen = []
    scene = objsearch.generators.tabletop_scene(3, 4)
    objsearch.build_problem(scene, progress=lambda stage, done, total: seen.append((stage, done, total)))
    assert seen[-1] == ("done", 1, 1)
    assert {"cells", "occlusion"} <= {s for s, _, _ in seen}
    assert all(0 <= done <= total for _, done, total in seen)


def test_cli_build_writes_a_problem(tmp_path, data_dir):
    out = tmp_path / "p.json"
    r = subprocess.run(CLI + ["build", str(data_dir / "scenes" / "shelf.yaml"), "-o", str(out), "--quiet"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    data = json.loads(out.read_text())
    assert data["format"] == "objsearch.problem/1" and data["meta"]["cell_model"] == "poses"
    assert objsearch.load_problem(str(out)).num_cells == data["meta"]["cells"]


def test_cli_bad_scene_is_a_one_line_error(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text('format: "objsearch.scene/1"\nname: x\nobjects:\n  - {id: a, container: nowhere, shape: {box: [0.1, 0.1, 0.1]}, pose: {xyz: [0, 0, 0]}}\n')
    out = tmp_path / "p.json"
    r = subprocess.run(CLI + ["build", str(bad), "-o", str(out), "--quiet"], capture_output=True, text=True)
    assert r.returncode == 2
    assert "bad.yaml" in r.stderr and "nowhere" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_yaml_nested_past_yaml_cpps_limit_says_so(tmp_path, data_dir):
    # Found by test_fuzz.py: yaml-cpp stops at its depth limit with the
    # message of an unreadable file ("not valid YAML: bad file").
    deep = "zzz: " + "[" * 3000 + "]" * 3000 + "\n"
    scene = tmp_path / "deep.yaml"
    scene.write_text((data_dir / "scenes" / "shelf.yaml").read_text() + deep)
    with pytest.raises(objsearch.Error, match=r"deep.yaml:\d+: not valid YAML: nested too deep \(yaml-cpp stops at \d+ levels\)$"):
        objsearch.load_scene(scene)
    robot = tmp_path / "deep_robot.yaml"
    robot.write_text("format: objsearch.robot/1\nurdf: x.urdf\n" + deep)
    with pytest.raises(objsearch.Error, match=r"deep_robot.yaml:\d+: not YAML: nested too deep \(yaml-cpp stops at \d+ levels\)$"):
        objsearch.RobotModel.load(robot)
