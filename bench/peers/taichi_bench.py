#!/usr/bin/env python3
"""The Taichi peer of `mote bench scaling` (apps/mote/bench/scaling.cpp, lattice.cpp).

Two workloads, set up as Mote sets them up, run on Taichi's CPU backend:

  dense_box    n spheres, r = 0.05 m, unit mass, restitution 0.5 (pairs and
               walls), stacked on a jittered lattice filling the bottom half
               of a box, under gravity; uniform grid broad phase (cell 2r)
               and ONE Jacobi collision pass per step.
  free_points  n points uniform in [-10, 10]^3, gravity, box boundary
               [-10, 10]^3 with restitution 0.9, no inter-collisions: one
               fused kernel, 48 bytes per particle-step (a bandwidth test).

Time step 1/60 s, gravity 9.81 m/s^2 along -y. Each step is timed with
ti.sync() before reading the clock; the median over the steps after the
warm-up is reported (the warm-up also absorbs Taichi's compilation at the
first call).

  python taichi_bench.py --workload dense_box --particles 100000 --threads 2
  python taichi_bench.py --all --threads 2 --json bench/results/taichi.json
  python taichi_bench.py --check --threads 1
"""

import argparse
import contextlib
import io
import json
import math
import platform
import statistics
import sys
import time

import numpy as np
import taichi as ti

DT = 1.0 / 60.0
GRAVITY = 9.81
SEED = 7

# Layout of the per-particle vectors (position, velocity, accumulators).
# Both were tried on the 2-core AMD EPYC this peer was written on, 1 thread,
# the two layouts stepping in turn in the same process (medians, ms/step):
#   dense_box    10,000: aos 2.19, soa 2.42     50,000: aos 14.1, soa 14.8
#   free_points  50,000: aos 0.244, soa 0.245   1,000,000: aos 3.54, soa 3.51
# "aos" (ti.Vector.field, the x y z of a particle adjacent: one cache line
# per neighbour in the pair loop's gather) is 5-10% faster on dense_box; the
# pure stream of free_points does not tell them apart. So "aos" for both;
# --layout soa runs the other.
DEFAULT_LAYOUT = "aos"

# Mote's names, so rows can be matched with `mote bench scaling --json`.
MOTE_NAMES = {
    "dense_box": "dense box, spheres, inter-collisions",
    "free_points": "free fall, points, box boundary",
}

# The standard set, as `mote bench scaling` runs it.
STANDARD = [
    ("dense_box", 10_000),
    ("dense_box", 100_000),
    ("dense_box", 1_000_000),
    ("free_points", 1_000_000),
    ("free_points", 10_000_000),
]


def standard_steps(n):
    """Mote's rule: 10 steps from 5M particles, 15 from 1M, otherwise 40."""
    return 10 if n >= 5_000_000 else (15 if n >= 1_000_000 else 40)


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def init_taichi(threads):
    with contextlib.redirect_stdout(io.StringIO()):  # no "[Taichi] Starting on arch=x64" per run
        ti.init(arch=ti.cpu, cpu_max_num_threads=threads, default_fp=ti.f32, log_level=ti.WARN)


def vec_field(n, layout):
    return ti.Vector.field(3, ti.f32, shape=n, layout=ti.Layout.SOA if layout == "soa" else ti.Layout.AOS)


