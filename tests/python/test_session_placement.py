"""Placement (docs/execution.md, "Placement") from Python: a scene file with
a placement surface, the build's placements in the report and in the
problem's pick times, the session handing them out, observe(placed_pose)
kept in the history and through save/load, and bad input refused."""
import json
import subprocess
import sys

import numpy as np
import pytest

import objsearch

from docs_snippets import ROOT

CLI = [sys.executable, "-m", "objsearch"]


def test_the_build_places_every_object_and_adds_the_time(scene_with_counter):
    plain, _ = objsearch.build_problem(ROOT / "data" / "scenes" / "tabletop.yaml", robot="simple")
    options = objsearch.BuildOptions()
    options.placement.speed = 0.2
    options.placement.place_time = 1.0
    problem, report = objsearch.build_problem(scene_with_counter, options=options, robot="simple")
    scene = objsearch.load_scene(scene_with_counter)
    poses = {o: np.array(p) for o, p in zip(scene.object_ids, _object_positions(scene_with_counter))}
    assert len(report.placements) == len(problem.object_ids)
    for pl in report.placements:
        oid = problem.object_ids[pl["object"]]
        assert pl["surface"] == "counter"
        where = np.asarray(pl["pose"])[:3, 3]
        assert abs(where[2] - 0.75) < 0.2 and abs(where[1] + 0.3) <= 0.15 + 1e-9  # on the counter
        extra = 2 * np.linalg.norm(where - poses[oid]) / 0.2 + 1.0  # carry there and back, set down
        for k, s in enumerate(pl["seconds"]):
            assert s == pytest.approx(extra, rel=1e-12)
            assert _grasp_times(problem, pl["object"])[k] == pytest.approx(
                _grasp_times(plain, pl["object"])[k] + extra, rel=1e-12)
    # The report's dict form (the build cache) keeps them.
    again = objsearch.BuildReport.from_dict(report.to_dict())
    assert [(p["object"], p["surface"], p["seconds"]) for p in again.placements] == \
        [(p["object"], p["surface"], p["seconds"]) for p in report.placements]


def _rotation(q):
    """The rotation matrix of a unit quaternion (w, x, y, z)."""
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _grasp_times(problem, i):
    """Object i's grasp times as the format spells them (pick_time or grasps)."""
    o = problem.to_dict()["objects"][i]
    return [g["time"] for g in o["grasps"]] if "grasps" in o else [o["pick_time"]]


def _object_positions(path):
    """The objects' xyz as the file says (read without the library)."""
    import yaml

    data = yaml.safe_load(path.read_text())
    return [o["pose"]["xyz"] for o in data["objects"]]


def test_the_session_hands_out_the_placement_and_keeps_where_it_went(scene_with_counter, tmp_path):
    problem, report = objsearch.build_problem(scene_with_counter, robot="simple")
    search = objsearch.Search(problem, report=report, planner="connected-components")
    planned = {problem.object_ids[p["object"]]: p for p in report.placements}
    a = search.next_step()
    assert a.kind == "pick" and a.has_placement and a.placement_surface == "counter"
    m = np.asarray(planned[a.target]["pose"])
    assert a.placement_pose[:3] == pytest.approx(list(m[:3, 3]))
    assert _rotation(a.placement_pose[3:]) == pytest.approx(m[:3, :3], abs=1e-12)  # the report's rotation
    assert a.placement_time == pytest.approx(planned[a.target]["seconds"][a.grasp])
    assert a.placement_time < a.duration
    # Put down a little to the left of where it was meant to go.
    actual = list(a.placement_pose)
    actual[0] -= 0.05
    search.observe(placed_pose=actual)
    b = search.next_step()
    search.observe()  # no pose given: the planned one is recorded
    assert search.history[0]["placed_pose"] == pytest.approx(actual)
    assert search.history[1]["placed_pose"] == pytest.approx(b.placement_pose)
    path = tmp_path / "state.json"
    search.save(path)
    state = json.loads(path.read_text())
    assert state["history"][0]["placed_pose"] == pytest.approx(actual)
    loaded = objsearch.Search.load(problem, path, report)
    assert loaded.history == search.history
    # Refused: a pose for a failed pick, a quaternion that is not a rotation, the wrong length.
    c = search.next_step()
    assert c.kind == "pick"
    with pytest.raises(objsearch.Error, match="nothing was put down"):
        search.observe(pick_failed=True, placed_pose=c.placement_pose)
    with pytest.raises(objsearch.Error, match="unit length"):
        search.observe(placed_pose=[0, 0, 0, 2, 0, 0, 0])
    with pytest.raises(objsearch.Error, match=r"\[x, y, z, qw, qx, qy, qz\]"):
        search.observe(placed_pose=[0, 0, 0])
    # A saved file whose history puts something down on a move is refused, naming the field.
    state["history"][0]["placed_pose"] = [0, 0, 0, 1, 0, 0, 0]
    state["history"][0]["action"] = "move"
    state["history"][0]["target"] = problem.keyplaces[0][0]
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(state))
    with pytest.raises(objsearch.Error, match=r"history\[0\]\.placed_pose"):
        objsearch.Search.load(problem, bad, report)


def test_no_surfaces_no_placement_and_the_cli_strategy(tmp_path):
    problem, report = objsearch.build_problem(ROOT / "data" / "scenes" / "tabletop.yaml", robot="simple")
    assert report.placements == []
    a = objsearch.Search(problem, report=report).next_step()
    assert not a.has_placement and a.placement_pose == []
    # The shelf has blocks: 'explored' (put back) is refused, naming the relation.
    r = subprocess.run(CLI + ["build", str(ROOT / "data" / "scenes" / "shelf.yaml"), "-o", str(tmp_path / "p.json"),
                              "--placement", "explored", "--quiet", "--rebuild"],
                       capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode != 0
    assert "placement 'explored'" in r.stderr and ("accessibility relation" in r.stderr or "jointly" in r.stderr)
    options = objsearch.BuildOptions()
    with pytest.raises(objsearch.Error, match="surfaces or explored"):
        options.placement.strategy = "anywhere"
