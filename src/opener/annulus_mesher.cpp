#include "opener/annulus_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "opener/polygon2d.hpp"

namespace clod::opener {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// One side of a band: vertex ids in order of increasing angle, with their unwrapped angles.
struct Chain {
  std::vector<std::int32_t> ids;
  std::vector<double> theta;
  void push(std::int32_t id, double t) {
    ids.push_back(id);
    theta.push_back(t);
  }
};

struct Level {
  double c = 0.0;                     ///< m, radius
  int n = 0;                          ///< stations on the full circle
  double offset = 0.0;                ///< rad, angle of station 0
  bool full = false;                  ///< lies below every rim vertex
  std::vector<std::int32_t> station;  ///< vertex id of station m, -1 until used
};

class Mesher {
 public:
  explicit Mesher(const AnnulusInput& in) : in_(in) {}

  AnnulusMesh run() {
    check_input();
    choose_levels();
    insert_crossings();
    for (std::size_t k = 0; k + 1 <= levels_.size(); ++k) {
      mesh_band(k);
    }
    Level& hub = levels_.front();
    for (int m = 0; m < hub.n; ++m) {
      out_.hub_loop.push_back(station(hub, m));
    }
    for (const Level& l : levels_) {
      out_.levels.push_back(l.c);
    }
    return std::move(out_);
  }

 private:
  /// Element size at radius r: the rim size through the whole tooth zone (the teeth are rim on
  /// every side), growing linearly below the deepest root up to the face size.
  double size_at(double r) const {
    return std::min(in_.face_size, in_.rim_size + in_.grading * std::max(0.0, r_min_ - r));
  }

  void check_input() {
    const auto& rim = in_.rim;
    if (rim.size() < 3) {
      throw std::invalid_argument("mesh_annulus: the rim needs 3 vertices");
    }
    if (!(in_.rim_size > 0.0 && in_.face_size >= in_.rim_size && in_.grading >= 0.0)) {
      throw std::invalid_argument("mesh_annulus: sizes must satisfy 0 < rim_size <= face_size");
    }
    r_min_ = r_max_ = rim.front()[1];
    for (std::size_t i = 0; i < rim.size(); ++i) {
      r_min_ = std::min(r_min_, rim[i][1]);
      r_max_ = std::max(r_max_, rim[i][1]);
      if (i > 0 && rim[i][0] < rim[i - 1][0]) {
        throw std::invalid_argument("mesh_annulus: rim angles must not decrease");
      }
    }
    if (rim.back()[0] > rim.front()[0] + kTwoPi) {
      throw std::invalid_argument("mesh_annulus: the rim spans more than one turn");
    }
    // A rim vertex up to `snap` above a level counts as on it. A chord of angle d at radius r
    // sags r (1 - cos(d / 2)) below its ends; with snap at least four sags, a chord from a vertex
    // on a level to one above it never dips below the level (its radius grows from the start),
    // so stations of the level placed between two such vertices lie inside the rim.
    double sag = 0.0;
    for (std::size_t i = 0; i < rim.size(); ++i) {
      const double d = (i + 1 < rim.size() ? rim[i + 1][0] : rim[0][0] + kTwoPi) - rim[i][0];
      sag = std::max(sag,
                     std::max(rim[i][1], rim[(i + 1) % rim.size()][1]) * (1.0 - std::cos(0.5 * d)));
    }
    snap_ = std::max(1e-3 * in_.rim_size, 4.0 * sag);
    tiny_ = 1e-12 * r_max_;
    if (!(in_.hub_radius > 0.0 && in_.hub_radius < r_min_ - snap_)) {
      throw std::invalid_argument("mesh_annulus: the hub must lie inside the deepest rim point");
    }
  }

