#!/usr/bin/env python3
"""`clod export liggghts` (docs/crosscheck.md): every example and validation scenario is either
exported, and then its deck runs 5 steps in LIGGGHTS 3.8 without an error, or refused with one line
on stderr and exit code 2, writing nothing. The scenarios known to be in the subset must be
exported, and each kind of refusal names its key.
"""
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct
import xcheck

t = ct.Test(__doc__)
src = t.args.source
scenarios = sorted(glob.glob(os.path.join(src, "examples", "**", "*.yaml"), recursive=True))
scenarios += sorted(f for f in glob.glob(os.path.join(ct.SCENARIOS, "*.yaml"))
                    if not os.path.basename(f).startswith("bad_input"))
# Scenarios in the subset (no type A rolling, no clumps, bonds or JKR): they must export and run.
MUST_EXPORT = {"hertz_impact.yaml", "wall_impact.yaml", "mesh_impact.yaml", "free_fall.yaml"}

exported = set()
for k, path in enumerate(scenarios):
    name = os.path.relpath(path, src)
    out = t.path("deck%02d" % k)
    r = xcheck.export(t, path, out)
    if r.returncode == 2:
        lines = r.stderr.strip().splitlines()
        t.check(len(lines) == 1 and not os.path.exists(out),
                "%s refused in one line, nothing written: %s" % (name, lines[:1]))
        continue
    if not t.check(r.returncode == 0, "%s exported (exit %d) %s" % (name, r.returncode, r.stderr.strip())):
        continue
    rc, text, wall = xcheck.run_deck(out, steps=5)
    ok = t.check(rc == 0 and os.path.exists(os.path.join(out, "timeseries.csv")),
                 "%s: its deck runs 5 steps in LIGGGHTS (exit %d, %.1f s)" % (name, rc, wall))
    if not ok:
        print(text[-2000:])
    exported.add(os.path.basename(path))
t.check(MUST_EXPORT <= exported, "the scenarios in the subset were exported: %s" % sorted(exported))

# Each refusal: the command's stderr is one line naming the key; exit 2; the folder is not made.
REFUSALS = [
    ("jkr_pair.yaml", [], "interactions.0.cohesion"),
    ("bond_pair.yaml", [], "interactions.0.bond"),
    ("eepa_pair.yaml", [], "interactions.0.normal_model"),
    ("hertz_impact.yaml", ["interactions.0.rolling_model=standard",
                           "interactions.0.rolling_friction=0.1"], "interactions.0.rolling_model"),
    ("hertz_impact.yaml", ["interactions.0.rolling_model=epsd",
                           "interactions.0.rolling_friction=0.1"], "interactions.0.rolling_model"),
    ("factory_bin.yaml", ["interactions.0.rolling_model=none", "interactions.1.rolling_model=none"],
     "factories.0.size"),
]
for scenario, sets, key in REFUSALS:
    out = t.path("refused")
    r = xcheck.export(t, os.path.join(ct.SCENARIOS, scenario), out, sets)
    lines = r.stderr.strip().splitlines()
    t.check(r.returncode == 2 and len(lines) == 1 and key in lines[0] and "LIGGGHTS" in lines[0]
            and not os.path.exists(out) and r.stdout == "",
            "%s %s refused: exit %d, %r" % (scenario, sets, r.returncode, lines))

# The clump examples (examples/bench/clump_bed*.yaml): clump_bed.yaml reads its clumps from a file
# (refused: templates.long2.spheres, LIGGGHTS reads no clumps from a data file, once its bed exists)
# and clump_bed_make.yaml is refused for its type A rolling, then for its size distribution; with
# neither (the study's shapes at one scale, docs/crosscheck.md "Clumps") its deck runs 5 steps.
MAKE = os.path.join(src, "examples", "bench", "clump_bed_make.yaml")
NO_ROLLING = ["interactions.0.rolling_model=none", "interactions.1.rolling_model=none"]
for sets, key in ((["factories.0.count=500"], "interactions.0.rolling_model"),
                  (NO_ROLLING + ["factories.0.count=500"], "factories.0.size")):
    out = t.path("refused")
    r = xcheck.export(t, MAKE, out, sets)
    lines = r.stderr.strip().splitlines()
    t.check(r.returncode == 2 and len(lines) == 1 and key + ":" in lines[0]
            and not os.path.exists(out), "clump_bed_make.yaml %s refused by %s: %r" % (sets, key, lines))
out = t.path("clump_bed_make")
r = xcheck.export(t, MAKE, out, NO_ROLLING + ["factories.0.count=500",
                                              "factories.0.size={distribution: fixed, value: 0.98}"])
if t.check(r.returncode == 0, "clump_bed_make.yaml with no rolling and one size exported: %s"
           % r.stderr.strip()):
    rc, text, wall = xcheck.run_deck(out, steps=5)
    t.check(rc == 0 and "inserted 500 particle templates" in text,
            "its deck inserts the 500 clumps and runs 5 steps in LIGGGHTS (exit %d, %.1f s)" % (rc, wall))
t.finish()
