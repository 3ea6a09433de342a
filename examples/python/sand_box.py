#!/usr/bin/env python3
"""The sand box from Python: pour the sand, let it settle, plot its height profile and its
kinetic energy over time, and write the figure as a PNG.

A notebook-style script: each `# %%` cell runs on its own in VS Code, Spyder or Jupyter
(jupytext), top to bottom as a plain script:

    python3 examples/python/sand_box.py --out sand_box.png

Needs the `mote` package (pip install . from the repository root), numpy and matplotlib.
"""
# %% Set-up
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # no display: write files only
import matplotlib.pyplot as plt
import numpy as np

import mote

ROOT = pathlib.Path(__file__).resolve().parents[2]

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="sand_box.png", help="the PNG to write (default sand_box.png)")
parser.add_argument("--scene", default=str(ROOT / "scenes" / "sand_box.scene.json"))
parser.add_argument("--seconds", type=float, default=4.0, help="simulated time (the pour lasts 1.2 s)")
parser.add_argument("--threads", type=int, default=0, help="worker threads (0: one per core)")
args, _ = parser.parse_known_args()  # known only: a notebook kernel passes its own arguments

# %% Pour and settle, recording the kinetic energy every frame
dt = 1.0 / 60.0
world = mote.World(mote.open_scene(args.scene), threads=args.threads)
frames = int(round(args.seconds / dt))
times, kinetic = [], []
for _ in range(frames):
    world.step(dt)
    times.append(world.time)
    kinetic.append(world.energy("sand")[0])
print(f"{frames} frames, {world.stats('sand').alive} grains, state hash {world.state_hash():016x}")

# %% The height profile: the top of the pile (centre + radius) in bins along x
sand = world.particles("sand")  # read-only views of the engine's columns: no copy
assert sand.space == "global"
bins = np.linspace(-0.5, 0.5, 26)  # the box's floor is 1 m wide
which = np.clip(np.digitize(sand.x, bins) - 1, 0, len(bins) - 2)
top = np.zeros(len(bins) - 1)
np.maximum.at(top, which, sand.y + sand.radius)
centres = 0.5 * (bins[:-1] + bins[1:])

# %% Plot both and write the PNG
figure, (profile, energy) = plt.subplots(1, 2, figsize=(10, 4), dpi=100)
profile.fill_between(centres, top, color="#c29a61", step="mid")
profile.scatter(sand.x, sand.y, s=2, color="#7a5c33", alpha=0.4)
profile.set(title="Height profile of the settled sand", xlabel="x (m)", ylabel="height (m)",
            xlim=(-0.5, 0.5), ylim=(0.0, max(0.2, 1.2 * float(top.max()))))
energy.semilogy(times, np.maximum(kinetic, 1e-9), color="#3060a0")
energy.axvline(1.2, color="grey", linestyle=":", label="the pour ends")
energy.set(title="Kinetic energy", xlabel="time (s)", ylabel="E_k (J)")
energy.legend()
figure.tight_layout()
figure.savefig(args.out)
print(f"wrote {args.out}")
