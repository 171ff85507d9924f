"""Objects a robot's camera finds, from Python (docs/execution.md, "Hidden
objects"): Search.reveal rebuilds the scene with them (ProblemBuilder) and
the session replans; checked against a fresh build of the scene with those
objects in it, against reveal times computed from that build by
bench.reveal_times, and against the exact planner. Then the revealed set in
the saved state: loading rebuilds the same problem."""
import json

import pytest
import yaml

import objsearch
from objsearch import bench

from docs_snippets import ROOT
from problem_dicts import as_dict

FIG13 = ROOT / "data/scenes/hidden-fig13.yaml"


def scenes(tmp_path):
    """Fig. 13's scene with no hidden objects at all (the robot's map knows
    nothing of them) and the two objects as a camera would report them."""
    doc = yaml.safe_load(FIG13.read_text())
    seen = [dict(o) for o in doc["objects"] if o.get("hidden")]
    for o in seen:
        del o["hidden"]
    doc["objects"] = [o for o in doc["objects"] if not o.get("hidden")]
    path = tmp_path / "map.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return doc, path, seen


def fresh(tmp_path, doc, objects):
    """An independent build: the scene file with the objects written in."""
    path = tmp_path / f"fresh-{len(objects)}" / "map.yaml"
    path.parent.mkdir()
    path.write_text(yaml.safe_dump(dict(doc, objects=doc["objects"] + objects), sort_keys=False))
    problem, _ = objsearch.build_problem(path)
    return problem


def done_steps(search):
    return [(h["action"], h["target"]) for h in search.history]


def test_a_revealed_object_rebuilds_the_problem_and_the_session_replans_as_a_fresh_build(tmp_path):
    doc, path, seen = scenes(tmp_path)
    search = objsearch.Search(path, planner="connected-components")
    assert search.problem.object_ids == ["a", "b", "c", "d"]
    for n_steps, objects in ((2, seen[:1]), (1, seen[1:])):
        for _ in range(n_steps):
            assert search.next_step().kind == "pick"
            search.observe(target_found=False)
        search.reveal(objects)
        truth = fresh(tmp_path, doc, search.revealed)
        # The problem: the fresh build's, field for field.
        assert as_dict(search.problem, tmp_path, "ours.json") == as_dict(truth, tmp_path, "fresh.json")
        assert search.revealed == seen[:len(search.revealed)]
        assert search.session.replan_pending
        replans = search.replans
        search.next_step()
        assert search.replans == replans + 1
        # The cells seen: exactly those the steps done reveal in the fresh
        # build (bench.reveal_times: the format read independently).
        done = done_steps(search)
        rest = search.session.plan_steps[search.session.plan_position:]
        times = bench.reveal_times(as_dict(truth, tmp_path, "truth.json"), done + rest)
        assert list(search.session.seen) == [t <= search.elapsed + 1e-9 for t in times]
        # The new plan is optimal for what is left: its remaining expected
        # time, from those reveal times, is the exact planner's optimum.
        w = truth.cell_weights
        left = [c for c, s in enumerate(list(search.session.seen)) if not s]
        remaining = sum(w[c] * (times[c] - search.elapsed) for c in left) / sum(w[c] for c in left)
        optimum = objsearch.plan(search.residual_problem(), "exact")
        assert optimum.status == "optimal"
        assert remaining == pytest.approx(optimum.expected_time, rel=1e-9)
    assert search.problem.object_ids == ["a", "b", "c", "d", "h1", "h2"]


def test_reveal_refuses_what_it_cannot_rebuild(tmp_path):
    doc, path, seen = scenes(tmp_path)
    problem, _ = objsearch.build_problem(path)
    with pytest.raises(objsearch.Error, match="made from a problem, not a scene"):
        objsearch.Search(problem, planner="connected-components").reveal(seen[:1])
    search = objsearch.Search(path, planner="connected-components")
    big = dict(seen[0], id="big", shape={"box": [0.2, 0.05, 0.05]})
    with pytest.raises(objsearch.Error, match="object 'big' is hidden but not smaller than the target"):
        search.reveal([big])
    with pytest.raises(objsearch.Error, match=r"revealed objects:1: objects\[0\]: missing required key 'pose'"):
        search.reveal([{k: v for k, v in seen[0].items() if k != "pose"}])
    assert search.revealed == [] and search.problem.object_ids == ["a", "b", "c", "d"]


def test_a_session_saved_after_a_reveal_loads_from_the_scene(tmp_path):
    doc, path, seen = scenes(tmp_path)
    search = objsearch.Search(path, planner="connected-components")
    before = search.problem
    for _ in range(2):
        search.next_step()
        search.observe(target_found=False)
    search.reveal(seen[:1])
    search.next_step()  # planned again; pending
    saved = tmp_path / "state.json"
    search.save(saved)
    assert json.loads(saved.read_text())["revealed"] == seen[:1]

    back = objsearch.Search.load(path, saved)
    assert as_dict(back.problem, tmp_path, "back.json") == as_dict(search.problem, tmp_path, "ours.json")
    assert back.session.to_json() == search.session.to_json()
    assert back.revealed == seen[:1]
    # It goes on as the original does, and takes the next reveal.
    assert back.next_step().target == search.next_step().target
    for s in (search, back):
        s.observe(target_found=False)
        s.reveal(seen[1:])
    assert as_dict(back.problem, tmp_path, "back2.json") == as_dict(search.problem, tmp_path, "ours2.json")
    assert back.next_step().target == search.next_step().target
    # The problem known before the reveal is not the one the file was saved for.
    with pytest.raises(objsearch.Error, match="fingerprint"):
        objsearch.Search.load(before, saved)
    # A file saved before any reveal has no "revealed" and reads as before.
    plain = objsearch.Search(path, planner="connected-components")
    plain.save(tmp_path / "plain.json")
    assert "revealed" not in json.loads((tmp_path / "plain.json").read_text())
    assert objsearch.Search.load(path, tmp_path / "plain.json").session.to_json() == plain.session.to_json()
