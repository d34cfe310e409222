#!/usr/bin/env python3
"""A sphere rolling across many triangle edges keeps a smooth velocity (MODELS.md section 7).

The rolling case of test_rolling_friction.py (R = 1 cm, v0 = 0.5 m/s, w0 = v0/R, friction 0.5,
rolling friction 0.1) runs twice: on the analytic plane, and on a flat mesh of 1 cm cells (two
triangles each, 4000 triangles) over which the sphere crosses some 30 edges and diagonals. Every
step is sampled. The contact keeps its tangential spring when it moves onto the next triangle, so
the kinetic energy of the mesh run equals the plane run's at every step within 1e-6 relative,
and its change from one step to the next (the velocity jump) too; the final state agrees with
the plane's within 1e-6.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

RUBBER = {"density": 2500.0, "poisson": 0.25, "youngs_modulus": 1.0e7}
R, V0, G, DT, T_END = 0.01, 0.5, 9.81, 1.0e-4, 0.5
t = ct.Test(__doc__)
m = ct.sphere_mass(RUBBER, R)
delta_eq = ct.hertz_overlap_under(m * G, ct.e_star(RUBBER, RUBBER), R)
base = open(os.path.join(ct.SCENARIOS, "rolling.yaml")).read()
mesh_floor = ("  floor: {rectangle: {center: [0.45, 0.0, 0.0], size: [1.0, 0.2], normal: [0, 0, 1], "
              "divisions: [100, 20]}, as_mesh: true, material: rubber}\n")
mesh_yaml = t.path("mesh_rolling.yaml")
with open(mesh_yaml, "w") as f:
    f.write(base.replace("  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: rubber}\n",
                         mesh_floor))
sets = ["simulation.duration=%r" % T_END, "simulation.time_step=%r" % DT,
        "output.timeseries_every=%r" % DT, "interactions.0.friction=0.5",
        "particles.0.position=[0, 0.0037, %.17g]" % (R - delta_eq),
        "particles.0.velocity=[%.17g, 0, 0]" % V0, "particles.0.angular_velocity=[0, %.17g, 0]" % (V0 / R)]
plane = t.run_scenario("rolling.yaml", "plane", sets=sets)
mesh = t.run_scenario(mesh_yaml, "mesh", sets=sets)
kp, km = plane.timeseries["kinetic_energy"], mesh.timeseries["kinetic_energy"]
t.check(len(kp) == len(km) and len(kp) > 4000, "%d sampled steps in both runs" % len(km))
n = min(len(kp), len(km))
rel = np.abs(km[:n] - kp[:n]) / kp[:n]
print("info    largest relative kinetic-energy difference mesh vs plane: %.3e" % rel.max())
t.check(rel.max() <= 1e-6, "kinetic energy equals the plane's at every step (max rel. diff. %.3e)" % rel.max())
jump = np.abs(np.diff(km[:n]) - np.diff(kp[:n])) / kp[1:n]
print("info    largest difference of a step's kinetic-energy change, relative: %.3e" % jump.max())
t.check(jump.max() <= 1e-6, "no velocity jump: each step's change equals the plane's (max %.3e)" % jump.max())
bp, bm = plane.final[0], mesh.final[0]
print("info    travelled %.4f m, %d cell edges in x" % (bm["x"], int(bm["x"] / 0.01)))
t.check(bm["x"] > 0.15, "the sphere rolled %.3f m (over %d cells)" % (bm["x"], int(bm["x"] / 0.01)))
for k in ("x", "vx", "wy"):
    t.close_to("final %s vs the plane" % k, bm[k], bp[k], rel_tol=1e-6)
t.check(mesh.timeseries["contacts"].max() == 1 and mesh.timeseries["contacts"].min() == 1,
        "exactly one contact at every step")
t.finish()
