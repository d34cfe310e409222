#!/usr/bin/env python3
"""Checkpoints, restarts and blow-ups (docs/checkpoints.md).

1. Bit-exact restart. Three scenarios cover spheres, a moving and rotating mesh and a factory
   mid-pour (restart_spheres), clumps with JKR cohesion mid-pour (restart_clumps), and a bonded
   straw tube with its factory, its press mesh and bonds formed at form_at (restart_tube). Each
   runs once uninterrupted, and once with `output.checkpoint_every` (at odd steps: 0.0123 s is a
   step count like 307 or 1109) while CLOD_CRASH_IN_CHECKPOINT kills it with SIGKILL halfway
   through writing a checkpoint; `clod run --resume` then continues from the newest valid one.
   final.csv, summary.json, timeseries.csv and bonds.csv must equal the uninterrupted run's byte
   for byte, on 1 and on 2 threads (and the 1- and 2-thread runs each other). The tube is killed
   after its bonds have formed.
2. A run stopped by SIGTERM writes a checkpoint, says "interrupted" in run.json, exits 143, and
   its resume gives the uninterrupted bits.
3. Refused with one line and exit 2: a checkpoint with one flipped byte, a truncated one, one of
   another scenario; --resume of a folder without checkpoints. --set simulation.duration may
   extend a run: the extended restart equals a run made that long from the start.
4. Blow-ups stop with exit 3 and one line naming the step, the body and the likely cause, write
   the state (blowup_*.clod, blowup_*.vtu) and say "failed" in run.json: a time step 5 x the
   Rayleigh step (with the error overridden), and the paddle driven through the pour at 1000 m/s.
"""
import filecmp
import json
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
FILES = ("final.csv", "summary.json", "timeseries.csv", "bonds.csv")


def scenario(name):
    return os.path.join(ct.SCENARIOS, "restart_%s.yaml" % name)


def run(args, env=None):
    e = dict(os.environ)
    e.update(env or {})
    return subprocess.run([t.clod] + [str(a) for a in args], capture_output=True, text=True,
                          timeout=600 * ct.TIMEOUT_SCALE, cwd=t.work, env=e)


def same(a, b, what):
    for f in FILES:
        pa, pb = t.path(a, f), t.path(b, f)
        if not os.path.exists(pa) and not os.path.exists(pb):
            continue
        t.check(os.path.exists(pa) and os.path.exists(pb) and filecmp.cmp(pa, pb, shallow=False),
                "%s: %s byte-identical" % (what, f))


def one_error_line(p, what, code=2, says=()):
    lines = p.stderr.strip().splitlines()
    errors = [l for l in lines if l.startswith("clod: error")]
    t.check(p.returncode == code and len(errors) == 1 and all(s in errors[0] for s in says),
            "%s: exit %d (expected %d), one error line: %s" % (what, p.returncode, code,
                                                               errors[-1] if errors else lines[-1:]))


# 1. Restart after a SIGKILL during a checkpoint write.
crash_at = {"spheres": 2, "clumps": 2, "tube": 7}
for name in ("spheres", "clumps", "tube"):
    for threads in (1, 2):
        full = "full_%s_%d" % (name, threads)
        p = run(["run", scenario(name), "--out", full, "--quiet", "--threads", threads])
        t.check(p.returncode == 0, "%s: uninterrupted run (%d threads)" % (name, threads))
        part = "part_%s_%d" % (name, threads)
        p = run(["run", scenario(name), "--out", part, "--quiet", "--threads", threads,
                 "--set", "output.checkpoint_every=0.0123"],
                env={"CLOD_CRASH_IN_CHECKPOINT": str(crash_at[name])})
        left = sorted(os.listdir(t.path(part, "checkpoints")))
        status = json.load(open(t.path(part, "run.json")))["status"]
        t.check(p.returncode == -signal.SIGKILL and any(f.endswith(".tmp") for f in left)
                and status == "running" and not os.path.exists(t.path(part, "final.csv")),
                "%s: killed while writing checkpoint %d (left %s, run.json %s, no final.csv)" % (
                    name, crash_at[name], left, status))
        p = run(["run", scenario(name), "--resume", part, "--quiet", "--threads", threads])
        t.check(p.returncode == 0, "%s: resumed (%d threads): %s" % (name, threads, p.stderr.strip()[-300:]))
        info = json.load(open(t.path(part, "run.json")))
        t.check(info["status"] == "finished" and "checkpoint_" in info.get("restarted_from", ""),
                "%s: run.json finished, restarted from %s" % (name, info.get("restarted_from")))
        same(full, part, "%s, %d threads, resumed vs uninterrupted" % (name, threads))
    same("full_%s_1" % name, "full_%s_2" % name, "%s, 1 vs 2 threads" % name)
tube = json.load(open(t.path("full_tube_1", "summary.json")))["bonds"]
t.check(tube["formed"] > 100, "tube: %d bonds formed before the end" % tube["formed"])

