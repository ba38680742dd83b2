"""Fixtures: the repository's data folder and the built-in tableware catalog (written once)."""
import os
import pathlib

import pytest

np = pytest.importorskip("numpy")
srp = pytest.importorskip("srp")

ROOT = pathlib.Path(os.environ.get("SRP_SOURCE_DIR") or pathlib.Path(__file__).resolve().parents[3])
DATA = ROOT / "data"


@pytest.fixture(scope="session")
def data():
    return DATA


@pytest.fixture(scope="session")
def tableware_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("tableware")
    srp.tableware_write(d, load=False)
    return d


@pytest.fixture(scope="session")
def catalog(tableware_dir):
    with srp.Catalog.load(tableware_dir / "catalog.json") as c:
        yield c


@pytest.fixture
def demo_scene(data):
    with srp.Scene.load_json(data / "demo_scene.json") as s:
        yield s
