"""Fuzzing (issue 17): seeded mutations of the shipped problems, plans,
scenes and URDFs. For every case either a valid result (checked: a problem
round-trips and its plan evaluates to the cost it reports, a scene saves and
loads back, a robot's forward kinematics is finite) or a clean error:
objsearch.Error whose message is one line starting with the file's name;
on the command line exit 2 and one line on stderr naming the file. Never a
signal, a traceback, a hang, or a file left behind by a failed command.

Deterministic: case i of a kind is mutation seed i. A failure lists the
seeds and what was mutated; tests/python/fuzzing.py holds the mutators.
OBJSEARCH_FUZZ_SCALE=N runs N times as many in-process cases (a sweep: the
cost-past-a-double defect showed in 20 of 20,000 problem cases,
none of the suite's 1,415).
"""
from __future__ import annotations

import faulthandler
import json
import math
import os
import pathlib
import random
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import objsearch
from fuzzing import mutate_json, mutate_urdf, mutate_yaml

DATA = pathlib.Path(__file__).resolve().parents[2] / "data"

# Problems by cost of a case: the small ones often, the 117 kB default.json rarely.
PROBLEMS = ["two-shelves", "dogar-fig3-accessibility", "dogar-fig4-joint-occlusion", "dogar-fig12-semantic-prior",
            "cc-counterexample", "grasp-alternatives", "mobile-small"]
# OBJSEARCH_FUZZ_SCALE=20 runs 20 times the in-process cases (seeds 0 .. 20 N - 1): a sweep, not for the suite.
SCALE = int(os.environ.get("OBJSEARCH_FUZZ_SCALE", "1"))
N_PROBLEM, N_DEFAULT, N_PLAN, N_SCENE, N_URDF, N_ROBOT_FILE = (n * SCALE for n in (1400, 15, 700, 600, 600, 150))
SCENES = ["shelf", "cabinet", "tabletop", "fridge"]
# (URDF, the tool frame RobotModel.load needs for it)
URDFS = [("objsearch_mm.urdf", "tool"), ("objsearch_gripper.urdf", ""), ("objsearch_base.urdf", "mobile_arm_mount")]
SLOW_CASE_S = 3.0  # a case slower than this is a hang for our purposes
COMPLETE = {"optimal", "bounded", "feasible"}
REACHED = {"plan evaluated": 0, "plan file evaluated": 0}  # the deeper checks ran (else they test nothing)


@pytest.fixture(autouse=True)
def _no_hang():
    """A case that hangs kills the run with every thread's stack (not a silent CI timeout)."""
    faulthandler.dump_traceback_later(120, exit=True)
    yield
    faulthandler.cancel_dump_traceback_later()


def clean_error(e: BaseException, path: str) -> str:
    """'' for an objsearch.Error of one line starting with path, else what is wrong."""
    if not isinstance(e, objsearch.Error):
        return f"{type(e).__name__} instead of objsearch.Error: {e}"
    msg = str(e)
    if "\n" in msg:
        return f"message of several lines: {msg[:300]!r}"
    if not msg.startswith(path + ":"):
        return f"message does not start with the file: {msg[:300]!r}"
    if msg.count(path + ":") != 1:
        return f"file named twice: {msg[:300]!r}"
    if "json.exception" in msg or "type_error" in msg:
        return f"library internals in the message: {msg[:300]!r}"
    if "bad file" in msg:  # yaml-cpp's words for its depth limit, about a file it did read
        return f"a misleading message: {msg[:300]!r}"
    return ""


