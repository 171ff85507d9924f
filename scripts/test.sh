#!/usr/bin/env bash
# Runs every test: sets up (scripts/setup.sh --no-run), builds the C++ tests in
# build/tests and runs them with ctest, then runs pytest on tests/python.
# Both suites run even if the first fails; exits non-zero if either failed.
#
# Usage: scripts/test.sh [--sanitize]
#   --sanitize  instead: build the library and the C++ tests with
#               AddressSanitizer and UndefinedBehaviorSanitizer
#               (-DOBJSEARCH_SANITIZE=address,undefined, RelWithDebInfo) in
#               build/sanitize and run ctest there; a leak, a memory error or
#               any undefined behaviour fails the test it happens in.
#               Suppressions for third-party libraries' own defects:
#               tests/sanitizers/. Then the fuzz suite
#               (tests/python/test_fuzz.py) against the sanitized extension,
#               with the sanitizer runtime preloaded into the (unsanitized)
#               interpreter; leak checks off there (CPython keeps its
#               objects at exit on purpose).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

SANITIZE=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) SANITIZE=1 ;;
    -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "objsearch test: unknown argument: $arg (try --help)" >&2; exit 2 ;;
  esac
done

say() { echo "objsearch test: $*"; }

bash "$ROOT/scripts/setup.sh" --no-run

PY="$ROOT/.venv/bin/python"
BUILD="$ROOT/build/tests"
PYBIND11_DIR="$("$PY" -m pybind11 --cmakedir)"

# ---- --sanitize: C++ suite under ASan + UBSan, nothing else --------------------
if ((SANITIZE)); then
  BUILD="$ROOT/build/sanitize"
  SUPP="$ROOT/tests/sanitizers"
  if [[ -f "$BUILD/CMakeCache.txt" ]] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=Ninja' "$BUILD/CMakeCache.txt"; then
    say "removing $BUILD (configured with another generator)"
    rm -rf "$BUILD"
  fi
  say "configuring $BUILD (AddressSanitizer + UndefinedBehaviorSanitizer)"
  cmake -S "$ROOT" -B "$BUILD" -G Ninja --no-warn-unused-cli \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DOBJSEARCH_BUILD_TESTS=ON \
    -DOBJSEARCH_BUILD_PYTHON=ON \
    -DOBJSEARCH_SANITIZE=address,undefined \
    -Dpybind11_DIR="$PYBIND11_DIR" \
    -DPython_EXECUTABLE="$PY"
  say "building $BUILD"
  cmake --build "$BUILD"
  export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$SUPP/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$SUPP/ubsan.supp"
  say "running ctest under ASan + UBSan (several times slower than the plain suite)"
  rc=0
  ctest --test-dir "$BUILD" --output-on-failure --no-tests=error -j2 || rc=$?
  if ((rc == 0)); then say "C++ (ctest, sanitized): ok"; else say "C++ (ctest, sanitized): FAILED (exit $rc)"; fi
  # The package with the sanitized extension, staged outside the source tree.
  STAGE="$BUILD/python-stage"
  rm -rf "$STAGE" && mkdir -p "$STAGE"
  cp -r "$ROOT/python/objsearch" "$STAGE/objsearch"
  find "$BUILD" -maxdepth 2 -name "_core*.so" -exec cp {} "$STAGE/objsearch/" \;
  cp -r "$ROOT/data/." "$STAGE/objsearch/data/"  # as an install lays it out (objsearch.data)
  say "running the fuzz suite against the sanitized extension"
  fuzz_rc=0
  # libstdc++ preloaded too: ASan finds the real __cxa_throw only in a library
  # loaded before it starts (else its interceptor aborts at the first throw).
  ASAN_OPTIONS="detect_leaks=0:halt_on_error=1" \
  LD_PRELOAD="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libstdc++.so)" PYTHONPATH="$STAGE" \
    "$PY" -m pytest tests/python/test_fuzz.py -q -p no:cacheprovider || fuzz_rc=$?
  if ((fuzz_rc == 0)); then say "fuzz suite (sanitized): ok"; else say "fuzz suite (sanitized): FAILED (exit $fuzz_rc)"; fi
  if ((rc == 0)); then rc=$fuzz_rc; fi
  exit "$rc"
fi

# A tree configured with another generator cannot be reconfigured with Ninja.
if [[ -f "$BUILD/CMakeCache.txt" ]] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=Ninja' "$BUILD/CMakeCache.txt"; then
  say "removing $BUILD (configured with another generator)"
  rm -rf "$BUILD"
fi

# ---- C++: configure, build, ctest -------------------------------------------
ctest_rc=0
say "configuring $BUILD"
# The wheel tree's compiler (scikit-build-core picks g++), so that ccache,
# when installed, serves this tree's library objects from the wheel's build
# (it hashes the compiler's name: c++ and g++ never share an entry).
CXX_ARGS=()
WHEEL_CXX="$(sed -n 's/^CMAKE_CXX_COMPILER:FILEPATH=//p' "$ROOT"/build/cp*/CMakeCache.txt 2>/dev/null | head -1 || true)"
if [[ -n "$WHEEL_CXX" ]]; then CXX_ARGS=(-DCMAKE_CXX_COMPILER="$WHEEL_CXX"); fi
if cmake -S "$ROOT" -B "$BUILD" -G Ninja --no-warn-unused-cli \
    -DCMAKE_BUILD_TYPE=Release \
    "${CXX_ARGS[@]}" \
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
