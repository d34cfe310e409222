#include "model/mass_properties.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "model/scenario.hpp"

namespace clod {

UnionMoments union_moments(const std::vector<SphereSpec>& spheres, int n) {
  UnionMoments out;
  if (spheres.empty() || n < 2) {
    return out;
  }
  // Moments are taken about the mean of the centres (less cancellation), then moved.
  Vec3 p0;
  for (const SphereSpec& s : spheres) {
    p0 += s.center;
  }
  p0 = p0 / static_cast<double>(spheres.size());
  double y_lo = 1e300, y_hi = -1e300, z_lo = 1e300, z_hi = -1e300;
  for (const SphereSpec& s : spheres) {
    y_lo = std::min(y_lo, s.center.y - p0.y - s.radius);
    y_hi = std::max(y_hi, s.center.y - p0.y + s.radius);
    z_lo = std::min(z_lo, s.center.z - p0.z - s.radius);
    z_hi = std::max(z_hi, s.center.z - p0.z + s.radius);
  }
  const double hy = (y_hi - y_lo) / n, hz = (z_hi - z_lo) / n;
  std::vector<std::pair<double, double>> iv;
  iv.reserve(spheres.size());
  // Accumulated moments: 1, x, y, z, xx, yy, zz, xy, xz, yz (each row summed apart, then added).
  double total[10] = {};
  for (int a = 0; a < n; ++a) {
    const double y = y_lo + (a + 0.5) * hy;
    double row[10] = {};
    for (int b = 0; b < n; ++b) {
      const double z = z_lo + (b + 0.5) * hz;
      iv.clear();
      for (const SphereSpec& s : spheres) {
        const double dy = y - (s.center.y - p0.y), dz = z - (s.center.z - p0.z);
        const double h2 = s.radius * s.radius - dy * dy - dz * dz;
        if (h2 <= 0.0) {
          continue;
        }
        const double h = std::sqrt(h2), cx = s.center.x - p0.x;
        iv.emplace_back(cx - h, cx + h);
      }
      if (iv.empty()) {
        continue;
      }
      std::sort(iv.begin(), iv.end());
      double m0 = 0.0, m1 = 0.0, m2 = 0.0;
      double lo = iv[0].first, hi = iv[0].second;
      auto add = [&](double l, double u) {
        m0 += u - l;
        m1 += 0.5 * (u * u - l * l);
        m2 += (u * u * u - l * l * l) / 3.0;
      };
      for (std::size_t k = 1; k < iv.size(); ++k) {
        if (iv[k].first > hi) {
          add(lo, hi);
          lo = iv[k].first;
          hi = iv[k].second;
        } else {
          hi = std::max(hi, iv[k].second);
        }
      }
      add(lo, hi);
      row[0] += m0;
      row[1] += m1;
      row[2] += y * m0;
      row[3] += z * m0;
      row[4] += m2;
      row[5] += y * y * m0;
      row[6] += z * z * m0;
      row[7] += y * m1;
      row[8] += z * m1;
      row[9] += y * z * m0;
    }
    for (int k = 0; k < 10; ++k) {
      total[k] += row[k];
    }
  }
  const double w = hy * hz;
  for (double& t : total) {
    t *= w;
  }
  const double v = total[0];
  out.volume = v;
  const Vec3 c{total[1] / v, total[2] / v, total[3] / v};
  out.center = p0 + c;
  // Central second moments, then the inertia tensor I = int (r^2 1 - r r^T).
  const double cxx = total[4] - v * c.x * c.x, cyy = total[5] - v * c.y * c.y,
               czz = total[6] - v * c.z * c.z;
  const double cxy = total[7] - v * c.x * c.y, cxz = total[8] - v * c.x * c.z,
               cyz = total[9] - v * c.y * c.z;
  out.inertia = {cyy + czz, cxx + czz, cxx + cyy, -cxy, -cxz, -cyz};
  return out;
}

SymmetricEigen symmetric_eigen(const std::array<double, 6>& m) {
  // a[i][j] symmetric, v accumulates the rotations (columns are eigenvectors).
  double a[3][3] = {{m[0], m[3], m[4]}, {m[3], m[1], m[5]}, {m[4], m[5], m[2]}};
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = std::fabs(a[0][1]) + std::fabs(a[0][2]) + std::fabs(a[1][2]);
    const double diag = std::fabs(a[0][0]) + std::fabs(a[1][1]) + std::fabs(a[2][2]);
    if (off <= 1e-300 || off <= 1e-17 * diag) {
      break;
    }
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) {
          continue;
        }
        // Rotation that zeroes a[p][q] (Golub & Van Loan, "Matrix Computations", 8.5.2).
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int i, int j) { return a[i][i] < a[j][j]; });
  SymmetricEigen e;
  double vals[3];
  for (int k = 0; k < 3; ++k) {
    const int c = order[k];
    vals[k] = a[c][c];
    Vec3 col{v[0][c], v[1][c], v[2][c]};
    // Sign: the component of largest magnitude positive (a fixed, documented choice).
    const double big = std::fabs(col.x) >= std::fabs(col.y) && std::fabs(col.x) >= std::fabs(col.z)
                           ? col.x
                           : (std::fabs(col.y) >= std::fabs(col.z) ? col.y : col.z);
    if (big < 0) {
      col = -col;
    }
    e.vectors[static_cast<std::size_t>(k)] = normalized(col);
  }
  e.vectors[2] = cross(e.vectors[0], e.vectors[1]);  // right-handed
  e.values = {vals[0], vals[1], vals[2]};
  return e;
}

