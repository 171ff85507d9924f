"""Scene -> problem with a disk cache, so that planning a scene again (another
planner, another time limit) does not rebuild it.

The cache key is the SHA-256 of everything the build reads: the objsearch
version and the compiled extension's bytes (a rebuilt library with the same
version number is another builder), every file the scene and the robot were
read from (``Scene.files``, ``RobotModel.files``: the scene, its URDFs and
meshes, the robot file, URDFs, SRDF and meshes), each by its resolved path
and its bytes, the robot choice, the seed, the build settings and the
entry format (ENTRY_FORMAT: what an entry's files hold). So two
identical scene files in different folders (whose relative meshes resolve
differently) are two entries, and editing a mesh or a URDF rebuilds.
Entries are written atomically (a temporary file, then rename), so an
interrupted build leaves nothing half-written.
"""
from __future__ import annotations

import functools
import hashlib
import json
import os
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from . import _core


def cache_dir() -> Path:
    """$OBJSEARCH_CACHE_DIR, else $XDG_CACHE_HOME/objsearch, else ~/.cache/objsearch."""
    if os.environ.get("OBJSEARCH_CACHE_DIR"):
        return Path(os.environ["OBJSEARCH_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "objsearch"


@functools.lru_cache(maxsize=1)
def _library_digest() -> str:
    """SHA-256 of the extension module: the code that builds problems."""
    return hashlib.sha256(Path(_core.__file__).read_bytes()).hexdigest()


def cache_key(files: List[str], robot: str, seed: int, settings: Dict[str, Any]) -> str:
    h = hashlib.sha256()
    h.update(f"objsearch {_core.__version__} {_library_digest()} entry {ENTRY_FORMAT}\n".encode())
    for f in files:
        data = Path(f).read_bytes()
        h.update(f"{os.path.abspath(f)} {len(data)}\n".encode())
        h.update(data)
    h.update(f"\nrobot={robot}\nseed={seed}\n".encode())
    h.update(json.dumps(settings, sort_keys=True).encode())
    return h.hexdigest()


def _atomic_write(path: Path, data: bytes) -> None:
    from ._files import atomic_write

    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, data)


ARRAYS = ("cell_centres", "cell_occluded", "keyplace_positions",
          # the motions (BuildReport.base_path, pick_motions), packed as rows and offsets
          "base_path_points", "base_path_offsets", "pick_approach_points", "pick_approach_offsets",
          "pick_retreat_points", "pick_retreat_offsets", "pick_rows", "pick_object_in_tool")
# The entries' layout: a new one (here: the report's motions) makes new keys,
# so an older entry is never read as this one.
ENTRY_FORMAT = 2


def _load_entry(problem_file: Path, report_file: Path) -> Tuple[Any, Any]:
    problem = _core.load_problem(problem_file)
    with np.load(report_file, allow_pickle=False) as z:
        data = json.loads(str(z["report"]))
        for name in ARRAYS:
            data[name] = z[name]
    return problem, _core.BuildReport.from_dict(data)


def _save_entry(problem_file: Path, report_file: Path, problem: Any, report: Any) -> None:
    import io

    data = report.to_dict()
    plain = {k: v for k, v in data.items() if k not in ARRAYS}
    buf = io.BytesIO()
    arrays: Dict[str, Any] = {name: np.asarray(data[name]) for name in ARRAYS}
    np.savez(buf, report=np.array(json.dumps(plain)), **arrays)
    _atomic_write(report_file, buf.getvalue())
    _core.save_problem(problem, problem_file, cells="runs")  # the compact form: 1 MB, not 120


def build_cached(scene_path: str, robot: str = "scene", seed: int = 1, threads: int = 0, progress: Any = None,
                 search_paths: Optional[List[str]] = None, cache: bool = True,
                 robot_options: Optional[Dict[str, Any]] = None,
                 placement: str = "surfaces") -> Tuple[Any, Any, bool]:
    """(problem, BuildReport, from_cache). The report of a cached build is
    the one saved with it (its seconds are those of the original build).
    ``robot_options`` (srdf, group, base_link, tool_frame, camera_link, hull_vertices) load
    a URDF ``robot`` through RobotModel.load with them. ``placement`` is
    PlacementOptions.strategy."""
    from ._paths import with_robot_data

    search_paths = with_robot_data(search_paths or [])
    robot_options = dict(robot_options or {})
    # Reading the scene and the robot is cheap next to a build, and names
    # every file the build depends on.
    scene = _core.load_scene(scene_path, search_paths)
    model: Optional[_core.RobotModel]
    if robot_options:
        model = _core.RobotModel.load(robot, search_paths=search_paths, **robot_options)
    else:
        model = _core.robot_named(robot, scene, search_paths)
    files = list(scene.files) + (list(model.files) if model is not None else [])
    settings: Dict[str, Any] = {"search_paths": search_paths, "robot_options": robot_options}
    if placement != "surfaces":  # the default's key stays what it was: caches made before stay valid
        settings["placement"] = placement
    options = _core.BuildOptions()
    options.placement.strategy = placement
    key = cache_key(files, robot, seed, settings)
    entry = cache_dir() / "problems" / key
    problem_file, report_file = entry.with_suffix(".json"), entry.with_suffix(".report.npz")
    if cache and problem_file.is_file() and report_file.is_file():
        try:
            problem, report = _load_entry(problem_file, report_file)
            return problem, report, True
        except (OSError, ValueError, KeyError, RuntimeError):
            pass  # a damaged entry is rebuilt and overwritten
    problem, report = _core.build_problem(scene, options=options, robot=model if model is not None else "simple",
                                          seed=seed, threads=threads, progress=progress, search_paths=search_paths)
    if cache:
        _save_entry(problem_file, report_file, problem, report)
    return problem, report, False
