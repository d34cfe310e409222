#!/usr/bin/env python3
"""Normal impact of a sphere on a plane wall: the restitution coefficient (MODELS.md section 1).

EDEM's damping F_nd = -2 sqrt(5/6) beta sqrt(S_n m*) v_n with beta = ln e / sqrt(ln^2 e + pi^2) and
no tension clamp gives back the input restitution at any speed, so the rebound speed over the impact
speed, -vz'/vz (final.csv, after the contact has ended), must equal e within 0.002 for
e in {0.2, 0.4, 0.6, 0.8}. No gravity, no friction; about 750 steps per contact. Also: the
peak floor force of summary.json (over every step) is at least the largest sampled row.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

V = 1.0  # m/s, impact speed
t = ct.Test(__doc__)
for e in (0.2, 0.4, 0.6, 0.8):
    res = t.run_scenario("wall_impact.yaml", "e%.1f" % e, sets=[
        "interactions.0.restitution=%g" % e, "interactions.0.clamp_tension=false",
        "particles.0.velocity=[0, 0, %.17g]" % -V])
    t.check(res.timeseries["contacts"][-1] == 0, "e = %.1f: the contact has ended" % e)
    b = res.final[0]
    t.close_to("e = %.1f: rebound/impact speed" % e, b["vz"] / V, e, abs_tol=0.002)
    # summary.json's peak is taken over every step; the rows sample it every 20 steps.
    peak, sampled = res.summary["geometries"]["floor"]["peak_force"], res.timeseries["floor.f"].max()
    t.check(sampled <= peak <= 1.01 * sampled, "e = %.1f: summary peak floor force %.6g N, largest sampled "
            "row %.6g N" % (e, peak, sampled))
t.finish()
