"""The build cache is keyed on every file a build reads: the same scene
bytes in two folders whose relative meshes differ are two builds, a broken
mesh is an error (never the other folder's problem), and editing a mesh
rebuilds. Likewise for a robot file's URDF."""
import shutil
import subprocess
import sys

import pytest
import yaml

import objsearch

CLI = [sys.executable, "-m", "objsearch"]


def build(scene, *extra):
    return subprocess.run(CLI + ["build", str(scene), "-o", str(scene.with_suffix(".json")), *map(str, extra)],
                          capture_output=True, text=True)


@pytest.fixture
def mesh_scene_text(data_dir) -> str:
    """Dogar's tabletop with its first box made of the mesh cube.obj, by a
    path relative to the scene file."""
    scene = yaml.safe_load((data_dir / "scenes" / "tabletop.yaml").read_text())
    box = scene["objects"][1]
    assert "box" in box["shape"]
    box["shape"] = {"mesh": "cube.obj", "scale": box["shape"]["box"]}
    return yaml.safe_dump(scene)


def folder_with(tmp_path, name, text, cube_scale, data_dir):
    d = tmp_path / name
    d.mkdir()
    (d / "scene.yaml").write_text(text)
    cube = (data_dir / "meshes" / "cube.obj").read_text()
    if cube_scale != 1.0:  # the same cube, larger: another object
        lines = [" ".join(["v"] + [str(float(c) * cube_scale) for c in line.split()[1:]]) if line.startswith("v ")
                 else line for line in cube.splitlines()]
        cube = "\n".join(lines) + "\n"
    (d / "cube.obj").write_text(cube)
    return d / "scene.yaml"


def test_the_same_scene_bytes_in_two_folders_are_two_builds(tmp_path, data_dir, mesh_scene_text):
    a = folder_with(tmp_path, "a", mesh_scene_text, 1.0, data_dir)
    b = folder_with(tmp_path, "b", mesh_scene_text, 1.3, data_dir)
    assert a.read_bytes() == b.read_bytes()
    first = build(a)
    assert first.returncode == 0, first.stderr
    assert "built in" in first.stderr
    second = build(b)
    assert second.returncode == 0, second.stderr
    assert "built in" in second.stderr and "from the cache" not in second.stderr
    # The larger box hides more: the problems differ, as the meshes do.
    assert a.with_suffix(".json").read_bytes() != b.with_suffix(".json").read_bytes()
    # Building a again is served from the cache ...
    assert "from the cache" in build(a).stderr
    # ... until its mesh changes.
    shutil.copy(b.parent / "cube.obj", a.parent / "cube.obj")
    assert "built in" in build(a).stderr


def test_a_broken_mesh_is_an_error_not_another_folders_problem(tmp_path, data_dir, mesh_scene_text):
    good = folder_with(tmp_path, "good", mesh_scene_text, 1.0, data_dir)
    bad = folder_with(tmp_path, "bad", mesh_scene_text, 1.0, data_dir)
    (bad.parent / "cube.obj").write_text("this is not a mesh\n")
    assert build(good).returncode == 0
    r = build(bad)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "cube.obj" in r.stderr
    assert not bad.with_suffix(".json").exists()


def test_files_list_what_was_read(data_dir, tmp_path, mesh_scene_text):
    scene_path = folder_with(tmp_path, "s", mesh_scene_text, 1.0, data_dir)
    scene = objsearch.load_scene(scene_path)
    assert scene.files == [str(scene_path), str(scene_path.parent / "cube.obj")]
    robot = objsearch.RobotModel.load(data_dir / "robots" / "ur5_mobile.yaml")
    names = [f.rsplit("/", 1)[-1] for f in robot.files]
    assert "ur5_mobile.yaml" in names and "ur5_robot.urdf" in names and "ur5.srdf" in names
    assert sum(n.endswith((".stl", ".dae", ".obj")) for n in names) >= 6  # the UR5's link meshes
    assert objsearch.RobotModel.default_robot().files == []  # built in
