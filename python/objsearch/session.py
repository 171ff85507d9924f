"""Search sessions and the problem-level simulator (docs/execution.md).

A session executes a plan step by step from outside: ``next_step()`` says
what to do, ``observe(...)`` says what happened, and the session plans the
residual problem again when an observation departs from what its plan
assumed::

    search = objsearch.Search(problem, planner="exact")
    while not search.finished:
        action = search.next_step()
        if action.kind == "done":
            break
        ...  # drive or pick on the robot
        search.observe(target_found=False)
"""
from __future__ import annotations

import json
import math
import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._core import Action, BuildReport, Plan, Problem, ProblemBuilder, Scene, SearchSession

PathLike = Union[str, "os.PathLike[str]"]


def _problem_and_report(source: Union[Problem, Scene, PathLike], report: Optional[BuildReport], robot: str,
                        seed: int, threads: int) -> Tuple[Problem, Optional[BuildReport]]:
    """A Problem as given, a problem file (.json, .json.gz) loaded, or a scene
    (a Scene or a .yaml file) built with ``robot`` (then its report too)."""
    import objsearch

    if isinstance(source, Problem):
        return source, report
    if isinstance(source, Scene) or str(os.fspath(source)).endswith((".yaml", ".yml")):
        if report is not None:
            raise objsearch.Error("Search: give a report only with a Problem (a scene is built here, with its own)")
        return objsearch.build_problem(source, robot=robot, seed=seed, threads=threads)
    return objsearch.load_problem(source), report


