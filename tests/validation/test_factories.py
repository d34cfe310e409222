#!/usr/bin/env python3
"""Particle factories with the study's soil clumps (MODELS.md section 8, STUDY.md sections 3, 5).

- A static factory asked for 0.55 kg delivers 0.55 kg to within one particle; the template mix is
  50/50 by number; every scale lies in [0.827, 1.25]; nothing overlaps a wall or another particle.
- 5000 drawn scale factors (final.csv `scale`) pass a Kolmogorov-Smirnov test against the truncated
  normal (mean 0.98, sd 0.379, [0.827, 1.25]) at alpha = 0.01.
- A dynamic factory at 1 kg/s delivers rate x time to within one particle (carry-over of the part
  of a step's share below one particle); a count rate likewise.
- A factory whose region is too small for all its particles says how many it placed and why, in
  summary.json and on the console.
- VTK: every component sphere carries its body id; bodies_*.vtu holds one point per body with its
  orientation quaternion.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
SC = "factory_bin.yaml"
R, D = 0.002, 0.001

# 1. 0.55 kg, static.
res = t.run_scenario(SC, "mass")
rows = res.final
mass = sum(r["mass"] for r in rows)
heaviest = max(r["mass"] for r in rows)
fac = res.summary["factories"][0]
print("        %d bodies, %.6f kg, heaviest %.3e kg, summary %s" % (len(rows), mass, heaviest, fac))
t.check(abs(mass - 0.55) <= heaviest, "0.55 kg within one particle: delivered %.6f kg (one particle <= %.3e kg)"
        % (mass, heaviest))
t.check(fac["complete"] and fac["placed"] == len(rows) and fac["failed"] == 0,
        "summary.json: the factory placed all %d planned particles" % fac["planned"])
n2 = sum(1 for r in rows if r["template"] == "long2")
sigma = math.sqrt(0.25 / len(rows))
t.check(abs(n2 / len(rows) - 0.5) < 4 * sigma, "template mix by number: long2 %.4f (0.5 +- 4 sigma = %.4f)"
        % (n2 / len(rows), 4 * sigma))
scales = [r["scale"] for r in rows]
t.check(min(scales) >= 0.827 and max(scales) <= 1.25, "scales in [0.827, 1.25]: [%.4f, %.4f]"
        % (min(scales), max(scales)))
# Mass of each body = rho V(template) s^3, V from the closed-form lens union for long2.
v2 = 2 * 4 / 3 * math.pi * R ** 3 - math.pi * (4 * R + D) * (2 * R - D) ** 2 / 12
worst = max(abs(r["mass"] / (1300 * v2 * r["scale"] ** 3) - 1) for r in rows if r["template"] == "long2")
t.check(worst < 5e-3, "long2 body masses = rho V_union s^3 within 0.5 %% (worst %.2e)" % worst)
t.check(res.timeseries["contacts"][0] == 0, "no contact at t = 0: the placement avoided every overlap")

# 2. Kolmogorov-Smirnov on 5000 scales.
res = t.run_scenario(SC, "ks", sets=["factories.0.count=5000", "factories.0.total_mass=100"])
x = sorted(r["scale"] for r in res.final)
n = len(x)
t.check(n == 5000, "count 5000: %d bodies" % n)


def phi(z):
    return 0.5 * math.erfc(-z / math.sqrt(2))


mu, sd, lo, hi = 0.98, 0.379, 0.827, 1.25
a, b = phi((lo - mu) / sd), phi((hi - mu) / sd)
d = max(max((phi((v - mu) / sd) - a) / (b - a) - k / n, (k + 1) / n - (phi((v - mu) / sd) - a) / (b - a))
        for k, v in enumerate(x))
crit = 1.628 / math.sqrt(n)
t.check(d < crit, "KS statistic %.4f < %.4f (alpha 0.01, n = %d)" % (d, crit, n))

# 3. Dynamic factories: 1 kg/s for 0.02 s from the lid; 2000 particles/s for 0.02 s.
dyn = ["simulation.duration=0.02", "factories.0.region=lid", "factories.0.rate=1.0",
       "factories.0.velocity=[0, 0, -2]"]
res = t.run_scenario(SC, "rate", sets=dyn)
rows = res.final
mass = sum(r["mass"] for r in rows)
steps = res.run_info["steps"]
# Budget after the steps: rate x steps x dt (the particles of the last step's share included).
target = 1.0 * steps * 4.0e-6
heaviest = max(r["mass"] for r in rows)
t.check(target - heaviest <= mass <= target, "1 kg/s over %d steps: %.6f kg delivered, rate x time %.6f kg"
        % (steps, mass, target))
res = t.run_scenario(SC, "count_rate", sets=["simulation.duration=0.02", "factories.0.region=lid",
                                             "factories.0.count_rate=2000", "factories.0.velocity=[0, 0, -2]"])
t.check(len(res.final) == int(2000 * res.run_info["steps"] * 4.0e-6 + 1e-9),
        "2000 particles/s over %d steps: %d particles" % (res.run_info["steps"], len(res.final)))
fac = res.summary["factories"][0]
t.check(not fac["complete"] and "not yet due" in fac["message"],
        "the unfinished dynamic factory says why: %s" % fac["message"])

# 4. A region too small for all: how many and why, in summary.json and on the console.
res = t.run_scenario(SC, "full", sets=["factories.0.region=corner", "factories.0.count=200",
                                        "factories.0.total_mass=100", "factories.0.max_attempts=50"])
fac = res.summary["factories"][0]
print("        %s" % fac["message"])
t.check(0 < fac["placed"] < 200 and fac["failed"] == 200 - fac["placed"],
        "small region: placed %d of 200, %d failed" % (fac["placed"], fac["failed"]))
t.check("found no free place in 50 tries" in fac["message"] and fac["message"] in res.summary["warnings"],
        "summary.json says how many and why")
t.check("warning: factory 'fill': placed %d of 200" % fac["placed"] in res.process.stderr,
        "the console says it too (with --quiet)")

# 5. VTK: component spheres carry the body id; bodies_*.vtu has centre and orientation.
try:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError as e:  # pragma: no cover
    t.fail_now("cannot import vtk (%s)" % e)
res = t.run_scenario(SC, "vtk", sets=["factories.0.count=300", "factories.0.total_mass=100",
                                       "output.vtk_every=1.0e-5"])


def read_vtu(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


last = sorted(f for f in os.listdir(res.file("vtk")) if f.startswith("bodies_"))[-1]
bodies = read_vtu(res.file(os.path.join("vtk", last)))
spheres = read_vtu(res.file(os.path.join("vtk", last.replace("bodies_", "particles_"))))
final = {int(r["id"]): r for r in res.final}
ids = vtk_to_numpy(bodies.GetPointData().GetArray("id"))
q = vtk_to_numpy(bodies.GetPointData().GetArray("orientation"))
pts = vtk_to_numpy(bodies.GetPoints().GetData())
t.check(bodies.GetNumberOfPoints() == len(final) == 300, "bodies vtu: one point per body (%d)" % bodies.GetNumberOfPoints())
worst = 0.0
for k, i in enumerate(ids):
    r = final[int(i)]
    worst = max(worst, abs(pts[k][0] - r["x"]), abs(q[k][0] - r["qw"]), abs(q[k][3] - r["qz"]))
t.check(worst < 1e-12, "bodies vtu: centres and quaternions equal final.csv (worst %.1e)" % worst)
sid = vtk_to_numpy(spheres.GetPointData().GetArray("id"))
spts = vtk_to_numpy(spheres.GetPoints().GetData())
srad = vtk_to_numpy(spheres.GetPointData().GetArray("radius"))
per_body = {}
for k, i in enumerate(sid):
    per_body.setdefault(int(i), []).append(k)
expect = {int(r["id"]): (2 if r["template"] == "long2" else 3) for r in res.final}
t.check(all(len(per_body.get(i, [])) == m for i, m in expect.items()),
        "particles vtu: every component sphere carries its body id (2 or 3 spheres per id)")
# Component spheres lie at their template offsets from the centre: |x_k - x_com| for long2 = s D/2.
worst = 0.0
for i, r in final.items():
    if r["template"] != "long2":
        continue
    for k in per_body[i]:
        dist = math.dist(spts[k], (r["x"], r["y"], r["z"]))
        worst = max(worst, abs(dist - 0.5 * D * r["scale"]), abs(srad[k] - R * r["scale"]))
t.check(worst < 1e-9, "long2 spheres at s D/2 from the centre with radius s R (worst %.1e m)" % worst)
t.finish()
