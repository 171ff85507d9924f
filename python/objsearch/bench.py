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
target poses with the fully-visible criterion).
"""
from __future__ import annotations

import csv
import io
import os
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from typing import Callable, Dict, Iterable, List, Optional, Sequence, Tuple

COLUMNS = ["experiment", "scene", "n", "seed", "planner", "status", "cost", "expected_time", "expanded",
           "largest_component", "objects", "cells", "groups", "build_s", "planning_s", "message"]
TIMING = ("build_s", "planning_s")


@dataclass(frozen=True)
class Task:
    experiment: str
    n: int
    seed: int
    planners: Tuple[str, ...]
    time_limit: float

    @property
    def scene(self) -> str:
        return f"{self.experiment}/n{self.n}/s{self.seed}"


@dataclass
class Experiment:
    name: str
    description: str
    ns: Tuple[int, ...]
    seeds: int
    planners: Tuple[str, ...]
    time_limit: float = 10.0
    run: Callable[[Task], List[Dict[str, object]]] = field(default=None, repr=False)  # type: ignore[assignment]


def _dogar_sec6(task: Task) -> List[Dict[str, object]]:
    import objsearch

    t0 = time.perf_counter()
    scene = objsearch.generators.tabletop_scene(task.seed, task.n)
    problem, report = objsearch.build_problem(scene, threads=1, seed=task.seed, robot="simple")
    build_s = time.perf_counter() - t0
    rows = []
    for planner in task.planners:
        plan = objsearch.plan(problem, planner, time_limit=task.time_limit)
        st = plan.stats
        rows.append({"status": plan.status, "cost": repr(plan.cost), "expected_time": repr(plan.expected_time),
                     "expanded": int(st.get("expanded", 0)), "largest_component": int(st.get("largest_component", -1)),
                     "objects": len(problem.object_ids), "cells": problem.num_cells, "groups": problem.num_groups,
                     "build_s": f"{build_s:.4f}", "planning_s": f"{st.get('planning_time_s', 0.0):.6f}",
                     "message": plan.message, "planner": planner})
    return rows


EXPERIMENTS: Dict[str, Experiment] = {
    "dogar-sec6": Experiment(
        "dogar-sec6", "Dogar et al. Sec. 6 from 3D tabletop scenes (straight-line gripper)",
        ns=(4, 6, 8, 10, 12), seeds=400,
        planners=("random", "greedy", "connected-components", "astar"), time_limit=10.0, run=_dogar_sec6),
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


def _as_completed(futures):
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
    def __init__(self, path: str):
        fresh = not os.path.exists(path) or os.path.getsize(path) == 0
        self.f = open(path, "a", newline="")
        if fresh:
            self._write({c: c for c in COLUMNS})  # the header

    def _write(self, row: Dict[str, object]) -> None:
        buf = io.StringIO()
        csv.DictWriter(buf, COLUMNS, lineterminator="\n").writerow({c: row.get(c, "") for c in COLUMNS})
        self.f.write(buf.getvalue())  # one write per row
        self.f.flush()
        os.fsync(self.f.fileno())

    def write(self, rows: Iterable[Dict[str, object]]) -> None:
        for r in rows:
            self._write(r)

    def close(self) -> None:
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
    tasks = [Task(experiment, n, s, tuple(planners or e.planners), time_limit if time_limit is not None else e.time_limit)
             for n in (ns or e.ns) for s in range(1, (seeds or e.seeds) + 1)]
    done = {(r["scene"], r["planner"]) for r in read_rows(out)}
    todo = [t for t in tasks if any((t.scene, p) not in done for p in t.planners)]
    skipped = len(tasks) - len(todo)
    writer = _Writer(out)
    attempts: Dict[Task, int] = {}
    finished = written = 0
    workers = workers or os.cpu_count() or 1
    pending = list(todo)
    t0 = time.perf_counter()

    def report():
        if progress:
            pct = 100 * (finished + skipped) // max(1, len(tasks))
            sys.stderr.write(f"\r{experiment}: {finished + skipped}/{len(tasks)} scenes ({pct}%), "
                             f"{time.perf_counter() - t0:.0f} s")
            sys.stderr.flush()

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
            with ProcessPoolExecutor(max_workers=workers) as pool:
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
        if progress:
            sys.stderr.write("\n")
    return {"tasks": len(tasks), "run": finished, "skipped": skipped, "rows": written}


def _run_on_ray(tasks, record, died, attempts, max_attempts, workers, address) -> None:
    """The tasks as Ray remote calls. A worker that dies is retried by Ray
    itself (max_retries); a task that still fails gets worker_died rows."""
    try:
        import ray
    except ImportError:
        raise ValueError("objsearch bench: --executor ray needs Ray: pip install 'objsearch[ray]'") from None
    started = False
    if not ray.is_initialized():
        address = address or os.environ.get("RAY_ADDRESS")
        if address:
            ray.init(address=address, log_to_driver=False)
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
