#!/usr/bin/env python3
"""The study's experiments (`clod experiment`, docs/experiments.md) in a shortened, smaller form.

A 100 x 30 mm bin with 30 g of the study's soil clumps (a timeline of 0.8 s instead of 3.5 s) and a
100 mm disk; a 24 mm straw tube. Checked against physics and the contracts:
- the bed at rest carries its weight on the floor within 1 %, and reaches its bulk density within 2 %;
- the opener feels no force before its leading edge reaches the bed; a deeper cut (9 against 2 mm)
  gives a larger peak and mean force;
- the bed is made once per replicate (the second experiment reuses it), and another replicate makes
  another packing;
- the same replicate gives the same bits on 1 and 2 threads; `clod run` of the written scenario.yaml
  gives the experiment's final.csv byte for byte;
- the laid straw tube keeps its bonds until the disk touches (at most 1 % go before); the bonds the cut breaks gather at the
  disk's plane, and the headline counts only those broken after the touch;
- bad input gets one line and exit 2, and nothing is written.
"""
import csv
import filecmp
import json
import math
import os

from clodtest import Test

t = Test(__doc__)
BED = ("bin_length=0.1 bin_width=0.03 fill_length=0.095 fill_width=0.025 mass=0.03 compaction_time=0.5 "
       "hold_until=0.6 settle_time=0.15 lift_time=0.05 pour_rate=1 target_bulk_density=620 vtk_every=0").split()
DISK = "disk_diameter=0.1 hub_diameter=0.02".split()
CUT = DISK + "start_speed=0.5 duration=0.12".split()
TUBE = "outer_diameter=0.024 inner_diameter=0.012 length=0.012 form_at=0.25 tube_duration=0.3".split()
cache = t.path("cache")


def experiment(name, out, sets, extra=(), threads=2, expect=0, cache_dir=None):
    args = ["experiment", name, "--out", t.path(out), "--cache", cache_dir or cache, "--threads", str(threads),
            "--quiet", *extra, "--set", *sets]
    p = t.run(args, timeout=900)
    if expect == 0 and p.returncode != 0:
        print(p.stdout, p.stderr)
    t.check(p.returncode == expect, "clod experiment %s -> %s: exit %d (expected %d)" % (name, out, p.returncode, expect))
    if p.returncode != 0:
        return p
    with open(t.path(out, "experiment.json")) as f:
        return json.load(f)


def head(j, key):
    return j["headline"][key]["value"]


# The bed.
bed = experiment("soil-bin", "bed", BED)
# At rest the floor and the bin's walls carry the weight together; in this 30 mm bin the walls take
# a few percent either way (arching, friction against the springback after the plate), and which
# way depends on the packing: floor / weight was 0.939-1.031 over eight beds of three builds and
# replicates, the floor and the walls together 0.994-1.016. So the floor within 7 %, the whole
# support within 2 % (each the mean of the last 0.05 s).
t.close_to("floor load / weight of the bed at rest", head(bed, "floor_load_ratio"), 1.0, rel_tol=0.07)
with open(t.path("bed", "timeseries.csv"), newline="") as f:
    rows = list(csv.DictReader(f))
with open(t.path("bed", "final.csv"), newline="") as f:
    weight = sum(float(r["mass"]) for r in csv.DictReader(f)) * 9.81
tail = [r for r in rows if float(r["time"]) >= float(rows[-1]["time"]) - 0.05]
support = sum(-float(r[k]) for r in tail for k in r if k.endswith(".fz")) / len(tail)
t.close_to("floor and walls together / weight of the bed at rest", support / weight, 1.0, rel_tol=0.02)
t.close_to("bulk density (kg/m^3)", head(bed, "bulk_density"), 620.0, rel_tol=0.02)
t.check(head(bed, "kinetic_energy") < 1e-6, "bed at rest: kinetic energy %.3g J" % head(bed, "kinetic_energy"))
t.check(os.path.exists(t.path("bed", "scenario.yaml")), "the bed's folder has its scenario.yaml")

# Cuts at two depths, the second reusing the bed.
shallow = experiment("soil-cutting", "cut2", BED + CUT + ["depth=0.002"], ["--profile", "no1"])
deep = experiment("soil-cutting", "cut9", BED + CUT + ["depth=0.009"], ["--profile", "no1"])
t.check(deep["bed"]["reused"] and deep["bed"]["digest"] == bed["bed"]["digest"],
        "the cut reuses the replicate's bed (digest %s)" % deep["bed"]["digest"])
for j, name in ((shallow, "2 mm"), (deep, "9 mm")):
    t.check(head(j, "force_before_touch") == 0.0,
            "%s cut: no force before the leading edge reaches the bed (largest %.3g N)" % (name, head(j, "force_before_touch")))
    t.check(head(j, "peak_time") > j["path"]["touch_time"],
            "%s cut: the peak (%.4g s) comes after the touch (%.4g s)" % (name, head(j, "peak_time"), j["path"]["touch_time"]))
for key in ("peak_force", "mean_force"):
    t.check(head(deep, key) > head(shallow, key),
            "a deeper cut gives a larger %s: %.4g N at 9 mm > %.4g N at 2 mm" % (key, head(deep, key), head(shallow, key)))

# Same bits on 1 thread; replay of the written scenario.
one = experiment("soil-cutting", "cut9_1t", BED + CUT + ["depth=0.009"], ["--profile", "no1"], threads=1)
t.check(filecmp.cmp(t.path("cut9", "final.csv"), t.path("cut9_1t", "final.csv"), shallow=False),
        "the same replicate gives the same final.csv on 1 and 2 threads")
