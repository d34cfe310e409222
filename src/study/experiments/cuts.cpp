#include "study/experiments/cuts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "io/timeseries_csv.hpp"

namespace clod::study {

Vec3 DiskPath::center(double t) const {
  const double tt = std::clamp(t, 0.0, duration);
  const double s =
      decelerating ? start_speed * (tt - tt * tt / (2.0 * duration)) : start_speed * tt;
  return start_center + s * direction;
}

double study_rpm(double speed_kmh) {
  if (speed_kmh == 1.0) {
    return 15.0;
  }
  if (speed_kmh == 3.0) {
    return 46.0;
  }
  if (speed_kmh == 5.0) {
    return 78.0;
  }
  return 0.0;
}

std::vector<ParamDef> cut_keys(bool seeding, double default_duration, double default_speed,
                               double default_depth, double default_cut_length) {
  std::vector<ParamDef> k;
  k.push_back({"depth", default_depth, "m",
               "depth of the disk's lowest point below the surface (at the end of the entry)", 0.0,
               1.0, true});
  k.push_back({"start_gap", 0.005, "m",
               "the disk's leading edge starts this far before the material", 0.0, 1.0, true});
  if (seeding) {
    k.push_back(
        {"travel_speed", default_speed, "m/s", "forward speed (from --speed)", 1e-4, 100, false});
    k.push_back({"rpm", 0.0, "1/min", "rotation about the axle, rolling sense (from --speed)", -1e4,
                 1e4, false});
    k.push_back({"cut_length", default_cut_length, "m",
                 "length over which the lowest point runs at full depth in the material", 0.0, 10,
                 true});
  } else {
    k.push_back({"start_speed", default_speed, "m/s",
                 "entry speed, decreasing linearly to rest at the end (our reading)", 1e-4, 100,
                 true});
    k.push_back({"duration", default_duration, "s", "time of the entry (the paper: 10 s)", 1e-4,
                 1e3, true});
    k.push_back({"entry_angle", 0.0, "deg", "entry direction below the horizontal", -89, 89, true});
  }
  k.push_back({"timeseries_every", 0.0005, "s", "timeseries rows (means are over rows)", 1e-6, 10});
  k.push_back({"cut_vtk_every", 0.0, "s", "VTK frames of the cut (0: none)", 0.0, 100});
  return k;
}

WindowMeans window_means(const std::string& timeseries, const std::string& geometry, double t0,
                         double t1, const Vec3& d, double touch) {
  WindowMeans w;
  const TimeseriesTable t = read_timeseries(timeseries);
  if (t.header.empty()) {
    return w;
  }
  const std::size_t ct = t.column("time"), cx = t.column(geometry + ".fx"),
                    cy = t.column(geometry + ".fy"), cz = t.column(geometry + ".fz"),
                    cf = t.column(geometry + ".f"), cty = t.column(geometry + ".ty");
  for (const auto& row : t.rows) {
    const double time = row[ct];
    const double f = row[cf];
    if (time < touch) {
      w.max_force_before = std::max(w.max_force_before, f);
    }
    if (time < t0 || time > t1) {
      continue;
    }
    const Vec3 F{row[cx], row[cy], row[cz]};
    ++w.rows;
    w.force += f;
    w.draft -= dot(F, d);
    w.vertical += F.z;
    w.torque += row[cty];
  }
  if (w.rows > 0) {
    const auto n = static_cast<double>(w.rows);
    w.force /= n;
    w.draft /= n;
    w.vertical /= n;
    w.torque /= n;
  }
  return w;
}

double broken_share(double base, double intact) {
  return base > 0.0 ? std::max(0.0, 100.0 * (base - intact) / base) : 0.0;
}

Breakage read_breakage(const std::string& timeseries, double touch) {
  const TimeseriesTable t = read_timeseries(timeseries);
  const std::size_t ct = t.column("time"), cf = t.column("bonds_formed"),
                    ci = t.column("bonds_intact");
  Breakage b;
  for (const auto& r : t.rows) {
    if (r[ct] <= touch) {
      b.row_time = r[ct];
      b.intact_at_touch = r[ci];
      b.formed = r[cf];
    }
  }
  b.broken_before = b.formed - b.intact_at_touch;
  b.intact_end = t.rows.empty() ? 0 : t.rows.back()[ci];
  const std::size_t step = std::max<std::size_t>(1, t.rows.size() / 200);
  for (std::size_t k = 0; k < t.rows.size(); k += step) {
    const auto& r = t.rows[k];
    if (r[ct] >= touch && b.intact_at_touch > 0) {
      b.curve.push_back({r[ct], broken_share(b.intact_at_touch, r[ci])});
    }
  }
  return b;
}

}  // namespace clod::study
