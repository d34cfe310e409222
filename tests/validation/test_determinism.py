#!/usr/bin/env python3
"""Determinism across thread counts (DESIGN.md: results are reproducible bit for bit).

1,200 spheres of two sizes with random velocities and spins fall into a box, with friction and
rolling friction, long enough for many neighbour-list rebuilds (run.json neighbor_builds). The
same scenario on --threads 1 and --threads 2 must give byte-identical final.csv and timeseries.csv
(every force sum is taken in a fixed order). Then again with the box as a triangle mesh and a
rotating, translating paddle (a mesh with motion) stirring the pile.
"""
import filecmp
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
rng = np.random.default_rng(2024)
spacing = 0.0105
pos = ct.lattice(1200, [0.006, 0.006, 0.01], [0.094, 0.054, 0.3], spacing, 0.001, rng)
rows = [(k + 1, *pos[k], *rng.normal(0, 0.5, 3), *rng.normal(0, 20, 3)) for k in range(len(pos))]
rng.shuffle(rows)  # the two sizes mixed over the lattice
small = ct.write_particle_csv(t.path("small.csv"), sorted(rows[:700]))
large = ct.write_particle_csv(t.path("large.csv"), sorted(rows[700:]))
# parallel_min=1: every loop runs on the thread team even for this small system (by default
# systems under 4096 spheres run serially), so the 2-thread run really splits the work.
sets = ["particles.0.file=" + small, "particles.1.file=" + large, "simulation.parallel_min=1"]
one = t.run_scenario("determinism.yaml", "threads1", sets=sets, threads=1)
two = t.run_scenario("determinism.yaml", "threads2", sets=sets, threads=2)
info1, info2 = one.run_info, two.run_info
t.check(info1["threads"] == 1 and info2["threads"] == 2,
        "run.json threads %d and %d" % (info1["threads"], info2["threads"]))
ts = one.timeseries
print("info    %d bodies, %d steps, %d neighbour builds, up to %d contacts"
      % (info1["bodies"], info1["steps"], info1["neighbor_builds"], ts["contacts"].max()))
t.check(info1["bodies"] == 1200, "1200 bodies")
t.check(info1["neighbor_builds"] >= 5, "several neighbour rebuilds (%d)" % info1["neighbor_builds"])
t.check(ts["contacts"].max() > 500, "many contacts (up to %d)" % ts["contacts"].max())
for name in ("final.csv", "timeseries.csv"):
    same = filecmp.cmp(one.file(name), two.file(name), shallow=False)
    if not same:
        a, b = ct.read_text(one.file(name)).splitlines(), ct.read_text(two.file(name)).splitlines()
        k = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
        print("first difference in %s at line %d:\n  1 thread:  %s\n  2 threads: %s"
              % (name, k + 1, a[k] if k < len(a) else "<end>", b[k] if k < len(b) else "<end>"))
    t.check(same, "%s byte-identical on 1 and 2 threads" % name)

# Mesh walls, one of them moving.
base = open(os.path.join(ct.SCENARIOS, "determinism.yaml")).read()
paddle = ("  paddle: {rectangle: {center: [0.05, 0.03, 0.03], size: [0.04, 0.05], normal: [1, 0, 0]},\n"
          "           as_mesh: true, material: steel, motion: [{rotate: {axis: [0, 0, 1], center: [0.05, 0.03, 0.03], rpm: 120}},\n"
          "                                     {translate: {velocity: [0, 0, -0.05]}, end: 0.1}]}\n")
mesh_yaml = t.path("determinism_mesh.yaml")
with open(mesh_yaml, "w") as f:
    f.write(base.replace("output:", paddle + "output:"))
msets = sets + ["geometries.bin.as_mesh=true", "geometries.bin.box.divisions=3",
                "simulation.duration=0.05"]
m1 = t.run_scenario(mesh_yaml, "mesh1", sets=msets, threads=1)
m2 = t.run_scenario(mesh_yaml, "mesh2", sets=msets, threads=2)
mts = m1.timeseries
t.check(np.abs(mts["paddle.f"]).max() > 0, "the paddle is loaded (peak %.3g N)" % np.abs(mts["paddle.f"]).max())
t.check(np.abs(mts["bin.fz"]).max() > 0, "the mesh box is loaded")
for name in ("final.csv", "timeseries.csv"):
    t.check(filecmp.cmp(m1.file(name), m2.file(name), shallow=False),
            "meshes: %s byte-identical on 1 and 2 threads" % name)
t.finish()
