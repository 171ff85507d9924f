"""Real robots from the example-robot-data package (UR5, Panda) and the
default robot: meshes load, forward kinematics matches the robots' published
Denavit-Hartenberg parameters (computed here in plain numpy, an independent
code path from the URDF reader), IK round trips."""
import importlib.metadata
import math
import pathlib
import sysconfig
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from objsearch import _core

RobotModel = _core.RobotModel


def erd_share() -> pathlib.Path:
    """<site-packages>/cmeel.prefix/share, where example-robot-data keeps its
    robots (their URIs are package://example-robot-data/robots/...)."""
    try:
        share = pathlib.Path(importlib.metadata.distribution("example-robot-data").locate_file("cmeel.prefix/share"))
    except importlib.metadata.PackageNotFoundError:
        share = pathlib.Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share"
    if not (share / "example-robot-data" / "robots").is_dir():
        pytest.fail("the example-robot-data package is missing (pip install example-robot-data): "
                    f"no robots under {share}")
    return share


def robot_urdf(rel: str) -> pathlib.Path:
    return erd_share() / "example-robot-data" / "robots" / rel


# ---- plain numpy transforms --------------------------------------------------

def rot(axis: str, a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    m = np.eye(4)
    i, j = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}[axis]
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m


def trans(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def ur5_dh(q) -> np.ndarray:
    """UR5 flange in its DH base frame, standard DH (Universal Robots'
    published table): T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)."""
    d = [0.089159, 0, 0, 0.10915, 0.09465, 0.0823]
    a = [0, -0.425, -0.39225, 0, 0, 0]
    alpha = [math.pi / 2, 0, 0, math.pi / 2, -math.pi / 2, 0]
    t = np.eye(4)
    for i in range(6):
        t = t @ rot("z", q[i]) @ trans(0, 0, d[i]) @ trans(a[i], 0, 0) @ rot("x", alpha[i])
    return t


# The URDF's conventions against DH: the DH base frame is the URDF's "base"
# link, which is base_link turned by pi about z (joint
# base_link-base_fixed_joint, rpy 0 0 -pi); the DH flange frame is tool0.
# Joint angles and directions agree. So base_link -> tool0 = Rz(pi) DH(q).
# Check at q = 0 by hand: tool0 at (-a2 - a3, d4 + d6, d1 - d5) =
# (0.81725, 0.19145, -0.005491) in base_link.
def ur5_tool0_in_base_link(q) -> np.ndarray:
    return rot("z", math.pi) @ ur5_dh(q)


def panda_dh(q) -> np.ndarray:
    """Panda flange (panda_link8) in panda_link0, Franka's published table in
    Craig's modified DH: T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i) Tz(d_i)."""
    rows = [  # a_{i-1}, d_i, alpha_{i-1}
        (0, 0.333, 0), (0, 0, -math.pi / 2), (0, 0.316, math.pi / 2), (0.0825, 0, math.pi / 2),
        (-0.0825, 0.384, -math.pi / 2), (0, 0, math.pi / 2), (0.088, 0, math.pi / 2)]
    t = np.eye(4)
    for (a, d, alpha), qi in zip(rows, q):
        t = t @ rot("x", alpha) @ trans(a, 0, 0) @ rot("z", qi) @ trans(0, 0, d)
    return t @ trans(0, 0, 0.107)  # the flange


def mesh_links(urdf: pathlib.Path):
    """Links with a mesh among their collision geometry, from the URDF text."""
    out = {}
    for link in ET.parse(urdf).getroot().iter("link"):
        n = sum(1 for c in link.findall("collision") if c.find("geometry/mesh") is not None)
        if n:
            out[link.get("name")] = n
    return out


def check_meshes(robot: RobotModel, urdf: pathlib.Path):
    expected = mesh_links(urdf)
    assert expected, "the URDF names no collision meshes"
    for name, count in expected.items():
        meshes = [g for g in robot.link_geometry(name) if g["kind"] == "mesh"]
        assert len(meshes) == count, name
        for g in meshes:
            assert g["triangles"] > 0, (name, g["mesh_path"])
            assert pathlib.Path(g["mesh_path"]).is_file()


def ik_round_trip(robot: RobotModel, n: int, seed: int):
    rng = np.random.default_rng(seed)
    solved = 0
    for _ in range(n):
        q = rng.uniform(robot.lower, robot.upper)
        target = robot.arm_fk(q)
        sol = robot.solve_ik(target)
        if sol is None:
            continue
        solved += 1
        assert np.all(sol >= robot.lower - 1e-12) and np.all(sol <= robot.upper + 1e-12)
        got = robot.arm_fk(sol)
        assert np.linalg.norm(got[:3, 3] - target[:3, 3]) < 1.1e-4
        cos = (np.trace(got[:3, :3].T @ target[:3, :3]) - 1) / 2
        assert math.acos(min(1.0, max(-1.0, cos))) < 1.1e-3
    return solved


# ---- UR5 ---------------------------------------------------------------------

@pytest.fixture(scope="module")
def ur5():
    path = robot_urdf("ur_description/urdf/ur5_robot.urdf")
    return path, RobotModel.load(str(path), base_link="base_link", tool_frame="tool0",
                                 search_paths=[str(erd_share())])


def test_ur5_structure_and_meshes(ur5):
    path, r = ur5
    assert r.name == "ur5"
    assert r.joint_names == ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                             "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
    assert r.arm_base_link == "base_link" and r.tool_link == "tool0" and r.camera_link is None
    np.testing.assert_allclose(r.upper, [6.28318530718] * 2 + [3.14159265359] + [6.28318530718] * 3)
    check_meshes(r, path)


@pytest.mark.parametrize("q", [
    [0, 0, 0, 0, 0, 0],
    [0.3, -1.2, 1.5, -0.4, 1.1, 0.7],
    [-2.0, -0.5, -2.2, 1.0, -1.5, 2.9],
])
def test_ur5_fk_matches_dh(ur5, q):
    _, r = ur5
    np.testing.assert_allclose(r.arm_fk(np.array(q)), ur5_tool0_in_base_link(q), atol=1e-6)


def test_ur5_fk_at_zero_by_hand(ur5):
    _, r = ur5
    t = r.arm_fk(np.zeros(6))
    np.testing.assert_allclose(t[:3, 3], [0.81725, 0.19145, -0.005491], atol=1e-6)


def test_ur5_ik_round_trip(ur5):
    _, r = ur5
    assert ik_round_trip(r, 20, seed=5) >= 19


def test_ur5_without_meshes_has_the_same_kinematics(ur5):
    path, r = ur5
    bare = RobotModel.load(str(path), base_link="base_link", tool_frame="tool0", load_meshes=False)
    assert all(g["kind"] != "mesh" for name in bare.link_names for g in bare.link_geometry(name))
    q = np.array([0.3, -1.2, 1.5, -0.4, 1.1, 0.7])
    np.testing.assert_allclose(bare.arm_fk(q), r.arm_fk(q))


def test_ur5_bounded_hulls_hold_every_mesh_vertex(ur5):
    """hull_vertices: each link mesh becomes a polytope of at most that many
    vertices that holds every vertex of the mesh (checked against each of
    its faces' planes), with the same kinematics; bad values and robot
    files are refused."""
    path, r = ur5
    hulls = RobotModel.load(str(path), base_link="base_link", tool_frame="tool0",
                            search_paths=[str(erd_share())], hull_vertices=24)
    checked = 0
    for name in r.link_names:
        for full, hull in zip(r.link_geometry(name), hulls.link_geometry(name)):
            if full["kind"] != "mesh":
                continue
            assert len(hull["vertices"]) <= 24, name
            np.testing.assert_allclose(hull["pose"], full["pose"])
            v = hull["vertices"]
            for a, b, c in hull["faces"]:
                n = np.cross(v[b] - v[a], v[c] - v[a])
                n /= np.linalg.norm(n)
                assert np.max((full["vertices"] - v[a]) @ n) < 1e-9, name
            checked += 1
    assert checked >= 6
    q = np.array([0.3, -1.2, 1.5, -0.4, 1.1, 0.7])
    np.testing.assert_allclose(hulls.arm_fk(q), r.arm_fk(q))
    with pytest.raises(_core.Error, match="hull_vertices 5"):
        RobotModel.load(str(path), base_link="base_link", tool_frame="tool0", hull_vertices=5)
    with pytest.raises(_core.Error, match="robot file"):
        RobotModel.load(str(pathlib.Path(__file__).resolve().parents[2] / "data" / "robots" / "tiago_pro.yaml"),
                        hull_vertices=32)


# ---- Panda -------------------------------------------------------------------

@pytest.fixture(scope="module")
def panda():
    path = robot_urdf("panda_description/urdf/panda.urdf")
    return path, RobotModel.load(str(path), tool_frame="panda_hand", search_paths=[str(erd_share())])


def test_panda_structure_and_meshes(panda):
    path, r = panda
    assert r.dof == 7
    assert r.joint_names == [f"panda_joint{i}" for i in range(1, 8)]
    assert r.arm_base_link == "panda_link0"  # the root
    np.testing.assert_allclose(r.lower[3], -3.0718)
    np.testing.assert_allclose(r.upper[5], 3.7525)
    # The fingers are off the chain (prismatic, one mimicking the other) and
    # stay at 0, yet move with the arm.
    assert r.joint_types()["panda_finger_joint2"] == "prismatic"
    assert {"panda_leftfinger", "panda_rightfinger", "panda_hand_tcp"} <= set(r.arm_links)
    check_meshes(r, path)


@pytest.mark.parametrize("q", [
    [0, 0, 0, 0, 0, 0, 0],
    [0.2, -0.4, 0.1, -2.0, 0.3, 1.6, 0.8],
    [-1.5, 1.0, -2.0, -1.0, 2.5, 3.0, -2.5],
])
def test_panda_fk_matches_dh(panda, q):
    _, r = panda
    poses = r.link_poses(np.zeros(3), np.array(q))
    np.testing.assert_allclose(poses["panda_link8"], panda_dh(q), atol=1e-6)
    # panda_hand: the flange turned by -pi/4 about its z (panda_hand_joint).
    np.testing.assert_allclose(r.arm_fk(np.array(q)), panda_dh(q) @ rot("z", -math.pi / 4), atol=1e-6)


def test_panda_fk_at_zero_by_hand(panda):
    _, r = panda
    # Stretched up: x = a4 - a5... = 0.0825 - 0.0825 + 0.088, z = 0.333 + 0.316 + 0.384 - 0.107.
    t = r.link_poses(np.zeros(3), np.zeros(7))["panda_link8"]
    np.testing.assert_allclose(t[:3, 3], [0.088, 0, 0.333 + 0.316 + 0.384 - 0.107], atol=1e-6)


def test_panda_ik_round_trip(panda):
    _, r = panda
    assert ik_round_trip(r, 20, seed=6) >= 19


# ---- the default robot and errors --------------------------------------------

def test_default_robot_from_python():
    r = RobotModel.default_robot()
    # The torso lift, then the 6R arm.
    assert r.name == "objsearch_mm" and r.dof == 7 and r.camera_link == "head_camera"
    np.testing.assert_allclose(r.rest, np.concatenate([[0.85], np.radians([0, -95, 165, 20, -90, 0])]))
    base = np.array([1.0, 2.0, math.pi / 2])
    # Torso 0, arm q = 0: the tool 0.05 + 1.08 m out along the base's x (here world +y),
    # 0.22 + 0.25 m up, approach (tool z) along it too.
    q0 = np.zeros(7)
    t = r.tool_pose(base, q0)
    np.testing.assert_allclose(t[:3, 3], [1.0, 3.13, 0.47], atol=1e-9)
    np.testing.assert_allclose(t[:3, 2], [0, 1, 0], atol=1e-9)
    np.testing.assert_allclose(r.link_poses(base, q0)["tool"], t)
    # The torso lifts the tool straight up.
    q0[0] = 0.4
    np.testing.assert_allclose(r.tool_pose(base, q0)[:3, 3], [1.0, 3.13, 0.87], atol=1e-9)
    assert r.solve_ik(trans(3, 0, 0)) is None
    q = r.solve_ik(r.arm_fk(np.array([0.3, 0.3, 0.2, 0.5, -0.4, 0.6, 0.1])), seed_q=r.rest)
    assert q is not None
    assert r.arm_jacobian(q).shape == (6, 7)


def test_robot_errors_name_what_is_wrong(tmp_path):
    with pytest.raises(_core.Error, match="no_such.urdf"):
        RobotModel.load(str(tmp_path / "no_such.urdf"))
    with pytest.raises(_core.Error, match="'gripper'.*forearm_link"):
        RobotModel.load(str(robot_urdf("ur_description/urdf/ur5_robot.urdf")), tool_frame="gripper",
                        load_meshes=False)
    # A missing mesh: every path tried is named.
    urdf = ('<robot name="m"><link name="a"><collision><geometry>'
            '<mesh filename="package://nowhere/x.stl"/></geometry></collision></link></robot>')
    with pytest.raises(_core.Error, match=f"link 'a'.*not found; tried: .*{tmp_path}/nowhere/x.stl"):
        RobotModel.from_string(urdf, search_paths=[str(tmp_path)])
    with pytest.raises(_core.Error, match="expected 7 joint values"):
        RobotModel.default_robot().arm_fk(np.zeros(5))


def test_a_deeply_nested_urdf_is_an_error_not_a_crash(tmp_path):
    # Found by test_fuzz.py: urdfdom's TinyXML recursed once per element and
    # 100,000 nested elements overflowed the stack (SIGSEGV).
    n = 100_000
    urdf = '<robot name="r"><!-- <a> --><link name="a"/>' + "<x>" * n + "</x>" * n + "</robot>"
    path = tmp_path / "deep.urdf"
    path.write_text(urdf)
    with pytest.raises(_core.Error, match=r"deep.urdf: line 1: nested deeper than 256 XML elements"):
        RobotModel.load(str(path))
    with pytest.raises(_core.Error, match="nested deeper than 256"):
        RobotModel.from_string(urdf)
    # 250 levels of an element urdfdom ignores are still read; self-closed ones and a quoted ">" do not count.
    ok = '<robot name="r"><link name="a"/>' + '<x v="a>b"/>' * 300 + "<x>" * 250 + "</x>" * 250 + "</robot>"
    assert RobotModel.from_string(ok).link_names == ["a"]


def _chain(joints: str) -> str:
    return ('<robot name="r"><link name="a"/><link name="b"/><link name="c"/>' + joints + "</robot>")


def _joint(name, parent, child, velocity="1"):
    return (f'<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>'
            f'<limit lower="-1" upper="1" effort="1" velocity="{velocity}"/></joint>')


def test_a_link_with_two_parent_joints_is_an_error_not_a_hang():
    # a -> b -> c -> b: urdfdom kept one of the joints into b and dropped the
    # other; the loop left behind ended in std::bad_alloc.
    loop = _chain(_joint("j1", "a", "b") + _joint("j2", "b", "c") + _joint("j3", "c", "b"))
    with pytest.raises(_core.Error, match=r"link 'b' is the child of two joints \('j1' and 'j3'\)"):
        RobotModel.from_string(loop)


def test_joint_velocity_limits_zero_means_not_given_negative_is_an_error():
    zero = RobotModel.from_string(_chain(_joint("j1", "a", "b", "0") + _joint("j2", "b", "c")),
                                  tool_frame="c")
    assert list(zero.velocity_limits) == [0.0, 1.0]
    with pytest.raises(_core.Error, match=r"joint 'j1': velocity limit -1.0+ \(must be finite and >= 0"):
        RobotModel.from_string(_chain(_joint("j1", "a", "b", "-1") + _joint("j2", "b", "c")))
