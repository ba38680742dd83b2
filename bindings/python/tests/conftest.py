"""Fixtures: libsrp's data folder and the built-in tableware catalog (written once).

The tests run against whichever srp is imported (the checkout's with SRP_LIBRARY, or an installed
wheel). The data folder is SRP_DATA_DIR when set, else the repository's data/ (these tests sit in
bindings/python/tests), else an installed <prefix>/share/srp/data of sys.prefix.
"""
import os
import pathlib
import sys

import pytest

np = pytest.importorskip("numpy")
srp = pytest.importorskip("srp")


def _data_dir():
    if os.environ.get("SRP_DATA_DIR"):
        return pathlib.Path(os.environ["SRP_DATA_DIR"])
    for d in (pathlib.Path(__file__).resolve().parents[3] / "data",
              pathlib.Path(sys.prefix) / "share" / "srp" / "data"):
        if (d / "demo_scene.json").is_file():
            return d
    pytest.exit("libsrp's data folder not found: set SRP_DATA_DIR (the repository's data/)", returncode=4)


DATA = _data_dir()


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