  void choose_levels() {
    std::vector<double> required;
    if (r_max_ - r_min_ > snap_) {
      required.push_back(r_min_);
    }
    for (double c : in_.required_levels) {
      if (c > in_.hub_radius + snap_ && c < r_max_ - snap_) {
        required.push_back(c);
      }
    }
    std::sort(required.begin(), required.end());
    required.erase(std::unique(required.begin(), required.end(),
                               [this](double a, double b) { return b - a <= snap_; }),
                   required.end());
    // Generic circles inwards from the rim, their spacing the local element size.
    std::vector<double> radii = required;
    for (double c = r_max_ - size_at(r_max_); c > in_.hub_radius + 0.5 * size_at(c);
         c -= size_at(c)) {
      const bool near_required = std::any_of(required.begin(), required.end(), [&](double q) {
        return std::fabs(q - c) < 0.4 * size_at(c);
      });
      if (!near_required) {
        radii.push_back(c);
      }
    }
    std::sort(radii.begin(), radii.end());
    levels_.push_back(make_level(in_.hub_radius, 0, true));
    for (double c : radii) {
      levels_.push_back(make_level(c, static_cast<int>(levels_.size()), c < r_min_ - snap_));
    }
  }

  Level make_level(double c, int k, bool full) const {
    Level l;
    l.c = c;
    l.n = std::max(8, static_cast<int>(std::ceil(kTwoPi * c / size_at(c))));
    if (k == 0) {
      l.n = std::max(l.n, in_.min_hub_stations);
    }
    l.offset = (k % 2) ? 0.5 * kTwoPi / l.n : 0.0;  // stagger neighbours for better triangles
    l.full = full;
    l.station.assign(static_cast<std::size_t>(l.n), -1);
    return l;
  }

  std::int32_t add_vertex(double theta, double r, double u, double v) {
    out_.vertices.push_back({theta, r, u, v});
    return static_cast<std::int32_t>(out_.vertices.size() - 1);
  }

  std::int32_t station(Level& l, int m) {
    m = ((m % l.n) + l.n) % l.n;
    auto& id = l.station[static_cast<std::size_t>(m)];
    if (id < 0) {
      const double phi = l.offset + kTwoPi * m / l.n;
      id = add_vertex(phi, l.c, l.c * std::cos(phi), l.c * std::sin(phi));
    }
    return id;
  }

  /// Splits each rim edge where it crosses a level, at the point of the straight edge on the
  /// circle.
  void insert_crossings() {
    const auto& rim = in_.rim;
    const std::size_t n = rim.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double ta = rim[i][0], ra = rim[i][1];
      const double tb = (i + 1 < n) ? rim[i + 1][0] : rim[0][0] + kTwoPi;
      const double rb = rim[(i + 1) % n][1];
      const double ua = ra * std::cos(ta), va = ra * std::sin(ta);
      const double ub = rb * std::cos(tb), vb = rb * std::sin(tb);
      push_rim(ta, ra, ua, va);
      std::vector<double> cs;
      for (std::size_t k = 1; k < levels_.size(); ++k) {
        const double c = levels_[k].c;
        if (c > std::min(ra, rb) + tiny_ && c < std::max(ra, rb) - snap_) {
          cs.push_back(c);
        }
      }
      if (rb < ra) {
        std::reverse(cs.begin(), cs.end());  // in order along the edge
      } else {
        std::sort(cs.begin(), cs.end());
      }
      const double du = ub - ua, dv = vb - va;
      const double a = du * du + dv * dv, b = ua * du + va * dv;
      for (double c : cs) {
        // |A + t D|^2 = c^2: the larger root going outwards, the smaller going inwards.
        const double cc = ua * ua + va * va - c * c;
        const double sq = std::sqrt(std::max(0.0, b * b - a * cc));
        const double t = std::clamp(rb > ra ? (-b + sq) / a : (-b - sq) / a, 0.0, 1.0);
        double u = ua + t * du, v = va + t * dv;
        const double s = c / std::hypot(u, v);
        u *= s, v *= s;
        const double th = std::clamp(ta + std::remainder(std::atan2(v, u) - ta, kTwoPi), ta, tb);
        push_rim(th, c, u, v);
      }
    }
    for (std::size_t j = 0; j < rim_r_.size(); ++j) {
      out_.rim_loop.push_back(static_cast<std::int32_t>(j));
    }
  }

  void push_rim(double theta, double r, double u, double v) {
    add_vertex(theta, r, u, v);
    rim_theta_.push_back(theta);
    rim_r_.push_back(r);
  }

  std::size_t rim_count() const { return rim_r_.size(); }
  /// Angle of rim index j, unwrapped: indices past the end are the next turn.
  double rim_theta(std::size_t j) const {
    const std::size_t n = rim_count();
    const std::size_t turn = j / n;  // whole turns (integer division)
    return rim_theta_[j % n] + kTwoPi * static_cast<double>(turn);
  }
  bool on_or_below(std::size_t j, const Level& l) const {
    return rim_r_[j % rim_count()] <= l.c + snap_;
  }

