#!/usr/bin/env python3
"""Settled beds in mesh walls: the floor carries the weight, and a pressed plate's load on top.

1. The bed of test_settled_bed.py (500 spheres, R = 4 mm, on a steel floor inside frictionless
   side walls) settles twice: with the analytic plane and box, and with both as triangle meshes
   (`as_mesh: true`; the floor an 8 cm square of 2 triangles, the box 10 triangles). At rest the
   floor force equals the weight sum(m) g within 0.5 % in both runs (the median and the mean of the
   last tenth, not the last row alone: a settled pack can still slip locally for a few ms, as it
   does at 1.97 s in one run, with a kinetic energy of 8e-6 J and a floor force 0.7 % off for one
   row), and the two floor forces agree within 0.5 %.
2. From the mesh run's final state, a plate (a 7 cm square mesh, steel) comes down at 2 cm/s
   from 2 mm above the highest sphere down to the 92nd percentile of the spheres' tops (into
   the top layer), then stays there. Once the bed is at rest again (rms speed below 1 mm/s), the floor
   force equals the weight plus the plate's force within 1 % (last row, and the means of the
   last 0.1 s), and the plate carries a load (at least 5 % of the weight).
"""
import filecmp
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

R, L, N, G = 0.004, 0.08, 500, 9.81
t = ct.Test(__doc__)
csv_path = ct.bed_csv(t, N, R, L)
sets = ["particles.file=" + csv_path, "simulation.gravity=[0, 0, %r]" % -G]
mesh_sets = ["geometries.floor.as_mesh=true", "geometries.floor.plane.size=[0.08, 0.08]",
             "geometries.floor.plane.point=[0.04, 0.04, 0]", "geometries.sides.as_mesh=true"]
ana = t.run_scenario("settled_bed.yaml", "analytic", sets=sets)
mesh = t.run_scenario("settled_bed.yaml", "mesh", sets=sets + mesh_sets)
force = {}
for name, res in (("analytic", ana), ("mesh", mesh)):
    final, ts = res.final, res.timeseries
    weight = sum(b["mass"] for b in final) * G
    last = ts["time"] >= 0.9 * ts["time"][-1]
    # The median of the last tenth, like the floor force below: the local slips of a settled pack
    # (up to 9e-6 J for a few ms) fall on the last row or not with the round-off of the rebuild
    # schedule; the median is 1.3e-7 J in both schedules.
    ke, ke_peak = np.median(ts["kinetic_energy"][last]), ts["kinetic_energy"].max()
    t.check(ke < 1e-4 * ke_peak,
            "%s: settled (kinetic energy, median of the last tenth %.3g J, peak %.3g J)" % (name, ke, ke_peak))
    fz = -ts["floor.fz"]
    t.close_to("%s: floor force, median of the last tenth (N)" % name, np.median(fz[last]), weight,
               rel_tol=0.005)
    t.close_to("%s: floor force, mean of the last tenth (N)" % name, fz[last].mean(), weight, rel_tol=0.005)
    force[name] = fz[last].mean()
t.close_to("mesh vs analytic floor force (N)", force["mesh"], force["analytic"], rel_tol=0.005)

# 2. The plate.
final = mesh.final
weight = sum(b["mass"] for b in final) * G
tops = np.sort([b["z"] + R for b in final])
z0, z1, v = tops[-1] + 0.002, np.percentile(tops, 92), 0.02
t_down = (z0 - z1) / v
hold = 1.0
scenario = open(os.path.join(ct.SCENARIOS, "settled_bed.yaml")).read()
plate_line = ("  plate: {rectangle: {center: [0.04, 0.04, %r], size: [0.07, 0.07], normal: [0, 0, -1]},\n"
             "          as_mesh: true, material: steel, motion: [{translate: {velocity: [0, 0, %r]}, start: 0, end: %r}]}\n"
             % (z0, -v, t_down))
sides = [l for l in scenario.splitlines(True) if l.startswith("  sides:")][0]
scenario = scenario.replace(sides, sides + plate_line)
plate_yaml = t.path("plate.yaml")
with open(plate_yaml, "w") as f:
    f.write(scenario)
plate_sets = ["particles.file=" + mesh.file("final.csv"), "simulation.gravity=[0, 0, %r]" % -G,
              "simulation.duration=%r" % (t_down + hold), "output.timeseries_every=0.005"] + mesh_sets
plate = t.run_scenario(plate_yaml, "plate", sets=plate_sets)
# The plate outruns the skin long before the bed under it moves: its candidates are rebuilt
# alone between full builds (docs/scenario.md, skin), and that path too gives the same bits on
# 1 and 2 threads.
mesh_builds = plate.run_info.get("mesh_neighbor_builds", 0)
t.check(mesh_builds > 0, "the plate's candidates rebuilt alone %d times (full builds: %d)"
        % (mesh_builds, plate.run_info["neighbor_builds"]))
plate2 = t.run_scenario(plate_yaml, "plate2", sets=plate_sets, threads=2)
for name in ("final.csv", "timeseries.csv"):
    t.check(filecmp.cmp(plate.file(name), plate2.file(name), shallow=False),
            "the pressing plate: %s byte-identical on 1 and 2 threads" % name)
ts = plate.timeseries
fz, fp = -ts["floor.fz"], ts["plate.fz"]
mass = sum(b["mass"] for b in final)
last = ts["time"] >= ts["time"][-1] - 0.1
rms = (2 * np.median(ts["kinetic_energy"][last]) / mass) ** 0.5
print("info    plate from z %.5f m to %.5f m (highest top %.5f m) in %.3f s" % (z0, z1, tops[-1], t_down))
t.check(rms < 1e-3, "at rest under the plate (rms speed over the last 0.1 s, median %.3g m/s)" % rms)
print("info    weight %.5g N, plate %.5g N, floor %.5g N at the end" % (weight, fp[-1], fz[-1]))
t.check(fp[-1] > 0.05 * weight, "the plate carries %.4g N (%.1f %% of the weight)" % (fp[-1], 100 * fp[-1] / weight))
t.close_to("floor force = weight + plate force, last row (N)", fz[-1], weight + fp[-1], rel_tol=0.01)
t.close_to("the same, mean of the last 0.1 s (N)", fz[last].mean(), weight + fp[last].mean(), rel_tol=0.01)
t.finish()