class Run:
    """Runs the cases of one kind and collects what went wrong."""

    def __init__(self, folder: pathlib.Path):
        self.folder = folder
        self.failures: list[str] = []
        self.outcomes = {"valid": 0, "error": 0}

    def case(self, seed: int, what: str, name: str, data: bytes, check) -> None:
        folder = self.folder  # one folder, emptied after each case: what a case leaves is seen
        path = folder / name
        path.write_bytes(data)
        start = time.monotonic()
        try:
            problem = check(str(path))
        except BaseException as e:  # noqa: B902 - anything else is a finding
            if isinstance(e, (KeyboardInterrupt, SystemExit)):
                raise
            problem = clean_error(e, str(path))
            self.outcomes["error"] += 1
        else:
            self.outcomes["valid"] += 1
        elapsed = time.monotonic() - start
        if elapsed > SLOW_CASE_S:
            problem = (problem + "; " if problem else "") + f"took {elapsed:.1f} s"
        left = sorted(p.name for p in folder.iterdir() if p.name != name and not p.name.startswith("ok-"))
        if left:
            problem = (problem + "; " if problem else "") + f"left files behind: {left}"
        for p in folder.iterdir():
            p.unlink()
        if problem:
            self.failures.append(f"seed {seed} ({what}): {problem}")

    def verdict(self) -> None:
        assert not self.failures, f"{len(self.failures)} cases failed:\n" + "\n".join(self.failures[:15])
        # The mutations reach both outcomes (a fuzzer whose every case fails to parse tests little).
        assert self.outcomes["valid"] > 0 and self.outcomes["error"] > 0, self.outcomes


# ---- what a valid result must satisfy ------------------------------------------

def check_problem(path: str) -> str:
    data = pathlib.Path(path).read_bytes()
    if len(data) % 2:  # half the cases from text, as Problem.from_json gets it (when it is UTF-8)
        try:
            text = data.decode()
        except UnicodeDecodeError:
            text = None
        p = objsearch.Problem.from_json(text, path) if text is not None else objsearch.load_problem(path)
    else:
        p = objsearch.load_problem(path)
    if not (math.isfinite(p.total_weight) and p.total_weight > 0):
        return f"valid with total weight {p.total_weight}"
    text = p.to_json()
    if objsearch.Problem.from_json(text, "again").to_json() != text:
        return "to_json does not round-trip"
    plan = objsearch.plan(p, time_limit=0.02, max_expansions=2000)
    if str(plan.status) in COMPLETE:
        ev = objsearch.evaluate(p, plan)
        REACHED["plan evaluated"] += 1
        if not (math.isfinite(ev["cost"]) and abs(ev["cost"] - plan.cost) <= 1e-9 * max(1.0, abs(plan.cost))):
            return f"plan reports cost {plan.cost}, evaluates to {ev['cost']}"
    return ""


def check_scene(path: str) -> str:
    scene = objsearch.load_scene(path)
    again = pathlib.Path(path).parent / "ok-again.yaml"
    objsearch.save_scene(scene, again)
    back = objsearch.load_scene(again)
    if (back.name, back.object_ids, back.container_ids) != (scene.name, scene.object_ids, scene.container_ids):
        return "save_scene and load_scene do not round-trip"
    return ""


def check_urdf(tool_frame: str):
    def check(path: str) -> str:
        robot = objsearch.RobotModel.load(path, tool_frame=tool_frame)
        for name, pose in robot.link_poses([0.0, 0.0, 0.0], robot.rest).items():
            if not np.isfinite(pose).all():
                return f"loaded, but link {name}'s pose at rest is not finite"
        return ""
    return check


# ---- the cases -----------------------------------------------------------------

def test_fuzz_problems(tmp_path):
    run = Run(tmp_path)
    originals = {name: (DATA / "problems" / f"{name}.json").read_bytes() for name in PROBLEMS + ["default"]}
    cases = [PROBLEMS[i % len(PROBLEMS)] for i in range(N_PROBLEM)] + ["default"] * N_DEFAULT
    for seed, name in enumerate(cases):
        data, what = mutate_json(random.Random(seed), originals[name])
        run.case(seed, f"{name}.json: {what}", f"{name}.json", data, check_problem)
    run.verdict()
    assert REACHED["plan evaluated"] > 50, REACHED


@pytest.fixture(scope="module")
def plans():
    """(problem name, problem, plan JSON) for each small problem: its plan by the exact referee."""
    out = []
    for name in PROBLEMS[:-1]:
        p = objsearch.load_problem(DATA / "problems" / f"{name}.json")
        out.append((name, p, objsearch.plan(p, "exact").to_json().encode()))
    return out


