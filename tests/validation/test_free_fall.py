#!/usr/bin/env python3
"""Free fall is exact (MODELS.md section 6): velocity Verlet integrates a constant acceleration
without truncation error, so after N steps of dt (duration an exact multiple of dt)
    z = z0 + vz0 t - g t^2 / 2,   vz = vz0 - g t,   x = x0 + vx0 t,  t = N dt
to round-off: checked to 1e-9 relative (final.csv). Also: the spin stays zero, the kinetic energy
row at the end equals 1/2 m |v|^2.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

X0, V0, G = (0.1, -0.2, 1.0), (0.3, -0.1, 2.0), 9.81
DT, N = 1.0e-4, 5000
t = ct.Test(__doc__)
res = t.run_scenario("free_fall.yaml", "fall", sets=[
    "simulation.time_step=%r" % DT, "simulation.duration=%r" % (N * DT),
    "simulation.gravity=[0, 0, %r]" % -G,
    "particles.0.position=[%r, %r, %r]" % X0, "particles.0.velocity=[%r, %r, %r]" % V0])
t.check(res.run_info["steps"] == N, "run.json: %d steps (expected %d)" % (res.run_info["steps"], N))
time_end = N * DT
b = res.final[0]
t.close_to("x (m)", b["x"], X0[0] + V0[0] * time_end, rel_tol=1e-9)
t.close_to("y (m)", b["y"], X0[1] + V0[1] * time_end, rel_tol=1e-9)
t.close_to("z (m)", b["z"], X0[2] + V0[2] * time_end - 0.5 * G * time_end ** 2, rel_tol=1e-9)
t.close_to("vx (m/s)", b["vx"], V0[0], rel_tol=1e-9)
t.close_to("vz (m/s)", b["vz"], V0[2] - G * time_end, rel_tol=1e-9)
t.check(b["wx"] == 0 and b["wy"] == 0 and b["wz"] == 0, "no spin")
ke = 0.5 * b["mass"] * (b["vx"] ** 2 + b["vy"] ** 2 + b["vz"] ** 2)
t.close_to("final kinetic energy row (J)", res.timeseries["kinetic_energy"][-1], ke, rel_tol=1e-8)
t.finish()
