#!/usr/bin/env python3
"""`clod export liggghts` of clumps (docs/crosscheck.md "Clumps"): a static factory of the study's
two clump shapes becomes particletemplate/multisphere + particledistribution/discrete/numberbased
+ insert/pack, the single sphere of the list stays in data.clod.

Checks: each template of the deck has clod's body mass (from clod's final.csv, to 1e-12); LIGGGHTS
inserts the
factory's count of bodies; the free fall (no contact in 0.02 s) gives the kinetic energy
M g^2 t^2 / 2 of the whole mass at every row in both codes (to 1e-6 in LIGGGHTS, whose log prints
the inserted mass to 7 digits; its bodies enter half a step late): fix multisphere integrates the bodies and nve/sphere the single
sphere, neither twice. And each clump key outside the export is refused with one line, exit 2,
nothing written.
"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct
import xcheck

t = ct.Test(__doc__)
SCENARIO = os.path.join(ct.SCENARIOS, "xcheck_clumps.yaml")
res = t.run_scenario(SCENARIO, "clod")
deck = t.path("deck")
r = xcheck.export(t, SCENARIO, deck)
if r.returncode != 0:
    t.fail_now("export exited %d: %s" % (r.returncode, r.stderr))
text = ct.read_text(os.path.join(deck, "in.clod"))
templates = re.findall(r"particletemplate/multisphere .* mass (\S+) use_density inertia_tensor", text)
t.check(len(templates) == 2, "two multisphere templates in the deck: %d" % len(templates))
by_template = {}
for row in res.final:
    by_template.setdefault(row["template"], row)
for mass, name in zip(templates, ("long2", "triple3")):
    body = by_template.get(name)
    if not t.check(body is not None, "clod made %s bodies" % name):
        continue
    t.close_to("%s mass in the deck" % name, float(mass), body["mass"], rel_tol=1e-12)
data = ct.read_text(os.path.join(deck, "data.clod"))
t.check("\n1 atoms\n" in data, "data.clod holds the single sphere only")
t.check("statistical match" in ct.read_text(os.path.join(deck, "README")),
        "the deck's README says the clump bed is a statistical match")

rc, out, wall = xcheck.run_deck(deck)
if rc != 0:
    print(out[-3000:])
    t.fail_now("LIGGGHTS exited %d" % rc)
inserted = re.findall(r"inserted (\d+) particle templates \(mass (\S+)\)", out)
t.check(inserted and int(inserted[0][0]) == 100, "LIGGGHTS inserted the factory's 100 bodies: %s"
        % inserted[:1])
ball = 1300 * 4 / 3 * np.pi * 0.002 ** 3
g = 9.81
ls = xcheck.read_series(os.path.join(deck, "timeseries.csv"))
# LIGGGHTS inserts in step 1's pre_exchange, after that step's first half kick: its bodies fall
# from t = dt / 2 (clod's from t = 0), the single sphere of the data file from t = 0.
m_lig, dt = float(inserted[0][1]), 4.0e-6
worst = max(abs(ke / (0.5 * g * g * (ball * tt * tt + m_lig * (tt - dt / 2) ** 2)) - 1)
            for tt, ke in zip(ls["time"], ls["kinetic_energy"]))
t.check(worst < 1e-6, "LIGGGHTS free fall: kinetic energy = g^2 (m t^2 + M (t - dt/2)^2) / 2 at "
        "every row (worst relative error %.2e, limit 1e-6; M = %.7g kg inserted)" % (worst, m_lig))
m_clod = sum(row["mass"] for row in res.final)
cs = res.timeseries
rows = cs["time"] > 0
worst = max(abs(ke / (0.5 * m_clod * g * g * tt * tt) - 1)
            for tt, ke in zip(cs["time"][rows], cs["kinetic_energy"][rows]))
# timeseries.csv prints 10 significant digits.
t.check(worst < 1e-8, "clod free fall: M g^2 t^2 / 2 (worst relative error %.2e, limit 1e-8)" % worst)

# Each clump key outside the export: one line naming it, exit 2, nothing written.
REFUSALS = [
    (["factories.0.size={distribution: normal, mean: 0.98, std: 0.379, min: 0.827, max: 1.25}"],
     "factories.0.size"),
    (["factories.0.count_rate=1000"], "factories.0"),
    (["factories.0.orientation=fixed"], "factories.0.orientation"),
    (["factories.0.velocity_spread=[0.1, 0, 0]"], "factories.0.velocity_spread"),
    (["factories.0.templates={long2: 0.5, ball: 0.5}"], "factories.0.templates"),
    (["factories.0.total_mass=0.01"], "factories.0.count"),
    (["geometries.fill.box.min=[0, 0, 0]"], "factories.0.region"),
    (["particles=[{template: long2, position: [0.01, 0.01, 0.005]}]"], "templates.long2.spheres"),
]
for sets, key in REFUSALS:
    out = t.path("refused")
    r = xcheck.export(t, SCENARIO, out, sets)
    lines = r.stderr.strip().splitlines()
    t.check(r.returncode == 2 and len(lines) == 1 and key + ":" in lines[0] and "LIGGGHTS" in lines[0]
            and not os.path.exists(out) and r.stdout == "",
            "%s refused by %s: exit %d, %r" % (sets, key, r.returncode, lines))
t.finish()
