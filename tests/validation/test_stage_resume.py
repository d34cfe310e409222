#!/usr/bin/env python3
"""A cached stage (a bed, a tube) that is killed resumes from its checkpoints to the same bits.

A prepared stage is built in CACHE/NAME-DIGEST.partial with a checkpoint every few minutes of wall
time (here every 0.3 s, through the test hook CLOD_STAGE_CHECKPOINT_SECONDS), and renamed to
NAME-DIGEST when finished. The small compress bed of test_lab_experiments.py:
- uninterrupted: the reference (its final checkpoint, final.csv and the experiment's headline);
- killed with SIGKILL after its second checkpoint (a session that ended): nothing looks finished,
  the next run says "resumed from", and the bed's final.csv and final checkpoint and the
  experiment's headline figures are the reference's, bit for bit;
- stopped with SIGTERM: the experiment exits 143 with one line that names the stage's folder and
  measures nothing; the rerun resumes and again gives the same bits;
- a folder an older clod left (NAME-DIGEST.tmpPID) is taken over and resumed;
- a partial folder whose checkpoint this build cannot continue (here another bed's) is not thrown
  away: one line names it and the way out, exit 1, the checkpoint still there.
"""
import glob
import json
import os
import shutil
import signal
import subprocess
import time

from clodtest import Test

t = Test(__doc__)
SMALL = ["cylinder_diameter=0.03", "mass=0.012", "fill_height=0.07", "settle_time=0.2",
         "press_density=950", "plate_speed=0.2", "hold_time=0.01", "after_time=0.04",
         "timeseries_every=0.002"]


def args(out, cache):
    return [t.clod, "experiment", "compress", "--out", t.path(out), "--cache", t.path(cache),
            "--threads", "1", "--set", *SMALL]


def env():
    e = dict(os.environ)
    e["CLOD_STAGE_CHECKPOINT_SECONDS"] = "0.3"
    return e


def run(out, cache):
    p = subprocess.run(args(out, cache), capture_output=True, text=True, env=env(), timeout=600)
    t.check(p.returncode == 0, "%s: exit %d" % (out, p.returncode))
    if p.returncode != 0:
        print(p.stderr)
    return p


def stop_after_checkpoints(out, cache, sig, count=2):
    """Starts the experiment and sends `sig` once the bed's partial folder holds `count`
    checkpoints written by the wall clock. Returns (exit code, stderr)."""
    p = subprocess.Popen(args(out, cache), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env=env())
    seen = set()
    deadline = time.time() + 300
    while p.poll() is None and time.time() < deadline:
        seen.update(glob.glob(t.path(cache, "compress-bed-*.partial", "checkpoints", "*.clod")))
        if len(seen) >= count:
            p.send_signal(sig)
            break
        time.sleep(0.02)
    _, err = p.communicate(timeout=300)
    t.check(len(seen) >= count, "%s: %d checkpoints seen before the signal" % (cache, len(seen)))
    return p.returncode, err


def bed(cache):
    found = [d for d in glob.glob(t.path(cache, "compress-bed-*"))
             if os.path.isdir(d) and "." not in os.path.basename(d)]
    return found[0] if len(found) == 1 else None


def same_bits(name, cache):
    ref, got = bed("ref-cache"), bed(cache)
    t.check(got is not None and got.endswith(os.path.basename(ref)), name + ": the finished bed folder")
    if got is None:
        return
    for f in ["final.csv"] + [os.path.join("checkpoints", os.path.basename(c))
                              for c in glob.glob(os.path.join(ref, "checkpoints", "*.clod"))]:
        a, b = os.path.join(ref, f), os.path.join(got, f)
        t.check(os.path.exists(b) and open(a, "rb").read() == open(b, "rb").read(),
                "%s: %s is the uninterrupted run's, bit for bit" % (name, f))
    ckpts = glob.glob(os.path.join(got, "checkpoints", "*.clod"))
    t.check(len(ckpts) == 1, "%s: only the final checkpoint is kept (%d)" % (name, len(ckpts)))


def headline(out):
    j = json.load(open(t.path(out, "experiment.json")))
    return {k: v["value"] for k, v in j["headline"].items()}


run("ref", "ref-cache")
ref = headline("ref")

# SIGKILL: no handler runs, only the wall-clock checkpoints are left.
code, _ = stop_after_checkpoints("kill", "kill-cache", signal.SIGKILL)
t.check(code == -signal.SIGKILL, "killed: exit %s" % code)
t.check(bed("kill-cache") is None, "killed: no finished bed folder")
t.check(not os.path.exists(t.path("kill", "experiment.json")), "killed: no experiment.json")
p = run("kill", "kill-cache")
t.check("resumed from" in p.stderr, "killed, run again: the bed resumed from its checkpoint")
same_bits("killed", "kill-cache")
t.check(headline("kill") == ref, "killed, run again: the headline figures are the reference's")

# SIGTERM: the run writes a checkpoint, the experiment stops with 128 + 15 and one line.
code, err = stop_after_checkpoints("term", "term-cache", signal.SIGTERM, count=1)
last = err.strip().splitlines()[-1] if err.strip() else ""
t.check(code == 143, "SIGTERM: exit %d (expected 143)" % code)
t.check(".partial" in last and "resumes" in last, "SIGTERM: one line naming the stage: " + last)
t.check(not os.path.exists(t.path("term", "experiment.json")), "SIGTERM: nothing measured")
# The folder an older clod would have left: NAME-DIGEST.tmpPID.
partial = glob.glob(t.path("term-cache", "compress-bed-*.partial"))[0]
shutil.move(partial, partial.replace(".partial", ".tmp4242"))
p = run("term", "term-cache")
t.check("resumed from" in p.stderr, "SIGTERM, run again (from a .tmpPID folder): resumed")
same_bits("SIGTERM", "term-cache")
t.check(headline("term") == ref, "SIGTERM, run again: the headline figures are the reference's")
t.check(not glob.glob(t.path("term-cache", "*.tmp*")), "SIGTERM: the old folder was taken over")
# Another bed's checkpoint in this bed's partial folder (as a checkpoint of another build would be).
foreign = "foreign-cache"
os.makedirs(t.path(foreign))
digest = os.path.basename(bed("ref-cache")).split("-")[-1]
p = subprocess.run(args("foreign", foreign) + ["mass=0.0125"], capture_output=True, text=True,
                   env=env(), timeout=600)
other = bed(foreign)
t.check(p.returncode == 0 and other is not None, "another bed (mass 12.5 g) is made")
part = other + ".partial"
os.rename(other, part)
for f in glob.glob(os.path.join(part, "stage.json")):
    os.remove(f)
mine = t.path(foreign, "compress-bed-%s.partial" % digest)
os.rename(part, mine)
kept = glob.glob(os.path.join(mine, "checkpoints", "*.clod"))
p = subprocess.run(args("foreign2", foreign), capture_output=True, text=True, env=env(), timeout=600)
last = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""
t.check(p.returncode == 1, "a checkpoint this build cannot continue: exit %d (expected 1)" % p.returncode)
t.check("cannot resume" in last and "remove" in last and mine in last,
        "one line names the folder and the way out: " + last)
t.check(kept and all(os.path.exists(k) for k in kept), "the checkpoint is kept")
t.finish()