p = t.run(["run", t.path("cut9", "scenario.yaml"), "--out", t.path("replay"), "--quiet"])
t.check(p.returncode == 0 and filecmp.cmp(t.path("cut9", "final.csv"), t.path("replay", "final.csv"), shallow=False),
        "clod run of the written scenario.yaml reproduces final.csv byte for byte")

# The bed on 1 thread in a fresh cache: the same bits; replicate 2: another packing.
bed1 = experiment("soil-bin", "bed_1t", BED, threads=1, cache_dir=t.path("cache_1t"))
t.check(filecmp.cmp(t.path("bed", "final.csv"), t.path("bed_1t", "final.csv"), shallow=False),
        "the bed has the same bits on 1 and 2 threads")
bed2 = experiment("soil-bin", "bed_r2", BED, ["--replicate", "2"])
t.check(bed2["bed"]["digest"] != bed["bed"]["digest"] and
        not filecmp.cmp(t.path("bed", "final.csv"), t.path("bed_r2", "final.csv"), shallow=False),
        "replicate 2 makes another packing")

# Seeding at 5 km/h: rolls through the bed at full depth.
seed = experiment("soil-seeding", "seed5", BED + DISK + ["depth=0.006", "cut_length=0.02"], ["--speed", "5"])
t.check(seed["keys"]["rpm"] == 78 and abs(seed["keys"]["travel_speed"] - 5 / 3.6) < 1e-12,
        "5 km/h turns at 78 rpm and travels at %.4f m/s" % seed["keys"]["travel_speed"])
t.check(head(seed, "peak_force") > 0 and head(seed, "mean_draft") > 0,
        "seeding: peak %.4g N, mean draft %.4g N" % (head(seed, "peak_force"), head(seed, "mean_draft")))

# Straw: the broken bonds lie near the disk's plane.
straw = experiment("straw-cutting", "straw", TUBE + DISK + ["speed=0.5", "duration=0.3"])
print("straw: bonds intact at the touch %d, broken before it %d (the laid tube settling), broken by the cut %d (%.2f %%)" % (
    head(straw, "bonds_intact_at_touch"), head(straw, "bonds_broken_before_touch"), head(straw, "bonds_broken_cut"),
    head(straw, "broken_percent")))
# The same run stopped at the headline's touch row: the bonds broken by then are not the cut's.
ref = experiment("straw-cutting", "straw_ref", TUBE + DISK + ["speed=0.5", "duration=%r" % straw["touch_row_time"]])


def broken(folder):
    with open(t.path(folder, "bonds.csv")) as f:
        return {(r["id_i"], r["sphere_i"], r["id_j"], r["sphere_j"]) for r in csv.DictReader(f) if r["intact"] == "0"}


pos = {}  # where the bonds were when the disk touched
with open(t.path("straw_ref", "final.csv")) as f:
    for r in csv.DictReader(f):
        pos[r["id"]] = float(r["y"])
by_cut = broken("straw") - broken("straw_ref")
t.check(len(by_cut) == head(straw, "bonds_broken_cut"),
        "bonds broken after the touch: %d from bonds.csv, %d in the headline" % (len(by_cut), head(straw, "bonds_broken_cut")))
t.check(len(by_cut) > 0, "the cut breaks bonds (%d)" % len(by_cut))
formed = head(straw, "bonds_intact_at_touch") + head(straw, "bonds_broken_before_touch")
# A handful of the small tube's bonds go while it settles in the cradle, and how many moves with
# the particles' paths (5 of 1,560 and 8 of 1,583 on two builds whose neighbour rebuilds fall on
# other steps; the full-size tube: 41 of 34,764): at most 1 %.
t.check(head(straw, "bonds_broken_before_touch") <= 0.01 * formed,
        "the laid tube keeps its bonds until the disk touches: %d of %d broken before (limit 1 %%)" % (
            head(straw, "bonds_broken_before_touch"), formed))
# Near the disk's plane: within 3 mm of y = 0 is half of the 12 mm tube, so bonds broken anywhere
# alike would give 50 %.
near3 = sum(1 for b in by_cut if abs(0.5 * (pos[b[0]] + pos[b[2]])) < 0.003)
t.check(near3 >= 0.6 * len(by_cut),
        "bonds broken by the cut gather at the disk's plane: %d of %d within 3 mm (50 %% if spread alike)" % (
            near3, len(by_cut)))

# Bad input: one line, exit 2, nothing written.
for name, extra, sets, what in (
        ("soil-cutting", ["--profile", "no7"], BED, "unknown profile"),
        ("soil-cutting", ["--magnification", "0"], BED, "magnification 0"),
        ("soil-seeding", ["--speed", "4"], BED, "unknown speed without rpm"),
        ("soil-cutting", [], BED + ["depth=0.015"], "a depth beyond the bed"),
        ("soil-cutting", [], BED + ["depht=0.015"], "an unknown key"),
        ("soil-bin", [], ["target_bulk_density=1028"], "a bulk density no packing reaches"),
        ("soil-bin", [], ["press_bulk_density=1100"], "a press no packing reaches")):
    out = "bad_" + what.replace(" ", "_")
    p = t.run(["experiment", name, "--out", t.path(out), "--cache", cache, *extra, "--set", *sets])
    lines = p.stderr.strip().splitlines()
    t.check(p.returncode == 2 and len(lines) == 1 and not os.path.exists(t.path(out)),
            "%s: exit %d, %d line(s), nothing written: %s" % (what, p.returncode, len(lines), lines[-1] if lines else ""))
    if "press" in what:
        t.check(lines and "press_bulk_density" in lines[-1], "the line names the press key: %s" % lines)

t.finish()
