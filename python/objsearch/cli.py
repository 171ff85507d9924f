"""The objsearch command line: plan, evaluate, validate, planners.

Bad input gives one line on stderr naming the file and the problem, and exit
status 2; no traceback.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional, Tuple, Union

from ._extras import EXTRAS  # how to install each optional extra, for the one-line errors

if TYPE_CHECKING:  # the package itself is imported late: `objsearch --help` stays fast
    from ._core import BuildReport, Plan, Problem

EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130
EXIT_NO_PLAN = 1


def _seconds_since_start() -> float:
    """Wall time since objsearch's first line ran, before any of its imports:
    --time-limit counts the whole command but Python's own start (some 30
    ms). Not the process's start time in /proc: a wrapper that execs the
    command (`exec objsearch plan ...`, as scripts/setup.sh did) would have
    its own earlier work charged to the limit."""
    from . import _quiet_start

    return time.monotonic() - _quiet_start.STARTED


def _time_left(limit: Optional[float]) -> Optional[float]:
    if limit is None or math.isinf(limit):
        return None
    return max(0.0, limit - _seconds_since_start())


# Planning time of `objsearch plan` without --time-limit: an anytime planner
# then prints its best plan and proven bound rather than run for hours on a
# home it cannot prove (README, docs/architecture.md).
DEFAULT_PLAN_TIME = 60.0


def _planning_limit(limit: Optional[float]) -> Optional[float]:
    return DEFAULT_PLAN_TIME if limit is None else _time_left(limit)


def _positive_seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not value > 0:  # NaN too
        raise argparse.ArgumentTypeError(f"expected seconds above 0 (or inf for no limit), not '{text}'")
    return value


def _parse_setting(text: str) -> Tuple[str, Union[float, str]]:
    if "=" not in text:
        raise ValueError(f"--set expects NAME=VALUE, not '{text}'")
    key, value = text.split("=", 1)
    try:
        return key, float(value)
    except ValueError:
        return key, value


def _print_plan(problem: Problem, plan: Plan) -> None:
    print(f"plan for '{problem.name}' by {plan.planner}: {plan.status}")
    width = max([len(s.target) for s in plan.steps] + [4])
    for i, s in enumerate(plan.steps, 1):
        print(f"  {i:3d}. {s.action:4s} {s.target:<{width}s}  {s.duration:9.3f} s   revealed {s.revealed:.6g}")
    st = plan.stats
    if plan.steps or str(plan.status) not in ("timeout", "infeasible", "out_of_memory", "cancelled"):
        print(f"expected time to find the target: {plan.expected_time:.6g} s   (cost {plan.cost:.6g})")
    else:
        print(f"no plan found ({plan.status})")
    proof = f"proven within {plan.bound:.4g} of the optimum" if plan.bound is not None else "no bound proven"
    print(f"planning: {st.planning_time_s * 1e3:.3f} ms, {st.expanded} expansions; {proof}")
    if plan.stop_reason != "none":
        print(f"stopped by: {plan.stop_reason}")
    if plan.fallback:
        print(f"fell back to {plan.fallback}: {plan.fallback_reason}")
    if plan.improvements:
        last = plan.improvements[-1]
        print(f"anytime: {len(plan.improvements)} improvements; last at {last.time_s * 1e3:.3f} ms, "
              f"epsilon {last.epsilon:g}, proven bound {last.bound:.4g}")
    if plan.message:
        print(f"note: {plan.message}")


def _is_yaml(path: str) -> bool:
    """A scene (for `plan`) or a robot file (for --robot), rather than JSON or URDF."""
    return path.endswith((".yaml", ".yml"))


def _build_report_lines(path: str, report: BuildReport, from_cache: bool) -> List[str]:
    """What was built, what is lost (always), and a warning when much is."""
    total = sum(v for k, v in report.seconds.items() if k not in ("trace", "swept", "pick_ik", "pick_ompl"))
    how = "from the cache (--rebuild to redo)" if from_cache else f"built in {total:.1f} s"
    lines = [f"{path}: {report.cells} cells, {report.container_keyplaces} container key-places, "
             f"{report.viewpoints} viewpoints, {report.grasps} grasps; {how}",
             f"lost: {report.loss_summary()}"]
    if report.objects_unpickable:
        lines[-1] += "; cannot pick: " + ", ".join(
            f"{o} ({why})" for o, why in zip(report.objects_unpickable, report.unpickable_reasons))
    warning = report.loss_warning()
    if warning:
        lines.append(warning + " (see docs/motion.md: why an object cannot be picked)")
    return lines


ROBOT_LINK_OPTIONS = ("srdf", "group", "base_link", "tool_frame", "camera_link", "hull_vertices")


def _build(args: argparse.Namespace, scene_path: str, quiet: bool) -> Tuple[Problem, BuildReport]:
    """(problem, report) for a scene file, through the cache unless --rebuild."""
    import objsearch
    from ._build import build_cached

    progress = None if quiet else objsearch.ProgressBar()
    links = {name: getattr(args, name) for name in ROBOT_LINK_OPTIONS if getattr(args, name) is not None}
    if links and (args.robot in ("scene", "default", "simple") or _is_yaml(args.robot)):
        flags = ", ".join("--" + name.replace("_", "-") for name in links)
        raise objsearch.Error(f"{flags}: only with --robot URDF (a robot file names them itself; got --robot {args.robot})")
    problem, report, cached = build_cached(scene_path, robot=args.robot, seed=args.seed, threads=args.threads,
                                           progress=progress, search_paths=args.search_path,
                                           cache=not getattr(args, "rebuild", False), robot_options=links,
                                           placement=args.placement)
    for line in _build_report_lines(scene_path, report, cached):
        if not quiet or line.startswith("warning:"):  # a warning is printed even when quiet
            print(line, file=sys.stderr)
    return problem, report


def _cmd_build(args: argparse.Namespace) -> int:
    import objsearch

    problem, report = _build(args, args.scene, quiet=args.quiet)
    objsearch.save_problem(problem, args.output, cells=args.cells)
    print(f"wrote {args.output}: {len(problem.keyplaces)} key-places, {len(problem.object_ids)} objects, "
          f"{report.cells} cells")
    return 0


def _cmd_plan(args: argparse.Namespace) -> int:
    import objsearch

    report = None
    if _is_yaml(args.problem):
        problem, report = _build(args, args.problem, quiet=args.json)
        if _time_left(args.time_limit) == 0.0:  # the build (minutes for a home) took it all: say so, and how
            raise objsearch.Stopped(f"{args.problem}: the --time-limit of {args.time_limit:g} s passed while "
                                    f"building it ({_seconds_since_start():.1f} s; the build is cached now: run "
                                    "the command again, or build first with objsearch build)")
    else:
        try:
            problem = objsearch.load_problem(args.problem, time_limit=_time_left(args.time_limit))
        except objsearch.Stopped:  # its time limit: Ctrl-C arrives as KeyboardInterrupt
            raise objsearch.Stopped(f"{args.problem}: the --time-limit of {args.time_limit:g} s passed while "
                                    "loading and validating it") from None
    settings: Dict[str, Any] = dict(_parse_setting(s) for s in args.set)
    from ._progress import ImprovementLine

    progress = ImprovementLine()  # an anytime planner's best plan so far, on a terminal
    try:
        plan = objsearch.plan(problem, args.planner, time_limit=_planning_limit(args.time_limit), seed=args.seed,
                              memory_limit_mb=args.memory_limit or 0.0, threads=args.threads,
                              on_improvement=progress, **settings)
    except objsearch.Error as e:
        raise objsearch.Error(f"{args.problem}: {e}") from None
    finally:
        progress.close()
    if args.json:
        print(plan.to_json())
    else:
        _print_plan(problem, plan)
    if args.time_limit is None and plan.stop_reason == "time":
        print(f"note: planning stopped at the default limit of {DEFAULT_PLAN_TIME:g} s; --time-limit S for "
              "another, --time-limit inf for none", file=sys.stderr if args.json else sys.stdout)
    if args.picture:
        if report is None:
            raise objsearch.Error(f"{args.problem}: --picture needs a scene file (.yaml), not a problem file")
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            raise objsearch.Error(f"--picture needs matplotlib: {EXTRAS['picture']}") from None
        from .picture import draw_plan

        draw_plan(objsearch.load_scene(args.problem, args.search_path), problem, plan, report, args.picture)
        if not args.json:
            print(f"wrote {args.picture}")
    return 0 if plan.steps else 1


def _cmd_view(args: argparse.Namespace) -> int:
    """The scene and a plan in 3D (MeshCat): an HTML file, or a live server with --serve."""
    import objsearch
    from . import _core, view
    from ._paths import with_robot_data

    view.need_meshcat()
    problem, report = _build(args, args.scene, quiet=args.quiet)
    if args.plan:
        plan = objsearch.load_plan(problem, args.plan)
    else:
        plan = objsearch.plan(problem, args.planner, time_limit=args.time_limit, seed=args.seed)
    scene = objsearch.load_scene(args.scene, args.search_path)
    links = {name: getattr(args, name) for name in ROBOT_LINK_OPTIONS if getattr(args, name) is not None}
    search_paths = with_robot_data(args.search_path)
    robot = (objsearch.RobotModel.load(args.robot, search_paths=search_paths, **links) if links
             else _core.robot_named(args.robot, scene, search_paths))
    title = f"{problem.name}: {plan.planner}, expected time {plan.expected_time:.1f} s"
    cmds, legend = view.scene_commands(scene, problem, plan, report, robot)
    if args.serve:
        vis = view.serve(cmds)
        print(f"serving {args.scene} at {vis.url()} (Ctrl-C to stop)")
        for n, oid, _ in legend:
            print(f"  {n:3d}. pick {oid}")
        import signal
        import time

        def interrupted(*_: object) -> None:
            raise KeyboardInterrupt

        signal.signal(signal.SIGTERM, interrupted)  # `kill` too ends the MeshCat server it started
        try:
            while True:
                time.sleep(1.0)
        finally:
            view.stop(vis)
    view.write_html(args.output, cmds, legend, title)
    print(f"wrote {args.output}: {len(legend)} picks, {len(plan.steps) - len(legend)} drives")
    return 0


def _cmd_simulate(args: argparse.Namespace) -> int:
    """Simulated searches with a session (docs/execution.md)."""
    import objsearch

    problem: Any
    if args.world and not _is_yaml(args.problem):
        raise objsearch.Error(f"{args.problem}: --world needs a scene (.yaml), the map the world differs from")
    if _is_yaml(args.problem) and (args.world or objsearch.load_scene(args.problem).hidden_object_ids):
        if args.placement != "surfaces":
            raise objsearch.Error(f"{args.problem}: --placement {args.placement}: a scene with hidden objects (or "
                                  "--world) is built by the simulator with the default placement (surfaces) only")
        problem = args.problem  # built, and rebuilt as objects are revealed, by the simulator
    elif _is_yaml(args.problem) and args.placement != "surfaces":
        problem = args.problem  # built by the simulator, whose sessions choose places (docs/execution.md)
    elif _is_yaml(args.problem):
        problem, _ = _build(args, args.problem, quiet=args.quiet or args.json)
    else:
        problem = objsearch.load_problem(args.problem)
    settings: Dict[str, Any] = dict(_parse_setting(s) for s in args.set)
    try:
        r = objsearch.simulate(problem, samples=args.samples, planner=args.planner, time_limit=args.time_limit,
                               seed=args.seed, pick_failure=args.pick_failure, replan=not args.no_replan,
                               robot=args.robot, threads=args.threads, world=args.world,
                               placement=args.placement, **settings)
    except objsearch.Error as e:
        # The builder's errors name the scene file already.
        raise objsearch.Error(str(e) if str(e).startswith(str(args.problem)) else f"{args.problem}: {e}") from None
    if args.json:
        out = {k: v for k, v in r.items() if k not in ("target_cells", "time_to_find", "reveal_events")}
        out["ci95"] = list(r["ci95"])
        print(json.dumps(out))
        return 0
    lo, hi = r["ci95"]
    inside = "inside" if lo <= r["expected_time"] <= hi else "OUTSIDE"
    print(f"simulated {r['samples']} searches of '{r['problem']}' by {r['planner']} (seed {r['seed']}, "
          f"pick failure {r['pick_failure']:g}, {'replanning' if r['replan'] else 'no replanning'})")
    print(f"time to find the target: mean {r['mean']:.6g} s, sd {r['sd']:.6g} s, 95% CI [{lo:.6g}, {hi:.6g}]")
    if "hidden" in r:
        hidden = f"{len(r['hidden'])} hidden: {', '.join(r['hidden'])}" if r["hidden"] else "none hidden"
        print(f"the first plan's expected time: {r['expected_time']:.6g} s (of the objects known at the start; "
              f"{hidden})")
        if r["world"]:
            first = ", ".join(f"{c['id']} {'missing' if c['missing'] else 'moved'}" for c in r["world_at_start"])
            print(f"the world differs from the map for {len(r['world'])} objects ({', '.join(r['world'])}); "
                  f"seen from the start: {first or 'none'}; during the searches {r['moved']} seen moved, "
                  f"{r['missing']} places seen empty")
        print(f"{r['reveals']} reveals; {r['rebuilds']} problems built, {r['rebuild_time_s'] * 1e3:.3f} ms each")
    elif r.get("places_chosen"):
        print(f"the plan's expected time with the places chosen in explored space: {r['expected_time']:.6g} s "
              f"({inside} the interval); planned with the surfaces' times: {r['planned_expected_time']:.6g} s")
    else:
        print(f"the plan's expected time: {r['expected_time']:.6g} s ({inside} the interval)")
    print(f"found {r['found']} of {r['samples']}; {r['steps_mean']:.3g} steps per search; "
          f"{r['pick_failures']} failed picks, {r['replans']} replans")
    per = f", {r['replan_time_s'] * 1e3:.3f} ms per replan" if r["replans"] else ""
    print(f"planning: {r['planning_time_s'] * 1e3:.3f} ms for the first plan{per}")
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    from . import bench

    counts = bench.run(args.experiment, args.output, workers=args.workers, ns=args.n or None, seeds=args.seeds,
                       planners=args.planner or None, time_limit=args.time_limit, progress=not args.quiet,
                       executor=args.executor, ray_address=args.ray_address)
    print(f"{args.output}: {counts['run']} scenes run, {counts['skipped']} already there, {counts['rows']} rows written")
    return 0


def _cmd_evaluate(args: argparse.Namespace) -> int:
    import objsearch

    problem = objsearch.load_problem(args.problem)
    plan = objsearch.load_plan(problem, args.plan)
    try:
        ev = objsearch.evaluate(problem, plan)
    except objsearch.Error as e:
        raise objsearch.Error(f"{args.plan}: {e}") from None
    if args.json:
        steps = [{"action": s.action, ("keyplace" if s.action == "move" else "object"): s.target,
                  "duration": s.duration, "revealed": s.revealed} for s in ev["steps"]]
        print(json.dumps({"cost": ev["cost"], "expected_time": ev["expected_time"], "steps": steps}))
    else:
        print(f"{args.plan}: legal and complete, {len(plan.steps)} steps")
        print(f"expected time to find the target: {ev['expected_time']:.6g} s   (cost {ev['cost']:.6g})")
    return 0


def _cmd_validate(args: argparse.Namespace) -> int:
    import objsearch

    p = objsearch.load_problem(args.problem)
    print(f"{args.problem}: valid objsearch.problem/1 '{p.name}': {len(p.keyplaces)} key-places, "
          f"{len(p.object_ids)} objects, {p.num_cells} cells in {p.num_groups} groups, "
          f"total weight {p.total_weight:.6g}")
    return 0


def _cmd_planners(args: argparse.Namespace) -> int:
    import objsearch

    if args.json:
        print(json.dumps([info.to_dict() for info in objsearch.planners()], indent=2))
        return 0
    for info in objsearch.planners():
        scope = "one key-place" if info.single_keyplace_only else "any problem"
        proof = ", proves optimality" if info.proves_optimality else ""
        anytime = ", anytime" if info.anytime else ""
        print(f"{info.name:22s} {info.description} ({scope}{proof}{anytime})")
        for s in info.parameters:
            print(f"{'':24s}--set {s.name}=  {s.doc} ({s.range}; default {s.default})")
    return 0


def _resolve_example(args: argparse.Namespace, field: str) -> None:
    """--example NAME: the bundled scene (or, for plan, problem) of that name, as the file argument."""
    from . import data

    name, given = args.example, getattr(args, field)
    if name is None:
        if given is None:
            raise ValueError(f"objsearch {args.command}: give a {field} file or --example NAME "
                             f"(bundled scenes: {', '.join(data.names('scene'))})")
        return
    if given is not None:
        raise ValueError(f"objsearch {args.command}: give a {field} file or --example, not both")
    if args.command in ("plan", "simulate") and name not in data.names("scene"):
        setattr(args, field, str(data.problem(name)))
    else:
        setattr(args, field, str(data.scene(name)))


def _robot_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--robot", default="scene", metavar="ROBOT",
                   help="scenes only: 'scene' (what the scene names; default), 'default' (our mobile manipulator), "
                        "'simple' (Dogar's straight-line gripper), a robot file (objsearch.robot/1 YAML) "
                        "or a URDF file (then --srdf, --group, --base-link, --tool-frame, --camera-link, "
                        "--hull-vertices)")
    p.add_argument("--srdf", metavar="FILE", default=None,
                   help="with a URDF --robot: its SRDF (self-collision pairs, group, rest state, end effector)")
    p.add_argument("--group", metavar="NAME", default=None, help="with --srdf: the arm's planning group")
    p.add_argument("--base-link", metavar="LINK", default=None, help="with a URDF --robot: the mobile base's link")
    p.add_argument("--tool-frame", metavar="LINK", default=None, help="with a URDF --robot: the tool (grasp) frame")
    p.add_argument("--camera-link", metavar="LINK", default=None, help="with a URDF --robot: the camera's link")
    p.add_argument("--hull-vertices", metavar="N", type=int, default=None,
                   help="with a URDF --robot: each collision mesh collides as a convex polytope of at most N (>= 8) "
                        "vertices that contains it (fast for detailed meshes; docs/robot-format.md)")
    p.add_argument("--search-path", action="append", default=[], metavar="DIR",
                   help="folder for package:// URIs of the scene and robot (repeatable)")
    p.add_argument("--placement", choices=("surfaces", "explored"), default="surfaces",
                   help="scenes only: where each picked object is put down (docs/execution.md, Placement): "
                        "'surfaces' (fixed poses on the scene's placement_surfaces; none named: not modelled; "
                        "default) or 'explored' (with placement surfaces: plan with their times, and simulate "
                        "choosing each place in explored space when picking; without: put back where it was, "
                        "after looking, in scenes without accessibility relations or joint occlusions)")
    p.add_argument("--threads", type=int, default=0,
                   help="threads of a scene's build and of plan's planning (default: all cores; Omega^2 plans on two)")
    p.add_argument("--seed", type=int, default=1,
                   help="seed of every randomised step: the build's stages and randomised planners (random)")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="objsearch", description="Plan object search (expected time to find a hidden target).")
    parser.add_argument("--version", action="store_true", help="print the version and exit")
    sub = parser.add_subparsers(dest="command")
    p = sub.add_parser("plan", help="plan a problem file")
    p.add_argument("problem", nargs="?",
                   help="objsearch.problem/1 JSON file, or a scene (.yaml) to build first (or --example)")
    p.add_argument("--example", metavar="NAME",
                   help="a bundled scene or problem by name instead of a file (e.g. home-pomaria2, two-shelves)")
    p.add_argument("--planner", default=None, help="planner name (default: connected-components for one key-place, else omega2-arastar)")
    p.add_argument("--time-limit", type=_positive_seconds, default=None, metavar="S",
                   help="time budget in seconds for the whole command: loading and validating a problem file, "
                        "or building a scene (cached; minutes for a home), included; inf for none (default: "
                        f"no limit on loading or building, {DEFAULT_PLAN_TIME:g} s of planning, then the best "
                        "plan found and its proven bound)")
    p.add_argument("--memory-limit", type=float, default=None, metavar="MB",
                   help="memory the planning may add, in MB: the search's own count and the process's resident "
                        "set and heap above what they were when planning started (default: none)")
    p.add_argument("--json", action="store_true", help="print objsearch.plan/1 JSON on stdout")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="a planner setting (repeatable)")
    p.add_argument("--picture", metavar="FILE.png", default=None,
                   help="scenes only: write a top-down picture of the scene, its cells and the plan's order")
    p.add_argument("--rebuild", action="store_true", help="scenes only: ignore the build cache")
    _robot_arguments(p)
    p.set_defaults(func=_cmd_plan)
    b = sub.add_parser("build", help="build a problem from a 3D scene file (cells, key-places, occluders, motions)")
    b.add_argument("scene", nargs="?", help="objsearch.scene/1 YAML file (or --example)")
    b.add_argument("--example", metavar="NAME", help="a bundled scene by name instead of a file (e.g. shelf)")
    b.add_argument("-o", "--output", required=True,
                   help="problem file to write (atomically); a name ending in .gz is gzip-compressed")
    b.add_argument("--cells", choices=("runs", "list"), default="runs",
                   help="runs: the compact form (each distinct view list once; default); list: one entry per cell")
    b.add_argument("--quiet", action="store_true", help="no progress bar")
    b.add_argument("--rebuild", action="store_true", help="ignore the build cache")
    _robot_arguments(b)
    b.set_defaults(func=_cmd_build)
    vw = sub.add_parser("view", help="a 3D view of a scene and its plan (MeshCat): a self-contained HTML file or a live server")
    vw.add_argument("scene", help="objsearch.scene/1 YAML file (built through the cache)")
    vw.add_argument("--plan", metavar="PLAN.json", default=None,
                    help="objsearch.plan/1 JSON of this scene's problem (objsearch plan SCENE --json); "
                         "default: plan it now with --planner")
    vw.add_argument("--planner", default=None, help="without --plan: the planner (default: as objsearch plan)")
    vw.add_argument("--time-limit", type=float, default=10.0, metavar="S", help="without --plan: planning time (default 10)")
    vw.add_argument("-o", "--output", default="view.html", help="HTML file to write (default view.html)")
    vw.add_argument("--serve", action="store_true", help="serve it live with MeshCat instead (Ctrl-C stops)")
    vw.add_argument("--quiet", action="store_true", help="no progress bar")
    vw.add_argument("--rebuild", action="store_true", help="ignore the build cache")
    _robot_arguments(vw)
    vw.set_defaults(func=_cmd_view)
    si = sub.add_parser("simulate", help="simulate searches with a session: the target hidden by the prior, "
                        "perfect perception, the time to find it (docs/execution.md)")
    si.add_argument("problem", nargs="?", help="objsearch.problem/1 JSON file, or a scene (.yaml) to build first "
                    "(or --example)")
    si.add_argument("--example", metavar="NAME", help="a bundled scene or problem by name instead of a file")
    si.add_argument("--samples", type=int, default=1000, help="simulated searches (default 1000)")
    si.add_argument("--planner", default=None, help="planner name (default: as objsearch plan); it replans too")
    si.add_argument("--time-limit", type=float, default=None, metavar="S", help="per planning call")
    si.add_argument("--pick-failure", type=float, default=0.0, metavar="P",
                    help="probability that a pick fails, the object left in place (default 0)")
    si.add_argument("--no-replan", action="store_true", help="retry a failed pick instead of planning again")
    si.add_argument("--world", metavar="FILE", default=None,
                    help="scenes only: where the world differs from the scene (a YAML/JSON list of corrections, "
                         "{id, pose, container?} or {id, missing: true}, as Search.moved/missing take them): the "
                         "target hides in that world, the camera reports what it shows, the session replans")
    si.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="a planner setting (repeatable)")
    si.add_argument("--json", action="store_true", help="print the summary as JSON on stdout")
    si.add_argument("--quiet", action="store_true", help="no progress bar")
    si.add_argument("--rebuild", action="store_true", help="scenes only: ignore the build cache")
    _robot_arguments(si)
    si.set_defaults(func=_cmd_simulate)
    be = sub.add_parser("bench", help="run a named experiment over seeded scenes into a CSV file (resumable)")
    be.add_argument("experiment", help="dogar-sec6 (tabletop sweep), dogar-sec62 (shelf, cabinet, fridge), "
                    "omega2-homes (the four homes)")
    be.add_argument("-o", "--output", required=True, help="results CSV (appended to; finished rows are skipped)")
    be.add_argument("--workers", type=int, default=0, help="worker processes (default: all cores)")
    be.add_argument("--n", type=int, action="append", default=[], help="scene size (dogar-sec6) or scene index (dogar-sec62: 0 shelf, 1 cabinet, 2 fridge; "
                    "omega2-homes: 0 pomaria2, 1 merom0, 2 benevolence2, 3 merom1); repeatable; default: all")
    be.add_argument("--seeds", type=int, default=None, help="seeds per size (default: the experiment's)")
    be.add_argument("--planner", action="append", default=[], help="planner (repeatable; default: the experiment's)")
    be.add_argument("--time-limit", type=float, default=None, metavar="S", help="per plan")
    be.add_argument("--executor", choices=("local", "ray"), default="local",
                    help=f"local process pool (default) or a Ray cluster ({EXTRAS['ray']})")
    be.add_argument("--ray-address", default=None, help="Ray cluster address (default: $RAY_ADDRESS, else a local Ray)")
    be.add_argument("--quiet", action="store_true", help="no progress line")
    be.set_defaults(func=_cmd_bench)
    e = sub.add_parser("evaluate", help="check a plan file against a problem and print its cost")
    e.add_argument("problem", help="objsearch.problem/1 JSON file the plan is for")
    e.add_argument("plan", help="objsearch.plan/1 JSON file")
    e.add_argument("--json", action="store_true", help="print the cost, expected time and steps as JSON on stdout")
    e.set_defaults(func=_cmd_evaluate)
    v = sub.add_parser("validate", help="check a problem file against every rule of the format")
    v.add_argument("problem", help="objsearch.problem/1 JSON file")
    v.set_defaults(func=_cmd_validate)
    pl = sub.add_parser("planners", help="list the planners and their settings")
    pl.add_argument("--json", action="store_true", help="as JSON: each planner's name, flags and typed parameters")
    pl.set_defaults(func=_cmd_planners)
    return parser


def main(argv: Optional[List[str]] = None) -> int:
    from . import _quiet_start

    try:
        _quiet_start.finish()  # a Ctrl-C while the package loaded exits here
        parser = build_parser()
        args = parser.parse_args(argv)
        if args.version:
            import objsearch

            print(objsearch.__version__)
            return 0
        if not args.command:
            parser.print_help()
            return EXIT_BAD_INPUT
        if args.command in ("plan", "build", "simulate"):
            _resolve_example(args, "scene" if args.command == "build" else "problem")
        command: Callable[[argparse.Namespace], int] = args.func
        return command(args)
    except KeyboardInterrupt:
        print("objsearch: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except RuntimeError as e:  # objsearch.Stopped: a time limit passed before there was a plan
        from . import _core

        if not isinstance(e, _core.Stopped):
            raise
        print(f"objsearch: no plan: {' '.join(str(e).split())}", file=sys.stderr)
        return EXIT_NO_PLAN
    except (ValueError, OSError) as e:  # objsearch.Error is a ValueError
        message = " ".join(str(e).split())  # one line
        print(f"objsearch: error: {message}", file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())
