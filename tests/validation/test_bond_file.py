#!/usr/bin/env python3
"""A bonded specimen saved (final.csv + bonds.csv) and read back (issue 6, bonded corn straw).

A beam of 6 x 2 x 2 bonded straw grains (simple cubic, 2.02 mm spacing, contact radius 1.05 mm: 44
bonds, the grains do not touch) vibrates freely from random grain velocities (0.02 m/s) and spins
(5 rad/s), no gravity: every bond carries normal and shear forces, twisting and bending moments.
(A file source takes no external loads, so the stress comes from the motion.) dt = 1 us, T = 1 ms.
- Round trip: run A for 2T; run B for T; run C loads B's final.csv + bonds.csv and runs T. C's
  bonds.csv must match A's (the same 44 intact bonds; loads and normals within 1e-12 of the largest
  of each quantity) and so must the bodies (positions within 1e-12 L, velocities and spins 1e-12). It is not bit-exact: the restart evaluates the forces at
  T again from the saved state (the stored shear force and bending moment are projected on the
  tangent plane once more) and the bodies start in id order, not in A's cell order, so sums run in
  another order (round-off, here nothing else: the grains never touch, so no Hertz-Mindlin tangential
  history, which is not saved, is lost).
- First step: C for one step equals B for T + one step (1e-12): C starts with B's stored loads.
- The file is needed: C' loads final.csv without bonds.csv (bonds form again at t = 0, unloaded) and
  ends clearly away from A (loads off by more than 10 % of their largest value).
- Formation: with bonds loaded, the pair's form_at (set inside the run) is not used (44 bonds, not
  88); a row marked broken is skipped.
- Placement: B's specimen loaded with rotate [0, 0, 37] (and [90, 0, 0]) and a translation, run T:
  positions = R x_A + t, velocities and the bonds' stored vectors = R (A's), within 1e-9 (physics is
  rotation invariant; round-off only).
- bonds.csv: the header exactly as documented; no bonds.csv when no bond formed.
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct
import numpy as np

HEADER = "id_i,sphere_i,id_j,sphere_j,intact,cause,radius,fn,ftx,fty,ftz,mn,mtx,mty,mtz,nx,ny,nz"
T, DT = 1.0e-3, 1.0e-6
L = 2.02e-3
TOL = 1e-9  # rotated and translated runs: positions 0.1 m off the origin lose ~1e-17 m each
TOL_RT = 1e-12  # the round trip: the same frame, round-off of the restart only

t = ct.Test(__doc__)
rng = np.random.default_rng(6)
rows = []
for i in range(6):
    for j in range(2):
        for k in range(2):
            v = rng.uniform(-0.02, 0.02, 3)
            w = rng.uniform(-5.0, 5.0, 3)
            rows.append((len(rows) + 1, i * L, j * L, k * L, *v, *w))
ct.write_particle_csv(t.path("beam.csv"), rows)
EXPECTED = 5 * 2 * 2 + 6 * 1 * 2 + 6 * 2 * 1

BASE = """simulation: {duration: %r, time_step: 1.0e-6, gravity: [0, 0, 0]}
materials:
  straw: {density: 470, poisson: 0.4, shear_modulus: 1.7e6}
interactions:
  - {pair: [straw, straw], restitution: 0.663, friction: 0.226, rolling_friction: 0.119,
     bond: {normal_stiffness: 9.361e7, shear_stiffness: 9.845e7, critical_normal_stress: 1.0e8,
            critical_shear_stress: 1.0e8, radius_scale: 1.0, contact_radius: 1.05e-3, form_at: %r}}
templates:
  grain: {material: straw, spheres: [{center: [0, 0, 0], radius: 1.0e-3}]}
