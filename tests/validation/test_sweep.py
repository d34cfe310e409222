#!/usr/bin/env python3
"""clod sweep: a tiny study (2 designs x 2 replicates x 1 speed of a short straw seeding) run
serially; the same sweep killed with SIGKILL while cases run and resumed (the killed cases go on
from their checkpoints, also when they are killed with the sweep); two shards run
concurrently; two unsharded sweeps on one folder: every case runs once and every summary.csv is
byte-identical to the serial one. The statistics are recomputed here from cases.csv (Student t
and Welch from the t distribution integrated numerically: no Boost, no scipy). A bad key of the
study file is one line with file, line and key, exit 2. Every shipped study file
(examples/study/) passes its dry run. docs/sweep.md."""
import csv
import json
import math
import os
import signal
import subprocess
import time

import clodtest

T = clodtest.Test(__doc__)

TINY = """name: tiny
replicates: 2
speeds: [5]
designs:
  - profile: original
  - profile: no1
    magnification: 1000
set:
  disk_diameter: 0.1
  hub_diameter: 0.02
  outer_diameter: 0.024
  inner_diameter: 0.012
  length: 0.012
  form_at: 0.25
  tube_duration: 0.3
  duration: 0.07
experiments:
  - name: straw-seeding
"""
study = T.path("tiny.yaml")
with open(study, "w") as f:
    f.write(TINY)


CACHE = T.path("cache")  # the tubes, shared by the sweeps below (each replicate's made once)


def sweep(out, *extra, timeout=900):
    return T.run(["sweep", study, "--out", out, "--cache", CACHE, "--quiet", *extra], timeout=timeout)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def cases(out):
    names = sorted(n for n in os.listdir(os.path.join(out, "cases")) if not n.endswith(".lock"))
    return {n: json.load(open(os.path.join(out, "cases", n, "case.json"))) for n in names}


# 1. The serial sweep.
serial = T.path("serial")
t0 = time.time()
r = sweep(serial, "--jobs", "1")
T.check(r.returncode == 0, "serial sweep exits 0 (%.1f s): %s" % (time.time() - t0, r.stderr.strip()[-300:]))
reference = read(os.path.join(serial, "summary.csv"))
summary = json.load(open(os.path.join(serial, "summary.json")))
T.check(summary["complete"] and summary["cases_total"] == 4 and summary["cases_finished"] == 4,
        "summary.json: complete, 4 of 4 cases")
done = cases(serial)
T.check(len(done) == 4 and all(c["status"] == "finished" and c["attempt"] == 1 for c in done.values()),
        "4 case folders, each finished at its first attempt: %s" % sorted(done))

# 2. Rerun: nothing to do.
t0 = time.time()
r = sweep(serial)
T.check(r.returncode == 0 and all(c["attempt"] == 1 for c in cases(serial).values()),
        "a rerun of a finished sweep runs no case again (%.1f s)" % (time.time() - t0))
T.check(read(os.path.join(serial, "summary.csv")) == reference, "and writes the same summary.csv")