class Search:
    """A search session (docs/execution.md) on a Problem, a problem file, or
    a scene (a Scene or its YAML file, built with ``robot`` through
    objsearch.build_problem; its BuildReport's motions then come with every
    action). ``planner`` is any registered planner (default: as
    objsearch.default_planner); ``time_limit`` (s) bounds each planning call;
    ``settings`` are the planner's parameters. ``replan=False`` keeps
    executing the first plan (a failed pick is tried again): the baseline
    replanning is compared with. ``initial_plan`` starts from a plan of the
    problem instead of planning it. ``placement`` (a scene only) is the
    placement strategy of its build (BuildOptions.placement.strategy):
    with "explored" and the scene's placement surfaces, each pick's place is
    chosen when it is handed out, in space already explored (never slower
    than its surface place, which the plan's times are; docs/execution.md,
    "Re-use of explored space").

    The session is in ``session`` (objsearch's C++ SearchSession); the
    methods here are its own, by name."""

    def __init__(self, problem: Union[Problem, Scene, PathLike], *, planner: Optional[str] = None,
                 time_limit: Optional[float] = None, report: Optional[BuildReport] = None, robot: str = "scene",
                 seed: int = 1, threads: int = 0, replan: bool = True, initial_plan: Optional[Plan] = None,
                 max_expansions: int = -1, placement: str = "surfaces", **settings: Any) -> None:
        self._scene_of(problem, robot, seed, threads, placement)
        r: Optional[BuildReport]
        if placement != "surfaces":
            if self._scene is None:
                raise _core.Error(f"Search: placement {placement!r} applies to a scene (a problem's places are "
                                  "built in)")
            if report is not None:
                raise _core.Error("Search: give a report only with a Problem (a scene is built here, with its own)")
            p, r = self._builder_for("placement").problem()
        else:
            p, r = _problem_and_report(problem, report, robot, seed, threads)
        self.problem: Problem = p
        self.report: Optional[BuildReport] = r
        self.session: SearchSession = SearchSession(
            p, planner=planner or "", settings=settings, time_limit=time_limit, max_expansions=max_expansions,
            seed=seed, replan=replan, report=r, initial_plan=initial_plan)
        self._place_when_picking()

    def _scene_of(self, source: Any, robot: str, seed: int, threads: int, placement: str = "surfaces") -> None:
        """Keeps the scene a session was made from, for reveal()."""
        self._scene: Optional[Scene] = _scene_source(source)
        self._build_args: Tuple[str, int, int] = (robot, seed, threads)
        self._placement = placement
        self._builder: Optional[ProblemBuilder] = None

    def _chooses_places(self) -> bool:
        """Strategy explored beside placement surfaces: each pick's place is
        chosen when it is handed out (docs/execution.md, "Re-use of explored
        space")."""
        return self._placement == "explored" and self._scene is not None and bool(self._scene.placement_surface_ids)

    def _place_when_picking(self) -> None:
        if self._chooses_places():
            self.session.use_explored_placement(self._builder_for("placement"))

    @classmethod
    def load(cls, problem: Union[Problem, Scene, PathLike], path: PathLike, report: Optional[BuildReport] = None,
             *, robot: str = "scene", seed: int = 1, threads: int = 0, placement: str = "surfaces") -> "Search":
        """A session saved with save(), for the same problem (and, for its
        motions, the same build's report). Given the scene instead (a Scene
        or its YAML file, built with ``robot`` and ``seed`` as when the
        session was made), the problem is rebuilt with the objects the file
        says were revealed and corrected (see reveal(), moved(),
        missing()), so a session saved after them loads."""
        self = cls.__new__(cls)
        if isinstance(problem, Problem):
            if placement != "surfaces":
                raise _core.Error("Search.load: placement applies to a scene (a problem's places are built in)")
            self._scene_of(problem, robot, seed, threads)
            self.problem, self.report = problem, report
        else:
            if report is not None:
                raise _core.Error("Search.load: give a report only with a Problem (a scene is built here, with its own)")
            self._scene_of(problem, robot, seed, threads, placement)
            revealed = SearchSession.saved_revealed_objects(path)
            corrected = SearchSession.saved_corrected_objects(path)
            builder = self._builder_for()
            if revealed:
                builder.set_revealed(revealed)
            if corrected:
                builder.set_corrections(corrected)
            self.problem, self.report = builder.problem()
        self.session = SearchSession.load(self.problem, path, self.report)
        self._place_when_picking()
        return self

    def _no_chosen_places(self, what: str) -> None:
        """A rebuild lays the surface places out again (the bounds the chosen
        places keep free): not with places chosen when picking."""
        if self._chooses_places():
            raise _core.Error(f"Search.{what}: not with placement 'explored' beside placement surfaces: a rebuild "
                              "lays the surface places out again, where objects already put down may stand "
                              "(docs/execution.md, \"What is not built yet\")")

    def _builder_for(self, what: str = "reveal") -> ProblemBuilder:
        if self._scene is None:
            raise _core.Error(f"Search.{what}: the session was made from a problem, not a scene: build the problem "
                              "again with the objects (objsearch.ProblemBuilder.set_revealed, set_corrections) and "
                              "call update_problem")
        if self._builder is None:
            robot, seed, threads = self._build_args
            self._builder = _scene_builder(self._scene, robot, seed, threads, self._placement)
        return self._builder

    def reveal(self, objects: Sequence[Dict[str, Any]]) -> None:
        """Objects the robot's camera found where the problem had none
        (Dogar et al. Sec. 9), after observe() of the step that showed them:
        the scene format's object entries with the poses seen, e.g.
        ``{"id": "can", "shape": {"box": [0.04, 0.04, 0.08]}, "pose": {"xyz":
        [x, y, z]}, "container": "shelf"}`` (each must fit in the target and
        stand over a static part). The scene is rebuilt with every object
        revealed so far (objsearch.ProblemBuilder: only what reads the
        objects), the session takes the new problem (update_problem: the
        state carries over, next_step() plans again), and the objects go in
        the saved state, so Search.load(scene, path) rebuilds the same
        problem. Only for a session made from a scene."""
        self._no_chosen_places("reveal")
        everything = list(self.revealed) + [dict(o) for o in objects]
        builder = self._builder_for()
        builder.set_revealed(everything)
        problem, report = builder.problem()
        self.update_problem(problem, report)
        self.session.revealed_objects = json.dumps(everything)

    @property
    def revealed(self) -> List[Dict[str, Any]]:
        """The objects reveal() was given so far, in order (kept in the saved state)."""
        text = self.session.revealed_objects
        return json.loads(text) if text else []

    def moved(self, objects: Sequence[Dict[str, Any]], *, during_search: bool = False) -> None:
        """Known objects (the scene's, or revealed ones) the robot's camera
        found elsewhere than the problem had them, after observe() of the
        step that showed them:
        ``{"id": ..., "pose": {"xyz": [x, y, z], "quat": [w, x, y, z]}}``
        (the scene format's pose; a quaternion must be unit), optionally
        with ``"container"``. The scene is rebuilt with every correction so
        far (objsearch.ProblemBuilder.set_corrections: only what reads the
        objects), the session takes the new problem (update_problem: the
        state carries over by id, the cells seen are replayed, next_step()
        plans again), and the corrections go in the saved state. An object
        the search has picked, one not in the scene, a pose inside a static
        part or another object: an error naming it, nothing changed. Only
        for a session made from a scene (docs/execution.md, "Moved and
        missing objects").

        ``during_search=False`` reads it as the map wrong from the start
        (every past state replayed with the objects where they are now);
        ``True``: they may have moved at any moment (someone moved them),
        so a cell whose views they change counts as seen only if it is in
        view now (sound whenever they moved; cells the replay would count
        seen are searched again)."""
        self._correct([dict(o) for o in objects], "moved", during_search)

    def missing(self, ids: Sequence[str], *, during_search: bool = False) -> None:
        """Known objects that are not there at all (the camera sees where
        they should stand, or a pick found nothing), after observe(): they
        leave the problem (nothing to pick, nothing hidden behind them), as
        moved() does otherwise (``during_search`` as there)."""
        if isinstance(ids, str):
            raise _core.Error("Search.missing: give a list of object ids, not one string")
        self._correct([{"id": str(i), "missing": True} for i in ids], "missing", during_search)

    def _correct(self, entries: List[Dict[str, Any]], what: str, during_search: bool) -> None:
        self._no_chosen_places(what)
        builder = self._builder_for(what)
        _core.apply_corrections(self.session, builder, json.dumps(entries), moved_during_search=during_search)
        self.problem, self.report = builder.problem()

    @property
    def corrected(self) -> List[Dict[str, Any]]:
        """The corrections moved() and missing() were given so far, one per
        object (the latest), in the order first given (kept in the saved state)."""
        text = self.session.corrected_objects
        return json.loads(text) if text else []

    def next_step(self) -> Action:
        """The next action, planning again first when an observation asked
        for it; polled twice without observe(), the same action."""
        return self.session.next_step()

    def observe(self, *, target_found: bool = False, pick_failed: bool = False,
                duration: Optional[float] = None, placed_pose: Optional[Sequence[float]] = None) -> None:
        """What happened in the step next_step() returned: was the target
        seen, did a pick fail (the object is still there), how long it took
        (None: the problem's time), and where a pick's object was really put
        down ([x, y, z, qw, qx, qy, qz]; None: the action's placement_pose)."""
        self.session.observe(target_found=target_found, pick_failed=pick_failed, duration=duration,
                             placed_pose=None if placed_pose is None else [float(v) for v in placed_pose])

    def update_problem(self, updated: Problem, report: Optional[BuildReport] = None) -> None:
        """The world as now known (Dogar et al. Sec. 9: an object revealed;
        the problem rebuilt with it, e.g. HiddenWorld.known): the state
        carries over by id, the cells seen are replayed, and the next
        next_step() plans again."""
        self.session.update_problem(updated, report)
        self.problem = updated
        self.report = report

    def save(self, path: PathLike) -> None:
        """Writes the state (objsearch.session/1 JSON) atomically."""
        self.session.save(path)

    def residual_problem(self) -> Problem:
        """The problem left: objects not removed, cells not seen, starting
        where the robot stands (what a replan plans)."""
        return self.session.residual_problem()

    @property
    def finished(self) -> bool:
        """The target was found, or every cell was seen."""
        return self.session.finished

    @property
    def found(self) -> bool:
        """The target was found."""
        return self.session.found

    @property
    def keyplace(self) -> str:
        """The key-place the robot stands at."""
        return self.session.keyplace

    @property
    def removed(self) -> List[str]:
        """The objects removed, in problem order."""
        return self.session.removed

    @property
    def elapsed(self) -> float:
        """Seconds of the steps done."""
        return self.session.elapsed

    @property
    def replans(self) -> int:
        """Plans made after the first."""
        return self.session.replans

    @property
    def history(self) -> List[Dict[str, Any]]:
        """The steps done: action, target, duration, pick_failed, target_found, cells_seen."""
        return self.session.history

    def __repr__(self) -> str:
        state = "found" if self.found else "finished" if self.finished else "searching"
        return (f"<Search '{self.problem.name}' {state} at {self.keyplace}: {len(self.history)} steps, "
                f"{self.elapsed:.3f} s, {self.replans} replans>")


