#!/usr/bin/env bash
# Builds a manylinux wheel of objsearch: `pip wheel` (the C++ extension and
# the bundled data), then `auditwheel repair`, which copies the Debian
# libraries it links (Embree, FCL, OMPL, assimp, TBB, ...) into the wheel
# (objsearch.libs/) and points the extension at them, and names the wheel
# for the oldest glibc they need (manylinux_2_35 on Debian 12).
#
# Usage: scripts/wheel.sh [OUT_DIR]     (default: wheelhouse/)
#   Needs scripts/setup.sh first (its .venv has auditwheel and patchelf);
#   PYTHON=... picks another interpreter with them. The build tree is the
#   one setup.sh uses (build/<wheel tag>), so an unchanged checkout is not
#   recompiled. Prints the wheel's path last.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PY="${PYTHON:-$ROOT/.venv/bin/python}"
OUT="${1:-$ROOT/wheelhouse}"
case "$OUT" in -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
say() { echo "objsearch wheel: $*" >&2; }

# auditwheel runs patchelf, which pip installs beside the interpreter.
export PATH="$(dirname "$PY"):$PATH"
for tool in auditwheel patchelf; do
  command -v "$tool" >/dev/null || { say "$tool not found (run scripts/setup.sh, or pip install $tool)"; exit 2; }
done

TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
say "building the wheel (pip wheel)"
PIP_DISABLE_PIP_VERSION_CHECK=1 "$PY" -m pip wheel --no-build-isolation --no-deps -q "$ROOT" -w "$TMP/raw" >&2
say "bundling its libraries (auditwheel repair)"
auditwheel repair --wheel-dir "$TMP/repaired" "$TMP"/raw/objsearch-*.whl >&2
mkdir -p "$OUT"
wheel="$(ls "$TMP"/repaired/objsearch-*.whl)"
# Whole or not at all: copied beside its place, then renamed into it.
cp "$wheel" "$OUT/.$(basename "$wheel").tmp"
mv -f "$OUT/.$(basename "$wheel").tmp" "$OUT/$(basename "$wheel")"
echo "$OUT/$(basename "$wheel")"
