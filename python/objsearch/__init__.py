"""objsearch: plan object search by manipulation and navigation.

The C++ core does the work; this package adds what is natural in Python::

    import objsearch
    problem = objsearch.load_problem("data/problems/default.json")
    plan = objsearch.plan(problem, planner="connected-components", time_limit=10)
    print(plan.expected_time, [str(s) for s in plan.steps])
"""
# No `from __future__ import annotations`: it is an import too, and the
# first statement must be the one that takes Ctrl-C over.
from . import _quiet_start  # first: Ctrl-C while the rest loads

try:
    import os
    import warnings
    from typing import Any, Callable, List, Optional, Sequence, Tuple, Union

    from . import _core
    from ._core import (Action, BaseOptions, BuildOptions, BuildReport, CellOptions, Error, Improvement,
                        KeyplaceOptions, OcclusionOptions, ParameterInfo, PickOptions, PlacementOptions, Plan,
                        PlannerInfo, PlanStats, HiddenWorld, Problem, ProblemBuilder, RayScene, RobotModel, Scene, SearchSession, SimpleManipulatorOptions,
                        Status, Step,
                        Stopped, StopReason, SweptOptions, evaluate, generators, load_plan, load_problem, load_scene,
                        read_srdf, save_problem, save_scene)
    from . import data
    from ._paths import robot_data_paths, with_robot_data
    from ._progress import ProgressBar
    from .session import Search, simulate
finally:
    if not _quiet_start.command_line():  # the command line's main() calls it, once its modules are in
        _quiet_start.finish()


__version__: str = _core.__version__

__all__ = [
    "Error", "Stopped", "Problem", "Plan", "Step", "Status", "StopReason", "Improvement", "PlanStats",
    "PlannerInfo", "ParameterInfo", "load_problem", "save_problem", "load_plan", "plan", "planners",
    "default_planner", "evaluate", "generators", "__version__", "Scene", "RayScene", "load_scene", "save_scene",
    "build_problem", "BuildOptions", "BuildReport", "CellOptions", "KeyplaceOptions", "OcclusionOptions",
    "PickOptions", "SweptOptions", "BaseOptions", "SimpleManipulatorOptions", "PlacementOptions", "RobotModel", "ProgressBar",
    "robot_data_paths", "read_srdf", "LossWarning", "data", "Search", "SearchSession", "Action", "simulate",
    "HiddenWorld", "ProblemBuilder",
]

PathLike = Union[str, os.PathLike[str]]  # what the bindings accept as a file name (bindings/paths.hpp)

_load_robot = RobotModel.load


def _load_robot_with_data(path: PathLike, base_link: str = "", tool_frame: str = "", camera_link: str = "",
                          search_paths: Sequence[PathLike] = (), load_meshes: bool = True, srdf: PathLike = "",
                          group: str = "", rest_state: str = "", hull_vertices: int = 0) -> RobotModel:
    # The binding's own parameters, so that the stub's keyword names work here too.
    return _load_robot(path, base_link, tool_frame, camera_link, with_robot_data(search_paths), load_meshes, srdf,
                       group, rest_state, hull_vertices)


_load_robot_with_data.__doc__ = (_load_robot.__doc__ or "") + (
    "\n\nFrom Python, search_paths are followed by robot_data_paths() (example-robot-data's install prefix).")
# The package's RobotModel.load also finds pip-installed robot descriptions.
RobotModel.load = staticmethod(_load_robot_with_data)  # type: ignore[method-assign]


def planners() -> List[PlannerInfo]:
    """Every planner: name, description, whether it takes one key-place only,
    whether it proves optimality, and its typed parameters with defaults."""
    return _core.planners()


def default_planner(problem: Problem) -> str:
    """connected-components for Dogar's one-key-place problems, else
    omega2-arastar (anytime: with a time limit it returns the best plan found
    and its proven bound; it falls back to the flat search by itself on what
    its hierarchy cannot express, docs/omega2.md)."""
    return "connected-components" if problem.single_keyplace else "omega2-arastar"


def plan(problem: Problem, planner: Optional[str] = None, *, time_limit: Optional[float] = None,
         max_expansions: int = -1, memory_limit_mb: float = 0.0, seed: int = 1, threads: int = 0,
         on_improvement: Optional[Callable[[Improvement], None]] = None, **settings: Any) -> Plan:
    """Plan with a named planner (see planners()); ``settings`` are the
    planner's parameters (numbers, booleans, or names for choices).

    ``seed`` seeds the randomised planners (random). ``threads``: the cores
    a planner may use (0: every core; Omega^2 builds its tables and runs
    omega2-astar's A* on two, docs/omega2.md "Two threads"). Anytime planners
    (omega2-arastar, flat-omega2, lin) call ``on_improvement(Improvement)``
    for every improved solution and list them in ``Plan.improvements``. The
    GIL is released while planning and Ctrl-C stops it cleanly
    (KeyboardInterrupt). Bad input raises objsearch.Error (a ValueError).
    """
    name = default_planner(problem) if planner is None else planner  # '' is a bad name, not the default
    return _core.plan(problem, name, settings=settings, time_limit=time_limit, max_expansions=max_expansions,
                      memory_limit_mb=memory_limit_mb, seed=seed, threads=threads,
                      on_improvement=on_improvement)


def build_problem(scene: Union[Scene, PathLike], *, options: Optional[BuildOptions] = None,
                  robot: Union[str, PathLike, RobotModel] = "scene", seed: int = 1, threads: int = 0,
                  progress: Union[bool, Callable[[str, int, int], None], None] = False, method: str = "coherent",
                  search_paths: Sequence[PathLike] = ()) -> Tuple[Problem, BuildReport]:
    """Scene (a Scene or a YAML path) -> (Problem, BuildReport).

    Cells, key-places, occluder sets (Embree), pick motions with their
    swept-volume accessibility and base motions (OMPL, FCL). ``robot``:
    "scene" (what the scene names), "default", "simple", a URDF path, or a
    RobotModel. Deterministic for a seed whatever ``threads``.
    ``progress=True`` draws a tqdm bar on stderr (on a terminal; else one
    line when the build ends); a callable gets (stage, done, total). Ctrl-C stops the build (KeyboardInterrupt). ``method="plain"``
    traces one ray at a time (the benchmark's baseline); results are the
    same. ``options`` holds every stage's parameters (BuildOptions).
    ``search_paths`` resolve package:// URIs (then robot_data_paths():
    example-robot-data's robots are found without them). When more than
    25% of the prior cannot be found, or no object can be picked, a
    LossWarning names the main reason (report.loss_summary() says it always).
    """
    search_paths = with_robot_data(search_paths)
    if not isinstance(scene, Scene):
        scene = load_scene(scene, search_paths)
    callback = ProgressBar() if progress is True else (progress or None)
    problem, report = _core.build_problem(scene, options=options, robot=robot, seed=seed, threads=threads,
                                          progress=callback, search_paths=search_paths, method=method)
    warning = report.loss_warning()
    if warning:
        warnings.warn(f"{scene.name}: {warning}", LossWarning, stacklevel=2)
    return problem, report


class LossWarning(UserWarning):
    """A build whose problem misses much of the prior (BuildReport.loss_warning)."""