  /// Stations of level l strictly between angles a and b, kept a third of a spacing away.
  void stations_between(Level& l, double a, double b, Chain& chain) {
    const double h = kTwoPi / l.n;
    const auto m_lo = static_cast<long long>(std::ceil((a + 0.3 * h - l.offset) / h));
    const auto m_hi = static_cast<long long>(std::floor((b - 0.3 * h - l.offset) / h));
    for (long long m = m_lo; m <= m_hi; ++m) {
      chain.push(station(l, static_cast<int>(m % l.n)), l.offset + h * static_cast<double>(m));
    }
  }

  /// Level k (or the rim, k == levels_.size()) from rim index i0 to i1, both on the level.
  Chain level_chain(std::size_t k, std::size_t i0, std::size_t i1) {
    Chain chain;
    const std::size_t n = rim_count();
    chain.push(static_cast<std::int32_t>(i0 % n), rim_theta(i0));
    std::size_t last = i0;
    for (std::size_t j = i0 + 1; j <= i1; ++j) {
      if (k < levels_.size() && !on_or_below(j, levels_[k])) {
        continue;
      }
      if (j > last + 1) {
        stations_between(levels_[k], rim_theta(last), rim_theta(j), chain);
      }
      chain.push(static_cast<std::int32_t>(j % n), rim_theta(j));
      last = j;
    }
    return chain;
  }

  Chain full_circle(Level& l) {
    Chain chain;
    for (int m = 0; m < l.n; ++m) {
      chain.push(station(l, m), l.offset + kTwoPi * m / l.n);
    }
    return chain;
  }

  Point2 point(std::int32_t id) const {
    const AnnulusVertex& v = out_.vertices[static_cast<std::size_t>(id)];
    return {v.u, v.v};
  }

  bool all_well_oriented(const std::vector<std::array<std::int32_t, 3>>& tris) const {
    return std::all_of(tris.begin(), tris.end(), [this](const std::array<std::int32_t, 3>& t) {
      return well_oriented(point(t[0]), point(t[1]), point(t[2]));
    });
  }

  void mesh_band(std::size_t k) {
    const bool upper_is_rim = k + 1 == levels_.size();
    Level& lower = levels_[k];
    const std::size_t n = rim_count();
    if (lower.full) {
      Chain up;
      if (!upper_is_rim && levels_[k + 1].full) {
        up = full_circle(levels_[k + 1]);
      } else {
        std::size_t start = 0;
        while (!upper_is_rim && !on_or_below(start, levels_[k + 1])) {
          ++start;
        }
        up = level_chain(k + 1, start, start + n);
        up.ids.pop_back(), up.theta.pop_back();  // the closing vertex repeats the first
      }
      zip_closed(full_circle(lower), up);
      return;
    }
    std::vector<std::size_t> shared;
    for (std::size_t j = 0; j < n; ++j) {
      if (on_or_below(j, lower)) {
        shared.push_back(j);
      }
    }
    for (std::size_t s = 0; s < shared.size(); ++s) {
      const std::size_t p = shared[s];
      const std::size_t q = (s + 1 < shared.size()) ? shared[s + 1] : shared.front() + n;
      if (q == p + 1) {
        continue;  // a rim edge both levels run along: the boundary, no band
      }
      Chain low;
      low.push(static_cast<std::int32_t>(p), rim_theta(p));
      stations_between(lower, rim_theta(p), rim_theta(q), low);
      low.push(static_cast<std::int32_t>(q % n), rim_theta(q));
      mesh_pocket(low, level_chain(k + 1, p, q));
    }
  }

