#!/usr/bin/env python3
"""JKR cohesion (MODELS.md section 3) in the real engine, against closed forms.

1. Pull-apart: two equal spheres (R* = R/2) start at the zero-force overlap delta_0 of
   a0^3 = 9 pi gamma R*^2 / E* and move apart at a constant relative speed v (so dense that the
   JKR impulse changes v by less than 1e-6; restitution 1, so no damping). The largest tensile force
   (timeseries max_normal_force, every step) must be within 1 % of the stable-branch minimum
   3 pi gamma R*, and the contact must end (timeseries contacts -> 0) at EDEM's cut-off
   delta_c = a_c^2/R* - sqrt(4 pi gamma a_c/E*), a_c = [9 pi gamma R*^2/(2E*)(3/4 - 1/sqrt 2)]^(1/3),
   to within the travel of one step (delta = delta_0 - v t).
2. A sphere let go touching a cohesive floor (R* = R) settles at the overlap where the JKR force
   balances its weight: F(delta) = m g solved here by bisection on the stable branch; within 1 %.
   The floor then carries m g.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

RUBBER = {"density": 2500.0, "poisson": 0.3, "youngs_modulus": 1.0e7}


def jkr(estar, r, gamma):
    """The JKR curve as functions of the contact radius a: (delta(a), F(a)), and its landmarks."""
    c = math.sqrt(4 * math.pi * gamma / estar)
    delta = lambda a: a * a / r - c * math.sqrt(a)
    force = lambda a: 4 * estar * a ** 3 / (3 * r) - 4 * math.sqrt(math.pi * gamma * estar) * a ** 1.5
    a0 = (9 * math.pi * gamma * r * r / estar) ** (1 / 3)
    a_c = (9 * math.pi * gamma * r * r / (2 * estar) * (0.75 - 1 / math.sqrt(2))) ** (1 / 3)
    a_turn = (c * r / 4) ** (2 / 3)  # d delta/d a = 0: the stable branch is a > a_turn
    return delta, force, a0, a_c, a_turn


def bisect(fun, lo, hi, n=200):
    flo = fun(lo)
    for _ in range(n):
        mid = 0.5 * (lo + hi)
        if (fun(mid) > 0) == (flo > 0):
            lo, flo = mid, fun(mid)
        else:
            hi = mid
    return 0.5 * (lo + hi)


t = ct.Test(__doc__)

# 1. Pull-apart at constant speed.
R, GAMMA, V = 0.005, 0.5, 2.0e-3
estar = ct.e_star(RUBBER, RUBBER)
r_eff = R / 2
delta, force, a0, a_c, a_turn = jkr(estar, r_eff, GAMMA)
d0, dc = delta(a0), delta(a_c)
pull_off = 3 * math.pi * GAMMA * r_eff
dt = 1.0e-6
duration = 1.3 * (d0 - dc) / V
print("theory  E* %.6g Pa, R* %.4g m, delta_0 %.6g m, delta_c %.6g m, 3 pi gamma R* %.6g N"
      % (estar, r_eff, d0, dc, pull_off))
x = R - d0 / 2
res = t.run_scenario("jkr_pair.yaml", "pull", sets=[
    "simulation.duration=%.17g" % duration, "simulation.time_step=%.17g" % dt,
    "output.timeseries_every=%.17g" % dt,
    "interactions.0.cohesion.surface_energy=%.17g" % GAMMA,
    "templates.ball.spheres.0.radius=%.17g" % R,
    "particles.0.position=[%.17g, 0, 0]" % -x, "particles.1.position=[%.17g, 0, 0]" % x,
    "particles.0.velocity=[%.17g, 0, 0]" % (-V / 2), "particles.1.velocity=[%.17g, 0, 0]" % (V / 2)])
ts = res.timeseries
t.close_to("largest tensile force = 3 pi gamma R* (N)", ts["max_normal_force"].max(), pull_off,
           rel_tol=0.01)
touching = ts["time"][ts["contacts"] > 0]
t.check(len(touching) < len(ts["time"]), "the contact ends within the run")
# The engine evaluates the contact at the end of each step, at delta = delta_0 - v t.
d_last = d0 - V * touching[-1]
d_first_free = d0 - V * ts["time"][ts["contacts"] == 0][0]
print("info    last overlap in contact %.8g m, first overlap out of contact %.8g m" % (d_last, d_first_free))
t.check(d_first_free < dc <= d_last + 1e-3 * V * dt,
        "the contact ends at delta_c = %.8g m (between %.8g and %.8g m, one step of travel %.3g m)"
        % (dc, d_first_free, d_last, V * dt))
speed = math.hypot(*[res.final[1][k] - res.final[0][k] for k in ("vx", "vy", "vz")])
t.close_to("the relative speed stays constant (m/s)", speed, V, rel_tol=1e-6)

# 2. A sphere resting on a cohesive floor.
GAMMA_W = 0.2
m = ct.sphere_mass(RUBBER, R)
w = m * 9.81
delta, force, a0, a_c, a_turn = jkr(estar, R, GAMMA_W)
a_eq = bisect(lambda a: force(a) - w, a_turn, 10 * a0 + 1e-3)
d_eq = delta(a_eq)
print("theory  m g %.6g N, pull-off 3 pi gamma R %.6g N (Bond number %.3g), equilibrium delta %.8g m "
      "(Hertz alone %.8g m)" % (w, 3 * math.pi * GAMMA_W * R, 3 * math.pi * GAMMA_W * R / w, d_eq,
                                ct.hertz_overlap_under(w, estar, R)))
res = t.run_scenario("jkr_wall.yaml", "wall", sets=[
    "interactions.0.cohesion.surface_energy=%.17g" % GAMMA_W,
    "templates.ball.spheres.0.radius=%.17g" % R, "particles.0.position=[0, 0, %.17g]" % R])
b = res.final[0]
t.close_to("resting overlap R - z (m)", R - b["z"], d_eq, rel_tol=0.01)
t.close_to("floor load fz = -m g (N)", res.timeseries["floor.fz"][-1], -w, rel_tol=1e-3)
t.check(abs(b["vz"]) < 1e-6, "at rest (vz %.3g m/s)" % b["vz"])

# 3. `clod check` prints, per cohesive pair, 3 pi gamma R*, delta_c and the Bond number, for two
#    spheres (R* = R/2) and for a sphere on the wall (R* = R).
import re
r = t.run(["check", ct.scenario_path("jkr_wall.yaml"), "--set",
           "interactions.0.cohesion.surface_energy=%.17g" % GAMMA_W])
print(r.stdout)
t.check(r.returncode == 0, "clod check exits 0")
lines = [l for l in r.stdout.splitlines() if "smallest sphere" in l and "pull-off" in l]
t.check(len(lines) == 2, "a smallest-sphere line for the sphere pair and for the wall")
for line, rr in zip(lines, (R / 2, R)):
    nums = re.search(r"pull-off 3 pi gamma R\* (\S+) N, cut-off delta_c (\S+) m, Bond number (\S+)", line)
    t.check(nums is not None, "the line has the three numbers")
    if nums:
        delta, force, a0, a_c, a_turn = jkr(estar, rr, GAMMA_W)
        f_po = 3 * math.pi * GAMMA_W * rr
        t.close_to("check: pull-off at R* %.4g (N)" % rr, float(nums.group(1)), f_po, rel_tol=1e-3)
        t.close_to("check: delta_c at R* %.4g (m)" % rr, float(nums.group(2)), delta(a_c), rel_tol=1e-3)
        t.close_to("check: Bond number at R* %.4g" % rr, float(nums.group(3)), f_po / w, rel_tol=2e-3)
t.finish()
