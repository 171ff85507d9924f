"""The manylinux wheel (scripts/wheel.sh) installs into a fresh venv and
plans from its bundled data with nothing from the build machine: with
LD_LIBRARY_PATH unset, every shared library that importing objsearch and
building and planning a scene maps (read from /proc/self/maps) is either
inside the venv (the wheel's objsearch.libs/, numpy's) or one of the
system libraries the manylinux policy lets a wheel assume (glibc's, the C++
runtime, zlib). Slow (~1 min): it builds the wheel (from the build tree that
setup.sh keeps, so nothing is recompiled) and a venv."""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

# manylinux's system libraries (auditwheel's policy list, by soname): present
# on every manylinux system, so a wheel links them rather than bundling them.
SYSTEM = ("libc.so", "libm.so", "libdl.so", "librt.so", "libpthread.so", "ld-linux", "libgcc_s.so", "libstdc++.so",
          "libutil.so", "libresolv.so", "libnsl.so", "libcrypt.so", "libz.so")

PROBE = r'''
import importlib, json, os, sys
def libraries():
    with open("/proc/self/maps") as f:
        return {line.split()[-1] for line in f if ".so" in line.split()[-1]}
# The interpreter's own extension modules first (lib-dynload: zlib, _ctypes,
# _bz2, ... with the system libraries they link), and numpy and tqdm: what
# appears after that is what objsearch loads.
dynload = next(p for p in sys.path if os.path.basename(p) == "lib-dynload")  # the base interpreter's, in a venv
for name in sorted(os.listdir(dynload)):
    try:
        importlib.import_module(name.split(".")[0])
    except Exception:
        pass
import numpy, tqdm
before = libraries()
import objsearch
scene = objsearch.load_scene(objsearch.data.scene("shelf"))
problem, report = objsearch.build_problem(scene)
plan = objsearch.plan(problem, "astar")
check = objsearch.evaluate(problem, plan)
print(json.dumps({"new": sorted(libraries() - before), "package": objsearch.__file__,
                  "cost": plan.cost, "evaluated": check["cost"], "steps": len(plan.steps),
                  "data": str(objsearch.data.root())}))
'''


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    if shutil.which("auditwheel", path=os.path.dirname(sys.executable)) is None:
        pytest.skip("auditwheel is not installed beside this Python (scripts/setup.sh installs it)")
    out = tmp_path_factory.mktemp("wheelhouse")
    r = subprocess.run(["bash", str(ROOT / "scripts/wheel.sh"), str(out)], capture_output=True, text=True,
                       env={**os.environ, "PYTHON": sys.executable})
    assert r.returncode == 0, r.stderr[-3000:]
    return pathlib.Path(r.stdout.strip().splitlines()[-1])


def test_the_wheel_is_manylinux_and_carries_data_and_notices(wheel):
    assert "manylinux" in wheel.name, wheel.name
    names = zipfile.ZipFile(wheel).namelist()
    for f in ["objsearch/data/scenes/home-pomaria2.yaml", "objsearch/data/problems/two-shelves.json",
              "objsearch/data/robots/objsearch_mm.urdf", "objsearch/data/meshes/tray.stl"]:
        assert f in names, f
    assert any(n.startswith("objsearch.libs/libembree") for n in names)
    assert any(n.endswith(".dist-info/licenses/NOTICE") for n in names)
    assert any(n.endswith(".dist-info/licenses/LICENSE") for n in names)
    # The project's metadata, as PyPI would show it: licence, classifiers and the README as its description.
    meta = zipfile.ZipFile(wheel).read(next(n for n in names if n.endswith(".dist-info/METADATA"))).decode()
    assert "License: BSD-3-Clause" in meta or "License-Expression: BSD-3-Clause" in meta
    assert "Classifier: License :: OSI Approved :: BSD License" in meta
    assert "Description-Content-Type: text/markdown" in meta and "expected time to find the target" in meta


def test_a_fresh_venv_plans_from_bundled_data_with_only_the_wheels_libraries(wheel, tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    env = {k: v for k, v in os.environ.items() if k not in ("LD_LIBRARY_PATH", "PYTHONPATH", "LD_PRELOAD")}
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    r = subprocess.run([str(venv / "bin/python"), "-m", "pip", "install", "-q", str(wheel)], capture_output=True,
                       text=True, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    r = subprocess.run([str(venv / "bin/python"), "-c", PROBE], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr[-3000:]
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["package"].startswith(str(venv)), out["package"]  # not the checkout's
    assert out["data"].startswith(str(venv))
    assert out["steps"] > 0 and out["cost"] == pytest.approx(out["evaluated"], rel=1e-12)
    foreign = [lib for lib in out["new"]
               if not lib.startswith(str(venv)) and not any(os.path.basename(lib).startswith(s) for s in SYSTEM)]
    assert not foreign, f"loaded from outside the wheel: {foreign}"
    # And the libraries that do the work are the wheel's own copies.
    ours = [lib for lib in out["new"] if "objsearch.libs" in lib]
    assert any("embree" in lib for lib in ours) and any("ompl" in lib for lib in ours), ours
    # Statically too (a library the interpreter had already mapped would not
    # show above): auditwheel finds the wheel consistent with its manylinux tag.
    show = subprocess.run([os.path.join(os.path.dirname(sys.executable), "auditwheel"), "show", str(wheel)],
                          capture_output=True, text=True)
    assert show.returncode == 0, show.stderr
    tag = wheel.name.split("-")[-1][: -len(".whl")]
    assert f"is consistent with the following platform tag: \"{tag}\"" in " ".join(show.stdout.split()), show.stdout
    # The command line, from the bundled data by name.
    r = subprocess.run([str(venv / "bin/objsearch"), "plan", "--example", "two-shelves", "--json"],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["status"] == "optimal"