particles: {file: %s, template: grain%s}
output: {timeseries_every: 1.0e-4}
"""


def scenario(name, duration, file, extra="", form_at=0.0):
    return ct.write_text(t.path(name + ".yaml"), BASE % (duration, form_at, file, extra))


def read_bonds(res):
    with open(res.file("bonds.csv"), newline="", encoding="utf-8") as f:
        header = f.readline().strip()
        f.seek(0)
        rows = list(csv.DictReader(f))
    key = [(int(r["id_i"]), int(r["sphere_i"]), int(r["id_j"]), int(r["sphere_j"])) for r in rows]
    num = {c: np.array([float(r[c]) for r in rows]) for c in HEADER.split(",")[6:]}
    num["intact"] = np.array([int(r["intact"]) for r in rows])
    num["cause"] = [r["cause"] for r in rows]
    return header, key, num


def vec(num, a, b, c):
    return np.stack([num[a], num[b], num[c]], axis=1)


def bodies(res):
    f = sorted(res.final, key=lambda r: r["id"])
    return (np.array([r["id"] for r in f]), np.array([[r["x"], r["y"], r["z"]] for r in f]),
            np.array([[r["vx"], r["vy"], r["vz"]] for r in f]), np.array([[r["wx"], r["wy"], r["wz"]] for r in f]))


def qmul(a, b):
    return [a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]]


def rel_diff(a, b):
    """Largest |a - b| over the largest |b| (vectors: per row norms)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = np.abs(a - b) if a.ndim == 1 else np.linalg.norm(a - b, axis=1)
    s = np.abs(b) if b.ndim == 1 else np.linalg.norm(b, axis=1)
    return float(d.max() / s.max())


QUANTITIES = [("fn", lambda n: n["fn"]), ("ft", lambda n: vec(n, "ftx", "fty", "ftz")), ("mn", lambda n: n["mn"]),
              ("mt", lambda n: vec(n, "mtx", "mty", "mtz")), ("normal", lambda n: vec(n, "nx", "ny", "nz"))]


def compare_bonds(what, res, ref, rot=None, tol=TOL, expect_close=True):
    """res's bonds against ref's (rotated by rot); returns the largest relative difference."""
    _, key, num = read_bonds(res)
    _, rkey, rnum = read_bonds(ref)
    t.check(key == rkey, "%s: the same %d bonds as the reference (%d)" % (what, len(key), len(rkey)))
    worst = 0.0
    for name, get in QUANTITIES:
        a, b = get(num), get(rnum)
        if rot is not None and b.ndim == 2:
            b = b @ rot.T
        d = rel_diff(a, b)
        worst = max(worst, d)
        if expect_close:
            t.check(d <= tol, "%s: bond %s within %.1e of the reference's largest (%.3e)" % (what, name, tol, d))
    return worst


def compare_bodies(what, res, ref, rot=None, shift=(0, 0, 0), tol=TOL):
    ids, x, v, w = bodies(res)
    rids, rx, rv, rw = bodies(ref)
    t.check(np.array_equal(ids, rids), "%s: the same %d bodies" % (what, len(ids)))
    if rot is not None:
        rx, rv, rw = rx @ rot.T + np.array(shift), rv @ rot.T, rw @ rot.T
    span = np.linalg.norm(x - rx, axis=1).max() / L
    t.check(span <= tol, "%s: positions within %.1e L of the reference (%.3e L)" % (what, tol, span))
    dv, dw = rel_diff(v, rv), rel_diff(w, rw)
    t.check(dv <= tol and dw <= tol, "%s: velocities and spins within %.1e (%.3e, %.3e)" % (what, tol, dv, dw))


a = t.run_scenario(scenario("a", 2 * T, "beam.csv"), "A")
bres = t.run_scenario(scenario("b", T, "beam.csv"), "B")
b1 = t.run_scenario(scenario("b1", T + DT, "beam.csv"), "B1")
header, key, num = read_bonds(bres)
t.check(header == HEADER, "bonds.csv header exactly '%s'" % HEADER)
t.check(len(key) == EXPECTED and all(num["intact"] == 1) and set(num["cause"]) == {"intact"},
        "B: %d bonds, all intact (lattice neighbours %d)" % (len(key), EXPECTED))
t.check(key == sorted(key), "bonds.csv rows sorted by (id_i, sphere_i, id_j, sphere_j)")
f = np.abs(num["fn"]).max(), np.linalg.norm(vec(num, "ftx", "fty", "ftz"), axis=1).max()
m = np.abs(num["mn"]).max(), np.linalg.norm(vec(num, "mtx", "mty", "mtz"), axis=1).max()
t.check(min(f) > 1e-6 and min(m) > 1e-12,
        "B's bonds are loaded: max |fn| %.3e N, |ft| %.3e N, |mn| %.3e N m, |mt| %.3e N m" % (f + m))
