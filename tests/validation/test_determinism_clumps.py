#!/usr/bin/env python3
"""Determinism of clumps and factories across thread counts.

2,000 soil clumps (2- and 3-sphere, scaled) poured by a static factory with random velocities into
the study's bin, plus 80 more from a dynamic factory on the lid during the run; every loop on the
thread team (parallel_min = 1). --threads 1 and --threads 2 must give byte-identical final.csv and
timeseries.csv: the factories draw every random number from the counter-based generator keyed by
(seed, factory, particle index), and every force sum is taken in a fixed order.
"""
import filecmp
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
text = ct.read_text(ct.scenario_path("factory_bin.yaml")).replace(
    "output:", "  - {name: more, region: lid, templates: {long2: 0.3, triple3: 0.7}, count: 80,\n"
    "     count_rate: 25000, velocity: [0, 0, -2], size: {distribution: uniform, min: 0.9, max: 1.1}}\n"
    "output:")
scenario = ct.write_text(t.path("pour.yaml"), text)
sets = ["simulation.duration=0.004", "factories.0.region=bin", "simulation.parallel_min=1", "factories.0.count=2000",
        "factories.0.total_mass=100", "factories.0.velocity=[0, 0, -0.5]",
        "factories.0.velocity_spread=[1.0, 1.0, 1.0]", "output.timeseries_every=1.0e-4"]
one = t.run_scenario(scenario, "threads1", sets=sets, threads=1)
two = t.run_scenario(scenario, "threads2", sets=sets, threads=2)
rows = one.final
t.check(len(rows) == 2080, "2,080 clumps at the end (%d)" % len(rows))
t.check(one.timeseries["contacts"].sum() > 200, "they collide: %d contacts summed over %d rows"
        % (one.timeseries["contacts"].sum(), len(one.timeseries["contacts"])))
t.check(one.run_info["neighbor_builds"] > 3, "neighbour lists rebuilt %d times" % one.run_info["neighbor_builds"])
t.check(two.run_info["threads"] == 2, "the second run used 2 threads")
t.check(filecmp.cmp(one.file("final.csv"), two.file("final.csv"), shallow=False),
        "final.csv byte-identical for 1 and 2 threads")
t.check(filecmp.cmp(one.file("timeseries.csv"), two.file("timeseries.csv"), shallow=False),
        "timeseries.csv byte-identical for 1 and 2 threads")
t.finish()
