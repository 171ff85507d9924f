"""`objsearch bench`: run a named experiment over many seeded scenes, in
parallel, one row per (scene, planner) in a CSV file, resuming a run that
was interrupted without redoing finished rows.

- **Parallel**: scenes are tasks in a process pool (``workers``, default all
  cores); each task builds its scene into a problem and plans it with every
  planner of the experiment.
- **A killed worker**: the pool is rebuilt and the unfinished tasks are
  resubmitted; a task in flight when workers died ``max_attempts`` times gets rows with
  status ``worker_died`` instead of stopping the run.
- **Resume**: rows already in the file are kept and their (scene, planner)
  pairs skipped. Each row is one ``write`` followed by flush and fsync; a
  line cut short by a kill (no newline) is dropped when the file is opened
  again.
- **Identical rows for identical seeds whatever the worker count**: every
  column but the measured seconds (``build_s``, ``planning_s``) depends only
  on the experiment, the scene's seed and the planner; rows are written in
  completion order, so compare them sorted (``read_rows`` sorts).

Experiments: ``dogar-sec6`` (Dogar et al. Sec. 6 from 3D: the 1.4 x 0.8 m
table, n objects, half bottles, half large boxes, the straight-line gripper,
target poses with the fully-visible criterion); ``dogar-sec62`` (Dogar et
al. Sec. 6.2, Table 1: the shelf, cabinet and fridge scenes of
data/scenes/, the straight-line gripper; ``n`` is the scene's index in
``SEC62_SCENES``, so ``--n 2`` is the fridge, and the ``scene`` column names
it). dogar-sec62 plans each scene once and then *simulates execution*: it
hides the target in ``SEC62_DRAWS`` cells drawn from the prior (seeded by
the task's seed, the same draws for every planner) and runs the plan until
the step that reveals it (``reveal_times``, computed from the problem's
cells, not from ``evaluate``); its extra columns are ``SEC62_COLUMNS``; ``omega2-homes`` (Cho et al.
Sec. V from 3D: ``n`` indexes ``HOMES``, the seed is the build's, so each
seed is another set of viewpoints and motions; every Omega^2 planner and
baseline plus ``flat-astar``, whose proven optimum the cost ratios use;
extra columns ``HOMES_COLUMNS``).

Columns: ``COLUMNS`` plus the experiment's own (``Experiment.columns``). A
file is resumed with the header it already has; one that lacks a column the
experiment writes is refused with a message (old dogar-sec6 files have the
same header as new ones, so they resume as before).
"""
from __future__ import annotations

import csv
import io
import os
import sys
import time
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable, Dict, Iterable, Iterator, List, Optional, Sequence, Set, TextIO, Tuple

from ._progress import ProgressBar

if TYPE_CHECKING:  # the package is imported in the workers, not here
    from ._core import Plan, Problem

Rows = List[Dict[str, object]]

COLUMNS = ["experiment", "scene", "n", "seed", "planner", "status", "cost", "expected_time", "expanded",
           "largest_component", "objects", "cells", "groups", "build_s", "planning_s", "message"]
TIMING = ("build_s", "planning_s", "trace")  # measured seconds (trace: anytime improvements with their times)


@dataclass(frozen=True)
class Task:
    experiment: str
    n: int
    seed: int
    planners: Tuple[str, ...]
    time_limit: float
    label: str = ""  #: the scene's name when the experiment names its scenes (dogar-sec62), else n{n}

    @property
    def scene(self) -> str:
        return f"{self.experiment}/{self.label or f'n{self.n}'}/s{self.seed}"


@dataclass
class Experiment:
    name: str
    description: str
    ns: Tuple[int, ...]
    seeds: int
    planners: Tuple[str, ...]
    time_limit: float = 10.0
    run: Callable[[Task], List[Dict[str, object]]] = field(default=None, repr=False)  # type: ignore[assignment]
    #: scene names indexed by n (then ns are indices into it); empty: n is a scene size
    scene_names: Tuple[str, ...] = ()
    #: columns this experiment writes after COLUMNS
    columns: Tuple[str, ...] = ()


