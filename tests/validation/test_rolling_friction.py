#!/usr/bin/env python3
"""Standard (EDEM type A) rolling friction: the rolling distance of a sphere (MODELS.md section 2).

A sphere of radius R starts rolling without slip (v0, w0 = v0/R) on a plane floor under gravity g,
with friction high enough to keep it rolling and rolling friction mu_r. The rolling torque
mu_r |F_ne| R = mu_r m g R dissipates mu_r m g v per unit time from the kinetic energy
(1/2 m v^2 + 1/2 (2/5 m R^2) (v/R)^2 = 7/10 m v^2), so the sphere stops after
    d = 7 v0^2 / (10 mu_r g)    at    t_stop = 7 v0 / (5 mu_r g).
It starts at rest on the floor at its Hertz equilibrium overlap delta_eq (4/3 E* sqrt(R) delta^1.5
= m g), z0 = R - delta_eq, so that no bounce disturbs the start.
Measured: the final x (final.csv) after a run well past t_stop; once stopped the standard model only
chatters about w = 0, so the final x is the stopping distance. Within 2 %. Also reported: the time
at which the kinetic energy first falls to 1e-6 of its start, against t_stop.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

RUBBER = {"density": 2500.0, "poisson": 0.25, "youngs_modulus": 1.0e7}
R, V0, MU_R, G = 0.01, 0.5, 0.1, 9.81
t = ct.Test(__doc__)
m = ct.sphere_mass(RUBBER, R)
delta_eq = ct.hertz_overlap_under(m * G, ct.e_star(RUBBER, RUBBER), R)
d_theory = 7 * V0 ** 2 / (10 * MU_R * G)
t_stop = 7 * V0 / (5 * MU_R * G)
print("theory  delta_eq %.4g m (%.3g R), distance %.6g m, stop time %.4g s"
      % (delta_eq, delta_eq / R, d_theory, t_stop))
res = t.run_scenario("rolling.yaml", "rolling", sets=[
    "simulation.duration=%.6g" % (1.4 * t_stop), "simulation.gravity=[0, 0, %.17g]" % -G,
    "interactions.0.rolling_friction=%.17g" % MU_R, "interactions.0.friction=0.5",
    "templates.ball.spheres.0.radius=%.17g" % R,
    "particles.0.position=[0, 0, %.17g]" % (R - delta_eq),
    "particles.0.velocity=[%.17g, 0, 0]" % V0, "particles.0.angular_velocity=[0, %.17g, 0]" % (V0 / R)])
b = res.final[0]
ts = res.timeseries
ke0 = ts["kinetic_energy"][0]
t.close_to("initial kinetic energy 7/10 m v0^2 (J)", ke0, 0.7 * m * V0 ** 2, rel_tol=1e-7)
stopped = ts["time"][ts["kinetic_energy"] <= 1e-6 * ke0]
t.check(len(stopped) > 0, "the sphere stops (kinetic energy below 1e-6 of its start)")
if len(stopped):
    print("info    kinetic energy first below 1e-6 of the start at t = %.4g s (t_stop %.4g s, %+.2f %%)"
          % (stopped[0], t_stop, 100 * (stopped[0] / t_stop - 1)))
t.close_to("rolling distance = final x (m)", b["x"], d_theory, rel_tol=0.02)
t.check(abs(b["z"] - (R - delta_eq)) < 0.1 * delta_eq,
        "it stays on the floor at its equilibrium overlap (z %.8g m, expected %.8g m)"
        % (b["z"], R - delta_eq))
t.check(math.hypot(b["vx"], b["vz"]) < 2e-3 * V0, "at rest at the end (chatter only) (|v| %.3g m/s)" % math.hypot(b["vx"], b["vz"]))
t.finish()