Quat quat_from_columns(const Vec3& c0, const Vec3& c1, const Vec3& c2) {
  // R = [c0 c1 c2]; Shepperd's method picks the largest of w, x, y, z to divide by.
  const double r00 = c0.x, r10 = c0.y, r20 = c0.z;
  const double r01 = c1.x, r11 = c1.y, r21 = c1.z;
  const double r02 = c2.x, r12 = c2.y, r22 = c2.z;
  const double tr = r00 + r11 + r22;
  Quat q;
  if (tr >= r00 && tr >= r11 && tr >= r22) {
    const double s = 2.0 * std::sqrt(1.0 + tr);
    q = {0.25 * s, (r21 - r12) / s, (r02 - r20) / s, (r10 - r01) / s};
  } else if (r00 >= r11 && r00 >= r22) {
    const double s = 2.0 * std::sqrt(1.0 + r00 - r11 - r22);
    q = {(r21 - r12) / s, 0.25 * s, (r01 + r10) / s, (r02 + r20) / s};
  } else if (r11 >= r22) {
    const double s = 2.0 * std::sqrt(1.0 + r11 - r00 - r22);
    q = {(r02 - r20) / s, (r01 + r10) / s, 0.25 * s, (r12 + r21) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + r22 - r00 - r11);
    q = {(r10 - r01) / s, (r02 + r20) / s, (r12 + r21) / s, 0.25 * s};
  }
  if (q.w < 0) {
    q = {-q.w, -q.x, -q.y, -q.z};
  }
  return normalized(q);
}

TemplateMass template_mass(const std::vector<SphereSpec>& spheres, int n) {
  TemplateMass t;
  if (spheres.empty()) {
    return t;
  }
  if (spheres.size() == 1) {
    // One sphere: exact.
    const double r = spheres[0].radius;
    t.volume = 4.0 / 3.0 * M_PI * r * r * r;
    t.shift = spheres[0].center;
    const double i = 0.4 * t.volume * r * r;
    t.principal = {i, i, i};
    t.bounding_radius = r;
    t.centers = {Vec3{}};
    return t;
  }
  const UnionMoments fine = union_moments(spheres, n);
  const UnionMoments coarse = union_moments(spheres, std::max(2, n / 2));
  t.volume = fine.volume;
  t.shift = fine.center;
  const auto& m = fine.inertia;
  const double scale = std::max({std::fabs(m[0]), std::fabs(m[1]), std::fabs(m[2])});
  const double off = std::max({std::fabs(m[3]), std::fabs(m[4]), std::fabs(m[5])});
  Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  if (off <= 1e-9 * scale) {
    t.principal = {m[0], m[1], m[2]};
    t.rotation = Quat{};
  } else {
    const SymmetricEigen e = symmetric_eigen(m);
    t.principal = e.values;
    for (int k = 0; k < 3; ++k) {
      axes[k] = e.vectors[static_cast<std::size_t>(k)];
    }
    t.rotation = quat_from_columns(axes[0], axes[1], axes[2]);
  }
  const SymmetricEigen ec = symmetric_eigen(coarse.inertia);
  const SymmetricEigen ef = symmetric_eigen(fine.inertia);
  double err = std::fabs(fine.volume - coarse.volume) / fine.volume;
  const double vc[3] = {ec.values.x, ec.values.y, ec.values.z};
  const double vf[3] = {ef.values.x, ef.values.y, ef.values.z};
  for (int k = 0; k < 3; ++k) {
    err = std::max(err, std::fabs(vf[k] - vc[k]) / std::fabs(vf[k]));
  }
  t.relative_error = 10.0 * err;  // a safety factor over the change from n/2 to n
  for (const SphereSpec& s : spheres) {
    const Vec3 d = s.center - t.shift;
    const Vec3 local{dot(d, axes[0]), dot(d, axes[1]), dot(d, axes[2])};
    t.centers.push_back(local);
    t.bounding_radius = std::max(t.bounding_radius, norm(local) + s.radius);
  }
  return t;
}

}  // namespace clod
