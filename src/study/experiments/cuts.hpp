#pragma once
// The cutting experiments (STUDY.md section 5): the opener runs through a prepared state (the
// soil bed, or the straw tube on its support) along +x, in the plane y = the bed's mid-plane,
// its axle along +y:
//   - cutting: without rotation, entering along `entry_angle` (degrees below the horizontal)
//     with a speed that decreases linearly from start_speed to rest over `duration` (our reading);
//   - seeding: rolling forward at travel_speed while it turns at rpm about its axle.
// The motion and the windows over which the headline figures are taken follow from the keys by
// closed forms (docs/experiments.md), so the folder can say them.
#include <array>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "study/build/params.hpp"

namespace clod::study {

/// How the disk moves and when it is at full depth.
struct DiskPath {
  Vec3 start_center;         ///< m, disk centre at t = 0
  Vec3 direction;            ///< unit, travel
  double start_speed = 0.0;  ///< m/s (cutting: decreasing to 0 at `duration`)
  bool decelerating = true;
  double rpm = 0.0;           ///< about +y (the rolling sense for travel along +x)
  double duration = 0.0;      ///< s
  double travel = 0.0;        ///< m
  double window_start = 0.0;  ///< s: the lowest point has entered the material at full depth
  double window_end = 0.0;    ///< s
  /// Centre at time t.
  Vec3 center(double t) const;
};

/// The rpm of the study's planter speeds (STUDY.md section 2): 1 -> 15, 3 -> 46, 5 -> 78 km/h;
/// 0 for another speed.
double study_rpm(double speed_kmh);

/// The keys of the opener's run (cutting or seeding).
std::vector<ParamDef> cut_keys(bool seeding, double default_duration, double default_speed,
                               double default_depth, double default_cut_length);

/// Headline figures from a timeseries.csv: peak and mean |F| of geometry G, draft (-F . d),
/// vertical force (Fz) and axle torque (ty) over the window [t0, t1] of rows.
struct WindowMeans {
  std::size_t rows = 0;
  double force = 0.0, draft = 0.0, vertical = 0.0, torque = 0.0;
  double max_force_before = 0.0;  ///< largest |F| of the rows before `touch` (should be 0)
};
WindowMeans window_means(const std::string& timeseries, const std::string& geometry, double t0,
                         double t1, const Vec3& direction, double touch);

/// The share (%) of the `base` bonds (those intact when the disk reaches the tube) that are
/// broken when `intact` remain; at least 0 (before the touch the tube may hold more bonds than
/// at it), 0 without a base. The one definition of the headline broken_percent and its curves.
double broken_share(double base, double intact);

/// Bond counts of a straw cut from its timeseries.csv: intact at the last row at or before
/// `touch`, at the end, and the curve of breakage since the touch (about 200 points).
struct Breakage {
  double intact_at_touch = 0, formed = 0, broken_before = 0, intact_end = 0;
  double row_time = 0;                       ///< s, the last timeseries row at or before the touch
  std::vector<std::array<double, 2>> curve;  ///< (t, broken_share since the touch)
};
/// An InputError naming the file and column when time, bonds_formed or bonds_intact is missing.
Breakage read_breakage(const std::string& timeseries, double touch);

}  // namespace clod::study
