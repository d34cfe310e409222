// The geometries' and factories' ranges and references (MODELS.md section 8, DESIGN.md
// "factories"), by key path ("geometries.NAME.KEY", "factories.K.KEY"): a scenario built in C++
// gets the same checks as one read from a file.
#include <fmt/format.h>

#include <cmath>
#include <set>
#include <utility>

#include "model/validate_parts.hpp"

namespace clod::checks {
namespace {

/// A size distribution's parameters: each scale factor > 0 where it bounds a draw, a window that
/// holds probability (re-drawing would be endless otherwise).
void size(const SizeSpec& s, const std::string& key, std::vector<Problem>& out) {
  const std::string k = key + "size.";
  const std::size_t before = out.size();
  auto must_be_positive = [&](const char* name, double x) {
    if (!positive(x)) {
      out.push_back({k + name, "must be > 0"});
    }
  };
  switch (s.distribution) {
    case SizeDistribution::fixed:
      must_be_positive("value", s.value);
      return;
    case SizeDistribution::uniform:
      must_be_positive("min", s.min);
      break;
    case SizeDistribution::normal:
    case SizeDistribution::lognormal:
      must_be_positive("mean", s.mean);
      if (!non_negative(s.std)) {
        out.push_back({k + "std", "must be >= 0"});
      }
      if (s.distribution == SizeDistribution::normal) {
        must_be_positive("min", s.min);
      } else if (!non_negative(s.min)) {
        out.push_back({k + "min", "must be >= 0 (0 = no lower cap)"});
      } else if (!non_negative(s.max)) {
        out.push_back({k + "max", "must be >= 0 (0 = no upper cap)"});
      }
      break;
  }
  if (out.size() != before) {
    return;
  }
  if (s.max > 0.0 && s.min > s.max) {
    out.push_back({k + "min", fmt::format("min {} is greater than max {}", s.min, s.max)});
  } else if (s.distribution == SizeDistribution::normal && s.std > 0.0) {
    const double lo = (s.min - s.mean) / s.std, hi = (s.max - s.mean) / s.std;
    const double p = 0.5 * (std::erfc(-hi / std::sqrt(2.0)) - std::erfc(-lo / std::sqrt(2.0)));
    if (p < 1e-3) {
      out.push_back({k + "min", "the window [min, max] holds less than 0.1 % of the normal"});
    }
  }
}

/// A factory region is a finite analytic volume or area particles can be placed in.
const char* region_problem(const Scenario& sc, int region) {
  if (region < 0 || static_cast<std::size_t>(region) >= sc.geometries.size()) {
    return "names a geometry that does not exist";
  }
  const ShapeSpec& shape = sc.geometries[static_cast<std::size_t>(region)].shape;
  if (std::holds_alternative<PlaneSpec>(shape)) {
    return "a factory region must be a box, a cylinder or a rectangle, not a plane";
  }
  if (std::holds_alternative<MeshSpec>(shape)) {
    return "a factory region must be an analytic box, cylinder or rectangle, not a mesh";
  }
  if (const auto* c = std::get_if<CylinderSpec>(&shape); c && c->length <= 0.0) {
    return "a cylinder region needs a finite length";
  }
  if (const auto* c = std::get_if<CylinderSpec>(&shape); c && c->outside) {
    return "a solid rod (side: outside) cannot be a factory region: particles stay outside it";
  }
  return nullptr;
}

/// The template mix: known templates, fractions >= 0 that sum to 1.
void mix(const Scenario& sc, const FactorySpec& f, const std::string& key,
         std::vector<Problem>& out) {
  double sum = 0.0;
  for (std::size_t j = 0; j < f.templates.size(); ++j) {
    const int t = f.templates[j];
    if (t < 0 || static_cast<std::size_t>(t) >= sc.templates.size()) {
      out.push_back({key + "templates", fmt::format("template {} does not exist", t)});
      return;
    }
    const double x = j < f.fractions.size() ? f.fractions[j] : -1.0;
    if (!non_negative(x)) {
      out.push_back({key + "templates." + sc.templates[static_cast<std::size_t>(t)].name,
                     "a number fraction must be >= 0"});
      return;
    }
    sum += x;
  }
  if (f.templates.empty()) {
    out.push_back({key + "templates", "give at least one template: {name: fraction}"});
  } else if (std::fabs(sum - 1.0) > 1e-6) {
    out.push_back(
        {key + "templates", fmt::format("the number fractions sum to {:.9g}, not 1", sum)});
  }
}

/// An analytic shape's sizes (a shape tessellated at set-up is a mesh in the model, and its
/// reader checks its sizes before it tessellates them): the problem's key and message, or null.
std::pair<const char*, const char*> shape_problem(const ShapeSpec& shape) {
  const auto unit = [](const Vec3& n) { return std::fabs(norm(n) - 1.0) < 1e-9; };
  if (const auto* p = std::get_if<PlaneSpec>(&shape); p && !unit(p->normal)) {
    return {"plane.normal", "must be a unit vector"};
  }
  if (const auto* b = std::get_if<BoxSpec>(&shape);
      b && !(b->max.x > b->min.x && b->max.y > b->min.y && b->max.z > b->min.z)) {
    return {"box.max", "every component of max must exceed min"};
  }
  if (const auto* c = std::get_if<CylinderSpec>(&shape)) {
    if (!unit(c->axis)) {
      return {"cylinder.axis", "must be a unit vector"};
    }
    if (!positive(c->radius)) {
      return {"cylinder.radius", "must be > 0 (m)"};
    }
    if (!(c->length >= 0.0)) {
      return {"cylinder.length", "must be >= 0 (0 = infinite)"};
    }
  }
  if (const auto* r = std::get_if<RectangleSpec>(&shape)) {
    if (!unit(r->normal)) {
      return {"rectangle.normal", "must be a unit vector"};
    }
    if (!(positive(r->size_u) && positive(r->size_v))) {
      return {"rectangle.size", "side lengths must be > 0 (m)"};
    }
  }
  return {nullptr, nullptr};
}

}  // namespace

void geometries(const Scenario& sc, std::vector<Problem>& out) {
  const auto n = static_cast<int>(sc.materials.size());
  for (const GeometrySpec& g : sc.geometries) {
    const std::string key = "geometries." + g.name + ".";
    if (const auto [part, why] = shape_problem(g.shape); part != nullptr) {
      out.push_back({key + part, why});
    }
    if (!g.is_virtual && (g.material < 0 || g.material >= n)) {
      out.push_back({key + "material", "names a material that does not exist"});
    }
    if (!non_negative(g.active_from)) {
      out.push_back({key + "active_from", "must be >= 0 (s)"});
    }
    if (!(g.active_until > g.active_from)) {
      out.push_back({key + "active_until",
                     fmt::format("must be greater than active_from ({} s)", g.active_from)});
    }
  }
}

void factories(const Scenario& sc, std::vector<Problem>& out) {
  std::set<std::string> names;
  for (std::size_t k = 0; k < sc.factories.size(); ++k) {
    const FactorySpec& f = sc.factories[k];
    const std::string key = fmt::format("factories.{}.", k);
    if (!names.insert(f.name).second) {
      out.push_back({key + "name", "two factories have this name"});
    }
    if (const char* why = region_problem(sc, f.region)) {
      out.push_back({key + "region", why});
    }
    mix(sc, f, key, out);
    // total_mass, count and the rates are 0 when not given ("no limit", "all at once").
    if (!non_negative(f.total_mass)) {
      out.push_back({key + "total_mass", "must be > 0 (kg)"});
    }
    if (f.count < 0) {
      out.push_back({key + "count", "must be >= 1"});
    }
    if (!(f.total_mass > 0.0) && f.count <= 0) {
      out.push_back({fmt::format("factories.{}", k), "give total_mass (kg) or count"});
    }
    if (!non_negative(f.mass_rate)) {
      out.push_back({key + "rate", "must be > 0 (kg/s)"});
    }
    if (f.mass_rate > 0.0 && f.count_rate != 0.0) {
      out.push_back({key + "count_rate", "give rate (kg/s) or count_rate (1/s), not both"});
    } else if (!non_negative(f.count_rate)) {
      out.push_back({key + "count_rate", "must be > 0 (1/s)"});
    }
    if (!non_negative(f.start)) {
      out.push_back({key + "start", "must be >= 0 (s)"});
    }
    const Vec3& spread = f.velocity_spread;
    if (!(non_negative(spread.x) && non_negative(spread.y) && non_negative(spread.z))) {
      out.push_back({key + "velocity_spread", "components must be >= 0 (m/s)"});
    }
    size(f.size, key, out);
    if (f.max_attempts < 1 || f.max_attempts > 1000000) {
      out.push_back({key + "max_attempts", "must lie in [1, 1000000]"});
    }
  }
}

}  // namespace clod::checks
