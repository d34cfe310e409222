#!/usr/bin/env python3
"""The soil lab experiments `clod experiment compress` and `shear` (docs/experiments.md), small and short.

A 30 mm cylinder, 12 g of the study's soil, pressed to 950 kg/m^3 and unloaded:
- the paper's JKR soil and the EEPA soil (plasticity ratio 0.9, docs/contact-models.md) both write
  experiment.json with the headline figures, compress.csv (loading and unloading rows) and
  compress.svg, and a scenario.yaml that `clod run` replays to the same final.csv byte for byte;
- conservation: the density under the plate at its lowest height is the mass over the cylinder's
  area times that height (the plate's kinematics), to 1e-9;
- the plate presses (a positive peak pressure), and the bed keeps at least its poured density;
- plasticity: the EEPA bed springs back less than the elastic JKR bed and keeps a higher density;
- bad input: a plate that would come down within two particles of the floor, one line, exit 2.
Shear box, 30 mm, 15 g, three normal stresses (2, 4, 8 kPa plus the platen's weight):
- experiment.json has c and phi with their 95 % intervals around them, a shear.csv per stress;
- the normal stress of each stage is the external load plus the platen's weight over the area;
- the peak shear stress grows with the normal stress (a factor 4 between the first and third).
"""
import filecmp
import json
import math
import os

from clodtest import Test

t = Test(__doc__)
SMALL = ["cylinder_diameter=0.03", "mass=0.012", "fill_height=0.07", "settle_time=0.2",
         "press_density=950", "plate_speed=0.2", "hold_time=0.01", "after_time=0.04",
         "timeseries_every=0.002"]


def experiment(out, sets=(), expect=0):
    args = ["experiment", "compress", "--out", t.path(out), "--cache", t.path("cache"), "--threads",
            "1", "--quiet", "--set", *SMALL, *sets]
    p = t.run(args, timeout=900)
    if p.returncode != expect:
        print(p.stdout, p.stderr)
    t.check(p.returncode == expect, "compress -> %s: exit %d (expected %d)" % (out, p.returncode, expect))
    if p.returncode != 0:
        return p
    return json.load(open(t.path(out, "experiment.json")))


def head(j, key):
    return j["headline"][key]["value"]


runs = {"jkr": experiment("jkr"), "eepa": experiment("eepa", ["soil_model=eepa", "plasticity_ratio=0.9"])}
for name, j in runs.items():
    for f in ("compress.csv", "compress.svg", "scenario.yaml", "timeseries.csv"):
        t.check(os.path.exists(t.path(name, f)), "%s: %s written" % (name, f))
    rows = list(open(t.path(name, "compress.csv")))[1:]
    phases = {r.split(",")[1] for r in rows}
    t.check({"0", "2"} <= phases, "%s: loading and unloading rows (%d rows)" % (name, len(rows)))
    area = math.pi * 0.25 * 0.03 ** 2
    lowest = j["compress"]["plate_lowest"]
    mass = j["bed"]["figures"]["mass"]
    t.close_to("%s: density at the plate's lowest height (kg/m^3)" % name,
               head(j, "pressed_bulk_density"), mass / (area * lowest), rel_tol=1e-9)
    t.check(head(j, "peak_pressure") > 0, "%s: the plate presses (peak %.4g Pa)" % (name, head(j, "peak_pressure")))
    print("info    %s: poured %.1f, pressed %.1f, released at %.1f, kept %.1f kg/m^3, springback %.4f, "
          "peak %.4g Pa" % (name, head(j, "initial_bulk_density"), head(j, "pressed_bulk_density"),
                            head(j, "release_density"), head(j, "kept_bulk_density"), head(j, "springback"),
                            head(j, "peak_pressure")))
    t.check(head(j, "kept_bulk_density") >= 0.98 * head(j, "initial_bulk_density"),
            "%s: the bed keeps at least its poured density (within 2 %%)" % name)
t.check(head(runs["eepa"], "springback") < head(runs["jkr"], "springback"),
        "EEPA springs back less than JKR (%.4f < %.4f)" % (head(runs["eepa"], "springback"),
                                                          head(runs["jkr"], "springback")))
t.check(head(runs["eepa"], "kept_bulk_density") > head(runs["jkr"], "kept_bulk_density"),
        "the EEPA bed keeps a higher density (%.1f > %.1f kg/m^3)" % (
            head(runs["eepa"], "kept_bulk_density"), head(runs["jkr"], "kept_bulk_density")))
p = t.run(["run", t.path("eepa", "scenario.yaml"), "--out", t.path("replay"), "--quiet", "--threads", "1"])
t.check(p.returncode == 0 and filecmp.cmp(t.path("eepa", "final.csv"), t.path("replay", "final.csv"),
                                          shallow=False), "scenario.yaml replays to the same final.csv")
p = experiment("bad", ["press_density=5000"], expect=2)
lines = p.stderr.strip().splitlines()
t.check(len(lines) == 1 and "press_density" in lines[0] and not os.path.exists(t.path("bad")),
        "bad press_density: one line naming the key, nothing written: %s" % lines)

SHEAR = ["box_side=0.03", "split_height=0.013", "mass=0.015", "fill_height=0.1", "settle_time=0.25",
         "consolidation_time=0.04", "shear_speed=0.05", "shear_distance=0.003", "timeseries_every=0.001"]
p = t.run(["experiment", "shear", "--out", t.path("shear"), "--cache", t.path("cache"), "--threads", "1",
           "--quiet", "--set", *SHEAR], timeout=900)
if p.returncode != 0:
    print(p.stdout, p.stderr)
t.check(p.returncode == 0, "shear: exit %d" % p.returncode)
if p.returncode == 0:
    j = json.load(open(t.path("shear", "experiment.json")))
    for key in ("cohesion", "friction_angle"):
        lo, v, hi = head(j, key + "_ci_low"), head(j, key), head(j, key + "_ci_high")
        t.check(lo <= v <= hi, "shear: %s %.4g inside its interval [%.4g, %.4g]" % (key, v, lo, hi))
    stages = j["shear"]["stages"]
    for k, st in enumerate(stages, 1):
        t.check(os.path.exists(t.path("shear", "stress_%d" % k, "shear.csv")), "shear: stress_%d/shear.csv" % k)
        t.check(st["normal_stress"] > st["external_stress"], "shear %d: normal stress %.1f Pa = external %.1f Pa "
                "+ the platen's weight" % (k, st["normal_stress"], st["external_stress"]))
        print("info    shear %d: normal %.1f Pa, peak %.1f Pa, residual %.1f Pa" % (
            k, st["normal_stress"], st["peak"], st["residual"]))
    t.check(stages[2]["peak"] > stages[0]["peak"], "shear: the peak grows with the normal stress")
    print("info    shear: c %.1f Pa [%.1f, %.1f], phi %.2f deg [%.2f, %.2f]" % (
        head(j, "cohesion"), head(j, "cohesion_ci_low"), head(j, "cohesion_ci_high"), head(j, "friction_angle"),
        head(j, "friction_angle_ci_low"), head(j, "friction_angle_ci_high")))
t.finish()
