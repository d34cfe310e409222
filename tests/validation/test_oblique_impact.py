#!/usr/bin/env python3
"""Oblique impact of a sphere on a plane wall in gross sliding (MODELS.md section 1).

The sphere (radius R, no spin) hits the wall with normal speed v_n and tangential speed v_t, with
v_t/v_n large enough that the contact slides throughout (v_t > 3.5 mu (1+e) v_n). The friction force
is mu |F_ne|, and the damping force integrates to zero over a contact (it is d(delta^(5/4))/dt times
a constant), so the tangential impulse is mu (1+e) m v_n:
    v_t' = v_t - mu (1+e) v_n,     w' = 5/2 mu (1+e) v_n / R  along n x v_t
(here +y: motion along +x over a floor of normal +z, the sense of rolling).
Checked within 2 % (final.csv), and the change of v_t, mu (1+e) v_n, within 2 % as well.
e = 0.5, mu = 0.1, v_n = 1 m/s, v_t = 5 m/s, no gravity, no rolling friction.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

E, MU, VN, VT, R = 0.5, 0.1, 1.0, 5.0, 0.01
t = ct.Test(__doc__)
res = t.run_scenario("wall_impact.yaml", "oblique", sets=[
    "interactions.0.restitution=%g" % E, "interactions.0.friction=%g" % MU,
    "interactions.0.rolling_friction=0", "interactions.0.rolling_model=none",
    "templates.ball.spheres.0.radius=%g" % R, "particles.0.position=[0, 0, %.17g]" % (R + 1e-5),
    "particles.0.velocity=[%g, 0, %g]" % (VT, -VN)])
t.check(res.timeseries["contacts"][-1] == 0, "the contact has ended")
b = res.final[0]
vt_theory = VT - MU * (1 + E) * VN
w_theory = 2.5 * MU * (1 + E) * VN / R
print("theory  v_t' = v_t - mu (1+e) v_n = %.6g m/s, w_y' = 2.5 mu (1+e) v_n / R = %.6g rad/s"
      % (vt_theory, w_theory))
t.close_to("rebound tangential velocity vx (m/s)", b["vx"], vt_theory, rel_tol=0.02)
t.close_to("change of tangential velocity (m/s)", VT - b["vx"], MU * (1 + E) * VN, rel_tol=0.02)
t.close_to("rebound spin wy (rad/s)", b["wy"], w_theory, rel_tol=0.02)
t.close_to("rebound normal velocity vz / v_n", b["vz"] / VN, E, abs_tol=0.002)
t.check(abs(b["vy"]) < 1e-12 and abs(b["wx"]) < 1e-9 and abs(b["wz"]) < 1e-9,
        "no motion out of the plane of impact (vy %.3g, wx %.3g, wz %.3g)" % (b["vy"], b["wx"], b["wz"]))
t.check(b["vx"] - b["wy"] * R > 0, "still sliding at the end: slip velocity v_t' - w' R = %.4g m/s > 0"
        % (b["vx"] - b["wy"] * R))
t.finish()
