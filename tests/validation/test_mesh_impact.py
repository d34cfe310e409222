#!/usr/bin/env python3
"""A sphere dropped on a flat triangle mesh rebounds as on the analytic plane (MODELS.md section 7).

The floor is a 0.4 m square cut into 4 x 4 cells of two triangles. The sphere lands on a face, on
an edge between two cells, on a cell's diagonal, and on a vertex shared by six triangles. Each
shared edge and vertex belongs to one triangle, so there is exactly one contact: the rebound speed
over the impact speed equals the analytic plane's within 1e-3 (and the input e within 0.002), and
the peak floor force (summary.json, over every step) equals the face landing's within 0.5 %.
Then an oblique impact with friction 0.3 onto the vertex: the tangential spring and the spin
after the bounce agree with the plane's to 1e-6 relative. Last, a sphere pressed into a corner of a
closed box (touching its three faces) is thrown off with friction and bounces across the box: with the
box as 108 triangles (3 x 3 cells a face) its final state equals the analytic box's within 1e-6.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

V, E = 1.0, 0.5
t = ct.Test(__doc__)
common = ["interactions.0.restitution=%g" % E, "particles.0.velocity=[0, 0, %r]" % -V]
plane = t.run_scenario("wall_impact.yaml", "plane", sets=common)
e_plane = plane.final[0]["vz"] / V
peak_plane = plane.summary["geometries"]["floor"]["peak_force"]
t.close_to("plane: rebound/impact speed", e_plane, E, abs_tol=0.002)
peaks = {}
for name, (x, y) in [("face", (0.03, 0.07)), ("edge", (0.0, 0.05)), ("diagonal", (0.05, 0.05)),
                     ("vertex", (0.0, 0.0)), ("other vertex", (0.1, -0.1))]:
    res = t.run_scenario("mesh_impact.yaml", name.replace(" ", "_"),
                         sets=common + ["particles.0.position=[%r, %r, 0.01001]" % (x, y)])
    b = res.final[0]
    t.check(res.timeseries["contacts"][-1] == 0, "%s: the contact has ended" % name)
    t.close_to("%s: rebound/impact speed vs the plane's" % name, b["vz"] / V, e_plane, abs_tol=1e-3)
    t.check(abs(b["vx"]) < 1e-12 and abs(b["vy"]) < 1e-12, "%s: no sideways velocity (%.2g, %.2g)"
            % (name, b["vx"], b["vy"]))
    peaks[name] = res.summary["geometries"]["floor"]["peak_force"]
    print("info    %s: peak force %.9g N (plane %.9g N), max contacts %d" %
          (name, peaks[name], peak_plane, res.timeseries["contacts"].max()))
    t.check(res.timeseries["contacts"].max() == 1, "%s: one contact at most" % name)
for name in ("edge", "diagonal", "vertex", "other vertex"):
    t.close_to("%s: peak force vs the face landing (N)" % name, peaks[name], peaks["face"], rel_tol=0.005)
t.close_to("face: peak force vs the plane (N)", peaks["face"], peak_plane, rel_tol=1e-6)

# Oblique, with friction: the history of the tangential spring matters.
obl = ["interactions.0.friction=0.3", "particles.0.velocity=[0.4, 0.1, -1.0]"]
p2 = t.run_scenario("wall_impact.yaml", "plane_oblique", sets=common[:1] + obl)
m2 = t.run_scenario("mesh_impact.yaml", "vertex_oblique",
                    sets=common[:1] + obl + ["particles.0.position=[0.0, 0.0, 0.01001]"])
for k in ("vx", "vy", "vz", "wx", "wy"):
    t.close_to("oblique on a vertex: %s vs the plane" % k, m2.final[0][k], p2.final[0][k],
               rel_tol=1e-6)

# A closed box: analytic faces against triangles, a corner impact and more bounces.
box_yaml = t.path("box_throw.yaml")
ct.write_text(box_yaml, """simulation: {duration: 0.12, time_step: 2.0e-6, gravity: [0, 0, 0], seed: 1}
materials:
  glass: {density: 2500, poisson: 0.25, youngs_modulus: 1.0e9}
interactions:
  - {pair: [glass, glass], restitution: 0.7, friction: 0.3, rolling_friction: 0.05}
templates:
  ball: {material: glass, spheres: [{center: [0, 0, 0], radius: 0.01}]}
particles:
  - {template: ball, id: 1, position: [0.009999, 0.009999, 0.009999], velocity: [-0.3, 0.9, 0.6], angular_velocity: [5, 0, 0]}
geometries:
  box: {box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}, material: glass}
output: {timeseries_every: 1.0e-3}
""")
ana = t.run_scenario(box_yaml, "box_analytic")
mesh = t.run_scenario(box_yaml, "box_mesh", sets=["geometries.box.as_mesh=true", "geometries.box.box.divisions=3"])
t.check(ana.timeseries["contacts"].max() == 3 and mesh.timeseries["contacts"].max() == 3,
        "the corner: 3 contacts at once (analytic %d, mesh %d)"
        % (ana.timeseries["contacts"].max(), mesh.timeseries["contacts"].max()))
fa, fm = ana.final[0], mesh.final[0]
print("info    final position %.5f %.5f %.5f, speed %.4f m/s" % (fa["x"], fa["y"], fa["z"],
      (fa["vx"] ** 2 + fa["vy"] ** 2 + fa["vz"] ** 2) ** 0.5))
for k in ("x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"):
    t.close_to("closed box: final %s, mesh vs analytic" % k, fm[k], fa[k], rel_tol=1e-6)
t.finish()
