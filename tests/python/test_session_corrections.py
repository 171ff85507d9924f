"""Known objects found elsewhere or not there, from Python (docs/execution.md,
"Moved and missing objects"): Search.moved and Search.missing rebuild the
scene (ProblemBuilder.set_corrections) and the session replans; checked
against fresh builds of the scene file as corrected, reveal times computed
from that build by bench.reveal_times, and the exact planner. Then the
errors, and the corrections in the saved state."""
import json

import pytest
import yaml

import objsearch
from objsearch import bench

from docs_snippets import ROOT
from problem_dicts import as_dict

TABLETOP = ROOT / "data/scenes/tabletop.yaml"
# In front of box2 (left front of the table), clear of everything.
FRONT_LEFT = {"xyz": [0.17, 0.15, 0.85]}
# The front right: after the first plan's two picks, bottle1 there leaves
# the old plan's rest legal but far from optimal.
FRONT_RIGHT = {"xyz": [0.9, 0.05, 0.85]}


def fresh(tmp_path, name, edit):
    """An independent build: the scene file, its objects edited as a map
    maker would, built from a file of its own."""
    doc = yaml.safe_load(TABLETOP.read_text())
    doc["objects"] = edit([dict(o) for o in doc["objects"]])
    path = tmp_path / name / "tabletop.yaml"
    path.parent.mkdir()
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    problem, _ = objsearch.build_problem(path)
    return problem


def moved_in_file(object_id, pose):
    return lambda objects: [dict(o, pose=pose) if o["id"] == object_id else o for o in objects]


def deleted_in_file(object_id):
    return lambda objects: [o for o in objects if o["id"] != object_id]


def check_state_and_replan(search, truth, tmp_path):
    """The cells seen are those the steps done reveal in the fresh build, and
    the new plan is the exact planner's optimum of what is left."""
    assert search.session.replan_pending
    replans = search.replans
    search.next_step()
    assert search.replans == replans + 1
    done = [(h["action"], h["target"]) for h in search.history if not h["pick_failed"]]
    rest = search.session.plan_steps[search.session.plan_position:]
    times = bench.reveal_times(as_dict(truth, tmp_path, "truth.json"), done + rest)
    elapsed = sum(h["duration"] for h in search.history if not h["pick_failed"])
    assert list(search.session.seen) == [t <= elapsed + 1e-9 for t in times]
    w = truth.cell_weights
    left = [c for c, s in enumerate(list(search.session.seen)) if not s]
    remaining = sum(w[c] * (times[c] - elapsed) for c in left) / sum(w[c] for c in left)
    optimum = objsearch.plan(search.residual_problem(), "exact")
    assert optimum.status == "optimal"
    assert remaining == pytest.approx(optimum.expected_time, rel=1e-9)


def test_a_moved_then_a_missing_object_rebuild_the_problem_as_fresh_builds_and_the_session_replans(tmp_path):
    search = objsearch.Search(TABLETOP, planner="connected-components")
    for _ in range(2):
        assert search.next_step().kind == "pick"
        search.observe(target_found=False)
    mover = "bottle1"
    assert mover not in search.removed
    search.moved([{"id": mover, "pose": FRONT_RIGHT}])
    truth = fresh(tmp_path, "moved", moved_in_file(mover, FRONT_RIGHT))
    assert as_dict(search.problem, tmp_path, "ours.json") == as_dict(truth, tmp_path, "fresh.json")
    assert search.corrected == [{"id": mover, "pose": FRONT_RIGHT}]
    check_state_and_replan(search, truth, tmp_path)

    # The next pick finds nothing there: the object is missing.
    action = search.next_step()
    assert action.kind == "pick"
    search.observe(pick_failed=True)
    search.missing([action.target])
    edit = moved_in_file(mover, FRONT_RIGHT)
    truth = fresh(tmp_path, "missing", lambda objects: deleted_in_file(action.target)(edit(objects)))
    assert as_dict(search.problem, tmp_path, "ours2.json") == as_dict(truth, tmp_path, "fresh2.json")
    assert action.target not in search.problem.object_ids
    assert search.history[-1]["target"] == action.target and search.history[-1]["pick_failed"]
    check_state_and_replan(search, truth, tmp_path)
    while search.next_step().kind != "done":
        assert search.next_step().target != action.target
        search.observe(target_found=False)
    assert search.finished


