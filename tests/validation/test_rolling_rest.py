#!/usr/bin/env python3
"""Standard (type A) rolling friction stops a spin and keeps it stopped with `rolling_limiter: body`.

A sphere of radius r is held by six fixed spheres, one on each side along the axes, each pressed
into it by delta (no gravity, no sliding friction: the normal forces cancel and only the rolling
torques act). It starts spinning at w0 about a skew axis. Each contact's standard rolling torque is
mu_r F_n L along -w/|w| (L = r - delta/2, F_n = 4/3 E* sqrt(R* delta) delta, R* = r/2), so the
spin falls at the constant rate alpha = 6 mu_r F_n L / I, I = 2/5 m r^2, and stops at
t_stop = w0 / alpha (MODELS.md section 2).

The type A torque is discontinuous at w = 0, so once stopped it only chatters about 0 unless the step
keeps it from reversing the spin. `rolling_limiter: body` caps the sum of the body's standard rolling
torques at what stops the spin in the step; `true` (per contact) caps each contact's at I |w| / dt,
and with six contacts their sum still overshoots. Checked: with `body`, t_stop within two steps, the
spin then exactly 0 (|w| below 1e-9 of the per-step change alpha dt); without a limiter and with the
per-contact one, the chatter that remains (reported, and required to be far above body's).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

SOIL = {"density": 1300.0, "poisson": 0.37, "shear_modulus": 1.0e8}
R, DELTA, MU_R, DT = 0.002, 2.0e-5, 0.01, 2.0e-6
AXIS = [1.0 / math.sqrt(14.0), 2.0 / math.sqrt(14.0), 3.0 / math.sqrt(14.0)]
W0 = 200.0
t = ct.Test(__doc__)
m = ct.sphere_mass(SOIL, R)
inertia = 0.4 * m * R * R
fn = 4.0 / 3.0 * ct.e_star(SOIL, SOIL) * math.sqrt(0.5 * R * DELTA) * DELTA
alpha = 6.0 * MU_R * fn * (R - 0.5 * DELTA) / inertia
t_stop = W0 / alpha
print("theory  F_n %.4g N per contact, alpha %.4g rad/s^2, t_stop %.4g s (%.1f steps), per-step change %.4g rad/s"
      % (fn, alpha, t_stop, t_stop / DT, alpha * DT))

c = 2 * R - DELTA
fixed = "".join("  - {template: ball, position: [%r, %r, %r], fixed: true}\n" % p for p in
                [(c, 0, 0), (-c, 0, 0), (0, c, 0), (0, -c, 0), (0, 0, c), (0, 0, -c)])


def run(limiter):
    yaml = ("simulation: {duration: %r, time_step: %r, gravity: [0, 0, 0], seed: 1}\n"
            "materials:\n  soil: {density: 1300, poisson: 0.37, shear_modulus: 1.0e8}\n"
            "interactions:\n  - {pair: [soil, soil], restitution: 0.5, friction: 0.0, rolling_friction: %r,\n"
            "     rolling_limiter: %s}\n"
            "templates:\n  ball: {material: soil, spheres: [{center: [0, 0, 0], radius: %r}]}\n"
            "particles:\n  - {template: ball, position: [0, 0, 0], angular_velocity: [%r, %r, %r]}\n%s"
            "output: {timeseries_every: %r, vtk_every: 0}\n"
            % (2.5 * t_stop, DT, MU_R, limiter, R, W0 * AXIS[0], W0 * AXIS[1], W0 * AXIS[2], fixed, DT))
    path = t.path("rest_%s.yaml" % limiter)
    ct.write_text(path, yaml)
    res = t.run_scenario(path, "rest_" + limiter)
    free = min(res.final, key=lambda b: b["x"] ** 2 + b["y"] ** 2 + b["z"] ** 2)  # the held one
    w_end = math.sqrt(free["wx"] ** 2 + free["wy"] ** 2 + free["wz"] ** 2)
    ts = res.timeseries
    ke0 = ts["kinetic_energy"][0]
    stopped = ts["time"][ts["kinetic_energy"] <= 1e-12 * ke0]
    return res, w_end, ke0, stopped


res, w_body, ke0, stopped = run("body")
t.close_to("initial kinetic energy 1/2 I w0^2 (J)", ke0, 0.5 * inertia * W0 ** 2, rel_tol=1e-6)
t.check(len(stopped) > 0, "the spin stops (kinetic energy below 1e-12 of its start)")
if len(stopped):
    t.close_to("stop time (s), within two steps (the capped step and the half kick after it)",
               stopped[0], t_stop, abs_tol=2.01 * DT)
t.check(w_body <= 1e-9 * alpha * DT,
        "stopped for good with rolling_limiter: body (|w| at the end %.3g rad/s)" % w_body)
for limiter in ("none", "true"):
    _, w_end, _, _ = run(limiter)
    print("info    rolling_limiter %s: |w| at the end %.4g rad/s (%.3g of the per-step change)"
          % (limiter, w_end, w_end / (alpha * DT)))
    t.check(w_end > 1e3 * max(w_body, 1e-300),
            "rolling_limiter %s leaves a chatter far above body's (%.3g vs %.3g rad/s)" % (limiter, w_end, w_body))
t.finish()
