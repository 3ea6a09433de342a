"""Shared fixtures of the Python tests: the repository's root and scene files."""
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def root():
    return ROOT


@pytest.fixture
def sand_world():
    import mote
    return mote.World(mote.open_scene(ROOT / "scenes" / "sand_box.scene.json"), threads=1)
