"""Mote, a real-time 3D particle physics engine, from Python (docs/python.md).

    import mote
    world = mote.World(mote.open_scene("scenes/sand_box.scene.json"))
    world.run(90)
    x = world.column("sand", "x")        # a read-only numpy view of the C++ column, no copy
    print(format(world.state_hash(), "016x"))
"""
import json as _json
import os as _os

import numpy as _np

from . import _mote
from ._errors import UsageError, ValidationError
from ._mote import (HAS_RENDER, EmitterDesc, EmitterId, EmitterStats, Events, PhaseTimes, Problem,
                    Scene, Snapshot, load_emitter, load_scene, load_snapshot)

COLUMNS = tuple(_mote.World.COLUMNS)
__version__ = _mote.__version__

if HAS_RENDER:
    from ._mote import Renderer

__all__ = ["World", "Scene", "EmitterDesc", "EmitterId", "EmitterStats", "PhaseTimes", "Events", "Problem",
           "Snapshot", "Particles", "ValidationError", "UsageError", "COLUMNS", "HAS_RENDER", "open_scene",
           "load_scene", "load_emitter", "load_snapshot"] + (["Renderer"] if HAS_RENDER else [])


def _kind(path):
    """'scene', 'emitter' or 'snapshot', from the contents as the CLI tells them apart: binary files
    say so in their header, JSON files in "format" (or, failing that, their name)."""
    with open(path, "rb") as f:
        head = f.read(8)
    if head[:4] == b"MOTE":
        return {b"EMTR": "emitter", b"SCNE": "scene", b"SNAP": "snapshot"}.get(head[4:8], "unknown")
    try:
        with open(path, encoding="utf-8") as f:
            fmt = _json.load(f).get("format")
    except (ValueError, AttributeError):
        fmt = None
    if fmt in ("mote.scene", "mote.emitter"):
        return fmt[5:]
    name = _os.path.basename(path)
    return "emitter" if ".emitter." in name else "scene"


def open_scene(path, strict=False):
    """A scene file, or an emitter file as ``mote run`` plays one: a single instance at the origin,
    named after the file ("burst" for burst.emitter.json), in the default world."""
    path = _os.fspath(path)
    if not _os.path.exists(path):
        raise FileNotFoundError(path)
    kind = _kind(path)
    if kind == "emitter":
        name = _os.path.basename(path)
        name = name[:name.find(".emitter.")] if ".emitter." in name else _os.path.splitext(name)[0]
        return Scene.from_emitter(load_emitter(path, strict), name)
    if kind == "snapshot":
        raise UsageError(f"{path} is a snapshot: resume it with mote.World(mote.load_snapshot(path))")
    return load_scene(path, strict)


class Particles:
    """One instance's particles: each column (``x y z vx vy vz birth_time lifetime radius id``) a
    read-only 1-D numpy view of the World's memory, valid until the next step (or restore, or
    instance created or destroyed). ``lifetime`` and ``radius`` of an emitter that keeps them constant
    are broadcast views of that constant. ``age`` is computed (a copy). ``time`` is the emitter's clock;
    positions are in ``space`` ('local': the emitter's frame at ``position``/``orientation``)."""

    def __init__(self, world, emitter):
        frame = world._frame(emitter)
        self.size = frame["size"]
        self.time = frame["time"]
        self.space = frame["space"]
        self.position = frame["position"]
        self.orientation = frame["orientation"]  # (w, x, y, z)
        for name in COLUMNS:
            setattr(self, name, world.column(emitter, name))

    @property
    def age(self):
        return (self.time - self.birth_time.astype(_np.float64)).astype(_np.float32)

    def __len__(self):
        return self.size


class World(_mote.World):
    __doc__ = _mote.World.__doc__

    def column(self, emitter, name):
        """Column ``name`` of ``emitter`` (an EmitterId or a name) as a read-only numpy view, no copy;
        valid until the next step."""
        view = self._column(emitter, name)
        if isinstance(view, float):
            n = self._frame(emitter)["size"]
            view = _np.broadcast_to(_np.float32(view), (n,))
        return view

    def particles(self, emitter):
        return Particles(self, emitter)