def test_corrections_refuse_what_they_cannot_rebuild(tmp_path):
    problem, _ = objsearch.build_problem(TABLETOP)
    with pytest.raises(objsearch.Error, match=r"Search.missing: the session was made from a problem, not a scene"):
        objsearch.Search(problem, planner="connected-components").missing(["box1"])
    search = objsearch.Search(TABLETOP, planner="connected-components")
    picked = search.next_step().target
    search.observe(target_found=False)
    before = search.session.to_json()
    with pytest.raises(objsearch.Error, match=f"object '{picked}' was picked by the search already"):
        search.moved([{"id": picked, "pose": FRONT_LEFT}])
    with pytest.raises(objsearch.Error, match="object 'mug' is not an object of the scene"):
        search.missing(["mug"])
    with pytest.raises(objsearch.Error, match="object 'bottle1': expected a unit quaternion"):
        search.moved([{"id": "bottle1", "pose": {"xyz": [0.17, 0.15, 0.85], "quat": [1, 0, 0, 0.5]}}])
    with pytest.raises(objsearch.Error, match="moved object 'bottle1' .* overlaps the static part 'table/top'"):
        search.moved([{"id": "bottle1", "pose": {"xyz": [0.17, 0.15, 0.8]}}])
    with pytest.raises(objsearch.Error, match="moved object 'bottle1' .* overlaps the object 'box2'"):
        search.moved([{"id": "bottle1", "pose": {"xyz": [0.17, 0.37, 0.85]}}])
    with pytest.raises(objsearch.Error, match="give a list of object ids"):
        search.missing("box1")
    assert search.session.to_json() == before and search.corrected == []


def test_a_session_saved_after_corrections_loads_from_the_scene(tmp_path):
    search = objsearch.Search(TABLETOP, planner="connected-components")
    first = search.next_step().target
    search.observe(pick_failed=True)
    search.missing([first])
    mover = "bottle2" if first == "bottle1" else "bottle1"
    search.moved([{"id": mover, "pose": FRONT_LEFT}])
    search.next_step()  # planned again; pending
    saved = tmp_path / "state.json"
    search.save(saved)
    assert json.loads(saved.read_text())["corrected"] == [{"id": first, "missing": True},
                                                         {"id": mover, "pose": FRONT_LEFT}]
    back = objsearch.Search.load(TABLETOP, saved)
    assert as_dict(back.problem, tmp_path, "back.json") == as_dict(search.problem, tmp_path, "ours.json")
    assert back.session.to_json() == search.session.to_json()
    assert back.corrected == search.corrected
    assert back.history[0]["target"] == first  # the failed pick of the missing object, by id
    # It goes on as the original does, and takes the next correction: the
    # mover is moved again (its entry replaced, not added).
    assert back.next_step().target == search.next_step().target
    for s in (search, back):
        s.observe(target_found=False)
        s.moved([{"id": mover, "pose": {"xyz": [1.25, 0.4, 0.85]}}])
    assert as_dict(back.problem, tmp_path, "back2.json") == as_dict(search.problem, tmp_path, "ours2.json")
    assert [c["id"] for c in back.corrected] == [first, mover]
    assert back.next_step().target == search.next_step().target
    # The problem without the corrections is not the one the file was saved for.
    with pytest.raises(objsearch.Error, match="fingerprint"):
        objsearch.Search.load(objsearch.build_problem(TABLETOP)[0], saved)


# The simulator's world differs from the map: bottle1 at the table's back
# left (its mapped place is in view from the start, its new one is not),
# box1 not there at all.
WORLD = [{"id": "bottle1", "pose": {"xyz": [0.3, 0.5, 0.85]}}, {"id": "box1", "missing": True}]


