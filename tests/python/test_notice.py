"""NOTICE names every shared library the built module loads that a wheel
would bundle, so a library added to the build cannot go unacknowledged."""
import pathlib
import sys

import objsearch._core

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import third_party_notices  # noqa: E402


def test_notice_names_every_bundled_library():
    # The header lines ("libfoo.so.1, libbar.so.2: Debian package ..."), not the copied texts.
    named = set()
    for line in (ROOT / "NOTICE").read_text().splitlines():
        if ": Debian package " in line:
            named.update(n.strip() for n in line.split(": Debian package ")[0].split(","))
    libs = third_party_notices.bundled_libraries(pathlib.Path(objsearch._core.__file__))
    assert len(libs) >= 10, libs  # Embree, FCL, OMPL, assimp, TBB, ...: the list is real
    missing = [name for name, _ in libs if name not in named]
    assert not missing, f"NOTICE lacks {missing}: run python scripts/third_party_notices.py"
    assert (ROOT / "LICENSE").read_text().startswith("BSD 3-Clause License")
