"""Snapshots: take, run on, restore, run again: the same hash; files save and resume bit for bit."""
import mote
from conftest import ROOT


def scene():
    return mote.open_scene(ROOT / "scenes" / "moving_parent.scene.json")


def test_restore_then_run_again_gives_the_same_hash():
    world = mote.World(scene(), threads=2)
    world.run(20)
    snapshot = world.snapshot()
    world.run(25)
    expected = world.state_hash()
    names = world.names()
    world.restore(snapshot)
    assert world.frame == 20 and world.time == snapshot.time
    assert world.names() == names
    world.run(25)
    assert world.state_hash() == expected


def test_a_snapshot_file_resumes_as_the_uninterrupted_run(tmp_path):
    straight = mote.World(scene(), threads=1)
    straight.run(40)
    world = mote.World(scene(), threads=1)
    world.run(15)
    path = tmp_path / "half.snapshot.bin"
    world.snapshot().save(path)
    loaded = mote.load_snapshot(path)
    assert loaded.frame == 15
    resumed = mote.World(loaded, threads=2)
    assert resumed.names() == straight.names()
    resumed.run(25)
    assert resumed.state_hash() == straight.state_hash()


def test_restore_gives_new_ids_and_the_old_are_dead():
    world = mote.World(scene())
    world.run(5)
    snapshot = world.snapshot()
    old = world.emitters()
    world.restore(snapshot)
    assert world.emitters() != old
    assert world.stats(world.names()[0]).alive >= 0
    try:
        world.stats(old[0])
    except mote.UsageError:
        pass
    else:
        raise AssertionError("a replaced id still answered")
