"""Particle columns as numpy views: shapes, dtypes, read-only, zero copy, the owner."""
import gc

import numpy as np
import pytest

import mote
from conftest import ROOT


def test_every_column_is_a_read_only_1d_view(sand_world):
    sand_world.run(30)
    n = sand_world.stats("sand").alive
    assert n > 0
    for name in mote.COLUMNS:
        view = sand_world.column("sand", name)
        assert view.shape == (n,), name
        assert view.ndim == 1
        assert view.dtype == (np.uint32 if name == "id" else np.float32), name
        assert not view.flags.writeable, name
        with pytest.raises(ValueError):
            view[0] = 0


def test_views_point_at_the_columns(sand_world):
    sand_world.run(30)
    for name in ("x", "y", "z", "vx", "vy", "vz", "birth_time", "radius", "id"):  # sand's radius is random
        view = sand_world.column("sand", name)
        assert view.__array_interface__["data"][0] == sand_world._column_address("sand", name), name


def test_a_view_taken_again_after_a_step_sees_new_values(sand_world):
    sand_world.run(150)  # the sand box stops emitting after 1.2 s: its pool no longer grows
    assert sand_world.stats("sand").spawned == 0
    before = sand_world.column("sand", "y")
    old = before.copy()
    address = sand_world._column_address("sand", "y")
    sand_world.step(1 / 60)
    assert sand_world._column_address("sand", "y") == address  # no growth: the same memory
    after = sand_world.column("sand", "y")
    assert after.__array_interface__["data"][0] == address
    assert not np.array_equal(after, old)  # the sand still moves
    assert np.array_equal(before, after)  # the old view is the same memory, so it shows the step too


def test_the_world_outlives_its_views():
    world = mote.World(mote.open_scene(ROOT / "scenes" / "sand_box.scene.json"))
    world.run(20)
    x = world.column("sand", "x")
    expected = x.copy()
    del world
    gc.collect()
    assert np.array_equal(x, expected)  # the view keeps the World alive


def test_constant_columns_broadcast_their_value():
    world = mote.World(mote.open_scene(ROOT / "scenes" / "fountain.scene.json"))
    world.run(20)
    name = world.names()[0]
    particles = world.particles(name)
    assert len(particles) == world.stats(name).alive
    assert particles.age.shape == (len(particles),)
    assert np.all(particles.age >= 0)
    for column in ("lifetime", "radius"):
        view = getattr(particles, column)
        assert view.shape == (len(particles),) and not view.flags.writeable


def test_particles_bundle_matches_the_columns(sand_world):
    sand_world.run(10)
    p = sand_world.particles("sand")
    assert np.array_equal(p.x, sand_world.column("sand", "x"))
    assert p.space in ("local", "global")
    assert p.time == pytest.approx(10 / 60, rel=1e-5)


def test_an_unknown_column_is_a_usage_error(sand_world):
    with pytest.raises(mote.UsageError, match="no column 'mass'"):
        sand_world.column("sand", "mass")
