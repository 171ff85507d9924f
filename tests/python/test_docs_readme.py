"""Every snippet of README.md runs as written (tests/python/docs_snippets.py),
but for the few whose marker says why; the C++ one compiles and runs; the
paths they name exist; and what the page says of the marked ones holds."""
import csv
import glob
import os
import re
import shutil
import subprocess
import sys

import pytest

from docs_snippets import ROOT, blocks, environment, run, workdir

README = ROOT / "README.md"
BLOCKS = blocks(README)
RUNNABLE = [b for b in BLOCKS if b.runs]


@pytest.mark.parametrize("block", RUNNABLE, ids=str)
def test_block_runs_as_written(block, tmp_path):
    run(block, workdir(tmp_path))


def test_the_first_two_commands_are_set_up_and_test():
    first = BLOCKS[0]
    commands = [line.split("#")[0].strip() for line in first.code.splitlines()]
    assert commands == ["bash scripts/setup.sh", "bash scripts/test.sh"]
    assert first.skip  # they are the set-up and the suite themselves


def test_exclusions_are_few_and_said():
    skipped = [b for b in BLOCKS if b.skip]
    assert len(skipped) <= 4, [str(b) for b in skipped]
    # The page's own count of them is right.
    said = re.search(r"but for the (\w+) marked", README.read_text()).group(1)
    assert {"three": 3, "four": 4, "five": 5}[said] == len(skipped)


def test_paths_named_in_blocks_exist():
    """No placeholders: every repository path a block names is a real file."""
    named = {m for b in BLOCKS for m in re.findall(r"\b(?:data|examples|docs|scripts|bench)/[\w./-]*\w", b.code)}
    assert named
    missing = sorted(p for p in named if not (ROOT / p).exists())
    assert not missing, missing


def test_cluster_line_without_a_cluster_names_objsearchs_flag(tmp_path):
    """The marked bench block's claim: with no Ray cluster, --ray-address auto
    stops in one line that names objsearch's flag (not Ray's --address)."""
    pytest.importorskip("ray", reason="the Ray executor needs Ray: pip install 'objsearch[ray]'")
    line = next(line for b in BLOCKS for line in b.code.splitlines() if "--ray-address auto" in line)
    cwd = workdir(tmp_path)
    env = environment(cwd)
    env.pop("RAY_ADDRESS", None)
    env["RAY_TMPDIR"] = str(tmp_path / "ray")  # where Ray looks for a running cluster's address: none there
    r = subprocess.run(["bash", "-c", line], cwd=cwd, env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    lines = [x for x in r.stderr.splitlines() if x.strip()]
    assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert "--ray-address auto" in lines[0] and "no Ray cluster" in lines[0]
    assert "--address" not in lines[0].replace("--ray-address", "")
    out = line.split(" -o ", 1)[1].split()[0]
    assert not (cwd / out).exists(), f"the failed run left {out} behind"


def test_bad_input_is_one_line_and_status_2(tmp_path):
    """What the page says of bad input, on a copy of a bundled problem with one rule broken."""
    text = (ROOT / "data/problems/two-shelves.json").read_text().replace('"pick_time": 9.0', '"pick_time": -9.0')
    bad = tmp_path / "bad.json"
    bad.write_text(text)
    r = subprocess.run([sys.executable, "-m", "objsearch", "validate", str(bad)], capture_output=True, text=True)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and str(bad) in lines[0] and "objects[0].pick_time" in lines[0], r.stderr


def build_tree():
    """The core library and the generated headers of scripts/setup.sh's build (build/<wheel tag>)."""
    for lib in sorted(glob.glob(str(ROOT / "build" / "*" / "libobjsearch_core.a"))):
        generated = os.path.join(os.path.dirname(lib), "generated")
        if os.path.exists(os.path.join(generated, "objsearch", "version.hpp")):
            return lib, generated
    return None


def test_cpp_block_compiles_and_runs(tmp_path):
    (cpp,) = [b for b in BLOCKS if b.lang == "cpp"]
    found = build_tree()
    compiler = shutil.which("c++")
    if not found or not compiler:
        pytest.skip("needs scripts/setup.sh's build tree (build/<wheel tag>/libobjsearch_core.a) and a C++ compiler")
    lib, generated = found
    src = tmp_path / "plan_default.cpp"
    src.write_text(cpp.code)
    exe = tmp_path / "plan_default"
    c = subprocess.run([compiler, "-std=c++17", "-I", str(ROOT / "include"), "-I", generated, str(src), lib,
                        "-pthread", "-lz", "-o", str(exe)], capture_output=True, text=True, timeout=300)
    assert c.returncode == 0, c.stderr
    r = subprocess.run([str(exe)], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    # The same problem and planner through Python: the same expected time.
    import objsearch

    expected = objsearch.plan(objsearch.load_problem(str(ROOT / "data/problems/default.json")), "astar").expected_time
    m = re.fullmatch(r"astar: expected time ([0-9.e+-]+) s\n", r.stdout)
    assert m and float(m.group(1)) == pytest.approx(expected, rel=1e-5), r.stdout


def test_small_bench_writes_what_its_comment_says(tmp_path):
    """'2 tabletops of 4 objects, 8 rows': 2 seeds x 4 planners of dogar-sec6."""
    line = next(line for b in RUNNABLE for line in b.code.splitlines() if line.startswith("objsearch bench"))
    m = re.search(r"# (\d+) tabletops of (\d+) objects, (\d+) rows", line)
    assert m, line
    cwd = workdir(tmp_path)
    subprocess.run(["bash", "-c", line], cwd=cwd, env=environment(cwd), check=True, capture_output=True, timeout=120)
    out = re.search(r"-o (\S+)", line).group(1)
    with open(cwd / out) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == int(m.group(3))
    assert len({r["scene"] for r in rows}) == int(m.group(1))
    assert {r["objects"] for r in rows} == {m.group(2)}
