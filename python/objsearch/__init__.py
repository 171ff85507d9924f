"""objsearch: plan object search by manipulation and navigation.

The C++ core does the work; this package adds what is natural in Python::

    import objsearch
    problem = objsearch.load_problem("data/problems/default.json")
    plan = objsearch.plan(problem, planner="connected-components", time_limit=10)
    print(plan.expected_time, [str(s) for s in plan.steps])
"""
from __future__ import annotations

import json as _json
import os
from typing import Any, Callable, Dict, List, Optional

from . import _core
from ._core import (Error, Problem, RayScene, RobotModel, Scene, generators, load_problem, load_scene, save_problem,
                    save_scene)
from ._plan import Plan, Step

__version__: str = _core.__version__

__all__ = [
    "Error", "Problem", "Plan", "Step", "load_problem", "save_problem", "plan",
    "planners", "evaluate", "generators", "__version__",
    "Scene", "RayScene", "load_scene", "save_scene", "build_problem", "RobotModel",
]


def _problem_from_dict(data: Dict[str, Any]) -> Problem:
    """A problem from the dict form of its JSON (validated)."""
    return Problem.from_json(_json.dumps(data), "<dict>")


def _problem_to_dict(self: Problem) -> Dict[str, Any]:
    """The dict form of the problem's JSON (objsearch.problem/1)."""
    return _json.loads(self.to_json())


def _problem_meta(self: Problem) -> Dict[str, Any]:
    """The file's `meta` object (what the builder recorded), {} when absent;
    read without serialising the whole problem."""
    return _json.loads(self.extra_json).get("meta", {})


Problem.from_dict = staticmethod(_problem_from_dict)  # type: ignore[attr-defined]
Problem.to_dict = _problem_to_dict  # type: ignore[attr-defined]
Problem.meta = property(_problem_meta)  # type: ignore[attr-defined]


def planners() -> List[Dict[str, Any]]:
    """Every planner: name, description, whether it takes one key-place only,
    whether it proves optimality, and its settings with their defaults."""
    return _core.planners()


def default_planner(problem: Problem) -> str:
    """connected-components for Dogar's one-key-place problems, else
    omega2-arastar (anytime: with a time limit it returns the best plan found
    and its proven bound; it falls back to the flat search by itself when
    containers are not independent)."""
    return "connected-components" if problem.single_keyplace else "omega2-arastar"


def plan(problem: Problem, planner: Optional[str] = None, time_limit: Optional[float] = None,
         max_expansions: int = -1, memory_limit_mb: float = 0.0,
         on_improvement: Optional[Callable[[Dict[str, Any]], None]] = None, **settings: Any) -> Plan:
    """Plan with a named planner (see planners()); settings are the planner's.

    Anytime planners (omega2-arastar, flat-omega2, lin) call
    ``on_improvement(dict(time_s, cost, bound, epsilon, expanded))`` for
    every improved solution, and list them in ``Plan.improvements``.
    The GIL is released while planning and Ctrl-C stops it cleanly
    (KeyboardInterrupt). Bad input raises objsearch.Error (a ValueError).
    """
    name = planner or default_planner(problem)
    raw = _core.plan(problem, name, settings, time_limit, max_expansions, memory_limit_mb, on_improvement)
    return Plan._from_core(raw)


def evaluate(problem: Problem, plan_or_steps: Any) -> Dict[str, Any]:
    """Cost, expected time, per-step durations and per-cell reveal times of a
    plan (a Plan, or (action, id) pairs). Illegal steps raise Error."""
    steps = plan_or_steps.step_pairs() if isinstance(plan_or_steps, Plan) else list(plan_or_steps)
    return _core.evaluate(problem, steps)


class _ProgressBar:
    """One line on stderr, redrawn in place: stage, bar, percent."""

    def __init__(self, stream=None):
        import sys

        self.stream = stream or sys.stderr
        self.last = None

    def __call__(self, stage: str, fraction: float) -> None:
        pct = int(round(100 * max(0.0, min(1.0, fraction))))
        if (stage, pct) == self.last:
            return
        self.last = (stage, pct)
        filled = pct * 30 // 100
        self.stream.write(f"\r{stage:<22s} [{'#' * filled}{'.' * (30 - filled)}] {pct:3d}%")
        if stage == "done":
            self.stream.write("\n")
        self.stream.flush()


def build_problem(scene: Any, threads: int = 0, seed: int = 1, progress: Any = False, method: str = "coherent",
                  robot: Any = "scene", search_paths: Any = ()):
    """Scene (a Scene or a YAML path) -> (Problem, report dict).

    Cells, key-places, occluder sets (Embree), pick motions with their
    swept-volume accessibility and base motions (OMPL, FCL); the report has
    counts, dropped weight, seconds per stage and ``cell_centres`` (an
    (n, 3) array, problem order). ``robot``: "scene" (what the scene names),
    "default", "simple", a URDF path, or a RobotModel. Deterministic for a
    seed. ``progress=True`` draws a bar on stderr; a callable gets (stage,
    fraction). Ctrl-C stops the build (KeyboardInterrupt). ``method="plain"``
    traces one ray at a time (the benchmark's baseline); results are the same.
    """
    search_paths = [str(p) for p in search_paths]
    if isinstance(scene, str) or hasattr(scene, "__fspath__"):
        scene = load_scene(str(scene), search_paths)
    callback = _ProgressBar() if progress is True else (progress or None)
    if isinstance(robot, (str, os.PathLike)):
        return _core.build_problem(scene, threads, seed, callback, method, str(robot), None, search_paths)
    return _core.build_problem(scene, threads, seed, callback, method, "scene", robot, search_paths)
