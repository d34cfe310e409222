#!/usr/bin/env python3
"""How the OpenMP threads wait (src/cli/openmp_wait.cpp): with neither OMP_WAIT_POLICY nor
GOMP_SPINCOUNT in the environment, clod starts itself again with GOMP_SPINCOUNT=1000, so that a
thread waiting at a barrier on a busy machine sleeps after tens of microseconds instead of
spinning for milliseconds; a user's setting of either is kept. run.json `openmp_wait` records the
setting in force. The results are the same bits under any setting (2 threads, every loop on the
team: simulation.parallel_min=1).
"""
import filecmp
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
scenario = os.path.join(ct.SCENARIOS, "determinism.yaml")
rng = np.random.default_rng(7)
pos = ct.lattice(1200, [0.006, 0.006, 0.01], [0.094, 0.054, 0.3], 0.0105, 0.001, rng)
rows = [(k + 1, *pos[k], *rng.normal(0, 0.5, 3), *rng.normal(0, 20, 3)) for k in range(len(pos))]
small = ct.write_particle_csv(t.path("small.csv"), rows[:700])
large = ct.write_particle_csv(t.path("large.csv"), rows[700:])
base_env = {k: v for k, v in os.environ.items() if k not in ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT")}
cases = [("unset", {}, "GOMP_SPINCOUNT=1000"),
         ("passive", {"OMP_WAIT_POLICY": "passive"}, "OMP_WAIT_POLICY=passive"),
         ("spin5", {"GOMP_SPINCOUNT": "5"}, "GOMP_SPINCOUNT=5"),
         ("active", {"OMP_WAIT_POLICY": "active"}, "OMP_WAIT_POLICY=active")]
folders = {}
for name, extra, expected in cases:
    out = t.path(name)
    args = [t.clod, "run", scenario, "--out", out, "--quiet", "--threads", "2",
            "--set", "simulation.duration=0.01", "--set", "simulation.parallel_min=1",
            "--set", "particles.0.file=" + small, "--set", "particles.1.file=" + large]
    r = subprocess.run(args, capture_output=True, text=True, env={**base_env, **extra}, cwd=t.work,
                       timeout=600 * ct.TIMEOUT_SCALE)
    if r.returncode != 0:
        print(r.stdout + r.stderr)
        t.fail_now("clod run (%s) exited with %d" % (name, r.returncode))
    info = ct.Results(out).run_info
    t.check(info.get("openmp_wait") == expected,
            "%s: run.json openmp_wait %r, expected %r" % (name, info.get("openmp_wait"), expected))
    t.check(info.get("threads") == 2, "%s: ran on 2 threads" % name)
    folders[name] = out
for name in ("passive", "spin5", "active"):
    for f in ("final.csv", "timeseries.csv"):
        t.check(filecmp.cmp(os.path.join(folders["unset"], f), os.path.join(folders[name], f),
                            shallow=False), "%s byte-identical with %s and unset" % (f, name))
t.finish()
