import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "data"


@pytest.fixture
def data_dir() -> pathlib.Path:
    return DATA


@pytest.fixture
def problems_dir() -> pathlib.Path:
    return DATA / "problems"


# A counter in front of the bundled tabletop, clear of the camera's rays and
# the gripper's ways out at its sides (the placement tests' surface).
COUNTER = """placement_surfaces:
  - id: counter
    pose: {xyz: [0.7, -0.3, 0.75]}
    size: [2.6, 0.3]
"""


@pytest.fixture
def scene_with_counter(tmp_path) -> pathlib.Path:
    """data/scenes/tabletop.yaml with COUNTER, as a file of its own."""
    path = tmp_path / "tabletop-counter.yaml"
    path.write_text((DATA / "scenes" / "tabletop.yaml").read_text() + COUNTER)
    return path


@pytest.fixture(autouse=True)
def _private_build_cache(tmp_path_factory, monkeypatch):
    """Builds cached by `objsearch plan SCENE` go to a fresh folder per test,
    never to the user's ~/.cache (subprocesses inherit the variable)."""
    monkeypatch.setenv("OBJSEARCH_CACHE_DIR", str(tmp_path_factory.mktemp("objsearch-cache")))
