#!/usr/bin/env python3
"""The calibration experiments (`clod experiment drop|incline|repose|cone`, docs/calibration.md).

- drop: a sphere of the study's soil dropped on the steel plate returns the pair's input restitution
  within 2 % (from the rebound height, e = sqrt(h_rebound / h_drop)), at the study's 0.112 and at 0.5;
- incline: the block's sliding angle on the slowly tilted plate matches atan(friction) within 2 degrees
  for the soil-steel friction 0.252 and for 0.5;
- repose: a shortened, small funnel test (20 g; an 80 mm outlet and a 70 degree funnel, as the cohesive
  soil arches over the study's 40 mm outlet, and over 50 mm, at this size) gives a larger angle of repose with the
  study's surface energy 0.74 J/m^2 than without cohesion;
- cone: on a small bed, the force on the cone grows with depth (the mean of three insertions at
  different places in the bin), and cone.csv and cone.svg are written;
- bad input: one line naming the key, exit 2, nothing written.
"""
import csv
import json
import math
import os

from clodtest import Test

t = Test(__doc__)


def experiment(name, out, sets=(), extra=(), expect=0):
    args = ["experiment", name, "--out", t.path(out), "--cache", t.path("cache"), "--threads", "1", "--quiet",
            *extra]
    if sets:
        args += ["--set", *sets]
    p = t.run(args, timeout=600)
    if p.returncode != expect:
        print(p.stdout, p.stderr)
    t.check(p.returncode == expect, "clod experiment %s -> %s: exit %d (expected %d)" % (name, out, p.returncode, expect))
    if p.returncode != 0:
        return p
    with open(t.path(out, "experiment.json")) as f:
        return json.load(f)


def head(j, key):
    return j["headline"][key]["value"]


# drop
for e in (0.112, 0.5):
    j = experiment("drop", "drop_%g" % e, ["interactions.1.restitution=%g" % e])
    t.close_to("drop: restitution from the rebound height (input %g)" % e, head(j, "restitution"), e, rel_tol=0.02)
    t.close_to("drop: the impact speed sqrt(2 g h)", head(j, "impact_speed"), math.sqrt(2 * 9.81 * 0.1), rel_tol=1e-3)

# incline
for mu in (0.252, 0.5):
    j = experiment("incline", "incline_%g" % mu, ["interactions.1.friction=%g" % mu])
    expected = math.degrees(math.atan(mu))
    t.close_to("incline: sliding angle of the block (friction %g), deg" % mu, head(j, "slide_angle"), expected, abs_tol=2.0)
    t.close_to("incline: atan(friction) as the experiment read it", head(j, "atan_friction"), expected, abs_tol=1e-9)

# repose: a shortened funnel
FUNNEL = ("mass=0.02 funnel_top_diameter=0.14 outlet_diameter=0.08 funnel_angle=70 fill_rate=0.2 settle_time=0.1 "
          "heap_time=0.4").split()
# The heap of a shortened funnel is small (a few degrees, 2-3 degrees between its sectors), and one
# packing's angle moves by a degree or two with any change that moves the particles' paths (the
# angle at 0.74 J/m^2 was 5.6, 3.8 and 2.4 degrees for replicate 1 on three builds): the means of
# three replicates are compared.
angles = {}
for g in (0.0, 0.74):
    angles[g] = []
    for rep in (1, 2, 3):
        j = experiment("repose", "repose_%g_r%d" % (g, rep), FUNNEL + ["surface_energy=%g" % g],
                       ["--replicate", str(rep)])
        angles[g].append(head(j, "angle_of_repose"))
        t.check(head(j, "held_mass") < 0.1 * 0.02, "repose (%g J/m^2, r%d): the funnel emptied (%.3g kg left)" % (g, rep, head(j, "held_mass")))
        t.check(j["heap"]["fitted_sectors"] == 8, "repose (%g J/m^2, r%d): a flank in all 8 sectors" % (g, rep))
        print("        angle of repose at %g J/m^2, replicate %d: %.2f deg (sd %.2f; left %.2f, right %.2f)" % (
            g, rep, angles[g][-1], head(j, "angle_sd"), head(j, "left_angle"), head(j, "right_angle")))