def simulate(problem: Union[Problem, Scene, PathLike], *, samples: int = 1000, planner: Optional[str] = None,
             time_limit: Optional[float] = None, seed: int = 1, pick_failure: float = 0.0, replan: bool = True,
             robot: str = "scene", threads: int = 0,
             world: Union[None, PathLike, Sequence[Dict[str, Any]]] = None, placement: str = "surfaces",
             **settings: Any) -> Dict[str, Any]:
    """Simulated searches at the problem level (docs/execution.md): plans
    once, hides the target ``samples`` times in a cell drawn from the prior
    (the draws of objsearch.bench.simulate_execution for ``seed``), runs a
    session for each with perfect perception from the problem's views and
    picks that fail with probability ``pick_failure``, and sums up: the
    mean time to find with its 95% confidence interval, the plan's expected
    time, the replans and the planning time. ``time_to_find`` holds every
    run's time.

    ``world`` (a scene only): where the world differs from the scene, the
    robot's map: corrections as ``Search.moved`` and ``Search.missing``
    take them (``{"id", "pose", "container"?}``, ``{"id", "missing":
    True}``), a list or a YAML/JSON file of one. The target hides in the
    world; the camera reports an object where the world has it once in
    view, and its mapped place empty once that is (a pick of it finds
    nothing), and the session plans again (docs/execution.md, "The
    simulator").

    ``placement`` (a scene only): the build's placement strategy. With
    "explored" and the scene's placement surfaces, each pick's place is
    chosen in explored space when picking (Search's ``placement``):
    ``expected_time`` is then the plan's with those places (exact) and
    ``planned_expected_time`` the plan's own, with the surfaces' times."""
    from . import bench

    if not (isinstance(samples, int) and samples >= 2):
        raise _core.Error(f"simulate: samples must be a whole number >= 2, not {samples!r}")
    scene = _simulator_scene(problem, world is not None)
    if scene is not None:
        if placement != "surfaces":
            raise _core.Error(f"simulate: placement {placement!r}: a scene with hidden objects (or a world) is "
                              "built by the simulator with the default placement (surfaces) only")
        return _simulate_hidden(scene, samples=samples, planner=planner, time_limit=time_limit, seed=seed,
                                pick_failure=pick_failure, replan=replan, robot=robot, threads=threads,
                                world=world, **settings)
    if world is not None:
        raise _core.Error("simulate: world needs a scene (the map to correct), not a problem")
    builder: Optional[ProblemBuilder] = None
    if placement != "surfaces":
        source = _scene_source(problem)
        if source is None:
            raise _core.Error(f"simulate: placement {placement!r} applies to a scene (a problem's places are "
                              "built in)")
        builder = _scene_builder(source, robot, seed, threads, placement)
        p, _ = builder.problem()
        if not source.placement_surface_ids:
            builder = None  # put back where it was: the problem's times are the true ones
    else:
        p, _ = _problem_and_report(problem, None, robot, seed, threads)
    import objsearch

    plan = objsearch.plan(p, planner, time_limit=time_limit, seed=seed, **settings)
    if not plan.steps:
        raise _core.Error(f"simulate: {plan.planner} found no plan for '{p.name}' ({plan.status}: {plan.message})")
    cells = bench.draw_cells(p.cell_weights, samples, seed)
    runs = _core.simulate_searches(plan, [int(c) for c in cells], planner=plan.planner, settings=settings,
                                   time_limit=time_limit, seed=seed, replan=replan, pick_failure=pick_failure,
                                   explored=builder)
    t = np.asarray(runs["time_to_find"], dtype=float)
    mean, sd = float(t.mean()), float(t.std(ddof=1))
    half = 1.959963984540054 * sd / math.sqrt(samples)
    replans = np.asarray(runs["replans"])
    planning = np.asarray(runs["planning_time_s"], dtype=float)
    return {
        "problem": p.name, "planner": plan.planner, "samples": samples, "seed": seed, "pick_failure": pick_failure,
        "replan": replan, "placement": placement, "places_chosen": builder is not None,
        "expected_time": float(runs["expected_time"]),
        "planned_expected_time": plan.expected_time, "mean": mean, "sd": sd,
        "ci95": (mean - half, mean + half),
        "found": int(np.count_nonzero(runs["found"])), "steps_mean": float(np.mean(runs["steps"])),
        "pick_failures": int(np.sum(runs["pick_failures"])), "replans": int(replans.sum()),
        "planning_time_s": plan.stats.planning_time_s,
        "replan_time_s": float(planning.sum() / replans.sum()) if replans.sum() else 0.0,
        "target_cells": cells, "time_to_find": t,
    }