# 3. Killed with SIGKILL while cases run, then resumed.
killed = T.path("killed")
p = subprocess.Popen([T.clod, "sweep", study, "--out", killed, "--cache", CACHE, "--quiet", "--jobs", "2"],
                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
deadline = time.time() + 300
seen_running = False
while time.time() < deadline and p.poll() is None:
    try:
        states = [c["status"] for c in cases(killed).values()]
    except (OSError, ValueError, KeyError):
        states = []
    if states.count("finished") >= 1 and "running" in states:
        seen_running = True
        time.sleep(0.5)
        break
    time.sleep(0.05)
p.send_signal(signal.SIGKILL)
p.wait()
T.check(seen_running, "the sweep was killed with a case finished and another running")
# The cases get SIGTERM as the sweep dies: each ends its step, writes its checkpoint and exits.
for _ in range(200):
    time.sleep(0.05)
    orphans = []
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            try:
                if killed.encode() in read("/proc/%s/cmdline" % pid):
                    orphans.append(pid)
            except OSError:
                pass
    if not orphans:
        break
T.check(not orphans, "no case outlives the killed sweep (processes: %s)" % orphans)


def leftover_checkpoints(out):
    return [os.path.join(d, f) for d, _, fs in os.walk(os.path.join(out, "cases")) for f in fs
            if f.endswith(".clod")]


# A case stopped in its own run has its SIGTERM checkpoint in its folder (one stopped while its
# tube was made has none there, and runs again from the start).
stopped_in_run = sorted({os.path.relpath(c, os.path.join(killed, "cases")).split(os.sep)[0]
                         for c in leftover_checkpoints(killed)})
status = T.run(["sweep", "--status", killed])
T.check(status.returncode == 0 and "interrupted" in status.stdout,
        "--status reports the interrupted case: %s" % status.stdout.strip().splitlines()[-1:])
r = sweep(killed, "--jobs", "2")
T.check(r.returncode == 0, "the resumed sweep exits 0")
T.check(read(os.path.join(killed, "summary.csv")) == reference,
        "resumed after SIGKILL: summary.csv byte-identical to the serial sweep's")
attempts = {n: c["attempt"] for n, c in cases(killed).items()}
T.check(max(attempts.values()) == 2 and min(attempts.values()) == 1,
        "the interrupted case ran again, the finished ones did not: %s" % attempts)
resumed = sorted(n for n, c in cases(killed).items() if c.get("resumed"))
T.check(resumed == stopped_in_run,
        "the cases stopped in their run (a checkpoint in the folder: %s) went on from it: %s"
        % (stopped_in_run, resumed))

T.check(not leftover_checkpoints(killed), "no checkpoint is left in the finished case folders: %s"
        % leftover_checkpoints(killed))

# 3b. Sweep and cases killed at once with SIGKILL (a session's end): the cases' wall-clock
# checkpoints (every 0.2 s here, through the test hook) let them go on where they stopped.
dead = T.path("dead")
env = dict(os.environ, CLOD_STAGE_CHECKPOINT_SECONDS="0.2")
p = subprocess.Popen([T.clod, "sweep", study, "--out", dead, "--cache", CACHE, "--quiet", "--jobs", "2"],
                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env, start_new_session=True)
deadline = time.time() + 300
while time.time() < deadline and p.poll() is None and not leftover_checkpoints(dead):
    time.sleep(0.02)
had = leftover_checkpoints(dead)
os.killpg(p.pid, signal.SIGKILL)
p.wait()
T.check(bool(had), "a case wrote a wall-clock checkpoint before the kill: %s" % had)
r = T.run(["sweep", study, "--out", dead, "--cache", CACHE, "--quiet", "--jobs", "2"])
T.check(r.returncode == 0, "the sweep after the kill exits 0")
resumed = [n for n, c in cases(dead).items() if c.get("resumed")]
T.check(len(resumed) >= 1, "a killed case went on from its checkpoint: %s" % resumed)
T.check(all(json.load(open(os.path.join(dead, "cases", n, "run.json"))).get("restarted_from")
            for n in resumed), "its run.json names the checkpoint it went on from")
T.check(read(os.path.join(dead, "summary.csv")) == reference,
        "killed with its cases and resumed: summary.csv byte-identical to the serial sweep's")
T.check(not leftover_checkpoints(dead), "no checkpoint is left in the finished case folders")

# 4. Two shards at once, and two unsharded sweeps at once, on one folder each.
for label, argsets in (("shards", (["--shard", "0/2"], ["--shard", "1/2"])),
                       ("twins", ([], []))):
    out = T.path(label)
    procs = [subprocess.Popen([T.clod, "sweep", study, "--out", out, "--cache", CACHE, "--quiet", "--jobs", "1", *a],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
             for a in argsets]
    codes = [q.wait(timeout=900) for q in procs]
    errors = [q.stderr.read().strip()[-300:] for q in procs]
    T.check(codes == [0, 0], "%s: both processes exit 0 (%s %s)" % (label, codes, errors))
    got = cases(out)
    T.check(len(got) == 4 and all(c["attempt"] == 1 and c["status"] == "finished" for c in got.values()),
            "%s: every case ran exactly once: %s" % (label, {n: c["attempt"] for n, c in got.items()}))
    T.check(read(os.path.join(out, "summary.csv")) == reference,
            "%s: summary.csv byte-identical to the serial sweep's" % label)

# 5. The statistics, recomputed.


def t_cdf(t, dof):
    """P(T <= t) for Student's t, by Simpson's rule on the density (independent of Boost)."""
    c = math.exp(math.lgamma((dof + 1) / 2) - math.lgamma(dof / 2)) / math.sqrt(dof * math.pi)
    f = lambda x: c * (1 + x * x / dof) ** (-(dof + 1) / 2)
    a, b, n = 0.0, abs(t), 20000
    h = (b - a) / n
    s = f(a) + f(b) + sum((4 if k % 2 else 2) * f(a + k * h) for k in range(1, n))
    half = s * h / 3
    return 0.5 + half if t >= 0 else 0.5 - half


def t_quantile(p, dof):
    lo, hi = 0.0, 1000.0
    for _ in range(200):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if t_cdf(mid, dof) < p else (lo, mid)
    return (lo + hi) / 2


rows = list(csv.DictReader(open(os.path.join(serial, "cases.csv"))))
values = {}
for row in rows:
    values.setdefault(row["design"], []).append(float(row["broken_percent"]))
summ = {(r["design"], r["figure"]): r for r in csv.DictReader(open(os.path.join(serial, "summary.csv")))}
for design, x in values.items():
    r = summ[(design, "broken_percent")]
    n = len(x)
    mean = sum(x) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in x) / (n - 1))
    se = sd / math.sqrt(n)
    q = t_quantile(0.975, n - 1)
    T.close_to("%s mean" % design, float(r["mean"]), mean, rel_tol=1e-9)
    T.close_to("%s sd" % design, float(r["sd"]), sd, rel_tol=1e-8)
    T.close_to("%s se" % design, float(r["se"]), se, rel_tol=1e-8)
    T.close_to("%s ci_hi" % design, float(r["ci_hi"]), mean + q * se, rel_tol=1e-6)
    T.close_to("%s ci_lo" % design, float(r["ci_lo"]), mean - q * se, rel_tol=1e-6)
