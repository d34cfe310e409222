#!/usr/bin/env python3
"""Determinism across thread counts (DESIGN.md: results are reproducible bit for bit).

1,200 spheres of two sizes with random velocities and spins fall into a box, with friction and
rolling friction, long enough for many neighbour-list rebuilds (run.json neighbor_builds). The
same scenario on --threads 1 and --threads 2 must give byte-identical final.csv and timeseries.csv
(every force sum is taken in a fixed order).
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
t.finish()
