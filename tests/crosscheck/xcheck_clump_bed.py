#!/usr/bin/env python3
"""Long cross-check with LIGGGHTS 3.8 (make crosscheck, docs/crosscheck.md "Clumps"): a bed of the
study's clumps poured by a factory in both codes, then the study's disk rolled through it.

scenarios/xcheck_clump_bed.yaml: 2000 clumps (the study's long 2-sphere and 3-sphere shapes,
50 / 50 by number, scale 0.98; the study's soil without rolling friction) poured by a static
factory into a 160 x 40 mm steel bin (exported as particletemplate/multisphere + insert/pack: the
codes draw their own packings, a statistical match), 3 seeds. An opener disk from `clod opener`
(profile no1, 120 mm) rolls without slip (0.3 m/s, 5 rad/s) from outside the bin, 15 mm deep;
its leading edge reaches the bin at t = 0.35 s, when the bed has settled.

The bed (each figure the mean over the 3 seeds, within 2 %): the floor load (the mean of -floor.fz
over 0.3 s <= t < 0.35 s) and the bulk density at t = 0.35 s (xcheck.bulk_density of each code's
spheres: clod's from its final.csv of a 0.35 s run, LIGGGHTS' from the deck's dump at that
step). The disk (t >= 0.5 s, when it is wholly in the bed, to the end at 0.75 s): the peak and
mean of |F| on the disk, its mean draught and vertical force per seed, and the paired difference
LIGGGHTS - clod with its 95 % CI (Student t, 2 degrees of freedom): the check is that the CI holds
0 or the difference is within 5 %, as for the disk in the sphere bed (xcheck_disk.py).
"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validation"))
import clodtest as ct
import xcheck

TOL_BED = 0.02
SETTLED, STEADY, G = 0.35, 0.5, 9.81
FLOOR = ((0.0, 0.0), (0.16, 0.04))
CELL = 0.008  # two clump lengths
NAMES = ["long2", "triple3"]  # the factory's templates, in the deck's order
t = ct.Test(__doc__)
SCENARIO = os.path.join(ct.SCENARIOS, "xcheck_clump_bed.yaml")
stl = t.path("disk.stl")
r = t.run(["opener", "--profile", "no1", "--diameter", "120", "--hub-diameter", "20",
           "--resolution", "2", "--magnification", "300", "--out", stl, "--quiet"])
if r.returncode != 0:
    t.fail_now("clod opener exited %d: %s" % (r.returncode, r.stderr))

bed_rows, disk_rows = [], []
for seed in (1, 2, 3):
    sets = ["geometries.disk.mesh.file=" + stl, "simulation.seed=%d" % seed]
    bed = t.run_scenario(SCENARIO, "bed_%d" % seed, sets=sets + ["simulation.duration=%r" % SETTLED])
    full = t.run_scenario(SCENARIO, "roll_%d" % seed, sets=sets)
    deck = t.path("roll_%d_liggghts" % seed)
    # The deck dumps every atom at t = 0.35 s (its vtk_every frames): the bed's state.
    r = xcheck.export(t, SCENARIO, deck, sets + ["output.vtk_every=%r" % SETTLED])
    if r.returncode != 0:
        t.fail_now("export exited %d: %s" % (r.returncode, r.stderr))
    rc, text, wall = xcheck.run_deck(deck)
    if rc != 0:
        print(text[-3000:])
        t.fail_now("LIGGGHTS exited %d" % rc)
    print("ran     LIGGGHTS on %s (%.1f s wall)" % (deck, wall), flush=True)
    templates = xcheck.deck_templates(deck)
    inserted = re.findall(r"inserted (\d+) particle templates \(mass (\S+)\)", text)
    dt = float(re.search(r"^timestep (\S+)$", ct.read_text(os.path.join(deck, "in.clod")), re.M).group(1))
    dump = os.path.join(deck, "post", "dump%d.liggghts" % int(round(SETTLED / dt)))
    lf = xcheck.read_dump(dump)
    # The bodies' mass from the atom count: n3 three-sphere and n2 two-sphere bodies.
    nb = int(inserted[0][0])
    n3 = len(lf["id"]) - 2 * nb
    m_lig = (nb - n3) * templates[0][2] + n3 * templates[1][2]
    t.close_to("seed %d: LIGGGHTS' body mass from its atom count vs its log (kg)" % seed, m_lig,
               float(inserted[0][1]), rel_tol=1e-6)
    t.check(nb == 2000 and len(bed.final) == 2000, "seed %d: 2000 clumps in both codes (LIGGGHTS %d, "
            "clod %d)" % (seed, nb, len(bed.final)))
    cp, cr, m_clod = xcheck.clod_clump_spheres(bed, templates, NAMES)
    lp = np.stack([lf["x"], lf["y"], lf["z"]], axis=1)
    cs, ls = full.timeseries, xcheck.read_series(os.path.join(deck, "timeseries.csv"))

    def floor_load(s):
        keep = (s["time"] >= SETTLED - 0.05) & (s["time"] < SETTLED - 1e-9)
        return -s["floor.fz"][keep].mean()

    bed_rows.append(((floor_load(cs), floor_load(ls)),
                     (xcheck.bulk_density(cp, cr, m_clod, *FLOOR, CELL),
                      xcheck.bulk_density(lp, lf["radius"], m_lig, *FLOOR, CELL)),
                     (m_clod * G, m_lig * G)))
    steady = lambda s: s["time"] >= STEADY
    disk_rows.append([(f(cs), f(ls)) for f in (
        lambda s: s["disk.f"][steady(s)].max(),
        lambda s: s["disk.f"][steady(s)].mean(),
        lambda s: -s["disk.fx"][steady(s)].mean(),
        lambda s: s["disk.fz"][steady(s)].mean())])

table = []
with open(t.path("clump_bed_seeds.csv"), "w", encoding="utf-8") as f:
    f.write("figure,seed,clod,liggghts\n")
    for k, name in enumerate(("floor load (N)", "bulk density (kg/m^3)", "weight (N)")):
        c = np.array([row[k][0] for row in bed_rows])
        l = np.array([row[k][1] for row in bed_rows])
        for s in range(len(c)):
            f.write("%s,%d,%.9g,%.9g\n" % (name, s + 1, c[s], l[s]))
        print("clump bed  %-22s clod %s  LIGGGHTS %s" % (name, np.array2string(c, precision=5),
                                                         np.array2string(l, precision=5)))
        if k < 2:
            xcheck.row(table, "clump bed", name.split(" (")[0], c.mean(), l.mean(), TOL_BED,
                       unit=name.split("(")[1].rstrip(")"))
    for k, name in enumerate(("peak |F| (N)", "mean |F| (N)", "mean draught -fx (N)",
                              "mean vertical fz (N)")):
        c = np.array([row[k][0] for row in disk_rows])
        l = np.array([row[k][1] for row in disk_rows])
        if k == 0:
            t.check(c.min() > 0 and l.min() > 0, "the disk meets the bed in every run of both codes")
        for s in range(len(c)):
            f.write("disk %s,%d,%.9g,%.9g\n" % (name, s + 1, c[s], l[s]))
        xcheck.paired_row(table, "disk in clump bed", name, c, l)
xcheck.save_table(t, table)
for line in table:
    t.check(line[-1] == "pass", "%s %s: %s" % (line[0], line[1], line[5] if isinstance(line[5], str)
                                                else "within %.0f %%" % (100 * line[5])))
t.finish()
