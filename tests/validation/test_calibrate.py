#!/usr/bin/env python3
"""`clod calibrate PLAN.yaml` (docs/calibration.md) on the drop test, whose rebound is known:
h_rebound = e^2 h_drop.

- brent (Boost's TOMS 748), one parameter: the soil-steel restitution that makes a sphere dropped
  20 mm rebound 1.8 mm (e = 0.3) is found, its rebound within the target's tolerance; calibration.csv
  has a row per run, calibration.json the estimate, calibration.svg the target band (also in the
  folder's `clod report` page);
- a rerun of the plan reuses every finished run (no case folder is run again) and gives the same estimate;
- bisection with a range that does not bracket the target says so and exits 1;
- response-surface, two parameters (the restitution and an inert rolling friction) and two targets of
  the same run (the rebound height and the velocity ratio): the confirmation run at the NLopt optimum of
  the fitted quadratics meets both, and the fitted models are in calibration.json;
- a bad plan (a parameter key the experiment does not have; bisection with two parameters) is one line
  naming the plan's line, exit 2, and nothing is written.
"""
import csv
import json
import os

from clodtest import Test

t = Test(__doc__)


def write(name, text):
    path = t.path(name)
    with open(path, "w") as f:
        f.write(text)
    return path


def calibrate(plan, out, expect=0):
    p = t.run(["calibrate", plan, "--out", t.path(out), "--threads", "1", "--quiet"], timeout=900)
    if p.returncode != expect:
        print(p.stdout, p.stderr)
    t.check(p.returncode == expect, "clod calibrate %s: exit %d (expected %d)" % (os.path.basename(plan), p.returncode, expect))
    return p


H, E = 0.02, 0.3
plan = write("brent.yaml", """name: drop-e
experiment: drop
set: {drop_height: %g}
method: brent
targets:
  - {response: rebound_height, value: %.10g, tolerance: %.10g}
parameters:
  - {key: interactions.1.restitution, min: 0.05, max: 0.9}
max_evaluations: 12
confirmation_replicates: 2
""" % (H, E * E * H, 0.005 * E * E * H))
calibrate(plan, "brent")
with open(t.path("brent", "calibration.json")) as f:
    j = json.load(f)
t.check(j["status"] == "converged", "brent: converged (%s)" % j["message"])
e = j["estimate"][0]
t.close_to("brent: the restitution found", e, E, rel_tol=0.02)
rebound = j["optimum"]["responses"]["rebound_height"]["mean"]
t.close_to("brent: its rebound height (m)", rebound, E * E * H, rel_tol=0.005)
conf = j["optimum"]["confirmed"]
t.check(conf["stage"] == "confirmation" and [c[-3:] for c in conf["cases"]] == ["_r2", "_r3"]
        and conf["responses"]["rebound_height"]["meets_target"],
        "brent: confirmed at two other seeds (%s)" % conf["cases"])
with open(t.path("brent", "calibration.csv")) as f:
    rows = list(csv.DictReader(f))
n_runs = sum(len(point["cases"]) for point in j["runs"])
t.check(len(rows) == n_runs and len(rows) >= 3, "calibration.csv: one row per run (%d of %d)" % (len(rows), n_runs))
with open(t.path("brent", "calibration.svg")) as f:
    svg = f.read()
t.check("target-band" in svg and svg.count('class="run"') == len(rows), "calibration.svg: the band and every run")
p = t.run(["report", t.path("brent")])
with open(t.path("brent", "report.html")) as f:
    page = f.read()
t.check(p.returncode == 0 and 'class="chart calibration-chart"' in page, "clod report of the folder shows calibration.svg")
cases = sorted(os.listdir(t.path("brent", "cases")))
stamps = {c: os.path.getmtime(t.path("brent", "cases", c, "experiment.json")) for c in cases if not c.endswith(".lock")}
calibrate(plan, "brent")
with open(t.path("brent", "calibration.json")) as f:
    again = json.load(f)
t.check(again["estimate"] == j["estimate"], "rerun: the same estimate")
t.check(all(os.path.getmtime(t.path("brent", "cases", c, "experiment.json")) == s for c, s in stamps.items()),
        "rerun: every finished run reused (%d runs, none run again)" % len(stamps))

# Not bracketed.
bad = write("narrow.yaml", open(plan).read().replace("brent", "bisection").replace("max: 0.9", "max: 0.2"))
p = calibrate(bad, "narrow", expect=1)
t.check("does not bracket" in p.stderr, "bisection: a range that misses the target is told: %s" % p.stderr.strip())

# Response surface, two parameters and two targets.
rs = write("rs.yaml", """name: drop-rs
experiment: drop
set: {drop_height: 0.01}
method: response-surface
targets:
  - {response: rebound_height, value: 0.0016, tolerance: 0.00004}
  - {response: velocity_ratio, value: 0.4, tolerance: 0.01}
parameters:
  - {key: interactions.1.restitution, min: 0.2, max: 0.6}
  - {key: interactions.1.rolling_friction, min: 0.05, max: 0.3}
steepest_steps: 3
confirmation_replicates: 2
""")
calibrate(rs, "rs")
with open(t.path("rs", "calibration.json")) as f:
    r = json.load(f)
t.check(r["status"] == "converged", "response-surface: the confirmation meets both targets (%s)" % r["message"])
t.check(set(r["stages"]) == {"first-order", "steepest", "three-level"},
        "response-surface: its stages %s" % sorted(r["stages"]))
model = r["stages"]["three-level"]["models"]["rebound_height"]
t.check(model["r_squared"] > 0.99, "response-surface: the quadratic of the rebound fits (R^2 %.5f)" % model["r_squared"])
t.close_to("response-surface: the restitution found", r["optimum"]["parameters"]["interactions.1.restitution"], 0.4,
           rel_tol=0.02)

# A bad plan.
typo = write("typo.yaml", open(plan).read().replace("interactions.1.restitution", "restitutoin"))
p = t.run(["calibrate", typo, "--out", t.path("typo")])
t.check(p.returncode == 2 and "typo.yaml:" in p.stderr and len(p.stderr.strip().splitlines()) == 1,
        "a bad parameter key: one line naming the plan file and line, exit 2: %s" % p.stderr.strip())
t.check(not os.path.exists(t.path("typo")), "nothing was written")
two = write("two.yaml", open(rs).read().replace("response-surface", "bisection"))
p = t.run(["calibrate", two, "--out", t.path("two")])
t.check(p.returncode == 2 and "two.yaml:4: method" in p.stderr and not os.path.exists(t.path("two")),
        "bisection with two parameters: one line at the method's line, exit 2: %s" % p.stderr.strip())
t.finish()