def test_fuzz_plans(tmp_path, plans):
    run = Run(tmp_path)
    for seed in range(N_PLAN):
        name, problem, text = plans[seed % len(plans)]
        data, what = mutate_json(random.Random(seed), text)

        def check(path: str, problem=problem) -> str:
            plan = objsearch.load_plan(problem, path)
            try:
                ev = objsearch.evaluate(problem, plan)
            except objsearch.Error as e:  # an illegal or incomplete plan: one line, no file to name
                return f"evaluate's message has several lines: {e}" if "\n" in str(e) else ""
            REACHED["plan file evaluated"] += 1
            if not math.isfinite(ev["cost"]):
                return f"evaluates to cost {ev['cost']}"
            optimum = problem.meta["optimal_cost"]  # no legal, complete plan is cheaper (meta has 6 digits)
            return f"evaluates to {ev['cost']}, below the optimum {optimum}" if ev["cost"] < optimum * (1 - 1e-5) else ""

        run.case(seed, f"plan for {name}: {what}", "plan.json", data, check)
    run.verdict()
    assert REACHED["plan file evaluated"] > 50, REACHED


def test_fuzz_scenes(tmp_path):
    run = Run(tmp_path)
    originals = {name: (DATA / "scenes" / f"{name}.yaml").read_bytes() for name in SCENES}
    for seed in range(N_SCENE):
        name = SCENES[seed % len(SCENES)]
        data, what = mutate_yaml(random.Random(seed), originals[name])
        run.case(seed, f"{name}.yaml: {what}", f"{name}.yaml", data, check_scene)
    run.verdict()


def test_fuzz_urdfs(tmp_path):
    run = Run(tmp_path)
    originals = {name: (DATA / "robots" / name).read_bytes() for name, _ in URDFS}
    for seed in range(N_URDF):
        name, tool_frame = URDFS[seed % len(URDFS)]
        data, what = mutate_urdf(random.Random(seed), originals[name])
        run.case(seed, f"{name}: {what}", name, data, check_urdf(tool_frame))
    run.verdict()


def test_fuzz_robot_files(tmp_path):
    # objsearch_mm.yaml names its URDF by a relative path: made absolute, so that the copy in tmp_path finds it.
    original = (DATA / "robots" / "objsearch_mm.yaml").read_bytes().replace(
        b"urdf: objsearch_mm.urdf", b"urdf: " + os.fsencode(DATA / "robots" / "objsearch_mm.urdf"))
    run = Run(tmp_path)
    for seed in range(N_ROBOT_FILE):
        data, what = mutate_yaml(random.Random(seed), original)
        run.case(seed, f"objsearch_mm.yaml: {what}", "objsearch_mm.yaml", data, check_urdf(""))
    run.verdict()


# ---- the command line: a few cases, each a process -----------------------------

CLI = [sys.executable, "-m", "objsearch"]


def _mutated_problem(folder: pathlib.Path, command: str, seed: int, stream: int):
    """A shipped problem mutated with seed stream + seed, alone in its own folder: (path, what)."""
    name = PROBLEMS[seed % len(PROBLEMS)]
    data, what = mutate_json(random.Random(stream + seed), (DATA / "problems" / f"{name}.json").read_bytes())
    d = folder / f"{command}{seed}"
    d.mkdir()
    (d / f"{name}.json").write_bytes(data)
    return d / f"{name}.json", f"{command} {name}.json: {what}"