mean = {g: sum(a) / len(a) for g, a in angles.items()}
t.check(mean[0.74] > mean[0.0] + 1.0,
        "the angle of repose grows with the surface energy: %.2f deg at 0.74 J/m^2 > %.2f deg at 0 (means of 3)" % (mean[0.74], mean[0.0]))

# cone, on a small bed (as test_experiments.py's, 45 g: 24 mm deep)
BED = ("bin_length=0.1 bin_width=0.03 fill_length=0.095 fill_width=0.025 mass=0.045 compaction_time=0.5 "
       "hold_until=0.6 settle_time=0.15 lift_time=0.05 pour_rate=1 target_bulk_density=620 vtk_every=0").split()
# The cone (12.8 mm) is a few clumps wide, so one insertion's force is a run of jams and releases
# (rows of 0.4-1.3 N against a plateau of 0.02-0.4 N) wherever it meets a locked clump, and which
# half of the path a jam falls in moves with the particles' paths (the rebuild schedule, the seed):
# over 10 insertions (two builds, seeds 1-3, and two more places in seed 1's bed) the deeper half's
# mean was 1.04-37x the shallower half's at 9 and 0.80x at one. As ASABE S313.3 does with a field's
# readings, the check averages insertions: three, at x = 30, 50 and 70 mm in the same bed (20 mm
# apart, more than the cone's diameter, so each meets its own packing); their means were 0.159 and
# 0.008 N, and 0.248 and 0.133 N, on the two builds.
def cone_halves(out):
    with open(t.path(out, "cone.csv")) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    half = len(rows) // 2
    shallow = sum(r["force"] for r in rows[:half]) / half
    deep = sum(r["force"] for r in rows[half:]) / (len(rows) - half)
    print("        cone in %s: mean %.4g N in the deeper half, %.4g N above" % (out, deep, shallow))
    return rows, shallow, deep


j = experiment("cone", "cone", BED + ["max_depth=0.01", "speed=0.1"])
rows, shallow, deep = cone_halves("cone")
t.check(len(rows) > 10 and os.path.exists(t.path("cone", "cone.svg")), "cone: cone.csv (%d rows) and cone.svg" % len(rows))
halves = [(shallow, deep)]
for x in (0.03, 0.07):
    experiment("cone", "cone_x%g" % x, BED + ["max_depth=0.01", "speed=0.1", "cone_x=%g" % x])
    halves.append(cone_halves("cone_x%g" % x)[1:])
shallow = sum(h[0] for h in halves) / len(halves)
deep = sum(h[1] for h in halves) / len(halves)
t.check(deep > shallow > -1e-9,
        "cone: the force grows with depth (means of 3 insertions: %.4g N in the deeper half, %.4g N above)" % (deep, shallow))
area = math.pi * 0.25 * 0.01283 ** 2
t.check(all(abs(r["cone_index"] - r["force"] / area) <= 1e-6 * max(1.0, abs(r["cone_index"])) for r in rows),
        "cone: the cone index is the force over the base area")

# bad input
p = t.run(["experiment", "repose", "--out", t.path("bad"), "--set", "outlet_diameter=0.3"])
t.check(p.returncode == 2 and "outlet_diameter" in p.stderr and len(p.stderr.strip().splitlines()) == 1,
        "repose: an outlet wider than the funnel is one line naming the key, exit 2: %s" % p.stderr.strip())
t.check(not os.path.exists(t.path("bad")), "nothing was written")
p = t.run(["experiment", "drop", "--method", "cylinder", "--out", t.path("bad2")])
t.check(p.returncode == 2 and "--method" in p.stderr, "--method with drop: exit 2 naming --method")
t.finish()
