#!/usr/bin/env python3
"""Energy conservation of an elastic, frictionless packing (MODELS.md sections 1 and 6).

512 spheres with random velocities (normal, 1 m/s per component) in a closed box, restitution 1,
no friction, no rolling friction, no gravity: the only forces are the conservative Hertz springs
(sphere-sphere and sphere-wall), so the kinetic energy plus the Hertz strain energy
8/15 E* sqrt(R*) delta^(5/2) (timeseries columns kinetic_energy + elastic_energy) stays constant.
Velocity Verlet conserves it to O(dt^2) per contact; checked to 1e-4 relative at every row over
10,000 steps, with many collisions (counted from the contact column).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

R, L, N, STEPS, ROWS = 0.005, 0.1, 512, 10000, 100
t = ct.Test(__doc__)
rng = np.random.default_rng(12345)
spacing = L / 8
pos = ct.lattice(N, [spacing / 2] * 3, [L - spacing / 2] * 3, spacing, 0.001, rng)
vel = rng.normal(0.0, 1.0, size=(N, 3))
csv_path = ct.write_particle_csv(t.path("packing.csv"),
                                 [(k + 1, *pos[k], *vel[k], 0, 0, 0) for k in range(N)])
# dt = 0.05 T_R (about 60 steps per contact at 1 m/s); the error grows as dt^2 (2.5e-4 at 0.1 T_R).
glass = {"density": 2500.0, "poisson": 0.25, "youngs_modulus": 1.0e8}
dt = 0.05 * ct.rayleigh_step(glass, R)
res = t.run_scenario("energy_box.yaml", "energy", sets=[
    "particles.file=" + csv_path, "simulation.time_step=%.17g" % dt,
    "simulation.duration=%.17g" % (STEPS * dt), "output.timeseries_every=%.17g" % (STEPS * dt / ROWS)])
ts = res.timeseries
t.check(res.run_info["steps"] == STEPS, "run.json: %d steps" % res.run_info["steps"])
total = ts["kinetic_energy"] + ts["elastic_energy"]
drift = np.abs(total - total[0]) / total[0]
k = int(np.argmax(drift))
print("info    E(0) = %.9g J; contacts per row: mean %.1f, max %d; elastic share up to %.2e"
      % (total[0], ts["contacts"].mean(), ts["contacts"].max(), (ts["elastic_energy"] / total).max()))
print("info    kinetic energy alone changes by up to %.2e (so the collisions exchange energy)"
      % (np.abs(ts["kinetic_energy"] - total[0]).max() / total[0]))
t.check(ts["contacts"].mean() > 10, "many contacts at any time (mean %.1f)" % ts["contacts"].mean())
t.check(drift.max() <= 1e-4, "KE + elastic energy constant: largest relative change %.3e at t = %.4g s"
        " (limit 1e-4); at the end %.3e" % (drift.max(), ts["time"][k], drift[-1]))
t.finish()
