#!/usr/bin/env python3
"""Type C (EPSD) rolling resistance (MODELS.md section 2) holds a sphere on a slope; type A cannot.

A sphere of radius R rests on a plane inclined at theta (friction 1 > tan theta, so it cannot
slide). About the contact point gravity turns it with m g R sin theta; the type C spring resists
up to mu_r R* F_n = mu_r R m g cos theta (R* = R on a wall). So it holds for tan theta < mu_r and
rolls for tan theta > mu_r, then with the torque on its cap:
    (m + I/R^2) a = m g (sin theta - mu_r cos theta),  a = 5/7 g (sin theta - mu_r cos theta).
It starts at its Hertz overlap under m g cos theta. Measured from final.csv of runs of 0.2 s and
1.2 s (the same steps; the first 0.2 s let the spring take the load):
- type C, tan theta = 2/3 mu_r: drift over the last 1 s below 1e-6 m;
- type C, tan theta = 4/3 mu_r: the distance rolled in 1.2 s is 1/2 a t^2 within 3 %;
- type A (standard), tan theta = 2/3 mu_r: it does not hold (drift above 1e-4 m over the same 1 s):
  its torque needs a spin to act, so the sphere creeps.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

RUBBER = {"density": 2500.0, "poisson": 0.25, "youngs_modulus": 1.0e7}
R, MU_R, G = 0.01, 0.3, 9.81
t = ct.Test(__doc__)
m = ct.sphere_mass(RUBBER, R)
estar = ct.e_star(RUBBER, RUBBER)


def run(name, tan_theta, model, duration):
    th = math.atan(tan_theta)
    n = (-math.sin(th), 0.0, math.cos(th))  # the plane falls towards +x
    d_eq = ct.hertz_overlap_under(m * G * math.cos(th), estar, R)
    x = [(R - d_eq) * c for c in n]
    res = t.run_scenario("slope.yaml", name, sets=[
        "simulation.duration=%.17g" % duration, "interactions.0.rolling_model=" + model,
        "interactions.0.rolling_friction=%.17g" % MU_R,
        "geometries.slope.plane.normal=[%.17g, %.17g, %.17g]" % n,
        "particles.0.position=[%.17g, %.17g, %.17g]" % tuple(x)])
    b = res.final[0]
    return b["x"], b["y"], b["z"]


def travel(p, q):
    return math.sqrt(sum((a - b) ** 2 for a, b in zip(p, q)))


def start(tan_theta):
    th = math.atan(tan_theta)
    return [(R - ct.hertz_overlap_under(m * G * math.cos(th), estar, R)) * c
            for c in (-math.sin(th), 0.0, math.cos(th))]


hold = 2.0 / 3.0 * MU_R
p0, p1 = run("c_hold_a", hold, "epsd", 0.2), run("c_hold_b", hold, "epsd", 1.2)
drift = travel(p0, p1)
print("info    type C, tan theta %.3g < mu_r %.3g: moved %.3g m in the first 0.2 s while the spring loads"
      % (hold, MU_R, travel(start(hold), p0)))
t.check(drift < 1e-6, "type C holds the sphere: drift %.3g m over 1 s (limit 1e-6 m)" % drift)

steep = 4.0 / 3.0 * MU_R
th = math.atan(steep)
a = 5.0 / 7.0 * G * (math.sin(th) - MU_R * math.cos(th))
p_start = start(steep)
p_roll = run("c_roll", steep, "epsd", 1.2)
t.close_to("type C, tan theta %.3g > mu_r: distance rolled in 1.2 s = a t^2/2 (m)" % steep,
           travel(p_start, p_roll), 0.5 * a * 1.2 ** 2, rel_tol=0.03)

q0, q1 = run("a_hold_a", hold, "standard", 0.2), run("a_hold_b", hold, "standard", 1.2)
drift_a = travel(q0, q1)
t.check(drift_a > 1e-4, "type A does not hold it on the same slope: drift %.3g m over 1 s" % drift_a)
t.finish()