def _plan_row(planner: str, plan: Plan, problem: Problem, build_s: float) -> Dict[str, object]:
    """The COLUMNS of one plan's row (an experiment adds its own columns)."""
    st = plan.stats
    return {"status": str(plan.status), "cost": repr(plan.cost), "expected_time": repr(plan.expected_time),
            "expanded": st.expanded, "largest_component": int(st.counters.get("largest_component", -1)),
            "objects": len(problem.object_ids), "cells": problem.num_cells, "groups": problem.num_groups,
            "build_s": f"{build_s:.4f}", "planning_s": f"{st.planning_time_s:.6f}",
            "message": plan.message, "planner": planner}


def _dogar_sec6(task: Task) -> List[Dict[str, object]]:
    import objsearch

    t0 = time.perf_counter()
    scene = objsearch.generators.tabletop_scene(task.seed, task.n)
    problem, report = objsearch.build_problem(scene, threads=1, seed=task.seed, robot="simple")
    build_s = time.perf_counter() - t0
    rows = []
    for planner in task.planners:
        # seed 0: the random planner's seed in the published sweep (docs/results.md)
        plan = objsearch.plan(problem, planner, time_limit=task.time_limit, seed=0)
        rows.append(_plan_row(planner, plan, problem, build_s))
    return rows


def cells_of(problem: Dict[str, Any]) -> List[Dict[str, Any]]:
    """The cells of a problem's dict in either form of problem-format.md:
    ``cells`` as listed, or ``cell_runs`` expanded over ``cell_views`` in
    order (each run [view list, weight, count] is ``count`` cells)."""
    if "cells" in problem:
        return list(problem["cells"])
    views = problem["cell_views"]
    return [{"weight": w, "views": views[i]} for i, w, n in problem["cell_runs"] for _ in range(n)]


def reveal_times(problem: Dict[str, Any], steps: Sequence[Tuple[str, str]]) -> List[float]:
    """Per cell of ``problem`` (the dict of objsearch.problem/1), the time at
    which executing ``steps`` ((action, id) pairs) reveals it: the end of the
    first step after which the robot stands at one of the cell's views'
    key-places with all that view's occluders removed (0 for what the start
    shows). Straight from problem-format.md, independently of ``evaluate``
    (tests compare the two). Raises ValueError for an illegal step or a plan
    that leaves a cell unrevealed."""
    keyplaces = {k["id"]: i for i, k in enumerate(problem["keyplaces"])}
    objects = {o["id"]: o for o in problem["objects"]}
    travel = problem["travel_time"]
    at, t = keyplaces[problem["start"]], 0.0
    removed: Set[str] = set()
    cells = cells_of(problem)
    times: List[Optional[float]] = [None] * len(cells)

    def reveal() -> None:
        for i, cell in enumerate(cells):
            if times[i] is None and any(keyplaces[v["keyplace"]] == at and removed.issuperset(v["occluders"])
                                        for v in cell["views"]):
                times[i] = t

    reveal()
    for k, (action, target) in enumerate(steps):
        if action == "move":
            to = keyplaces[target]
            if to == at:
                raise ValueError(f"step {k}: move {target}: the robot is already there")
            t += travel[at][to]
            at = to
        elif action == "pick":
            o = objects[target]
            if target in removed or keyplaces[o["keyplace"]] != at:
                raise ValueError(f"step {k}: pick {target}: already removed or away from its key-place")
            grasps = o.get("grasps") or [{"time": o["pick_time"], "blocked_by": o.get("blocked_by", [])}]
            free = [g["time"] for g in grasps if removed.issuperset(g.get("blocked_by", []))]
            if not free:
                raise ValueError(f"step {k}: pick {target}: every grasp is blocked")
            t += min(free)
            removed.add(target)
        else:
            raise ValueError(f"step {k}: unknown action '{action}'")
        reveal()
    missing = [i for i, x in enumerate(times) if x is None]
    if missing:
        raise ValueError(f"the plan leaves {len(missing)} cells unrevealed (first: cell {missing[0]})")
    return [float(x) for x in times]  # type: ignore[arg-type]


def draw_cells(weights: Any, draws: int, seed: int) -> Any:
    """``draws`` cell indices (``weights``: a sequence or array of floats),
    each with probability weight / total (numpy's PCG64, seeded): where
    simulate_execution and objsearch.simulate hide the target for ``seed``."""
    import numpy as np

    w = np.asarray(weights, dtype=float)
    return np.random.default_rng(seed).choice(len(w), size=draws, p=w / w.sum())


