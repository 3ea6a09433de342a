"""The same state hash from Python as from `mote run` for every example scene and preset.

tests/golden/state_hashes.tsv holds one row per run: file, frames, threads and the state hash that
`mote run FILE --frames N --threads T` prints (tests/golden/check_hashes.py asserts that in ctest).
Each row is reproduced here through the API and must give the row's hash, so Python == mote run.
The table's runs use no other option (default --dt 1/60, the scene's own settings), so no row is
skipped; a row with options the API cannot express would be skipped with the reason.
"""
import pytest

import mote
from conftest import ROOT

TABLE = ROOT / "tests" / "golden" / "state_hashes.tsv"


def rows():
    for line in TABLE.read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        file, frames, threads, expected = line.split("\t")
        yield pytest.param(file, int(frames), int(threads), expected, id=f"{file}-{threads}t")


@pytest.mark.parametrize("file,frames,threads,expected", list(rows()))
def test_state_hash_is_mote_runs(file, frames, threads, expected):
    world = mote.World(mote.open_scene(ROOT / file), threads=threads)
    world.run(frames)  # dt 1/60 as float, mote run's default
    assert format(world.state_hash(), "016x") == expected
    assert world.frame == frames


def test_table_covers_every_example_scene():
    listed = {line.split("\t")[0] for line in TABLE.read_text().splitlines() if line and not line.startswith("#")}
    scenes = {str(p.relative_to(ROOT)) for p in (ROOT / "scenes").glob("*.scene.json")}
    assert scenes <= listed


def test_stepping_frame_by_frame_is_running():
    scene = mote.open_scene(ROOT / "scenes" / "moving_parent.scene.json")
    a, b = mote.World(scene, threads=1), mote.World(scene, threads=2)
    a.run(30)
    for _ in range(30):
        b.step(1 / 60)
    assert a.state_hash() == b.state_hash()
