#!/usr/bin/env python3
"""Head-on elastic impact of two identical spheres against Hertz theory (MODELS.md section 1).

Spheres of radius r and mass m meet at relative speed V with restitution 1, no friction and no
gravity. With R* = r/2, m* = m/2 and 1/E* = 2 (1 - nu^2)/E, Hertz gives
    delta_max = (15 m* V^2 / (16 E* sqrt(R*)))^(2/5),
    F_max     = 4/3 E* sqrt(R*) delta_max^(3/2),
    t_c       = 2.87 (m*^2 / (R* E*^2 V))^(1/5).
Measured (time step t_c/2000, a timeseries row every step): the largest max_overlap, the largest
max_normal_force, and the contact duration = (rows with contacts >= 1) x dt. Each within 1 %.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

GLASS = {"density": 2500.0, "poisson": 0.25, "youngs_modulus": 1.0e9}
R = 0.01          # m, sphere radius
V = 1.0           # m/s, relative speed
GAP = 2.0e-5      # m, initial gap between the surfaces
STEPS_PER_CONTACT = 2000

t = ct.Test(__doc__)
m_eff = ct.sphere_mass(GLASS, R) / 2
r_eff = R / 2
es = ct.e_star(GLASS, GLASS)
delta_max = (15 * m_eff * V ** 2 / (16 * es * r_eff ** 0.5)) ** 0.4
f_max = 4.0 / 3.0 * es * r_eff ** 0.5 * delta_max ** 1.5
scale = (m_eff ** 2 / (r_eff * es ** 2 * V)) ** 0.2
t_c = 2.87 * scale
t_c_exact = ct.hertz_time_constant() * scale
dt = float("%.3g" % (t_c / STEPS_PER_CONTACT))
duration = GAP / V + 1.3 * t_c
print("theory  delta_max %.6g m, F_max %.6g N, t_c %.6g s (2.87 is the rounded constant; exact %.5f"
      " gives %.6g s), dt %.4g s = t_c/%.0f" % (delta_max, f_max, t_c, ct.hertz_time_constant(),
                                                t_c_exact, dt, t_c / dt))

x0 = R + GAP / 2
res = t.run_scenario("hertz_impact.yaml", "impact", sets=[
    "simulation.time_step=%.17g" % dt, "output.timeseries_every=%.17g" % dt,
    "simulation.duration=%.17g" % duration,
    "materials.glass.youngs_modulus=%.17g" % GLASS["youngs_modulus"],
    "templates.ball.spheres.0.radius=%.17g" % R,
    "particles.0.position=[%.17g, 0, 0]" % -x0, "particles.0.velocity=[%.17g, 0, 0]" % (V / 2),
    "particles.1.position=[%.17g, 0, 0]" % x0, "particles.1.velocity=[%.17g, 0, 0]" % (-V / 2)])
ts = res.timeseries
t.check(len(ts["time"]) > 0.9 * duration / dt, "a timeseries row every step (%d rows)" % len(ts["time"]))
t.check(ts["contacts"][-1] == 0, "the spheres have separated at the end")
t.close_to("peak overlap (m)", ts["max_overlap"].max(), delta_max, rel_tol=0.01)
t.close_to("peak normal force (N)", ts["max_normal_force"].max(), f_max, rel_tol=0.01)
duration_measured = (ts["contacts"] >= 1).sum() * dt
t.close_to("contact duration (s) vs 2.87 (...)^(1/5)", duration_measured, t_c, rel_tol=0.01)
t.close_to("contact duration (s) vs exact constant", duration_measured, t_c_exact, rel_tol=0.01)
final = res.final
v1, v2 = final[0]["vx"], final[1]["vx"]
t.close_to("rebound speed ratio (e = 1)", (v2 - v1) / V, 1.0, rel_tol=0.01)
t.finish()
