#!/usr/bin/env python3
"""A cohesive heap stands steeper (JKR cohesion with type C rolling, MODELS.md sections 2-3).

2,000 spheres of two sizes (1.8 and 2.2 mm) stand as a loose column (radius 25 mm) on a rough floor
and collapse into a heap under gravity, with type C rolling resistance (mu_r 0.3). Once with
gamma = 0 and once with JKR cohesion gamma = 0.2 J/m^2 (Bond number 3 pi gamma R*/(m g) about 2 for
two small spheres). The angle of the heap is measured on a fitted surface: the top of the heap over a
grid of 4 mm cells (the highest sphere top in each cell) is fitted by least squares with a cone
z = h - tan(alpha) r about the heap's axis, over the cells between 15 % and 85 % of the peak height.
Both angles are printed; the cohesive heap must stand at least 3 degrees steeper, and both heaps must
have come to rest (at most 2 % of the spheres faster than 1 mm/s: type C has no twisting resistance,
so a loose sphere or doublet may keep spinning about the vertical).
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
rng = np.random.default_rng(11)
pts = []
spacing = 0.0047
for z in np.arange(0.0025, 1.0, spacing):
    for x in np.arange(-0.025, 0.0251, spacing):
        for y in np.arange(-0.025, 0.0251, spacing):
            if x * x + y * y <= 0.025 ** 2:
                pts.append((x, y, z))
    if len(pts) >= 2000:
        break
pts = np.array(pts[:2000]) + rng.uniform(-2e-4, 2e-4, size=(2000, 3))
order = rng.permutation(2000)
rows = [(k + 1, *pts[k], 0, 0, 0, 0, 0, 0) for k in range(2000)]
small = ct.write_particle_csv(t.path("small.csv"), [rows[k] for k in sorted(order[:1000])])
large = ct.write_particle_csv(t.path("large.csv"), [rows[k] for k in sorted(order[1000:])])
print("info    column of 2000 spheres, radius 25 mm, height %.3f m" % pts[:, 2].max())
radius = {}
for k in order[:1000]:
    radius[k + 1] = 0.0018
for k in order[1000:]:
    radius[k + 1] = 0.0022


def angle(res):
    f = res.final
    x = np.array([b["x"] for b in f])
    y = np.array([b["y"] for b in f])
    top = np.array([b["z"] + radius[int(b["id"])] for b in f])
    cx, cy = x.mean(), y.mean()
    cell = 0.004
    grid = {}
    for xi, yi, zi in zip(x, y, top):
        key = (math.floor((xi - cx) / cell), math.floor((yi - cy) / cell))
        grid[key] = max(grid.get(key, 0.0), zi)
    r = np.array([math.hypot((i + 0.5) * cell, (j + 0.5) * cell) for i, j in grid])
    h = np.array(list(grid.values()))
    peak = h.max()
    sel = (h > 0.15 * peak) & (h < 0.85 * peak)
    slope, intercept = np.polyfit(r[sel], h[sel], 1)
    return math.degrees(math.atan(-slope)), peak, int(sel.sum())


sets = ["particles.0.file=" + small, "particles.1.file=" + large]
angles = {}
for gamma in (0.0, 0.2):
    res = t.run_scenario("heap.yaml", "gamma_%g" % gamma,
                         sets=sets + ["interactions.0.cohesion.surface_energy=%g" % gamma], threads=2)
    a, peak, cells = angle(res)
    angles[gamma] = a
    speeds = [math.sqrt(b["vx"] ** 2 + b["vy"] ** 2 + b["vz"] ** 2) for b in res.final]
    moving = sum(1 for v in speeds if v > 1e-3)
    print("info    gamma %.2g J/m^2: heap angle %.2f deg (fitted over %d cells), peak height %.4f m, "
          "%d spheres faster than 1 mm/s (largest %.3g m/s)" % (gamma, a, cells, peak, moving, max(speeds)))
    # Type C has no twisting resistance (MODELS.md: w_r drops its part along n), so a few loose
    # spheres or cohesive doublets may keep spinning about the vertical without dissipating: rest is
    # judged on 98 % of the spheres.
    t.check(moving <= 40, "gamma %.2g: the heap is at rest (%d of 2000 spheres faster than 1 mm/s)"
            % (gamma, moving))
t.check(angles[0.2] > angles[0.0] + 3.0, "the cohesive heap stands steeper: %.2f deg against %.2f deg"
        % (angles[0.2], angles[0.0]))
t.finish()
