#!/usr/bin/env python3
"""The straw tube specimen (issue 6; docs/scenario.md `specimens`), built by the real example
examples/straw/tube.yaml, shortened to a 12 mm tube (about 2,600 particles of r = 1 mm, outer / inner
diameter 60 / 40 mm as in the study) so that the suite stays fast:
- the factory places every planned particle, outside the core and inside the mould;
- the pack is at rest when the bonds form (kinetic energy per particle far below m g r);
- the tube has its length (the press) and its cavity (the core): no particle centre inside
  R_i + r/2, none above length - r/2 + r/4 ... within stated tolerances below;
- bonds form and most survive the removal of the core and the press;
- the count of formed bonds is reported in summary.json and is the same on every run with the same
  seed; 1 and 2 threads give byte-identical final.csv, bonds.csv, timeseries.csv and summary.json.
"""
import csv
import filecmp
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
example = os.path.join(t.args.source, "examples", "straw", "tube.yaml")
R_O, R_I, LENGTH, R = 0.030, 0.020, 0.012, 0.001
FORM_AT, DURATION = 0.2, 0.26
sets = ["specimens.0.tube={outer_diameter: %g, inner_diameter: %g, length: %g}" % (2 * R_O, 2 * R_I, LENGTH),
        "interactions.0.bond.form_at=%g" % FORM_AT, "simulation.duration=%g" % DURATION,
        "output.vtk_every=0", "output.timeseries_every=0.005", "simulation.parallel_min=1"]
one = t.run_scenario(example, "threads1", sets=sets, threads=1)
two = t.run_scenario(example, "threads2", sets=sets, threads=2)

planned = round(0.58 * math.pi * (R_O ** 2 - R_I ** 2) * LENGTH / (4.0 / 3.0 * math.pi * R ** 3))
fac = one.summary["factories"][0]
t.check(fac["planned"] == planned and fac["placed"] == planned,
        "factory placed %d of %d planned particles (0.58 of the tube's volume)" % (fac["placed"], planned))
rows = one.final
t.check(len(rows) == planned, "final.csv has %d bodies" % len(rows))

# Geometry of the finished tube (the core and the press are gone: the bonds hold it).
rho = [math.hypot(r["x"], r["y"]) for r in rows]
z = [r["z"] for r in rows]
t.check(min(rho) > R_I + 0.5 * R, "cavity kept: smallest centre radius %.5f m > R_i + r/2 = %.5f m" % (min(rho), R_I + 0.5 * R))
t.check(max(rho) < R_O - 0.5 * R, "inside the mould: largest centre radius %.5f m < R_o - r/2 = %.5f m" % (max(rho), R_O - 0.5 * R))
t.check(min(z) > 0.5 * R, "on the floor: lowest centre %.5f m > r/2" % min(z))
t.check(LENGTH - 2.0 * R < max(z) < LENGTH - 0.5 * R,
        "length from the press: highest centre %.5f m within (L - 2r, L - r/2) = (%.4f, %.4f)" % (max(z), LENGTH - 2 * R, LENGTH - 0.5 * R))

# At rest when the bonds form: kinetic energy per particle << m g r (the energy of a one-radius drop).
ts = one.timeseries
m = ct.sphere_mass({"density": 470.0}, R)
k = max(i for i in range(len(ts["time"])) if ts["time"][i] <= FORM_AT + 1e-9)
ke = ts["kinetic_energy"][k] / planned
t.check(ke < 1e-3 * m * 9.81 * R, "at rest at form_at: kinetic energy per particle %.3e J < 1e-3 m g r = %.3e J" % (ke, 1e-3 * m * 9.81 * R))

bonds = one.summary["bonds"]
per_particle = 2.0 * bonds["formed"] / planned
t.check(2.0 < per_particle < 8.0, "bonds formed %d: %.2f per particle (a random pack touches 4 to 6 neighbours)" % (bonds["formed"], per_particle))
t.check(bonds["broken_percent"] < 5.0, "the tube survives the removal of the core: %.2f %% of the bonds broken (< 5 %%)" % bonds["broken_percent"])
t.check(bonds["formed"] == two.summary["bonds"]["formed"], "same seed, same count of formed bonds: %d and %d" % (bonds["formed"], two.summary["bonds"]["formed"]))
t.check(one.run_info["threads"] == 1 and two.run_info["threads"] == 2, "ran on 1 and 2 threads")
for name in ("final.csv", "bonds.csv", "timeseries.csv", "summary.json"):
    if name == "bonds.csv" and not os.path.exists(one.file(name)):
        t.check(False, "bonds.csv written")
        continue
    t.check(filecmp.cmp(one.file(name), two.file(name), shallow=False), "%s byte-identical on 1 and 2 threads" % name)
t.finish()
