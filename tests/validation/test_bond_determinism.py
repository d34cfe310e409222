#!/usr/bin/env python3
"""Bonds are deterministic across thread counts: a block of 1,024 bonded straw grains (simple cubic,
2.02 mm spacing, contact radius 1.05 mm, so 6 bonds a grain inside) falls at 5 m/s onto a steel floor
and cracks. --threads 1 and --threads 2 (parallel_min = 1, so the bond loop really splits) must give
byte-identical final.csv, timeseries.csv (with the bond counts) and bonds.csv (every bond's state and
stored loads), and some bonds must break (bonds.csv has a row for each, intact 0 with its cause).
"""
import filecmp
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
L = 2.02e-3
rows = []
for i in range(8):
    for j in range(8):
        for k in range(16):
            rows.append((len(rows) + 1, i * L, j * L, 1.2e-3 + k * L, 0.0, 0.0, -5.0, 0.0, 0.0, 0.0))
ct.write_particle_csv(t.path("block.csv"), rows)
scenario = ct.write_text(t.path("bonded_block.yaml"), ct.read_text(ct.scenario_path("bonded_block.yaml")))
one = t.run_scenario(scenario, "threads1", sets=["simulation.parallel_min=1"], threads=1)
two = t.run_scenario(scenario, "threads2", sets=["simulation.parallel_min=1"], threads=2)
bonds = one.summary["bonds"]
expected = 3 * 8 * 8 * 16 - 8 * 16 - 8 * 16 - 8 * 8  # lattice neighbours along x, y and z
t.check(bonds["formed"] == expected, "bonds formed %d (lattice neighbours %d)" % (bonds["formed"], expected))
t.check(bonds["broken"] > 0, "the impact broke %d bonds (%.2f %%: tension %d, shear %d, separation %d)"
        % (bonds["broken"], bonds["broken_percent"], bonds["broken_tension"], bonds["broken_shear"],
           bonds["broken_separation"]))
t.check(one.run_info["threads"] == 1 and two.run_info["threads"] == 2, "ran on 1 and 2 threads")
with open(one.file("bonds.csv"), encoding="utf-8") as f:
    lines = f.read().splitlines()
broken = sum(1 for line in lines[1:] if line.split(",")[4] == "0")
t.check(len(lines) - 1 == bonds["formed"] and broken == bonds["broken"],
        "bonds.csv: %d rows (formed %d), %d broken (summary %d)" % (len(lines) - 1, bonds["formed"], broken,
                                                                  bonds["broken"]))
for name in ("final.csv", "timeseries.csv", "summary.json", "bonds.csv"):
    t.check(filecmp.cmp(one.file(name), two.file(name), shallow=False), "%s byte-identical on 1 and 2 threads" % name)
t.finish()
