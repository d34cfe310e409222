#!/usr/bin/env python3
"""Writes depths.csv: a SYNTHETIC sowing-depth data set for `clod field`.

Jiang et al. (Processes 2024, 12, 2834, section 6) print only summary figures of their field trial
at 5 km/h, not the measurements. This script draws 60 depths per structure whose mean, sample
standard deviation (n - 1), minimum and maximum equal the printed figures to their last digit:

    original  mean 35.70  sd 7.74  min 23.40  max 65.20
    No. 1     mean 36.15  sd 6.99  min 26.90  max 46.50
    No. 3     mean 39.38  sd 3.89  min 32.40  max 47.70

Method, per structure: draw n - 2 values from a base distribution, put the printed minimum and
maximum in as two of the n values, and map the n - 2 drawn values affinely (y = a + b z) so that the
sum and the sum of squares of all n values give the printed mean and sd exactly; round to 0.1 mm;
repeat with the next draw until the rounded sample still shows the printed figures and every drawn
value lies strictly inside [min, max]. Deterministic: Python's random.Random with a fixed seed.

The base is normal for "original" and "No. 3". "No. 1" cannot be bell-shaped: its sd is 0.357 of
its range (6.99 / 19.6), above the largest possible for any unimodal distribution, 1/3 (variance
<= range^2 / 9), and above the uniform distribution's 0.289. Its base is therefore a U-shaped
Beta(0.48, 0.48) on [min, max], the only way to honour all four printed figures; its Gaussian fit is
poor by construction.

Python 3 standard library only. Usage: python3 make_depths.py [--out depths.csv]
"""
import argparse
import math
import random
import statistics

N = 60
SEED = 20241212
STRUCTURES = [
    # name, mean, sd, min, max, base distribution
    ("original", 35.70, 7.74, 23.40, 65.20, "normal"),
    ("No. 1", 36.15, 6.99, 26.90, 46.50, "u-shaped"),
    ("No. 3", 39.38, 3.89, 32.40, 47.70, "normal"),
]


def matches(values, mean, sd, lo, hi):
    """True when the sample shows the printed figures to two decimals."""
    return (abs(statistics.fmean(values) - mean) < 0.005 and abs(statistics.stdev(values) - sd) < 0.005
            and min(values) == lo and max(values) == hi)


def draw(rng, mean, sd, lo, hi, base):
    for attempt in range(1, 100001):
        if base == "normal":
            z = [rng.gauss(0.0, 1.0) for _ in range(N - 2)]
        else:
            z = [rng.betavariate(0.48, 0.48) for _ in range(N - 2)]
        # Targets for the n - 2 free values: sum s1 and sum of squared deviations syy.
        s1 = N * mean - lo - hi
        s2 = (N - 1) * sd * sd + N * mean * mean - lo * lo - hi * hi
        ybar = s1 / (N - 2)
        syy = s2 - (N - 2) * ybar * ybar
        zbar = statistics.fmean(z)
        szz = sum((v - zbar) ** 2 for v in z)
        if syy <= 0.0 or szz <= 0.0:
            continue
        b = math.sqrt(syy / szz)
        y = [round(ybar + b * (v - zbar), 1) for v in z]
        if min(y) <= lo or max(y) >= hi:
            continue
        values = [lo] + y + [hi]
        rng.shuffle(values)
        if matches(values, mean, sd, lo, hi):
            return values, attempt
    raise RuntimeError("no sample found")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="depths.csv")
    args = parser.parse_args()
    rng = random.Random(SEED)
    lines = [
        "# SYNTHETIC data, not measurements: drawn by make_depths.py (seed %d) to match the summary" % SEED,
        "# figures of the field trial in Jiang et al., Processes 2024, 12, 2834, section 6 (5 km/h).",
        "# Columns: structure (opener), sample (index within the structure), depth_mm (sowing depth, mm).",
        "structure,sample,depth_mm",
    ]
    for name, mean, sd, lo, hi, base in STRUCTURES:
        values, attempt = draw(rng, mean, sd, lo, hi, base)
        lines += ["%s,%d,%.1f" % (name, i + 1, v) for i, v in enumerate(values)]
        print("%-8s n=%d mean %.2f sd %.2f min %.2f max %.2f (%s base, attempt %d)" %
              (name, len(values), statistics.fmean(values), statistics.stdev(values), min(values),
               max(values), base, attempt))
    with open(args.out, "w", encoding="utf-8", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