@ti.data_oriented
class DenseBox:
    """Spheres on a lattice in a box, one Jacobi collision pass per step."""

    def __init__(self, n, layout=DEFAULT_LAYOUT, jacobi="sum", radius=0.05, restitution=0.5, jitter=0.002, seed=SEED):
        self.n = n
        # "sum": every contact's full correction is added (the workload as
        # specified); "average": the sums are divided by the particle's contact
        # count, as Mote's own Jacobi scheme averages (see README.md).
        self.average = jacobi == "average"
        self.r = radius
        self.e = restitution
        diameter = 2.0 * radius
        # As scaling.cpp: columns = ceil(cbrt(4 n)), width = columns * 2r,
        # height = 2 * ceil(n / columns^2) * 2r (the pile fills the bottom half).
        columns = math.ceil(math.cbrt(n * 4.0))
        layers = math.ceil(n / (columns * columns))
        self.columns = columns
        self.width = columns * diameter
        self.height = 2.0 * layers * diameter
        # Grid: cell size 2r over the box, so columns x 2 layers x columns cells.
        self.cell = diameter
        self.gx = columns
        self.gy = 2 * layers
        self.gz = columns
        self.rows = self.gy * self.gz  # a row: gx cells along x, contiguous
        ncells = self.gx * self.gy * self.gz

        self.pos = vec_field(n, layout)
        self.vel = vec_field(n, layout)
        self.dpos = vec_field(n, layout)  # Jacobi accumulators
        self.dvel = vec_field(n, layout)
        self.cell_of = ti.field(ti.i32, shape=n)
        self.rank = ti.field(ti.i32, shape=n)  # slot within the particle's cell
        self.ids = ti.field(ti.i32, shape=n)  # particle indices, sorted by cell
        self.count = ti.field(ti.i32, shape=ncells)  # zero between steps
        self.start = ti.field(ti.i32, shape=ncells + 1)  # cell c holds ids[start[c]:start[c + 1]]
        self.row_sum = ti.field(ti.i32, shape=self.rows)
        self.contacts = ti.field(ti.i32, shape=())

        # lattice.cpp: ix = i % columns, iz = (i / columns) % columns,
        # iy = i / columns^2; spacing 2r, origin 0, +0.5, jitter +-0.002.
        i = np.arange(n, dtype=np.int64)
        ix = i % columns
        iz = (i // columns) % columns
        iy = i // (columns * columns)
        lattice = np.stack([ix, iy, iz], axis=1).astype(np.float32)
        rng = np.random.default_rng(seed)
        wobble = rng.uniform(-jitter, jitter, size=(n, 3)).astype(np.float32)
        x = (np.float32(diameter) * (lattice + np.float32(0.5)) + wobble).astype(np.float32)
        self.pos.from_numpy(x)
        self.vel.fill(0.0)

    @ti.func
    def cell_coords(self, p):
        c = ti.cast(ti.floor(p / self.cell), ti.i32)
        # Clamping keeps neighbours within one cell of each other (it is
        # monotone and never widens a gap), so particles outside the box
        # still find their contacts.
        return ti.Vector([ti.math.clamp(c[0], 0, self.gx - 1),
                          ti.math.clamp(c[1], 0, self.gy - 1),
                          ti.math.clamp(c[2], 0, self.gz - 1)])

    @ti.func
    def _integrate_and_count(self):
        for i in range(self.n):
            # Semi-implicit Euler.
            v = self.vel[i]
            v[1] -= GRAVITY * DT
            p = self.pos[i] + v * DT
            self.vel[i] = v
            self.pos[i] = p
            g = self.cell_coords(p)
            c = g[0] + self.gx * (g[2] + self.gz * g[1])
            self.cell_of[i] = c
            self.rank[i] = ti.atomic_add(self.count[c], 1)

    @ti.func
    def _prefix_and_scatter(self):
        # Exclusive prefix sum of the counts in two levels: the rows in
        # parallel, the row totals serially, then the rows again (which also
        # zero the counts for the next step: one loop fewer, and each loop
        # costs Taichi some 25 us to launch).
        for row in range(self.rows):
            s = 0
            for k in range(self.gx):
                s += self.count[row * self.gx + k]
            self.row_sum[row] = s
        ti.loop_config(serialize=True)
        for row in range(self.rows):
            if row == 0:
                self.start[0] = 0  # row start, stored at the row's first cell
                self.contacts[None] = 0
            else:
                prev = (row - 1) * self.gx
                self.start[row * self.gx] = self.start[prev] + self.row_sum[row - 1]
            if row == self.rows - 1:
                self.start[self.rows * self.gx] = self.start[row * self.gx] + self.row_sum[row]
        for row in range(self.rows):
            s = self.start[row * self.gx]
            for k in range(self.gx):
                c = row * self.gx + k
                self.start[c] = s
                s += self.count[c]
                self.count[c] = 0
        for i in range(self.n):
            self.ids[self.start[self.cell_of[i]] + self.rank[i]] = i

    @ti.func
    def _jacobi(self):
        reach = 2.0 * self.r
        for i in range(self.n):
            pi = self.pos[i]
            vi = self.vel[i]
            dp = ti.Vector([0.0, 0.0, 0.0])
            dv = ti.Vector([0.0, 0.0, 0.0])
            touching = 0
            g = self.cell_coords(pi)
            # The 27 neighbouring cells: for each of the 9 (y, z) rows the
            # three x cells are adjacent in `ids`, so they are one range.
            x0 = ti.max(g[0] - 1, 0)
            x1 = ti.min(g[0] + 1, self.gx - 1)
            for oy in ti.static(range(-1, 2)):
                for oz in ti.static(range(-1, 2)):
                    y = g[1] + oy
                    z = g[2] + oz
                    if 0 <= y < self.gy and 0 <= z < self.gz:
                        row = self.gx * (z + self.gz * y)
                        first = self.start[row + x0]
                        last = self.start[row + x1 + 1]
                        for k in range(first, last):
                            j = self.ids[k]
                            if j != i:
                                d = pi - self.pos[j]
                                d2 = d.dot(d)
                                if d2 < reach * reach:
                                    touching += 1
                                    dist = ti.sqrt(d2)
                                    nrm = ti.Vector([0.0, ti.select(i > j, 1.0, -1.0), 0.0])
                                    if dist > 0.0:
                                        nrm = d / dist
                                    # Equal masses: each takes half the minimum
                                    # translation distance.
                                    dp += 0.5 * (reach - dist) * nrm
                                    vn = (vi - self.vel[j]).dot(nrm)
                                    if vn < 0.0:
                                        # j = -(1 + e) vn / (1/m + 1/m), m = 1
                                        dv += (-(1.0 + self.e) * vn * 0.5) * nrm
            if ti.static(self.average):
                if touching > 1:
                    dp /= touching
                    dv /= touching
            self.dpos[i] = dp
            self.dvel[i] = dv
            self.contacts[None] += touching

    @ti.func
    def _apply_and_boundary(self):
        for i in range(self.n):
            p = self.pos[i] + self.dpos[i]
            v = self.vel[i] + self.dvel[i]
            lo = ti.Vector([self.r, self.r, self.r])
            hi = ti.Vector([self.width - self.r, self.height - self.r, self.width - self.r])
            for a in ti.static(range(3)):
                if p[a] < lo[a]:
                    p[a] = lo[a]
                    if v[a] < 0.0:
                        v[a] = -self.e * v[a]
                elif p[a] > hi[a]:
                    p[a] = hi[a]
                    if v[a] > 0.0:
                        v[a] = -self.e * v[a]
            self.pos[i] = p
            self.vel[i] = v

    # The phases one at a time (the check looks between them) ...
    @ti.kernel
    def integrate_and_count(self):
        self._integrate_and_count()

    @ti.kernel
    def prefix_and_scatter(self):
        self._prefix_and_scatter()

    @ti.kernel
    def jacobi(self):
        self._jacobi()

    @ti.kernel
    def apply_and_boundary(self):
        self._apply_and_boundary()

    # ... and a step as one kernel: the funcs are inlined, so each of their
    # top-level loops stays a parallel loop, run in order, and a step costs
    # one launch from Python instead of four.
    @ti.kernel
    def step_kernel(self):
        self._integrate_and_count()
        self._prefix_and_scatter()
        self._jacobi()
        self._apply_and_boundary()

    def step(self):
        self.step_kernel()


@ti.data_oriented
class FreePoints:
    """Points in a box boundary, no inter-collisions: one fused kernel."""

    def __init__(self, n, layout=DEFAULT_LAYOUT, lo=-10.0, hi=10.0, restitution=0.9, seed=SEED):
        self.n = n
        self.lo = lo
        self.hi = hi
        self.e = restitution
        self.pos = vec_field(n, layout)
        self.vel = vec_field(n, layout)
        rng = np.random.default_rng(seed)
        # In chunks, so 10M points never need a float64 copy of everything.
        chunk = 1 << 20
        x = np.empty((n, 3), dtype=np.float32)
        for s in range(0, n, chunk):
            e = min(n, s + chunk)
            x[s:e] = rng.uniform(lo, hi, size=(e - s, 3))
        self.pos.from_numpy(x)
        del x
        self.vel.fill(0.0)

    @ti.kernel
    def step_kernel(self):
        for i in range(self.n):
            v = self.vel[i]
            v[1] -= GRAVITY * DT
            p = self.pos[i] + v * DT
            for a in ti.static(range(3)):
                if p[a] < self.lo:
                    p[a] = self.lo
                    if v[a] < 0.0:
                        v[a] = -self.e * v[a]
                elif p[a] > self.hi:
                    p[a] = self.hi
                    if v[a] > 0.0:
                        v[a] = -self.e * v[a]
            self.pos[i] = p
            self.vel[i] = v

    def step(self):
        self.step_kernel()


def make(workload, n, layout, jacobi):
    return DenseBox(n, layout, jacobi) if workload == "dense_box" else FreePoints(n, layout)


def run_one(workload, n, threads, steps, warmup, layout, jacobi):
    init_taichi(threads)
    sim = make(workload, n, layout, jacobi)
    for _ in range(warmup):
        sim.step()
    ti.sync()
    ms = []
    contacts = []
    for _ in range(steps):
        ti.sync()
        t0 = time.perf_counter()
        sim.step()
        ti.sync()
        ms.append((time.perf_counter() - t0) * 1e3)
        if workload == "dense_box":
            contacts.append(sim.contacts[None] / n)  # read outside the timed part
    med = statistics.median(ms)
    row = {
        "workload": MOTE_NAMES[workload],
        "key": workload,
        "particles": n,
        "inter_collisions": workload == "dense_box",
        "threads": threads,
        "warmup": warmup,
        "steps": steps,
        "layout": layout,
        "ms_per_step": med,
        "ns_per_particle_step": med * 1e6 / n,
        "ms_per_step_min": min(ms),
        "ms_per_step_max": max(ms),
    }
    line = f"taichi {workload:<12} particles {n:>9}  threads {threads}  median {med:10.3f} ms/step  {med * 1e6 / n:8.2f} ns/p-step"
    if workload == "dense_box":
        # The pile's state decides the work: contacts per particle (each
        # particle counts its touching neighbours), median over the timed steps.
        row["jacobi"] = jacobi
        row["contacts_per_particle"] = statistics.median(contacts)
        line += f"  {row['contacts_per_particle']:5.2f} contacts/p"
    if workload == "free_points":
        # Position and velocity read and written once: 48 bytes per particle-step.
        row["effective_gb_per_s"] = 48.0 * n / (med * 1e6)
        line += f"  {row['effective_gb_per_s']:7.2f} GB/s"
    print(line, flush=True)
    ti.reset()
    return row


# ---------------------------------------------------------------- check --


def brute_force_jacobi(x, v, r, e, average):
    """The Jacobi accumulators by all pairs in numpy, to check the grid."""
    n = len(x)
    reach = 2.0 * r
    dp = np.zeros_like(x)
    dv = np.zeros_like(v)
    for s in range(0, n, 256):
        d = x[s:s + 256, None, :] - x[None, :, :]  # (b, n, 3)
        d2 = np.einsum("bnk,bnk->bn", d, d)
        idx = np.arange(s, min(n, s + 256))
        d2[np.arange(len(idx)), idx] = np.inf  # not with itself
        touch = d2 < reach * reach
        dist = np.sqrt(np.where(touch, d2, 1.0))
        nrm = np.where(touch[..., None], d / dist[..., None], 0.0)
        dp[s:s + 256] = np.einsum("bn,bnk->bk", np.where(touch, 0.5 * (reach - dist), 0.0), nrm)
        vn = np.einsum("bnk,bnk->bn", v[s:s + 256, None, :] - v[None, :, :], nrm)
        j = np.where(touch & (vn < 0.0), -(1.0 + e) * vn * 0.5, 0.0)
        dv[s:s + 256] = np.einsum("bn,bnk->bk", j, nrm)
        if average:
            share = 1.0 / np.maximum(touch.sum(axis=1), 1)[:, None]
            dp[s:s + 256] *= share
            dv[s:s + 256] *= share
    return dp, dv


def check(threads, layout, jacobi, n_box=2000):
    ok = True

    def expect(cond, what):
        nonlocal ok
        print(f"  {'ok  ' if cond else 'FAIL'} {what}")
        ok = ok and bool(cond)

    init_taichi(threads)
    print(f"dense_box, {n_box:,} spheres, 120 steps, jacobi {jacobi}:")
    box = DenseBox(n_box, layout, jacobi)
    start_height = float(box.pos.to_numpy()[:, 1].mean())
    highest = start_height  # the mean height's largest value over the steps
    for step in range(120):
        if step == 30:
            # The grid finds exactly the pairs all-pairs finds: compare the
            # accumulators of one pass with a numpy brute force.
            box.integrate_and_count()
            box.prefix_and_scatter()
            x, v = box.pos.to_numpy(), box.vel.to_numpy()
            box.jacobi()
            dp_ref, dv_ref = brute_force_jacobi(x.astype(np.float64), v.astype(np.float64), box.r, box.e, box.average)
            err_p = np.abs(box.dpos.to_numpy() - dp_ref).max()
            err_v = np.abs(box.dvel.to_numpy() - dv_ref).max()
            expect(box.contacts[None] > 0 and err_p < 1e-5 and err_v < 1e-4,
                   f"grid pass equals all-pairs at step 30 ({box.contacts[None]} contacts, "
                   f"max |d dpos| {err_p:.1e}, max |d dvel| {err_v:.1e})")
            box.apply_and_boundary()
        else:
            box.step()
        highest = max(highest, float(box.pos.to_numpy()[:, 1].mean()))
    x, v = box.pos.to_numpy(), box.vel.to_numpy()
    r = box.r
    tol = 1e-5
    expect(np.isfinite(x).all() and np.isfinite(v).all(), "no NaN or infinity")
    inside = ((x[:, 0] >= r - tol) & (x[:, 0] <= box.width - r + tol) & (x[:, 1] >= r - tol)
              & (x[:, 1] <= box.height - r + tol) & (x[:, 2] >= r - tol) & (x[:, 2] <= box.width - r + tol))
    expect(inside.all(), f"every centre inside the box ({int((~inside).sum())} outside)")
    end_height = float(x[:, 1].mean())
    expect(highest <= start_height,
           f"mean height never above its start {start_height:.4f} m (highest {highest:.4f}, "
           f"end {end_height:.4f}): no explosion")
    speed = np.sqrt((v * v).sum(axis=1))
    print(f"       (at the end: mean speed {speed.mean():.3f} m/s, largest {speed.max():.3f} m/s, "
          f"{box.contacts[None] / n_box:.2f} contacts per particle)")
    ti.reset()

    init_taichi(threads)
    print("free_points, 10,000 points, 60 steps:")
    pts = FreePoints(10_000, layout)
    for _ in range(60):
        pts.step()
    x, v = pts.pos.to_numpy(), pts.vel.to_numpy()
    expect(np.isfinite(x).all() and np.isfinite(v).all(), "no NaN or infinity")
    expect(((x >= -10.0) & (x <= 10.0)).all(), "every point inside [-10, 10]^3")
    expect((x[:, 1] <= -10.0 + 1e-6).any(), "some points reached the floor and were held there")
    ti.reset()

    print("PASS" if ok else "FAIL")
    return ok


# ----------------------------------------------------------------- main --


def main(argv=None):
    ap = argparse.ArgumentParser(description="The Taichi peer of `mote bench scaling` (CPU backend).")
    ap.add_argument("--workload", choices=["dense_box", "free_points"], default="dense_box")
    ap.add_argument("--particles", type=int, default=None, help="default 10,000 (--check: 2,000 spheres)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--steps", type=int, default=None, help="timed steps (default: 40, 15 from 1M, 10 from 5M, as Mote)")
    ap.add_argument("--warmup", type=int, default=5, help="untimed steps first, compilation included (default 5)")
    ap.add_argument("--json", metavar="PATH", help="write the results as JSON")
    ap.add_argument("--all", action="store_true",
                    help="the standard set: dense_box 10K/100K/1M, free_points 1M/10M, Mote's step counts")
    ap.add_argument("--check", action="store_true", help="physical sanity check at small sizes; prints PASS/FAIL")
    ap.add_argument("--layout", choices=["aos", "soa"], default=DEFAULT_LAYOUT,
                    help=f"per-particle vector layout (default {DEFAULT_LAYOUT}, 5-10%% faster on dense_box)")
    ap.add_argument("--jacobi", choices=["sum", "average"], default="sum",
                    help="dense_box: add every contact's full correction (default, the workload as specified) "
                         "or divide the sums by the particle's contact count (as Mote's Jacobi scheme)")
    a = ap.parse_args(argv)
    if a.threads < 1 or (a.particles is not None and a.particles < 2):
        ap.error("--threads must be at least 1, --particles at least 2")

    if a.check:
        return 0 if check(a.threads, a.layout, a.jacobi, a.particles or 2000) else 1

    if a.all:
        runs = [(w, n, standard_steps(n), 5) for w, n in STANDARD]
    else:
        n = a.particles or 10_000
        runs = [(a.workload, n, a.steps if a.steps is not None else standard_steps(n), a.warmup)]
    rows = [run_one(w, n, a.threads, steps, warmup, a.layout, a.jacobi) for w, n, steps, warmup in runs]

    if a.json:
        root = {
            "benchmark": "scaling",
            "peer": "taichi",
            "taichi_version": ".".join(str(p) for p in ti.__version__),
            "arch": "cpu",
            "collision_pass": f"jacobi ({a.jacobi}), 1 per step",
            "cpu": cpu_model(),
            "results": rows,
        }
        with open(a.json, "w") as f:
            json.dump(root, f, indent=2)
            f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