def simulate_execution(weights: Sequence[float], reveal: Sequence[float], draws: int, seed: int) -> Dict[str, float]:
    """Hides the target ``draws`` times in a cell drawn with probability
    weight / total (numpy's PCG64, seeded; draw_cells) and executes until it
    is revealed: the sample's mean and standard deviation of the execution
    time, and the exact median, 95th percentile and maximum of one run's
    execution time (from the weights, not the sample)."""
    import numpy as np

    w = np.asarray(weights, dtype=float)
    r = np.asarray(reveal, dtype=float)
    x = r[draw_cells(w, draws, seed)]
    order = np.argsort(r, kind="stable")
    cum = np.cumsum(w[order]) / w.sum()
    def quantile(q: float) -> float:
        return float(r[order][min(len(r) - 1, int(np.searchsorted(cum, q - 1e-12)))])

    return {"draws": draws, "mean": float(x.mean()), "sd": float(x.std(ddof=1)) if draws > 1 else 0.0,
            "median": quantile(0.5), "p95": quantile(0.95), "max": float(r.max())}


SEC62_SCENES = ("shelf", "cabinet", "fridge")
SEC62_DRAWS = 1000
SEC62_COLUMNS = ("sim_draws", "sim_mean", "sim_sd", "exec_median", "exec_p95", "exec_max")


def _dogar_sec62(task: Task) -> List[Dict[str, object]]:
    import objsearch

    # The scene is fixed (the paper's one scene per place), so it is built
    # with one seed: every task plans the same problem and the task's seed
    # only picks where the target hides (and random's choices).
    path = os.path.join(_data_dir(), "scenes", f"{SEC62_SCENES[task.n]}.yaml")
    t0 = time.perf_counter()
    problem, _ = objsearch.build_problem(path, threads=1, seed=1, robot="simple")
    build_s = time.perf_counter() - t0
    data = problem.to_dict()
    weights = [c["weight"] for c in data["cells"]]
    rows = []
    for planner in task.planners:
        plan = objsearch.plan(problem, planner, time_limit=task.time_limit, seed=task.seed)
        row = _plan_row(planner, plan, problem, build_s)
        if plan.steps:
            sim = simulate_execution(weights, reveal_times(data, plan.step_pairs()), SEC62_DRAWS, task.seed)
            row.update(sim_draws=sim["draws"], sim_mean=repr(sim["mean"]), sim_sd=repr(sim["sd"]),
                       exec_median=repr(sim["median"]), exec_p95=repr(sim["p95"]), exec_max=repr(sim["max"]))
        rows.append(row)
    return rows


HOMES = ("pomaria2", "merom0", "benevolence2", "merom1")
HOMES_COLUMNS = ("keyplaces", "viewpoints", "containers", "hierarchy_bound", "lower_bound", "trace")
#: every Omega^2 planner and baseline; flat-astar proves the optimum the ratios are taken to
HOMES_PLANNERS = ("omega2-astar", "omega2-astar-proof", "omega2-astar-paper", "omega2-arastar", "flat-omega2", "lin",
                  "dogar-greedy", "dogar-tsp", "flat-astar")
#: row names that are a planner with settings (docs/omega2.md): every
#: container object by object (a proof), the paper's hierarchy (every
#: container along its own plan)
PLANNER_VARIANTS: Dict[str, Tuple[str, Dict[str, Any]]] = {"omega2-astar-proof": ("omega2-astar", {"exact_containers": "all"}),
                    "omega2-astar-paper": ("omega2-astar", {"exact_containers": "none"})}
HOMES_MEMORY_MB = 6000.0  # per planner run; a search that needs more stops with status memory


