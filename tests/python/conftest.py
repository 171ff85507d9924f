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


@pytest.fixture(autouse=True)
def _private_build_cache(tmp_path_factory, monkeypatch):
    """Builds cached by `objsearch plan SCENE` go to a fresh folder per test,
    never to the user's ~/.cache (subprocesses inherit the variable)."""
    monkeypatch.setenv("OBJSEARCH_CACHE_DIR", str(tmp_path_factory.mktemp("objsearch-cache")))