nrm = np.linalg.norm(vec(num, "nx", "ny", "nz"), axis=1)
t.check(np.abs(nrm - 1).max() < 1e-12, "stored normals are unit vectors (%.1e)" % np.abs(nrm - 1).max())

load = ", bonds: B/bonds.csv"
c = t.run_scenario(scenario("c", T, "B/final.csv", load), "C")
t.check(c.summary["bonds"]["formed"] == EXPECTED, "C: %d bonds loaded count as formed" % c.summary["bonds"]["formed"])
compare_bonds("round trip (C vs A)", c, a, tol=TOL_RT)
compare_bodies("round trip (C vs A)", c, a, tol=TOL_RT)
c1 = t.run_scenario(scenario("c1", DT, "B/final.csv", load), "C1")
compare_bonds("first step (C1 vs B1)", c1, b1, tol=TOL_RT)

# Without the bonds file the bonds form again, unloaded, at t = 0.
cn = t.run_scenario(scenario("cn", T, "B/final.csv"), "C_nobonds")
t.check(cn.summary["bonds"]["formed"] == EXPECTED, "C without bonds.csv: %d bonds re-formed" % cn.summary["bonds"]["formed"])
worst = compare_bonds("without bonds.csv", cn, a, expect_close=False)
t.check(worst > 0.1, "without bonds.csv the loads end far from A's: %.3f of the largest (> 0.1)" % worst)

# Loaded pairs are formed: a form_at inside the run adds nothing.
cf = t.run_scenario(scenario("cf", T, "B/final.csv", load, form_at=T / 2), "C_form_at")
t.check(cf.summary["bonds"]["formed"] == EXPECTED, "form_at inside the run after loading: %d bonds (not %d)"
        % (cf.summary["bonds"]["formed"], 2 * EXPECTED))

# Placement.
for angles, shift in (((0.0, 0.0, 37.0), (0.1, -0.05, 0.02)), ((90.0, 0.0, 0.0), (-0.03, 0.2, 0.01))):
    ax = [math.radians(x) for x in angles]
    rx = np.array([[1, 0, 0], [0, math.cos(ax[0]), -math.sin(ax[0])], [0, math.sin(ax[0]), math.cos(ax[0])]])
    ry = np.array([[math.cos(ax[1]), 0, math.sin(ax[1])], [0, 1, 0], [-math.sin(ax[1]), 0, math.cos(ax[1])]])
    rz = np.array([[math.cos(ax[2]), -math.sin(ax[2]), 0], [math.sin(ax[2]), math.cos(ax[2]), 0], [0, 0, 1]])
    rot = rz @ ry @ rx
    extra = load + ", rotate: [%r, %r, %r], translate: [%r, %r, %r]" % (angles + shift)
    what = "rotate %s" % (list(angles),)
    cr = t.run_scenario(scenario("cr%d" % angles[0], T, "B/final.csv", extra), "C_rot%d" % angles[0])
    compare_bonds(what + " (vs R A)", cr, a, rot)
    compare_bodies(what + " (vs R A + t)", cr, a, rot, shift)
    ids, x, _, _ = bodies(cr)
    q = np.array([[r["qw"], r["qx"], r["qy"], r["qz"]] for r in sorted(cr.final, key=lambda r: r["id"])])
    qa = np.array([[r["qw"], r["qx"], r["qy"], r["qz"]] for r in sorted(a.final, key=lambda r: r["id"])])
    half = [0.5 * x for x in ax]
    qr = qmul(qmul([math.cos(half[2]), 0, 0, math.sin(half[2])], [math.cos(half[1]), 0, math.sin(half[1]), 0]),
              [math.cos(half[0]), math.sin(half[0]), 0, 0])
    expected = np.array([qmul(qr, p) for p in qa])
    dq = np.minimum(np.linalg.norm(q - expected, axis=1), np.linalg.norm(q + expected, axis=1)).max()
    t.check(dq <= TOL, "%s: orientations = q_R q_A within %.1e (%.3e)" % (what, TOL, dq))

# No bond formed: no bonds.csv (form_at after the end).
nb = t.run_scenario(scenario("none", 10 * DT, "beam.csv", form_at=1.0), "no_bonds")
t.check(not os.path.exists(nb.file("bonds.csv")), "no bond formed: no bonds.csv written")
t.finish()