def _scene_source(source: Any) -> Optional[Scene]:
    """The Scene ``source`` is or names (a .yaml file), else None."""
    if isinstance(source, Scene):
        return source
    if not isinstance(source, Problem) and str(os.fspath(source)).endswith((".yaml", ".yml")):
        import objsearch

        return objsearch.load_scene(source)
    return None


def _scene_builder(scene: Scene, robot: str, seed: int, threads: int, placement: str) -> ProblemBuilder:
    """The scene's ProblemBuilder with the placement strategy (its first
    problem() is build_problem's with those options)."""
    options = _core.BuildOptions()
    options.placement.strategy = placement
    return ProblemBuilder(scene, options=options, robot=robot, seed=seed, threads=threads)


def _simulator_scene(source: Union[Problem, Scene, PathLike], with_world: bool = False) -> Optional[Scene]:
    """The scene ``source`` names when it has hidden objects or the world
    differs from it (else None)."""
    scene = _scene_source(source)
    return scene if scene is not None and (scene.hidden_object_ids or with_world) else None


def _world_text(world: Union[PathLike, Sequence[Dict[str, Any]]]) -> Tuple[str, str]:
    """The world's corrections as text for HiddenWorld, and where they came from."""
    if isinstance(world, (str, os.PathLike)):
        path = os.fspath(world)
        try:
            with open(path, encoding="utf-8") as f:
                return f.read(), path
        except OSError as e:
            raise _core.Error(f"simulate: world file {path}: {e.strerror}") from None
    return json.dumps([dict(c) for c in world]), "world"


