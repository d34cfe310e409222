#!/usr/bin/env python3
"""The straw tube specimen (issue 6; docs/scenario.md `specimens`), built by the real example
examples/straw/tube.yaml, shortened to a 12 mm tube (about 2,100 particles of r = 1 mm; outer / inner
diameter 60 / 40 mm as in the study) so that the suite stays fast:
- the factory places every planned particle (0.46 of the tube's volume), outside the core;
- the pack is at rest when the bonds form (kinetic energy per particle < 1e-3 m g r);
- the finished tube keeps its cavity and its length: every centre between R_i + r/2 and
  R_o - r/2 from the axis, the highest within (L - 2 r, L - r/2) (the press), the lowest above r/2;
- bonds form (2 to 8 per particle) and fewer than 5 % break when the core is removed;
- the count of formed bonds is reported in summary.json and the same on every run with the seed;
  1 and 2 threads give byte-identical final.csv, bonds.csv, timeseries.csv and summary.json;
- crushed across its diameter between two plates (examples/straw/crush.yaml, the tube laid down from
  its final.csv + bonds.csv), the tube breaks bonds, and the broken percentage rises strictly from
  one 3 mm step of the ram's travel to the next (under 0.1 % before the ram touches). The crushed tube is made
  with contact radius 1.1 mm (EDEM's advice, MODELS.md section 4): with the study's 1 mm a bond
  breaks as soon as its spheres part, and the tube laid down breaks under its own weight;
- laid down on its support (examples/straw/on_support.yaml: hung on a plate through its cavity),
  the tube is carried by the plate, hangs clear of the ground and keeps over 98 % of its bonds.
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
PACKING = 0.46  # a 12 mm tube settles looser than the study's 50 mm one (0.55): its ends weigh more
sets = ["specimens.0.tube={outer_diameter: %g, inner_diameter: %g, length: %g}" % (2 * R_O, 2 * R_I, LENGTH),
        "interactions.0.bond.form_at=%g" % FORM_AT, "simulation.duration=%g" % DURATION,
        "output.vtk_every=0", "output.timeseries_every=0.005", "simulation.parallel_min=1",
        "specimens.0.packing=%g" % PACKING]
one = t.run_scenario(example, "threads1", sets=sets, threads=1)
two = t.run_scenario(example, "threads2", sets=sets, threads=2)

planned = round(PACKING * math.pi * (R_O ** 2 - R_I ** 2) * LENGTH / (4.0 / 3.0 * math.pi * R ** 3))
fac = one.summary["factories"][0]
t.check(fac["planned"] == planned and fac["placed"] == planned,
        "factory placed %d of %d planned particles (%g of the tube's volume)" % (fac["placed"], planned, PACKING))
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

# Crushing: a tube with contact radius 1.1 mm, laid down (axis along y) on the anvil, the ram
# coming down at 0.2 m/s from 0.5 mm above it.
wide = t.run_scenario(example, "wide", sets=sets + ["interactions.0.bond.contact_radius=0.0011"], threads=1)
crush = os.path.join(t.args.source, "examples", "straw", "crush.yaml")
SPEED, START = 0.2, 0.0605
top = 2 * R_O  # the tube's top once laid down (outer surface at z = 2 R_o)
csets = ["particles.file=" + wide.file("final.csv"), "particles.bonds=" + wide.file("bonds.csv"),
         "particles.translate=[0, %g, %g]" % (LENGTH / 2, R_O), "interactions.0.bond.contact_radius=0.0011",
         "simulation.duration=0.095", "output.vtk_every=0", "output.timeseries_every=0.0005"]
c = t.run_scenario(crush, "crush", sets=csets, threads=1)
ts = c.timeseries
formed = c.summary["bonds"]["formed"]
t.check(formed == wide.summary["bonds"]["intact"],
        "the laid-down tube has the saved tube's %d intact bonds (%d)" % (wide.summary["bonds"]["intact"], formed))
travel = SPEED * ts["time"] - (START - top)  # m the ram has pressed into the tube's height
broken = 100.0 * ts["bonds_broken"] / formed
before = broken[travel < 0.0]
t.check(len(before) > 0 and before.max() < 0.1,
        "laid down, the tube carries its own weight: %.3f %% broken before the ram touches (< 0.1 %%)" % before.max())
marks = [0.003 * k for k in range(0, 7)]
at = [float(broken[int(abs(travel - m).argmin())]) for m in marks]
t.check(all(b > a for a, b in zip(at, at[1:])),
        "broken % rises with the ram's travel: " + ", ".join("%.0f mm %.2f %%" % (1e3 * m, b) for m, b in zip(marks, at)))
t.check(at[-1] > 1.0, "crushing by 18 mm broke %.2f %% of the bonds (> 1 %%)" % at[-1])
fz = ts["ram.fz"][(travel > 0.001) & (travel < 0.018)]
t.check(fz.mean() > 0.0, "the tube pushes the ram up while crushed: mean ram.fz %.3f N" % fz.mean())

# On its support (examples/straw/on_support.yaml): the same tube laid down and hung on a plate
# through its cavity, 2 mm above the ground, for 0.05 s: the plate carries it (the tube falls 1 mm
# onto the plate's edges, so the load swings about its weight; the short, loosely packed ring sags
# onto the ground for a moment and springs back), it hangs clear of the ground, and it holds
# together.
support = os.path.join(t.args.source, "examples", "straw", "on_support.yaml")
ssets = ["particles.file=" + wide.file("final.csv"), "particles.bonds=" + wide.file("bonds.csv"),
         "particles.translate=[0, %g, 0.032]" % (LENGTH / 2), "interactions.0.bond.contact_radius=0.0011",
         "output.vtk_every=0", "output.timeseries_every=0.0005"]
h = t.run_scenario(support, "support", sets=ssets, threads=1)
hs = h.timeseries
mass = wide.summary["factories"][0]["placed_mass"]
end = hs["time"] > 0.03
t.check(float(abs(hs["ground.fz"][end]).max()) == 0.0,
        "hung on its support, the tube is clear of the ground after 0.03 s (it sagged onto it for a moment "
        "after the drop: largest ground.fz %.4f N)" % float(abs(hs["ground.fz"]).max()))
late = hs["support.fz"][hs["time"] > 0.02]
t.check(late.mean() < 0.0 and abs(late.mean()) > 0.3 * mass * 9.81,
        "the support carries it: mean support.fz after 0.02 s %.4f N (its weight %.4f N)" % (late.mean(), mass * 9.81))
t.check(h.summary["bonds"]["broken_percent"] < 2.0,
        "it holds together on its support: %.2f %% of its bonds broken (< 2 %%)" % h.summary["bonds"]["broken_percent"])
t.finish()
