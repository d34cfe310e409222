#!/usr/bin/env python3
"""The study's straw tube at full size (examples/straw/tube.yaml unchanged: outer / inner diameter
60 / 40 mm, length 50 mm, 10,313 particles of r = 1 mm, bonds at 0.5 s, core removed then), built on 1
and on 2 threads: byte-identical final.csv, bonds.csv, timeseries.csv and summary.json; the count of
formed bonds is reported (2 to 8 per particle); the tube keeps its cavity open (fewer than 1 % of the
centres inside R_i + r/2) and its length (highest centre within (L - 2 r, L)); fewer than 10 % of the
bonds break when the core goes. Prints the body-steps per second of each run (label slow: about 5
minutes on 2 cores).
"""
import filecmp
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
example = os.path.join(t.args.source, "examples", "straw", "tube.yaml")
R_O, R_I, LENGTH, R = 0.030, 0.020, 0.050, 0.001
sets = ["output.vtk_every=0"]
one = t.run_scenario(example, "threads1", sets=sets, threads=1)
two = t.run_scenario(example, "threads2", sets=sets, threads=2)
for r in (one, two):
    info = r.run_info
    print("speed   %d thread(s): %.3e body-steps/s over the whole build (%d steps, %.1f s)"
          % (info["threads"], info["body_steps_per_second"], info["steps"], info["wall_seconds"]))
planned = round(0.55 * math.pi * (R_O ** 2 - R_I ** 2) * LENGTH / (4.0 / 3.0 * math.pi * R ** 3))
fac = one.summary["factories"][0]
t.check(fac["placed"] == planned == 10313, "placed %d of %d planned particles" % (fac["placed"], planned))
rows = one.final
inside = sum(1 for r in rows if math.hypot(r["x"], r["y"]) < R_I + 0.5 * R)
t.check(inside < 0.01 * len(rows), "cavity open: %d centres inside R_i + r/2 (< 1 %%)" % inside)
top = max(r["z"] for r in rows)
t.check(LENGTH - 2 * R < top < LENGTH, "length: highest centre %.5f m within (L - 2r, L)" % top)
bonds = one.summary["bonds"]
t.check(2.0 < 2.0 * bonds["formed"] / planned < 8.0,
        "bonds formed %d (%.2f per particle)" % (bonds["formed"], 2.0 * bonds["formed"] / planned))
t.check(bonds["broken_percent"] < 10.0, "%.2f %% of the bonds broke when the core went (< 10 %%)" % bonds["broken_percent"])
t.check(bonds["formed"] == two.summary["bonds"]["formed"], "same count of formed bonds on both runs: %d" % bonds["formed"])
for name in ("final.csv", "bonds.csv", "timeseries.csv", "summary.json"):
    t.check(filecmp.cmp(one.file(name), two.file(name), shallow=False), "%s byte-identical on 1 and 2 threads" % name)
t.finish()
