#pragma once
// The angle of repose of a heap, measured from the particles (docs/calibration.md, "The angle
// measure"): the heap's surface is the highest sphere (its top, at its distance from the axis) in
// each radial bin of each azimuthal sector around the heap's axis; a straight line is fitted to the
// flank of each sector's profile by least squares, the apex and the toe left out by height; the
// angle is the mean over the sectors with their standard deviation. Beside it, the left and right
// slopes of a central section (a slab through the axis along x, seen from the side), as a
// photograph of the heap's outline would measure them.
#include <vector>

#include "core/vec3.hpp"

namespace clod::study {

struct HeapAngleOptions {
  double axis_x = 0.0, axis_y = 0.0;  ///< m, the heap's vertical axis
  double base_z = 0.0;                ///< m, the plate the heap stands on
  int sectors = 8;                    ///< azimuthal sectors, >= 1 (the experiments ask >= 8)
  double bin_width = 0.005;           ///< m, radial (and, in the section, horizontal) bins
  /// The flank: surface points whose height above the plate lies between these fractions of the
  /// heap's height (the highest surface point): below is the toe (loose grains, the spread
  /// foot), above the rounded apex.
  double lower_fraction = 0.2, upper_fraction = 0.8;
  double section_half_width = 0.005;  ///< m, half the width of the central slab (|y - axis_y|)
};

/// A straight line h = a + b s fitted to a profile's flank (s the distance from the axis).
struct FlankFit {
  double angle = 0.0;  ///< degrees, atan of the downhill slope; NaN when too few points
  double slope = 0.0;  ///< dh/ds, m/m (negative on a heap's flank)
  int points = 0;      ///< profile bins on the flank
  double r_squared = 0.0;
};

struct HeapAngle {
  double height = 0.0;           ///< m, highest surface point above the plate
  double mean = 0.0, sd = 0.0;   ///< degrees, over the sectors with a fit; NaN when none
  int fitted_sectors = 0;        ///< sectors with at least 3 flank points
  std::vector<FlankFit> sector;  ///< one per sector, counter-clockwise from +x
  FlankFit left, right;          ///< of the central section (x below and above the axis)
  double section_mean = 0.0;     ///< degrees, mean of left and right
};

/// Measures the heap from sphere centres and radii (equal lengths). Spheres below the plate are
/// ignored. Throws std::invalid_argument for bad options or mismatched inputs.
HeapAngle measure_heap_angle(const std::vector<Vec3>& centers, const std::vector<double>& radii,
                             const HeapAngleOptions& options);

}  // namespace clod::study
