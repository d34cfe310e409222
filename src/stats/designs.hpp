#pragma once
// Design matrices of the response-surface method of calibration (docs/calibration.md), in coded
// units (-1, 0, +1), one row per run, one column per factor.
#include <vector>

namespace clod::stats {

using DesignMatrix = std::vector<std::vector<double>>;

/// Plackett & Burman (1946) screening design of `runs` runs (8, 12, 16, 20 or 24) for `factors`
/// factors (1 <= factors <= runs - 1): the published generator row, each next row the previous
/// one shifted cyclically one place to the right, and a last row of minus signs; the first
/// `factors` columns. Throws std::invalid_argument for another size.
DesignMatrix plackett_burman(int runs, int factors);

/// The smallest Plackett-Burman size that holds `factors` factors (runs >= factors + 1).
int plackett_burman_runs(int factors);

/// Box & Behnken (1960) design for 3, 4 or 5 factors: for every pair of factors (i < j, in
/// lexicographic order) the four points (+-1, +-1) with the other factors at 0, in the order
/// (-,-), (+,-), (-,+), (+,+); then `centre_points` rows of zeros. (For these three sizes the
/// published designs are exactly the pairs: their balanced incomplete blocks have size 2.)
/// Throws std::invalid_argument for another number of factors.
DesignMatrix box_behnken(int factors, int centre_points);

/// The centre points Box & Behnken (1960) tabulate: 3 for 3 and 4 factors, 6 for 5.
int box_behnken_centre_points(int factors);

/// The 3^k full factorial (levels -1, 0, +1; the first factor changes slowest) plus
/// `centre_points - 1` extra centre rows: the design of a quadratic in 1 or 2 factors, where no
/// Box-Behnken design exists.
DesignMatrix three_level_factorial(int factors, int centre_points);

}  // namespace clod::stats
