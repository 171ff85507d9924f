#!/usr/bin/env bash
# Sets up everything objsearch needs on a Debian 12 machine, then runs the
# main job.  Idempotent, and fast when nothing changed:
#   (a) Debian packages: installed with apt-get only when some are missing;
#   (b) .venv: created if missing; build/test deps pip-installed only when the
#       requirements list changed (stamp .venv/.objsearch-deps.sha256);
#   (c) `pip install --no-build-isolation .` only when the sources changed
#       (stamp .venv/.objsearch-build.sha256; scikit-build-core keeps its
#       build tree in build/<wheel_tag>, so rebuilds are incremental);
#   (d) unless --no-run: .venv/bin/objsearch build data/scenes/home-pomaria2.yaml
#       -o build/home-pomaria2.json (cached; minutes the first time), then
#       .venv/bin/objsearch plan data/scenes/home-pomaria2.yaml --time-limit 10
#       --picture plan.png (scene -> problem -> plan, and a top-down picture;
#       --time-limit counts the whole command, so the build comes first)
# Stamps are written only after the step they guard succeeded.
#
# Usage: scripts/setup.sh [--no-run] [--force]
#   --no-run  stop after (c)
#   --force   ignore the stamps: redo (b) and (c)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

RUN=1
FORCE=0
for arg in "$@"; do
  case "$arg" in
    --no-run) RUN=0 ;;
    --force) FORCE=1 ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "objsearch setup: unknown argument: $arg (try --help)" >&2; exit 2 ;;
  esac
done

say() { echo "objsearch setup: $*"; }

# Write "$2" to "$1" atomically (no half-written stamp on failure).
write_stamp() {
  local tmp="$1.tmp.$$"
  printf '%s\n' "$2" >"$tmp"
  mv -f "$tmp" "$1"
}

# ---- (a) Debian packages ----------------------------------------------------
APT_PACKAGES=(
  libeigen3-dev libfcl-dev libccd-dev libompl-dev libembree-dev
  liburdfdom-dev libassimp-dev catch2
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  cmake ninja-build nlohmann-json3-dev libyaml-cpp-dev libtinyxml2-dev libqhull-dev zlib1g-dev
  doxygen chromium
  ccache  # the tests' tree reuses the wheel's compiled objects (CMakeLists.txt, OBJSEARCH_CCACHE)
)
# One dpkg-query for all; unknown packages print nothing on stdout.
installed="$(dpkg-query -W -f='${Package} ${db:Status-Abbrev}\n' "${APT_PACKAGES[@]}" 2>/dev/null || true)"
missing=()
for p in "${APT_PACKAGES[@]}"; do
  if ! grep -qE "^${p} ii" <<<"$installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  say "installing Debian packages: ${missing[*]}"
  SUDO=()
  if [[ $(id -u) -ne 0 ]]; then SUDO=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${SUDO[@]}" apt-get update -qq
  "${SUDO[@]}" apt-get install -y -qq "${missing[@]}" </dev/null
else
  say "Debian packages present"
fi

# ---- (b) virtual environment and build/test deps -------------------------------
VENV="$ROOT/.venv"
PY="$VENV/bin/python"
# example-robot-data: the UR5 and Panda URDFs (with meshes) the robot tests read;
# ray: the benchmark runner's optional cluster executor, tested on a local Ray;
# sphinx: the Python API reference (docs/api/), which a test builds (doxygen, above, the C++ one);
# tqdm: progress bars; mypy, pybind11-stubgen (pinned: the _core stubs are its
# output), types-tqdm: the stub and type checks (pyproject's `typing` extra);
# auditwheel, patchelf: scripts/wheel.sh's manylinux wheel, which a test installs;
# meshcat: `objsearch view` (objsearch[view]), tested in Debian's chromium (above), headless.
REQUIREMENTS=(numpy pytest "pybind11>=3" "scikit-build-core>=1.2" matplotlib "example-robot-data==6.0.0" "ray==2.61.0"
              "sphinx==9.0.4" tqdm "mypy==2.4.1" "pybind11-stubgen==3.0.0" "types-tqdm==4.70.0.20261217"
              "auditwheel==6.8.2" "patchelf==0.17.2.1" "meshcat==0.3.2")
export PIP_DISABLE_PIP_VERSION_CHECK=1

if ! [[ -x "$PY" ]] || ! "$PY" -c 'import sys' >/dev/null 2>&1; then
  if [[ -e "$VENV" ]]; then
    say "removing broken $VENV"
    rm -rf "$VENV"
  fi
  say "creating $VENV"
  python3 -m venv "$VENV"
fi

DEPS_STAMP="$VENV/.objsearch-deps.sha256"
deps_hash="$({ "$PY" -c 'import sys; print(sys.version)'; printf '%s\n' "${REQUIREMENTS[@]}"; } | sha256sum | cut -d' ' -f1)"
if ((FORCE)) || [[ "$(cat "$DEPS_STAMP" 2>/dev/null || true)" != "$deps_hash" ]]; then
  say "pip install ${REQUIREMENTS[*]}"
  rm -f "$DEPS_STAMP"
  "$PY" -m pip install -q --progress-bar off "${REQUIREMENTS[@]}"
  write_stamp "$DEPS_STAMP" "$deps_hash"
else
  say "Python deps present"
fi

# ---- (c) build and install objsearch into the venv ------------------------------
BUILD_STAMP="$VENV/.objsearch-build.sha256"
SOURCES=()
# data/robots: the default robot URDF is compiled into the library.
for s in CMakeLists.txt pyproject.toml cmake include cpp bindings python data/robots; do
  [[ -e "$s" ]] && SOURCES+=("$s")
done
src_hash="$({
  echo "$deps_hash"
  find "${SOURCES[@]}" -type f ! -path '*/__pycache__/*' ! -name '*.pyc' ! -name '*.so' -print0 \
    | LC_ALL=C sort -z | xargs -0 -r sha256sum
} | sha256sum | cut -d' ' -f1)"
if ((FORCE)) || [[ "$(cat "$BUILD_STAMP" 2>/dev/null || true)" != "$src_hash" ]] \
   || ! [[ -x "$VENV/bin/objsearch" ]]; then
  say "building and installing objsearch (pip install --no-build-isolation .)"
  rm -f "$BUILD_STAMP"
  t0=$SECONDS
  "$PY" -m pip install -q --progress-bar off --no-build-isolation "$ROOT"
  write_stamp "$BUILD_STAMP" "$src_hash"
  say "objsearch installed ($((SECONDS - t0)) s)"
else
  say "objsearch up to date"
fi

# ---- (d) main job -------------------------------------------------------------
if ((RUN)); then
  say "running: objsearch build data/scenes/home-pomaria2.yaml -o build/home-pomaria2.json (cached)"
  mkdir -p build
  "$VENV/bin/objsearch" build data/scenes/home-pomaria2.yaml -o build/home-pomaria2.json
  say "running: objsearch plan data/scenes/home-pomaria2.yaml --time-limit 10 --picture plan.png"
  exec "$VENV/bin/objsearch" plan data/scenes/home-pomaria2.yaml --time-limit 10 --picture plan.png
fi
say "done"
