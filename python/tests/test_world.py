"""The World's API: instances by name, playback, stats and events, emitters from files."""
import pytest

import mote
from conftest import ROOT


def test_playback_per_instance_and_for_the_world(sand_world):
    sand_world.run(10)
    assert sand_world.state("sand") == "playing"
    sand_world.pause("sand")
    alive = sand_world.stats("sand").alive
    sand_world.run(5)
    assert sand_world.state("sand") == "paused" and sand_world.stats("sand").alive == alive
    sand_world.play()
    assert sand_world.state("sand") == "playing"
    sand_world.stop("sand")
    assert sand_world.state("sand") == "stopped"
    sand_world.step()
    assert sand_world.stats("sand").alive == 0
    sand_world.play("sand")
    sand_world.run(5)
    assert sand_world.stats("sand").alive > 0
    sand_world.stop()
    assert sand_world.state("sand") == "stopped"


def test_stats_hold_every_field_and_the_phases(sand_world):
    sand_world.run(30)
    s = sand_world.stats("sand")
    assert s.alive == s.total_spawned > 0
    assert s.state == "playing" and s.emitting
    assert s.updates == 1 and s.substeps >= 1 and s.inter_collisions > 0
    lo, hi = s.bounds
    assert all(a <= b for a, b in zip(lo, hi))
    assert s.phases.total_ms == pytest.approx(s.phases.spawn_ms + s.phases.integrate_ms + s.phases.collide_ms +
                                              s.phases.boundary_ms + s.phases.compact_ms + s.phases.stats_ms)
    kinetic, potential = sand_world.energy("sand")
    assert kinetic > 0 and potential > 0


def test_events_name_the_colliders_and_the_other_particles():
    world = mote.World(mote.open_scene(ROOT / "scenes" / "two_hoppers.scene.json"))
    hits = contacts = deaths = 0
    for _ in range(90):
        world.step()
        for name in world.names():
            events = world.events(name)
            hits += len(events.hits)
            contacts += len(events.contacts)
            deaths += len(events.deaths)
            for h in events.hits:
                assert h.collider >= 0 and h.other_particle is None and h.impulse > 0
            for c in events.contacts:
                assert c.collider == -1 and c.other_particle is not None
    assert hits + contacts + deaths > 0


def test_an_emitter_file_plays_as_mote_run_plays_it():
    scene = mote.open_scene(ROOT / "presets" / "burst.emitter.json")
    assert scene.emitter_names == ["burst"]
    world = mote.World(scene)
    assert world.names() == ["burst"]


def test_created_emitters_have_names_and_start_stopped(sand_world):
    emitter = mote.load_emitter(ROOT / "presets" / "continuous.emitter.json")
    id = sand_world.create_emitter(emitter, name="extra", position=(0.0, 1.0, 0.0))
    assert sand_world.names() == ["sand", "extra"]
    assert sand_world.emitter("extra") == id
    assert sand_world.state(id) == "stopped"
    sand_world.play(id)
    sand_world.run(10)
    assert sand_world.stats("extra").alive > 0
    assert len(sand_world.column(id, "x")) == sand_world.stats(id).alive


def test_a_seed_changes_the_run_and_the_json_round_trips():
    scene = mote.open_scene(ROOT / "scenes" / "fountain.scene.json")
    a = mote.World(scene)
    a.run(20)
    scene.set_seed(99)
    b = mote.World(scene)
    b.run(20)
    assert a.state_hash() != b.state_hash()
    again = mote.EmitterDesc.from_json(scene.emitter(0).to_json())
    assert again.seed == 99


def test_another_thread_is_refused_while_the_world_steps():
    import threading
    scene = mote.open_scene(ROOT / "scenes" / "sand_box.scene.json")
    reference = mote.World(scene, threads=1)
    reference.run(120)
    world = mote.World(scene, threads=1)
    worker = threading.Thread(target=world.run, args=(120,))
    worker.start()
    refused = False
    while worker.is_alive() and not refused:  # run() lets go of the GIL, so this loop goes on meanwhile
        try:
            world.stats("sand")
        except mote.UsageError as e:
            refused = "another thread" in str(e)
    worker.join()
    assert refused
    assert world.state_hash() == reference.state_hash()


def test_binary_and_json_files_give_the_same_run():
    data = ROOT / "tests" / "data" / "v4"
    hashes = []
    for file in ("showcase.scene.json", "showcase.scene.bin"):
        world = mote.World(mote.open_scene(data / file))
        world.run(20)
        hashes.append(world.state_hash())
    assert hashes[0] == hashes[1]
    json_emitter = mote.open_scene(data / "fountain.emitter.json")
    binary_emitter = mote.open_scene(data / "fountain.emitter.bin")
    assert json_emitter.emitter_names == binary_emitter.emitter_names == ["fountain"]
    a, b = mote.World(json_emitter), mote.World(binary_emitter)
    a.run(20)
    b.run(20)
    assert a.state_hash() == b.state_hash()


def test_a_snapshot_file_from_the_test_data_resumes():
    world = mote.World(mote.load_snapshot(ROOT / "tests" / "data" / "v4" / "showcase.snapshot.bin"))
    before = world.state_hash()
    world.run(5)
    assert world.state_hash() != before
    with pytest.raises(mote.UsageError, match="is a snapshot"):
        mote.open_scene(ROOT / "tests" / "data" / "v4" / "showcase.snapshot.bin")
