"""The API references build without a warning and hold the public names.

Python: Sphinx autodoc over docs/api/ (-W: a docstring it cannot read fails);
every name of objsearch.__all__ and of objsearch.generators must have an entry
with text of its own. C++: Doxygen over include/objsearch with docs/api/Doxyfile
(warnings are errors there); every header and every class or struct the
headers declare must have its page. Both write into a temporary folder.
"""
import html
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import objsearch

ROOT = Path(__file__).resolve().parents[2]
ENTRY = re.compile(r'<dt class="sig sig-object py" id="([^"]+)">')


def entries(page: Path) -> dict:
    """id -> the text of the entry's own description (before nested entries)."""
    parts = ENTRY.split(page.read_text())
    out = {}
    for name, rest in zip(parts[1::2], parts[2::2]):
        body = rest.split("<dd>", 1)[1] if "<dd>" in rest else ""
        own = re.split(r"<dl|</dd>", body, maxsplit=1)[0]
        out[name] = html.unescape(re.sub(r"<[^>]+>", "", own)).strip()
    return out


@pytest.fixture(scope="module")
def python_reference(tmp_path_factory) -> Path:
    pytest.importorskip("sphinx", reason="the Python API reference needs Sphinx: pip install 'objsearch[docs]'")
    out = tmp_path_factory.mktemp("python-api")
    r = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
                        str(ROOT / "docs" / "api"), str(out)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, f"sphinx-build -W failed:\n{r.stdout}\n{r.stderr}"
    return out


def check_documented(page: Path, module: str, names: list) -> None:
    """Every name has an entry on the page, and the entry has text."""
    assert names
    found = entries(page)
    missing = [n for n in names if f"{module}.{n}" not in found]
    assert not missing, f"not in the reference ({page.name}): {missing}"
    empty = [n for n in names if not found[f"{module}.{n}"]]
    assert not empty, f"in the reference ({page.name}) with no text: {empty}"


def test_every_public_name_is_documented(python_reference):
    public = [n for n in objsearch.__all__ if n not in ("generators", "data")]
    check_documented(python_reference / "python.html", "objsearch", public)


def test_every_generator_is_in_the_reference(python_reference):
    # Their text is the bindings' docstrings (bindings/generators.cpp, scene.cpp).
    names = [n for n in dir(objsearch.generators) if not n.startswith("_")]
    check_documented(python_reference / "generators.html", "objsearch.generators", names)


def test_the_data_module_is_documented(python_reference):
    names = [n for n in dir(objsearch.data) if callable(getattr(objsearch.data, n)) and not n.startswith("_")
             and getattr(getattr(objsearch.data, n), "__module__", "") == "objsearch.data"]
    check_documented(python_reference / "data.html", "objsearch.data", names)


def test_bench_runner_is_documented(python_reference):
    found = entries(python_reference / "bench.html")
    assert found.get("objsearch.bench.run", "").startswith("Runs (or resumes) an experiment")


def declared_types(header: Path) -> set:
    """Classes and structs a header defines at namespace level (not nested)."""
    return set(re.findall(r"^(?:class|struct) (\w+)\b[^;]*\{", header.read_text(), re.M))


def test_cpp_reference_builds_and_holds_the_headers(tmp_path):
    if shutil.which("doxygen") is None:
        pytest.skip("the C++ API reference needs Doxygen (Debian package doxygen; scripts/setup.sh installs it)")
    config = (ROOT / "docs" / "api" / "Doxyfile").read_text()
    # The same configuration, its output moved out of the repository.
    config += f"\nOUTPUT_DIRECTORY = {tmp_path}\n"
    r = subprocess.run(["doxygen", "-"], input=config, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and not r.stderr.strip(), f"doxygen failed:\n{r.stdout}\n{r.stderr}"
    out = tmp_path / "cpp-api"
    titles = {m.group(1) for p in out.glob("*.html")
              for m in [re.search(r"<title>objsearch: (.+) File Reference</title>", p.read_text())] if m}
    headers = sorted((ROOT / "include" / "objsearch").rglob("*.hpp"))
    assert headers
    missing = [str(h.relative_to(ROOT)) for h in headers if str(h.relative_to(ROOT / "include")) not in titles]
    assert not missing, f"headers without a page: {missing}"
    listed = html.unescape((out / "annotated.html").read_text())
    types = set().union(*(declared_types(h) for h in headers))
    assert {"Problem", "Plan", "RunContext"} <= types
    unlisted = sorted(t for t in types if not re.search(rf"\b{t}\b", listed))
    assert not unlisted, f"classes and structs not in the class list: {unlisted}"
