// Mass properties of sphere unions against closed forms (one sphere, the lens union of two) and
// against a fine voxel reference (the study's 3-sphere template), MODELS.md section 5.
#include <gtest/gtest.h>

#include <cmath>

#include "model/mass_properties.hpp"
#include "model/scenario.hpp"

namespace clod {
namespace {

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

TEST(MassProperties, OneSphereIsExact) {
  const TemplateMass m = template_mass({{Vec3{1, 2, 3}, 0.5}});
  const double v = 4.0 / 3.0 * M_PI * 0.125;
  EXPECT_DOUBLE_EQ(m.volume, v);
  EXPECT_DOUBLE_EQ(m.principal.x, 0.4 * v * 0.25);
  EXPECT_EQ(m.shift, (Vec3{1, 2, 3}));
}

TEST(MassProperties, LineIntegrationOfOneSphereConverges) {
  // The integrator itself (not the closed-form shortcut) on one sphere.
  const UnionMoments u = union_moments({{Vec3{0.1, 0, 0}, 1.0}}, 1024);
  const double v = 4.0 / 3.0 * M_PI;
  EXPECT_LT(rel(u.volume, v), 1e-5);
  EXPECT_LT(rel(u.inertia[0], 0.4 * v), 1e-5);
  EXPECT_NEAR(u.center.x, 0.1, 1e-9);
  EXPECT_NEAR(u.inertia[3], 0.0, 1e-12);
}

// The paper's 2-sphere template: radius 2 mm at (+-0.5, 0, 0) mm. Closed form: the union is two
// spheres minus the lens (height h = 2r - d) counted twice; its inertia from the spherical caps.
TEST(MassProperties, TwoSphereTemplateMatchesLensUnion) {
  const double r = 2.0e-3, d = 1.0e-3;
  const TemplateMass m = template_mass({{Vec3{0.5 * d, 0, 0}, r}, {Vec3{-0.5 * d, 0, 0}, r}});
  // Union = two half-space-cut spheres: each sphere minus the cap beyond the mid-plane x = 0.
  // Cap of a sphere of radius r cut at distance a = d/2 from its centre, height h = r - a:
  const double a = 0.5 * d, h = r - a;
  const double v_sphere = 4.0 / 3.0 * M_PI * r * r * r;
  const double v_cap = M_PI * h * h * (3.0 * r - h) / 3.0;
  const double v_lens = M_PI * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0;
  const double volume = 2.0 * v_sphere - v_lens;
  EXPECT_NEAR(2.0 * v_cap, v_lens, 1e-15);
  // Each half: the sphere minus its cap, centred at +-a. Moments per half (about the sphere's
  // centre, x along the axis): int x^2 and int rho^2 over the cap, by slices x in [a, r].
  //   cap: A(x) = pi (r^2 - x^2);  int x^2 A dx,  int (rho^2/2) A dx = int pi (r^2-x^2)^2/2 dx.
  auto cap_xx = [&](double x) {
    return M_PI * (r * r * x * x * x / 3.0 - x * x * x * x * x / 5.0);
  };
  auto cap_rr = [&](double x) {  // int pi (r^2 - x^2)^2 / 2 dx: the sum of the two transverse
    return 0.5 * M_PI *
           (r * r * r * r * x - 2.0 * r * r * x * x * x / 3.0 + x * x * x * x * x / 5.0);
  };
  const double sxx_sphere = v_sphere * r * r / 5.0;  // int x^2 over a sphere
  const double syy_sphere = sxx_sphere;
  const double sxx_cap = cap_xx(r) - cap_xx(a);
  const double v_cap_check = M_PI * (r * r * (r - a) - (r * r * r - a * a * a) / 3.0);
  EXPECT_NEAR(v_cap_check, v_cap, 1e-15);
  const double cap_x1 =
      M_PI * (r * r * (r * r - a * a) / 2.0 - (r * r * r * r - a * a * a * a) / 4.0);
  const double syy_cap = 0.5 * (cap_rr(r) - cap_rr(a));  // one transverse axis
  // A half (sphere minus cap), about its sphere centre:
  const double v_half = v_sphere - v_cap;
  const double x1_half = -cap_x1;  // first moment along +x (the cap is on the +x side)
  const double sxx_half = sxx_sphere - sxx_cap;
  const double syy_half = syy_sphere - syy_cap;
  // Move the halves to the union's centre (x = 0): the half centred at -a has its cap towards +x.
  const double sxx_union = 2.0 * (sxx_half + 2.0 * (-a) * x1_half + a * a * v_half);
  const double syy_union = 2.0 * syy_half;
  const double ixx = 2.0 * syy_union;        // Iyy + Izz parts: y^2 + z^2
  const double iyy = syy_union + sxx_union;  // z^2 + x^2
  EXPECT_LT(rel(m.volume, volume), 5e-3);
  EXPECT_LT(rel(m.principal.x, ixx), 5e-3);
  EXPECT_LT(rel(m.principal.y, iyy), 5e-3);
  EXPECT_LT(rel(m.principal.z, iyy), 5e-3);
  // The actual errors are far below the requirement; print them.
  std::printf(
      "2-sphere: volume %.6e (closed form %.6e, rel. error %.2e), Ixx %.2e, Iyy %.2e, "
      "estimate %.2e\n",
      m.volume, volume, rel(m.volume, volume), rel(m.principal.x, ixx), rel(m.principal.y, iyy),
      m.relative_error);
  EXPECT_LT(rel(m.volume, volume), 1e-4);
  EXPECT_LT(m.relative_error, 5e-3);
  EXPECT_NEAR(m.shift.x, 0.0, 1e-12);
  EXPECT_EQ(m.rotation, Quat{});  // already principal: not turned
}

// The study's 3-sphere template against a voxel reference (midpoint voxels, 400^3 over the box).
TEST(MassProperties, ThreeSphereTemplateMatchesVoxelReference) {
  const std::vector<SphereSpec> s = {{Vec3{0, 0, 0}, 2.0e-3},
                                     {Vec3{-0.71e-3, 0.41e-3, 0}, 2.0e-3},
                                     {Vec3{-0.71e-3, -0.41e-3, 0}, 2.0e-3}};
  const TemplateMass m = template_mass(s);
  const int n = 400;
  const double x0 = -2.71e-3, x1 = 2.0e-3, y0 = -2.41e-3, y1 = 2.41e-3, z0 = -2.0e-3, z1 = 2.0e-3;
  const double hx = (x1 - x0) / n, hy = (y1 - y0) / n, hz = (z1 - z0) / n;
  double v = 0, mx = 0, my = 0, mz = 0, xx = 0, yy = 0, zz = 0, xy = 0;
  for (int i = 0; i < n; ++i) {
    const double x = x0 + (i + 0.5) * hx;
    for (int j = 0; j < n; ++j) {
      const double y = y0 + (j + 0.5) * hy;
      for (int k = 0; k < n; ++k) {
        const double z = z0 + (k + 0.5) * hz;
        bool in = false;
        for (const SphereSpec& sp : s) {
          const Vec3 d = Vec3{x, y, z} - sp.center;
          if (norm2(d) < sp.radius * sp.radius) {
            in = true;
            break;
          }
        }
        if (!in) continue;
        v += 1;
        mx += x;
        my += y;
        mz += z;
        xx += x * x;
        yy += y * y;
        zz += z * z;
        xy += x * y;
      }
    }
  }
  const double dv = hx * hy * hz;
  const double vol = v * dv;
  const Vec3 c{mx / v, my / v, mz / v};
  const double cxx = xx * dv - vol * c.x * c.x, cyy = yy * dv - vol * c.y * c.y,
               czz = zz * dv - vol * c.z * c.z;
  const double ixx = cyy + czz, iyy = cxx + czz, izz = cxx + cyy;
  std::printf(
      "3-sphere: volume %.6e (voxels %.6e, rel. %.2e); I %.4e %.4e %.4e (voxels %.4e %.4e "
      "%.4e); shift x %.6e (voxels %.6e); estimate %.2e\n",
      m.volume, vol, rel(m.volume, vol), m.principal.x, m.principal.y, m.principal.z, ixx, iyy, izz,
      m.shift.x, c.x, m.relative_error);
  EXPECT_LT(rel(m.volume, vol), 5e-3);
  EXPECT_LT(rel(m.principal.x, ixx), 5e-3);
  EXPECT_LT(rel(m.principal.y, iyy), 5e-3);
  EXPECT_LT(rel(m.principal.z, izz), 5e-3);
  EXPECT_NEAR(m.shift.x, c.x, 5e-3 * 2.0e-3);
  EXPECT_LT(m.relative_error, 5e-3);
}

// A template given off its principal axes is turned into them: the inertia of the spheres in the
// principal frame is diagonal with the principal moments, and rotating back gives the input.
TEST(MassProperties, TiltedTemplateIsMovedToItsPrincipalFrame) {
  const double c = std::sqrt(0.5);
  const std::vector<SphereSpec> s = {{Vec3{1.0 + c, 2.0 + c, 3.0}, 1.0},
                                     {Vec3{1.0 - c, 2.0 - c, 3.0}, 1.0},
                                     {Vec3{1.0, 2.0, 3.5}, 0.6}};
  const TemplateMass m = template_mass(s);
  ASSERT_EQ(m.centers.size(), 3u);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vec3 back = rotate(m.rotation, m.centers[k]) + m.shift;
    EXPECT_NEAR(norm(back - s[k].center), 0.0, 1e-12);
  }
  std::vector<SphereSpec> moved = s;
  for (std::size_t k = 0; k < s.size(); ++k) moved[k].center = m.centers[k];
  const UnionMoments u = union_moments(moved, 512);
  EXPECT_NEAR(norm(u.center), 0.0, 1e-4);
  const double scale = u.inertia[0] + u.inertia[1] + u.inertia[2];
  for (int k = 3; k < 6; ++k)
    EXPECT_LT(std::fabs(u.inertia[static_cast<std::size_t>(k)]), 1e-4 * scale);
  EXPECT_LE(m.principal.x, m.principal.y);
  EXPECT_LE(m.principal.y, m.principal.z);
}

TEST(MassProperties, EigenOfKnownMatrix) {
  // diag(1, 2, 3) turned by 30 degrees about z.
  const double a = M_PI / 6, c = std::cos(a), s = std::sin(a);
  const double xx = c * c * 1 + s * s * 2, yy = s * s * 1 + c * c * 2, xy = c * s * (1 - 2);
  const SymmetricEigen e = symmetric_eigen({xx, yy, 3.0, xy, 0.0, 0.0});
  EXPECT_NEAR(e.values.x, 1.0, 1e-14);
  EXPECT_NEAR(e.values.y, 2.0, 1e-14);
  EXPECT_NEAR(e.values.z, 3.0, 1e-14);
  EXPECT_NEAR(std::fabs(dot(e.vectors[0], Vec3{c, s, 0})), 1.0, 1e-14);
  const Quat q = quat_from_columns(e.vectors[0], e.vectors[1], e.vectors[2]);
  for (int k = 0; k < 3; ++k) {
    const Vec3 ek{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
    EXPECT_NEAR(norm(rotate(q, ek) - e.vectors[static_cast<std::size_t>(k)]), 0.0, 1e-14);
  }
}

}  // namespace
}  // namespace clod