def test_simulate_a_world_that_differs_from_the_map(tmp_path):
    import subprocess
    import sys
    r = objsearch.simulate(TABLETOP, world=WORLD, samples=300, robot="simple", seed=1,
                           planner="connected-components")
    assert r["found"] == 300  # every search found the target where the world hid it
    assert r["world"] == ["bottle1", "box1"]
    assert r["world_at_start"] == [{"id": "bottle1", "missing": True}]
    assert r["moved"] > 0 and r["missing"] > 0
    # The first plan is of the map with bottle1 gone: a fresh build of that file.
    start = fresh(tmp_path, "start", lambda objs: [o for o in objs if o["id"] != "bottle1"])
    assert r["expected_time"] == pytest.approx(objsearch.plan(start, "exact").expected_time, rel=1e-9)
    # The CLI, with the world in a file: the same searches.
    f = tmp_path / "world.yaml"
    f.write_text(yaml.safe_dump(WORLD))
    cli = subprocess.run([sys.executable, "-m", "objsearch", "simulate", str(TABLETOP), "--world", str(f),
                          "--samples", "300", "--robot", "simple", "--planner", "connected-components", "--json"],
                         capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    assert json.loads(cli.stdout)["mean"] == pytest.approx(r["mean"], rel=1e-12)
    text = subprocess.run([sys.executable, "-m", "objsearch", "simulate", str(TABLETOP), "--world", str(f),
                           "--samples", "50", "--robot", "simple"], capture_output=True, text=True)
    assert "the world differs from the map for 2 objects (bottle1, box1); seen from the start: bottle1 missing" \
        in text.stdout, text.stdout + text.stderr


def test_a_world_seen_whole_from_the_start_simulates_its_plans_expected_time():
    # bottle1 at the table's front: the first plan is planned on the world.
    r = objsearch.simulate(TABLETOP, world=[{"id": "bottle1", "pose": {"xyz": [0.6, 0.05, 0.85]}}], samples=2000,
                           robot="simple", seed=1, planner="connected-components")
    assert r["world_at_start"] == [{"id": "bottle1", "missing": False}] and r["replans"] == 0
    lo, hi = r["ci95"]
    assert lo <= r["expected_time"] <= hi


def test_simulate_refuses_a_world_it_cannot_use(tmp_path, problems_dir):
    with pytest.raises(objsearch.Error, match="world needs a scene"):
        objsearch.simulate(problems_dir / "default.json", world=WORLD, samples=10)
    with pytest.raises(objsearch.Error, match=r"world file .*nope.yaml: No such file"):
        objsearch.simulate(TABLETOP, world=tmp_path / "nope.yaml", samples=10, robot="simple")
    with pytest.raises(objsearch.Error, match="object 'mug' is not an object of the scene"):
        objsearch.simulate(TABLETOP, world=[{"id": "mug", "missing": True}], samples=10, robot="simple")
    bad = tmp_path / "bad.yaml"
    bad.write_text("- {id: bottle1}\n")
    with pytest.raises(objsearch.Error, match=r"bad.yaml.*bottle1.*give its pose \(moved\) or missing: true"):
        objsearch.simulate(TABLETOP, world=bad, samples=10, robot="simple")



def two_tables(tmp_path):
    """The tabletop and a copy of its table 2.5 m to the right (objects 3-5
    moved there): two key-places, so the robot leaves one table with
    objects on it."""
    doc = yaml.safe_load(TABLETOP.read_text())
    doc["name"] = "two-tables"
    doc["statics"] += [dict(s, name=s["name"].replace("table/", "table2/"),
                            pose={"xyz": [s["pose"]["xyz"][0] + 2.5] + s["pose"]["xyz"][1:]})
                       for s in doc["statics"]]
    doc["containers"].append({"id": "table2", "prior": 1,
                              "regions": [{"pose": {"xyz": [3.2, 0.4, 0.9]}, "size": [1.4, 0.8, 0.3]}],
                              "surfaces": [{"pose": {"xyz": [3.2, 0.4, 0.75]}, "size": [1.4, 0.8]}]})
    for o in doc["objects"][3:]:
        o["id"] += "b"
        o["container"] = "table2"
        o["pose"] = dict(o["pose"], xyz=[o["pose"]["xyz"][0] + 2.5] + o["pose"]["xyz"][1:])
    doc["floor"]["areas"] = [{"pose": {"xyz": [1.95, -1.1, 0.005]}, "size": [5.5, 2.2, 0.01]}]
    doc["start"] = [1.95, -1.5, 90]
    path = tmp_path / "two-tables.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def test_an_object_moved_during_the_search_keeps_only_what_its_move_cannot_have_changed(tmp_path):
    """during_search=True: after the robot left the first table (bottle1
    still on it) for the second, bottle1 is seen elsewhere. A cell counts as
    seen after that only if its views are the same in both builds (matched
    by pose) and it was seen, or it is in view now: never more than the
    replay's, which counts the cells behind bottle1's old place as seen
    from the first table, where bottle1 may then still have stood."""
    scene = two_tables(tmp_path)
    searches = [objsearch.Search(scene) for _ in range(2)]
    for s in searches:
        while not (s.keyplace == "table2" and s.history[-1]["action"] == "move"):
            s.next_step()
            s.observe(target_found=False)
        assert "bottle1" not in s.removed and any(h["target"] == "table" for h in s.history)
    replayed, during = searches
    replayed.moved([{"id": "bottle1", "pose": FRONT_RIGHT}])
    during.moved([{"id": "bottle1", "pose": FRONT_RIGHT}], during_search=True)
    assert as_dict(during.problem, tmp_path, "a.json") == as_dict(replayed.problem, tmp_path, "b.json")
    seen_replayed, seen_during = list(replayed.session.seen), list(during.session.seen)
    assert all(r or not d for r, d in zip(seen_replayed, seen_during))  # never more than the replay
    cells = during.problem.to_dict()["cells"]
    gone = set(during.removed)
    now = [any(v["keyplace"] == during.keyplace and set(v.get("occluders", [])) <= gone for v in c["views"])
           for c in cells]
    assert all(d for d, n in zip(seen_during, now) if n)  # in view now: seen
    # Carried over by the pose matching: seen at the first table, out of view now.
    assert sum(1 for d, n in zip(seen_during, now) if d and not n) > 100
    dropped = [c for c, (r, d) in enumerate(zip(seen_replayed, seen_during)) if r and not d]
    assert dropped and not any(now[c] for c in dropped)
    assert all(any(v["keyplace"] == "table" for v in cells[c]["views"]) for c in dropped)
    # It searches them again: run to the end, every cell seen.
    while during.next_step().kind != "done":
        during.observe(target_found=False)
    assert during.finished and all(during.session.seen)
