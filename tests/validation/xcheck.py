"""Helpers of the cross-checks against LIGGGHTS 3.8 (docs/crosscheck.md): export a scenario with
`clod export liggghts`, run the deck, read what it wrote (timeseries.csv with clod's column names,
final.liggghts), and measure both codes' results the same way.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import time

import numpy as np

import clodtest as ct

LIGGGHTS = shutil.which("liggghts") or "/usr/bin/liggghts"


def liggghts_env():
    """OpenMPI refuses to run as root unless told it may (CI containers run as root)."""
    env = dict(os.environ)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("OMP_NUM_THREADS", "1")
    return env


def export(test, scenario, out, sets=()):
    """`clod export liggghts SCENARIO --out OUT --set ...`; returns the CompletedProcess."""
    args = ["export", "liggghts", scenario, "--out", out, "--quiet"]
    for s in sets:
        args += ["--set", s]
    return test.run(args)


def run_deck(deck, steps=None, timeout=1800):
    """Runs LIGGGHTS on deck/in.clod (with `run STEPS` instead of the deck's own when given).
    Returns (return code, output text, wall seconds)."""
    script = "in.clod"
    if steps is not None:
        with open(os.path.join(deck, "in.clod"), encoding="utf-8") as f:
            lines = f.read().splitlines()
        lines = [("run %d" % steps if l.startswith("run ") else l) for l in lines]
        script = "in.short"
        with open(os.path.join(deck, script), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
    t0 = time.time()
    r = subprocess.run([LIGGGHTS, "-in", script, "-log", "log.liggghts"], cwd=deck,
                       capture_output=True, text=True, env=liggghts_env(),
                       timeout=timeout * ct.TIMEOUT_SCALE)
    out = r.stdout + r.stderr
    return (1 if "ERROR" in out and r.returncode == 0 else r.returncode), out, time.time() - t0


def export_and_run(test, scenario, deck, sets=()):
    """Exports `scenario` (with `sets`) into `deck` and runs it in LIGGGHTS; stops the test on a
    failure of either. Returns the deck's (timeseries columns, final state)."""
    r = export(test, scenario, deck, sets)
    if r.returncode != 0:
        test.fail_now("export exited %d: %s" % (r.returncode, r.stderr))
    rc, text, wall = run_deck(deck)
    if rc != 0:
        print(text[-3000:])
        test.fail_now("LIGGGHTS exited %d" % rc)
    print("ran     LIGGGHTS on %s (%.1f s wall)" % (deck, wall))
    return (read_series(os.path.join(deck, "timeseries.csv")),
            read_dump(os.path.join(deck, "final.liggghts")))


def read_series(path):
    """A timeseries.csv (clod's, or the deck's) as a dict of numpy columns."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def read_dump(path):
    """The last snapshot of a LIGGGHTS custom dump as a dict of numpy columns, sorted by id."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    names = lines[start].split()[2:]
    data = np.array([[float(x) for x in l.split()] for l in lines[start + 1:] if l.strip()])
    data = data.reshape(-1, len(names))
    data = data[np.argsort(data[:, names.index("id")])]
    return {n: data[:, k] for k, n in enumerate(names)}


def clod_final(res):
    """clod's final.csv as the same dict of columns as read_dump (radius from the template is the
    caller's), sorted by id, ids + 1 as in the deck."""
    rows = sorted(res.final, key=lambda r: r["id"])
    cols = {k: np.array([r[k] for r in rows]) for k in ("id", "mass", "x", "y", "z", "vx", "vy",
                                                        "vz", "wx", "wy", "wz")}
    cols["id"] = cols["id"] + 1
    for a in "xyz":
        cols["omega" + a] = cols.pop("w" + a)
    return cols


def contact_window(time_col, ke, rel=1e-9):
    """The contact time of one collision without gravity, from the kinetic energy alone (the same
    measure on both codes): from the last row at the approach energy to the first row at the
    rebound energy; resolution one row."""
    ke0, ke1 = ke[0], ke[-1]
    inside = np.nonzero(np.abs(ke - ke0) > rel * ke0)[0]
    first = inside[0]
    after = np.nonzero(np.abs(ke - ke1) <= rel * ke0)[0]
    last = after[after > first][0]
    return time_col[last] - time_col[first - 1]


def row(table, case, figure, a, b, tol, unit="", explained=None):
    """Appends one line of the results table: relative difference (b - a)/|a| against tol. With
    `explained` (a short reason, shown by docs/crosscheck.md with its evidence) a difference
    beyond tol reads "explained: REASON"; the caller must test the explanation itself."""
    diff = (b - a) / abs(a) if a != 0 else float("inf")
    verdict = "pass" if abs(diff) <= tol else ("explained: " + explained if explained else "FAIL")
    table.append((case, figure + (" (%s)" % unit if unit else ""), a, b, diff, tol, verdict))
    print("%-22s %-34s clod %-12.6g LIGGGHTS %-12.6g diff %+.3e tol %.1e %s"
          % (case, figure, a, b, diff, tol, verdict), flush=True)
    return verdict != "FAIL"


def save_table(test, table):
    """Writes the rows to WORK/table.json, where scripts/crosscheck gathers every case's rows."""
    keys = ("case", "figure", "clod", "liggghts", "difference", "tolerance", "verdict")
    with open(test.path("table.json"), "w", encoding="utf-8") as f:
        json.dump([dict(zip(keys, r)) for r in table], f, indent=1)


def blade_states(test, scenario, n, radius, length, width, keep_out, seeds, motion, duration,
                 extra=(), label="pass", geometry="blade"):
    """The blade cases (test_xcheck_blade.py, crosscheck/): for each seed a jittered lattice of n
    spheres (none closer than r + 1 mm to the box keep_out = (lo, hi) that holds the tool) is poured in clod around the blade at
    rest; from that state the blade moves by `motion` (the YAML of geometries.blade.motion) for
    `duration` in clod and in LIGGGHTS (`geometry` names the tool). `extra` are --set overrides of both runs. Returns a list
    per seed of (clod series, LIGGGHTS series, LIGGGHTS wall seconds)."""
    out = []
    for seed in seeds:
        rng = np.random.default_rng(seed)
        spacing = 2.2 * radius
        pos = ct.lattice(2 * n, [spacing / 2, spacing / 2, radius + 0.002],
                         [length - spacing / 2, width - spacing / 2, 1.0], spacing, 0.1 * radius, rng)
        gap = radius + 0.001
        pos = [p for p in pos
               if not all(keep_out[0][a] - gap < p[a] < keep_out[1][a] + gap for a in range(3))][:n]
        bed = ct.write_particle_csv(test.path("bed_%d.csv" % seed),
                                    [(k + 1, *p, 0, 0, 0, 0, 0, 0) for k, p in enumerate(pos)])
        pour_dir = test.path("pour_%d" % seed)
        final = os.path.join(pour_dir, "final.csv")
        if not os.path.exists(final):  # a second motion from the same start states reuses them
            test.run_scenario(scenario, "pour_%d" % seed, sets=["particles.file=" + bed] + list(extra))
        sets = ["particles.file=" + final, "simulation.duration=%r" % duration,
                "geometries.%s.motion=%s" % (geometry, motion), "output.timeseries_every=0.001"] + list(extra)
        res = test.run_scenario(scenario, "%s_%d" % (label, seed), sets=sets)
        deck = test.path("%s_%d_liggghts" % (label, seed))
        r = export(test, scenario, deck, sets)
        if r.returncode != 0:
            test.fail_now("export exited %d: %s" % (r.returncode, r.stderr))
        rc, text, wall = run_deck(deck)
        if rc != 0:
            print(text[-3000:])
            test.fail_now("LIGGGHTS exited %d" % rc)
        print("ran     LIGGGHTS on %s (%.1f s wall)" % (deck, wall), flush=True)
        ls = read_series(os.path.join(deck, "timeseries.csv"))
        out.append((res.timeseries, ls, wall))
    return out


def blade_rows(test, table, case, states, steady, tol, columns=None):
    """The blade figures: mean and standard deviation of blade.fx and blade.fz over t >= steady,
    each averaged over the start states; the tolerance is tol or the spread of the start states
    (the largest minus the smallest of a figure, over its mean, in clod or in LIGGGHTS: each code's
    three states are a sample of three of the same spread, and the range of three is itself noisy;
    docs/crosscheck.md, "The blade's tolerance"), whichever is wider. Writes the
    per-state figures and the force series of the first state (the docs' figure) to the work
    folder."""
    columns = columns or (("blade.fx", "horizontal force (N)"), ("blade.fz", "vertical force (N)"))
    with open(test.path("blade_states_%s.csv" % "".join(c if c.isalnum() else {"+": "p", "-": "m"}.get(c, "_") for c in case)), "w", encoding="utf-8") as f:
        f.write("state,code,figure,value\n")
        for col, name in columns:
            for stat in ("mean", "std"):
                per = {code: [] for code in ("clod", "LIGGGHTS")}
                for k, (cs, ls, _) in enumerate(states):
                    for code, s in (("clod", cs), ("LIGGGHTS", ls)):
                        v = s[col][s["time"] >= steady]
                        per[code].append(v.mean() if stat == "mean" else v.std())
                        f.write("%d,%s,%s %s,%.9g\n" % (k, code, stat, name, per[code][-1]))
                c, l = np.array(per["clod"]), np.array(per["LIGGGHTS"])
                spread = max((c.max() - c.min()) / abs(c.mean()), (l.max() - l.min()) / abs(l.mean())) \
                    if len(c) > 1 else 0.0
                row(table, case, "%s %s" % (stat, name), c.mean(), l.mean(), max(tol, spread))
    cs, ls, _ = states[0]
    np.savetxt(test.path("blade_force.csv"), np.column_stack([cs["time"], cs["blade.fx"], cs["blade.fz"]]),
               delimiter=",", header="time,fx,fz", comments="")
    np.savetxt(test.path("blade_force_liggghts.csv"),
               np.column_stack([ls["time"], ls["blade.fx"], ls["blade.fz"]]), delimiter=",",
               header="time,fx,fz", comments="")


def deck_templates(deck):
    """The multisphere templates of an exported deck, in the order of its fixes: for each, the
    sphere centres (clod's principal frame, scaled) and radii, and the body's mass."""
    out = []
    with open(os.path.join(deck, "in.clod"), encoding="utf-8") as f:
        for line in f:
            w = line.split()
            if len(w) > 3 and w[3] == "particletemplate/multisphere":
                n = int(w[w.index("nspheres") + 1])
                k = w.index("spheres", w.index("ntry")) + 1
                v = np.array([float(x) for x in w[k:k + 4 * n]]).reshape(n, 4)
                out.append((v[:, :3], v[:, 3], float(w[w.index("mass") + 1])))
    return out


def rotate(q, v):
    """Rotates the rows of v by the unit quaternions q (rows w, x, y, z)."""
    w, u = q[:, :1], q[:, 1:]
    t = 2 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def clod_clump_spheres(res, templates, names):
    """The spheres of clod's final.csv bodies (template name in `names`, in the deck's template
    order): centre of mass + orientation applied to the deck's principal-frame centres. Returns
    (positions, radii, total body mass)."""
    pos, rad, mass = [], [], 0.0
    for b in res.final:
        centres, radii, _ = templates[names.index(b["template"])]
        q = np.tile([b["qw"], b["qx"], b["qy"], b["qz"]], (len(radii), 1))
        pos.append(np.array([b["x"], b["y"], b["z"]]) + rotate(q, centres))
        rad.append(radii)
        mass += b["mass"]
    return np.concatenate(pos), np.concatenate(rad), mass


def bulk_density(pos, rad, mass, lo, hi, cell):
    """Mass over the occupied volume: the floor lo..hi (x, y) in square columns of side `cell`,
    the height of each the top of its highest sphere (centre in the column), the volume their
    mean height times the floor's area. The same function for both codes' spheres."""
    nx, ny = int(round((hi[0] - lo[0]) / cell)), int(round((hi[1] - lo[1]) / cell))
    ix = np.clip(((pos[:, 0] - lo[0]) / cell).astype(int), 0, nx - 1)
    iy = np.clip(((pos[:, 1] - lo[1]) / cell).astype(int), 0, ny - 1)
    top = np.zeros(nx * ny)
    np.maximum.at(top, ix * ny + iy, pos[:, 2] + rad)
    return mass / (top.mean() * (hi[0] - lo[0]) * (hi[1] - lo[1]))


T975_2 = 4.302652729911275  # Student t, 97.5 % quantile, 2 degrees of freedom


def paired_row(table, case, figure, c, l):
    """One figure of 3 replicates paired by start state or seed (the disk cases): the difference
    l - c, its mean and 95 % CI (Student t); it passes when the CI holds 0 or the mean difference
    is within 5 % of clod's mean. Prints both codes' values and appends the table row."""
    d = l - c
    half = T975_2 * d.std(ddof=1) / math.sqrt(len(d))
    rel = d.mean() / abs(c.mean())
    verdict = "pass" if abs(d.mean()) <= half or abs(rel) <= 0.05 else "FAIL"
    print("%s  %-22s clod %s (mean %.4g, sd %.3g)  LIGGGHTS %s (mean %.4g, sd %.3g)  "
          "difference %.4g +- %.3g (95 %% CI) = %+.2f %%  %s"
          % (case, figure, np.array2string(c, precision=4), c.mean(), c.std(ddof=1),
             np.array2string(l, precision=4), l.mean(), l.std(ddof=1), d.mean(), half,
             100 * rel, verdict), flush=True)
    table.append((case, figure, c.mean(), l.mean(), rel,
                  "CI %+.2f..%+.2f %% or 5 %%" % (100 * (d.mean() - half) / abs(c.mean()),
                                                 100 * (d.mean() + half) / abs(c.mean())), verdict))