def _summary(times: np.ndarray, samples: int) -> Dict[str, Any]:
    mean, sd = float(times.mean()), float(times.std(ddof=1))
    half = 1.959963984540054 * sd / math.sqrt(samples)
    return {"mean": mean, "sd": sd, "ci95": (mean - half, mean + half)}


def _simulate_hidden(scene: Scene, *, samples: int, planner: Optional[str], time_limit: Optional[float], seed: int,
                     pick_failure: float, replan: bool, robot: str, threads: int,
                     world: Union[None, PathLike, Sequence[Dict[str, Any]]], **settings: Any) -> Dict[str, Any]:
    """simulate() for a scene with hidden objects (Dogar et al. Sec. 9) or a
    world that differs from it: the target drawn from the prior of the
    world with every object, perfect perception from it (docs/execution.md,
    "Hidden objects", "The simulator")."""
    from . import bench
    import objsearch

    text, source = _world_text(world) if world is not None else ("", "world")
    hidden_world = _core.HiddenWorld(scene, robot=robot, seed=seed, threads=threads, world=text, world_source=source)
    start = hidden_world.start_problem()
    plan = objsearch.plan(start, planner, time_limit=time_limit, seed=seed, **settings)
    if not plan.steps:
        raise _core.Error(f"simulate: {plan.planner} found no plan for '{start.name}' ({plan.status}: {plan.message})")
    truth = hidden_world.truth
    cells = bench.draw_cells(truth.cell_weights, samples, seed)
    runs = _core.simulate_hidden_searches(hidden_world, plan, [int(c) for c in cells], planner=plan.planner,
                                          settings=settings, time_limit=time_limit, seed=seed, replan=replan,
                                          pick_failure=pick_failure)
    t = np.asarray(runs["time_to_find"], dtype=float)
    # A run that ends without the target has no time to find: averaging its
    # elapsed time would understate the mean (perception marked a cell seen
    # that an object not yet revealed still hides).
    missed = [int(c) for c, f in zip(cells, runs["found"]) if not f]
    if missed:
        raise _core.Error(f"simulate: {len(missed)} of {samples} searches of '{start.name}' ended without the "
                          f"target (target cells {missed[:5]}{'...' if len(missed) > 5 else ''}): a cell was "
                          "counted as seen while an object not yet revealed or corrected still hides it")
    replans = np.asarray(runs["replans"])
    planning = np.asarray(runs["planning_time_s"], dtype=float)
    out = {
        "problem": start.name, "planner": plan.planner, "samples": samples, "seed": seed,
        "pick_failure": pick_failure, "replan": replan, "expected_time": plan.expected_time,
        **_summary(t, samples),
        "found": int(np.count_nonzero(runs["found"])), "steps_mean": float(np.mean(runs["steps"])),
        "pick_failures": int(np.sum(runs["pick_failures"])), "replans": int(replans.sum()),
        "planning_time_s": plan.stats.planning_time_s,
        "replan_time_s": float(planning.sum() / replans.sum()) if replans.sum() else 0.0,
        "hidden": list(hidden_world.hidden_ids),
        "reveals": int(sum(len(e["objects"]) > 0 for r in runs["reveals"] for e in r)),
        "world": list(hidden_world.world_ids), "world_at_start": hidden_world.start_corrections(),
        "moved": int(sum(len(e["moved"]) for r in runs["reveals"] for e in r)),
        "missing": int(sum(len(e["missing"]) for r in runs["reveals"] for e in r)),
        "rebuilds": hidden_world.builds, "rebuild_time_s": hidden_world.build_seconds / max(1, hidden_world.builds),
        "first_plan": list(runs["first_plan"]), "reveal_events": runs["reveals"],
        "target_cells": cells, "time_to_find": t,
    }
    return out
