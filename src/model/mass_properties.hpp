#pragma once
// Mass properties of a multi-sphere template: volume, centre of mass and inertia tensor of the
// union of its spheres (overlaps counted once), then its principal frame (MODELS.md section 5).
//
// Method (deterministic, no random numbers): lines parallel to x through the centres of an
// n x n grid over the union's bounding rectangle in (y, z). On each line the union is a set of
// x intervals, found exactly (each sphere gives [cx - h, cx + h], h = sqrt(r^2 - rho^2)) and
// merged; the x moments (1, x, x^2) of the intervals are exact. The (y, z) integral is the
// midpoint rule. The integrand is continuous (with a square-root edge at the rims), so the error
// falls as about n^-1.5; the estimate `relative_error` is 10 x the largest change of the volume and
// the principal moments between n/2 and n (the errors measured against closed forms and fine voxel
// references in tests/unit/model are below it). n = 1024 gives relative errors of a few 1e-6 for
// the study's templates, far below the 0.5 % that MODELS.md asks for.
#include <array>
#include <vector>

#include "core/quat.hpp"
#include "core/vec3.hpp"

namespace clod {

struct SphereSpec;

/// Volume moments of a union of spheres per unit density, about the centre of mass.
struct UnionMoments {
  double volume = 0.0;              ///< m^3
  Vec3 center;                      ///< m, centre of mass in the input frame
  std::array<double, 6> inertia{};  ///< m^5: Ixx, Iyy, Izz, Ixy, Ixz, Iyz about the centre
};

/// The union's moments with an n x n line grid (n >= 2).
UnionMoments union_moments(const std::vector<SphereSpec>& spheres, int n);

/// A template in its principal frame.
struct TemplateMass {
  double volume = 0.0;           ///< m^3 (scale 1)
  Vec3 shift;                    ///< m, centre of mass in the template's input frame
  Quat rotation;                 ///< principal frame -> input frame
  Vec3 principal;                ///< m^5, principal moments per unit density (ascending)
  double relative_error = 0.0;   ///< estimate, see above
  double bounding_radius = 0.0;  ///< m, largest |centre| + r in the principal frame
  std::vector<Vec3> centers;     ///< m, sphere centres in the principal frame
};

/// Moments, principal axes (ascending moments; identity when the tensor is already diagonal, so
/// that a symmetric template is not turned about), and the spheres moved into that frame.
TemplateMass template_mass(const std::vector<SphereSpec>& spheres, int n = 1024);

/// Eigen-decomposition of a symmetric 3x3 matrix (cyclic Jacobi). Columns of `vectors` are the
/// unit eigenvectors, in ascending order of `values`, right-handed.
struct SymmetricEigen {
  Vec3 values;
  std::array<Vec3, 3> vectors;
};
SymmetricEigen symmetric_eigen(const std::array<double, 6>& m);

/// The unit quaternion of a rotation matrix given by its columns (a right-handed orthonormal
/// basis).
Quat quat_from_columns(const Vec3& c0, const Vec3& c1, const Vec3& c2);

}  // namespace clod
