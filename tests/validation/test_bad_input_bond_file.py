#!/usr/bin/env python3
"""Bad bond files (issue 6: a saved bonded specimen read back): a particle file source's `bonds`
naming a missing file, a header without a needed column, a cell that is not a number, an id that is
not a body of that source, a sphere index past the body's spheres, the same pair twice, a bond of a
body to itself, and a material pair with no `bond` in the interaction table: exit 2 with one line
naming the CSV file, line and column (the scenario key for a missing file), nothing written. The
base files run (exit 0) and load their two bonds; a broken row (intact = 0) is skipped.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
ct.write_particle_csv(t.path("grains.csv"), [(k + 1, k * 2.02e-3, 0, 0, 0, 0, 0, 0, 0, 0) for k in range(3)])
HEADER = "id_i,sphere_i,id_j,sphere_j,intact,cause,radius,fn,ftx,fty,ftz,mn,mtx,mty,mtz,nx,ny,nz"
ROWS = ["1,0,2,0,1,intact,0.001,1e-05,0,0,0,0,0,0,0,-1,0,0",
        "2,0,3,0,1,intact,0.001,2e-05,0,0,0,0,0,0,0,-1,0,0"]


def bond_file(name, header=HEADER, rows=ROWS):
    path = t.path(name)
    ct.write_text(path, "\n".join([header] + rows) + "\n")
    return path


bond_file("bonds.csv")
b = ct.BadInput(t, "bad_input_bond_file.yaml")
r = b.run(b.base_path, t.path("out_base"))
t.check(r.returncode == 0, "the base scenario runs (exit %d %s)" % (r.returncode, r.stderr.strip()))
if r.returncode == 0:
    with open(t.path("out_base", "summary.json"), encoding="utf-8") as f:
        s = json.load(f)["bonds"]
    t.check(s["formed"] == 2 and s["intact"] == 2, "the base loads its 2 bonds (%s)" % s)

# A broken row is history: skipped, and its pair is not re-bonded.
bond_file("broken.csv", rows=[ROWS[0], ROWS[1].replace(",1,intact,", ",0,tension,")])
scenario = b.variant("broken_row", "bonds: bonds.csv", "bonds: broken.csv")
r = b.run(scenario, t.path("out_broken_row"))
t.check(r.returncode == 0, "broken_row: runs (exit %d)" % r.returncode)
if r.returncode == 0:
    with open(t.path("out_broken_row", "summary.json"), encoding="utf-8") as f:
        s = json.load(f)["bonds"]
    t.check(s["formed"] == 1, "broken_row: 1 bond loaded, the broken one skipped and not re-formed (%s)" % s)

cases = [
    # name, file contents (header, rows), key, marker in the CSV (None: the scenario), says
    ("missing_column", HEADER.replace(",fn,", ",force,"), ROWS, "fn", "id_i,", ["no such column"]),
    ("not_a_number", HEADER, [ROWS[0], ROWS[1].replace(",2e-05,0,", ",2e-05,x1,")], "ftx", "x1",
     ["expected a number, got 'x1'"]),
    ("unknown_id", HEADER, [ROWS[0], ROWS[1].replace("2,0,3,0,", "2,0,9,0,")], "id_j", "2,0,9,0,",
     ["body 9 is not a body of this particle file"]),
    ("sphere_past", HEADER, [ROWS[0].replace("1,0,2,0,", "1,1,2,0,"), ROWS[1]], "sphere_i", "1,1,2,0,",
     ["1 sphere(s): index 1 is past them"]),
    ("pair_twice", HEADER, ROWS + [ROWS[0].replace("1,0,2,0,", "2,0,1,0,")], "id_j", "2,0,1,0,",
     ["given twice (first on line 2)"]),
    ("same_body", HEADER, [ROWS[0], ROWS[1].replace("2,0,3,0,", "2,0,2,0,")], "id_j", "2,0,2,0,",
     ["two different bodies"]),
    ("negative_radius", HEADER, [ROWS[0], ROWS[1].replace(",0.001,", ",-0.001,")], "radius", "-0.001",
     ["must be > 0"]),
]
for name, header, rows, key, marker, says in cases:
    csv_path = bond_file(name + ".csv", header, rows)
    scenario = b.variant(name, "bonds: bonds.csv", "bonds: %s.csv" % name)
    b.expect_error(name, scenario, key, marker, says, where=csv_path)

b.expect_error("missing_file", b.variant("missing_file", "bonds: bonds.csv", "bonds: absent.csv"),
               "particles.0.bonds", "bonds: absent.csv", ["cannot open the bonds file"])
bond_row = ("    bond: {normal_stiffness: 9.361e7, shear_stiffness: 9.845e7, critical_normal_stress: 1.0e8,\n"
            "           critical_shear_stress: 1.0e8, radius_scale: 1.0, contact_radius: 1.05e-3}\n")
b.expect_error("no_bond_law", b.variant("no_bond_law", bond_row, ""), "id_j", ROWS[0],
               ["bodies 1 and 2: materials straw and straw have no bond in the interaction table"],
               where=t.path("bonds.csv"))
# An inline particle takes no placement keys.
inline = b.variant("inline_rotate", "  - file: grains.csv\n    template: grain\n    bonds: bonds.csv",
                   "  - {template: grain, position: [0, 0, 0], rotate: [0, 0, 37]}")
b.expect_error("inline_rotate", inline, "particles.0.rotate", "rotate: [0, 0, 37]", [])
t.finish()
