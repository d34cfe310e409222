#!/usr/bin/env python3
"""The quiet stop (simulation.stop_when_quiet, docs/scenario.md).

A small bonded tube is made, bonded and dropped onto a plane (quiet_tube.yaml, at most 0.6 s), with
the rule from 0.08 s on, quiet for 0.02 s at 0.05 m/s (RULE).
1. The run ends before its duration, run.json says it was the quiet rule and since when, and the
   last timeseries row is the last step. Over the quiet stretch no bond broke, and something did
   change before it (the rule is not vacuous: bonds broke or a body moved faster than the speed
   after `after`... or the dropped tube was still falling).
2. The rule only reads: a run without it, made exactly as long, gives the same final.csv and
   bonds.csv byte for byte. 1 and 2 threads end at the same step with the same bits.
3. A run killed during a checkpoint written inside the quiet stretch and resumed ends at the same
   step with the same bits (the watch's state is in the checkpoint); so does a resume from before
   the stretch.
4. Bad rules get one line naming the key, exit 2: `after` not before the duration, a quiet_for
   or speed of 0, an unknown key, no `after`. Without a `speed` the rule watches the bonds alone.
"""
import csv
import filecmp
import json
import os
import signal
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
SCENARIO = os.path.join(ct.SCENARIOS, "quiet_tube.yaml")
RULE = ["--set", "simulation.stop_when_quiet={after: 0.08, quiet_for: 0.02, speed: 0.05}"]


def run(args, env=None):
    e = dict(os.environ)
    e.update(env or {})
    return subprocess.run([t.clod] + [str(a) for a in args], capture_output=True, text=True,
                          timeout=600 * ct.TIMEOUT_SCALE, cwd=t.work, env=e)


def same(a, b, what, files=("final.csv", "bonds.csv", "timeseries.csv")):
    for f in files:
        t.check(filecmp.cmp(t.path(a, f), t.path(b, f), shallow=False),
                "%s: %s byte-identical" % (what, f))


def info(d):
    return json.load(open(t.path(d, "run.json")))


# 1. It ends early, and says why.
p = run(["run", SCENARIO, "--out", "q1", "--quiet", "--threads", 1] + RULE)
t.check(p.returncode == 0, "quiet run: exit 0 (%s)" % p.stderr.strip()[-200:])
r = info("q1")
end = r["simulated_time"]
t.check(r["status"] == "finished" and r["ended_by"].startswith("quiet") and end < 0.5,
        "ended by the rule at %.4f s of at most 0.6 (%s)" % (end, r["ended_by"]))
since = float(r["ended_by"].split("t = ")[1].split(" s")[0])
t.check(0.0 < since <= end - 0.02 + 1e-9, "quiet since %.4f s, at least quiet_for before the end" % since)
rows = list(csv.DictReader(open(t.path("q1", "timeseries.csv"))))
t.check(abs(float(rows[-1]["time"]) - end) < 1e-8, "the last timeseries row is the last step")
broken = [(float(x["time"]), int(x["bonds_formed"]) - int(x["bonds_intact"])) for x in rows]
stretch = {b for (tt, b) in broken if tt >= since}
t.check(len(stretch) == 1, "no bond broke over the quiet stretch (broken %s)" % sorted(stretch))
ke = [float(x["kinetic_energy"]) for x in rows]
t.check(max(ke) > 1e3 * ke[-1], "the tube moved before it came to rest (peak KE %.3g J, end %.3g J)"
        % (max(ke), ke[-1]))

p = run(["run", SCENARIO, "--out", "bonds_only", "--quiet", "--threads", 1,
         "--set", "simulation.stop_when_quiet={after: 0.08, quiet_for: 0.02}"])
b = info("bonds_only")
t.check(p.returncode == 0 and b["ended_by"].startswith("quiet") and b["simulated_time"] <= end,
        "watching the bonds alone ends no later (%.4f s <= %.4f s)" % (b.get("simulated_time", -1), end))

# 2. The rule only reads; threads.
p = run(["run", SCENARIO, "--out", "fixed", "--quiet", "--threads", 1,
         "--set", "simulation.duration=%r" % end])
t.check(p.returncode == 0 and info("fixed")["ended_by"] == "duration"
        and info("fixed")["steps"] == r["steps"],
        "without the rule, as long: exit %d, %s steps (quiet run %d)" % (
            p.returncode, info("fixed").get("steps") if p.returncode == 0 else "-", r["steps"]))
same("q1", "fixed", "without the rule", ("final.csv", "bonds.csv"))
p = run(["run", SCENARIO, "--out", "q2", "--quiet", "--threads", 2] + RULE)
t.check(p.returncode == 0 and info("q2")["steps"] == r["steps"],
        "2 threads end at the same step (%s)" % info("q2").get("steps"))
same("q1", "q2", "1 vs 2 threads")

# 3. Restarts keep the watch: checkpoints every 0.0123 s; killed while writing the first one
# inside the quiet stretch (the one before it is older than the stretch only if the stretch is
# shorter than 0.0123 s), and killed before the stretch.
inside = int(since / 0.0123) + 2
for name, crash in (("inside", inside), ("before", max(2, inside - 8))):
    d = "crash_" + name
    p = run(["run", SCENARIO, "--out", d, "--quiet", "--threads", 1,
             "--set", "output.checkpoint_every=0.0123"] + RULE, env={"CLOD_CRASH_IN_CHECKPOINT": str(crash)})
    t.check(p.returncode == -signal.SIGKILL, "%s: killed in checkpoint %d" % (name, crash))
    p = run(["run", SCENARIO, "--resume", d, "--quiet", "--threads", 1,
             "--set", "output.checkpoint_every=0.0123"] + RULE)
    t.check(p.returncode == 0, "%s: resumed (%s)" % (name, p.stderr.strip()[-200:]))
    t.check(info(d)["ended_by"] == r["ended_by"],
            "%s: ended as the whole run did (%s)" % (name, info(d)["ended_by"]))
    same("q1", d, "%s: resumed vs whole" % name)
t.check(inside * 0.0123 - 0.0123 > since,
        "the 'inside' resume starts inside the quiet stretch (checkpoint at %.4f s, since %.4f s)"
        % ((inside - 1) * 0.0123, since))


# 4. Bad rules.
def refused(sets, key, what):
    args = ["run", SCENARIO, "--out", "bad", "--quiet"]
    for s in sets:
        args += ["--set", s]
    p = run(args)
    errors = [l for l in p.stderr.strip().splitlines() if l.startswith("clod: error")]
    t.check(p.returncode == 2 and len(errors) == 1 and key in errors[0],
            "%s: exit %d, one line naming %s: %s" % (what, p.returncode, key, errors[-1:] or p.stderr[-200:]))


Q = "simulation.stop_when_quiet="
refused([Q + "{after: 0.6}"], "simulation.stop_when_quiet.after", "after = duration")
refused([Q + "{after: 0.1, quiet_for: 0}"], "simulation.stop_when_quiet.quiet_for", "quiet_for 0")
refused([Q + "{after: 0.1, speed: 0}"], "simulation.stop_when_quiet.speed", "speed 0")
refused([Q + "{after: 0.1, quiet: 1}"], "quiet", "an unknown key")
refused([Q + "{quiet_for: 0.1}"], "after", "no after")
t.check(not os.path.exists(t.path("bad", "final.csv")), "refused runs wrote no results")
t.finish()
