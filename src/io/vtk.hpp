#pragma once
// VTK XML unstructured grids (.vtu, appended raw binary, UInt64 headers) and .pvd series, the
// formats ParaView opens directly (VTK file-format documentation, "XML File Formats").
#include <string>
#include <utility>
#include <vector>

#include "engine/simulation.hpp"

namespace clod {

/// One time series of .vtu files with a .pvd index, rewritten after every frame so that a run
/// stopped early still leaves a readable series.
class VtkSeries {
 public:
  VtkSeries(std::string directory, std::string name)
      : dir_(std::move(directory)), name_(std::move(name)) {}
  /// Records that `file` (relative to the directory) holds time `time`, and rewrites the .pvd.
  void add(double time, const std::string& file);
  const std::string& name() const { return name_; }
  const std::vector<std::pair<double, std::string>>& frames() const { return frames_; }
  /// A restarted run goes on with the frames of the checkpoint (the .pvd is rewritten at the next).
  void set_frames(std::vector<std::pair<double, std::string>> frames) {
    frames_ = std::move(frames);
  }

 private:
  std::string dir_, name_;
  std::vector<std::pair<double, std::string>> frames_;
};

/// Spheres as VTK vertices with point data: radius, velocity, angular_velocity, id (the body id
/// of every component sphere), component (its index in the template).
void write_particles_vtu(const std::string& path, const Simulation& sim);
/// Bonds as VTK line cells between the centres of their spheres, every bond formed so far, with
/// cell data: intact (1) or broken (0), end (0 intact, 1 tension, 2 shear, 3 separation),
/// normal_stress (Pa, the tensile stress of the criterion at the last step, 0 once broken).
void write_bonds_vtu(const std::string& path, const Simulation& sim);
/// Bodies as VTK vertices at their centres of mass with point data: id, template (index), scale,
/// mass, velocity, angular_velocity, orientation (quaternion w, x, y, z, body -> world) and the
/// body's principal axes axis_1..axis_3 (world frame, for glyphs).
void write_bodies_vtu(const std::string& path, const Simulation& sim);
/// The surfaces of one geometry (analytic walls tessellated) with its force as field data.
void write_geometry_vtu(const std::string& path, const Simulation& sim, int geometry);

}  // namespace clod
