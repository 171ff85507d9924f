"""Small scenes for the motion, picture and viewer tests: two shelves in two
rooms joined by a door, so the drive between them cannot be straight."""
import pathlib

import yaml

DATA = pathlib.Path(__file__).resolve().parents[2] / "data"
# The wall between the rooms: x = 1.2, from y = -2.1 to the back wall; the
# door is the floor beyond it (y < -2.1).
WALL = {"name": "wall", "shape": {"box": [0.1, 2.5, 1.0]}, "pose": {"xyz": [1.2, -0.85, 0.5]}}
SHIFT = 2.4  # the second shelf's x offset


def two_rooms_scene(tmp_path: pathlib.Path) -> pathlib.Path:
    scene = yaml.safe_load((DATA / "scenes" / "shelf.yaml").read_text())
    scene["name"] = "two-rooms"
    second_statics = []
    for part in scene["statics"]:
        p = yaml.safe_load(yaml.safe_dump(part))
        p["name"] = p["name"].replace("shelf/", "shelf2/")
        p["pose"]["xyz"][0] += SHIFT
        second_statics.append(p)
    scene["statics"] += second_statics + [WALL]
    shelf2 = yaml.safe_load(yaml.safe_dump(scene["containers"][0]))
    shelf2["id"] = "shelf2"
    for r in shelf2["regions"] + shelf2["surfaces"]:
        r["pose"]["xyz"][0] += SHIFT
    scene["containers"].append(shelf2)
    for o in list(scene["objects"])[:4]:
        p = yaml.safe_load(yaml.safe_dump(o))
        p["id"] += "b"
        p["container"] = "shelf2"
        p["pose"]["xyz"][0] += SHIFT
        scene["objects"].append(p)
    scene["floor"]["areas"] = [{"pose": {"xyz": [1.2, -1.5, 0.005]}, "size": [6, 3, 0.01]}]
    path = tmp_path / "two-rooms.yaml"
    path.write_text(yaml.safe_dump(scene, sort_keys=False))
    return path


# A wall from the floor's front edge (y = -3) to y = -1.4, across the
# straight line from the start to the second shelf's key-place, clear of
# the drives start -> shelf and shelf -> shelf2.
LOW_WALL = {"name": "low-wall", "shape": {"box": [0.1, 1.6, 1.0]}, "pose": {"xyz": [1.2, -2.2, 0.5]}}


def detour_scene(tmp_path: pathlib.Path) -> pathlib.Path:
    """Two shelves in one room, the start at (0, -2.5) and LOW_WALL on the
    straight line from it to the second shelf."""
    path = two_rooms_scene(tmp_path)
    scene = yaml.safe_load(path.read_text())
    scene["name"] = "detour"
    scene["statics"] = [s for s in scene["statics"] if s["name"] != "wall"] + [LOW_WALL]
    scene["start"] = [0, -2.5, 90]
    path = tmp_path / "detour.yaml"
    path.write_text(yaml.safe_dump(scene, sort_keys=False))
    return path
