#!/usr/bin/env python3
"""A settled bed presses on its floor with its weight (static equilibrium, Newton's third law).

About 500 spheres start on a jittered lattice above a plane floor, inside frictionless side walls
(a separate geometry, so the walls can carry no vertical load), fall, and settle (restitution 0.3,
friction and rolling friction between the spheres and with the floor). At rest the floor's
vertical force (timeseries floor.fz, the force the particles exert) equals the total weight
sum(mass) g (masses from final.csv): within 0.5 %, both in the last row and as the mean of the last
tenth of the run. Settled means: the kinetic energy at the end is below 1e-4 of its peak during
the pour; the side walls' vertical force is nil.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

R, L, N, G = 0.004, 0.08, 500, 9.81
t = ct.Test(__doc__)
csv_path = ct.bed_csv(t, N, R, L)
res = t.run_scenario("settled_bed.yaml", "bed", sets=["particles.file=" + csv_path,
                                                       "simulation.gravity=[0, 0, %r]" % -G])
final = res.final
ts = res.timeseries
t.check(len(final) == N, "%d bodies at the end (expected %d)" % (len(final), N))
mass = sum(b["mass"] for b in final)
weight = mass * G
ke, ke_peak = res.summary["final_kinetic_energy"], ts["kinetic_energy"].max()
print("info    weight %.6g N, rms speed at the end %.3g m/s" % (weight, (2 * ke / mass) ** 0.5))
t.check(ke < 1e-4 * ke_peak, "settled: final kinetic energy %.3g J < 1e-4 of its peak %.3g J" % (ke, ke_peak))
t.check(all(R / 2 < b["x"] < L - R / 2 and R / 2 < b["y"] < L - R / 2 and R / 2 < b["z"] < 0.2 for b in final),
        "every sphere is inside the walls and above the floor")
fz = -ts["floor.fz"]
last = ts["time"] >= 0.9 * ts["time"][-1]
print("info    floor force over the last rows: " + ", ".join("%.5g" % f for f in fz[-5:]))
t.close_to("floor force at the end vs total weight (N)", fz[-1], weight, rel_tol=0.005)
t.close_to("floor force, mean of the last tenth (%d rows) (N)" % last.sum(), fz[last].mean(), weight,
           rel_tol=0.005)
t.check(abs(ts["sides.fz"][-1]) < 1e-6 * weight, "side walls carry no vertical load (%.3g N)" % ts["sides.fz"][-1])
t.finish()
