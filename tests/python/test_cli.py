"""The objsearch command line, including every validation rule."""
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

import objsearch

CLI = [sys.executable, "-m", "objsearch"]
ROOT = pathlib.Path(__file__).resolve().parents[2]


def run(*args, **kw):
    return subprocess.run(CLI + [str(a) for a in args], capture_output=True, text=True, **kw)


def test_plan_json_then_evaluate(tmp_path, problems_dir):
    r = run("plan", problems_dir / "default.json", "--planner", "astar", "--json")
    assert r.returncode == 0, r.stderr
    plan = json.loads(r.stdout)
    assert plan["format"] == "objsearch.plan/1" and plan["status"] == "optimal"
    f = tmp_path / "plan.json"
    f.write_text(r.stdout)
    e = run("evaluate", problems_dir / "default.json", f, "--json")
    assert e.returncode == 0, e.stderr
    assert json.loads(e.stdout)["cost"] == pytest.approx(plan["cost"], rel=1e-12)


def test_plan_without_a_plan_says_so(problems_dir, capsys):
    from objsearch import cli
    problem = objsearch.load_problem(str(problems_dir / "default.json"))
    plan = objsearch.plan(problem, "astar", max_expansions=1)  # Dogar's A*: no first plan of its own
    assert plan.status == "timeout" and not plan.steps
    cli._print_plan(problem, plan)
    out = capsys.readouterr().out
    assert "no plan found (timeout)" in out and "expected time" not in out
    found = objsearch.plan(problem, "astar")
    cli._print_plan(problem, found)
    assert "expected time to find the target" in capsys.readouterr().out


def test_plan_human_output(problems_dir):
    r = run("plan", problems_dir / "dogar-fig3-accessibility.json", "--planner", "astar")
    assert r.returncode == 0
    assert "expected time to find the target: 2.14286 s" in r.stdout
    assert r.stdout.index("pick A") < r.stdout.index("pick B") < r.stdout.index("pick C")


def test_planners_command():
    r = run("planners")
    assert r.returncode == 0
    for name in ("random", "greedy", "astar", "connected-components", "exact"):
        assert name in r.stdout


def test_illegal_plan_is_a_one_line_error(tmp_path, problems_dir):
    f = tmp_path / "bad.json"
    f.write_text(json.dumps({"format": "objsearch.plan/1", "steps": [{"action": "pick", "object": "box"}]}))
    r = run("evaluate", problems_dir / "two-shelves.json", f)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.stderr
    assert str(f) in lines[0] and "cannot pick 'box'" in lines[0]


def test_wrong_planner_for_problem_names_file(problems_dir):
    r = run("plan", problems_dir / "two-shelves.json", "--planner", "greedy")
    assert r.returncode == 2
    assert "two-shelves.json" in r.stderr and "use one of exact" in r.stderr


def test_missing_file(tmp_path):
    r = run("validate", tmp_path / "nope.json")
    assert r.returncode == 2
    assert "nope.json: cannot open problem file" in r.stderr


def validation_cases():
    import pathlib
    path = pathlib.Path(__file__).resolve().parents[2] / "data" / "validation" / "cases.json"
    return json.loads(path.read_text())


@pytest.mark.parametrize("case", validation_cases(), ids=lambda c: c["rule"])
def test_every_validation_rule_through_the_cli(tmp_path, case):
    f = tmp_path / "problem.json"
    problem = case["problem"]
    f.write_text(problem if isinstance(problem, str) else json.dumps(problem))
    r = run("validate", f)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert "Traceback" not in r.stderr
    assert str(f) in lines[0]
    assert case["expect"] in lines[0]


def test_valid_problem_validates(problems_dir):
    r = run("validate", problems_dir / "mobile-small.json")
    assert r.returncode == 0
    assert "228 cells in 10 groups" in r.stdout