def _omega2_homes(task: Task) -> List[Dict[str, object]]:
    """Omega^2 Sec. V from 3D: one home (n indexes HOMES) built with the seed
    (viewpoint sampling, OMPL), the default robot, then every planner. The
    anytime planners' improvements go to ``trace`` as time:cost:bound;
    planners stopped by the time limit depend on the machine's speed (their
    rows are not identical across machines, unlike the others')."""
    import objsearch

    home = HOMES[task.n]
    t0 = time.perf_counter()
    problem, report = objsearch.build_problem(os.path.join(_data_dir(), "scenes", f"home-{home}.yaml"), threads=1,
                                              seed=task.seed)
    build_s = time.perf_counter() - t0
    kinds = [kind for _, kind in problem.keyplaces]
    rows: Rows = []
    for planner in task.planners:
        name, settings = PLANNER_VARIANTS.get(planner, (planner, {}))
        try:
            plan = objsearch.plan(problem, name, time_limit=task.time_limit, memory_limit_mb=HOMES_MEMORY_MB,
                                  **settings)
        except objsearch.Error as e:  # a baseline that refuses this problem (assumptions broken)
            rows.append({"planner": planner, "status": "refused", "message": str(e), "build_s": f"{build_s:.4f}"})
            continue
        trace = ";".join(f"{i.time_s:.6f}:{i.cost!r}:{i.bound!r}" for i in plan.improvements)
        row = _plan_row(planner, plan, problem, build_s)
        row.update({"keyplaces": len(kinds),
                     "viewpoints": kinds.count("viewpoint"), "containers": kinds.count("container"),
                     "hierarchy_bound": repr(plan.space_bound) if plan.space_bound is not None else "",
                     "lower_bound": repr(plan.lower_bound) if plan.lower_bound is not None else "",
                     "trace": trace})
        rows.append(row)
    return rows


def _data_dir() -> str:
    """data/ of the source tree ($OBJSEARCH_DATA_DIR overrides): the scenes
    are files there, not part of the installed package."""
    env = os.environ.get("OBJSEARCH_DATA_DIR")
    if env:
        return env
    for base in (os.getcwd(), os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))):
        if os.path.isdir(os.path.join(base, "data", "scenes")):
            return os.path.join(base, "data")
    raise ValueError("objsearch bench: data/scenes not found: run from the source tree or set OBJSEARCH_DATA_DIR")


EXPERIMENTS: Dict[str, Experiment] = {
    "dogar-sec6": Experiment(
        "dogar-sec6", "Dogar et al. Sec. 6 from 3D tabletop scenes (straight-line gripper)",
        ns=(4, 6, 8, 10, 12), seeds=400,
        planners=("random", "greedy", "connected-components", "astar"), time_limit=10.0, run=_dogar_sec6),
    "dogar-sec62": Experiment(
        "dogar-sec62", "Dogar et al. Sec. 6.2, Table 1: shelf, cabinet, fridge (straight-line gripper), "
        "planned once, execution simulated over hidden targets drawn from the prior",
        ns=(0, 1, 2), seeds=10, planners=("connected-components", "greedy", "astar", "random"), time_limit=10.0,
        run=_dogar_sec62, scene_names=SEC62_SCENES, columns=SEC62_COLUMNS),
    "omega2-homes": Experiment(
        "omega2-homes", "Cho et al. (Omega^2) Sec. V from 3D: the four homes, default robot, every planner",
        ns=(0, 1, 2, 3), seeds=10, planners=HOMES_PLANNERS, time_limit=30.0, run=_omega2_homes,
        scene_names=HOMES, columns=HOMES_COLUMNS),
}


def _run_task(task: Task) -> List[Dict[str, object]]:
    """In a worker: the rows of one scene. A test hook kills the worker."""
    kill = os.environ.get("OBJSEARCH_BENCH_KILL_SEED")
    if kill is not None and int(kill) == task.seed:
        marker = os.environ.get("OBJSEARCH_BENCH_KILL_MARKER")
        if marker and not os.path.exists(marker):  # die once, as a crashed worker would
            open(marker, "w").close()
            os._exit(9)
    rows = EXPERIMENTS[task.experiment].run(task)
    for r in rows:
        r.update(experiment=task.experiment, scene=task.scene, n=task.n, seed=task.seed)
    return rows


def _as_completed(futures: Iterable[Future[Rows]]) -> Iterator[Future[Rows]]:
    pending = set(futures)
    while pending:
        ready, pending = wait(pending, return_when=FIRST_COMPLETED)
        yield from ready