a, b = values["no1-1000x"], values["original"]
ma, mb = sum(a) / len(a), sum(b) / len(b)
va = sum((v - ma) ** 2 for v in a) / (len(a) - 1) / len(a)
vb = sum((v - mb) ** 2 for v in b) / (len(b) - 1) / len(b)
r = summ[("no1-1000x", "broken_percent")]
T.close_to("no1 - original", float(r["diff"]), ma - mb, rel_tol=1e-9)
if va + vb > 0:
    dof = (va + vb) ** 2 / (va * va / (len(a) - 1) + vb * vb / (len(b) - 1))
    tstat = (ma - mb) / math.sqrt(va + vb)
    T.close_to("Welch p", float(r["p_welch"]), 2 * (1 - t_cdf(abs(tstat), dof)), rel_tol=1e-5,
               abs_tol=None)
    q = t_quantile(0.975, dof)
    T.close_to("Welch ci_hi", float(r["diff_ci_hi"]), ma - mb + q * math.sqrt(va + vb), rel_tol=1e-6)
else:
    T.check(r["p_welch"] == "", "no spread: no Welch p-value")
ranks = {d: summ[(d, "broken_percent")]["rank"] for d in values}
best = max(values, key=lambda d: sum(values[d]) / len(values[d]))
T.check(ranks[best] == "1", "the design that breaks more bonds ranks first: %s" % ranks)
T.check(json.load(open(os.path.join(serial, "summary.json"))).get("ranking") == {"straw-seeding": "highest"},
        "summary.json records the default direction: ranking {straw-seeding: highest}")
# The study file's `ranking:` turns it round; not in any digest, so --aggregate re-ranks the same runs.
lowest = T.path("tiny_lowest.yaml")
with open(lowest, "w") as f:
    f.write(TINY.replace("experiments:\n", "ranking: {straw-seeding: lowest}\nexperiments:\n"))
