"""The shipped stubs are pybind11-stubgen's output for the built module,
stubtest finds nothing wrong with them, mypy --strict passes the package
(and examples/), and every keyword name a stub gives works at run time."""
import ast
import importlib.util
import inspect
import os
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

import objsearch
from objsearch import _core

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKAGE = pathlib.Path(objsearch.__file__).parent  # what runs: the source tree's, or an install
SOURCE = ROOT / "python" / "objsearch"  # what is checked: the stubs and code in the repository
STUBS = SOURCE / "_core"
ALLOWLIST = ROOT / "tests" / "python" / "stubtest-allowlist.txt"
TOOLS = all(importlib.util.find_spec(m) for m in ("mypy", "pybind11_stubgen"))
needs_tools = pytest.mark.skipif(not TOOLS, reason="needs the typing extra: pip install 'objsearch[typing]'")
# The module imported from where pytest imports it; types read from the repository.
ENV = dict(os.environ, PYTHONPATH=os.pathsep.join([str(PACKAGE.parent)] + [p for p in sys.path if p]),
           MYPYPATH=str(SOURCE.parent))


def load_stubs_script():
    spec = importlib.util.spec_from_file_location("stubs", ROOT / "scripts" / "stubs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_stubs_are_shipped_with_py_typed():
    for package in {PACKAGE, SOURCE}:  # an install has them too
        assert (package / "py.typed").exists()
        assert sorted(f.name for f in (package / "_core").glob("*.pyi")) == ["__init__.pyi", "generators.pyi"]


@needs_tools
def test_committed_stubs_are_what_stubgen_makes_now():
    stubs = load_stubs_script()
    assert stubs.differing(stubs.generate(), stubs.committed()) == [], "run: python scripts/stubs.py"


@needs_tools
def test_stubtest_finds_no_error():
    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "objsearch._core", "--allowlist", str(ALLOWLIST)],
                       capture_output=True, text=True, env=ENV, cwd=ROOT)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]


@needs_tools
def test_mypy_strict_on_the_package_and_examples():
    targets = [str(SOURCE)] + [str(ROOT / "examples")] * (ROOT / "examples").is_dir()
    r = subprocess.run([sys.executable, "-m", "mypy", "--strict", *targets], capture_output=True, text=True, env=ENV,
                       cwd=ROOT)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]


# ---- keyword names: every parameter a stub names, passed by that name ----

def stub_defs():
    """(owner class name or None, FunctionDef) of every function and method in the stubs."""
    for f in sorted(STUBS.glob("*.pyi")):
        module = None if f.name == "__init__.pyi" else f.stem
        for node in ast.parse(f.read_text()).body:
            if isinstance(node, ast.FunctionDef):
                yield module, None, node
            elif isinstance(node, ast.ClassDef):
                for item in node.body:
                    if isinstance(item, ast.FunctionDef):
                        yield module, node.name, item


def decorators(fn):
    return {ast.unparse(d) for d in fn.decorator_list}


def sample(annotation, tmp_path, things):
    """A value of the annotated type (the first of a union), good enough to
    get past argument binding: a bad value then raises its own error."""
    text = annotation
    if text.endswith("| None") or text == "None":
        return None
    first = text.split(" | ")[0]
    if "os.PathLike" in text:
        return str(tmp_path / "no-such-folder" / "file")  # nothing is written by accident
    for name, value in things.items():
        if first == name:
            return value
    if first.startswith(("collections.abc.Sequence", "list[", "typing.Sequence")):
        return []
    if first.startswith("collections.abc.Callable"):
        return lambda *args: None
    if first.startswith("dict["):
        return {}
    if first.startswith("tuple["):
        return (np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int32))
    if "ArrayLike" in first:
        return np.zeros(3)
    return {"str": "x", "bool": False, "typing.SupportsInt": 1, "typing.SupportsFloat": 1.0, "float": 1.0, "int": 1,
            "typing.Any": {}, "object": 0}[first]


