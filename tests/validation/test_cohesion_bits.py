#!/usr/bin/env python3
"""Cohesion and type C rolling keep the engine's bit-level promises.

600 spheres of two sizes thrown into a steel box (scenarios/determinism.yaml), with friction and
rolling friction, through several neighbour rebuilds:
1. gamma = 0: the same run with `cohesion: {model: jkr, surface_energy: 0}` on both pairs goes
   through the JKR arithmetic and must give byte-identical final.csv and timeseries.csv to the plain
   Hertz-Mindlin run (JKR with gamma = 0 is Hertz-Mindlin exactly).
2. Determinism: with soil-soil JKR (gamma 0.74 J/m^2, the study's value) and type C rolling, and
   soil-steel JKR with type A rolling, 1 and 2 threads give byte-identical files (the rolling springs
   are history carried over the rebuilds), and cohesion changes the result.
"""
import filecmp
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
rng = np.random.default_rng(7)
pos = ct.lattice(600, [0.006, 0.006, 0.01], [0.094, 0.054, 0.3], 0.0105, 0.001, rng)
rows = [(k + 1, *pos[k], *rng.normal(0, 0.5, 3), *rng.normal(0, 20, 3)) for k in range(len(pos))]
rng.shuffle(rows)
small = ct.write_particle_csv(t.path("small.csv"), sorted(rows[:350]))
large = ct.write_particle_csv(t.path("large.csv"), sorted(rows[350:]))
base = ["particles.0.file=" + small, "particles.1.file=" + large, "simulation.duration=0.1"]


def same(a, b, what):
    for name in ("final.csv", "timeseries.csv"):
        ok = filecmp.cmp(a.file(name), b.file(name), shallow=False)
        if not ok:
            x, y = ct.read_text(a.file(name)).splitlines(), ct.read_text(b.file(name)).splitlines()
            k = next((i for i, (p, q) in enumerate(zip(x, y)) if p != q), min(len(x), len(y)))
            print("first difference in %s at line %d:\n  %s\n  %s" % (name, k + 1, x[k], y[k]))
        t.check(ok, "%s: %s byte-identical" % (what, name))


plain = t.run_scenario("determinism.yaml", "plain", sets=base)
zero = t.run_scenario("determinism.yaml", "gamma0", sets=base + [
    "interactions.0.cohesion={model: jkr, surface_energy: 0}",
    "interactions.1.cohesion={model: jkr, surface_energy: 0}"])
info = plain.run_info
print("info    %d bodies, %d steps, %d neighbour builds, up to %d contacts"
      % (info["bodies"], info["steps"], info["neighbor_builds"], plain.timeseries["contacts"].max()))
t.check(info["neighbor_builds"] >= 5, "several neighbour rebuilds (%d)" % info["neighbor_builds"])
same(plain, zero, "JKR with gamma = 0 against Hertz-Mindlin")

cohesive = base + ["simulation.parallel_min=1",
                   "interactions.0.cohesion={model: jkr, surface_energy: 0.74}",
                   "interactions.0.rolling_model=epsd", "interactions.0.rolling_friction=0.3",
                   "interactions.1.cohesion={model: jkr, surface_energy: 0.3}"]
one = t.run_scenario("determinism.yaml", "threads1", sets=cohesive, threads=1)
two = t.run_scenario("determinism.yaml", "threads2", sets=cohesive, threads=2)
same(one, two, "JKR + type C on 1 and 2 threads")
t.check(not filecmp.cmp(one.file("final.csv"), plain.file("final.csv"), shallow=False),
        "cohesion changes the run")
t.check(one.run_info["neighbor_builds"] >= 5, "several neighbour rebuilds (%d)" % one.run_info["neighbor_builds"])
t.finish()