# 2. SIGTERM: a checkpoint, "interrupted", exit 143; the resume gives the same bits.
# Long enough (a few seconds) that the signal comes mid-run: it is sent once timeseries.csv has
# its first rows, however fast or loaded the machine is.
longer = ["--set", "simulation.duration=2.0"]
p = run(["run", scenario("spheres"), "--out", "term_full", "--quiet", "--threads", 1] + longer)
t.check(p.returncode == 0, "spheres 2 s: uninterrupted run")
proc = subprocess.Popen([t.clod, "run", scenario("spheres"), "--out", "term", "--quiet", "--threads", "1"] + longer,
                        cwd=t.work, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
rows = 0
while proc.poll() is None and rows < 20:
    time.sleep(0.02)
    try:
        rows = open(t.path("term", "timeseries.csv")).read().count("\n")
    except OSError:
        rows = 0
proc.send_signal(signal.SIGTERM)
out, err = proc.communicate(timeout=120 * ct.TIMEOUT_SCALE)
info = json.load(open(t.path("term", "run.json")))
t.check(proc.returncode == 128 + signal.SIGTERM and info["status"] == "interrupted"
        and "SIGTERM" in info.get("reason", "") and len(os.listdir(t.path("term", "checkpoints"))) == 1,
        "SIGTERM: exit %s, run.json %s (%s)" % (proc.returncode, info["status"], info.get("reason")))
p = run(["run", scenario("spheres"), "--resume", "term", "--quiet", "--threads", 1] + longer)
t.check(p.returncode == 0, "SIGTERM: resumed")
same("term_full", "term", "SIGTERM, resumed vs uninterrupted")

# 3. What a restart refuses, and a run made longer.
ck_dir = t.path("part_spheres_1", "checkpoints")
good = os.path.join(ck_dir, sorted(f for f in os.listdir(ck_dir) if f.endswith(".clod"))[-1])
data = bytearray(open(good, "rb").read())
flipped = t.path("flipped.clod")
data[len(data) // 2] ^= 0x10
open(flipped, "wb").write(bytes(data))
one_error_line(run(["run", scenario("spheres"), "--restart", flipped, "--out", "r1", "--quiet"]),
               "one flipped byte", says=("checksum",))
cut = t.path("cut.clod")
open(cut, "wb").write(open(good, "rb").read()[:-100])
one_error_line(run(["run", scenario("spheres"), "--restart", cut, "--out", "r2", "--quiet"]),
               "a truncated checkpoint")
one_error_line(run(["run", scenario("spheres"), "--restart", good, "--out", "r3", "--quiet",
                    "--set", "materials.soil.density=1400"]),
               "a checkpoint of another scenario", says=("another scenario",))
one_error_line(run(["run", scenario("clumps"), "--restart", good, "--out", "r4", "--quiet"]),
               "a checkpoint of another scenario file", says=("another scenario",))
os.makedirs(t.path("empty"))
one_error_line(run(["run", scenario("spheres"), "--resume", "empty", "--quiet"]),
               "--resume without checkpoints", says=("no valid checkpoint",))
t.check(not os.path.exists(t.path("r1")) and not os.path.exists(t.path("r3")),
        "refused restarts wrote nothing")
ext = ["--set", "simulation.duration=0.15"]
p = run(["run", scenario("spheres"), "--out", "long_full", "--quiet", "--threads", 1] + ext)
p = run(["run", scenario("spheres"), "--restart", good, "--out", "long_restart", "--quiet", "--threads", 1] + ext)
t.check(p.returncode == 0 and filecmp.cmp(t.path("long_full", "final.csv"), t.path("long_restart", "final.csv"),
                                          shallow=False),
        "a restart extended to 0.15 s ends where a 0.15 s run does (final.csv)")

# 4. Blow-ups.
for what, sets, says in (
        ("time step 5 x Rayleigh", ["simulation.time_step={rayleigh_fraction: 5}",
                                    "simulation.allow_unstable_time_step=true"], ("Rayleigh",)),
        ("paddle at 1000 m/s", ["geometries.paddle.motion.0.translate.velocity=[1000, 0, 0]",
                                "geometries.paddle.motion.0.start=0.1", "geometries.paddle.motion.0.end=0.2"], ("paddle", "too fast"))):
    out = "blowup_" + what.split()[0]
    p = run(["run", scenario("spheres"), "--out", out, "--quiet", "--threads", 1] + sum((["--set", s] for s in sets), []))
    one_error_line(p, what, code=3, says=("blow-up", "step", "body") + says)
    info = json.load(open(t.path(out, "run.json")))
    left = os.listdir(t.path(out))
    t.check(info["status"] == "failed" and "step" in info.get("reason", "") and
            any(f.startswith("blowup_") and f.endswith(".clod") for f in left) and
            any(f.startswith("blowup_") and f.endswith(".vtu") for f in left) and "final.csv" not in left,
            "%s: run.json failed (%s), state written (%s), no final.csv" % (what, info.get("reason", "")[:120], left))

t.finish()
