#!/usr/bin/env python3
"""A newcomer's first run: `clod demo` on a fresh machine prints no warning, and every command takes
an empty `--out` folder that the user has just made.

- `clod demo --out EMPTY` (no --quiet, so every warning would show): exit 0, no line with
  "warning" on stderr or stdout. The demo's warning-prone parts are all in it: the prepared bed and
  tube handed to their cuts (through checkpoints: no "pairs of spheres overlap at the start"), the
  generated cradle and mould meshes (open by design: no open-edge report), the laid tube between
  its stalk's ends (planes where the tube ends: no sphere starts pressed into one), the disk's rim
  through the tube down to its cradle (a slot in the cradle: no sphere crushed against steel), the
  soft straw under the rim (its scenario's overlap warning at 0.6 of the radius, above what the
  paper's G = 1.7 MPa gives under the rim's load);
- a non-empty folder that is not a demo's is refused by the demo (exit 2, naming --out), as one
  holding a finished experiment is refused by `clod experiment`;
- an empty existing folder is taken by `clod run`, `clod experiment`, `clod sweep` and
  `clod demo --pour`.
"""
import os
import time

from clodtest import Test, SCENARIOS

t = Test(__doc__)


def empty(name):
    os.makedirs(t.path(name))
    return t.path(name)


demo = empty("demo")
t0 = time.time()
p = t.run(["demo", "--out", demo, "--threads", "2"], timeout=1500)
wall = time.time() - t0
print(p.stdout)
print(p.stderr)
t.check(p.returncode == 0, "clod demo into an empty folder: exit %d (%.0f s wall)" % (p.returncode, wall))
lines = [line for line in (p.stdout + p.stderr).splitlines() if "warning" in line]
t.check(not lines, "clod demo prints no warning (%d: %s)" % (len(lines), "; ".join(lines)[:800]))
for key in ("overlap at the start", "open edges"):
    t.check(not any(key in line for line in lines), "no '%s' warning" % key)
with open(os.path.join(demo, "demo.txt")) as f:
    t.check("clod demo" in f.read(), "the demo marked its folder")
cuts = sorted(n for n in os.listdir(demo) if n.startswith("soil-cutting"))
t.check(cuts == ["soil-cutting_no1_1000x_r1", "soil-cutting_original_r1"],
        "the plain disk's case is named without a magnification: %s" % cuts)

# A folder with something else in it is kept and refused.
other = empty("other")
with open(os.path.join(other, "notes.txt"), "w") as f:
    f.write("mine\n")
p = t.run(["demo", "--out", other, "--quiet"])
t.check(p.returncode == 2 and "--out" in p.stderr and os.path.exists(os.path.join(other, "notes.txt")),
        "clod demo refuses a non-empty folder that is not a demo's and keeps it: exit %d, %s"
        % (p.returncode, p.stderr.strip()))

# The other commands take an empty folder; the demo's cache makes the bed experiments instant.
BED = ("bin_length=0.1 bin_width=0.03 fill_length=0.095 fill_width=0.025 mass=0.03 compaction_time=0.5 "
       "hold_until=0.6 settle_time=0.15 lift_time=0.05 pour_rate=1 target_bulk_density=620").split()
cache = os.path.join(demo, "cache")
run = empty("run")
p = t.run(["run", os.path.join(SCENARIOS, "free_fall.yaml"), "--out", run, "--quiet"])
t.check(p.returncode == 0 and os.path.exists(os.path.join(run, "final.csv")),
        "clod run into an empty folder: exit %d %s" % (p.returncode, p.stderr.strip()))
exp = empty("experiment")
p = t.run(["experiment", "soil-bin", "--out", exp, "--cache", cache, "--quiet", "--set", *BED])
t.check(p.returncode == 0 and os.path.exists(os.path.join(exp, "experiment.json")),
        "clod experiment into an empty folder: exit %d %s" % (p.returncode, p.stderr.strip()))
p = t.run(["experiment", "soil-bin", "--out", exp, "--cache", cache, "--quiet", "--set", *BED])
t.check(p.returncode == 2 and "--out" in p.stderr,
        "clod experiment refuses a folder with a finished experiment: exit %d" % p.returncode)
study = t.path("study.yaml")
with open(study, "w") as f:
    f.write("name: first\nexperiments:\n  - name: soil-bin\n    set: {%s}\n"
            % ", ".join(s.replace("=", ": ") for s in BED))
sweep = empty("sweep")
p = t.run(["sweep", study, "--out", sweep, "--cache", cache, "--quiet"])
t.check(p.returncode == 0 and os.path.exists(os.path.join(sweep, "summary.json")),
        "clod sweep into an empty folder: exit %d %s" % (p.returncode, p.stderr.strip()))
pour = empty("pour")
p = t.run(["demo", "--pour", "--particles", "20", "--duration", "0.002", "--out", pour, "--quiet"])
t.check(p.returncode == 0 and os.path.exists(os.path.join(pour, "final.csv")),
        "clod demo --pour into an empty folder: exit %d %s" % (p.returncode, p.stderr.strip()))
t.finish()
