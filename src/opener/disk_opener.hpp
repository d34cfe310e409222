#pragma once
// The bionic disk furrow opener as a closed triangle mesh (STUDY.md sections 1-2).
//
// Frame, metres: disk centre at the origin, rotation axis +y, flat faces at y = -t/2 and +t/2.
// A point at angle theta and radius r of the face lies at x = r sin(theta), z = r cos(theta), so
// theta grows in the sense of a positive rotation about +y (the rolling sense for travel along
// +x with the soil below). Single bevel: the +y face is chamfered from r = R - w to the rim, where
// the thickness is the edge thickness; the -y face stays flat.
//
// The rim carries the profile magnified M times: profile x (um) maps to the angle
// theta = (x - x0) / L * (2 pi / N) and profile y to the radius r = R - (y_max - y) M 1e-6, so the
// highest point of every copy lies on the nominal circle and, where the profile has a horizontal
// tangent there, the rim is tangent to the circle; teeth are cut inwards. N copies go round
// the rim; by default N = round(pi D / (L M 1e-6)), the copies then stretched in angle by
// pi D / (N L M 1e-6) (reported) so that they close the circle. Segments of the profile are
// subdivided in (theta, r) so that rim edges stay below the resolution; the faces are meshed
// by mesh_annulus (annulus_mesher.hpp) with the bevel crease as a required mesh line.
#include <array>
#include <string>
#include <vector>

#include "geometry/trimesh.hpp"
#include "opener/profile.hpp"

namespace clod::opener {

struct DiskParams {
  double diameter = 0.3556;        ///< m, nominal outer diameter (14 in); tooth crests lie on it
  double thickness = 0.004;        ///< m
  double bevel_width = 0.010;      ///< m, radial width of the chamfer on the +y face (0: none)
  double edge_thickness = 0.0005;  ///< m, thickness left at the rim by the chamfer
  double hub_diameter = 0.050;     ///< m, diameter of the hub hole
  double magnification = 1000.0;   ///< profile length at jaw scale -> rim length
  int repeats = 0;                 ///< copies round the rim; 0: from the scaled profile length
  double resolution = 0.001;       ///< m, longest rim edge along the circumference
  double face_size = 0.010;        ///< m, element size of the faces away from the rim
  double min_ligament = 0.002;     ///< m, least steel between the deepest root and the hub hole
  bool mirror = false;             ///< run the profile the other way round the rim
};

struct DiskOpener {
  TriMesh mesh;                            ///< m, closed, outward normals
  std::vector<std::array<double, 2>> rim;  ///< rad and m: (theta, r) of the rim polygon
  std::vector<double> levels;              ///< m, circle radii of the face mesh
  int repeats = 0;
  double stretch = 1.0;         ///< angular stretch of each copy (1: exactly M times)
  double tooth_depth = 0.0;     ///< m, nominal radius minus the deepest rim radius
  double copy_length = 0.0;     ///< m, arc length of one copy on the nominal circle
  double crease_radius = 0.0;   ///< m, where the chamfer starts (= outer radius without bevel)
  double max_rim_radius = 0.0;  ///< m
  double min_rim_radius = 0.0;  ///< m
  int zipped_pockets = 0, ear_clipped_pockets = 0;
  std::string profile_name;
};

/// Checks the parameters (and that the profile fits the disk); throws InputError naming the
/// command-line option, e.g. "--magnification".
void validate_disk(const Profile& profile, const DiskParams& params);

/// Builds the opener. Validates first; throws InputError for bad input.
DiskOpener build_disk_opener(const Profile& profile, const DiskParams& params);

/// Closed-form volume of the plain (toothless) disk, m^3: the annulus pi (R^2 - r_h^2) t less the
/// chamfer's ring, 2 pi (t - t_e) w (r_c / 2 + w / 3) with r_c = R - w (integral of
/// 2 pi r (t - t_e) (r - r_c) / w over r_c..R).
double plain_disk_volume(const DiskParams& params);

/// Deepest magnification the profile allows before the teeth reach the ligament above the hub.
double max_magnification(const Profile& profile, const DiskParams& params);

}  // namespace clod::opener
