#!/usr/bin/env python3
"""Long cross-check with LIGGGHTS 3.8 (make crosscheck, docs/crosscheck.md "Clumps"): a bed of the
study's clumps poured by a factory in both codes, then the study's disk rolled through it.

scenarios/xcheck_clump_bed.yaml: 800 clumps (the study's long 2-sphere and 3-sphere shapes,
50 / 50 by number, scale 0.98; the study's soil without rolling friction, its shear modulus / 10)
poured by a static factory over the last 100 mm of a 260 x 30 mm steel bin (exported as
particletemplate/multisphere + insert/pack: the codes draw their own packings, a statistical
match), 3 seeds; the bed slopes down into the empty part. An opener disk from `clod opener`
(profile no1, 60 mm), at rest there, rolls without slip (0.3 m/s, 10 rad/s) into the bed, 10 mm
above the floor; its leading edge reaches x = 0 at t = 0.25 s, when the bed has settled.

The bed (each figure the mean over the 3 seeds, within 2 %): the floor load (the mean of -floor.fz
over 0.2 s <= t < 0.25 s) and the bulk density at t = 0.25 s (xcheck.bulk_density of each code's
spheres over the whole floor, empty columns counting 0: clod's from its final.csv of a 0.25 s run, LIGGGHTS' from the deck's dump at that
step). The disk (t >= 0.33 s, its lowest point in the bin, to the end at 0.45 s): the peak and
mean of |F| on the disk, its mean draught and vertical force per seed, and the paired difference
LIGGGHTS - clod with its 95 % CI (Student t, 2 degrees of freedom): the check is that the CI holds
0 or the difference is within 5 %, as for the disk in the sphere bed (xcheck_disk.py).
"""
import concurrent.futures
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validation"))
import clodtest as ct
import xcheck

TOL_BED = 0.02
SETTLED, STEADY, G = 0.25, 0.33, 9.81
FLOOR = ((-0.16, 0.0), (0.1, 0.03))
CELL = 0.01  # about two clump lengths
NAMES = ["long2", "triple3"]  # the factory's templates, in the deck's order
t = ct.Test(__doc__)
SCENARIO = os.path.join(ct.SCENARIOS, "xcheck_clump_bed.yaml")
stl = t.path("disk.stl")
r = t.run(["opener", "--profile", "no1", "--diameter", "60", "--hub-diameter", "20",
           "--resolution", "1.5", "--magnification", "300", "--out", stl, "--quiet"])
if r.returncode != 0:
    t.fail_now("clod opener exited %d: %s" % (r.returncode, r.stderr))

SEEDS = (1, 2, 3)


def seed_sets(seed):
    return ["geometries.disk.mesh.file=" + stl, "simulation.seed=%d" % seed]


def clod_runs(seed):
    """clod's bed (its final.csv at t = 0.25 s) and the whole run (the same, deterministic)."""
    sets = seed_sets(seed)
    bed = t.run_scenario(SCENARIO, "bed_%d" % seed, sets=sets + ["simulation.duration=%r" % SETTLED])
    return bed, t.run_scenario(SCENARIO, "roll_%d" % seed, sets=sets)


def liggghts_run(deck):
    rc, text, wall = xcheck.run_deck(deck)
    if rc != 0:
        print(text[-3000:])
        t.fail_now("LIGGGHTS exited %d" % rc)
    print("ran     LIGGGHTS on %s (%.1f s wall)" % (deck, wall), flush=True)
    return text


decks = {}
for seed in SEEDS:
    decks[seed] = t.path("roll_%d_liggghts" % seed)
    # The deck dumps every atom at t = 0.25 s (its vtk_every frames): the bed's state.
    r = xcheck.export(t, SCENARIO, decks[seed], seed_sets(seed) + ["output.vtk_every=%r" % SETTLED])
    if r.returncode != 0:
        t.fail_now("export exited %d: %s" % (r.returncode, r.stderr))
# The 6 runs are independent: side by side they use every core there is (each is one process).
with concurrent.futures.ThreadPoolExecutor(max_workers=2 * len(SEEDS)) as pool:
    clod_jobs = {seed: pool.submit(clod_runs, seed) for seed in SEEDS}
    lig_jobs = {seed: pool.submit(liggghts_run, decks[seed]) for seed in SEEDS}
    results = {seed: (clod_jobs[seed].result(), lig_jobs[seed].result()) for seed in SEEDS}

bed_rows, disk_rows = [], []
for seed in SEEDS:
    (bed, full), text = results[seed]
    deck = decks[seed]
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
    cs, ls = full.timeseries, xcheck.read_series(os.path.join(deck, "timeseries.csv"))
    t.check(min(ls["spheres"]) == max(ls["spheres"]) and min(cs["spheres"]) == max(cs["spheres"]),
            "seed %d: no sphere lost in either code (LIGGGHTS %d..%d, clod %d..%d)" % (
                seed, min(ls["spheres"]), max(ls["spheres"]), min(cs["spheres"]), max(cs["spheres"])))
    t.check(nb == 800 and len(bed.final) == 800, "seed %d: 800 clumps in both codes (LIGGGHTS %d, "
            "clod %d)" % (seed, nb, len(bed.final)))
    cp, cr, m_clod = xcheck.clod_clump_spheres(bed, templates, NAMES)
    lp = np.stack([lf["x"], lf["y"], lf["z"]], axis=1)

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