def test_ctrl_c_stops_planning_cleanly(tmp_path):
    from test_api import hard_problem
    p = hard_problem()
    f = tmp_path / "hard.json"
    objsearch.save_problem(p, str(f))
    proc = subprocess.Popen(CLI + ["plan", str(f), "--planner", "astar", "--set", "heuristic=dogar",
                                   "--set", "prune_irrelevant=0"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(1.5)  # well into the search
    assert proc.poll() is None
    start = time.monotonic()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=20)
    assert time.monotonic() - start < 5
    assert proc.returncode == 130
    assert "interrupted" in err and "Traceback" not in err


def test_planners_as_json_match_the_api():
    import objsearch

    r = run("planners", "--json")
    assert r.returncode == 0, r.stderr
    listed = json.loads(r.stdout)
    assert [p["name"] for p in listed] == [p.name for p in objsearch.planners()]
    assert all({"name", "parameters"} <= set(p) for p in listed)


def test_an_empty_planner_name_is_an_error_not_the_default(problems_dir):
    import objsearch

    problem = objsearch.load_problem(problems_dir / "two-shelves.json")
    with pytest.raises(objsearch.Error, match="planner"):
        objsearch.plan(problem, "")
    r = run("plan", problems_dir / "two-shelves.json", "--planner", "")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr


def test_a_string_of_search_paths_is_refused(data_dir):
    import objsearch

    with pytest.raises(TypeError, match="list of folders"):
        objsearch.build_problem(data_dir / "scenes" / "tabletop.yaml", search_paths="abc")


def test_picture_without_matplotlib_is_one_line(tmp_path, data_dir):
    # A matplotlib that cannot be imported, first on the path.
    fake = tmp_path / "fake"
    (fake / "matplotlib").mkdir(parents=True)
    (fake / "matplotlib" / "__init__.py").write_text("raise ImportError('no matplotlib here')\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(fake)] + [p for p in sys.path if p]))
    r = subprocess.run(CLI + ["plan", str(data_dir / "scenes" / "tabletop.yaml"), "--picture", str(tmp_path / "p.png")],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.strip().splitlines()[-1] == "objsearch: error: --picture needs matplotlib: pip install 'objsearch[picture]'"
    assert not (tmp_path / "p.png").exists()


def test_file_names_with_nul_or_bytes_that_are_not_utf8(tmp_path, problems_dir):
    import objsearch

    with pytest.raises(objsearch.Error, match="contains a NUL character"):
        objsearch.load_problem(str(problems_dir / "two-shelves.json") + "\0junk")
    # A name that is not UTF-8 (argv gives it with surrogate escapes) is
    # opened as the bytes it is, and named in the error as \xNN.
    raw = os.fsencode(str(tmp_path)) + b"/caf\xff.json"
    with open(raw, "wb") as f:
        f.write((problems_dir / "two-shelves.json").read_bytes())
    assert objsearch.load_problem(os.fsdecode(raw)).num_cells > 0
    r = subprocess.run(CLI + ["validate", os.fsdecode(raw + b".missing")], capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "caf\\xff.json.missing" in r.stderr


def test_a_plan_field_error_names_file_and_field_once(tmp_path, problems_dir):
    plan = tmp_path / "plan.json"
    made = run("plan", problems_dir / "two-shelves.json", "--json", "--planner", "exact")
    assert made.returncode == 0, made.stderr
    data = json.loads(made.stdout)
    data["status"] = ["optimal"]
    plan.write_text(json.dumps(data))
    r = run("evaluate", problems_dir / "two-shelves.json", plan)
    assert r.returncode == 2
    assert r.stderr.strip() == f"objsearch: error: {plan}: status: must be a string, not array"


def test_memory_limit_on_the_command_line(problems_dir):
    tight = run("plan", problems_dir / "mobile-small.json", "--planner", "flat-astar", "--memory-limit", "0.001", "--json")
    assert tight.returncode == 1, tight.stderr  # no plan
    assert json.loads(tight.stdout)["status"] == "out_of_memory"
    roomy = run("plan", problems_dir / "mobile-small.json", "--planner", "flat-astar", "--memory-limit", "1000", "--json")
    assert json.loads(roomy.stdout)["status"] == "optimal"
    bad = run("plan", problems_dir / "mobile-small.json", "--memory-limit", "-1")
    assert bad.returncode == 2 and "memory_limit_mb must be >= 0" in bad.stderr


def test_threads_on_the_command_line(problems_dir):
    one = run("plan", problems_dir / "mobile-small.json", "--planner", "omega2-astar", "--threads", "1",
              "--set", "parallel_after=0", "--json")
    two = run("plan", problems_dir / "mobile-small.json", "--planner", "omega2-astar", "--threads", "2",
              "--set", "parallel_after=0", "--json")
    assert one.returncode == 0 and two.returncode == 0, one.stderr + two.stderr
    assert json.loads(one.stdout)["cost"] == pytest.approx(json.loads(two.stdout)["cost"], rel=1e-12)
    bad = run("plan", problems_dir / "mobile-small.json", "--threads", "-1")
    assert bad.returncode == 2 and "threads must be >= 0" in bad.stderr


def test_a_time_limit_the_build_used_up_says_so_in_one_line(tmp_path, data_dir):
    """--time-limit counts the whole command, a scene's build included: when
    the build leaves nothing, the one line says so and what to do (it used to
    be a timeout with no plan and no reason)."""
    scene = data_dir / "scenes/cabinet.yaml"
    r = run("plan", scene, "--time-limit", "0.01", "--json")  # a fresh cache: the build is in this command
    assert r.returncode == 1 and r.stdout == "", r.stdout
    lines = r.stderr.strip().splitlines()
    assert "passed while building it" in lines[-1] and "objsearch build" in lines[-1], r.stderr
    assert "Traceback" not in r.stderr
    # The build was kept: with time to plan, the next run is a cache hit.
    r = run("plan", scene, "--time-limit", "30")
    assert r.returncode == 0 and "expected time to find the target" in r.stdout, r.stderr
    assert "from the cache" in r.stderr


def test_the_time_limit_starts_with_the_command_not_with_a_wrapper_that_execs_it(problems_dir):
    """A script that works, then execs objsearch (scripts/setup.sh did): the
    process is the script's, but its earlier work is not the command's. The
    clock read /proc's process start, and the setup's build of a home was
    charged to its plan's --time-limit 10."""
    problem = problems_dir / "two-shelves.json"
    line = f"sleep 1.5; exec {sys.executable} -m objsearch plan {problem} --planner exact --time-limit 1 --json"
    r = subprocess.run(["bash", "-c", line], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["status"] == "optimal"


def test_hull_vertices_flag_is_for_urdf_robots_and_checked(tmp_path):
    """--hull-vertices goes with a plain URDF --robot (a robot file says it
    itself), and a value under 8 is refused by name; neither writes a file."""
    out = tmp_path / "x.json"
    r = run("build", "--example", "shelf", "--robot", "data/robots/tiago_pro.yaml", "--hull-vertices", "32",
            "-o", out, cwd=ROOT)
    assert r.returncode == 2
    assert "--hull-vertices" in r.stderr and "only with --robot URDF" in r.stderr
    urdf = ROOT / "data" / "robots" / "objsearch_mm.urdf"
    r = run("build", "--example", "shelf", "--robot", urdf, "--hull-vertices", "5", "-o", out, cwd=ROOT)
    assert r.returncode == 2
    assert "hull_vertices 5" in r.stderr and "at least 8" in r.stderr
    assert not out.exists()


def test_plan_stops_at_the_default_planning_limit_and_says_so(tmp_path, monkeypatch, capsys):
    from objsearch import cli
    from test_api import hard_problem
    f = tmp_path / "hard.json"
    objsearch.save_problem(hard_problem(), str(f))
    monkeypatch.setattr(cli, "DEFAULT_PLAN_TIME", 0.5)  # the hard problem takes far longer
    start = time.monotonic()
    code = cli.main(["plan", str(f), "--planner", "astar", "--set", "heuristic=dogar", "--set", "prune_irrelevant=0"])
    assert time.monotonic() - start < 10
    out = capsys.readouterr().out
    assert code == 1 and "no plan found (timeout)" in out
    assert "stopped at the default limit of 0.5 s" in out
    # An explicit limit: no such note; a bad one: a clear error.
    code = cli.main(["plan", str(f), "--planner", "astar", "--set", "heuristic=dogar", "--set", "prune_irrelevant=0",
                     "--time-limit", "0.5"])
    assert "default limit" not in capsys.readouterr().out
    with pytest.raises(SystemExit):
        cli.main(["plan", str(f), "--time-limit", "-1"])
    assert "expected seconds above 0 (or inf for no limit), not '-1'" in capsys.readouterr().err