  /// Zips a lower and an upper chain from their first to their last vertices: each step adds the
  /// triangle that advances one chain. The step that keeps the triangle counter-clockwise is
  /// taken; when both would, the chain whose next vertex comes first in angle advances (at a radial
  /// step of the upper chain only one of the two is valid). Triangles with a repeated vertex (where
  /// the chains share their ends) are dropped.
  std::vector<std::array<std::int32_t, 3>> zip(const Chain& low, const Chain& up) const {
    std::vector<std::array<std::int32_t, 3>> tris;
    auto degenerate = [](const std::array<std::int32_t, 3>& t) {
      return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    };
    auto fine = [&](const std::array<std::int32_t, 3>& t) {
      return degenerate(t) || well_oriented(point(t[0]), point(t[1]), point(t[2]));
    };
    std::size_t i = 0, j = 0;
    const std::size_t li = low.ids.size() - 1, uj = up.ids.size() - 1;
    while (i < li || j < uj) {
      const std::array<std::int32_t, 3> by_low{low.ids[i], up.ids[j], low.ids[std::min(i + 1, li)]};
      const std::array<std::int32_t, 3> by_up{low.ids[i], up.ids[j], up.ids[std::min(j + 1, uj)]};
      bool upper = false;
      if (i == li) {
        upper = true;
      } else if (j < uj) {
        const bool ok_low = fine(by_low), ok_up = fine(by_up);
        upper = ok_low != ok_up ? ok_up : up.theta[j + 1] <= low.theta[i + 1];
      }
      const auto& t = upper ? by_up : by_low;
      upper ? ++j : ++i;
      if (!degenerate(t)) {
        tris.push_back(t);
      }
    }
    return tris;
  }

  /// A pocket between two chains that share their first and their last vertex: zipped, or
  /// ear-clipped where the zip folds.
  void mesh_pocket(const Chain& low, const Chain& up) {
    std::vector<std::array<std::int32_t, 3>> tris = zip(low, up);
    if (all_well_oriented(tris)) {
      ++out_.zipped_pockets;
    } else {
      // The counter-clockwise pocket: the upper chain forwards, the lower one back.
      const std::size_t li = low.ids.size() - 1;
      std::vector<std::int32_t> ids(up.ids.begin(), up.ids.end());
      if (ids.back() == ids.front()) {
        ids.pop_back();
      }
      for (std::size_t m = li - 1; m >= 1 && m < li; --m) {
        ids.push_back(low.ids[m]);
      }
      std::vector<Point2> pts;
      pts.reserve(ids.size());
      for (std::int32_t id : ids) {
        pts.push_back(point(id));
      }
      tris = ear_clip(pts, ids);
      ++out_.ear_clipped_pockets;
    }
    out_.triangles.insert(out_.triangles.end(), tris.begin(), tris.end());
  }

  /// Zips two closed chains around the full turn (a band without shared vertices): both are
  /// opened at about the same angle and closed by repeating their first vertex one turn later.
  void zip_closed(const Chain& low, const Chain& up) {
    const std::size_t m = up.ids.size();
    const double phi0 = low.theta.front();
    std::size_t j0 = 0;
    double best = 1e300;
    for (std::size_t j = 0; j < m; ++j) {
      const double d = std::fabs(std::remainder(up.theta[j] - phi0, kTwoPi));
      if (d < best) {
        best = d, j0 = j;
      }
    }
    const double shift = phi0 + std::remainder(up.theta[j0] - phi0, kTwoPi) - up.theta[j0];
    Chain lo = low, hi;
    lo.push(low.ids.front(), low.theta.front() + kTwoPi);
    for (std::size_t k = 0; k <= m; ++k) {
      const std::size_t idx = j0 + k;
      const std::size_t turn = idx / m;  // whole turns (integer division)
      hi.push(up.ids[idx % m], up.theta[idx % m] + kTwoPi * static_cast<double>(turn) + shift);
    }
    const std::vector<std::array<std::int32_t, 3>> tris = zip(lo, hi);
    if (!all_well_oriented(tris)) {
      throw std::logic_error("mesh_annulus: a band between two full circles folds (levels at " +
                             std::to_string(out_.vertices[static_cast<std::size_t>(low.ids[0])].r) +
                             " m)");
    }
    out_.triangles.insert(out_.triangles.end(), tris.begin(), tris.end());
  }

  const AnnulusInput& in_;
  AnnulusMesh out_;
  double r_min_ = 0.0, r_max_ = 0.0, snap_ = 0.0, tiny_ = 0.0;
  std::vector<Level> levels_;
  std::vector<double> rim_theta_, rim_r_;
};

}  // namespace

AnnulusMesh mesh_annulus(const AnnulusInput& input) { return Mesher(input).run(); }

}  // namespace clod::opener
