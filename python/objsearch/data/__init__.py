"""The bundled data: scenes, robots, meshes, furniture and example problems.

An installed package (a wheel, ``pip install .``) carries them in this
folder; run from a checkout (``PYTHONPATH=python``) they are the
repository's ``data/``. Every path a function here returns exists::

    import objsearch
    scene = objsearch.load_scene(objsearch.data.scene("shelf"))
    problem = objsearch.load_problem(objsearch.data.problem("two-shelves"))
"""
from __future__ import annotations

import pathlib
from typing import Dict, List, Tuple

from .. import _core  # loaded before this module (objsearch/__init__ imports it first)

#: Kinds of example and the folder and file suffix of each.
KINDS: Dict[str, Tuple[str, str]] = {"scene": ("scenes", ".yaml"), "problem": ("problems", ".json"),
                           "robot": ("robots", ".yaml")}


def root() -> pathlib.Path:
    """The folder holding scenes/, problems/, robots/, meshes/ and furniture/."""
    here = pathlib.Path(__file__).resolve().parent
    if (here / "scenes").is_dir():
        return here
    checkout = here.parents[2] / "data"  # python/objsearch/data -> the repository's data/
    if (checkout / "scenes").is_dir():
        return checkout
    raise _core.Error(f"{here}: objsearch's bundled data is missing (reinstall the package)")


def path(relative: str) -> pathlib.Path:
    """A bundled file by its path under root(), e.g. ``"robots/objsearch_mm.urdf"``."""
    p = root() / relative
    if not p.is_file():
        raise _core.Error(f"{relative}: no such bundled file (under {root()})")
    return p


def names(kind: str) -> List[str]:
    """The bundled examples of a kind (scene, problem, robot), by name."""
    if kind not in KINDS:
        raise _core.Error(f"kind: must be one of {', '.join(KINDS)}, not {kind!r}")
    folder, suffix = KINDS[kind]
    return sorted(p.name[: -len(suffix)] for p in (root() / folder).glob("*" + suffix))


def _example(kind: str, name: str) -> pathlib.Path:
    folder, suffix = KINDS[kind]
    p = root() / folder / (name + suffix)
    if not p.is_file():
        raise _core.Error(f"{name}: no bundled {kind} of that name (there are: {', '.join(names(kind))})")
    return p


def scene(name: str) -> pathlib.Path:
    """A bundled scene file by name, e.g. ``"home-pomaria2"`` or ``"shelf"``."""
    return _example("scene", name)


def problem(name: str) -> pathlib.Path:
    """A bundled problem file by name, e.g. ``"two-shelves"``."""
    return _example("problem", name)


def robot(name: str) -> pathlib.Path:
    """A bundled robot file by name, e.g. ``"ur5_mobile"``."""
    return _example("robot", name)