def cli_cases(folder: pathlib.Path, plans):
    """(seed, what, argv, the mutated file, the output file or None, the exit statuses of a valid result)."""
    cases = []
    for seed in range(8):
        f, what = _mutated_problem(folder, "validate", seed, 10_000)
        cases.append((seed, what, ["validate", f], f, None, {0}))
    for seed in range(6):
        f, what = _mutated_problem(folder, "plan", seed, 20_000)
        cases.append((seed, what, ["plan", f, "--json", "--time-limit", "3"], f, None, {0, 1}))
    for seed in range(5):
        name, _, text = plans[seed % len(plans)]
        data, what = mutate_json(random.Random(30_000 + seed), text)
        d = folder / f"evaluate{seed}"
        d.mkdir()
        (d / "plan.json").write_bytes(data)
        cases.append((seed, f"evaluate {name}: plan {what}",
                      ["evaluate", DATA / "problems" / f"{name}.json", d / "plan.json"], d / "plan.json", None, {0}))
    # build -o: only scenes that fail to load (a valid one would build, seconds each); nothing may be written.
    seed = 40_000
    while sum(1 for c in cases if c[2][0] == "build") < 5:
        name = SCENES[seed % len(SCENES)]
        data, what = mutate_yaml(random.Random(seed), (DATA / "scenes" / f"{name}.yaml").read_bytes())
        d = folder / f"build{seed}"
        d.mkdir()
        (d / f"{name}.yaml").write_bytes(data)
        try:
            objsearch.load_scene(d / f"{name}.yaml")
        except objsearch.Error:
            cases.append((seed, f"build {name}.yaml: {what}",
                          ["build", d / f"{name}.yaml", "-o", d / "out.json", "--quiet"], d / f"{name}.yaml",
                          d / "out.json", set()))
        seed += 1
    return cases


def cli_verdict(case) -> str:
    seed, what, argv, path, output, valid = case
    start = time.monotonic()
    try:
        r = subprocess.run(CLI + [str(a) for a in argv], capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return f"seed {seed} ({what}): hung (60 s)"
    elapsed = time.monotonic() - start
    problem = ""
    lines = r.stderr.strip().splitlines()
    if r.returncode < 0:
        problem = f"killed by signal {-r.returncode}"
    elif "Traceback" in r.stderr:
        problem = f"traceback: {r.stderr[-400:]!r}"
    elif r.returncode == 2:
        if len(lines) != 1:
            problem = f"exit 2 with {len(lines)} lines on stderr: {r.stderr[:400]!r}"
        elif not lines[0].startswith("objsearch: error: ") or str(path) not in lines[0]:
            problem = f"the error does not name {path.name}: {lines[0][:300]!r}"
        elif output is not None and output.exists():
            problem = f"failed and wrote {output.name}"
    elif r.returncode in valid:
        if argv[0] == "plan" and r.returncode == 1 and r.stderr.startswith("objsearch: no plan: "):
            # --time-limit counts the whole command: it can pass while loading.
            if len(lines) != 1 or "time-limit" not in lines[0]:
                problem = f"exit 1 without a plan, stderr {r.stderr[:300]!r}"
        elif argv[0] == "plan":  # a plan, even without steps (exit 1 then)
            try:
                steps = json.loads(r.stdout).get("steps")
            except ValueError:
                problem = f"exit {r.returncode} without a JSON plan: {r.stdout[:200]!r}"
            else:
                if (r.returncode == 1) != (not steps):
                    problem = f"exit {r.returncode} with {len(steps or [])} steps"
    else:
        problem = f"exit {r.returncode}: {r.stderr[-300:]!r}"
    left = sorted(p.name for p in path.parent.iterdir() if p != path and p != output)
    if left:
        problem = (problem + "; " if problem else "") + f"left files behind: {left}"
    if elapsed > 20:
        problem = (problem + "; " if problem else "") + f"took {elapsed:.1f} s"
    return f"seed {seed} ({what}): {problem}" if problem else ""


def test_fuzz_cli(tmp_path, plans):
    cases = cli_cases(tmp_path, plans)
    assert len(cases) == 24
    with ThreadPoolExecutor(max_workers=2) as pool:  # processes: two at a time on a 2-core machine
        verdicts = list(pool.map(cli_verdict, cases))
    failures = [v for v in verdicts if v]
    assert not failures, f"{len(failures)} command lines failed:\n" + "\n".join(failures)
