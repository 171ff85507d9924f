"""SRDF files of example-robot-data read against values checked by hand in
the files (Panda: panda.srdf; UR5: ur5.srdf), cross-checked with Python's
own XML parser; a robot loaded with its SRDF takes its chain, end effector,
rest state and disabled pairs; the robot files of data/robots load."""
import math
import pathlib
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import objsearch
from objsearch import _core

from test_robot import robot_urdf

DATA = pathlib.Path(__file__).resolve().parents[2] / "data" / "robots"

PANDA_SRDF = "panda_description/srdf/panda.srdf"
UR5_SRDF = "ur_description/srdf/ur5.srdf"


def etree_pairs(path):
    root = ET.parse(path).getroot()
    return [(d.get("link1"), d.get("link2"), d.get("reason") or "") for d in root.iter("disable_collisions")]


def test_panda_srdf_by_hand():
    path = robot_urdf(PANDA_SRDF)
    s = objsearch.read_srdf(str(path))
    assert s["robot"] == "panda"
    # Counted in the file: 35 pairs, 10 Adjacent, 22 Never, 3 Default; the
    # first and the last as written.
    pairs = s["disabled_collisions"]
    assert len(pairs) == 35
    reasons = [p[2] for p in pairs]
    assert (reasons.count("Adjacent"), reasons.count("Never"), reasons.count("Default")) == (10, 22, 3)
    assert pairs[0] == ("panda_hand", "panda_leftfinger", "Adjacent")
    assert pairs[-1] == ("panda_link7", "panda_rightfinger", "Never")
    assert pairs == etree_pairs(path)
    # Groups: arm (seven joints, no chain), hand, arm_and_hand (two subgroups).
    groups = {g["name"]: g for g in s["groups"]}
    assert list(groups) == ["arm", "hand", "arm_and_hand"]
    assert groups["arm"]["joints"] == [f"panda_joint{i}" for i in range(1, 8)]
    assert groups["arm"]["base_link"] == "" and groups["arm"]["tip_link"] == ""
    assert groups["arm_and_hand"]["subgroups"] == ["arm", "hand"]
    # The "default" state, value by value.
    (state,) = s["group_states"]
    assert state["name"] == "default" and state["group"] == "arm_and_hand"
    assert state["values"] == pytest.approx({
        "panda_finger_joint1": 0.001, "panda_joint1": 0.0, "panda_joint2": -0.785398, "panda_joint3": 0.0,
        "panda_joint4": -2.35619, "panda_joint5": 0.0, "panda_joint6": 1.5707, "panda_joint7": 0.785398})
    assert s["end_effectors"] == [{"name": "end_effector", "parent_link": "panda_hand_tcp", "group": "arm",
                                   "parent_group": ""}]


def test_ur5_srdf_by_hand():
    path = robot_urdf(UR5_SRDF)
    s = objsearch.read_srdf(str(path))
    assert s["robot"] == "ur5"
    pairs = s["disabled_collisions"]
    # Ten pairs, none with a reason; the first and the last as written.
    assert len(pairs) == 10
    assert all(p[2] == "" for p in pairs)
    assert pairs[0] == ("base_link", "shoulder_link", "")
    assert pairs[-1] == ("wrist_2_link", "wrist_3_link", "")
    assert pairs == etree_pairs(path)
    assert s["groups"] == [] and s["group_states"] == [] and s["virtual_joints"] == []


def test_panda_with_its_srdf():
    r = objsearch.RobotModel.load(robot_urdf("panda_description/urdf/panda.urdf"),
                                  srdf=str(robot_urdf(PANDA_SRDF)), group="arm", rest_state="default")
    # The tool: the end effector's parent link; the chain: the root to it.
    assert r.tool_link == "panda_hand_tcp"
    assert r.joint_names == [f"panda_joint{i}" for i in range(1, 8)]
    np.testing.assert_allclose(r.rest, [0, -0.785398, 0, -2.35619, 0, 1.5707, 0.785398])
    assert r.has_srdf and "35 disabled pairs" in r.self_collision_rule
    pairs = {tuple(sorted(p)) for p in r.disabled_collisions}
    assert len(pairs) == 35
    assert ("panda_hand", "panda_leftfinger") in pairs
    assert ("panda_link0", "panda_link1") in pairs
    # Not disabled: the hand and link 0 (they can meet).
    assert ("panda_hand", "panda_link0") not in pairs
    # Without an SRDF the rule is the guess, and says so.
    bare = objsearch.RobotModel.load(robot_urdf("panda_description/urdf/panda.urdf"), tool_frame="panda_hand_tcp")
    assert not bare.has_srdf and "guessed" in bare.self_collision_rule


def test_srdf_errors_name_the_file(tmp_path):
    urdf = robot_urdf("panda_description/urdf/panda.urdf")
    with pytest.raises(_core.Error, match="no group 'legs'.*arm, hand, arm_and_hand"):
        objsearch.RobotModel.load(urdf, srdf=str(robot_urdf(PANDA_SRDF)), group="legs")
    with pytest.raises(_core.Error, match="no group_state 'up'.*default"):
        objsearch.RobotModel.load(urdf, srdf=str(robot_urdf(PANDA_SRDF)), rest_state="up")
    bad = tmp_path / "bad.srdf"
    bad.write_text("<robot><disable_collisions link1='panda_hand'/></robot>")
    with pytest.raises(_core.Error, match=f"{bad}: line 1.*link2"):
        objsearch.RobotModel.load(urdf, srdf=str(bad))
    with pytest.raises(_core.Error, match="needs an SRDF"):
        objsearch.RobotModel.load(urdf, group="arm")


@pytest.mark.parametrize("name, dof, tool, opening", [
    ("objsearch_mm", 7, "tool", 0.18),
    ("ur5_mobile", 7, "gripper_tool", 0.18),
    ("panda_mobile", 8, "panda_hand_tcp", 0.08),
    ("tiago_pro", 8, "arm_right_tool_link_objsearch_tool", 0.079),
])
def test_bundled_robot_files_load(name, dof, tool, opening):
    r = objsearch.RobotModel.load(DATA / f"{name}.yaml")
    assert r.dof == dof and r.tool_link == tool and r.gripper_opening == pytest.approx(opening)
    assert r.camera_link is not None and r.head_pan_joint is not None and r.torso_joint is not None
    # The torso is the chain's first joint: it lifts the tool straight up.
    q = r.rest.copy()
    up = r.tool_pose(np.zeros(3), q)
    q[0] = r.lower[0] if q[0] > r.lower[0] + 0.1 else r.upper[0]
    moved = r.tool_pose(np.zeros(3), q)
    np.testing.assert_allclose(moved[:3, 3] - up[:3, 3], [0, 0, q[0] - r.rest[0]], atol=1e-9)
    assert math.isfinite(r.link_radius(tool))