def keyword_call(fn, tmp_path, things):
    """{name: value} for every parameter but self: the stub's default when it
    is a literal, else a sample of its type."""
    args = fn.args
    params = args.posonlyargs + args.args
    defaults = [None] * (len(params) - len(args.defaults)) + list(args.defaults)
    pairs = list(zip(params, defaults)) + list(zip(args.kwonlyargs, args.kw_defaults))
    assert not args.posonlyargs, f"{fn.name}: positional-only parameters have no keyword names"
    out = {}
    for i, (a, default) in enumerate(pairs):
        if i == 0 and a.arg in ("self", "cls") and a in args.args:
            continue
        try:
            out[a.arg] = ast.literal_eval(default)
        except (ValueError, SyntaxError, TypeError):
            out[a.arg] = sample(ast.unparse(a.annotation), tmp_path, things)
    return out


@pytest.fixture(scope="module")
def things(problems_dir_module):
    problem = objsearch.load_problem(problems_dir_module / "default.json")
    scene = _core.generators.tabletop_scene(1, 2)
    _, report = _core.build_problem(scene, robot="simple", threads=1)
    plan = objsearch.plan(problem, "greedy")
    info = next(i for i in objsearch.planners() if i.parameters)
    session = _core.SearchSession(problem, planner="greedy")
    return {"SearchSession": session, "Action": session.next_step(), "Problem": problem, "Plan": plan, "Scene": scene, "RobotModel": _core.RobotModel.default_robot(),
            "BuildOptions": _core.BuildOptions(), "BuildReport": report, "PlannerInfo": info,
            "ParameterInfo": info.parameters[0], "Status": _core.Status.optimal,
            "StopReason": _core.StopReason.none, "Step": plan.steps[0], "PlanStats": plan.stats,
            "RayScene": _core.RayScene([]), "HiddenWorld": _core.HiddenWorld(scene, robot="simple"),
            "ProblemBuilder": _core.ProblemBuilder(scene, robot="simple", threads=1),
            "Improvement": objsearch.plan(problem, "omega2-arastar", time_limit=5).improvements[0]}


@pytest.fixture(scope="module")
def problems_dir_module():
    return ROOT / "data" / "problems"


#: pybind11's pickling hook of an enum: called with a value, it changes the
#: shared member itself (Status.optimal would stop being optimal)
MUTATES = {"__setstate__"}
BINDING_FAILED = ("incompatible function arguments", "unexpected keyword argument", "got multiple values",
                  "missing a required argument", "missing required")


def runtime_callables():
    """(submodule, class, name) of every public function and method the
    extension has (and __init__ where a constructor is bound), from the
    module itself rather than from the stubs."""
    out = set()
    for module, owner in ((None, _core), ("generators", _core.generators)):
        for name, value in vars(owner).items():
            if name.startswith("_"):
                continue
            if isinstance(value, type):
                for member, attr in vars(value).items():
                    if isinstance(attr, property) or (member.startswith("_") and member != "__init__"):
                        continue
                    if member == "__init__" and "No constructor defined" in _no_constructor_message(value):
                        continue
                    if callable(attr) or isinstance(attr, staticmethod):
                        out.add((module, name, member))
            elif callable(value):
                out.add((module, None, name))
    return out


def _no_constructor_message(cls):
    try:
        cls.__new__(cls).__init__()
    except TypeError as e:
        return str(e)
    except Exception:
        pass
    return ""