r = T.run(["sweep", lowest, "--out", serial, "--aggregate", "--quiet"])
flipped = {(x["design"], x["figure"]): x for x in csv.DictReader(open(os.path.join(serial, "summary.csv")))}
worst = min(values, key=lambda d: sum(values[d]) / len(values[d]))
T.check(r.returncode == 0 and flipped[(worst, "broken_percent")]["rank"] == "1"
        and json.load(open(os.path.join(serial, "summary.json")))["ranking"] == {"straw-seeding": "lowest"},
        "ranking: {straw-seeding: lowest} and --aggregate: the design that breaks fewer bonds ranks first "
        "(exit %d, %s)" % (r.returncode, r.stderr.strip()[-200:]))
r = T.run(["sweep", study, "--out", serial, "--aggregate", "--quiet"])  # back, for the report below

# 6. The report of the real sweep, in a real browser (tests/validation/reportcheck.py).
import reportcheck  # noqa: E402

r = T.run(["report", serial])
T.check(r.returncode == 0, "clod report on the sweep exits 0: %s" % r.stderr.strip()[-200:])
problems = reportcheck.check_report(os.path.join(serial, "report.html"), os.path.join(serial, "summary.json"))
T.check(not problems, "the report of the real sweep passes the browser checks: %s" % problems[:5])

# 7. A case that fails (a scenario key only its run can check) does not stop the others.
failing = T.path("failing.yaml")
with open(failing, "w") as f:
    f.write(TINY.replace("replicates: 2", "replicates: 1")
            + "  - name: straw-cutting\n    set: {simulation.no_such_key: 1}\n")
out = T.path("failing")
r = T.run(["sweep", failing, "--out", out, "--cache", CACHE, "--quiet"])
fs = json.load(open(os.path.join(out, "summary.json")))
T.check(r.returncode == 1, "a sweep with a failed case exits 1 (got %d)" % r.returncode)
T.check(fs["cases_finished"] == 2 and not fs["complete"] and len(fs["cases_failed"]) == 2
        and all("no_such_key" in c["reason"] for c in fs["cases_failed"]),
        "the other cases finished; the failure and its reason are in summary.json: %s" % fs["cases_failed"])
st = T.run(["sweep", "--status", out])
T.check("failed" in st.stdout and "no_such_key" in st.stdout, "--status names the failed case and why")

# 8. Bad input: one line with file, line and key, exit 2; nothing written.
n_tiny = len(TINY.splitlines())
for text, line, key in ((TINY.replace("replicates: 2", "replicatez: 2"), 2, "replicatez"),
                        (TINY + "    set: {depht: 0.01}\n", n_tiny + 1, "depht"),
                        (TINY + "ranking:\n  straw-seeding: most\n", n_tiny + 2, "ranking.straw-seeding"),
                        (TINY + "ranking:\n  straw-seedin: highest\n", n_tiny + 2, "ranking.straw-seedin"),
                        (TINY + "ranking:\n  drop: lowest\n", n_tiny + 2, "ranking.drop")):
    bad = T.path("bad.yaml")
    with open(bad, "w") as f:
        f.write(text)
    out = T.path("bad_out")
    r = T.run(["sweep", bad, "--out", out, "--cache", out + "_cache"])
    lines = r.stderr.strip().splitlines()
    T.check(r.returncode == 2 and len(lines) == 1 and ("bad.yaml:%d" % line) in lines[0] and key in lines[0],
            "bad key %s: exit %d, one line naming bad.yaml:%d: %s" % (key, r.returncode, line, lines))
    T.check(not os.path.exists(out) and not os.path.exists(out + "_cache"),
            "nothing written for the bad study file")

# 9. Every shipped study file (examples/study/) is checked and planned by its dry run: each case
#    valid, nothing written.
shipped = os.path.join(T.args.source, "examples", "study")
for name in sorted(n for n in os.listdir(shipped) if n.endswith(".yaml")):
    out = T.path("dry_" + name)
    r = T.run(["sweep", os.path.join(shipped, name), "--dry-run", "--out", out], timeout=120)
    planned = [l for l in r.stdout.splitlines() if " cases: " in l]
    T.check(r.returncode == 0 and len(planned) == 1 and not os.path.exists(out),
            "examples/study/%s: dry run exit %d, %s" % (name, r.returncode,
                                                        planned[0] if planned else r.stderr.strip()))

T.finish()
