"""A frame through the headless EGL renderer as a numpy image."""
import numpy as np
import pytest

import mote
from conftest import ROOT


@pytest.fixture(scope="module")
def renderer():
    if not mote.HAS_RENDER:
        pytest.skip("this build has no renderer (MOTE_SKIP=render)")
    try:
        return mote.Renderer(96, 64)
    except RuntimeError as e:  # no EGL display on this machine
        pytest.skip(str(e))


def test_a_frame_is_an_h_w_4_uint8_image_that_is_not_one_colour(renderer):
    world = mote.World(mote.open_scene(ROOT / "scenes" / "sand_box.scene.json"))
    world.run(40)
    image = renderer.render(world)
    assert image.shape == (64, 96, 4)
    assert image.dtype == np.uint8
    assert image.flags.c_contiguous
    assert len(np.unique(image.reshape(-1, 4), axis=0)) > 1
    assert np.all(image[..., 3] == 255)  # renders are opaque


def test_the_camera_can_be_overridden(renderer):
    world = mote.World(mote.open_scene(ROOT / "scenes" / "sand_box.scene.json"))
    world.run(40)
    a = renderer.render(world)
    b = renderer.render(world, yaw=120.0, distance=3.0)
    assert not np.array_equal(a, b)
    assert np.array_equal(a, renderer.render(world))  # the same world, the same image


def test_bad_sizes_are_usage_errors():
    if not mote.HAS_RENDER:
        pytest.skip("no renderer")
    with pytest.raises(mote.UsageError):
        mote.Renderer(0, 10)
