#!/usr/bin/env python3
"""The study's funnel test at full size (`clod experiment repose`, the defaults: 150 g, a 200 mm
funnel with a 40 mm outlet 50 mm above the plate; docs/calibration.md "What we measured"). Slow:
three runs of about 170 s of CPU each.

- without cohesion the funnel empties and the heap stands 20 to 40 mm high with an angle of 12 to
  22 degrees (measured 14.8 to 18.4 over five packings), a flank in at least 6 of the 8 sectors;
- at 0.05 J/m^2 the heap grows up to the outlet (apex within 5 mm of it) and is steeper than 35
  degrees (measured 39.7 to 45.2 over five packings);
- at the study's 0.74 J/m^2 the soil arches over the outlet: more than 90 % stays in the funnel,
  there is no angle, and the run says so (a warning each).
"""
import json

from clodtest import Test

t = Test(__doc__)
MASS, OUTLET = 0.15, 0.05


def funnel(gamma):
    out = "repose_%g" % gamma
    p = t.run(["experiment", "repose", "--out", t.path(out), "--cache", t.path("cache"), "--quiet", "--set",
               "surface_energy=%g" % gamma], timeout=1200)
    if p.returncode != 0:
        print(p.stdout, p.stderr)
    t.check(p.returncode == 0, "clod experiment repose at %g J/m^2: exit %d" % (gamma, p.returncode))
    with open(t.path(out, "experiment.json")) as f:
        j = json.load(f)
    h = j["heap"]
    print("        %g J/m^2: angle %s deg (sd %s, %d sectors), heap %.1f mm high, %.1f g left in the funnel, %.0f s" % (
        gamma, h["angle"], h["angle_sd"], h["fitted_sectors"], 1e3 * h["height"], 1e3 * h["held_mass"],
        j["wall_seconds"]))
    return j, h


j, h = funnel(0.0)
t.check(h["held_mass"] < 0.01 * MASS, "0 J/m^2: the funnel empties (%.2f g left)" % (1e3 * h["held_mass"]))
t.check(h["angle"] is not None and 12.0 <= h["angle"] <= 22.0, "0 J/m^2: the angle of repose %s within [12, 22] deg" % h["angle"])
t.check(h["fitted_sectors"] >= 6, "0 J/m^2: a flank in %d of 8 sectors (at least 6)" % h["fitted_sectors"])
t.check(0.020 <= h["height"] <= 0.040, "0 J/m^2: the heap %.1f mm high (20 to 40)" % (1e3 * h["height"]))
dry = h["angle"] or 0.0

j, h = funnel(0.05)
t.check(h["height"] >= OUTLET - 0.005, "0.05 J/m^2: the heap reaches the outlet (apex %.1f mm, the outlet at 50)" % (1e3 * h["height"]))
t.check(h["angle"] is not None and h["angle"] > 35.0 and h["angle"] > dry + 15.0,
        "0.05 J/m^2: the angle %s deg above 35 and 15 above the cohesionless %.1f" % (h["angle"], dry))

j, h = funnel(0.74)
t.check(h["held_mass"] > 0.9 * MASS, "0.74 J/m^2: the soil arches (%.1f of 150 g left in the funnel)" % (1e3 * h["held_mass"]))
t.check(h["angle"] is None, "0.74 J/m^2: no angle (%s)" % h["angle"])
t.check(any("arched" in w for w in j["warnings"]), "0.74 J/m^2: the run warns that it arched: %s" % j["warnings"])
t.finish()
