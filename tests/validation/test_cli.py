#!/usr/bin/env python3
"""The command line (DESIGN.md "Command line" and "Results folder").

`clod --help` and `clod run --help` exit 0 and list the commands and options; `clod check` on a
valid scenario exits 0 and prints the Rayleigh step T_R = pi R sqrt(rho/G)/(0.1631 nu + 0.8766);
`clod run --set simulation.duration=...` changes the number of steps (run.json steps = duration/dt);
run.json has the DESIGN.md fields: clod version, git revision, scenario digest, seed, threads, dt,
steps, wall seconds, body-steps per second, with consistent values.
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

GLASS = {"density": 2500.0, "poisson": 0.25, "youngs_modulus": 1.0e7}
R, DT = 0.01, 1.0e-4
t = ct.Test(__doc__)
scenario = ct.scenario_path("free_fall.yaml")

r = t.run(["--help"])
t.check(r.returncode == 0 and all(c in r.stdout for c in ("run", "check", "demo")),
        "clod --help: exit %d, lists run, check, demo" % r.returncode)
r = t.run(["run", "--help"])
t.check(r.returncode == 0 and all(o in r.stdout for o in ("--out", "--set", "--threads", "--quiet")),
        "clod run --help: exit %d, lists --out, --set, --threads, --quiet" % r.returncode)
r = t.run(["--version"])
version = r.stdout.strip()
t.check(r.returncode == 0 and version.startswith("clod "), "clod --version: '%s'" % version)

r = t.run(["check", scenario])
t.check(r.returncode == 0, "clod check: exit %d" % r.returncode)
m = re.search(r"Rayleigh step\s+([0-9.eE+-]+) s", r.stdout)
t.check(m is not None, "clod check prints the Rayleigh step")
if m:
    t.close_to("clod check Rayleigh step (s)", float(m.group(1)), ct.rayleigh_step(GLASS, R), rel_tol=1e-3)
t.check(not os.listdir(t.work), "clod check writes nothing")

runs = {}
for duration in (0.01, 0.025):
    res = t.run_scenario(scenario, "d%g" % duration, threads=1, sets=[
        "simulation.duration=%g" % duration, "simulation.time_step=%r" % DT, "simulation.seed=42"])
    runs[duration] = res.run_info
    t.check(res.run_info["steps"] == round(duration / DT),
            "--set simulation.duration=%g: run.json steps %d = duration/dt %d"
            % (duration, res.run_info["steps"], round(duration / DT)))
    t.check(abs(res.timeseries["time"][-1] - duration) < 1e-12,
            "--set simulation.duration=%g: timeseries ends at %.6g s" % (duration, res.timeseries["time"][-1]))

info = runs[0.01]
fields = {"clod_version": str, "git_revision": str, "scenario_digest": str, "seed": int, "threads": int,
          "dt": float, "steps": int, "wall_seconds": float, "body_steps_per_second": float}
for name, kind in fields.items():
    value = info.get(name)
    ok = value is not None and (isinstance(value, (int, float)) if kind is float else isinstance(value, kind))
    t.check(ok, "run.json has %s (%r)" % (name, value))
t.check(version.startswith("clod " + str(info.get("clod_version"))) and str(info.get("git_revision")) in version,
        "run.json version %s and revision %s match clod --version" % (info.get("clod_version"), info.get("git_revision")))
t.check(re.fullmatch(r"[0-9a-f]{16}", str(info.get("scenario_digest"))) is not None, "scenario digest is 16 hex digits")
t.check(info.get("scenario_digest") != runs[0.025].get("scenario_digest"),
        "the digest changes with a --set override")
t.check(info.get("seed") == 42 and info.get("threads") == 1 and info.get("dt") == DT,
        "run.json seed 42, threads 1 (--threads 1), dt %r as asked" % DT)
t.check(info.get("status") == "finished", "run.json status finished")
if info.get("wall_seconds"):
    t.close_to("body-steps per second", info["body_steps_per_second"],
               info["bodies"] * info["steps"] / info["wall_seconds"], rel_tol=1e-9)
again = t.run_scenario(scenario, "again", sets=["simulation.duration=0.01", "simulation.time_step=%r" % DT,
                                                "simulation.seed=42"])
t.check(again.run_info["scenario_digest"] == info.get("scenario_digest"), "the same input gives the same digest")
t.finish()