def _drop_torn_tail(path: str) -> None:
    """A row cut short by a kill has no newline: cut the file back to the last one."""
    with open(path, "rb+") as f:
        data = f.read()
        if data and not data.endswith(b"\n"):
            f.truncate(data.rfind(b"\n") + 1)


def read_rows(path: str) -> List[Dict[str, str]]:
    """The finished rows of a results file, sorted by (scene, planner)."""
    if not os.path.exists(path):
        return []
    _drop_torn_tail(path)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return sorted(rows, key=lambda r: (int(r["n"]), int(r["seed"]), r["planner"]))


class _Writer:
    def __init__(self, path: str, columns: Sequence[str] = COLUMNS):
        fresh = not os.path.exists(path) or os.path.getsize(path) == 0
        if fresh:
            self.columns = list(columns)
        else:  # resume with the file's own header, if it has every column needed
            with open(path, newline="") as f:
                self.columns = next(csv.reader(f), [])
            lacking = [c for c in columns if c not in self.columns]
            if lacking:
                raise ValueError(f"objsearch bench: {path} has no column {', '.join(lacking)}: "
                                 f"it was written by another experiment or version; write to a new file")
        # Opened at the first row: a run that fails before any (no Ray
        # cluster, a bad setting) leaves no file behind, not an empty one.
        self.path, self.fresh = path, fresh
        self.f: Optional[TextIO] = None

    def _write(self, row: Dict[str, object]) -> None:
        if self.f is None:
            self.f = open(self.path, "a", newline="")
            if self.fresh:
                self._write({c: c for c in self.columns})  # the header
        buf = io.StringIO()
        csv.DictWriter(buf, self.columns, lineterminator="\n").writerow({c: row.get(c, "") for c in self.columns})
        self.f.write(buf.getvalue())  # one write per row
        self.f.flush()
        os.fsync(self.f.fileno())

    def write(self, rows: Iterable[Dict[str, object]]) -> None:
        for r in rows:
            self._write(r)

    def close(self) -> None:
        if self.f is not None:
            self.f.close()


def run(experiment: str, out: str, workers: int = 0, ns: Optional[Sequence[int]] = None, seeds: Optional[int] = None,
        planners: Optional[Sequence[str]] = None, time_limit: Optional[float] = None, progress: bool = True,
        max_attempts: int = 3, executor: str = "local", ray_address: Optional[str] = None) -> Dict[str, int]:
    """Runs (or resumes) an experiment; returns counts of tasks done now, skipped, and rows written.

    ``executor="ray"`` runs the tasks on a Ray cluster (``ray_address``, or
    $RAY_ADDRESS, or a local instance when neither is set; ``pip install
    objsearch[ray]``); rows are still written here, by this process, so
    resuming works the same way."""
    if executor not in ("local", "ray"):
        raise ValueError(f"objsearch bench: executor '{executor}' is not one of local, ray")
    if experiment not in EXPERIMENTS:
        raise ValueError(f"objsearch bench: unknown experiment '{experiment}'; known: {', '.join(EXPERIMENTS)}")
    e = EXPERIMENTS[experiment]
    ns = tuple(ns or e.ns)
    if e.scene_names and any(not 0 <= n < len(e.scene_names) for n in ns):
        raise ValueError(f"objsearch bench: {experiment}: n is a scene index, 0.."
                         f"{len(e.scene_names) - 1} ({', '.join(e.scene_names)}); got {list(ns)}")
    tasks = [Task(experiment, n, s, tuple(planners or e.planners), time_limit if time_limit is not None else e.time_limit,
                  e.scene_names[n] if e.scene_names else "")
             for n in ns for s in range(1, (seeds or e.seeds) + 1)]
    done = {(r["scene"], r["planner"]) for r in read_rows(out)}
    todo = [t for t in tasks if any((t.scene, p) not in done for p in t.planners)]
    skipped = len(tasks) - len(todo)
    writer = _Writer(out, COLUMNS + list(e.columns))
    attempts: Dict[Task, int] = {}
    finished = written = 0
    workers = workers or os.cpu_count() or 1
    pending = list(todo)

    bar = ProgressBar(name=experiment) if progress else None

    def report() -> None:
        if bar is not None:
            bar("scenes", finished + skipped, len(tasks))

    def died(t: Task) -> List[Dict[str, object]]:
        return [{"experiment": t.experiment, "scene": t.scene, "n": t.n, "seed": t.seed, "planner": p,
                 "status": "worker_died", "message": f"its worker died {attempts[t]} times"} for p in t.planners]

    def record(rows: List[Dict[str, object]]) -> None:
        nonlocal finished, written
        rows = [r for r in rows if (r["scene"], r["planner"]) not in done]
        writer.write(rows)
        written += len(rows)
        finished += 1
        report()

    report()  # the bar from the start, counting what an earlier run did
    try:
        if executor == "ray":
            _run_on_ray(pending, record, died, attempts, max_attempts, workers, ray_address)
            pending = []
        while pending:
            # A worker that dies breaks the whole pool: which of the tasks in
            # flight killed it is unknown, so each of them is charged an
            # attempt and resubmitted to a fresh pool (or given worker_died
            # rows after max_attempts).
            lost: List[Task] = []
            with ProcessPoolExecutor(max_workers=workers, initializer=_die_with_parent,
                                     initargs=(os.getpid(),)) as pool:
                futures = {pool.submit(_run_task, t): t for t in pending}
                for fut in _as_completed(futures):
                    t = futures[fut]
                    try:
                        record(fut.result())
                    except BrokenProcessPool:
                        lost.append(t)
            pending = []
            for t in lost:
                attempts[t] = attempts.get(t, 0) + 1
                if attempts[t] >= max_attempts:
                    record(died(t))
                else:
                    pending.append(t)
    finally:
        writer.close()
        if bar is not None:
            bar.close(complete=sys.exc_info()[0] is None)
    return {"tasks": len(tasks), "run": finished, "skipped": skipped, "rows": written}


