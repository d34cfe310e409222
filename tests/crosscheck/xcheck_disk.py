#!/usr/bin/env python3
"""Long cross-check with LIGGGHTS 3.8 (make crosscheck, docs/crosscheck.md): an opener disk from
`clod opener` (profile no1 scaled to a 120 mm diameter, 10,768 triangles) rolled through a sphere
bed, 3 replicates (start states).

3000 spheres (r = 4 mm, no rolling friction; the study's clump bed is outside the export, clumps
not being mapped yet) are poured in clod around the disk at rest, its lowest point 40 mm above the
floor (scenarios/xcheck_disk.yaml). From each state the disk translates at 0.1 m/s along x and
turns about its axle at 0.1 / 0.06 rad/s (rolling without slip) for 1.2 s in clod and in
LIGGGHTS (move/mesh linear, then rotate: the superposition carries the axle). Figures per
replicate from the rows (every 1 ms) of each code's timeseries: the peak and the mean (t >= 0.3 s)
of |F| on the disk (disk.f), and the mean draught (-disk.fx) and vertical force (disk.fz). The
difference LIGGGHTS - clod is paired by start state; its mean and 95 % CI (Student t, 2 degrees of
freedom) are reported. The check: the CI of each mean figure holds 0 or the difference is within 5 %.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validation"))
import clodtest as ct
import xcheck

t = ct.Test(__doc__)
stl = t.path("disk.stl")
r = t.run(["opener", "--profile", "no1", "--diameter", "120", "--hub-diameter", "20",
           "--resolution", "2", "--magnification", "300", "--out", stl, "--quiet"])
if r.returncode != 0:
    t.fail_now("clod opener exited %d: %s" % (r.returncode, r.stderr))
SCENARIO = os.path.join(ct.SCENARIOS, "xcheck_disk.yaml")
RATE = 0.1 / 0.06
states = xcheck.blade_states(
    t, SCENARIO, 3000, 0.004, 0.32, 0.08, ((0.02, 0.038, 0.04), (0.14, 0.042, 0.16)), (31, 32, 33),
    "[{translate: {velocity: [0.1, 0, 0]}}, {rotate: {axis: [0, 1, 0], center: [0.08, 0.04, 0.10], "
    "angular_velocity: %r}}]" % RATE, 1.2, extra=["geometries.disk.mesh.file=" + stl],
    label="roll", geometry="disk")
figures = {
    "peak |F| (N)": lambda s: s["disk.f"].max(),
    "mean |F| (N)": lambda s: s["disk.f"][s["time"] >= 0.3].mean(),
    "mean draught -fx (N)": lambda s: -s["disk.fx"][s["time"] >= 0.3].mean(),
    "mean vertical fz (N)": lambda s: s["disk.fz"][s["time"] >= 0.3].mean(),
}
table = []
with open(t.path("disk_replicates.csv"), "w", encoding="utf-8") as f:
    f.write("figure,replicate,clod,liggghts\n")
    for name, fig in figures.items():
        c = np.array([fig(s[0]) for s in states])
        l = np.array([fig(s[1]) for s in states])
        for k in range(len(c)):
            f.write("%s,%d,%.9g,%.9g\n" % (name, k, c[k], l[k]))
        xcheck.paired_row(table, "disk rolled", name, c, l)
cs, ls, _ = states[0]
np.savetxt(t.path("disk_force.csv"), np.column_stack([cs["time"], cs["disk.fx"], cs["disk.fz"]]),
           delimiter=",", header="time,fx,fz", comments="")
np.savetxt(t.path("disk_force_liggghts.csv"), np.column_stack([ls["time"], ls["disk.fx"], ls["disk.fz"]]),
           delimiter=",", header="time,fx,fz", comments="")
xcheck.save_table(t, table)
for line in table:
    t.check(line[-1] != "FAIL", "%s %s: 0 in the 95 %% CI of the difference or within 5 %%" % line[:2])
t.finish()
