"""The type stubs of objsearch._core, generated from the built extension.

pybind11-stubgen (the version pinned in pyproject's `typing` extra) reads
the module's signatures, which the bindings spell out (py::arg names,
numpy and path types), and writes python/objsearch/_core/__init__.pyi and
generators.pyi, with one mark added (see UNHASHABLE). They are committed;
tests/python/test_stubs.py regenerates them and fails when they differ, so
they cannot rot.

Usage: python scripts/stubs.py            rewrite the committed stubs
       python scripts/stubs.py --check    exit 1 naming the files that differ
"""
from __future__ import annotations

import pathlib
import shutil
import subprocess
import sys
import tempfile
from typing import Dict, List

ROOT = pathlib.Path(__file__).resolve().parents[1]
STUBS = ROOT / "python" / "objsearch" / "_core"


def generate() -> Dict[str, str]:
    """{file name: text} of the stubs of the objsearch._core that this Python imports."""
    with tempfile.TemporaryDirectory() as out:
        r = subprocess.run([sys.executable, "-m", "pybind11_stubgen", "objsearch._core", "-o", out, "--exit-code"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            raise SystemExit(f"pybind11-stubgen failed: {' '.join(r.stderr.split())}")
        folder = pathlib.Path(out) / "objsearch" / "_core"
        return {f.name: marked(f.read_text()) for f in sorted(folder.glob("*.pyi"))}


#: pybind11 sets __hash__ = None on a class with __eq__ (unhashable, as
#: Python does); object types __hash__ as a method, so mypy wants the same
#: mark typeshed puts on such lines.
UNHASHABLE = "__hash__: typing.ClassVar[None] = None"


def marked(text: str) -> str:
    return "\n".join(line + "  # type: ignore[assignment]" if line.strip() == UNHASHABLE else line
                     for line in text.split("\n"))


def committed() -> Dict[str, str]:
    return {f.name: f.read_text() for f in sorted(STUBS.glob("*.pyi"))}


def differing(fresh: Dict[str, str], kept: Dict[str, str]) -> List[str]:
    return sorted(name for name in set(fresh) | set(kept) if fresh.get(name) != kept.get(name))


def main(argv: List[str]) -> int:
    fresh = generate()
    if argv == ["--check"]:
        names = differing(fresh, committed())
        if names:
            print(f"stubs.py: {', '.join(names)} differ from the built module: run python scripts/stubs.py",
                  file=sys.stderr)
            return 1
        return 0
    if argv:
        print("usage: python scripts/stubs.py [--check]", file=sys.stderr)
        return 2
    tmp = STUBS.with_name("_core.stubs.tmp")  # written whole, then swapped in
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    for name, text in fresh.items():
        (tmp / name).write_text(text)
    shutil.rmtree(STUBS, ignore_errors=True)
    tmp.rename(STUBS)
    print(f"wrote {', '.join(fresh)} in {STUBS.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