def _die_with_parent(parent: int) -> None:
    """Pool workers end when the bench's main process does, even by SIGKILL
    (which runs no clean-up): Linux sends them SIGTERM (PR_SET_PDEATHSIG)."""
    if sys.platform.startswith("linux"):
        import ctypes
        import signal

        libc = ctypes.CDLL(None, use_errno=True)
        pr_set_pdeathsig = 1
        libc.prctl(pr_set_pdeathsig, int(signal.SIGTERM), 0, 0, 0)
    if os.getppid() != parent:  # the parent died before the flag was set
        os._exit(1)


def _run_on_ray(tasks: Sequence[Task], record: Callable[[Rows], None], died: Callable[[Task], Rows],
                attempts: Dict[Task, int], max_attempts: int, workers: int, address: Optional[str]) -> None:
    """The tasks as Ray remote calls. A worker that dies is retried by Ray
    itself (max_retries); a task that still fails gets worker_died rows."""
    try:
        import ray
    except ImportError:
        from ._extras import EXTRAS

        raise ValueError(f"objsearch bench: --executor ray needs Ray: {EXTRAS['ray']}") from None
    started = False
    if not ray.is_initialized():
        flag, unset = ("--ray-address", "leave --ray-address out") if address else ("$RAY_ADDRESS", "unset RAY_ADDRESS")
        address = address or os.environ.get("RAY_ADDRESS")
        if address:
            try:
                ray.init(address=address, log_to_driver=False)
            except ConnectionError:  # Ray's message names its own --address flag, which objsearch lacks
                raise ValueError(f"objsearch bench: {flag} {address}: no Ray cluster found there (start one with "
                                 f"'ray start --head', or {unset} to run on a local Ray)") from None
        else:
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False,
                     runtime_env={"env_vars": {k: v for k, v in os.environ.items() if k.startswith("OBJSEARCH_")}})
        started = True
    try:
        remote = ray.remote(max_retries=max_attempts - 1, retry_exceptions=False)(_run_task)
        refs = {remote.remote(t): t for t in tasks}
        while refs:
            ready, _ = ray.wait(list(refs), num_returns=1)
            for ref in ready:
                t = refs.pop(ref)
                try:
                    record(ray.get(ref))
                except (ray.exceptions.WorkerCrashedError, ray.exceptions.RayTaskError) as e:
                    attempts[t] = max_attempts
                    rows = died(t)
                    for r in rows:
                        r["message"] = f"{type(e).__name__} after {max_attempts} attempts"
                    record(rows)
    finally:
        if started:
            ray.shutdown()
