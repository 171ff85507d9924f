"""A build says what it loses: the share of the prior no plan can find, the
objects that cannot be picked, and (past 25%, or with nothing pickable) a
warning that names the main reason with counts. The case: Dogar's tabletop
next to an empty second table, built with the default robot whose gripper
opens 1 cm, narrower than every object (checked here from the scene's
shapes), so no object can be picked and only the empty table's cells and the
tabletop's unoccluded ones are left to search."""
import copy
import pathlib
import subprocess
import sys

import pytest
import yaml

import objsearch

ROOT = pathlib.Path(__file__).resolve().parents[2]


def narrowest_width(shape: dict) -> float:
    if "cylinder" in shape:
        return 2 * shape["cylinder"]["radius"]
    if "box" in shape:
        return min(shape["box"][:2])
    raise AssertionError(f"unexpected shape {shape}")


@pytest.fixture
def two_tables(tmp_path, data_dir) -> pathlib.Path:
    scene = yaml.safe_load((data_dir / "scenes" / "tabletop.yaml").read_text())
    shift = 3.0
    for part in list(scene["statics"]):
        moved = copy.deepcopy(part)
        moved["name"] = "table2/" + part["name"].split("/", 1)[1]
        moved["pose"]["xyz"][0] += shift
        scene["statics"].append(moved)
    table2 = copy.deepcopy(scene["containers"][0])
    table2["id"] = "table2"
    for key in ("regions", "surfaces"):
        for r in table2[key]:
            r["pose"]["xyz"][0] += shift
    scene["containers"].append(table2)
    scene["floor"]["areas"] = [{"pose": {"xyz": [2.2, -1.1, 0.005]}, "size": [6.0, 2.2, 0.01]}]
    scene["start"] = [2.2, -1.6, 90]  # between the tables, back: nothing is in view at the start
    scene["robot"] = "default"
    path = tmp_path / "two-tables.yaml"
    path.write_text(yaml.safe_dump(scene))
    return path


@pytest.fixture
def narrow_gripper(tmp_path, data_dir) -> pathlib.Path:
    robot = yaml.safe_load((data_dir / "robots" / "objsearch_mm.yaml").read_text())
    robot["urdf"] = str(data_dir / "robots" / robot["urdf"])
    robot["grasp"]["opening"] = 0.01
    path = tmp_path / "narrow.yaml"
    path.write_text(yaml.safe_dump(robot))
    return path


def test_nothing_pickable_warns_with_the_reason(two_tables, narrow_gripper):
    scene = yaml.safe_load(two_tables.read_text())
    opening = yaml.safe_load(narrow_gripper.read_text())["grasp"]["opening"]
    assert all(narrowest_width(o["shape"]) > opening + 0.01 for o in scene["objects"])
    n = len(scene["objects"])

    with pytest.warns(objsearch.LossWarning) as caught:
        problem, report = objsearch.build_problem(two_tables, robot=str(narrow_gripper))
    (warning,) = [str(w.message) for w in caught]
    assert f"no object can be picked; main reason: wider than the gripper opens ({n} objects)" in warning
    assert report.objects == n and sorted(report.objects_unpickable) == sorted(o["id"] for o in scene["objects"])
    assert len(problem.object_ids) == 0 and problem.num_cells > 0
    # The share lost is the weight behind the objects plus what no key-place
    # sees, over the whole prior.
    share = (report.weight_unseen + report.weight_unreachable) / report.weight_total
    assert report.weight_unreachable > 0
    assert report.share_lost == pytest.approx(share)
    assert f"{100 * share:.1f}% of the prior's weight cannot be found" in report.loss_summary()
    assert f"{n} of {n} objects cannot be picked" in report.loss_summary()


def test_the_cli_prints_the_loss_and_the_warning_even_when_quiet(tmp_path, two_tables, narrow_gripper):
    out = tmp_path / "p.json"
    r = subprocess.run([sys.executable, "-m", "objsearch", "build", str(two_tables), "--robot", str(narrow_gripper),
                        "-o", str(out), "--quiet"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("warning: no object can be picked; main reason: wider than")
    r = subprocess.run([sys.executable, "-m", "objsearch", "build", str(two_tables), "--robot", str(narrow_gripper),
                        "-o", str(out)], capture_output=True, text=True)
    lost = [line for line in r.stderr.splitlines() if line.startswith("lost: ")]
    assert len(lost) == 1 and "6 of 6 objects cannot be picked" in lost[0]
    assert "bottle0 (wider than the gripper opens)" in lost[0]


def test_a_build_that_loses_little_does_not_warn(data_dir):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error", objsearch.LossWarning)
        _, report = objsearch.build_problem(data_dir / "scenes" / "tabletop.yaml")
    assert report.loss_warning() == "" and report.share_lost < 0.25
    # A threshold under the measured share turns the same report into a warning.
    assert report.loss_warning(threshold=report.share_lost / 2).startswith("warning: ")
