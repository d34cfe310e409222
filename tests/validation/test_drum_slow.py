#!/usr/bin/env python3
"""A rotating drum half full of spheres (MODELS.md section 7: a moving mesh, wall velocity at the
contact point). Slow: about 1.5 million body-steps.

A drum of radius 4 cm and length 2 cm (a cylinder mesh of 64 segments, axis along y) between two
frictionless end planes holds some 650 spheres of radius 2 mm filling about half of it. They
settle for 0.3 s, then the drum turns at 30 rpm about its axis (from t = 0.3 s). Reported and
checked: the bed's free surface tilts in the direction of rotation (a line fitted to the highest
sphere of each of 8 bins across the drum; at least 10 degrees, reported against the spheres'
angle of repose), and the torque the particles exert on the drum about its axis opposes the
rotation and is steady after start-up: over the last second its mean is at least 5 times its
standard deviation and the means of the two halves agree within 10 %.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

RD, LD, R, RPM, T0, T1 = 0.04, 0.02, 0.002, 30.0, 0.3, 1.8
t = ct.Test(__doc__)
rng = np.random.default_rng(11)
# A loose lattice up to 1.2 cm above the axis: it settles to about half the drum.
g = np.arange(-RD + 1.2 * R, RD - 1.2 * R, 2.15 * R)
gy = np.arange(-LD / 2 + 1.2 * R, LD / 2 - 1.2 * R + 1e-9, 2.15 * R)
pos = [(x + rng.normal(0, 0.05 * R), y, z + rng.normal(0, 0.05 * R)) for x in g for y in gy for z in g
       if z <= 0.012 and math.hypot(x, z) < RD - 1.3 * R]
csv_path = ct.write_particle_csv(t.path("bed.csv"), [(k + 1, *pos[k], 0, 0, 0, 0, 0, 0) for k in range(len(pos))])
scenario = """
simulation: {duration: %r, time_step: {rayleigh_fraction: 0.25}, gravity: [0, 0, -9.81], seed: 1}
materials:
  bead: {density: 2500, poisson: 0.25, shear_modulus: 4.0e6}
  steel: {density: 7800, poisson: 0.3, youngs_modulus: 2.0e8}
  slick: {density: 7800, poisson: 0.3, youngs_modulus: 2.0e8}
interactions:
  - {pair: [bead, bead], restitution: 0.4, friction: 0.5, rolling_friction: 0.1}
  - {pair: [bead, steel], restitution: 0.4, friction: 0.6, rolling_friction: 0.1}
  - {pair: [bead, slick], restitution: 0.4, friction: 0.0, rolling_friction: 0.0, rolling_model: none}
templates:
  ball: {material: bead, spheres: [{center: [0, 0, 0], radius: %r}]}
particles: {file: bed.csv, template: ball}
geometries:
  drum: {cylinder: {center: [0, 0, 0], axis: [0, 1, 0], radius: %r, length: %r, segments: 64}, as_mesh: true,
         material: steel, motion: [{rotate: {axis: [0, 1, 0], center: [0, 0, 0], rpm: %r}, start: %r}]}
  front: {plane: {point: [0, %r, 0], normal: [0, 1, 0]}, material: slick}
  back: {plane: {point: [0, %r, 0], normal: [0, -1, 0]}, material: slick}
output: {timeseries_every: 0.01}
""" % (T1, R, RD, LD, RPM, T0, -LD / 2, LD / 2)
path = ct.write_text(t.path("drum.yaml"), scenario)
res = t.run_scenario(path, "drum", threads=2)
ts, final = res.timeseries, res.final
n = len(final)
print("info    %d spheres, %d steps, %.1f s wall" % (n, res.run_info["steps"], res.run_info["wall_seconds"]))
t.check(all(math.hypot(b["x"], b["z"]) < RD for b in final), "every sphere is inside the drum")
# Surface: highest sphere top in each of 8 bins of x across the bed, a straight line through them.
xs = np.array([b["x"] for b in final])
zs = np.array([b["z"] for b in final])
edges = np.linspace(-0.7 * RD, 0.7 * RD, 9)
cx, cz = [], []
for a, b in zip(edges[:-1], edges[1:]):
    sel = (xs >= a) & (xs < b)
    if sel.any():
        cx.append(0.5 * (a + b))
        cz.append(zs[sel].max() + R)
slope = np.polyfit(cx, cz, 1)[0]
angle = math.degrees(math.atan(slope))
print("info    surface heights across the drum: " + ", ".join("%.4f" % z for z in cz))
# Rotation about +y (right-handed, x towards z... x -> -z): the wall at x > 0 moves down, so the
# bed is carried up on the x < 0 side: the surface falls towards +x, the slope is negative.
print("info    surface tilt %.1f degrees (bead-bead friction 0.5, rolling friction 0.1)" % -angle)
t.check(-angle >= 10.0, "the surface tilts with the rotation (%.1f degrees, at least 10)" % -angle)
ty = ts["drum.ty"]
late = ts["time"] >= T1 - 1.0
m, s = ty[late].mean(), ty[late].std()
half = ts["time"] >= T1 - 0.5
m1, m2 = ty[late & ~half].mean(), ty[half].mean()
print("info    torque on the drum about its axis over the last second: mean %.4g N m, std %.3g N m; "
      "halves %.4g / %.4g N m" % (m, s, m1, m2))
t.check(m < 0, "the particles' torque opposes the rotation (mean %.4g N m about +y)" % m)
t.check(abs(m) >= 5 * s, "steady: |mean| %.3g >= 5 x std %.3g" % (abs(m), s))
t.check(abs(m1 - m2) <= 0.1 * abs(m), "steady: the two half-second means agree within 10 %")
ke = ts["kinetic_energy"]
t.check(ke[ts["time"] >= T0 + 0.2].min() > 0, "the bed moves while the drum turns")
t.finish()
