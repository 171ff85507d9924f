"""Run the fenced code blocks of a Markdown page as written.

A ```sh / ```bash block runs as one bash script, a ```python block as one
Python script, each in a fresh temporary folder where ``data/`` and
``examples/`` are the repository's (so paths read as they do from the
repository's root) and whatever the block writes stays out of the repository.
``objsearch`` and ``python`` on the PATH are the package and the Python the
tests run with (the caller's PYTHONPATH included).

A block is left out only when the line above its fence says so, visibly to
the reader: ``*(Not run by the doc tests: REASON.)*``. Other languages
(json, cmake, cpp, diff, ...) are shown, not run. An ```output block right
after a run block (prose between is fine) is what that block must print.

``run_page`` runs a whole page as a reader would: its Python blocks in one
interpreter, in order (later blocks use earlier names), then its shell blocks
in order, all in one folder (later commands read earlier files).
"""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional, Tuple

ROOT = Path(__file__).resolve().parents[2]
RUN_LANGS = {"sh": "bash", "bash": "bash", "python": "python"}
SKIP_MARK = re.compile(r"^\*\(Not run by the doc tests: (?P<reason>.+)\.\)\*$")
FENCE = re.compile(r"^(?P<fence>```+)(?P<info>[^`]*)$")


@dataclass
class Block:
    page: str
    line: int  # of the opening fence, 1-based
    lang: str
    code: str
    skip: Optional[str]  # the marker's reason
    expected: Optional[str] = None  # the output block after it

    @property
    def runs(self) -> bool:
        return self.lang in RUN_LANGS and self.skip is None

    def __str__(self) -> str:
        return f"{self.page}:{self.line}"


def blocks(page: Path) -> List[Block]:
    lines = page.read_text().splitlines()
    out: List[Block] = []
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        above = next((s.strip() for s in reversed(lines[:i]) if s.strip()), "")
        mark = SKIP_MARK.match(above)
        start, fence = i, m.group("fence")
        i += 1
        while i < len(lines) and lines[i].strip() != fence:
            i += 1
        if i == len(lines):
            raise ValueError(f"{page.name}:{start + 1}: code block never closed")
        out.append(Block(page.name, start + 1, m.group("info").strip().split(" ")[0], "\n".join(lines[start + 1:i]) + "\n",
                         mark.group("reason") if mark else None))
        i += 1
    for b, after in zip(out, out[1:]):
        if after.lang == "output" and b.runs:
            b.expected = after.code
    return out


def workdir(tmp: Path) -> Path:
    """A folder that looks like the repository's root for reading."""
    for name in ("data", "examples"):
        (tmp / name).symlink_to(ROOT / name)
    bin_dir = tmp / ".bin"
    bin_dir.mkdir()
    for name, command in (("objsearch", f'"{sys.executable}" -m objsearch'), ("python", f'"{sys.executable}"')):
        shim = bin_dir / name
        shim.write_text(f'#!/bin/sh\nexec {command} "$@"\n')
        shim.chmod(0o755)
    return tmp


def environment(tmp: Path) -> dict:
    env = dict(os.environ)
    env["PATH"] = f"{tmp / '.bin'}{os.pathsep}{env.get('PATH', '')}"
    env["OBJSEARCH_CACHE_DIR"] = str(tmp / ".cache")  # a build cache of its own: the snippet does the work it shows
    env["MPLBACKEND"] = "Agg"
    return env


def run(block: Block, cwd: Path, timeout: float = 120) -> subprocess.CompletedProcess:
    """Runs the block; fails with the block's place, its text and its output."""
    if RUN_LANGS[block.lang] == "bash":
        cmd = ["bash", "-euo", "pipefail", "-c", block.code]
    else:
        cmd = [sys.executable, "-c", block.code]
    r = subprocess.run(cmd, cwd=cwd, env=environment(cwd), capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        raise AssertionError(f"{block} ({block.lang}) exited {r.returncode}:\n{block.code}\n"
                             f"--- stdout\n{r.stdout[-3000:]}\n--- stderr\n{r.stderr[-3000:]}")
    return r


# One interpreter for a page's Python blocks; a record separator line before
# each block splits what they print.
_SESSION = """
import json, sys
ns = {"__name__": "__main__"}
for name, code in json.load(open(sys.argv[1])):
    print("\\x1e" + name, flush=True)
    exec(compile(code, name, "exec"), ns)
"""


def run_page(page: Path, cwd: Path, timeout: float = 120) -> List[Tuple[Block, str]]:
    """(block, its stdout) for every run block of the page."""
    page_blocks = [b for b in blocks(page) if b.runs]
    python = [b for b in page_blocks if RUN_LANGS[b.lang] == "python"]
    out: List[Tuple[Block, str]] = []
    if python:
        listing = cwd / ".blocks.json"
        listing.write_text(json.dumps([[str(b), b.code] for b in python]))
        r = subprocess.run([sys.executable, "-c", _SESSION, str(listing)], cwd=cwd, env=environment(cwd),
                           capture_output=True, text=True, timeout=timeout)
        if r.returncode != 0:
            raise AssertionError(f"{page.name}: a Python block failed:\n--- stdout\n{r.stdout[-3000:]}\n"
                                 f"--- stderr\n{r.stderr[-3000:]}")
        printed = dict(part.split("\n", 1) for part in r.stdout.split("\x1e")[1:])
        out += [(b, printed[str(b)]) for b in python]
    out += [(b, run(b, cwd, timeout).stdout) for b in page_blocks if RUN_LANGS[b.lang] == "bash"]
    return out
