#!/usr/bin/env bash
# Runs every test: sets up (scripts/setup.sh --no-run), builds the C++ tests in
# build/tests and runs them with ctest, then runs pytest on tests/python.
# Both suites run even if the first fails; exits non-zero if either failed.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

say() { echo "objsearch test: $*"; }

bash "$ROOT/scripts/setup.sh" --no-run

PY="$ROOT/.venv/bin/python"
BUILD="$ROOT/build/tests"
PYBIND11_DIR="$("$PY" -m pybind11 --cmakedir)"

# A tree configured with another generator cannot be reconfigured with Ninja.
if [[ -f "$BUILD/CMakeCache.txt" ]] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=Ninja' "$BUILD/CMakeCache.txt"; then
  say "removing $BUILD (configured with another generator)"
  rm -rf "$BUILD"
fi

# ---- C++: configure, build, ctest -------------------------------------------
ctest_rc=0
say "configuring $BUILD"
if cmake -S "$ROOT" -B "$BUILD" -G Ninja --no-warn-unused-cli \
    -DCMAKE_BUILD_TYPE=Release \
    -DOBJSEARCH_BUILD_TESTS=ON \
    -Dpybind11_DIR="$PYBIND11_DIR" \
    -DPython_EXECUTABLE="$PY"; then
  say "building $BUILD"
  if cmake --build "$BUILD"; then
    say "running ctest"
    ctest --test-dir "$BUILD" --output-on-failure --no-tests=error -j2 || ctest_rc=$?
  else
    ctest_rc=$?
    say "C++ build failed (exit $ctest_rc)"
  fi
else
  ctest_rc=$?
  say "CMake configure failed (exit $ctest_rc)"
fi

# ---- Python: pytest -----------------------------------------------------------
say "running pytest"
pytest_rc=0
"$PY" -m pytest tests/python -q || pytest_rc=$?
if ((pytest_rc == 5)); then
  say "pytest collected no tests (exit 5): counted as a failure"
fi

# ---- report ---------------------------------------------------------------
status() { if (($1 == 0)); then echo "ok"; else echo "FAILED (exit $1)"; fi; }
say "C++ (ctest): $(status "$ctest_rc"); Python (pytest): $(status "$pytest_rc")"
if ((ctest_rc != 0 || pytest_rc != 0)); then
  exit 1
fi