def test_every_keyword_name_in_the_stubs_works(tmp_path, things):
    called = set()
    for module, cls, fn in stub_defs():
        deco = decorators(fn)
        if fn.name in MUTATES or "property" in deco or any(d.endswith(".setter") for d in deco):
            continue
        kwargs = keyword_call(fn, tmp_path, things)
        owner = getattr(_core, module) if module else _core
        if cls is None:
            target = getattr(owner, fn.name)
        elif fn.name == "__init__":
            target = getattr(owner, cls)
        elif "staticmethod" in deco:
            target = getattr(getattr(owner, cls), fn.name)
        else:
            assert cls in things, f"{cls}.{fn.name}: add an instance of {cls} to the things fixture"
            target = getattr(things[cls], fn.name)
        try:
            target(**kwargs)
        except TypeError as e:
            if any(s in str(e) for s in BINDING_FAILED):
                pytest.fail(f"{cls or module or '_core'}.{fn.name}(**{sorted(kwargs)}) does not bind: {e}")
        except Exception:
            pass  # bound: the sample values were then refused for their own reasons
        called.add((module, cls, fn.name))
    assert runtime_callables() - called == set()  # every one was called


def test_paths_may_be_pathlike(tmp_path, problems_dir):
    problem = objsearch.load_problem(problems_dir / "default.json")
    objsearch.save_problem(problem, tmp_path / "p.json")
    assert objsearch.load_problem(tmp_path / "p.json").to_dict() == problem.to_dict()
    plan = objsearch.plan(problem, "greedy")
    (tmp_path / "plan.json").write_text(plan.to_json())
    assert objsearch.load_plan(problem, tmp_path / "plan.json").step_pairs() == plan.step_pairs()
    scene_file = ROOT / "data" / "scenes" / "tabletop.yaml"
    assert objsearch.load_scene(scene_file, [ROOT / "data"]).name == objsearch.load_scene(str(scene_file)).name
    srdf = next(f for d in objsearch.robot_data_paths() for f in sorted(pathlib.Path(d).glob("**/*.srdf")))
    assert objsearch.read_srdf(srdf) == objsearch.read_srdf(str(srdf))
    robot_file = ROOT / "data" / "robots" / "ur5_mobile.yaml"
    assert objsearch.RobotModel.load(robot_file).name == objsearch.RobotModel.load(str(robot_file)).name


def test_signatures_name_their_parameters():
    # pybind11 names an unnamed parameter arg0, arg1, ... and an unparsed
    # signature (*args, **kwargs): none is left, but in property setters
    # (assigned, never called with keywords).
    unnamed = []
    for _, cls, fn in stub_defs():
        if any(d.endswith(".setter") for d in decorators(fn)):
            continue
        a = fn.args
        names = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]
        if any(re.fullmatch(r"arg\d+", n) for n in names) or a.vararg or a.kwarg:
            unnamed.append(f"{cls}.{fn.name}" if cls else fn.name)
    assert unnamed == []


def test_build_problem_is_annotated():
    hints = inspect.get_annotations(objsearch.build_problem, eval_str=True)
    assert set(hints) == set(inspect.signature(objsearch.build_problem).parameters) | {"return"}


@needs_tools
def test_mypy_reads_the_stubs(tmp_path):
    # Right calls pass and a wrong keyword is caught, so the stubs (not Any) are what mypy sees.
    good = tmp_path / "good.py"
    good.write_text("import pathlib\nimport objsearch\n"
                    "problem = objsearch.load_problem(pathlib.Path('p.json'), time_limit=1.0)\n"
                    "again: objsearch.Problem = problem.with_cell_weights(weights=problem.cell_weights)\n"
                    "built, report = objsearch.build_problem(pathlib.Path('s.yaml'), progress=True)\n"
                    "lost: float = report.share_lost\n")
    bad = tmp_path / "bad.py"
    bad.write_text("import objsearch\nproblem = objsearch.load_problem('p.json')\n"
                   "problem.with_cell_weights(weightz=problem.cell_weights)\n")
    run = [sys.executable, "-m", "mypy", "--strict"]
    r = subprocess.run(run + [str(good)], capture_output=True, text=True, env=ENV, cwd=ROOT)
    assert r.returncode == 0, r.stdout
    r = subprocess.run(run + [str(bad)], capture_output=True, text=True, env=ENV, cwd=ROOT)
    assert r.returncode == 1 and 'Unexpected keyword argument "weightz"' in r.stdout, r.stdout
