#pragma once
// Triangulates the face of an opener disk: the plane region between the hub circle and a rim
// polygon that is a function of the angle (a "radial graph", teeth cut inwards). The region is cut
// by concentric circles ("levels"): full circles below the deepest tooth root, partial ones
// (truncated by the rim) above it. Between two levels lie bands, and where the rim dips below a
// level the band falls apart into pockets between the rim vertices both levels share. A band
// between full circles is zipped; a pocket is zipped if that gives only counter-clockwise
// triangles, else ear-clipped. Required levels (the bevel crease) are exact, so no triangle
// straddles them and a height that is linear in r on each side is exact at every vertex.
#include <array>
#include <cstdint>
#include <vector>

namespace clod::opener {

struct AnnulusVertex {
  double theta = 0.0;       ///< rad, angle from +u towards +v
  double r = 0.0;           ///< m
  double u = 0.0, v = 0.0;  ///< m, r cos(theta), r sin(theta)
};

struct AnnulusInput {
  /// m and rad: the rim polygon, counter-clockwise, theta non-decreasing from rim[0] and less than
  /// rim[0].theta + 2 pi (equal angles make a radial edge). Edges are straight in the plane.
  std::vector<std::array<double, 2>> rim;  // {theta, r}
  double hub_radius = 0.025;               ///< m
  std::vector<double> required_levels;     ///< m, radii that must be mesh lines (bevel crease)
  double rim_size = 0.001;                 ///< m, element size at the rim
  double face_size = 0.010;                ///< m, element size far from the rim
  double grading = 0.5;       ///< growth of the element size per unit of depth below the roots
  int min_hub_stations = 96;  ///< the hub circle gets at least this many vertices
};

struct AnnulusMesh {
  std::vector<AnnulusVertex> vertices;
  std::vector<std::array<std::int32_t, 3>> triangles;  ///< counter-clockwise in (u, v)
  std::vector<std::int32_t> rim_loop;  ///< rim vertices counter-clockwise (input + crossings)
  std::vector<std::int32_t> hub_loop;  ///< hub circle vertices counter-clockwise
  std::vector<double> levels;          ///< m, the circle radii used, ascending, hub first
  int zipped_pockets = 0, ear_clipped_pockets = 0;
};

/// Throws std::invalid_argument for input that breaks the contract above (the caller validates
/// user input first) and std::logic_error if a band cannot be triangulated (a bug).
AnnulusMesh mesh_annulus(const AnnulusInput& input);

}  // namespace clod::opener
